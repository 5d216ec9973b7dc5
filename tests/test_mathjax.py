"""Build-time math: MathJax 4 in one node process."""

from __future__ import annotations

from pathlib import Path

import pytest

from litproof.mathjax import MathError, MathRenderer, find_math, replace_math

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def renderer():
    r = MathRenderer(ROOT / "node_modules")
    yield r
    r.close()


def test_renders_svg_in_one_process(renderer):
    svgs = renderer.render_many([(r"\mathbf{K}_f \tag{3}", True), ("x^2", False), (r"\mathbb{R}^{3}", False)])
    assert all("<svg" in s for s in svgs)
    assert renderer.started == 1


def test_tex_errors_are_raised(renderer):
    with pytest.raises(MathError, match="Undefined control sequence"):
        renderer.render_many([(r"\notamacro x", False)])
    with pytest.raises(MathError):
        renderer.render_many([(r"\frac{a}{", False)])


def test_replace_math_swaps_arithmatex_spans(renderer):
    page = '<p>a <span class="arithmatex">\\(x &lt; y\\)</span></p><div class="arithmatex">\\[a\\]</div>'
    assert find_math(page) == [("x < y", False), ("a", True)]
    out = replace_math(page, renderer.render_many)
    assert 'class="arithmatex' not in out and out.count("<mjx-container") == 2
