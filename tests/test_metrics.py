"""Tests of suspension_env.metrics against closed forms, ISO 2631-1 tables and Ahn et al. 2023
numbers."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.signal

from suspension_env import metrics as m

# ISO 2631-1:1997 Table 3 ("principal frequency weightings in one-third octaves"), factors
# (×1000 in the standard) at 1, 2, 4, 8 and 16 Hz. The same values appear in ISO 8041 and in the
# transcriptions of Table 3 found in public ride-comfort code (Wk: 0.482 0.531 0.967 1.036 0.768;
# Wd: 1.011 0.890 0.512 0.253 0.125).
TABLE3_F_HZ = np.array([1.0, 2.0, 4.0, 8.0, 16.0])
TABLE3 = {
    "Wk": np.array([0.482, 0.531, 0.967, 1.036, 0.768]),
    "Wd": np.array([1.011, 0.890, 0.512, 0.253, 0.125]),
}


def _sine_amplitude(y: np.ndarray, f_hz: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Amplitude of the f-component of each row of ``y`` over whole periods (projection)."""
    s = np.sin(2 * np.pi * f_hz[:, None] * t)
    c = np.cos(2 * np.pi * f_hz[:, None] * t)
    n = t.size
    a = 2.0 / n * np.sum(y * s, axis=-1)
    b = 2.0 / n * np.sum(y * c, axis=-1)
    return np.hypot(a, b)


@pytest.mark.parametrize("weighting", ["Wk", "Wd"])
def test_continuous_weighting_matches_iso_table3(weighting: str) -> None:
    gain = np.abs(m.iso_weighting_response(TABLE3_F_HZ, weighting))
    np.testing.assert_allclose(gain, TABLE3[weighting], rtol=0.01)


@pytest.mark.parametrize("weighting", ["Wk", "Wd"])
def test_step_filter_at_2khz_steady_state_sine_matches_table3(weighting: str) -> None:
    fs = 2000.0
    filt = m.ISOWeightingFilter(weighting, fs_hz=fs, n_channels=TABLE3_F_HZ.size)
    assert filt.lowpass_included
    t = np.arange(int(8 * fs)) / fs
    x = np.sin(2 * np.pi * TABLE3_F_HZ[:, None] * t)  # one frequency per channel
    y = np.empty_like(x)
    for k in range(t.size):
        y[:, k] = filt.step(x[:, k])
    tail = t >= 6.0  # 2 s: whole periods of every test frequency; 0.4 Hz high-pass has settled
    amp = _sine_amplitude(y[:, tail], TABLE3_F_HZ, t[tail])
    np.testing.assert_allclose(amp, TABLE3[weighting], rtol=0.01)


@pytest.mark.parametrize("weighting", ["Wk", "Wd"])
@pytest.mark.parametrize("fs", [2000.0, 100.0])
def test_step_filter_equals_record_filter(weighting: str, fs: float) -> None:
    rng = np.random.default_rng(7)
    acc = rng.standard_normal((3, 500))
    record = m.frequency_weighted(acc, fs, weighting)
    filt = m.ISOWeightingFilter(weighting, fs_hz=fs, n_channels=3)
    stepped = np.stack([filt.step(acc[:, k]) for k in range(acc.shape[1])], axis=1)
    np.testing.assert_allclose(stepped, record, rtol=0, atol=1e-12)
    # and, independently, the same as scipy's reference filter with the public SOS
    ref = scipy.signal.sosfilt(m.iso_weighting_sos(weighting, fs), acc, axis=-1)
    np.testing.assert_allclose(record, ref, rtol=0, atol=1e-12)
    filt.reset()
    np.testing.assert_allclose(filt.step(acc[:, 0]), record[:, 0], rtol=0, atol=1e-15)


@pytest.mark.parametrize("weighting", ["Wk", "Wd"])
def test_weighted_rms_of_unit_sine_is_w_over_sqrt2(weighting: str) -> None:
    fs = 2000.0
    t = np.arange(int(15 * fs)) / fs
    x = np.sin(2 * np.pi * TABLE3_F_HZ[:, None] * t)
    aw = m.weighted_rms(x, fs, weighting, settle_s=5.0)
    assert aw.shape == (TABLE3_F_HZ.size,)
    np.testing.assert_allclose(aw, TABLE3[weighting] / math.sqrt(2.0), rtol=0.01)


def test_discrete_weighting_at_control_rate_within_documented_bounds() -> None:
    """fs = 100 Hz: the low-pass is dropped; the gain error bounds stated in the module hold."""
    fs = 100.0
    assert not m.lowpass_included("Wk", fs)
    assert m.lowpass_included("Wk", 250.0)
    assert m.iso_weighting_sos("Wk", fs).shape == (3, 6)  # high-pass, a–v transition, step
    assert m.iso_weighting_sos("Wk", 2000.0).shape == (4, 6)
    assert m.iso_weighting_sos("Wd", fs).shape == (2, 6)
    f = np.linspace(0.5, 16.0, 400)
    bounds = {"Wk": {4.0: 0.005, 8.0: 0.005, 16.0: 0.03}, "Wd": {4.0: 0.005, 8.0: 0.021,
                                                               16.0: 0.09}}
    for weighting, limits in bounds.items():
        _, h = scipy.signal.sosfreqz(m.iso_weighting_sos(weighting, fs), worN=f, fs=fs)
        err = np.abs(h) / np.abs(m.iso_weighting_response(f, weighting)) - 1.0
        for f_max, tol in limits.items():
            assert np.max(np.abs(err[f <= f_max])) < tol, (weighting, f_max)
    # a_w of unit sines at 100 Hz sampling: the Table 3 value within 1 % up to 8 Hz (Wk)
    t = np.arange(int(30 * fs)) / fs
    x = np.sin(2 * np.pi * TABLE3_F_HZ[:4, None] * t)
    aw = m.weighted_rms(x, fs, "Wk", settle_s=5.0)
    np.testing.assert_allclose(aw, TABLE3["Wk"][:4] / math.sqrt(2.0), rtol=0.01)


def test_sine_rms_peak_peak_to_peak_crest_closed_forms() -> None:
    amp, f, fs = 2.5, 2.0, 400.0  # fs a multiple of 4 f: the crests are sampled
    t = np.arange(int(10 * fs)) / fs
    x = amp * np.sin(2 * np.pi * f * t)
    assert m.rms(x) == pytest.approx(amp / math.sqrt(2.0), rel=1e-12)
    assert m.peak(x) == pytest.approx(amp, rel=1e-12)
    assert m.peak_to_peak(x) == pytest.approx(2 * amp, rel=1e-12)
    assert m.crest_factor(x) == pytest.approx(math.sqrt(2.0), rel=1e-12)
    batch = np.stack([x, 2 * x])
    np.testing.assert_allclose(m.rms(batch), [amp / math.sqrt(2), 2 * amp / math.sqrt(2)])
    assert isinstance(m.rms(x), float)


def test_vdv_of_sine_closed_form() -> None:
    # ∫₀ᵀ A⁴ sin⁴(ωt) dt = A⁴ · 3T/8 over whole periods, so VDV = A (3T/8)^(1/4).
    amp, f, fs, duration = 1.7, 3.0, 300.0, 20.0
    t = np.arange(int(duration * fs)) / fs
    x = amp * np.sin(2 * np.pi * f * t)
    expected = amp * (3 * duration / 8) ** 0.25
    assert m.vdv(x, fs, weighting=None) == pytest.approx(expected, rel=1e-9)


def test_weighted_vdv_of_long_sine() -> None:
    fs, duration, f = 1000.0, 120.0, 4.0
    t = np.arange(int(duration * fs)) / fs
    x = np.sin(2 * np.pi * f * t)
    expected = TABLE3["Wk"][2] * (3 * duration / 8) ** 0.25
    assert m.vdv(x, fs, "Wk") == pytest.approx(expected, rel=0.01)


def test_mtvv_closed_forms() -> None:
    fs = 200.0
    t = np.arange(int(10 * fs)) / fs
    sine = 3.0 * np.sin(2 * np.pi * 2.0 * t)
    # 1 s windows hold whole periods: running rms is A/√2 everywhere
    np.testing.assert_allclose(m.running_rms(sine, fs, None), 3.0 / math.sqrt(2.0), rtol=1e-9)
    assert m.mtvv(sine, fs, None) == pytest.approx(3.0 / math.sqrt(2.0), rel=1e-9)
    # a 0.5 s burst of constant 2 m/s²: best 1 s window holds it all, √(2² · 0.5 / 1) = √2
    burst = np.zeros_like(t)
    burst[400:500] = 2.0
    assert m.mtvv(burst, fs, None) == pytest.approx(math.sqrt(2.0), rel=1e-12)
    out = m.mtvv(np.stack([sine, burst]), fs, None)
    np.testing.assert_allclose(out, [3.0 / math.sqrt(2.0), math.sqrt(2.0)], rtol=1e-9)
    with pytest.raises(ValueError, match="integration_time_s"):
        m.mtvv(sine[:100], fs, None)


def test_reduction_ratio_hand_cases() -> None:
    assert m.reduction_ratio(2.0, 1.0) == pytest.approx(50.0)
    assert m.reduction_ratio(1.0, 1.2) == pytest.approx(-20.0)
    np.testing.assert_allclose(m.reduction_ratio([4.0, 1.0], [1.0, 0.0]), [75.0, 100.0])


@pytest.mark.parametrize(
    ("passive", "semi", "published"),
    [  # Ahn et al. 2023 Tables 4–6: peak and RMS cabin acceleration (m/s²), reduction ratio (%)
        (3.37, 1.89, 43.74), (1.16, 0.68, 41.12),  # class A
        (3.55, 1.81, 48.97), (1.24, 0.70, 43.12),  # class B
        (5.94, 3.58, 39.78), (2.16, 1.14, 47.06),  # class C
    ],
)
def test_reduction_ratio_consistent_with_ahn2023_tables(
    passive: float, semi: float, published: float
) -> None:
    """The tables print values rounded to 0.01; eq (52) over the rounding box brackets the %."""
    lo = m.reduction_ratio(passive - 0.005, semi + 0.005)
    hi = m.reduction_ratio(passive + 0.005, semi - 0.005)
    assert lo <= published <= hi


def test_accuracy_index_hand_cases() -> None:
    x = np.array([0.3, -1.2, 2.0, 0.5])
    assert m.accuracy_index(x, x) == pytest.approx(100.0)
    assert m.accuracy_index(x, np.zeros_like(x)) == pytest.approx(0.0)
    assert m.accuracy_index(x, 0.9 * x) == pytest.approx(90.0)
    assert m.accuracy_index(x, -x) == pytest.approx(-100.0)
    # ||(3,4) − (3,3)|| = 1, ||(3,4)|| = 5 → 80 %
    assert m.accuracy_index([3.0, 4.0], [3.0, 3.0]) == pytest.approx(80.0)
    np.testing.assert_allclose(m.accuracy_index(np.stack([x, x]), np.stack([x, 0.5 * x])),
                               [100.0, 50.0])


def test_tire_load_ratio_and_power_closed_forms() -> None:
    t = np.arange(1000) / 100.0
    force = 600.0 * np.sin(2 * np.pi * 1.0 * t)
    assert m.dynamic_tire_load_ratio(force, 4000.0) == pytest.approx(
        600.0 / math.sqrt(2.0) / 4000.0, rel=1e-12
    )
    v = 0.2 * np.sin(2 * np.pi * 1.5 * t)
    c = 1500.0
    passive = -c * v  # eq (30): f_s = −c v dissipates, P = c v² ≥ 0 (eq 29)
    np.testing.assert_allclose(m.power(passive, v), c * v**2)
    assert m.passivity_violations(passive, v) == 0
    assert m.mean_injected_power(passive, v) == 0.0
    active = c * v  # pushes with the motion: injects c v²
    assert m.passivity_violations(active, v) == int(np.sum(c * v**2 > 1e-9))
    assert m.mean_injected_power(active, v) == pytest.approx(c * 0.2**2 / 2, rel=1e-9)


def test_bad_inputs_raise_value_error_naming_the_parameter() -> None:
    x = np.ones(100)
    for fs in (0.0, -100.0, float("nan")):
        with pytest.raises(ValueError, match="fs_hz"):
            m.weighted_rms(x, fs)
        with pytest.raises(ValueError, match="fs_hz"):
            m.ISOWeightingFilter("Wk", fs_hz=fs)
    with pytest.raises(ValueError, match="fs_hz"):
        m.iso_weighting_sos("Wk", 20.0)  # a–v transition at 12.5 Hz above Nyquist
    with pytest.raises(ValueError, match="weighting"):
        m.weighted_rms(x, 100.0, "Wz")
    with pytest.raises(ValueError, match="weighting"):
        m.ISOWeightingFilter("wk", fs_hz=100.0)
    with pytest.raises(ValueError, match="n_channels"):
        m.ISOWeightingFilter("Wk", fs_hz=100.0, n_channels=0)
    with pytest.raises(ValueError, match="x must have shape"):
        m.ISOWeightingFilter("Wk", fs_hz=100.0, n_channels=2).step(np.zeros(3))
    with pytest.raises(ValueError, match="reference"):
        m.reduction_ratio(0.0, 1.0)
    with pytest.raises(ValueError, match="true"):
        m.accuracy_index(np.zeros(3), np.ones(3))
    with pytest.raises(ValueError, match="estimate"):
        m.accuracy_index(np.ones(3), np.ones(4))
    with pytest.raises(ValueError, match="static_load_n"):
        m.dynamic_tire_load_ratio(x, 0.0)
    with pytest.raises(ValueError, match="settle_s"):
        m.weighted_rms(x, 100.0, settle_s=2.0)
    with pytest.raises(ValueError, match="x must be"):
        m.rms(np.array([]))
    with pytest.raises(TypeError):
        m.weighted_rms(x, 100.0, "Wk", window=1.0)  # unknown keyword
    with pytest.raises(ValueError, match="f1_hz"):
        m.ISOWeightingParameters(0.0, 100.0, 12.5, 12.5, 0.63, None, None, None, None)


@pytest.mark.parametrize(("fs", "block", "n"), [(1000.0, 10, 3000), (1000.0, 7, 1001),
                                                (100.0, 1, 500), (1000.0, 10, 500)])
def test_running_ride_metrics_equal_the_whole_record_functions(fs, block, n):
    rng = np.random.default_rng(3)
    x = rng.standard_normal((3, n)) * np.linspace(0.1, 3.0, n)  # growing: MTVV at the end
    running = m.RunningRideMetrics(fs, 3)
    # Channel 2 restarts after 40 samples: the channels fall out of step with each other.
    running.update(x[:, :40])
    running.reset(np.array([False, False, True]))
    for i in range(40, n, block):
        running.update(x[:, i: i + block])
    for channel, record in ((1, x[1]), (2, x[2, 40:])):
        got = running.values(channel)
        weighted = m.frequency_weighted(record, fs)
        expected = {
            "rms_acc": m.rms(record), "peak_acc": m.peak(record),
            "a_w": m.rms(weighted), "vdv": m.vdv(weighted, fs, None),
            "mtvv": m.mtvv(weighted, fs, None,
                                 integration_time_s=min(1.0, record.size / fs)),
            "crest_factor": m.crest_factor(weighted)}
        for key, value in expected.items():
            assert got[key] == pytest.approx(value, rel=1e-9), (channel, key)
    with pytest.raises(ValueError, match="no samples"):
        m.RunningRideMetrics(fs, 1).values(0)


def test_event_rate_interval_closed_forms():
    """Poisson bounds with closed forms: for n = 0 the upper bound solves e^(−μ) = α/2; for
    n = 1 the lower bound solves 1 − e^(−μ) = α/2 (P(N ≥ 1) = α/2)."""
    rate, low, high = m.event_rate_per_hour(0, 0.5)
    assert (rate, low) == (0.0, 0.0)
    assert high == pytest.approx(-math.log(0.025) / 0.5, rel=1e-12)
    rate, low, _ = m.event_rate_per_hour(1, 2.0)
    assert rate == 0.5
    assert low == pytest.approx(-math.log(1 - 0.025) / 2.0, rel=1e-12)
    # Garwood's table (95 %, n = 10): 4.795 … 18.39 events.
    _, low, high = m.event_rate_per_hour(10, 1.0)
    assert (low, high) == (pytest.approx(4.7954, abs=1e-4), pytest.approx(18.390, abs=1e-3))
    for bad in (-1, 1.5, True):
        with pytest.raises(ValueError, match="count"):
            m.event_rate_per_hour(bad, 1.0)
    with pytest.raises(ValueError, match="hours"):
        m.event_rate_per_hour(1, 0.0)
