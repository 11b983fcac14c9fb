"""ISO 8608 profiles (Ahn et al. 2023, eq (32), Table 1): PSD level and slope by Welch, variance
against the closed-form integral of eq (32), class table against the printed numbers, determinism,
errors."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.signal

from suspension_env.roads import (
    ISO8608_BAND_CPM,
    ROAD_CLASSES,
    draw_gd_n0,
    iso8608,
    iso8608_psd,
    iso8608_variance,
    road_class_gd_n0,
)

DX = 0.05  # m
LENGTH = 20_000.0  # m: 24 Welch segments of 819 m, FFT-generated in ~0.05 s
NPERSEG = 2**12  # 205 m segments, 0.0049 cycle/m resolution, ~190 averages


def _welch(z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return scipy.signal.welch(z, fs=1.0 / DX, nperseg=NPERSEG)  # one-sided, m²/(cycle/m)


def test_class_table_matches_ahn2023_table1_and_iso_ladder():
    # Ahn et al. 2023 Table 1 (10^-6 m³): A –/16/32, B 32/64/128, C 128/256/512; ISO 8608 continues
    # the factor-4 ladder to H = 262144.
    printed = {"A": (0.0, 16, 32), "B": (32, 64, 128), "C": (128, 256, 512)}
    for name, (low, mean, high) in printed.items():
        cls = ROAD_CLASSES[name]
        assert cls.lower_m3 == pytest.approx(low * 1e-6)
        assert cls.mean_m3 == pytest.approx(mean * 1e-6)
        assert cls.upper_m3 == pytest.approx(high * 1e-6)
    means = [16, 64, 256, 1024, 4096, 16384, 65536, 262144]
    for name, mean in zip("ABCDEFGH", means, strict=True):
        assert road_class_gd_n0(name) == pytest.approx(mean * 1e-6)
        # geometric mean of the class limits
        cls = ROAD_CLASSES[name]
        low, high = cls.sampling_limits_m3
        assert math.sqrt(low * high) == pytest.approx(cls.mean_m3)
    assert math.isinf(ROAD_CLASSES["H"].upper_m3)


@pytest.mark.parametrize("road_class", list("ABCDEFGH"))
def test_welch_psd_level_at_n0_and_slope(road_class):
    seed = "ABCDEFGH".index(road_class)
    z = iso8608(road_class, LENGTH, DX, np.random.default_rng(seed))
    n, psd = _welch(z)
    gd = ROAD_CLASSES[road_class].mean_m3
    # level at n0: Welch / eq (32) averaged over the one-third octave around n0 (9 bins); over
    # 40 seeds of class C this stays within ±0.17 dB (these seeds: −0.03 … +0.11 dB), so 0.3 dB
    # (7 % in level, a twentieth of the 6 dB between classes) binds
    third = (n >= 0.1 / 2 ** (1 / 6)) & (n <= 0.1 * 2 ** (1 / 6))
    level_db = 10 * np.log10(np.mean(psd[third] / (gd * (n[third] / 0.1) ** -2.0)))
    assert abs(level_db) < 0.3
    inside = (n > 0.02) & (n < 2.5)
    slope = np.polyfit(np.log(n[inside]), np.log(psd[inside]), 1)[0]
    assert slope == pytest.approx(-2.0, abs=0.15)


def test_other_waviness_and_band_are_respected():
    z = iso8608(None, LENGTH, DX, np.random.default_rng(11), waviness=3.0, gd_n0_m3=1e-4,
                band_cpm=(0.05, 1.0))
    n, psd = _welch(z)
    inside = (n > 0.08) & (n < 0.9)
    slope = np.polyfit(np.log(n[inside]), np.log(psd[inside]), 1)[0]
    assert slope == pytest.approx(-3.0, abs=0.15)
    third = (n >= 0.1 / 2 ** (1 / 6)) & (n <= 0.1 * 2 ** (1 / 6))
    # measured −0.03 dB; 0.3 dB as for waviness 2 above
    assert abs(10 * np.log10(np.mean(psd[third] / iso8608_psd(n[third], 1e-4, 3.0)))) < 0.3
    # Outside the band: at least 30 dB below the eq (32) law (only window leakage remains).
    above = (n > 1.5) & (n < 8.0)
    assert np.all(psd[above] < 1e-3 * iso8608_psd(n[above], 1e-4, 3.0))


def test_variance_matches_closed_form_integral_of_eq32():
    gd = ROAD_CLASSES["D"].mean_m3
    low, high = ISO8608_BAND_CPM
    expected = gd * 0.1**2 * (1.0 / low - 1.0 / high)  # ∫ G_d(n0)(n/n0)^-2 dn
    assert iso8608_variance(gd) == pytest.approx(expected, rel=1e-12)
    z = iso8608("D", LENGTH, DX, np.random.default_rng(3), size=4)
    assert np.var(z, axis=1).mean() == pytest.approx(expected, rel=0.05)
    # zero mean (no DC term): the sample mean is small compared with the standard deviation
    assert np.all(np.abs(z.mean(axis=1)) < 0.1 * math.sqrt(expected))


def test_short_road_keeps_long_wavelengths():
    # A 30 m road is a window of a longer realisation: its ensemble mean square (about the
    # ensemble mean 0, not each record's own mean) is still the band variance, which the
    # 9–90 m wavelengths dominate.
    z = iso8608("C", 30.0, 0.02, np.random.default_rng(5), size=400)
    assert z.shape == (400, 1501)
    assert np.mean(z**2) == pytest.approx(iso8608_variance(256e-6), rel=0.15)


def test_samples_grid_and_roughness_override():
    z = iso8608("B", 10.0, 0.1, np.random.default_rng(0))
    assert z.shape == (101,)  # x = 0, 0.1, …, 10
    a = iso8608(None, 500.0, 0.05, np.random.default_rng(9), gd_n0_m3=1e-5)
    b = iso8608(None, 500.0, 0.05, np.random.default_rng(9), gd_n0_m3=4e-5)
    np.testing.assert_allclose(b, 2.0 * a, rtol=1e-12, atol=1e-15)  # amplitude ∝ sqrt(G_d)


def test_determinism_same_seed_identical_different_seed_differs():
    a = iso8608("C", 200.0, 0.05, np.random.default_rng(42))
    b = iso8608("C", 200.0, 0.05, np.random.default_rng(42))
    c = iso8608("C", 200.0, 0.05, np.random.default_rng(43))
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)
    pair = iso8608("C", 200.0, 0.05, np.random.default_rng(42), size=2)
    assert not np.allclose(pair[0], pair[1])


def test_within_class_draws_inside_limits():
    rng = np.random.default_rng(1)
    draws = np.array([draw_gd_n0("C", rng) for _ in range(200)])
    assert np.all((draws >= 128e-6) & (draws <= 512e-6))
    assert np.exp(np.log(draws).mean()) == pytest.approx(256e-6, rel=0.1)
    a_draws = np.array([draw_gd_n0("A", rng) for _ in range(50)])
    assert np.all((a_draws >= 8e-6) & (a_draws <= 32e-6))
    z = iso8608("C", 100.0, 0.05, np.random.default_rng(2), within_class=True)
    assert z.shape == (2001,)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"road_class": "I"}, "road_class"),
        ({"road_class": "a"}, "road_class"),
        ({"road_class": None}, "road_class"),
        ({"length_m": 0.0}, "length_m"),
        ({"length_m": -5.0}, "length_m"),
        ({"dx_m": 0.0}, "dx_m"),
        ({"dx_m": -0.1}, "dx_m"),
        ({"dx_m": 0.5}, "dx_m"),  # Nyquist 1 cycle/m < 2.83 cycle/m
        ({"waviness": 0.0}, "waviness"),
        ({"waviness": float("nan")}, "waviness"),
        ({"band_cpm": (1.0, 0.5)}, "band_cpm"),
        ({"band_cpm": (0.0, 1.0)}, "band_cpm"),
        ({"gd_n0_m3": 1e-5}, "gd_n0_m3"),  # both class and G_d given
        ({"size": 0}, "size"),
    ],
)
def test_bad_input_raises_naming_parameter(kwargs, name):
    args = {"road_class": "B", "length_m": 100.0, "dx_m": 0.05,
            "rng": np.random.default_rng(0)} | kwargs
    with pytest.raises(ValueError, match=name):
        iso8608(**args)


def test_rng_must_be_generator_and_unknown_kwargs_rejected():
    with pytest.raises(ValueError, match="rng"):
        iso8608("B", 100.0, 0.05, 123)  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        iso8608("B", 100.0, 0.05, np.random.default_rng(0), roughness=2)  # type: ignore[call-arg]
