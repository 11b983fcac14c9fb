"""The documentation site's Python examples run as written, and its generated parts resolve.

Every ```python block of ``docs/**/*.md`` runs, each in a fresh namespace. A block that cannot
run here is marked on the line before its fence with ``<!-- docs-test: skip (REASON) -->``
(invisible on the site); it is still compiled, and the reason says where it runs instead.
"""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
BLOCK = re.compile(r"^(?:<!-- docs-test: skip \((?P<reason>[^)]+)\) -->\n)?"
                   r"```python\n(?P<code>.*?)^```", re.S | re.M)


def _blocks() -> list[tuple[str, str, str | None]]:
    found = []
    for page in sorted(DOCS.rglob("*.md")):
        for n, m in enumerate(BLOCK.finditer(page.read_text(encoding="utf-8"))):
            found.append((f"{page.relative_to(DOCS)}#{n}", m["code"], m["reason"]))
    return found


BLOCKS = _blocks()


def test_docs_have_examples_and_few_skipped():
    assert len(BLOCKS) >= 10
    assert sum(reason is not None for _, _, reason in BLOCKS) <= 2  # keep those few


@pytest.mark.parametrize(("name", "code", "reason"), BLOCKS, ids=[b[0] for b in BLOCKS])
def test_docs_python_example_runs(name: str, code: str, reason: str | None):
    compiled = compile(code, str(DOCS / name.split("#")[0]), "exec")
    if reason is not None:
        pytest.skip(reason)
    namespace: dict = {}
    exec(compiled, namespace)
    if "frame" in namespace:  # the page's picture is the frame its example draws today
        import matplotlib.pyplot as plt
        import numpy as np

        shown = plt.imread(DOCS / "side_view.png")[..., :3]
        assert np.abs(namespace["frame"] / 255.0 - shown).mean() < 0.01


def _hook():
    pytest.importorskip("mkdocs", reason="needs the docs extra")
    spec = importlib.util.spec_from_file_location("docs_hook", DOCS / "hooks" / "generated.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_generated_parts_resolve():
    """Every ``<!-- generated: ... -->`` request of a page resolves, so a change that breaks
    the site fails here, not only in the build."""
    hook = _hook()
    for page in sorted(DOCS.rglob("*.md")):
        for m in hook.MARKER.finditer(page.read_text(encoding="utf-8")):
            assert hook._replace(m).strip(), (page.name, m[1])
    tables = hook.leaderboard_markdown()  # the summary, then each env's table and figures
    assert tables.count("### suspension/") == len({r["env_id"] for r in hook._rows()}) == 8
