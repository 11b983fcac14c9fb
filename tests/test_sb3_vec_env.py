"""The SB3 adapter over the batched env = make_vec_env's DummyVecEnv of Monitor-wrapped envs."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3 import PPO, SAC
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import (
    VecCheckNan,
    VecFrameStack,
    VecMonitor,
    VecNormalize,
)

from agents.vec_env import SuspensionSB3VecEnv, make_sb3_vec_env

N = 3
SHORT = {"duration_s": 0.3}  # 30 control steps


def _pair(env_id, kwargs, seed=11, n=N):
    adapter = make_sb3_vec_env(env_id, n, seed=seed, env_kwargs=kwargs)
    dummy = make_vec_env(env_id, n_envs=n, seed=seed, env_kwargs={"render_mode": None, **kwargs})
    return adapter, dummy


def _assert_same_info(a, b):
    if "metrics" not in a:
        # The single env reports its running metrics at every step; the adapter, as the
        # batched env, only in the step that ends the episode.
        assert "episode" not in b
        b = {k: v for k, v in b.items() if k != "metrics"}
    assert a.keys() == b.keys()
    for key in a:
        if key == "metrics":  # ride metrics: the last bit may differ between batch sizes
            assert a[key].keys() == b[key].keys()
            np.testing.assert_allclose([a[key][k] for k in a[key]],
                                       [b[key][k] for k in b[key]], rtol=1e-12, atol=0)
        elif key == "episode":
            assert a[key]["l"] == b[key]["l"]
            assert a[key]["r"] == pytest.approx(b[key]["r"], rel=1e-12, abs=1e-6), key
        else:  # terminal_observation, TimeLimit.truncated and every step signal: exact
            np.testing.assert_equal(a[key], b[key], err_msg=key)
            assert type(a[key]) is type(b[key]), key


@pytest.mark.parametrize(("env_id", "kwargs"), [
    ("suspension/QuarterCar-v0", SHORT),
    ("suspension/QuarterCar-v0", {**SHORT, "max_episode_steps": 17}),  # the time limit ends it
    ("suspension/FullCarSemiActive-v0", SHORT),
    ("suspension/TractorCabin-v0", SHORT),
])
def test_same_episodes_as_dummy_vec_env(env_id, kwargs):
    adapter, dummy = _pair(env_id, kwargs)
    assert adapter.observation_space == dummy.observation_space
    assert adapter.action_space == dummy.action_space
    np.testing.assert_array_equal(adapter.reset(), dummy.reset())
    assert adapter.reset_infos == dummy.reset_infos
    rng = np.random.default_rng(0)
    episodes = 0
    for _ in range(75):  # 2.5 episodes of 30 steps, 4.4 of 17
        actions = rng.uniform(-1.2, 1.2, (N, *adapter.action_space.shape)).astype(np.float32)
        obs_a, rew_a, done_a, infos_a = adapter.step(actions)
        obs_b, rew_b, done_b, infos_b = dummy.step(actions)
        np.testing.assert_array_equal(obs_a, obs_b)
        assert obs_a.dtype == obs_b.dtype and rew_a.dtype == rew_b.dtype
        np.testing.assert_array_equal(rew_a, rew_b)
        np.testing.assert_array_equal(done_a, done_b)
        for a, b in zip(infos_a, infos_b, strict=True):
            _assert_same_info(a, b)
        if done_a.any():
            episodes += 1
            assert done_a.all() and all(i["TimeLimit.truncated"] for i in infos_a)
            assert adapter.reset_infos == dummy.reset_infos
    assert episodes >= 2


def test_seed_reset_and_options_follow_dummy_vec_env():
    env_id = "suspension/QuarterCar-v0"
    adapter, dummy = _pair(env_id, SHORT, seed=None)
    for venv in (adapter, dummy):  # seed() then reset(): row i gets seed + i, used once
        assert venv.seed(4) == [4, 5, 6]
    np.testing.assert_array_equal(adapter.reset(), dummy.reset())
    np.testing.assert_array_equal(adapter.reset(), dummy.reset())  # no seed: Generators go on
    options = [{"road": "C", "speed_kmh": 30.0}, {}, {"speed_kmh": 50.0}]
    for venv in (adapter, dummy):
        venv.seed(9)
        venv.set_options(options)
    np.testing.assert_array_equal(adapter.reset(), dummy.reset())
    assert adapter.reset_infos == dummy.reset_infos
    assert adapter.reset_infos[0] == {"road_profile": "C", "speed_kmh": 30.0}
    actions = np.zeros((N, 1), dtype=np.float32)
    for _ in range(31):
        out_a, out_b = adapter.step(actions), dummy.step(actions)
        np.testing.assert_array_equal(out_a[0], out_b[0])
    # Options are used once: the autoreset drew this episode's road and speed afresh.
    assert adapter.reset_infos == dummy.reset_infos


def test_attributes_wrappers_and_errors():
    venv = make_sb3_vec_env("suspension/QuarterCar-v0", N, seed=0, env_kwargs=SHORT)
    assert venv.venv.num_envs == N and venv.get_attr("num_envs") == [N] * N
    assert venv.get_attr("control_dt") == [0.01] * N
    assert venv.get_attr("env_id", indices=[1]) == ["suspension/QuarterCar-v0"]
    assert venv.get_attr("render_mode") == [None] * N and venv.render_mode is None
    assert venv.has_attr("params") and not venv.has_attr("no_such_attribute")
    np.testing.assert_array_equal(venv.env_method("action_for_force", 100.0, indices=[0, 2]),
                                  [venv.venv.action_for_force(100.0)] * 2)
    venv.set_attr("custom", 3)
    assert venv.get_attr("custom") == [3] * N
    with pytest.raises(ValueError, match="indices=None"):
        venv.set_attr("custom", 4, indices=[0])
    assert venv.env_is_wrapped(Monitor) == [True] * N
    assert venv.env_is_wrapped(VecMonitor) == [False] * N  # type: ignore[arg-type]
    with pytest.warns(UserWarning, match="render_mode"):
        assert venv.render() is None
    with pytest.raises(RuntimeError, match="reset"):
        venv.step(np.zeros((N, 1), dtype=np.float32))
    venv.reset()
    with pytest.raises(ValueError, match="shape"):
        venv.step(np.zeros((N, 2), dtype=np.float32))
    with pytest.raises(ValueError, match="finite"):
        venv.step(np.full((N, 1), np.nan, dtype=np.float32))
    wrapped = VecNormalize(VecFrameStack(VecCheckNan(venv, raise_exception=True), n_stack=4))
    assert wrapped.reset().shape == (N, 4 * venv.observation_space.shape[0])
    for _ in range(35):
        wrapped.step(np.zeros((N, 1), dtype=np.float32))
    with pytest.raises(TypeError, match="SuspensionVectorEnv"):
        SuspensionSB3VecEnv(gym.make("suspension/QuarterCar-v0"))  # type: ignore[arg-type]
    wrapped.close()


def _model(algo, venv):
    venv = VecNormalize(VecFrameStack(venv, n_stack=4), gamma=0.98)
    common = {"gamma": 0.98, "seed": 5, "device": "cpu", "policy_kwargs": {"net_arch": [16, 16]}}
    if algo == "ppo":
        return PPO("MlpPolicy", venv, n_steps=64, batch_size=64, n_epochs=2, **common)
    return SAC("MlpPolicy", venv, learning_starts=64, batch_size=32, **common)


@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_training_on_the_adapter_is_training_on_make_vec_env(algo):
    """The same seed gives the same policy: the episode ends (terminal observation, timeout
    bootstrap, VecNormalize/VecFrameStack resets) go through SB3 identically."""
    models = []
    for venv in _pair("suspension/QuarterCar-v0", SHORT, seed=5, n=2):
        model = _model(algo, venv)  # seeds the global RNGs: build and train one after the other
        model.learn(total_timesteps=256)  # 8 episodes
        assert model.num_timesteps == 256
        models.append(model)
    (p, q) = (m.policy.state_dict() for m in models)
    for name in p:
        assert np.array_equal(p[name].numpy(), q[name].numpy()), name
    assert [e["l"] for e in models[0].ep_info_buffer] == [30] * 8
    assert ([e["r"] for e in models[0].ep_info_buffer]
            == pytest.approx([e["r"] for e in models[1].ep_info_buffer], abs=1e-6))


def test_evaluate_policy_reads_the_monitor_episodes():
    results = []
    for venv in _pair("suspension/QuarterCar-v0", SHORT, seed=2, n=2):
        model = PPO("MlpPolicy", venv, n_steps=32, seed=0, device="cpu",
                    policy_kwargs={"net_arch": [8]})
        results.append(evaluate_policy(model, venv, n_eval_episodes=4, return_episode_rewards=True,
                                       warn=False))
    (ret_a, len_a), (ret_b, len_b) = results
    assert len_a == len_b == [30] * 4
    np.testing.assert_allclose(ret_a, ret_b, rtol=1e-12, atol=1e-6)
