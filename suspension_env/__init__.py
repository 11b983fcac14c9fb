"""suspension-env: a Gymnasium benchmark for vehicle suspension control.

``import suspension_env`` registers the environments below (it needs neither torch nor
stable-baselines3):

==================================== ===================================== =====================
id                                   plant                                 actuator
==================================== ===================================== =====================
``suspension/TractorCabin-v0``       tractor half-car (seed 000)           rear semi-active mount
``suspension/Macpherson-v0``         nonlinear Macpherson strut (seed 001) CVD (Table 3, eq 55)
``suspension/QuarterCar-v0``         2-DOF quarter car (seed 002)          active force
``suspension/QuarterCarSemiActive-v0`` same                                semi-active damper
``suspension/FullCar-v0``            7-DOF full car (seed 002)             four active forces
``suspension/FullCarSemiActive-v0``  same                                  four semi-active dampers
==================================== ===================================== =====================

An episode lasts ``duration_s`` (default 10 s): the env truncates itself after
``round(duration_s / control_dt)`` control steps, so no ``max_episode_steps`` is registered.
``gymnasium.make(id, max_episode_steps=m)`` can still end it earlier (Gymnasium's
``TimeLimit``); the single env's ``info["metrics"]`` holds the episode's metrics at every step
(the episode so far), so they are there whichever of the two ends it.
"""

from typing import Any

from gymnasium.envs.registration import register

__version__ = "0.1.0"

ENV_IDS = (
    "suspension/TractorCabin-v0",
    "suspension/Macpherson-v0",
    "suspension/QuarterCar-v0",
    "suspension/QuarterCarSemiActive-v0",
    "suspension/FullCar-v0",
    "suspension/FullCarSemiActive-v0",
)

for _env_id, _module, _cls in (
    (ENV_IDS[0], "tractor_cabin", "TractorCabin"),
    (ENV_IDS[1], "macpherson_strut", "Macpherson"),
    (ENV_IDS[2], "quarter_car", "QuarterCar"),
    (ENV_IDS[3], "quarter_car", "QuarterCarSemiActive"),
    (ENV_IDS[4], "full_car", "FullCar"),
    (ENV_IDS[5], "full_car", "FullCarSemiActive"),
):
    # No registered max_episode_steps: an episode lasts ``duration_s`` (the env truncates
    # itself after round(duration_s / control_dt) steps), whatever control_dt.
    register(
        id=_env_id,
        entry_point=f"suspension_env.envs.{_module}:{_cls}Env",
        vector_entry_point=f"suspension_env.envs.{_module}:{_cls}VectorEnv",
    )


def controller_spec(env: Any) -> Any:
    """The :class:`~suspension_env.envs.spec.ControllerSpec` of a suspension-env environment
    (single or vector, wrapped or not): everything a controller may know about the env it drives.
    """
    from suspension_env.envs.base import SuspensionEnv, SuspensionVectorEnv

    inner = getattr(env, "unwrapped", env)
    if not isinstance(inner, SuspensionEnv | SuspensionVectorEnv):
        raise TypeError(f"env must be a suspension-env environment (gymnasium.make('suspension/"
                        f"…')), got {type(env).__name__}")
    return inner.controller_spec
