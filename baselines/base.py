"""The interface every reference controller implements: stable-baselines3's ``predict``.

A controller is built from an environment — from its :class:`~suspension_env.envs.spec.
ControllerSpec` (``self.spec``: its linear model, parameters, control period, observation mode
and action map — never from copied constants nor the env's internals) and then acts on that env's
observations, single ``(d,)`` or batched ``(N, d)``, so ``stable_baselines3.common.evaluation.
evaluate_policy`` and the project's own evaluation rank baselines and agents alike.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from suspension_env.devices import SemiActiveDamperParams
from suspension_env.envs.base import SuspensionEnv, SuspensionVectorEnv
from suspension_env.envs.spec import ControllerSpec, default_spec
from suspension_env.rollout import episode_steps  # noqa: F401  (re-exported, public name)

Array = np.ndarray


def suspension_env_of(env: Any) -> SuspensionEnv | SuspensionVectorEnv:
    """The suspension-env environment behind ``env`` (wrappers removed)."""
    inner = env.unwrapped if isinstance(env, gym.Env | gym.vector.VectorEnv) else env
    if not isinstance(inner, SuspensionEnv | SuspensionVectorEnv):
        raise TypeError(f"env must be a suspension-env environment (gymnasium.make('suspension/"
                        f"…')), got {type(env).__name__}")
    return inner


def spec_of(env: Any) -> ControllerSpec:
    """The :class:`~suspension_env.envs.spec.ControllerSpec` of ``env`` (wrappers removed), or
    ``env`` itself when it is one (the applicability rules read a spec without an env)."""
    if isinstance(env, ControllerSpec):
        return env
    return suspension_env_of(env).controller_spec


def damper_of(spec: ControllerSpec) -> SemiActiveDamperParams:
    """The coefficient damper of ``spec``'s env (its range and passivity rule); ``ValueError``
    naming the env where it has none (an active car, the Macpherson CVD)."""
    if spec.damper is None:
        raise ValueError(f"{spec.env_id} has no coefficient damper (device {spec.device!r})")
    return spec.damper


class Controller(ABC):
    """Base of the reference controllers.

    Subclasses implement :meth:`act` on a batch of observations. Stateful controllers (observers,
    filters) keep one state per row of the batch and reset the rows whose ``episode_start`` is
    true, as SB3's recurrent policies do.

    Class attributes
    ----------------
    name : registry name.
    env_ids : registered env ids the controller is designed for (``None``: any).
    needs_state : True if the controller reads the full plant state (``observation="state"``).
    action_modes : env action modes it can command.
    """

    name: ClassVar[str]
    env_ids: ClassVar[tuple[str, ...] | None] = None
    needs_state: ClassVar[bool] = False
    action_modes: ClassVar[tuple[str, ...]] = ("damping", "force")

    @classmethod
    def applies_to(cls, env_id: str, observation: str = "sensors",
                   action_mode: str | None = None) -> bool:
        """True if the controller can drive ``env_id`` with that observation (and action mode;
        ``None``: some mode it supports).

        Decided from the env's :class:`~suspension_env.envs.spec.ControllerSpec` in that
        configuration (:func:`~suspension_env.envs.spec.default_spec`: plant and device kind,
        action modes, observation names) by :meth:`_supports`, so an env registered later is
        offered every controller its spec admits; ``env_ids`` restricts a controller designed
        for particular envs (a paper's tuned design) to those."""
        if (cls.env_ids is not None and env_id not in cls.env_ids) or (
                cls.needs_state and observation != "state"):
            return False
        modes = cls.action_modes if action_mode is None else (action_mode,)
        for mode in modes:
            if mode not in cls.action_modes:
                continue
            spec = default_spec(env_id, observation, mode)
            if spec is not None and cls._supports(spec):
                return True
        return False

    @classmethod
    def _supports(cls, spec: ControllerSpec) -> bool:
        """Finer applicability than ``env_ids`` / ``needs_state`` / ``action_modes``: whether
        the controller can drive an env described by ``spec`` (its configuration included)."""
        return True

    @classmethod
    def configuration(cls, env_id: str) -> dict[str, str] | None:
        """The first configuration in which the controller drives ``env_id``, as ``make``
        arguments: its sensors if it can, else the full state, in its first action mode that
        applies (the leaderboard ranks it so); ``None`` where it does not apply."""
        for observation in ("sensors", "state"):
            modes = [m for m in cls.action_modes if cls.applies_to(env_id, observation, m)]
            if modes:
                return {"observation": observation, "action_mode": modes[0]}
        return None

    @classmethod
    def designed_for(cls) -> str:
        """Where the controller applies, in words (for error messages)."""
        return str(list(cls.env_ids)) if cls.env_ids is not None else "any env"

    @classmethod
    def applicable_ids(cls) -> list[str]:
        """The registered env ids the controller applies to in some configuration."""
        import suspension_env

        return [i for i in suspension_env.ENV_IDS
                if any(cls.applies_to(i, o) for o in ("sensors", "state"))]

    @classmethod
    def tuned_kwargs(cls, env_id: str) -> dict[str, Any]:
        """Keyword arguments of ``make`` tuned for ``env_id`` on training roads (never on an
        evaluation suite), which the leaderboard passes when it builds the controller; ``{}``
        for a controller with nothing to tune (see :mod:`baselines.tuning`)."""
        return {}

    def __init__(self, env: Any) -> None:
        self.env = suspension_env_of(env)
        #: What the controller may know about its env (:class:`~suspension_env.envs.spec.
        #: ControllerSpec`): names, action mode and map, periods, linear model, bounds.
        self.spec: ControllerSpec = self.env.controller_spec
        self.env_id = self.spec.env_id
        config = self.spec
        if self.needs_state and config.observation != "state":
            raise ValueError(f"{self.name} reads the full state: make the env with "
                             f"observation='state' (got {config.observation!r})")
        if config.action_mode not in self.action_modes:
            raise ValueError(f"{self.name} commands action_mode in {list(self.action_modes)}, "
                             f"the env has {config.action_mode!r}")
        if not self.applies_to(self.env_id, config.observation, config.action_mode):
            raise ValueError(f"{self.name} does not apply to {self.env_id} with observation="
                             f"{config.observation!r}, action_mode={config.action_mode!r}; it "
                             f"is designed for {self.designed_for()} (registered: "
                             f"{self.applicable_ids()})")
        self.n_actuators = self.spec.n_actuators
        self._batch: int | None = None

    def reset(self) -> None:
        """Forget every row's internal state."""
        self._batch = None

    def _reset_rows(self, rows: Array) -> None:  # noqa: B027 - stateless controllers do nothing
        """Reset the internal state of ``rows`` (bool mask); stateless controllers do nothing."""

    def _allocate(self, n: int) -> None:  # noqa: B027 - stateless controllers do nothing
        """Allocate internal state for a batch of ``n`` rows."""

    @abstractmethod
    def act(self, observation: Array) -> Array:
        """Actions (N, n_actuators) in [-1, 1] for a batch of observations (N, d)."""

    def commanded(self, action: Array) -> None:  # noqa: B027 - most controllers ignore it
        """The actions (N, n_actuators) actually sent after the latest :meth:`act`, where a
        wrapper (:mod:`baselines.guard`) overrode some rows. An observer that predicts with its
        own command re-predicts those rows with the one sent; stateless controllers ignore it."""

    def predict(
        self,
        observation: Any,
        state: Any = None,
        episode_start: Any = None,
        deterministic: bool = True,
    ) -> tuple[Array, Any]:
        """SB3's signature: ``(action, state)`` for one observation or a batch of them."""
        obs = np.asarray(observation, dtype=float)
        single = obs.ndim == 1
        batch = obs[None] if single else obs
        if self._batch != batch.shape[0]:
            self._batch = batch.shape[0]
            self._allocate(self._batch)
        if episode_start is not None:
            starts = np.asarray(episode_start, dtype=bool).reshape(-1)
            if starts.any():
                self._reset_rows(np.broadcast_to(starts, (len(batch),)))
        action = np.clip(self.act(batch), -1.0, 1.0).astype(np.float32)
        return (action[0] if single else action), state
