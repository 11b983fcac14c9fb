"""Reliability of the envs: one episode length, metrics on every truncation, pickling, finite
states and a substep integration that is stable for the parameters it is given."""

from __future__ import annotations

import pickle

import gymnasium as gym
import numpy as np
import pytest

import suspension_env

ENV_IDS = suspension_env.ENV_IDS


# ------------------------------------------------------------------------------- pickling
@pytest.mark.parametrize("env_id", ENV_IDS)
def test_envs_pickle_and_the_copy_steps_identically(env_id):
    env = gym.make(env_id, duration_s=0.3, observation="sensors")
    pickle.loads(pickle.dumps(env))  # before reset
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (20, *env.action_space.shape))
    env.reset(seed=5)
    for a in actions[:8]:
        env.step(a)
    copy = pickle.loads(pickle.dumps(env))  # mid-episode: state, road, noise, sums
    for a in actions[8:]:
        expected, got = env.step(a), copy.step(a)
        np.testing.assert_equal(got, expected)
    np.testing.assert_equal(copy.reset(seed=9), env.reset(seed=9))


def test_vector_env_pickles_and_the_copy_steps_identically():
    vec = gym.make_vec("suspension/Macpherson-v0", num_envs=3,
                       vectorization_mode="vector_entry_point", duration_s=0.2)
    vec.reset(seed=0)
    vec.step(np.zeros((3, 1)))
    copy = pickle.loads(pickle.dumps(vec))
    for a in np.random.default_rng(1).uniform(-1, 1, (25, 3, 1)):  # across an autoreset
        np.testing.assert_equal(copy.step(a), vec.step(a))
