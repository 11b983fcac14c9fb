"""The compiled step (suspension_env/envs/kernel.py: device, substeps, sensors) equals its NumPy
oracle on every env."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import suspension_env
from tests.substep_oracle import use_oracle

ROUGH = {"road": "E", "duration_s": 3.0}  # end-stop contacts within the episode
#: The cases beyond the defaults: per-row vehicles, the Wd and Wk comfort weightings, the
#: force action mode (Ahn et al. 2023 eq 31's "hold" rule on the tractor, "clip" on the car, eq 55
#: on the CVD) with valve lag and delay.
VARIANTS = {
    "suspension/QuarterCar-v0": {"randomize": {"mass": 0.2, "stiffness": 0.1},
                                 "comfort_weighting": "Wd"},
    "suspension/Macpherson-v0": {"randomize": {"mass": 0.1}, "action_mode": "force"},
    "suspension/TractorCabin-v0": {"comfort_weighting": "Wk", "actuator_lag_s": 0.02,
                                   "actuator_delay_s": 0.02, "action_mode": "force", "road": "G"},
    "suspension/FullCarSemiActive-v0": {"action_mode": "force", "randomize": {"damping": 0.2}},
}
CASES = [(e, {}) for e in suspension_env.ENV_IDS] + list(VARIANTS.items())


def _episode(env_id: str, oracle: bool, kwargs: dict, num_envs: int = 3) -> dict:
    speed = 10.0 if "Tractor" in env_id else 90.0
    env = gym.make_vec(env_id, num_envs=num_envs, vectorization_mode="vector_entry_point",
                       speed_kmh=speed, max_episode_steps=300, **{**ROUGH, **kwargs})
    core = env.unwrapped.core
    if oracle:
        use_oracle(core)
    obs, _ = env.reset(seed=11)
    rng = np.random.default_rng(5)
    out = {"obs": [obs], "x": [], "reward": [], "contact": [], "acc": [], "cost": [],
           "road": []}
    for _ in range(300):
        action = rng.uniform(-1.0, 1.0, env.action_space.shape).astype(np.float32)
        obs, r, _, truncated, info = env.step(action)
        for name, value in (("obs", obs), ("x", core.x.copy()), ("reward", r),
                            ("contact", info["endstop"]), ("acc", info["acc_substeps"]),
                            ("cost", info["cost"]), ("road", info["road"])):
            out[name].append(value)
    assert truncated.all()
    out = {name: np.array(v) for name, v in out.items()}
    out["metrics"] = np.array([[info["metrics"][k][i] for k in sorted(info["metrics"])]
                               for i in range(num_envs)])
    return out


@pytest.mark.parametrize(("env_id", "kwargs"), CASES,
                         ids=[f"{e.split('/')[1]}{'+' if k else ''}" for e, k in CASES])
def test_the_kernel_equals_the_substep_loop_in_and_out_of_contact(env_id, kwargs):
    kernel, loop = _episode(env_id, False, kwargs), _episode(env_id, True, kwargs)
    np.testing.assert_array_equal(kernel["contact"], loop["contact"])
    np.testing.assert_array_equal(kernel["cost"], loop["cost"])
    # Steps in end-stop contact and steps out of it (both branches of the kernel checked).
    assert kernel["contact"].any() and not kernel["contact"].all()
    # 1e-9 relative, or 1e-9 of the signal's range where it crosses zero (round-off of the
    # loops' and BLAS's different orders of summation cancels there).
    for name in ("obs", "x", "reward", "acc", "metrics", "road"):
        np.testing.assert_allclose(kernel[name], loop[name], rtol=1e-9,
                                   atol=1e-9 * np.abs(loop[name]).max(), err_msg=name)


@pytest.mark.parametrize("env_id", suspension_env.ENV_IDS)
def test_the_reference_hardware_runs_the_same_on_the_kernel_and_the_oracle(env_id):
    """The reference hardware's passive setting (``step_passive``) through both."""
    from suspension_env.envs.core import SuspensionCore

    results = []
    for oracle in (False, True):
        env = gym.make_vec(env_id, num_envs=2, vectorization_mode="vector_entry_point",
                           speed_kmh=10.0 if "Tractor" in env_id else 90.0, **ROUGH)
        env.reset(seed=3)
        ref = SuspensionCore(env.unwrapped.definition, 2, hardware="reference")
        if oracle:
            use_oracle(ref)
        acc, metrics = env.unwrapped._hardware_episodes(ref, env.unwrapped.definition
                                                        .neutral_action())
        results.append((acc, [sorted(m.items()) for m in metrics]))
    np.testing.assert_allclose(results[0][0], results[1][0], rtol=1e-9, atol=1e-12)
    for kernel_rows, oracle_rows in zip(results[0][1], results[1][1], strict=True):
        for (name, a), (_, b) in zip(kernel_rows, oracle_rows, strict=True):
            assert a == pytest.approx(b, rel=1e-9, abs=1e-12), name
