"""Agricultural tractor half-car with a cabin on the body (Ahn et al. 2023).

Four degrees of freedom — cabin heave and pitch, body heave and pitch — and eight states in the
paper's order (eqs 23–26):

====  ==========================  ==================================================  =====
name  symbol                      meaning                                             unit
====  ==========================  ==================================================  =====
x1    z_cf − z_bf                 front cabin mount deflection                        m
x2    z_cr − z_br                 rear cabin mount deflection                         m
x3    ż_cf                        front cabin corner velocity                         m/s
x4    ż_cr                        rear cabin corner velocity                          m/s
x5    z_tf − z_rf                 front tyre deflection                               m
x6    z_tr − z_rr                 rear tyre deflection                                m
x7    ż_tf                        front tyre (axle) velocity                          m/s
x8    ż_tr                        rear tyre (axle) velocity                           m/s
====  ==========================  ==================================================  =====

The road enters as *velocity* ż_r under each tyre (eq 27). Two rear mounts exist (Fig. 1): the
semi-active hydro-pneumatic mount (spring k_sr, damping force ``u`` as an input, eq 27) and the
rubber mount (spring k_rr and damper c_rr, no input, eq 28).

Printed-equation defect corrected here (docs/reproduce.md lists every paper's): the last block of
``A`` in eq (27) prints ``+R_tᵀM_b⁻¹R_tC_t``; tyre damping must enter with a minus sign, as eq (22)
has it, otherwise the body is unstable. With the sign corrected, ``C_accᵀ C_acc`` reproduces
Appendix A's ``Q3``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

import numpy as np

from suspension_env.constants import STANDARD_GRAVITY_M_S2
from suspension_env.plants.state_space import state_space
from suspension_env.validation import check_choice, check_dataclass_fields, resolve_params

if TYPE_CHECKING:
    import control

STATES = ("x1", "x2", "x3", "x4", "x5", "x6", "x7", "x8")
STATE_DESCRIPTIONS = (
    "front mount deflection z_cf - z_bf (m)",
    "rear mount deflection z_cr - z_br (m)",
    "front cabin corner velocity (m/s)",
    "rear cabin corner velocity (m/s)",
    "front tyre deflection z_tf - z_rf (m)",
    "rear tyre deflection z_tr - z_rr (m)",
    "front axle velocity (m/s)",
    "rear axle velocity (m/s)",
)
ROAD_INPUTS = ("zr_dot_front", "zr_dot_rear")
OUTPUTS = (
    "acc",  # cabin CG vertical acceleration z̈_c, eq (34) (m/s²)
    "pitch_acc",  # cabin pitch acceleration θ̈_c (rad/s²)
    "cabin_vel",  # cabin CG vertical velocity ż_c (m/s)
    "defl_front",  # x1 (m)
    "defl_rear",  # x2 (m), what the rear LVDT measures (eq 38)
    "rel_vel_rear",  # ẋ2 = ż_cr − ż_br (m/s), the rear damper's velocity (eq 30)
    "tire_defl_front",  # x5 (m)
    "tire_defl_rear",  # x6 (m)
)
RearMount = Literal["semi_active", "rubber"]


@dataclass(frozen=True)
class TractorParams:
    """Tractor half-car parameters, defaults from Ahn et al. 2023 Table 2."""

    m_c: float = 275.0  # cabin mass (kg)
    I_c: float = 91.4  # cabin pitch moment of inertia (kg·m²)
    m_b: float = 2526.5  # body mass (kg)
    I_b: float = 1679.0  # body pitch moment of inertia (kg·m²)
    k_tf: float = 570_690.0  # front tyre stiffness (N/m)
    c_tf: float = 4394.0  # front tyre damping (N·s/m)
    L_tf: float = 1.508  # front axle to body CG (m)
    k_tr: float = 483_790.0  # rear tyre stiffness (N/m)
    c_tr: float = 2951.0  # rear tyre damping (N·s/m)
    L_tr: float = 1.244  # rear axle to body CG (m)
    k_sf: float = 1_132_550.0  # front rubber mount stiffness (N/m)
    c_sf: float = 2208.0  # front rubber mount damping (N·s/m)
    L_cf: float = 0.799  # front mount to cabin CG (m)
    L_bf: float = 0.041  # front mount to body CG (m)
    k_rr: float = 618_599.0  # rear rubber mount stiffness (N/m)
    c_rr: float = 1278.0  # rear rubber mount damping (N·s/m)
    L_cr: float = 0.667  # rear mount to cabin CG (m)
    L_br: float = 1.425  # rear mount to body CG (m)
    k_sr: float = 5608.0  # rear semi-active (hydro-pneumatic) mount stiffness (N/m)

    def __post_init__(self) -> None:
        check_dataclass_fields(self)

    @property
    def wheelbase(self) -> float:
        """L_wb = L_tf + L_tr (m): the rear tyre meets the front track L_wb / v later (eq 33)."""
        return self.L_tf + self.L_tr


def static_tire_loads(params: TractorParams | None = None) -> np.ndarray:
    """Static front and rear tyre loads (N) under cabin and body weight (moments about the axles).

    The cabin CG lies ``L_bf − L_cf`` (= ``L_cr − L_br``, −0.758 m with Table 2) ahead of the body
    CG; the papers omit gravity, so this is only the reference of the dynamic tyre load ratio.
    """
    p = resolve_params(params, TractorParams)
    x_cabin = p.L_bf - p.L_cf  # m, forward of the body CG
    front = (p.m_b * p.L_tr + p.m_c * (p.L_tr + x_cabin)) / p.wheelbase
    return np.array([front, p.m_b + p.m_c - front]) * STANDARD_GRAVITY_M_S2


def state_matrices(
    params: TractorParams | None = None, rear_mount: RearMount = "semi_active"
) -> dict[str, np.ndarray]:
    """Continuous-time matrices of eqs (13)–(28), tyre-damping sign corrected.

    Returns
    -------
    dict
        ``A`` (8, 8) — eq (27) or, for ``"rubber"``, ``A_rub`` of eq (28); ``B`` (8, 1) — a force
        ``u`` (N) at the rear mount, upward on the cabin and downward on the body (the
        semi-active damping force; for the rubber mount, any extra force such as an end-stop);
        ``L`` (8, 2) — the front/rear road velocities (m/s); ``C`` (len(OUTPUTS), 8), ``D_u``
        (len(OUTPUTS), 1) and ``D_r`` (len(OUTPUTS), 2) with ``y = C x + D_u u + D_r ż_r`` in the
        order of :data:`OUTPUTS`.
    """
    p = resolve_params(params, TractorParams)
    check_choice("rear_mount", rear_mount, ("semi_active", "rubber"))
    M_c = np.diag([p.m_c, p.I_c])
    M_b = np.diag([p.m_b, p.I_b])
    R_c = np.array([[1.0, 1.0], [-p.L_cf, p.L_cr]])
    R_b = np.array([[1.0, 1.0], [-p.L_bf, p.L_br]])
    R_t = np.array([[1.0, 1.0], [-p.L_tf, p.L_tr]])
    K_t = np.diag([p.k_tf, p.k_tr])
    C_t = np.diag([p.c_tf, p.c_tr])
    if rear_mount == "semi_active":
        K_s = np.diag([p.k_sf, p.k_sr])
        C_s = np.diag([p.c_sf, 0.0])  # C_sf: the rear damping force is the input u
    else:
        K_s = np.diag([p.k_sf, p.k_rr])  # K_rub, eq (28)
        C_s = np.diag([p.c_sf, p.c_rr])  # C_rub, eq (28)

    Mc_inv, Mb_inv = np.linalg.inv(M_c), np.linalg.inv(M_b)
    T_bt = R_b.T @ np.linalg.inv(R_t.T)  # Ż_b = R_bᵀ (R_tᵀ)⁻¹ Ż_t, eq (20)
    cab = Mc_inv @ R_c  # generalised cabin acceleration per mount force
    body_mount = Mb_inv @ R_b  # body acceleration per mount force
    body_tyre = Mb_inv @ R_t  # body acceleration per tyre force

    # Generalised cabin acceleration Ẍ_c = cab @ (mount forces); mount forces from the states.
    mount_force_x = np.hstack([-K_s, -C_s, np.zeros((2, 2)), C_s @ T_bt])
    cabin_acc_x = cab @ mount_force_x  # rows: z̈_c, θ̈_c (eq 35 is the first row)
    body_acc_x = -body_mount @ mount_force_x
    body_acc_x[:, 4:6] -= body_tyre @ K_t
    body_acc_x[:, 6:8] -= body_tyre @ C_t  # corrected sign (eq 22), printed "+" in eq (27)

    I2, Z2 = np.eye(2), np.zeros((2, 2))
    A = np.vstack([
        np.hstack([Z2, I2, Z2, -T_bt]),  # eq (23)
        R_c.T @ cabin_acc_x,  # eq (24)
        np.hstack([Z2, Z2, Z2, I2]),  # eq (25)
        R_t.T @ body_acc_x,  # eq (26)
    ])
    F_s = np.array([[0.0], [1.0]])  # the input acts at the rear mount only
    B = np.vstack([np.zeros((2, 1)), R_c.T @ cab @ F_s, np.zeros((2, 1)),
                   -R_t.T @ body_mount @ F_s])
    L = np.vstack([Z2, Z2, -I2, R_t.T @ body_tyre @ C_t])

    cabin_vel = np.hstack([Z2, np.linalg.inv(R_c.T), Z2, Z2])  # X_c = (R_cᵀ)⁻¹ Z_c, eq (15)
    rel_vel_rear = A[1:2, :]  # ẋ2
    e = np.eye(8)
    C = np.vstack([cabin_acc_x, cabin_vel[:1], e[[0, 1]], rel_vel_rear, e[[4, 5]]])
    D_u = np.vstack([cab @ F_s, np.zeros((6, 1))])  # eq (36): D_acc = M_c⁻¹ R_c
    return {"A": A, "B": B, "L": L, "C": C, "D_u": D_u, "D_r": np.zeros((len(OUTPUTS), 2))}


def linear_model(
    params: TractorParams | None = None, rear_mount: RearMount = "semi_active"
) -> control.StateSpace:
    """Continuous linear model of the tractor half-car.

    Parameters
    ----------
    params:
        Tractor parameters (default: Ahn et al. 2023 Table 2).
    rear_mount:
        ``"semi_active"`` — eq (27): inputs ``["u", "zr_dot_front", "zr_dot_rear"]``, ``u`` the rear
        mount damping force f_s (N, acting upward on the cabin, downward on the body, eq 13–14);
        ``"rubber"`` — eq (28): inputs ``["zr_dot_front", "zr_dot_rear"]`` only.

    Returns
    -------
    control.StateSpace
        States ``x1 … x8`` (module docstring), outputs :data:`OUTPUTS`; ``acc`` is eq (34).
    """
    m = state_matrices(params, rear_mount)
    inputs = ["u", *ROAD_INPUTS] if rear_mount == "semi_active" else list(ROAD_INPUTS)
    if rear_mount != "semi_active":  # no force input: the rubber mount is inside A
        m = {**m, "B": m["B"][:, :0], "D_u": m["D_u"][:, :0]}
    return state_space(m, STATES, inputs, OUTPUTS, f"tractor_{rear_mount}")
