"""``suspension-bench leaderboard`` on the smoke suite: files, columns, rows, a user's policy."""

from __future__ import annotations

import csv
import json
import re

import numpy as np
import pytest

from agents import cli, leaderboard
from suspension_env.results_io import write_folder_atomic, write_text_atomic


class HalfForce:
    """A user's policy entering the leaderboard: half the force limit against the stroke rate."""

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.atleast_2d(observation)
        stroke_rate = obs[:, 2:3]  # QuarterCar-v0 sensors: [acc, stroke, stroke rate, prev]
        action = np.clip(-stroke_rate, -0.5, 0.5).astype(np.float32)
        return (action if np.ndim(observation) == 2 else action[0]), state


half_force = HalfForce()


def test_leaderboard_writes_every_file_column_and_row(tmp_path):
    env_id = "suspension/QuarterCar-v0"
    cli.main(["leaderboard", "--env", env_id, "--suite", "smoke", "--out", str(tmp_path),
              "--controller", "test_leaderboard:half_force"])
    rows = json.loads((tmp_path / "leaderboard.json").read_text())
    kinds = {r["controller"]: r["kind"] for r in rows}
    # Jeong et al. 2022's quarter-car designs, the best one end-stop guarded (tuned on the
    # validation suite and on its copy one road class rougher), and the passive car (the docs'
    # leaderboard), written out rather than asked of the code under test; LQRq needs the full
    # state.
    baselines_expected = {"passive", "LQRq (state)", "LQSOFq1", "LQSOFq2", "LQSOFq3",
                          "LQSOFq2+guard", "LQSOFq2+guard-rough"}
    assert {n for n, k in kinds.items() if k == "baseline"} == baselines_expected
    # One row per shipped agent (PPO, SAC, the residual PPO on the passive car), the seed of
    # three best on validation, and one with each tuned end-stop guard (guard.yml,
    # guard-rough.yml beside the runs: agents/guarded.py).
    agents = sorted(n for n, k in kinds.items() if k == "agent")
    assert [n.split()[0] for n in agents] == [
        "PPO", "PPO+guard", "PPO+guard-rough", "SAC", "SAC+guard", "SAC+guard-rough",
        "passive+PPO", "passive+PPO+guard", "passive+PPO+guard-rough"]
    assert all(re.fullmatch(r"(PPO|SAC|passive\+PPO)(\+guard(-rough)?)? \(seed[012] of 3\)", n)
               for n in agents), agents
    assert kinds["test_leaderboard:half_force"] == "user" and len(kinds) == len(rows) == 17
    for r in rows:
        assert r["suite"] == "smoke" and r["scenarios"] == 1
        assert all(np.isfinite(r[c]) for c in leaderboard.COLUMNS)
    assert [r["rank"] for r in rows] == list(range(1, len(rows) + 1))
    a_w = [r["a_w"] for r in rows if r["endstop_contacts"] == 0]
    assert a_w == sorted(a_w)
    with open(tmp_path / "leaderboard.csv", newline="") as f:
        table = list(csv.DictReader(f))
    assert len(table) == len(rows) and set(leaderboard.COLUMNS) <= set(table[0])
    text = (tmp_path / "leaderboard.md").read_text()
    assert "suite `smoke`, 1 scenarios" in text and "test_leaderboard:half_force" in text
    assert (tmp_path / "QuarterCar_v0_a_w.png").stat().st_size > 1000
    assert (tmp_path / "QuarterCar_v0_acc.png").stat().st_size > 1000


SEMI_ACTIVE_IDS = ("suspension/TractorCabin-v0", "suspension/Macpherson-v0",
                   "suspension/QuarterCarSemiActive-v0", "suspension/FullCarSemiActive-v0")


def test_semi_active_rows_never_inject_power_whatever_they_command(smoke_leaderboard,
                                                                    shipped_agents_smoke):
    """The physics check (device power f · v_rel ≤ 0 on every recorded step) holds for every
    controller, including force-mode ones whose active commands the device replaces (the
    session's smoke leaderboard and shipped agents, conftest.py)."""
    rows = [r for r in smoke_leaderboard if r["env_id"] in SEMI_ACTIVE_IDS]
    assert {r["env_id"] for r in rows} == set(SEMI_ACTIVE_IDS)
    agents = {k: m for k, m in shipped_agents_smoke.items()
              if f"suspension/{k.split('/')[1]}" in SEMI_ACTIVE_IDS}
    # PPO, SAC and residual PPO, three seeds each, Macpherson-v0's second residual PPO (on the
    # on-off skyhook) and the shielded residual PPO of the tractor and FullCarSemiActive-v0
    assert len(agents) == 3 * 3 * len(SEMI_ACTIVE_IDS) + 3 + 2 * 3
    assert all(m["passivity_violations"] == 0 for m in [*rows, *agents.values()])
    by_name = {r["controller"]: r for r in rows if r["env_id"] == "suspension/TractorCabin-v0"}
    assert by_name["lqr (state)"]["infeasible_commands"] > 0  # force mode: active commands
    assert by_name["lqg"]["infeasible_commands"] == 0  # damping mode: eq (31) in the controller


@pytest.mark.parametrize("argv, message", [
    (["--env", "TractorCabin-v0"], "--env: unknown ['TractorCabin-v0']; valid values: "
                                   "suspension/TractorCabin-v0"),
    (["--env", "suspension/FullCar-v1"], "--env: unknown"),
    (["--controllers", "lqr", "skyhok"], "--controllers: unknown ['skyhok']"),
    (["--out", "/etc/passwd/x"], "--out: cannot create or write"),
])
@pytest.mark.parametrize("command", ["leaderboard", "generalisation"])
def test_bad_arguments_are_usage_errors_before_any_work(command, argv, message, tmp_path,
                                                        capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit) as exit_info:
        cli.main([command, "--suite", "smoke", *argv])
    assert exit_info.value.code == 2 and message in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []  # nothing written, nothing evaluated


def test_unknown_shifts_are_a_usage_error(capsys):
    with pytest.raises(SystemExit):
        cli.main(["generalisation", "--shifts", "rain"])
    assert "--shifts: unknown ['rain']; valid values: nominal" in capsys.readouterr().err


def test_the_output_folder_is_replaced_as_one_set(tmp_path):
    out = tmp_path / "board"
    write_folder_atomic(out, lambda folder: [  # an earlier run's set, with its manifest
        write_text_atomic(folder / "FullCar_v0_a_w.png", "stale, from an earlier run")])
    cli.main(["leaderboard", "--env", "suspension/QuarterCar-v0", "--suite", "smoke",
              "--controllers", "passive", "--out", str(out), "--json",
              str(tmp_path / "rows.json")])
    names = {p.name for p in out.iterdir()}
    assert "FullCar_v0_a_w.png" not in names and "leaderboard.md" in names
    assert {p.name for p in tmp_path.iterdir()} == {"board", "rows.json"}  # no partial left
    assert json.loads((tmp_path / "rows.json").read_text()) == json.loads(
        (out / "leaderboard.json").read_text())
