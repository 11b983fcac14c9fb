"""The trained agents shipped under agents/trained/: complete, small, loadable, deterministic."""

from __future__ import annotations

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
