"""The documented calibration of every env still holds (comfort against rattle space,
docs/evaluation.md).

* a mid-range constant damper (u = 0 on the active cars) scores about −1 per step on class C;
* the softest constant damper reaches the end-stops on the roughest default class at top speed,
  while the mid-range one stays clear on class C: softness is not free.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import suspension_env  # noqa: F401  (registers the environments)

MEDIUM = {  # class C at a medium speed of each env's range
    "suspension/TractorCabin-v0": 6.5,
    "suspension/Macpherson-v0": 60.0,
    "suspension/QuarterCar-v0": 60.0,
    "suspension/QuarterCarSemiActive-v0": 60.0,
    "suspension/FullCar-v0": 60.0,
    "suspension/FullCarSemiActive-v0": 60.0,
}
ROUGHEST = {  # the roughest default class at the top default speed
    "suspension/TractorCabin-v0": ("E", 10.0),
    "suspension/Macpherson-v0": ("D", 60.0),
    "suspension/QuarterCarSemiActive-v0": ("D", 90.0),
    "suspension/FullCarSemiActive-v0": ("D", 90.0),
}


def _constant_action_episodes(env_id, action, seeds=2, **kwargs):
    vec = gym.make_vec(env_id, num_envs=seeds, vectorization_mode="vector_entry_point", **kwargs)
    vec.reset(seed=100)
    a = np.full(vec.action_space.shape, action)
    rewards = []
    while True:
        _, reward, _, truncated, info = vec.step(a)
        rewards.append(reward)
        if truncated.all():
            return np.mean(rewards), info["metrics"]


@pytest.mark.parametrize("env_id", sorted(MEDIUM))
def test_mid_range_damper_scores_about_minus_one_per_step_on_a_medium_road(env_id):
    reward, metrics = _constant_action_episodes(env_id, 0.0, road="C", speed_kmh=MEDIUM[env_id])
    assert -1.4 < reward < -0.7
    assert np.all(metrics["endstop_contacts"] == 0)


@pytest.mark.parametrize("env_id", sorted(ROUGHEST))
def test_softest_damper_reaches_the_end_stops_on_the_roughest_road(env_id):
    road, speed = ROUGHEST[env_id]
    _, soft = _constant_action_episodes(env_id, -1.0, road=road, speed_kmh=speed)
    assert np.all(soft["endstop_contacts"] > 0)
