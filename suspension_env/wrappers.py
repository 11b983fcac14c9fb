"""Gymnasium wrappers that training pipelines name in their hyperparameters.

:class:`ObservationHistory` is the agents' observation history. It is an env wrapper, not
SB3's ``VecFrameStack``, so that rl-baselines3-zoo and ``suspension-bench train`` build one
pipeline from the same YAML (``agents/hyperparams/*.yml``, key ``env_wrapper``): zoo applies
``env_wrapper`` to each env before ``VecNormalize``, while zoo's own ``frame_stack`` stacks after
it (the normalised frames stacked, and off-policy replay buffers then store unstacked original
observations beside stacked ones, which fails at SAC's first transition).

:class:`CostTuple` gives the constrained-RL step of Safety-Gymnasium, ``(obs, reward, cost,
terminated, truncated, info)``, for code written against it (OmniSafe, FSRL); every env reports
the cost in ``info["cost"]`` in any case.
"""

from __future__ import annotations

from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces


class ObservationHistory(gym.Wrapper):
    """The last ``n_frames`` observations, oldest first, as one flat vector.

    Before an episode has ``n_frames`` observations the older slots hold zeros. This is exactly
    what SB3's ``VecFrameStack(venv, n_frames)`` gives for a 1-D ``Box`` observation: the same
    values, the same layout and the same (``np.repeat``-ed) bounds, so a policy trained with one
    runs under the other. ``suspension-bench train`` uses ``VecFrameStack`` on its batched env
    as this wrapper's vector form (tested equal in ``tests/test_zoo.py``).

    Args:
        env: an env with a 1-D ``Box`` observation space.
        n_frames: how many observations the history holds, an integer >= 1.
    """

    def __init__(self, env: gym.Env, n_frames: int) -> None:
        super().__init__(env)
        space = env.observation_space
        if not isinstance(space, spaces.Box) or len(space.shape) != 1:
            raise ValueError(f"ObservationHistory needs a 1-D Box observation space, got {space}")
        if isinstance(n_frames, bool) or not isinstance(n_frames, int | np.integer) \
                or n_frames < 1:
            raise ValueError(f"n_frames must be an integer >= 1, got {n_frames!r}")
        self.n_frames = int(n_frames)
        self._width = space.shape[0]
        self.observation_space = spaces.Box(np.repeat(space.low, n_frames),
                                            np.repeat(space.high, n_frames), dtype=space.dtype)
        self._history = np.zeros(self.n_frames * self._width, dtype=space.dtype)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> tuple[np.ndarray, dict[str, Any]]:
        obs, info = self.env.reset(seed=seed, options=options)
        self._history[:] = 0
        self._history[-self._width:] = obs
        return self._history.copy(), info

    def step(self, action: Any) -> tuple[np.ndarray, SupportsFloat, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        self._history = np.roll(self._history, -self._width)
        self._history[-self._width:] = obs
        return self._history.copy(), reward, terminated, truncated, info


class CostTuple(gym.Wrapper):
    """Safety-Gymnasium's six-tuple step: ``(obs, reward, cost, terminated, truncated, info)``.

    ``cost`` is the env's ``info["cost"]``: the end-stop contact events the step started, so an
    episode's Σ cost equals its ``info["metrics"]["endstop_contacts"]`` (a constrained MDP whose
    constraint is the suspension's travel). ``info`` is passed on unchanged, ``"cost"`` included;
    ``reset`` is the env's. The wrapper refuses an env whose steps carry no ``"cost"``.

    Args:
        env: a suspension-env environment (single), possibly wrapped.
    """

    def step(  # type: ignore[override]  # the safe-RL six-tuple, by design
            self, action: Any) -> tuple[Any, SupportsFloat, float, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        if "cost" not in info:
            raise KeyError(f"CostTuple needs an env whose step info has 'cost'; {self.env} "
                           f"reported {sorted(info)}")
        return obs, reward, float(info["cost"]), terminated, truncated, info
