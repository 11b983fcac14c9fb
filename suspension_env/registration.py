"""The declaration of an environment, and the one registry every id-driven tool reads.

Each env module of :mod:`suspension_env.envs` declares its ids in a module-level
``ENV_SPECS``: a tuple of :class:`EnvDeclaration` (id, entry points, evaluation suites).
``import suspension_env`` registers every declaration it finds there with Gymnasium, and
:data:`suspension_env.ENV_IDS`, the evaluation suites (:mod:`suspension_env.evaluation`), the
baselines' applicability (from each env's controller spec) and the leaderboard follow from this
registry. :func:`register_env` adds another env at run time (a user's variant, a test's);
:func:`unregister_env` removes it again.
"""

from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import gymnasium as gym


@dataclass(frozen=True)
class ScenarioGrid:
    """Every road × speed with ``seeds_per_cell`` consecutive seeds, one block of a suite.

    The block's seeds start at the suite's start (test 10 000, validation 50 000) plus
    ``seed_offset`` and run on consecutively over its cells.
    """

    roads: tuple[str, ...]
    speeds_kmh: tuple[float, ...]
    seeds_per_cell: int = 1
    seed_offset: int = 0
    duration_s: float = 10.0

    def __post_init__(self) -> None:
        for name in ("roads", "speeds_kmh"):
            value = getattr(self, name)
            if not isinstance(value, tuple) or not value:
                raise ValueError(f"ScenarioGrid.{name} must be a non-empty tuple, got {value!r}")
        if not all(isinstance(r, str) for r in self.roads):
            raise TypeError(f"ScenarioGrid.roads must hold road names (str), got {self.roads!r}")
        for name, low in (("seeds_per_cell", 1), ("seed_offset", 0)):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < low:
                raise ValueError(f"ScenarioGrid.{name} must be an integer >= {low}, got "
                                 f"{value!r}")
        if not self.duration_s > 0:
            raise ValueError(f"ScenarioGrid.duration_s must be > 0, got {self.duration_s!r}")


@dataclass(frozen=True)
class EnvDeclaration:
    """One registered environment.

    ``id``: the Gymnasium id (``"namespace/Name-vN"``); ``entry_point`` and
    ``vector_entry_point``: ``"module:Class"`` (or the classes) of the single and the vector env;
    ``suites``: the blocks (:class:`ScenarioGrid`) of its test and validation suites, the smoke
    suite being one 2 s class C scenario at the first block's first speed (an env without blocks
    has no suites: :func:`suspension_env.evaluation.get_suite` refuses it); ``kwargs``: default
    keyword arguments of ``gym.make`` (e.g. ``speed_kmh``); ``order``: position in
    :data:`suspension_env.ENV_IDS` (ties keep the order of registration);
    ``unseen_speed_kmh``: a speed above every speed of the suites and of the env's default
    range, where the generalisation's ``unseen_speed`` shift drives them
    (:mod:`agents.generalisation`; ``None``: that shift is refused on this env).
    """

    id: str
    entry_point: Any
    vector_entry_point: Any = None
    suites: tuple[ScenarioGrid, ...] = ()
    kwargs: Mapping[str, Any] = field(default_factory=dict)
    order: int = 1000
    unseen_speed_kmh: float | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.id, str) or "/" not in self.id or not self.id.split("/")[-1]:
            raise ValueError(f"EnvDeclaration.id must be a namespaced id 'namespace/Name-v0', "
                             f"got {self.id!r}")
        for name in ("entry_point", "vector_entry_point"):
            value = getattr(self, name)
            if isinstance(value, str) and ":" not in value:
                raise ValueError(f"EnvDeclaration.{name} must be 'module:Class', got {value!r}")
        if self.entry_point is None:
            raise ValueError("EnvDeclaration.entry_point is required ('module:Class')")
        if not isinstance(self.suites, tuple) or not all(
                isinstance(g, ScenarioGrid) for g in self.suites):
            raise TypeError(f"EnvDeclaration.suites must be a tuple of ScenarioGrid, got "
                            f"{self.suites!r}")
        fastest = max((s for grid in self.suites for s in grid.speeds_kmh), default=0.0)
        if self.unseen_speed_kmh is not None and not self.unseen_speed_kmh > fastest:
            raise ValueError(f"EnvDeclaration.unseen_speed_kmh must lie above every suite speed "
                             f"(> {fastest} km/h), got {self.unseen_speed_kmh!r}")
        object.__setattr__(self, "kwargs", MappingProxyType(dict(self.kwargs)))


_DECLARATIONS: dict[str, EnvDeclaration] = {}
#: Incremented at every change of the registry (caches keyed on it stay valid).
_VERSION = [0]


def _gym_register(decl: EnvDeclaration) -> None:
    # No registered max_episode_steps: an episode lasts ``duration_s`` (the env truncates
    # itself after round(duration_s / control_dt) steps), whatever control_dt.
    gym.register(id=decl.id, entry_point=decl.entry_point,
                 vector_entry_point=decl.vector_entry_point, kwargs=dict(decl.kwargs))


def register_env(declaration: EnvDeclaration) -> EnvDeclaration:
    """Register ``declaration`` with Gymnasium and with the suites, baselines and leaderboard.

    Raises ``ValueError`` if the id is registered already (with Gymnasium or here).
    """
    if not isinstance(declaration, EnvDeclaration):
        raise TypeError(f"declaration must be an EnvDeclaration, got "
                        f"{type(declaration).__name__}")
    if declaration.id in _DECLARATIONS or declaration.id in gym.registry:
        raise ValueError(f"env id {declaration.id!r} is registered already; "
                         f"unregister_env it first")
    _gym_register(declaration)
    _DECLARATIONS[declaration.id] = declaration
    _VERSION[0] += 1
    return declaration


def unregister_env(env_id: str) -> None:
    """Remove ``env_id`` (registered by :func:`register_env` or an env module) everywhere."""
    if env_id not in _DECLARATIONS:
        raise ValueError(f"env_id must be one of {list(env_ids())}, got {env_id!r}")
    del _DECLARATIONS[env_id]
    gym.registry.pop(env_id, None)
    _VERSION[0] += 1


def env_ids() -> tuple[str, ...]:
    """Every registered id, in declaration order (:attr:`EnvDeclaration.order`)."""
    decls = list(_DECLARATIONS.values())
    return tuple(d.id for d in sorted(decls, key=lambda d: d.order))


def declaration(env_id: str) -> EnvDeclaration:
    """The :class:`EnvDeclaration` of ``env_id``; ``ValueError`` naming the registered ids."""
    try:
        return _DECLARATIONS[env_id]
    except KeyError:
        raise ValueError(f"env_id must be one of {list(env_ids())}, got {env_id!r}") from None


def version() -> int:
    """A number that changes whenever an env is registered or removed."""
    return _VERSION[0]


def register_package_envs(package: str = "suspension_env.envs") -> None:
    """Register the ``ENV_SPECS`` of every module of ``package`` (not registered yet)."""
    pkg = importlib.import_module(package)
    for info in pkgutil.iter_modules(pkg.__path__):
        module = importlib.import_module(f"{package}.{info.name}")
        for decl in getattr(module, "ENV_SPECS", ()):
            if decl.id not in _DECLARATIONS:
                register_env(decl)


__all__ = ["EnvDeclaration", "ScenarioGrid", "declaration", "env_ids", "register_env",
           "register_package_envs", "unregister_env", "version"]
