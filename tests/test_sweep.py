"""suspension-bench sweep: a 2-trial sweep on a local Ray (slow-marked: Ray's start and the
trials take about a minute; ``.ci/run`` runs them)."""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml

from agents import cli, sweep, training

ENV_ID = "suspension/QuarterCar-v0"


@pytest.fixture(scope="module")
def local_ray():
    import ray

    ray.shutdown()  # a Ray an earlier test left running (RLlib starts one)
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


@pytest.mark.slow
def test_two_trial_sweep_on_local_ray(local_ray, tmp_path, capsys, monkeypatch):
    cli.main(["sweep", "ppo", ENV_ID, "--seeds", "3", "--grid", "learning_rate:[0.0003, 0.001]",
              "--timesteps", "256", "--n-envs", "2", "--evaluations", "2",
              "--selection-suite", "smoke", "--out", str(tmp_path), "--verbose", "0"])
    rows = json.loads((tmp_path / "sweep.json").read_text())
    assert sorted(r["learning_rate"] for r in rows) == [0.0003, 0.001]
    assert (tmp_path / "sweep.csv").read_text().splitlines()[0].startswith(
        "trial,seed,learning_rate,run_dir")
    for row in rows:
        run = training.TrainedAgent.load(row["run_dir"])  # a finished run folder per trial
        assert row["status"] == "done" and run.config["seed"] == 3
        assert run.config["overrides"] == {"learning_rate": row["learning_rate"]}
        curve = np.load(f"{row['run_dir']}/evaluations.npz")
        kept = yaml.safe_load(open(f"{row['run_dir']}/config.yml"))["selected_at_timestep"]
        assert row["a_w"] == curve["a_w"][list(curve["timesteps"]).index(kept)]
    # the rows are ranked as the leaderboard ranks: admissible first, then a_w
    keys = [(not r["admissible"], r["a_w"]) for r in rows]
    assert keys == sorted(keys)
    assert "wrote" in capsys.readouterr().out
    # the trials' run folders feed the leaderboard (ranked without the shipped agents: quicker)
    from agents import seeds

    monkeypatch.setattr(seeds, "TRAINED_DIR", tmp_path / "no_shipped_agents")
    cli.main(["leaderboard", "--env", ENV_ID, "--suite", "smoke", "--controllers", "passive",
              *(arg for r in rows for arg in ("--run", r["run_dir"])),
              "--out", str(tmp_path / "board"), "--json", str(tmp_path / "board.json")])
    ranked = {r["controller"]: r for r in json.loads((tmp_path / "board.json").read_text())}
    for row in rows:
        assert ranked[f"PPO ({row['run_dir']})"]["kind"] == "user"


@pytest.mark.slow
def test_tune_receives_every_validation_score(local_ray, tmp_path):
    from ray import tune

    sweep.sweep("ppo", ENV_ID, seeds=(0,), out=tmp_path, timesteps=256, n_envs=2,
                evaluations=2, suite="smoke", verbose=0)
    results = tune.Tuner.restore(str(tmp_path / "tune" / "ppo_QuarterCar-v0"),
                                 sweep._trial).get_results()  # Tune restores by trainable
    history = results[0].metrics_dataframe
    run_dir = results[0].metrics["run_dir"]
    curve = np.load(f"{run_dir}/evaluations.npz")
    np.testing.assert_array_equal(history["a_w"].to_numpy(), curve["a_w"])
    np.testing.assert_array_equal(history["timesteps"].to_numpy(), curve["timesteps"])


@pytest.mark.parametrize("argv, message", [
    (["--grid", "learning_rate:0.001"], "non-empty YAML list"),
    (["--grid", "no_such_key:[1, 2]"], "unknown hyperparameter 'no_such_key'"),
    (["--seeds", "1", "1"], "share a run folder"),
    (["--timesteps", "0"], "--timesteps must be an integer >= 1"),
])
def test_bad_sweeps_are_usage_errors_before_ray_starts(argv, message, tmp_path, capsys):
    with pytest.raises(SystemExit):
        cli.main(["sweep", "ppo", ENV_ID, "--out", str(tmp_path), *argv])
    assert message in capsys.readouterr().err
