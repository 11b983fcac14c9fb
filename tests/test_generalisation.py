"""Shifted suites and the agent-over-best-classical ratio of ``suspension-bench generalisation``."""

from __future__ import annotations

import json

import pytest

from agents import cli, generalisation, leaderboard
from suspension_env import evaluation

ENV_ID = "suspension/QuarterCarSemiActive-v0"


def test_each_shift_changes_one_thing_of_the_suite():
    test = evaluation.get_suite(ENV_ID, "test")
    nominal, kwargs = generalisation.shifted(ENV_ID, "test", "nominal")
    assert nominal == test and kwargs == {}
    fast, kwargs = generalisation.shifted(ENV_ID, "test", "unseen_speed")
    assert kwargs == {} and {s.speed_kmh for s in fast.scenarios} == {120.0}
    assert [(s.road, s.seed) for s in fast.scenarios] == [(s.road, s.seed) for s in test.scenarios]
    rough, _ = generalisation.shifted(ENV_ID, "test", "rougher_road")
    assert [s.road for s in rough.scenarios] == [
        {"A": "B", "B": "C", "C": "D", "D": "E"}.get(s.road, s.road) for s in test.scenarios]
    assert generalisation.shifted(ENV_ID, "test", "double_sensor_noise")[1] == {
        "sensor_noise": 2.0}
    assert generalisation.shifted(ENV_ID, "test", "parameters_10pct")[1] == {
        "randomize": {"mass": 0.1, "stiffness": 0.1, "damping": 0.1}}
    # Sohn et al. 2004's paved → unpaved run moves to classes one rougher than the env's D/E.
    strut = generalisation.shifted("suspension/Macpherson-v0", "test", "rougher_road")[1]
    assert strut == {"paved_unpaved_classes": ("E", "F")}
    with pytest.raises(ValueError, match="shift must be one of"):
        generalisation.shifted(ENV_ID, "test", "rain")


def test_the_ratio_is_the_agent_over_the_best_ranked_baseline_of_the_same_shift(tmp_path):
    cli.main(["generalisation", "--env", ENV_ID, "--suite", "smoke", "--shifts",
              "double_sensor_noise", "--controllers", "skyhook", "constant",
              "--out", str(tmp_path)])
    rows = json.loads((tmp_path / "generalisation.json").read_text())
    assert {r["shift"] for r in rows} == {"double_sensor_noise"}
    baselines = [r for r in rows if r["kind"] == "baseline"]
    assert {r["controller"] for r in baselines} == {"skyhook", "constant"}
    best = leaderboard.rank_rows(baselines)[0]
    # Each figure is the plain evaluation of that controller under the shift.
    suite, extra = generalisation.shifted(ENV_ID, "smoke", "double_sensor_noise")
    [entry] = [e for e in leaderboard.baseline_entries(ENV_ID, ["skyhook"])]
    alone = evaluation.evaluate(None, ENV_ID, suite, make_policy=entry.make_policy,
                                env_kwargs={**entry.env_kwargs, **extra}).aggregate
    skyhook = next(r for r in rows if r["controller"] == "skyhook")
    assert skyhook["a_w"] == alone["a_w"]
    for r in rows:
        assert r["best_classical"] == best["controller"]
        assert r["a_w_over_best_classical"] == pytest.approx(r["a_w"] / best["a_w"])
    agents = [r for r in rows if r["kind"] == "agent"]
    # The shipped PPO, SAC and residual PPO on skyhook, each its seed best on validation
    # (agents/trained/), and each with its tuned end-stop guard (agents/guarded.py)
    assert sorted(r["controller"].split()[0] for r in agents) == [
        "PPO", "PPO+guard", "SAC", "SAC+guard", "skyhook+PPO", "skyhook+PPO+guard"]
    text = (tmp_path / "generalisation.md").read_text()
    assert all(r["controller"] in text for r in agents)
