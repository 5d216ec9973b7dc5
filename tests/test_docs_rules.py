"""Chapters type no display math by hand; inline math only names symbols."""

from __future__ import annotations

import re
from pathlib import Path

DOCS = Path(__file__).resolve().parents[1] / "docs"
FENCE = re.compile(r"^```.*?^```", re.MULTILINE | re.DOTALL)
DISPLAY = re.compile(r"\$\$|\\\[|\\begin\{|^\s*\\\(", re.MULTILINE)
INLINE = re.compile(r"(?<!\\)\$([^$\n]+)\$")
RELATION = re.compile(r"=|<|>|\\le\b|\\ge\b|\\leq|\\geq|\\neq|\\ne\b|\\sim|\\approx|\\equiv|\\in\b|\\propto|\\to\b")


def chapters() -> list[Path]:
    return sorted(DOCS.rglob("*.md"))


def prose(path: Path) -> str:
    """Return the page without its fenced blocks (those are rendered from checked objects)."""
    return FENCE.sub("", path.read_text(encoding="utf-8"))


def test_no_display_math_is_typed_by_hand():
    for page in chapters():
        match = DISPLAY.search(prose(page))
        assert match is None, f"{page.name}: display math typed by hand: {match.group(0)!r}"


def test_inline_math_only_names_symbols():
    for page in chapters():
        for m in INLINE.finditer(prose(page)):
            assert not RELATION.search(m.group(1)), f"{page.name}: inline math states a relation: ${m.group(1)}$"


def test_the_rule_bites():
    assert DISPLAY.search("text $$a = b$$ text")
    assert DISPLAY.search("\\begin{aligned} a \\end{aligned}")
    assert RELATION.search("g_f \\le 1/2") and not RELATION.search("\\mathbf{K}_f")
