"""Distance → time (resampling, Ahn et al. 2023 eq (33) wheelbase delay, tracks, road velocity),
checked against numpy.interp, shifted copies, python-control's ZOH integrator and cross-spectra."""

from __future__ import annotations

import control
import numpy as np
import pytest
import scipy.signal

from suspension_env.roads import (
    correlated_pair,
    iso8608,
    kmh_to_mps,
    one_minus_cos_bump,
    profile_time_series,
    road_time_series,
    road_velocity,
    tracks_time_series,
    wheelbase_delay_s,
)

TRACTOR_WHEELBASE_M = 1.508 + 1.244  # Ahn et al. 2023 Table 2: L_tf + L_tr
CAR_WHEELBASE_M = 1.172 + 1.488  # Jeong et al. 2022 Table 1: l_f + l_r


def test_speed_conversion_and_delay_closed_form():
    assert kmh_to_mps(60.0) == pytest.approx(16.6666666667)
    v = kmh_to_mps(5.0)
    assert wheelbase_delay_s(TRACTOR_WHEELBASE_M, v) == pytest.approx(2.752 / (5 / 3.6))


def test_front_wheel_is_linear_interpolation_of_the_profile():
    dx = 0.05
    z = iso8608("C", 200.0, dx, np.random.default_rng(0))
    x = dx * np.arange(z.size)
    v, dt = 13.0, 0.003
    series = tracks_time_series(0.0, dx, z, v, 10.0, dt)
    assert series.wheels == ("wheel",)
    assert series.displacement_m.shape == (1, 3334)
    np.testing.assert_allclose(series.displacement_m[0], np.interp(v * series.t_s, x, z),
                               atol=1e-14)


def test_wheelbase_delay_is_a_shifted_copy():
    v, dt = CAR_WHEELBASE_M / 0.2, 0.001  # Δt = 0.2 s = 200 steps exactly
    series = road_time_series("C", v, 3.0, dt, np.random.default_rng(1),
                              wheelbase_m=CAR_WHEELBASE_M)
    assert series.wheels == ("front", "rear")
    front, rear = series.displacement_m
    np.testing.assert_allclose(rear[200:], front[:-200], atol=1e-12)
    # before the delay the rear wheel sees the road behind the front axle, not zeros
    assert np.std(rear[:200]) > 0


def test_tractor_delay_non_integer_steps():
    v, dt = kmh_to_mps(5.0), 0.01
    series = road_time_series("B", v, 20.0, dt, np.random.default_rng(2),
                              wheelbase_m=TRACTOR_WHEELBASE_M)
    front, rear = series.displacement_m
    delay = wheelbase_delay_s(TRACTOR_WHEELBASE_M, v)  # 1.981 s, not a multiple of dt
    later = series.t_s >= delay
    # fine spatial grid (auto dx = v·dt = 1.4 cm): interpolating the front record is accurate
    shifted = np.interp(series.t_s[later] - delay, series.t_s, front)
    scale = np.std(front)
    assert np.max(np.abs(rear[later] - shifted)) < 2e-3 * scale


def test_velocity_zoh_integrates_back_to_displacement():
    series = road_time_series("D", 10.0, 5.0, 0.002, np.random.default_rng(3),
                              wheelbase_m=2.0)
    z, zdot = series.displacement_m, series.velocity_mps
    assert zdot.shape == (2, series.n_steps)
    # python-control: exact ZOH discretisation of a pure integrator driven by the velocity
    integrator = control.sample_system(control.ss(0.0, 1.0, 1.0, 0.0), 0.002, method="zoh")
    for row in range(2):
        u = np.append(zdot[row], 0.0)
        out = control.forced_response(integrator, U=u, X0=z[row, 0])
        np.testing.assert_allclose(np.asarray(out.outputs).ravel(), z[row], atol=1e-12)


def test_velocity_matches_analytic_derivative_of_a_bump():
    v, dt, h, length = 8.0, 1e-3, 0.1, 4.0
    series = profile_time_series(lambda x: one_minus_cos_bump(x, h, length, 2.0), v, 2.0, dt)
    t_mid = series.t_s[:-1] + dt / 2
    s = (v * t_mid - 2.0) / length
    exact = np.where((s >= 0) & (s <= 1), h * np.pi * v / length * np.sin(2 * np.pi * s), 0.0)
    # forward difference = derivative at the interval midpoint up to O(dt²)
    assert np.max(np.abs(series.velocity_mps[0] - exact)) < 1e-4 * np.max(np.abs(exact))
    np.testing.assert_allclose(road_velocity(series.displacement_m, dt), series.velocity_mps)


def test_full_car_layout_and_independent_tracks():
    v, dt = CAR_WHEELBASE_M / 0.1, 0.001
    series = road_time_series("C", v, 2.0, dt, np.random.default_rng(4),
                              wheelbase_m=CAR_WHEELBASE_M, n_tracks=2)
    assert series.wheels == ("front_left", "front_right", "rear_left", "rear_right")
    fl, fr, rl, rr = series.displacement_m
    np.testing.assert_allclose(rl[100:], fl[:-100], atol=1e-12)
    np.testing.assert_allclose(rr[100:], fr[:-100], atol=1e-12)
    assert not np.allclose(fl, fr)
    same = road_time_series("C", v, 2.0, dt, np.random.default_rng(4),
                            wheelbase_m=CAR_WHEELBASE_M, n_tracks=2, track_correlation=1.0)
    np.testing.assert_allclose(same.displacement_m[0], same.displacement_m[1], atol=1e-15)
    np.testing.assert_allclose(same.displacement_m[0], fl, atol=1e-15)  # left track = first draw


def test_correlated_pair_coherence_is_rho_squared():
    dx = 0.05
    a, b = iso8608("C", 20_000.0, dx, np.random.default_rng(5), size=2)
    rho = 0.6
    left, right = correlated_pair(a, b, rho)
    n, coh = scipy.signal.coherence(left, right, fs=1 / dx, nperseg=2**12)
    inside = (n > 0.05) & (n < 2.5)
    assert coh[inside].mean() == pytest.approx(rho**2, abs=0.03)
    # both tracks keep the class PSD
    _, p_left = scipy.signal.welch(left, fs=1 / dx, nperseg=2**12)
    _, p_right = scipy.signal.welch(right, fs=1 / dx, nperseg=2**12)
    assert np.mean(p_right[inside] / p_left[inside]) == pytest.approx(1.0, abs=0.1)


def test_determinism_of_time_series():
    kwargs = {"wheelbase_m": 2.66, "n_tracks": 2}
    a = road_time_series("B", 15.0, 2.0, 0.01, np.random.default_rng(7), **kwargs)
    b = road_time_series("B", 15.0, 2.0, 0.01, np.random.default_rng(7), **kwargs)
    c = road_time_series("B", 15.0, 2.0, 0.01, np.random.default_rng(8), **kwargs)
    np.testing.assert_array_equal(a.displacement_m, b.displacement_m)
    assert not np.allclose(a.displacement_m, c.displacement_m)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"speed_mps": 0.0}, "speed_mps"),
        ({"speed_mps": -3.0}, "speed_mps"),
        ({"duration_s": 0.0}, "duration_s"),
        ({"dt_s": 0.0}, "dt_s"),
        ({"dt_s": 20.0}, "duration_s"),
        ({"road_class": "Z"}, "road_class"),
        ({"wheelbase_m": 0.0}, "wheelbase_m"),
        ({"n_tracks": 3}, "n_tracks"),
        ({"track_correlation": 1.5}, "track_correlation"),
        ({"dx_m": -0.01}, "dx_m"),
    ],
)
def test_bad_input_raises_naming_parameter(kwargs, name):
    args = {"road_class": "B", "speed_mps": 10.0, "duration_s": 10.0, "dt_s": 0.01,
            "rng": np.random.default_rng(0)} | kwargs
    with pytest.raises(ValueError, match=name):
        road_time_series(**args)


def test_interpolation_outside_profile_raises():
    with pytest.raises(ValueError, match="x_query_m"):
        tracks_time_series(0.0, 0.1, np.zeros(11), 10.0, 2.0, 0.01)  # needs 20 m, has 1 m
