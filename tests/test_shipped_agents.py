"""The trained agents shipped under agents/trained/: complete, small, loadable, deterministic."""

from __future__ import annotations

import shlex
from pathlib import Path

import pytest
import yaml

import suspension_env
from agents import leaderboard, training
from suspension_env import evaluation

RUNS = sorted(p.parent for p in leaderboard.TRAINED_DIR.glob("*/*/*/model.zip"))


def test_a_ppo_and_a_sac_agent_ship_for_every_env():
    shipped = {(run.parts[-3], run.parts[-2]) for run in RUNS}
    expected = {(algo, env_id.split("/")[1]) for algo in training.ALGOS
                for env_id in suspension_env.ENV_IDS}
    assert shipped == expected


def test_the_shipped_folder_is_under_10_mb():
    size = sum(f.stat().st_size for f in leaderboard.TRAINED_DIR.rglob("*") if f.is_file())
    assert size < 10 * 2**20


@pytest.mark.parametrize("run", RUNS, ids=lambda run: "/".join(run.parts[-3:-1]))
def test_shipped_agent_loads_records_its_command_and_evaluates_deterministically(run: Path):
    config = yaml.safe_load((run / "config.yml").read_text())
    env_id = config["env_id"]
    assert config["command"].startswith(f"suspension-bench train {config['algo']} {env_id}")
    assert run.parts[-2] == env_id.split("/")[1]
    kwargs = config["hyperparams"].get("env_kwargs") or {}
    first = evaluation.evaluate(training.TrainedAgent.load(run), env_id, "smoke",
                                env_kwargs=kwargs)
    second = evaluation.evaluate(training.TrainedAgent.load(run), env_id, "smoke",
                                 env_kwargs=kwargs)
    assert first.per_scenario == second.per_scenario


@pytest.mark.slow
@pytest.mark.parametrize("run", RUNS, ids=lambda run: "/".join(run.parts[-3:]))
def test_retraining_a_shipped_run_with_its_command_reproduces_its_test_a_w(run: Path, tmp_path):
    """The run's recorded command, run again, gives a policy within 1 % of the shipped one's
    test-suite a_w (minutes per run: slow)."""
    from agents import cli

    config = yaml.safe_load((run / "config.yml").read_text())
    argv = [*shlex.split(config["command"])[1:], "--out", str(tmp_path), "--no-progress"]
    cli.main(argv)
    again = tmp_path / config["algo"] / run.parts[-2] / run.parts[-1]
    kwargs = config["hyperparams"].get("env_kwargs") or {}
    shipped, retrained = (evaluation.evaluate(training.TrainedAgent.load(r), config["env_id"],
                                              "test", env_kwargs=kwargs).aggregate["a_w"]
                          for r in (run, again))
    assert retrained == pytest.approx(shipped, rel=0.01)
