"""Griffe extension of the documentation site (mkdocs.yml): the docstrings' Sphinx markup as
Markdown, so the source keeps one style and the site renders it.

- a role, ``:class:`~suspension_env.wrappers.CostTuple``` (also ``:func:``, ``:meth:``,
  ``:mod:``, ``:attr:``, ``:data:``, ``:exc:``, ``:obj:``), becomes an optional cross-reference:
  a link where the target is documented on the site, its name as code where it is not (so an
  undocumented target is no warning under ``mkdocs build --strict``); ``~`` shows the last part;
- a class whose docstring is computed (``__doc__ = "..." + COST_SECTION``, the envs) gets it
  from the imported class, which static analysis cannot see;
- a literal block (a paragraph ending in ``::`` and the indented lines after it) becomes a fenced
  code block, and a simple table (columns between ``=====  ====`` rules) a Markdown table.
"""

from __future__ import annotations

import html
import importlib
import inspect
import re
from typing import Any

import griffe

ROLE = re.compile(r":(?:py:)?(?:class|func|meth|mod|attr|data|exc|obj|const):`(~?)([^`]+)`")


def _role(match: re.Match[str]) -> str:
    short, target = match[1] == "~", match[2].strip()
    if target.endswith(">") and "<" in target:  # :class:`title <target>`
        title, target = (s.strip() for s in target[:-1].split("<", 1))
    else:
        title = target.rsplit(".", 1)[-1] if short else target
    identifier = target.removesuffix("()")
    return (f'<autoref identifier="{html.escape(identifier)}" optional>'
            f"<code>{html.escape(title)}</code></autoref>")


def _literal_blocks(text: str) -> str:
    """Sphinx's ``::`` literal blocks as fenced code blocks."""
    lines, out, i = text.split("\n"), [], 0
    while i < len(lines):
        line = lines[i]
        out.append(line)
        i += 1
        if not line.rstrip().endswith("::") or line.strip().startswith(".."):
            continue
        stripped = line.rstrip()[:-2].rstrip()
        out[-1] = stripped + ":" if stripped and not stripped.endswith(":") else stripped
        start = i
        while i < len(lines) and not lines[i].strip():
            i += 1
        indent = len(line) - len(line.lstrip())
        block_start = i
        while i < len(lines) and (not lines[i].strip()
                                  or len(lines[i]) - len(lines[i].lstrip()) > indent):
            i += 1
        block = lines[block_start:i]
        while block and not block[-1].strip():
            block.pop()
        if not block:
            i = start
            continue
        pad = min(len(b) - len(b.lstrip()) for b in block if b.strip())
        out += ["", " " * indent + "```", *(" " * indent + b[pad:] for b in block),
                " " * indent + "```", ""]
    return "\n".join(out)


RULE = re.compile(r"^ *=+( +=+)+ *$")


def _simple_tables(text: str) -> str:
    """Sphinx's simple tables (a rule, the header, a rule, the rows, a rule) as Markdown tables."""
    lines, out, i = text.split("\n"), [], 0
    while i < len(lines):
        if not (RULE.match(lines[i]) and i + 2 < len(lines) and RULE.match(lines[i + 2])):
            out.append(lines[i])
            i += 1
            continue
        spans = [m.span() for m in re.finditer(r"=+", lines[i])]
        end = next((j for j in range(i + 3, len(lines)) if RULE.match(lines[j])), None)
        if end is None:
            out.append(lines[i])
            i += 1
            continue

        def cells(line: str, spans: list[tuple[int, int]] = spans) -> str:
            # A column starts at its rule, or after the word that overflows into it.
            starts = []
            for a, _ in spans:
                while 0 < a < len(line) and not line[a - 1].isspace() and not line[a].isspace():
                    a += 1
                starts.append(a)
            starts.append(len(line) + 1)
            parts = [line[starts[k]:starts[k + 1]].strip() for k in range(len(spans))]
            return "| " + " | ".join(parts) + " |"

        out += ["", cells(lines[i + 1]), "|" + "---|" * len(spans)]
        out += [cells(row) for row in lines[i + 3:end] if row.strip()]
        out.append("")
        i = end + 1
    return "\n".join(out)


def _markdown(text: str) -> str:
    return _simple_tables(_literal_blocks(ROLE.sub(_role, text)))


class SphinxMarkup(griffe.Extension):
    """Rewrites every docstring once the object tree is built."""

    def on_object(self, *, obj: griffe.Object, **kwargs: Any) -> None:
        if obj.is_class and obj.docstring is None and "__doc__" in obj.members:
            cls = getattr(importlib.import_module(obj.module.path), obj.name)
            obj.docstring = griffe.Docstring(inspect.cleandoc(cls.__doc__), parent=obj)
            del obj.members["__doc__"]
        if obj.docstring is not None:
            obj.docstring.value = _markdown(obj.docstring.value)

    def on_package(self, *, pkg: griffe.Module, **kwargs: Any) -> None:
        if pkg.docstring is not None:  # the package itself fires no on_object
            pkg.docstring.value = _markdown(pkg.docstring.value)
