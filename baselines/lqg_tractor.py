"""LQG control of the tractor's rear semi-active cabin mount (Ahn et al. 2023, Ahn et al. 2023,
Sect. 2.2).

The controller of Ahn et al. 2023 on ``suspension/TractorCabin-v0``: a steady-state Kalman filter on
the single rear-mount LVDT (eqs 37–43) feeds an LQR with an acceleration-weighted cost and a cross
term (eqs 44–49, Appendix A); the desired force ``F_c = −G x̂`` (eq 47) is projected onto the
semi-active damper by eq (31) (passive: the coefficient ``−F_c / v_rel`` within
``[c_min, c_max]``; active: hold the previous coefficient) — by the controller itself in the
env's ``action_mode="damping"`` (default), by the env in ``action_mode="force"``.

Design, step by step
--------------------
**Plant.** The continuous model is the env's ``linear_model`` (eq 27, tyre-damping sign corrected,
``suspension_env.plants.tractor``): states x1…x8, input ``u = f_s`` (N) at the rear mount, road
velocities ``ż_rf, ż_rr`` (m/s).

**Observer (eqs 37–43).** Discrete, at the env's ``control_dt`` (the controller sees one sample
per step): ``A_d = e^{A dt}``, ``B_d = ∫₀^dt e^{Aτ} dτ B`` (zero-order hold on ``u``), and the
process noise discretised exactly by Van Loan's method: ``Q_d = ∫₀^dt e^{Aτ} L W Lᵀ e^{Aᵀτ}
dτ``. The gain comes from ``control.dlqe(A_d, I, C, Q_d, R_d)`` with ``C = [0 1 0 0 0 0 0 0]``
(eq 38, the rear deflection x2; zeros on any road-model states) and ``R_d = σ²``.

* **Road velocity (eq 37: "ż_r = road velocity and process noise").** ISO 8608 with waviness
  w = 2 (eq 32) makes the road *velocity* white: the displacement PSD ``G_d(n) = G_d(n0)
  (n/n0)^−2`` (m³) at speed ``v`` is, in time, ``G(f) = G_d(f/v)/v`` (m²/Hz), so ż_r has the
  flat one-sided PSD ``(2πf)² G(f) = 4π² n0² G_d(n0) v`` (m²/s² per Hz), of two-sided
  intensity ``W = 2π² n0² G_d(n0) v`` (m²/s). But only inside ISO 8608's spatial band
  (``ISO8608_BAND_CPM``, 0.011–2.83 cycle/m), which the env's roads follow: at 5 km/h the road
  carries nothing above 3.9 Hz. ``road_model="band_limited"`` (default) models each track's ż_r
  as ``W``-white noise through a unit-gain Butterworth low-pass of order
  :data:`ROAD_FILTER_ORDER` at the band's upper edge ``v · 2.83`` cycle/m (the low edge, 0.015
  Hz at 5 km/h, is left out: it removes 0.4 % of the velocity variance); its states follow
  x1…x8 in the filter. ``road_model="white"`` takes ż_r itself as white noise, eq (37)
  literally. Why the band matters: a white ż_r reaches the cabin acceleration directly through
  the tyre damping and the stiff front mount, so the white model expects an unpredictable,
  broadband part of z̈_c that the band-limited road does not have. Measured (class A, 5 km/h,
  20 s, seeds 0–1, damping mode, default noise): cabin-acceleration accuracy 45–47 % white,
  62–64 % band-limited; at Table 3's calibrated noise (:data:`TABLE3_SENSOR_NOISE`) 78–79 %.
* Front and rear are taken as independent: the rear track is the front one ``L_wb / v`` later
  (eq 33, 2.0 s at 5 km/h), and a delayed band-limited noise is nearly uncorrelated with itself
  at equal times. (A filter that carries the delay — 200 buffered road samples at 5 km/h — was
  measured to add about one point of accuracy; not worth 25 times the states.)
* ``G_d(n0)`` is the geometric mean of the design class (Table 1; default: the env's class,
  else ``"C"``, the middle of the env's random A–E); ``v`` the env's (mid-range) speed.
* **Force error.** The force the filter predicts with, ``û = −c v̂_rel`` (below), is wrong by
  ``c (v_rel − v̂_rel)``, and more in force mode; it enters as a white force noise of
  :data:`FORCE_ERROR_STD_N` per step, ``Q_d += σ_f² B_d B_dᵀ``. Without it a quiet LVDT makes
  the filter diverge: its error dynamics ``(A_d − B_d c C_v)(I − M C)`` have a spectral radius
  of 1.03 at ``c_max`` with Table 3's quiet LVDT (below 0.99 with σ_f, for every ``c``).
* ``R_d = σ²``, ``σ = 0.1 mm × sensor_noise`` (the env's LVDT, ``suspension_env.sensors``), with
  a floor of (1 µm)² so that a noiseless env still gives a well-posed Riccati equation.
* The LVDT's low-pass rate (the env's second sensor channel) is **not** used: it is a fixed
  linear filter of the same noisy deflection samples, so it adds no information the Kalman
  filter does not already extract from ``y`` (and its noise is correlated with ``y``'s).
  Ahn et al. 2023's eq (38) ``C`` also has the deflection only.

The filter runs in "current estimate" form: at step k the measurement ``y_k`` updates the
prediction, ``x̂_k = x̂_k⁻ + M (y_k − C x̂_k⁻)`` with ``M = P Cᵀ (C P Cᵀ + R_d)⁻¹`` (``P`` the a
priori covariance from ``dlqe``; its predictor gain is ``L = A_d M``), the control uses ``x̂_k``,
then ``x̂_{k+1}⁻ = A_d x̂_k + B_d û_k``.

**The force fed to the observer (``û_k``).** The env applies ``f = −c v_rel(t)`` over the step,
with ``c`` from eq (31) at the true ``v_rel``; the observation only carries the previous
*action*. By default (``observer_input="implied"``) the controller repeats the env's projection
on its own estimate: ``c_k`` = :func:`~suspension_env.action_maps.semi_active_coefficient` of
the (clipped) desired force at ``v̂_rel = C_v x̂_k`` with the coefficient it held itself, and
``û_k = −c_k v̂_rel`` (held over the step). ``observer_input="commanded"`` feeds the desired force
itself (what an active actuator would apply) — wrong whenever eq (31) intervenes, kept for
comparison. Neither is exact in force mode: the env decides passivity and the held coefficient
of eq (31) at the *true* stroke rate, which the controller never sees, so its copy of ``c_pre``
drifts from the env's and the observer is fed a wrong force. Measured (class A, 5 km/h, 20 s,
seeds 0–1, default noise): cabin acceleration accuracy 54–60 %, cabin velocity 57–62 %.

In ``action_mode="damping"`` the controller applies eq (31) itself, on ``v̂_rel``, and sends
the coefficient (``action_for_coefficient``) — how a real valve controller works: the
coefficient is then known exactly and ``û_k = −c_k v̂_rel`` is wrong only by the velocity
estimate error. Same runs: 62–64 % and 55–56 %; on the validation suite a_w 0.591 m/s² against
force mode's 0.601 (over the physics-rate record; no end-stop contacts in either). Damping
mode is therefore the registry's first (the leaderboard's) mode; force mode stays supported.

Actuator lag and delay (``actuator_lag_s``, ``actuator_delay_s``) are not modelled, as in the
paper (its Conclusions, point 2).

**LQR (eqs 44–49, Appendix A).** ``Q = Q1 + q9 Q2 + q10 Q3`` with ``Q1 = diag(q1…q8)``,
``Q2 = c_vᵀ c_v`` (``c_v`` the rear relative velocity row ``x4 + 0.0658 x7 − 1.0658 x8``) and
``Q3 = C_accᵀ C_acc`` (eq 35). The acceleration of eq (34) has the feedthrough ``D_acc = 1/m_c``
(eq 36), so weighting ``z̈_c²`` brings the cross term ``N = q10 C_accᵀ D_acc`` and
``R = r + q10 D_acc²``; ``G`` from ``control.lqr(A, B, Q, R, N)`` (continuous, eqs 48–49).
Ahn et al. 2023 prints no weights; see :data:`DEFAULT_WEIGHTS` for the choice.

Printed-equation notes (Ahn et al. 2023): eq (42) prints ``K_f = Y Cᵀ V_n`` for ``Y Cᵀ V_n⁻¹``; eq
(49) writes ``S`` for the cross weight ``N`` of eq (44); eqs (45)–(46) call the second weight the
cabin vertical velocity, but Appendix A's ``Q2`` is the rear relative velocity.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import control
import numpy as np
import scipy.linalg

from baselines.base import Controller, damper_of
from suspension_env.action_maps import semi_active_coefficient
from suspension_env.devices import SemiActiveDamperParams
from suspension_env.envs.spec import ControllerSpec
from suspension_env.plants import tractor
from suspension_env.roads import ROAD_CLASSES, kmh_to_mps
from suspension_env.roads.iso8608 import ISO8608_BAND_CPM, N0_CPM
from suspension_env.sensors import LVDT_NOISE_STD_M

Array = np.ndarray

ENV_ID = "suspension/TractorCabin-v0"
#: Output rows of the tractor model used here (``suspension_env.plants.tractor.OUTPUTS``).
_ACC = tractor.OUTPUTS.index("acc")
_REL_VEL = tractor.OUTPUTS.index("rel_vel_rear")
_CABIN_VEL = tractor.OUTPUTS.index("cabin_vel")
_DEFL = tractor.OUTPUTS.index("defl_rear")

#: m, floor of the LVDT noise standard deviation in the filter design (numerical assumption:
#: 1 µm, 1 % of the default LVDT noise, keeps ``R_d > 0`` when the env has ``sensor_noise=0``).
MIN_NOISE_STD_M = 1.0e-6
#: Class whose ISO 8608 intensity designs the filter when the env's road is not one class: "C",
#: the middle of the env's random classes A–E (assumption).
DEFAULT_DESIGN_CLASS = "C"
#: LVDT noise scale (× 0.1 mm) of the Table 3 reproduction. Ahn et al. 2023 states no sensor noise,
#: but its rear-deflection accuracy (99.26 %, Table 3), the accuracy of the *measured* state, pins
#: the noise-to-signal ratio: 0.07 (σ = 7 µm, 0.0035 % of a ±100 mm LVDT's range) gives 99.27 %,
#: the mean over class-A seeds 0–5 at 5 km/h with the default design (0.075: 99.22 %, 0.09:
#: 99.08 %). The env's default, 0.1 mm, is a coarser sensor (92–94 %).
TABLE3_SENSOR_NOISE = 0.07
#: N, standard deviation of the white force error in the filter (per control step). Measured RMS
#: of ``f − û`` at 5 km/h with the default weights: 4 N (class A, Table 3's LVDT) to 19 N (class
#: C, the default LVDT); 10 N is the middle. (3 N and 30 N: 1–5 points less cabin-acceleration
#: accuracy on class A or C.)
FORCE_ERROR_STD_N = 10.0
#: Road models of the Kalman filter (module docstring): ISO 8608's band or eq (37) literally.
ROAD_MODELS = ("band_limited", "white")
#: Order of the Butterworth low-pass that band-limits the modelled road velocity (even). The
#: env's roads stop dead at the band edge (sums of sinusoids), and the accuracy of the cabin
#: acceleration estimate rises with the order (class A, 5 km/h, seeds 0–5, LVDT noise of
#: :data:`TABLE3_SENSOR_NOISE`: order 2: 70–75 %, 4: 73–77 %, 8: 75–79 %); 8 it is, 16 road
#: states in all. Its noise bandwidth is 1.0065 times the corner.
ROAD_FILTER_ORDER = 8


@dataclass(frozen=True)
class LQRWeights:
    """Weights of the LQR cost, eqs (44)–(46) and Appendix A (Ahn et al. 2023 prints no values).

    Units make each term of the integrand N²: ``q1…q8`` on x1…x8 (N²/m² for deflections,
    N²·s²/m² for velocities), ``q9`` on the rear relative velocity (N²·s²/m²), ``q10`` on the
    cabin acceleration (N²·s⁴/m² = kg²), ``r`` on the force (1).
    """

    q: tuple[float, ...] = (0.0,) * 8  # q1…q8
    q9: float = 0.0
    q10: float = 1.0
    r: float = 0.0

    def __post_init__(self) -> None:
        if len(self.q) != 8:
            raise ValueError(f"q must hold the 8 weights q1…q8, got {len(self.q)}")
        for name, value in (*((f"q{i + 1}", v) for i, v in enumerate(self.q)),
                            ("q9", self.q9), ("q10", self.q10), ("r", self.r)):
            if not (isinstance(value, int | float) and math.isfinite(value) and value >= 0):
                raise ValueError(f"{name} must be a finite number >= 0, got {value!r}")


#: Default weights (Ahn et al. 2023 prints none): ``q10 = 1`` (the cabin acceleration, the paper's
#: objective, Sect. 2.2), ``r = 0.01`` (a force of 10 N costs as much as 1 m/s² of cabin
#: acceleration), ``q2 = 5e6`` N²/m² on the rear mount deflection (1 mm costs as much as
#: 2.2 m/s²), the other ``q_i = 0``. Why ``r``: at 5 km/h on classes A–C (4 seeds, 20 s,
#: full-state LQR, ``q2 = 0``) the RMS reduction against the rubber mount rises monotonically
#: with ``r`` towards the softest damper's 74.7 % (``r`` = 0: 24 %, 1e-4: 64 %, 1e-3: 70 %,
#: 1e-2: 73.6 %, 0.1: 74.6 %) because eq (31) turns a vanishing force command into ``c_min``;
#: every nonzero ``q4`` (skyhook-like, 1e2–1e4) or ``q9`` (Appendix A's Q2, 1e2–1e3) lowered it.
#: Why ``q2``: that soft law rides into the ±50 mm stops on rough roads (validation suite,
#: classes A–E at 5–10 km/h: a_w 1.78 m/s², 106 contacts). On the grid 1, 2, 3, 5, 10 × 10⁶ the
#: validation suite gives 0.63 / 12, 0.48 / 5, 0.50 / 2, 0.59 / 0, 0.78 / 0 (a_w m/s² over the
#: physics-rate record, contacts); 5e6 is the smallest without contacts (the leaderboard's
#: order). It costs the
#: gentle roads little: at 5 km/h on A–C the RMS reduction is 55–56 % (Tables 4–6: 41–47 %).
DEFAULT_WEIGHTS = LQRWeights(q=(0.0, 5.0e6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0), q10=1.0, r=0.01)


# ------------------------------------------------------------------------------ design functions
def lqr_cost_matrices(
    model: control.StateSpace, weights: LQRWeights = DEFAULT_WEIGHTS
) -> tuple[Array, Array, Array]:
    """``(Q, R, N)`` of eqs (44)–(46) for the tractor model (Appendix A, eqs 34–36).

    ``Q = diag(q1…q8) + q9 c_vᵀc_v + q10 C_accᵀC_acc``, ``N = q10 C_accᵀ D_acc``,
    ``R = r + q10 D_accᵀ D_acc``: the integrand ``xᵀQx + 2xᵀNu + uᵀRu`` equals
    ``Σ q_i x_i² + q9 ẋ2² + q10 z̈_c² + r u²``.
    """
    C = np.asarray(model.C)
    D = np.asarray(model.D)[:, :1]  # the force input u
    c_acc, d_acc = C[_ACC : _ACC + 1], D[_ACC : _ACC + 1]
    c_v = C[_REL_VEL : _REL_VEL + 1]
    Q = np.diag(weights.q) + weights.q9 * c_v.T @ c_v + weights.q10 * c_acc.T @ c_acc
    Q = 0.5 * (Q + Q.T)  # exact symmetry for control.lqr's check (round-off of the products)
    N = weights.q10 * c_acc.T @ d_acc
    R = np.atleast_2d(weights.r) + weights.q10 * d_acc.T @ d_acc
    return Q, R, N


def design_lqr(
    model: control.StateSpace, weights: LQRWeights = DEFAULT_WEIGHTS
) -> tuple[Array, Array, Array]:
    """State-feedback gain ``G`` (1, 8) of eqs (47)–(49): ``(G, P, closed-loop eigenvalues)``."""
    A = np.asarray(model.A)
    B = np.asarray(model.B)[:, :1]
    Q, R, N = lqr_cost_matrices(model, weights)
    G, P, E = control.lqr(A, B, Q, R, N)
    return np.asarray(G), np.asarray(P), np.asarray(E)


def road_velocity_intensity(road_class: str, speed_mps: float) -> float:
    """Two-sided intensity ``W = 2π² n0² G_d(n0) v`` (m²/s) of an ISO 8608 road velocity.

    From eq (32) with w = 2: the one-sided road-velocity PSD is flat, ``4π² n0² G_d(n0) v``
    (m²/s² per Hz); a white noise of two-sided intensity ``W`` has that one-sided PSD ``2W``.
    ``G_d(n0)`` is the class's geometric mean (Table 1), ``n0 = 0.1`` cycle/m.
    """
    if road_class not in ROAD_CLASSES:
        raise ValueError(f"road_class must be one of {list(ROAD_CLASSES)}, got {road_class!r}")
    if not (math.isfinite(speed_mps) and speed_mps > 0):
        raise ValueError(f"speed_mps must be a finite number > 0, got {speed_mps!r}")
    return 2.0 * math.pi**2 * N0_CPM**2 * ROAD_CLASSES[road_class].mean_m3 * speed_mps


def discretize_with_noise(
    A: Array, B: Array, L: Array, W: Array, dt: float
) -> tuple[Array, Array, Array]:
    """``(A_d, B_d, Q_d)``: ZOH on ``B``'s inputs, exact (Van Loan) covariance of ``L w``.

    ``w`` is continuous white noise of intensity ``W``; ``Q_d = ∫₀^dt e^{Aτ} L W Lᵀ e^{Aᵀτ} dτ``
    from the exponential of ``[[−A, L W Lᵀ], [0, Aᵀ]] dt`` (Van Loan 1978).
    """
    n, m = A.shape[0], B.shape[1]
    zoh = scipy.linalg.expm(np.block([[A, B], [np.zeros((m, n + m))]]) * dt)
    Ad, Bd = zoh[:n, :n], zoh[:n, n:]
    van_loan = scipy.linalg.expm(np.block([[-A, L @ W @ L.T], [np.zeros((n, n)), A.T]]) * dt)
    Qd = van_loan[n:, n:].T @ van_loan[:n, n:]
    return Ad, Bd, 0.5 * (Qd + Qd.T)


def road_velocity_filter(speed_mps: float) -> control.StateSpace:
    """Unit-gain Butterworth low-pass (order :data:`ROAD_FILTER_ORDER`) at ISO 8608's upper band
    edge ``ω_c = 2π v · 2.83`` cycle/m: white noise of intensity ``W`` through it models one
    track's band-limited road velocity (module docstring).

    Built as a cascade of second-order sections ``ω_c² / (s² + 2ζ_k ω_c s + ω_c²)``,
    ``ζ_k = cos(π (2k − 1) / (2n))``, each with states ``(y, ẏ / ω_c)``, so that every state has
    the road velocity's scale (a companion form of order 8 spans ω_c⁸ ≈ 10¹¹).
    """
    if not (math.isfinite(speed_mps) and speed_mps > 0):
        raise ValueError(f"speed_mps must be a finite number > 0, got {speed_mps!r}")
    w = 2.0 * math.pi * ISO8608_BAND_CPM[1] * speed_mps  # rad/s
    sections = [control.ss([[0.0, w], [-w, -2.0 * zeta * w]], [[0.0], [w]], [[1.0, 0.0]], 0.0)
                for zeta in np.cos(np.pi * (2 * np.arange(1, ROAD_FILTER_ORDER // 2 + 1) - 1)
                                   / (2 * ROAD_FILTER_ORDER))]
    return control.series(*sections)


@dataclass(frozen=True)
class ObserverDesign:
    """Steady-state discrete Kalman filter of eqs (37)–(43) at the control period.

    ``x̂_k = x̂_k⁻ + M (y_k − C x̂_k⁻)``, ``x̂_{k+1}⁻ = A_d x̂_k + B_d u_k``; ``L = A_d M`` is the
    predictor gain returned by ``control.dlqe`` and ``P`` its a priori error covariance. The
    filter's state is x1…x8 followed, for ``road_model="band_limited"``, by the front and the
    rear road filter's states (:func:`road_velocity_filter`).
    """

    Ad: Array  # (n, n)
    Bd: Array  # (n, 1), N → state over one step
    C: Array  # (1, n), eq (38)
    M: Array  # (n, 1), measurement-update gain (1/m · state units)
    L: Array  # (n, 1), predictor gain of control.dlqe
    P: Array  # (n, n), a priori error covariance
    Qd: Array  # (n, n), discrete process-noise covariance
    Rd: float  # m², measurement-noise variance
    W: float  # m²/s, two-sided intensity of the white noise of each track
    dt: float  # s
    road_model: str


def _road_augmented(model: control.StateSpace, speed_mps: float, road_model: str
                    ) -> tuple[Array, Array, Array]:
    """``(A, B, L)`` of the filter's continuous model: the plant, for ``"band_limited"`` with
    the two road filters in series with its road inputs; ``L`` takes the white noises."""
    A = np.asarray(model.A)
    B = np.asarray(model.B)[:, :1]
    L_road = np.asarray(model.B)[:, 1:3]
    if road_model == "white":
        return A, B, L_road
    f = road_velocity_filter(speed_mps)
    Af, Bf, Cf = np.asarray(f.A), np.asarray(f.B), np.asarray(f.C)
    nf = Af.shape[0]
    Z = np.zeros((nf, nf))
    A_aug = np.block([[A, L_road[:, :1] @ Cf, L_road[:, 1:] @ Cf],
                      [np.zeros((nf, 8)), Af, Z], [np.zeros((nf, 8)), Z, Af]])
    B_aug = np.vstack([B, np.zeros((2 * nf, 1))])
    L_aug = np.zeros((8 + 2 * nf, 2))
    L_aug[8:8 + nf, :1], L_aug[8 + nf:, 1:] = Bf, Bf
    return A_aug, B_aug, L_aug


def design_observer(
    model: control.StateSpace, dt: float, road_class: str, speed_mps: float, noise_std_m: float,
    road_model: str = "band_limited", force_error_std_n: float = FORCE_ERROR_STD_N,
) -> ObserverDesign:
    """Kalman filter of eqs (37)–(43) on the rear LVDT, discretised at ``dt`` (module docstring)."""
    if road_model not in ROAD_MODELS:
        raise ValueError(f"road_model must be one of {list(ROAD_MODELS)}, got {road_model!r}")
    if not (math.isfinite(force_error_std_n) and force_error_std_n >= 0):
        raise ValueError(f"force_error_std_n must be a finite number >= 0, got "
                         f"{force_error_std_n!r}")
    W = road_velocity_intensity(road_class, speed_mps)
    A, B, L_road = _road_augmented(model, speed_mps, road_model)
    n = A.shape[0]
    Ad, Bd, Qd = discretize_with_noise(A, B, L_road, W * np.eye(2), dt)
    Qd = Qd + force_error_std_n**2 * Bd @ Bd.T
    C = np.zeros((1, n))
    C[0, :8] = np.asarray(model.C)[_DEFL]
    Rd = max(noise_std_m, MIN_NOISE_STD_M) ** 2
    L, P, _ = control.dlqe(Ad, np.eye(n), C, Qd, np.array([[Rd]]))
    L, P = np.asarray(L), np.asarray(P)
    M = P @ C.T / (C @ P @ C.T + Rd)
    return ObserverDesign(Ad, Bd, C, M, L, P, Qd, Rd, W, dt, road_model)


# ------------------------------------------------------------------------------------ controllers
def _weights_from(q: Sequence[float] | None, q9: float | None, q10: float | None,
                  r: float | None) -> LQRWeights:
    d = DEFAULT_WEIGHTS
    return LQRWeights(q=tuple(float(v) for v in (d.q if q is None else q)),
                      q9=d.q9 if q9 is None else float(q9),
                      q10=d.q10 if q10 is None else float(q10),
                      r=d.r if r is None else float(r))


class TractorLQR(Controller):
    """Full-state LQR of eqs (44)–(49) (the oracle of :class:`TractorLQG`): ``F_c = −G x``.

    Needs ``observation="state"`` and ``action_mode="force"``; the env projects ``F_c`` by
    eq (31). Keyword arguments ``q`` (q1…q8), ``q9``, ``q10``, ``r`` override
    :data:`DEFAULT_WEIGHTS`.
    """

    name: ClassVar[str] = "lqr"
    env_ids: ClassVar[tuple[str, ...]] = (ENV_ID,)
    needs_state: ClassVar[bool] = True
    action_modes: ClassVar[tuple[str, ...]] = ("force",)

    def __init__(self, env: Any, *, q: Sequence[float] | None = None, q9: float | None = None,
                 q10: float | None = None, r: float | None = None) -> None:
        super().__init__(env)
        self.weights = _weights_from(q, q9, q10, r)
        self.model = self.spec.linear_model
        self.G, self.P, self.closed_loop_poles = design_lqr(self.model, self.weights)

    def act(self, observation: Array) -> Array:
        x = observation[:, :8]
        force = -x @ self.G.T
        return self.spec.action_map.force_action(np.asarray(force, dtype=float))


class TractorLQG(Controller):
    """Ahn et al. 2023's LQG (Sect. 2.2, Figs 4–5): Kalman filter on the rear LVDT + LQR.

    Runs on ``observation="sensors"`` (reads column 0, the rear deflection). Per step and row:
    measurement update, ``F_c = −G x̂`` (eq 47), then in ``action_mode="force"`` ``action =
    action_for_force(F_c)`` (the env applies eq 31), in ``"damping"`` the coefficient of eq (31)
    at the estimated stroke rate; then the prediction with the force expected (module
    docstring).

    Keyword arguments
    -----------------
    q, q9, q10, r : LQR weights (default :data:`DEFAULT_WEIGHTS`).
    road_class : ISO 8608 class of the filter's process noise (default: the env's road if it is
        one class, else :data:`DEFAULT_DESIGN_CLASS`).
    speed_kmh : speed of the process noise (default: the env's speed, the middle of its range).
    road_model : ``"band_limited"`` (default) or ``"white"`` (module docstring).
    force_error_std_n : the filter's force error, N (default :data:`FORCE_ERROR_STD_N`).
    observer_input : ``"implied"`` (default) or ``"commanded"`` (module docstring).

    Attributes after each :meth:`predict`: ``estimate`` (N, 8) the filtered state x̂_k,
    ``force_estimate`` (N,) the force û_k the observer assumed (N).
    """

    name: ClassVar[str] = "lqg"
    env_ids: ClassVar[tuple[str, ...]] = (ENV_ID,)
    needs_state: ClassVar[bool] = False
    action_modes: ClassVar[tuple[str, ...]] = ("damping", "force")

    @classmethod
    def _supports(cls, spec: ControllerSpec) -> bool:
        return spec.observation == "sensors"  # the filter reads the LVDT

    def __init__(self, env: Any, *, q: Sequence[float] | None = None, q9: float | None = None,
                 q10: float | None = None, r: float | None = None,
                 road_class: str | None = None, speed_kmh: float | None = None,
                 road_model: str = "band_limited", force_error_std_n: float = FORCE_ERROR_STD_N,
                 observer_input: str = "implied") -> None:
        super().__init__(env)
        config = self.spec
        if observer_input not in ("implied", "commanded"):
            raise ValueError(f"observer_input must be 'implied' or 'commanded', got "
                             f"{observer_input!r}")
        if road_class is None:
            road_class = config.road if config.road in ROAD_CLASSES else DEFAULT_DESIGN_CLASS
        if speed_kmh is None:
            speed_kmh = 0.5 * (config.speed_kmh[0] + config.speed_kmh[1])
        if not (isinstance(speed_kmh, int | float) and math.isfinite(speed_kmh)
                and speed_kmh > 0):
            raise ValueError(f"speed_kmh must be a finite number > 0, got {speed_kmh!r}")
        self.road_class = road_class
        self.speed_kmh = float(speed_kmh)
        self.observer_input = observer_input
        self.weights = _weights_from(q, q9, q10, r)
        self.model = self.spec.linear_model
        self.G, self.P, self.closed_loop_poles = design_lqr(self.model, self.weights)
        self.observer = design_observer(self.model, self.spec.control_dt, road_class,
                                        kmh_to_mps(self.speed_kmh),
                                        LVDT_NOISE_STD_M * config.sensor_noise, road_model,
                                        force_error_std_n)
        self.c_rel_vel = np.asarray(self.model.C)[_REL_VEL]
        self.damper: SemiActiveDamperParams = damper_of(self.spec)
        self.force_scale_n = float(self.spec.force_scale_n)
        self._c_initial = math.sqrt(self.damper.c_min * self.damper.c_max)  # the env's start
        self._allocate(1)

    def _allocate(self, n: int) -> None:
        self._x_prior = np.zeros((n, self.observer.Ad.shape[0]))
        self._c_pre = np.full(n, self._c_initial)
        self._u_prev = np.zeros(n)
        self.estimate = np.zeros((n, 8))
        self.force_estimate = np.zeros(n)

    def _reset_rows(self, rows: Array) -> None:
        self._x_prior[rows] = 0.0  # the env starts at static equilibrium, x = 0 (road at rest)
        self._c_pre[rows] = self._c_initial
        self._u_prev[rows] = 0.0

    def act(self, observation: Array) -> Array:
        obs = self.observer
        y = observation[:, 0]
        x_filter = self._x_prior + (y - self._x_prior @ obs.C[0])[:, None] * obs.M[:, 0]
        x = x_filter[:, :8]
        v_hat = x @ self.c_rel_vel
        self.estimate = x
        # The force at this instant, still with the previous setting (what info["force"] reports
        # for the step that just ended).
        self.force_estimate = (-self._c_pre * v_hat if self.observer_input == "implied"
                               else self._u_prev.copy())
        force = -x @ self.G[0]
        self._x_filter, self._v_hat, self._c_before = x_filter, v_hat, self._c_pre
        if self.spec.action_mode == "damping":
            # Eq (31) here, on the estimated stroke rate: the coefficient is then known exactly.
            c, _, _ = semi_active_coefficient(force, v_hat, self._c_pre, self.damper)
            self._c_pre = c
            u = -c * v_hat
            action = np.asarray(self.spec.action_map.action_for_setting(c), dtype=float)
        else:
            action = np.asarray(self.spec.action_map.force_action(force), dtype=float)
            f_des = np.clip(action, -1.0, 1.0) * self.force_scale_n  # what the env will ask for
            if self.observer_input == "implied":
                c, _, _ = semi_active_coefficient(f_des, v_hat, self._c_pre, self.damper)
                self._c_pre = c
                u = -c * v_hat
            else:
                u = f_des
        self._u_prev = u
        self._x_prior = x_filter @ obs.Ad.T + u[:, None] * obs.Bd[:, 0]
        self._action = np.clip(action, -1.0, 1.0)  # as sent (predict clips)
        self._own = (self._c_pre.copy(), self._u_prev.copy(), self._x_prior.copy())
        return action[:, None]

    def commanded(self, action: Array) -> None:
        """Re-predict the rows whose sent action differs from this controller's own (an
        end-stop guard overrode them) with the force that action implies: its coefficient
        (damping mode) or eq (31) on its force (force mode) at the estimated stroke rate. The
        latest call wins: a row sent its own action again is predicted as :meth:`act` did."""
        sent = np.clip(np.asarray(action, dtype=float)[:, 0], -1.0, 1.0)
        rows = sent != self._action
        c_own, u_own, x_own = self._own
        self._c_pre, self._u_prev, self._x_prior = c_own.copy(), u_own.copy(), x_own.copy()
        if not rows.any():
            return
        v_hat = self._v_hat[rows]
        if self.spec.action_mode == "damping":
            c = self.spec.action_map.setting_for_action(sent[rows])
            u = -c * v_hat
        else:
            f_des = sent[rows] * self.force_scale_n
            c, _, _ = semi_active_coefficient(f_des, v_hat, self._c_before[rows], self.damper)
            u = -c * v_hat if self.observer_input == "implied" else f_des
        self._c_pre[rows] = c
        self._u_prev[rows] = u
        self._x_prior[rows] = (self._x_filter[rows] @ self.observer.Ad.T
                               + u[:, None] * self.observer.Bd[:, 0])
