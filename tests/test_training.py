"""Training smoke runs: a loadable run folder per algorithm, and deterministic evaluation."""

from __future__ import annotations

import os

import numpy as np
import pytest
import yaml

from agents import cli, training
from suspension_env import evaluation


@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_smoke_training_writes_a_loadable_run_folder(algo, tmp_path):
    cli.main(["train", algo, "suspension/QuarterCar-v0", "--timesteps", "300", "--n-envs", "2",
              "--seed", "3", "--out", str(tmp_path), "--no-progress", "--evaluations", "2",
              "--selection-suite", "smoke"])
    run = tmp_path / algo / "QuarterCar-v0" / "seed3"
    for name in ("model.zip", "normalization.npz", "config.yml", "evaluations.npz",
                 "evaluations.png"):
        assert (run / name).exists(), name
    config = yaml.safe_load((run / "config.yml").read_text())
    assert config["seed"] == 3 and config["timesteps"] == 300 and config["package_version"]
    # The kept policy, loaded and evaluated again, scores what training recorded for it on
    # the selection suite (evaluations.npz at the selected timestep), to the bit.
    log = np.load(run / "evaluations.npz")
    # the first scoring at that timestep (the final one may score the same policy again)
    kept = np.flatnonzero(log["timesteps"] == config["selected_at_timestep"])[0]
    result = evaluation.evaluate(training.TrainedAgent.load(run), "suspension/QuarterCar-v0",
                                 "smoke")
    assert result.aggregate["a_w"] == log["a_w"][kept]
    assert result.aggregate["endstop_contacts"] == log["endstop_contacts"][kept]


def test_hyperparameters_cover_every_env():
    import suspension_env

    for algo in training.ALGOS:
        for env_id in suspension_env.ENV_IDS:
            hp = training.load_hyperparams(algo, env_id)
            assert hp["n_timesteps"] > 0 and hp["policy"] == "MlpPolicy"
    with pytest.raises(ValueError, match="algo must be one of"):
        training.load_hyperparams("dqn", "suspension/QuarterCar-v0")


def test_the_training_distribution_covers_the_suites_and_their_shifts_and_is_not_scored():
    """Every YAML entry trains at speeds and on classes beyond its suites' (the unseen-speed
    and rougher-road shifts inside), with ±10 % parameters; a run is scored without them."""
    import gymnasium as gym

    import suspension_env
    from agents.ranking import TRAINING_DISTRIBUTION_KWARGS, scoring_env_kwargs
    from suspension_env.roads import ROAD_CLASSES
    from suspension_env.shifts import rougher, unseen_speed_kmh

    for algo in training.ALGOS:
        for env_id in suspension_env.ENV_IDS:
            hp = training.load_hyperparams(algo, env_id)
            kwargs = hp["env_kwargs"]
            low, high = kwargs["speed_kmh"]
            scenarios = [s for suite in ("validation", "test")
                         for s in evaluation.get_suite(env_id, suite).scenarios]
            speeds = [s.speed_kmh for s in scenarios if s.road in ROAD_CLASSES]
            assert low < min(speeds) and max([*speeds, unseen_speed_kmh(env_id)]) < high
            classes = {s.road for s in scenarios if s.road in ROAD_CLASSES}
            assert classes | {rougher(c) for c in classes} <= set(kwargs["road_classes"])
            assert set(kwargs["randomize"].values()) == {0.1}
            assert hp["cost_limit"] > 0
            gym.make(env_id, **kwargs)  # the env accepts them
            scored = scoring_env_kwargs(kwargs)
            assert not set(scored) & set(TRAINING_DISTRIBUTION_KWARGS)
            assert scored == {k: v for k, v in kwargs.items()
                              if k not in TRAINING_DISTRIBUTION_KWARGS}


def test_shipped_agents_enter_the_leaderboard(tmp_path, monkeypatch):
    from agents import leaderboard, seeds

    cli.main(["train", "ppo", "suspension/QuarterCar-v0", "--timesteps", "64", "--n-envs", "1",
              "--out", str(tmp_path), "--no-progress", "--evaluations", "1",
              "--selection-suite", "smoke"])
    monkeypatch.setattr(seeds, "TRAINED_DIR", tmp_path)
    entries = leaderboard.agent_entries("suspension/QuarterCar-v0")
    assert [e.name for e in entries] == ["PPO (seed0)"]
    rows = leaderboard.run(["suspension/QuarterCar-v0"], "smoke", names=["passive"],
                           progress=False)
    assert {r["controller"] for r in rows} == {"passive", "PPO (seed0)"}
    assert leaderboard.agent_entries("suspension/FullCar-v0") == []


def test_trained_agent_sees_what_sb3s_wrappers_showed_the_model(tmp_path):
    """TrainedAgent's history + normalisation = SB3's VecFrameStack + VecNormalize, step by step."""
    import gymnasium as gym
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import VecFrameStack, VecNormalize

    cli.main(["train", "ppo", "suspension/QuarterCarSemiActive-v0", "--timesteps", "256",
              "--n-envs", "1", "--out", str(tmp_path), "--no-progress", "--evaluations", "1",
              "--selection-suite", "smoke"])
    run = tmp_path / "ppo" / "QuarterCarSemiActive-v0" / "seed0"
    agent = training.TrainedAgent.load(run)
    venv = make_vec_env("suspension/QuarterCarSemiActive-v0", n_envs=1, seed=123,
                        env_kwargs={"render_mode": None, "duration_s": 0.3})
    # SB3's own wrappers, frozen at the run's statistics.
    venv = VecNormalize(VecFrameStack(venv, n_stack=4), training=False, norm_reward=False)
    stats = np.load(run / "normalization.npz")
    venv.obs_rms.mean, venv.obs_rms.var = stats["mean"], stats["var"]
    venv.clip_obs, venv.epsilon = float(stats["clip_obs"]), float(stats["epsilon"])
    raw = gym.make("suspension/QuarterCarSemiActive-v0", duration_s=0.3)
    obs_sb3 = venv.reset()
    obs_raw, _ = raw.reset(seed=123)
    start = True
    for _ in range(45):  # across the 30-step episode end and SB3's autoreset
        expected, _ = agent.model.predict(obs_sb3, deterministic=True)
        action, _ = agent.predict(obs_raw, episode_start=np.array([start]))
        np.testing.assert_allclose(action, expected[0], rtol=1e-6, atol=1e-7)
        obs_sb3, _, done, _ = venv.step(expected)
        obs_raw, _, terminated, truncated, _ = raw.step(action)
        start = terminated or truncated
        if start:
            obs_raw, _ = raw.reset()
        assert bool(done[0]) == start


@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_same_seed_and_settings_give_the_same_run(algo, tmp_path):
    runs = []
    for out in ("a", "b"):
        cli.main(["train", algo, "suspension/QuarterCarSemiActive-v0", "--timesteps", "300",
                  "--n-envs", "2", "--seed", "7", "--out", str(tmp_path / out), "--no-progress",
                  "--evaluations", "2", "--selection-suite", "smoke"])
        run = tmp_path / out / algo / "QuarterCarSemiActive-v0" / "seed7"
        runs.append((training.TrainedAgent.load(run), np.load(run / "evaluations.npz")))
    (first, curve_a), (second, curve_b) = runs
    for (name, p), (_, q) in zip(first.model.policy.state_dict().items(),
                                 second.model.policy.state_dict().items(), strict=True):
        assert np.array_equal(p.numpy(), q.numpy()), name
    assert np.array_equal(first.normalization.mean, second.normalization.mean)
    for key in curve_a.files:
        # NaN: no training episode ended before that scoring (train_episode_cost)
        assert np.array_equal(curve_a[key], curve_b[key], equal_nan=True), key


SMOKE = ["--timesteps", "64", "--n-envs", "1", "--no-progress", "--evaluations", "1",
         "--selection-suite", "smoke", "--verbose", "0"]


def test_overrides_reach_the_model_and_name_their_own_run_folder(tmp_path):
    cli.main(["train", "ppo", "suspension/QuarterCar-v0", "--out", str(tmp_path), *SMOKE,
              "--params", "learning_rate:0.001", "policy_kwargs:{net_arch: [16]}"])
    [run] = (tmp_path / "ppo" / "QuarterCar-v0").iterdir()
    overrides = {"learning_rate": 0.001, "policy_kwargs": {"net_arch": [16]}}
    assert run.name == training.run_name(0, overrides) and run.name.startswith("seed0-")
    config = yaml.safe_load((run / "config.yml").read_text())
    assert config["overrides"] == overrides and config["hyperparams"]["learning_rate"] == 0.001
    model = training.TrainedAgent.load(run).model
    assert model.learning_rate == 0.001
    assert [layer.out_features for layer in model.policy.mlp_extractor.policy_net
            if hasattr(layer, "out_features")] == [16]
    assert "--params learning_rate:0.001 'policy_kwargs:{net_arch: [16]}'" in config["command"]


def test_unknown_overrides_and_finished_runs_are_usage_errors(tmp_path, capsys):
    with pytest.raises(SystemExit):
        cli.main(["train", "sac", "suspension/QuarterCar-v0", "--out", str(tmp_path), *SMOKE,
                  "--params", "learning_rat:0.1"])
    assert "unknown hyperparameter 'learning_rat' for sac" in capsys.readouterr().err
    assert not tmp_path.exists() or not any(tmp_path.iterdir())
    argv = ["train", "ppo", "suspension/QuarterCar-v0", "--out", str(tmp_path), *SMOKE]
    cli.main(argv)
    run = tmp_path / "ppo" / "QuarterCar-v0" / "seed0"
    first = (run / "config.yml").stat().st_mtime_ns
    with pytest.raises(SystemExit):
        cli.main(argv)
    assert "holds a finished run: pass --force" in capsys.readouterr().err
    with pytest.raises(FileExistsError):
        training.train("ppo", "suspension/QuarterCar-v0", out=tmp_path, timesteps=64,
                       n_envs=1, progress_bar=False, evaluations=1, suite="smoke")
    cli.main([*argv, "--force"])
    assert (run / "config.yml").stat().st_mtime_ns != first
    assert sorted(p.name for p in run.parent.iterdir()) == ["seed0"]  # no partial left


def test_a_run_is_written_aside_and_appears_whole_with_user_callbacks_and_tensorboard(tmp_path):
    from stable_baselines3.common.callbacks import BaseCallback

    final = tmp_path / "ppo" / "QuarterCar-v0" / "seed2"

    seen = []

    class Watch(BaseCallback):
        def _on_step(self) -> bool:
            seen.append((final.exists(), [p.name for p in final.parent.iterdir()]))
            return True

    training.train("ppo", "suspension/QuarterCar-v0", out=tmp_path, seed=2, timesteps=64,
                   n_envs=1, progress_bar=False, evaluations=1, suite="smoke", verbose=0,
                   callbacks=[Watch()], tensorboard_log=tmp_path / "tb")
    assert seen and not any(done for done, _ in seen)
    assert all(sorted(names) == [".seed2.lock", f".seed2.partial-{os.getpid()}"]
               for _, names in seen)  # the claimed name, the run written aside
    assert (final / "config.yml").exists() and (final / "model.zip").exists()
    assert list((tmp_path / "tb").rglob("events.out.tfevents.*"))


def test_a_failed_run_leaves_nothing(tmp_path):
    from stable_baselines3.common.callbacks import BaseCallback

    class Fail(BaseCallback):
        def _on_step(self) -> bool:
            raise RuntimeError("interrupted")

    with pytest.raises(RuntimeError, match="interrupted"):
        training.train("ppo", "suspension/QuarterCar-v0", out=tmp_path, timesteps=64, n_envs=1,
                       progress_bar=False, evaluations=1, suite="smoke", callbacks=[Fail()])
    assert not list((tmp_path / "ppo" / "QuarterCar-v0").iterdir())


@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_the_agents_fast_inference_equals_sb3s_predict(algo):
    """TrainedAgent acts by the policy's ``_predict`` without SB3's per-call set-up: the same
    actions as ``model.predict``, bit for bit, single and batched (a shipped run of each
    algorithm; SAC's squashed actions unscaled, PPO's clipped)."""
    from tests import pinned_figures

    run = next(r for r in pinned_figures.shipped_runs() if r.parts[-3] == algo)
    agent = training.TrainedAgent.load(run)
    dim = agent.model.observation_space.shape[0]
    x = np.random.default_rng(0).normal(0.0, 2.0, (9, dim)).astype(np.float32)
    expected, _ = agent.model.predict(x, deterministic=True)
    np.testing.assert_array_equal(agent._act(x, deterministic=True), expected)
    one, _ = agent.model.predict(x[:1], deterministic=True)  # torch rounds one row its own way
    np.testing.assert_array_equal(agent._act(x[:1], deterministic=True), one)
