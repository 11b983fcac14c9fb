"""``python -m suspension_env.benchmark``: a quick run's JSON and table (no timing assertions)."""

from __future__ import annotations

import contextlib
import io
import json
import math

import pytest

from suspension_env import benchmark

ENV_ID = "suspension/QuarterCar-v0"


def _numbers(data):
    if isinstance(data, dict):
        for value in data.values():
            yield from _numbers(value)
    elif isinstance(data, list):
        for value in data:
            yield from _numbers(value)
    elif isinstance(data, int | float) and not isinstance(data, bool):
        yield data


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    path = tmp_path_factory.mktemp("benchmark") / "figures.json"
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert benchmark.main(["--quick", "--envs", ENV_ID, "--json", str(path)]) == 0
    return json.loads(path.read_text(encoding="utf-8")), out.getvalue(), path


def test_json_has_positive_finite_figures(quick_run):
    data, _, path = quick_run
    assert data["quick"] is True
    assert set(data["envs"]) == {ENV_ID}
    assert data["cartpole"]["steps_per_s"] > 0
    r = data["envs"][ENV_ID]
    figures = [
        data["cartpole"]["steps_per_s"],
        r["single_default"]["steps_per_s"],
        r["single_one_substep"]["steps_per_s"],
        r["vector"]["env_steps_per_s"],
        r["vector"]["physics_rows_per_s"],
        r["bare_update"]["rows_per_s"],
        r["ratio_step_time_default_vs_cartpole"],
        r["ratio_step_time_one_substep_vs_cartpole"],
        r["fraction_of_bare_update"],
        r["reset_ms_single"],
        r["reset_ms_per_vector_row"],
        r["vector_memory_mb"],
    ]
    assert all(math.isfinite(f) and f > 0 for f in figures)
    assert all(math.isfinite(x) for x in _numbers(data))
    assert r["single_default"]["substeps"] == 10
    assert r["single_one_substep"]["substeps"] == 1
    assert r["vector"]["substeps"] == 10
    assert r["vector"]["num_envs"] == benchmark.NUM_ENVS == 1024
    assert r["bare_update"]["kind"] == "matmul"
    assert r["bare_update"]["n"] == 4 and r["bare_update"]["columns"] == 6
    # Each verdict follows from the run's own figures and the documented targets (written out
    # here, not read from the module): a timing cannot be pinned, its verdict can be checked.
    cp = data["cartpole"]["steps_per_s"]
    assert r["ratio_step_time_default_vs_cartpole"] == cp / r["single_default"]["steps_per_s"]
    assert r["fraction_of_bare_update"] == (r["vector"]["physics_rows_per_s"]
                                            / r["bare_update"]["rows_per_s"])
    assert r["pass"] == {
        "T1": r["ratio_step_time_default_vs_cartpole"] <= 3.0,
        "T2": r["ratio_step_time_one_substep_vs_cartpole"] <= 2.0,
        "T3": r["fraction_of_bare_update"] >= 0.30,
        "T4": max(r["reset_ms_single"], r["reset_ms_per_vector_row"]) <= 1.0,
        "T5": r["vector_memory_mb"] <= 100.0}
    assert set(data["targets"]) == {"T1", "T2", "T3", "T4", "T5", "T6"}
    assert r["max_ratios"] == {"T1": 3.0, "T2": 2.0}  # a one-actuator env
    up = data["start_up"]
    assert 0 < up["import_s"] and 0 < up["warm_up_cached_s"]
    assert up["pass"] == {"T6": up["import_s"] <= 1.0}
    # A cold cache compiles the kernel: seconds, against a cached start-up's fraction of that.
    assert up["warm_up_cold_s"] > up["warm_up_cached_s"]
    assert data["blas_threads"] == 1
    # The vector env holds at least its road input, (N, T·S) floats: a lower bound (MB).
    assert r["vector_memory_mb"] > benchmark.NUM_ENVS * 1000 * 10 * 8 / 2**20
    # Written atomically: no temporary file left beside it.
    assert [p.name for p in path.parent.iterdir()] == [path.name]


def test_table_mentions_every_target(quick_run):
    _, out, _ = quick_run
    assert ENV_ID in out
    assert "CartPole-v1" in out
    for target in benchmark.TARGETS:
        assert target in out
    assert "(≤ 3)" in out and "(≤ 2)" in out and "(≥ 30%)" in out
    row = next(line for line in out.splitlines() if line.startswith(f"| {ENV_ID} "))
    assert row.count("PASS") + row.count("MISS") == 5
    assert "Verdict:" in out
    for key in ("T1", "T2", "T3", "T4", "T5", "T6"):
        assert any(line.startswith(f"- {key}:") for line in out.split("Verdict:")[1].splitlines())


def test_unknown_env_is_rejected(capsys):
    with pytest.raises(SystemExit):
        benchmark.main(["--quick", "--envs", "CartPole-v1"])
    assert "invalid choice" in capsys.readouterr().err


def test_each_env_declares_the_issue_targets_in_its_definition():
    """Targets 1 and 2 per env class (the compiled-kernel issue's figures), read from each
    env's plant definition, so a new env brings its own (no id-keyed table to extend)."""
    expected = {"suspension/TractorCabin-v0": (3.0, 2.0), "suspension/QuarterCar-v0": (3.0, 2.0),
                "suspension/QuarterCarSemiActive-v0": (3.0, 2.0),
                "suspension/FullCar-v0": (5.0, 4.0), "suspension/FullCarSemiActive-v0": (5.0, 4.0),
                "suspension/Macpherson-v0": (10.0, 4.0)}
    assert {e: benchmark.max_ratios(e) for e in expected} == expected
