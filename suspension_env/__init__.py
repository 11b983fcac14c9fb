"""suspension-env: a Gymnasium benchmark for vehicle suspension control.

``import suspension_env`` registers the environments below (it needs neither torch nor
stable-baselines3):

==================================== ===================================== =====================
id                                   plant                                 actuator
==================================== ===================================== =====================
``suspension/TractorCabin-v0``       tractor half-car (Ahn et al. 2023)           rear semi-active
mount ``suspension/Macpherson-v0``         nonlinear Macpherson strut (Sohn et al. 2004) CVD (Table
3, eq 55) ``suspension/QuarterCar-v0``         2-DOF quarter car (Jeong et al. 2022)          active
force ``suspension/QuarterCarSemiActive-v0`` same                                semi-active damper
``suspension/FullCar-v0``            7-DOF full car (Jeong et al. 2022)             four active
forces ``suspension/FullCarSemiActive-v0``  same                                  four semi-active
dampers ==================================== =====================================
=====================

Each env module of :mod:`suspension_env.envs` declares its ids in ``ENV_SPECS``
(:class:`~suspension_env.registration.EnvDeclaration`: id, entry points, evaluation suites);
``ENV_IDS`` lists every registered id, and :func:`register_env` adds another (a variant, a
test's), which the suites, the baselines and the leaderboard then offer too.

An episode lasts ``duration_s`` (default 10 s): the env truncates itself after
``round(duration_s / control_dt)`` control steps, so no ``max_episode_steps`` is registered.
``gymnasium.make(id, max_episode_steps=m)`` can still end it earlier (Gymnasium's
``TimeLimit``); the single env's ``info["metrics"]`` holds the episode's metrics at every step
(the episode so far), so they are there whichever of the two ends it.
"""

from typing import Any

from suspension_env.registration import (
    EnvDeclaration,
    ScenarioGrid,
    register_env,
    register_package_envs,
    unregister_env,
)

__version__ = "0.1.0"


def __getattr__(name: str) -> Any:
    # ``ENV_IDS``: every registered id (the env modules' ``ENV_SPECS`` and ``register_env``),
    # read afresh so an env registered at run time is in it.
    if name == "ENV_IDS":
        from suspension_env.registration import env_ids

        return env_ids()
    raise AttributeError(f"module 'suspension_env' has no attribute {name!r}")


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


# Every env module of suspension_env.envs declares its ids (``ENV_SPECS``); register them all.
register_package_envs()

__all__ = ["ENV_IDS", "EnvDeclaration", "ScenarioGrid", "controller_spec", "register_env",
           "unregister_env"]
