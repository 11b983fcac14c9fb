"""Road events against their closed forms: 1 − cos bump, sine-sweep bump (Jeong et al. 2022), and
the paved → unpaved → paved run of Sohn et al. 2004."""

from __future__ import annotations

import numpy as np
import pytest

from suspension_env.roads import (
    ROAD_CLASSES,
    SOHN2004_SPEED_MPS,
    one_minus_cos_bump,
    paved_unpaved_paved,
    paved_unpaved_paved_profile,
    profile_time_series,
    sine_sweep_bump,
    sine_sweep_cycles,
    sine_sweep_length_m,
)


def test_bump_shape_closed_form():
    h, length, start = 0.08, 3.0, 1.5
    x = np.linspace(-5.0, 10.0, 15_001)
    z = one_minus_cos_bump(x, h, length, start)
    inside = (x >= start) & (x <= start + length)
    # (1 − cos 2θ)/2 = sin²θ
    np.testing.assert_allclose(z[inside], h * np.sin(np.pi * (x[inside] - start) / length) ** 2,
                               atol=1e-15)
    assert np.all(z[~inside] == 0.0)
    assert z.max() == pytest.approx(h)
    assert x[np.argmax(z)] == pytest.approx(start + length / 2, abs=1e-3)
    support = x[z > 0]
    assert support.min() == pytest.approx(start, abs=2e-3)
    assert support.max() == pytest.approx(start + length, abs=2e-3)
    assert one_minus_cos_bump(np.array([start + length / 4]), h, length, start)[0] == (
        pytest.approx(h / 2))


def test_bump_time_series_on_all_wheels():
    v, wb = 30 / 3.6, 2.66
    series = profile_time_series(one_minus_cos_bump, v, 3.0, 1e-3, wheelbase_m=wb, n_tracks=2)
    fl, fr, rl, _ = series.displacement_m
    np.testing.assert_array_equal(fl, fr)  # "evenly applied to the left and right wheels"
    t_peak_front = series.t_s[np.argmax(fl)]
    t_peak_rear = series.t_s[np.argmax(rl)]
    assert t_peak_front == pytest.approx((5.0 + 2.0) / v, abs=1e-3)  # default start 5 m, L 4 m
    assert t_peak_rear - t_peak_front == pytest.approx(wb / v, abs=1e-3)
    assert fl.max() == pytest.approx(0.1, rel=1e-4)


def test_sine_sweep_closed_form():
    h, n_s, n_e, nominal, start = 0.02, 0.2, 2.0, 50.0, 3.0
    cycles = sine_sweep_cycles(n_s, n_e, nominal)
    assert cycles == round(nominal * (n_s + n_e) / 2)  # 55
    length = sine_sweep_length_m(n_s, n_e, nominal)
    assert length == pytest.approx(2 * cycles / (n_s + n_e))
    x = np.linspace(0.0, 60.0, 600_001)
    z = sine_sweep_bump(x, h, n_s, n_e, nominal, start)
    assert np.all(z[(x < start) | (x > start + length)] == 0.0)
    assert z.min() >= 0.0 and z.max() == pytest.approx(h, rel=1e-6)
    # Peaks where φ(s) = 2π(k − 1/2): roots of the quadratic n_s s + (n_e − n_s) s²/(2L) = k − 1/2
    k = np.arange(1, cycles + 1)
    rate = (n_e - n_s) / (2 * length)
    s_peak = (-n_s + np.sqrt(n_s**2 + 4 * rate * (k - 0.5))) / (2 * rate)
    np.testing.assert_allclose(sine_sweep_bump(start + s_peak, h, n_s, n_e, nominal, start), h,
                               rtol=1e-9)
    # troughs (φ = 2πk) touch zero, including the end of the sweep: continuous profile
    s_trough = (-n_s + np.sqrt(n_s**2 + 4 * rate * k)) / (2 * rate)
    np.testing.assert_allclose(sine_sweep_bump(start + s_trough, h, n_s, n_e, nominal, start),
                               0.0, atol=1e-12)
    assert s_trough[-1] == pytest.approx(length)
    # number of local maxima on a fine grid = number of bumps
    interior = (z[1:-1] > z[:-2]) & (z[1:-1] >= z[2:]) & (z[1:-1] > h / 2)
    assert interior.sum() == cycles
    # local spatial frequency (1 / peak spacing) grows linearly from n_s to n_e
    spacing = np.diff(s_peak)
    mid = 0.5 * (s_peak[1:] + s_peak[:-1])
    np.testing.assert_allclose(1 / spacing, n_s + (n_e - n_s) * mid / length, rtol=5e-3)


def test_paved_unpaved_paved_profile_scaling_and_lengths():
    v = SOHN2004_SPEED_MPS
    x, z = paved_unpaved_paved_profile(np.random.default_rng(0), v)
    x_ref, z_ref = paved_unpaved_paved_profile(np.random.default_rng(0), v, unpaved_class="E")
    np.testing.assert_array_equal(x, x_ref)
    assert x[-1] >= 3 * 10 * v  # 500 m for 30 s at 60 km/h
    edges = v * np.array([10.0, 20.0])  # 166.7 m and 333.3 m
    ratio = np.sqrt(ROAD_CLASSES["F"].mean_m3 / ROAD_CLASSES["E"].mean_m3)  # = 2
    unpaved = (x > edges[0] + 1.0) & (x < edges[1] - 1.0)
    paved = (x < edges[0] - 1.0) | (x > edges[1] + 1.0)
    np.testing.assert_allclose(z[unpaved], ratio * z_ref[unpaved], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(z[paved], z_ref[paved], rtol=1e-12, atol=1e-15)
    # continuous at the surface changes: no step larger than the typical increments
    steps = np.abs(np.diff(z))
    assert steps.max() < 10 * np.percentile(steps, 99)


def test_paved_unpaved_paved_time_series():
    series = paved_unpaved_paved(np.random.default_rng(1), dt_s=0.01)
    assert series.wheels == ("wheel",)
    assert series.n_steps == 3000
    assert series.speed_mps == pytest.approx(60 / 3.6)
    z = series.displacement_m[0]
    t = series.t_s
    rough = np.std(z[(t > 11) & (t < 19)])
    smooth = np.std(np.concatenate([z[(t > 1) & (t < 9)], z[(t > 21) & (t < 29)]]))
    assert rough > smooth


@pytest.mark.parametrize(
    ("func", "kwargs", "name"),
    [
        (one_minus_cos_bump, {"height_m": -0.1}, "height_m"),
        (one_minus_cos_bump, {"length_m": 0.0}, "length_m"),
        (sine_sweep_bump, {"n_start_cpm": 0.0}, "n_start_cpm"),
        (sine_sweep_bump, {"length_m": -1.0}, "length_m"),
    ],
)
def test_event_bad_input(func, kwargs, name):
    with pytest.raises(ValueError, match=name):
        func(np.zeros(3), **kwargs)


def test_paved_run_bad_input():
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match="speed_mps"):
        paved_unpaved_paved_profile(rng, 0.0)
    with pytest.raises(ValueError, match="road_class"):
        paved_unpaved_paved_profile(rng, paved_class="X")
    with pytest.raises(ValueError, match="segment_s"):
        paved_unpaved_paved_profile(rng, segment_s=(10.0, 10.0))
    with pytest.raises(ValueError, match="dt_s"):
        paved_unpaved_paved(rng, dt_s=0.0)
