"""The leaderboard's protocol: admissibility against the end-stop reference, the ranking rule,
the reference metrics that ``evaluate`` reports, and the figures (no training)."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from agents import leaderboard, ranking
from suspension_env import evaluation
from suspension_env.rollout import make_env

ENV_ID = "suspension/QuarterCar-v0"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def row(controller: str, a_w: float, contacts: float, ref_contacts: float = 5.0,
        env_id: str = ENV_ID, **metrics: float) -> dict:
    """A hand-made leaderboard row (every column) before ranking."""
    out = {"env_id": env_id, "controller": controller, "kind": "baseline", "suite": "test",
           "scenarios": 9, **{c: 0.5 for c in leaderboard.COLUMNS},
           "reference_a_w": 1.0, "reference_rms_stroke": 0.008,
           "reference_rms_dynamic_tire_load_ratio": 0.2}
    out.update(a_w=a_w, endstop_contacts=contacts, reference_endstop_contacts=ref_contacts,
               endstop_reference_contacts=ref_contacts, reference_name="the passive car",
               endstop_reference_name="the passive car", endstop_contacts_per_hour=contacts * 40,
               endstop_contacts_per_hour_low=0.0, endstop_contacts_per_hour_high=99.0,
               driving_h=0.025, seeds=1, seed_runs=[], iqm_a_w_ratio=a_w, iqm_a_w_ratio_low=a_w,
               iqm_a_w_ratio_high=a_w, seed_a_w=[a_w], seed_endstop_contacts=[contacts],
               seed_admissible=int(contacts <= ref_contacts), **metrics)
    return out


def test_admissible_rows_rank_first_by_a_w_and_contacts_up_to_the_reference_are_admissible():
    rows = [row("hits the stops", 0.30, 6), row("as many as the reference", 0.80, 5),
            row("clean", 0.90, 0), row("clean but harsh", 1.50, 0),
            row("hits them often", 0.50, 89)]
    before = [dict(r) for r in rows]
    ranked = leaderboard.rank_rows(rows)
    assert [r["controller"] for r in ranked] == [
        "as many as the reference", "clean", "clean but harsh", "hits the stops",
        "hits them often"]
    assert [r["rank"] for r in ranked] == [1, 2, 3, 4, 5]
    assert [r["admissible"] for r in ranked] == [True, True, True, False, False]
    assert rows == before  # a pure function: the input rows are not changed


def test_ties_and_envs_rank_independently_of_input_order():
    other = "suspension/FullCar-v0"
    rows = [row("b", 0.7, 2), row("a", 0.7, 2), row("fewer contacts", 0.7, 1),
            row("alone", 2.0, 0, ref_contacts=0, env_id=other),
            row("one contact, reference none", 0.1, 1, ref_contacts=0, env_id=other)]
    for order in (rows, rows[::-1]):
        ranked = leaderboard.rank_rows(order)
        by_env = {env: [(r["rank"], r["controller"]) for r in ranked if r["env_id"] == env]
                  for env in (ENV_ID, other)}
        assert by_env[ENV_ID] == [(1, "fewer contacts"), (2, "a"), (3, "b")]
        assert by_env[other] == [(1, "alone"), (2, "one contact, reference none")]


def test_evaluate_reports_the_reference_hardware_on_the_same_scenario():
    class HalfForce:
        def predict(self, observation, state=None, episode_start=None, deterministic=True):
            return np.full((len(observation), 1), 0.5, dtype=np.float32), state

    result = evaluation.evaluate(HalfForce(), ENV_ID, "smoke")
    (s,), (m,) = result.scenarios, result.per_scenario
    env = make_env(ENV_ID, road=s.road, speed_kmh=s.speed_kmh, duration_s=s.duration_s)
    env.reset(seed=s.seed)
    ref = env.unwrapped.reference_metrics()
    assert m["reference_endstop_contacts"] == ref["endstop_contacts"]
    for key in ("a_w", "rms_stroke", "rms_dynamic_tire_load_ratio"):
        assert m[f"reference_{key}"] == pytest.approx(ref[key], rel=1e-12)
        assert result.aggregate[f"reference_{key}"] == m[f"reference_{key}"]
    assert m["a_w"] != pytest.approx(ref["a_w"])  # a constant force is not the passive car
    assert m["reduction_a_w"] == pytest.approx(100 * (ref["a_w"] - m["a_w"]) / ref["a_w"])


def test_admissibility_uses_the_endstop_reference_not_the_comfort_one():
    """Macpherson-v0's case: the passive car (comfort reference) touches the stops less often
    than the CVD at its hardest (the end-stop reference); the bar is the latter."""
    r = {**row("between the two", 0.5, 4, ref_contacts=1), "endstop_reference_contacts": 6}
    assert leaderboard.is_admissible(r)
    assert not leaderboard.is_admissible({**r, "endstop_reference_contacts": 3})


def test_macpherson_endstop_reference_is_the_hardest_cvd_on_the_same_road():
    """``endstop_reference_contacts`` on Macpherson-v0 equals the env itself driven at the
    hardest CVD setting (action +1 in the damping mode) on the same seed, an independent run;
    the comfort reference (c_p) stays as before."""
    env_id = "suspension/Macpherson-v0"

    class Hardest:
        def predict(self, observation, state=None, episode_start=None, deterministic=True):
            return np.ones((len(observation), 1), dtype=np.float32), state

    scenario = evaluation.Scenario("D", 60.0, 7, 4.0)  # class D: the soft settings hit the stops
    suite = evaluation.Suite("probe", env_id, (scenario,))
    (m,) = evaluation.evaluate(Hardest(), env_id, suite).per_scenario
    assert m["endstop_reference_contacts"] == m["endstop_contacts"]
    env = make_env(env_id, road="D", speed_kmh=60.0, duration_s=4.0)
    env.reset(seed=7)
    assert m["reference_a_w"] == pytest.approx(env.unwrapped.reference_metrics()["a_w"],
                                               rel=1e-12)
    assert env.unwrapped.endstop_reference_metrics()["a_w"] == pytest.approx(m["a_w"],
                                                                              rel=1e-12)
    assert env.unwrapped.reference_names["endstop"].startswith("the CVD held at its hardest")
    other = make_env(ENV_ID)
    assert other.unwrapped.reference_names["endstop"] == other.unwrapped.reference_names[
        "comfort"]


def test_contact_rate_counts_the_suites_driving_hours():
    scenarios = [evaluation.Scenario("C", 60.0, i, 10.0) for i in range(36)]  # 6 min
    zero = dict.fromkeys(evaluation.METRIC_UNITS, 0.0)
    result = evaluation.EvaluationResult(ENV_ID, "test", scenarios,
                                         [{**zero, "endstop_contacts": 3.0}] + [zero] * 35)
    rate = leaderboard.contact_rate(result)
    assert rate["driving_h"] == pytest.approx(0.1)
    assert rate["endstop_contacts_per_hour"] == pytest.approx(30.0)
    assert rate["endstop_contacts_per_hour_low"] < 30.0 < rate["endstop_contacts_per_hour_high"]


def test_suite_aggregate_sums_reference_contacts_and_averages_the_rest():
    keys = list(evaluation.METRIC_UNITS)
    result = evaluation.EvaluationResult(ENV_ID, "test", [], [
        {**dict.fromkeys(keys, 1.0), "reference_endstop_contacts": 2.0, "reference_a_w": 1.0},
        {**dict.fromkeys(keys, 1.0), "reference_endstop_contacts": 3.0, "reference_a_w": 2.0}])
    assert result.aggregate["reference_endstop_contacts"] == 5.0
    assert result.aggregate["reference_a_w"] == 1.5


def test_write_reports_tables_and_figures_with_admissibility(tmp_path):
    ranked = leaderboard.rank_rows([row("cheat", 0.3, 7), row("fair", 0.9, 3)])
    written = leaderboard.write(ranked, tmp_path)
    names = {p.name for p in written}
    assert {"leaderboard.md", "leaderboard.json", "leaderboard.csv", "QuarterCar_v0_a_w.png",
            "QuarterCar_v0_tradeoff.png"} <= names
    for name in ("QuarterCar_v0_a_w.png", "QuarterCar_v0_tradeoff.png"):
        data = (tmp_path / name).read_bytes()
        assert data.startswith(PNG_SIGNATURE) and len(data) > 10_000
    text = (tmp_path / "leaderboard.md").read_text(encoding="utf-8")
    assert "| QuarterCar-v0 | 1 | fair | baseline | 0.900 |" in text
    assert "| 3 (ref 5) | 120 [0, 99] | yes |" in text
    assert "| 7 (ref 5) | 280 [0, 99] | no |" in text
    with open(tmp_path / "leaderboard.csv", newline="") as f:
        table = list(csv.DictReader(f))
    assert [(r["controller"], r["admissible"], r["reference_endstop_contacts"]) for r in table] \
        == [("fair", "True", "5.0"), ("cheat", "False", "5.0")]
    rows = json.loads((tmp_path / "leaderboard.json").read_text())
    assert [r["admissible"] for r in rows] == [True, False]


def test_psd_uses_the_records_own_rate():
    duration_s, fs = 10.0, 1000.0
    t = np.arange(int(duration_s * fs)) / fs
    f, psd = leaderboard.acceleration_psd(np.sin(2 * np.pi * 7.0 * t), duration_s)
    assert f[-1] == pytest.approx(fs / 2)
    assert f[np.argmax(psd)] == pytest.approx(7.0, abs=0.5)
    assert np.trapezoid(psd, f) == pytest.approx(0.5, rel=0.05)  # Parseval: sin² averages 1/2


def test_acceleration_figure_writes_a_png_when_a_record_lies_on_the_reference(tmp_path):
    t = np.arange(4000) / 1000.0
    acc = np.sin(2 * np.pi * 1.5 * t) + 0.1 * np.sin(2 * np.pi * 40 * t)
    path = leaderboard.acceleration_figure({"passive": acc, "reference": acc}, 4.0, "a title",
                                           tmp_path / "acc.png")
    data = path.read_bytes()
    assert data.startswith(PNG_SIGNATURE) and len(data) > 10_000


def test_best_of_picks_the_best_admissible_of_each_kind_per_env():
    other = "suspension/FullCar-v0"

    def scenarios(r: dict, a_w: list[float], contacts: list[int], bar: list[int]) -> dict:
        """``r`` with its three scenarios' figures (the totals of ``row``'s)."""
        return {**r, "per_scenario": {"a_w": a_w, "endstop_contacts": contacts,
                                      "endstop_reference_contacts": bar}}

    bar = [2, 2, 1]
    ranked = leaderboard.rank_rows([
        row("cheat", 0.3, 7), scenarios(row("fair", 0.9, 3), [0.6, 0.9, 1.2], [1, 1, 1], bar),
        row("harsh", 1.2, 0),
        # better on two scenarios of three, worse on the third: resamples disagree
        {**scenarios(row("PPO", 0.8, 1), [0.4, 0.6, 1.4], [0, 1, 0], bar), "kind": "agent"},
        {**row("SAC", 0.1, 9), "kind": "agent"},
        row("lone", 0.5, 0, env_id=other), {**row("PPO", 0.2, 8, env_id=other), "kind": "agent"}])
    lines = leaderboard.best_of_markdown(ranked).splitlines()
    agent, classical = (next(r for r in ranked if r["controller"] == name)
                        for name in ("PPO", "fair"))
    share = ranking.verdict_stability(agent, classical)
    assert 0.5 < share < 0.95
    assert lines[2] == (f"| QuarterCar-v0 | fair | 0.900 | PPO | 0.800 | yes | "
                        f"no ({100 * share:.0f} %) |")
    assert lines[3] == "| FullCar-v0 | lone | 0.500 | — | — | — | — |"  # the agent hits the stops
    assert len(lines) == 4
