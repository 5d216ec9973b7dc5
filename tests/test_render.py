"""Rendering claim blocks: pure functions, no site build."""

from __future__ import annotations

import markdown
import pytest
import yaml
from sympy import symbols

from litproof import Chapter, Library, Step, eq, scalar
from litproof.render import STRING_KEYS, PageContext, RenderError, render_page, scan_blocks
from litproof.verify import Verifier

x, y = symbols("x y", real=True)
STRINGS = yaml.safe_load(open("docs/strings/en.yml", encoding="utf-8"))


@pytest.fixture
def ctx(tmp_path):
    ch = Chapter("t")
    ch.variable("var-x", x, name="the_x")
    a = ch.define("def-a", scalar("ra", "a"), x + y, name="a_def", label="(1)")
    ch.claim("good", eq(a, y + x), name="a_comm", label="(2)")
    ch.claim("printed", eq(a, 2 * x), name="a_wrong", as_printed=True, corrects="good", label="(3)")
    ch.claim("bad", eq(a, 2 * x), name="a_wrong_not_printed")
    ch.derivation("chain", a, [Step(x + y, by=("def-a",)), Step(y + x, rule="commute")], name="a_chain")
    lib = Library([ch])
    results = Verifier(lib, cache_dir=tmp_path).run()
    return PageContext(lib, results, STRINGS, "page.md", anchors={"good": "", "def-a": "../other/"})


def test_every_string_is_in_the_english_file():
    assert set(STRING_KEYS) <= set(STRINGS)


def test_claim_block_renders_formula_badge_anchor_and_proof(ctx):
    out, shown = render_page("# T\n\n```claim\ngood\n```\n", ctx)
    assert shown == ["good"]
    assert 'id="good"' in out and "lp-badge-proved" in out
    assert r"\tag{2}" in out and "<details" in out
    assert "verify --only good" in out
    html = markdown.Markdown(extensions=["md_in_html"]).convert(out)
    assert 'class="lp-item' in html


def test_refuted_as_printed_shows_counterexample_and_correction(ctx):
    out, _ = render_page("```claim\nprinted\n```\n", ctx)
    assert "lp-badge-refuted" in out and "lp-counterexample" in out
    assert 'href="#good"' in out


def test_a_refuted_claim_that_is_not_as_printed_cannot_be_shown(ctx):
    with pytest.raises(RenderError, match=r"page.md:4: bad is REFUTED, not PROVED"):
        render_page("text\n\n```claim\nbad\n```\n", ctx)


def test_unknown_ids_name_page_and_line(ctx):
    with pytest.raises(RenderError, match=r"page.md:4: unknown id 'nope'"):
        render_page("a\n\n```claim\nnope\n```\n", ctx)
    with pytest.raises(RenderError, match=r"page.md:2: link to unknown id 'nope'"):
        render_page("a\nsee [x](claim:nope)\n", ctx)


def test_links_resolve_to_anchors_across_pages(ctx):
    out, _ = render_page("see [](claim:good) and [the def](claim:def-a)\n", ctx)
    assert "[(2)](#good)" in out
    assert "[the def](../other/#def-a)" in out


def test_derivation_renders_each_step_with_reason(ctx):
    out, _ = render_page("```claim\nchain\n```\n", ctx)
    assert out.count("<tr id=") == 2 and "commute" in out and 'href="../other/#def-a"' in out


def test_vocabulary_block(ctx):
    out, _ = render_page("```vocabulary\nvar-x | the first unknown\n```\n", ctx)
    assert "the first unknown" in out and "the_x" in out


def test_scan_blocks_reports_lines():
    text = "intro\n\n```claim\na\nb\n```\n\n```figure\nf | caption\n```\n"
    assert scan_blocks(text) == [("claim", "a", 4), ("claim", "b", 5), ("figure", "f", 9)]
