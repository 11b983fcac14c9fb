"""Residual agents: a learned correction on top of a reference controller.

Residual reinforcement learning (Johannink et al., "Residual Reinforcement Learning for Robot
Control", ICRA 2019; Silver et al., "Residual Policy Learning", 2018) trains a policy whose
action is *added* to a fixed controller's: here one of the registered baselines
(:mod:`baselines`), built from the env as the leaderboard builds it. The env receives

    a = clip(a_base + scale · a_agent, −1, 1)

with ``a_base`` the controller's action on the env's observation and ``a_agent`` ∈ [−1, 1]
the agent's. The agent observes the env's observation followed by ``a_base`` (one column per
actuator), so it knows what it corrects. SB3 initialises a policy's mean action near 0, so
training starts from the controller's own ride and explores around it — the reason for the
method: the comfort a classical design already reaches is the starting point, not a target
the policy must first rediscover, and the end-stop behaviour of the base comes with it.

A run is residual when its hyperparameters hold ``residual: {controller: NAME, scale: S}``
(:class:`ResidualSettings`; ``suspension-bench train ppo ENV --params "residual:{controller:
skyhook, scale: 0.5}"``). Its env then takes the base controller's observation and action
mode (:meth:`baselines.base.Controller.configuration`), written into the run's
``env_kwargs``. Training wraps the SB3 env in :class:`ResidualVecEnv`; scoring and the
leaderboard run :class:`ResidualPolicy` (:func:`load_policy`), the same arithmetic on the
env's raw observations. The leaderboard ranks such an agent as its own row,
``<controller>+<ALGO>`` (``skyhook+PPO``), never as the controller's.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper
from stable_baselines3.common.vec_env.base_vec_env import VecEnvObs, VecEnvStepReturn

import baselines
from agents.shield import ShieldSettings, ShieldVecEnv
from baselines.base import Controller, spec_of
from suspension_env.validation import check_choice

#: The hyperparameter-entry key of a residual run (a run key, not a constructor argument).
RESIDUAL = "residual"
#: The accepted range of ``scale`` (a correction up to ±2, the whole [−1, 1] action and more).
SCALE_RANGE = (0.0, 2.0)


@dataclass(frozen=True)
class ResidualSettings:
    """The base controller (a :data:`baselines.REGISTRY` name, built with its
    ``tuned_kwargs``) and the scale of the agent's correction, in action units (0 < scale ≤
    2; 0.5: the agent moves the base action by at most ±0.5 of the normalised [−1, 1]
    action)."""

    controller: str
    scale: float = 0.5

    def __post_init__(self) -> None:
        check_choice("residual controller", self.controller, sorted(baselines.REGISTRY))
        low, high = SCALE_RANGE
        if not (isinstance(self.scale, int | float) and low < self.scale <= high):
            raise ValueError(f"residual scale must be a number in ({low}, {high}], "
                             f"got {self.scale!r}")

    @classmethod
    def from_hyperparams(cls, hp: Mapping[str, Any]) -> ResidualSettings | None:
        """The settings of a hyperparameter entry's ``residual`` key (``None`` without one);
        ``ValueError`` naming an unknown key or a bad value."""
        value = hp.get(RESIDUAL)
        if value is None:
            return None
        if not isinstance(value, Mapping) or "controller" not in value:
            raise ValueError(f"{RESIDUAL} must be a mapping with a controller (and scale), got "
                             f"{value!r}")
        unknown = sorted(set(value) - {"controller", "scale"})
        if unknown:
            raise ValueError(f"{RESIDUAL}: unknown key(s) {unknown}; accepted: controller, scale")
        return cls(str(value["controller"]), float(value.get("scale", cls.scale)))

    def as_dict(self) -> dict[str, Any]:
        return {"controller": self.controller, "scale": self.scale}

    def env_kwargs(self, env_id: str) -> dict[str, str]:
        """The observation and action mode the base controller drives ``env_id`` in;
        ``ValueError`` where it does not apply."""
        configuration = baselines.REGISTRY[self.controller].configuration(env_id)
        if configuration is None:
            raise ValueError(f"residual controller {self.controller!r} does not apply to "
                             f"{env_id}; available: {baselines.available(env_id)}")
        return configuration

    def base(self, env: Any) -> Controller:
        """The base controller built from ``env``, as the leaderboard builds it."""
        cls = baselines.REGISTRY[self.controller]
        return baselines.make(self.controller, env, **cls.tuned_kwargs(spec_of(env).env_id))

    def policy(self, agent: Any, env: Any) -> ResidualPolicy:
        """``agent`` (its correction) around the base controller built from ``env``."""
        return ResidualPolicy(agent, self.base(env), self.scale)


def combine(base_action: np.ndarray, correction: np.ndarray, scale: float) -> np.ndarray:
    """The action sent: the base's plus the scaled correction, clipped to [−1, 1]."""
    corrected = base_action + scale * np.clip(correction, -1.0, 1.0)
    return np.clip(corrected, -1.0, 1.0).astype(np.float32)


def tell_base(base: Controller, base_action: np.ndarray, sent: np.ndarray) -> None:
    """Tell ``base`` the action sent where it is not the base's own (an observer then predicts
    with what the plant received); with no row corrected, the base runs as it does alone."""
    if np.any(sent != base_action):
        base.commanded(np.asarray(sent, dtype=float).reshape(-1, base.n_actuators))


class ResidualPolicy:
    """A trained residual agent on the env's raw observations (SB3's ``predict``): the base
    controller acts, the agent reads the observation and that action, the env gets
    :func:`combine` of the two. ``commanded`` passes an override (the end-stop guard's) on to
    the base, whose observer then predicts with what was sent."""

    def __init__(self, agent: Any, base: Controller, scale: float) -> None:
        self.agent, self.base, self.scale = agent, base, scale

    def predict(self, observation: Any, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        obs = np.asarray(observation, dtype=np.float32)
        base_action, _ = self.base.predict(obs, episode_start=episode_start)
        correction, state = self.agent.predict(
            np.concatenate([obs, base_action], axis=-1), state, episode_start, deterministic)
        action = combine(base_action, correction, self.scale)
        tell_base(self.base, base_action, action)
        return action, state

    def commanded(self, action: np.ndarray) -> None:
        self.base.commanded(np.asarray(action, dtype=float).reshape(-1, self.base.n_actuators))


class ResidualVecEnv(VecEnvWrapper):
    """The training form of :class:`ResidualPolicy`: an SB3 env whose actions are the agent's
    corrections and whose observations end with the base controller's action.

    Wraps the suspension env itself (innermost: the history and the normalisation see the
    extended observation, as :class:`ResidualPolicy`'s agent does). A finished episode's
    ``terminal_observation`` ends with the base action of its last step (the base's state
    has moved on to the next episode by then)."""

    def __init__(self, venv: VecEnv, settings: ResidualSettings) -> None:
        self.settings = settings
        # the batched suspension env under the SB3 one (agents.vec_env.SuspensionSB3VecEnv)
        self.base = settings.base(getattr(venv.unwrapped, "venv", venv))
        n = self.base.n_actuators
        box = venv.observation_space
        assert isinstance(box, spaces.Box)
        space = spaces.Box(np.concatenate([box.low, -np.ones(n, np.float32)]),
                           np.concatenate([box.high, np.ones(n, np.float32)]), dtype=np.float32)
        super().__init__(venv, observation_space=space)
        self._base_action = np.zeros((venv.num_envs, n), np.float32)

    def reset(self) -> VecEnvObs:
        obs = np.asarray(self.venv.reset())
        self.base.reset()
        self._base_action, _ = self.base.predict(obs, episode_start=np.ones(len(obs), bool))
        return self._extend(obs)

    def step_async(self, actions: np.ndarray) -> None:
        sent = combine(self._base_action, np.asarray(actions), self.settings.scale)
        self.venv.step_async(sent)
        # what the env received: after the guard, where the run is shielded
        received = self.venv.sent if isinstance(self.venv, ShieldVecEnv) else None
        tell_base(self.base, self._base_action, sent if received is None else received)

    def step_wait(self) -> VecEnvStepReturn:
        obs, rewards, dones, infos = self.venv.step_wait()
        last = self._base_action
        self._base_action, _ = self.base.predict(obs, episode_start=dones)
        for i in np.flatnonzero(dones):
            if "terminal_observation" in infos[i]:
                infos[i]["terminal_observation"] = np.concatenate(
                    [infos[i]["terminal_observation"], last[i]]).astype(np.float32)
        return self._extend(np.asarray(obs)), rewards, dones, infos

    def _extend(self, obs: np.ndarray) -> np.ndarray:
        return np.concatenate([obs, self._base_action], axis=1).astype(np.float32)


def training_contact_rate(env_id: str, controller: str, env_kwargs: Mapping[str, Any],
                          batches: int = 4, rows: int = 64, seed: int = 10_000) -> float:
    """Mean end-stop contacts per episode of ``controller`` on a training distribution
    (``env_kwargs``: its speeds, classes and randomised parameters; the controller's own
    observation and action mode added): ``batches`` episodes of ``rows`` rows, batch ``k``
    seeded ``seed + rows·k``. The residual runs' cost limits are their base's rate where the
    YAML's limit is below it (docs/training.md)."""
    from suspension_env.rollout import rollout

    settings = ResidualSettings(controller)
    kwargs = {**env_kwargs, **settings.env_kwargs(env_id)}
    contacts = [rollout(env_id, make_policy=settings.base, num_envs=rows, env_kwargs=kwargs,
                        seed=seed + rows * k).info["metrics"]["endstop_contacts"]
                for k in range(batches)]
    return float(np.mean(contacts))


def load_policy(run_dir: Path | str, env: Any = None) -> Any:
    """A run folder's policy on ``env``: the trained agent
    (:meth:`agents.run_folder.TrainedAgent.load`), around its base controller built from
    ``env`` when the run is residual, inside its guard when it is shielded
    (:func:`run_policy`; ``ValueError`` if ``env`` is then missing)."""
    from agents.run_folder import TrainedAgent  # torch, only when agents are ranked

    agent = TrainedAgent.load(run_dir)
    hp = agent.config.get("hyperparams") or {}
    settings = ResidualSettings.from_hyperparams(hp)
    if env is None and settings is not None:
        raise ValueError(f"run folder {run_dir} is residual on {settings.controller}: its "
                         "policy needs the env to build that controller from")
    if env is None and ShieldSettings.from_hyperparams(hp) is not None:
        raise ValueError(f"run folder {run_dir} is shielded: its policy needs the env its "
                         "guard reads")
    return run_policy(agent, hp, env)


def run_policy(agent: Any, hp: Mapping[str, Any], env: Any) -> Any:
    """What a run with hyperparameters ``hp`` drives ``env`` with: ``agent``, around its base
    controller when the run is residual, inside its guard when it is shielded
    (:mod:`agents.shield`)."""
    residual = ResidualSettings.from_hyperparams(hp)
    policy = agent if residual is None else residual.policy(agent, env)
    shield = ShieldSettings.from_hyperparams(hp)
    return policy if shield is None else shield.policy(policy, env)
