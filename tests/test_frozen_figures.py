"""The figures users quote do not move: today's output against the pinned files of tests/data/.

``tests/pinned_figures.py`` says what each file holds and how to write it again
(``python -m tests.pinned_figures``). The comparison itself (:mod:`baselines.frozen_figures`)
is tested first: a move beyond the tolerance anywhere in a pinned file is reported at its key.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pinned_figures
import pytest

from baselines.frozen_figures import differences, main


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
    assert differences({"x": math.nan}, {"x": 1.0}) == ["$.x: nan != 1.0"]


def test_a_relative_tolerance_accepts_last_bits_only() -> None:
    one_ulp = {"a_w": 0.3, "n": [1.0, math.nextafter(2.0, 3.0)]}
    assert differences({"a_w": 0.1 + 0.2, "n": [1, 2]}, one_ulp, rel=1e-9) == []
    assert differences({"a_w": 0.3}, {"a_w": 0.3 * (1 + 1e-8)}, rel=1e-9) == [
        f"$.a_w: 0.3 != {0.3 * (1 + 1e-8)!r}"]
    assert differences({"x": math.nan}, {"x": 0.0}, rel=0.5) == ["$.x: nan != 0.0"]
    with pytest.raises(ValueError, match=r"rel must be a number in \[0, 1\)"):
        differences({}, {}, rel=-1e-9)


def test_main_exit_code(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    a.write_text(json.dumps({"k": {"ours": 1.5}}))
    b.write_text(json.dumps({"k": {"ours": 1.5000000000000002}}))
    assert main([str(a), str(a)]) == 0 and "identical" in capsys.readouterr().out
    assert main([str(a), str(b)]) == 1 and "$.k.ours" in capsys.readouterr().out
    assert main([str(a), str(b), "--rel", "1e-9"]) == 0


def _floats(data, path="$"):
    """(path, value) of every float in parsed JSON, in :func:`differences`' path notation."""
    if isinstance(data, dict):
        for key, value in data.items():
            yield from _floats(value, f"{path}.{key}")
    elif isinstance(data, list):
        for i, value in enumerate(data):
            yield from _floats(value, f"{path}[{i}]")
    elif isinstance(data, float):
        yield path, data


def _nudge(data, target):
    """A copy of ``data`` with the float at path ``target`` moved just beyond the comparison's
    tolerance: ten times ``pinned_figures.REL`` relative (one ulp at ``REL = 0``)."""
    def walk(node, path):
        if isinstance(node, dict):
            return {k: walk(v, f"{path}.{k}") for k, v in node.items()}
        if isinstance(node, list):
            return [walk(v, f"{path}[{i}]") for i, v in enumerate(node)]
        if path != target:
            return node
        if pinned_figures.REL == 0.0:
            return math.nextafter(node, math.inf)
        return node + 10.0 * pinned_figures.REL * max(abs(node), 1e-300)
    return walk(data, "$")


@pytest.mark.parametrize("name", sorted(pinned_figures.PRODUCERS))
def test_a_move_anywhere_in_a_pinned_file_fails_the_comparison_at_its_key(name) -> None:
    """The pinned comparison (``pinned_figures.moved``) fed the pinned file itself, once as is
    and once each with its first, middle and last float moved just beyond the tolerance."""
    pinned = json.loads(pinned_figures.path(name).read_text(encoding="utf-8"))
    floats = list(_floats(pinned))
    assert len(floats) > 20, "a pinned file holds the figures, not a placeholder"
    assert pinned_figures.moved(name, pinned) == []
    for key, value in (floats[0], floats[len(floats) // 2], floats[-1]):
        nudged = _nudge(pinned, key)
        found = pinned_figures.moved(name, nudged)
        assert found == [f"{key}: {value!r} != {dict(_floats(nudged))[key]!r}"]
        assert key in pinned_figures.report(name, found)


def test_pinned_files_are_the_repositorys_own() -> None:
    repo = Path(__file__).resolve().parents[1]
    assert pinned_figures.DATA == repo / "tests" / "data"
    assert sorted(p.stem for p in pinned_figures.DATA.glob("*.json")) == sorted(
        pinned_figures.PRODUCERS)
    with pytest.raises(ValueError, match="name must be one of"):
        pinned_figures.path("../../etc/passwd")


def test_regenerating_an_unknown_file_is_a_usage_error(capsys) -> None:
    with pytest.raises(SystemExit) as exit_info:
        pinned_figures.main(["leaderboard_tset"])
    assert exit_info.value.code == 2
    assert "unknown ['leaderboard_tset']; valid values: reproduce_quick" in capsys.readouterr().err


def _assert_pinned(name: str, new) -> None:
    found = pinned_figures.moved(name, new)
    assert not found, pinned_figures.report(name, found)


def test_reproduce_quick_is_pinned(reproduce_quick_report) -> None:
    _assert_pinned("reproduce_quick", reproduce_quick_report[1])


def test_smoke_leaderboard_is_pinned(smoke_leaderboard) -> None:
    _assert_pinned("leaderboard_smoke", smoke_leaderboard)


def test_shipped_agents_on_the_smoke_suites_are_pinned(shipped_agents_smoke) -> None:
    _assert_pinned("shipped_agents_smoke", shipped_agents_smoke)


@pytest.mark.slow
def test_test_suite_leaderboard_is_pinned() -> None:
    """The leaderboard the docs and the README show (test suite, agents chosen on validation):
    minutes."""
    _assert_pinned("leaderboard_test", pinned_figures.PRODUCERS["leaderboard_test"]())
