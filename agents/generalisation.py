"""Agents outside their training distribution, against the best classical controller there.

``suspension-bench generalisation`` runs the shipped agents (the seed each ships, see
:mod:`agents.seeds`) and every applicable baseline on shifted copies of an env's frozen suite
(the same scenarios and seeds, one thing changed) and reports, per shift, the agent's a_w over
the a_w of the best classical controller *under the same shift*, ranked by the leaderboard's
rule (admissible first, then by a_w; :func:`agents.leaderboard.rank_rows`). A ratio below 1
means the agent still beats every classical controller there.

The shifts are :mod:`suspension_env.shifts`' (an unseen speed, one ISO 8608 class rougher,
twice the sensor noise, ±10 % parameters); the unseen speed, the rougher classes and the ±10 %
parameters lie inside the training distribution of the agents trained with
``agents/hyperparams/*.yml``'s ``env_kwargs``, the doubled noise outside it.

The reference hardware runs under the same shift, so admissibility is judged on the shifted
roads too.

Each verdict comes with how often the suite's own sample gives it
(:func:`agents.ranking.verdict_stability`: paired bootstrap resamples of the scenarios).
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import suspension_env
from agents import leaderboard
from agents.ranking import (
    VERDICTS,
    decided_label,
    per_scenario,
    verdict_codes,
    verdict_stability,
)
from suspension_env import evaluation
from suspension_env.results_io import claim_folder, write_text_atomic
from suspension_env.shifts import SHIFTS, shifted
from suspension_env.validation import check_choice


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
                     "scenarios": len(chosen.scenarios), **result.aggregate,
                     "per_scenario": per_scenario(result.per_scenario)})
    return _against_best_classical(rows)


def _against_best_classical(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Rows ranked per (env, shift) by the leaderboard's rule, each with that group's best
    classical controller, its a_w over the best classical a_w and (agents) the
    :func:`verdict_stability` of its verdict against it."""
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
            if best is not None and r["kind"] == "agent":
                r["verdict_stability"] = verdict_stability(r, best)
        out += ranked
    return out


def best_agents(rows: Sequence[Mapping[str, Any]]) -> list[Mapping[str, Any]]:
    """Per (env, shift), the agent row ranked first by the leaderboard's rule (``rows`` as
    :func:`run` returns them, ranked per group), where the group has a classical row."""
    seen: set[tuple[str, str]] = set()
    out = []
    for r in rows:
        key = (r["env_id"], r["shift"])
        if r["kind"] == "agent" and r["best_classical"] is not None and key not in seen:
            seen.add(key)
            out.append(r)
    return out


def verdict(row: Mapping[str, Any]) -> str:
    """An agent row against its shift's best classical controller, by the leaderboard's rule:
    ``"no worse"`` (admissible as it is, or more so, and an a_w at most its), ``"inadmissible"``
    (the classical controller is admissible, the agent is not) or ``"worse"``."""
    return VERDICTS[int(verdict_codes(row["admissible"], row["best_classical_admissible"],
                                      row["a_w_over_best_classical"]))]


def markdown(rows: Sequence[Mapping[str, Any]]) -> str:
    """The best agent per (env, shift) against the best classical controller there, with the
    :func:`verdict` and whether the suite decides it (:func:`verdict_stability`,
    :func:`~agents.ranking.decided_label`); then per env one line per (shift, agent): its a_w
    over the best classical one's, and both controllers' admissibility under the shift."""
    header = ("| env | shift | agent | a_w (m/s²) | admissible | best classical | its a_w "
              "(m/s²) | admissible | agent / best classical |")

    def line(r: Mapping[str, Any]) -> str:
        return (f"| {r['env_id'].split('/')[1]} | {r['shift']} | {r['controller']} | "
                f"{r['a_w']:.3f} | {leaderboard.yes_no(r['admissible'])} | "
                f"{r['best_classical']} | {r['best_classical_a_w']:.3f} | "
                f"{leaderboard.yes_no(r['best_classical_admissible'])} | "
                f"{r['a_w_over_best_classical']:.3f} |")

    out = ["## The best agent under each shift", "",
           header + " verdict | the suite decides it |",
           "|---|---|---|---:|---|---|---:|---|---:|---|---|",
           *(f"{line(r)} {verdict(r)} | {decided_label(r['verdict_stability'])} |"
             for r in best_agents(rows)),
           "", "## Every agent", "", header, "|---|---|---|---:|---|---|---:|---|---:|",
           *(line(r) for r in rows if r["kind"] == "agent" and r["best_classical"] is not None)]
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
