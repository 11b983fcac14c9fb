"""The leaderboard: every applicable controller of every env on a frozen suite, ranked by a_w.

Each row says which suite and how many scenarios produced it. Rows are ranked by ISO 2631 a_w;
controllers with end-stop contacts are listed after those without (comfort bought by hitting the
bump stops is not comfort). Outputs — ``leaderboard.md``, ``leaderboard.json``,
``leaderboard.csv``, per env an a_w bar chart and the time history and PSD of the comfort
acceleration on one scenario for the reference hardware, the best classical controller and the
best agent — are written atomically.
"""

from __future__ import annotations

import csv
import datetime
import importlib
import io
import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import baselines
import suspension_env
from suspension_env import evaluation
from suspension_env.results_io import save_figure_atomic, write_text_atomic

COLUMNS = ("a_w", "rms_acc", "peak_acc", "vdv", "reduction_rms_acc", "reduction_a_w",
           "rms_stroke", "max_stroke", "endstop_contacts", "rms_dynamic_tire_load_ratio",
           "rms_force", "passivity_violations", "infeasible_commands")


@dataclass(frozen=True)
class Entry:
    """A controller as the leaderboard runs it: name, env arguments, how to build it, and
    whether it is a registered baseline, a shipped agent or a user's policy."""

    name: str
    env_kwargs: dict[str, Any]
    make_policy: Callable[[Any], Any]
    kind: str = "baseline"


def baseline_entries(env_id: str, names: Sequence[str] | None = None) -> list[Entry]:
    """The registered baselines that apply to ``env_id``, each in its first workable
    configuration: on the sensors if it can, else on the full state (marked ``"(state)"``)."""
    entries = []
    for name, cls in baselines.REGISTRY.items():
        if names is not None and name not in names:
            continue
        for observation in ("sensors", "state"):
            modes = [m for m in cls.action_modes if cls.applies_to(env_id, observation, m)]
            if modes:
                label = name if observation == "sensors" else f"{name} (state)"
                kwargs = _constant_setting(env_id) if name == "constant" else {}
                entries.append(Entry(label, {"observation": observation, "action_mode": modes[0]},
                                     lambda env, n=name, k=kwargs: baselines.make(n, env, **k)))
                break
    return entries


def _constant_setting(env_id: str) -> dict[str, float]:
    """The constant damper's setting, tuned once on the env's default (random) training roads:
    the suite's scenarios must not tune it to their own road class."""
    from baselines.classic import ConstantDamper

    result = ConstantDamper.tune(env_id)
    name = "hardness" if result.setting_name == "hardness" else "coefficient"
    return {name: result.best}


#: Shipped agents: ``agents/trained/<algo>/<env>/<run>/``, run folders of ``suspension-bench
#: train`` (a PPO and a SAC agent per env).
TRAINED_DIR = Path(__file__).resolve().parent / "trained"


def agent_entries(env_id: str) -> list[Entry]:
    """The shipped trained agents of ``env_id`` (run folders with a ``model.zip``), each run
    with the env arguments it was trained with."""
    env_dir = env_id.split("/")[1]
    entries = []
    for model in sorted(TRAINED_DIR.glob(f"*/{env_dir}/**/model.zip")):
        import yaml  # the rl extra: needed only when agents are shipped

        from agents.training import TrainedAgent

        algo, _, *run = model.parent.relative_to(TRAINED_DIR).parts
        label = f"{algo.upper()} ({'/'.join(run)})" if run else algo.upper()
        config = yaml.safe_load((model.parent / "config.yml").read_text(encoding="utf-8"))
        entries.append(Entry(label, dict(config["hyperparams"].get("env_kwargs") or {}),
                             lambda env, r=model.parent: TrainedAgent.load(r), "agent"))
    return entries


def user_entry(spec: str) -> Entry:
    """``module:attribute`` — a policy object with SB3's ``predict``, or a callable building one
    from the env (``attribute(env) -> policy``); it runs on the env's default arguments."""
    module_name, _, attribute = spec.partition(":")
    if not module_name or not attribute:
        raise ValueError(f"--controller must be module:attribute, got {spec!r}")
    obj = getattr(importlib.import_module(module_name), attribute)
    if hasattr(obj, "predict"):
        return Entry(spec, {}, lambda env: obj, "user")
    if callable(obj):
        return Entry(spec, {}, obj, "user")
    raise ValueError(f"{spec} is neither a policy with predict() nor a callable building one")


def entries(env_id: str, names: Sequence[str] | None = None, extra: Sequence[Entry] = ()
            ) -> list[Entry]:
    """Everything the leaderboard ranks on ``env_id``: baselines, shipped agents, ``extra``."""
    return [*baseline_entries(env_id, names), *agent_entries(env_id), *extra]


def run(env_ids: Sequence[str], suite: str = "test", names: Sequence[str] | None = None,
        extra: Sequence[Entry] = (), progress: bool = True) -> list[dict[str, Any]]:
    """Evaluate the entries of each env on ``suite``; rows ranked per env (see module doc)."""
    from tqdm import tqdm

    work = [(env_id, entry) for env_id in env_ids for entry in entries(env_id, names, extra)]
    bar = tqdm(work, desc="leaderboard", unit="controller", disable=not progress)
    rows = []
    for env_id, entry in bar:
        bar.set_postfix_str(f"{env_id.split('/')[1]}: {entry.name}")
        result = evaluation.evaluate(None, env_id, suite, env_kwargs=entry.env_kwargs,
                                     make_policy=entry.make_policy)
        rows.append({"env_id": env_id, "controller": entry.name, "kind": entry.kind,
                     "suite": suite, "scenarios": len(result.scenarios), **result.aggregate})
    ranked = []
    for env_id in env_ids:
        env_rows = sorted((r for r in rows if r["env_id"] == env_id),
                          key=lambda r: (r["endstop_contacts"] > 0, r["a_w"]))
        for rank, row in enumerate(env_rows, 1):
            row["rank"] = rank
        ranked += env_rows
    return ranked


def markdown(rows: Sequence[dict[str, Any]]) -> str:
    """One table per env, in rank order."""
    out = []
    for env_id in dict.fromkeys(r["env_id"] for r in rows):
        env_rows = [r for r in rows if r["env_id"] == env_id]
        first = env_rows[0]
        out.append(f"### {env_id} — suite `{first['suite']}`, {first['scenarios']} scenarios\n")
        units = evaluation.METRIC_UNITS
        out.append("| rank | controller | " + " | ".join(f"{c} ({units[c]})" for c in COLUMNS)
                   + " |")
        out.append("|---:|---|" + "---:|" * len(COLUMNS))
        for r in env_rows:
            out.append(f"| {r['rank']} | {r['controller']} | "
                       + " | ".join(f"{r[c]:.4g}" for c in COLUMNS) + " |")
        out.append("")
    return "\n".join(out)


def summary_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """One compact table of every env's ranking (the README's): a_w, its reduction against the
    reference hardware, RMS acceleration and end-stop contacts."""
    out = ["| env | rank | controller | kind | a_w (m/s²) | a_w reduction vs reference (%) "
           "| RMS acc (m/s²) | end-stop contacts |", "|---|---:|---|---|---:|---:|---:|---:|"]
    for r in rows:
        out.append(f"| {r['env_id'].split('/')[1]} | {r['rank']} | {r['controller']} | "
                   f"{r['kind']} | {r['a_w']:.3f} | {r['reduction_a_w']:.1f} | "
                   f"{r['rms_acc']:.3f} | {r['endstop_contacts']:.0f} |")
    return "\n".join(out) + "\n"


def write(rows: Sequence[dict[str, Any]], out_dir: Path, json_path: Path | None = None
          ) -> list[Path]:
    """``leaderboard.md``, ``.json``, ``.csv`` and a_w bar charts in ``out_dir``."""
    text = json.dumps(list(rows), indent=1, allow_nan=False)
    write_text_atomic(out_dir / "leaderboard.json", text)
    if json_path is not None:
        write_text_atomic(json_path, text)
    buffer = io.StringIO()
    fields = ["env_id", "rank", "controller", "kind", "suite", "scenarios", *COLUMNS]
    writer = csv.DictWriter(buffer, fieldnames=fields, extrasaction="ignore")
    writer.writeheader()
    writer.writerows(rows)
    write_text_atomic(out_dir / "leaderboard.csv", buffer.getvalue())
    suites = ", ".join(sorted({f"`{r['suite']}`" for r in rows}))
    header = (f"# Leaderboard\n\nSuite {suites}, generated {datetime.date.today()} by "
              "`suspension-bench leaderboard`.\n\n")
    write_text_atomic(out_dir / "leaderboard.md", header + summary_markdown(rows) + "\n"
                      + markdown(rows))
    return _bar_charts(rows, out_dir)


def _bar_charts(rows: Sequence[dict[str, Any]], out_dir: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    for env_id in dict.fromkeys(r["env_id"] for r in rows):
        env_rows = [r for r in rows if r["env_id"] == env_id]
        fig, ax = plt.subplots(figsize=(7, 0.35 * len(env_rows) + 1.2))
        colors = ["tab:red" if r["endstop_contacts"] else "tab:blue" for r in env_rows]
        ax.barh([r["controller"] for r in env_rows], [r["a_w"] for r in env_rows], color=colors)
        ax.invert_yaxis()
        ax.set(xlabel="ISO 2631 a_w (m/s²); red: end-stop contacts",
               title=f"{env_id} — {env_rows[0]['suite']} suite")
        fig.tight_layout()
        name = env_id.split("/")[1].replace("-", "_") + "_a_w.png"
        written.append(save_figure_atomic(fig, out_dir / name))
    return written


def trace_scenario(env_id: str, suite: str) -> evaluation.Scenario:
    """The scenario of the time-history plot: the suite's first class-C road, else its first."""
    scenarios = evaluation.get_suite(env_id, suite).scenarios
    return next((s for s in scenarios if s.road == "C"), scenarios[0])


def trace_figures(rows: Sequence[dict[str, Any]], names: Sequence[str] | None,
                  extra: Sequence[Entry], out_dir: Path) -> list[Path]:
    """Per env: time history and Welch PSD of the comfort acceleration on
    :func:`trace_scenario` for the reference hardware, the best-ranked baseline and the
    best-ranked agent (user policies count as agents)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    import scipy.signal

    written = []
    for env_id in dict.fromkeys(r["env_id"] for r in rows):
        env_rows = [r for r in rows if r["env_id"] == env_id]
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
        fs = 1.0 / 0.01  # control rate of the suites (Hz)
        fig, (ax_t, ax_f) = plt.subplots(2, 1, figsize=(8, 6))
        for label in ("reference", *best):
            acc = records[label]
            ax_t.plot(np.arange(acc.size) / fs, acc, lw=0.8, label=label)
            f, psd = scipy.signal.welch(acc, fs, nperseg=min(256, acc.size))
            ax_f.loglog(f[1:], psd[1:], lw=1.0, label=label)
        ax_t.set(xlabel="time (s)", ylabel="acceleration (m/s²)",
                 title=f"{env_id} — road {scenario.road}, {scenario.speed_kmh:g} km/h, "
                       f"seed {scenario.seed} ({env_rows[0]['suite']} suite)")
        ax_f.set(xlabel="frequency (Hz)", ylabel="PSD ((m/s²)²/Hz)")
        ax_t.legend(fontsize=8)
        fig.tight_layout()
        name = env_id.split("/")[1].replace("-", "_") + "_acc.png"
        written.append(save_figure_atomic(fig, out_dir / name))
    return written


def main(env_ids: Sequence[str] | None, suite: str, names: Sequence[str] | None,
         user_specs: Sequence[str], out_dir: Path, json_path: Path | None) -> None:
    """The ``suspension-bench leaderboard`` command."""
    ids = list(env_ids or suspension_env.ENV_IDS)
    extra = [user_entry(s) for s in user_specs]
    rows = run(ids, suite, names, extra)
    write(rows, out_dir, json_path)
    trace_figures(rows, names, extra, out_dir)
    print(markdown(rows))
    print(f"wrote {out_dir}/leaderboard.md, .json, .csv, the a_w charts and the acceleration "
          "time histories and PSDs")
