"""Sweeps of :func:`agents.training.train` on Ray Tune: seeds × a hyperparameter grid.

Each trial is one ``train`` run (its run folder under ``out``, named as ``suspension-bench
train`` names it, so trials never share one), scored on the env's validation suite during
training; every score goes to Tune as it is made (``a_w``, ``endstop_contacts``,
``admissible``, ``timesteps``, and the trial's ``run_dir``), so Tune's schedulers and searchers
can act on it. When the sweep ends, one results table ``out/sweep.csv`` / ``out/sweep.json``
lists every trial with the score of the policy its run kept (read back from the run folder),
in the leaderboard's order: admissible first, then lowest a_w. The run folders enter the
leaderboard with ``suspension-bench leaderboard --run <run_dir> ...``.

Ray runs locally by default (one trial per CPU); with ``address`` it joins an existing
cluster (``ray start --head`` …), where ``out`` must be a folder every node writes (a shared
filesystem) and every node needs this package installed. Needs the ``ray`` extra
(``pip install "suspension-env[ray]"``).
"""

from __future__ import annotations

import csv
import io
import itertools
import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from agents.ranking import is_admissible
from agents.training import ALGOS, plan_run, train
from suspension_env.results_io import write_text_atomic
from suspension_env.validation import check_choice

#: The results table's fixed columns (the grid's keys come after ``seed``).
COLUMNS = ("trial", "seed", "run_dir", "status", "a_w", "endstop_contacts",
           "endstop_reference_contacts", "admissible", "selected_at_timestep")


def parse_grid(pairs: Sequence[str]) -> dict[str, list[Any]]:
    """``KEY:[V1, V2, ...]`` strings (values in YAML) as a grid; ``ValueError`` otherwise."""
    grid = {}
    for pair in pairs:
        key, sep, values = pair.partition(":")
        parsed = yaml.safe_load(values) if sep else None
        if not key or not isinstance(parsed, list) or not parsed:
            raise ValueError(f"grid entries must be KEY:[V1, V2, ...] (a non-empty YAML list), "
                             f"got {pair!r}")
        grid[key] = parsed
    return grid


def _params(point: Mapping[str, Any]) -> list[str]:
    """A grid point as ``train``'s ``KEY:VALUE`` overrides (JSON is YAML)."""
    return [f"{k}:{json.dumps(v)}" for k, v in point.items()]


def trials(grid: Mapping[str, Sequence[Any]], seeds: Sequence[int]) -> list[dict[str, Any]]:
    """Every (seed, grid point) combination as a trial's config."""
    keys = list(grid)
    return [{"seed": seed, **dict(zip(keys, values, strict=True))}
            for seed in seeds for values in itertools.product(*(grid[k] for k in keys))]


def plan(algo: str, env_id: str, seeds: Sequence[int], grid: Mapping[str, Sequence[Any]],
         out: Path, force: bool = False) -> list[dict[str, Any]]:
    """Check the whole sweep before any work: every trial's overrides and run folder
    (:func:`agents.training.plan_run`); two trials never share a folder. Returns the trials."""
    check_choice("algo", algo, ALGOS)
    if not seeds:
        raise ValueError("seeds must name at least one seed")
    configs = trials(grid, seeds)
    folders = [plan_run(algo, env_id, c["seed"], out, _params(_point(c)), force)[2]
               for c in configs]
    if len(set(folders)) != len(folders):
        raise ValueError("two trials would share a run folder: repeated seeds or grid values")
    return configs


def _point(config: Mapping[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in config.items() if k != "seed"}


def _trial(config: dict[str, Any], *, algo: str, env_id: str, out: str, timesteps: int | None,
           n_envs: int | None, evaluations: int, suite: str, force: bool) -> None:
    """One Tune trial: a ``train`` run reporting each validation score to Tune."""
    from ray import tune

    params = _params(_point(config))
    run_dir = str(plan_run(algo, env_id, config["seed"], Path(out), params, force)[2])

    def report(timesteps_done: int, score: Mapping[str, float]) -> None:
        tune.report({"timesteps": timesteps_done, "a_w": score["a_w"],
                     "endstop_contacts": score["endstop_contacts"],
                     "admissible": is_admissible(score), "run_dir": run_dir})

    train(algo, env_id, timesteps=timesteps, seed=config["seed"], n_envs=n_envs, out=Path(out),
          progress_bar=False, evaluations=evaluations, suite=suite, params=params, verbose=0,
          force=force, report=report)


def sweep(algo: str, env_id: str, *, seeds: Sequence[int] = (0,),
          grid: Mapping[str, Sequence[Any]] | None = None, out: Path = Path("sweeps"),
          timesteps: int | None = None, n_envs: int | None = None, evaluations: int = 10,
          suite: str = "validation", address: str | None = None, cpus_per_trial: float = 1,
          force: bool = False, scheduler: Any = None, verbose: int = 1) -> list[dict[str, Any]]:
    """Run every (seed, grid point) trial of ``train(algo, env_id, ...)`` on Ray Tune and
    write the results table (see the module doc); returns its rows, best first.

    ``grid`` maps hyperparameters (keys of the YAML entry or the algorithm's constructor, as
    ``train``'s ``params``) to the values to try; ``scheduler`` is a Tune trial scheduler (e.g.
    ``ray.tune.schedulers.ASHAScheduler()``), on the metric ``a_w`` (minimised).
    ``address`` is an existing Ray cluster's (default: a local Ray on this machine's CPUs)."""
    import ray
    from ray import tune

    grid = dict(grid or {})
    out = Path(out).resolve()
    configs = plan(algo, env_id, seeds, grid, out, force)
    if cpus_per_trial <= 0:
        raise ValueError(f"cpus_per_trial must be > 0, got {cpus_per_trial}")
    if not ray.is_initialized():
        ray.init(address=address, include_dashboard=False, log_to_driver=verbose > 1,
                 configure_logging=verbose > 1)
    trainable = tune.with_resources(
        tune.with_parameters(_trial, algo=algo, env_id=env_id, out=str(out),
                             timesteps=timesteps, n_envs=n_envs, evaluations=evaluations,
                             suite=suite, force=force),
        {"cpu": cpus_per_trial})
    space = {"seed": tune.grid_search(list(seeds)),
             **{k: tune.grid_search(list(v)) for k, v in grid.items()}}
    tuner = tune.Tuner(
        trainable, param_space=space,
        tune_config=tune.TuneConfig(metric="a_w", mode="min", scheduler=scheduler),
        run_config=tune.RunConfig(name=f"{algo}_{env_id.split('/')[1]}",
                                  storage_path=str(out / "tune"), verbose=verbose))
    results = tuner.fit()
    trials = [results[i] for i in range(len(results))]  # a ResultGrid indexes its trials
    rows = results_table([(r.config or {}, r.metrics or {}, r.error) for r in trials], grid,
                         algo, env_id, out)
    assert len(rows) == len(configs)
    write_results(rows, list(grid), out)
    return rows


def results_table(trial_results: Sequence[tuple[Mapping[str, Any], Mapping[str, Any], Any]],
                  grid: Mapping[str, Any], algo: str, env_id: str, out: Path
                  ) -> list[dict[str, Any]]:
    """One row per trial: its config, and the score of the policy its run folder kept (from
    ``config.yml`` and ``evaluations.npz``), best first in the leaderboard's order."""
    rows = []
    for i, (config, metrics, error) in enumerate(trial_results):
        run_dir = Path(metrics.get("run_dir") or plan_run(
            algo, env_id, config["seed"], out, _params(_point(config)), force=True)[2])
        row: dict[str, Any] = {"trial": i, "seed": int(config["seed"]),
                               **{k: config[k] for k in grid}, "run_dir": str(run_dir),
                               "status": "error" if error else "done"}
        if not error and (run_dir / "config.yml").is_file():
            kept = yaml.safe_load((run_dir / "config.yml").read_text(encoding="utf-8"))
            with np.load(run_dir / "evaluations.npz") as curve:
                at = int(np.flatnonzero(curve["timesteps"] == kept["selected_at_timestep"])[0])
                row.update(a_w=float(curve["a_w"][at]),
                           endstop_contacts=int(curve["endstop_contacts"][at]),
                           endstop_reference_contacts=int(
                               curve["endstop_reference_contacts"][at]))
            row["admissible"] = is_admissible(row)
            row.update(selected_at_timestep=int(kept["selected_at_timestep"]))
        rows.append(row)
    return sorted(rows, key=lambda r: (r["status"] != "done", not r.get("admissible", False),
                                       r.get("a_w", np.inf), r["trial"]))


def write_results(rows: Sequence[Mapping[str, Any]], grid_keys: Sequence[str], out: Path
                  ) -> list[Path]:
    """``out/sweep.json`` and ``out/sweep.csv``, each written atomically."""
    fields = [*COLUMNS[:2], *grid_keys, *COLUMNS[2:]]
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=fields, extrasaction="ignore")
    writer.writeheader()
    writer.writerows(rows)
    return [write_text_atomic(out / "sweep.json", json.dumps(list(rows), indent=1)),
            write_text_atomic(out / "sweep.csv", buffer.getvalue())]
