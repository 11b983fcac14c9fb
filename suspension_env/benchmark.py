"""Speed of the environments against CartPole-v1 and against the bare NumPy plant update.

``python -m suspension_env.benchmark`` measures, in one run on this machine:

* CartPole-v1's single-env steps/s (the reference of a "fast" Gymnasium env);
* each env's single-env steps/s at its default configuration (``control_dt / physics_dt``
  substeps per step) and with ``control_dt = physics_dt`` (one substep per step);
* each vector env's env-steps/s at ``N = 1024`` (default configuration);
* the bare batched plant update at the same ``N``: ``X @ M.T`` with the env's own step matrix
  ``M`` for the linear plants, one batched RK4 step of the dynamics for the nonlinear
  Macpherson strut;

* the reset time of a single env and of the vector env (per row), and the memory the vector
  env allocates (``tracemalloc`` peak over construction, reset and a few steps);

* ``import suspension_env`` beyond NumPy's import, and the compiled step's warm-up: a fresh
  process making, resetting and stepping an env with numba's cache empty (cold: the kernel is
  compiled) and filled (cached), each in a subprocess;

and prints a Markdown table with the figures against the targets (per env class: the one-
actuator envs, the full cars, the nonlinear Macpherson strut):

1. single-env step time at the default configuration ≤ 3 / 5 / 10 × CartPole-v1's;
2. single-env step time with ``control_dt = physics_dt`` ≤ 2 / 4 / 4 × CartPole-v1's;
3. vector physics throughput (env-steps/s × substeps) ≥ 30 % of the bare update's rows/s;
4. reset ≤ 1 ms, for a single env and per row of the vector env at ``N = 1024``;
5. memory of the vector env at ``N = 1024`` ≤ 100 MB;
6. ``import suspension_env`` ≤ 1 s beyond NumPy's.

BLAS is pinned to one thread for the whole run (``threadpoolctl``): OpenBLAS threads small
products on this 2-core machine, which makes them slower and the figures noisy, and both the
env and the bare update it is compared with then run single-threaded.

Method: every figure is the best of a few repeats of a fixed number of calls timed with
:func:`time.perf_counter`, the garbage collector off while timing (as :mod:`timeit` does).
Single envs are the unwrapped envs (no Gymnasium wrappers) stepped with actions drawn
beforehand, reset (untimed) before each repeat, and reset inside the timed loop when an episode
ends (CartPole-v1 on termination; ours only if a repeat outlasts an episode). Vector envs are
reset once (untimed; its duration is reported) and a repeat never reaches the end of an
episode, so the figure excludes the amortised cost of the autoreset. "Updates/s" counts rows:
``N`` divided by the time of one batched update.

Options: ``--quick`` (fewer steps, for tests), ``--envs ID ...``, ``--json PATH`` (the figures,
written atomically). The speed targets live here, never in the unit tests.
"""

from __future__ import annotations

import argparse
import functools
import gc
import json
import math
import os
import platform
import sys
import time
import tracemalloc
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from threadpoolctl import threadpool_limits

import suspension_env
from suspension_env.envs.batched_plant import LinearBatchedPlant, MacphersonBatchedPlant
from suspension_env.plants import macpherson
from suspension_env.plants.discretize import rk4_step
from suspension_env.results_io import write_text_atomic

Array = np.ndarray

#: Batch size of the vector-env and bare-update figures.
NUM_ENVS = 1024

#: Target 3: vector physics throughput ≥ this fraction of the bare batched update's.
MIN_FRACTION_BARE = 0.30
#: Target 4: reset time (ms), single env and per row of the vector env.
MAX_RESET_MS = 1.0
#: Target 5: memory of the vector env at NUM_ENVS rows (MB).
MAX_VECTOR_MEMORY_MB = 100.0
#: Target 6: ``import suspension_env`` beyond NumPy's import (s).
MAX_IMPORT_S = 1.0
#: The fresh process of the warm-up figures: make, reset and step one env (the kernel's one
#: compilation serves every env).
_WARM_UP_SCRIPT = ("import time; t = time.perf_counter(); import gymnasium as gym, suspension_env; "
                   "env = gym.make('suspension/QuarterCar-v0'); env.reset(seed=0); "
                   "env.step(env.action_space.sample()); print(time.perf_counter() - t)")
_IMPORT_SCRIPT = ("import time, numpy; t = time.perf_counter(); import suspension_env; "
                  "print(time.perf_counter() - t)")
#: The one-substep configuration: control_dt = physics_dt = 1 ms, 1 s (1000-step) episodes.
ONE_SUBSTEP_KWARGS: dict[str, Any] = {"control_dt": 0.001, "physics_dt": 0.001, "duration_s": 1.0}
CARTPOLE_ID = "CartPole-v1"

TARGETS = (
    "T1: single-env step time (default config) <= 3x / 5x / 10x CartPole-v1's "
    "(one-actuator envs / full cars / Macpherson)",
    "T2: single-env step time (control_dt = physics_dt) <= 2x / 4x / 4x CartPole-v1's",
    f"T3: vector physics throughput (env-steps/s x substeps, N = {NUM_ENVS}) >= "
    f"{MIN_FRACTION_BARE:.0%} of the bare batched update's",
    f"T4: reset <= {MAX_RESET_MS:g} ms (single env, and per row of the vector env at "
    f"N = {NUM_ENVS})",
    f"T5: vector env memory at N = {NUM_ENVS} <= {MAX_VECTOR_MEMORY_MB:g} MB",
    f"T6: import suspension_env <= {MAX_IMPORT_S:g} s beyond NumPy's import",
)


@dataclass(frozen=True)
class Budget:
    """Calls per repeat and repeats of each measurement."""

    cartpole_steps: int
    single_steps: int
    vector_steps: int
    bare_min_time_s: float
    repeats: int


FULL = Budget(cartpole_steps=20_000, single_steps=500, vector_steps=60, bare_min_time_s=0.2,
              repeats=5)
QUICK = Budget(cartpole_steps=1_000, single_steps=30, vector_steps=2, bare_min_time_s=0.01,
               repeats=2)


# ------------------------------------------------------------------------------- timing
def _timed(fn: Callable[[], object]) -> float:
    """Seconds one call of ``fn`` takes, the garbage collector off."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        start = time.perf_counter()
        fn()
        return time.perf_counter() - start
    finally:
        if enabled:
            gc.enable()


def _best_rate(prepare: Callable[[], Callable[[], None]], calls: int, repeats: int
               ) -> tuple[float, list[float]]:
    """Best and all rates (calls/s) over ``repeats``; ``prepare()`` (untimed) returns the run."""
    rates = []
    for _ in range(repeats):
        run = prepare()
        rates.append(calls / _timed(run))
    return max(rates), rates


def cartpole_steps_per_s(budget: Budget, seed: int = 0) -> dict[str, Any]:
    """CartPole-v1, unwrapped, random pre-drawn actions, reset on termination."""
    env = gym.make(CARTPOLE_ID).unwrapped
    env.reset(seed=seed)
    actions = [int(a) for a in np.random.default_rng(seed).integers(0, 2, budget.cartpole_steps)]

    def run() -> None:
        step, reset = env.step, env.reset
        for a in actions:
            _, _, terminated, truncated, _ = step(a)
            if terminated or truncated:
                reset()

    best, rates = _best_rate(lambda: run, len(actions), budget.repeats)
    env.close()
    return {"steps_per_s": best, "repeats_steps_per_s": rates}


def single_steps_per_s(env_id: str, budget: Budget, seed: int = 0, **kwargs: Any
                       ) -> dict[str, Any]:
    """Steps/s of the unwrapped single env ``env_id`` made with ``kwargs``."""
    env: Any = gym.make(env_id, **kwargs).unwrapped
    shape = env.action_space.shape
    actions = list(np.random.default_rng(seed).uniform(-1.0, 1.0, (budget.single_steps, *shape))
                   .astype(np.float32))
    counter = iter(range(seed, seed + 1_000_000))

    def prepare() -> Callable[[], None]:
        env.reset(seed=next(counter))

        def run() -> None:
            step = env.step
            for a in actions:
                _, _, terminated, truncated, _ = step(a)
                if terminated or truncated:
                    env.reset(seed=next(counter))

        return run

    best, rates = _best_rate(prepare, len(actions), budget.repeats)
    substeps = env.config.substeps
    env.close()
    return {"steps_per_s": best, "repeats_steps_per_s": rates, "substeps": substeps}


def vector_env_steps_per_s(env_id: str, budget: Budget, num_envs: int = NUM_ENVS,
                           seed: int = 0) -> dict[str, Any]:
    """Env-steps/s (``num_envs`` × vector steps/s) of the batched NumPy vector env."""
    envs: Any = gym.make_vec(env_id, num_envs=num_envs, vectorization_mode="vector_entry_point")
    core = envs.unwrapped.core
    total = budget.vector_steps * budget.repeats
    if total >= core.horizon:
        raise ValueError(f"{total} vector steps would reach the end of the {core.horizon}-step "
                         "episodes (an autoreset); lower the vector step budget")
    reset_s = _timed(lambda: envs.reset(seed=seed))
    shape = envs.action_space.shape
    actions = list(np.random.default_rng(seed).uniform(-1.0, 1.0, (budget.vector_steps, *shape))
                   .astype(np.float32))

    def run() -> None:
        step = envs.step
        for a in actions:
            step(a)

    best, rates = _best_rate(lambda: run, len(actions), budget.repeats)
    substeps = core.config.substeps
    plant = core.plant
    envs.close()
    return {"env_steps_per_s": best * num_envs,
            "repeats_env_steps_per_s": [r * num_envs for r in rates],
            "substeps": substeps, "num_envs": num_envs, "reset_s": reset_s, "plant": plant}


def single_reset_ms(env_id: str, budget: Budget, seed: int = 0) -> float:
    """Mean time (ms) of a single env's ``reset(seed=…)`` over ``budget.repeats`` seeds."""
    env: Any = gym.make(env_id).unwrapped
    env.reset(seed=seed)  # the first reset builds caches; time the steady state
    times = [_timed(functools.partial(env.reset, seed=s))
             for s in range(seed + 1, seed + 1 + budget.repeats)]
    env.close()
    return 1e3 * sum(times) / len(times)


def vector_memory_mb(env_id: str, num_envs: int = NUM_ENVS, seed: int = 0, steps: int = 3
                     ) -> float:
    """Peak memory (MB, ``tracemalloc``: NumPy's arrays included) of making the vector env,
    resetting it and stepping it ``steps`` times."""
    gc.collect()
    tracemalloc.start()
    try:
        envs: Any = gym.make_vec(env_id, num_envs=num_envs,
                                 vectorization_mode="vector_entry_point")
        envs.reset(seed=seed)
        actions = np.zeros(envs.action_space.shape, dtype=np.float32)
        for _ in range(steps):
            envs.step(actions)
        peak = tracemalloc.get_traced_memory()[1]
        envs.close()
    finally:
        tracemalloc.stop()
    return peak / 2**20


def bare_update_rows_per_s(plant: Any, budget: Budget, num_envs: int = NUM_ENVS,
                           seed: int = 0) -> dict[str, Any]:
    """Rows/s of the plant's bare batched update at ``num_envs`` rows.

    Linear plants: ``X @ M.T`` with the plant's step matrix ``M`` (n, n + m + w) and a random
    ``X`` (num_envs, n + m + w). Macpherson: one :func:`rk4_step` of
    :func:`macpherson.make_dynamics` from small random states and inputs.
    """
    rng = np.random.default_rng(seed)
    if isinstance(plant, LinearBatchedPlant):
        M = plant._step_matrix
        X = rng.standard_normal((num_envs, M.shape[1]))
        MT = M.T

        def update() -> None:
            X @ MT

        kind = "matmul"
        shape = {"n": len(plant.state_names), "columns": int(M.shape[1])}
    elif isinstance(plant, MacphersonBatchedPlant):
        f = macpherson.make_dynamics(plant.params)
        x = 1e-3 * rng.standard_normal((num_envs, len(plant.state_names)))
        u = np.column_stack([100.0 * rng.standard_normal(num_envs),
                             1e-3 * rng.standard_normal(num_envs)])
        dt = plant.dt_s
        if not np.all(np.isfinite(rk4_step(f, x, u, dt))):
            raise FloatingPointError("the reference RK4 step is not finite")

        def update() -> None:
            rk4_step(f, x, u, dt)

        kind = "rk4"
        shape = {"n": len(plant.state_names), "columns": len(plant.state_names) + 2}
    else:
        raise TypeError(f"no bare update for plant {type(plant).__name__}")

    # Calls per repeat: enough for bare_min_time_s (as timeit's autorange).
    calls = 1
    while True:
        def run(k: int = calls) -> None:
            for _ in range(k):
                update()

        if _timed(run) >= budget.bare_min_time_s or calls >= 10_000_000:
            break
        calls *= 2
    best, rates = _best_rate(lambda: run, calls, budget.repeats)
    return {"kind": kind, "rows_per_s": best * num_envs,
            "repeats_rows_per_s": [r * num_envs for r in rates], "calls_per_repeat": calls,
            **shape}


def max_ratios(env_id: str) -> tuple[float, float]:
    """Targets 1 and 2 of ``env_id``: its single-env step time / CartPole-v1's at the default
    configuration and at one substep, declared by its plant definition
    (``PlantDefinition.benchmark_max_ratios``)."""
    env: Any = gym.make(env_id).unwrapped
    low, high = env.definition.benchmark_max_ratios
    env.close()
    return float(low), float(high)


def fresh_process_s(script: str, cold_cache: bool = False) -> float:
    """Seconds ``script`` (which prints them) measures in a fresh interpreter; with
    ``cold_cache`` numba's cache is an empty directory, so the kernel compiles."""
    import subprocess
    import tempfile

    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, **({"NUMBA_CACHE_DIR": cache} if cold_cache else {})}
        done = subprocess.run([sys.executable, "-c", script], env=env, check=True,
                              capture_output=True, text=True)
    return float(done.stdout.strip().splitlines()[-1])


def start_up(repeats: int) -> dict[str, float]:
    """The import (best of ``repeats``) and the warm-up, cold and cached (s)."""
    fresh_process_s(_WARM_UP_SCRIPT)  # fills the cache
    return {"import_s": min(fresh_process_s(_IMPORT_SCRIPT) for _ in range(repeats)),
            "warm_up_cold_s": fresh_process_s(_WARM_UP_SCRIPT, cold_cache=True),
            "warm_up_cached_s": min(fresh_process_s(_WARM_UP_SCRIPT) for _ in range(repeats))}


# ----------------------------------------------------------------------------- the run
def measure(env_ids: Sequence[str], budget: Budget, log: Callable[[str], None] = print
            ) -> dict[str, Any]:
    """All figures and verdicts, as written by ``--json``."""
    start = time.perf_counter()
    log("timing the import and the compiled step's warm-up ...")
    startup = start_up(budget.repeats)
    log(f"timing {CARTPOLE_ID} ...")
    cartpole = cartpole_steps_per_s(budget)
    cp_rate = cartpole["steps_per_s"]
    envs: dict[str, Any] = {}
    for env_id in env_ids:
        log(f"timing {env_id} ...")
        default = single_steps_per_s(env_id, budget)
        one = single_steps_per_s(env_id, budget, **ONE_SUBSTEP_KWARGS)
        vec = vector_env_steps_per_s(env_id, budget)
        bare = bare_update_rows_per_s(vec.pop("plant"), budget)
        physics = vec["env_steps_per_s"] * vec["substeps"]
        ratio_default = cp_rate / default["steps_per_s"]
        ratio_one = cp_rate / one["steps_per_s"]
        fraction = physics / bare["rows_per_s"]
        reset_single = single_reset_ms(env_id, budget)
        reset_row = 1e3 * vec["reset_s"] / vec["num_envs"]
        memory = vector_memory_mb(env_id)
        max_default, max_one = max_ratios(env_id)
        envs[env_id] = {
            "single_default": default,
            "single_one_substep": {**one, "kwargs": dict(ONE_SUBSTEP_KWARGS)},
            "vector": {**vec, "physics_rows_per_s": physics},
            "bare_update": bare,
            "ratio_step_time_default_vs_cartpole": ratio_default,
            "ratio_step_time_one_substep_vs_cartpole": ratio_one,
            "fraction_of_bare_update": fraction,
            "reset_ms_single": reset_single,
            "reset_ms_per_vector_row": reset_row,
            "vector_memory_mb": memory,
            "max_ratios": {"T1": max_default, "T2": max_one},
            "pass": {"T1": ratio_default <= max_default,
                     "T2": ratio_one <= max_one,
                     "T3": fraction >= MIN_FRACTION_BARE,
                     "T4": max(reset_single, reset_row) <= MAX_RESET_MS,
                     "T5": memory <= MAX_VECTOR_MEMORY_MB},
        }
    return {
        "machine": {"python": sys.version.split()[0], "numpy": np.__version__,
                    "gymnasium": gym.__version__, "platform": platform.platform(),
                    "processor": platform.processor() or platform.machine(),
                    "cpu_count": os.cpu_count()},
        "budget": budget.__dict__.copy(),
        "num_envs": NUM_ENVS,
        "blas_threads": 1,
        "targets": {"T1": {"text": TARGETS[0],
                           "max_ratio": {e: max_ratios(e)[0] for e in env_ids}},
                    "T2": {"text": TARGETS[1],
                           "max_ratio": {e: max_ratios(e)[1] for e in env_ids}},
                    "T3": {"text": TARGETS[2], "min_fraction": MIN_FRACTION_BARE},
                    "T4": {"text": TARGETS[3], "max_ms": MAX_RESET_MS},
                    "T5": {"text": TARGETS[4], "max_mb": MAX_VECTOR_MEMORY_MB},
                    "T6": {"text": TARGETS[5], "max_s": MAX_IMPORT_S}},
        "start_up": {**startup, "pass": {"T6": startup["import_s"] <= MAX_IMPORT_S}},
        "cartpole": cartpole,
        "envs": envs,
        "elapsed_s": time.perf_counter() - start,
    }


def _si(x: float) -> str:
    """``x`` with three significant digits and a k/M/G suffix."""
    for factor, suffix in ((1e9, "G"), (1e6, "M"), (1e3, "k")):
        if abs(x) >= factor:
            return f"{x / factor:.3g}{suffix}"
    return f"{x:.3g}"


def _verdict(ok: bool) -> str:
    return "PASS" if ok else "MISS"


def format_report(results: dict[str, Any]) -> str:
    """The Markdown report: reference figure, table, verdicts."""
    cp = results["cartpole"]["steps_per_s"]
    n = results["num_envs"]
    lines = [
        f"{CARTPOLE_ID} (unwrapped, single env): {_si(cp)} steps/s "
        f"({1e6 / cp:.1f} µs/step)",
        "",
        "Targets:",
        *(f"- {t}" for t in TARGETS),
        "",
        f"| env | substeps | single steps/s (default) | T1 step time / CartPole "
        f"| single steps/s (control_dt = physics_dt) | T2 step time / CartPole "
        f"| vector env-steps/s (N = {n}) | physics rows/s (× substeps) "
        f"| bare update rows/s (N = {n}) | T3 physics / bare (≥ {MIN_FRACTION_BARE:.0%}) "
        f"| T4 reset single / per vector row (≤ {MAX_RESET_MS:g} ms) "
        f"| T5 vector memory (≤ {MAX_VECTOR_MEMORY_MB:g} MB) |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    rk4 = False
    for env_id, r in results["envs"].items():
        bare = r["bare_update"]
        rk4 |= bare["kind"] == "rk4"
        note = " (RK4)" if bare["kind"] == "rk4" else ""
        p, limits = r["pass"], r["max_ratios"]
        lines.append(
            f"| {env_id} | {r['single_default']['substeps']} "
            f"| {_si(r['single_default']['steps_per_s'])} "
            f"| {r['ratio_step_time_default_vs_cartpole']:.1f}× (≤ {limits['T1']:g}) "
            f"{_verdict(p['T1'])} "
            f"| {_si(r['single_one_substep']['steps_per_s'])} "
            f"| {r['ratio_step_time_one_substep_vs_cartpole']:.1f}× (≤ {limits['T2']:g}) "
            f"{_verdict(p['T2'])} "
            f"| {_si(r['vector']['env_steps_per_s'])} "
            f"| {_si(r['vector']['physics_rows_per_s'])} "
            f"| {_si(bare['rows_per_s'])}{note} "
            f"| {r['fraction_of_bare_update']:.1%} {_verdict(p['T3'])} "
            f"| {r['reset_ms_single']:.2f} / {r['reset_ms_per_vector_row']:.2f} ms "
            f"{_verdict(p['T4'])} "
            f"| {r['vector_memory_mb']:.0f} MB {_verdict(p['T5'])} |")
    lines.append("")
    lines.append("Bare update: `X @ M.T` with the env's own step matrix M (n, n + m + w) and a "
                 f"random X ({n}, n + m + w) for the linear plants"
                 + ("; for the nonlinear Macpherson strut, one batched RK4 step of its dynamics "
                    "(macpherson.make_dynamics + discretize.rk4_step) — marked (RK4)."
                    if rk4 else "."))
    lines.append("Rows/s = N / time of one batched update; a vector env-step advances one row "
                 "by `substeps` physics updates. Vector figures exclude the reset (T4) and "
                 "autoreset. BLAS pinned to one thread (threadpoolctl).")
    up = results["start_up"]
    lines.append(f"`import suspension_env`: {up['import_s']:.2f} s beyond NumPy's "
                 f"{_verdict(up['pass']['T6'])}; a fresh process making, resetting and stepping "
                 f"an env: {up['warm_up_cold_s']:.1f} s with numba's cache empty (the kernel "
                 f"compiles), {up['warm_up_cached_s']:.1f} s with it filled.")
    lines.append("")
    lines.append("Verdict:")
    for key, text in zip(("T1", "T2", "T3", "T4", "T5"), TARGETS[:5], strict=True):
        met = [e for e, r in results["envs"].items() if r["pass"][key]]
        missed = [e for e, r in results["envs"].items() if not r["pass"][key]]
        if not missed:
            state = f"MET by all {len(met)} env(s)"
        elif not met:
            state = f"NOT MET by any of the {len(missed)} env(s)"
        else:
            state = f"met by {', '.join(met)}; missed by {', '.join(missed)}"
        lines.append(f"- {text}: {state}")
    lines.append(f"- {TARGETS[5]}: {'MET' if up['pass']['T6'] else 'NOT MET'} "
                 f"({up['import_s']:.2f} s)")
    lines.append("")
    lines.append(f"Measured in {results['elapsed_s']:.1f} s on {results['machine']['platform']} "
                 f"({results['machine']['cpu_count']} CPUs), Python "
                 f"{results['machine']['python']}, NumPy {results['machine']['numpy']}.")
    return "\n".join(lines)


def write_json_atomic(path: Path, data: dict[str, Any]) -> None:
    """Write ``data`` as JSON to ``path`` atomically (no NaN or inf allowed)."""
    write_text_atomic(path, json.dumps(data, indent=2, allow_nan=False) + "\n")


def _check_finite(data: Any, where: str = "results") -> None:
    """Every number in ``data`` finite (the JSON must not hold NaN/inf)."""
    if isinstance(data, dict):
        for k, v in data.items():
            _check_finite(v, f"{where}[{k!r}]")
    elif isinstance(data, list | tuple):
        for i, v in enumerate(data):
            _check_finite(v, f"{where}[{i}]")
    elif isinstance(data, float) and not math.isfinite(data):
        raise FloatingPointError(f"{where} is not finite: {data!r}")


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m suspension_env.benchmark",
        description="Steps/s of the suspension envs against CartPole-v1 and the bare NumPy "
                    "batched update, with the speed targets' PASS/MISS.")
    parser.add_argument("--quick", action="store_true",
                        help="few steps and repeats (a smoke test; the figures are noisy)")
    parser.add_argument("--envs", nargs="+", metavar="ID", choices=suspension_env.ENV_IDS,
                        default=list(suspension_env.ENV_IDS),
                        help="env ids to time (default: all six)")
    parser.add_argument("--json", type=Path, metavar="PATH",
                        help="also write the figures to PATH (atomically)")
    args = parser.parse_args(argv)
    with threadpool_limits(limits=1, user_api="blas"):
        results = measure(list(dict.fromkeys(args.envs)), QUICK if args.quick else FULL,
                          log=lambda msg: print(msg, file=sys.stderr, flush=True))
    results["quick"] = args.quick
    _check_finite(results)
    print(format_report(results))
    if args.json is not None:
        write_json_atomic(args.json, results)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
