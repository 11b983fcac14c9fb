"""Nonlinear Macpherson strut quarter-car with a rotating control arm (Sohn et al. 2004).

Two degrees of freedom (eqs (1)–(2) of Sohn et al. 2004, parameters of its Table 1):

* ``z_s`` — vertical displacement of the sprung mass from static equilibrium [m], up positive;
* ``theta`` — rotation of the control arm (and of the unsprung mass at its tip) about the body
  pivot O, from static equilibrium [rad]. The arm's angle to the horizontal is ``theta - theta0``
  and ``theta`` grows when the wheel rises relative to the body (bump, strut compression).

State ``x = [z_s, z_s_dot, theta, theta_dot]`` (SI units: m, m/s, rad, rad/s). Inputs: the damper
force ``f_s`` [N] along the strut, **positive when it pushes body and arm apart** (upward on the
body), and the road displacement ``z_r`` [m] under the tyre, up positive.

Sign convention (shared with the other plants and :mod:`suspension_env.devices`): the stroke and
the strut velocity are **positive in extension** (body moving away from the arm), the force is
positive pushing apart, so a passive damper gives ``f_s = -c_p * strut_velocity`` and a
semi-active device satisfies ``f_s * strut_velocity <= 0``. Bump (``theta_dot > 0``) shortens the
strut, i.e. gives a negative strut velocity.

Geometry (Fig. 1 and the definitions under eq (2)). O is the arm pivot on the body, A the strut
top mount on the body with ``|OA| = l_A`` at angle ``alpha`` to the horizontal, B the strut's lower
mount on the arm with ``|OB| = l_B``, the wheel at the arm tip with ``|OC| = l_C``. The angle AOB
is ``alpha' - theta`` with ``alpha' = alpha + theta0``, so by the law of cosines the strut length
is ``L(theta) = sqrt(a_l - b_l cos(alpha' - theta))`` with ``a_l = l_A² + l_B²``,
``b_l = 2 l_A l_B``.
The stroke is the strut extension from static ``s = L(theta) - L(0)`` and the strut velocity its
rate ``L̇ = dL/dtheta * theta_dot = -l_A l_B sin(alpha' - theta) / L(theta) * theta_dot`` (both
positive in extension). The paper works with the compression ``Δl = L(0) - L(theta) = -s``, so its
passive damper ``f_s = c_p Δl̇`` is ``f_s = -c_p L̇`` here, and its ``H = [0 0 0 614]`` (below
eq (21)) corresponds to ``f_s = -c_p (∂L̇/∂theta_dot) theta_dot`` with ``∂L̇/∂theta_dot < 0``.

Corrections to the printed equations (docs/reproduce.md lists every paper's), all verified
numerically by ``tests/test_macpherson.py``:

* Gravity is absent from eqs (1)–(2): the coil spring's free length is taken equal to the static
  strut length ``L(0)`` and the tyre deflection is measured from static, so ``x = 0`` is the static
  equilibrium. The printed ``x_e = (0, 0, theta0, 0)`` is a misprint: the published ``B1``, ``B2``,
  ``a21``, ``a41`` of eq (3) are reproduced only with every coupling term at ``cos(-theta0)``,
  i.e. at ``theta = 0``.
* The tyre term of eq (1) reads ``sin(theta - theta0) - sin(-theta0)`` as in eq (2) (the printed
  ``- sin(theta0)`` would preload the tyre at ``theta = 0``).
* The spring term of eq (2) is the derivative of ``½ k_s (L - L(0))² = ½ k_s s²``:
  ``-½ k_s sin(alpha' - theta) {b_l - d_l / sqrt(c_l - d_l cos(alpha' - theta))}``. The printed
  ``+`` before ``d_l`` would put a constant torque ``-k_s b_l sin(alpha')`` on the arm at rest, with
  no equilibrium near ``theta = 0``.
* The damper force enters the theta equation as the printed ``-l_B f_s`` (lever arm ``l_B``, not
  the strut's geometric lever arm ``-dL/dtheta``); this is what the published ``B1`` encodes.

The printed ``a23``, ``a43`` and transfer function (21) are not reproduced by eqs (1)–(2) with
Table 1; :func:`linear_model` derives the linearisation from the nonlinear plant and
:func:`published_linear_model` keeps the paper's numbers for a side-by-side record.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

from suspension_env.validation import check_dataclass_fields, check_finite, resolve_params

if TYPE_CHECKING:
    import control

Array = np.ndarray

STATE_NAMES: tuple[str, ...] = ("z_s", "z_s_dot", "theta", "theta_dot")
INPUT_NAMES: tuple[str, ...] = ("u", "z_r")
OUTPUT_NAMES: tuple[str, ...] = ("acc", "stroke", "strut_vel", "tire_defl")

# Sohn et al. 2004, eqs (3)–(4): the paper's printed numbers, kept verbatim for the side-by-side
# record.
PUBLISHED_A_M = np.array(
    [
        [0.0, 1.0, 0.0, 0.0],
        [-0.49437, 0.0, 21.177, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [-13796.0, 0.0, -5105.4, 0.0],
    ]
)
PUBLISHED_B1 = np.array([0.0, 0.002, 0.0, -0.074])
PUBLISHED_B2 = np.array([0.0, 0.494, 0.0, 13796.0])
PUBLISHED_D1 = 0.002
PUBLISHED_D2 = 0.494
# Below eq (21): f_s = c_p Δl̇ ≈ H x with c_p = 2000 N·s/m and the paper's compression rate
# Δl̇ = -L̇ = -strut_vel, i.e. H = -c_p ∂(strut_vel)/∂x and ∂(strut_vel)/∂θ̇ ≈ -0.307 m/rad.
PUBLISHED_H = np.array([0.0, 0.0, 0.0, 614.0])
# Eq (21): printed G_rs(s) = z̈_s(s) / z_r(s) of the loop closed with H (descending powers of s).
PUBLISHED_G_RS_NUM = np.array([0.5, 17212.4, 317325.0, -11.5, -212.6])
PUBLISHED_G_RS_DEN = np.array([1.0, 45.7, 509765.0, 17212.4, 317359.0])


@dataclass(frozen=True)
class MacphersonParams:
    """Physical parameters of the Macpherson quarter-car; defaults are Table 1 of Sohn et al. 2004.

    Raises
    ------
    ValueError
        If a mass, stiffness or length is not finite and > 0, ``c_passive < 0``, ``alpha`` is not in
        (0, π), ``theta0`` is not in (-π/2, π/2), or ``alpha + theta0`` is not in (0, π) (a
        degenerate strut that cannot be compressed by the arm).
    """

    m_s: float = 453.0  # kg, sprung mass (Table 1)
    m_u: float = 36.0  # kg, unsprung mass, a point mass at the arm tip (Table 1)
    k_s: float = 17658.0  # N/m, coil spring along the strut (Table 1)
    k_t: float = 183887.0  # N/m, tyre vertical stiffness (Table 1)
    l_A: float = 0.66  # m, |OA|: arm pivot O to strut top mount A (Table 1)
    l_B: float = 0.34  # m, |OB|: arm pivot O to strut lower mount B (Table 1)
    l_C: float = 0.37  # m, control arm length |OC| to the wheel (Table 1)
    alpha: float = math.radians(74.0)  # rad, angle of OA (Table 1: 74°)
    theta0: float = math.radians(-2.0)  # rad, initial angle of the control arm (Table 1: -2°)
    c_passive: float = 2000.0  # N·s/m, passive reference damper c_p (Section 6, Fig. 8)

    def __post_init__(self) -> None:
        check_dataclass_fields(self, nonnegative=("c_passive",), any_sign=("theta0",))
        cls = type(self).__name__
        if not 0.0 < self.alpha < math.pi:
            raise ValueError(f"{cls}.alpha must lie in (0, {math.pi}), got {self.alpha!r}")
        if not -math.pi / 2 < self.theta0 < math.pi / 2:
            raise ValueError(
                f"{cls}.theta0 must lie in ({-math.pi / 2}, {math.pi / 2}), got {self.theta0!r}"
            )
        alpha_prime = self.alpha + self.theta0
        if not 0.0 < alpha_prime < math.pi:
            raise ValueError(
                f"{cls}.alpha + {cls}.theta0 must lie in (0, {math.pi}), got {alpha_prime!r}"
            )

    @property
    def alpha_prime(self) -> float:
        """Static angle AOB ``alpha' = alpha + theta0`` [rad] (definitions under eq (2))."""
        return self.alpha + self.theta0



# ----------------------------------------------------------------------------- the kernel


class _Strut:
    """Eqs (1)–(2) for one parameter set: the single implementation of the plant's physics.

    The products of the parameters are computed once, and the methods do not validate their
    arguments (float arrays; ``x`` has shape (N, 4)): the public functions
    below validate and then call them, :func:`make_dynamics` and :func:`make_kinematics` call them
    directly on the hot path of the RK4 integration. Every expression is evaluated elementwise,
    so a row's result never depends on the batch size.
    """

    def __init__(self, p: MacphersonParams) -> None:
        self.p = p
        self.a_l = p.l_A**2 + p.l_B**2
        self.b_l = 2.0 * p.l_A * p.l_B
        self.l_ab = p.l_A * p.l_B
        self.alpha_prime = p.alpha_prime
        self.length_0 = self.length(self.alpha_prime - np.asarray(0.0))  # static length L(0)
        self.sin_neg_theta0 = math.sin(-p.theta0)
        self.m_u_l_C = p.m_u * p.l_C
        self.m11 = p.m_s + p.m_u
        self.m22 = p.m_u * p.l_C**2
        self.m11_m22 = self.m11 * self.m22

    def length(self, psi: Array) -> Array:
        """``L = sqrt(a_l - b_l cos psi)`` at the angle AOB ``psi = alpha' - theta``."""
        return np.sqrt(self.a_l - self.b_l * np.cos(psi))

    def lever_arm(self, psi: Array, length: Array) -> Array:
        """``-dL/dtheta = l_A l_B sin psi / L`` at ``psi = alpha' - theta``, ``L = L(theta)``."""
        return self.l_ab * np.sin(psi) / length

    def kinematics(self, theta: Array, theta_dot: Array) -> tuple[Array, Array]:
        """Strut extension ``s = L - L(0)`` and its rate ``L̇ = -(-dL/dtheta) theta_dot``."""
        psi = self.alpha_prime - theta
        length = self.length(psi)
        return length - self.length_0, -(self.lever_arm(psi, length) * theta_dot)

    def tire_deflection(self, z_s: Array, sin_phi: Array, road: Array) -> Array:
        """``z_s + l_C (sin φ - sin(-theta0)) - z_r`` with ``sin_phi = sin(theta - theta0)``."""
        return z_s + self.p.l_C * (sin_phi - self.sin_neg_theta0) - road

    def derivative(self, x: Array, f_s: Array, road: Array) -> Array:
        """``[z_s_dot, z_s_ddot, theta_dot, theta_ddot]``, see :func:`dynamics`."""
        p = self.p
        theta, theta_dot = x[:, 2], x[:, 3]
        phi = theta - p.theta0
        cos_phi, sin_phi = np.cos(phi), np.sin(phi)
        tyre_force = p.k_t * self.tire_deflection(x[:, 0], sin_phi, road)
        # Spring torque k_s s dL/dθ = (-k_s s)(-dL/dθ): the derivative of ½ k_s s² (eq (2),
        # corrected sign).
        psi = self.alpha_prime - theta
        length = self.length(psi)
        spring_force = -(p.k_s * (length - self.length_0))
        spring_torque = spring_force * self.lever_arm(psi, length)
        q_z = self.m_u_l_C * sin_phi * theta_dot**2 - tyre_force
        q_theta = -p.l_C * cos_phi * tyre_force - spring_torque - p.l_B * f_s
        m12 = self.m_u_l_C * cos_phi
        det = self.m11_m22 - m12**2  # = m_u l_C² (m_s + m_u sin²φ) > 0
        xdot = np.empty_like(x)
        xdot[:, 0] = x[:, 1]
        xdot[:, 1] = (self.m22 * q_z - m12 * q_theta) / det
        xdot[:, 2] = theta_dot
        xdot[:, 3] = (self.m11 * q_theta - m12 * q_z) / det
        return xdot


def _strut(params: MacphersonParams | None) -> _Strut:
    return _Strut(resolve_params(params, MacphersonParams))


# ------------------------------------------------------------- the same physics, compiled
#: The derived constants of :class:`_Strut` the compiled functions read, in this order.
KERNEL_CONSTANTS = ("a_l", "b_l", "l_ab", "alpha_prime", "length_0", "sin_neg_theta0",
                    "m_u_l_C", "m11", "m22", "m11_m22", "theta0", "k_t", "k_s", "l_C", "l_B")


def kernel_constants(params: MacphersonParams) -> Array:
    """:data:`KERNEL_CONSTANTS` of ``params`` (what :func:`derivative_row` and friends read)."""
    s = _strut(params)
    values = {**{name: getattr(s, name, None) for name in KERNEL_CONSTANTS},
              "length_0": float(s.length_0), "theta0": s.p.theta0, "k_t": s.p.k_t,
              "k_s": s.p.k_s, "l_C": s.p.l_C, "l_B": s.p.l_B}
    return np.array([values[name] for name in KERNEL_CONSTANTS], dtype=float)


@njit(cache=True, inline="always")
def derivative_row(c: Array, x: Array, f_s: float, road: float, out: Array) -> None:
    """:meth:`_Strut.derivative` for one state ``x`` (4,) into ``out``; ``c`` from
    :func:`kernel_constants` (the envs' compiled step; equal to the NumPy form to round-off)."""
    theta, theta_dot = x[2], x[3]
    phi = theta - c[10]
    cos_phi, sin_phi = math.cos(phi), math.sin(phi)
    tyre_force = c[11] * (x[0] + c[13] * (sin_phi - c[5]) - road)
    psi = c[3] - theta
    length = math.sqrt(c[0] - c[1] * math.cos(psi))
    spring_torque = -(c[12] * (length - c[4])) * (c[2] * math.sin(psi) / length)
    q_z = c[6] * sin_phi * theta_dot * theta_dot - tyre_force
    q_theta = -c[13] * cos_phi * tyre_force - spring_torque - c[14] * f_s
    m12 = c[6] * cos_phi
    det = c[9] - m12 * m12
    out[0] = x[1]
    out[1] = (c[8] * q_z - m12 * q_theta) / det
    out[2] = theta_dot
    out[3] = (c[7] * q_theta - m12 * q_z) / det


@njit(cache=True, inline="always")
def kinematics_row(c: Array, x: Array) -> tuple[float, float]:
    """:meth:`_Strut.kinematics` for one state: strut extension (m) and its rate (m/s)."""
    psi = c[3] - x[2]
    length = math.sqrt(c[0] - c[1] * math.cos(psi))
    return length - c[4], -((c[2] * math.sin(psi) / length) * x[3])


@njit(cache=True, inline="always")
def tire_deflection_row(c: Array, x: Array, road: float) -> float:
    """:meth:`_Strut.tire_deflection` for one state (m)."""
    return x[0] + c[13] * (math.sin(x[2] - c[10]) - c[5]) - road


@njit(cache=True, inline="always")
def rk4_row(c: Array, x: Array, f_s: float, road: float, dt: float, work: Array) -> None:
    """One RK4 step of one state in place (:func:`~suspension_env.plants.discretize.rk4_step`),
    ``f_s`` and ``road`` held; ``work`` is (5, 4) scratch."""
    k1, k2, k3, k4, probe = work[0], work[1], work[2], work[3], work[4]
    derivative_row(c, x, f_s, road, k1)
    for m in range(4):
        probe[m] = x[m] + 0.5 * dt * k1[m]
    derivative_row(c, probe, f_s, road, k2)
    for m in range(4):
        probe[m] = x[m] + 0.5 * dt * k2[m]
    derivative_row(c, probe, f_s, road, k3)
    for m in range(4):
        probe[m] = x[m] + dt * k3[m]
    derivative_row(c, probe, f_s, road, k4)
    for m in range(4):
        x[m] = x[m] + (dt / 6.0) * (k1[m] + 2.0 * k2[m] + 2.0 * k3[m] + k4[m])


# ----------------------------------------------------------------------------- strut geometry


def strut_length(params: MacphersonParams, theta: Array | float) -> Array:
    """Strut length ``|AB|`` [m] at arm rotation ``theta`` [rad] (law of cosines, eq (2)).

    ``L = sqrt(a_l - b_l cos(alpha' - theta))`` with ``a_l = l_A² + l_B²``, ``b_l = 2 l_A l_B``.
    """
    s = _strut(params)
    return s.length(s.alpha_prime - np.asarray(theta, dtype=float))


def strut_lever_arm(params: MacphersonParams, theta: Array | float) -> Array:
    """``-dL/dtheta = l_A l_B sin(alpha' - theta) / L(theta)`` [m/rad], positive.

    The shortening of the strut per radian of arm rotation (bump shortens it); also the lever arm
    of a force along the strut about O. At Table 1's equilibrium it is 0.332 m/rad (the paper's
    ``H`` implies 0.307).
    """
    s = _strut(params)
    psi = s.alpha_prime - np.asarray(theta, dtype=float)
    return s.lever_arm(psi, s.length(psi))


def strut_extension(params: MacphersonParams, theta: Array | float) -> Array:
    """Strut extension from static ``s = L(theta) - L(0)`` [m], positive in rebound (extension).

    The paper's compression is ``Δl = -s``; bump (``theta > 0``) gives ``s < 0``.
    """
    s = _strut(params)
    return s.length(s.alpha_prime - np.asarray(theta, dtype=float)) - s.length_0


def strut_velocity(
    params: MacphersonParams, theta: Array | float, theta_dot: Array | float
) -> Array:
    """Strut extension rate ``L̇ = dL/dt`` [m/s] the damper acts on, positive in extension.

    ``L̇ = -strut_lever_arm(theta) * theta_dot``, negative in bump; the paper's ``Δl̇ = -L̇``.
    """
    return -(strut_lever_arm(params, theta) * np.asarray(theta_dot, dtype=float))


def spring_force(params: MacphersonParams, theta: Array | float) -> Array:
    """Coil spring force along the strut ``-k_s s`` [N], positive (pushing A and B apart) in bump.

    The free length is the static strut length: eqs (1)–(2) carry no gravity, so the static preload
    is balanced by the sprung weight and only the deviation appears.
    """
    p = resolve_params(params, MacphersonParams)
    return -(p.k_s * strut_extension(p, theta))


def tire_deflection(params: MacphersonParams, x: Array, road: Array | float) -> Array:
    """Tyre deflection ``z_s + l_C (sin(theta - theta0) - sin(-theta0)) - z_r`` [m] (eqs (1)–(2)).

    The wheel-centre height above its static position minus the road height: negative when the
    tyre is compressed beyond static (tyre force on the wheel is ``-k_t`` times this).
    """
    s = _strut(params)
    x = _check_state(x)
    return s.tire_deflection(x[:, 0], np.sin(x[:, 2] - s.p.theta0), np.asarray(road, dtype=float))


def passive_force(params: MacphersonParams, x: Array) -> Array:
    """Force [N] of the passive reference damper ``f_s = -c_p L̇`` (Section 6, c_p = 2000 N·s/m).

    The paper's ``f_s = c_p Δl̇`` with its compression rate ``Δl̇ = -L̇``; ``f_s * L̇ <= 0``.
    """
    p = resolve_params(params, MacphersonParams)
    x = _check_state(x)
    return -p.c_passive * strut_velocity(p, x[:, 2], x[:, 3])


# ----------------------------------------------------------------------------- dynamics


def _check_state(x: Array) -> Array:
    x = np.asarray(x, dtype=float)
    if x.ndim != 2 or x.shape[1] != 4:
        raise ValueError(f"x must have shape (N, 4) = (N, [z_s, z_s_dot, theta, theta_dot]), "
                         f"got {x.shape}")
    return x


def dynamics(
    params: MacphersonParams, x: Array, damper_force: Array | float, road: Array | float
) -> Array:
    """State derivative of the nonlinear plant, eqs (1)–(2) of Sohn et al. 2004 (corrected, see
    module).

    Parameters
    ----------
    params : MacphersonParams
    x : ndarray, shape (N, 4)
        ``[z_s (m), z_s_dot (m/s), theta (rad), theta_dot (rad/s)]``.
    damper_force : ndarray, shape (N,) or scalar
        ``f_s`` [N] along the strut, positive when pushing body and arm apart.
    road : ndarray, shape (N,) or scalar
        Road displacement ``z_r`` [m] under the tyre.

    Returns
    -------
    ndarray, shape (N, 4)
        ``[z_s_dot, z_s_ddot, theta_dot, theta_ddot]``.

    Notes
    -----
    ``M(theta) [z̈_s, θ̈]ᵀ = Q`` with the mass matrix of eqs (1)–(2),
    ``M = [[m_s + m_u, m_u l_C cos φ], [m_u l_C cos φ, m_u l_C²]]`` (``φ = theta - theta0``), and
    ``Q = [m_u l_C sin φ θ̇² - k_t δ_t, -k_t l_C cos φ δ_t - k_s s dL/dθ - l_B f_s]`` with the
    tyre deflection ``δ_t`` and the strut extension ``s``. The 2×2 system is solved in closed form
    for the whole batch.
    """
    s = _strut(params)
    x = _check_state(x)
    return s.derivative(x, np.asarray(damper_force, dtype=float), np.asarray(road, dtype=float))


def make_dynamics(params: MacphersonParams | None = None) -> Callable[[Array, Array], Array]:
    """``f(x, u) -> xdot`` for :func:`suspension_env.plants.discretize.rk4_step`.

    ``x`` has shape (N, 4); ``u = [f_s (N), z_r (m)]`` has shape (N, 2). The parameters are
    checked once here; ``f`` computes what :func:`dynamics` does, without re-checking ``x``.
    ``f`` is a module-level callable object, so it pickles (an env holding it can be pickled
    and sent to another process).
    """
    return _Dynamics(_strut(params))


class _Dynamics:
    """The callable of :func:`make_dynamics`: eqs (1)–(2) of one :class:`_Strut`."""

    def __init__(self, strut: _Strut) -> None:
        self.derivative = strut.derivative

    def __call__(self, x: Array, u: Array) -> Array:
        u = np.asarray(u, dtype=float)
        return self.derivative(x, u[:, 0], u[:, 1])


def make_kinematics(
    params: MacphersonParams | None = None,
) -> Callable[[Array], tuple[Array, Array]]:
    """``g(x) -> (stroke, strut_vel)``, each (N,), for a state ``x`` of shape (N, 4).

    :func:`strut_extension` and :func:`strut_velocity` of ``x``'s ``theta`` and ``theta_dot``,
    with the parameters checked once here and the strut length computed once per call; ``g``
    pickles, as the ``f`` of :func:`make_dynamics`.
    """
    return _Kinematics(_strut(params))


class _Kinematics:
    """The callable of :func:`make_kinematics`."""

    def __init__(self, strut: _Strut) -> None:
        self.kinematics = strut.kinematics

    def __call__(self, x: Array) -> tuple[Array, Array]:
        return self.kinematics(x[:, 2], x[:, 3])


def outputs(
    params: MacphersonParams, x: Array, damper_force: Array | float, road: Array | float
) -> dict[str, Array]:
    """Named outputs, each of shape (N,).

    Returns
    -------
    dict
        ``acc`` — sprung-mass vertical acceleration z̈_s [m/s²] (the comfort output, eq (4));
        ``stroke`` — strut extension from static ``s = L(θ) - L(0)`` [m]; ``strut_vel`` — its
        rate ``L̇`` [m/s] (both positive in extension, negative in bump); ``tire_defl`` — tyre
        deflection [m] (see :func:`tire_deflection`).
    """
    s = _strut(params)
    x = _check_state(x)
    road = np.asarray(road, dtype=float)
    xdot = s.derivative(x, np.asarray(damper_force, dtype=float), road)
    stroke, strut_vel = s.kinematics(x[:, 2], x[:, 3])
    return {
        "acc": xdot[:, 1],
        "stroke": stroke,
        "strut_vel": strut_vel,
        "tire_defl": s.tire_deflection(x[:, 0], np.sin(x[:, 2] - s.p.theta0), road),
    }


def output_array(
    params: MacphersonParams, x: Array, damper_force: Array | float, road: Array | float
) -> Array:
    """:func:`outputs` stacked in the order of ``OUTPUT_NAMES``; shape (N, 4)."""
    y = outputs(params, x, damper_force, road)
    return np.stack([y[name] for name in OUTPUT_NAMES], axis=1)


# ----------------------------------------------------------------------------- equilibrium


def equilibrium(
    params: MacphersonParams | None = None, *, force: float = 0.0, road: float = 0.0
) -> Array:
    """Static equilibrium state (4,) for a constant damper force [N] and road height [m].

    With ``force = 0`` and ``road = 0`` this is ``x = 0`` (static tyre and spring, module notes).
    Otherwise the tyre force vanishes (no gravity in eq (1)) and the arm settles where the spring
    torque balances the damper: ``k_s s(θ) dL/dθ = -l_B f_s``, solved by Brent's method within
    ±0.5 rad (``ValueError`` if the force is too large for that range).
    """
    p = resolve_params(params, MacphersonParams)
    check_finite("force", force)
    check_finite("road", road)
    if force == 0.0:
        theta = 0.0
    else:
        def residual(th: float) -> float:
            return float(spring_force(p, th) * strut_lever_arm(p, th)) + p.l_B * force

        lo, hi = -0.5, 0.5
        if residual(lo) * residual(hi) > 0:
            raise ValueError(
                f"force={force!r} N moves the arm beyond ±0.5 rad; no equilibrium in range"
            )
        import scipy.optimize

        theta = scipy.optimize.brentq(residual, lo, hi, xtol=1e-15, rtol=1e-15)
    z_s = road - p.l_C * (math.sin(theta - p.theta0) - math.sin(-p.theta0))
    return np.array([z_s, 0.0, theta, 0.0])


# ----------------------------------------------------------------------------- linear models


def linear_model(
    params: MacphersonParams | None = None, *, force: float = 0.0, road: float = 0.0
) -> control.StateSpace:
    """Continuous linearisation of eqs (1)–(2) at :func:`equilibrium`, by central differences.

    States ``STATE_NAMES``, inputs ``["u", "z_r"]`` (damper force [N], road [m]), outputs
    ``OUTPUT_NAMES`` (``acc`` [m/s²], ``stroke`` [m], ``strut_vel`` [m/s], ``tire_defl`` [m]) as
    deviations from equilibrium. ``stroke`` and ``strut_vel`` are positive in extension: at
    ``x = 0`` their rows are ``[0 0 -g 0]`` and ``[0 0 0 -g]`` with ``g = strut_lever_arm(0) > 0``,
    so the paper's passive ``H = c_p [0 0 0 g]`` is ``-c_p`` times the ``strut_vel`` row. This
    replaces the printed eqs (3)–(4) (whose ``a23``, ``a43`` do not follow from eqs (1)–(2)); see
    :func:`published_linear_model`.
    """
    import control

    p = resolve_params(params, MacphersonParams)
    x_e = equilibrium(p, force=force, road=road)
    u_e = np.array([force, road])
    # Steps: ~1e-6 of the natural scale of each variable; the plant is affine in f_s and z_r.
    h_x = np.array([1e-6, 1e-5, 1e-6, 1e-5])
    h_u = np.array([1e-2, 1e-6])

    def stacked(xs: Array, us: Array) -> Array:
        xdot = dynamics(p, xs, us[:, 0], us[:, 1])
        y = output_array(p, xs, us[:, 0], us[:, 1])
        return np.concatenate([xdot, y], axis=1)

    # One batched call: rows are x_e ± h e_j for states, then inputs.
    n, m = 4, 2
    dx = np.concatenate([np.diag(h_x), -np.diag(h_x), np.zeros((2 * m, n))])
    du = np.concatenate([np.zeros((2 * n, m)), np.diag(h_u), -np.diag(h_u)])
    values = stacked(x_e + dx, u_e + du)
    jac_x = ((values[:n] - values[n : 2 * n]) / (2 * h_x[:, None])).T
    jac_u = ((values[2 * n : 2 * n + m] - values[2 * n + m :]) / (2 * h_u[:, None])).T
    A, C = jac_x[:n], jac_x[n:]
    B, D = jac_u[:n], jac_u[n:]
    A[0] = [0.0, 1.0, 0.0, 0.0]  # kinematic rows are exact
    A[2] = [0.0, 0.0, 0.0, 1.0]
    B[[0, 2]] = 0.0
    return control.ss(
        A, B, C, D,
        states=list(STATE_NAMES), inputs=list(INPUT_NAMES), outputs=list(OUTPUT_NAMES),
        name="macpherson_linear",
    )


def published_linear_model() -> control.StateSpace:
    """The paper's printed eqs (3)–(4) (Sohn et al. 2004) — **published numbers, not derived**.

    Inputs ``["u", "z_r"]``, single output ``acc`` (``C_m = [a21 0 a23 0]``). Kept for the
    side-by-side record: ``B1``, ``B2``, ``D1``, ``D2``, ``a21``, ``a41`` agree with
    :func:`linear_model` within 2 %, while the printed ``a23 = 21.177`` and ``a43 = -5105.4`` do
    not follow from eqs (1)–(2) with Table 1 (derived: 11.44 and -5528.3). See also
    ``PUBLISHED_H`` and ``PUBLISHED_G_RS_NUM`` / ``PUBLISHED_G_RS_DEN`` (eq (21)).
    """
    import control

    A = PUBLISHED_A_M.copy()
    B = np.stack([PUBLISHED_B1, PUBLISHED_B2], axis=1)
    C = A[1:2].copy()
    D = np.array([[PUBLISHED_D1, PUBLISHED_D2]])
    return control.ss(
        A, B, C, D,
        states=list(STATE_NAMES), inputs=list(INPUT_NAMES), outputs=["acc"],
        name="macpherson_published",
    )
