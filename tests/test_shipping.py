"""Shipping a run (agents/shipping.py): the optimiser states go, the policy stays to the bit."""

from __future__ import annotations

import zipfile

import pytest
import torch
from stable_baselines3 import PPO

from agents import cli, shipping
from agents.residual import load_policy
from suspension_env import evaluation
from suspension_env.results_io import OutputError

QC = "suspension/QuarterCar-v0"


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("runs")
    cli.main(["train", "ppo", QC, "--timesteps", "256", "--n-envs", "2", "--seed", "4",
              "--out", str(out), "--no-progress", "--evaluations", "1",
              "--selection-suite", "smoke"])
    return out / "ppo" / "QuarterCar-v0" / "seed4"


def test_a_shipped_run_acts_as_the_trained_one_with_a_fresh_optimiser(run, tmp_path):
    shipped = shipping.ship(run, "ppo", trained_dir=tmp_path)
    assert shipped == tmp_path / "ppo" / "QuarterCar-v0" / "seed4"
    assert (shipped / "model.zip").stat().st_size < 0.6 * (run / "model.zip").stat().st_size
    trained, slim = PPO.load(run / "model.zip"), PPO.load(shipped / "model.zip")
    for (name, a), (_, b) in zip(trained.policy.state_dict().items(),
                                 slim.policy.state_dict().items(), strict=True):
        assert torch.equal(a, b), name
    assert slim.policy.optimizer.state_dict()["state"] == {}
    assert slim.policy.optimizer.param_groups[0]["lr"] == trained.policy.optimizer.param_groups[
        0]["lr"]
    with zipfile.ZipFile(run / "model.zip") as a, zipfile.ZipFile(shipped / "model.zip") as b:
        for name in a.namelist():
            if not name.endswith("optimizer.pth"):
                assert a.read(name) == b.read(name), name
    scores = [evaluation.evaluate(None, QC, "smoke", make_policy=lambda env, r=r: load_policy(
        r, env)).aggregate for r in (run, shipped)]
    assert scores[0] == scores[1]


def test_shipping_refuses_a_bad_kind_and_a_shipped_run_without_force(run, tmp_path):
    with pytest.raises(ValueError, match="kind must be one of"):
        shipping.ship(run, "dqn", trained_dir=tmp_path)
    shipping.ship(run, "ppo", trained_dir=tmp_path)
    with pytest.raises(OutputError):
        shipping.ship(run, "ppo", trained_dir=tmp_path)
    shipping.ship(run, "ppo", trained_dir=tmp_path, force=True)


def test_a_group_folder_ships_a_second_agent_of_a_kind_beside_the_first(run, tmp_path,
                                                                         monkeypatch):
    """``group`` puts a run one level down (agents/seeds.py: a second residual PPO on another
    base); the env's agents are then one per folder of seeds, each with its own label."""
    from agents import seeds

    first = shipping.ship(run, "ppo", trained_dir=tmp_path)
    second = shipping.ship(run, "ppo", trained_dir=tmp_path, group="other_base")
    assert second == tmp_path / "ppo" / "QuarterCar-v0" / "other_base" / "seed4"
    monkeypatch.setattr(seeds, "TRAINED_DIR", tmp_path)
    assert seeds.run_folders("QuarterCar-v0") == [first, second]
    agents = seeds.shipped_agents(QC)
    assert [(a.algo, a.runs) for a in agents] == [("ppo", (first,)), ("ppo", (second,))]
    for bad in ("", "seed1", ".hidden", "a/b"):
        with pytest.raises(ValueError, match="group must be a folder name"):
            shipping.ship(run, "ppo", trained_dir=tmp_path, group=bad)
