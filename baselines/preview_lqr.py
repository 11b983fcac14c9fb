"""``preview_lqr``: optimal preview control of the active quarter car (and of each corner of the
full car), the discrete LQR on the plant augmented with the road-ahead delay chain.

Tomizuka 1976 ("Optimal continuous finite preview problem") solved the LQ problem whose
disturbance is known ``t_p`` ahead; its discrete form for suspensions (e.g. Hać 1992, Marzbanrad
et al. 2004) appends the previewed road samples to the state as a shift register::

    x_{k+1} = A_d x_k + B_d u_k + G_0 r_k + G_1 r_{k+1},
    X_k = [x_k − r_k e; Δ_0, …, Δ_{N−1}],   Δ_i = r_{k+i+1} − r_{k+i},   e = [1, 1, 0, 0],

with ``r_{k+i}`` the road height the wheel meets ``i`` control steps ahead, ``N = ⌊d_max /
(v · control_dt)⌋``. The road between two samples is linear (a first-order hold, as the env
interpolates it), the force held (zero-order hold); ``A_d, B_d, G_0, G_1`` and the stage cost are
the exact sampled-data equivalents of Jeong et al. 2022's eq (5) (Van Loan 1978's matrix
exponential): ``ρ1 z̈_s² + ρ2 (z_s − z_u)² + ρ3 (z_u − z_r)² + ρ4 u²`` with the Table 2 Bryson
weights, eq (5)'s ``z_u`` read as the tyre deflection it is on a flat road (η_3 of Table 2
bounds it). The Riccati equation is python-control's (:func:`control.dlqr`).

The road chain cannot be steered, so the plant block of the Riccati solution is the plant's own:
the feedback gain ``K_x`` is the discrete LQRq (eq 7 sampled at ``control_dt``) whatever the
preview, and the preview only adds the feedforward ``−Σ_i K_i Δ_i``, whose gains do not
depend on ``N`` (a longer chain appends gains; :func:`preview_design` is designed once for the
longest chain the speeds need and sliced per row).

What it reads (``observation="state"``, as LQRq): the plant state, ``speed_m_s`` and the
preview entries of :mod:`suspension_env.envs.preview`. The road at ``δ = i v dt`` ahead is
estimated from the sensor's history: each distance ``d_j`` (less the latency's ``v τ``) read
``(d_j − v τ − δ) / (v dt)`` steps ago, linearly interpolated between two steps, averaged over
the distances that have seen that point (which also averages the sensor noise); before the first
observation the history is the first reading held.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any, ClassVar

import control
import numpy as np
import scipy.linalg

from baselines import lq_design
from baselines.base import Controller
from suspension_env.envs.spec import ControllerSpec
from suspension_env.plants import full_car, quarter_car
from suspension_env.plants.quarter_car import QuarterCarParams

Array = np.ndarray

#: Slowest speed (m/s) the history is sized for at first (it grows for a slower row).
_V_HISTORY_MPS = 20.0 / 3.6


@dataclass(frozen=True)
class SampledPlant:
    """The quarter car sampled at ``dt`` (force held, road linear between samples) and eq (5)'s
    cost over one step: ``x⁺ = A x + B u + G0 r_k + G1 r_{k+1}``; the stage weight ``M`` on
    ``[x; u; r_k; r_{k+1}]`` (exact integral of the continuous cost over the step)."""

    A: Array
    B: Array
    G0: Array
    G1: Array
    M: Array


@dataclass(frozen=True)
class PreviewDesign:
    """``u = −K_x x̃ − Σ_i K_w[:, i] Δ_i`` (N per m, N per m/s), ``x̃`` the state relative to the
    road under the wheel, ``Δ_i = r_{k+i+1} − r_{k+i}`` (m), ``i = 0 … N − 1``."""

    K_x: Array
    K_w: Array
    dt: float

    @property
    def horizon(self) -> int:
        """``N``: the farthest road sample, in control steps ahead."""
        return self.K_w.shape[1]


def sampled_plant(params: QuarterCarParams, dt: float,
                  limits: lq_design.BrysonLimits | None = None) -> SampledPlant:
    """:class:`SampledPlant` of the quarter car: Van Loan's block exponential of the plant with
    the held force ``u`` and the road ``r + s τ`` (``s = (r_{k+1} − r_k) / dt``) as states."""
    m = quarter_car.state_matrices(params)
    rho = lq_design.bryson_weights(limits)
    out = quarter_car.OUTPUTS
    rows = [(out.index("acc"), rho["rho1"]), (out.index("stroke"), rho["rho2"]),
            (out.index("tire_defl"), rho["rho3"])]
    n = m["A"].shape[0]
    # ξ = [x, u, r, s]: ẋ = A x + B u + L r, u̇ = 0, ṙ = s, ṡ = 0.
    F = np.zeros((n + 3, n + 3))
    F[:n, :n], F[:n, n], F[:n, n + 1], F[n + 1, n + 2] = m["A"], m["B"][:, 0], m["L"][:, 0], 1.0
    H = np.array([np.r_[m["C"][i], m["D_u"][i, 0], m["D_r"][i, 0], 0.0] for i, _ in rows])
    Qc = H.T @ np.diag([w for _, w in rows]) @ H
    Qc[n, n] += rho["rho4"]
    k = n + 3
    E = scipy.linalg.expm(np.block([[-F.T, Qc], [np.zeros((k, k)), F]]) * dt)
    Phi = E[k:, k:]
    M = Phi.T @ E[:k, k:]
    T = np.eye(k)  # [x, u, r_k, r_{k+1}] → ξ
    T[n + 2, n + 1:] = [-1.0 / dt, 1.0 / dt]
    M, step = T.T @ M @ T, Phi[:n] @ T
    return SampledPlant(A=step[:, :n], B=step[:, n:n + 1], G0=step[:, n + 1:n + 2],
                        G1=step[:, n + 2:n + 3], M=(M + M.T) / 2)


def discrete_lqrq(params: QuarterCarParams | None, dt: float,
                  limits: lq_design.BrysonLimits | None = None) -> Array:
    """The discrete LQRq: eq (7)'s problem sampled at ``dt`` without preview, ``u = −K x``
    (1, 4), from SciPy's discrete Riccati solver (a computation independent of the preview
    design's :func:`control.dlqr`)."""
    s = sampled_plant(params or QuarterCarParams(), dt, limits)
    n = s.A.shape[0]
    Q, N, R = s.M[:n, :n], s.M[:n, n:n + 1], s.M[n:n + 1, n:n + 1]
    P = scipy.linalg.solve_discrete_are(s.A, s.B, Q, R, s=N)
    return np.linalg.solve(R + s.B.T @ P @ s.B, s.B.T @ P @ s.A + N.T)


#: The quarter car raised as a whole: ``[z_s, z_u, ż_s, ż_u] = [1, 1, 0, 0]`` (m) is the
#: equilibrium on a road raised by 1 m (the plant is translation invariant).
RAISED = np.array([1.0, 1.0, 0.0, 0.0])


@functools.lru_cache(maxsize=32)
def preview_design(params: QuarterCarParams, dt: float, horizon: int,
                   limits: lq_design.BrysonLimits | None = None) -> PreviewDesign:
    """The optimal preview gains for ``horizon`` = N road samples ahead (N = 0: no preview,
    the discrete LQRq), from :func:`control.dlqr` on the augmented system.

    The state is taken relative to the road under the wheel, ``x̃ = x − r_k · [1, 1, 0, 0]``
    (the quarter car is translation invariant: ``A_d e + G_0 + G_1 = e``), and the chain holds
    the road's increments ``Δ_i = r_{k+i+1} − r_{k+i}``: ``x̃⁺ = A_d x̃ + B_d u + (G_1 − e) Δ_0``,
    the stage cost eq (5) at ``r_k = 0, r_{k+1} = Δ_0``, a zero increment entering the chain's
    end (beyond the preview the road holds its last previewed height). ``K_w`` multiplies
    ``Δ_0 … Δ_{N−1}``; ``K_x`` multiplies ``x̃``."""
    if isinstance(horizon, bool) or not isinstance(horizon, int) or horizon < 0:
        raise ValueError(f"horizon must be an integer >= 0 (control steps), got {horizon!r}")
    s = sampled_plant(params, dt, limits)
    n = s.A.shape[0]
    keep = [*range(n + 1), n + 2]  # [x̃, u, Δ_0]: r_k = 0
    M = s.M[np.ix_(keep, keep)]
    if horizon == 0:
        K, _, _ = control.dlqr(s.A, s.B, M[:n, :n], M[n:n + 1, n:n + 1], M[:n, n:n + 1])
        return PreviewDesign(np.asarray(K), np.zeros((1, 0)), dt)
    c = horizon
    A = np.zeros((n + c, n + c))
    A[:n, :n], A[:n, n] = s.A, s.G1[:, 0] - RAISED
    A[n:n + c - 1, n + 1:] = np.eye(c - 1)  # the shift register; a zero increment enters
    B = np.vstack([s.B, np.zeros((c, 1))])
    P = np.zeros((n + 2, n + c + 1))  # [X; u] → [x̃; u; Δ_0]
    P[:n, :n], P[n, n + c], P[n + 1, n] = np.eye(n), 1.0, 1.0
    W = P.T @ M @ P
    K, _, _ = control.dlqr(A, B, W[:-1, :-1], W[-1:, -1:], W[:-1, -1:])
    K = np.asarray(K)
    return PreviewDesign(K[:, :n], K[:, n:], dt)


class PreviewLQR(Controller):
    """``preview_lqr``: the discrete optimal preview LQR (module docstring) on the preview
    cars; the full car runs the quarter-car law at each corner (as LQRfq runs LQRq, Jeong et al.
    2022 eq 37) on the corner's state and its wheel's preview. Needs ``observation="state"``."""

    name = "preview_lqr"
    needs_state: ClassVar[bool] = True
    action_modes: ClassVar[tuple[str, ...]] = ("force",)

    @classmethod
    def _supports(cls, spec: ControllerSpec) -> bool:
        return (spec.plant in ("quarter_car", "full_car") and spec.device == "active"
                and bool(spec.preview_m))

    @classmethod
    def designed_for(cls) -> str:
        return "the active preview cars (observation='state')"

    def __init__(self, env: Any) -> None:
        super().__init__(env)
        spec = self.spec
        self._full = spec.plant == "full_car"
        self._qc = lq_design.quarter_car_of(spec.params) if self._full else spec.params
        self._n_states = len(spec.state_names)
        names = spec.observation_names
        self._speed_col = names.index("speed_m_s")
        self._n_wheels = 4 if self._full else 1
        self._distances = np.asarray(spec.preview_m)
        n_d = self._distances.size
        self._preview_cols = slice(self._speed_col + 1, self._speed_col + 1 + self._n_wheels * n_d)
        self._dt = spec.control_dt
        self._design = self._design_for(self._horizon(_V_HISTORY_MPS))
        if self._full:
            self._corner = np.stack([_corner_rows(spec.params, c) for c in range(4)])
        self._hist: Array | None = None

    # ------------------------------------------------------------------------- design
    def _horizon(self, speed_mps: float) -> int:
        reach = float(self._distances[-1]) - speed_mps * self.spec.preview_delay_s
        return max(0, math.floor(reach / (speed_mps * self._dt) + 1e-9))

    def _design_for(self, horizon: int) -> PreviewDesign:
        return preview_design(self._qc, self._dt, horizon)

    @property
    def design(self) -> PreviewDesign:
        """The gains in use (the longest chain designed so far)."""
        return self._design

    # ---------------------------------------------------------------------- the road
    def _allocate(self, n: int) -> None:
        self._hist = None
        self._fresh = np.ones(n, dtype=bool)

    def _reset_rows(self, rows: Array) -> None:
        self._fresh[rows] = True

    def _remember(self, readings: Array) -> None:
        """Push the readings (n, W, D) into each row's history (n, H, W, D), newest first; a
        row's first reading fills its whole history."""
        n = readings.shape[0]
        if self._hist is None:
            self._hist = np.repeat(readings[:, None], self._history_steps(_V_HISTORY_MPS), axis=1)
            self._fresh[:] = False
            return
        self._hist = np.roll(self._hist, 1, axis=1)
        self._hist[:, 0] = readings
        fresh = self._fresh[:n]
        if fresh.any():
            self._hist[fresh] = readings[fresh][:, None]
            self._fresh[:] = False

    def _history_steps(self, speed_mps: float) -> int:
        return math.ceil(float(self._distances[-1]) / (speed_mps * self._dt)) + 2

    def road_ahead(self, speed: Array, horizon: int) -> Array:
        """The estimated road (m) each wheel meets ``0 … horizon`` steps ahead: (n, N + 1, W),
        0 beyond a row's own horizon (module docstring)."""
        hist = self._hist
        if hist is None:
            raise RuntimeError("road_ahead needs a reading: call predict() first")
        n, H = hist.shape[:2]
        v = np.maximum(speed, 1e-6)[:, None, None]
        step = v * self._dt
        d_eff = self._distances[None, None, :] - v * self.spec.preview_delay_s
        i = np.arange(horizon + 1)[None, :, None]
        lag = (d_eff - i * step) / step  # steps ago that distance j read the target
        valid = (lag >= 0.0) & (lag <= H - 1)
        lag = np.clip(lag, 0.0, H - 1.0)
        lo = np.minimum(np.floor(lag).astype(int), H - 2)
        frac = lag - lo
        rows = np.arange(n)[:, None, None]
        cols = np.arange(self._distances.size)[None, None, :]
        a, b = hist[rows, lo, :, cols], hist[rows, lo + 1, :, cols]  # (n, N + 1, D, W)
        value = a * (1.0 - frac)[..., None] + b * frac[..., None]
        weight = valid[..., None].astype(float)
        count = weight.sum(axis=2)
        return np.where(count > 0, (value * weight).sum(axis=2) / np.maximum(count, 1.0), 0.0)

    # --------------------------------------------------------------------------- act
    def act(self, observation: Array) -> Array:
        n = observation.shape[0]
        speed = observation[:, self._speed_col]
        readings = observation[:, self._preview_cols].reshape(n, self._n_wheels, -1)
        slowest = float(np.min(np.maximum(speed, 1e-6)))
        if self._hist is not None and self._history_steps(slowest) > self._hist.shape[1]:
            grow = self._history_steps(slowest) - self._hist.shape[1]
            self._hist = np.concatenate([self._hist, np.repeat(self._hist[:, -1:], grow, 1)], 1)
        self._remember(readings)
        horizons = np.array([self._horizon(max(v, 1e-6)) for v in speed])
        if horizons.max() > self._design.horizon:
            self._design = self._design_for(int(horizons.max()))
        d = self._design
        N = d.horizon
        road = self.road_ahead(speed, N)  # (n, N + 1, W)
        steps = np.diff(road, axis=1)  # (n, N, W) the increments; 0 beyond a row's horizon
        steps[np.arange(N)[None, :] >= horizons[:, None]] = 0.0
        x = observation[:, : self._n_states]
        if self._full:
            xq = np.einsum("cqs,ns->ncq", self._corner, x)  # each corner's quarter-car state
        else:
            xq = x[:, None, :]
        xq = xq - road[:, 0, :, None] * RAISED  # relative to the road under each wheel
        force = -(xq @ d.K_x[0]) - np.einsum("i,niw->nw", d.K_w[0], steps)
        return np.asarray(self.spec.action_map.force_action(force), dtype=float)


def _corner_rows(params: Any, corner: int) -> Array:
    """The rows (4, 14) that give corner ``corner``'s quarter-car state ``[z_si, z_ui, ż_si,
    ż_ui]`` from the full car's (eq 32, :func:`~baselines.lq_design.per_corner_state_feedback`)."""
    out = np.zeros((4, len(full_car.STATES)))
    for q in range(4):
        unit = np.zeros(4)
        unit[q] = 1.0
        out[q] = lq_design.per_corner_state_feedback(unit, params)[corner]
    return out


PREVIEW_CONTROLLERS: dict[str, type[Controller]] = {PreviewLQR.name: PreviewLQR}

