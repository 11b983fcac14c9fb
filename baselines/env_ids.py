"""The six shipped env ids, by hardware.

Which baselines apply to an env is not decided from these lists: each controller reads the
env's :class:`~suspension_env.envs.spec.ControllerSpec` (device and plant kind, action modes,
observation names; :meth:`baselines.base.Controller.applies_to`), so an env registered later is
offered what its spec admits. The names serve the designs that are one paper's own (Jeong et al.
2022's CMA-ES gains on its cars, :func:`baselines.classic.conventional_skyhook`) and the tests.
"""

from __future__ import annotations

TRACTOR = "suspension/TractorCabin-v0"
MACPHERSON = "suspension/Macpherson-v0"
QUARTER_CAR = "suspension/QuarterCar-v0"
QUARTER_CAR_SEMI_ACTIVE = "suspension/QuarterCarSemiActive-v0"
FULL_CAR = "suspension/FullCar-v0"
FULL_CAR_SEMI_ACTIVE = "suspension/FullCarSemiActive-v0"

#: Envs with an active force per corner.
ACTIVE_IDS = (QUARTER_CAR, FULL_CAR)
#: Envs with a semi-active device (Ahn et al. 2023's damper or Sohn et al. 2004's CVD).
SEMI_ACTIVE_IDS = (TRACTOR, MACPHERSON, QUARTER_CAR_SEMI_ACTIVE, FULL_CAR_SEMI_ACTIVE)
#: Semi-active envs whose damper stands on a wheel (groundhook and hybrid need one; the
#: tractor's rear mount stands on the 2.5 t tractor body, not on a wheel).
WHEEL_IDS = (MACPHERSON, QUARTER_CAR_SEMI_ACTIVE, FULL_CAR_SEMI_ACTIVE)

__all__ = ["ACTIVE_IDS", "FULL_CAR", "FULL_CAR_SEMI_ACTIVE", "MACPHERSON", "QUARTER_CAR",
           "QUARTER_CAR_SEMI_ACTIVE", "SEMI_ACTIVE_IDS", "TRACTOR", "WHEEL_IDS"]
