"""The end-stop guard as an optional safety layer of a trained agent (leaderboard rows
``<ALGO>+guard`` and ``<ALGO>+guard-rough``).

The guard is :class:`baselines.guard.GuardedPolicy`, the one the classical ``<name>+guard``
rows run (:mod:`baselines.guard`): from the signals the agent itself observes it predicts the
stroke one horizon ahead and, near the end-stop and moving outward, commands the device's
strongest opposing force; elsewhere the agent's action passes unchanged. Its horizon and margin
are tuned for the shipped run of each (algorithm, env) on the **validation** suite with the
classical variants' grid and rule (:mod:`baselines.guard_tuning`: the lightest admissible
setting at the leaderboard's precision), and written beside the run as :data:`GUARD_FILE`
(``python -m agents.guarded --tune ENV_ID ...``). A second setting, tuned the same way on the
validation suite one ISO 8608 class rougher (``--tuned-on rougher_road``, as the classical
``+guard-rough`` variants), goes into :data:`GUARD_FILES`' ``guard-rough.yml``. The leaderboard
ranks each guarded agent as its own row, with the shipped run's setting applied to every seed
that has none of its own, for the spread over seeds.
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
from baselines.guard import GUARD_TUNINGS, GuardedPolicy, GuardSetting, _signal_kind
from baselines.guard_tuning import (
    HORIZON_GRID_S,
    MARGIN_GRID,
    TuningRow,
    choose,
    grid_rows,
    tuning_suite,
)
from suspension_env.results_io import write_text_atomic
from suspension_env.rollout import make_env

#: The tuned guards of a run folder, written beside its model, by the shift of the validation
#: suite they were tuned on (:data:`baselines.guard.GUARD_TUNINGS`).
GUARD_FILES: dict[str, str] = {shift: f"{suffix.lstrip('+')}.yml"  # guard.yml, guard-rough.yml
                               for shift, suffix in GUARD_TUNINGS.items()}
#: The guard tuned on the validation suite itself.
GUARD_FILE = GUARD_FILES["nominal"]


def guard_applies(env_id: str, env_kwargs: dict[str, Any]) -> bool:
    """Whether the guard has a stroke signal on ``env_id`` as the agent observes it (its
    sensors' strokes, or Sohn et al. 2004's frozen filter on Macpherson-v0's accelerometer)."""
    with make_env(env_id, **env_kwargs) as env:
        return _signal_kind(spec_of(env), None) is not None


def guarded_policy(run_dir: Path, env: Any, setting: GuardSetting) -> GuardedPolicy:
    """The run's policy with the guard ``setting`` on ``env``."""
    return GuardedPolicy(load_policy(run_dir, env), env, horizon_s=setting.horizon_s,
                         margin=setting.margin)


def read_setting(run_dir: Path, tuned_on: str = "nominal") -> GuardSetting | None:
    """The guard of a run folder tuned on the ``tuned_on`` validation suite
    (:data:`GUARD_FILES`), or ``None`` if it has none."""
    path = Path(run_dir) / GUARD_FILES[tuned_on]
    if not path.is_file():
        return None
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    try:
        return GuardSetting(float(data["horizon_s"]), float(data["margin"]))
    except (TypeError, KeyError, ValueError) as error:
        raise ValueError(f"{path}: a guard setting needs horizon_s and margin in the guard's "
                         f"ranges ({error})") from None


def validation_key(run_dir: Path, tuned_on: str = "nominal") -> tuple[bool, float]:
    """A guarded run's score on the suite its guard was tuned on, as a sort key: ``(not
    admissible, mean a_w)`` of the chosen setting's grid point in its :data:`GUARD_FILES`
    file (a file without that point sorts last)."""
    setting = read_setting(run_dir, tuned_on)
    if setting is None:
        return (True, math.inf)
    data = yaml.safe_load((Path(run_dir) / GUARD_FILES[tuned_on]).read_text(encoding="utf-8"))
    for row in data.get("grid") or ():
        if (row["horizon_s"], row["margin"]) == (setting.horizon_s, setting.margin):
            return (not row["admissible"], float(row["mean_a_w"]))
    return (True, math.inf)


def shipped_guarded_run(runs: Sequence[Path], tuned_on: str = "nominal") -> Path | None:
    """The run of ``runs`` (seeds of one agent) that ships with the guard tuned on the
    ``tuned_on`` validation suite: of those with such a guard, the best guarded on that suite
    (admissible first, then lowest a_w; ties to the first), or ``None`` if none has one. The
    guard can make admissible a seed whose own best policy was not, so this may be another seed
    than the unguarded row's."""
    tuned = [run for run in runs if (Path(run) / GUARD_FILES[tuned_on]).is_file()]
    return min(tuned, key=lambda run: validation_key(run, tuned_on)) if tuned else None


def tune(run_dir: Path, *, suite: str = "validation", tuned_on: str = "nominal",
         horizons_s: Sequence[float] = HORIZON_GRID_S, margins: Sequence[float] = MARGIN_GRID
         ) -> tuple[list[TuningRow], GuardSetting, int]:
    """Every grid point of the guard on the run's policy over ``suite`` (never the test suite)
    under the ``tuned_on`` shift and the agent unguarded (first row), the setting
    :func:`baselines.guard_tuning.choose` picks, and the end-stop reference's contacts there;
    all grid points run as rows of one vector env per scenario duration."""
    run_dir = Path(run_dir)
    config = yaml.safe_load((run_dir / "config.yml").read_text(encoding="utf-8"))
    env_id = config["env_id"]
    chosen, extra, reference = tuning_suite(env_id, suite, tuned_on)
    kwargs = {**scoring_env_kwargs(config["hyperparams"].get("env_kwargs")), **extra}
    rows = grid_rows(env_id, chosen, kwargs, agent_label(config) + GUARD_TUNINGS[tuned_on],
                     reference, horizons_s, margins,
                     lambda env: load_policy(run_dir, env),
                     lambda env, h, m: GuardedPolicy(load_policy(run_dir, env), env,
                                                     horizon_s=h, margin=m))
    return rows, choose(rows), reference


def write_setting(run_dir: Path, rows: Sequence[TuningRow], setting: GuardSetting,
                  suite: str = "validation", tuned_on: str = "nominal") -> Path:
    """The :data:`GUARD_FILES` file of ``tuned_on`` in ``run_dir``: the setting, the suite and
    shift it was tuned on and every grid point's figures (so the choice can be read back)."""
    data = {"horizon_s": setting.horizon_s, "margin": setting.margin, "tuned_on": suite,
            "shift": tuned_on,
            "rule": "baselines.guard_tuning.choose: the lightest admissible setting",
            "grid": [{"horizon_s": r.horizon_s, "margin": r.margin,
                      "mean_a_w": round(r.mean_a_w, 6), "endstop_contacts": r.endstop_contacts,
                      "guard_share": round(r.guard_share, 6), "admissible": r.admissible}
                     for r in rows]}
    return write_text_atomic(Path(run_dir) / GUARD_FILES[tuned_on],
                             yaml.safe_dump(data, sort_keys=False))


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m agents.guarded", description=(
        "Tune the end-stop guard of each shipped agent (the run each (algorithm, env) ships) "
        "on the validation suite (or its copy one road class rougher) and write it beside the "
        "run."))
    parser.add_argument("--tune", nargs="+", metavar="ENV_ID", required=True)
    parser.add_argument("--algo", nargs="+", choices=AGENT_KINDS, default=list(AGENT_KINDS),
                        help="the kinds of shipped agent tuned (folders of agents/trained; "
                        "default: all)")
    parser.add_argument("--all-seeds", action="store_true", help="tune every seed's run, not "
                        "only the shipped one (the guarded row ships the best guarded seed)")
    parser.add_argument("--tuned-on", choices=list(GUARD_TUNINGS), default="nominal",
                        help="the shift of the validation suite tuned on: nominal (guard.yml, "
                        "the +guard row) or rougher_road (guard-rough.yml, +guard-rough)")
    args = parser.parse_args(argv)
    for env_id in args.tune:
        for agent in shipped_agents(env_id):
            if agent.algo in args.algo:
                for run in agent.runs if args.all_seeds else agent.runs[:1]:
                    _tune_and_write(env_id, f"{agent.label} {run.name}", run,
                                    agent.env_kwargs, args.tuned_on)
    return 0


def _tune_and_write(env_id: str, name: str, run: Path, env_kwargs: dict[str, Any],
                    tuned_on: str) -> None:
    """Tune the guard of ``run`` on the ``tuned_on`` validation suite, write it beside the run
    and print the change."""
    if not guard_applies(env_id, env_kwargs):
        print(f"{env_id} {name}: the guard has no stroke signal", flush=True)
        return
    rows, setting, reference = tune(run, tuned_on=tuned_on)
    write_setting(run, rows, setting, tuned_on=tuned_on)
    plain, chosen = rows[0], next(r for r in rows[1:] if (r.horizon_s, r.margin) == (
        setting.horizon_s, setting.margin))
    print(f"{env_id} {name}: a_w {plain.mean_a_w:.4f}, {plain.endstop_contacts} contacts -> "
          f"{setting} a_w {chosen.mean_a_w:.4f}, {chosen.endstop_contacts} contacts "
          f"[reference {reference}] on the {tuned_on} validation suite", flush=True)


if __name__ == "__main__":
    sys.exit(main())
