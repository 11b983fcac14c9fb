"""The compiled step (suspension_env/envs/kernel.py) equals its NumPy oracle on every env."""

from __future__ import annotations

import functools

import gymnasium as gym
import numpy as np
import pytest

import suspension_env
from tests.substep_oracle import oracle_advance

ROUGH = {"road": "E", "duration_s": 3.0}  # end-stop contacts within the episode
#: The cases beyond the defaults: per-row vehicles, the Wd and Wk comfort weightings, the
#: force action mode with valve lag and delay.
VARIANTS = {
    "suspension/QuarterCar-v0": {"randomize": {"mass": 0.2, "stiffness": 0.1},
                                 "comfort_weighting": "Wd"},
    "suspension/Macpherson-v0": {"randomize": {"mass": 0.1}, "action_mode": "force"},
    "suspension/TractorCabin-v0": {"comfort_weighting": "Wk", "actuator_lag_s": 0.02,
                                   "actuator_delay_s": 0.02},
    "suspension/FullCarSemiActive-v0": {"action_mode": "force", "randomize": {"damping": 0.2}},
}
CASES = [(e, {}) for e in suspension_env.ENV_IDS] + list(VARIANTS.items())


def _episode(env_id: str, oracle: bool, kwargs: dict, num_envs: int = 3) -> dict:
    speed = 10.0 if "Tractor" in env_id else 90.0
    env = gym.make_vec(env_id, num_envs=num_envs, vectorization_mode="vector_entry_point",
                       speed_kmh=speed, max_episode_steps=300, **ROUGH, **kwargs)
    core = env.unwrapped.core
    if oracle:
        core._advance = functools.partial(oracle_advance, core)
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
    for name in ("obs", "x", "reward", "acc", "metrics", "road"):
        np.testing.assert_allclose(kernel[name], loop[name], rtol=1e-9, atol=1e-12,
                                   err_msg=name)
