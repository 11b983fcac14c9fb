"""The end-stop guard as an optional safety layer of a trained agent (leaderboard rows
``<ALGO>+guard``).

The guard is :class:`baselines.guard.GuardedPolicy`, the one the classical ``<name>+guard``
rows run (:mod:`baselines.guard`): from the signals the agent itself observes it predicts the
stroke one horizon ahead and, near the end-stop and moving outward, commands the device's
strongest opposing force; elsewhere the agent's action passes unchanged. Its horizon and margin
are tuned for the shipped run of each (algorithm, env) on the **validation** suite with the
classical variants' grid and rule (:mod:`baselines.guard_tuning`: the lightest admissible
setting at the leaderboard's precision), and written beside the run as :data:`GUARD_FILE`
(``python -m agents.guarded --tune ENV_ID ...``). The leaderboard ranks the guarded agent as its
own row, with the shipped run's setting applied to every seed for the spread over seeds.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml

from agents.ranking import scoring_env_kwargs
from agents.residual import load_policy
from agents.seeds import AGENT_KINDS, agent_label, shipped_agents
from baselines.base import spec_of
from baselines.guard import GuardedPolicy, GuardSetting, _signal_kind
from baselines.guard_tuning import (
    HORIZON_GRID_S,
    MARGIN_GRID,
    TuningRow,
    choose,
    endstop_reference_contacts,
    grid_rows,
)
from suspension_env.results_io import write_text_atomic
from suspension_env.rollout import make_env

#: The tuned guard of a run folder, written beside its model.
GUARD_FILE = "guard.yml"


def guard_applies(env_id: str, env_kwargs: dict[str, Any]) -> bool:
    """Whether the guard has a stroke signal on ``env_id`` as the agent observes it (its
    sensors' strokes, or Sohn et al. 2004's frozen filter on Macpherson-v0's accelerometer)."""
    with make_env(env_id, **env_kwargs) as env:
        return _signal_kind(spec_of(env), None) is not None


def guarded_policy(run_dir: Path, env: Any, setting: GuardSetting) -> GuardedPolicy:
    """The run's policy with the guard ``setting`` on ``env``."""
    return GuardedPolicy(load_policy(run_dir, env), env, horizon_s=setting.horizon_s,
                         margin=setting.margin)


def read_setting(run_dir: Path) -> GuardSetting | None:
    """The tuned guard of a run folder (:data:`GUARD_FILE`), or ``None`` if it has none."""
    path = Path(run_dir) / GUARD_FILE
    if not path.is_file():
        return None
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    try:
        return GuardSetting(float(data["horizon_s"]), float(data["margin"]))
    except (TypeError, KeyError, ValueError) as error:
        raise ValueError(f"{path}: a guard setting needs horizon_s and margin in the guard's "
                         f"ranges ({error})") from None


def validation_key(run_dir: Path) -> tuple[bool, float]:
    """A guarded run's score on the suite its guard was tuned on, as a sort key: ``(not
    admissible, mean a_w)`` of the chosen setting's grid point in :data:`GUARD_FILE` (a file
    without that point sorts last)."""
    setting = read_setting(run_dir)
    if setting is None:
        return (True, math.inf)
    data = yaml.safe_load((Path(run_dir) / GUARD_FILE).read_text(encoding="utf-8"))
    for row in data.get("grid") or ():
        if (row["horizon_s"], row["margin"]) == (setting.horizon_s, setting.margin):
            return (not row["admissible"], float(row["mean_a_w"]))
    return (True, math.inf)


def shipped_guarded_run(runs: Sequence[Path]) -> Path | None:
    """The run of ``runs`` (seeds of one agent) that ships with the guard: of those with a
    tuned guard, the best guarded on validation (admissible first, then lowest a_w; ties to
    the first), or ``None`` if none has one. The guard can make admissible a seed whose own
    best policy was not, so this may be another seed than the unguarded row's."""
    tuned = [run for run in runs if (Path(run) / GUARD_FILE).is_file()]
    return min(tuned, key=validation_key) if tuned else None


def tune(run_dir: Path, *, suite: str = "validation",
         horizons_s: Sequence[float] = HORIZON_GRID_S,
         margins: Sequence[float] = MARGIN_GRID) -> tuple[list[TuningRow], GuardSetting]:
    """Every grid point of the guard on the run's policy over ``suite`` (never the test suite)
    and the agent unguarded (first row), and the setting :func:`baselines.guard_tuning.choose`
    picks; all grid points run as rows of one vector env per scenario duration."""
    if suite == "test":
        raise ValueError("suite must not be 'test': the guard is tuned on validation")
    run_dir = Path(run_dir)
    config = yaml.safe_load((run_dir / "config.yml").read_text(encoding="utf-8"))
    env_id, kwargs = config["env_id"], scoring_env_kwargs(config["hyperparams"].get(
        "env_kwargs"))
    rows = grid_rows(env_id, suite, kwargs, f"{agent_label(config)}+guard",
                     endstop_reference_contacts(env_id, suite), horizons_s, margins,
                     lambda env: load_policy(run_dir, env),
                     lambda env, h, m: GuardedPolicy(load_policy(run_dir, env), env,
                                                     horizon_s=h, margin=m))
    return rows, choose(rows)


def write_setting(run_dir: Path, rows: Sequence[TuningRow], setting: GuardSetting,
                  suite: str = "validation") -> Path:
    """:data:`GUARD_FILE` in ``run_dir``: the setting, the suite it was tuned on and every
    grid point's figures (so the choice can be read back)."""
    data = {"horizon_s": setting.horizon_s, "margin": setting.margin, "tuned_on": suite,
            "rule": "baselines.guard_tuning.choose: the lightest admissible setting",
            "grid": [{"horizon_s": r.horizon_s, "margin": r.margin,
                      "mean_a_w": round(r.mean_a_w, 6), "endstop_contacts": r.endstop_contacts,
                      "guard_share": round(r.guard_share, 6), "admissible": r.admissible}
                     for r in rows]}
    return write_text_atomic(Path(run_dir) / GUARD_FILE, yaml.safe_dump(data, sort_keys=False))


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m agents.guarded", description=(
        "Tune the end-stop guard of each shipped agent (the run each (algorithm, env) ships) "
        "on the validation suite and write it beside the run."))
    parser.add_argument("--tune", nargs="+", metavar="ENV_ID", required=True)
    parser.add_argument("--algo", nargs="+", choices=AGENT_KINDS, default=list(AGENT_KINDS),
                        help="the kinds of shipped agent tuned (folders of agents/trained; "
                        "default: all)")
    parser.add_argument("--all-seeds", action="store_true", help="tune every seed's run, not "
                        "only the shipped one (the guarded row ships the best guarded seed)")
    args = parser.parse_args(argv)
    for env_id in args.tune:
        for agent in shipped_agents(env_id):
            if agent.algo in args.algo:
                for run in agent.runs if args.all_seeds else agent.runs[:1]:
                    _tune_and_write(env_id, f"{agent.label} {run.name}", run,
                                    agent.env_kwargs)
    return 0


def _tune_and_write(env_id: str, name: str, run: Path, env_kwargs: dict[str, Any]) -> None:
    """Tune the guard of ``run`` on validation, write it beside the run and print the change."""
    if not guard_applies(env_id, env_kwargs):
        print(f"{env_id} {name}: the guard has no stroke signal", flush=True)
        return
    rows, setting = tune(run)
    write_setting(run, rows, setting)
    plain, chosen = rows[0], next(r for r in rows[1:] if (r.horizon_s, r.margin) == (
        setting.horizon_s, setting.margin))
    print(f"{env_id} {name}: a_w {plain.mean_a_w:.4f}, {plain.endstop_contacts} contacts -> "
          f"{setting} a_w {chosen.mean_a_w:.4f}, {chosen.endstop_contacts} contacts "
          f"[reference {endstop_reference_contacts(env_id)}]", flush=True)


if __name__ == "__main__":
    sys.exit(main())
