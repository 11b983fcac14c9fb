"""Reliability of the envs: one episode length, metrics on every truncation, pickling, finite
states and a substep integration that is stable for the parameters it is given."""

from __future__ import annotations

import math
import pickle
import re

import gymnasium as gym
import numpy as np
import pytest

import suspension_env
from suspension_env import metrics
from suspension_env.actuators import tractor_rear_damper
from suspension_env.envs import base, stability
from suspension_env.plants.quarter_car import QuarterCarParams
from suspension_env.plants.tractor import TractorParams

ENV_IDS = suspension_env.ENV_IDS


def _run_to_end(env, seed=0, action=None):
    """Step ``env`` from ``reset(seed)`` until it ends: (steps, last info, acc record)."""
    env.reset(seed=seed)
    a = np.zeros(env.action_space.shape) if action is None else action
    acc, n = [], 0
    while True:
        _, _, terminated, truncated, info = env.step(a)
        n += 1
        acc.append(info["acc_substeps"])
        if terminated or truncated:
            return n, info, np.concatenate(acc)


# ------------------------------------------------------------------------ episode length
def test_nothing_registers_a_time_limit():
    for env_id in ENV_IDS:
        assert gym.spec(env_id).max_episode_steps is None
        assert not isinstance(gym.make(env_id), gym.wrappers.TimeLimit)


@pytest.mark.parametrize(("kwargs", "steps"), [
    ({"duration_s": 10.5}, 1050),  # longer than the 1000 steps that used to be registered
    ({"duration_s": 0.2, "control_dt": 0.005}, 40),  # a faster control rate, the same 0.2 s
    ({"duration_s": 0.3, "control_dt": 0.02, "physics_dt": 0.002}, 15),
])
def test_duration_s_is_the_episode_length_single_and_vector(kwargs, steps):
    env_id = "suspension/QuarterCar-v0"
    n, info, acc = _run_to_end(gym.make(env_id, **kwargs))
    assert n == steps and info["metrics"]["steps"] == steps
    # The physics-rate record spans duration_s exactly.
    physics_dt = kwargs.get("physics_dt", 0.001)
    assert len(acc) * physics_dt == pytest.approx(kwargs["duration_s"], rel=1e-12)
    vec = gym.make_vec(env_id, num_envs=2, vectorization_mode="vector_entry_point", **kwargs)
    vec.reset(seed=0)
    for k in range(1, steps + 1):
        *_, truncated, v_info = vec.step(np.zeros(vec.action_space.shape))
        assert truncated.all() == (k == steps) and truncated.any() == (k == steps)
    assert np.all(v_info["metrics"]["steps"] == steps)
    assert v_info["metrics"]["a_w"][0] == info["metrics"]["a_w"]


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_a_time_limit_truncation_carries_the_episode_metrics(env_id):
    limit = 17
    env = gym.make(env_id, duration_s=0.5, max_episode_steps=limit)
    action = np.full(env.action_space.shape, 0.3)
    n, info, acc = _run_to_end(env, seed=3, action=action)
    assert n == limit and info["metrics"]["steps"] == limit
    m = info["metrics"]
    # Against the whole-record functions of metrics.py on the record the steps returned.
    fs = 1.0 / env.unwrapped.physics_dt
    assert m["rms_acc"] == pytest.approx(math.sqrt(np.mean(acc**2)), rel=1e-9)
    assert m["peak_acc"] == pytest.approx(np.max(np.abs(acc)), rel=1e-12)
    weighted = metrics.frequency_weighted(acc, fs, "Wk")
    assert m["a_w"] == pytest.approx(math.sqrt(np.mean(weighted**2)), rel=1e-9)
    # The vector env applies the same limit itself: the same episode, the same metrics.
    vec = gym.make_vec(env_id, num_envs=1, vectorization_mode="vector_entry_point",
                       duration_s=0.5, max_episode_steps=limit)
    vec.reset(seed=3)
    for _ in range(limit):
        *_, truncated, v_info = vec.step(action[None])
    assert truncated[0] and v_info["_metrics"][0]
    assert {k: v[0] for k, v in v_info["metrics"].items()} == m


def test_metrics_are_the_episode_so_far_at_every_step():
    env = gym.make("suspension/TractorCabin-v0", duration_s=0.3)
    env.reset(seed=1)
    acc = []
    for k in range(1, 31):
        *_, info = env.step(np.array([0.5]))
        acc.append(info["acc_substeps"])
        assert info["metrics"]["steps"] == k
        assert info["metrics"]["rms_acc"] == pytest.approx(
            math.sqrt(np.mean(np.concatenate(acc) ** 2)), rel=1e-9)


# ------------------------------------------------------------------------------- pickling
@pytest.mark.parametrize("env_id", ENV_IDS)
def test_envs_pickle_and_the_copy_steps_identically(env_id):
    env = gym.make(env_id, duration_s=0.3, observation="sensors")
    pickle.loads(pickle.dumps(env))  # before reset
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (20, *env.action_space.shape))
    env.reset(seed=5)
    for a in actions[:8]:
        env.step(a)
    copy = pickle.loads(pickle.dumps(env))  # mid-episode: state, road, noise, sums
    for a in actions[8:]:
        expected, got = env.step(a), copy.step(a)
        np.testing.assert_equal(got, expected)
    np.testing.assert_equal(copy.reset(seed=9), env.reset(seed=9))


def test_vector_env_pickles_and_the_copy_steps_identically():
    vec = gym.make_vec("suspension/Macpherson-v0", num_envs=3,
                       vectorization_mode="vector_entry_point", duration_s=0.2)
    vec.reset(seed=0)
    vec.step(np.zeros((3, 1)))
    copy = pickle.loads(pickle.dumps(vec))
    for a in np.random.default_rng(1).uniform(-1, 1, (25, 3, 1)):  # across an autoreset
        np.testing.assert_equal(copy.step(a), vec.step(a))


# ------------------------------------------------- stability of the substep integration
def _bound(message, name):
    """The accepted bound the error message states for ``name`` (e.g. 'params.m_c >= 14.9')."""
    match = re.search(rf"{re.escape(name)} (>=|<=) ([0-9.e+-]+)", message)
    assert match, message
    return match.group(1), float(match.group(2))


def _tractor_error(**kwargs):
    with pytest.raises(ValueError) as excinfo:
        gym.make("suspension/TractorCabin-v0", **kwargs)
    return str(excinfo.value)


@pytest.mark.parametrize("m_c", [1.0, 5.0, 13.8])
def test_a_light_tractor_cabin_is_refused_at_make_with_the_accepted_range(m_c):
    message = _tractor_error(params=TractorParams(m_c=m_c))
    side, bound = _bound(message, "params.m_c")
    assert side == ">=" and "suspension/TractorCabin-v0" in message
    # Closed form (module docstring of envs/stability.py): the rear damper at c_max on the
    # cabin's mass at the rear corner, (1/m_c + L_cr²/I_c)⁻¹, is Adams–Bashforth 2 on
    # v̇ = −(c/m) v, stable for c·dt/m < 1; the mounts' springs move the bound by a few %.
    p, c_max = TractorParams(), tractor_rear_damper().c_max
    closed_form = 1.0 / (1.0 / (c_max * 0.001) - p.L_cr**2 / p.I_c)
    assert bound == pytest.approx(closed_form, rel=0.06)
    gym.make("suspension/TractorCabin-v0", params=TractorParams(m_c=1.01 * bound))
    _tractor_error(params=TractorParams(m_c=0.99 * bound))
    # The other way out it names: a smaller physics_dt.
    side, dt_bound = _bound(message, "physics_dt")
    assert side == "<=" and dt_bound < 0.001
    substeps = math.ceil(0.01 / dt_bound)
    gym.make("suspension/TractorCabin-v0", params=TractorParams(m_c=m_c),
             physics_dt=0.01 / substeps)


def test_the_stated_bound_is_where_the_simulation_really_diverges(monkeypatch):
    bound = _bound(_tractor_error(params=TractorParams(m_c=5.0)), "params.m_c")[1]
    monkeypatch.setattr(base, "check_substep_stability", lambda definition: None)
    hard = np.ones(1)  # c_max, the worst case
    # Below the bound (the check bypassed), the state grows until the step refuses it ...
    env = gym.make("suspension/TractorCabin-v0", params=TractorParams(m_c=0.7 * bound),
                   road="A", speed_kmh=10.0, duration_s=4.0)
    with pytest.raises(FloatingPointError, match=r"diverged in step \d+ .*state 'x\d'"):
        _run_to_end(env, action=hard)
    # ... above it, on the roughest default road, it stays a ride.
    env = gym.make("suspension/TractorCabin-v0", params=TractorParams(m_c=1.1 * bound),
                   road="E", speed_kmh=10.0, duration_s=4.0)
    n, info, acc = _run_to_end(env, action=hard)
    # A ride inside the travel (measured 3.3 mm of the ±50 mm): a growing state would reach
    # the end-stops within a few steps.
    travel = env.unwrapped.definition.travel_limit_m
    assert n == 400 and np.all(np.isfinite(acc)) and info["metrics"]["max_stroke"] < travel
    assert info["metrics"]["endstop_contacts"] == 0


def test_the_extreme_randomised_draw_is_checked_too():
    bound = _bound(_tractor_error(params=TractorParams(m_c=5.0)), "params.m_c")[1]
    params = TractorParams(m_c=1.2 * bound)
    gym.make("suspension/TractorCabin-v0", params=params, randomize={"mass": 0.1})
    message = _tractor_error(params=params, randomize={"mass": 0.5})
    assert "extreme draw of randomize (mass × 0.5)" in message


def test_a_light_wheel_is_refused_on_the_semi_active_cars():
    with pytest.raises(ValueError, match=r"params\.m_u >= [0-9.]+ \(given 2\)"):
        gym.make("suspension/QuarterCarSemiActive-v0", params=QuarterCarParams(m_u=2.0))


def test_every_default_env_is_stable_with_margin_of_its_own():
    for env_id in ENV_IDS:
        d = gym.make(env_id).unwrapped.definition
        # The margin (spectral radius of the worst substep map) is what the public check
        # compares with 1 without returning it: the private helper is the contract here.
        assert stability._worst(d, d.params).radius < 1.0


def test_a_non_finite_state_raises_naming_the_state():
    env = gym.make("suspension/QuarterCar-v0", duration_s=0.5)
    env.reset(seed=0)
    env.unwrapped.core.x[0, 1] = np.nan
    with pytest.raises(FloatingPointError, match=r"QuarterCar-v0: .*step 1 .*state 'z_s' = nan"):
        env.step(np.zeros(1))
