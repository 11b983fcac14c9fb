"""What every device shares: the :class:`Device` protocol, the step output, valve dynamics, the
input checks and :class:`SettingDevice`, the state machine of the two semi-active dampers.

Sign convention (every device module)
-------------------------------------
- ``v_rel`` (m/s) is the suspension stroke rate, positive in **extension**: the sprung side
  (cabin, car body) moves away from the unsprung side (tractor body, wheel). For the tractor of
  Ahn et al. 2023 this is ``ż_cr − ż_br`` of eqs (29)–(30); for the Macpherson strut of Sohn et al.
  2004 the strut-length rate ``L̇`` (``strut_vel`` of :mod:`suspension_env.plants.macpherson`), the
  rate Table 3 tabulates its forces against (written ``Δl̇`` there, extension positive).
- ``f`` (N) is the device force on the **sprung** side, positive **upward** (pushing the two sides
  apart); the unsprung side receives ``−f``. A passive damper gives ``f = −c · v_rel`` (Ahn et al.
  2023 eq (30): ``f_s = −c_sr (ż_cr − ż_br)`` enters the cabin heave eq (7) with a plus sign).
- Mechanical power delivered *into* the vehicle by the device is ``f · v_rel``; Ahn et al. 2023 eq
(29)
  defines the dissipated power ``P = −f_c (ż_cr − ż_br) = −f · v_rel``. A semi-active device must
  satisfy ``f · v_rel ≤ 0`` (``P ≥ 0``) at every instant; both damper classes guarantee it for any
  finite command, and report the commands that would have violated it (``passivity_violation``).

Every ``step_*`` method returns an :class:`ActuatorOutput`. Inputs broadcast to ``shape`` with numpy
rules (a per-environment value needs shape ``(N, 1)``); non-finite inputs raise ``ValueError``.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from typing import Any, ClassVar, Literal, NamedTuple, Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from suspension_env.validation import check_nonnegative, check_positive

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

#: How a held setting makes the force at a stroke rate (the law the compiled step of
#: ``envs/kernel.py`` applies at every substep): ``"viscous"`` ``f = −setting · v_rel`` (a
#: damping coefficient), ``"constant"`` ``f = setting`` (an active force), ``"nonlinear"`` the
#: CVD's Table 3 curves (hardness ``setting``).
ForceLaw = Literal["viscous", "constant", "nonlinear"]
FORCE_LAWS: tuple[ForceLaw, ...] = ("viscous", "constant", "nonlinear")


class ActuatorOutput(NamedTuple):
    """What a device produced in one control step; every array has the device's ``shape``.

    Attributes
    ----------
    force : ndarray of float
        Force on the sprung side, N, positive upward (module sign convention).
    setting : ndarray of float
        The device setting actually applied (after saturation, lag and delay): damping coefficient
        in N·s/m (:class:`~suspension_env.devices.SemiActiveDamper`), hardness fraction in [0, 1]
        (:class:`~suspension_env.devices.CVD`) or force in N
        (:class:`~suspension_env.devices.ActiveActuator`).
    passivity_violation : ndarray of bool
        The command asked for power injection (``f_des · v_rel > 0``, i.e. ``P < 0`` in Ahn et al.
        2023 eq (29)) and was replaced by the device's rule. Always ``False`` for the active
        actuator.
    saturated : ndarray of bool
        The command was passive but outside the reachable range (coefficient outside
        ``[c_min, c_max]``, force outside the CVD curves, ``|f| > f_max``) and was clipped.
    """

    force: FloatArray
    setting: FloatArray
    passivity_violation: BoolArray
    saturated: BoolArray


@runtime_checkable
class Device(Protocol):
    """What the simulation core needs from a device (batched over ``shape = (N, k)``).

    The core resets rows, asks the device's action map
    (:mod:`suspension_env.action_maps`) to turn an action into a command (or, for the reference
    hardware, holds :meth:`step_passive`), and hands the held :attr:`setting` and
    :attr:`force_law` to the compiled step, which applies the law at every physics substep
    (:meth:`force_at` is the same law in NumPy).
    """

    #: Batch shape ``(num_envs, n_actuators)``.
    shape: tuple[int, int]
    #: Name and unit of ``ActuatorOutput.setting`` (for labels).
    setting_label: ClassVar[tuple[str, str]]
    #: How the held setting makes the force (see :data:`ForceLaw`).
    force_law: ClassVar[ForceLaw]

    @property
    def setting(self) -> FloatArray:
        """The setting applied in the last step (a copy)."""
        ...

    def reset(self, *, mask: ArrayLike | None = None) -> None:
        """Put the rows in ``mask`` (all if ``None``) in steady state at the initial setting."""
        ...

    def step_passive(self, v_rel: ArrayLike) -> ActuatorOutput:
        """One step at the device's fixed passive setting: the softest one (``c_min``,
        hardness 0) or no force at all. What a reference run holds."""
        ...

    def force_at(self, v_rel: ArrayLike, rows: np.ndarray | None = None) -> FloatArray:
        """Force (N) at stroke rate ``v_rel`` with the held setting, of every row or of
        ``rows``; ``v_rel`` may carry leading axes (substeps)."""
        ...

    def damping_slope_range(self) -> tuple[float, float]:
        """Least and greatest ``−∂f/∂v_rel`` (N·s/m) the device can present (the envs check
        the stability of their substep integration over it, ``envs/stability.py``)."""
        ...


# --------------------------------------------------------------------------------------------
# Input handling
# --------------------------------------------------------------------------------------------


def batch(name: str, value: ArrayLike, shape: tuple[int, ...]) -> FloatArray:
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


def batch_shape(num_envs: int, n_actuators: int) -> tuple[int, int]:
    """``(num_envs, n_actuators)``, each an integer >= 1."""
    for name, v in (("num_envs", num_envs), ("n_actuators", n_actuators)):
        if isinstance(v, bool) or not isinstance(v, int | np.integer) or v < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {v!r}")
    return int(num_envs), int(n_actuators)


def row_mask(mask: ArrayLike | None, n_rows: int) -> BoolArray:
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

    Ahn et al. 2023 (Conclusions, point 2) names the two delays of a real semi-active mount: the
    valve controller (a transport delay) and the dynamics of the proportional valve (modelled here
    as a first-order lag ``τ ẏ = u − y``); Sohn et al. 2004 (Sect. 4.5) neglects its ≈300 Hz valve.
    Both are off by default, which makes :meth:`step` the identity.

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
        step = self.dt_s or 0.0  # 0 only where neither a lag nor a delay needs it (checked)
        self.delay_steps = 0 if delay_s == 0 else math.floor(delay_s / step + 0.5)
        self.alpha = 0.0 if lag_s == 0 else math.exp(-step / lag_s)
        self._buffer = np.zeros((self.delay_steps, *self.shape))
        self._head = np.zeros(1, dtype=np.int64)  # an array: the compiled step advances it
        self._y = np.zeros(self.shape)
        self.reset(initial)

    @property
    def effective_delay_s(self) -> float:
        """The delay actually implemented, ``delay_steps · dt_s``, in s."""
        return 0.0 if self.delay_steps == 0 else self.delay_steps * (self.dt_s or 0.0)

    @property
    def output(self) -> FloatArray:
        """The last value returned by :meth:`step` (a copy)."""
        return self._y.copy()

    def reset(self, value: ArrayLike = 0.0, mask: ArrayLike | None = None) -> None:
        """Put the selected rows in steady state at ``value`` (delay line and lag state)."""
        v = batch("value", value, self.shape)
        rows = row_mask(mask, self.shape[0])
        self._y[rows] = v[rows]
        if self.delay_steps:
            self._buffer[:, rows] = v[rows]

    def step(self, u: ArrayLike) -> FloatArray:
        """Advance one control step with command ``u`` and return the lagged, delayed value."""
        u = batch("u", u, self.shape)
        if self.delay_steps:
            head = int(self._head[0])
            delayed = self._buffer[head].copy()
            self._buffer[head] = u
            self._head[0] = (head + 1) % self.delay_steps
        else:
            delayed = u
        # u + a (y − u): exactly u when y == u, so a held command stays bit-exact.
        self._y = delayed + self.alpha * (self._y - delayed)
        return self._y.copy()


# --------------------------------------------------------------------------------------------
# The semi-active state machine
# --------------------------------------------------------------------------------------------


class SettingDevice(ABC):
    """A semi-active device whose state is a valve setting in ``[low, high]``.

    The one state machine of :class:`~suspension_env.devices.SemiActiveDamper` (setting: a
    damping coefficient) and :class:`~suspension_env.devices.CVD` (setting: a hardness
    fraction). One control step:

    1. command → target setting at the current ``v_rel`` (the subclass's ``step_force``: a
       desired force through its rule; or :meth:`step_setting`: a setting, clipped to the range);
    2. ``setting = ActuatorDynamics(target)`` (delay, then lag, acting on the setting; the clip
       afterwards only removes the lag's round-off, a convex combination);
    3. the force at the current stroke rate with that setting (the subclass's force law).

    Acting on the setting rather than on the force is what keeps the device passive whatever the
    command and the velocity history: every setting in the range gives a passive force.

    Subclasses define ``setting_label``, ``force_law``, the parameter names ``_initial_name``
    and ``_command_name`` (for error messages), :meth:`_range_text`, :meth:`_target_for_force`,
    :meth:`_command_violation`, :meth:`_at_rate` and :meth:`_force`.
    """

    setting_label: ClassVar[tuple[str, str]]
    force_law: ClassVar[ForceLaw]
    _initial_name: ClassVar[str]
    _command_name: ClassVar[str]

    def __init__(self, low: float, high: float, initial: float, shape: tuple[int, int],
                 lag_s: float, delay_s: float, dt_s: float | None) -> None:
        self.shape = shape
        #: ``(low, high)``: the settings the device can hold.
        self.setting_range = (low, high)
        self.initial = initial
        self._check_setting(self._initial_name, initial)
        self.dynamics = ActuatorDynamics(lag_s, delay_s, dt_s, shape, initial)
        self._target = np.full(shape, float(initial))
        self._setting = np.full(shape, float(initial))

    # ------------------------------------------------------------------------------ state
    def _check_setting(self, name: str, value: ArrayLike) -> FloatArray:
        s = batch(name, value, self.shape)
        lo, hi = self.setting_range
        if np.any(s < lo) or np.any(s > hi):
            raise ValueError(f"{name} must lie in {self._range_text()}, got values in "
                             f"[{s.min()}, {s.max()}]")
        return s

    @abstractmethod
    def _range_text(self) -> str:
        """The accepted range with its unit, for error messages."""

    @property
    def setting(self) -> FloatArray:
        """Setting applied in the last step (a copy)."""
        return self._setting.copy()

    @property
    def previous_target(self) -> FloatArray:
        """The last target setting (a copy): ``c_pre`` of Ahn et al. 2023 eq (31) on the damper."""
        return self._target.copy()

    def reset(self, initial: ArrayLike | None = None, mask: ArrayLike | None = None) -> None:
        """Steady state at ``initial`` (default: the constructor's) for the rows in ``mask``."""
        s0 = self._check_setting(self._initial_name, self.initial if initial is None else initial)
        rows = row_mask(mask, self.shape[0])
        self.dynamics.reset(s0, rows)
        self._target[rows] = s0[rows]
        self._setting[rows] = s0[rows]

    # ------------------------------------------------------------------------------- step
    def step_setting(self, command: ArrayLike, v_rel: ArrayLike) -> ActuatorOutput:
        """Apply a setting command at stroke rate ``v_rel`` (m/s), clipped to the range;
        ``saturated`` marks passive commands outside it."""
        cmd = batch(self._command_name, command, self.shape)
        v = batch("v_rel", v_rel, self.shape)
        violation = self._command_violation(cmd, v)
        lo, hi = self.setting_range
        saturated = ~violation & ((cmd < lo) | (cmd > hi))
        return self._apply(np.clip(cmd, lo, hi), self._at_rate(v), violation, saturated)

    def step_force(self, f_des: ArrayLike, v_rel: ArrayLike) -> ActuatorOutput:
        """Track a desired force ``f_des`` (N) at stroke rate ``v_rel`` (m/s) by the device's
        rule (:meth:`_target_for_force`)."""
        f_des = batch("f_des", f_des, self.shape)
        v = batch("v_rel", v_rel, self.shape)
        return self._apply(*self._target_for_force(f_des, v))

    def step_passive(self, v_rel: ArrayLike) -> ActuatorOutput:
        """One step at the softest setting (``low``): what the reference hardware holds."""
        return self.step_setting(np.full(np.shape(v_rel), self.setting_range[0]), v_rel)

    def _apply(self, target: FloatArray, at_rate: Any, violation: BoolArray,
               saturated: BoolArray) -> ActuatorOutput:
        """Advance the valve to ``target``; ``at_rate`` = :meth:`_at_rate` of this step's rate."""
        self._target = np.array(target, dtype=float)
        self._setting = np.clip(self.dynamics.step(target), *self.setting_range)
        return ActuatorOutput(self._force(at_rate, self._setting), self._setting.copy(),
                              violation, saturated)

    def force_at(self, v_rel: ArrayLike, rows: np.ndarray | None = None) -> FloatArray:
        """Force (N) at stroke rate ``v_rel`` with the held setting, of every row or of the rows
        selected by ``rows``.

        Within a control step the valve setting is held while the stroke rate changes: the envs
        call this at every physics substep (``v_rel`` may carry a leading substep axis).
        """
        setting = self._setting if rows is None else self._setting[rows]
        return self._force(self._at_rate(np.asarray(v_rel, dtype=float)), setting)

    @abstractmethod
    def _target_for_force(self, f_des: FloatArray, v: FloatArray
                          ) -> tuple[FloatArray, Any, BoolArray, BoolArray]:
        """The target setting for ``f_des`` at ``v``, :meth:`_at_rate` of ``v``, and the
        passivity-violation and saturation flags."""

    @abstractmethod
    def _command_violation(self, command: FloatArray, v: FloatArray) -> BoolArray:
        """Which setting commands would inject power at ``v``."""

    @abstractmethod
    def _at_rate(self, v: FloatArray) -> Any:
        """What the force law needs of the stroke rate ``v`` (computed once per step)."""

    @abstractmethod
    def _force(self, at_rate: Any, setting: FloatArray) -> FloatArray:
        """Force (N) of ``setting`` from :meth:`_at_rate`'s value."""
