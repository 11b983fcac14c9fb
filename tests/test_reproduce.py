"""``suspension-bench reproduce --quick`` runs end to end and writes every key of the issue."""

from __future__ import annotations

import json
import math

import pytest

from agents import cli
from baselines import reproduce

EXPECTED = [
    *(f"seed000/{t}/{s}" for t in ("table3", "tableA1", "tableA2")
      for s in ("rear_deflection", "rear_relative_velocity", "cabin_vertical_velocity",
                "cabin_vertical_acceleration")),
    *(f"seed000/{t}/{i}/{c}" for t in ("table4", "table5", "table6") for i in ("peak", "rms")
      for c in ("passive", "semi_active", "reduction", "constant_c_min", "constant_c_mid")),
    *(f"seed000/{t}/rms/skyhook_state" for t in ("table4", "table5", "table6")),
    *(f"seed000/{f}/{m}" for f in ("fig14/peak_reduction", "fig15/rms_reduction")
      for m in ("min", "max")),
    *(f"seed001/{p}{s}/{c}" for p in ("rms", "rms_unpaved") for s in ("", "_DE")
      for c in ("passive", "skyhook", "adaptive_lqg")),
    *(f"seed001/ratio_to_passive{s}/{c}" for s in ("", "_DE")
      for c in ("skyhook", "adaptive_lqg")),
    *(f"seed002/table3/{k}" for k in ("K_q", "K_SOF1", "K_SOF2", "K_SOF3", "K_SOF5", "K_SOF6")),
    *(f"seed002/{t}/{r}/{c}" for t in ("table4", "table5")
      for r in ("passive", "LQRq", "LQSOFq1", "LQSOFq2", "LQSOFq3", "LQSOFfq6")
      for c in ("acc", "pitch_deg", "stroke", "tire_defl", "force")),
]


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduction")
    cli.main(["reproduce", "--quick", "--out", str(out), "--json", str(out / "flat.json")])
    return out, json.loads((out / "flat.json").read_text())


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
    assert "seed000/table4/rms/semi_active" in text and "99.26 %" in text  # NOTES
    assert (out / "seed000_reduction_vs_speed.png").stat().st_size > 1000
    assert (out / "seed001_rms.png").stat().st_size > 1000
    assert json.loads((out / "reproduction.json").read_text()) == data


def test_published_values_are_the_papers(report):
    _, data = report
    assert data["seed000/table4/rms/semi_active"]["published"] == 0.68  # seed 000 Table 4
    assert data["seed001/rms/adaptive_lqg"]["published"] == 4.49  # seed 001 Sect. 5
    assert data["seed002/table3/K_SOF3"]["published"] == [31336.0, 2991.7]  # seed 002 Table 3


def test_what_the_reproduction_establishes(report):
    """The acceptance facts the report shows: SOF3 within 5 %, LQG ≥ 35 % below rubber."""
    _, data = report
    published, ours = (data["seed002/table3/K_SOF3"][k] for k in ("published", "ours"))
    assert all(abs(o / p - 1) < 0.05 for o, p in zip(ours, published, strict=True))
    for table in ("table4", "table5", "table6"):
        assert data[f"seed000/{table}/rms/reduction"]["ours"] >= 35.0


def test_unknown_sections_are_rejected():
    with pytest.raises(ValueError, match="unknown sections"):
        reproduce.reproduce(["seed003/everything"])
