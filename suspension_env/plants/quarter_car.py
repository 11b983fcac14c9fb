"""2-DOF quarter car with an active actuator (Jeong et al. 2022, Jeong et al. 2022, Fig. 1, eqs
1–4).

States in the order of eq (3) (the printed ``[z_r z_u ż_r ż_u]`` is a typesetting slip for
``[z_s z_u ż_s ż_u]``: eq (23) takes the stroke as ``[1 −1 0 0] x_q``):

=======  ======  =====================================  =====
name     symbol  meaning                                unit
=======  ======  =====================================  =====
z_s      z_s     sprung mass vertical displacement      m
z_u      z_u     unsprung mass vertical displacement    m
z_s_dot  ż_s     sprung mass vertical velocity          m/s
z_u_dot  ż_u     unsprung mass vertical velocity        m/s
=======  ======  =====================================  =====

Displacements are measured upward from the static equilibrium, so gravity does not appear (eq 2).
Suspension force, eq (1): ``f = −k_s (z_s − z_u) − b_s (ż_s − ż_u) + u``; it acts upward on the
sprung mass and downward on the unsprung mass (eq 2). Hence a positive actuator force ``u`` (N)
pushes the two masses apart (extends the suspension). The tyre is a linear spring
``−k_t (z_u − z_r)`` on the unsprung mass, eq (2).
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

STATES = ("z_s", "z_u", "z_s_dot", "z_u_dot")
ACTUATOR_INPUTS = ("u",)  # actuator force between sprung and unsprung mass, + extends (N)
ROAD_INPUTS = ("z_r",)  # road displacement under the tyre (m)
INPUTS = (*ACTUATOR_INPUTS, *ROAD_INPUTS)
OUTPUTS = (
    "acc",  # sprung mass vertical acceleration z̈_s, row 3 of A_q / B_2q as in eq (23) (m/s²)
    "stroke",  # suspension stroke z_s − z_u, eq (23) second row (m); + = extension
    "tire_defl",  # tyre deflection z_u − z_r (m); dynamic tyre force = −k_t · tire_defl (N)
    "stroke_rate",  # suspension stroke rate ż_s − ż_u, eq (24) second row (m/s)
    "z_s",  # sprung mass displacement (m)
    "vel_s",  # sprung mass velocity ż_s (m/s), e.g. for skyhook
    "z_u",  # unsprung mass displacement (m); ρ_3 of eq (5) weights z_u²
    "vel_u",  # unsprung mass velocity ż_u (m/s)
)


@dataclass(frozen=True)
class QuarterCarParams:
    """Quarter-car parameters, defaults from Jeong et al. 2022 Table 1 (Demo_Lexus_NX300h of
    CarMaker).

    The quarter car carries a quarter of the full car's sprung mass (Table 1: ``m_q = m_s / 4``
    with ``m_s`` = 1950 kg) and the front-corner spring (Table 1 gives the quarter car
    ``k_s`` = 35 000 N/m, the front value of the full car).
    """

    m_q: float = 1950.0 / 4.0  # sprung mass of the quarter car m_q = m_s / 4 (kg)
    m_u: float = 62.0  # unsprung mass m_u (kg)
    k_s: float = 35_000.0  # suspension spring stiffness k_s (N/m)
    b_s: float = 3_500.0  # suspension damping coefficient b_s (N·s/m); 0 allowed (undamped)
    k_t: float = 391_961.0  # tyre stiffness k_t (N/m)

    def __post_init__(self) -> None:
        check_dataclass_fields(self, nonnegative=("b_s",))


def state_matrices(params: QuarterCarParams | None = None) -> dict[str, np.ndarray]:
    """The matrices of eq (4), ``ẋ_q = A_q x_q + B_1q z_r + B_2q u``, and the output maps.

    Returns
    -------
    dict
        ``A`` (4, 4) = A_q; ``B`` (4, 1) = B_2q (actuator force, N); ``L`` (4, 1) = B_1q (road
        displacement, m); ``C`` (len(OUTPUTS), 4), ``D_u`` and ``D_r`` (len(OUTPUTS), 1) such that
        ``y = C x + D_u u + D_r z_r`` in the order of :data:`OUTPUTS`.
    """
    p = resolve_params(params, QuarterCarParams)
    m_q, m_u, k_s, b_s, k_t = p.m_q, p.m_u, p.k_s, p.b_s, p.k_t
    # Eq (1)-(2): m_q z̈_s = f, m_u z̈_u = −f − k_t (z_u − z_r).
    A = np.array([
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [-k_s / m_q, k_s / m_q, -b_s / m_q, b_s / m_q],
        [k_s / m_u, -(k_s + k_t) / m_u, b_s / m_u, -b_s / m_u],
    ])
    B = np.array([[0.0], [0.0], [1.0 / m_q], [-1.0 / m_u]])
    L = np.array([[0.0], [0.0], [0.0], [k_t / m_u]])

    e = np.eye(4)
    rows = {
        "acc": (A[2], B[2, 0], 0.0),
        "stroke": (e[0] - e[1], 0.0, 0.0),
        "tire_defl": (e[1], 0.0, -1.0),
        "stroke_rate": (stroke_rate_row(), 0.0, 0.0),
        "z_s": (e[0], 0.0, 0.0),
        "vel_s": (e[2], 0.0, 0.0),
        "z_u": (e[1], 0.0, 0.0),
        "vel_u": (e[3], 0.0, 0.0),
    }
    C = np.vstack([rows[name][0] for name in OUTPUTS])
    D_u = np.array([[rows[name][1]] for name in OUTPUTS])
    D_r = np.array([[rows[name][2]] for name in OUTPUTS])
    return {"A": A, "B": B, "L": L, "C": C, "D_u": D_u, "D_r": D_r}


def linear_model(params: QuarterCarParams | None = None) -> control.StateSpace:
    """Continuous linear quarter-car model, eq (4).

    Parameters
    ----------
    params:
        Quarter-car parameters (default: Jeong et al. 2022 Table 1).

    Returns
    -------
    control.StateSpace
        States :data:`STATES` (eq 3), inputs ``["u", "z_r"]`` — actuator force ``u`` (N, positive
        extends the suspension: up on the sprung mass, down on the unsprung mass) and road
        displacement ``z_r`` (m) — and outputs :data:`OUTPUTS`. ``acc`` has a direct feed-through
        ``1 / m_q`` from ``u``; ``tire_defl`` one of ``−1`` from ``z_r``.
    """
    return state_space(state_matrices(params), STATES, INPUTS, OUTPUTS, "quarter_car")


def stroke_rate_row() -> np.ndarray:
    """Row vector ``[0, 0, 1, −1]`` with ``ż_s − ż_u = row · x_q`` (m/s), eq (24)–(25).

    This is the relative velocity across the suspension that a semi-active damper sees; positive
    while the suspension extends.
    """
    return np.array([0.0, 0.0, 1.0, -1.0])


def stroke_rate(x: np.ndarray) -> np.ndarray:
    """Suspension stroke rate ``ż_s − ż_u`` (m/s) of a batch of states ``x`` of shape ``(N, 4)``.

    Returns an array of shape ``(N,)`` (or a scalar array for a single state of shape ``(4,)``).
    """
    x = np.asarray(x, dtype=float)
    if x.shape[-1] != len(STATES):
        raise ValueError(f"x must have {len(STATES)} states on its last axis, got shape {x.shape}")
    return x[..., 2] - x[..., 3]


def static_tire_load(params: QuarterCarParams | None = None) -> float:
    """Static tyre load ``(m_q + m_u) g`` (N), the denominator of a dynamic tyre load ratio.

    Uses standard gravity (ISO 80000-3) since the paper's equations are about equilibrium.
    """
    p = resolve_params(params, QuarterCarParams)
    return (p.m_q + p.m_u) * STANDARD_GRAVITY_M_S2  # only for static tyre loads

