"""The leaderboard and the reproduction do not move: exact diffs against reference JSONs.

The slow tests rerun ``suspension-bench leaderboard`` and ``reproduce --quick`` (several minutes
each) and compare them field by field with the references in ``$SUSPENSION_FROZEN_REFERENCE``
(default ``/work/ref_out``: ``leaderboard/leaderboard.json`` and ``reproduce_quick.json``, written
by the code before a refactoring); they skip when the references are absent.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

from baselines.frozen_figures import compare_files, differences, main

REFERENCE = Path(os.environ.get("SUSPENSION_FROZEN_REFERENCE", "/work/ref_out"))


def test_differences_are_exact() -> None:
    ref = [{"a_w": 0.1 + 0.2, "n": 3, "name": "x", "nan": math.nan, "ok": True}]
    assert differences(ref, json.loads(json.dumps(ref))) == []
    moved = [{"a_w": 0.3, "n": 3.0, "name": "x", "nan": math.nan, "ok": True}]
    # 0.1 + 0.2 is one ulp above 0.3: a refactoring that reorders a sum shows up.
    assert differences(ref, moved) == ["$[0].a_w: 0.30000000000000004 != 0.3"]
    assert differences({"a": 1, "t": 1}, {"a": 1, "t": 2}, ignore=["t"]) == []
    assert differences({"a": [1, 2]}, {"a": [1]}) == ["$.a: 2 entries != 1"]
    assert differences({"a": 1}, {"b": 1}) == ["$.a: missing in the new file",
                                               "$.b: not in the reference"]
    assert differences({"ok": True}, {"ok": 1}) == ["$.ok: True != 1"]


def test_main_exit_code(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    a.write_text(json.dumps({"k": {"ours": 1.5}}))
    b.write_text(json.dumps({"k": {"ours": 1.5000000000000002}}))
    assert main([str(a), str(a)]) == 0 and "identical" in capsys.readouterr().out
    assert main([str(a), str(b)]) == 1 and "$.k.ours" in capsys.readouterr().out


def _run(*args: str) -> None:
    subprocess.run([sys.executable, "-m", "agents.cli", *args], check=True,
                   env={**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[1])})


@pytest.mark.slow
def test_reproduction_is_frozen(tmp_path: Path) -> None:
    reference = REFERENCE / "reproduce_quick.json"
    if not reference.exists():
        pytest.skip(f"no reference {reference}")
    _run("reproduce", "--quick", "--json", str(tmp_path / "r.json"), "--out", str(tmp_path / "r"))
    assert compare_files(reference, tmp_path / "r.json") == []


@pytest.mark.slow
def test_leaderboard_is_frozen(tmp_path: Path) -> None:
    reference = REFERENCE / "leaderboard" / "leaderboard.json"
    if not reference.exists():
        pytest.skip(f"no reference {reference}")
    _run("leaderboard", "--out", str(tmp_path / "b"), "--json", str(tmp_path / "b.json"))
    assert compare_files(reference, tmp_path / "b.json") == []
