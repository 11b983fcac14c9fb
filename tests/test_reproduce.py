"""``suspension-bench reproduce --quick`` runs end to end and writes every key of the
issue; Jeong et al. 2022's random-road rows meet the issue's acceptance targets on the frozen
test suite."""

from __future__ import annotations

import json
import math

import gymnasium as gym
import pytest
from conftest import sohn2004_run_env

from baselines import reproduce
from baselines.lq_controllers import LQRfq, LQRq

EXPECTED = [
    *(f"ahn2023/{t}/{s}" for t in ("table3", "tableA1", "tableA2")
      for s in ("rear_deflection", "rear_relative_velocity", "cabin_vertical_velocity",
                "cabin_vertical_acceleration")),
    *(f"ahn2023/{t}/{i}/{c}" for t in ("table4", "table5", "table6") for i in ("peak", "rms")
      for c in ("passive", "semi_active", "reduction", "constant_c_min", "constant_c_mid")),
    *(f"ahn2023/{t}/rms/skyhook_state" for t in ("table4", "table5", "table6")),
    *(f"ahn2023/{f}/{m}" for f in ("fig14/peak_reduction", "fig15/rms_reduction")
      for m in ("min", "max")),
    *(f"sohn2004/{p}{s}/{c}" for p in ("rms", "rms_unpaved") for s in ("", "_EF")
      for c in ("passive", "skyhook", "adaptive_lqg")),
    *(f"sohn2004/ratio_to_passive{s}/{c}" for s in ("", "_EF")
      for c in ("skyhook", "adaptive_lqg")),
    *(f"jeong2022/table3/{k}" for k in ("K_q", "K_SOF1", "K_SOF2", "K_SOF3", "K_SOF5", "K_SOF6")),
    *(f"jeong2022/{t}/{r}/{c}{dt}" for t in ("table4", "table5")
      for r in ("passive", "LQRq", "LQSOFq1", "LQSOFq2", "LQSOFq3", "LQSOFfq6")
      for c in ("acc", "pitch_deg", "stroke", "tire_defl", "force") for dt in ("", "/1ms")),
    *(f"jeong2022/suite_a_w/{e}/{r}{dt}" for e, c in (("QuarterCar-v0", "LQRq"),
                                                    ("FullCar-v0", "LQRfq"))
      for r in ("passive", c, f"{c}/reduction") for dt in ("", "/1ms")),
]


@pytest.fixture(scope="module")
def report(reproduce_quick_report):
    """The session's ``reproduce --quick`` (conftest.py; its figures are pinned in
    tests/data/reproduce_quick.json): the output folder and the flat JSON."""
    out, data, printed = reproduce_quick_report
    # The closing message lists every file the command wrote.
    listed = {line.strip() for line in printed.split("wrote:")[1].splitlines()}
    assert {str(p) for p in out.iterdir()} == listed - {""}
    return out, data


def test_every_listed_key_is_written_with_finite_ours(report):
    _, data = report
    missing = [k for k in EXPECTED if k not in data]
    assert not missing
    for key, value in data.items():
        ours = value["ours"]
        assert all(math.isfinite(v) for v in (ours if isinstance(ours, list) else [ours])), key


def test_markdown_and_figures_are_written(report):
    out, data = report
    text = (out / "reproduction.md").read_text()
    assert "ahn2023/table4/rms/semi_active" in text and "99.26 %" in text  # NOTES
    assert (out / "ahn2023_reduction_vs_speed.png").stat().st_size > 1000
    assert (out / "sohn2004_rms.png").stat().st_size > 1000
    assert json.loads((out / "reproduction.json").read_text()) == data


def test_published_values_are_the_papers(report):
    _, data = report
    assert data["ahn2023/table4/rms/semi_active"]["published"] == 0.68  # Ahn et al. 2023 Table 4
    assert data["sohn2004/rms/adaptive_lqg"]["published"] == 4.49  # Sohn et al. 2004 Sect. 5
    assert data["jeong2022/table3/K_SOF3"]["published"] == [31336.0, 2991.7]  # Table 3


def test_what_the_reproduction_establishes(report):
    """The acceptance facts the report shows: SOF3 within 5 %, LQG ≥ 35 % below rubber."""
    _, data = report
    published, ours = (data["jeong2022/table3/K_SOF3"][k] for k in ("published", "ours"))
    assert all(abs(o / p - 1) < 0.05 for o, p in zip(ours, published, strict=True))
    for table in ("table4", "table5", "table6"):
        assert data[f"ahn2023/{table}/rms/reduction"]["ours"] >= 35.0


def test_sohn2004_headline_is_the_env_default_on_which_passive_stays_off_the_end_stops(
        sohn2004_reference_de):
    """Sohn et al. 2004 gives neither the run's classes nor a strut travel: the headline (and the
    Macpherson env's default) is D/E, on which the passive damper stays within its ±0.09 m
    travel but for a few contacts (measured 3 on the report seed); E/F, nearer the published
    passive RMS, puts it on the end-stops dozens of times (37). Other envs keep E/F."""
    assert reproduce.RUN_CLASSES[""] == ("D", "E") and reproduce.RUN_CLASSES["_EF"] == ("E", "F")
    default = gym.make("suspension/Macpherson-v0").unwrapped.config.paved_unpaved_classes
    assert default == ("D", "E")
    assert gym.make("suspension/TractorCabin-v0").unwrapped.config.paved_unpaved_classes == (
        "E", "F")
    # D/E: the session's shared reference episode (conftest.py), the same env, seed and call.
    contacts = {("D", "E"): sohn2004_reference_de["metrics"]["endstop_contacts"]}
    env = sohn2004_run_env(("E", "F"))
    env.reset(seed=reproduce.REPORT_SEED)
    contacts[("E", "F")] = env.unwrapped.reference_metrics()["endstop_contacts"]
    assert contacts[("D", "E")] <= 6 and contacts[("E", "F")] >= 30, contacts


def test_unknown_sections_are_rejected():
    with pytest.raises(ValueError, match="unknown sections"):
        reproduce.reproduce(["seed003/everything"])


# ------------------------------------------------------- Jeong et al. 2022 on the frozen test suite
# The issue's acceptance targets, on the physics-rate record: the reduction of Jeong et al. 2022's
# LQR against the passive car at the env's 10 ms and at 1 ms (the paper's ideal actuator). The
# figures themselves (passive a_w, each reduction) are pinned by the test-suite leaderboard
# (tests/data/leaderboard_test.json) and the full reproduction's suite_a_w rows; these tests
# hold the targets. Slow (the 45-scenario test suites, at 1 ms ten times the control steps):
# .ci/run runs them.
@pytest.fixture(scope="module")
def quarter_car_suite():
    return reproduce.suite_ride("suspension/QuarterCar-v0", LQRq, "test")


@pytest.mark.slow
def test_lqr_reduces_a_w_on_the_test_suite_at_10_ms(quarter_car_suite):
    assert quarter_car_suite["reduction_a_w"] >= 20.0
    assert quarter_car_suite["endstop_contacts"] == 0
    full = reproduce.suite_ride("suspension/FullCar-v0", LQRfq, "test")
    assert full["reduction_a_w"] >= 30.0
    assert full["endstop_contacts"] == 0


@pytest.mark.slow
def test_lqr_reduces_a_w_by_half_with_an_ideal_1_ms_actuator(quarter_car_suite):
    one_ms = reproduce.suite_ride("suspension/QuarterCar-v0", LQRq, "test",
                                  **reproduce.CONTROL_PERIODS["/1ms"])
    assert one_ms["reduction_a_w"] >= 50.0
    # The passive car's record is the physics-rate one, whatever the control period.
    assert one_ms["reference_a_w"] == pytest.approx(quarter_car_suite["reference_a_w"], rel=1e-9)
