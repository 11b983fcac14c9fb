"""The controller-facing env spec: what it says agrees with the env, and it cannot be changed."""

from __future__ import annotations

import dataclasses
import pathlib
import pickle
import re

import gymnasium as gym
import numpy as np
import pytest

import suspension_env
from suspension_env.envs.spec import DEVICES, PLANTS, ControllerSpec

ROOT = pathlib.Path(__file__).resolve().parents[1]

#: Independent expectations from the papers: plant, device, actuators, states.
EXPECTED = {
    "suspension/TractorCabin-v0": ("tractor", "semi_active", 1, 8),  # Ahn et al. 2023 eq 23
    "suspension/Macpherson-v0": ("macpherson", "cvd", 1, 4),  # Sohn et al. 2004 eq 1–2
    "suspension/QuarterCar-v0": ("quarter_car", "active", 1, 4),  # Jeong et al. 2022 eq 4
    "suspension/QuarterCarSemiActive-v0": ("quarter_car", "semi_active", 1, 4),
    "suspension/FullCar-v0": ("full_car", "active", 4, 14),  # Jeong et al. 2022 eq 16
    "suspension/FullCarSemiActive-v0": ("full_car", "semi_active", 4, 14),
    "suspension/QuarterCarPreview-v0": ("quarter_car", "active", 1, 4),  # with a preview
    "suspension/FullCarPreview-v0": ("full_car", "active", 4, 14),
}


@pytest.mark.parametrize("env_id", suspension_env.ENV_IDS)
def test_spec_describes_the_env(env_id: str) -> None:
    env = gym.make(env_id, observation="state", control_dt=0.005)
    spec = suspension_env.controller_spec(env)
    assert isinstance(spec, ControllerSpec)
    plant, device, k, n = EXPECTED[env_id]
    assert (spec.env_id, spec.plant, spec.device, spec.n_actuators) == (env_id, plant, device, k)
    assert spec.plant in PLANTS and spec.device in DEVICES
    assert len(spec.state_names) == n == spec.linear_model.nstates
    assert spec.observation == "state" and spec.control_dt == 0.005 and spec.physics_dt == 0.001
    assert spec.n_steps == round(spec.duration_s / 0.005)
    obs, _ = env.reset(seed=3)
    assert len(spec.observation_names) == obs.shape[0] == env.observation_space.shape[0]
    assert spec.observation_names[-k:] == tuple(f"previous_action_{i}" for i in range(k))
    # The observation's head is the true plant state, the same as the public plant_state.
    env.step(np.zeros(k))
    obs, *_ = env.step(np.zeros(k))
    np.testing.assert_allclose(obs[:n], env.unwrapped.plant_state, rtol=1e-6, atol=1e-9)
    # Semi-active dampers carry their range, the CVD its curves, the active cars neither.
    assert (spec.damper is not None) == (device == "semi_active")
    assert (spec.cvd is not None) == (device == "cvd")
    if spec.damper is not None:
        assert 0 < spec.damper.c_min < spec.damper.c_max
    assert spec.travel_limit_m > 0 and spec.force_scale_n > 0


def test_spec_is_frozen_and_shared_by_single_and_vector_envs() -> None:
    env_id = "suspension/QuarterCarSemiActive-v0"
    single = suspension_env.controller_spec(gym.make(env_id, action_mode="force"))
    vec = suspension_env.controller_spec(gym.make_vec(
        env_id, num_envs=3, vectorization_mode="vector_entry_point", action_mode="force"))
    with pytest.raises(dataclasses.FrozenInstanceError):
        single.control_dt = 0.02  # type: ignore[misc]
    with pytest.raises(TypeError):
        single.reward_weights["comfort"] = 0.0  # type: ignore[index]
    again = pickle.loads(pickle.dumps(single))
    assert again == dataclasses.replace(single, linear_model=again.linear_model)
    for name in ("A", "B", "C", "D", "state_labels", "input_labels", "output_labels"):
        assert np.array_equal(getattr(again.linear_model, name),
                              getattr(single.linear_model, name))
    with pytest.raises(TypeError):
        again.reward_weights["comfort"] = 0.0  # type: ignore[index]
    for field in dataclasses.fields(ControllerSpec):
        if field.name not in ("linear_model", "action_map"):
            assert getattr(single, field.name) == getattr(vec, field.name), field.name
    assert single.action_map == vec.action_map
    # The action map is the one the env applies: 1500 N asks for action 1500 / force_scale_n.
    assert single.action_map.force_action(1500.0) == pytest.approx(1500.0 / single.force_scale_n)


def test_env_kwargs_rebuild_the_same_spec() -> None:
    env_id = "suspension/TractorCabin-v0"
    spec = suspension_env.controller_spec(gym.make(
        env_id, road="C", speed_kmh=(4.0, 6.0), duration_s=3.0, sensor_noise=0.5,
        randomize={"mass": 0.1}, reward_weights={"stroke": 0.2}))
    again = suspension_env.controller_spec(gym.make(env_id, **spec.env_kwargs))
    assert again == dataclasses.replace(spec, linear_model=again.linear_model)


def test_controller_spec_rejects_other_envs() -> None:
    with pytest.raises(TypeError, match="suspension-env environment"):
        suspension_env.controller_spec(gym.make("CartPole-v1"))


def test_controllers_use_only_the_spec() -> None:
    """The baselines and agents read no env internals (``env.core``, ``env.definition``)."""
    pattern = re.compile(r"\.core\.|\.definition\.")
    offenders = [f"{path.relative_to(ROOT)}:{i}" for folder in ("baselines", "agents")
                 for path in sorted((ROOT / folder).rglob("*.py"))
                 for i, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
                 if pattern.search(line)]
    assert offenders == []
