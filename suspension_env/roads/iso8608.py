"""ISO 8608 random road profiles (Ahn et al. 2023, eq (32) and Table 1, extended to classes D–H).

The displacement PSD of a road class is (Ahn et al. 2023, eq (32))::

    G_d(n) = G_d(n0) (n / n0)^(-w),   n0 = 0.1 cycle/m,

with the degree of roughness ``G_d(n0)`` of Table 1 (classes A–C, printed) extended to D–H by
ISO 8608 itself: every class spans a factor 4 in ``G_d(n0)`` and the geometric means are
``16 · 4^k · 10⁻⁶ m³`` (A: 16, …, H: 262 144). Profiles are sums of sinusoids with random phases
(the method of ISO 8608 Annex F), evaluated for all samples at once with one inverse real FFT.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from suspension_env.validation import (
    check_choice,
    check_positive,
    check_range,
)

#: Reference spatial frequency of eq (32), cycle/m (Ahn et al. 2023, Table 1 caption).
N0_CPM: float = 0.1

#: Default spatial band, cycle/m: the range over which ISO 8608 classifies roads (wavelengths
#: 0.35 m … 91 m). Below ~0.011 cycle/m the "road" is terrain that a vehicle follows
#: quasi-statically (and the n^-w law would give unbounded variance); above ~2.83 cycle/m the
#: tyre contact patch (0.1–0.3 m long) filters the profile. At 5 km/h (tractor) the band maps
#: to 0.015–3.9 Hz, at 60 km/h to 0.18–47 Hz.
ISO8608_BAND_CPM: tuple[float, float] = (0.011, 2.83)


@dataclass(frozen=True)
class RoadClass:
    """Degree of roughness ``G_d(n0)`` of one ISO 8608 class (Ahn et al. 2023, Table 1).

    ``lower_m3 = 0`` means "no lower limit" (class A) and ``upper_m3 = inf`` "no upper limit"
    (class H), as in ISO 8608.
    """

    name: str
    lower_m3: float  # m³, lower class limit of G_d(n0) (0 = none)
    mean_m3: float  # m³, geometric mean of G_d(n0)
    upper_m3: float  # m³, upper class limit of G_d(n0) (inf = none)

    def __post_init__(self) -> None:
        check_positive(f"RoadClass.mean_m3 ({self.name})", self.mean_m3)
        check_range(f"RoadClass.lower_m3 ({self.name})", self.lower_m3, 0.0, self.mean_m3)
        if not self.upper_m3 >= self.mean_m3:
            raise ValueError(f"RoadClass.upper_m3 ({self.name}) must be >= mean_m3, "
                             f"got {self.upper_m3!r}")

    @property
    def sampling_limits_m3(self) -> tuple[float, float]:
        """Finite limits used to draw ``G_d(n0)`` inside the class (m³).

        An open limit (A below, H above) is replaced by the geometric extension of the class
        ladder (``mean / 2`` and ``2 · mean``), so every class spans the same factor 4.
        """
        low = self.lower_m3 if self.lower_m3 > 0 else self.mean_m3 / 2.0
        high = self.upper_m3 if math.isfinite(self.upper_m3) else self.mean_m3 * 2.0
        return low, high


def _build_classes() -> Mapping[str, RoadClass]:
    classes = {}
    for k, name in enumerate("ABCDEFGH"):
        mean = 16e-6 * 4.0**k
        lower = 0.0 if name == "A" else mean / 2.0
        upper = math.inf if name == "H" else mean * 2.0
        classes[name] = RoadClass(name, lower, mean, upper)
    return MappingProxyType(classes)


#: ISO 8608 classes A–H; A–C as printed in Ahn et al. 2023 Table 1 (A: –/16/32, B: 32/64/128,
#: C: 128/256/512 · 10⁻⁶ m³), D–H continued with the same factor-4 ladder.
ROAD_CLASSES: Mapping[str, RoadClass] = _build_classes()


def road_class_gd_n0(road_class: str) -> float:
    """Geometric-mean ``G_d(n0)`` (m³) of an ISO 8608 class ``"A"`` … ``"H"``."""
    check_choice("road_class", road_class, ROAD_CLASSES)
    return ROAD_CLASSES[road_class].mean_m3


def draw_gd_n0(road_class: str, rng: np.random.Generator) -> float:
    """Draw ``G_d(n0)`` (m³) log-uniformly between the class limits (see ``sampling_limits_m3``)."""
    check_choice("road_class", road_class, ROAD_CLASSES)
    _check_rng(rng)
    low, high = ROAD_CLASSES[road_class].sampling_limits_m3
    return float(math.exp(rng.uniform(math.log(low), math.log(high))))


def iso8608_psd(
    n_cpm: np.ndarray | float, gd_n0_m3: float, waviness: float = 2.0, n0_cpm: float = N0_CPM
) -> np.ndarray:
    """One-sided displacement PSD ``G_d(n)`` (m³ = m²/(cycle/m)) of Ahn et al. 2023 eq (32)."""
    check_positive("gd_n0_m3", gd_n0_m3)
    check_positive("n0_cpm", n0_cpm)
    _check_waviness(waviness)
    n = np.asarray(n_cpm, dtype=float)
    if np.any(~np.isfinite(n)) or np.any(n <= 0):
        raise ValueError("n_cpm must be finite and > 0 (cycle/m)")
    return gd_n0_m3 * (n / n0_cpm) ** (-waviness)


def iso8608_variance(
    gd_n0_m3: float,
    waviness: float = 2.0,
    band_cpm: tuple[float, float] = ISO8608_BAND_CPM,
    n0_cpm: float = N0_CPM,
) -> float:
    """Closed-form variance (m²) of an ISO 8608 profile limited to ``band_cpm``: ∫ G_d(n) dn."""
    low, high = _check_band(band_cpm)
    check_positive("gd_n0_m3", gd_n0_m3)
    _check_waviness(waviness)
    return float(_psd_integral(np.array([low]), np.array([high]), gd_n0_m3, waviness, n0_cpm)[0])


def iso8608(
    road_class: str | None,
    length_m: float,
    dx_m: float,
    rng: np.random.Generator,
    waviness: float = 2.0,
    *,
    gd_n0_m3: float | None = None,
    within_class: bool = False,
    band_cpm: tuple[float, float] = ISO8608_BAND_CPM,
    n0_cpm: float = N0_CPM,
    size: int | None = None,
) -> np.ndarray:
    """Random ISO 8608 road displacement (m) at x = 0, dx, 2·dx, …, ≤ ``length_m``.

    Sum of sinusoids with deterministic amplitudes and independent uniform phases (ISO 8608
    Annex F)::

        z(x) = Σ_k sqrt(2 ∫_bin_k G_d(n) dn) · cos(2π n_k x + φ_k),   φ_k ~ U[0, 2π),

    over the FFT grid ``n_k = k / (M·dx)`` inside ``band_cpm``, summed for all x with one inverse
    real FFT. ``∫_bin G_d`` is the closed-form integral of eq (32) over each bin (clipped to the
    band), so the profile variance equals :func:`iso8608_variance` for any resolution. ``M`` is at
    least the number of samples and at least ``8 / (n_low · dx)``: a short road is a window of a
    longer periodic realisation, so it still contains the long wavelengths of the band. The
    profile is Gaussian to a good approximation, zero-mean in expectation (no DC term).

    Parameters
    ----------
    road_class : {"A", …, "H"} or None
        ISO 8608 class; its geometric-mean ``G_d(n0)`` is used (or a draw within the class limits
        if ``within_class``). ``None`` requires ``gd_n0_m3``.
    length_m : float
        Road length (m), > 0.
    dx_m : float
        Sample spacing (m), > 0; must resolve the band: ``dx_m <= 1 / (2 · band_cpm[1])``.
    rng : numpy.random.Generator
        Source of all randomness (phases and, if ``within_class``, ``G_d(n0)``).
    waviness : float
        Exponent ``w`` of eq (32) (2 for most roads, Ahn et al. 2023), in (0, 5].
    gd_n0_m3 : float, optional
        Degree of roughness ``G_d(n0)`` (m³) given directly, instead of ``road_class``.
    within_class : bool
        Draw ``G_d(n0)`` log-uniformly within the class limits (one draw per call, shared by all
        ``size`` profiles) instead of using the geometric mean.
    band_cpm : (float, float)
        Spatial band (cycle/m) that carries power; default ISO 8608's 0.011–2.83 cycle/m.
    n0_cpm : float
        Reference spatial frequency (cycle/m) of eq (32).
    size : int, optional
        Number of independent profiles; ``None`` returns shape ``(n_x,)``, an int ``(size, n_x)``.
    """
    gd = _resolve_gd(road_class, gd_n0_m3, within_class, rng)
    check_positive("length_m", length_m)
    check_positive("dx_m", dx_m)
    _check_waviness(waviness)
    check_positive("n0_cpm", n0_cpm)
    low, high = _check_band(band_cpm)
    nyquist = 0.5 / dx_m
    if high > nyquist:
        raise ValueError(f"dx_m must be <= 1/(2·band_cpm[1]) = {0.5 / high:.6g} m so the band "
                         f"is resolved, got dx_m={dx_m!r} (band_cpm={band_cpm!r})")
    n_profiles = 1 if size is None else _check_size(size)
    _check_rng(rng)
    import scipy.fft

    n_x = math.floor(length_m / dx_m + 1e-9) + 1
    m = scipy.fft.next_fast_len(max(n_x, math.ceil(8.0 / (low * dx_m))), real=True)
    dn = 1.0 / (m * dx_m)
    k = np.arange(1, (m + 1) // 2)  # positive bins below Nyquist (the Nyquist bin is not used)
    n_k = k * dn
    lo_edge = np.clip(n_k - dn / 2, low, high)
    hi_edge = np.clip(n_k + dn / 2, low, high)
    inside = hi_edge > lo_edge
    k, lo_edge, hi_edge = k[inside], lo_edge[inside], hi_edge[inside]
    amplitude = np.sqrt(2.0 * _psd_integral(lo_edge, hi_edge, gd, waviness, n0_cpm))

    phases = rng.uniform(0.0, 2.0 * np.pi, size=(n_profiles, k.size))
    spectrum = np.zeros((n_profiles, m // 2 + 1), dtype=complex)
    # irfft(X)[j] = (2/M) Σ_k Re(X_k e^{2πi kj/M}) for 0 < k < M/2, hence the factor M/2.
    spectrum[:, k] = (m / 2.0) * amplitude * np.exp(1j * phases)
    profiles = scipy.fft.irfft(spectrum, n=m, axis=-1)[:, :n_x]
    return profiles[0] if size is None else profiles


def _psd_integral(
    n1: np.ndarray, n2: np.ndarray, gd: float, waviness: float, n0: float
) -> np.ndarray:
    """∫_{n1}^{n2} G_d(n0) (n/n0)^(-w) dn in closed form (m²)."""
    if abs(waviness - 1.0) < 1e-12:
        return gd * n0 * np.log(n2 / n1)
    p = 1.0 - waviness
    return gd * n0**waviness * (n2**p - n1**p) / p


def _resolve_gd(
    road_class: str | None, gd_n0_m3: float | None, within_class: bool, rng: np.random.Generator
) -> float:
    if road_class is None and gd_n0_m3 is None:
        raise ValueError("road_class must be one of ['A', ..., 'H'] unless gd_n0_m3 is given")
    if road_class is not None and gd_n0_m3 is not None:
        raise ValueError("give either road_class or gd_n0_m3, not both")
    if gd_n0_m3 is not None:
        check_positive("gd_n0_m3", gd_n0_m3)
        if within_class:
            raise ValueError("within_class=True needs road_class, not gd_n0_m3")
        return float(gd_n0_m3)
    check_choice("road_class", road_class, ROAD_CLASSES)
    road_class = str(road_class)  # one of ROAD_CLASSES, checked
    return draw_gd_n0(road_class, rng) if within_class else ROAD_CLASSES[road_class].mean_m3


def _check_band(band_cpm: tuple[float, float]) -> tuple[float, float]:
    try:
        low, high = (float(v) for v in band_cpm)
    except (TypeError, ValueError):
        raise ValueError(
            f"band_cpm must be a pair (low, high) in cycle/m, got {band_cpm!r}") from None
    check_positive("band_cpm[0]", low)
    check_positive("band_cpm[1]", high)
    if not high > low:
        raise ValueError(f"band_cpm must satisfy 0 < low < high (cycle/m), got {band_cpm!r}")
    return low, high


def _check_waviness(waviness: float) -> None:
    check_range("waviness", waviness, 0.0, 5.0, low_open=True)


def _check_size(size: int) -> int:
    if isinstance(size, bool) or not isinstance(size, int | np.integer) or size < 1:
        raise ValueError(f"size must be an integer >= 1 or None, got {size!r}")
    return int(size)


def _check_rng(rng: np.random.Generator) -> None:
    if not isinstance(rng, np.random.Generator):
        raise ValueError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")


__all__ = [
    "ISO8608_BAND_CPM",
    "N0_CPM",
    "ROAD_CLASSES",
    "RoadClass",
    "draw_gd_n0",
    "iso8608",
    "iso8608_psd",
    "iso8608_variance",
    "road_class_gd_n0",
]

