"""PID-Lagrangian constrained PPO and SAC (agents/constrained.py; Stooke, Achiam & Abbeel 2020):
the multiplier's update by hand, the penalty where each algorithm learns from it, a small
constrained problem solved inside its limit, and the run's plumbing (CLI, YAML, run folder)."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
import torch
import yaml
from stable_baselines3 import PPO, SAC
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.vec_env import VecNormalize

from agents import cli, training
from agents.constrained import (
    CostReplayBuffer,
    Lagrangian,
    LagrangianSettings,
    PIDLagrangian,
    parse_gains,
)

# -------------------------------------------------------------------------- the multiplier


def test_lambda_rises_while_the_cost_exceeds_the_limit_and_falls_to_zero_below():
    pid = PIDLagrangian(LagrangianSettings(cost_limit=1.0, kp=0.5, ki=0.2, kd=0.1))
    assert pid.value == 0.0
    above = [pid.update(3.0) for _ in range(5)]
    assert np.all(np.diff(above) > 0) and above[0] > 0
    below = [pid.update(0.0) for _ in range(20)]
    assert below[0] < above[-1] and np.all(np.diff(below) <= 0)
    assert below[-1] == 0.0 and min(below) >= 0.0 and pid.integral == 0.0  # never negative


def test_pid_terms_match_a_hand_computation():
    s = LagrangianSettings(cost_limit=2.0, kp=0.5, ki=0.25, kd=1.0, lambda_init=0.1,
                           lambda_max=10.0)
    pid = PIDLagrangian(s)
    assert pid.value == 0.1  # before any measurement
    # J    Δ     I = clip(I + ki·Δ)     D = (J − J_prev)+    λ = kp·Δ + I + kd·D
    # 4    2     0.1 + 0.5  = 0.6       0 (first update)     1.0 + 0.6        = 1.6
    # 5    3     0.6 + 0.75 = 1.35      1                    1.5 + 1.35 + 1   = 3.85
    # 3    1     1.35 + 0.25 = 1.6      0 (a fall)           0.5 + 1.6        = 2.1
    # 0   −2     1.6 − 0.5  = 1.1       0                    −1 + 1.1         = 0.1
    # 0   −2     1.1 − 0.5  = 0.6       0                    −1 + 0.6 → 0     = 0
    for cost, lam, integral in ((4, 1.6, 0.6), (5, 3.85, 1.35), (3, 2.1, 1.6), (0, 0.1, 1.1),
                                (0, 0.0, 0.6)):
        assert pid.update(cost) == pytest.approx(lam, abs=1e-12)
        assert pid.integral == pytest.approx(integral, abs=1e-12)
    # lambda_max caps λ and the integral (anti-windup): λ falls at the first cost below.
    assert pid.update(1000.0) == 10.0 and pid.integral == 10.0
    assert pid.update(0.0) == pytest.approx(-1 + 9.5)


def test_pure_integral_is_gradient_ascent_on_lambda():
    pid = PIDLagrangian(LagrangianSettings(cost_limit=0.5, kp=0.0, ki=0.1, kd=0.0))
    for cost in (1.5, 2.5, 0.0):
        before = pid.value
        assert pid.update(cost) == pytest.approx(max(before + 0.1 * (cost - 0.5), 0.0))


@pytest.mark.parametrize("hp, message", [
    ({"cost_limit": -1}, "cost_limit must be a finite number >= 0, got -1.0"),
    ({"cost_limit": math.nan}, "cost_limit must be a finite number >= 0"),
    ({"cost_limit": "1"}, "cost_limit must be a number, got '1'"),
    ({"cost_limit": True}, "cost_limit must be a number"),
    ({"cost_limit": 1, "lagrangian": {"kp": -0.1}}, "kp must be a finite number >= 0"),
    ({"cost_limit": 1, "lagrangian": {"ki": math.inf}}, "ki must be a finite number >= 0"),
    ({"cost_limit": 1, "lagrangian": {"kd": -1}}, "kd must be a finite number >= 0"),
    ({"cost_limit": 1, "lagrangian": {"lambda_init": -1}}, "lambda_init must be a finite "
                                                           "number >= 0"),
    ({"cost_limit": 1, "lagrangian": {"lambda_max": 0}}, "lambda_max must be a finite "
                                                         "number > 0"),
    ({"cost_limit": 1, "lagrangian": {"lambda_init": 5, "lambda_max": 2}},
     r"lambda_init must lie in \[0, lambda_max = 2.0\], got 5.0"),
    ({"cost_limit": 1, "lagrangian": {"kq": 1}}, r"lagrangian: unknown key\(s\) \['kq'\]; "
                                                 "valid: kp, ki, kd, lambda_init, lambda_max"),
    ({"cost_limit": 1, "lagrangian": [1, 2]}, "lagrangian must be a mapping"),
    ({"lagrangian": {"kp": 1}}, "lagrangian needs cost_limit"),
])
def test_bad_settings_name_the_parameter_and_its_range(hp, message):
    with pytest.raises(ValueError, match=message):
        LagrangianSettings.from_hyperparams(hp)


def test_settings_from_a_hyperparameter_entry():
    assert LagrangianSettings.from_hyperparams({"gamma": 0.98}) is None  # unconstrained
    s = LagrangianSettings.from_hyperparams({"cost_limit": 0, "lagrangian": {"ki": 0.5}})
    assert s == LagrangianSettings(cost_limit=0.0, kp=1.0, ki=0.5, kd=0.0, lambda_init=0.0,
                                   lambda_max=1000.0)
    assert parse_gains(["kp:0.5", "kd:2"]) == {"kp": 0.5, "kd": 2.0}
    for bad in ("kp", "kx:1", "kp:fast"):
        with pytest.raises(ValueError, match="--lagrangian"):
            parse_gains([bad])


# ------------------------------------------------------------------- a constrained problem


class Choice(gym.Env):
    """Ten steps of a 1-D choice: reward a ∈ [−1, 1], cost 1 when a > 0.5. Unconstrained, the
    best policy takes a = 1 (episode cost 10); under an episode cost limit of 1 a
    deterministic policy must stay at a ≤ 0.5 (cost 0, return ≤ 5)."""

    observation_space = gym.spaces.Box(0.0, 1.0, (1,), np.float32)
    action_space = gym.spaces.Box(-1.0, 1.0, (1,), np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.t = 0
        return np.zeros(1, np.float32), {}

    def step(self, action):
        a = float(np.clip(action[0], -1.0, 1.0))
        self.t += 1
        cost = float(a > 0.5)
        return (np.array([self.t / 10], np.float32), a, False, self.t >= 10,
                {"cost": cost, "costs": {"endstop": cost}})


HP = {"ppo": dict(n_steps=64, batch_size=64, learning_rate=1e-3),
      "sac": dict(learning_starts=200, batch_size=64, learning_rate=1e-3, gradient_steps=1,
                  buffer_size=5000)}
STEPS = {"ppo": 8000, "sac": 3000}


def _train_choice(algo, cost_limit, seed=0):
    """``algo`` on :class:`Choice` through the pipeline of ``train`` (the cost wrapper, then
    VecNormalize of observations and rewards); returns the model, the normaliser and the
    constraint (``None`` unconstrained)."""
    torch.set_num_threads(1)
    venv = make_vec_env(Choice, n_envs=4, seed=seed)
    lagrangian = None if cost_limit is None else Lagrangian(LagrangianSettings(cost_limit))
    if lagrangian is not None:
        venv = lagrangian.wrap(venv)
    venv = VecNormalize(venv, gamma=0.99)
    model = {"ppo": PPO, "sac": SAC}[algo]("MlpPolicy", venv, seed=seed, device="cpu",
                                           policy_kwargs={"net_arch": [16, 16]}, **HP[algo])
    callbacks = [] if lagrangian is None else [lagrangian.attach(model)]
    model.learn(STEPS[algo], callback=callbacks)
    return model, venv, lagrangian


def _episode(model, norm):
    """The deterministic policy's episode return and cost (the env is deterministic: these
    are its expectations)."""
    env = Choice()
    obs, _ = env.reset(seed=0)
    ret = cost = 0.0
    done = False
    while not done:
        action, _ = model.predict(norm.normalize_obs(obs[None]), deterministic=True)
        obs, reward, _, done, info = env.step(action[0])
        ret, cost = ret + reward, cost + info["cost"]
    return ret, cost


@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_constrained_policy_ends_inside_the_limit_where_the_unconstrained_one_does_not(algo,
                                                                                       tmp_path):
    free, free_norm, _ = _train_choice(algo, None)
    _, free_cost = _episode(free, free_norm)
    assert free_cost > 1.0  # the unconstrained policy takes the costly reward (measured: 10)
    model, norm, lagrangian = _train_choice(algo, 1.0)
    ret, cost = _episode(model, norm)
    assert cost <= 1.0  # measured: 0, for seeds 0-3 of both algorithms
    history = lagrangian.history
    assert history["episode_cost"][0] > 1.0 and max(history["lagrange_multiplier"]) > 0.0
    if algo == "ppo":
        # It still earns reward inside the limit (measured, seeds 0-3: 0.17-1.44; a = −1
        # would be −10), and its stochastic policy ends at the limit, where the Lagrangian
        # settles (the last ten updates' episode cost, measured: 0.88-1.04).
        assert ret > 0.0 and np.mean(history["episode_cost"][-10:]) <= 1.25
    else:
        # SAC's entropy bonus keeps its stochastic policy wide, so meeting the limit in
        # training moves its mean further below 0.5 (measured, seeds 0-3: return −2.3 to
        # −2.8, λ 55-74, still rising at 3000 steps).
        assert ret > -5.0
    if algo == "sac":  # the penalty was served from the replay buffer, at λ now
        buffer = model.replay_buffer
        assert isinstance(buffer, CostReplayBuffer) and buffer.costs.sum() > 0
        batch = buffer.sample(256)  # no env: the rewards as stored, penalised
        lam = lagrangian.multiplier.value
        served = set(np.round(batch.rewards.numpy().ravel(), 5))
        expected = np.round(((buffer.raw_rewards - lam * buffer.costs) / (1 + lam)).ravel(), 5)
        assert served <= set(expected)
    model.save(tmp_path / "model.zip")  # an ordinary model: nothing of the constraint in it
    loaded = type(model).load(tmp_path / "model.zip", device="cpu")
    if algo == "sac":
        assert type(loaded.replay_buffer) is ReplayBuffer


def test_replay_buffer_serves_the_penalty_of_the_lambda_current_at_sampling():
    space = gym.spaces.Box(-10.0, 10.0, (1,), np.float32)
    settings = LagrangianSettings(cost_limit=0.0, lambda_init=1.0)
    pid = PIDLagrangian(settings)
    buffer = CostReplayBuffer(4, space, space, device="cpu", multiplier=pid)
    for i, (reward, cost) in enumerate(((1.0, 0.0), (2.0, 1.0), (3.0, 0.0), (4.0, 2.0))):
        buffer.add(np.array([[i]]), np.array([[i]]), np.array([[0.0]]), np.array([reward]),
                   np.array([False]), [{"cost": cost}])
    raw, costs = np.array([1.0, 2.0, 3.0, 4.0]), np.array([0.0, 1.0, 0.0, 2.0])
    for lam in (1.0, 3.0, 0.0):
        pid.value = lam
        batch = buffer.sample(64)
        index = batch.observations.numpy().ravel().astype(int)
        np.testing.assert_allclose(batch.rewards.numpy().ravel(),
                                   ((raw - lam * costs) / (1 + lam))[index], rtol=1e-6)


# ------------------------------------------------------------------------ the run plumbing

ENV_ID = "suspension/QuarterCar-v0"
# 20 ms control steps (500 per episode), so a few thousand steps finish episodes and update λ.
QUICK = ["--n-envs", "2", "--no-progress", "--evaluations", "2", "--selection-suite", "smoke",
         "--verbose", "0"]


def test_cost_limit_reaches_the_config_the_curves_and_tensorboard(tmp_path):
    cli.main(["train", "ppo", ENV_ID, "--out", str(tmp_path), *QUICK, "--timesteps", "2000",
              "--cost-limit", "0.5", "--lagrangian", "kp:2", "lambda_init:0.25",
              "--params", "n_steps:64", "batch_size:64", "env_kwargs:{control_dt: 0.02}",
              "--tensorboard-log", str(tmp_path / "tb")])
    [run] = (tmp_path / "ppo" / "QuarterCar-v0").iterdir()
    config = yaml.safe_load((run / "config.yml").read_text())
    assert config["hyperparams"]["cost_limit"] == 0.5
    assert config["hyperparams"]["lagrangian"] == {"kp": 2.0, "lambda_init": 0.25}
    assert config["overrides"]["cost_limit"] == 0.5  # its own run folder, by the digest
    assert {k: v for k, v in config["constraint"].items() if k != "method"} == {
        "cost_limit": 0.5, "kp": 2.0, "ki": 1.0, "kd": 0.0, "lambda_init": 0.25,
        "lambda_max": 1000.0}
    assert "Stooke" in config["constraint"]["method"]
    assert "--cost-limit 0.5 --lagrangian kp:2.0 lambda_init:0.25" in config["command"]
    # λ's history: each update is the PID of the measured episode costs, replayed by hand.
    history = np.load(run / "constraint.npz")
    assert len(history["timesteps"]) >= 2 and np.all(history["episodes"] == 2)
    replay = PIDLagrangian(LagrangianSettings.from_hyperparams(config["hyperparams"]))
    np.testing.assert_array_equal([replay.update(c) for c in history["episode_cost"]],
                                  history["lagrange_multiplier"])
    curve = np.load(run / "evaluations.npz")
    assert {"lagrange_multiplier", "train_episode_cost"} <= set(curve.files)
    assert curve["lagrange_multiplier"][-1] == history["lagrange_multiplier"][-1]
    assert curve["train_episode_cost"][-1] == history["episode_cost"][-1]
    [events] = (tmp_path / "tb").rglob("events.out.tfevents.*")
    assert b"constraint/lambda" in events.read_bytes()
    assert b"constraint/episode_cost" in events.read_bytes()
    agent = training.TrainedAgent.load(run)  # an ordinary PPO policy
    assert type(agent.model) is PPO
    with gym.make(ENV_ID, control_dt=0.02) as env:
        action, _ = agent.predict(env.reset(seed=0)[0])
        assert env.action_space.contains(action)


def test_unconstrained_runs_are_written_as_before(tmp_path, monkeypatch):
    # an entry without cost_limit (the shipped YAML constrains every env)
    entry = training.load_hyperparams("ppo", ENV_ID)
    del entry["cost_limit"]
    (tmp_path / "ppo.yml").write_text(yaml.safe_dump({ENV_ID: entry}))
    monkeypatch.setattr(training, "HYPERPARAMS_DIR", tmp_path)
    cli.main(["train", "ppo", ENV_ID, "--out", str(tmp_path), *QUICK, "--timesteps", "64",
              "--n-envs", "1"])
    run = tmp_path / "ppo" / "QuarterCar-v0" / "seed0"
    config = yaml.safe_load((run / "config.yml").read_text())
    assert "constraint" not in config and "cost_limit" not in config["hyperparams"]
    assert "--cost-limit" not in config["command"] and not (run / "constraint.npz").exists()
    assert set(np.load(run / "evaluations.npz").files) == {
        "timesteps", "a_w", "endstop_contacts", "rms_acc", "endstop_reference_contacts"}


def test_the_yaml_keys_are_run_keys_and_the_cli_gains_merge_into_them(tmp_path, monkeypatch):
    entry = training.load_hyperparams("ppo", ENV_ID)
    entry.update(cost_limit=2, lagrangian={"kp": 0.5, "ki": 0.1})
    (tmp_path / "ppo.yml").write_text(yaml.safe_dump({ENV_ID: entry}))
    monkeypatch.setattr(training, "HYPERPARAMS_DIR", tmp_path)
    hp, overrides, _ = training.plan_run("ppo", ENV_ID, 0, tmp_path / "runs")
    assert LagrangianSettings.from_hyperparams(hp) == LagrangianSettings(2.0, kp=0.5, ki=0.1)
    assert overrides == {} and {"cost_limit", "lagrangian"} <= set(training._RUN_KEYS)
    hp, overrides, _ = training.plan_run("ppo", ENV_ID, 0, tmp_path / "runs",
                                         lagrangian={"ki": 0.3})
    assert overrides == {"lagrangian": {"kp": 0.5, "ki": 0.3}}
    hp, overrides, _ = training.plan_run("ppo", ENV_ID, 0, tmp_path / "runs",
                                         params=["cost_limit:0", "lagrangian:{kd: 1}"])
    assert LagrangianSettings.from_hyperparams(hp) == LagrangianSettings(0.0, kd=1.0)


@pytest.mark.parametrize("argv, message", [
    (["--cost-limit", "-1"], "cost_limit must be a finite number >= 0, got -1.0"),
    (["--cost-limit", "nan"], "cost_limit must be a finite number >= 0"),
    # the shipped YAML sets a cost_limit on every env: gains without one need it removed
    (["--params", "cost_limit:null", "--lagrangian", "kp:1"], "lagrangian needs cost_limit"),
    (["--cost-limit", "1", "--lagrangian", "kq:1"], "--lagrangian takes KEY:VALUE pairs"),
    (["--cost-limit", "1", "--lagrangian", "lambda_max:0"], "lambda_max must be a finite "
                                                            "number > 0"),
    (["--cost-limit", "1", "--params", "cost_limit:2"], "cost_limit is given twice"),
])
def test_bad_constraints_are_usage_errors_before_training(argv, message, tmp_path, capsys):
    with pytest.raises(SystemExit):
        cli.main(["train", "sac", ENV_ID, "--out", str(tmp_path), *QUICK, *argv])
    assert message in capsys.readouterr().err
    assert not tmp_path.exists() or not any(tmp_path.iterdir())
