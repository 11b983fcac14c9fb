"""Residual agents (agents/residual.py): a learned correction on a reference controller.

Checked against the base controller run alone (a zero correction is that controller, to the
bit) and between the two implementations of the same arithmetic (the training env
``ResidualVecEnv`` and the scoring policy ``ResidualPolicy``)."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
import yaml

import baselines
from agents import cli, residual, seeds, training, zoo
from agents.vec_env import make_sb3_vec_env
from suspension_env import evaluation
from suspension_env.rollout import ConstantPolicy

QCSA = "suspension/QuarterCarSemiActive-v0"
TRACTOR = "suspension/TractorCabin-v0"


class _TanhPolicy:
    """A fixed, deterministic 'agent': tanh of a seeded linear map of its observation."""

    def __init__(self, d: int, n: int) -> None:
        self.w = np.random.default_rng(7).normal(scale=0.5, size=(d, n))

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        return np.tanh(np.asarray(obs, dtype=float) @ self.w).astype(np.float32)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        return self(observation), state


@pytest.mark.parametrize(("value", "match"), [
    ({"controller": "nope"}, "residual controller must be one of"),
    ({"controller": "skyhook", "scale": 0.0}, r"residual scale must be a number in \(0.0, 2.0\]"),
    ({"controller": "skyhook", "scale": 3}, "residual scale"),
    ({"controller": "skyhook", "gain": 1}, r"unknown key\(s\) \['gain'\]"),
    ("skyhook", "must be a mapping with a controller"),
])
def test_bad_residual_settings_are_refused_by_name(value, match):
    with pytest.raises(ValueError, match=match):
        residual.ResidualSettings.from_hyperparams({"residual": value})


def test_the_action_sent_is_the_base_plus_the_scaled_correction_clipped():
    base = np.array([[0.2], [0.9], [-0.8]])
    sent = residual.combine(base, np.array([[0.5], [1.0], [-3.0]]), 0.5)
    np.testing.assert_allclose(sent, [[0.45], [1.0], [-1.0]], rtol=1e-6)


@pytest.mark.parametrize(("env_id", "name"), [(QCSA, "skyhook"), (TRACTOR, "lqg")])
def test_a_zero_correction_rides_exactly_as_the_base_controller(env_id, name):
    kwargs = baselines.REGISTRY[name].configuration(env_id)
    settings = residual.ResidualSettings(name)
    alone = evaluation.evaluate(None, env_id, "smoke", env_kwargs=kwargs,
                                make_policy=settings.base).aggregate
    zero = evaluation.evaluate(None, env_id, "smoke", env_kwargs=kwargs, make_policy=lambda env: (
        residual.ResidualPolicy(ConstantPolicy(np.zeros(1)), settings.base(env), 0.5))).aggregate
    assert zero == alone


@pytest.mark.parametrize(("env_id", "name"), [(QCSA, "skyhook"), (TRACTOR, "lqg")])
def test_the_training_env_and_the_scoring_policy_drive_the_same_episode(env_id, name):
    """ResidualVecEnv (what PPO trains in) and ResidualPolicy (what the leaderboard runs) give
    the same observations, step for step, under the same agent on the same seeded roads;
    the tractor's LQG checks that its observer is told the corrected action both ways."""
    settings = residual.ResidualSettings(name, scale=0.7)
    kwargs = {**settings.env_kwargs(env_id), "duration_s": 1.0}
    n, steps = 3, 60
    train_env = residual.ResidualVecEnv(make_sb3_vec_env(env_id, n, 11, kwargs), settings)
    agent = _TanhPolicy(train_env.observation_space.shape[0], 1)
    trained = [train_env.reset()]
    for _ in range(steps):
        trained.append(train_env.step(agent(trained[-1]))[0])
    venv = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point", **kwargs)
    policy = residual.ResidualPolicy(agent, settings.base(venv), settings.scale)
    obs, _ = venv.reset(seed=[11 + i for i in range(n)])
    start = np.ones(n, bool)
    for k in range(steps + 1):
        action, _ = policy.predict(obs, episode_start=start)
        np.testing.assert_array_equal(trained[k][:, :-1], obs.astype(np.float32))
        start[:] = False
        obs = venv.step(action)[0]


def test_a_residual_run_takes_its_base_controllers_configuration(tmp_path):
    hp, overrides, _ = training.plan_run(
        "ppo", "suspension/Macpherson-v0", 0, tmp_path, ["residual:{controller: skyhook}"])
    assert overrides == {"residual": {"controller": "skyhook"}}
    # skyhook drives the CVD with force commands on the accelerometer (baselines.classic)
    assert hp["env_kwargs"]["action_mode"] == "force"
    assert hp["env_kwargs"]["observation"] == "sensors"
    with pytest.raises(ValueError, match=r"action_mode='damping'.*drives.*action_mode='force'"):
        training.plan_run("ppo", "suspension/Macpherson-v0", 0, tmp_path,
                          ["residual:{controller: skyhook}",
                           "env_kwargs:{action_mode: damping}"])
    with pytest.raises(ValueError, match="does not apply to suspension/QuarterCar-v0"):
        training.plan_run("ppo", "suspension/QuarterCar-v0", 0, tmp_path,
                          ["residual:{controller: skyhook}"])


def train_and_score(tmp_path, *params):
    """A 512-step PPO run on QuarterCarSemiActive-v0 with ``params``, its config, the a_w
    its training recorded for the kept policy on the smoke suite, and the run folder scored
    there again by :func:`agents.residual.load_policy`."""
    cli.main(["train", "ppo", QCSA, "--timesteps", "512", "--n-envs", "2", "--seed", "1",
              "--out", str(tmp_path), "--no-progress", "--evaluations", "1",
              "--selection-suite", "smoke", "--params", *params])
    (run,) = (tmp_path / "ppo" / "QuarterCarSemiActive-v0").iterdir()
    config = yaml.safe_load((run / "config.yml").read_text())
    log = np.load(run / "evaluations.npz")
    kept = np.flatnonzero(log["timesteps"] == config["selected_at_timestep"])[0]
    kwargs = training.scoring_env_kwargs(config["hyperparams"]["env_kwargs"])
    result = evaluation.evaluate(None, QCSA, "smoke", env_kwargs=kwargs,
                                 make_policy=lambda env: residual.load_policy(run, env))
    return run, config, log["a_w"][kept], result


def test_a_residual_run_folder_scores_as_training_recorded_and_is_named_for_its_base(
        tmp_path, monkeypatch):
    run, config, recorded, result = train_and_score(tmp_path, "residual:{controller: skyhook}")
    assert config["hyperparams"]["residual"] == {"controller": "skyhook"}
    assert "--params 'residual:{controller: skyhook}'" in config["command"]
    assert result.aggregate["a_w"] == recorded
    with pytest.raises(ValueError, match="residual on skyhook: its policy needs the env"):
        residual.load_policy(run)
    with pytest.raises(ValueError, match=r"residual run.*cannot run its base controller"):
        zoo.export_run(run, tmp_path / "zoo")
    assert seeds.agent_label(config) == "skyhook+PPO"
    # shipped under agents/trained/ppo-residual/, it enters the leaderboard under that name
    from agents import leaderboard

    shipped = tmp_path / "trained"
    (shipped / "ppo-residual" / "QuarterCarSemiActive-v0").mkdir(parents=True)
    run.rename(shipped / "ppo-residual" / "QuarterCarSemiActive-v0" / "seed1")
    monkeypatch.setattr(seeds, "TRAINED_DIR", shipped)
    (entry,) = leaderboard.agent_entries(QCSA, guarded=False)
    assert entry.name == "skyhook+PPO (seed1)"
    again = evaluation.evaluate(None, QCSA, "smoke", env_kwargs=entry.env_kwargs,
                                make_policy=entry.make_policy)
    assert again.aggregate["a_w"] == recorded


def test_the_bases_training_contact_rate_counts_the_episodes_costs():
    """training_contact_rate (the episodes' end-stop metrics) against the sum of the steps'
    ``info["cost"]`` of the same episodes, driven by hand."""
    kwargs = {"road_classes": ["E"], "speed_kmh": [100.0, 130.0], "duration_s": 2.0}
    rate = residual.training_contact_rate(QCSA, "skyhook", kwargs, batches=2, rows=8, seed=5)
    settings = residual.ResidualSettings("skyhook")
    total = 0.0
    for k in range(2):
        venv = gym.make_vec(QCSA, num_envs=8, vectorization_mode="vector_entry_point",
                            **kwargs, **settings.env_kwargs(QCSA))
        base = settings.base(venv)
        obs, _ = venv.reset(seed=5 + 8 * k)
        start, done = np.ones(8, bool), np.zeros(8, bool)
        while not done.all():
            action, _ = base.predict(obs, episode_start=start)
            obs, _, term, trunc, info = venv.step(action)
            total += info["cost"].sum()
            start[:], done = False, term | trunc
    assert rate == total / 16 and rate > 0


def test_the_guard_tells_a_residual_agents_base_what_it_sent():
    """GuardedPolicy around a policy with ``commanded`` (a residual agent) passes on the
    guarded action where the guard overrode it, so the base's observer predicts with it."""
    from baselines.guard import GuardedPolicy

    class Recording(ConstantPolicy):
        def __init__(self, action):
            super().__init__(action)
            self.told: list[np.ndarray] = []

        def commanded(self, action):
            self.told.append(np.array(action))

    venv = gym.make_vec(QCSA, num_envs=2, vectorization_mode="vector_entry_point",
                        road_classes=["E"], speed_kmh=[120.0, 130.0], duration_s=2.0)
    policy = Recording(np.full((2, 1), -1.0))  # the softest damping: the stroke grows
    guarded = GuardedPolicy(policy, venv, horizon_s=0.1, margin=0.5)
    obs, _ = venv.reset(seed=3)
    sent = []
    for k in range(150):
        action, _ = guarded.predict(obs, episode_start=np.full(2, k == 0))
        sent.append(action)
        obs = venv.step(action)[0]
    overridden = [a for a in sent if np.any(a != -1.0)]
    assert overridden and len(policy.told) == len(overridden)
    for told, action in zip(policy.told, overridden, strict=True):
        np.testing.assert_array_equal(told.astype(np.float32), action)
