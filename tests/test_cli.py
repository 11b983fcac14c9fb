"""The command lines: usage errors instead of tracebacks, versions, the user's own modules."""

from __future__ import annotations

import json
import textwrap

import pytest

import suspension_env
from agents import cli
from suspension_env import demo


@pytest.mark.parametrize("main, argv, message", [
    (demo.main, ["--speed-kmh", "-5"], "--speed-kmh: must be a number > 0, got '-5'"),
    (demo.main, ["--duration-s", "nan"], "--duration-s: must be a number > 0"),
    (cli.main, ["reproduce", "--sections", "x"], "--sections: unknown ['x']; valid values: "
                                                 "ahn2023/observer"),
    (cli.main, ["leaderboard", "--torch-threads", "0"],
     "--torch-threads must be an integer >= 1, got 0"),
])
def test_bad_values_are_usage_errors(main, argv, message, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(argv)
    assert exit_info.value.code == 2 and message in capsys.readouterr().err


@pytest.mark.parametrize("main, prog", [(demo.main, "suspension-demo"),
                                        (cli.main, "suspension-bench")])
def test_version(main, prog, capsys):
    with pytest.raises(SystemExit):
        main(["--version"])
    assert capsys.readouterr().out.strip() == f"{prog} {suspension_env.__version__}"


def test_a_users_controller_is_imported_from_the_current_folder(tmp_path, monkeypatch):
    (tmp_path / "my_policies.py").write_text(textwrap.dedent("""
        import numpy as np

        class Passive:
            def predict(self, obs, state=None, episode_start=None, deterministic=True):
                return np.zeros((len(obs), 1)), state

        policy = Passive()
    """))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr("sys.path", [p for p in __import__("sys").path
                                     if p not in ("", str(tmp_path))])
    cli.main(["leaderboard", "--env", "suspension/QuarterCar-v0", "--suite", "smoke",
              "--controllers", "passive", "--controller", "my_policies:policy",
              "--out", str(tmp_path / "out")])
    rows = json.loads((tmp_path / "out" / "leaderboard.json").read_text())
    mine = next(r for r in rows if r["controller"] == "my_policies:policy")
    passive = next(r for r in rows if r["controller"] == "passive")
    assert mine["a_w"] == passive["a_w"]  # u = 0 is the passive car
    # Counts are integers in the JSON (and so in the CSV).
    assert all(isinstance(r[k], int) for r in rows
               for k in ("endstop_contacts", "passivity_violations", "infeasible_commands",
                         "reference_endstop_contacts"))
