"""Shielded runs (agents/shield.py): trained and scored through the end-stop guard.

Checked between the two implementations of the same guard (the training env ``ShieldVecEnv``
and the scoring policy ``GuardedPolicy`` of baselines/guard.py) and against the run's own
record."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
import yaml

from agents import cli, residual, seeds, shield, training, zoo
from agents.vec_env import make_sb3_vec_env
from baselines.guard import GuardedPolicy
from suspension_env import evaluation
from tests.test_residual import QCSA, TRACTOR, _TanhPolicy, train_and_score


@pytest.mark.parametrize(("value", "match"), [
    ({"horizon_s": 0.3, "margin": 0.8}, r"horizon_s must be a number .* in \(0.0, 0.2\] s"),
    ({"horizon_s": 0.02, "margin": 0.0}, r"margin must be a number .* in \(0.0, 1.0\]"),
    ({"horizon_s": 0.02}, "must be a mapping with exactly horizon_s and margin"),
    ({"horizon_s": 0.02, "margin": 0.8, "gain": 1}, "exactly horizon_s and margin"),
    (0.02, "must be a mapping"),
])
def test_bad_shield_settings_are_refused_by_name(value, match):
    with pytest.raises(ValueError, match=match):
        shield.ShieldSettings.from_hyperparams({"shield": value})


@pytest.mark.parametrize(("env_id", "name"), [(QCSA, "skyhook"), (TRACTOR, "lqg")])
def test_the_shielded_training_env_and_the_guarded_scoring_policy_drive_the_same_episode(
        env_id, name):
    """ShieldVecEnv under ResidualVecEnv (what PPO trains in) and GuardedPolicy around
    ResidualPolicy (what the leaderboard runs) give the same observations, step for step, on
    rough roads where the guard acts; the tractor's LQG checks that its observer is told the
    guarded action both ways. The scoring side is fed the float32 observations SB3's env
    gives the training side (the leaderboard's guard reads the env's float64 ones: a decision
    within rounding of its threshold can differ)."""
    settings = residual.ResidualSettings(name, scale=0.7)
    guard = shield.ShieldSettings(horizon_s=0.1, margin=0.5)
    kwargs = {**settings.env_kwargs(env_id), "duration_s": 2.0, "road_classes": ["E"]}
    n, steps = 3, 150
    shielded = shield.ShieldVecEnv(make_sb3_vec_env(env_id, n, 11, kwargs), guard)
    train_env = residual.ResidualVecEnv(shielded, settings)
    agent = _TanhPolicy(train_env.observation_space.shape[0], 1)
    trained = [train_env.reset()]
    for _ in range(steps):
        trained.append(train_env.step(agent(trained[-1]))[0])
    assert shielded.guard.guard_steps.sum() > 0  # the guard acted: the check has teeth
    venv = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point", **kwargs)
    policy = guard.policy(residual.ResidualPolicy(agent, settings.base(venv), settings.scale),
                          venv)
    assert isinstance(policy, GuardedPolicy)
    obs, _ = venv.reset(seed=[11 + i for i in range(n)])
    start = np.ones(n, bool)
    for k in range(steps):
        np.testing.assert_array_equal(trained[k][:, :-1], obs.astype(np.float32))
        action, _ = policy.predict(obs.astype(np.float32), episode_start=start)
        start[:] = False
        obs = venv.step(action)[0]
    np.testing.assert_array_equal(trained[steps][:, :-1], obs.astype(np.float32))
    np.testing.assert_array_equal(policy.guard_steps, shielded.guard.guard_steps)


def test_a_shielded_run_folder_scores_as_training_recorded_and_is_named_for_its_shield(
        tmp_path):
    run, config, recorded, result = train_and_score(
        tmp_path, "residual:{controller: skyhook}", "shield:{horizon_s: 0.1, margin: 0.3}")
    assert config["hyperparams"]["shield"] == {"horizon_s": 0.1, "margin": 0.3}
    assert result.aggregate["a_w"] == recorded
    kwargs = training.scoring_env_kwargs(config["hyperparams"]["env_kwargs"])
    unshielded = evaluation.evaluate(None, QCSA, "smoke", env_kwargs=kwargs, make_policy=(
        lambda env: residual.ResidualSettings("skyhook").policy(
            training.TrainedAgent.load(run), env)))
    assert unshielded.aggregate["a_w"] != result.aggregate["a_w"]  # the shield is scored
    with pytest.raises(ValueError, match=r"residual on skyhook: its policy needs the env"):
        residual.load_policy(run)
    with pytest.raises(ValueError, match=r"residual run.*cannot run its base controller"):
        zoo.export_run(run, tmp_path / "zoo")
    assert seeds.agent_label(config) == "skyhook+PPO+shield"


def test_a_shielded_plain_run_needs_the_env_and_zoo_refuses_it(tmp_path):
    cli.main(["train", "ppo", QCSA, "--timesteps", "256", "--n-envs", "2", "--seed", "0",
              "--out", str(tmp_path), "--no-progress", "--evaluations", "1",
              "--selection-suite", "smoke", "--params", "shield:{horizon_s: 0.02, margin: 0.8}"])
    (run,) = (tmp_path / "ppo" / "QuarterCarSemiActive-v0").iterdir()
    with pytest.raises(ValueError, match="is shielded: its policy needs the env"):
        residual.load_policy(run)
    with pytest.raises(ValueError, match="shielded run: rl-baselines3-zoo cannot run its"):
        zoo.export_run(run, tmp_path / "zoo")
    assert seeds.agent_label(yaml.safe_load((run / "config.yml").read_text())) == "PPO+shield"


@pytest.mark.parametrize(("env_id", "name", "kwargs"), [
    (TRACTOR, "lqg", {}),
    ("suspension/Macpherson-v0", "adaptive_lqg", {"action_mode": "force"})])
def test_an_observers_latest_command_wins(env_id, name, kwargs):
    """Told a correction and then the guard's action (a guarded residual agent tells its base
    both), a controller that predicts with what was sent ends as if told the last one only —
    here its own action, so as if told nothing: its next actions equal an untold twin's."""
    import baselines

    env = gym.make(env_id, **kwargs)
    told, twin = (baselines.make(name, env, **baselines.REGISTRY[name].tuned_kwargs(env_id))
                  for _ in range(2))
    obs, _ = env.reset(seed=4)
    for pair in (told, twin):  # allocates and resets the rows
        pair.predict(obs, episode_start=True)
    obs = env.step(np.zeros(1))[0]
    for _ in range(40):
        action = told.act(np.asarray(obs, dtype=float)[None])
        np.testing.assert_array_equal(action, twin.act(np.asarray(obs, dtype=float)[None]))
        told.commanded(np.clip(action + 0.5, -1.0, 1.0))  # a correction...
        told.commanded(action)  # ...that the guard set back to the controller's own action
        obs = env.step(action[0].astype(np.float32))[0]
