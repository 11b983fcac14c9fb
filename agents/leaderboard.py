"""The leaderboard: every applicable controller of every env on a frozen suite, ranked by a_w.

The ranking rule is :mod:`agents.ranking`'s: admissible controllers (no more end-stop contacts
over the suite than the env's end-stop reference: the reference hardware, or on Macpherson-v0
the CVD at its hardest setting, ``SuspensionEnv.endstop_reference_metrics``) first, by ISO 2631
a_w, then the inadmissible ones, also by a_w. Comfort reductions are against the reference
hardware. Contacts are also shown per hour of driving, with their 95 % Poisson interval
(:func:`contact_rate`). Road holding (the RMS dynamic tyre load ratio) is shown beside a_w in the
tables and in the trade-off figure, but it does not constrain the ranking.

Each row says which suite and how many scenarios produced it. Outputs — ``leaderboard.md``,
``leaderboard.json``, ``leaderboard.csv`` and, per env, an a_w bar chart, a trade-off figure
(a_w against RMS stroke and against road holding) and the time history and PSD of the comfort
acceleration on one scenario for the reference hardware, the best classical controller and the
best agent — are written atomically.
"""

from __future__ import annotations

import csv
import datetime
import functools
import importlib
import io
import json
import os
import sys
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

import baselines
import suspension_env
from agents import ranking, seeds
from agents.ranking import is_admissible, rank_rows, scoring_env_kwargs
from suspension_env import evaluation
from suspension_env.results_io import (
    check_writable,
    claim_folder,
    save_figure_atomic,
    write_text_atomic,
)

COLUMNS = ("a_w", "rms_acc", "peak_acc", "vdv", "mtvv", "crest_factor", "reduction_rms_acc",
           "reduction_a_w", "rms_stroke", "max_stroke", "endstop_contacts",
           "rms_dynamic_tire_load_ratio", "rms_force", "passivity_violations",
           "infeasible_commands")
#: The references' metrics on the same scenarios (one value per env and suite).
REFERENCE_COLUMNS = (*(k for k in evaluation.METRIC_UNITS if k.startswith("reference_")),
                     "endstop_reference_contacts", "reference_name", "endstop_reference_name")
#: Contacts per hour of driving (1/h), its 95 % Poisson interval, the suite's driving time (h).
RATE_COLUMNS = ("endstop_contacts_per_hour", "endstop_contacts_per_hour_low",
                "endstop_contacts_per_hour_high", "driving_h")
#: The spread over an agent's training seeds (:func:`seed_spread`).
SPREAD_COLUMNS = ("seeds", "iqm_a_w_ratio", "iqm_a_w_ratio_low", "iqm_a_w_ratio_high",
                  "seed_admissible")


@dataclass(frozen=True)
class Entry:
    """A controller as the leaderboard runs it: name, env arguments, how to build it, and
    whether it is a registered baseline, a shipped agent or a user's policy."""

    name: str
    env_kwargs: dict[str, Any]
    make_policy: Callable[[Any], Any]
    kind: str = "baseline"
    #: An agent's training seeds: every run folder of its (algorithm, env), the shipped one
    #: first; the leaderboard reports the spread over them.
    runs: tuple[Path, ...] = ()
    #: The one env a trained run applies to; ``None``: every env.
    env_id: str | None = None
    #: How each of ``runs`` becomes a policy on an env, for the spread over seeds; ``None``:
    #: the run's own policy (``TrainedAgent.load``).
    run_policy: Callable[[Path, Any], Any] | None = None


def baseline_entries(env_id: str, names: Sequence[str] | None = None) -> list[Entry]:
    """The registered baselines that apply to ``env_id``, each in its first workable
    configuration: on the sensors if it can, else on the full state (marked ``"(state)"``)."""
    entries = []
    for name, cls in baselines.REGISTRY.items():
        if names is not None and name not in names:
            continue
        configuration = cls.configuration(env_id)
        if configuration is not None:
            entries.append(Entry(name + _state_mark(configuration), configuration,
                                 functools.partial(_make_baseline, name,
                                                   cls.tuned_kwargs(env_id))))
    return entries


def agent_entries(env_id: str, guarded: bool = True) -> list[Entry]:
    """The shipped trained agents of ``env_id`` (:func:`agents.seeds.shipped_agents`: per
    algorithm, the run whose policy is best on the validation suite, then its other seeds) and,
    with ``guarded``, each with its end-stop guards (``<ALGO>+guard``, ``<ALGO>+guard-rough``,
    :mod:`agents.guarded`) where one of its runs holds a tuned one."""
    from agents.guarded import guarded_policy, read_setting, shipped_guarded_run
    from baselines.guard import GUARD_TUNINGS

    entries = []
    for agent in seeds.shipped_agents(env_id):
        best, n = agent.runs[0], len(agent.runs)
        state = _state_mark(agent.env_kwargs)
        entries.append(Entry(agent.label + state + _seed_suffix(best, n), agent.env_kwargs,
                             functools.partial(load_run, best), "agent", runs=agent.runs))
        for tuned_on, suffix in GUARD_TUNINGS.items() if guarded else ():
            shield = shipped_guarded_run(agent.runs, tuned_on)
            if shield is None:
                continue
            shipped = read_setting(shield, tuned_on)

            def run_policy(run: Path, env: Any, t: str = tuned_on, s: Any = shipped) -> Any:
                # each seed with its own tuned guard, else the shipped guarded run's
                return guarded_policy(run, env, read_setting(run, t) or s)

            entries.append(Entry(f"{agent.label}{suffix}{state}{_seed_suffix(shield, n)}",
                                 agent.env_kwargs, functools.partial(run_policy, shield), "agent",
                                 runs=(shield, *(r for r in agent.runs if r != shield)),
                                 run_policy=run_policy))
    return entries


def _state_mark(env_kwargs: Mapping[str, Any]) -> str:
    """``" (state)"`` for a row that reads the true state, not the sensors."""
    return " (state)" if env_kwargs.get("observation") == "state" else ""


def _make_baseline(name: str, kwargs: dict[str, Any], env: Any) -> Any:
    return baselines.make(name, env, **kwargs)


def load_run(run: Path, env: Any = None) -> Any:
    """A run folder's policy on ``env`` (:func:`agents.residual.load_policy`: the trained
    agent, around its base controller built from ``env`` when the run is residual)."""
    from agents.residual import load_policy  # torch, only when agents are ranked

    return load_policy(run, env)


def _seed_suffix(run: Path, n_seeds: int) -> str:
    """An agent row's seed label, the run's folder under its env's: ``" (seed1 of 3)"``,
    ``" (skyhook_on_off/seed1 of 3)"`` in a group folder, ``" (seed0)"`` for a single run."""
    name = "/".join(run.relative_to(seeds.TRAINED_DIR).parts[2:])
    return f" ({name} of {n_seeds})" if n_seeds > 1 else f" ({name})" if name else ""


def user_entry(spec: str) -> Entry:
    """``module:attribute`` — a policy object with SB3's ``predict``, or a callable building one
    from the env (``attribute(env) -> policy``); it runs on the env's default arguments. The
    module is imported from the current folder too, as ``python -m`` would; ``ValueError``
    naming ``spec`` when it cannot be imported or lacks the attribute."""
    module_name, _, attribute = spec.partition(":")
    if not module_name or not attribute:
        raise ValueError(f"--controller must be module:attribute, got {spec!r}")
    if os.getcwd() not in sys.path:  # the user's own folder, as ``python -m`` would
        sys.path.insert(0, os.getcwd())
    try:
        module = importlib.import_module(module_name)
    except Exception as error:  # whatever the module raises while it is imported
        raise ValueError(f"--controller {spec}: importing {module_name} failed: "
                         f"{type(error).__name__}: {error}") from error
    try:
        obj = getattr(module, attribute)
    except AttributeError:
        raise ValueError(f"--controller {spec}: module {module_name} has no attribute "
                         f"{attribute!r}") from None
    if hasattr(obj, "predict"):
        return Entry(spec, {}, lambda env: obj, "user")
    if callable(obj):
        return Entry(spec, {}, obj, "user")
    raise ValueError(f"{spec} is neither a policy with predict() nor a callable building one")


def run_entry(path: Path | str) -> Entry:
    """A user's trained run folder — ``suspension-bench train``'s or rl-baselines3-zoo's
    (:func:`agents.run_folder.read_run`) — ranked on its own env with the env arguments it was
    trained with."""
    from agents.run_folder import check_run, read_run

    run = read_run(path)
    check_run(run)  # a damaged run is refused before any evaluation, naming its folder
    return Entry(f"{run.config['algo'].upper()} ({run.path})",
                 scoring_env_kwargs(run.env_kwargs), functools.partial(load_run, run.path),
                 "user", env_id=run.env_id)


def entries(env_id: str, names: Sequence[str] | None = None, extra: Sequence[Entry] = ()
            ) -> list[Entry]:
    """Everything the leaderboard ranks on ``env_id``: baselines, shipped agents, the
    ``extra`` entries that apply to it."""
    return [*baseline_entries(env_id, names), *agent_entries(env_id),
            *(e for e in extra if e.env_id in (None, env_id))]


def run(env_ids: Sequence[str], suite: str = "test", names: Sequence[str] | None = None,
        extra: Sequence[Entry] = (), progress: bool = True) -> list[dict[str, Any]]:
    """Evaluate the entries of each env on ``suite``; rows ranked per env (see module doc)."""
    from tqdm import tqdm

    work = [(env_id, entry) for env_id in env_ids for entry in entries(env_id, names, extra)]
    bar = tqdm(work, desc="leaderboard", unit="controller", disable=not progress)
    references = {env_id: _reference_names(env_id) for env_id in env_ids}
    rows = []
    for env_id, entry in bar:
        bar.set_postfix_str(f"{env_id.split('/')[1]}: {entry.name}")
        result = evaluation.evaluate(None, env_id, suite, env_kwargs=entry.env_kwargs,
                                     make_policy=entry.make_policy)
        rows.append({"env_id": env_id, "controller": entry.name, "kind": entry.kind,
                     "suite": suite, "scenarios": len(result.scenarios), **result.aggregate,
                     **contact_rate(result), **references[env_id],
                     **seed_spread(env_id, suite, entry, result),
                     "per_scenario": ranking.per_scenario(result.per_scenario)})
    return rank_rows(rows)


def contact_rate(result: evaluation.EvaluationResult) -> dict[str, float]:
    """End-stop contacts per hour of the suite's driving, with the 95 % Poisson interval
    (:func:`~suspension_env.metrics.event_rate_per_hour`) and the driving time (h)."""
    from suspension_env.metrics import event_rate_per_hour

    hours = sum(s.duration_s for s in result.scenarios) / 3600.0
    rate, low, high = event_rate_per_hour(round(result.aggregate["endstop_contacts"]), hours)
    return {"endstop_contacts_per_hour": rate, "endstop_contacts_per_hour_low": low,
            "endstop_contacts_per_hour_high": high, "driving_h": hours}


def _reference_names(env_id: str) -> dict[str, str]:
    """The env's comfort and end-stop references in words (``reference_names``)."""
    from suspension_env.rollout import make_env

    names = make_env(env_id).unwrapped.reference_names
    return {"reference_name": names["comfort"], "endstop_reference_name": names["endstop"]}


def seed_spread(env_id: str, suite: str, entry: Entry,
                result: evaluation.EvaluationResult) -> dict[str, Any]:
    """The spread over an agent's training seeds (``entry.runs``; ``result`` is the first, the
    shipped run's): each seed's a_w, contacts and admissibility on ``suite``, and the interquartile
    mean of the per-scenario a_w ratio to the reference over seeds × scenarios with its 95 %
    bootstrap interval (:func:`agents.seeds.iqm_with_ci`). A baseline is one deterministic
    run: its IQM over the scenarios, the interval the point itself."""
    from agents.seeds import a_w_ratios, iqm_with_ci

    results = [result]
    build = entry.run_policy or load_run
    results += [evaluation.evaluate(None, env_id, suite, env_kwargs=entry.env_kwargs,
                                    make_policy=functools.partial(build, run))
                for run in entry.runs[1:]]
    iqm, low, high = iqm_with_ci(np.stack([a_w_ratios(r) for r in results]))
    aggregates = [r.aggregate for r in results]
    return {"seeds": len(results), "seed_runs": [run.name for run in entry.runs],
            "iqm_a_w_ratio": iqm, "iqm_a_w_ratio_low": low,
            "iqm_a_w_ratio_high": high, "seed_a_w": [a["a_w"] for a in aggregates],
            "seed_endstop_contacts": [a["endstop_contacts"] for a in aggregates],
            "seed_admissible": sum(is_admissible(a) for a in aggregates)}


def _by_env(rows: Sequence[dict[str, Any]]) -> dict[str, list[dict[str, Any]]]:
    """``rows`` grouped by env id, in order of first appearance."""
    return {env: [r for r in rows if r["env_id"] == env] for env in dict.fromkeys(
        r["env_id"] for r in rows)}


def _contacts(row: Mapping[str, Any]) -> str:
    """End-stop contacts beside the end-stop reference's, e.g. ``"3 (ref 5)"``."""
    return f"{row['endstop_contacts']:.0f} (ref {row['endstop_reference_contacts']:.0f})"


def _rate(row: Mapping[str, Any]) -> str:
    """Contacts per hour with the 95 % interval, e.g. ``"8.6 [0.22, 48]"``."""
    low, rate, high = (row[f"endstop_contacts_per_hour{s}"] for s in ("_low", "", "_high"))
    return f"{_short(rate)} [{_short(low)}, {_short(high)}]"


def _short(x: float) -> str:
    """Three significant digits, without an exponent."""
    return f"{x:.3g}" if abs(x) < 1000 else f"{x:.0f}"


def markdown(rows: Sequence[dict[str, Any]]) -> str:
    """One table per env, in rank order, under the two references' values."""
    out = []
    units = evaluation.METRIC_UNITS
    for env_id, env_rows in _by_env(rows).items():
        first = env_rows[0]
        out.append(f"### {env_id} — suite `{first['suite']}`, {first['scenarios']} scenarios, "
                   f"{first['driving_h'] * 60:.1f} min of driving\n")
        out.append(f"Reference hardware (comfort), {first['reference_name']}: a_w "
                   f"{first['reference_a_w']:.4g} m/s², RMS stroke "
                   f"{first['reference_rms_stroke']:.4g} m, RMS dynamic tyre load ratio "
                   f"{first['reference_rms_dynamic_tire_load_ratio']:.4g}, "
                   f"{_count(first['reference_endstop_contacts'], 'end-stop contact')}. "
                   f"End-stop reference (admissible: at most its contacts), "
                   f"{first['endstop_reference_name']}: "
                   f"{_count(first['endstop_reference_contacts'], 'contact')}.\n")
        out.append("| rank | controller | admissible | "
                   + " | ".join(f"{c} ({units[c]})" for c in COLUMNS)
                   + " | contacts/h [95 % CI] |")
        out.append("|---:|---|---|" + "---:|" * (len(COLUMNS) + 1))
        for r in env_rows:
            out.append(f"| {r['rank']} | {r['controller']} | {yes_no(r['admissible'])} | "
                       + " | ".join(f"{r[c]:.4g}" for c in COLUMNS) + f" | {_rate(r)} |")
        out.append("")
        spread = seeds_markdown(env_rows)
        if spread:
            out.append("Agents' training seeds (a_w in m/s²):\n\n" + spread)
    return "\n".join(out)


def yes_no(flag: bool) -> str:
    return "yes" if flag else "no"


def summary_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """One compact table of every env's ranking (the docs' Leaderboard page): a_w, its
    reduction against the reference hardware, RMS acceleration, road holding, end-stop contacts
    beside the end-stop reference's, contacts per hour with their 95 % interval, and
    admissibility."""
    out = ["| env | rank | controller | kind | a_w (m/s²) | a_w reduction vs reference (%) "
           "| a_w / reference, IQM [95 % CI] over seeds × scenarios | RMS acc (m/s²) "
           "| RMS dynamic tyre load ratio | end-stop contacts (end-stop ref) "
           "| contacts/h [95 % CI] | admissible |",
           "|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        out.append(f"| {r['env_id'].split('/')[1]} | {r['rank']} | {r['controller']} | "
                   f"{r['kind']} | {r['a_w']:.3f} | {r['reduction_a_w']:.1f} | {_iqm(r)} | "
                   f"{r['rms_acc']:.3f} | {r['rms_dynamic_tire_load_ratio']:.3f} | "
                   f"{_contacts(r)} | {_rate(r)} | {yes_no(r['admissible'])} |")
    return "\n".join(out) + "\n"


def best_of_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """Per env, the best admissible classical controller and agent of ranked ``rows`` (the
    README's summary): a_w (m/s²), whether the agent rides no worse, whether the suite decides
    that (:func:`agents.ranking.verdict_stability`); "—" where no row of a kind is admissible."""
    out = ["| env | best classical controller | a_w | best agent | a_w | agent ≤ classical "
           "| the suite decides it |", "|---|---|---:|---|---:|---|---|"]
    for env_id, env_rows in _by_env(list(rows)).items():
        best = {kind: next((r for r in env_rows if r["kind"] == kind and r["admissible"]), None)
                for kind in ("baseline", "agent")}
        cells = [f"{r['controller']} | {r['a_w']:.3f}" if r else "— | —"
                 for r in best.values()]
        classical, agent = best["baseline"], best["agent"]
        verdict = ("—" if agent is None else "yes" if classical is None
                   else yes_no(ranking.compare(agent, classical) == "no worse"))
        decided = ("—" if agent is None or classical is None
                   else ranking.decided_label(ranking.verdict_stability(agent, classical)))
        out.append(f"| {env_id.split('/')[1]} | {cells[0]} | {cells[1]} | {verdict} | "
                   f"{decided} |")
    return "\n".join(out) + "\n"


def _iqm(row: Mapping[str, Any]) -> str:
    """The IQM of the a_w ratio, with its interval and seed count for a multi-seed agent."""
    if row["seeds"] == 1:
        return f"{row['iqm_a_w_ratio']:.3f}"
    return (f"{row['iqm_a_w_ratio']:.3f} [{row['iqm_a_w_ratio_low']:.3f}, "
            f"{row['iqm_a_w_ratio_high']:.3f}] ({row['seeds']} seeds)")


def _count(n: float, noun: str) -> str:
    return f"{n:.0f} {noun}" + ("" if n == 1 else "s")


def seeds_markdown(env_rows: Sequence[Mapping[str, Any]]) -> str:
    """Each multi-seed agent's seeds on the suite: a_w and end-stop contacts per run."""
    lines = []
    for r in env_rows:
        if r["seeds"] > 1:
            runs = ", ".join(f"{name} {a_w:.3f} ({_count(n, 'contact')})" for name, a_w, n in zip(
                r["seed_runs"], r["seed_a_w"], r["seed_endstop_contacts"], strict=True))
            lines.append(f"- {r['controller']}: {runs}; {r['seed_admissible']} of "
                         f"{r['seeds']} seeds admissible (the first listed ships: best on "
                         "the validation suite).")
    return "\n".join(lines) + ("\n" if lines else "")


def write(rows: Sequence[dict[str, Any]], out_dir: Path) -> list[Path]:
    """``leaderboard.md``, ``.json``, ``.csv`` and, per env, the a_w bar chart and the trade-off
    figure in ``out_dir`` (ranked rows, :func:`rank_rows`); returns the files written."""
    text = json.dumps(list(rows), indent=1, allow_nan=False)
    written = [write_text_atomic(out_dir / "leaderboard.json", text)]
    buffer = io.StringIO()
    fields = ["env_id", "rank", "controller", "kind", "suite", "scenarios", "admissible",
              *COLUMNS, *RATE_COLUMNS, *REFERENCE_COLUMNS, *SPREAD_COLUMNS]
    writer = csv.DictWriter(buffer, fieldnames=fields, extrasaction="ignore")
    writer.writeheader()
    writer.writerows(rows)
    written.append(write_text_atomic(out_dir / "leaderboard.csv", buffer.getvalue()))
    suites = ", ".join(sorted({f"`{r['suite']}`" for r in rows}))
    header = (f"# Leaderboard\n\nSuite {suites}, generated {datetime.date.today()} by "
              "`suspension-bench leaderboard`.\n\n")
    written.append(write_text_atomic(out_dir / "leaderboard.md", header + summary_markdown(rows)
                                     + "\n" + markdown(rows)))
    for env_id, env_rows in _by_env(rows).items():
        written.append(a_w_chart(env_rows, out_dir / f"{_file_stem(env_id)}_a_w.png"))
        written.append(tradeoff_figure(env_rows, out_dir / f"{_file_stem(env_id)}_tradeoff.png"))
    return written


def _file_stem(env_id: str) -> str:
    return env_id.split("/")[1].replace("-", "_")


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


ADMISSIBLE_COLOR, INADMISSIBLE_COLOR, REFERENCE_COLOR = "tab:blue", "tab:red", "black"


def a_w_chart(env_rows: Sequence[dict[str, Any]], path: Path) -> Path:
    """Bar chart of one env's ranked rows: a_w and end-stop contacts on each bar, inadmissible
    bars in their own colour, the reference hardware's a_w as a dashed line."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    plt = _pyplot()
    first = env_rows[0]
    ref_a_w, ref_contacts = first["reference_a_w"], first["endstop_reference_contacts"]
    fig, ax = plt.subplots(figsize=(8, 0.4 * len(env_rows) + 2.2), layout="constrained")
    a_w = [r["a_w"] for r in env_rows]
    bars = ax.barh([f"{r['rank']}. {r['controller']}" for r in env_rows], a_w,
                   color=[ADMISSIBLE_COLOR if r["admissible"] else INADMISSIBLE_COLOR
                          for r in env_rows])
    labels = ax.bar_label(bars, [f"{r['a_w']:.3f} · {_count(r['endstop_contacts'], 'contact')}"
                                 for r in env_rows], padding=3, fontsize=8, zorder=4)
    for label in labels:  # readable where it crosses the reference line
        label.set_bbox({"facecolor": "white", "edgecolor": "none", "alpha": 0.85, "pad": 1})
    ax.axvline(ref_a_w, color=REFERENCE_COLOR, ls="--", lw=1.2, zorder=3)
    ax.invert_yaxis()
    ax.set_xlim(0, 1.4 * max(*a_w, ref_a_w))
    ax.set(xlabel="ISO 2631 a_w (m/s²), lower is better",
           title=f"{first['env_id']} — {first['suite']} suite, {first['scenarios']} scenarios")
    fig.legend(handles=[
        Patch(color=ADMISSIBLE_COLOR, label=f"admissible: at most the end-stop reference's "
                                            f"{ref_contacts:.0f} end-stop contacts "
                                            f"({first['endstop_reference_name']})"),
        Patch(color=INADMISSIBLE_COLOR, label="inadmissible: more end-stop contacts than the "
                                              "end-stop reference (ranked after every "
                                              "admissible row)"),
        Line2D([], [], color=REFERENCE_COLOR, ls="--",
               label=f"reference hardware ({first['reference_name']}): a_w {ref_a_w:.3f} "
                     f"m/s², {_count(first['reference_endstop_contacts'], 'contact')}")],
               loc="outside lower center", fontsize=8)
    return save_figure_atomic(fig, path)


def tradeoff_figure(env_rows: Sequence[dict[str, Any]], path: Path) -> Path:
    """a_w against RMS stroke and against the RMS dynamic tyre load ratio, one labelled point
    per ranked row of one env, the reference hardware as a star."""
    plt = _pyplot()
    first = env_rows[0]
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.5), sharey=True, layout="constrained")
    panels = (("rms_stroke", 1e3, "RMS suspension stroke (mm)"),
              ("rms_dynamic_tire_load_ratio", 1.0,
               "RMS dynamic tyre load ratio (–), road holding: lower is better"))
    for ax, (key, scale, xlabel) in zip(axes, panels, strict=True):
        xs = [r[key] * scale for r in env_rows] + [first[f"reference_{key}"] * scale]
        middle = (min(xs) + max(xs)) / 2
        for admissible, color, marker in ((True, ADMISSIBLE_COLOR, "o"),
                                          (False, INADMISSIBLE_COLOR, "X")):
            group = [r for r in env_rows if r["admissible"] == admissible]
            ax.scatter([r[key] * scale for r in group], [r["a_w"] for r in group], s=45,
                       color=color, marker=marker,
                       label="admissible" if admissible else "inadmissible (more end-stop "
                                                              "contacts than the reference)")
            for r in group:  # labels point inwards, so none leaves the panel
                right = r[key] * scale > middle
                ax.annotate(f"{r['rank']}. {r['controller']}", (r[key] * scale, r["a_w"]),
                            textcoords="offset points", xytext=(-5 if right else 5, 3),
                            ha="right" if right else "left", fontsize=7)
        ref_point = (first[f"reference_{key}"] * scale, first["reference_a_w"])
        ax.scatter(*ref_point, s=320, marker="*", facecolors="none", linewidths=1.4,
                   edgecolors=REFERENCE_COLOR, zorder=3, label="reference hardware")
        ax.annotate("reference", ref_point, textcoords="offset points", xytext=(7, -11),
                    fontsize=8, fontweight="bold")
        ax.set(xlabel=xlabel)
        ax.margins(x=0.08, y=0.08)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("ISO 2631 a_w (m/s²), lower is better")
    fig.suptitle(f"{first['env_id']} — {first['suite']} suite: a_w against stroke and road "
                 "holding (rank: admissible first, then by a_w)")
    fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncols=3,
               fontsize=8)
    return save_figure_atomic(fig, path)


def trace_scenario(env_id: str, suite: str) -> evaluation.Scenario:
    """The scenario of the time-history plot: the suite's first class-C road, else its first."""
    scenarios = evaluation.get_suite(env_id, suite).scenarios
    return next((s for s in scenarios if s.road == "C"), scenarios[0])


#: Frequency band of the PSD panel (Hz): ISO 2631-1's weighting band (0.5–80 Hz) and a little
#: more; its y-range spans :data:`PSD_DECADES` decades below the highest PSD value in the band.
PSD_BAND_HZ = (0.5, 100.0)
PSD_DECADES = 5
#: Welch segment length (s): 2000 samples at the 1 kHz physics rate, a 0.5 Hz resolution.
WELCH_SEGMENT_S = 2.0


def acceleration_psd(acc: np.ndarray, duration_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Welch PSD ((m/s²)²/Hz) of a record spanning ``duration_s``: frequencies (Hz) and
    values. The record's rate is ``acc.size / duration_s`` (the physics rate)."""
    import scipy.signal

    acc = np.asarray(acc, dtype=float)
    fs = acc.size / duration_s
    return scipy.signal.welch(acc, fs, nperseg=min(round(WELCH_SEGMENT_S * fs), acc.size))


def acceleration_figure(records: Mapping[str, np.ndarray], duration_s: float, title: str,
                        path: Path) -> Path:
    """Time history and PSD of comfort acceleration records spanning ``duration_s``; the
    ``"reference"`` record is drawn last, black and dashed, so it shows where another lies on
    it."""
    plt = _pyplot()
    fig, (ax_t, ax_f) = plt.subplots(2, 1, figsize=(9, 7.5), layout="constrained")
    low, high, peak = PSD_BAND_HZ[0], PSD_BAND_HZ[1], 0.0
    rates: set[str] = set()
    labels = sorted(records, key=lambda label: label == "reference")  # stable: others first
    for i, label in enumerate(labels):
        acc = np.asarray(records[label], dtype=float)
        fs = acc.size / duration_s
        style = ({"color": REFERENCE_COLOR, "ls": "--", "lw": 1.6, "zorder": 3}
                 if label == "reference" else {"color": f"C{i}", "lw": 0.9})
        ax_t.plot(np.arange(acc.size) / fs, acc, label=label, **style)
        f, psd = acceleration_psd(acc, duration_s)
        band = (f >= PSD_BAND_HZ[0]) & (f <= min(PSD_BAND_HZ[1], fs / 2))
        ax_f.loglog(f[band], psd[band], label=label, **style)
        high, rates = min(high, fs / 2), rates | {f"{fs:.0f}"}
        peak = max(peak, float(psd[band].max(initial=0.0)))
    ax_t.set(xlabel=f"time (s), sampled at {' / '.join(sorted(rates))} Hz",
             ylabel="acceleration (m/s²)", title=title)
    ax_f.set(xlabel="frequency (Hz)", ylabel="Welch PSD ((m/s²)²/Hz)", xlim=(low, high))
    if peak > 0:
        ax_f.set_ylim(peak * 10.0 ** -PSD_DECADES, peak * 3)
    ax_f.grid(which="both", alpha=0.3)
    ax_t.legend(fontsize=8, loc="upper right")
    ax_f.legend(fontsize=8, loc="lower left")
    return save_figure_atomic(fig, path)


def trace_figures(rows: Sequence[dict[str, Any]], names: Sequence[str] | None,
                  extra: Sequence[Entry], out_dir: Path) -> list[Path]:
    """Per env: time history and Welch PSD of the comfort acceleration on
    :func:`trace_scenario` for the reference hardware, the best-ranked baseline and the
    best-ranked agent (user policies count as agents)."""
    written = []
    for env_id, env_rows in _by_env(rows).items():
        by_name = {e.name: e for e in entries(env_id, names, extra)}
        best = {}
        for kind, label in (("baseline", "best classical"), ("agent", "best agent")):
            top = next((r for r in env_rows if r["kind"] == kind
                        or (kind == "agent" and r["kind"] == "user")), None)
            if top is not None:
                entry = by_name[top["controller"]]
                best[f"{label}: {entry.name}"] = (entry.env_kwargs, entry.make_policy)
        scenario = trace_scenario(env_id, env_rows[0]["suite"])
        records = evaluation.acceleration_records(env_id, scenario, best)
        title = (f"{env_id} — road {scenario.road}, {scenario.speed_kmh:g} km/h, "
                 f"seed {scenario.seed} ({env_rows[0]['suite']} suite)")
        written.append(acceleration_figure(records, scenario.duration_s, title,
                                           out_dir / f"{_file_stem(env_id)}_acc.png"))
    return written


def main(env_ids: Sequence[str] | None, suite: str, names: Sequence[str] | None,
         user_specs: Sequence[str], out_dir: Path, json_path: Path | None,
         run_dirs: Sequence[Path] = (), force: bool = False) -> None:
    """The ``suspension-bench leaderboard`` command. Before any evaluation ``out_dir`` is
    claimed (:func:`~suspension_env.results_io.claim_folder`: ``OutputError`` when another
    process writes it or it holds files the tools did not write, unless ``force``, which keeps
    them) and ``json_path`` checked writable; ``out_dir`` is then written as one set."""
    ids = list(env_ids or suspension_env.ENV_IDS)
    with claim_folder(out_dir, force=force) as out:
        if json_path is not None:
            check_writable(json_path, "--json", folder=False)
        extra = [*(user_entry(s) for s in user_specs), *(run_entry(r) for r in run_dirs)]
        rows = run(ids, suite, names, extra)
        written = out.write(lambda folder: write(rows, folder) + trace_figures(
            rows, names, extra, folder))
    if json_path is not None:
        written.append(write_text_atomic(json_path, json.dumps(rows, indent=1,
                                                               allow_nan=False)))
    print(markdown(rows))
    print("wrote (tables, a_w charts, trade-off figures, acceleration time histories and PSDs):")
    print("\n".join(f"  {p}" for p in written))
