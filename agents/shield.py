"""Training through the end-stop guard: a shield on the agent's output.

A shielded run (Alshiekh et al., "Safe Reinforcement Learning via Shielding", AAAI 2018: the
shield after the policy, replacing an unsafe action) trains with the guard of
:mod:`baselines.guard` between its policy and the env, at a fixed horizon and margin, and is
scored with it: the guard is part of the agent, as the hardware's own end-stop protection
would be. The policy so learns the ride *given* the guard's interventions, where a guard put on
an agent trained without it (the ``+guard`` rows, :mod:`agents.guarded`) overrides a policy
that never saw it act.

A run is shielded when its hyperparameters hold ``shield: {horizon_s: τ, margin: m}``
(:class:`ShieldSettings`; ``suspension-bench train ppo ENV --params "shield:{horizon_s: 0.02,
margin: 0.8}"``). Training wraps the SB3 env in :class:`ShieldVecEnv`, innermost (under a
residual run's :class:`~agents.residual.ResidualVecEnv`, so the guard acts on the corrected
action the env would receive); scoring runs :class:`~baselines.guard.GuardedPolicy` around
the run's policy (:func:`agents.residual.load_policy`). The leaderboard names such an agent
``<name>+shield`` (``skyhook+PPO+shield``); its ``+guard`` rows put a second, tuned guard on
top. rl-baselines3-zoo cannot run one (it has no guard), so ``export-zoo`` refuses it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper
from stable_baselines3.common.vec_env.base_vec_env import VecEnvObs, VecEnvStepReturn

from baselines.guard import EndStopGuard, GuardedPolicy, check_guard_parameters

#: The hyperparameter-entry key of a shielded run (a run key, not a constructor argument).
SHIELD = "shield"


@dataclass(frozen=True)
class ShieldSettings:
    """The guard's horizon τ (s, in (0, 0.2]) and margin (fraction of the travel, in (0, 1]),
    as :class:`~baselines.guard.EndStopGuard` takes them."""

    horizon_s: float
    margin: float

    def __post_init__(self) -> None:
        check_guard_parameters(self.horizon_s, self.margin)

    @classmethod
    def from_hyperparams(cls, hp: Mapping[str, Any]) -> ShieldSettings | None:
        """The settings of a hyperparameter entry's ``shield`` key (``None`` without one);
        ``ValueError`` naming a missing or unknown key or a bad value."""
        value = hp.get(SHIELD)
        if value is None:
            return None
        keys = {"horizon_s", "margin"}
        if not isinstance(value, Mapping) or set(value) != keys:
            raise ValueError(f"{SHIELD} must be a mapping with exactly horizon_s and margin, "
                             f"got {value!r}")
        return cls(float(value["horizon_s"]), float(value["margin"]))

    def policy(self, inner: Any, env: Any) -> GuardedPolicy:
        """``inner`` (a policy with SB3's ``predict``) run with this guard on ``env``."""
        return GuardedPolicy(inner, env, horizon_s=self.horizon_s, margin=self.margin)


class ShieldVecEnv(VecEnvWrapper):
    """The training form of :meth:`ShieldSettings.policy`: an SB3 env whose actions pass
    through the guard, on the suspension env's own observations, before the env gets them.

    Wraps the suspension env itself (innermost), so the guard reads the raw observation of the
    step it acts on, as it does in :class:`~baselines.guard.GuardedPolicy` — in float32, as
    SB3's env gives them (the scoring guard reads the env's float64 observations, so a decision
    within rounding of the threshold can differ between the two). ``sent`` is the last action
    the env received (a residual run tells its base controller that one)."""

    def __init__(self, venv: VecEnv, settings: ShieldSettings) -> None:
        super().__init__(venv)
        # the batched suspension env under the SB3 one (agents.vec_env.SuspensionSB3VecEnv)
        self.guard = EndStopGuard(getattr(venv.unwrapped, "venv", venv),
                                  horizon_s=settings.horizon_s, margin=settings.margin)
        self.guard.allocate(venv.num_envs)
        self._obs: np.ndarray | None = None
        self.sent: np.ndarray | None = None

    def reset(self) -> VecEnvObs:
        self._obs = np.asarray(self.venv.reset())
        self.guard.reset_rows(np.ones(self.num_envs, dtype=bool))
        return self._obs

    def step_async(self, actions: np.ndarray) -> None:
        if self._obs is None:
            raise RuntimeError("call reset() before step()")
        shape = np.shape(actions)
        action = np.asarray(actions, dtype=float).reshape(self.num_envs, -1)
        self.sent = self.guard(self._obs, action).astype(np.float32).reshape(shape)
        self.venv.step_async(self.sent)

    def step_wait(self) -> VecEnvStepReturn:
        obs, rewards, dones, infos = self.venv.step_wait()
        if np.any(dones):  # the finished rows started again (SB3's autoreset)
            self.guard.reset_rows(np.asarray(dones, dtype=bool))
        self._obs = np.asarray(obs)
        return obs, rewards, dones, infos
