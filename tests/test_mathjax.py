"""Build-time math: MathJax 4 in one node process, SVG with shared glyphs and spoken words."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from litproof.mathjax import (
    MathError,
    MathRenderer,
    drop_speech_text,
    find_math,
    glyph_defs,
    replace_math,
    share_groups,
)

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def renderer(mathjax):
    return mathjax  # the session's (tests/conftest.py), shared with the graph tests


def test_renders_svg_in_one_process(renderer):
    before = renderer.started
    svgs = renderer.render_many([(r"\mathbf{K}_f \tag{3}", True), ("x^2", False), (r"\mathbb{R}^{3}", False)])
    assert all("<svg" in s for s in svgs)
    assert renderer.started - before <= 1, "three formulas, one process at most"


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


def test_every_formula_is_named_in_words_not_tex(renderer):
    [svg] = renderer.render_many([(r"\mathbf{K}_f \ne 0 \tag{3}", True)])
    label = re.search(r'<mjx-container role="img" aria-label="([^"]*)"', svg).group(1)
    assert "bold K" in label and "not equal to" in label and "\\" not in label
    assert "3" not in label  # the equation number is the block's, not part of the formula
    assert 'role="img"' not in svg.split(">", 1)[1]  # the SVGs inside are presentation only
    assert '<span class="lp-speech" hidden>' in svg and "data-latex" not in svg


def test_glyphs_are_shared_and_put_once_on_the_page(renderer):
    page = "".join(f'<p><span class="arithmatex">\\({t}\\)</span></p>' for t in ("x_1", "x_1 + x_2", "x_2"))
    out = replace_math(page, renderer.render_many, renderer.glyphs)
    assert out.count('<svg class="lp-glyphs"') == 1 and out.startswith('<svg class="lp-glyphs"')
    used = set(re.findall(r'href="#(mj-[^"]+)"', out))
    defined = re.findall(r'<path id="(mj-[^"]+)"', out)
    assert used == set(defined) and len(defined) == len(set(defined)), "each glyph is defined exactly once"
    assert "<path" not in out.split("</svg>", 1)[1], "no formula carries its own outlines"


def test_a_missing_glyph_is_an_error():
    with pytest.raises(MathError, match="mj-I-1D465"):
        glyph_defs('<use href="#mj-I-1D465"/>', {})


def test_repeated_groups_are_drawn_once():
    group = '<g transform="translate(10)"><use href="#mj-A"/><use href="#mj-B" transform="translate(5)"/></g>'
    page = "<svg>" + group + group.replace("translate(10)", "translate(90)") + "</svg>"
    out, defs = share_groups(page, min_length=10)
    assert out.count('<use href="#ms-1"') == 2 and 'transform="translate(90)"' in out
    assert defs == '<g id="ms-1"><use href="#mj-A"/><use href="#mj-B" transform="translate(5)"/></g>'
    once, none = share_groups("<svg>" + group + "</svg>", min_length=10)
    assert none == "" and once == "<svg>" + group + "</svg>"


def test_equation_numbers_get_one_id_per_page(renderer):
    page = (
        '<div class="arithmatex">\\[a \\tag{6}\\]</div><div class="arithmatex">\\[b \\tag{6}\\]</div>'
        '<div class="arithmatex">\\[c \\tag{a.5}\\]</div>'
    )
    out = replace_math(page, renderer.render_many, renderer.glyphs)
    assert out.count('id="eqn-6"') == 1 and out.count('data-eqn="6"') == 2 and 'id="eqn-a.5"' in out
    assert "mjx-eqn" not in out


def test_speech_text_is_dropped_after_indexing(renderer):
    [svg] = renderer.render_many([("y^2", False)])
    out = drop_speech_text(svg)
    assert "lp-speech" not in out and 'aria-label="y squared"' in out


def test_the_stylesheet_comes_from_mathjax(renderer):
    css = renderer.stylesheet()
    assert "mjx-break" in css and "http" not in css


def test_the_cache_serves_a_second_renderer_without_node(renderer):
    first, cache = renderer, renderer.cache  # the session's renderer, which has a cache (tests/conftest.py)
    [svg] = first.render_many([(r"\alpha_1", False)])
    first.save()  # what close() writes, without stopping the shared process
    assert json.dumps([r"\alpha_1", False]) in json.loads(cache.read_text())["formulas"]
    second = MathRenderer(ROOT / "node_modules", node="/nonexistent/node", cache=cache)
    assert second.render_many([(r"\alpha_1", False)]) == [svg] and second.started == 0
    out = replace_math('<span class="arithmatex">\\(\\alpha_1\\)</span>', second.render_many, second.glyphs)
    assert '<path id="mj-I-1D6FC"' in out
    second.close()


#: a numbered display formula far wider than a phone's column: a sum of twelve products
WIDE = " + ".join(f"a_{{{n}}} b_{{{n}}}" for n in range(1, 13)) + r" = c \tag{16a}"


def test_a_display_wider_than_a_phone_is_set_as_pieces_with_its_number_apart(renderer):
    page = f'<div class="arithmatex">\\[{WIDE}\\]</div><div class="arithmatex">\\[x = y \\tag{{2}}\\]</div>'
    out = replace_math(page, renderer.render_many, renderer.glyphs)
    # the wide one: one SVG per piece between top-level operators, breaks between them, no display attribute
    row = re.search(r'<div class="lp-flow-row">(.*?)</div></div>', out, re.DOTALL)
    assert row is not None, out[:500]
    flow = re.search(
        r'<div class="lp-math lp-flow">(<mjx-container .*?</mjx-container>)</div>', row.group(1), re.DOTALL
    )
    assert flow is not None and 'display="true"' not in flow.group(1)
    assert flow.group(1).count("<mjx-break") >= 12 and flow.group(1).count("<svg") >= 13
    assert "aria-label=" in flow.group(1) and "tag" not in flow.group(1)
    # its number: a box of its own, beside it, that keeps the id MathJax gave the tag (eqn-16a once numbered)
    assert '<div class="lp-eqno" id="eqn-16a" data-eqn="16a">' in row.group(1)
    # the narrow one stays MathJax's display, its number a tag
    assert out.count('display="true"') == 1 and 'id="eqn-2"' in out and out.count("lp-flow-row") == 1


def test_a_display_that_fits_a_phone_is_left_whole(renderer):
    narrow = " + ".join(f"a_{{{n}}}" for n in range(1, 7))
    out = replace_math(f'<div class="arithmatex">\\[{narrow}\\]</div>', renderer.render_many)
    assert "lp-flow" not in out and 'display="true"' in out
