"""7-DOF full car with four active actuators (Jeong et al. 2022, Jeong et al. 2022, Fig. 2–3, eqs
8–17).

Corners are numbered as in the paper (Fig. 2): 1 = front left (``fl``), 2 = front right (``fr``),
3 = rear left (``rl``), 4 = rear right (``rr``). Every per-corner signal below is in that order.

State vector, eq (16): ``x_f = [q; q̇]`` with ``q = [z_c, φ, θ, z_u1, z_u2, z_u3, z_u4]`` (eq 14):

===========  =========  ========================================================  =====
name         symbol     meaning                                                   unit
===========  =========  ========================================================  =====
z_c          z_c        body (sprung mass) heave at the centre of gravity         m
phi          φ          roll angle, positive = left side up (eq 12)               rad
theta        θ          pitch angle, positive = rear up / nose down (eq 12)       rad
z_u_fl …     z_ui       unsprung mass displacement at corner i                    m
z_c_dot      ż_c        heave velocity                                            m/s
phi_dot      φ̇          roll rate                                                 rad/s
theta_dot    θ̇          pitch rate                                                rad/s
z_u_fl_dot … ż_ui       unsprung mass velocity at corner i                        m/s
===========  =========  ========================================================  =====

These sign conventions match ISO 8855 axes (x forward, y left, z up). Displacements are measured
from the static equilibrium (no gravity in eq 9–10).

Model, with ``z_s = Gᵀ p`` the body displacement above each wheel (eq 13) and ``p = [z_c, φ, θ]``:

- suspension force at corner i, eq (8): ``f_i = −k_si (z_si − z_ui) − b_si (ż_si − ż_ui) + u_i``
  (up on the body, down on the wheel; a positive ``u_i`` extends the suspension);
- body, eq (9)/(11): ``diag(m_s, I_x, I_y) p̈ = G f``;
- wheels, eq (10) corrected: ``m_ui z̈_ui = −f_i − k_ti (z_ui − z_ri)``.

Misprints in the paper corrected here (docs/reproduce.md lists every paper's):

- eq (10) prints ``+k_ti (z_ui − z_ri)``: a tyre with that sign pushes the wheel away from the
  road and the model is unstable; eq (2) of the quarter car has the correct ``−k_t (z_u − z_r)``.
- eq (13) prints rows 3–4 of ``Gᵀ`` both as ``[1, −t_r, l_r]``; the rear-left row is
  ``[1, t_r, l_r]``. Only with ``Gᵀ`` the transpose of the ``G`` of eq (11) do the forces of eq (9)
  do the virtual work ``fᵀ δz_s = (G f)ᵀ δp`` (a conservative, symmetric stiffness matrix); the
  paper itself states that the two matrices are transposes.
- eq (12) writes ``t_f`` for the rear corners 3–4; the rear half-track is ``t_r`` (Table 1 gives
  t_f = t_r = 0.785 m, so the slip has no numerical effect with the published parameters).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from suspension_env.constants import STANDARD_GRAVITY_M_S2
from suspension_env.plants.state_space import state_space
from suspension_env.validation import check_dataclass_fields, resolve_params

if TYPE_CHECKING:
    import control

CORNERS = ("fl", "fr", "rl", "rr")  # paper's corner numbers 1, 2, 3, 4 (Fig. 2)
_Q = ("z_c", "phi", "theta", *(f"z_u_{c}" for c in CORNERS))
STATES = (*_Q, *(f"{name}_dot" for name in _Q))
ACTUATOR_INPUTS = tuple(f"u_{c}" for c in CORNERS)  # actuator force u_i, + extends (N)
ROAD_INPUTS = tuple(f"z_r_{c}" for c in CORNERS)  # road displacement z_ri under tyre i (m)
INPUTS = (*ACTUATOR_INPUTS, *ROAD_INPUTS)
OUTPUTS = (
    "acc",  # body heave acceleration at the CG z̈_c (m/s²)
    "roll",  # φ (rad)
    "pitch",  # θ (rad)
    "roll_rate",  # φ̇ (rad/s), an IMU signal (eq 49)
    "pitch_rate",  # θ̇ (rad/s), an IMU signal (eq 49)
    "roll_acc",  # φ̈ (rad/s²), ρ_5 of eq (18)
    "pitch_acc",  # θ̈ (rad/s²), ρ_6 of eq (18)
    "heave",  # z_c (m)
    "heave_vel",  # ż_c (m/s)
    *(f"stroke_{c}" for c in CORNERS),  # z_si − z_ui (m), eq (38); + = extension
    *(f"stroke_rate_{c}" for c in CORNERS),  # ż_si − ż_ui (m/s), eq (38)
    *(f"tire_defl_{c}" for c in CORNERS),  # z_ui − z_ri (m); dynamic tyre force −k_ti · defl
    *(f"acc_{c}" for c in CORNERS),  # body vertical acceleration above wheel i z̈_si (m/s²), eq (20)
)


@dataclass(frozen=True)
class FullCarParams:
    """Full-car parameters, defaults from Jeong et al. 2022 Table 1 (Demo_Lexus_NX300h of CarMaker).

    Per-corner fields carry the paper's corner number: 1 = front left, 2 = front right,
    3 = rear left, 4 = rear right. The centre of gravity lies on the vehicle's centre line (eq 12
    places the left and right wheels at ±t_f, ±t_r).
    """

    m_s: float = 1950.0  # sprung (body) mass m_s (kg)
    I_x: float = 703.7  # roll moment of inertia of the sprung mass I_x (kg·m²)
    I_y: float = 2358.0  # pitch moment of inertia of the sprung mass I_y (kg·m²)
    l_f: float = 1.172  # CG to front axle l_f (m)
    l_r: float = 1.488  # CG to rear axle l_r (m)
    t_f: float = 0.785  # front half-track t_f (m)
    t_r: float = 0.785  # rear half-track t_r (m)
    m_u1: float = 62.0  # unsprung mass, front left (kg)
    m_u2: float = 62.0  # unsprung mass, front right (kg)
    m_u3: float = 62.0  # unsprung mass, rear left (kg)
    m_u4: float = 62.0  # unsprung mass, rear right (kg)
    k_s1: float = 35_000.0  # suspension spring, front left (N/m)
    k_s2: float = 35_000.0  # suspension spring, front right (N/m)
    k_s3: float = 45_000.0  # suspension spring, rear left (N/m)
    k_s4: float = 45_000.0  # suspension spring, rear right (N/m)
    b_s1: float = 3_500.0  # suspension damping, front left (N·s/m); 0 allowed
    b_s2: float = 3_500.0  # suspension damping, front right (N·s/m); 0 allowed
    b_s3: float = 3_500.0  # suspension damping, rear left (N·s/m); 0 allowed
    b_s4: float = 3_500.0  # suspension damping, rear right (N·s/m); 0 allowed
    k_t1: float = 391_961.0  # tyre stiffness, front left (N/m)
    k_t2: float = 391_961.0  # tyre stiffness, front right (N/m)
    k_t3: float = 391_961.0  # tyre stiffness, rear left (N/m)
    k_t4: float = 391_961.0  # tyre stiffness, rear right (N/m)

    def __post_init__(self) -> None:
        check_dataclass_fields(self, nonnegative=("b_s1", "b_s2", "b_s3", "b_s4"))

    @property
    def wheelbase(self) -> float:
        """Wheelbase ``l_f + l_r`` (m): rear wheels meet the front road ``l / v`` seconds later."""
        return self.l_f + self.l_r

    @property
    def m_u(self) -> np.ndarray:
        """Unsprung masses per corner ``[m_u1 … m_u4]`` (kg)."""
        return np.array([self.m_u1, self.m_u2, self.m_u3, self.m_u4])

    @property
    def k_s(self) -> np.ndarray:
        """Suspension spring stiffnesses per corner ``[k_s1 … k_s4]`` (N/m)."""
        return np.array([self.k_s1, self.k_s2, self.k_s3, self.k_s4])

    @property
    def b_s(self) -> np.ndarray:
        """Suspension damping coefficients per corner ``[b_s1 … b_s4]`` (N·s/m)."""
        return np.array([self.b_s1, self.b_s2, self.b_s3, self.b_s4])

    @property
    def k_t(self) -> np.ndarray:
        """Tyre stiffnesses per corner ``[k_t1 … k_t4]`` (N/m)."""
        return np.array([self.k_t1, self.k_t2, self.k_t3, self.k_t4])


def corner_geometry(params: FullCarParams | None = None) -> np.ndarray:
    """``Gᵀ`` of eq (13), shape (4, 3): body ``[z_c (m), φ (rad), θ (rad)]`` → ``z_s`` (m).

    Rows are the corners fl, fr, rl, rr: ``[1, t_f, −l_f]``, ``[1, −t_f, −l_f]``,
    ``[1, t_r, l_r]``, ``[1, −t_r, l_r]`` (rear-left row corrected, see the module docstring).
    Its transpose ``G`` maps the four suspension forces to ``[force, roll moment, pitch moment]``
    on the body (eq 11).
    """
    p = resolve_params(params, FullCarParams)
    return np.array([
        [1.0, p.t_f, -p.l_f],
        [1.0, -p.t_f, -p.l_f],
        [1.0, p.t_r, p.l_r],
        [1.0, -p.t_r, p.l_r],
    ])


def state_matrices(params: FullCarParams | None = None) -> dict[str, np.ndarray]:
    """The matrices of eq (17), ``ẋ_f = A_f x_f + B_1f w_f + B_2f u_f``, and the output maps.

    Returns
    -------
    dict
        ``A`` (14, 14) = A_f; ``B`` (14, 4) = B_2f (actuator forces, N); ``L`` (14, 4) = B_1f
        (road displacements, m); ``C`` (len(OUTPUTS), 14), ``D_u`` and ``D_r`` (len(OUTPUTS), 4)
        with ``y = C x + D_u u + D_r z_r`` in the order of :data:`OUTPUTS`; ``M``, ``K``, ``C_damp``
        (7, 7) the mass, stiffness and damping matrices of ``M q̈ + C_damp q̇ + K q = …``.
    """
    p = resolve_params(params, FullCarParams)
    Gt = corner_geometry(p)
    G = Gt.T
    K_s, B_s, K_t = np.diag(p.k_s), np.diag(p.b_s), np.diag(p.k_t)
    I4 = np.eye(4)

    # Suspension force f = −K_s (Gᵀ p − z_u) − B_s (Gᵀ ṗ − ż_u) + u, eq (8); body: M_b p̈ = G f
    # (eq 11); wheels: M_u z̈_u = −f − K_t (z_u − z_r), eq (10) with the corrected tyre sign.
    M = np.diag([p.m_s, p.I_x, p.I_y, *p.m_u])
    K = np.block([[G @ K_s @ Gt, -G @ K_s], [-K_s @ Gt, K_s + K_t]])
    C_damp = np.block([[G @ B_s @ Gt, -G @ B_s], [-B_s @ Gt, B_s]])
    F_u = np.vstack([G, -I4])  # generalised forces of the actuators
    F_r = np.vstack([np.zeros((3, 4)), K_t])  # generalised forces of the road through the tyres

    M_inv = np.diag(1.0 / np.diag(M))
    A = np.block([[np.zeros((7, 7)), np.eye(7)], [-M_inv @ K, -M_inv @ C_damp]])
    B = np.vstack([np.zeros((7, 4)), M_inv @ F_u])
    L = np.vstack([np.zeros((7, 4)), M_inv @ F_r])

    # Output rows as (C row, D_u row, D_r row); p̈ = A[7:10] x + B[7:10] u, z̈_s = Gᵀ p̈.
    e, zero = np.eye(14), np.zeros(4)
    body_acc_x, body_acc_u = A[7:10], B[7:10]
    corner_acc_x, corner_acc_u = Gt @ body_acc_x, Gt @ body_acc_u
    stroke, stroke_rate = stroke_matrix(p), stroke_rate_matrix(p)
    rows = {
        "acc": (body_acc_x[0], body_acc_u[0], zero),
        "roll": (e[1], zero, zero),
        "pitch": (e[2], zero, zero),
        "roll_rate": (e[8], zero, zero),
        "pitch_rate": (e[9], zero, zero),
        "roll_acc": (body_acc_x[1], body_acc_u[1], zero),
        "pitch_acc": (body_acc_x[2], body_acc_u[2], zero),
        "heave": (e[0], zero, zero),
        "heave_vel": (e[7], zero, zero),
    }
    for i, c in enumerate(CORNERS):
        rows[f"stroke_{c}"] = (stroke[i], zero, zero)
        rows[f"stroke_rate_{c}"] = (stroke_rate[i], zero, zero)
        rows[f"tire_defl_{c}"] = (e[3 + i], zero, -I4[i])
        rows[f"acc_{c}"] = (corner_acc_x[i], corner_acc_u[i], zero)
    C = np.vstack([rows[name][0] for name in OUTPUTS])
    D_u = np.vstack([rows[name][1] for name in OUTPUTS])
    D_r = np.vstack([rows[name][2] for name in OUTPUTS])
    return {"A": A, "B": B, "L": L, "C": C, "D_u": D_u, "D_r": D_r, "M": M, "K": K,
            "C_damp": C_damp}


def linear_model(params: FullCarParams | None = None) -> control.StateSpace:
    """Continuous linear 7-DOF full-car model, eq (17) with the corrections of the module docstring.

    Parameters
    ----------
    params:
        Full-car parameters (default: Jeong et al. 2022 Table 1).

    Returns
    -------
    control.StateSpace
        14 states :data:`STATES` (eq 16); 8 inputs ``u_fl, u_fr, u_rl, u_rr`` (actuator forces, N,
        positive extends the suspension) then ``z_r_fl, z_r_fr, z_r_rl, z_r_rr`` (road
        displacements, m); outputs :data:`OUTPUTS`.
    """
    return state_space(state_matrices(params), STATES, INPUTS, OUTPUTS, "full_car")


def stroke_matrix(params: FullCarParams | None = None) -> np.ndarray:
    """``[Gᵀ, −I, 0, 0]`` of eq (38), shape (4, 14): state → strokes ``z_s − z_u`` (m)."""
    Gt = corner_geometry(params)
    return np.hstack([Gt, -np.eye(4), np.zeros((4, 7))])


def stroke_rate_matrix(params: FullCarParams | None = None) -> np.ndarray:
    """``[0, 0, Gᵀ, −I]`` of eq (38), shape (4, 14): state → stroke rates ``ż_s − ż_u`` (m/s).

    The relative velocities across the four suspensions, which semi-active dampers need.
    """
    Gt = corner_geometry(params)
    return np.hstack([np.zeros((4, 7)), Gt, -np.eye(4)])


def stroke_rates(x: np.ndarray, params: FullCarParams | None = None) -> np.ndarray:
    """Stroke rates ``ż_s − ż_u`` (m/s), fl, fr, rl, rr, of states ``x`` (N, 14) → (N, 4)."""
    x = np.asarray(x, dtype=float)
    if x.shape[-1] != len(STATES):
        raise ValueError(f"x must have {len(STATES)} states on its last axis, got shape {x.shape}")
    return x @ stroke_rate_matrix(params).T


def static_tire_loads(params: FullCarParams | None = None) -> np.ndarray:
    """Static tyre load per corner (N), fl, fr, rl, rr: the denominator of a dynamic load ratio.

    The body weight splits between the axles by the lever rule (front ``l_r / (l_f + l_r)``) and
    equally between left and right (CG on the centre line); each wheel adds its own weight.
    Uses standard gravity (ISO 80000-3); the paper's equations are about equilibrium.
    """
    p = resolve_params(params, FullCarParams)
    front, rear = p.m_s * p.l_r / p.wheelbase / 2.0, p.m_s * p.l_f / p.wheelbase / 2.0
    return (np.array([front, front, rear, rear]) + p.m_u) * STANDARD_GRAVITY_M_S2

