"""Shifted suites and the agent-over-best-classical ratio of ``suspension-bench generalisation``."""

from __future__ import annotations

import json

import pytest

from agents import cli, generalisation, leaderboard
from suspension_env import evaluation, shifts

ENV_ID = "suspension/QuarterCarSemiActive-v0"


def test_each_shift_changes_one_thing_of_the_suite():
    test = evaluation.get_suite(ENV_ID, "test")
    nominal, kwargs = shifts.shifted(ENV_ID, "test", "nominal")
    assert nominal == test and kwargs == {}
    fast, kwargs = shifts.shifted(ENV_ID, "test", "unseen_speed")
    assert kwargs == {} and {s.speed_kmh for s in fast.scenarios} == {120.0}
    assert [(s.road, s.seed) for s in fast.scenarios] == [(s.road, s.seed) for s in test.scenarios]
    rough, _ = shifts.shifted(ENV_ID, "test", "rougher_road")
    assert [s.road for s in rough.scenarios] == [
        {"A": "B", "B": "C", "C": "D", "D": "E"}.get(s.road, s.road) for s in test.scenarios]
    assert shifts.shifted(ENV_ID, "test", "double_sensor_noise")[1] == {
        "sensor_noise": 2.0}
    assert shifts.shifted(ENV_ID, "test", "parameters_10pct")[1] == {
        "randomize": {"mass": 0.1, "stiffness": 0.1, "damping": 0.1}}
    # Sohn et al. 2004's paved → unpaved run moves to classes one rougher than the env's D/E.
    strut = shifts.shifted("suspension/Macpherson-v0", "test", "rougher_road")[1]
    assert strut == {"paved_unpaved_classes": ("E", "F")}
    with pytest.raises(ValueError, match="shift must be one of"):
        shifts.shifted(ENV_ID, "test", "rain")
    assert generalisation.shifted is shifts.shifted  # the report runs these very shifts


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
    # and the guard tuned on the validation suite one road class rougher
    assert sorted(r["controller"].split()[0] for r in agents) == [
        "PPO", "PPO+guard", "PPO+guard-rough", "SAC", "SAC+guard", "SAC+guard-rough",
        "skyhook+PPO", "skyhook+PPO+guard", "skyhook+PPO+guard-rough"]
    text = (tmp_path / "generalisation.md").read_text()
    assert all(r["controller"] in text for r in agents)
    # the summary: the first-ranked agent of the shift, with its verdict
    [best] = generalisation.best_agents(rows)
    assert best == leaderboard.rank_rows(agents)[0]
    assert f"| {best['controller']} |" in text.split("## Every agent")[0]
    assert generalisation.verdict(best) in text.split("## Every agent")[0]


def test_the_verdict_follows_the_leaderboard_rule():
    def row(admissible, ratio, classical_admissible=True):
        return {"admissible": admissible, "a_w_over_best_classical": ratio,
                "best_classical_admissible": classical_admissible}

    assert generalisation.verdict(row(True, 0.99)) == "no worse"
    assert generalisation.verdict(row(True, 1.0)) == "no worse"
    assert generalisation.verdict(row(True, 1.01)) == "worse"
    assert generalisation.verdict(row(False, 0.5)) == "inadmissible"
    assert generalisation.verdict(row(True, 1.5, classical_admissible=False)) == "no worse"
    assert generalisation.verdict(row(False, 0.9, classical_admissible=False)) == "no worse"
    assert generalisation.verdict(row(False, 1.1, classical_admissible=False)) == "worse"
