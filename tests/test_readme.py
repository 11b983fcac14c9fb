"""The README's Python examples run as written; its summary table is the pinned leaderboard's."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pinned_figures

README = Path(__file__).resolve().parents[1] / "README.md"


def test_readme_python_examples_run():
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"), re.S)
    assert len(blocks) >= 3
    for block in blocks:
        namespace: dict = {}
        exec(compile(block, str(README), "exec"), namespace)
        if "ref" in namespace:  # the reference hardware ran the whole 10 s episode
            assert namespace["ref"]["steps"] == 1000


def test_readme_summary_is_the_pinned_test_leaderboards():
    from agents import leaderboard

    rows = json.loads(pinned_figures.path("leaderboard_test").read_text(encoding="utf-8"))
    assert pinned_figures.readme_summary(README.read_text(encoding="utf-8")) == (
        leaderboard.best_of_markdown(rows)), (
        "README's summary table is not the pinned test leaderboard's: "
        "python -m tests.pinned_figures leaderboard_test writes it again")
