"""Road as filtered white noise: the shaping filter of Sohn et al. 2004, eqs (5)–(11).

The road's spatial PSD is rational in the spatial frequency ν (cycle/m), eq (5)::

    S_v(ν) = Σ_{j=0}^{m} b_vj ν^{2j} / Σ_{i=0}^{n} a_vi ν^{2i},

and at speed V the temporal PSD per rad/s (eqs (6)–(7), ω = 2πνV, S_r dω = S_v dν) is::

    S_r(ω) = Σ_j b_vj (2πV)^(-2j-1) ω^{2j} / Σ_i a_vi (2πV)^(-2i) ω^{2i}.

The filter ``G_r(s) = z_r / ε`` with ``S_r = |G_r|² S_ε`` (eq (8)) is, eq (9),::

    G_r(s) = sqrt((2πV)^(2n-2m-1) · b_vm / a_vn) · Π_{j=1}^{m} (s - z_j) / Π_{i=1}^{n} (s - p_i),

with ``p_i``, ``z_j`` the left-half-plane roots of eqs (10) and (11). Sohn et al. 2004 uses
m = 1, n = 2.

Conventions (the paper leaves them implicit): ``S_v`` is one-sided over ν ≥ 0 like ISO 8608's
``G_d`` (variance = ∫_0^∞ S_v dν), hence ``S_r`` is one-sided over ω ≥ 0, and the "normalised"
white noise has one-sided PSD ``S_ε = 1`` per rad/s, i.e. covariance ``E[ε(t)ε(t+τ)] = π·δ(τ)``
(:data:`SHAPING_NOISE_INTENSITY`, the ``QN`` to give ``control.lqe``).

Link to ISO 8608 (:func:`iso8608_shaping_coefficients`): with m = 0, n = 1,
``S_v = G_d(n0)·n0² / (ν² + ν_c²)`` equals eq (32) of Ahn et al. 2023 with w = 2 for ν ≫ ν_c and is
flat below the cut-off ν_c; the filter is the familiar first-order model
``ż_r = -2π ν_c V z_r + sqrt(2π V G_d(n0)) n0 ε``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from suspension_env.roads.iso8608 import ISO8608_BAND_CPM, N0_CPM, _resolve_gd
from suspension_env.validation import check_positive

if TYPE_CHECKING:
    import control

#: Covariance weight q of the white noise ε with one-sided PSD S_ε = 1 per rad/s:
#: E[ε(t) ε(t+τ)] = q δ(τ), q = π (two-sided PSD q over ω ∈ ℝ, variance (1/2π)∫|G|² q dω).
SHAPING_NOISE_INTENSITY: float = math.pi


def _check_coefficients(b_v: Sequence[float], a_v: Sequence[float]) -> tuple[np.ndarray, ...]:
    b = np.asarray(b_v, dtype=float).ravel()
    a = np.asarray(a_v, dtype=float).ravel()
    for name, c in (("b_v", b), ("a_v", a)):
        if c.size == 0 or not np.all(np.isfinite(c)) or np.any(c < 0) or c[-1] <= 0:
            raise ValueError(f"{name} must be finite coefficients >= 0 in ascending powers of ν² "
                             f"with the last one > 0, got {c.tolist()!r}")
    if a[0] <= 0:
        raise ValueError(f"a_v[0] must be > 0 (finite PSD at ν = 0), got {a[0]!r}")
    if a.size <= b.size:
        raise ValueError(f"need n > m (len(a_v) > len(b_v)) for a finite road variance, got "
                         f"m = {b.size - 1}, n = {a.size - 1}")
    return b, a


def spatial_psd(n_cpm: np.ndarray | float, b_v: Sequence[float], a_v: Sequence[float]
                ) -> np.ndarray:
    """Rational spatial PSD ``S_v(ν)`` (m³ = m²/(cycle/m)) of Sohn et al. 2004 eq (5)."""
    b, a = _check_coefficients(b_v, a_v)
    nu2 = np.asarray(n_cpm, dtype=float) ** 2
    return np.polynomial.polynomial.polyval(nu2, b) / np.polynomial.polynomial.polyval(nu2, a)


def temporal_psd(omega_rad_s: np.ndarray | float, b_v: Sequence[float], a_v: Sequence[float],
                 speed_mps: float) -> np.ndarray:
    """Temporal PSD ``S_r(ω)`` (m²/(rad/s)) at speed ``speed_mps`` (m/s), Sohn et al. 2004 eq
    (7)."""
    b, a = _check_coefficients(b_v, a_v)
    check_positive("speed_mps", speed_mps)
    c = 2.0 * math.pi * speed_mps
    w2 = np.asarray(omega_rad_s, dtype=float) ** 2
    num = sum(bj * c ** (-2 * j - 1) * w2**j for j, bj in enumerate(b))
    den = sum(ai * c ** (-2 * i) * w2**i for i, ai in enumerate(a))
    return np.asarray(num / den)


def _lhp_roots(coeffs: np.ndarray, scale: float) -> np.ndarray:
    """Left-half-plane roots of Σ_k (-1)^k c_k (s/scale)^{2k}: eqs (10)–(11), one of each ± pair."""
    k = np.arange(coeffs.size)
    poly_sigma = np.zeros(2 * coeffs.size - 1)
    poly_sigma[2 * k] = (-1.0) ** k * coeffs  # ascending powers of σ = s / scale
    roots = np.roots(poly_sigma[::-1]) * scale if coeffs.size > 1 else np.array([])
    order = np.argsort(roots.real, kind="stable")
    return roots[order][: coeffs.size - 1]


def shaping_filter(b_v: Sequence[float], a_v: Sequence[float], speed_mps: float
                   ) -> control.StateSpace:
    """Continuous shaping filter ``G_r(s) = z_r / ε`` of Sohn et al. 2004 eqs (9)–(11) at
    ``speed_mps``.

    Parameters
    ----------
    b_v : sequence of float, length m + 1
        Numerator coefficients ``b_v0 … b_vm`` of eq (5), ascending powers of ν² (units such that
        ``S_v`` is in m³).
    a_v : sequence of float, length n + 1, n > m
        Denominator coefficients ``a_v0 … a_vn`` of eq (5).
    speed_mps : float
        Vehicle speed V (m/s).

    Returns
    -------
    control.StateSpace
        Observable canonical realisation, input ``"epsilon"`` (white noise with one-sided PSD
        1 per rad/s, covariance :data:`SHAPING_NOISE_INTENSITY` · δ), output ``"z_r"`` (m); the
        first state is ``z_r`` itself. Strictly proper (D = 0).
    """
    import control

    b, a = _check_coefficients(b_v, a_v)
    check_positive("speed_mps", speed_mps)
    m, n = b.size - 1, a.size - 1
    c = 2.0 * math.pi * speed_mps
    gain = math.sqrt(c ** (2 * n - 2 * m - 1) * b[-1] / a[-1])  # eq (9), with a_vn (see note)
    den = np.real(np.poly(_lhp_roots(a, c)))  # monic, descending powers of s
    num = gain * np.real(np.poly(_lhp_roots(b, c))) if m > 0 else np.array([gain])
    beta = np.zeros(n)
    beta[n - num.size:] = num  # s^{n-1} … s^0
    A = np.zeros((n, n))
    A[:, 0] = -den[1:]
    A[: n - 1, 1:] = np.eye(n - 1)
    B = beta.reshape(n, 1)
    C = np.zeros((1, n))
    C[0, 0] = 1.0
    states = ["z_r"] + [f"road_x{i}" for i in range(1, n)]
    return control.ss(A, B, C, np.zeros((1, 1)), states=states, inputs=["epsilon"],
                      outputs=["z_r"], name="road_shaping_filter")


def iso8608_shaping_coefficients(
    road_class: str | None = None,
    *,
    gd_n0_m3: float | None = None,
    cutoff_cpm: float = ISO8608_BAND_CPM[0],
    n0_cpm: float = N0_CPM,
) -> tuple[tuple[float], tuple[float, float]]:
    """Coefficients ``(b_v, a_v)`` of eq (5) for an ISO 8608 road with w = 2 (Ahn et al. 2023 eq
    (32)).

    ``S_v(ν) = G_d(n0)·n0² / (ν² + ν_c²)``, i.e. ``b_v = (G_d(n0)·n0²,)`` and
    ``a_v = (ν_c², 1)`` (m = 0, n = 1). It equals ``G_d(n0)·(ν/n0)^-2`` within
    ``(ν_c/ν)²`` (−0.05 dB at n0 for the default ν_c = 0.011 cycle/m, ISO 8608's lowest band
    frequency) and is flat below ν_c. The resulting filter is first order with pole
    ``-2π ν_c V`` (rad/s). Sohn et al. 2004 gives no numerical coefficients (it identifies the
    filter online, eqs (12)–(24)); this mapping is the link between the shaping filter and a road
    class.
    """
    gd = _resolve_gd(road_class, gd_n0_m3, False, None)  # type: ignore[arg-type]
    check_positive("cutoff_cpm", cutoff_cpm)
    check_positive("n0_cpm", n0_cpm)
    return (gd * n0_cpm**2,), (cutoff_cpm**2, 1.0)


def discretize_shaping_filter(
    sys: control.StateSpace, dt_s: float, noise_intensity: float = SHAPING_NOISE_INTENSITY
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Exact sampled-data equivalent ``x[k+1] = Ad x[k] + w[k]``, ``z_r[k] = C x[k]``.

    Returns ``(Ad, C, Qd)`` with ``Ad = e^{A dt}`` and the exact covariance
    ``Qd = ∫_0^dt e^{Aτ} B q Bᵀ e^{Aᵀτ} dτ`` of ``w[k]`` (Van Loan's matrix exponential), for
    continuous white noise of covariance ``q = noise_intensity``.
    """
    check_positive("dt_s", dt_s)
    check_positive("noise_intensity", noise_intensity)
    A, B, C = (np.asarray(mat, dtype=float) for mat in (sys.A, sys.B, sys.C))
    n = A.shape[0]
    van_loan = np.zeros((2 * n, 2 * n))
    van_loan[:n, :n] = -A
    van_loan[:n, n:] = noise_intensity * (B @ B.T)
    van_loan[n:, n:] = A.T
    import scipy.linalg

    F = scipy.linalg.expm(van_loan * dt_s)
    Ad = F[n:, n:].T
    Qd = Ad @ F[:n, n:]
    return Ad, C, 0.5 * (Qd + Qd.T)


def shaping_filter_samples(
    sys: control.StateSpace,
    n_steps: int,
    dt_s: float,
    rng: np.random.Generator,
    *,
    size: int | None = None,
    noise_intensity: float = SHAPING_NOISE_INTENSITY,
) -> np.ndarray:
    """Stationary sample paths of the filter output ``z_r`` (m) at ``t = 0, dt, …, n_steps·dt``.

    Exact in distribution at the sample instants (:func:`discretize_shaping_filter`), started
    from the stationary covariance ``P`` (``A P + P Aᵀ + q B Bᵀ = 0``); the recursion runs in
    ``scipy.signal.lfilter``. Returns shape ``(n_steps + 1,)`` or ``(size, n_steps + 1)``.
    """
    if isinstance(n_steps, bool) or not isinstance(n_steps, int | np.integer) or n_steps < 1:
        raise ValueError(f"n_steps must be an integer >= 1, got {n_steps!r}")
    if size is not None and (isinstance(size, bool) or not isinstance(size, int | np.integer)
                             or size < 1):
        raise ValueError(f"size must be an integer >= 1 or None, got {size!r}")
    if not isinstance(rng, np.random.Generator):
        raise ValueError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
    import scipy.linalg
    import scipy.signal

    Ad, C, Qd = discretize_shaping_filter(sys, dt_s, noise_intensity)
    A, B = np.asarray(sys.A, dtype=float), np.asarray(sys.B, dtype=float)
    n = Ad.shape[0]
    P = scipy.linalg.solve_continuous_lyapunov(A, -noise_intensity * (B @ B.T))
    n_paths = 1 if size is None else int(size)
    # Inputs in the state basis: u[-1] = x0 (so that x[0] = x0), u[k] = w[k], one spare sample.
    u = np.zeros((n_paths, n_steps + 2, n))
    u[:, 0] = rng.multivariate_normal(np.zeros(n), 0.5 * (P + P.T), size=n_paths)
    u[:, 1:-1] = rng.multivariate_normal(np.zeros(n), Qd, size=(n_paths, n_steps))
    z = np.zeros((n_paths, n_steps + 2))
    for i in range(n):  # one lfilter per state channel (n <= a few), not per sample
        num, den = scipy.signal.ss2tf(Ad, np.eye(n), C, np.zeros((1, n)), input=i)
        z += scipy.signal.lfilter(num[0], den, u[:, :, i], axis=-1)
    z = z[:, 1:]
    return z[0] if size is None else z


__all__ = [
    "SHAPING_NOISE_INTENSITY",
    "discretize_shaping_filter",
    "iso8608_shaping_coefficients",
    "shaping_filter",
    "shaping_filter_samples",
    "spatial_psd",
    "temporal_psd",
]
