"""Road-adaptive LQG of Sohn, Hong, Hong & Yoo (2004) for
``suspension/Macpherson-v0``.

One accelerometer on the body (``observation="sensors"``), a desired strut force
(``action_mode="force"``) that the env projects onto the CVD curves (eq 55). Three blocks, as in
the paper's Fig. 2:

1. **Road from the accelerometer**, eqs (21)–(22): ``ẑ_r = 40π/(s + 40π) · G_rs⁻¹(s) · z̈_s`` with
   ``G_rs`` the road → acceleration transfer function of the linear model closed with the passive
   damper ``f_s = H x`` (:func:`road_inverse_filter`).
2. **Extended least squares** of the road ARMA model, eqs (12)–(20), (23)–(24), λ = 0.9,
   ``P(0) = 10⁶ I`` (Sect. 5) — :class:`ExtendedLeastSquares` — and the roughness ``Ĝ_d(n0)``
   read from the identified spectrum (:func:`arma_roughness`).
3. **LQG** with the BS 6841 weighting (eqs 25–54), re-designed for the estimated road:
   :func:`design_lqg` on the state-space equivalent of the polynomial problem, gain-scheduled
   over a grid of ISO 8608 roughness (:class:`AdaptiveLQG`).

State-space equivalent of the polynomial (Diophantine) LQG, eqs (25)–(54)
-----------------------------------------------------------------------
The paper minimises eq (29) with the dynamic weights (52)–(54): ``Q_c = |F G_k|²``,
``R_c = ρ² |F G_k|²``, ``G_c = ρ |F G_k|²`` (``F`` the BS 6841 filter (50)–(51), ``G_k`` the road
ARMA model (12)). For a single-input single-output loop every spectrum in (29) is a scalar, so
``|G_k|²`` can be moved from the weights into the disturbance spectrum without changing ``J``:
the problem is the H2 (LQG) problem of the plant driven by the *coloured* road ``z_r = G_k ε``.
It is solved here in state space (python-control ``dlqr`` / ``dlqe`` on the zero-order-hold
model at the env's ``control_dt``) on the env's ``linear_model`` closed with the passive damper
``H`` of eq (21) (the LQG commands the force beyond it, ``f_s = H x + v``), augmented with the
road shaping filter (eqs 5–11, ISO 8608 form of
:func:`suspension_env.roads.shaping_filter.iso8608_shaping_coefficients`) and the weighting filter
``F`` (:func:`bs6841_filter`) on the body acceleration. Deviations (stated assumptions):

* **Cross term dropped.** With (52)–(54) the integrand of (29) is the perfect square
  ``|F G_k|² |e + ρ u|²``; since the accelerometer has the direct feed-through ``D_1 f_s`` the
  full-information optimum cancels ``e + ρ u`` (zero cost, forces unbounded). Here the cost is
  ``Σ (F z̈_s)² + (ρ v)² + q_s (s / s_max)²`` (``G_c = 0``, static ``R_c = ρ²``).
* accelerometer noise in the Kalman filter (the env's 300 µg/√Hz; the paper has none), and a
  white force error (:data:`FORCE_ERROR_STD_N`) for the unmodelled CVD projection and
  nonlinearity;
* a strut-travel term ``(s / s_max)²`` weighted by ``q_s(G_d)``: the env's strut has ±0.09 m of
  travel with an end-stop, the paper's model none. ``q_s`` is the smallest weight of a grid for
  which the design model's RMS stroke is at most ``s_max / 3`` (:data:`STROKE_SIGMAS`); this is
  what makes the design *road-adaptive* on ISO roads, whose spectral shape does not change with
  the class (the LQR gain does not depend on the intensity of ``ε``, only the Kalman gain does).

Status (measured over the physics-rate record, see the tests' module docstring): on Sohn et al.
2004's run with paved D / unpaved E roads (the env default; report seed 20 000) the adaptive LQG
beats the passive damper (RMS 2.13 against 2.37 m/s² on today's fixed-grid roads) but not the
conventional skyhook (1.97); on the roads of the previous release (sampled at v·dt, where the
figures below were measured) 2.08, its own frozen class-C design 2.15, skyhook 1.98. Over road
seeds 0–4 the picture is worse (mean RMS
passive 2.51, skyhook 2.49, adaptive LQG 2.74): both controllers hit the compression end-stops
16–32 times per run against passive's 2–10, because Table 3's CVD is weak in compression (at
0.8 m/s at most 518 N, the passive 2000 N·s/m damper 1600 N) — no command avoids it, not even a
constant hard-compression one (23 compression contacts; measured on the per-step record).
Without end-stops (travel 1 m, the paper's model) both beat passive on every seed, but skyhook
stays 4–6 % ahead (mean 2.00 against 2.10, passive 2.47); the full-state LQR with the same
gains, given the true road too, also trails skyhook, so the gap is the clipped linear law on
the CVD, not the estimator (body-velocity estimate: correlation 0.97). Tried without closing it
(measured on the per-step record, before the metrics used every physics substep): ρ 3e-5…1e-2,
STROKE_SIGMAS 0.5–10, the design's passive damping 700–3500 N·s/m, force error 100–1000 N,
λ = 0.99, schedule τ 2 s, no BS 6841 filter, and a compensation of the CVD's downward
"jacking" (mean force −250 N, mean stroke −9 mm): it re-centres the strut but softens the
rebound, adds contacts and raises RMS. On the env's ISO roads A–C (leaderboard suite) the
adaptive LQG does beat skyhook on ISO 2631 a_w in every scenario, by 1–7 % (test suite's first
seeds: 0.143 / 0.271 / 0.520 against 0.150 / 0.290 / 0.531 m/s² on A / B / C; RMS within
−1…+4 %): Sohn et al. 2004's claim holds where the strut stays inside its travel. On E/F every
controller tried (passive included) reaches the ±0.09 m end-stops on class F and none beats the
passive damper (RMS 5.29 / 8.22 / 11.2).

Misprints of Sohn et al. 2004 handled here (docs/reproduce.md lists every paper's)
------------------------------------------------------
* Eq (13) prints ``Φ⁻¹(t−1) θ``; the regression is ``z_r(t) = Φᵀ(t−1) θ + ε(t)``.
* Eqs (18)–(20) print ``Φ(t)`` where the regressor of ``z_r(t)`` is ``Φ(t−1)`` (eq 15: it holds
  ``z_r(t−1)``, ``z_r(t−2)``; with ``Φ(t)`` the "prediction" would contain ``z_r(t)`` itself).
* Eq (16) writes the a-posteriori ``θ̂(t)``; eq (18) uses the a-priori prediction
  ``Φᵀ(t−1) θ̂(t−1)`` (used here); eq (23)'s residual ``ζ(t)`` is a-posteriori (used here).
* Eq (21): the printed numerator ``0.5s⁴ + 17212.4s³ + 317325s² − 11.5s − 212.6`` has a zero at
  ``s = +0.026`` (so its inverse in eq (22) is unstable) and none at ``s = 0``; the plant's
  ``G_rs`` has a double zero at ``s = 0`` (``z_s → z_r`` at low frequency, ``z̈_s = s² z_r``). The
  inverse therefore holds a double integrator; a second-order high-pass at
  :data:`ROAD_HIGHPASS_HZ` is added to eq (22)'s 20 Hz low-pass to keep it bounded.
* Eq (22) inverts the *passive* loop (``f_s = H x``); the controlled damper applies another
  force. The force beyond the passive one, ``v = f̂_s − H x̂`` (from the Kalman estimate), is
  removed through its own path ``W'(s) = C'(sI − A')⁻¹ B_1 + D_1`` before inversion.
* Eq (9) prints ``a_vm`` for ``a_vn`` and products from ``j = 0``; eq (5) prints ``n`` for ``m``
  in the numerator (handled in :mod:`suspension_env.roads.shaping_filter`).
* Eq (51) prints ``b_{f1}(z⁻¹)`` for ``b_{f1} z⁻¹`` (likewise for the other coefficients).
* Eq (55): the middle case prints ``f_{s*} < u_s < f_s^*`` correctly but the first case
  ``f_s^* <= u_s`` gives ``f_s^*`` (the maximum) — it is a clip onto ``[f_{s*}, f_s^*]``, which the
  env implements (:func:`suspension_env.devices.cvd_project`).
* The weighting ``ρ`` of eqs (53)–(54) is not given; :data:`RHO_M_S2_PER_N` is a stated choice.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, ClassVar

import control
import numpy as np

from baselines.base import Controller
from baselines.road_estimation import (
    ROAD_HIGHPASS_HZ,
    ROAD_LOWPASS_HZ,
    ExtendedLeastSquares,
    arma_roughness,
    passive_loop,
    road_inverse_filter,
)
from suspension_env.devices import CVD_V_FIT_HIGH, CVD_V_FIT_LOW, cvd_project
from suspension_env.envs.spec import ControllerSpec
from suspension_env.roads.iso8608 import N0_CPM, ROAD_CLASSES
from suspension_env.roads.shaping_filter import (
    discretize_shaping_filter,
    iso8608_shaping_coefficients,
    shaping_filter,
)
from suspension_env.sensors import ACCELEROMETER_NOISE_DENSITY

Array = np.ndarray

# ----------------------------------------------------------------------------- constants
#: BS 6841 W_b (vertical, seat; Table 2) approximated by eq (50): zeros and poles with damping
#: 1/√2 at 2.5 Hz and 4 Hz (assumption). Low-frequency gain (2.5/4)² = 0.39 ≈ Table 2's 0.4 for
#: 0.5–2 Hz, unit gain above 5 Hz; eq (50) is biproper, so the 16/f roll-off above 16 Hz cannot
#: be represented (the plant's wheel-hop mode at ~11 Hz lies inside the flat band anyway).
BS6841_ZERO_HZ: float = 2.5
BS6841_POLE_HZ: float = 4.0
BS6841_DAMPING: float = 1.0 / math.sqrt(2.0)
#: m/s² per N, ρ of eqs (53)–(54) (not given in the paper; assumption): the control weight on
#: the force beyond the passive loop; 1e-3 weighs 1 kN like 1 m/s² of weighted acceleration
#: (the body's own D_1 = 1/m_s ≈ 2.2e-3 m/s² per N). Chosen on Sohn et al. 2004's run (report seed):
#: RMS 2.18 / 2.08 / 2.13 m/s² at ρ = 3e-5 / 1e-3 / 3e-3 on classes D/E, 1.89 / 1.82 / 1.86 on
#: C/E (physics-rate record).
RHO_M_S2_PER_N: float = 1.0e-3
#: N, standard deviation of the white force error in the Kalman filter (assumption): ~10 % of
#: the env's 3000 N force scale, for the CVD projection error within a step and the nonlinearity.
FORCE_ERROR_STD_N: float = 300.0
#: Design-model RMS stroke ≤ travel / STROKE_SIGMAS (assumption: 3σ inside the end-stops).
STROKE_SIGMAS: float = 3.0
#: Candidate stroke weights q_s (dimensionless, on (s / s_max)², same units as the acceleration
#: cost in (m/s²)²); the smallest that meets the RMS stroke bound is used.
STROKE_WEIGHT_GRID: tuple[float, ...] = (0.0, *(10.0 ** k for k in np.arange(-2.0, 4.01, 0.25)))
#: m³, roughness grid G_d(n0) of the gain schedule: the geometric means of ISO 8608 classes A–H.
ROUGHNESS_GRID_M3: tuple[float, ...] = tuple(c.mean_m3 for c in ROAD_CLASSES.values())
#: s, time constant of the first-order smoothing of log Ĝ_d before scheduling (assumption: with
#: λ = 0.9 the ELS memory is ~0.1 s and the identified spectrum jumps from step to step).
SCHEDULE_TAU_S: float = 0.5
#: m³, Ĝ_d(n0) at the start of an episode (assumption: class C, the middle of the env's random
#: classes A–D).
INITIAL_ROUGHNESS_M3: float = ROAD_CLASSES["C"].mean_m3


# ----------------------------------------------------------------------------- BS 6841
def bs6841_wb_magnitude(f_hz: Array | float) -> Array:
    """Table 2 of Sohn et al. 2004: BS 6841 W_b, vertical at the seat, |W_h(f)| for 0.5 ≤ f ≤ 80
    Hz."""
    f = np.asarray(f_hz, dtype=float)
    return np.select([f < 2.0, f < 5.0, f < 16.0], [np.full_like(f, 0.4), f / 5.0,
                                                   np.ones_like(f)], 16.0 / f)


def bs6841_filter() -> control.TransferFunction:
    """Eq (50): ``F(s) = (s² + f1 s + f2) / (s² + f3 s + f4)`` approximating Table 2's W_b.

    Coefficients from :data:`BS6841_ZERO_HZ`, :data:`BS6841_POLE_HZ`, :data:`BS6841_DAMPING`:
    ``f1 = 2ζω_z``, ``f2 = ω_z²``, ``f3 = 2ζω_p``, ``f4 = ω_p²``.
    """
    wz, wp = 2 * math.pi * BS6841_ZERO_HZ, 2 * math.pi * BS6841_POLE_HZ
    z = BS6841_DAMPING
    return control.tf([1.0, 2 * z * wz, wz**2], [1.0, 2 * z * wp, wp**2])


# ----------------------------------------------------------------------------- design
@dataclass(frozen=True)
class LQGDesign:
    """One LQG of the grid (discrete, at ``dt_s``), states ``[x_p (4), road (n_r), x_f (2)]``.

    ``u_k = −K x̂(k|k)``; filter: ``x̂(k|k) = x̂(k|k−1) + M (y_k − C x̂(k|k−1) − D û_{k−1})``,
    ``x̂(k+1|k) = A x̂(k|k) + B û_k``.
    """

    gd_n0_m3: float
    stroke_weight: float
    A: Array
    B: Array
    C: Array
    D: float
    K: Array
    M: Array
    rms_stroke_m: float
    rms_weighted_acc_m_s2: float
    closed_loop_poles: Array


def _augmented(lin: control.StateSpace, gd_n0_m3: float, speed_mps: float) -> dict[str, Any]:
    """Continuous passive loop (``f_s = H x + v``, input ``v``) + ISO road shaping filter +
    BS 6841 filter on ``z̈_s``."""
    A, B1, B2, C_p, _, _ = passive_loop(lin)
    B = np.column_stack([B1, B2])
    C = np.asarray(lin.C, dtype=float).copy()
    D = np.asarray(lin.D, dtype=float).copy()
    labels = list(lin.output_labels)
    i_acc, i_stroke = labels.index("acc"), labels.index("stroke")
    C[i_acc] = C_p
    b_v, a_v = iso8608_shaping_coefficients(gd_n0_m3=gd_n0_m3)
    road = shaping_filter(b_v, a_v, speed_mps)
    Ar, Br, Cr = (np.asarray(m, dtype=float) for m in (road.A, road.B, road.C))
    wf = control.ss(bs6841_filter())
    Af, Bf, Cf, Df = (np.asarray(m, dtype=float) for m in (wf.A, wf.B, wf.C, wf.D))
    n_p, n_r, n_f = A.shape[0], Ar.shape[0], Af.shape[0]
    n = n_p + n_r + n_f
    ip, ir, jf = slice(0, n_p), slice(n_p, n_p + n_r), slice(n_p + n_r, n)
    # acceleration as a function of the augmented state and u
    c_acc = np.zeros(n)
    c_acc[ip] = C[i_acc]
    c_acc[ir] = D[i_acc, 1] * Cr[0]
    d_acc = D[i_acc, 0]
    Aa = np.zeros((n, n))
    Aa[ip, ip] = A
    Aa[ip, ir] = np.outer(B[:, 1], Cr[0])
    Aa[ir, ir] = Ar
    Aa[jf, jf] = Af
    Aa[jf, :] += np.outer(Bf[:, 0], c_acc)
    Bu = np.zeros(n)
    Bu[ip] = B[:, 0]
    Bu[jf] = Bf[:, 0] * d_acc
    G = np.zeros(n)
    G[ir] = Br[:, 0]
    c_z = np.zeros(n)  # weighted performance F·acc
    c_z[jf] = Cf[0]
    c_z += Df[0, 0] * c_acc
    d_z = Df[0, 0] * d_acc
    c_s = np.zeros(n)
    c_s[ip] = C[i_stroke]
    return {"A": Aa, "Bu": Bu, "G": G, "c_acc": c_acc, "d_acc": d_acc, "c_z": c_z, "d_z": d_z,
            "c_s": c_s, "n_p": n_p}


def _closed_loop_rms(Ad: Array, Bd: Array, K: Array, Qw: Array, rows: Array, d_rows: Array
                     ) -> Array:
    """Stationary RMS of ``rows x + d_rows u`` under ``u = −K x`` and process noise ``Qw``."""
    Acl = Ad - np.outer(Bd, K)
    X = control.dlyap(Acl, Qw)
    out = rows - np.outer(d_rows, K)
    return np.sqrt(np.maximum(np.einsum("ij,jk,ik->i", out, X, out), 0.0))


def design_lqg(lin: control.StateSpace, dt_s: float, gd_n0_m3: float, speed_mps: float, *,
               travel_m: float, rho: float = RHO_M_S2_PER_N,
               force_error_std_n: float = FORCE_ERROR_STD_N,
               acc_noise_std: float | None = None) -> LQGDesign:
    """The LQG of eqs (25)–(54) in state space for a road of roughness ``gd_n0_m3`` (m³).

    The augmented continuous model (plant ``lin``, ISO 8608 shaping filter at ``speed_mps``,
    BS 6841 filter on ``z̈_s``) is discretised by zero-order hold (``control.c2d``). The LQR
    (``control.dlqr``) minimises ``Σ (F z̈_s)² + (ρ v)² + q_s (s / travel_m)²`` over the force
    ``v`` beyond the passive loop, with the cross term of the accelerometer's feed-through;
    ``q_s`` is the smallest of :data:`STROKE_WEIGHT_GRID` whose
    closed loop (full state, design model) keeps the RMS stroke ≤ ``travel_m / STROKE_SIGMAS``.
    The Kalman filter (``control.dlqe``) has the road noise ε (exact sampled covariance,
    :func:`~suspension_env.roads.shaping_filter.discretize_shaping_filter`), a white force error
    ``force_error_std_n`` and the accelerometer noise ``acc_noise_std`` (m/s², default: the env
    sensor's 300 µg/√Hz at ``dt_s``).
    """
    m = _augmented(lin, gd_n0_m3, speed_mps)
    Aa, Bu, G = m["A"], m["Bu"], m["G"]
    n = Aa.shape[0]
    sysd = control.c2d(control.ss(Aa, Bu[:, None], np.eye(n), np.zeros((n, 1))), dt_s, "zoh")
    Ad, Bd = np.asarray(sysd.A), np.asarray(sysd.B)[:, 0]
    _, _, Qd_road = discretize_shaping_filter(control.ss(Aa, G[:, None], np.eye(n),
                                                         np.zeros((n, 1))), dt_s)
    _, _, Qd_force = discretize_shaping_filter(
        control.ss(Aa, Bu[:, None], np.eye(n), np.zeros((n, 1))), dt_s,
        noise_intensity=force_error_std_n**2 * dt_s)
    c_z, d_z, c_s = m["c_z"], m["d_z"], m["c_s"] / travel_m
    chosen: tuple[float, Array, Array] | None = None
    for q_s in STROKE_WEIGHT_GRID:
        Q = np.outer(c_z, c_z) + q_s * np.outer(c_s, c_s)
        K, _, _ = control.dlqr(Ad, Bd[:, None], Q, [[d_z**2 + rho**2]], (c_z * d_z)[:, None])
        K = np.asarray(K)[0]
        rms = _closed_loop_rms(Ad, Bd, K, Qd_road, np.vstack([m["c_s"], c_z]),
                               np.array([0.0, d_z]))
        chosen = (q_s, K, rms)
        if rms[0] <= travel_m / STROKE_SIGMAS:
            break
    if chosen is None:
        raise ValueError("STROKE_WEIGHT_GRID must hold at least one weight")
    q_s, K, rms = chosen
    # Kalman filter on the accelerometer y = c_acc x + d_acc u + v.
    if acc_noise_std is None:
        acc_noise_std = ACCELEROMETER_NOISE_DENSITY * math.sqrt(1.0 / (2.0 * dt_s))
    Qw = Qd_road + Qd_force + 1e-12 * np.eye(n)
    _, P, _ = control.dlqe(Ad, np.eye(n), m["c_acc"][None], Qw, [[acc_noise_std**2]])
    P = np.asarray(P)
    c = m["c_acc"]
    M = P @ c / (c @ P @ c + acc_noise_std**2)
    poles = np.linalg.eigvals(Ad - np.outer(Bd, K))
    return LQGDesign(gd_n0_m3=float(gd_n0_m3), stroke_weight=float(q_s), A=Ad, B=Bd, C=c,
                     D=float(m["d_acc"]), K=K, M=M, rms_stroke_m=float(rms[0]),
                     rms_weighted_acc_m_s2=float(rms[1]), closed_loop_poles=poles)


def _interpolation_weights(log_grid: Array, log_g: Array) -> tuple[Array, Array, Array]:
    """Indices ``i``, ``i + 1`` and weight ``w`` of linear interpolation in ``log G_d``."""
    g = np.clip(log_g, log_grid[0], log_grid[-1])
    i = np.clip(np.searchsorted(log_grid, g) - 1, 0, log_grid.size - 2)
    w = (g - log_grid[i]) / (log_grid[i + 1] - log_grid[i])
    return i, i + 1, w


# ----------------------------------------------------------------------------- controller
class AdaptiveLQG(Controller):
    """Sohn et al. 2004's road-adaptive LQG on ``suspension/Macpherson-v0`` (sensors, force mode).

    Per control step and row, from the accelerometer reading ``y_k`` (observation 0):

    1. Kalman measurement update with the gain ``M(Ĝ_d)`` of the current roughness estimate;
    2. desired force ``f_k = H x̂ − K(Ĝ_d) x̂(k|k)`` (passive loop plus LQG; sent as
       ``f_k / 3000 N``; the env projects it onto the CVD curves, eq 55); the filter predicts
       with the projected force ``f̂_k = cvd_project(f_k, strut velocity of x̂)``;
    3. road ``ẑ_r`` by eq (22) (:func:`road_inverse_filter`), one ELS step (eqs 18–24) and the
       roughness ``Ĝ_d(n0)`` of the identified spectrum (:func:`arma_roughness`), smoothed in
       ``log`` with time constant :data:`SCHEDULE_TAU_S`;
    4. ``K`` and ``M`` interpolated linearly in ``log G_d`` between the precomputed designs at
       :data:`ROUGHNESS_GRID_M3` (the ISO class means A–H): no Riccati equation per step.

    Keyword arguments (all optional): ``rho`` (m/s² per N, :data:`RHO_M_S2_PER_N`),
    ``force_error_std_n`` (:data:`FORCE_ERROR_STD_N`), ``adaptive`` (False freezes the design
    at ``fixed_gd_n0_m3``), ``fixed_gd_n0_m3`` (m³, default :data:`INITIAL_ROUGHNESS_M3`).
    """

    name: ClassVar[str] = "adaptive_lqg"
    env_ids: ClassVar[tuple[str, ...]] = ("suspension/Macpherson-v0",)
    needs_state: ClassVar[bool] = False
    action_modes: ClassVar[tuple[str, ...]] = ("force",)

    @classmethod
    def _supports(cls, spec: ControllerSpec) -> bool:
        return spec.observation == "sensors"  # the road estimator reads the accelerometer

    def __init__(self, env: Any, *, rho: float = RHO_M_S2_PER_N,
                 force_error_std_n: float = FORCE_ERROR_STD_N, adaptive: bool = True,
                 fixed_gd_n0_m3: float = INITIAL_ROUGHNESS_M3) -> None:
        super().__init__(env)
        config = self.spec
        for key, value in (("rho", rho), ("force_error_std_n", force_error_std_n),
                           ("fixed_gd_n0_m3", fixed_gd_n0_m3)):
            if isinstance(value, bool) or not isinstance(value, int | float) or not (
                    math.isfinite(value) and value > 0):
                raise ValueError(f"{key} must be a finite number > 0, got {value!r}")
        if not isinstance(adaptive, bool):
            raise ValueError(f"adaptive must be a bool, got {adaptive!r}")
        low, high = config.speed_kmh
        if low != high:
            raise ValueError(f"{self.name} is designed for one speed; the env draws speed_kmh "
                             f"from {config.speed_kmh}")
        self.speed_mps = low / 3.6
        self.dt = float(self.spec.control_dt)
        lin = self.spec.linear_model
        self.force_scale_n = float(self.spec.action_map.force_action(np.asarray(1.0)) ** -1)
        travel = float(self.spec.travel_limit_m)
        self.adaptive = adaptive
        grid = ROUGHNESS_GRID_M3 if adaptive else (float(fixed_gd_n0_m3),) * 2
        self.designs = [design_lqg(lin, self.dt, g, self.speed_mps, travel_m=travel, rho=rho,
                                   force_error_std_n=force_error_std_n) for g in grid]
        self.log_grid = np.log(np.asarray(grid)) + (0.0 if adaptive else np.array([0.0, 1.0]))
        self.K_grid = np.stack([d.K for d in self.designs])
        self.M_grid = np.stack([d.M for d in self.designs])
        d0 = self.designs[0]
        self.A, self.B, self.C, self.D = d0.A, d0.B, d0.C, d0.D
        labels = list(lin.output_labels)
        self.c_strut_vel = np.asarray(lin.C, dtype=float)[labels.index("strut_vel")]
        self.c_stroke = np.asarray(lin.C, dtype=float)[labels.index("stroke")]
        _, _, _, _, _, self.H = passive_loop(lin)
        self.inverse = road_inverse_filter(lin, self.dt)
        self._inv_A, self._inv_B = np.asarray(self.inverse.A), np.asarray(self.inverse.B)
        self._inv_C, self._inv_D = np.asarray(self.inverse.C)[0], np.asarray(self.inverse.D)[0]
        wh, wl = 2 * math.pi * ROAD_HIGHPASS_HZ, 2 * math.pi * ROAD_LOWPASS_HZ
        w0 = 2 * math.pi * N0_CPM * self.speed_mps
        self.chain_gain = (w0**2 / (w0**2 + wh**2)) * wl / math.hypot(w0, wl)
        self.schedule_alpha = 1.0 - math.exp(-self.dt / SCHEDULE_TAU_S)
        self._allocate(1)

    # -------------------------------------------------------------------------- state
    def _allocate(self, n: int) -> None:
        self.n = n
        self.x_pred = np.zeros((n, self.A.shape[0]))
        self.v_prev = np.zeros(n)
        self.z_inv = np.zeros((n, self.inverse.nstates))
        self.els = ExtendedLeastSquares(n)
        self.log_gd = np.full(n, math.log(INITIAL_ROUGHNESS_M3))
        self.road_hat = np.zeros(n)
        self.gd_raw = np.full(n, INITIAL_ROUGHNESS_M3)

    def _reset_rows(self, rows: Array) -> None:
        self.x_pred[rows] = 0.0
        self.v_prev[rows] = 0.0
        self.z_inv[rows] = 0.0
        self.els.reset(rows)
        self.log_gd[rows] = math.log(INITIAL_ROUGHNESS_M3)
        self.road_hat[rows] = 0.0
        self.gd_raw[rows] = INITIAL_ROUGHNESS_M3

    @property
    def roughness_estimate_m3(self) -> Array:
        """Smoothed ``Ĝ_d(n0)`` (m³) per row, the schedule variable."""
        return np.exp(self.log_gd)

    def gains(self, log_gd: Array) -> tuple[Array, Array]:
        """``K`` (N, n) and ``M`` (N, n) interpolated at ``log G_d`` (N,)."""
        i, j, w = _interpolation_weights(self.log_grid, log_gd)
        w = w[:, None]
        return ((1 - w) * self.K_grid[i] + w * self.K_grid[j],
                (1 - w) * self.M_grid[i] + w * self.M_grid[j])

    # -------------------------------------------------------------------------- step
    def act(self, observation: Array) -> Array:
        y = observation[:, 0]
        K, M = self.gains(self.log_gd if self.adaptive else np.full(self.n, self.log_grid[0]))
        n_p = self.H.size
        # 1. measurement update (the reading holds the force of the previous step)
        innov = y - self.x_pred @ self.C - self.D * self.v_prev
        x = self.x_pred + M * innov[:, None]
        # 2. desired force = passive loop H x + LQG correction v; CVD projection; prediction
        f_passive = x[:, :n_p] @ self.H
        f_des = np.clip(f_passive - np.einsum("ni,ni->n", K, x), -self.force_scale_n,
                        self.force_scale_n)
        v_rel = np.clip(x[:, :n_p] @ self.c_strut_vel, CVD_V_FIT_LOW, CVD_V_FIT_HIGH)
        f_hat, _, _ = cvd_project(f_des, v_rel)
        v_hat = f_hat - f_passive
        # 3. road by eq (22) with the force beyond the passive loop, ELS, roughness
        u_inv = np.column_stack([y, self.v_prev])
        self.road_hat = self.z_inv @ self._inv_C + u_inv @ self._inv_D
        self.z_inv = self.z_inv @ self._inv_A.T + u_inv @ self._inv_B.T
        theta, _ = self.els.update(self.road_hat)
        gd = arma_roughness(theta, self.els.sigma2, self.speed_mps, self.dt, self.chain_gain)
        self.gd_raw = gd
        ok = np.isfinite(gd) & (gd > 0) & (self.els.count > 2 * ExtendedLeastSquares.n_params)
        log_gd = np.where(ok, np.log(np.where(ok, gd, 1.0)), self.log_gd)
        self.log_gd = self.log_gd + self.schedule_alpha * (log_gd - self.log_gd)
        self.x_pred = x @ self.A.T + np.outer(v_hat, self.B)
        self.v_prev = v_hat
        self._own = (self.x_pred.copy(), v_hat.copy())
        self._x, self._f_passive, self._v_rel_hat = x, f_passive, v_rel
        self._action = f_des / self.force_scale_n
        return self._action[:, None]

    def stroke_estimate(self) -> tuple[Array, Array]:
        """The filter's strut extension (m) and its rate (m/s), each (N, 1), at the latest
        :meth:`act` (linear model rows of ``stroke`` and ``strut_vel`` on the estimate x̂(k|k)):
        what an end-stop guard reads on this one-accelerometer car."""
        x = self._x[:, : self.H.size]
        return (x @ self.c_stroke)[:, None], (x @ self.c_strut_vel)[:, None]

    def commanded(self, action: Array) -> None:
        """Re-predict the rows whose sent action differs from this controller's own (an
        end-stop guard overrode them) with that force, projected as in :meth:`act`. The latest
        call wins: a row sent its own action again is predicted as :meth:`act` did."""
        sent = np.clip(np.asarray(action, dtype=float)[:, 0], -1.0, 1.0)
        rows = sent != self._action
        x_own, v_own = self._own
        self.x_pred, self.v_prev = x_own.copy(), v_own.copy()
        if not rows.any():
            return
        f_hat, _, _ = cvd_project(sent[rows] * self.force_scale_n, self._v_rel_hat[rows])
        v_hat = f_hat - self._f_passive[rows]
        self.x_pred[rows] = self._x[rows] @ self.A.T + np.outer(v_hat, self.B)
        self.v_prev[rows] = v_hat
