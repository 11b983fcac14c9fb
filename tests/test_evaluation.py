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


def _short_suite(env_id: str) -> evaluation.Suite:
    """A few scenarios of ``env_id``'s test suite, shortened: the first of each road and
    speed, a rough class-F one (end-stop contacts), one of them on a second duration."""
    cells = {}
    for s in evaluation.get_suite(env_id, "test").scenarios:
        cells.setdefault((s.road, s.speed_kmh), s)
    scenarios = [evaluation.Scenario(s.road, s.speed_kmh, s.seed, 1.0) for s in cells.values()]
    fastest = max(s.speed_kmh for s in scenarios)
    scenarios += [evaluation.Scenario("F", fastest, 123, 1.0),
                  evaluation.Scenario(scenarios[0].road, fastest, 77, 0.5)]
    return evaluation.Suite("short", env_id, tuple(scenarios))


def _single_env_references(env_id, suite, **env_kwargs):
    out = []
    for s in suite.scenarios:
        env = make_env(env_id, road=s.road, speed_kmh=s.speed_kmh, duration_s=s.duration_s,
                       **env_kwargs)
        env.reset(seed=s.seed)
        out.append({**env.unwrapped.reference_metrics(), "endstop_reference_contacts":
                    env.unwrapped.endstop_reference_metrics()["endstop_contacts"]})
    return out


@pytest.mark.parametrize("env_id", suspension_env.ENV_IDS)
def test_batched_reference_equals_the_single_env_reference(env_id):
    # The reference hardware of a suite runs as the rows of one vector env per duration; each
    # row must give what a single env on that scenario gives (contacts included), bit for bit
    # (the compiled step computes every row on its own).
    suite = _short_suite(env_id)
    evaluation._HARDWARE_CACHE.clear()  # computed here, not found
    batched = evaluation.reference_metrics(env_id, suite)
    single = _single_env_references(env_id, suite)
    assert batched == single
    assert evaluation.reference_metrics(env_id, suite) == batched  # now from the cache
    if env_id == "suspension/QuarterCar-v0":
        assert sum(m["endstop_contacts"] for m in batched) > 0  # the end-stop rows too


def test_batched_reference_of_randomised_vehicles_equals_the_single_envs():
    env_id = "suspension/QuarterCarSemiActive-v0"
    suite = _short_suite(env_id)
    kwargs = {"randomize": {"mass": 0.1, "stiffness": 0.1}}
    batched = evaluation.reference_metrics(env_id, suite, kwargs)
    assert batched == _single_env_references(env_id, suite, **kwargs)
    assert batched != evaluation.reference_metrics(env_id, suite)  # another vehicle per row


@pytest.mark.parametrize("env_id", ["suspension/QuarterCarSemiActive-v0",
                                    "suspension/FullCar-v0"])
def test_the_reference_of_a_randomised_vehicle_is_that_vehicles(env_id):
    # The reference hardware on the episode's drawn vehicle equals the reference of an env
    # whose nominal parameters are that draw (per-row plant matrices against the
    # nominal ones, equal to round-off), not the nominal vehicle's.
    road = {"road": "C", "speed_kmh": 80.0, "duration_s": 1.0}
    env = make_env(env_id, randomize={"mass": 0.2, "stiffness": 0.2}, **road)
    env.reset(seed=5)
    drawn = make_env(env_id, params=env.unwrapped.episode_params, **road)
    drawn.reset(seed=5)  # the same road and noise: the draw comes after them
    got, expected = env.unwrapped.reference_metrics(), drawn.unwrapped.reference_metrics()
    # (The dynamic tyre load ratio is left out: the core divides every row's tyre load by the
    # nominal vehicle's static load, randomised or not.)
    del got["rms_dynamic_tire_load_ratio"], expected["rms_dynamic_tire_load_ratio"]
    assert got == pytest.approx(expected, rel=1e-9)
    nominal = make_env(env_id, **road)
    nominal.reset(seed=5)
    assert got["a_w"] != pytest.approx(nominal.unwrapped.reference_metrics()["a_w"], rel=1e-3)
