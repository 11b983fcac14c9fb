"""The envs' roads: one realisation in space whatever the physics step, and small buffers."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import suspension_env
from suspension_env.roads import ISO8608_BAND_CPM, interpolate_profile, profile_dx_m

STEPS = 300  # control steps compared: the whole 3 s episode at the default control_dt = 10 ms


def _episode(env_id: str, physics_dt: float, road: str) -> tuple[object, np.ndarray]:
    """A reset env at ``physics_dt`` and the road it reported at each control instant."""
    speed = {"speed_kmh": 10.0} if "Tractor" in env_id else {}  # reaches the bump at 5–9 m
    env = gym.make(env_id, road=road, physics_dt=physics_dt, duration_s=3.0, **speed).unwrapped
    env.reset(seed=3)
    action = np.zeros(env.action_space.shape, dtype=np.float32)
    reported = [env.step(action)[4]["road"] for _ in range(STEPS)]
    return env, np.array(reported)


@pytest.mark.parametrize("road", ["D", "bump", "paved_unpaved"])
@pytest.mark.parametrize("env_id", ["suspension/QuarterCar-v0", "suspension/FullCar-v0",
                                    "suspension/TractorCabin-v0"])
def test_the_road_under_a_wheel_does_not_depend_on_the_physics_step(env_id, road):
    fine, coarse = _episode(env_id, 0.0005, road), _episode(env_id, 0.001, road)
    (e_fine, road_fine), (e_coarse, road_coarse) = fine, coarse
    a, b = e_fine.core.ep, e_coarse.core.ep
    # The same tracks, on the same grid (set by the ISO 8608 band alone), from the same draws.
    np.testing.assert_array_equal(a.profile, b.profile)
    m = 6 if "FullCar" in env_id else 20  # samples per shortest wave
    assert a.layout.dx_m == b.layout.dx_m == pytest.approx(1 / (m * ISO8608_BAND_CPM[1]))
    np.testing.assert_array_equal(a.noise, b.noise)
    # Under every wheel at every physics instant of the 1 ms grid (every other 0.5 ms one), as
    # the kernels read it, and at the control instants they reported.
    rows, k = np.zeros(STEPS * 10, dtype=int), np.arange(STEPS * 10)
    np.testing.assert_allclose(a.wheel_heights(rows, 2 * k), b.wheel_heights(rows, k),
                               rtol=0, atol=1e-15)
    np.testing.assert_allclose(road_fine, road_coarse, rtol=0, atol=1e-15)
    assert np.ptp(road_coarse) > 1e-3  # a road, not a flat line
    if b.layout.velocity_input:
        # The held velocity integrates to the same heights: two half steps make one step.
        v_fine = a.road_inputs(np.zeros(2 * k.size, dtype=int), np.arange(2 * k.size))
        halves = v_fine.reshape(k.size, 2, -1).sum(axis=1) * 0.0005
        np.testing.assert_allclose(halves, b.road_inputs(rows, k) * 0.001, rtol=0, atol=1e-15)


def test_the_kernel_reads_the_interpolated_profile_at_each_wheel():
    env = gym.make("suspension/FullCar-v0", road="C", speed_kmh=72.0).unwrapped
    env.reset(seed=8)
    ep, lay = env.core.ep, env.core.ep.layout
    t = np.arange(0, 5001) * 1e-3
    x = 20.0 * t - lay.wheel_lag_m[:, None]  # 72 km/h; the rear axle 2.66 m behind
    z = interpolate_profile(ep.profile_x0_m[0], lay.dx_m, ep.profile[0], x)
    expected = z[lay.wheel_track, np.arange(4)].T
    np.testing.assert_array_equal(ep.wheel_heights(np.zeros(t.size, dtype=int),
                                                   np.arange(t.size)), expected)
    # The rear wheels see the front ones' road (l_f + l_r) / v = 0.133 s later.
    np.testing.assert_allclose(expected[133:, 2:], expected[:-133, :2], atol=1e-15)
    assert list(lay.wheel_track) == [0, 1, 0, 1]
    assert lay.dx_m == profile_dx_m(samples_per_wavelength=6)


def test_a_reset_faster_than_the_config_grows_the_road():
    env = gym.make("suspension/QuarterCar-v0", road="B", speed_kmh=40.0).unwrapped
    env.reset(seed=1)
    n_x = env.core.ep.profile.shape[2]
    env.reset(seed=1, options={"speed_kmh": 120.0})
    assert env.core.ep.profile.shape[2] > 2.9 * n_x
    for _ in range(1000):
        info = env.step(np.zeros(1, dtype=np.float32))[4]
    x = 120 / 3.6 * 10.0  # where the wheel is after 10 s: on the drawn road, not past its end
    ep = env.core.ep
    assert info["road"][0] == pytest.approx(interpolate_profile(
        ep.profile_x0_m[0], ep.layout.dx_m, ep.profile[0, 0], np.array([x]))[0], abs=1e-15)


@pytest.mark.parametrize("env_id", suspension_env.ENV_IDS)
def test_the_episode_buffers_stay_small(env_id):
    env = gym.make_vec(env_id, num_envs=1024, vectorization_mode="vector_entry_point")
    assert env.unwrapped.core.ep.buffers_nbytes() <= 100e6
    if "FullCar" in env_id:
        big = gym.make_vec(env_id, num_envs=16384, vectorization_mode="vector_entry_point")
        assert big.unwrapped.core.ep.buffers_nbytes() <= 2 * 2**30


def test_speeds_the_physics_step_cannot_resolve_are_refused():
    # v · physics_dt ≤ 1 / (2 · 2.83 cycle/m): 63.6 km/h at one 10 ms substep.
    with pytest.raises(ValueError, match=r"speed_kmh must lie in \(0, 63\.6042\] km/h at "
                                         r"physics_dt=0\.01"):
        gym.make("suspension/QuarterCar-v0", physics_dt=0.01, speed_kmh=70.0)
    gym.make("suspension/QuarterCar-v0", physics_dt=0.01, speed_kmh=60.0)
