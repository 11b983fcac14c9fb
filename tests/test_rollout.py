"""The one rollout against hand-written loops, the single env and its own errors."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import suspension_env  # noqa: F401  (registers the environments)
from suspension_env.rollout import ConstantPolicy, episode_steps, make_env, rollout

ENV_ID = "suspension/QuarterCarSemiActive-v0"
KWARGS = {"road": "C", "speed_kmh": 50.0, "duration_s": 0.5}


class Sine:
    """A policy whose action depends on the observation and the step (as a controller's)."""

    def __init__(self) -> None:
        self.calls, self.starts = 0, []

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        self.calls += 1
        self.starts.append(np.asarray(episode_start).copy())
        obs = np.atleast_2d(observation)
        action = np.tanh(obs[:, :1] * 3.0 + np.sin(0.3 * self.calls))
        return (action if np.ndim(observation) == 2 else action[0]), state


def test_rollout_equals_a_hand_loop_on_a_single_env() -> None:
    env = gym.make(ENV_ID, max_episode_steps=50, **KWARGS)
    obs, _ = env.reset(seed=7)
    hand, acc, states = Sine(), [], []
    for _ in range(50):
        obs, _, _, truncated, info = env.step(hand.predict(obs)[0])
        acc.append(info["acc_substeps"])
        states.append(env.unwrapped.plant_state)
    assert truncated
    policy = Sine()
    run = rollout(ENV_ID, policy, seed=7, env_kwargs=KWARGS, record=("acc_substeps", "state"))
    assert run.steps == 50 == episode_steps(ENV_ID, **KWARGS) and policy.calls == 50
    np.testing.assert_array_equal(run.records["acc_substeps"], np.stack(acc))
    np.testing.assert_array_equal(run.records["state"], np.stack(states))
    np.testing.assert_array_equal(run.observation, obs)
    assert run.info["metrics"] == info["metrics"]
    # Only the first predict starts an episode.
    assert policy.starts[0].all() and not any(s.any() for s in policy.starts[1:])


def test_vector_rows_are_the_single_episodes() -> None:
    seeds = [3, 11]
    vec = rollout(ENV_ID, ConstantPolicy(np.array([[0.4], [-0.2]])), num_envs=2, seed=seeds,
                  env_kwargs=KWARGS, record=("stroke",))
    assert vec.records["stroke"].shape == (50, 2, 1)
    for row, (seed, action) in enumerate(zip(seeds, (0.4, -0.2), strict=True)):
        one = rollout(ENV_ID, ConstantPolicy([action]), seed=seed, env_kwargs=KWARGS,
                      record=("stroke",))
        np.testing.assert_array_equal(vec.records["stroke"][:, row], one.records["stroke"])
        assert vec.info["metrics"]["a_w"][row] == one.info["metrics"]["a_w"]


def test_make_policy_is_built_from_the_made_env() -> None:
    seen = []

    def build(env):
        seen.append(env.unwrapped.controller_spec.duration_s)
        return ConstantPolicy([0.0])

    rollout(ENV_ID, make_policy=build, seed=0, env_kwargs=KWARGS)
    assert seen == [0.5]


def test_errors_name_the_problem() -> None:
    with pytest.raises(ValueError, match="exactly one of policy and make_policy"):
        rollout(ENV_ID, ConstantPolicy([0.0]), make_policy=lambda e: None, env_kwargs=KWARGS)
    env = make_env(ENV_ID, **KWARGS)
    with pytest.raises(ValueError, match="give an env id"):
        rollout(env, ConstantPolicy([0.0]), num_envs=2)
    # A shorter time limit ends the episode there.
    shorter = gym.make(ENV_ID, max_episode_steps=20, **KWARGS)
    assert rollout(shorter, ConstantPolicy([0.0]), seed=0).steps == 20
