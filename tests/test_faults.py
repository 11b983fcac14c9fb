"""Faults, concurrency and bad arguments: nothing lost, nothing silent.

Output folders that hold only their own files, runs that never overwrite each other, kills that
leave nothing a later run trips on, and arguments refused when they are given, naming them.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import gymnasium as gym
import pytest
import yaml

import suspension_env
from agents import cli, generalisation, leaderboard
from suspension_env.envs import base
from suspension_env.results_io import (
    MANIFEST,
    OutputError,
    claim_folder,
    write_folder_atomic,
    write_text_atomic,
)

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = ROOT / "agents" / "trained" / "ppo" / "QuarterCar-v0" / "seed0"
BOARD = ["leaderboard", "--env", "suspension/QuarterCar-v0", "--suite", "smoke",
         "--controllers", "passive"]


def _fill(*names: str):
    """A writer of ``names`` (their own text) into the folder it is given."""
    return lambda folder: [write_text_atomic(folder / n, n) for n in names]


def _tree(folder: Path) -> dict[str, str]:
    return {p.relative_to(folder).as_posix(): p.read_text() for p in sorted(folder.rglob("*"))
            if p.is_file()}


def _no_work(*args, **kwargs):
    raise AssertionError("the command did work before refusing its arguments")


# --------------------------------------------------------------- output folders, --out, --json
@pytest.mark.parametrize("command", ["leaderboard", "generalisation"])
def test_a_foreign_file_in_out_survives_and_is_refused_before_any_work(tmp_path, capsys,
                                                                        monkeypatch, command):
    out = tmp_path / "board"
    (out / "sub").mkdir(parents=True)
    (out / "precious.txt").write_text("kept by the user")
    (out / "sub" / "data.csv").write_text("1,2")
    monkeypatch.setattr(leaderboard, "run", _no_work)
    monkeypatch.setattr(generalisation, "run", _no_work)
    argv = BOARD if command == "leaderboard" else [
        "generalisation", "--env", "suspension/QuarterCar-v0", "--suite", "smoke"]
    with pytest.raises(SystemExit) as exit_info:
        cli.main([*argv, "--out", str(out)])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert "holds files the tools did not write (precious.txt, sub/data.csv)" in err
    assert "--force" in err
    assert _tree(out) == {"precious.txt": "kept by the user", "sub/data.csv": "1,2"}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["board"]  # no lock, no partial


def test_out_dot_and_a_parent_of_the_docs_are_refused(tmp_path, monkeypatch):
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "index.md").write_text("# docs")
    monkeypatch.chdir(tmp_path)
    for folder in (".", "docs"):
        with pytest.raises(OutputError, match="did not write"):
            claim_folder(folder)
    assert _tree(tmp_path) == {"docs/index.md": "# docs"}


def test_an_own_folder_is_replaced_as_one_set_and_force_keeps_foreign_files(tmp_path):
    out = tmp_path / "out"
    write_folder_atomic(out, _fill("a.md", "figures/b.png"))
    assert json.loads((out / MANIFEST).read_text())["files"] == ["a.md", "figures/b.png"]
    write_folder_atomic(out, _fill("a.md"))  # its own files only: replaced whole
    assert _tree(out) == {"a.md": "a.md", MANIFEST: (out / MANIFEST).read_text()}
    (out / "notes.txt").write_text("mine")
    with pytest.raises(OutputError, match=r"files the tools did not write \(notes.txt\)"):
        write_folder_atomic(out, _fill("c.md"))
    assert (out / "a.md").exists()  # refused: nothing changed
    write_folder_atomic(out, _fill("c.md"), force=True)
    assert sorted(_tree(out)) == [MANIFEST, "c.md", "notes.txt"]  # a.md was the tools' own
    assert json.loads((out / MANIFEST).read_text())["files"] == ["c.md"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_json_and_out_paths_that_cannot_be_written_are_usage_errors(tmp_path, capsys,
                                                                    monkeypatch):
    monkeypatch.setattr(leaderboard, "run", _no_work)
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    for extra, message in ((["--json", str(tmp_path)], "--json: "),
                           (["--json", str(blocker / "rows.json")], "is not a writable folder"),
                           (["--out", str(blocker / "board")], "is not a writable folder"),
                           (["--out", str(blocker)], "is a file, not a folder")):
        with pytest.raises(SystemExit) as exit_info:
            cli.main([*BOARD, "--out", str(tmp_path / "board"), *extra])
        assert exit_info.value.code == 2 and message in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file"]


def test_concurrent_writers_one_wins_the_other_is_told(tmp_path):
    out = tmp_path / "out"
    with claim_folder(out) as first:
        with pytest.raises(OutputError, match="being written by another process"):
            claim_folder(out)
        first.write(_fill("a.md"))
    write_folder_atomic(out, _fill("b.md"))  # released: the next writer gets it
    assert sorted(_tree(out)) == [MANIFEST, "b.md"]


def test_an_export_takes_the_next_free_zoo_folder_while_another_is_written(tmp_path):
    from agents import zoo

    taken = tmp_path / "ppo" / "suspension-QuarterCar-v0_1"
    with claim_folder(taken, exclusive=True):  # another export is writing _1
        assert zoo.export_run(SHIPPED, tmp_path) == tmp_path / "ppo" / taken.name.replace(
            "_1", "_2")
    assert sorted(p.name for p in (tmp_path / "ppo").iterdir()) == [
        "suspension-QuarterCar-v0_2"]


_WRITER = """
import sys, time
from pathlib import Path
from suspension_env.results_io import OutputError, write_folder_atomic, write_text_atomic
def fill(folder):
    written = [write_text_atomic(folder / "a.md", sys.argv[2])]
    time.sleep(float(sys.argv[3]))
    return written
try:
    write_folder_atomic(Path(sys.argv[1]), fill)
except OutputError as error:
    print(error)
    sys.exit(2)
"""


@contextlib.contextmanager
def _python(*args: str) -> Iterator[subprocess.Popen]:
    """``python *args`` from the repository, killed on the way out if still running (a
    failing test leaves no training behind)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    process = subprocess.Popen([sys.executable, *args], cwd=ROOT, env=env, text=True,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        yield process
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()


def _wait_for(condition, timeout_s: float = 120.0) -> None:
    """Poll ``condition`` (a generous bound: the processes start on a loaded machine)."""
    deadline = time.monotonic() + timeout_s
    while not condition():
        assert time.monotonic() < deadline, "the subprocess never got there"
        time.sleep(0.05)


def test_two_processes_writing_one_folder_one_wins_and_a_kill_leaves_nothing_lost(tmp_path):
    out = tmp_path / "out"
    write_folder_atomic(out, _fill("old.md"))
    with _python("-c", _WRITER, str(out), "slow", "60") as slow:
        _wait_for(lambda: list(tmp_path.glob(".out.partial-*")))
        with _python("-c", _WRITER, str(out), "fast", "0") as fast:
            assert fast.wait(60) == 2
            assert "being written by another process" in fast.stdout.read()
        slow.send_signal(signal.SIGKILL)  # kill -9 mid-write: the old set is intact
        slow.wait(60)
    assert sorted(_tree(out)) == [MANIFEST, "old.md"]
    left = sorted(p.name for p in tmp_path.iterdir())
    assert left == [".out.lock", f".out.partial-{slow.pid}", "out"]
    write_folder_atomic(out, _fill("new.md"))  # the next writer removes what the kill left
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]
    assert sorted(_tree(out)) == [MANIFEST, "new.md"]


def test_an_old_set_moved_aside_by_a_killed_writer_is_put_back(tmp_path, caplog):
    out = tmp_path / "out"
    write_folder_atomic(out, _fill("a.md"))
    os.rename(out, tmp_path / ".out.old-99999")  # killed between its two renames
    (tmp_path / ".out.partial-99999").mkdir()
    with claim_folder(out) as claim:
        assert _tree(out)["a.md"] == "a.md"
        claim.write(_fill("b.md"))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]
    assert "restored" in caplog.text and ".out.partial-99999" in caplog.text


# -------------------------------------------------------------------------- runs, kills, locks
TRAIN = ["-m", "agents.cli", "train", "ppo", "suspension/QuarterCar-v0", "--timesteps",
         "10000000", "--n-envs", "1", "--no-progress", "--evaluations", "1",
         "--selection-suite", "smoke", "--verbose", "0"]


def test_two_trains_of_one_run_never_both_succeed_and_sigterm_leaves_nothing(tmp_path, capsys):
    runs = tmp_path / "ppo" / "QuarterCar-v0"
    with _python(*TRAIN, "--out", str(tmp_path)) as first:
        _wait_for(lambda: list(runs.glob(".seed0.partial-*")))
        with pytest.raises(SystemExit) as exit_info:  # the same run, meanwhile: refused
            cli.main([*TRAIN[2:], "--out", str(tmp_path)])
        assert exit_info.value.code == 2
        assert "seed0 is being written by another process" in capsys.readouterr().err
        first.send_signal(signal.SIGTERM)  # what timeout and job schedulers send
        code = first.wait(120)
        stderr = first.stderr.read()
        assert code == 128 + signal.SIGTERM, f"rc {code}; the run's stderr:\n{stderr[-4000:]}"
        assert "interrupted by signal 15" in stderr
    assert list(runs.iterdir()) == []  # handled as SIGINT: no partial run, no lock


def test_a_finished_run_is_never_replaced_without_force(tmp_path):
    run = tmp_path / "seed0"
    write_folder_atomic(run, _fill("model.zip"), exclusive=True)
    with pytest.raises(OutputError, match="holds a finished run: pass --force"):
        claim_folder(run, exclusive=True)
    with pytest.raises(OutputError, match="holds a finished run"):  # even with the manifest
        write_folder_atomic(run, _fill("model.zip"), exclusive=True)
    write_folder_atomic(run, _fill("config.yml"), exclusive=True, force=True)
    assert sorted(_tree(run)) == [MANIFEST, "config.yml"]  # replaced whole


def test_the_final_rename_never_replaces_a_run_that_appeared_meanwhile(tmp_path):
    run = tmp_path / "seed0"

    def fill(folder):
        write_text_atomic(run / "model.zip", "written meanwhile, not under the claim")
        return _fill("model.zip")(folder)

    with pytest.raises(OutputError, match="appeared while this run was written"):
        write_folder_atomic(run, fill, exclusive=True)
    assert _tree(run) == {"model.zip": "written meanwhile, not under the claim"}
    kept = tmp_path / f"seed0.conflict-{os.getpid()}"
    assert _tree(kept)["model.zip"] == "model.zip"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["seed0", kept.name]


# ------------------------------------------------------------------------- make-time refusals
def test_speeds_the_road_cannot_resolve_are_refused_at_make():
    limit = 3.6 * 0.5 / (2.83 * 0.001)  # km/h: ISO 8608's 2.83 cycles/m at the 1 ms step
    with pytest.raises(ValueError, match=r"speed_kmh must lie in \(0, 636\.042\] km/h at "
                                         r"physics_dt=0\.001 s"):
        gym.make("suspension/QuarterCar-v0", speed_kmh=(30, 700))
    env = gym.make("suspension/QuarterCar-v0", road="C", speed_kmh=limit * (1 - 1e-9))
    env.reset(seed=0)  # the fastest accepted speed draws its road
    with pytest.raises(ValueError, match=r"options\['speed_kmh'\] must lie in \(0, 636"):
        env.reset(seed=0, options={"speed_kmh": 700.0})
    # A coarser physics step resolves less: the limit scales with it.
    with pytest.raises(ValueError, match=r"\(0, 318\.021\] km/h at physics_dt=0\.002"):
        gym.make("suspension/QuarterCar-v0", speed_kmh=400, physics_dt=0.002)


@pytest.mark.parametrize("delay", [0.004, 0.012, 0.0149])
def test_a_delay_that_is_not_whole_control_steps_is_refused_not_rounded(delay):
    with pytest.raises(ValueError, match=r"actuator_delay_s must be a whole number of control "
                                         r"steps \(control_dt=0\.01 s"):
        gym.make("suspension/QuarterCarSemiActive-v0", actuator_delay_s=delay)


def test_a_delay_is_applied_as_reported_and_refused_from_the_episode_length_on():
    for env_id in ("suspension/QuarterCar-v0", "suspension/QuarterCarSemiActive-v0"):
        env = gym.make(env_id, actuator_delay_s=0.03)
        spec = env.unwrapped.controller_spec
        dynamics = env.unwrapped.core.device.dynamics
        assert spec.actuator_delay_s == 0.03
        assert dynamics.delay_steps == 3 and dynamics.effective_delay_s == pytest.approx(0.03)
    for delay in (10.0, 1e9):  # the episode lasts 10 s: the actuator would never act
        with pytest.raises(ValueError, match=r"actuator_delay_s must be < duration_s=10 s"):
            gym.make("suspension/QuarterCar-v0", actuator_delay_s=delay)


def test_a_vector_env_the_machine_cannot_hold_is_refused_at_make(monkeypatch):
    env = gym.make_vec("suspension/FullCar-v0", num_envs=3)
    core = env.unwrapped.core if hasattr(env, "unwrapped") else env.core
    c, d = core.config, core.definition
    # The buffers by their shapes (see core._Episode): the two tracks over the road at the top
    # speed (float32), the noise of every observation (float64); the rest is O(N).
    length = d.road_length_m(c.speed_kmh[1])
    floor = 3 * (4 * 2 * (int(length / d.road_dx_m) + 1) + 8 * (c.n_steps + 2) * d.n_noise)
    need = core.ep.buffers_nbytes()
    assert floor <= need <= floor * 1.01
    env.close()
    monkeypatch.setattr(base, "available_memory_bytes", lambda: int(2.5 * need / 3))
    with pytest.raises(ValueError, match=r"num_envs=3 needs about .* GB of episode buffers .*"
                                         r"at most 2 envs fit"):
        gym.make_vec("suspension/FullCar-v0", num_envs=3)
    gym.make_vec("suspension/FullCar-v0", num_envs=2).close()


# ---------------------------------------------------------------------- run folders when named
def _copy_run(tmp_path: Path) -> Path:
    run = tmp_path / "run"
    shutil.copytree(SHIPPED, run)
    return run


def _damage(run: Path, how: str) -> None:
    if how == "truncated model":
        data = (run / "model.zip").read_bytes()
        (run / "model.zip").write_bytes(data[: len(data) // 2])
    elif how == "corrupted normalization":
        data = bytearray((run / "normalization.npz").read_bytes())
        data[len(data) // 2:] = b"\0" * (len(data) - len(data) // 2)
        (run / "normalization.npz").write_bytes(bytes(data))
    elif how == "another env":
        config = yaml.safe_load((run / "config.yml").read_text())
        config["env_id"] = "suspension/FullCar-v0"
        (run / "config.yml").write_text(yaml.safe_dump(config))
    elif how == "empty config":
        (run / "config.yml").write_text("")
    elif how == "malformed config":
        (run / "config.yml").write_text("algo: ppo\nenv_id: [unclosed\n")


@pytest.mark.parametrize("how, message", [
    ("truncated model", "model.zip is not a readable stable-baselines3 model"),
    ("corrupted normalization", "normalization.npz cannot be read"),
    ("another env", r"the model observes \(16,\) and acts \(1,\), but suspension/FullCar-v0"),
    ("empty config", "config.yml must be a mapping, got NoneType"),
    ("malformed config", "config.yml is not valid YAML"),
])
def test_a_damaged_run_is_refused_when_loaded_naming_its_folder(tmp_path, how, message):
    from agents.run_folder import RunFolderError
    from agents.training import TrainedAgent

    run = _copy_run(tmp_path)
    _damage(run, how)
    start = time.monotonic()
    with pytest.raises(RunFolderError, match=f"run folder {run}: {message}"):
        TrainedAgent.load(run)
    assert time.monotonic() - start < 10.0  # the acceptance's bound, generous here


def test_a_damaged_run_or_a_broken_controller_is_a_usage_error(tmp_path, capsys, monkeypatch):
    run = _copy_run(tmp_path)
    _damage(run, "another env")
    monkeypatch.setattr(leaderboard, "run", _no_work)
    out = ["--out", str(tmp_path / "board")]
    with pytest.raises(SystemExit) as exit_info:
        cli.main([*BOARD, *out, "--run", str(run)])
    assert exit_info.value.code == 2 and f"--run: run folder {run}: " in capsys.readouterr().err
    (tmp_path / "broken_policy.py").write_text("import no_such_module_here\n")
    (tmp_path / "fine_policy.py").write_text("x = 1\n")
    monkeypatch.chdir(tmp_path)
    for spec, message in (("broken_policy:policy", "importing broken_policy failed: "
                                                   "ModuleNotFoundError"),
                          ("fine_policy:policy", "module fine_policy has no attribute 'policy'")):
        with pytest.raises(SystemExit) as exit_info:
            cli.main([*BOARD, *out, "--controller", spec])
        assert exit_info.value.code == 2 and message in capsys.readouterr().err
    assert not (tmp_path / "board").exists()


def test_the_shipped_run_passes_its_check():
    from agents.run_folder import check_run, read_run

    check_run(read_run(SHIPPED))
    assert "suspension/QuarterCar-v0" in suspension_env.ENV_IDS
