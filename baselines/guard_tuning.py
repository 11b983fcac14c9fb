"""Tuning the end-stop guard's horizon and margin on the validation suite (never on test).

``python -m baselines.guard_tuning --tune ENV_ID [--variant NAME ...] [--out FILE]`` runs, per
guarded variant of ``ENV_ID`` (:data:`VARIANTS`), the controller without the guard and every
point of the grid :data:`HORIZON_GRID_S` × :data:`MARGIN_GRID` on the validation suite, in the
leaderboard's configuration of that controller, and prints and writes (atomically, JSON) the
mean a_w, the end-stop contacts summed over the suite and the share of actuator-steps the guard
commanded. All grid points run as the rows of one vector env per scenario duration (the guard
takes one horizon and margin per row), each row with its scenario's seed, road and speed, as
:func:`suspension_env.evaluation.evaluate` runs them — the same figures.

A ``<name>+guard-rough`` variant is tuned the same way on the validation suite one ISO 8608
class rougher (its ``tuned_on`` shift, :func:`suspension_env.shifts.shifted`), the end-stop
reference run on those rougher roads too.

The rule (:func:`choose`): among the settings with no more contacts than the end-stop
reference on the same scenarios (:func:`endstop_reference_contacts`), the lowest mean a_w at
the leaderboard's precision (:data:`A_W_RESOLUTION_M_S2`), ties to the lighter guard (the
larger margin, then the shorter horizon); if no setting meets it, the fewest contacts, then the
same order. The chosen values go into :data:`baselines.guard.TUNED` (``TUNED_ROUGH``).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from baselines.base import Controller
from baselines.env_ids import (
    FULL_CAR,
    FULL_CAR_SEMI_ACTIVE,
    MACPHERSON,
    QUARTER_CAR,
    QUARTER_CAR_SEMI_ACTIVE,
    TRACTOR,
)
from baselines.guard import GUARD_TUNINGS, GUARDED, GuardSetting, check_guard_parameters
from suspension_env.evaluation import Suite, get_suite, reference_metrics
from suspension_env.results_io import write_text_atomic
from suspension_env.rollout import make_env, rollout
from suspension_env.shifts import shifted

Array = np.ndarray

#: The grid: horizons τ (s) and margins (fractions of the travel).
HORIZON_GRID_S = (0.01, 0.02, 0.03, 0.05)
MARGIN_GRID = (0.6, 0.7, 0.8, 0.9)

#: m/s², a_w differences below this (the leaderboard's 3 decimals) do not decide the setting.
A_W_RESOLUTION_M_S2 = 1e-3

#: The guarded laws tuned on each env (registry names without the guard: each is tuned as
#: ``<name>+guard`` and ``<name>+guard-rough``, :data:`VARIANTS`).
GUARDED_LAWS: dict[str, tuple[str, ...]] = {
    TRACTOR: ("skyhook", "lqg"),
    MACPHERSON: ("skyhook", "adaptive_lqg"),
    QUARTER_CAR_SEMI_ACTIVE: ("skyhook",),
    FULL_CAR_SEMI_ACTIVE: ("skyhook",),
    QUARTER_CAR: ("LQSOFq2",),
    FULL_CAR: ("LQRf3",),
    "suspension/QuarterCarPreview-v0": ("preview_lqr",),
    "suspension/FullCarPreview-v0": ("LQRf3", "preview_lqr"),
}
#: The guarded variants tuned on each env (registry names).
VARIANTS: dict[str, tuple[str, ...]] = {
    env_id: tuple(law + suffix for suffix in GUARD_TUNINGS.values() for law in laws)
    for env_id, laws in GUARDED_LAWS.items()}


@dataclass(frozen=True)
class TuningRow:
    """One grid point (``horizon_s`` = ``margin`` = ``None``: the controller unguarded):
    mean a_w (m/s²) and summed end-stop contacts over the suite, the share of actuator-steps
    the guard commanded, and whether the contacts are within the end-stop reference's."""

    variant: str
    horizon_s: float | None
    margin: float | None
    mean_a_w: float
    endstop_contacts: int
    guard_share: float
    admissible: bool


def configuration(env_id: str, cls: type[Controller]) -> dict[str, str]:
    """The leaderboard's configuration of ``cls`` on ``env_id``
    (:meth:`baselines.base.Controller.configuration`: the sensors if it can run on them, else
    the state; its first mode); ``ValueError`` where it does not apply."""
    found = cls.configuration(env_id)
    if found is None:
        raise ValueError(f"{cls.name} does not apply to {env_id}")
    return found


def suite_rollout(env_id: str, suite: str | Suite, env_kwargs: dict[str, Any], copies: int,
                  make_policy: Callable[[Any, int], Any]) -> dict[str, Array]:
    """``copies`` blocks of the suite's scenarios (block-major rows) in one vector env per
    duration, the policy built by ``make_policy(env, rows)``: per block the mean a_w (m/s²), the
    summed contacts and the guard's mean share of actuator-steps (0 for an unguarded policy)."""
    scenarios = get_suite(env_id, suite).scenarios
    groups: dict[float, list[int]] = {}
    for i, s in enumerate(scenarios):
        groups.setdefault(s.duration_s, []).append(i)
    a_w = np.zeros((copies, len(scenarios)))
    contacts = np.zeros((copies, len(scenarios)), dtype=int)
    share = np.zeros((copies, len(scenarios)))
    for index in groups.values():
        rows = [scenarios[i] for i in index] * copies
        speeds = [s.speed_kmh for s in rows]
        env = make_env(env_id, len(rows), road="random", speed_kmh=(min(speeds), max(speeds)),
                       duration_s=rows[0].duration_s, **env_kwargs)
        try:
            policy = make_policy(env, len(rows))
            run = rollout(env, policy, seed=[s.seed for s in rows],
                          options={"road": [s.road for s in rows], "speed_kmh": speeds})
        finally:
            env.close()
        m = run.info["metrics"]
        a_w[:, index] = np.asarray(m["a_w"], dtype=float).reshape(copies, -1)
        contacts[:, index] = np.asarray(m["endstop_contacts"]).reshape(copies, -1)
        steps = getattr(policy, "guard_steps", None)
        if steps is not None:
            share[:, index] = (steps.sum(axis=1) / (run.steps * steps.shape[1])).reshape(
                copies, -1)
    return {"a_w": a_w.mean(axis=1), "contacts": contacts.sum(axis=1),
            "guard_share": share.mean(axis=1)}


def endstop_reference_contacts(env_id: str, suite: str | Suite = "validation",
                               env_kwargs: dict[str, Any] | None = None) -> int:
    """End-stop contacts of the end-stop reference summed over ``suite`` with the env arguments
    ``env_kwargs`` (:func:`suspension_env.evaluation.reference_metrics`'
    ``endstop_reference_contacts``: the reference hardware's, except on Macpherson-v0, where it
    is the CVD held at h = 1)."""
    return int(sum(m["endstop_reference_contacts"]
                   for m in reference_metrics(env_id, suite, env_kwargs)))


def tuning_suite(env_id: str, suite: str, shift: str) -> tuple[Suite, dict[str, Any], int]:
    """The suite a guard of ``env_id`` is tuned on: ``suite`` (never ``"test"``) under ``shift``
    (:func:`suspension_env.shifts.shifted`), the env arguments the shift adds, and the end-stop
    reference's contacts there."""
    if suite == "test":
        raise ValueError("suite must not be 'test': the guard is tuned on validation")
    chosen, extra = shifted(env_id, suite, shift)
    return chosen, extra, endstop_reference_contacts(env_id, chosen, extra)


def choose(rows: Sequence[TuningRow]) -> GuardSetting:
    """The rule of the module docstring over the guarded ``rows``."""
    best = min((r for r in rows if r.horizon_s is not None), key=lambda r: (
        not r.admissible, 0 if r.admissible else r.endstop_contacts,
        round(r.mean_a_w / A_W_RESOLUTION_M_S2), -r.margin, r.horizon_s))
    return GuardSetting(best.horizon_s, best.margin)


def tune(env_id: str, variant: str, *, suite: str = "validation",
         horizons_s: Sequence[float] = HORIZON_GRID_S, margins: Sequence[float] = MARGIN_GRID
         ) -> tuple[list[TuningRow], GuardSetting, int]:
    """Every grid point (``horizons_s`` × ``margins``) of ``variant`` on ``env_id`` and the
    controller unguarded (first row) on ``suite`` under the variant's ``tuned_on`` shift, the
    chosen setting, and the end-stop reference's contacts there (the admissibility bar)."""
    if variant not in VARIANTS.get(env_id, ()):
        raise ValueError(f"variant must be one of {list(VARIANTS.get(env_id, ()))} on "
                         f"{env_id}, got {variant!r}")
    cls = GUARDED[variant]
    chosen, extra, reference = tuning_suite(env_id, suite, cls.tuned_on)
    kwargs, tuned = {**configuration(env_id, cls), **extra}, cls.tuned_kwargs(env_id)
    rows = grid_rows(env_id, chosen, kwargs, variant, reference, horizons_s, margins,
                     lambda env: cls.inner_type(env, **tuned),
                     lambda env, h, m: cls(env, horizon_s=h, margin=m, **tuned))
    return rows, choose(rows), reference


def grid_rows(env_id: str, suite: str | Suite, env_kwargs: dict[str, Any], variant: str,
              reference_contacts: int, horizons_s: Sequence[float], margins: Sequence[float],
              plain: Callable[[Any], Any], guarded: Callable[[Any, Array, Array], Any]
              ) -> list[TuningRow]:
    """The policy ``plain(env)`` unguarded (first row) and ``guarded(env, horizons, margins)``
    (one horizon and margin per row of the vector env) at every grid point, on ``suite``."""
    check_guard_parameters(list(horizons_s), list(margins))
    grid = [(float(h), float(m)) for h in horizons_s for m in margins]

    def grid_policy(env: Any, n: int) -> Any:
        per = n // len(grid)
        return guarded(env, np.repeat([h for h, _ in grid], per),
                       np.repeat([m for _, m in grid], per))

    alone = suite_rollout(env_id, suite, env_kwargs, 1, lambda env, n: plain(env))
    res = suite_rollout(env_id, suite, env_kwargs, len(grid), grid_policy)
    points = [(None, None, alone, 0), *((h, m, res, i) for i, (h, m) in enumerate(grid))]
    return [TuningRow(variant, h, m, float(r["a_w"][i]), int(r["contacts"][i]),
                      float(r["guard_share"][i]), bool(r["contacts"][i] <= reference_contacts))
            for h, m, r, i in points]


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m baselines.guard_tuning", description=(
        "Tune the end-stop guard of each guarded variant on an env's validation suite (the "
        "+guard-rough variants on its copy one road class rougher)."))
    parser.add_argument("--tune", metavar="ENV_ID", required=True, choices=sorted(VARIANTS))
    parser.add_argument("--variant", action="append", help="only this variant (repeatable)")
    parser.add_argument("--out", type=Path, help="JSON file of every grid point (atomic)")
    parser.add_argument("--horizons", type=float, nargs="+", default=HORIZON_GRID_S,
                        metavar="S", help=f"horizons τ, s (default {HORIZON_GRID_S})")
    parser.add_argument("--margins", type=float, nargs="+", default=MARGIN_GRID,
                        help=f"margins, fractions of the travel (default {MARGIN_GRID})")
    args = parser.parse_args(argv)
    env_id = args.tune
    record: dict[str, Any] = {"env_id": env_id, "suite": "validation", "variants": {}}
    for variant in args.variant or VARIANTS[env_id]:
        rows, best, reference = tune(env_id, variant, horizons_s=args.horizons,
                                     margins=args.margins)
        print(f"{env_id} {variant}: end-stop reference {reference} contacts on the "
              f"{GUARDED[variant].tuned_on} validation suite", flush=True)
        for r in rows:
            setting = ("unguarded" if r.horizon_s is None
                       else f"tau {r.horizon_s * 1e3:.0f} ms, margin {r.margin:.1f}")
            print(f"  {variant:20s} {setting:26s} a_w {r.mean_a_w:.4f}  contacts "
                  f"{r.endstop_contacts:3d}  guard {100 * r.guard_share:5.2f} % of steps"
                  f"{'  admissible' if r.admissible else ''}", flush=True)
        print(f"  -> ({GUARDED[variant].inner_type.name!r}, {env_id!r}): {best}", flush=True)
        record["variants"][variant] = {"tuned_on": GUARDED[variant].tuned_on,
                                       "reference_contacts": reference,
                                       "rows": [asdict(r) for r in rows], "best": asdict(best)}
        if args.out is not None:
            write_text_atomic(args.out, json.dumps(record, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())

__all__ = ["A_W_RESOLUTION_M_S2", "GUARDED_LAWS", "HORIZON_GRID_S", "MARGIN_GRID", "VARIANTS",
           "TuningRow", "choose", "configuration", "endstop_reference_contacts", "main",
           "suite_rollout", "tune", "tuning_suite"]
