"""Sohn et al. 2004's road estimation for the road-adaptive LQG (:mod:`baselines.adaptive_lqg`):
the road recovered from the sprung-mass accelerometer through the inverse of the passive loop
(eq 22, with the corrections listed in that module's docstring), and the road's ARMA model
identified online by extended least squares (eqs 12–20), with its spectrum and the ISO 8608
roughness it implies.
"""

from __future__ import annotations

import math
from typing import ClassVar

import control
import numpy as np
import scipy.signal

from suspension_env.roads.iso8608 import N0_CPM

Array = np.ndarray

#: Forgetting factor λ of the extended least squares, eq (17) and Sect. 5 ("λ = 0.9 is used").
ELS_FORGETTING: float = 0.9
#: Initial covariance P(0) = 10⁶ I of the extended least squares (Sect. 5).
ELS_P0: float = 1.0e6
#: Hz, low-pass of the road inversion, eq (22): "cutoff frequency 20 Hz" (40π rad/s).
ROAD_LOWPASS_HZ: float = 20.0
#: Hz, second-order high-pass added to eq (22) (assumption): cancels the double integrator of
#: G_rs⁻¹ (see the module notes); 0.5 Hz is the lowest frequency of BS 6841 (Table 2).
ROAD_HIGHPASS_HZ: float = 0.5
#: N·s/m, passive damper of the inversion's loop H (below eq (21): c_p = 2000 N·s/m).
PASSIVE_DAMPING_N_S_M: float = 2000.0

# ----------------------------------------------------------------------------- road inversion
def passive_loop(lin: control.StateSpace, c_p: float = PASSIVE_DAMPING_N_S_M
                 ) -> tuple[Array, Array, Array, Array, Array, Array]:
    """``(A', B_1, B_2, C', D_1, D_2)`` of eq (21): the model closed with ``f_s = H x``.

    ``H = -c_p · (strut_vel row)`` (the paper's ``H = c_p [0 0 ∂Δl̇/∂θ ∂Δl̇/∂θ̇]``, its ``Δl̇`` being
    the compression rate); returns ``A' = A + B_1 H``, ``C' = C_acc + D_1 H`` and ``H``.
    """
    A = np.asarray(lin.A, dtype=float)
    B = np.asarray(lin.B, dtype=float)
    C = np.asarray(lin.C, dtype=float)
    D = np.asarray(lin.D, dtype=float)
    i_acc = lin.output_labels.index("acc")
    i_vel = lin.output_labels.index("strut_vel")
    H = -c_p * C[i_vel]
    B1, B2 = B[:, 0], B[:, 1]
    A_p = A + np.outer(B1, H)
    C_p = C[i_acc] + D[i_acc, 0] * H
    return A_p, B1, B2, C_p, np.array([D[i_acc, 0], D[i_acc, 1]]), H


def road_rate_transfer(lin: control.StateSpace, c_p: float = PASSIVE_DAMPING_N_S_M
                       ) -> control.StateSpace:
    """``G_rs(s) = z̈_s / z_r`` of eq (21), derived from ``lin`` (not the printed polynomial)."""
    A_p, _, B2, C_p, D, _ = passive_loop(lin, c_p)
    return control.ss(A_p, B2[:, None], C_p[None], [[D[1]]])


def _tf_of(A: Array, B: Array, C: Array, D: float) -> tuple[Array, Array]:
    """Numerator and denominator (descending powers of s) of a SISO ``(A, B, C, D)``."""
    num, den = scipy.signal.ss2tf(A, B[:, None], C[None], np.array([[D]]))
    return np.asarray(num[0], dtype=float), np.asarray(den, dtype=float)


def _drop_double_zero_at_origin(num: Array, name: str) -> Array:
    """``num(s) / s²``: the two lowest coefficients must vanish (kinematics: ``z̈ = s² z``)."""
    scale = np.max(np.abs(num))
    if np.any(np.abs(num[-2:]) > 1e-9 * scale):
        raise ValueError(f"{name} has no double zero at s = 0 (coefficients {num[-2:]})")
    return num[:-2]


def road_inverse_filter(lin: control.StateSpace, dt_s: float,
                        c_p: float = PASSIVE_DAMPING_N_S_M) -> control.StateSpace:
    """Discrete eq (22) (with the module's two corrections): inputs ``[z̈_s, v]``, output ẑ_r.

    ``ẑ_r = HP(s) · 40π/(s + 40π) · G_rs⁻¹(s) · (z̈_s − W'(s) v)`` with ``v = f_s − H x`` the force
    beyond the passive loop, ``W'(s) = C'(sI − A')⁻¹ B_1 + D_1`` and
    ``HP = s² / (s + ω_h)²`` (:data:`ROAD_HIGHPASS_HZ`). ``G_rs = s² ñ(s) / d(s)`` and
    ``W' = s² n_v(s) / d(s)`` share the passive poles ``d`` and a double zero at ``s = 0``; the
    ``s²`` of the high-pass cancels the one of ``G_rs`` exactly (in the polynomials), leaving the
    stable filters ``d · ω_l / ((s + ω_h)² (s + ω_l) ñ)`` (acceleration) and
    ``s² n_v · ω_l / ((s + ω_h)² (s + ω_l) ñ)`` (force).
    Each is discretised by zero-order hold at ``dt_s`` and the two are stacked.
    """
    A_p, B1, B2, C_p, D, _ = passive_loop(lin, c_p)
    num_r, den = _tf_of(A_p, B2, C_p, D[1])
    num_v, _ = _tf_of(A_p, B1, C_p, D[0])
    n_r = _drop_double_zero_at_origin(num_r, "G_rs")
    _drop_double_zero_at_origin(num_v, "W'")  # check only: the v path keeps its s²
    wh, wl = 2 * math.pi * ROAD_HIGHPASS_HZ, 2 * math.pi * ROAD_LOWPASS_HZ
    common = np.polymul(np.polymul([1.0, 2 * wh, wh**2], [1.0, wl]), n_r)
    if np.any(np.roots(common).real >= 0):
        raise ValueError("the inverse of G_rs is not stable (G_rs has a zero in the RHP)")
    parts = [control.c2d(control.ss(control.tf(wl * num, common)), dt_s, method="zoh")
             for num in (den, num_v)]
    a, b = parts
    n_a, n_b = a.nstates, b.nstates
    A = np.zeros((n_a + n_b, n_a + n_b))
    A[:n_a, :n_a], A[n_a:, n_a:] = a.A, b.A
    B = np.zeros((n_a + n_b, 2))
    B[:n_a, 0], B[n_a:, 1] = np.asarray(a.B)[:, 0], np.asarray(b.B)[:, 0]
    C = np.hstack([a.C, -np.asarray(b.C)])
    Dm = np.array([[a.D[0, 0], -b.D[0, 0]]])
    return control.ss(A, B, C, Dm, dt_s, inputs=["acc", "v"], outputs=["z_r_hat"])


# ----------------------------------------------------------------------------- ELS
class ExtendedLeastSquares:
    """Batched recursive extended least squares of the road ARMA model, eqs (12)–(24).

    Model (12)–(13): ``z_r(t) = Φᵀ(t−1) θ + ε(t)``, ``θ = [a_k1, a_k2, b_k1, b_k2]ᵀ`` (14),
    ``Φ(t−1) = [−z_r(t−1), −z_r(t−2), ζ(t−1), ζ(t−2)]ᵀ`` (24) with the residual
    ``ζ(t) = z_r(t) − Φᵀ(t−1) θ̂(t)`` (23). Update (18)–(20) with the regressor ``Φ(t−1)`` (the
    printed ``Φ(t)`` is a misprint, module notes)::

        L(t) = P(t−1) Φ / (λ + Φᵀ P(t−1) Φ)
        θ̂(t) = θ̂(t−1) + L(t) [z_r(t) − Φᵀ θ̂(t−1)]
        P(t) = (I − L(t) Φᵀ) P(t−1) / λ

    Also tracks the residual variance ``σ̂²(t) = λ σ̂²(t−1) + (1 − λ) ζ(t)²`` (the paper normalises
    ε; the roughness needs its scale).

    Parameters
    ----------
    n : int
        Batch size (independent estimators).
    forgetting : float
        λ in (0, 1], default :data:`ELS_FORGETTING`.
    p0 : float
        ``P(0) = p0 · I``, default :data:`ELS_P0`.
    """

    n_params: ClassVar[int] = 4

    def __init__(self, n: int = 1, *, forgetting: float = ELS_FORGETTING,
                 p0: float = ELS_P0) -> None:
        if not 0.0 < forgetting <= 1.0:
            raise ValueError(f"forgetting must lie in (0, 1], got {forgetting!r}")
        if not (math.isfinite(p0) and p0 > 0):
            raise ValueError(f"p0 must be finite and > 0, got {p0!r}")
        self.forgetting = float(forgetting)
        self.p0 = float(p0)
        self.n = int(n)
        self.theta = np.zeros((n, 4))
        self.P = np.tile(np.eye(4) * p0, (n, 1, 1))
        self.phi = np.zeros((n, 4))
        self.sigma2 = np.zeros(n)
        self.count = np.zeros(n, dtype=int)

    def reset(self, rows: Array | None = None) -> None:
        """``θ̂ = 0``, ``P = P(0)``, zero regressor for ``rows`` (bool mask; all if None)."""
        rows = np.ones(self.n, dtype=bool) if rows is None else np.asarray(rows, dtype=bool)
        self.theta[rows] = 0.0
        self.P[rows] = np.eye(4) * self.p0
        self.phi[rows] = 0.0
        self.sigma2[rows] = 0.0
        self.count[rows] = 0

    def update(self, z_r: Array) -> tuple[Array, Array]:
        """One step with the new samples ``z_r(t)`` (n,); returns ``(θ̂(t) (n, 4), ζ(t) (n,))``."""
        z = np.asarray(z_r, dtype=float).reshape(self.n)
        lam, phi, P = self.forgetting, self.phi, self.P
        P_phi = np.einsum("nij,nj->ni", P, phi)
        gain = P_phi / (lam + np.einsum("ni,ni->n", phi, P_phi))[:, None]  # eq (19)
        e = z - np.einsum("ni,ni->n", phi, self.theta)  # a-priori error in eq (18)
        self.theta = self.theta + gain * e[:, None]  # eq (18)
        self.P = (P - gain[:, :, None] * P_phi[:, None, :]) / lam  # eq (20)
        self.P = 0.5 * (self.P + np.swapaxes(self.P, 1, 2))
        zeta = z - np.einsum("ni,ni->n", phi, self.theta)  # eq (23), a posteriori
        self.sigma2 = lam * self.sigma2 + (1.0 - lam) * zeta**2
        self.phi = np.column_stack([-z, phi[:, 0], zeta, phi[:, 2]])  # eq (24) for t + 1
        self.count += 1
        # With λ < 1 the unexcited directions of P grow as λ^-t; a row that overflows restarts
        # from P(0) (not in the paper, which runs 30 s only).
        bad = ~(np.all(np.isfinite(self.P), axis=(1, 2)) & np.all(np.isfinite(self.theta), axis=1)
                & np.isfinite(self.sigma2))
        if bad.any():
            self.reset(bad)
            zeta = np.where(bad, 0.0, zeta)
        return self.theta.copy(), zeta


def arma_psd(theta: Array, sigma2: Array, f_hz: float, dt_s: float) -> Array:
    """One-sided PSD (m²/Hz) at ``f_hz`` of the ARMA model (12) with innovation variance σ².

    ``S(f) = 2 σ² dt |B(e^{-jωdt}) / A(e^{-jωdt})|²`` with ``A = 1 + a_k1 q + a_k2 q²``,
    ``B = 1 + b_k1 q + b_k2 q²``, ``q = e^{-j 2π f dt}``.
    """
    theta = np.atleast_2d(theta)
    q = np.exp(-2j * math.pi * f_hz * dt_s)
    a = 1.0 + theta[:, 0] * q + theta[:, 1] * q**2
    b = 1.0 + theta[:, 2] * q + theta[:, 3] * q**2
    return 2.0 * np.asarray(sigma2) * dt_s * np.abs(b) ** 2 / np.maximum(np.abs(a) ** 2, 1e-300)


def arma_roughness(theta: Array, sigma2: Array, speed_mps: float, dt_s: float,
                   chain_gain: float) -> Array:
    """``Ĝ_d(n0)`` (m³) from the identified road spectrum at the ISO reference frequency.

    At ``f0 = n0 V`` the temporal one-sided PSD of an ISO 8608 road is ``G_d(n0) / V`` (the
    spatial ``G_d(n)`` with ``S(f) df = G_d(n) dn``, ``f = nV``); the estimated road is the true
    one through eq (22)'s filters, of gain ``chain_gain = |HP · LP|`` at ``f0``. Hence
    ``Ĝ_d = V S_ARMA(f0) / chain_gain²``.
    """
    f0 = N0_CPM * speed_mps
    return speed_mps * arma_psd(theta, sigma2, f0, dt_s) / chain_gain**2
