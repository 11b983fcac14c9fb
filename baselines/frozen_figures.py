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


def differences(reference: Any, new: Any, ignore: Iterable[str] = (), path: str = "$",
                rel: float = 0.0) -> list[str]:
    """Every place where ``new`` differs from ``reference`` (parsed JSON), as
    ``"<path>: <reference> != <new>"``; an empty list when they are identical. Numbers compare
    exactly (``1 == 1.0``; NaN equals NaN) or, with ``rel > 0``, within ``rel`` of the larger
    magnitude; lists element by element, objects key by key."""
    if not (isinstance(rel, int | float) and 0.0 <= rel < 1.0):
        raise ValueError(f"rel must be a number in [0, 1), got {rel!r}")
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
                out += differences(reference[key], new[key], skip, where, rel)
        return sorted(out)
    if isinstance(reference, list) and isinstance(new, list):
        if len(reference) != len(new):
            out.append(f"{path}: {len(reference)} entries != {len(new)}")
        for i, (a, b) in enumerate(zip(reference, new, strict=False)):
            out += differences(a, b, skip, f"{path}[{i}]", rel)
        return out
    if _same_scalar(reference, new, rel):
        return out
    return [f"{path}: {reference!r} != {new!r}"]


def _same_scalar(a: Any, b: Any, rel: float) -> bool:
    if isinstance(a, bool) or isinstance(b, bool):
        return a is b
    if isinstance(a, int | float) and isinstance(b, int | float):
        if math.isnan(a) or math.isnan(b):
            return math.isnan(a) and math.isnan(b)
        return a == b or abs(a - b) <= rel * max(abs(a), abs(b))
    return type(a) is type(b) and a == b


def compare_files(reference: Path | str, new: Path | str, ignore: Iterable[str] = (),
                  rel: float = 0.0) -> list[str]:
    """:func:`differences` of two JSON files."""
    def load(p: Path | str) -> Any:
        return json.loads(Path(p).read_text(encoding="utf-8"))

    return differences(load(reference), load(new), ignore, rel=rel)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m baselines.frozen_figures",
                                     description=__doc__.split("\n")[0])
    parser.add_argument("reference", type=Path)
    parser.add_argument("new", type=Path)
    parser.add_argument("--ignore", nargs="*", default=[], metavar="KEY",
                        help="fields to skip wherever they occur")
    parser.add_argument("--rel", type=float, default=0.0,
                        help="accept floats within this relative distance (default 0: exact)")
    args = parser.parse_args(argv)
    try:
        found = compare_files(args.reference, args.new, args.ignore, args.rel)
    except ValueError as error:
        parser.error(str(error))
    for line in found:
        print(line)
    print(f"{len(found)} difference(s)" if found else "identical")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
