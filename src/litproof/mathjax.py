"""TeX to SVG at build time: one MathJax 4 node process per build.

Explanation
===========
:class:`MathRenderer` starts ``node mathjax_svg.cjs`` once and streams JSON
lines to it, so a whole site costs one node start-up. Pages then carry plain
SVG: no math JavaScript, no fonts to fetch, and they work from ``file://``.
:func:`replace_math` finds the ``arithmatex`` spans in a page's HTML (those
that pymdownx.arithmatex writes for ``$...$`` and those our blocks write) and
swaps each for its SVG. A TeX error raises :class:`MathError` with the TeX.
:meth:`MathRenderer.render_dot` lays out a Graphviz graph in the same process.
"""

from __future__ import annotations

import html
import json
import re
import shutil
import subprocess
from collections.abc import Callable
from pathlib import Path

__all__ = ["MathError", "MathRenderer", "find_math", "replace_math"]

SCRIPT = Path(__file__).with_name("mathjax_svg.cjs")
_MATH = re.compile(r'<(span|div) class="arithmatex([^"]*)">(.*?)</\1>', re.DOTALL)


class MathError(Exception):
    """A formula that MathJax could not render."""

    def __init__(self, tex: str, message: str) -> None:
        super().__init__(f"TeX error: {message} in {tex!r}")
        self.tex = tex
        self.message = message


class MathRenderer:
    """A long-lived MathJax process that renders TeX to SVG."""

    def __init__(self, node_modules: Path, node: str | None = None) -> None:
        self.node_modules = Path(node_modules)
        self.node = node or shutil.which("node") or "node"
        self.process: subprocess.Popen | None = None
        self.memo: dict[tuple[str, bool], str] = {}
        self.started = 0

    def _start(self) -> subprocess.Popen:
        if self.process is None or self.process.poll() is not None:
            if not (self.node_modules / "mathjax").is_dir():
                raise FileNotFoundError(f"MathJax is not installed under {self.node_modules}; run `npm ci`")
            self.process = subprocess.Popen(
                [self.node, str(SCRIPT), str(self.node_modules)],
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                text=True,
                encoding="utf-8",
            )
            self.started += 1
            ready = json.loads(self.process.stdout.readline() or "{}")
            if not ready.get("ready"):
                raise RuntimeError("the MathJax process did not start")
        return self.process

    def render_many(self, formulas: list[tuple[str, bool]]) -> list[str]:
        """Return the SVG for each ``(tex, display)``; raise :class:`MathError` on the first bad one."""
        todo = [f for f in dict.fromkeys(formulas) if f not in self.memo]
        if todo:
            process = self._start()
            for n, (tex, display) in enumerate(todo):
                process.stdin.write(json.dumps({"id": n, "tex": tex, "display": display}) + "\n")
            process.stdin.flush()
            errors = []
            for n, formula in enumerate(todo):
                reply = json.loads(process.stdout.readline())
                if reply.get("id") != n:
                    raise RuntimeError(f"MathJax replied out of order: {reply!r}")
                if "error" in reply:
                    errors.append(MathError(formula[0], reply["error"]))
                else:
                    self.memo[formula] = reply["svg"]
            if errors:
                raise errors[0]
        return [self.memo[f] for f in formulas]

    def render_dot(self, dot: str) -> str:
        """Return Graphviz's SVG for the DOT text ``dot`` (laid out by @viz-js/viz in the same process)."""
        if not (self.node_modules / "@viz-js" / "viz").is_dir():
            raise FileNotFoundError(f"@viz-js/viz is not installed under {self.node_modules}; run `npm ci`")
        process = self._start()
        process.stdin.write(json.dumps({"id": "dot", "dot": dot}) + "\n")
        process.stdin.flush()
        reply = json.loads(process.stdout.readline())
        if "error" in reply:
            raise MathError(dot[:200], f"Graphviz: {reply['error']}")
        return reply["svg"]

    def close(self) -> None:
        """Stop the node process."""
        if self.process is not None and self.process.poll() is None:
            self.process.stdin.close()
            self.process.wait(timeout=10)
        self.process = None


def _strip(tex: str) -> tuple[str, bool]:
    tex = tex.strip()
    if tex.startswith(r"\[") and tex.endswith(r"\]"):
        return tex[2:-2].strip(), True
    if tex.startswith(r"\(") and tex.endswith(r"\)"):
        return tex[2:-2].strip(), False
    if tex.startswith("$$") and tex.endswith("$$"):
        return tex[2:-2].strip(), True
    return tex, False


def find_math(page_html: str) -> list[tuple[str, bool]]:
    """Return every ``(tex, display)`` in a page's arithmatex spans, in order."""
    return [_strip(html.unescape(m.group(3))) for m in _MATH.finditer(page_html)]


def replace_math(page_html: str, render: Callable[[list[tuple[str, bool]]], list[str]]) -> str:
    """Return the page with every arithmatex span replaced by rendered SVG."""
    formulas = find_math(page_html)
    if not formulas:
        return page_html
    svgs = iter(render(formulas))

    def swap(m: re.Match) -> str:
        tag, extra = m.group(1), m.group(2)
        return f'<{tag} class="lp-math{extra}">{next(svgs)}</{tag}>'

    return _MATH.sub(swap, page_html)
