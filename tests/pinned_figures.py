"""The figures users quote, pinned in ``tests/data/``: what produces each file, and the command
that writes them again.

- ``reproduce_quick.json``: ``suspension-bench reproduce --quick --json`` (default run);
- ``leaderboard_smoke.json``: the rows of ``suspension-bench leaderboard --suite smoke --json``
  for every registered baseline on every env (default run);
- ``shipped_agents_smoke.json``: every shipped run (``agents/trained/<algo>/<env>/<seed>``) on
  its env's smoke suite (default run);
- ``leaderboard_test.json``: the rows of ``suspension-bench leaderboard --json``, the test
  suite with the shipped agents (a slow test; ``.ci/run`` runs it); writing it also writes the
  README's summary table (:func:`agents.leaderboard.best_of_markdown` of those rows).

The smoke leaderboard leaves the shipped agents out and ``shipped_agents_smoke.json`` pins
them run by run instead: choosing which seed ships scores the reference hardware on the
42–45-scenario validation suites, a cost the default run need not pay. The test-suite
leaderboard pins the choice.

Every figure is compared exactly (:func:`baselines.frozen_figures.differences`, ``REL``); a
failing test lists each key that moved. A change that moves a figure writes the files again in
the same commit and says why in its message. From the repository's root::

    python -m tests.pinned_figures                   # every file (about 3 minutes)
    python -m tests.pinned_figures reproduce_quick   # some of them
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import io
import json
import sys
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any
from unittest import mock

DATA = Path(__file__).resolve().parent / "data"

#: Relative tolerance of the comparison: 0, every float bit for bit. A change that only
#: reorders floating-point operations (a compiled kernel) may set 1e-9 here, in its commit:
#: nine digits above double rounding (1e-16) and six below the three digits the README prints
#: (the compiled step's commit did, against the NumPy step's figures; the files were written
#: again at the compiled step and the tolerance is back to 0).
REL = 0.0


def json_copy(data: Any) -> Any:
    """``data`` as it reads back from the JSON the commands write (finite numbers only)."""
    return json.loads(json.dumps(data, allow_nan=False))


def reproduce_quick(out: Path) -> tuple[dict[str, Any], str]:
    """``suspension-bench reproduce --quick --out OUT --json OUT/flat.json``: the flat JSON and
    what the command printed."""
    from agents import cli

    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        cli.main(["reproduce", "--quick", "--out", str(out), "--json", str(out / "flat.json")])
    return json.loads((out / "flat.json").read_text(encoding="utf-8")), printed.getvalue()


@contextlib.contextmanager
def one_torch_thread() -> Any:
    """PyTorch on one intra-op thread, as the CLI runs the agents (``--torch-threads 1``): an
    agent's figures depend on the thread count in their last bits (~1e-9), so every pinned
    agent figure is computed, and compared, at one thread whatever ran before in the process."""
    import torch

    before = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(before)


def leaderboard_rows(suite: str, agents: bool = True) -> list[dict[str, Any]]:
    """The rows ``suspension-bench leaderboard --suite SUITE --json`` writes, every env;
    without ``agents``, as on a checkout without ``agents/trained/``."""
    import suspension_env
    from agents import leaderboard, seeds

    if agents:
        with one_torch_thread():
            return json_copy(leaderboard.run(list(suspension_env.ENV_IDS), suite,
                                             progress=False))
    with tempfile.TemporaryDirectory() as empty, \
            mock.patch.object(seeds, "TRAINED_DIR", Path(empty)):
        return json_copy(leaderboard.run(list(suspension_env.ENV_IDS), suite, progress=False))


def shipped_runs() -> list[Path]:
    """Every shipped run folder, ``agents/trained/<algo>/<env>/[<group>/]<seed>``, sorted."""
    from agents import seeds

    return seeds.run_folders()


def run_key(run: Path) -> str:
    """``<algo>/<env>/[<group>/]<seed>``: a shipped run's name in
    ``shipped_agents_smoke.json``."""
    from agents import seeds

    return run.relative_to(seeds.TRAINED_DIR).as_posix()


def shipped_agents_smoke() -> dict[str, dict[str, Any]]:
    """Each shipped run, loaded by ``agents.residual.load_policy``, on its env's smoke suite
    with the env arguments it is scored with (:func:`agents.leaderboard.scoring_env_kwargs`): the
    aggregate metrics, by :func:`run_key`."""
    import yaml

    from agents.ranking import scoring_env_kwargs
    from agents.residual import load_policy
    from suspension_env import evaluation

    out = {}
    with one_torch_thread():
        for run in shipped_runs():
            config = yaml.safe_load((run / "config.yml").read_text(encoding="utf-8"))
            result = evaluation.evaluate(
                None, config["env_id"], "smoke",
                env_kwargs=scoring_env_kwargs(config["hyperparams"].get("env_kwargs")),
                make_policy=functools.partial(load_policy, run))
            out[run_key(run)] = result.aggregate
    return json_copy(out)


def _reproduce_quick_figures() -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as out:
        return reproduce_quick(Path(out))[0]


#: Pinned file stem → the function producing its content.
PRODUCERS: dict[str, Callable[[], Any]] = {
    "reproduce_quick": _reproduce_quick_figures,
    "leaderboard_smoke": lambda: leaderboard_rows("smoke", agents=False),
    "shipped_agents_smoke": shipped_agents_smoke,
    "leaderboard_test": lambda: leaderboard_rows("test"),
}


def path(name: str) -> Path:
    """The pinned file of ``name`` (a key of :data:`PRODUCERS`)."""
    if name not in PRODUCERS:
        raise ValueError(f"name must be one of {sorted(PRODUCERS)}, got {name!r}")
    return DATA / f"{name}.json"


def moved(name: str, new: Any) -> list[str]:
    """Every figure of ``new`` (parsed JSON) that differs from the pinned file ``name``, as
    :func:`baselines.frozen_figures.differences` lists them; empty when nothing moved."""
    from baselines.frozen_figures import differences

    reference = json.loads(path(name).read_text(encoding="utf-8"))
    return differences(reference, json_copy(new), rel=REL)


def report(name: str, moved_keys: Sequence[str]) -> str:
    """The failure message of a pinned comparison: the count, every moved key, the fix."""
    return "\n".join([f"{len(moved_keys)} figure(s) of tests/data/{name}.json moved:",
                      *moved_keys,
                      f"if the change is meant to move them: python -m tests.pinned_figures "
                      f"{name} (and say why in the commit message)"])


def write(name: str, data: Any) -> Path:
    """Pin ``data`` as ``tests/data/<name>.json`` (written atomically); the test leaderboard's
    rows also become the README's summary table."""
    from suspension_env.results_io import write_text_atomic

    written = write_text_atomic(path(name), json.dumps(json_copy(data), indent=1,
                                                      allow_nan=False) + "\n")
    if name == "leaderboard_test":
        from agents import leaderboard

        text = README.read_text(encoding="utf-8")
        old = readme_summary(text)
        write_text_atomic(README, text.replace(old, leaderboard.best_of_markdown(
            json_copy(data)), 1))
    return written


README = Path(__file__).resolve().parents[1] / "README.md"
#: The README's summary table lies between these lines.
SUMMARY_MARKERS = (
    "<!-- summary: written by `python -m tests.pinned_figures leaderboard_test` -->\n",
    "<!-- /summary -->")


def readme_summary(text: str) -> str:
    """The summary table of the README ``text`` (between :data:`SUMMARY_MARKERS`)."""
    start, end = SUMMARY_MARKERS
    if start not in text or end not in text:
        raise ValueError(f"README.md lacks its summary markers {SUMMARY_MARKERS}")
    return text[text.index(start) + len(start):text.index(end)]


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tests.pinned_figures",
                                     description="write the pinned figures of tests/data/ again")
    parser.add_argument("names", nargs="*", metavar="NAME",
                        help=f"among {', '.join(PRODUCERS)} (default: all)")
    args = parser.parse_args(argv)
    unknown = [n for n in args.names if n not in PRODUCERS]
    if unknown:
        parser.error(f"unknown {unknown}; valid values: {', '.join(PRODUCERS)}")
    for name in args.names or PRODUCERS:
        print(f"wrote {write(name, PRODUCERS[name]())}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
