"""Suspension devices: turn a command into a feasible force, batched over ``(N, n_actuators)``.

One module per device, all implementing the :class:`Device` protocol the simulation core uses
(:mod:`~suspension_env.devices.base`, also the shared sign convention, the step output
:class:`ActuatorOutput`, the valve lag and delay :class:`ActuatorDynamics` and
:class:`SettingDevice`, the state machine of the two semi-active dampers):

- :mod:`~suspension_env.devices.semi_active` — :class:`SemiActiveDamper`, a damper of variable
  coefficient ``c ∈ [c_min, c_max]`` with Ahn et al. 2023's passivity rule (eqs (29)–(31)) or the
  clipped-optimal one; the ranges :func:`tractor_rear_damper` and :func:`passenger_car_damper`.
- :mod:`~suspension_env.devices.cvd` — :class:`CVD`, Sohn et al. 2004's continuously variable damper
  (Table 3 curves, eq (55)).
- :mod:`~suspension_env.devices.active` — :class:`ActiveActuator`, any force within ``±f_max``
  (Jeong et al. 2022 assumes an ideal actuator).

The formulas that turn an env's normalised action or a desired force into a device command
(eq (31), the eq (55) projection, the action scalings) live in :mod:`suspension_env.action_maps`,
shared with the baselines. ``suspension_env.actuators`` re-exports this package under its
earlier name.
"""

from suspension_env.action_maps import CVD_SPAN_EPS, semi_active_coefficient
from suspension_env.devices.active import ActiveActuator
from suspension_env.devices.base import (
    FORCE_LAWS,
    ActuatorDynamics,
    ActuatorOutput,
    Device,
    ForceLaw,
    SettingDevice,
)
from suspension_env.devices.cvd import (
    CVD,
    CVD_V_FIT_HIGH,
    CVD_V_FIT_LOW,
    CVDParams,
    cvd_curves,
    cvd_force_bounds,
    cvd_paper_curves,
    cvd_project,
)
from suspension_env.devices.semi_active import (
    DEFAULT_V_EPS,
    PASSENGER_CAR_C_MAX,
    PASSENGER_CAR_C_MIN,
    SEMI_ACTIVE_RULES,
    TRACTOR_REAR_C_CRIT,
    TRACTOR_REAR_C_MAX,
    TRACTOR_REAR_C_MIN,
    TRACTOR_REAR_M_EFF,
    SemiActiveDamper,
    SemiActiveDamperParams,
    passenger_car_damper,
    rear_mount_effective_mass,
    tractor_rear_damper,
)

__all__ = [
    "CVD",
    "CVD_SPAN_EPS",
    "CVD_V_FIT_HIGH",
    "CVD_V_FIT_LOW",
    "DEFAULT_V_EPS",
    "FORCE_LAWS",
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
    "Device",
    "ForceLaw",
    "SemiActiveDamper",
    "SemiActiveDamperParams",
    "SettingDevice",
    "cvd_curves",
    "cvd_force_bounds",
    "cvd_paper_curves",
    "cvd_project",
    "passenger_car_damper",
    "rear_mount_effective_mass",
    "semi_active_coefficient",
    "tractor_rear_damper",
]
