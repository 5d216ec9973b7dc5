"""Proofs in words: every numbered statement and every derivation a page shows is argued beside its block.

A page writes ``<div class="lp-words" data-for="ID" markdown>`` right after the
block that shows ``ID``; :func:`litproof.render.check_words_beside` ties each to its
item and refuses, with page:line and the id, a page that shows a derivation or a
claim with a paper number without one. :func:`litproof.render.place_words` moves
the words into the item's block, under the statement and above the drawer.
The ``test_soundness_words_*`` tests plant the faults: every proof of every chapter
removed in turn, words in the wrong place, for the wrong item, twice, or empty.
The browser pass (tests/test_browser_pages.py) asserts the same on the built pages,
against report.json, in every look.
"""

from __future__ import annotations

import re
from pathlib import Path

import markdown
import pytest
from sympy import symbols

from litproof import Chapter, Library, Step, eq, scalar
from litproof.mkdocs_plugin import custom_fences, load_strings
from litproof.model import Claim, Derivation
from litproof.render import (
    WORDS_OPEN,
    PageContext,
    RenderError,
    check_words_beside,
    format_fence,
    needs_words,
    place_words,
    prepare_page,
    scan_blocks,
    scan_fences,
)
from litproof.verify import Verifier

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
STRINGS = load_strings(str(DOCS / "strings" / "en.yml"))
LIBRARY = Library.from_package("derivations")
PAGES = sorted(p for p in DOCS.glob("*.md"))
x, y = symbols("x y", real=True)


def _words_divs(text: str) -> list[tuple[int, int, str]]:
    """Return (first line, last line, data-for) of every proof in words of a page, from 0."""
    lines, out = text.split("\n"), []
    for n, line in enumerate(lines):
        m = WORDS_OPEN.match(line)
        if m:
            end = next(k for k in range(n + 1, len(lines)) if lines[k].strip() == "</div>")
            out.append((n, end, m.group("ids")))
    return out


# -- the chapters ------------------------------------------------------------------------


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_page_argues_each_numbered_statement_and_derivation_it_shows(page):
    text = page.read_text(encoding="utf-8")
    try:
        check_words_beside(text, page.name, LIBRARY, required=True)
    except RenderError as exc:  # page:line: what, and what to write
        pytest.fail(str(exc))


def test_every_numbered_statement_and_derivation_of_the_paper_is_argued_on_some_page():
    argued, shown = set(), set()
    for page in PAGES:
        text = page.read_text(encoding="utf-8")
        argued |= {id for w in check_words_beside(text, page.name, LIBRARY) for id in w.ids}
        shown |= {id for _, id, _ in scan_blocks(text)}
    wanted = {item.id for item in LIBRARY if needs_words(item)}
    assert wanted == {i.id for i in LIBRARY if isinstance(i, Derivation) or (isinstance(i, Claim) and i.label)}, (
        "needs_words is every derivation and every claim with a paper number"
    )
    # 85 since (21) as printed became the departure dep-eq-21-transpose (issue 23, item 6); a floor, so that
    # needs_words cannot quietly match fewer items
    assert len(wanted) >= 85, len(wanted)
    assert wanted - shown == set(), f"numbered statements shown on no page: {sorted(wanted - shown)}"
    assert wanted - argued == set(), f"shown but not argued in words: {sorted(wanted - argued)}"


def test_the_words_link_an_unnumbered_result_by_words_not_by_its_id():
    """``[](claim:id)`` prints the paper's number; for an item without one it would print the id, code in prose."""
    found = []
    for page in PAGES:
        text = page.read_text(encoding="utf-8")
        lines = text.split("\n")
        for w in check_words_beside(text, page.name, LIBRARY, required=False):
            for n in range(w.line, w.end):
                for id in re.findall(r"\[\]\(claim:([^)\s]+)\)", lines[n - 1]):
                    if not LIBRARY[id].label:
                        found.append(f"{page.name}:{n}: [](claim:{id}) prints the id {id}; give the link words")
    assert not found, "\n".join(found)


def _plants():
    for page in PAGES:
        text = page.read_text(encoding="utf-8")
        for start, end, ids in _words_divs(text):
            yield pytest.param(page, start, end, ids, id=f"{page.stem}:{ids.split()[0]}")


@pytest.mark.parametrize(("page", "start", "end", "ids"), list(_plants()))
def test_soundness_words_each_proof_removed_fails_at_its_items_line(page, start, end, ids):
    """Remove one proof in words of a chapter: the check names the page, the line showing the item, and the id."""
    text = page.read_text(encoding="utf-8")
    lines = text.split("\n")
    planted = "\n".join(lines[:start] + lines[end + 1 :])
    first = ids.split()[0]
    line = next(n for _, id, n in scan_blocks(text) if id == first)
    label = LIBRARY[first].label
    with pytest.raises(RenderError) as caught:
        check_words_beside(planted, page.name, LIBRARY, required=True)
    err = caught.value
    assert (err.page, err.line) == (page.name, line), str(err)
    assert f"{first}{' ' + label if label else ''} is shown with no proof in words" in err.message


def test_soundness_words_a_row_dropped_from_a_tables_proof_is_named():
    page = DOCS / "appendix-a.md"
    text = page.read_text(encoding="utf-8")
    planted = text.replace('data-for="a12-entry-13 a12-entry-21 a12-entry-32"', 'data-for="a12-entry-13 a12-entry-32"')
    assert planted != text
    line = next(n for _, id, n in scan_blocks(text) if id == "a12-entry-21")
    with pytest.raises(RenderError, match=rf"appendix-a.md:{line}: a12-entry-21 is shown with no proof in words"):
        check_words_beside(planted, page.name, LIBRARY)


def test_the_proof_drawer_is_not_called_proof_any_more():
    """The words are the proof; the drawer says how the checker decided."""
    assert STRINGS["proof"] != "Proof" and "checker" in STRINGS["proof"]
    assert STRINGS["words_proved"] == "Proof."


# -- the rule, on a small library ---------------------------------------------------------


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    ch = Chapter("w")
    a = ch.define("def-a", scalar("wa", "a"), x + y, name="a_def", label="(1)")
    ch.claim("good", eq(a, y + x), name="a_comm", label="(2)")
    ch.claim("printed", eq(a, 2 * x), name="a_wrong", as_printed=True, corrects="good", label="(2), as printed")
    ch.claim("plain", eq(a - y, x), name="a_sub_y_eq_x")
    ch.derivation("chain", a, [Step(x + y, by=("def-a",)), Step(y + x, rule="commute")], name="a_chain")
    lib = Library([ch])
    return lib, Verifier(lib, cache_dir=tmp_path_factory.mktemp("words")).run()


WHY = "Addition of real numbers commutes, so both sides are the same sum of the two symbols."


def words(id: str, text: str = WHY) -> str:
    return f'<div class="lp-words" data-for="{id}" markdown>\n{text}\n</div>\n'


def test_a_claim_block_with_its_words_passes_and_an_unnumbered_claim_needs_none(small):
    lib, _ = small
    page = "```claim\ngood\nplain\nchain\n```\n\n" + words("good") + "\n" + words("chain")
    found = check_words_beside(page, "p.md", lib)
    assert [(w.ids, w.line) for w in found] == [(["good"], 7), (["chain"], 11)]


@pytest.mark.parametrize(
    ("page", "where"),
    [
        (
            "# T\n\n```claim\ngood\n```\n",
            r"p.md:4: good \(2\) is shown with no proof in words; after its block \(line 5\)",
        ),
        ("```claim\nplain\nchain\n```\n", r"p.md:3: chain is shown with no proof in words"),
        (
            "```claim\ngood\n```\n\nSome prose.\n\n" + words("good"),
            r"p.md:7: the proof in words of good does not follow the block that shows it \(line 1\)",
        ),
        (words("good") + "\n```claim\ngood\n```\n", r"p.md:1: the proof in words of good does not follow the block"),
        (
            "```claim\ngood\n```\n\n```claim\nchain\n```\n\n" + words("good"),
            r"p.md:9: good is not shown by the block above \(line 5\)",
        ),
        ("```claim\ndef-a\n```\n\n" + words("def-a"), r"p.md:5: def-a is a definition; only claims and derivations"),
        (
            "```claim\ngood\n```\n\n" + words("good") + "\n" + words("good"),
            r"p.md:9: good is argued in words twice \(lines 5 and 9\)",
        ),
        ("```claim\ngood\n```\n\n" + words("good", "Clear."), r"p.md:5: the proof in words of good is empty"),
        ("```claim\ngood\n```\n\n" + words("good")[:-7], r"p.md:5: this proof in words is never closed"),
        (
            '```claim\ngood\n```\n\n<div data-for="good" class="lp-words" markdown>\n' + WHY + "\n</div>\n",
            r'p.md:5: a proof in words opens with <div class="lp-words" data-for="ID" markdown> alone on its line',
        ),
        (
            "```claim\ngood\nchain\n```\n\n" + words("good chain"),
            r"p.md:6: a proof in words under a claim block argues one item",
        ),
        (
            "```claim\ngood\n```\n\n" + words("good", WHY + "\n<div>nested</div>"),
            r"p.md:7: a <div> inside the proof in words of line 5",
        ),
    ],
    ids=[
        "missing-claim",
        "missing-derivation",
        "after-prose",
        "before-its-block",
        "under-another-block",
        "for-a-definition",
        "twice",
        "empty",
        "unclosed",
        "malformed",
        "two-ids-under-a-claim-block",
        "a-div-inside",
    ],
)
def test_soundness_words_misplaced_or_missing_fails_with_page_and_line(small, page, where):
    lib, _ = small
    with pytest.raises(RenderError, match=where):
        check_words_beside(page, "p.md", lib)


def test_words_are_optional_when_not_required(small):
    lib, _ = small
    assert check_words_beside("```claim\ngood\n```\n", "p.md", lib, required=False) == []


def _convert(page: str, ctx: PageContext) -> str:
    """The plugin's path on one page: the docs rule, Markdown with our fences, the words put in place."""
    fences = scan_fences(page)
    check_words_beside(page, ctx.page, ctx.library, fences)

    def fmt(source, language, css_class, options, md, **kwargs):
        return format_fence(ctx, fences, language, source)

    md = markdown.Markdown(
        extensions=["pymdownx.superfences", "md_in_html"],
        extension_configs={"pymdownx.superfences": {"custom_fences": custom_fences(fmt)}},
    )
    html = md.convert(prepare_page(page, ctx, fences))
    lead = {"printed": "Why it fails."}
    return place_words(html, ctx.page, lambda id: lead.get(id, "Proof."))


def _item(html: str, id: str) -> str:
    start = html.index(f'<div class="lp-item lp-claim lp-status-proved" id="{id}"')
    return html[start : html.index("</details>", start)]


def test_the_words_go_into_their_items_block_under_the_statement_and_above_the_drawer(small):
    lib, results = small
    ctx = PageContext(lib, results, STRINGS, "p.md")
    page = "```claim\ngood\nprinted\n```\n\n" + words("printed", WHY + " [](claim:good)") + "\n" + words("good")
    html = _convert(page, ctx)
    item = _item(html, "good")
    statement, words_at, drawer = item.index(r"\tag{2}"), item.index('class="lp-words"'), item.index("<details")
    assert statement < words_at < drawer
    assert '<p><span class="lp-words-lead">Proof.</span> Addition' in item
    printed = html[html.index('id="printed"') : html.index("</details>", html.index('id="printed"'))]
    assert '<span class="lp-words-lead">Why it fails.</span>' in printed
    assert printed.index('class="lp-words"') < printed.index("lp-refutation"), "the argument comes before the details"
    assert '<a href="#good">(2)</a>' in printed, "claim links in the words are rewritten"
    assert html.count('class="lp-words"') == 2 and "<!--lp-words" not in html


def test_words_under_a_table_stay_below_it(small):
    lib, results = small
    ctx = PageContext(lib, results, STRINGS, "p.md")
    html = _convert("```table\nchain\n```\n\n" + words("chain"), ctx)
    table, at = html.index("lp-table-wrap"), html.index('<div class="lp-words" data-for="chain">')
    assert table < at and "Proof.</span> Addition" in html


def test_soundness_words_for_an_item_whose_block_is_not_on_the_page_fail(small):
    html = '<div class="lp-words" data-for="good">\n<p>words</p>\n</div>'
    with pytest.raises(RenderError, match=r"p\.md:0: the proof in words of good has no block of good on the page"):
        place_words(html, "p.md", lambda id: "Proof.")


def test_the_rule_reads_the_markdown_not_a_fence_or_a_code_span():
    """A words opener inside a fence or a code span (an example in the docs) is code, not a proof."""
    text = "````markdown\n" + words("good") + "````\n\nA `div` of class `lp-words` whose `data-for` names it.\n"
    assert check_words_beside(text, "p.md", Library([]), required=True) == []
    assert re.search(r"lp-words", text)
