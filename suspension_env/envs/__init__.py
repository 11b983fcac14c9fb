"""The Gymnasium environments: one single env and one batched vector env per registered id.

Each class docstring is that env's documentation (``help(suspension_env.envs.TractorCabinEnv)``);
:mod:`~suspension_env.envs.core` is the simulation they share, and
:mod:`~suspension_env.envs.definitions` what differs between the plants.
"""

from suspension_env.envs.full_car import (
    FullCarEnv,
    FullCarSemiActiveEnv,
    FullCarSemiActiveVectorEnv,
    FullCarVectorEnv,
)
from suspension_env.envs.macpherson_strut import MacphersonEnv, MacphersonVectorEnv
from suspension_env.envs.preview import (
    FullCarPreviewEnv,
    FullCarPreviewVectorEnv,
    QuarterCarPreviewEnv,
    QuarterCarPreviewVectorEnv,
)
from suspension_env.envs.quarter_car import (
    QuarterCarEnv,
    QuarterCarSemiActiveEnv,
    QuarterCarSemiActiveVectorEnv,
    QuarterCarVectorEnv,
)
from suspension_env.envs.tractor_cabin import TractorCabinEnv, TractorCabinVectorEnv

__all__ = [
    "FullCarEnv",
    "FullCarPreviewEnv",
    "FullCarPreviewVectorEnv",
    "FullCarSemiActiveEnv",
    "FullCarSemiActiveVectorEnv",
    "FullCarVectorEnv",
    "MacphersonEnv",
    "MacphersonVectorEnv",
    "QuarterCarEnv",
    "QuarterCarPreviewEnv",
    "QuarterCarPreviewVectorEnv",
    "QuarterCarSemiActiveEnv",
    "QuarterCarSemiActiveVectorEnv",
    "QuarterCarVectorEnv",
    "TractorCabinEnv",
    "TractorCabinVectorEnv",
]
