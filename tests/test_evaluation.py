"""Frozen suites and the evaluation rollout, against plain single-env episodes."""

from __future__ import annotations

import numpy as np
import pytest

import baselines
import suspension_env
from suspension_env import evaluation, metrics
from suspension_env.rollout import make_env


class ConstantPolicy:
    """The smallest SB3-style policy: one fixed action for every observation in the batch."""

    def __init__(self, value: float, n: int) -> None:
        self.action = np.full(n, value, dtype=np.float32)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.asarray(observation)
        return np.tile(self.action, (obs.shape[0], 1)) if obs.ndim == 2 else self.action, state


def test_suites_are_frozen_disjoint_and_outside_the_training_seeds():
    for env_id in suspension_env.ENV_IDS:
        test = evaluation.get_suite(env_id, "test")
        val = evaluation.get_suite(env_id, "validation")
        test_seeds = {s.seed for s in test.scenarios}
        val_seeds = {s.seed for s in val.scenarios}
        assert len(test_seeds) == len(test.scenarios)  # every scenario its own road
        assert not test_seeds & val_seeds
        assert not (test_seeds | val_seeds) & set(evaluation.TRAINING_SEEDS)
        assert [(s.road, s.speed_kmh) for s in test.scenarios] == [
            (s.road, s.speed_kmh) for s in val.scenarios]
    with pytest.raises(ValueError, match="suite must be one of"):
        evaluation.get_suite("suspension/QuarterCar-v0", "train")


def test_evaluation_equals_single_env_episodes_and_their_reference():
    env_id = "suspension/QuarterCarSemiActive-v0"
    result = evaluation.evaluate(ConstantPolicy(0.3, 1), env_id, "validation")
    assert len(result.per_scenario) == len(result.scenarios)
    # The first seed of every cell (random roads at two speeds and the bump, batched by
    # duration): one episode each by hand, where all 45 would take a minute.
    cells = {}
    for s, m in zip(result.scenarios, result.per_scenario, strict=True):
        cells.setdefault((s.road, s.speed_kmh), (s, m))
    assert len(cells) == 9  # A-D at 40 and 80 km/h, and the bump
    for s, m in cells.values():
        env = make_env(env_id, road=s.road, speed_kmh=s.speed_kmh, duration_s=s.duration_s)
        env.reset(seed=s.seed)
        truncated = False
        while not truncated:  # a hand-written loop, independent of the rollout
            *_, truncated, info = env.step(np.array([0.3], dtype=np.float32))
        assert m["rms_acc"] == info["metrics"]["rms_acc"]
        assert m["a_w"] == info["metrics"]["a_w"]
        ref = env.unwrapped.reference_metrics()
        assert m["reduction_rms_acc"] == pytest.approx(
            metrics.reduction_ratio(ref["rms_acc"], m["rms_acc"]))
    agg = result.aggregate
    assert agg["rms_acc"] == pytest.approx(np.mean([m["rms_acc"] for m in result.per_scenario]))
    assert agg["endstop_contacts"] == sum(m["endstop_contacts"] for m in result.per_scenario)


def test_baselines_are_evaluated_through_make_policy():
    result = evaluation.evaluate(None, "suspension/QuarterCarSemiActive-v0", "validation",
                                 env_kwargs={"observation": "state"},
                                 make_policy=lambda env: baselines.make("skyhook", env))
    assert result.aggregate["reduction_rms_acc"] > 10.0  # skyhook beats the passive b_s damper
    passive = evaluation.evaluate(ConstantPolicy(0.0, 1), "suspension/QuarterCar-v0",
                                  "validation")
    # u = 0 on the active car is its reference hardware: no reduction at all.
    assert passive.aggregate["reduction_rms_acc"] == pytest.approx(0.0, abs=1e-9)


def test_bad_arguments_are_rejected():
    with pytest.raises(ValueError, match="env_kwargs must not set"):
        evaluation.evaluate(ConstantPolicy(0.0, 1), "suspension/QuarterCar-v0",
                            env_kwargs={"road": "A"})
    with pytest.raises(ValueError, match="exactly one"):
        evaluation.evaluate(None, "suspension/QuarterCar-v0")


def test_acceleration_records_replay_the_evaluated_episode_and_its_reference():
    env_id = "suspension/QuarterCarSemiActive-v0"
    policy = ConstantPolicy(0.3, 1)
    result = evaluation.evaluate(policy, env_id, "smoke")
    scenario = result.scenarios[0]
    records = evaluation.acceleration_records(env_id, scenario, {"c": ({}, lambda env: policy)})
    assert metrics.rms(records["c"]) == pytest.approx(result.per_scenario[0]["rms_acc"], rel=1e-12)
    ref_rms = metrics.rms(records["reference"])
    assert result.per_scenario[0]["reduction_rms_acc"] == pytest.approx(
        metrics.reduction_ratio(ref_rms, result.per_scenario[0]["rms_acc"]), rel=1e-9)
