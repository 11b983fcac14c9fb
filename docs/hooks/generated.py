"""MkDocs hook of the documentation site (mkdocs.yml, ``hooks``): the pages' generated parts,
made at build time from the files that hold them, so no page carries a copy that can go stale.

A page asks for one with an HTML comment on a line of its own (invisible where the hook does not
run, e.g. on GitHub):

- ``<!-- generated: leaderboard -->``: the test-suite leaderboard as ``suspension-bench
  leaderboard`` writes ``leaderboard.md`` (the summary table, then one full table per env, by
  ``agents.leaderboard.summary_markdown`` and ``markdown``) and, per env, its a_w bar chart and
  trade-off figure (``a_w_chart``, ``tradeoff_figure``), all from the rows pinned in
  ``tests/data/leaderboard_test.json``. A slow test that ``.ci/run`` runs
  (``tests/test_frozen_figures.py``) holds those rows equal to what the command computes today,
  and a change that moves them writes them again in the same commit
  (``python -m tests.pinned_figures``), so the page follows the code without anyone pasting.

An unknown request, a missing file or a missing heading stops the build.
"""

from __future__ import annotations

import json
import re
import tempfile
from pathlib import Path
from typing import Any

from mkdocs.exceptions import PluginError
from mkdocs.structure.files import File, Files

ROOT = Path(__file__).resolve().parents[2]
PINNED_LEADERBOARD = ROOT / "tests" / "data" / "leaderboard_test.json"
MARKER = re.compile(r"^<!-- generated: (.+?) -->$", re.M)
#: Where the leaderboard's figures go in the site (beside ``leaderboard.md``).
FIGURES = "leaderboard-figures"


def _rows() -> list[dict[str, Any]]:
    if not PINNED_LEADERBOARD.is_file():
        raise PluginError(f"{PINNED_LEADERBOARD} is missing: the leaderboard page is built "
                          "from it (python -m tests.pinned_figures leaderboard_test)")
    return json.loads(PINNED_LEADERBOARD.read_text(encoding="utf-8"))


def _by_env(rows: list[dict[str, Any]]) -> dict[str, list[dict[str, Any]]]:
    groups: dict[str, list[dict[str, Any]]] = {}
    for row in rows:
        groups.setdefault(row["env_id"], []).append(row)
    return groups


def _stem(env_id: str) -> str:
    return env_id.split("/")[1].replace("-", "_")


def leaderboard_markdown() -> str:
    """The body of ``leaderboard.md`` for the pinned rows, each env's figures under its table."""
    from agents import leaderboard

    rows = _rows()
    parts = [leaderboard.summary_markdown(rows)]
    for env_id, env_rows in _by_env(rows).items():
        stem = _stem(env_id)
        parts.append(leaderboard.markdown(env_rows))
        parts.append(f"![{env_id}: a_w per controller]({FIGURES}/{stem}_a_w.png)\n\n"
                     f"![{env_id}: a_w against stroke and tyre load]({FIGURES}/"
                     f"{stem}_tradeoff.png)\n")
    return "\n".join(parts)


def _replace(match: re.Match[str]) -> str:
    request = match[1].strip()
    if request == "leaderboard":
        return leaderboard_markdown()
    raise PluginError(f"unknown generated part {request!r}")


def on_page_markdown(markdown: str, page: Any, **kwargs: Any) -> str:
    return MARKER.sub(_replace, markdown)


def on_files(files: Files, config: Any) -> Files:
    """The leaderboard's figures, drawn from the pinned rows, as files of the site."""
    from agents import leaderboard

    with tempfile.TemporaryDirectory() as tmp:
        for env_id, env_rows in _by_env(_rows()).items():
            for draw, suffix in ((leaderboard.a_w_chart, "a_w"),
                                 (leaderboard.tradeoff_figure, "tradeoff")):
                name = f"{_stem(env_id)}_{suffix}.png"
                path = draw(env_rows, Path(tmp) / name)
                files.append(File.generated(config, f"{FIGURES}/{name}",
                                            content=path.read_bytes()))
    return files
