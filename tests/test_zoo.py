"""rl-baselines3-zoo both ways: the project's YAML trains in zoo, a zoo run enters the
leaderboard, a shipped run exported to zoo's layout runs under ``rl_zoo3.enjoy``.

The zoo runs are slow-marked (zoo trains in subprocesses, about a minute in all); ``.ci/run``
runs them."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pinned_figures
import pytest
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.vec_env import VecFrameStack

import suspension_env  # noqa: F401  (registers the ids)
from agents import cli, run_folder, seeds, training, zoo
from agents.vec_env import make_sb3_vec_env
from suspension_env import evaluation
from suspension_env.wrappers import ObservationHistory

ENV_ID = "suspension/QuarterCar-v0"
SHIPPED = seeds.TRAINED_DIR / "ppo" / "QuarterCar-v0" / "seed0"


def _zoo(module: str, *args: str, cwd: Path) -> str:
    done = subprocess.run([sys.executable, "-m", module, "--gym-packages", "suspension_env",
                           "--device", "cpu", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return done.stdout


def test_history_wrapper_is_vecframestack_per_env():
    """zoo's per-env ``env_wrapper`` and train's ``VecFrameStack`` over the batched env give the
    same observations, spaces and terminal observations, across episode ends."""
    kwargs = {"duration_s": 0.3}  # 30-step episodes: two resets in 70 steps
    per_env = make_vec_env(ENV_ID, n_envs=2, seed=5, env_kwargs=kwargs,
                           wrapper_class=ObservationHistory, wrapper_kwargs={"n_frames": 4})
    stacked = VecFrameStack(make_sb3_vec_env(ENV_ID, 2, 5, kwargs), n_stack=4)
    assert per_env.observation_space == stacked.observation_space
    np.testing.assert_array_equal(per_env.reset(), stacked.reset())
    rng = np.random.default_rng(0)
    ends = 0
    for _ in range(70):
        action = rng.uniform(-1, 1, (2, *per_env.action_space.shape)).astype(np.float32)
        obs_a, rew_a, done_a, info_a = per_env.step(action)
        obs_b, rew_b, done_b, info_b = stacked.step(action)
        np.testing.assert_array_equal(obs_a, obs_b)
        np.testing.assert_array_equal(rew_a, rew_b)
        np.testing.assert_array_equal(done_a, done_b)
        for a, b in zip(info_a, info_b, strict=True):
            if "terminal_observation" in a:
                ends += 1
                np.testing.assert_array_equal(a["terminal_observation"],
                                              b["terminal_observation"])
    assert ends == 4


def test_history_wrapper_rejects_bad_arguments():
    env = gym.make(ENV_ID)
    for bad in (0, 2.5, True):
        with pytest.raises(ValueError, match="n_frames must be an integer >= 1"):
            ObservationHistory(env, bad)


def test_zoo_frame_stack_and_other_wrappers_are_refused():
    with pytest.raises(ValueError, match="frame_stack is not supported"):
        run_folder.history_length({"frame_stack": 4})
    with pytest.raises(ValueError, match="env_wrapper must be one"):
        run_folder.history_length({"env_wrapper": "gymnasium.wrappers.TimeAwareObservation"})
    assert run_folder.history_length({}) == 1


@pytest.fixture(scope="module")
def zoo_runs(tmp_path_factory) -> dict[str, Path]:
    """A 2000-step zoo run of each algorithm with the project's own YAML."""
    logs = tmp_path_factory.mktemp("zoo_logs")
    runs = {}
    for algo in training.ALGOS:
        conf = logs / f"{algo}.yml"  # the YAML without the constraint zoo does not know
        zoo.main([algo, str(conf)])
        _zoo("rl_zoo3.train", "--algo", algo, "--env", ENV_ID, "-conf", str(conf), "-n", "2000",
             "-f", str(logs), "--seed", "1", "--eval-freq", "-1", "--log-interval", "-1", cwd=logs)
        runs[algo] = logs / algo / f"{zoo.zoo_env_name(ENV_ID)}_1"
    return runs


@pytest.mark.slow
@pytest.mark.parametrize("algo", training.ALGOS)
def test_zoo_run_loads_as_zoo_built_it(zoo_runs, algo):
    """TrainedAgent on the env's raw observations acts as the model does inside zoo's own test
    env (ObservationHistory + the saved VecNormalize), step by step."""
    from rl_zoo3.utils import create_test_env, get_saved_hyperparams

    run = run_folder.read_run(zoo_runs[algo])
    assert (run.layout, run.env_id, run.config["seed"]) == ("rl-zoo3", ENV_ID, 1)
    hp, stats = get_saved_hyperparams(str(run.model.with_suffix("")), test_mode=True)
    zoo_env = create_test_env(ENV_ID, n_envs=1, stats_path=stats, seed=0,
                              hyperparams=hp, env_kwargs={})
    raw = gym.make(ENV_ID)
    agent = training.TrainedAgent.load(zoo_runs[algo])
    assert agent.n_stack == 4 and agent.normalization is not None
    zoo_obs, (obs, _) = zoo_env.reset(), raw.reset(seed=0)
    start = True
    for _ in range(50):
        ours, _ = agent.predict(obs, episode_start=start)
        theirs, _ = agent.model.predict(zoo_obs, deterministic=True)
        np.testing.assert_allclose(ours, theirs[0], rtol=0, atol=1e-6)
        zoo_obs, *_ = zoo_env.step(theirs)
        obs, *_ = raw.step(ours)
        start = False


@pytest.mark.slow
def test_zoo_run_enters_the_leaderboard(zoo_runs, tmp_path, monkeypatch):
    monkeypatch.setattr(seeds, "TRAINED_DIR", tmp_path / "no_shipped_agents")  # quicker
    cli.main(["leaderboard", "--env", ENV_ID, "--suite", "smoke", "--controllers", "passive",
              "--run", str(zoo_runs["ppo"]), "--run", str(zoo_runs["sac"]),
              "--out", str(tmp_path / "board"), "--json", str(tmp_path / "rows.json")])
    import json

    rows = json.loads((tmp_path / "rows.json").read_text())
    names = {r["controller"]: r for r in rows}
    for algo in training.ALGOS:
        row = names[f"{algo.upper()} ({zoo_runs[algo]})"]
        assert row["kind"] == "user" and np.isfinite(row["a_w"])
        agent = training.TrainedAgent.load(zoo_runs[algo])
        assert row["a_w"] == evaluation.evaluate(agent, ENV_ID, "smoke").aggregate["a_w"]


@pytest.mark.slow
def test_leaderboard_refuses_a_run_of_another_env(zoo_runs, tmp_path, capsys):
    with pytest.raises(SystemExit):
        cli.main(["leaderboard", "--env", "suspension/FullCar-v0", "--run",
                  str(zoo_runs["ppo"]), "--out", str(tmp_path / "board")])
    assert "trained on suspension/QuarterCar-v0" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        cli.main(["leaderboard", "--run", str(tmp_path), "--out", str(tmp_path / "board")])
    assert "is not a run folder" in capsys.readouterr().err


@pytest.mark.slow
def test_shipped_run_exported_to_zoo_runs_under_enjoy(tmp_path):
    cli.main(["export-zoo", str(SHIPPED), "--out", str(tmp_path)])
    exported = tmp_path / "ppo" / f"{zoo.zoo_env_name(ENV_ID)}_1"
    # The exported copy scores the shipped run's pinned smoke figures (tests/data/).
    pinned = json.loads(pinned_figures.path("shipped_agents_smoke").read_text())
    again = evaluation.evaluate(training.TrainedAgent.load(exported), ENV_ID, "smoke")
    assert again.aggregate == pinned[pinned_figures.run_key(SHIPPED)]
    out = _zoo("rl_zoo3.enjoy", "--algo", "ppo", "--env", ENV_ID, "-f", str(tmp_path),
               "--exp-id", "1", "-n", "1001", "--no-render", cwd=tmp_path)
    assert "Mean episode length: 1000.00" in out
    cli.main(["export-zoo", str(SHIPPED), "--out", str(tmp_path)])  # the next free id
    assert (tmp_path / "ppo" / f"{zoo.zoo_env_name(ENV_ID)}_2").is_dir()
