"""Shifted suites and the agent-over-best-classical ratio of ``suspension-bench generalisation``."""

from __future__ import annotations

import itertools
import json

import numpy as np
import pytest

from agents import cli, generalisation, leaderboard, ranking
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
    # with how often the suite's own scenarios give that verdict
    classical = next(r for r in baselines if r["controller"] == best["best_classical"])
    assert best["verdict_stability"] == ranking.verdict_stability(best, classical)
    assert len(best["per_scenario"]["a_w"]) == best["scenarios"]
    assert np.mean(best["per_scenario"]["a_w"]) == pytest.approx(best["a_w"])
    assert "the suite decides it" in text.split("## Every agent")[0]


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


def _rows(agent, classical):
    """An agent and a classical row with per-scenario (a_w, contacts, reference contacts)."""
    out = []
    for kind, data in (("agent", agent), ("baseline", classical)):
        a_w, contacts, reference = (list(map(float, x)) for x in zip(*data, strict=True))
        out.append({"kind": kind, "a_w": float(np.mean(a_w)),
                    "endstop_contacts": sum(contacts), "endstop_reference_contacts": sum(reference),
                    "admissible": sum(contacts) <= sum(reference),
                    "per_scenario": {"a_w": a_w, "endstop_contacts": contacts,
                                     "endstop_reference_contacts": reference}})
    return out


def _exact_share(agent, classical):
    """The same share by enumerating every one of the n^n equally likely draws."""
    n = len(agent)
    a, c = _rows(agent, classical)
    target = generalisation.verdict({**a, "best_classical_admissible": c["admissible"],
                                     "a_w_over_best_classical": a["a_w"] / c["a_w"]})
    same = 0
    for draw in itertools.product(range(n), repeat=n):
        ra, rc = _rows([agent[i] for i in draw], [classical[i] for i in draw])
        same += generalisation.verdict({**ra, "best_classical_admissible": rc["admissible"],
                                        "a_w_over_best_classical": ra["a_w"] / rc["a_w"]}
                                       ) == target
    return same / n ** n


def test_the_verdicts_stability_is_the_share_of_scenario_resamples_that_give_it():
    # two scenarios: a tie on the whole suite ("no worse"), lost when scenario 1 is drawn twice
    agent, classical = [(1.0, 0, 0), (3.0, 0, 0)], [(2.0, 0, 0), (2.0, 0, 0)]
    assert ranking.verdict_stability(*_rows(agent, classical)) == pytest.approx(
        0.75, abs=0.03)
    # admissible at the bar: inadmissible whenever scenario 0 (a contact, none for the
    # reference) is drawn twice
    agent, classical = [(1.0, 1, 0), (1.0, 0, 1)], [(2.0, 0, 0), (2.0, 0, 1)]
    assert ranking.verdict_stability(*_rows(agent, classical)) == pytest.approx(
        0.75, abs=0.03)
    # better on every scenario, no contact: every resample agrees
    agent, classical = [(1.0, 0, 0), (1.5, 0, 2)], [(2.0, 0, 0), (2.5, 1, 2)]
    assert ranking.verdict_stability(*_rows(agent, classical)) == 1.0
    # against the exact distribution of the draws, on seeded random scenarios
    rng = np.random.default_rng(3)
    for _ in range(3):
        agent = [(rng.uniform(0.5, 1.5), rng.integers(0, 3), rng.integers(0, 3))
                 for _ in range(5)]
        classical = [(rng.uniform(0.5, 1.5), rng.integers(0, 3), r) for *_, r in agent]
        exact = _exact_share(agent, classical)
        share = ranking.verdict_stability(*_rows(agent, classical))
        assert share == pytest.approx(exact, abs=4 * np.sqrt(exact * (1 - exact) / 5000) + 1e-9)
    with pytest.raises(ValueError, match="per_scenario metrics of the same scenarios"):
        ranking.verdict_stability(*_rows([(1.0, 0, 0)], [(1.0, 0, 0), (1.0, 0, 0)]))
