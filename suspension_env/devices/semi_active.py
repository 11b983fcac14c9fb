"""Semi-active damper of variable coefficient, Ahn et al. 2023 eqs (29)–(31), and its two ranges.

:class:`SemiActiveDamper` is a damper of coefficient ``c ∈ [c_min, c_max]`` (``f = −c · v_rel``,
eq (30)); a desired force becomes a coefficient by the passivity rule of eq (31)
(:func:`~suspension_env.action_maps.semi_active_coefficient`: ``"hold"`` keeps the previous
coefficient ``c_pre``, ``"clip"`` falls back to ``c_min``, the classic clipped-optimal rule).
Range factories: :func:`tractor_rear_damper` (Ahn et al. 2023 gives none, derived below) and
:func:`passenger_car_damper`. Sign convention: :mod:`suspension_env.devices.base`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike

from suspension_env.action_maps import semi_active_coefficient
from suspension_env.devices.base import (
    ActuatorOutput,
    BoolArray,
    FloatArray,
    ForceLaw,
    SettingDevice,
    batch_shape,
)
from suspension_env.validation import check_choice, check_nonnegative, check_positive

SEMI_ACTIVE_RULES = ("hold", "clip")

#: m/s. Below this stroke rate a desired force determines no coefficient (c = −f/v is undefined);
#: 1 µm/s is far below any LVDT-derived velocity resolution, so nothing physical is lost.
DEFAULT_V_EPS = 1e-6


@dataclass(frozen=True)
class SemiActiveDamperParams:
    """Range and passivity rule of a variable-coefficient damper (``f = −c · v_rel``, Ahn et al.
    2023 eq (30)).

    Attributes
    ----------
    c_min : float
        Softest coefficient, N·s/m, ``>= 0``.
    c_max : float
        Hardest coefficient, N·s/m, ``>= c_min`` and ``> 0``.
    rule : str
        What replaces a desired force that would inject power (``f_des · v_rel > 0``): ``"hold"``
        keeps the previous coefficient ``c_pre`` (Ahn et al. 2023 eq (31)); ``"clip"`` falls back to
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


class SemiActiveDamper(SettingDevice):
    """Batched semi-active damper: coefficient range, passivity rule, valve lag and delay.

    Pipeline of one control step (the controller's valve command passes through the valve
    controller delay and the valve dynamics; the force follows the *current* stroke rate), the
    state machine of :class:`~suspension_env.devices.base.SettingDevice`:

    1. command → target coefficient ``c_cmd`` at the current ``v_rel``: a desired force through
       :func:`~suspension_env.action_maps.semi_active_coefficient` (eq (31); ``c_pre`` is the
       previous *target*, i.e. the valve controller holds its last output), or a coefficient
       command clipped to ``[c_min, c_max]``;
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
        Valve dynamics, see :class:`~suspension_env.devices.base.ActuatorDynamics` (default:
        none).
    c_initial : float or None
        Coefficient before the first step, N·s/m, in ``[c_min, c_max]``; default ``c_min``.
    """

    setting_label: ClassVar[tuple[str, str]] = ("c", "N·s/m")
    force_law: ClassVar[ForceLaw] = "viscous"
    _initial_name: ClassVar[str] = "c_initial"
    _command_name: ClassVar[str] = "c_cmd"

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
        super().__init__(params.c_min, params.c_max,
                         params.c_min if c_initial is None else c_initial,
                         batch_shape(num_envs, n_actuators), lag_s, delay_s, dt_s)
        self.c_initial = self.initial  # N·s/m, the coefficient of a default reset

    def _range_text(self) -> str:
        lo, hi = self.setting_range
        return f"[c_min, c_max] = [{lo}, {hi}] N·s/m"

    #: Coefficient applied in the last step, N·s/m (a copy).
    coefficient = SettingDevice.setting

    def reset(self, c_initial: ArrayLike | None = None, mask: ArrayLike | None = None) -> None:
        """Steady state at ``c_initial`` (default: the constructor's) for the rows in ``mask``."""
        super().reset(c_initial, mask)

    def _target_for_force(self, f_des: FloatArray, v: FloatArray
                          ) -> tuple[FloatArray, FloatArray, BoolArray, BoolArray]:
        """Eq (31): :func:`~suspension_env.action_maps.semi_active_coefficient`, ``c_pre`` the
        previous target."""
        c_cmd, violation, saturated = semi_active_coefficient(f_des, v, self._target, self.params)
        return c_cmd, v, violation, saturated

    def step_coefficient(self, c_cmd: ArrayLike, v_rel: ArrayLike) -> ActuatorOutput:
        """Apply a coefficient command ``c_cmd`` (N·s/m), clipped to ``[c_min, c_max]``.

        A negative command would inject power (``−c v_rel² > 0`` for ``v_rel ≠ 0``) and is flagged
        as a passivity violation; like every out-of-range command it is clipped (no eq (31) rule:
        the command already names a coefficient).
        """
        return self.step_setting(c_cmd, v_rel)

    def _command_violation(self, command: FloatArray, v: FloatArray) -> BoolArray:
        with np.errstate(over="ignore", invalid="ignore"):
            return (-command * v) * v > 0

    def _at_rate(self, v: FloatArray) -> FloatArray:
        return v

    def _force(self, at_rate: FloatArray, setting: FloatArray) -> FloatArray:
        """``f = −c · v_rel`` (eq (30))."""
        with np.errstate(over="ignore"):
            return -setting * at_rate

    def damping_slope_range(self) -> tuple[float, float]:
        """Least and greatest ``−∂f/∂v_rel`` (N·s/m) the device can present: ``[c_min, c_max]``
        (the envs check the stability of their substep integration over it)."""
        return float(self.params.c_min), float(self.params.c_max)


# Tractor rear mount (Ahn et al. 2023, Table 2)
# -----------------------------------------------------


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

    Parameters are Table 2 of Ahn et al. 2023: ``m_c`` (kg), ``I_c`` (kg·m²), ``L_cf``, ``L_cr``
    (m).
    """
    for name, v in (("m_c", m_c), ("I_c", I_c), ("L_cf", L_cf), ("L_cr", L_cr)):
        check_positive(name, v)
    return (I_c + m_c * L_cf**2) / (L_cf + L_cr) ** 2


_K_SR = 5608.0  # N/m, rear semi-active spring stiffness k_sr, Ahn et al. 2023 Table 2
#: kg, cabin mass at the rear mount (Table 2 numbers): (91.4 + 275·0.799²) / 1.466² ≈ 124.2 kg.
TRACTOR_REAR_M_EFF = rear_mount_effective_mass()
#: N·s/m, critical damping of the rear-mount mode: 2 √(k_sr m_eff) ≈ 1669 N·s/m (f_n ≈ 1.07 Hz).
TRACTOR_REAR_C_CRIT = 2.0 * math.sqrt(_K_SR * TRACTOR_REAR_M_EFF)
#: N·s/m, softest rear-mount setting: damping ratio 0.1 of the rear-mount mode ≈ 166.9 N·s/m.
TRACTOR_REAR_C_MIN = 0.1 * TRACTOR_REAR_C_CRIT
#: N·s/m, hardest rear-mount setting: damping ratio 8 of the rear-mount mode ≈ 13 354 N·s/m.
TRACTOR_REAR_C_MAX = 8.0 * TRACTOR_REAR_C_CRIT


def tractor_rear_damper(rule: str = "hold") -> SemiActiveDamperParams:
    """Coefficient range of the tractor's rear semi-active hydro-pneumatic mount (Ahn et al. 2023).

    Ahn et al. 2023 gives the rear spring (``k_sr = 5608`` N/m, Table 2) and shows the damping only
    as curves against valve current (Fig. 2, from its ref. [18]) without numbers, so the range is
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
        ``"hold"`` (Ahn et al. 2023 eq (31), default) or ``"clip"``.
    """
    return SemiActiveDamperParams(c_min=TRACTOR_REAR_C_MIN, c_max=TRACTOR_REAR_C_MAX, rule=rule)


#: N·s/m, softest passenger-car setting, ≈ the soft low-speed slope of the Sohn et al. 2004 CVD
#: (Table 3: 530 N·s/m in compression for −0.1 < Δl̇ < 0).
PASSENGER_CAR_C_MIN = 500.0
#: N·s/m, hardest passenger-car setting, ≈ the hard low-speed slope of the Sohn et al. 2004 CVD
#: (Table 3: 6700 N·s/m in compression, 8500 N·s/m in extension at Δl̇ → 0).
PASSENGER_CAR_C_MAX = 7000.0


def passenger_car_damper(rule: str = "clip") -> SemiActiveDamperParams:
    """Per-corner coefficient range of a passenger-car semi-active damper: 500–7000 N·s/m.

    Taken from the one measured car damper of the papers, the CVD of Sohn et al. 2004 (Table 3,
    low-speed slopes: soft 530 N·s/m, hard 6700–8500 N·s/m), rounded inward. It brackets the passive
    dampers of the papers (Jeong et al. 2022 Table 1: ``b_s = 3500`` N·s/m; Sohn et al. 2004:
    ``c_p = 2000`` N·s/m) and, for the Jeong et al. 2022 quarter car (``m_s/4 = 487.5`` kg,
    ``k_s = 35 000`` N/m, ``c_crit = 8261`` N·s/m), spans body-mode damping
    ratios 0.06 … 0.85 — from float to firmly damped.

    Parameters
    ----------
    rule : str
        ``"clip"`` (clipped-optimal, default for cars) or ``"hold"`` (Ahn et al. 2023 eq (31)).
    """
    return SemiActiveDamperParams(c_min=PASSENGER_CAR_C_MIN, c_max=PASSENGER_CAR_C_MAX, rule=rule)
