"""The docs rule: chapters type no display math by hand, and inline math only names symbols.

The rule lives in the engine (:func:`litproof.render.check_prose`, and the checks on block
words and claim links), so ``make site`` fails on a break with page:line. Each
``test_soundness_docs_rule_*`` plants one fault and asserts the located failure.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from sympy import symbols

from litproof import Chapter, Library, Step, eq, scalar
from litproof.render import RELATION, PageContext, RenderError, check_prose, render_page
from litproof.verify import Verifier
from litproof.words import load_strings

DOCS = Path(__file__).resolve().parents[1] / "docs"
STRINGS = load_strings(DOCS / "strings" / "en.yml")
x, y = symbols("x y", real=True)


def chapters() -> list[Path]:
    return sorted(DOCS.rglob("*.md"))


def test_every_chapter_keeps_the_docs_rule():
    for page in chapters():
        try:
            check_prose(page.read_text(encoding="utf-8"), page.name)
        except RenderError as exc:  # the message is page:line: what, and what to do
            pytest.fail(str(exc))


def test_the_relation_pattern_bites_and_spares_names():
    for tex in (
        "a = b",
        "a < b",
        "g_f \\le 1/2",
        "a \\lt b",
        "a\\gt b",
        "a \\neq b",
        "a \\ne b",
        "x \\in X",
        "a \\leq b",
        "a \\geq b",
        "a \\ge b",
        "a ≤ b",
    ):
        assert RELATION.search(tex), tex
    for tex in (
        "\\mathbf{K}_f",
        "\\left(a\\right)",
        "\\lambda_{fp}",
        "\\bar{\\mathbf{u}}",
        "\\infty",
        "\\theta",
        "\\nu",
        "\\lvert a \\rvert",
    ):
        assert not RELATION.search(tex), tex


@pytest.fixture(scope="module")
def ctx(tmp_path_factory):
    """A page of a small library, checked once for the module (rendering only reads it)."""
    ch = Chapter("t")
    ch.variable("var-x", x, name="the_x")
    a = ch.define("def-a", scalar("da", "a"), x + y, name="a_def", label="(1)")
    ch.claim("eq-1-u", eq(a, y + x), name="a_comm", label="(1)")
    ch.derivation("chain", a, [Step(x + y, by=("def-a",)), Step(y + x, rule="commute")], name="a_chain", label="(5)")
    lib = Library([ch])
    return PageContext(lib, Verifier(lib, cache_dir=tmp_path_factory.mktemp("proofs")).run(), STRINGS, "page.md")


def located(ctx: PageContext, text: str, line: int, what: str) -> None:
    """Assert that rendering ``text`` fails at ``page.md:line`` with a message containing ``what``."""
    with pytest.raises(RenderError) as info:
        render_page(text, ctx)
    assert info.value.line == line, str(info.value)
    assert str(info.value).startswith(f"page.md:{line}: ") and what in str(info.value), str(info.value)


def test_clean_prose_passes(ctx):
    out, _ = render_page(
        "# T\n\nThe symbol $\\mathbf{K}_f$ and \\(\\lambda\\) name things; see [](claim:eq-1-u).\n", ctx
    )
    assert "[(1)](#eq-1-u)" in out


def test_soundness_docs_rule_display_math_typed_by_hand(ctx):
    located(ctx, "a\n\n$$a = b$$\n", 3, "display math typed by hand")
    located(ctx, "a\nb \\[ x \\]\n", 2, "display math typed by hand")
    located(ctx, "a\n\n\\begin{aligned} x \\end{aligned}\n", 3, "display math typed by hand")


def test_soundness_docs_rule_mid_line_paren_math_with_a_relation(ctx):
    located(ctx, "# T\n\nso that \\(\\det \\mathbf{R}_f = -1\\) holds.\n", 3, "inline math states a relation")


@pytest.mark.parametrize(
    "relation", ["\\lt", "\\le", "\\ge", "\\neq", "\\gt", "\\leq", "\\geq", "=", "<", "\\ne", "\\in"]
)
def test_soundness_docs_rule_inline_relations(ctx, relation):
    located(ctx, f"# T\n\nwords\nthen ${{a}} {relation} b$ here\n", 4, "inline math states a relation")


def test_soundness_docs_rule_relation_on_the_second_line_of_inline_math(ctx):
    located(ctx, "# T\n\nwords $a\n\\le b$ here\n", 4, "inline math states a relation")


def test_soundness_docs_rule_relation_in_a_vocabulary_row(ctx):
    located(ctx, "# T\n\n```vocabulary\nvar-x | a number, $x > 0$\n```\n", 4, "of a vocabulary row")


def test_soundness_docs_rule_relation_in_a_figure_caption(tmp_path):
    ch = Chapter("f")
    ch.variable("var-x", x, name="the_x")
    ch.figure("fig-1", lambda path: path.write_text("<svg/>"), name="fig", uses=("var-x",))
    lib = Library([ch])
    ctx = PageContext(lib, Verifier(lib, cache_dir=tmp_path).run(), STRINGS, "page.md", figure_url={"fig-1": "f.svg"})
    located(ctx, "# T\n\nwords\n\n```figure\nfig-1 | the ray where $\\lambda \\gt 0$\n```\n", 6, "of a figure caption")


def test_soundness_docs_rule_relation_in_timing_words(tmp_path):
    ch = Chapter("f")
    for k in (1, 2):
        ch.claim(f"c-k{k}", eq(x + k, k + x), name=f"c_{k}")
    lib = Library([ch])
    ctx = PageContext(lib, Verifier(lib, cache_dir=tmp_path).run(), STRINGS, "page.md")
    located(ctx, "# T\n\n```timing\nc-k{1..2} | the case $k \\le 2$\n```\n", 4, "of a timing row")


def test_soundness_docs_rule_link_to_a_nonexistent_claim_or_step(ctx):
    located(ctx, "# T\n\nsee [](claim:nope)\n", 3, "link to unknown id 'nope'")
    located(ctx, "# T\n\n\nsee [](claim:chain/step-7)\n", 4, "link to unknown step 'chain/step-7': chain has 2 steps")
    located(ctx, "# T\n\nsee [](claim:eq-1-u/step-1)\n", 3, "link to unknown step")
    out, _ = render_page("see [](claim:chain/step-2)\n", ctx)
    assert "#chain-step-2" in out


def test_soundness_docs_rule_link_text_overriding_a_label(ctx):
    located(ctx, "# T\n\nas [(3)](claim:eq-1-u) says\n", 3, "shows (3), but eq-1-u is labelled (1)")
    located(ctx, "# T\n\nas [eq. (1)](claim:var-x) says\n", 3, "var-x is not numbered")
    out, _ = render_page(
        "as [the first line of (1)](claim:eq-1-u) says\n", ctx
    )  # words that agree with the label are fine
    assert "(#eq-1-u)" in out


def test_fenced_examples_and_code_spans_are_not_prose(ctx):
    text = "# T\n\n````markdown\n$$a = b$$\n```claim\neq-1-u\n```\n````\n\nand `$a = b$` in code\n"
    render_page(text, ctx)
