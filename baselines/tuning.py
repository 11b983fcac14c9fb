"""Tuning on training roads: the constant damper's grid search (the honest hardware floor).

A controller that has settings to tune declares them (:meth:`baselines.base.Controller.
tuned_kwargs`); the leaderboard asks every baseline for them once per env, on the env's default
(random) training roads, never on an evaluation suite. The seeds are :data:`TUNING_SEEDS`, a few
of the training range :data:`suspension_env.evaluation.TRAINING_SEEDS`; tuning refuses any seed
outside it (the evaluation suites start at :data:`EVALUATION_SEED_START`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np

from baselines.base import spec_of
from suspension_env.envs.spec import default_spec
from suspension_env.evaluation import TRAINING_SEEDS
from suspension_env.rollout import ConstantPolicy, rollout

#: The seeds controllers are tuned on, ``reset(seed=s)`` (training roads are
#: drawn from reset(seed=…), docs/evaluation.md): the first ten of the training range, so no tuned
#: setting has seen an evaluation road.
TUNING_SEEDS = tuple(range(10))
#: First seed of the evaluation range (the end of the training range); tuning refuses seeds from
#: here up.
EVALUATION_SEED_START = TRAINING_SEEDS.stop


@dataclass(frozen=True)
class TuningResult:
    """A grid search of a constant damper on training roads.

    ``setting_name`` is ``"coefficient_n_s_m"`` (N·s/m) or ``"hardness"`` (CVD, 0 soft … 1 hard);
    ``mean_a_w`` (m/s², ISO 2631-1 Wk) and ``endstop_contacts`` (summed over the seeds) are per
    grid point; ``best`` the chosen setting.
    """

    env_id: str
    setting_name: str
    grid: tuple[float, ...]
    seeds: tuple[int, ...]
    mean_a_w: tuple[float, ...]
    endstop_contacts: tuple[int, ...]
    best: float


def check_tuning_seeds(seeds: Sequence[int]) -> tuple[int, ...]:
    """``seeds`` as a tuple of ints, non-empty and in the training range; else ``ValueError``."""
    seeds = tuple(int(s) for s in seeds)
    if not seeds or any(s not in TRAINING_SEEDS for s in seeds):
        raise ValueError(f"training seeds must be non-empty and in [0, {EVALUATION_SEED_START}) "
                         f"(the evaluation range starts there), got {seeds!r}")
    return seeds


#: Default grid of the constant-damper search: 17 equally spaced damping-mode actions, i.e.
#: coefficients in equal ratios (c_max/c_min)^(1/16) from c_min to c_max (≈ 18 % steps on the
#: cars, 32 % on the tractor), or CVD hardness in steps of 1/16.
CONSTANT_GRID_POINTS = 17


_TUNING_CACHE: dict[str, TuningResult] = {}


def tune_constant(env_id: str, *, grid: Sequence[float] | None = None,
                  seeds: Sequence[int] = TUNING_SEEDS, **env_kwargs: Any) -> TuningResult:
    """Pick the setting with the lowest mean ISO 2631 a_w and no end-stop contact.

    Every grid point (coefficients in N·s/m, or CVD hardness; default
    :data:`CONSTANT_GRID_POINTS` equal steps of the damping action) runs on every training
    seed (default roads of ``env_id`` with ``env_kwargs``) in one vector env. Among the
    settings without any end-stop contact on any seed the lowest mean a_w wins; if every
    setting hits the stops, the fewest contacts, then the lowest a_w. Deterministic: the same
    seeds give the same choice. Results are cached per arguments.
    """
    spec = default_spec(env_id, "state", "damping")
    if spec is None or spec.device not in ("semi_active", "cvd"):
        raise ValueError(f"constant applies to envs with a semi-active device (damping mode), "
                         f"got env_id {env_id!r}")
    seeds = check_tuning_seeds(seeds)
    env_kwargs = {**env_kwargs, "action_mode": "damping", "observation": "state"}
    key = repr((env_id, None if grid is None else tuple(grid), seeds, sorted(
        env_kwargs.items())))
    if key in _TUNING_CACHE:
        return _TUNING_CACHE[key]
    actions = np.linspace(-1.0, 1.0, CONSTANT_GRID_POINTS)
    n_settings = len(actions) if grid is None else len(grid)
    envs = gym.make_vec(env_id, num_envs=n_settings * len(seeds),
                        vectorization_mode="vector_entry_point", **env_kwargs)
    try:
        spec = spec_of(envs)
        action_map = spec.action_map
        cvd = spec.device == "cvd"
        if grid is None:
            settings = action_map.setting_for_action(actions)
        else:
            settings = np.asarray(grid, dtype=float)
            actions = action_map.action_for_setting(settings)
            if np.any(np.abs(actions) > 1.0 + 1e-12):
                raise ValueError(f"grid outside the damper's range: {list(grid)!r}")
        row_actions = np.repeat(actions, len(seeds))[:, None] * np.ones(
            (1, spec.n_actuators))
        info = rollout(envs, ConstantPolicy(row_actions),
                       seed=[s for _ in range(n_settings) for s in seeds]).info
        a_w = info["metrics"]["a_w"].reshape(n_settings, len(seeds)).mean(axis=1)
        contacts = info["metrics"]["endstop_contacts"].reshape(n_settings, len(seeds)).sum(
            axis=1).astype(int)
    finally:
        envs.close()
    order = np.lexsort((a_w, contacts))  # fewest contacts first, then lowest a_w
    result = TuningResult(
        env_id=env_id, setting_name="hardness" if cvd else "coefficient_n_s_m",
        grid=tuple(float(s) for s in settings), seeds=seeds,
        mean_a_w=tuple(float(v) for v in a_w),
        endstop_contacts=tuple(int(v) for v in contacts), best=float(settings[order[0]]))
    _TUNING_CACHE[key] = result
    return result


__all__ = ["CONSTANT_GRID_POINTS", "EVALUATION_SEED_START", "TUNING_SEEDS", "TuningResult",
           "check_tuning_seeds", "tune_constant"]
