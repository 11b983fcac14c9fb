"""Shaping filter of Sohn et al. 2004, eqs (5)–(11): frequency response (python-control) against the
closed-form PSD of eq (7), the ISO 8608 mapping, simulated paths (Welch, variance by quadrature)
and the exact discretisation (numerical integral)."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
import scipy.integrate
import scipy.linalg
import scipy.signal

from suspension_env.roads import (
    ROAD_CLASSES,
    SHAPING_NOISE_INTENSITY,
    discretize_shaping_filter,
    iso8608_psd,
    iso8608_shaping_coefficients,
    shaping_filter,
    shaping_filter_samples,
    spatial_psd,
    temporal_psd,
)

# m = 1, n = 2 as in Sohn et al. 2004: S_v = (b0 + b1 ν²) / (a0 + a1 ν² + a2 ν⁴), illustrative
# values
B_V = (2.0e-6, 4.0e-6)
A_V = (1.0e-2, 1.5, 1.0)
V = 60 / 3.6  # m/s, Sohn et al. 2004's speed


def _closed_form_sr(omega, b, a, v):
    """Eq (7), written out for m = len(b) - 1, n = len(a) - 1 (independent of the module)."""
    c = 2 * math.pi * v
    num = sum(bj * c ** (-2 * j - 1) * omega ** (2 * j) for j, bj in enumerate(b))
    den = sum(ai * c ** (-2 * i) * omega ** (2 * i) for i, ai in enumerate(a))
    return num / den


@pytest.mark.parametrize(("b", "a"), [(B_V, A_V), ((3e-6,), (1e-4, 1.0)),
                                      ((1e-6, 0.0, 2e-6), (0.5, 1.0, 3.0, 1.0))])
def test_frequency_response_squared_equals_eq7(b, a):
    sys = shaping_filter(b, a, V)
    assert isinstance(sys, control.StateSpace)
    assert sys.nstates == len(a) - 1
    assert np.all(np.real(sys.poles()) < 0)  # stable (left-half-plane roots of eq (10))
    assert np.all(np.real(sys.zeros()) <= 1e-9)  # minimum phase (eq (11))
    omega = np.logspace(-3, 3, 400)
    response = control.frequency_response(sys, omega)
    gain2 = np.abs(np.asarray(response.complex).ravel()) ** 2
    np.testing.assert_allclose(gain2, _closed_form_sr(omega, b, a, V), rtol=1e-8)
    np.testing.assert_allclose(temporal_psd(omega, b, a, V), _closed_form_sr(omega, b, a, V),
                               rtol=1e-12)


def test_eq6_area_is_speed_invariant():
    # S_r dω = S_v dν: both integrate to the same variance at any speed
    var_spatial = scipy.integrate.quad(lambda n: spatial_psd(n, B_V, A_V), 0, np.inf)[0]
    for v in (1.0, 5.0, 30.0):
        var_time = scipy.integrate.quad(lambda w, v=v: temporal_psd(w, B_V, A_V, v), 0, np.inf,
                                        limit=200)[0]
        assert var_time == pytest.approx(var_spatial, rel=1e-6)


def test_iso_mapping_matches_eq32_and_first_order_pole():
    gd = ROAD_CLASSES["C"].mean_m3
    b, a = iso8608_shaping_coefficients("C")
    nu = np.array([0.1, 0.5, 1.0, 2.0])
    ratio_db = 10 * np.log10(spatial_psd(nu, b, a) / iso8608_psd(nu, gd, 2.0))
    assert abs(ratio_db[0]) < 0.06  # −0.052 dB at n0 for the 0.011 cycle/m cut-off
    assert np.all(np.abs(ratio_db) < 0.06)
    sys = shaping_filter(b, a, V)
    assert sys.poles()[0].real == pytest.approx(-2 * math.pi * 0.011 * V)
    # ż_r = −2π ν_c V z_r + sqrt(2π V G_d) n0 ε  (S_ε = 1 one-sided per rad/s)
    assert float(np.asarray(sys.B).ravel()[0]) == pytest.approx(math.sqrt(2 * math.pi * V * gd)
                                                                * 0.1)
    assert sys.state_labels == ["z_r"]


def test_simulated_paths_match_psd_and_variance():
    b, a = B_V, A_V
    sys = shaping_filter(b, a, V)
    dt = 0.005
    z = shaping_filter_samples(sys, 40_000, dt, np.random.default_rng(0), size=16)
    variance = scipy.integrate.quad(lambda n: spatial_psd(n, b, a), 0, np.inf)[0]
    assert z.var() == pytest.approx(variance, rel=0.05)
    f, p = scipy.signal.welch(z, fs=1 / dt, nperseg=4096, axis=-1)
    p = p.mean(axis=0)  # one-sided per Hz
    expected = 2 * math.pi * _closed_form_sr(2 * math.pi * f, b, a, V)  # per rad/s → per Hz
    band = (f > 0.2) & (f < 20)
    err_db = 10 * np.log10(p[band] / expected[band])
    assert abs(err_db.mean()) < 0.3
    assert np.all(np.abs(err_db) < 1.5)


def test_iso_filter_variance_closed_form():
    gd = ROAD_CLASSES["D"].mean_m3
    sys = shaping_filter(*iso8608_shaping_coefficients("D"), 20.0)
    z = shaping_filter_samples(sys, 20_000, 0.01, np.random.default_rng(1), size=20)
    # ∫_0^∞ G_d n0² / (ν² + ν_c²) dν = G_d n0² π / (2 ν_c)
    assert z.var() == pytest.approx(gd * 0.01 * math.pi / (2 * 0.011), rel=0.08)


def test_discretisation_covariance_by_quadrature():
    sys = shaping_filter(B_V, A_V, V)
    dt = 0.02
    Ad, C, Qd = discretize_shaping_filter(sys, dt)
    A, B = np.asarray(sys.A), np.asarray(sys.B)
    np.testing.assert_allclose(Ad, scipy.linalg.expm(A * dt), rtol=1e-12)
    integrand = lambda tau: (scipy.linalg.expm(A * tau) @ B @ B.T  # noqa: E731
                             @ scipy.linalg.expm(A.T * tau)) * SHAPING_NOISE_INTENSITY
    expected = scipy.integrate.quad_vec(integrand, 0, dt)[0]
    np.testing.assert_allclose(Qd, expected, rtol=1e-8, atol=1e-20)
    np.testing.assert_allclose(C, [[1.0, 0.0]])


def test_samples_deterministic_and_shapes():
    sys = shaping_filter(*iso8608_shaping_coefficients("B"), 10.0)
    a = shaping_filter_samples(sys, 100, 0.01, np.random.default_rng(3))
    b = shaping_filter_samples(sys, 100, 0.01, np.random.default_rng(3))
    assert a.shape == (101,)
    np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize(
    ("b", "a", "name"),
    [
        ((1.0, 1.0), (1.0, 1.0), "n > m"),
        ((-1.0,), (1.0, 1.0), "b_v"),
        ((1.0,), (0.0, 1.0), "a_v"),
        ((1.0,), (1.0, 0.0), "a_v"),
        ((), (1.0, 1.0), "b_v"),
    ],
)
def test_bad_coefficients(b, a, name):
    with pytest.raises(ValueError, match=name):
        shaping_filter(b, a, V)


def test_bad_speed_and_class():
    with pytest.raises(ValueError, match="speed_mps"):
        shaping_filter(B_V, A_V, 0.0)
    with pytest.raises(ValueError, match="road_class"):
        iso8608_shaping_coefficients("Q")
    with pytest.raises(ValueError, match="cutoff_cpm"):
        iso8608_shaping_coefficients("A", cutoff_cpm=0.0)
