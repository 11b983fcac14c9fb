"""The registered env ids the baselines are designed for, by hardware.

Named here, not unpacked from ``suspension_env.ENV_IDS``, so registering another env does not
change what these names mean (nor break ``import baselines``).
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
#: Envs with a semi-active device (seed 000's damper or seed 001's CVD).
SEMI_ACTIVE_IDS = (TRACTOR, MACPHERSON, QUARTER_CAR_SEMI_ACTIVE, FULL_CAR_SEMI_ACTIVE)
#: Semi-active envs whose damper stands on a wheel (groundhook and hybrid need one; the
#: tractor's rear mount stands on the 2.5 t tractor body, not on a wheel).
WHEEL_IDS = (MACPHERSON, QUARTER_CAR_SEMI_ACTIVE, FULL_CAR_SEMI_ACTIVE)

__all__ = ["ACTIVE_IDS", "FULL_CAR", "FULL_CAR_SEMI_ACTIVE", "MACPHERSON", "QUARTER_CAR",
           "QUARTER_CAR_SEMI_ACTIVE", "SEMI_ACTIVE_IDS", "TRACTOR", "WHEEL_IDS"]
