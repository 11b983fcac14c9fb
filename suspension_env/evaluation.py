"""Frozen evaluation suites and the rollout that scores any policy on them.

Every env id has a ``"test"`` suite and a ``"validation"`` suite of scenarios (road class or
event × speed × seed, with a duration). Their seeds come from disjoint ranges, both disjoint from
the training seeds 0–9 999 that ``reset(seed=…)`` draws for training and tuning, and are listed
here in code so every number on the leaderboard says which suite produced it.

:func:`evaluate` runs any object with stable-baselines3's ``predict(observation, state,
episode_start, deterministic)`` — a trained agent or a :mod:`baselines` controller — and returns
per-scenario and aggregate metrics, including the reduction against the env's reference hardware
on the same road (Ahn et al. 2023 eq 52).
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Hashable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, cast

import gymnasium as gym
import numpy as np

import suspension_env
from suspension_env import metrics, registration
from suspension_env.rollout import make_env, rollout
from suspension_env.validation import check_choice

#: Seed ranges (evaluation seeds disjoint from training: docs/evaluation.md).
TRAINING_SEEDS = range(0, 10_000)
VALIDATION_SEED_START = 50_000
TEST_SEED_START = 10_000
#: Metrics reported per scenario and averaged over a suite (units in :data:`METRIC_UNITS`).
METRIC_UNITS = {
    "rms_acc": "m/s²", "peak_acc": "m/s²", "a_w": "m/s²", "vdv": "m/s^1.75", "mtvv": "m/s²",
    "crest_factor": "–",
    "reduction_rms_acc": "%", "reduction_a_w": "%", "rms_stroke": "m", "max_stroke": "m",
    "endstop_contacts": "count", "rms_dynamic_tire_load_ratio": "–", "rms_force": "N",
    "passivity_violations": "count", "infeasible_commands": "count",
    # ``reference_<metric>``: the reference hardware's <metric> on the same scenario.
    "reference_a_w": "m/s²", "reference_rms_stroke": "m",
    "reference_rms_dynamic_tire_load_ratio": "–", "reference_endstop_contacts": "count",
    # The end-stop reference's contacts on the same scenario: the admissibility bar (the
    # reference hardware but on Macpherson-v0, ``SuspensionEnv.endstop_reference_metrics``).
    "endstop_reference_contacts": "count",
}


@dataclass(frozen=True)
class Scenario:
    """One evaluation episode: road (class letter or event), speed, road seed, duration."""

    road: str
    speed_kmh: float
    seed: int
    duration_s: float = 10.0


@dataclass(frozen=True)
class Suite:
    """A frozen list of scenarios for one env id."""

    name: str
    env_id: str
    scenarios: tuple[Scenario, ...]


def _grid(roads: tuple[str, ...], speeds: tuple[float, ...], seeds: int, start: int,
          duration_s: float = 10.0) -> tuple[Scenario, ...]:
    """Every road × speed with ``seeds`` consecutive seeds from ``start`` (distinct per cell)."""
    out, seed = [], start
    for road in roads:
        for speed in speeds:
            for _ in range(seeds):
                out.append(Scenario(road, speed, seed, duration_s))
                seed += 1
    return tuple(out)


def _suites(env_id: str, start: int) -> tuple[Scenario, ...]:
    """The scenario list of ``env_id`` with seeds from ``start`` (test or validation): the
    blocks its env module declares (:attr:`~suspension_env.registration.EnvDeclaration.suites`)."""
    grids = registration.declaration(env_id).suites
    if not grids:
        raise ValueError(f"env_id {env_id!r} declares no evaluation suites: give its "
                         f"EnvDeclaration suites=(ScenarioGrid(...), ...)")
    return tuple(s for g in grids for s in _grid(g.roads, g.speeds_kmh, g.seeds_per_cell,
                                                  start + g.seed_offset, g.duration_s))


#: A one-scenario, 2 s suite per env for smoke runs (CI, quick checks); never for results.
SMOKE_SEED_START = 90_000


def _build_suites(env_id: str) -> dict[str, Suite]:
    return {"test": Suite("test", env_id, _suites(env_id, TEST_SEED_START)),
            "validation": Suite("validation", env_id, _suites(env_id, VALIDATION_SEED_START)),
            "smoke": Suite("smoke", env_id, (Scenario("C", _suites(env_id, 0)[0].speed_kmh,
                                                      SMOKE_SEED_START, 2.0),))}


class _Suites(Mapping[str, dict[str, Suite]]):
    """Env id → its suites by name, for every registered env (built from its declaration)."""

    def __getitem__(self, env_id: str) -> dict[str, Suite]:
        registration.declaration(env_id)  # ValueError naming the registered ids
        return _suites_of(env_id, registration.version())

    def __iter__(self) -> Iterator[str]:
        return iter(suspension_env.ENV_IDS)

    def __len__(self) -> int:
        return len(suspension_env.ENV_IDS)


@functools.cache
def _suites_of(env_id: str, registry_version: int) -> dict[str, Suite]:
    """The suites of ``env_id`` as declared at that version of the registry."""
    return _build_suites(env_id)


SUITES: Mapping[str, dict[str, Suite]] = _Suites()


def get_suite(env_id: str, suite: str | Suite = "test") -> Suite:
    """The frozen suite ``suite`` ("test", "validation" or "smoke") of ``env_id``, or
    ``suite`` itself when it is a :class:`Suite` of ``env_id`` (e.g. a shifted copy).

    The suites are those ``env_id``'s module declares; an id without any raises ``ValueError``.
    """
    check_choice("env_id", env_id, suspension_env.ENV_IDS)
    if isinstance(suite, Suite):
        if suite.env_id != env_id:
            raise ValueError(f"suite is a suite of {suite.env_id!r}, not of env_id {env_id!r}")
        return suite
    suites = SUITES[env_id]
    check_choice("suite", suite, list(suites))
    return suites[suite]


@dataclass
class EvaluationResult:
    """Metrics of one policy on one suite: per scenario (in suite order) and their mean; the
    ``reference_*`` entries are the reference hardware's on the same scenario."""

    env_id: str
    suite: str
    scenarios: list[Scenario]
    per_scenario: list[dict[str, float]] = field(default_factory=list)

    @property
    def aggregate(self) -> dict[str, float]:
        """Mean of every metric over the scenarios (counts summed, as integers)."""
        out = {}
        for key in METRIC_UNITS:
            values = np.array([m[key] for m in self.per_scenario], dtype=float)
            out[key] = _typed(key, values.sum() if METRIC_UNITS[key] == "count"
                              else values.mean())
        return out


def _typed(key: str, value: Any) -> int | float:
    """A metric as a Python number: counts (:data:`METRIC_UNITS`) as ``int``, else ``float``."""
    return int(value) if METRIC_UNITS.get(key) == "count" else float(value)


def evaluate(
    policy: Any,
    env_id: str,
    suite: str | Suite = "test",
    *,
    env_kwargs: Mapping[str, Any] | None = None,
    make_policy: Callable[[gym.vector.VectorEnv], Any] | None = None,
    deterministic: bool = True,
) -> EvaluationResult:
    """Score ``policy`` on the frozen ``suite`` of ``env_id``.

    Scenarios of one duration run together in one vector env, each row with its own road, speed
    and seed (reset options), so the policy sees batched observations, as stable-baselines3
    predicts them. The env is made with ``road="random"`` and the speed range of its scenarios:
    a controller built from it (``make_policy``) is not told the test roads.

    Parameters
    ----------
    policy:
        Any object with SB3's ``predict`` (``None`` if ``make_policy`` builds one per batch).
    suite:
        A frozen suite's name (see :func:`get_suite`) or a :class:`Suite` of ``env_id``.
    env_kwargs:
        Extra env arguments (``observation``, ``action_mode``, ...) the policy needs; the
        scenario's ``road``, ``speed_kmh`` and ``duration_s`` are set by the suite.
    make_policy:
        Builds the policy from each batch's env (controllers built from an env, e.g.
        ``lambda env: baselines.make("lqg", env)``).
    """
    chosen = get_suite(env_id, suite)
    kwargs = dict(env_kwargs or {})
    clash = sorted(set(kwargs) & {"road", "speed_kmh", "duration_s", "max_episode_steps"})
    if clash:
        raise ValueError(f"env_kwargs must not set {clash}: the suite's scenarios do")
    if (policy is None) == (make_policy is None):
        raise ValueError("give exactly one of policy and make_policy")
    result = EvaluationResult(env_id, chosen.name, list(chosen.scenarios))
    metrics_of: dict[Scenario, dict[str, float]] = {}
    for scenarios in _by_duration(chosen.scenarios):
        info, _ = _rollout(env_id, scenarios, kwargs,
                           make_policy or (lambda env: policy), deterministic)
        refs = _hardware_metrics(_run_reference, env_id, scenarios, kwargs)
        for i, (s, ref) in enumerate(zip(scenarios, refs, strict=True)):
            m = {k: _typed(k, v[i]) for k, v in info["metrics"].items()}
            m["reduction_rms_acc"] = float(metrics.reduction_ratio(ref["rms_acc"], m["rms_acc"]))
            m["reduction_a_w"] = float(metrics.reduction_ratio(ref["a_w"], m["a_w"]))
            m.update({key: _typed(key, ref[key.removeprefix("reference_")])
                      for key in METRIC_UNITS if key.startswith("reference_")})
            m["endstop_reference_contacts"] = int(ref["endstop_reference_contacts"])
            metrics_of[s] = m
    result.per_scenario = [metrics_of[s] for s in chosen.scenarios]
    return result


def _by_duration(scenarios: Iterable[Scenario]) -> list[list[Scenario]]:
    """``scenarios`` grouped by duration (the rows of one vector env), in order."""
    groups: dict[float, list[Scenario]] = {}
    for s in scenarios:
        groups.setdefault(s.duration_s, []).append(s)
    return list(groups.values())


def _batch(scenarios: Sequence[Scenario], kwargs: Mapping[str, Any]
           ) -> tuple[dict[str, Any], list[int], dict[str, list[Any]]]:
    """How ``scenarios`` (one duration) run as the rows of one vector env: its arguments
    (``road="random"`` and their speed range, so a controller built from it is not told the
    test roads), and the reset's seeds and options (each row's road and speed)."""
    speeds = [s.speed_kmh for s in scenarios]
    env_kwargs = {"road": "random", "speed_kmh": (min(speeds), max(speeds)),
                  "duration_s": scenarios[0].duration_s, **kwargs}
    return (env_kwargs, [s.seed for s in scenarios],
            {"road": [s.road for s in scenarios], "speed_kmh": speeds})


def _rollout(env_id: str, scenarios: list[Scenario], kwargs: Mapping[str, Any],
             make_policy: Callable[[gym.vector.VectorEnv], Any], deterministic: bool
             ) -> tuple[dict[str, Any], np.ndarray]:
    """Run ``scenarios`` (one duration) as the rows of one vector env (:func:`_batch`), the
    policy built from it by ``make_policy``. Returns the last step's ``info`` and the comfort
    acceleration at every physics substep (m/s², shape (steps · substeps, rows))."""
    env_kwargs, seeds, options = _batch(scenarios, kwargs)
    run = rollout(env_id, make_policy=make_policy, num_envs=len(scenarios),
                  env_kwargs=env_kwargs, seed=seeds, options=options,
                  record=("acc_substeps",), deterministic=deterministic)
    acc = run.records["acc_substeps"]  # (steps, rows, substeps)
    return run.info, acc.transpose(0, 2, 1).reshape(-1, len(scenarios))


def acceleration_records(
    env_id: str,
    scenario: Scenario,
    policies: Mapping[str, tuple[Mapping[str, Any], Callable[[gym.vector.VectorEnv], Any]]],
) -> dict[str, np.ndarray]:
    """The comfort acceleration (m/s²) at every physics substep of one scenario under each
    policy — ``{label: (env_kwargs, make_policy)}`` — and under the reference hardware
    (label ``"reference"``), all on the same road and sensor noise. Each record spans the
    scenario's ``duration_s``, so its sampling rate is ``record.size / duration_s``
    (1 kHz at the default ``physics_dt``)."""
    out = {label: _rollout(env_id, [scenario], env_kwargs, make_policy, True)[1][:, 0]
           for label, (env_kwargs, make_policy) in policies.items()}
    env = make_env(env_id, road=scenario.road, speed_kmh=scenario.speed_kmh,
                   duration_s=scenario.duration_s)
    env.reset(seed=scenario.seed)
    out["reference"] = env.unwrapped.reference_episode()["acc"]
    return out


#: Env arguments that change what the controlled side sees or commands, not the reference
#: hardware's ride on a road: a reference run can be shared across them.
_CONTROL_ONLY_KWARGS = ("observation", "action_mode", "reward_weights", "comfort_weighting",
                        "actuator_lag_s", "actuator_delay_s", "sensor_noise")


def reference_metrics(env_id: str, suite: str | Suite = "test",
                      env_kwargs: Mapping[str, Any] | None = None) -> list[dict[str, float]]:
    """The reference hardware's metrics on each scenario of ``suite`` (in suite order), with
    the env arguments ``env_kwargs``: what :func:`evaluate` reports as ``reference_*``; and
    ``endstop_reference_contacts``, the end-stop reference's contacts there (the admissibility
    bar: the same hardware but on Macpherson-v0, where it is the CVD at its hardest)."""
    return _hardware_metrics(_run_reference, env_id, get_suite(env_id, suite).scenarios,
                             dict(env_kwargs or {}))


#: Runs some fixed hardware (no controller) on scenarios of one duration with the env
#: arguments given: ``run(env_id, scenarios, env_kwargs)`` → each scenario's metrics.
_HardwareRun = Callable[[str, list[Scenario], dict[str, Any]], list[dict[str, float]]]
#: Metrics of :func:`_hardware_metrics`, by (run, env id, scenario, physics arguments).
_HARDWARE_CACHE: dict[tuple, dict[str, float]] = {}
_HARDWARE_CACHE_SIZE = 4096


def _hardware_metrics(run: _HardwareRun, env_id: str, scenarios: Sequence[Scenario],
                     env_kwargs: Mapping[str, Any]) -> list[dict[str, float]]:
    """``run``'s metrics on each of ``scenarios`` (in order, any durations).

    ``run`` sees only the physics arguments of ``env_kwargs`` (not
    :data:`_CONTROL_ONLY_KWARGS`): its metrics are cached per scenario and those arguments,
    and the scenarios not cached yet run together, one batch per duration.
    """
    physics = {k: v for k, v in env_kwargs.items() if k not in _CONTROL_ONLY_KWARGS}
    key = _hashable(physics)
    found = {s: _HARDWARE_CACHE.get((run, env_id, s, key)) for s in scenarios}
    for group in _by_duration(s for s, m in found.items() if m is None):
        for s, m in zip(group, run(env_id, group, dict(physics)), strict=True):
            found[s] = m
            if key is not None:
                while len(_HARDWARE_CACHE) >= _HARDWARE_CACHE_SIZE:  # the oldest goes first
                    del _HARDWARE_CACHE[next(iter(_HARDWARE_CACHE))]
                _HARDWARE_CACHE[(run, env_id, s, key)] = m
    return [dict(cast("Mapping[str, float]", found[s])) for s in scenarios]  # each one ran


def _hashable(kwargs: Mapping[str, Any]) -> Hashable | None:
    """A cache key equal for equal env arguments (mappings and lists by value), or ``None``
    when some value cannot be one."""
    def freeze(value: Any) -> Any:
        if isinstance(value, Mapping):
            return tuple(sorted((k, freeze(v)) for k, v in value.items()))
        if isinstance(value, list | tuple):
            return tuple(freeze(v) for v in value)
        return value

    key = freeze(kwargs)
    try:
        hash(key)
    except TypeError:
        return None
    return key


def _run_reference(env_id: str, scenarios: list[Scenario], kwargs: dict[str, Any]
                   ) -> list[dict[str, float]]:
    """The reference hardware's metrics on each scenario's road (the same seed and draws as
    :func:`evaluate`'s rows), all scenarios as the rows of one vector env, each with
    ``endstop_reference_contacts``, the end-stop reference's contacts on that road."""
    env_kwargs, seeds, options = _batch(scenarios, kwargs)
    env = make_env(env_id, len(scenarios), **env_kwargs)
    try:
        env.reset(seed=seeds, options=options)
        out = env.unwrapped.reference_metrics()
        own_bar = env.unwrapped.definition.endstop_reference_setting is not None
        bars = env.unwrapped.endstop_reference_metrics() if own_bar else out
        for m, bar in zip(out, bars, strict=True):
            m["endstop_reference_contacts"] = bar["endstop_contacts"]
        return out
    finally:
        env.close()
