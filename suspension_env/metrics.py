"""Ride, handling and actuator metrics, including the ISO 2631-1 frequency weightings.

Every whole-record metric reduces along the **last** axis, so a ``(T,)`` record gives a ``float``
and an ``(N, T)`` batch of records gives an ``(N,)`` array.

Sources
-------
* Ahn et al. 2023 (tractor): RMS eq (51), peak value (performance index 1, section 3.2), reduction
  ratio eq (52), accuracy index eq (50), semi-active mechanical power eq (29).
* ISO 2631-1:1997 *Mechanical vibration and shock — Evaluation of human exposure to whole-body
  vibration*: frequency weightings Wk (vertical, seated/standing/recumbent z-axis) and Wd
  (horizontal x/y) from the normative Annex A (band limiting, acceleration–velocity transition and
  upward step; parameters also listed in ISO 8041, Table 3.1 of the HVM200 manual reproduces them),
  weighted r.m.s. a_w (clause 6.1), running r.m.s. and MTVV (clause 6.3.1), VDV (clause 6.3.2)
  and the crest factor (clause 6.2.1); the one-third-octave factors of Table 3 are the check.

The weightings themselves (their parameters, discrete design and step filter) are
:mod:`suspension_env.iso2631`'s; this module re-exports them.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numpy.typing import ArrayLike

# The weightings, re-exported: ``metrics`` is where users find every ride quantity.
from suspension_env.iso2631 import ISO_WEIGHTINGS as ISO_WEIGHTINGS
from suspension_env.iso2631 import LOWPASS_MIN_FS_RATIO as LOWPASS_MIN_FS_RATIO
from suspension_env.iso2631 import ISOWeightingFilter as ISOWeightingFilter
from suspension_env.iso2631 import ISOWeightingParameters as ISOWeightingParameters
from suspension_env.iso2631 import Weighting as Weighting
from suspension_env.iso2631 import iso_weighting_response as iso_weighting_response
from suspension_env.iso2631 import iso_weighting_sos as iso_weighting_sos
from suspension_env.iso2631 import lowpass_included as lowpass_included
from suspension_env.iso2631 import sos_sample as sos_sample
from suspension_env.validation import check_nonnegative, check_positive

Array = np.ndarray

@njit(cache=True, inline="always")
def ride_sample(channel: int, a: float, sos: Array, z: Array, ring: Array, count: Array,
                sums: Array, maxes: Array, window_sum: Array) -> float:
    """Add one unweighted acceleration sample ``a`` (m/s²) of ``channel`` to the running ride
    metrics (the state arrays of :class:`RunningRideMetrics`, advanced in place); returns it
    Wk-weighted. The one update of the class and of the envs' kernel."""
    aw = sos_sample(sos, z, channel, a)
    a_sq = a * a
    aw_sq = aw * aw
    sums[channel, 0] += a_sq
    sums[channel, 1] += aw_sq
    sums[channel, 2] += aw_sq * aw_sq
    # Running window: the new square enters, the one a window older leaves.
    slot = count[channel] % ring.shape[1]
    window_sum[channel] += aw_sq - ring[channel, slot]
    ring[channel, slot] = aw_sq
    count[channel] += 1
    maxes[channel, 0] = max(maxes[channel, 0], a_sq)
    maxes[channel, 1] = max(maxes[channel, 1], aw_sq)
    if count[channel] >= ring.shape[1]:  # complete windows only
        maxes[channel, 2] = max(maxes[channel, 2], window_sum[channel])
    return aw


@njit(cache=True)
def _ride_block(acc: Array, sos: Array, z: Array, ring: Array, count: Array, sums: Array,
                maxes: Array, window_sum: Array) -> Array:
    out = np.empty_like(acc)
    for c in range(acc.shape[0]):
        for j in range(acc.shape[1]):
            out[c, j] = ride_sample(c, acc[c, j], sos, z, ring, count, sums, maxes, window_sum)
    return out


class RunningRideMetrics:
    """ISO 2631-1 ride metrics of ``N`` acceleration channels fed sample by sample.

    The same figures as the whole-record functions (:func:`rms`, :func:`peak`,
    :func:`weighted_rms`, :func:`vdv`, :func:`mtvv`, :func:`crest_factor` of the weighted
    signal) without keeping the record: running sums, maxima, the weighting filter's state and
    the last ``integration_time_s`` of weighted squares for the running r.m.s.
    (:func:`ride_sample`). A vector env of 1024 rows then holds 8 MB instead of one (N, T)
    array per episode (tested against the whole-record functions to 1e-9).

    Parameters
    ----------
    fs_hz : float
        Sampling rate (Hz).
    n_channels : int
        Number of independent channels (batch size ``N``).
    weighting : {"Wk", "Wd"}
    integration_time_s : float
        Running r.m.s. window of the MTVV (ISO 2631-1 clause 6.3.1: 1 s).
    """

    def __init__(self, fs_hz: float, n_channels: int, weighting: Weighting = "Wk",
                 integration_time_s: float = 1.0) -> None:
        check_positive("integration_time_s", integration_time_s)
        self.filter = ISOWeightingFilter(weighting, fs_hz, n_channels)
        self.fs_hz = float(fs_hz)
        self.window = max(1, round(integration_time_s * fs_hz))
        n = self.filter.n_channels
        #: The state (:func:`ride_sample`): the last ``window`` weighted squares, the sample
        #: count, Σa², Σa_w², Σa_w⁴, max a², max a_w², the largest complete window's Σa_w²,
        #: and the current window's Σa_w².
        self.ring = np.zeros((n, self.window))
        self.count = np.zeros(n, dtype=np.int64)
        self.sums = np.zeros((n, 3))
        self.maxes = np.zeros((n, 3))
        self.window_sum = np.zeros(n)

    @property
    def state(self) -> tuple[Array, ...]:
        """The arrays :func:`ride_sample` advances, after the sample and channel."""
        return (self.filter.sos, self.filter.z, self.ring, self.count, self.sums, self.maxes,
                self.window_sum)

    def reset(self, mask: ArrayLike | None = None) -> None:
        """Start the channels in the boolean ``mask`` (all by default) afresh."""
        rows = slice(None) if mask is None else np.asarray(mask, dtype=bool)
        self.filter.reset(mask)
        for array in (self.ring, self.count, self.sums, self.maxes, self.window_sum):
            array[rows] = 0

    def update(self, acc: ArrayLike) -> Array:
        """Add consecutive samples (n_channels, n_samples) of unweighted acceleration (m/s²);
        returns them weighted."""
        a = np.ascontiguousarray(acc, dtype=float)
        if a.ndim != 2 or a.shape[0] != self.filter.n_channels:
            raise ValueError(f"acc must have shape ({self.filter.n_channels}, n_samples), got "
                             f"{a.shape}")
        return _ride_block(a, *self.state)

    def values(self, channel: int) -> dict[str, float]:
        """``rms_acc``, ``peak_acc``, ``a_w``, ``vdv``, ``mtvv`` (a record shorter than the
        window: its whole r.m.s.) and ``crest_factor`` (peak / r.m.s. of the weighted signal;
        0 for a silent record) of ``channel``'s samples so far."""
        n = int(self.count[channel])
        if n == 0:
            raise ValueError(f"channel {channel} has no samples yet")
        sum_sq, sum_w_sq, sum_w_4 = (float(v) for v in self.sums[channel])
        peak_a_sq, peak_w_sq, max_window_sum = (float(v) for v in self.maxes[channel])
        a_w = math.sqrt(sum_w_sq / n)
        peak_a, peak_w = math.sqrt(peak_a_sq), math.sqrt(peak_w_sq)
        window_mean = max_window_sum / self.window if n >= self.window else sum_w_sq / n
        return {"rms_acc": math.sqrt(sum_sq / n), "peak_acc": peak_a, "a_w": a_w,
                "vdv": (sum_w_4 / self.fs_hz) ** 0.25,
                "mtvv": math.sqrt(max(window_mean, 0.0)),
                "crest_factor": peak_w / a_w if a_w > 0 else 0.0}


def _as_record(x: ArrayLike, name: str) -> Array:
    arr = np.asarray(x, dtype=float)
    if arr.ndim == 0 or arr.shape[-1] == 0:
        raise ValueError(f"{name} must be an array with at least one sample on the last axis, "
                         f"got shape {arr.shape}")
    return arr


def _out(value: Array) -> float | Array:
    return float(value) if np.ndim(value) == 0 else value


def frequency_weighted(acc: ArrayLike, fs_hz: float, weighting: Weighting = "Wk") -> Array:
    """ISO 2631-1 frequency-weighted acceleration of whole records (along the last axis).

    Rest initial conditions; the same coefficients as :class:`ISOWeightingFilter`.

    Parameters
    ----------
    acc : array_like, shape (..., T)
        Acceleration (m/s²) sampled at ``fs_hz``.
    fs_hz : float
        Sampling rate (Hz).
    weighting : {"Wk", "Wd"}
    """
    import scipy.signal  # slow to import: only where a whole record is filtered

    x = _as_record(acc, "acc")
    return scipy.signal.sosfilt(iso_weighting_sos(weighting, fs_hz), x, axis=-1)


def rms(x: ArrayLike) -> float | Array:
    """Root mean square along the last axis, Ahn et al. 2023 eq (51): ``√(Σ x² / k)``."""
    arr = _as_record(x, "x")
    return _out(np.sqrt(np.mean(arr * arr, axis=-1)))


def peak(x: ArrayLike) -> float | Array:
    """Peak value ``max |x|`` along the last axis (Ahn et al. 2023, performance index (1))."""
    return _out(np.max(np.abs(_as_record(x, "x")), axis=-1))


def peak_to_peak(x: ArrayLike) -> float | Array:
    """``max x − min x`` along the last axis."""
    arr = _as_record(x, "x")
    return _out(np.max(arr, axis=-1) - np.min(arr, axis=-1))


def crest_factor(x: ArrayLike) -> float | Array:
    """Crest factor ``peak / rms`` along the last axis (ISO 2631-1 clause 6.2.1).

    The standard defines it on the *frequency-weighted* acceleration: pass
    ``frequency_weighted(acc, fs_hz)``. Values above 9 mean the basic (r.m.s.) method may
    underestimate the effect of shocks and VDV/MTVV should be reported too.
    """
    arr = _as_record(x, "x")
    r = np.sqrt(np.mean(arr * arr, axis=-1))
    if np.any(r == 0):
        raise ValueError("x must not be identically zero (crest factor undefined for rms = 0)")
    return _out(np.max(np.abs(arr), axis=-1) / r)


def _weighted(acc: ArrayLike, fs_hz: float, weighting: Weighting | None) -> Array:
    check_positive("fs_hz", fs_hz)
    if weighting is None:
        return _as_record(acc, "acc")
    return frequency_weighted(acc, fs_hz, weighting)


def weighted_rms(
    acc: ArrayLike, fs_hz: float, weighting: Weighting | None = "Wk", *, settle_s: float = 0.0
) -> float | Array:
    """Frequency-weighted r.m.s. acceleration a_w (ISO 2631-1 clause 6.1), m/s².

    Parameters
    ----------
    acc : array_like, shape (..., T)
        Unweighted acceleration (m/s²) sampled at ``fs_hz``.
    fs_hz : float
        Sampling rate (Hz).
    weighting : {"Wk", "Wd"} or None
        ``None`` if ``acc`` is already weighted.
    settle_s : float
        Seconds of the weighted signal discarded at the start before averaging (filter
        start-up transient); the standard itself averages the whole exposure (default 0).
    """
    check_nonnegative("settle_s", settle_s)
    aw = _weighted(acc, fs_hz, weighting)
    skip = round(settle_s * fs_hz)
    if skip >= aw.shape[-1]:
        raise ValueError(f"settle_s must be shorter than the record ({aw.shape[-1] / fs_hz} s), "
                         f"got {settle_s!r}")
    return rms(aw[..., skip:])


def vdv(acc: ArrayLike, fs_hz: float, weighting: Weighting | None = "Wk") -> float | Array:
    """Vibration dose value ``VDV = (∫ a_w(t)⁴ dt)^(1/4)`` in m/s^1.75 (ISO 2631-1 clause 6.3.2).

    The integral is the rectangle sum ``Σ a_w⁴ / fs``. For a sine ``A sin ωt`` over a whole
    number of periods lasting ``T`` s, VDV = ``A (3T/8)^(1/4)``.

    Parameters
    ----------
    acc : array_like, shape (..., T)
        Acceleration (m/s²) sampled at ``fs_hz``.
    fs_hz : float
        Sampling rate (Hz).
    weighting : {"Wk", "Wd"} or None
        ``None`` if ``acc`` is already weighted.
    """
    aw = _weighted(acc, fs_hz, weighting)
    a2 = aw * aw
    return _out(np.sum(a2 * a2, axis=-1) / fs_hz) ** 0.25


def running_rms(
    acc: ArrayLike,
    fs_hz: float,
    weighting: Weighting | None = "Wk",
    *,
    integration_time_s: float = 1.0,
) -> Array:
    """Linear running r.m.s. ``a_w(t0) = [1/τ ∫_{t0−τ}^{t0} a_w² dt]^(1/2)`` (ISO 2631-1 6.3.1).

    Returns one value per complete window, shape ``(..., T − n + 1)`` with ``n = round(τ fs)``;
    entry ``j`` covers samples ``j … j + n − 1``.
    """
    check_positive("integration_time_s", integration_time_s)
    aw = _weighted(acc, fs_hz, weighting)
    n = round(integration_time_s * fs_hz)
    if n < 1 or n > aw.shape[-1]:
        raise ValueError(
            f"integration_time_s must span between 1 sample and the record length "
            f"({aw.shape[-1] / fs_hz} s) at fs_hz = {fs_hz}, got {integration_time_s!r}"
        )
    c = np.cumsum(aw * aw, axis=-1)
    c = np.concatenate([np.zeros((*c.shape[:-1], 1)), c], axis=-1)
    mean_sq = (c[..., n:] - c[..., :-n]) / n
    # Cumulative-sum differences can come out a few ulp below zero on silent stretches.
    return np.sqrt(np.maximum(mean_sq, 0.0))


def mtvv(
    acc: ArrayLike,
    fs_hz: float,
    weighting: Weighting | None = "Wk",
    *,
    integration_time_s: float = 1.0,
) -> float | Array:
    """Maximum transient vibration value, the maximum of :func:`running_rms` (τ = 1 s), m/s².

    ISO 2631-1 clause 6.3.1 (running r.m.s. with linear integration, MTVV = max a_w(t0)).
    """
    r = running_rms(acc, fs_hz, weighting, integration_time_s=integration_time_s)
    return _out(np.max(r, axis=-1))


def _check_finite_array(name: str, x: Array) -> None:
    if not np.all(np.isfinite(x)):
        raise ValueError(f"{name} must contain only finite numbers")


def reduction_ratio(reference: ArrayLike, controlled: ArrayLike) -> float | Array:
    """Reduction ratio of a performance index, Ahn et al. 2023 eq (52), in %.

    ``100 · (reference − controlled) / reference`` — positive when the controlled system does
    better. Applies elementwise to index values (peak, RMS, a_w, …), e.g. the passive and the
    semi-active RMS cabin acceleration of Ahn et al. 2023 Tables 4–6.

    Parameters
    ----------
    reference : array_like
        Index of the reference (passive) configuration, > 0.
    controlled : array_like
        Index of the controlled configuration, same units, broadcastable.
    """
    ref = np.asarray(reference, dtype=float)
    ctl = np.asarray(controlled, dtype=float)
    _check_finite_array("reference", ref)
    _check_finite_array("controlled", ctl)
    if np.any(ref <= 0):
        raise ValueError("reference must be > 0 (an RMS or peak index of the passive system)")
    return _out(100.0 * (ref - ctl) / ref)


def accuracy_index(true: ArrayLike, estimate: ArrayLike) -> float | Array:
    """State-estimate accuracy index, Ahn et al. 2023 eq (50), in %.

    ``[1 − √Σ(x − x̂)² / √Σ x²] · 100`` along the last axis: 100 % for a perfect estimate, 0 %
    for ``x̂ = 0``, negative when the error exceeds the signal.
    """
    x = _as_record(true, "true")
    xh = np.asarray(estimate, dtype=float)
    if xh.shape != x.shape:
        raise ValueError(f"estimate must have the shape of true {x.shape}, got {xh.shape}")
    norm = np.sqrt(np.sum(x * x, axis=-1))
    if np.any(norm == 0):
        raise ValueError("true must not be identically zero (accuracy index undefined)")
    err = np.sqrt(np.sum((x - xh) ** 2, axis=-1))
    return _out((1.0 - err / norm) * 100.0)


def dynamic_tire_load_ratio(
    tire_force_dynamic_n: ArrayLike, static_load_n: ArrayLike
) -> float | Array:
    """RMS dynamic tyre load over static wheel load (dimensionless), along the last axis.

    ``rms(F_dyn) / F_static`` with ``F_dyn`` the deviation of the tyre force from its static
    value (N), e.g. ``−k_t (z_u − z_r)`` of Jeong et al. 2022 eq (10) about equilibrium, and
    ``F_static = (m_s + m_u) g`` per wheel (N). At 1/3 the static load is three standard
    deviations away, so a Gaussian wheel load reaches zero about 0.13 % of the time.

    Parameters
    ----------
    tire_force_dynamic_n : array_like, shape (..., T)
    static_load_n : array_like, broadcastable to shape (...,), > 0
    """
    f = _as_record(tire_force_dynamic_n, "tire_force_dynamic_n")
    static = np.asarray(static_load_n, dtype=float)
    _check_finite_array("static_load_n", static)
    if np.any(static <= 0):
        raise ValueError("static_load_n must be > 0 N")
    return _out(np.sqrt(np.mean(f * f, axis=-1)) / static)


def power(force_n: ArrayLike, relative_velocity_m_s: ArrayLike) -> Array:
    """Mechanical power absorbed by the suspension element, Ahn et al. 2023 eq (29), in W.

    ``P = −f (ż_s − ż_u)`` with ``f`` the force the element applies to the sprung side and
    ``ż_s − ż_u`` the relative (stroke) velocity: ``P ≥ 0`` dissipates energy (what a passive or
    semi-active damper can do, eq 30 gives ``P = c v² ≥ 0``), ``P < 0`` injects it.
    """
    f = np.asarray(force_n, dtype=float)
    v = np.asarray(relative_velocity_m_s, dtype=float)
    return -f * v


def mean_injected_power(force_n: ArrayLike, relative_velocity_m_s: ArrayLike) -> float | Array:
    """Mean power an actuator injects, ``mean(max(−P, 0))`` along the last axis, in W.

    Zero for any passive or semi-active element; for an active suspension it is the average
    mechanical power the actuator must supply (regeneration not credited).
    """
    p = _as_record(power(force_n, relative_velocity_m_s), "force_n * relative_velocity_m_s")
    return _out(np.mean(np.maximum(-p, 0.0), axis=-1))


#: Power (W) below which a sample counts as injected energy: absorbs round-off at ``v ≈ 0``.
PASSIVITY_TOL_W = 1e-9


def passivity_violations(
    force_n: ArrayLike, relative_velocity_m_s: ArrayLike, *, tol_w: float = PASSIVITY_TOL_W
) -> int | Array:
    """Number of samples with ``P < −tol_w`` (energy injected, Ahn et al. 2023 eqs 29–31).

    A semi-active damper must have zero; ``tol_w`` (W) absorbs round-off at ``v ≈ 0``.
    """
    check_nonnegative("tol_w", tol_w)
    p = _as_record(power(force_n, relative_velocity_m_s), "force_n * relative_velocity_m_s")
    count = np.sum(p < -tol_w, axis=-1)
    return int(count) if np.ndim(count) == 0 else count


def event_rate_per_hour(count: int, hours: float, confidence: float = 0.95
                        ) -> tuple[float, float, float]:
    """Rate of ``count`` events (e.g. end-stop contacts) over ``hours`` of driving (1/h), with
    its exact two-sided Poisson interval (Garwood 1936): ``(rate, low, high)``.

    The bounds are ``χ²(α/2; 2n) / 2`` and ``χ²(1 − α/2; 2n + 2) / 2`` events over ``hours``
    (low 0 for n = 0), the interval a Poisson count of ``n`` supports at ``confidence``: a
    suite's handful of contacts says how often a controller touches the stops only within it.
    """
    import scipy.stats

    if isinstance(count, bool) or int(count) != count or count < 0:
        raise ValueError(f"count must be a whole number >= 0, got {count!r}")
    check_positive("hours", hours)
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence must lie in (0, 1), got {confidence!r}")
    n, alpha = int(count), 1.0 - confidence
    low = 0.0 if n == 0 else float(scipy.stats.chi2.ppf(alpha / 2, 2 * n)) / 2
    high = float(scipy.stats.chi2.ppf(1 - alpha / 2, 2 * n + 2)) / 2
    return n / hours, low / hours, high / hours
