"""ISO 2631-1:1997 frequency weightings Wk and Wd: parameters (Annex A), the discrete
second-order sections, and a step-by-step filter.

Discretisation of the weightings
--------------------------------
Each of the four analogue stages is a second-order section mapped to ``z`` by the bilinear
transform **with prewarping at the section's own characteristic frequency** (f1, f2, f4 and
√(f5·f6)). The bilinear map is chosen over ZOH/matched-z because the stages have finite zeros
(the a–v transition's ``1 + s/ω3`` and the upward step's complex zeros): ZOH adds a half-sample
delay and misplaces those zeros, matched-z gets the gain of a zero wrong away from DC, whereas the
bilinear map is exact at the prewarp frequency, keeps every stage stable for any sampling rate and
is the construction used by ISO 8041-style instrument implementations. The same second-order
sections (:func:`iso_weighting_sos`) drive both :class:`ISOWeightingFilter` (step by step, with
state) and :func:`frequency_weighted` (whole record, ``scipy.signal.sosfilt``), so the two agree
to round-off.

The band-limiting low-pass (f2 = 100 Hz) is kept only when ``fs_hz >= 2.5 * f2`` (250 Hz). At the
environments' control rate (fs = 100 Hz) f2 lies above the 50 Hz Nyquist frequency and cannot be
represented; it is **omitted**. Justification: (i) a sampled signal has no content above Nyquist,
so there is nothing for the band limit to remove; (ii) inside the comfort band that matters here
(0.5–80 Hz, and in practice 0.5–20 Hz for body motion) the analogue low-pass changes the gain by
less than 0.04 % up to 16 Hz and by 3 % at 50 Hz; (iii) the bilinear map already drives the gain
to zero at Nyquist. Measured gain error of the fs = 100 Hz design against the continuous
weighting (max over the band, Wk / Wd): 0.14 % / 0.39 % up to 4 Hz, 0.26 % / 2.0 % up to 8 Hz,
2.8 % / 8.5 % up to 16 Hz, 8 % / 13 % up to 20 Hz; beyond ~0.3 fs the discrete weighting falls
well below the standard (−32 % / −35 % at 31.5 Hz) because of frequency warping of the a–v
transition. At fs = 2 kHz the error is below 0.02 % from 1 to 16 Hz. Vehicle body motion lives
in 0.5–10 Hz, where the 100 Hz design is adequate; weight a record sampled at a higher rate
(e.g. the physics substeps) when the 16–80 Hz band matters. ``tests/test_metrics.py`` pins these
bounds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numba import njit
from numpy.typing import ArrayLike

from suspension_env.validation import check_choice, check_positive

Array = np.ndarray
Weighting = Literal["Wk", "Wd"]

# fs must be at least this multiple of f2 for the band-limiting low-pass to be kept (see module
# docstring): below it f2 is at or too close to Nyquist for the bilinear map to reproduce it.
LOWPASS_MIN_FS_RATIO = 2.5


@dataclass(frozen=True)
class ISOWeightingParameters:
    """Parameters of one ISO 2631-1 frequency weighting (Annex A).

    ``None`` marks an absent stage (the standard writes ∞): ``f3 = None`` removes the numerator
    zero of the a–v transition, ``f5 = f6 = None`` removes the upward step.
    """

    f1_hz: float  # Hz, band-limiting high-pass corner (Butterworth, Q1 = 1/√2)
    f2_hz: float  # Hz, band-limiting low-pass corner (Butterworth, Q2 = 1/√2)
    f3_hz: float | None  # Hz, a–v transition zero
    f4_hz: float  # Hz, a–v transition pole pair
    q4: float  # 1, a–v transition quality factor
    f5_hz: float | None  # Hz, upward-step zero pair
    q5: float | None  # 1, upward-step zero quality factor
    f6_hz: float | None  # Hz, upward-step pole pair
    q6: float | None  # 1, upward-step pole quality factor

    def __post_init__(self) -> None:
        # Not check_dataclass_fields: absent stages are None, present ones must be > 0.
        for name in ("f1_hz", "f2_hz", "f3_hz", "f4_hz", "q4", "f5_hz", "q5", "f6_hz", "q6"):
            value = getattr(self, name)
            if value is not None:
                check_positive(f"{type(self).__name__}.{name}", value)
        step = (self.f5_hz, self.q5, self.f6_hz, self.q6)
        if any(v is None for v in step) and not all(v is None for v in step):
            raise ValueError(
                f"{type(self).__name__}: f5_hz, q5, f6_hz, q6 must be all set or all None, "
                f"got {step!r}"
            )
        if self.f1_hz >= self.f2_hz:
            raise ValueError(
                f"{type(self).__name__}.f1_hz must be < f2_hz, got {self.f1_hz} >= {self.f2_hz}"
            )


#: ISO 2631-1:1997 Annex A parameters (identical in ISO 8041). Q1 = Q2 = 1/√2 for both.
ISO_WEIGHTINGS: dict[str, ISOWeightingParameters] = {
    # Wk: vertical (z) acceleration, seated/standing/recumbent — the comfort weighting for heave.
    "Wk": ISOWeightingParameters(
        f1_hz=0.4, f2_hz=100.0, f3_hz=12.5, f4_hz=12.5, q4=0.63,
        f5_hz=2.37, q5=0.91, f6_hz=3.35, q6=0.91,
    ),
    # Wd: horizontal (x, y) acceleration — no upward step.
    "Wd": ISOWeightingParameters(
        f1_hz=0.4, f2_hz=100.0, f3_hz=2.0, f4_hz=2.0, q4=0.63,
        f5_hz=None, q5=None, f6_hz=None, q6=None,
    ),
}

_Q_BUTTERWORTH = 1.0 / math.sqrt(2.0)


def _params(weighting: str) -> ISOWeightingParameters:
    check_choice("weighting", weighting, ISO_WEIGHTINGS)
    return ISO_WEIGHTINGS[weighting]


def _analog_sections(
    p: ISOWeightingParameters, include_lowpass: bool
) -> list[tuple[tuple[float, float, float], tuple[float, float, float], float]]:
    """Analogue stages as ``(num, den, prewarp_hz)``, polynomials in s, highest power first."""
    w1, w2, w4 = (2 * math.pi * f for f in (p.f1_hz, p.f2_hz, p.f4_hz))
    sections = [
        # High-pass band limit: s² / (s² + ω1 s/Q1 + ω1²).
        ((1.0, 0.0, 0.0), (1.0, w1 / _Q_BUTTERWORTH, w1**2), p.f1_hz),
    ]
    if include_lowpass:
        # Low-pass band limit: ω2² / (s² + ω2 s/Q2 + ω2²).
        sections.append(((0.0, 0.0, w2**2), (1.0, w2 / _Q_BUTTERWORTH, w2**2), p.f2_hz))
    # a–v transition: (1 + s/ω3) / (1 + s/(Q4 ω4) + s²/ω4²), multiplied through by ω4².
    zero = 0.0 if p.f3_hz is None else w4**2 / (2 * math.pi * p.f3_hz)
    sections.append(((0.0, zero, w4**2), (1.0, w4 / p.q4, w4**2), p.f4_hz))
    if p.f5_hz is not None and p.q5 is not None and p.f6_hz is not None and p.q6 is not None:
        # Upward step: (s² + ω5 s/Q5 + ω5²) / (s² + ω6 s/Q6 + ω6²) (unity gain at high f); its
        # four parameters are all set or all None (ISOWeightingParameters checks).
        w5, w6 = 2 * math.pi * p.f5_hz, 2 * math.pi * p.f6_hz
        sections.append(
            ((1.0, w5 / p.q5, w5**2), (1.0, w6 / p.q6, w6**2), math.sqrt(p.f5_hz * p.f6_hz))
        )
    return sections


def _bilinear_biquad(
    num: tuple[float, float, float], den: tuple[float, float, float], fs: float, f0: float
) -> Array:
    """Bilinear transform of a biquad in s, prewarped so that it is exact at ``f0`` Hz.

    Substitutes ``s = K (1 − z⁻¹)/(1 + z⁻¹)`` with ``K = ω0 / tan(ω0 / (2 fs))`` and returns one
    SOS row ``[b0, b1, b2, 1, a1, a2]``.
    """
    w0 = 2 * math.pi * f0
    k = w0 / math.tan(w0 / (2 * fs))

    def z_poly(c: tuple[float, float, float]) -> tuple[float, float, float]:
        c2, c1, c0 = c[0] * k * k, c[1] * k, c[2]
        return c2 + c1 + c0, 2 * (c0 - c2), c2 - c1 + c0

    b, a = z_poly(num), z_poly(den)
    return np.array([b[0], b[1], b[2], a[0], a[1], a[2]]) / a[0]


def _check_fs(fs_hz: float, p: ISOWeightingParameters) -> None:
    check_positive("fs_hz", fs_hz)
    # The stages other than the low-pass must lie below Nyquist to be prewarped at all.
    stage_hz = [f for f in (p.f1_hz, p.f3_hz, p.f4_hz, p.f5_hz, p.f6_hz) if f is not None]
    minimum = 2.0 * max(stage_hz)
    if fs_hz <= minimum:
        raise ValueError(
            f"fs_hz must be > {minimum} Hz (twice the highest stage frequency of the weighting), "
            f"got {fs_hz!r}"
        )


def lowpass_included(weighting: Weighting, fs_hz: float) -> bool:
    """Whether the discrete design at ``fs_hz`` keeps the band-limiting low-pass (fs ≥ 2.5·f2)."""
    p = _params(weighting)
    _check_fs(fs_hz, p)
    return fs_hz >= LOWPASS_MIN_FS_RATIO * p.f2_hz


def iso_weighting_sos(weighting: Weighting, fs_hz: float) -> Array:
    """Second-order sections of the discrete ISO 2631-1 weighting at ``fs_hz``.

    The single design function behind :class:`ISOWeightingFilter` and
    :func:`frequency_weighted`.

    Parameters
    ----------
    weighting : {"Wk", "Wd"}
    fs_hz : float
        Sampling rate (Hz); must exceed twice the highest a–v/upward-step frequency (25 Hz for
        Wk, 4 Hz for Wd). The low-pass band limit is included only if ``fs_hz >= 250``.

    Returns
    -------
    numpy.ndarray, shape (n_sections, 6)
        ``scipy.signal`` SOS layout ``[b0, b1, b2, 1, a1, a2]``.
    """
    p = _params(weighting)
    _check_fs(fs_hz, p)
    sections = _analog_sections(p, fs_hz >= LOWPASS_MIN_FS_RATIO * p.f2_hz)
    return np.vstack([_bilinear_biquad(n, d, float(fs_hz), f0) for n, d, f0 in sections])


def iso_weighting_response(f_hz: ArrayLike, weighting: Weighting = "Wk") -> Array:
    """Complex frequency response of the **continuous** ISO 2631-1 weighting (all four stages).

    ``abs()`` of it reproduces the standard's one-third-octave factors (ISO 2631-1 Table 3).

    Parameters
    ----------
    f_hz : array_like
        Frequencies (Hz), ≥ 0.
    weighting : {"Wk", "Wd"}
    """
    p = _params(weighting)
    f = np.asarray(f_hz, dtype=float)
    if not np.all(np.isfinite(f)) or np.any(f < 0):
        raise ValueError("f_hz must contain finite frequencies >= 0 Hz")
    s = 2j * np.pi * f
    h = np.ones_like(s)
    for num, den, _ in _analog_sections(p, include_lowpass=True):
        h = h * np.polyval(num, s) / np.polyval(den, s)
    return h


@njit(cache=True, inline="always")
def sos_sample(sos: Array, z: Array, channel: int, x: float) -> float:
    """One sample of ``channel`` through the second-order sections ``sos`` (direct form II
    transposed, as ``scipy.signal.sosfilt``), the state ``z`` (sections, 2, channels) advanced
    in place: the one recursion of :class:`ISOWeightingFilter` and of the envs' kernel."""
    y = x
    for s in range(sos.shape[0]):
        x_in = y
        y = sos[s, 0] * x_in + z[s, 0, channel]
        z[s, 0, channel] = sos[s, 1] * x_in - sos[s, 4] * y + z[s, 1, channel]
        z[s, 1, channel] = sos[s, 2] * x_in - sos[s, 5] * y
    return y


@njit(cache=True)
def _sos_block(sos: Array, z: Array, x: Array) -> Array:
    out = np.empty_like(x)
    for c in range(x.shape[0]):
        for j in range(x.shape[1]):
            out[c, j] = sos_sample(sos, z, c, x[c, j])
    return out


class ISOWeightingFilter:
    """ISO 2631-1 frequency weighting applied sample by sample to ``N`` channels.

    Direct-form-II-transposed second-order sections (:func:`sos_sample`), the same recursion
    and coefficients as ``scipy.signal.sosfilt`` with the SOS from :func:`iso_weighting_sos`, so
    feeding a record through :meth:`step` reproduces :func:`frequency_weighted` to round-off
    (tested to 1e-12).

    Parameters
    ----------
    weighting : {"Wk", "Wd"}
    fs_hz : float
        Sampling rate (Hz), e.g. ``1 / control_dt``.
    n_channels : int
        Number of independent channels (batch size ``N``).

    Examples
    --------
    >>> filt = ISOWeightingFilter("Wk", fs_hz=100.0, n_channels=2)
    >>> y = filt.step(np.array([0.1, -0.2]))  # (2,) weighted acceleration, m/s²
    """

    def __init__(
        self, weighting: Weighting = "Wk", fs_hz: float = 100.0, n_channels: int = 1
    ) -> None:
        self.sos = np.ascontiguousarray(iso_weighting_sos(weighting, fs_hz))
        self.sos.flags.writeable = False
        if isinstance(n_channels, bool) or not isinstance(n_channels, int | np.integer) or (
            n_channels < 1
        ):
            raise ValueError(f"n_channels must be an integer >= 1, got {n_channels!r}")
        self.weighting = weighting
        self.fs_hz = float(fs_hz)
        self.n_channels = int(n_channels)
        self.lowpass_included = bool(self.fs_hz >= LOWPASS_MIN_FS_RATIO * _params(weighting).f2_hz)
        #: The filter state (sections, 2, channels), advanced in place.
        self.z = np.zeros((len(self.sos), 2, self.n_channels))

    def reset(self, mask: ArrayLike | None = None) -> None:
        """Zero the filter state (rest initial condition, as ``sosfilt`` without ``zi``) of the
        channels selected by the boolean ``mask`` (all by default)."""
        if mask is None:
            self.z[...] = 0.0
            return
        m = np.asarray(mask, dtype=bool)
        if m.shape != (self.n_channels,):
            raise ValueError(f"mask must have shape ({self.n_channels},), got {m.shape}")
        self.z[:, :, m] = 0.0

    def step(self, x: ArrayLike) -> Array:
        """Weight one sample per channel.

        Parameters
        ----------
        x : array_like, shape (n_channels,)
            Unweighted acceleration (m/s²).

        Returns
        -------
        numpy.ndarray, shape (n_channels,)
            Frequency-weighted acceleration (m/s²).
        """
        y = np.asarray(x, dtype=float)
        if y.shape != (self.n_channels,):
            raise ValueError(f"x must have shape ({self.n_channels},), got {y.shape}")
        return self.filter(y[:, None])[:, 0]

    def filter(self, x: ArrayLike) -> Array:
        """Weight a block of consecutive samples per channel, continuing from the state.

        Parameters
        ----------
        x : array_like, shape (n_channels, n_samples)
            Unweighted acceleration (m/s²), oldest sample first.

        Returns
        -------
        numpy.ndarray, shape (n_channels, n_samples)
            Frequency-weighted acceleration (m/s²): what :meth:`step` returns sample by sample.
        """
        y = np.ascontiguousarray(x, dtype=float)
        if y.ndim != 2 or y.shape[0] != self.n_channels:
            raise ValueError(f"x must have shape ({self.n_channels}, n_samples), got {y.shape}")
        return _sos_block(self.sos, self.z, y)
