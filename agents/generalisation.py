"""Agents outside their training distribution, against the best classical controller there.

``suspension-bench generalisation`` runs the shipped agents (the seed each ships, see
:mod:`agents.seeds`) and every applicable baseline on shifted copies of an env's frozen suite
(the same scenarios and seeds, one thing changed) and reports, per shift, the agent's a_w over
the a_w of the best classical controller *under the same shift*, ranked by the leaderboard's
rule (admissible first, then by a_w; :func:`agents.leaderboard.rank_rows`). A ratio below 1
means the agent still beats every classical controller there.

The shifts (each outside the suites; the unseen speed, the rougher classes and the ±10 %
parameters lie inside the training distribution of the agents trained with
``agents/hyperparams/*.yml``'s ``env_kwargs``, the doubled noise outside it):

* ``nominal`` — the suite itself;
* ``unseen_speed`` — every scenario at the env's declared ``unseen_speed_kmh``
  (:class:`~suspension_env.registration.EnvDeclaration`: above every suite speed);
* ``rougher_road`` — every ISO 8608 class one class rougher (A → B, …), Sohn et al. 2004's paved →
  unpaved run on classes one rougher than the env's default; the bump unchanged;
* ``double_sensor_noise`` — ``sensor_noise = 2`` (twice every sensor's noise);
* ``parameters_10pct`` — every mass, stiffness and damping parameter scaled by a factor drawn
  per episode from U(0.9, 1.1) (``randomize``; the controllers keep their nominal design).

The reference hardware runs under the same shift, so admissibility is judged on the shifted
roads too.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import gymnasium as gym

import suspension_env
from agents import leaderboard
from suspension_env import evaluation, registration
from suspension_env.envs.config import RANDOMIZE_PREFIXES, randomized_fields
from suspension_env.results_io import claim_folder, write_text_atomic
from suspension_env.roads import ROAD_CLASSES
from suspension_env.validation import check_choice

SHIFTS = ("nominal", "unseen_speed", "rougher_road", "double_sensor_noise",
          "parameters_10pct")
#: Relative half-range of the ``parameters_10pct`` shift.
PARAMETER_SPREAD = 0.1


def unseen_speed_kmh(env_id: str) -> float:
    """The speed of the ``unseen_speed`` shift on ``env_id`` (km/h), as its module declares it;
    ``ValueError`` for an env that declares none."""
    speed = registration.declaration(env_id).unseen_speed_kmh
    if speed is None:
        raise ValueError(f"{env_id} declares no unseen_speed_kmh (EnvDeclaration): the "
                         "unseen_speed shift needs one")
    return speed


def _unwrapped(env_id: str) -> Any:
    """The env ``env_id`` at its defaults (its configuration and parameters), closed."""
    with gym.make(env_id) as env:
        return env.unwrapped


def _rougher(road_class: str) -> str:
    classes = list(ROAD_CLASSES)
    return classes[min(classes.index(road_class) + 1, len(classes) - 1)]


def shifted(env_id: str, suite: str, shift: str) -> tuple[evaluation.Suite, dict[str, Any]]:
    """The suite ``suite`` of ``env_id`` under ``shift`` (see the module doc), and the env
    arguments the shift adds."""
    check_choice("shift", shift, SHIFTS)
    base = evaluation.get_suite(env_id, suite)
    scenarios = base.scenarios
    kwargs: dict[str, Any] = {}
    if shift == "unseen_speed":
        speed = unseen_speed_kmh(env_id)
        scenarios = tuple(dataclasses.replace(s, speed_kmh=speed) for s in scenarios)
    elif shift == "rougher_road":
        scenarios = tuple(dataclasses.replace(s, road=_rougher(s.road))
                          if s.road in ROAD_CLASSES else s for s in scenarios)
        if any(s.road == "paved_unpaved" for s in scenarios):
            default = _unwrapped(env_id).config.paved_unpaved_classes
            kwargs["paved_unpaved_classes"] = tuple(_rougher(c) for c in default)
    elif shift == "double_sensor_noise":
        kwargs["sensor_noise"] = 2.0
    elif shift == "parameters_10pct":
        params = _unwrapped(env_id).params
        kwargs["randomize"] = {c: PARAMETER_SPREAD for c in RANDOMIZE_PREFIXES
                               if randomized_fields(params, c)}
    name = base.name if shift == "nominal" else f"{base.name}+{shift}"
    return evaluation.Suite(name, env_id, scenarios), kwargs


def run(env_ids: Sequence[str], suite: str = "test", shifts: Sequence[str] = SHIFTS,
        names: Sequence[str] | None = None, progress: bool = True) -> list[dict[str, Any]]:
    """Every baseline (or those in ``names``) and shipped agent of each env on each shift of
    ``suite``: one row per (env, shift, controller), with the best classical controller of
    that shift and each row's a_w over its a_w."""
    from tqdm import tqdm

    for shift in shifts:
        check_choice("shift", shift, SHIFTS)
    work = []
    for env_id in env_ids:
        entries = leaderboard.baseline_entries(env_id, names) + leaderboard.agent_entries(env_id)
        for shift in shifts:
            chosen, extra = shifted(env_id, suite, shift)
            work += [(env_id, shift, chosen, extra, entry) for entry in entries]
    rows: list[dict[str, Any]] = []
    bar = tqdm(work, desc="generalisation", unit="run", disable=not progress)
    for env_id, shift, chosen, extra, entry in bar:
        bar.set_postfix_str(f"{env_id.split('/')[1]} {shift}: {entry.name}")
        result = evaluation.evaluate(None, env_id, chosen, env_kwargs={**entry.env_kwargs,
                                                                       **extra},
                                     make_policy=entry.make_policy)
        rows.append({"env_id": env_id, "shift": shift, "suite": chosen.name,
                     "controller": entry.name, "kind": entry.kind,
                     "scenarios": len(chosen.scenarios), **result.aggregate})
    return _against_best_classical(rows)


def _against_best_classical(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Rows ranked per (env, shift) by the leaderboard's rule, each with that group's best
    classical controller and its a_w over the best classical a_w."""
    out = []
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for r in rows:
        groups.setdefault((r["env_id"], r["shift"]), []).append(r)
    for group in groups.values():
        ranked = leaderboard.rank_rows(group)
        best = next((r for r in ranked if r["kind"] == "baseline"), None)
        for r in ranked:
            r.update(dict.fromkeys(("best_classical", "best_classical_a_w",
                                    "best_classical_admissible", "a_w_over_best_classical"))
                     if best is None else
                     {"best_classical": best["controller"], "best_classical_a_w": best["a_w"],
                      "best_classical_admissible": best["admissible"],
                      "a_w_over_best_classical": r["a_w"] / best["a_w"]})
        out += ranked
    return out


def markdown(rows: Sequence[Mapping[str, Any]]) -> str:
    """Per env, one line per (shift, agent): its a_w over the best classical one's, and both
    controllers' admissibility under the shift."""
    out = ["| env | shift | agent | a_w (m/s²) | admissible | best classical | its a_w "
           "(m/s²) | admissible | agent / best classical |",
           "|---|---|---|---:|---|---|---:|---|---:|"]
    for r in rows:
        if r["kind"] != "agent" or r["best_classical"] is None:
            continue
        out.append(f"| {r['env_id'].split('/')[1]} | {r['shift']} | {r['controller']} | "
                   f"{r['a_w']:.3f} | {leaderboard.yes_no(r['admissible'])} | "
                   f"{r['best_classical']} | {r['best_classical_a_w']:.3f} | "
                   f"{leaderboard.yes_no(r['best_classical_admissible'])} | "
                   f"{r['a_w_over_best_classical']:.3f} |")
    return "\n".join(out) + "\n"


def main(env_ids: Sequence[str] | None, suite: str, shifts: Sequence[str] | None,
         names: Sequence[str] | None, out_dir: Path, force: bool = False) -> None:
    """The ``suspension-bench generalisation`` command: ``generalisation.md`` and ``.json``
    in ``out_dir``, claimed before any work and written as one set (as
    :func:`agents.leaderboard.main` writes its folder)."""
    ids = list(env_ids or suspension_env.ENV_IDS)
    for env_id in ids:
        check_choice("env", env_id, list(suspension_env.ENV_IDS))
    with claim_folder(out_dir, force=force) as out:
        rows = run(ids, suite, list(shifts or SHIFTS), names)
        table = markdown(rows)
        out.write(lambda folder: [
            write_text_atomic(folder / "generalisation.json",
                              json.dumps(rows, indent=1, allow_nan=False)),
            write_text_atomic(folder / "generalisation.md",
                              f"# Generalisation\n\nSuite `{suite}` and its shifts (see "
                              "`agents/generalisation.py`).\n\n" + table)])
    print(table)
    print(f"wrote {out_dir / 'generalisation.md'} and {out_dir / 'generalisation.json'}")
