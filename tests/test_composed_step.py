"""The composed control step equals the substep loop it replaces (its reference)."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import suspension_env

LINEAR_ENVS = [e for e in suspension_env.ENV_IDS if "Macpherson" not in e]
ROUGH = {"road": "E", "duration_s": 3.0}  # end-stop contacts within the episode


def _episode(env_id: str, compose: bool, num_envs: int = 3) -> tuple[np.ndarray, ...]:
    speed = 10.0 if "Tractor" in env_id else 90.0
    env = gym.make_vec(env_id, num_envs=num_envs, vectorization_mode="vector_entry_point",
                       speed_kmh=speed, max_episode_steps=300, **ROUGH)
    env.unwrapped.core.compose = compose
    env.reset(seed=11)
    rng = np.random.default_rng(5)
    states, rewards, contacts = [], [], []
    for _ in range(300):
        action = rng.uniform(-1.0, 1.0, env.action_space.shape).astype(np.float32)
        _, r, _, truncated, info = env.step(action)
        states.append(env.unwrapped.core.x.copy())
        rewards.append(r)
        contacts.append(info["endstop"])
    assert truncated.all()
    metrics = np.array([[info["metrics"][k][i] for k in sorted(info["metrics"])]
                        for i in range(num_envs)])
    return np.array(states), np.array(rewards), np.array(contacts), metrics


@pytest.mark.parametrize("env_id", LINEAR_ENVS)
def test_composed_step_equals_the_substep_loop_in_and_out_of_contact(env_id):
    composed = _episode(env_id, compose=True)
    loop = _episode(env_id, compose=False)
    (x_c, r_c, contact_c, m_c), (x_l, r_l, contact_l, m_l) = composed, loop
    np.testing.assert_array_equal(contact_c, contact_l)
    # Some rows touch the end-stops (the loop recomputes them), others do not.
    assert contact_c.any() and not contact_c.all()
    np.testing.assert_allclose(x_c, x_l, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(r_c, r_l, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(m_c, m_l, rtol=1e-9, atol=1e-12)


def test_the_composed_step_is_used_where_it_applies():
    # Which integrator runs is an implementation choice with no public switch; the private
    # attribute is the contract this test pins (the results are compared above).
    assert gym.make("suspension/QuarterCar-v0").unwrapped.core._composed is not None
    assert gym.make("suspension/Macpherson-v0").unwrapped.core._composed is None
    env = gym.make("suspension/QuarterCar-v0", randomize={"mass": 0.1}).unwrapped
    env.reset(seed=0)  # per-row matrices: the loop
    assert env.core._composed is None
