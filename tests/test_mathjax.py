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
    second = MathRenderer(ROOT / "node_modules", node="/nonexistent/node", cache=cache, words=first.words)
    # the words formulas are read with are part of the cache's key, as the script and the locale are
    other = MathRenderer(ROOT / "node_modules", node="/nonexistent/node", words={**first.words, "by": "times"})
    assert other._engine() != second._engine() == first._engine()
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
    assert '<div class="lp-eqno" id="eqn-16a" data-eqn="16a" aria-hidden="true">' in row.group(1)
    # the narrow one stays MathJax's display, its number a tag
    assert out.count('display="true"') == 1 and 'id="eqn-2"' in out and out.count("lp-flow-row") == 1


def test_a_display_that_fits_a_phone_is_left_whole(renderer):
    narrow = " + ".join(f"a_{{{n}}}" for n in range(1, 7))
    out = replace_math(f'<div class="arithmatex">\\[{narrow}\\]</div>', renderer.render_many)
    assert "lp-flow" not in out and 'display="true"' in out


# -- the spoken names of the paper's formulas -----------------------------------------------------

#: Twenty formulas of the paper, by their number, and the words their accessible name must be, as
#: a student would say them: an index list of letters as one index ("lambda sub f p", "H sub 1 2"),
#: a superscript that is a label not as a power, "transpose" and "inverse", "dot" and "cross" for
#: the two products, [a]_x as "the cross product matrix of a", and the equation number last. A chain
#: (9), (17) is named by its last line, which ends with the chain's number.
SPOKEN = {
    "(1b)": "g sub f colon equals the fraction with numerator l sub f and denominator N u tilde sub f and super e",
    "(2a)": "lambda sub f p v sub f p equals alpha g sub f times open paren bold j sub f dot open paren bold s sub p"
    " minus bold t sub f close paren close paren",
    "(2c)": "alpha colon equals u tilde sub f and super e over v tilde sub f and super e",
    "(2c), as printed": "alpha hat colon equals v tilde sub f and super e over u tilde sub f and super e",
    "(3a)": "bold R sub f colon equals the transpose of the matrix with columns bold i sub f comma bold j sub f"
    " comma bold k sub f",
    "(4)": "bold u bar sub f p colon equals the transpose of the 1 by 3 row matrix u sub f p v sub f p 1",
    "(6g)": "bold Q sub f is a member of r-three by three",
    "(7)": "lambda sub f p bold u bar sub f p equals bold M sub f bold S sub p",
    "(9)": "equals bold Q sub f bold s sub p plus bold q bar sub f",
    "(13)": "bold H sub 1 2 colon equals bold Q sub 2 bold Q sub 1 inverse",
    "(14)": "lambda sub 1 p bold n bar sub 2 p plus lambda sub 2 p bold u bar sub 2 p equals bold p sub 2 1",
    "(16)": "bold p bar dot open paren bold u bar cross bold n bar close paren equals 0",
    "(17)": "equals negative open paren bold u bar sub 2 p cross bold Q sub 2 bold Q sub 1 inverse bold u bar sub 1 p"
    " close paren",
    "(19)": "negative bold p sub 2 1 dot open paren bold u bar sub 2 p cross bold H sub 1 2 bold u bar sub 1 p"
    " close paren equals 0",
    "(21)": "bold u bar sub 2 p transpose bold F bold u bar sub 1 p equals 0",
    "(23)": "bold F colon equals the cross product matrix of bold p sub 2 1 times bold H sub 1 2",
    "(a.2a)": "the determinant of the matrix with columns bold a bar comma bold b bar comma bold c bar equals"
    " the sum over i j k of e sub i j k a sub i b sub j c sub k",
    "(a.8)": "the sum over i j k of e sub i j k e sub i j k equals 6",
    "(a.15)": "the cross product matrix of bold a bar equals open paren the sum over j of e sub i j k a sub j"
    " close paren sub i k",
    "(a.15c)": "the determinant of the cross product matrix of bold a bar equals 0",
}


@pytest.fixture(scope="module")
def paper_page():
    """A page context over the paper's library, each item with the verdict it must have.

    The verdicts are stand-ins: this test hears the statements, and never shows a block.
    """
    from litproof import Library
    from litproof.render import PageContext
    from litproof.verdict import Result, expected_verdict
    from litproof.words import load_strings

    library = Library.from_package("derivations")
    strings = load_strings(ROOT / "docs" / "strings" / "en.yml")
    results = {}
    for item in library:
        results[item.id] = Result(item.id, expected_verdict(item))
        for claim in item.step_claims() if hasattr(item, "step_claims") else ():
            results[claim.id] = Result(claim.id, expected_verdict(claim))
    return PageContext(library, results, strings, "paper.md"), strings


def _names(html: str) -> list[str]:
    """Return the accessible name of every display formula of rendered HTML, in order."""
    import html as html_module

    found = re.findall(r'<div class="lp-math[^"]*"><mjx-container role="img" aria-label="([^"]*)"', html)
    return [html_module.unescape(name) for name in found]


def test_the_paper_is_read_as_a_student_reads_it(renderer, paper_page):
    from litproof.render import render_block

    ctx, strings = paper_page
    by_label = {item.label: item for item in ctx.library if item.label}

    def number(n: str) -> str:
        return strings["speech_number"].format(number=n)

    heard, wanted = {}, {}
    for label, words in SPOKEN.items():
        said = number(label.strip("()").replace("), as printed", ", as printed"))
        wanted[label] = f"{words}, {said}"
        block = replace_math(render_block(ctx, "claim", by_label[label].id, 1), renderer.render_many, None, number)
        numbered = [name for name in _names(block) if name.endswith(said)]
        assert len(numbered) == 1, f"{label}: one formula of its block ends with its number, not {numbered}"
        heard[label] = numbered[0]
    wrong = [
        f"{label}: heard {heard[label]!r}\n    wanted {wanted[label]!r}"
        for label in SPOKEN
        if heard[label] != wanted[label]
    ]
    assert not wrong, "\n".join(wrong)


def test_compact_uses_keeps_every_glyph_where_it_was(renderer, monkeypatch):
    """Each drawn glyph's offset, composed from its <g> transforms and its <use>'s transform and x, y (as SVG
    composes them), is the same on the page as MathJax wrote it and after :func:`compact_uses`."""
    from litproof import mathjax

    def offsets(svg: str) -> list[tuple[str, float, float]]:
        out, stack = [], [(0.0, 0.0)]
        for m in re.finditer(r"<(/?)(g|use)([^>]*?)(/?)>", svg):
            close, tag, attrs, selfclose = m.groups()
            if close:
                stack.pop()
                continue
            dx, dy = stack[-1]
            t = re.search(r'transform="translate\((-?[\d.]+)(?:[, ](-?[\d.]+))?\)', attrs)
            if t:
                dx, dy = dx + float(t.group(1)), dy + float(t.group(2) or 0)
            if tag == "use":
                x, y = re.search(r' x="(-?[\d.]+)"', attrs), re.search(r' y="(-?[\d.]+)"', attrs)
                dx, dy = dx + float(x.group(1) if x else 0), dy + float(y.group(1) if y else 0)
                out.append((re.search(r'href="([^"]+)"', attrs).group(1), round(dx, 6), round(dy, 6)))
            elif not selfclose:
                stack.append((dx, dy))
        return out

    page = "".join(
        f'<div class="arithmatex">\\[{tex}\\]</div>'
        for tex in (
            r"\lambda_{fp} \bar{\mathbf{u}}_{fp} = \mathbf{M}_f \mathbf{S}_p",
            r"\frac{a_1 b^2}{c_{12}} = x",
            r"\vec{p}_{21} = \left(\begin{matrix} 0 \\ 1 \\ 0 \\ 1 \\ 0 \end{matrix}\right)",
        )
    )
    out = replace_math(page, renderer.render_many, renderer.glyphs)
    monkeypatch.setattr(mathjax, "compact_uses", lambda svg: svg)
    as_written = replace_math(page, renderer.render_many, renderer.glyphs)
    assert len(out) < len(as_written) and ' x="' in out and ' y="' in out
    assert offsets(out) == offsets(as_written) and len(offsets(out)) > 10
