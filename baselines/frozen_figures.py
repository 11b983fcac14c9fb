"""Do the published figures stay put? An exact diff of two leaderboard or reproduction JSONs.

A refactoring must not move a single number: the leaderboard (``suspension-bench leaderboard
--json``, a list of rows) and the reproduction (``suspension-bench reproduce --json``, one flat
object of ``{"published", "ours"}`` per key) written before and after it must be equal field by
field, floats bit for bit (``==``; NaN equals NaN), in the same order. Usage::

    suspension-bench leaderboard --out /tmp/board --json /tmp/board.json
    python -m baselines.frozen_figures REFERENCE.json /tmp/board.json

prints every difference and exits 1 if there is one (0 when identical). ``--ignore KEY`` skips a
field wherever it occurs (e.g. a timestamp or a path, if a format gains one). The slow test
``tests/test_frozen_figures.py`` runs both commands against a folder of references.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any


def differences(reference: Any, new: Any, ignore: Iterable[str] = (), path: str = "$"
                ) -> list[str]:
    """Every place where ``new`` differs from ``reference`` (parsed JSON), as
    ``"<path>: <reference> != <new>"``; an empty list when they are identical. Numbers compare
    exactly (``1 == 1.0``; NaN equals NaN), lists element by element, objects key by key."""
    skip = frozenset(ignore)
    out: list[str] = []
    if isinstance(reference, dict) and isinstance(new, dict):
        for key in reference.keys() | new.keys():
            if key in skip:
                continue
            where = f"{path}.{key}"
            if key not in new:
                out.append(f"{where}: missing in the new file")
            elif key not in reference:
                out.append(f"{where}: not in the reference")
            else:
                out += differences(reference[key], new[key], skip, where)
        return sorted(out)
    if isinstance(reference, list) and isinstance(new, list):
        if len(reference) != len(new):
            out.append(f"{path}: {len(reference)} entries != {len(new)}")
        for i, (a, b) in enumerate(zip(reference, new, strict=False)):
            out += differences(a, b, skip, f"{path}[{i}]")
        return out
    if _same_scalar(reference, new):
        return out
    return [f"{path}: {reference!r} != {new!r}"]


def _same_scalar(a: Any, b: Any) -> bool:
    if isinstance(a, bool) or isinstance(b, bool):
        return a is b
    if isinstance(a, int | float) and isinstance(b, int | float):
        return a == b or (math.isnan(a) and math.isnan(b))
    return type(a) is type(b) and a == b


def compare_files(reference: Path | str, new: Path | str, ignore: Iterable[str] = ()
                  ) -> list[str]:
    """:func:`differences` of two JSON files."""
    def load(p: Path | str) -> Any:
        return json.loads(Path(p).read_text(encoding="utf-8"))

    return differences(load(reference), load(new), ignore)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m baselines.frozen_figures",
                                     description=__doc__.split("\n")[0])
    parser.add_argument("reference", type=Path)
    parser.add_argument("new", type=Path)
    parser.add_argument("--ignore", nargs="*", default=[], metavar="KEY",
                        help="fields to skip wherever they occur")
    args = parser.parse_args(argv)
    found = compare_files(args.reference, args.new, args.ignore)
    for line in found:
        print(line)
    print(f"{len(found)} difference(s)" if found else "identical")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
