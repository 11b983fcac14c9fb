"""Lagrangian constrained PPO and SAC on stable-baselines3's public API.

The constrained problem is ``max E[Σ r]`` subject to ``E[Σ c] ≤ cost_limit``, with ``c`` the
env's ``info["cost"]`` (here: the end-stop contact events a step started) summed over an
episode. Its Lagrangian relaxation optimises the penalised reward ``(r − λ·c) / (1 + λ)``:
the ``1 + λ`` normalisation of Stooke, Achiam & Abbeel, "Responsive Safety in Reinforcement
Learning by PID Lagrangian Methods" (ICML 2020, sec. 5), which keeps the penalised reward on
the reward's scale as λ grows (at large λ the objective tends to the cost alone). The
multiplier λ is their PID-Lagrangian (Algorithm 2, :class:`PIDLagrangian`), updated from the
mean cost of the episodes finished since its last update.

No algorithm is subclassed, so a trained model is an ordinary ``PPO``/``SAC`` zip:

- :class:`CostVecEnv` (a ``VecEnvWrapper`` directly around the env, under ``VecFrameStack``
  and ``VecNormalize``) sums each row's ``info["cost"]`` into episode costs and, for PPO,
  replaces the reward by the penalised one with the current λ;
- for SAC, :class:`CostReplayBuffer` keeps each transition's raw reward and cost and serves
  the penalised reward with the λ current at *sampling* time (a penalty frozen at collection
  would train the critic on every past λ of the run at once);
- :class:`LagrangianCallback` updates λ at the end of each rollout (PPO: every ``n_steps``;
  SAC: every ``train_freq``) when episodes have finished since the last update, and logs λ
  and the episode cost to SB3's logger (TensorBoard's ``constraint/*``).

:class:`Lagrangian` puts them together: ``wrap`` the env before the model is built, ``attach``
the model after.

Where the penalty enters relative to ``VecNormalize``: before it, on the env's raw reward, for
both algorithms. ``VecNormalize`` divides the reward by a running scale and subtracts nothing,
so the normalised penalised reward is a positive multiple of ``r − λ·c``: the same policy
ranking, with λ in the env's own reward units per unit of cost (and the penalty clipped with
the reward at ``clip_reward``, as a reward would be). Applied after normalisation, λ would be
measured in a unit that drifts with the reward statistics during training.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
from stable_baselines3.common.on_policy_algorithm import OnPolicyAlgorithm
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper
from stable_baselines3.common.vec_env.base_vec_env import VecEnvStepReturn

from suspension_env.validation import check_nonnegative, check_positive

#: The hyperparameter-entry keys of a constrained run (run keys, not constructor arguments).
COST_LIMIT, LAGRANGIAN = "cost_limit", "lagrangian"


@dataclass(frozen=True)
class LagrangianSettings:
    """The constraint and the PID gains of the multiplier (Stooke et al. 2020, Algorithm 2).

    λ is in the env's reward units per unit of cost (here: per end-stop contact). Defaults:
    ``kp = ki = 1`` (a violation of one contact per episode raises λ by one reward unit per
    update, and the proportional term answers at once); ``kd = 0``, because the cost measured
    on one batch of episodes is an integer-valued noisy estimate whose rises the derivative
    would amplify (Stooke et al. use it, smoothed, to damp overshoot; set it to use it);
    ``lambda_init = 0`` (unconstrained until a cost is measured); ``lambda_max = 1000`` (the
    objective is then within 0.1 % of minimising the cost alone; it also bounds the integral,
    so λ falls as soon as the cost is under the limit, with no wind-up to unwind).
    """

    cost_limit: float
    kp: float = 1.0
    ki: float = 1.0
    kd: float = 0.0
    lambda_init: float = 0.0
    lambda_max: float = 1000.0

    def __post_init__(self) -> None:
        for name in ("cost_limit", "kp", "ki", "kd", "lambda_init"):
            check_nonnegative(name, getattr(self, name))
        check_positive("lambda_max", self.lambda_max)
        if self.lambda_init > self.lambda_max:
            raise ValueError(f"lambda_init must lie in [0, lambda_max = {self.lambda_max}], "
                             f"got {self.lambda_init!r}")

    @classmethod
    def from_hyperparams(cls, hp: Mapping[str, Any]) -> LagrangianSettings | None:
        """The settings of a hyperparameter entry: ``cost_limit: X`` and optionally
        ``lagrangian: {kp: .., ki: .., kd: .., lambda_init: .., lambda_max: ..}``; ``None``
        without ``cost_limit`` (an unconstrained run). ``ValueError`` naming the key for an
        unknown gain, a value out of range, or gains without a limit."""
        gains = hp.get(LAGRANGIAN)
        if hp.get(COST_LIMIT) is None:
            if gains:
                raise ValueError(f"{LAGRANGIAN} needs {COST_LIMIT} (the limit on the expected "
                                 "episode cost, a number >= 0)")
            return None
        gains = {} if gains is None else gains
        if not isinstance(gains, Mapping):
            raise ValueError(f"{LAGRANGIAN} must be a mapping of {', '.join(GAINS)}, got "
                             f"{gains!r}")
        unknown = sorted(set(gains) - set(GAINS))
        if unknown:
            raise ValueError(f"{LAGRANGIAN}: unknown key(s) {unknown}; valid: "
                             f"{', '.join(GAINS)}")
        return cls(cost_limit=_number(COST_LIMIT, hp[COST_LIMIT]),
                   **{k: _number(k, v) for k, v in gains.items()})

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


#: The keys of a ``lagrangian`` mapping (everything but the limit).
GAINS = ("kp", "ki", "kd", "lambda_init", "lambda_max")


def parse_gains(pairs: Sequence[str]) -> dict[str, float]:
    """``--lagrangian``'s ``KEY:VALUE`` strings (``kp:0.5 ki:0.1``) as a ``lagrangian``
    mapping; ``ValueError`` for a malformed pair, an unknown key or a non-number (the ranges
    are checked with the limit, :meth:`LagrangianSettings.from_hyperparams`)."""
    gains = {}
    for pair in pairs:
        key, sep, value = pair.partition(":")
        if not sep or key not in GAINS:
            raise ValueError(f"--lagrangian takes KEY:VALUE pairs with KEY among "
                             f"{', '.join(GAINS)}, got {pair!r}")
        try:
            gains[key] = float(value)
        except ValueError:
            raise ValueError(f"--lagrangian {key} must be a number, got {value!r}") from None
    return gains


def _number(name: str, value: Any) -> float:
    """``value`` as a float, ``ValueError`` naming ``name`` for a non-number (booleans too)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"{name} must be a number, got {value!r}")
    return float(value)


class PIDLagrangian:
    """The PID-controlled Lagrange multiplier of Stooke, Achiam & Abbeel (ICML 2020,
    Algorithm 2), with the integral scaled by ``ki`` (so it starts at ``lambda_init``) and
    bounded by ``lambda_max``.

    Each :meth:`update` with the measured episode cost ``J``::

        Δ = J − cost_limit
        I = clip(I + ki·Δ, 0, lambda_max)              # I₀ = lambda_init
        D = max(0, J − J_prev)                         # 0 at the first update
        λ = clip(kp·Δ + I + kd·D, 0, lambda_max)

    Only rises of the cost feed the derivative (the paper's ``(·)+``: a falling cost is not
    braked). With ``kp = kd = 0`` this is the classic Lagrangian gradient ascent on λ, step
    ``ki``.
    """

    def __init__(self, settings: LagrangianSettings) -> None:
        self.settings = settings
        self.integral = settings.lambda_init
        self.value = settings.lambda_init
        self.previous_cost: float | None = None

    def update(self, cost: float) -> float:
        """λ after measuring the expected episode cost ``cost``; returns it."""
        if not math.isfinite(cost):
            raise ValueError(f"cost must be a finite number, got {cost!r}")
        s = self.settings
        delta = cost - s.cost_limit
        self.integral = min(max(self.integral + s.ki * delta, 0.0), s.lambda_max)
        rise = 0.0 if self.previous_cost is None else max(cost - self.previous_cost, 0.0)
        self.previous_cost = cost
        self.value = min(max(s.kp * delta + self.integral + s.kd * rise, 0.0), s.lambda_max)
        return self.value


def penalised(reward: np.ndarray, cost: np.ndarray, lam: float) -> np.ndarray:
    """``(reward − λ·cost) / (1 + λ)`` (Stooke et al. 2020, sec. 5), float32 as SB3 keeps it."""
    return ((np.asarray(reward, dtype=np.float64) - lam * np.asarray(cost))
            / (1.0 + lam)).astype(np.float32)


def info_costs(infos: list[dict[str, Any]]) -> np.ndarray:
    """Each row's ``info["cost"]``; ``KeyError`` saying what a constrained run needs."""
    try:
        return np.array([float(info["cost"]) for info in infos])
    except KeyError:
        raise KeyError("a constrained run needs the env to report info['cost'] at every "
                       "step") from None


class CostVecEnv(VecEnvWrapper):
    """Sums each row's ``info["cost"]`` over its episode, keeps the costs of finished episodes
    for the multiplier (:meth:`pop_finished`), and with ``penalise`` set returns the
    penalised reward ``(r − λ·c)/(1 + λ)`` with the multiplier's current λ.

    Wrap the env itself, under ``VecNormalize`` (see the module doc). Infos pass unchanged.
    """

    def __init__(self, venv: VecEnv, multiplier: PIDLagrangian, penalise: bool = True) -> None:
        super().__init__(venv)
        self.multiplier, self.penalise = multiplier, penalise
        self._running = np.zeros(self.num_envs)
        self._finished: list[float] = []

    def reset(self) -> Any:
        self._running[:] = 0.0
        return self.venv.reset()

    def step_wait(self) -> VecEnvStepReturn:
        obs, reward, dones, infos = self.venv.step_wait()
        cost = info_costs(infos)
        self._running += cost
        for i in np.flatnonzero(dones):
            self._finished.append(float(self._running[i]))
            self._running[i] = 0.0
        if self.penalise:
            reward = penalised(reward, cost, self.multiplier.value)
        return obs, reward, dones, infos

    def pop_finished(self) -> list[float]:
        """The costs of the episodes finished since the last call."""
        finished, self._finished = self._finished, []
        return finished


class CostReplayBuffer(ReplayBuffer):
    """SB3's ``ReplayBuffer`` that also stores each transition's ``info["cost"]`` and its raw
    reward, and serves the penalised reward ``(r − λ·c)/(1 + λ)`` with the λ current when the
    batch is sampled (then normalised by ``VecNormalize`` as any SAC reward).

    ``rewards`` holds the penalised values for the λ they were last computed with; they are
    recomputed, all at once, only when λ has changed (once per finished batch of episodes).
    """

    def __init__(self, *args: Any, multiplier: PIDLagrangian, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.multiplier = multiplier
        self.raw_rewards = np.zeros_like(self.rewards)
        self.costs = np.zeros_like(self.rewards)
        self._lambda = multiplier.value

    def add(self, obs: np.ndarray, next_obs: np.ndarray, action: np.ndarray,
            reward: np.ndarray, done: np.ndarray, infos: list[dict[str, Any]]) -> None:
        pos = self.pos
        super().add(obs, next_obs, action, reward, done, infos)
        self.raw_rewards[pos] = reward
        self.costs[pos] = info_costs(infos)
        self.rewards[pos] = penalised(reward, self.costs[pos], self._lambda)

    def _get_samples(self, batch_inds: np.ndarray, env: Any = None) -> Any:
        if self.multiplier.value != self._lambda:
            self._lambda = self.multiplier.value
            self.rewards[:] = penalised(self.raw_rewards, self.costs, self._lambda)
        return super()._get_samples(batch_inds, env)


class LagrangianCallback(BaseCallback):
    """Updates λ at each rollout's end from the mean cost of the episodes finished since the
    last update (no update without one), logs ``constraint/lambda`` and
    ``constraint/episode_cost`` to SB3's logger, and keeps the history (:attr:`history`)."""

    def __init__(self, lagrangian: Lagrangian, verbose: int = 0) -> None:
        super().__init__(verbose)
        self.lagrangian = lagrangian

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        lag = self.lagrangian
        costs = lag.venv.pop_finished()
        if costs:
            cost = float(np.mean(costs))
            lag.multiplier.update(cost)
            lag.history["timesteps"].append(float(self.num_timesteps))
            lag.history["episode_cost"].append(cost)
            lag.history["episodes"].append(float(len(costs)))
            lag.history["lagrange_multiplier"].append(lag.multiplier.value)
        self.logger.record("constraint/lambda", lag.multiplier.value)
        if lag.history["episode_cost"]:
            self.logger.record("constraint/episode_cost", lag.history["episode_cost"][-1])


class Lagrangian:
    """A PID-Lagrangian constraint on one training run (see the module doc).

    ``venv = lagrangian.wrap(env)`` before ``VecFrameStack``/``VecNormalize`` and the model;
    ``callback = lagrangian.attach(model)`` after, and pass the callback to ``learn``.
    """

    def __init__(self, settings: LagrangianSettings) -> None:
        self.settings = settings
        self.multiplier = PIDLagrangian(settings)
        self.history: dict[str, list[float]] = {"timesteps": [], "episode_cost": [],
                                                "episodes": [], "lagrange_multiplier": []}
        self._venv: CostVecEnv | None = None

    @property
    def venv(self) -> CostVecEnv:
        if self._venv is None:
            raise RuntimeError("wrap() the env before training")
        return self._venv

    def wrap(self, venv: VecEnv) -> CostVecEnv:
        """The env with its episode costs measured (and, once a PPO model is attached, its
        reward penalised)."""
        self._venv = CostVecEnv(venv, self.multiplier, penalise=False)
        return self._venv

    def attach(self, model: BaseAlgorithm) -> LagrangianCallback:
        """Put the penalty where ``model`` learns from it: the env's reward for an on-policy
        model (one λ per rollout), a :class:`CostReplayBuffer` for an off-policy one; returns
        the callback that updates λ."""
        if isinstance(model, OnPolicyAlgorithm):
            self.venv.penalise = True
        elif isinstance(model, OffPolicyAlgorithm):
            if type(model.replay_buffer) is not ReplayBuffer:
                raise ValueError("a constrained off-policy run needs SB3's plain ReplayBuffer "
                                 f"(got {type(model.replay_buffer).__name__})")
            # Replaced, not passed as replay_buffer_class: the buffer is never saved, so the
            # model's zip stays an ordinary SAC's (its class and kwargs would be pickled).
            old = model.replay_buffer
            model.replay_buffer = CostReplayBuffer(
                model.buffer_size, model.observation_space, model.action_space,
                device=model.device, n_envs=model.n_envs,
                optimize_memory_usage=old.optimize_memory_usage,
                handle_timeout_termination=old.handle_timeout_termination,
                multiplier=self.multiplier)
        else:
            raise TypeError(f"cannot constrain {type(model).__name__}: neither on- nor "
                            "off-policy")
        return LagrangianCallback(self)

    def curve_point(self) -> dict[str, float]:
        """λ now and the last measured episode cost (NaN before the first), for the run's
        evaluation curve."""
        costs = self.history["episode_cost"]
        return {"lagrange_multiplier": self.multiplier.value,
                "train_episode_cost": costs[-1] if costs else math.nan}
