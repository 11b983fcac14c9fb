"""An SB3 ``VecEnv`` over the project's batched NumPy vector env.

:class:`SuspensionSB3VecEnv` gives stable-baselines3 the rows of one
:class:`~suspension_env.envs.base.SuspensionVectorEnv`, stepped together, with exactly what
``make_vec_env`` (a ``DummyVecEnv`` of ``Monitor``-wrapped single envs) returns for the same
seeds: observations, float32 rewards, dones, every per-step info key of the single env, the
episode's ``metrics`` (in the step that ends it: the single env's running metrics of the other
steps are left out, as in the batched env), ``terminal_observation``, ``TimeLimit.truncated``
and Monitor's ``episode``. :func:`make_sb3_vec_env` is the ``make_vec_env`` counterpart.

SB3 restarts a finished episode within the step that ended it, whereas the Gymnasium vector
env restarts it on the following ``step()`` (next-step autoreset). So the adapter does not call
the vector env's ``reset``/``step``: it drives the rows itself through the env's row-level
methods (``reset_rows``, ``step_rows``, ``episode_metrics``) as :class:`SuspensionEnv` does for
its one row, restarting the rows that truncated right after the step, from each row's own Generator.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.utils import seeding
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env.base_vec_env import (
    VecEnv,
    VecEnvIndices,
    VecEnvObs,
    VecEnvStepReturn,
)

from suspension_env.envs.base import SuspensionVectorEnv, row_infos


class SuspensionSB3VecEnv(VecEnv):
    """SB3 ``VecEnv`` whose ``num_envs`` rows are those of one batched ``SuspensionVectorEnv``.

    Row ``i`` is the single env (``gym.make``, ``max_episode_steps`` included) wrapped in SB3's
    ``Monitor``, reset with seed ``s + i`` after ``seed(s)`` as in ``DummyVecEnv``. Episodes only
    truncate (``duration_s``, or a shorter ``max_episode_steps``), so every done is a
    ``TimeLimit.truncated`` one, with the episode's ``metrics``.

    ``get_attr``/``env_method`` read the batched env, whose attributes (spaces, ``params``,
    ``control_dt``, …) are those of every row (single-env-only ones such as ``episode_params``
    are not there); ``set_attr`` sets it for all rows at once.
    Rendering is not supported (``render()`` warns and returns ``None``, as SB3 does without a
    render mode).
    """

    def __init__(self, venv: SuspensionVectorEnv) -> None:
        venv = getattr(venv, "unwrapped", venv)
        if not isinstance(venv, SuspensionVectorEnv):
            raise TypeError(f"venv must be a SuspensionVectorEnv, got {type(venv).__name__}")
        self.venv = venv
        n = venv.num_envs
        super().__init__(n, venv.single_observation_space, venv.single_action_space)
        self._rngs = [seeding.np_random(None)[0] for _ in range(n)]
        self._actions: np.ndarray | None = None
        # Monitor's bookkeeping: float64 returns summed step by step, as Monitor's sum().
        self._returns = np.zeros(n)
        self._lengths = np.zeros(n, dtype=int)
        self._t_start = time.time()

    # ------------------------------------------------------------------------------ reset
    def reset(self) -> VecEnvObs:
        """Start every row; a row seeded by :meth:`seed` gets a fresh Generator from it, the
        others keep theirs (``env.reset(seed=None)``). Seeds and options are used once."""
        for i, s in enumerate(self._seeds):
            if s is not None:
                self._rngs[i] = seeding.np_random(s)[0]
        rows = np.ones(self.num_envs, dtype=bool)
        options = [dict(o) if o else {} for o in self._options]
        obs = self.venv.reset_rows(rows, self._rngs, options)
        self._restarted(rows)
        self._reset_seeds()
        self._reset_options()
        return obs.astype(np.float32)

    def _restarted(self, rows: np.ndarray) -> None:
        """Monitor counters and ``reset_infos`` of rows that just started an episode."""
        self._returns[rows] = 0.0
        self._lengths[rows] = 0
        for i in map(int, np.flatnonzero(rows)):
            scenario = self.venv.row_scenario(i)
            self.reset_infos[i] = {"road_profile": scenario.road,
                                   "speed_kmh": scenario.speed_kmh}

    # ------------------------------------------------------------------------------- step
    def step_async(self, actions: np.ndarray) -> None:
        self._actions = actions

    def step_wait(self) -> VecEnvStepReturn:
        if self._actions is None:
            raise RuntimeError("call step_async() before step_wait()")
        if self.venv.row_scenario(0) is None:
            raise RuntimeError("call reset() before step()")
        action = _check_actions(self._actions, (self.num_envs, *(self.action_space.shape or ())))
        self._actions = None
        obs, reward, truncated, info = self.venv.step_rows(action)
        obs = obs.astype(np.float32)
        self._returns += reward
        self._lengths += 1
        infos = row_infos(info, self.num_envs)
        for i, row in enumerate(infos):
            row["TimeLimit.truncated"] = bool(truncated[i])
        if truncated.any():
            now = time.time()
            for i in map(int, np.flatnonzero(truncated)):
                row = infos[i]
                row["metrics"] = self.venv.episode_metrics(i)
                row["episode"] = {"r": round(float(self._returns[i]), 6),
                                  "l": int(self._lengths[i]),
                                  "t": round(now - self._t_start, 6)}
                row["terminal_observation"] = obs[i].copy()
            # SB3's same-step autoreset: the finished rows start again now.
            restart = self.venv.reset_rows(truncated, self._rngs, [{}] * self.num_envs)
            obs[truncated] = restart[truncated]
            self._restarted(truncated)
        return obs, reward.astype(np.float32), truncated.copy(), infos

    def close(self) -> None:
        self.venv.close()

    # ------------------------------------------------------------------- attributes
    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        """The batched env's attribute, once per requested row."""
        value = getattr(self.venv, attr_name)
        return [value for _ in self._get_indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        """Set an attribute of the batched env, hence of every row: ``indices`` must be all."""
        if sorted(self._get_indices(indices)) != list(range(self.num_envs)):
            raise ValueError("the rows share one batched env: set_attr needs indices=None "
                             "(every row)")
        setattr(self.venv, attr_name, value)

    def env_method(self, method_name: str, *method_args: Any, indices: VecEnvIndices = None,
                   **method_kwargs: Any) -> list[Any]:
        """Call a method of the batched env once; its result is returned for each row."""
        result = getattr(self.venv, method_name)(*method_args, **method_kwargs)
        return [result for _ in self._get_indices(indices)]

    def env_is_wrapped(self, wrapper_class: type[gym.Wrapper],
                       indices: VecEnvIndices = None) -> list[bool]:
        """True for ``Monitor`` (and its bases): the rows report Monitor's ``episode`` info."""
        wrapped = issubclass(Monitor, wrapper_class)
        return [wrapped for _ in self._get_indices(indices)]


def make_sb3_vec_env(env_id: str, n_envs: int = 1, seed: int | None = None,
                     env_kwargs: Mapping[str, Any] | None = None) -> SuspensionSB3VecEnv:
    """``make_vec_env(env_id, n_envs, seed, env_kwargs=...)`` over the batched env.

    ``env_kwargs`` go to ``gymnasium.make_vec`` (``max_episode_steps`` included); rows are
    seeded ``seed + i`` at the first ``reset()`` (a random base seed when ``seed`` is None, as
    ``make_vec_env`` does), and the action space with ``seed``.
    """
    kwargs = dict(env_kwargs or {})
    venv = gym.make_vec(env_id, num_envs=n_envs, vectorization_mode="vector_entry_point",
                        **kwargs)
    if not isinstance(venv.unwrapped, SuspensionVectorEnv):
        raise ValueError(f"{env_id} is not a suspension-env id (its vector env is "
                         f"{type(venv.unwrapped).__name__})")
    env = SuspensionSB3VecEnv(venv.unwrapped)
    if seed is not None:
        env.action_space.seed(seed)
    env.seed(seed)
    return env


def _check_actions(actions: Any, shape: tuple[int, ...]) -> np.ndarray:
    """Finite actions of ``shape`` clipped to [-1, 1] (what each single env accepts)."""
    a = np.asarray(actions, dtype=float)
    if a.shape != shape:
        raise ValueError(f"actions must have shape {shape}, got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError("actions must be finite (values in [-1, 1])")
    return np.clip(a, -1.0, 1.0)
