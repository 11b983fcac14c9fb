"""Actuators: turn a controller's command into a feasible suspension force, batched.

Three devices, each batched over ``shape = (N, n_actuators)`` (``N`` environments, one column per
suspension corner or mount), each with optional valve / actuator dynamics
(:class:`ActuatorDynamics`: first-order lag and transport delay, both off by default):

- :class:`SemiActiveDamper` — a damper of variable coefficient ``c ∈ [c_min, c_max]``; the
  passivity rule of seed 000 eqs (29)–(31) (``"hold"``: keep the previous coefficient ``c_pre``) or
  the classic clipped-optimal rule (``"clip"``: fall back to ``c_min``). Range factories:
  :func:`tractor_rear_damper` (seed 000 gives none, derived below) and :func:`passenger_car_damper`.
- :class:`CVD` — the continuously variable damper of seed 001: the force at a relative velocity lies
  between the two measured curves of Table 3, a desired force is projected onto them (eq 55).
- :class:`ActiveActuator` — any force within ``±f_max`` (seed 002 assumes an ideal actuator).

Sign convention (used everywhere in this module)
------------------------------------------------
- ``v_rel`` (m/s) is the suspension stroke rate, positive in **extension**: the sprung side
  (cabin, car body) moves away from the unsprung side (tractor body, wheel). For the tractor of
  seed 000 this is ``ż_cr − ż_br`` of eqs (29)–(30); for the Macpherson strut of seed 001 the
  strut-length rate ``L̇`` (``strut_vel`` of :mod:`suspension_env.plants.macpherson`), the rate
  Table 3 tabulates its forces against (written ``Δl̇`` there, extension positive).
- ``f`` (N) is the device force on the **sprung** side, positive **upward** (pushing the two sides
  apart); the unsprung side receives ``−f``. A passive damper gives ``f = −c · v_rel`` (seed 000 eq
  (30): ``f_s = −c_sr (ż_cr − ż_br)`` enters the cabin heave eq (7) with a plus sign).
- Mechanical power delivered *into* the vehicle by the device is ``f · v_rel``; seed 000 eq (29)
  defines the dissipated power ``P = −f_c (ż_cr − ż_br) = −f · v_rel``. A semi-active device must
  satisfy ``f · v_rel ≤ 0`` (``P ≥ 0``) at every instant; both damper classes guarantee it for any
  finite command, and report the commands that would have violated it (``passivity_violation``).

Every ``step_*`` method returns an :class:`ActuatorOutput`. Inputs broadcast to ``shape`` with numpy
rules (a per-environment value needs shape ``(N, 1)``); non-finite inputs raise ``ValueError``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from suspension_env._validation import (
    check_choice,
    check_nonnegative,
    check_positive,
    check_range,
)

__all__ = [
    "CVD",
    "CVD_V_FIT_HIGH",
    "CVD_V_FIT_LOW",
    "PASSENGER_CAR_C_MAX",
    "PASSENGER_CAR_C_MIN",
    "SEMI_ACTIVE_RULES",
    "TRACTOR_REAR_C_CRIT",
    "TRACTOR_REAR_C_MAX",
    "TRACTOR_REAR_C_MIN",
    "TRACTOR_REAR_M_EFF",
    "ActiveActuator",
    "ActuatorDynamics",
    "ActuatorOutput",
    "CVDParams",
    "SemiActiveDamper",
    "SemiActiveDamperParams",
    "cvd_force_bounds",
    "cvd_paper_curves",
    "cvd_project",
    "passenger_car_damper",
    "rear_mount_effective_mass",
    "semi_active_coefficient",
    "tractor_rear_damper",
]

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

SEMI_ACTIVE_RULES = ("hold", "clip")

#: m/s. Below this stroke rate a desired force determines no coefficient (c = −f/v is undefined);
#: 1 µm/s is far below any LVDT-derived velocity resolution, so nothing physical is lost.
DEFAULT_V_EPS = 1e-6


class ActuatorOutput(NamedTuple):
    """What a device produced in one control step; every array has the device's ``shape``.

    Attributes
    ----------
    force : ndarray of float
        Force on the sprung side, N, positive upward (module sign convention).
    setting : ndarray of float
        The device setting actually applied (after saturation, lag and delay): damping coefficient
        in N·s/m (:class:`SemiActiveDamper`), hardness fraction in [0, 1] (:class:`CVD`) or force in
        N (:class:`ActiveActuator`).
    passivity_violation : ndarray of bool
        The command asked for power injection (``f_des · v_rel > 0``, i.e. ``P < 0`` in seed 000
        eq (29)) and was replaced by the device's rule. Always ``False`` for the active actuator.
    saturated : ndarray of bool
        The command was passive but outside the reachable range (coefficient outside
        ``[c_min, c_max]``, force outside the CVD curves, ``|f| > f_max``) and was clipped.
    """

    force: FloatArray
    setting: FloatArray
    passivity_violation: BoolArray
    saturated: BoolArray


# --------------------------------------------------------------------------------------------
# Input handling
# --------------------------------------------------------------------------------------------


def _batch(name: str, value: ArrayLike, shape: tuple[int, ...]) -> FloatArray:
    """``value`` as a float array of ``shape`` (numpy broadcasting); must be finite."""
    if (isinstance(value, np.ndarray) and value.shape == shape and value.dtype == np.float64
            and np.isfinite(value).all()):
        return value  # the envs' own per-step calls: nothing to convert
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a finite real array broadcastable to {shape}") from exc
    try:
        arr = np.broadcast_to(arr, shape)
    except ValueError as exc:
        raise ValueError(
            f"{name} must be broadcastable to {shape}, got shape {arr.shape}"
        ) from exc
    bad = ~np.isfinite(arr)
    if bad.any():
        raise ValueError(f"{name} must be finite (no NaN or inf), got {int(bad.sum())} non-finite "
                         f"value(s), e.g. {arr[bad].flat[0]!r}")
    return arr


def _shape(num_envs: int, n_actuators: int) -> tuple[int, int]:
    for name, v in (("num_envs", num_envs), ("n_actuators", n_actuators)):
        if isinstance(v, bool) or not isinstance(v, int | np.integer) or v < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {v!r}")
    return int(num_envs), int(n_actuators)


def _row_mask(mask: ArrayLike | None, n_rows: int) -> BoolArray:
    """Boolean mask over the batch axis (``None`` selects every row)."""
    if mask is None:
        return np.ones(n_rows, dtype=bool)
    arr = np.asarray(mask)
    if arr.dtype != np.bool_ or arr.shape != (n_rows,):
        raise ValueError(f"mask must be a boolean array of shape ({n_rows},), got "
                         f"dtype {arr.dtype} shape {arr.shape}")
    return arr


# --------------------------------------------------------------------------------------------
# Lag and delay
# --------------------------------------------------------------------------------------------


class ActuatorDynamics:
    """Transport delay followed by a first-order lag, applied elementwise to a batch signal.

    Seed 000 (Conclusions, point 2) names the two delays of a real semi-active mount: the valve
    controller (a transport delay) and the dynamics of the proportional valve (modelled here as a
    first-order lag ``τ ẏ = u − y``); seed 001 (Sect. 4.5) neglects its ≈300 Hz valve. Both are off
    by default, which makes :meth:`step` the identity.

    Discretisation, for a command held constant over each control step ``dt_s`` (zero-order hold):

    - Delay: ``delay_steps = floor(delay_s / dt_s + 1/2)`` whole control steps (a delay that is not
      a multiple of ``dt_s`` is rounded to the nearest one; :attr:`effective_delay_s` reports it).
      The delayed command is ``u_d[k] = u[k − delay_steps]``.
    - Lag: exact, ``y[k] = u_d[k] + a (y[k−1] − u_d[k])`` with ``a = exp(−dt_s / τ)``. The value
      returned at step ``k`` is the lag output at the *end* of the control interval, so a unit step
      applied at step 0 returns exactly ``1 − exp(−t/τ)`` at ``t = (k + 1) dt_s`` and ``τ → 0``
      tends continuously to the identity.

    The output is a convex combination of past commands, so commands inside an interval (a
    coefficient range, a hardness fraction, a force limit) give outputs inside it.

    Parameters
    ----------
    lag_s : float
        Time constant τ of the first-order lag, s, ``>= 0`` (0: no lag).
    delay_s : float
        Transport delay, s, ``>= 0`` (0: no delay).
    dt_s : float or None
        Control step, s, ``> 0``; required when ``lag_s`` or ``delay_s`` is positive.
    shape : tuple of int
        Shape of the signal, e.g. ``(N, n_actuators)``; :meth:`reset` masks act on axis 0.
    initial : float
        Steady-state value of the signal before the first command (filled by :meth:`reset`).
    """

    def __init__(
        self,
        lag_s: float = 0.0,
        delay_s: float = 0.0,
        dt_s: float | None = None,
        shape: tuple[int, ...] = (1, 1),
        initial: float = 0.0,
    ) -> None:
        check_nonnegative("lag_s", lag_s)
        check_nonnegative("delay_s", delay_s)
        if dt_s is None:
            if lag_s > 0 or delay_s > 0:
                raise ValueError("dt_s must be a finite number > 0 when lag_s or delay_s is > 0, "
                                 "got None")
        else:
            check_positive("dt_s", dt_s)
        self.lag_s = float(lag_s)
        self.delay_s = float(delay_s)
        self.dt_s = None if dt_s is None else float(dt_s)
        self.shape = tuple(int(s) for s in shape)
        self.delay_steps = 0 if delay_s == 0 else math.floor(delay_s / dt_s + 0.5)
        self.alpha = 0.0 if lag_s == 0 else math.exp(-dt_s / lag_s)
        self._buffer = np.zeros((self.delay_steps, *self.shape))
        self._head = 0
        self._y = np.zeros(self.shape)
        self.reset(initial)

    @property
    def effective_delay_s(self) -> float:
        """The delay actually implemented, ``delay_steps · dt_s``, in s."""
        return 0.0 if self.delay_steps == 0 else self.delay_steps * self.dt_s

    @property
    def output(self) -> FloatArray:
        """The last value returned by :meth:`step` (a copy)."""
        return self._y.copy()

    def reset(self, value: ArrayLike = 0.0, mask: ArrayLike | None = None) -> None:
        """Put the selected rows in steady state at ``value`` (delay line and lag state)."""
        v = _batch("value", value, self.shape)
        rows = _row_mask(mask, self.shape[0])
        self._y[rows] = v[rows]
        if self.delay_steps:
            self._buffer[:, rows] = v[rows]

    def step(self, u: ArrayLike) -> FloatArray:
        """Advance one control step with command ``u`` and return the lagged, delayed value."""
        u = _batch("u", u, self.shape)
        if self.delay_steps:
            delayed = self._buffer[self._head].copy()
            self._buffer[self._head] = u
            self._head = (self._head + 1) % self.delay_steps
        else:
            delayed = u
        # u + a (y − u): exactly u when y == u, so a held command stays bit-exact.
        self._y = delayed + self.alpha * (self._y - delayed)
        return self._y.copy()


# --------------------------------------------------------------------------------------------
# Semi-active damper, seed 000 eqs (29)-(31)
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SemiActiveDamperParams:
    """Range and passivity rule of a variable-coefficient damper (``f = −c · v_rel``, seed 000
    eq (30)).

    Attributes
    ----------
    c_min : float
        Softest coefficient, N·s/m, ``>= 0``.
    c_max : float
        Hardest coefficient, N·s/m, ``>= c_min`` and ``> 0``.
    rule : str
        What replaces a desired force that would inject power (``f_des · v_rel > 0``): ``"hold"``
        keeps the previous coefficient ``c_pre`` (seed 000 eq (31)); ``"clip"`` falls back to
        ``c_min`` (the clipped-optimal rule).
    v_eps : float
        Stroke-rate dead band, m/s, ``> 0``: for ``|v_rel| <= v_eps`` the desired force defines no
        coefficient and the rule's fallback is used (the force ``−c v_rel`` is ≈ 0 either way).
    """

    c_min: float  # N·s/m
    c_max: float  # N·s/m
    rule: str = "hold"
    v_eps: float = DEFAULT_V_EPS  # m/s

    def __post_init__(self) -> None:
        # Not check_dataclass_fields: ``rule`` is a string field.
        check_nonnegative("SemiActiveDamperParams.c_min", self.c_min)
        check_positive("SemiActiveDamperParams.c_max", self.c_max)
        if self.c_min > self.c_max:
            raise ValueError(f"SemiActiveDamperParams.c_min must be <= c_max = {self.c_max}, "
                             f"got c_min = {self.c_min}")
        check_choice("SemiActiveDamperParams.rule", self.rule, SEMI_ACTIVE_RULES)
        check_positive("SemiActiveDamperParams.v_eps", self.v_eps)


def semi_active_coefficient(
    f_des: ArrayLike,
    v_rel: ArrayLike,
    c_pre: ArrayLike,
    params: SemiActiveDamperParams,
) -> tuple[FloatArray, BoolArray, BoolArray]:
    """Coefficient a semi-active damper uses for a desired force (seed 000 eq (31), batched).

    ``c = clip(−f_des / v_rel, c_min, c_max)`` when the desired force dissipates
    (``P = −f_des · v_rel ≥ 0``, eq (29)); otherwise (``P < 0``) and inside the dead band
    ``|v_rel| <= v_eps`` the rule's fallback: ``c_pre`` (``"hold"``) or ``c_min`` (``"clip"``).
    The range ``[c_min, c_max]`` is this module's addition: eq (31) has no bounds.

    Parameters
    ----------
    f_des : array_like
        Desired force, N (module sign convention).
    v_rel : array_like
        Stroke rate, m/s, positive in extension.
    c_pre : array_like
        Previous coefficient, N·s/m (used by ``"hold"``).
    params : SemiActiveDamperParams
        Range and rule.

    Returns
    -------
    c : ndarray
        Coefficient in ``[c_min, c_max]`` (``c_pre`` is returned as given under ``"hold"``).
    passivity_violation : ndarray of bool
        ``f_des · v_rel > 0``: the desired force would have injected power.
    saturated : ndarray of bool
        Passive command whose coefficient fell outside ``[c_min, c_max]``.
    """
    f, v, c_pre = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (f_des, v_rel, c_pre)))
    for name, arr in (("f_des", f), ("v_rel", v), ("c_pre", c_pre)):
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"{name} must be finite (no NaN or inf)")
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        violation = f * v > 0
        dead = np.abs(v) <= params.v_eps
        c_req = -f / np.where(dead, 1.0, v)
    fallback = c_pre if params.rule == "hold" else np.full_like(f, params.c_min)
    use_fallback = violation | dead
    saturated = ~use_fallback & ((c_req < params.c_min) | (c_req > params.c_max))
    c = np.where(use_fallback, fallback, np.clip(c_req, params.c_min, params.c_max))
    return c, violation, saturated


class SemiActiveDamper:
    """Batched semi-active damper: coefficient range, passivity rule, valve lag and delay.

    Pipeline of one control step (the controller's valve command passes through the valve
    controller delay and the valve dynamics; the force follows the *current* stroke rate):

    1. command → target coefficient ``c_cmd`` at the current ``v_rel``: a desired force through
       :func:`semi_active_coefficient` (eq (31); ``c_pre`` is the previous *target*, i.e. the valve
       controller holds its last output), or a coefficient command clipped to ``[c_min, c_max]``;
    2. ``c = ActuatorDynamics(c_cmd)`` (delay, then lag, acting on the coefficient);
    3. ``f = −c · v_rel`` (eq (30)).

    Lagging the coefficient rather than the force is what keeps the device passive: ``c`` stays in
    ``[c_min, c_max]`` with ``c_min >= 0``, so ``f · v_rel = −c v_rel² <= 0`` exactly, whatever the
    command and the velocity history.

    Parameters
    ----------
    params : SemiActiveDamperParams
        Range and rule (e.g. :func:`tractor_rear_damper`, :func:`passenger_car_damper`).
    num_envs, n_actuators : int
        Batch shape ``(num_envs, n_actuators)``.
    lag_s, delay_s, dt_s : float
        Valve dynamics, see :class:`ActuatorDynamics` (default: none).
    c_initial : float or None
        Coefficient before the first step, N·s/m, in ``[c_min, c_max]``; default ``c_min``.
    """

    #: Name and unit of ``ActuatorOutput.setting`` (for labels).
    setting_label: ClassVar[tuple[str, str]] = ("c", "N·s/m")

    def __init__(
        self,
        params: SemiActiveDamperParams,
        *,
        num_envs: int = 1,
        n_actuators: int = 1,
        lag_s: float = 0.0,
        delay_s: float = 0.0,
        dt_s: float | None = None,
        c_initial: float | None = None,
    ) -> None:
        if not isinstance(params, SemiActiveDamperParams):
            raise ValueError(
                f"params must be a SemiActiveDamperParams, got {type(params).__name__}"
            )
        self.params = params
        self.shape = _shape(num_envs, n_actuators)
        self.c_initial = params.c_min if c_initial is None else c_initial
        self._check_c("c_initial", self.c_initial)
        self.dynamics = ActuatorDynamics(lag_s, delay_s, dt_s, self.shape, self.c_initial)
        self._c_target = np.full(self.shape, float(self.c_initial))
        self._c = np.full(self.shape, float(self.c_initial))

    def _check_c(self, name: str, value: ArrayLike) -> FloatArray:
        c = _batch(name, value, self.shape)
        lo, hi = self.params.c_min, self.params.c_max
        if np.any(c < lo) or np.any(c > hi):
            raise ValueError(
                f"{name} must lie in [c_min, c_max] = [{lo}, {hi}] N·s/m, got values in "
                f"[{c.min()}, {c.max()}]"
            )
        return c

    @property
    def coefficient(self) -> FloatArray:
        """Coefficient applied in the last step, N·s/m (a copy)."""
        return self._c.copy()

    @property
    def previous_target(self) -> FloatArray:
        """``c_pre`` of eq (31): the last target coefficient, N·s/m (a copy)."""
        return self._c_target.copy()

    def reset(self, c_initial: ArrayLike | None = None, mask: ArrayLike | None = None) -> None:
        """Steady state at ``c_initial`` (default: the constructor's) for the rows in ``mask``."""
        c0 = self._check_c("c_initial", self.c_initial if c_initial is None else c_initial)
        rows = _row_mask(mask, self.shape[0])
        self.dynamics.reset(c0, rows)
        self._c_target[rows] = c0[rows]
        self._c[rows] = c0[rows]

    def step_force(self, f_des: ArrayLike, v_rel: ArrayLike) -> ActuatorOutput:
        """Track a desired force ``f_des`` (N) at stroke rate ``v_rel`` (m/s) (eq (31))."""
        f_des = _batch("f_des", f_des, self.shape)
        v = _batch("v_rel", v_rel, self.shape)
        c_cmd, violation, saturated = semi_active_coefficient(f_des, v, self._c_target, self.params)
        return self._apply(c_cmd, v, violation, saturated)

    def step_coefficient(self, c_cmd: ArrayLike, v_rel: ArrayLike) -> ActuatorOutput:
        """Apply a coefficient command ``c_cmd`` (N·s/m), clipped to ``[c_min, c_max]``.

        A negative command would inject power (``−c v_rel² > 0`` for ``v_rel ≠ 0``) and is flagged
        as a passivity violation; like every out-of-range command it is clipped (no eq (31) rule:
        the command already names a coefficient).
        """
        c_cmd = _batch("c_cmd", c_cmd, self.shape)
        v = _batch("v_rel", v_rel, self.shape)
        with np.errstate(over="ignore", invalid="ignore"):
            violation = (-c_cmd * v) * v > 0
        lo, hi = self.params.c_min, self.params.c_max
        saturated = ~violation & ((c_cmd < lo) | (c_cmd > hi))
        return self._apply(np.clip(c_cmd, lo, hi), v, violation, saturated)

    def _apply(
        self, c_cmd: FloatArray, v: FloatArray, violation: BoolArray, saturated: BoolArray
    ) -> ActuatorOutput:
        self._c_target = np.array(c_cmd, dtype=float)
        # The clip only removes floating-point round-off of the lag (a convex combination).
        self._c = np.clip(self.dynamics.step(c_cmd), self.params.c_min, self.params.c_max)
        return ActuatorOutput(self.force_at(v), self._c.copy(), violation, saturated)

    def force_at(self, v_rel: ArrayLike, rows: ArrayLike | None = None) -> FloatArray:
        """Force (N) at stroke rate ``v_rel`` with the current coefficient, ``−c · v_rel``, of
        every row or of the rows selected by ``rows``.

        Within a control step the valve setting is held while the stroke rate changes: the envs
        call this at every physics substep.
        """
        c = self._c if rows is None else self._c[rows]
        with np.errstate(over="ignore"):
            return -c * np.asarray(v_rel, dtype=float)

    def damping_slope_range(self) -> tuple[float, float]:
        """Least and greatest ``−∂f/∂v_rel`` (N·s/m) the device can present: ``[c_min, c_max]``
        (the envs check the stability of their substep integration over it)."""
        return float(self.params.c_min), float(self.params.c_max)


# Tractor rear mount (seed 000, Table 2) -----------------------------------------------------


def rear_mount_effective_mass(
    m_c: float = 275.0, I_c: float = 91.4, L_cf: float = 0.799, L_cr: float = 0.667
) -> float:
    """Mass of the tractor cabin seen at the rear mount, kg, with the front mount as a pivot.

    The front rubber mount (``k_sf = 1 132 550`` N/m, Table 2) is 200× stiffer than the rear
    semi-active spring (``k_sr = 5608`` N/m), so in the rear-mount mode the front mount point
    ``z_cf = z_c − L_cf θ_c`` (eq (1)) barely moves and the cabin pitches about it. The kinetic
    energy ``½ (m_c L_cf² + I_c) θ̇²`` with ``ż_cr = (L_cf + L_cr) θ̇`` (eqs (1)–(2)) gives
    ``m_eff = (I_c + m_c L_cf²) / (L_cf + L_cr)²``. The body (``m_b = 2526.5`` kg, body modes above
    3 Hz on its tyres) is taken as fixed at the ≈1 Hz of this mode.

    Parameters are Table 2 of seed 000: ``m_c`` (kg), ``I_c`` (kg·m²), ``L_cf``, ``L_cr`` (m).
    """
    for name, v in (("m_c", m_c), ("I_c", I_c), ("L_cf", L_cf), ("L_cr", L_cr)):
        check_positive(name, v)
    return (I_c + m_c * L_cf**2) / (L_cf + L_cr) ** 2


_K_SR = 5608.0  # N/m, rear semi-active spring stiffness k_sr, seed 000 Table 2
#: kg, cabin mass at the rear mount (Table 2 numbers): (91.4 + 275·0.799²) / 1.466² ≈ 124.2 kg.
TRACTOR_REAR_M_EFF = rear_mount_effective_mass()
#: N·s/m, critical damping of the rear-mount mode: 2 √(k_sr m_eff) ≈ 1669 N·s/m (f_n ≈ 1.07 Hz).
TRACTOR_REAR_C_CRIT = 2.0 * math.sqrt(_K_SR * TRACTOR_REAR_M_EFF)
#: N·s/m, softest rear-mount setting: damping ratio 0.1 of the rear-mount mode ≈ 166.9 N·s/m.
TRACTOR_REAR_C_MIN = 0.1 * TRACTOR_REAR_C_CRIT
#: N·s/m, hardest rear-mount setting: damping ratio 8 of the rear-mount mode ≈ 13 354 N·s/m.
TRACTOR_REAR_C_MAX = 8.0 * TRACTOR_REAR_C_CRIT


def tractor_rear_damper(rule: str = "hold") -> SemiActiveDamperParams:
    """Coefficient range of the tractor's rear semi-active hydro-pneumatic mount (seed 000).

    Seed 000 gives the rear spring (``k_sr = 5608`` N/m, Table 2) and shows the damping only as
    curves against valve current (Fig. 2, from its ref. [18]) without numbers, so the range is
    stated here relative to the rear-mount mode. With the front mount as a pivot
    (:func:`rear_mount_effective_mass`), ``m_eff ≈ 124.2`` kg, ``f_n = √(k_sr/m_eff)/2π ≈ 1.07`` Hz
    (the 2-DOF cabin-on-rigid-body eigenproblem with ``k_sf`` gives 1.069 Hz, the pivot model is
    0.01 % off) and ``c_crit = 2√(k_sr m_eff) ≈ 1669`` N·s/m. The range

    - ``c_min = 0.1 c_crit ≈ 167`` N·s/m (ζ = 0.1: the spring isolates, as a valve fully open), and
    - ``c_max = 8 c_crit ≈ 13 354`` N·s/m (ζ = 8: at 1 Hz ``c ω ≈ 84`` kN/m ≫ ``k_sr``, the mount
      nearly locks, as a valve fully closed)

    spans well under and well over critical damping, so the controller (eq (31)) and not the
    hardware bounds decide the ride; the rubber-mount coefficient ``c_rr = 1278`` N·s/m of Table 2
    lies inside it.

    Parameters
    ----------
    rule : str
        ``"hold"`` (seed 000 eq (31), default) or ``"clip"``.
    """
    return SemiActiveDamperParams(c_min=TRACTOR_REAR_C_MIN, c_max=TRACTOR_REAR_C_MAX, rule=rule)


#: N·s/m, softest passenger-car setting, ≈ the soft low-speed slope of the seed 001 CVD
#: (Table 3: 530 N·s/m in compression for −0.1 < Δl̇ < 0).
PASSENGER_CAR_C_MIN = 500.0
#: N·s/m, hardest passenger-car setting, ≈ the hard low-speed slope of the seed 001 CVD
#: (Table 3: 6700 N·s/m in compression, 8500 N·s/m in extension at Δl̇ → 0).
PASSENGER_CAR_C_MAX = 7000.0


def passenger_car_damper(rule: str = "clip") -> SemiActiveDamperParams:
    """Per-corner coefficient range of a passenger-car semi-active damper: 500–7000 N·s/m.

    Taken from the one measured car damper of the seeds, the CVD of seed 001 (Table 3, low-speed
    slopes: soft 530 N·s/m, hard 6700–8500 N·s/m), rounded inward. It brackets the passive
    dampers of the seeds (seed 002 Table 1: ``b_s = 3500`` N·s/m; seed 001: ``c_p = 2000`` N·s/m)
    and, for the seed 002 quarter car (``m_s/4 = 487.5`` kg, ``k_s = 35 000`` N/m, ``c_crit = 8261``
    N·s/m), spans body-mode damping ratios 0.06 … 0.85 — from float to firmly damped.

    Parameters
    ----------
    rule : str
        ``"clip"`` (clipped-optimal, default for cars) or ``"hold"`` (seed 000 eq (31)).
    """
    return SemiActiveDamperParams(c_min=PASSENGER_CAR_C_MIN, c_max=PASSENGER_CAR_C_MAX, rule=rule)


# --------------------------------------------------------------------------------------------
# Continuously variable damper, seed 001 eq (55) and Table 3
# --------------------------------------------------------------------------------------------

#: m/s, default validity range of the Table 3 fit: seed 001 Sect. 4.5 evaluates the polynomials
#: for "relative velocity ... within ±1.4 m/s"; beyond it the curves are extended linearly.
CVD_V_FIT_LOW = -1.4
CVD_V_FIT_HIGH = 1.4
_V_B_EXT = 0.25  # m/s, Table 3 piece boundary in extension
_V_B_COMP = -0.1  # m/s, Table 3 piece boundary in compression
CVD_SPAN_EPS = 1e-9  # N, curves closer than this define no hardness fraction


@dataclass(frozen=True)
class CVDParams:
    """Validity range of the Table 3 polynomials of seed 001 (outside it: linear extension).

    Attributes
    ----------
    v_fit_low : float
        Lowest stroke rate where the fit is used, m/s, in ``[-10, -0.1]``.
    v_fit_high : float
        Highest stroke rate where the fit is used, m/s, in ``[0.25, 10]``.
    """

    v_fit_low: float = CVD_V_FIT_LOW  # m/s
    v_fit_high: float = CVD_V_FIT_HIGH  # m/s

    def __post_init__(self) -> None:
        # The ranges must contain Table 3's inner piece boundaries (−0.1 and 0.25 m/s).
        check_range("CVDParams.v_fit_low", self.v_fit_low, -10.0, _V_B_COMP)
        check_range("CVDParams.v_fit_high", self.v_fit_high, _V_B_EXT, 10.0)


# Table 3 of seed 001, literally, in the paper's sign (force positive in extension): for each
# piece of x = Δl̇ (m/s), the coefficients of x⁰, x¹, x², x³ of the hard (0 A) and soft (1.6 A)
# curves. ``x = 0`` belongs to the compression piece (force 0); the table's strict inequalities
# leave it open.
_TABLE3 = np.array([
    # x < -0.1 (compression, outer)
    [[-190.0, 410.0, 0.0, 0.0], [-16.0, 370.0, 0.0, 0.0]],
    # -0.1 <= x <= 0 (compression, inner)
    [[0.0, 6700.0, 78000.0, 340000.0], [0.0, 530.0, 0.0, 0.0]],
    # 0 < x <= 0.25 (extension, inner)
    [[0.0, 8500.0, -36500.0, 66450.0], [37.0, 1504.0, -7284.0, 17164.0]],
    # x > 0.25 (extension, outer)
    [[440.0, 1650.0, 420.0, 0.0], [95.0, 405.0, 402.0, 0.0]],
])
# Their derivatives: coefficients of x⁰, x¹, x² (exact in floats).
_TABLE3_SLOPE = _TABLE3[..., 1:] * np.array([1.0, 2.0, 3.0])


def _horner(coef: FloatArray, x: FloatArray) -> FloatArray:
    """``Σ_k coef[..., k] x^k`` by Horner's rule."""
    value = coef[..., -1]
    for k in range(coef.shape[-1] - 2, -1, -1):
        value = value * x + coef[..., k]
    return value


def _table3(x: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Table 3 at ``x = Δl̇`` (m/s), paper sign: the hard and soft forces (N) and their slopes,
    each of shape ``x.shape + (2,)`` (``[..., 0]`` hard, ``[..., 1]`` soft). Only the piece that
    contains each ``x`` is evaluated."""
    piece = (x >= _V_B_COMP).astype(np.intp) + (x > 0) + (x > _V_B_EXT)
    xe = x[..., None]
    return _horner(_TABLE3[piece], xe), _horner(_TABLE3_SLOPE[piece], xe)


def cvd_paper_curves(
    dl_dot: ArrayLike, params: CVDParams | None = None
) -> tuple[FloatArray, FloatArray]:
    """The two damping-force curves of seed 001 Table 3 in the **paper's** sign convention.

    Seed 001 plots and tabulates the damper force positive in extension (``Δl̇ > 0``, first
    quadrant of its Fig. 5) and negative in compression: the force *resisting* the stroke
    (tension positive, ``f_s = c_p Δl̇`` in Sect. 3). Table 3's "maximum" curve (0 A, hardest) and
    "minimum" curve (1.6 A, softest) are ordered by *magnitude*: in compression the "maximum" one
    is the algebraically lower. Within ``[v_fit_low, v_fit_high]`` the piecewise polynomials are
    used as printed; beyond, each curve continues along its tangent at the range end (a linear
    high-speed damper characteristic; the quadratic term of the outer piece is not extrapolated).

    Parameters
    ----------
    dl_dot : array_like
        Strut stroke rate ``Δl̇``, m/s, positive in extension (the module's ``v_rel``).
    params : CVDParams or None
        Fit range (default :class:`CVDParams`).

    Returns
    -------
    hard, soft : ndarray
        "Maximum" (hardest) and "minimum" (softest) damping force, N, paper sign.
    """
    curves = _paper_curves(np.asarray(dl_dot, dtype=float), params)
    return curves[..., 0], curves[..., 1]


def _paper_curves(x: FloatArray, params: CVDParams | None) -> FloatArray:
    """:func:`cvd_paper_curves` stacked on a last axis ``[hard, soft]``."""
    p = CVDParams() if params is None else params
    xc = np.clip(x, p.v_fit_low, p.v_fit_high)
    force, slope = _table3(xc)
    return force + slope * (x - xc)[..., None]


def cvd_curves(
    v: ArrayLike, params: CVDParams | None = None
) -> tuple[FloatArray, FloatArray]:
    """Hard and soft curve at stroke rate ``v`` as forces on the sprung side (module sign:
    ``f = −F_paper``), N."""
    curves = -_paper_curves(np.asarray(v, dtype=float), params)
    return curves[..., 0], curves[..., 1]


def cvd_force_bounds(
    v_rel: ArrayLike, params: CVDParams | None = None
) -> tuple[FloatArray, FloatArray]:
    """Feasible force interval ``[f_low, f_high]`` of the seed 001 CVD at stroke rate ``v_rel``.

    Mapping onto the module convention: ``v_rel = Δl̇`` (both positive in extension) and
    ``f = −F_paper`` (the paper's tension-positive damper force pulls the sprung side down in
    extension). ``f_low``/``f_high`` are the algebraic min/max of the two Table 3 curves, which
    also handles the two places the table does not order them: compression (see
    :func:`cvd_paper_curves`) and ``0 < Δl̇ < 5.4`` mm/s, where the soft fit's constant 37 N
    exceeds the hard fit's ``8500 Δl̇``. Both curves are passive (``f · v_rel <= 0``): every
    Table 3 piece has the sign of ``Δl̇`` on its interval.

    Returns
    -------
    f_low, f_high : ndarray
        Bounds in N, ``f_low <= f_high``; for ``v_rel > 0`` both ``<= 0``, for ``v_rel < 0`` both
        ``>= 0``; both 0 at ``v_rel = 0``.
    """
    return _ordered(*cvd_curves(np.asarray(v_rel, dtype=float), params))


def _ordered(a: FloatArray, b: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Elementwise ``(min, max)`` of two curves."""
    return np.minimum(a, b), np.maximum(a, b)


def cvd_project(
    f_des: ArrayLike, v_rel: ArrayLike, params: CVDParams | None = None
) -> tuple[FloatArray, BoolArray, BoolArray]:
    """Seed 001 eq (55): project a desired force onto the CVD's feasible interval.

    Eq (55) (``f_s = f_s^*`` above the maximum, ``u_s`` between, ``f_{s*}`` below the minimum) is a
    clip onto ``[f_low, f_high]`` of :func:`cvd_force_bounds`. A desired force that would inject
    power lands on the bound nearest zero (usually the soft curve).

    Returns
    -------
    f : ndarray
        Feasible force, N (module sign).
    passivity_violation : ndarray of bool
        ``f_des · v_rel > 0``.
    saturated : ndarray of bool
        Passive ``f_des`` outside ``[f_low, f_high]``.
    """
    f_des, v = np.broadcast_arrays(np.asarray(f_des, dtype=float), np.asarray(v_rel, dtype=float))
    return _project(f_des, v, *cvd_force_bounds(v, params))


def _project(
    f_des: FloatArray, v: FloatArray, lo: FloatArray, hi: FloatArray
) -> tuple[FloatArray, BoolArray, BoolArray]:
    """:func:`cvd_project` onto the given bounds ``[lo, hi]``."""
    with np.errstate(over="ignore", invalid="ignore"):
        violation = f_des * v > 0
    saturated = ~violation & ((f_des < lo) | (f_des > hi))
    return np.clip(f_des, lo, hi), violation, saturated


class CVD:
    """Batched continuously variable damper of seed 001 (Table 3 curves, eq (55)).

    The device state is the valve **hardness** ``h ∈ [0, 1]``: the force at stroke rate ``v`` is
    ``f = f_soft(v) + h (f_hard(v) − f_soft(v))`` — ``h = 1`` the 0 A (hardest) curve, ``h = 0`` the
    1.6 A (softest) one; intermediate currents are interpolated linearly between the two measured
    curves (seed 001 maps force to current through its own look-up, not published). As for
    :class:`SemiActiveDamper`, lag and delay act on the valve setting ``h``, and the force follows
    the current stroke rate, so it always lies on or between the two curves.

    One control step: command → target ``h`` at the current ``v_rel`` (a desired force projected
    by eq (55) and converted to ``h``; or ``h`` directly, clipped to [0, 1]) → delay, lag → force.
    Where the two curves coincide (``v_rel = 0``) a force defines no ``h``: the previous target
    is kept.

    Parameters
    ----------
    params : CVDParams or None
        Fit range of Table 3 (default :class:`CVDParams`).
    num_envs, n_actuators : int
        Batch shape.
    lag_s, delay_s, dt_s : float
        Valve dynamics, see :class:`ActuatorDynamics` (default none, as in seed 001 Sect. 4.5).
    h_initial : float
        Hardness before the first step, in [0, 1].
    """

    #: Name and unit of ``ActuatorOutput.setting`` (for labels).
    setting_label: ClassVar[tuple[str, str]] = ("hardness", "")

    def __init__(
        self,
        params: CVDParams | None = None,
        *,
        num_envs: int = 1,
        n_actuators: int = 1,
        lag_s: float = 0.0,
        delay_s: float = 0.0,
        dt_s: float | None = None,
        h_initial: float = 0.0,
    ) -> None:
        if params is not None and not isinstance(params, CVDParams):
            raise ValueError(f"params must be a CVDParams or None, got {type(params).__name__}")
        self.params = CVDParams() if params is None else params
        self.shape = _shape(num_envs, n_actuators)
        check_range("h_initial", h_initial, 0.0, 1.0)
        self.h_initial = float(h_initial)
        self.dynamics = ActuatorDynamics(lag_s, delay_s, dt_s, self.shape, self.h_initial)
        self._h_target = np.full(self.shape, self.h_initial)
        self._h = np.full(self.shape, self.h_initial)

    @property
    def hardness(self) -> FloatArray:
        """Hardness applied in the last step (a copy)."""
        return self._h.copy()

    def reset(self, h_initial: ArrayLike | None = None, mask: ArrayLike | None = None) -> None:
        """Steady state at ``h_initial`` (default: the constructor's) for the rows in ``mask``."""
        h0 = _batch("h_initial", self.h_initial if h_initial is None else h_initial, self.shape)
        if np.any(h0 < 0) or np.any(h0 > 1):
            raise ValueError(f"h_initial must lie in [0, 1], got {h_initial!r}")
        rows = _row_mask(mask, self.shape[0])
        self.dynamics.reset(h0, rows)
        self._h_target[rows] = h0[rows]
        self._h[rows] = h0[rows]

    def step_force(self, f_des: ArrayLike, v_rel: ArrayLike) -> ActuatorOutput:
        """Track a desired force ``f_des`` (N) at stroke rate ``v_rel`` (m/s) (eq (55))."""
        f_des = _batch("f_des", f_des, self.shape)
        v = _batch("v_rel", v_rel, self.shape)
        curves = cvd_curves(v, self.params)
        hard, soft = curves
        f_proj, violation, saturated = _project(f_des, v, *_ordered(hard, soft))
        span = hard - soft
        defined = np.abs(span) > CVD_SPAN_EPS
        h = np.where(defined, (f_proj - soft) / np.where(defined, span, 1.0), self._h_target)
        return self._apply(np.clip(h, 0.0, 1.0), curves, violation, saturated)

    def step_hardness(self, h_cmd: ArrayLike, v_rel: ArrayLike) -> ActuatorOutput:
        """Apply a hardness command ``h_cmd`` (0 softest … 1 hardest), clipped to [0, 1].

        Every hardness is passive, so ``passivity_violation`` is all ``False``; ``saturated`` marks
        commands outside [0, 1].
        """
        h_cmd = _batch("h_cmd", h_cmd, self.shape)
        v = _batch("v_rel", v_rel, self.shape)
        saturated = (h_cmd < 0) | (h_cmd > 1)
        return self._apply(np.clip(h_cmd, 0.0, 1.0), cvd_curves(v, self.params),
                           np.zeros(self.shape, bool), saturated)

    def _apply(
        self, h_cmd: FloatArray, curves: tuple[FloatArray, FloatArray], violation: BoolArray,
        saturated: BoolArray,
    ) -> ActuatorOutput:
        """Advance the valve to ``h_cmd``; ``curves`` = (hard, soft) at this step's stroke rate."""
        self._h_target = np.array(h_cmd, dtype=float)
        self._h = np.clip(self.dynamics.step(h_cmd), 0.0, 1.0)
        return ActuatorOutput(self._force(*curves), self._h.copy(), violation, saturated)

    def force_at(self, v_rel: ArrayLike) -> FloatArray:
        """Force (N) at stroke rate ``v_rel`` with the current hardness (held within a step)."""
        return self._force(*cvd_curves(np.asarray(v_rel, dtype=float), self.params))

    def _force(self, hard: FloatArray, soft: FloatArray) -> FloatArray:
        """Force (N) between the curves ``hard`` and ``soft`` at the current hardness."""
        # Written as a convex combination so the result stays inside [f_low, f_high] in floats.
        force = (1.0 - self._h) * soft + self._h * hard
        return np.clip(force, *_ordered(hard, soft))

    def damping_slope_range(self) -> tuple[float, float]:
        """Least and greatest ``−∂f/∂v_rel`` (N·s/m) of any hardness at any stroke rate: the
        slopes of the Table 3 curves (``f`` interpolates them, so its slope lies between
        theirs) over the fit range, beyond which they continue along their end tangents."""
        edges = (_V_B_COMP, 0.0, np.nextafter(0.0, 1.0), _V_B_EXT, np.nextafter(_V_B_EXT, 1.0))
        v = np.r_[np.linspace(self.params.v_fit_low, self.params.v_fit_high, 4001), edges]
        slopes = _table3(v)[1]  # paper sign: ∂F/∂Δl̇ = −∂f/∂v_rel
        return float(slopes.min()), float(slopes.max())


# --------------------------------------------------------------------------------------------
# Active actuator
# --------------------------------------------------------------------------------------------


class ActiveActuator:
    """Batched force actuator with saturation ``|f| <= f_max`` and optional lag and delay.

    The command is clipped to ``[−f_max, f_max]`` and then delayed and lagged
    (:class:`ActuatorDynamics`, acting on the force: motor or servo-valve dynamics), so the output
    stays within the limit. Seed 002 assumes an ideal actuator (infinite bandwidth, Sect. IV; no
    force limit given): ``f_max=None`` and no dynamics reproduce it. An active actuator may inject
    power, so ``passivity_violation`` is always ``False``.

    Parameters
    ----------
    f_max : float or None
        Force limit, N, ``> 0``; ``None`` for no limit.
    num_envs, n_actuators : int
        Batch shape.
    lag_s, delay_s, dt_s : float
        Actuator dynamics, see :class:`ActuatorDynamics` (default none).
    """

    #: Name and unit of ``ActuatorOutput.setting`` (for labels).
    setting_label: ClassVar[tuple[str, str]] = ("u", "N")

    def __init__(
        self,
        f_max: float | None = None,
        *,
        num_envs: int = 1,
        n_actuators: int = 1,
        lag_s: float = 0.0,
        delay_s: float = 0.0,
        dt_s: float | None = None,
    ) -> None:
        if f_max is not None:
            check_positive("f_max", f_max)
        self.f_max = None if f_max is None else float(f_max)
        self.shape = _shape(num_envs, n_actuators)
        self.dynamics = ActuatorDynamics(lag_s, delay_s, dt_s, self.shape, 0.0)
        self._force = np.zeros(self.shape)

    def reset(self, f_initial: ArrayLike = 0.0, mask: ArrayLike | None = None) -> None:
        """Steady state at ``f_initial`` (N, within the limit) for the rows in ``mask``."""
        f0 = _batch("f_initial", f_initial, self.shape)
        if self.f_max is not None and np.any(np.abs(f0) > self.f_max):
            raise ValueError(f"f_initial must lie in [-f_max, f_max] = [{-self.f_max}, "
                             f"{self.f_max}] N, got {f_initial!r}")
        rows = _row_mask(mask, self.shape[0])
        self.dynamics.reset(f0, rows)
        self._force[rows] = f0[rows]

    def step(self, f_des: ArrayLike) -> ActuatorOutput:
        """Apply a desired force ``f_des`` (N, module sign)."""
        f_des = _batch("f_des", f_des, self.shape)
        if self.f_max is None:
            f_cmd, saturated = np.array(f_des, dtype=float), np.zeros(self.shape, bool)
        else:
            f_cmd = np.clip(f_des, -self.f_max, self.f_max)
            saturated = np.abs(f_des) > self.f_max
        force = self.dynamics.step(f_cmd)
        if self.f_max is not None:
            force = np.clip(force, -self.f_max, self.f_max)  # round-off of the lag only
        self._force = force
        return ActuatorOutput(force, force.copy(), np.zeros(self.shape, bool), saturated)

    @property
    def force(self) -> FloatArray:
        """Force held over the current step, N (a copy)."""
        return self._force.copy()

    def damping_slope_range(self) -> tuple[float, float]:
        """``−∂f/∂v_rel`` (N·s/m): an active force does not depend on the stroke rate."""
        return 0.0, 0.0

    def force_at(self, v_rel: ArrayLike, rows: ArrayLike | None = None) -> FloatArray:
        """Force (N) of the last step of every row or of the rows selected by ``rows``: an
        active force does not depend on the stroke rate.

        Shaped like ``v_rel``, which may carry leading axes (e.g. substeps).
        """
        force = self._force if rows is None else self._force[rows]
        shape = np.shape(v_rel)
        if shape == force.shape:
            return force.copy()
        return force + np.zeros(shape)  # cheaper than np.broadcast_to on small arrays
