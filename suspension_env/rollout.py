"""One rollout: any policy with stable-baselines3's ``predict`` driven through one episode.

:func:`rollout` is the one loop every caller uses — the evaluation suites, the reproduction's
runs, the constant-damper tuning, the observer accuracy of Ahn et al. 2023 Table 3 — on a single or
a vector env, given or made from an id: reset with the seeds (and reset options), then
``predict(obs, state, episode_start, deterministic)`` and ``step`` until the episode ends,
recording the ``info`` entries asked for at every control step. :func:`episode_steps` is the
one place an episode's length is computed from the env arguments, :func:`make_env` the one way
to make an env whose time limit is exactly its ``duration_s``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.envs.registration import load_env_creator

from suspension_env.envs.config import make_config

Array = np.ndarray

#: Entries :func:`rollout` records besides the ``info`` keys: the observation after each step
#: and the true plant state after it (``env.unwrapped.plant_state``).
EXTRA_RECORDS = ("observation", "state")


def episode_steps(env_id: str, **env_kwargs: Any) -> int:
    """Control steps of an episode of ``env_id`` made with ``env_kwargs``: its ``duration_s``
    at its ``control_dt`` (defaults included, the env's own rounding,
    ``round(duration_s / control_dt)``), where the env truncates itself."""
    entry = gym.spec(env_id).entry_point
    env_class: Any = load_env_creator(entry) if isinstance(entry, str) else entry
    return make_config(env_class.definition_type, **env_kwargs).n_steps


def make_env(env_id: str, num_envs: int | None = None, **env_kwargs: Any) -> Any:
    """``gym.make(env_id, **env_kwargs)`` (``num_envs=None``) or the batched vector env of
    ``num_envs`` rows, with the time limit set to the episode's length (:func:`episode_steps`;
    the env truncates itself there too, no limit is registered)."""
    n_steps = episode_steps(env_id, **env_kwargs)
    if num_envs is None:
        return gym.make(env_id, max_episode_steps=n_steps, **env_kwargs)
    return gym.make_vec(env_id, num_envs=num_envs, vectorization_mode="vector_entry_point",
                        max_episode_steps=n_steps, **env_kwargs)


class ConstantPolicy:
    """A policy that always answers ``action`` (one row's action, or one per row), with SB3's
    ``predict`` signature: the reference settings and the constant dampers of the reports."""

    def __init__(self, action: Any) -> None:
        self.action = np.asarray(action)

    def predict(self, observation: Any, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[Array, Any]:
        return self.action, state


@dataclass(frozen=True)
class Rollout:
    """One episode: the last step's ``info`` (``info["metrics"]`` at its end), the last
    observation, the number of control steps, and each recorded entry stacked over the steps,
    shape ``(steps, *entry shape)`` (a vector env's entries carry the rows after the step
    axis: ``records["acc_substeps"]`` is ``(steps, num_envs, substeps)``)."""

    info: dict[str, Any]
    observation: Array
    steps: int
    records: Mapping[str, Array]


def rollout(
    env: Any,
    policy: Any = None,
    *,
    make_policy: Callable[[Any], Any] | None = None,
    seed: int | Sequence[int] | None = None,
    options: Mapping[str, Any] | None = None,
    record: Sequence[str] = (),
    deterministic: bool = True,
    num_envs: int | None = None,
    env_kwargs: Mapping[str, Any] | None = None,
) -> Rollout:
    """Run one episode of ``policy`` on ``env`` (every row of a vector env together).

    Parameters
    ----------
    env:
        A suspension-env environment (single or vector, wrapped or not; left open), or an env
        id, made by :func:`make_env` with ``num_envs`` and ``env_kwargs`` and closed at the end.
    policy, make_policy:
        Exactly one: an object with SB3's ``predict(observation, state, episode_start,
        deterministic)`` (a trained agent, a :mod:`baselines` controller,
        :class:`ConstantPolicy`), or a callable building one from the env before its reset.
    seed, options:
        Passed to ``env.reset`` (a vector env: an int seeds row ``i`` with ``seed + i``, a list
        one seed per row; an option list or array one value per row).
    record:
        ``info`` keys (``"acc_substeps"``, ``"stroke"``, …) and :data:`EXTRA_RECORDS` to keep
        at every control step.

    The episode ends when every row has truncated (or terminated), at the env's time limit; a
    vector env's rows must end together, and an episode that has not ended after the env's
    ``duration_s`` raises ``RuntimeError``.
    """
    if (policy is None) == (make_policy is None):
        raise ValueError("give exactly one of policy and make_policy")
    owned = isinstance(env, str)
    if owned:
        env = make_env(env, num_envs, **dict(env_kwargs or {}))
    elif num_envs is not None or env_kwargs:
        raise ValueError("num_envs and env_kwargs make the env: give an env id, not an env")
    try:
        return _run(env, policy if make_policy is None else make_policy(env), seed, options,
                    tuple(record), deterministic)
    finally:
        if owned:
            env.close()


def _run(env: Any, agent: Any, seed: Any, options: Mapping[str, Any] | None,
         record: tuple[str, ...], deterministic: bool) -> Rollout:
    inner = env.unwrapped
    rows = getattr(inner, "num_envs", 1)
    max_steps = inner.controller_spec.n_steps
    obs, _ = env.reset(seed=seed) if options is None else env.reset(seed=seed, options=options)
    state, start = None, np.ones(rows, dtype=bool)
    kept: dict[str, list[Any]] = {key: [] for key in record}
    steps, info = 0, {}
    while steps < max_steps:
        action, state = agent.predict(obs, state=state, episode_start=start,
                                      deterministic=deterministic)
        start = np.zeros(rows, dtype=bool)
        obs, _, terminated, truncated, info = env.step(action)
        steps += 1
        for key, values in kept.items():
            values.append(obs if key == "observation" else inner.plant_state if key == "state"
                          else info[key])
        done = np.logical_or(terminated, truncated)
        if done.all():
            break
        if done.any():
            raise RuntimeError(f"{inner.env_id}: rows {np.flatnonzero(done).tolist()} ended "
                               f"at step {steps}, the others did not")
    else:
        raise RuntimeError(f"{inner.env_id} episodes did not end after {max_steps} steps")
    return Rollout(info=info, observation=obs, steps=steps,
                   records={key: np.stack(values) for key, values in kept.items()})


__all__ = ["EXTRA_RECORDS", "ConstantPolicy", "Rollout", "episode_steps", "make_env", "rollout"]
