"""The constraint's cost signal: ``info["cost"]`` counts the end-stop contact events a step
starts, so an episode's Σ cost equals its ``endstop_contacts``, single env and vector env alike.

The independent reference is the rising edges of ``info["endstop"]`` (the step's contact flag):
a contact event starts where the flag turns on.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import suspension_env
from suspension_env.wrappers import CostTuple

# A class F road at the softest setting (action −1: minimum damping, the softest CVD curve,
# or a full actuator force pushing one way) puts every env on its end-stops several times
# in 3 s (9–23 contacts measured), so the sums compared below are far from trivial.
ROUGH = {"road": "F", "duration_s": 3.0}


def _soft(space: gym.spaces.Box) -> np.ndarray:
    return -np.ones(space.shape)


@pytest.mark.parametrize("env_id", suspension_env.ENV_IDS)
def test_single_env_cost_sums_to_contacts(env_id):
    env = gym.make(env_id, **ROUGH)
    env.reset(seed=3)
    costs, flags = [], []
    while True:
        _, _, terminated, truncated, info = env.step(_soft(env.action_space))
        costs.append(info["cost"])
        flags.append(info["endstop"])
        assert isinstance(info["cost"], float) and info["cost"] >= 0.0
        assert info["costs"] == {"endstop": info["cost"]}
        if terminated or truncated:
            break
    contacts = info["metrics"]["endstop_contacts"]
    rising = np.diff(np.array([False, *flags], dtype=int)) == 1
    assert contacts >= 5  # the scenario does hit the stops
    assert sum(costs) == contacts
    np.testing.assert_array_equal(np.array(costs) == 1.0, rising)


@pytest.mark.parametrize("env_id", suspension_env.ENV_IDS)
def test_vector_env_cost_per_row_over_two_episodes(env_id):
    """Each row's Σ cost over its episode equals that episode's contacts, across the
    next-step autoreset (whose restarting step costs nothing) and a second episode."""
    n = 3
    venv = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point", **ROUGH)
    venv.reset(seed=11)
    sums, finished = np.zeros(n), []
    steps = round(ROUGH["duration_s"] / 0.01)
    for _ in range(2 * steps + 1):
        _, _, _, truncated, info = venv.step(np.stack([_soft(venv.single_action_space)] * n))
        sums += np.where(info["_cost"], info["cost"], 0.0)
        for i in np.flatnonzero(truncated):
            finished.append((sums[i], info["metrics"]["endstop_contacts"][i]))
            sums[i] = 0.0
        assert np.all(info["cost"][~info["_cost"]] == 0.0)
    assert len(finished) == 2 * n
    assert all(total == contacts for total, contacts in finished)
    assert sum(contacts for _, contacts in finished) >= 10


def test_vector_rows_equal_single_env_costs():
    env_id = "suspension/QuarterCarSemiActive-v0"
    venv = gym.make_vec(env_id, num_envs=2, vectorization_mode="vector_entry_point", **ROUGH)
    venv.reset(seed=[5, 6])
    singles = [gym.make(env_id, **ROUGH) for _ in range(2)]
    for env, seed in zip(singles, (5, 6), strict=True):
        env.reset(seed=seed)
    for _ in range(100):
        _, _, _, _, info = venv.step(-np.ones((2, 1)))
        for i, env in enumerate(singles):
            assert env.step(-np.ones(1))[4]["cost"] == info["cost"][i]


def test_cost_tuple_wrapper():
    env = CostTuple(gym.make("suspension/TractorCabin-v0", **ROUGH))
    env.reset(seed=3)
    total = 0.0
    while True:
        out = env.step(-np.ones(1))
        assert len(out) == 6
        _, reward, cost, terminated, truncated, info = out
        assert cost == info["cost"] and isinstance(reward, float)
        total += cost
        if terminated or truncated:
            break
    assert total == info["metrics"]["endstop_contacts"] > 0


def test_cost_tuple_refuses_an_env_without_cost():
    env = CostTuple(gym.make("CartPole-v1"))
    env.reset(seed=0)
    with pytest.raises(KeyError, match="cost"):
        env.step(0)


def test_endstop_weight_zero_leaves_the_cost():
    """A constrained learner drops the reward's end-stop price; the cost stays."""
    env = gym.make("suspension/QuarterCar-v0", reward_weights={"endstop": 0.0}, **ROUGH)
    env.reset(seed=3)
    total = 0.0
    for _ in range(300):
        info = env.step(-np.ones(1))[4]
        assert info["rewards"]["endstop"] == 0.0
        total += info["cost"]
    assert total == info["metrics"]["endstop_contacts"] > 0
