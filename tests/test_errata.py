"""The errata chapter and the sentence-by-sentence reading cannot drift from the claims.

How a changed printed statement is caught mechanically: every item that carries
one of the paper's numbers (a ``label``) must be accounted for in the reading
table, ``derivations/reading.yaml``. Either a row marks it *checked*, which says
that it matches the print, or it is kept as printed (REFUTED, in a *corrected*
row), or an as-printed twin corrects it, or a departure names it. A label that
says "as printed" belongs to an as-printed claim or to a definition a departure
names. So a chapter that rewords a numbered statement without recording it
fails here, as does a reading row that names an id no page shows.
"""

from __future__ import annotations

import html
import json
import os
import re
from collections import defaultdict
from pathlib import Path

import pytest
from sympy import symbols

from litproof import Chapter, Library, Verdict, eq, scalar
from litproof.checker import expected_verdict
from litproof.errata import (
    ERRATA_KEY,
    _statement,
    editorial_misquotes,
    entry_anchor,
    errata_items,
    load_editorial,
    load_reading,
    reading_problems,
    renderers,
    section_of,
    shown_relations,
)
from litproof.model import Claim, Definition, Departure, Derivation
from litproof.pagecheck import placeholder_results
from litproof.render import PageContext, RenderError, render_page, scan_blocks
from litproof.words import load_strings

ROOT = Path(__file__).resolve().parents[1]
LIBRARY = Library.from_package("derivations")
READING = load_reading(ROOT / "derivations" / "reading.yaml")
STRINGS = load_strings(ROOT / "docs" / "strings" / "en.yml")
NUMBERS = [f"({n})" for n in range(1, 25)] + [f"(a.{n})" for n in range(1, 16)]


# -- helpers: each is also run on a planted fault below ------------------------------------


def label_clashes(library: Library) -> dict[str, list[str]]:
    """Return the labels that tag more than one item."""
    by_label: dict[str, list[str]] = defaultdict(list)
    for item in library:
        if item.label:
            by_label[item.label].append(item.id)
    return {label: ids for label, ids in by_label.items() if len(ids) > 1}


def missing_numbers(rows: list[dict]) -> list[str]:
    """Return the paper's equation numbers that no reading row is for."""
    have = {row.get("eq") for row in rows}
    return [n for n in NUMBERS if n not in have]


def shown_ids(docs: Path) -> set[str]:
    """Return the ids the pages show, with a derivation's steps, and the departures when an errata page exists."""
    shown: set[str] = set()
    for page in docs.glob("*.md"):
        for _, id, _ in scan_blocks(page.read_text(encoding="utf-8")):
            shown.add(id)
    if ERRATA_KEY in shown:
        shown |= {x.id for x in LIBRARY if isinstance(x, Departure)}
    return shown


def unaccounted(library: Library, rows: list[dict]) -> list[str]:
    """Return the labelled items whose relation to the print is not recorded (see the module docstring)."""
    status: dict[str, set[str]] = defaultdict(set)
    for row in rows:
        for id in row.get("ids") or []:
            status[id].add(row["status"])
    departed = {u for x in library if isinstance(x, Departure) for u in x.uses}
    twinned = {x.corrects for x in library if x.as_printed}
    out = []
    for item in library:
        if not item.label or isinstance(item, Departure):
            continue
        if item.as_printed:
            ok = "corrected" in status[item.id]
        elif item.label.endswith(", as printed"):
            ok = item.id in departed
        else:
            ok = item.id in twinned or item.id in departed or "checked" in status[item.id]
        if not ok:
            out.append(f"{item.id} {item.label}")
    return out


def errata_html(library: Library, markdown: str) -> str:
    ctx = PageContext(
        library, placeholder_results(library), STRINGS, "errata.md", anchors={ERRATA_KEY: ""}, hooks=renderers()
    )
    out, _ = render_page(markdown, ctx)
    return out


# -- labels: one paper number, one statement ------------------------------------------------


def test_no_two_items_share_a_label():
    assert label_clashes(LIBRARY) == {}


def test_a_shared_label_is_caught():
    x = symbols("x", real=True)
    ch = Chapter("t")
    ch.claim("one", eq(x, x), name="one", label="(6)")
    ch.claim("two", eq(x + 0, x), name="two", label="(6)")
    ch.claim("three", eq(x, x), name="three", label="(6a)")
    assert label_clashes(Library([ch])) == {"(6)": ["one", "two"]}


def test_every_paper_number_tags_one_item():
    labels = {i.label for i in LIBRARY}
    assert [n for n in NUMBERS if n not in labels] == []


# -- the reading table --------------------------------------------------------------------------


def test_every_numbered_equation_has_a_row():
    assert missing_numbers(READING) == []


def test_the_reading_tables_numbers_are_the_papers_in_order():
    """The closed list the labels are held to at load is the table's eq rows: exactly the numbers the paper prints."""
    assert [row["eq"] for row in READING if row.get("eq")] == NUMBERS


def test_a_missing_equation_row_is_caught():
    rows = [r for r in READING if r.get("eq") != "(17)"]
    assert missing_numbers(rows) == ["(17)"]


def test_the_reading_table_is_well_formed():
    assert reading_problems(READING, LIBRARY) == []


def test_a_bad_reading_row_is_caught():
    rows = [
        {"at": "x", "section": "pinhole", "says": "y", "ids": ["no-such-id"], "status": "checked"},
        {"at": "x", "section": "pinhole", "says": "y", "status": "prose"},
        {"at": "x", "section": "pinhole", "says": "y", "ids": ["eq-7"], "status": "corrected"},
        {"at": "x", "section": "pinhole", "says": "y", "ids": ["eq-7"], "status": "maybe"},
    ]
    problems = reading_problems(rows, LIBRARY)
    assert any("unknown id 'no-such-id'" in p for p in problems)
    assert any("says why" in p for p in problems)
    assert any("kept as printed" in p for p in problems)
    assert any("'maybe'" in p for p in problems)


def test_every_id_in_the_reading_table_is_shown_on_a_page():
    shown = shown_ids(ROOT / "docs")
    named = {id for row in READING for id in row.get("ids") or []}
    assert sorted(named - shown) == []


def test_an_unshown_id_in_the_reading_table_is_caught(tmp_path):
    (tmp_path / "a.md").write_text("```claim\neq-7\n```\n", encoding="utf-8")
    assert "eq-5" not in shown_ids(tmp_path) and "eq-7" in shown_ids(tmp_path)


def test_every_labelled_item_is_accounted_for():
    assert unaccounted(LIBRARY, READING) == []


def test_a_changed_printed_statement_is_caught():
    """Drop the row that marks (7) as matching the print, and (7) is reported."""
    rows = [r for r in READING if r.get("eq") != "(7)"]
    assert unaccounted(LIBRARY, rows) == ["eq-7 (7)"]


def test_an_as_printed_label_without_a_departure_is_caught():
    ch = Chapter("t")
    ch.define("def-x", scalar("xx", "x"), 1, name="x", label="(1), as printed")
    assert unaccounted(Library([ch]), []) == ["def-x (1), as printed"]


INLINE = re.compile(r"(?<!\\)\$([^$\n]+)\$")
RELATION = re.compile(r"=|<|>|\\le\b|\\ge\b|\\leq|\\geq|\\neq|\\ne\b|\\sim|\\in\b")


def typed_relations(texts: list[str]) -> list[str]:
    """Return inline formulas that state a relation: those must come from checked objects, not be typed."""
    return [m.group(0) for t in texts for m in INLINE.finditer(t) if RELATION.search(m.group(1))]


def test_the_words_of_the_reading_and_the_departures_type_no_relation():
    words = [row.get(k) or "" for row in READING for k in ("says", "why")]
    words += [
        v
        for x in LIBRARY
        if isinstance(x, Departure)
        for v in (x.printed, x.used, x.why, x.title)
        if isinstance(v, str)
    ]
    assert typed_relations(words) == []
    assert typed_relations(["fine $g_f$", "typed $g_f \\le 1/2$"]) == ["$g_f \\le 1/2$"]


def test_every_departure_names_existing_shown_ids():
    shown = shown_ids(ROOT / "docs")
    for item in LIBRARY:
        if isinstance(item, Departure):
            assert item.uses, item.id
            assert set(item.uses) <= shown, f"{item.id}: {sorted(set(item.uses) - shown)}"
            assert item.title and item.why and item.printed is not None and item.used is not None, item.id


# -- the errata chapter ---------------------------------------------------------------------------

ERRATA_PAGE = (ROOT / "docs" / "errata.md").read_text(encoding="utf-8")


def test_the_errata_chapter_is_in_the_nav():
    nav = (ROOT / "mkdocs.yml").read_text(encoding="utf-8")
    assert "errata.md" in nav and "reading.md" in nav


def test_every_as_printed_claim_and_departure_is_in_the_errata_chapter():
    out = errata_html(LIBRARY, ERRATA_PAGE)
    items = errata_items(LIBRARY)
    assert {x.id for x in items if x.as_printed} == {x.id for x in LIBRARY if getattr(x, "as_printed", False)}
    missing = [x.id for x in items if f'id="{entry_anchor(x.id)}"' not in out]
    assert missing == []
    assert len(items) == out.count('class="lp-errata-entry')


def test_each_printed_entry_shows_its_correction():
    out = errata_html(LIBRARY, ERRATA_PAGE)
    for item in errata_items(LIBRARY):
        if not isinstance(item, Departure):
            start = out.index(f'id="{entry_anchor(item.id)}"')
            entry = out[start : out.find('class="lp-errata-entry', start + 1)]
            assert "lp-errata-corrected" in entry and f"#{item.corrects}" in entry, item.id


def test_an_errata_item_outside_the_listed_sections_is_caught():
    x = symbols("x", real=True)
    ch = Chapter("elsewhere")
    ch.claim("good", eq(x, x), name="good")
    ch.claim("bad", eq(x, 2 * x), name="bad", as_printed=True, corrects="good")
    with pytest.raises(RenderError, match="in no listed section"):
        errata_html(Library([ch]), "```errata\npinhole | The pinhole camera\n```\n")


def test_a_departure_entry_shows_printed_used_why_and_links():
    x = symbols("x", real=True)
    ch = Chapter("t")
    ch.claim("good", eq(x, x), name="good", label="(1)")
    ch.departure("dep-t", title="A slip", printed="the word ray", used=eq(x, x), why="because", uses=("good",))
    lib = Library([ch])
    out = errata_html(lib, "```errata\nt | The section\n```\n")
    assert 'id="errata-dep-t"' in out and "A slip" in out and "the word ray" in out and "because" in out
    assert 'href="#good"' in out
    assert section_of(lib["dep-t"]) == "t" and lib["dep-t"].kind == "departure"


def test_a_used_item_links_back_to_its_entry():
    x = symbols("x", real=True)
    ch = Chapter("t")
    ch.claim("good", eq(x, x), name="good", label="(1)")
    ch.claim("bad", eq(x, 2 * x), name="bad", as_printed=True, corrects="good")
    ch.departure("dep-t", title="A slip", printed="ray", used="line", why="because", uses=("good",))
    lib = Library([ch])
    ctx = PageContext(
        lib, placeholder_results(lib), STRINGS, "page.md", anchors={ERRATA_KEY: "../errata/"}, hooks=renderers()
    )
    out, _ = render_page("```claim\ngood\nbad\n```\n", ctx)
    assert 'href="../errata/#errata-dep-t"' in out and 'href="../errata/#errata-bad"' in out
    alone = PageContext(
        lib, placeholder_results(lib), STRINGS, "page.md", hooks=renderers()
    )  # no errata page: no back links
    assert "lp-errata-back" not in render_page("```claim\ngood\n```\n", alone)[0]


def test_a_departure_is_recorded_not_checked():
    ch = Chapter("t")
    dep = ch.departure("dep-t", title="A slip", printed="ray", used="line", why="because")
    assert expected_verdict(dep) is Verdict.DEFINED and not isinstance(dep, (Claim, Definition))


# -- the built site ----------------------------------------------------------------------------------


def test_the_built_errata_page_shows_counterexamples_and_every_entry(built_site):
    page = (built_site / "errata" / "index.html").read_text(encoding="utf-8")
    for item in errata_items(LIBRARY):
        assert f'id="{entry_anchor(item.id)}"' in page, item.id
    report = {e["id"]: e for e in json.loads((ROOT / "build" / "report.json").read_text(encoding="utf-8"))["items"]}
    for item in errata_items(LIBRARY):
        if item.as_printed:
            start = page.index(f'id="{entry_anchor(item.id)}"')
            entry = page[start : page.find('class="lp-errata-entry', start + 1)]
            assert ("lp-refutation" in entry) == (report[item.id]["counterexample"] is not None), item.id
    reading = (built_site / "reading" / "index.html").read_text(encoding="utf-8")
    assert reading.count('class="lp-reading-') >= len(READING)


# -- titles in words, and the editorial slips --------------------------------------------------------

EDITORIAL = ROOT / "derivations" / "editorial.yaml"


def test_every_refuted_entry_has_a_title_in_words():
    out = errata_html(LIBRARY, ERRATA_PAGE)
    for item in errata_items(LIBRARY):
        if not isinstance(item, Departure):
            assert item.doc, f"{item.id} ({item.source}): kept as printed with no title in words (doc=...)"
            start = out.index(f'id="{entry_anchor(item.id)}"')
            title = re.search(r'class="lp-anchor"[^>]*>([^<]*)<', out[start:])
            assert title and title.group(1) not in (item.id, item.label), item.id


def test_an_as_printed_claim_without_a_title_is_caught():
    x = symbols("x", real=True)
    ch = Chapter("t")
    ch.claim("good", eq(x + x, 2 * x), name="good")
    ch.claim("bad", eq(x, 2 * x), name="bad", as_printed=True, corrects="good")
    with pytest.raises(
        RenderError, match=r"bad \(.*test_errata\.py:\d+\) is kept as printed but has no title in words"
    ):
        errata_html(Library([ch]), "```errata\nt | A chapter\n```\n")


def test_the_editorial_slips_have_a_section_of_their_own_and_quote_russian():
    rows = load_editorial(EDITORIAL)
    assert len(rows) >= 20
    latin = [row["at"] for row in rows if not re.search("[А-Яа-яЁё]", row["printed"])]
    assert all(at.startswith("References") for at in latin), f"quoted as printed, in Russian: {latin}"
    out = errata_html(LIBRARY, ERRATA_PAGE)
    section = out[out.index('id="errata-section-editorial"') :]
    assert section.count("<tr>") == len(rows) + 1  # the head and one row a slip
    for row in rows:
        assert html.escape(row["printed"]) in section, row["at"]
        lines = row["line"] if isinstance(row["line"], list) else [row["line"]]
        assert f"line{'s' if len(lines) > 1 else ''} {', '.join(map(str, lines))}</div>" in section, row["at"]
    for id in ("dep-a4-rows-only", "dep-barrel-wording"):  # the wording slips are entries of this section
        assert f'id="{entry_anchor(id)}"' in section


def test_an_editorial_row_without_its_right_form_is_caught(tmp_path):
    table = tmp_path / "slips.yaml"
    table.write_text('- at: "Abstract"\n  line: 8\n  printed: "В данной работе."\n', encoding="utf-8")
    with pytest.raises(ValueError, match=r"slips\.yaml: row 1 \(Abstract\): no 'correct'"):
        load_editorial(table)
    with pytest.raises(RenderError, match="cannot read the table of editorial slips"):
        sections = "".join(f"{key} | {key}\n" for key in sorted({section_of(x) for x in errata_items(LIBRARY)}))
        errata_html(LIBRARY, f"```errata\n{sections}editorial | Slips | {table}\n```\n")


def test_the_editorial_quotes_stand_on_the_lines_they_name():
    """With ``LITPROOF_PAPER`` naming the paper's plain text, every quoted piece is on its line."""
    paper = os.environ.get("LITPROOF_PAPER")
    if not paper:
        pytest.skip("set LITPROOF_PAPER to the paper's plain text to check the quotes against it")
    assert editorial_misquotes(load_editorial(EDITORIAL), Path(paper).read_text(encoding="utf-8")) == []


def test_a_quote_on_the_wrong_line_is_caught():
    paper = "Аннотация\nВ данной работе.\n### Заклучение\nДанная работа *является*\n"
    rows = [
        {"at": "Abstract", "line": 2, "printed": "В данной работе."},
        {"at": "Conclusion", "line": [3, 4], "printed": "Заклучение … Данная работа является"},
        {"at": "Moved", "line": 1, "printed": "В данной работе."},
        {"at": "Retyped", "line": 3, "printed": "Заключение"},
    ]
    assert editorial_misquotes(rows, paper) == [
        "row 3 (Moved): 'В данной работе.' is not on line 1 of the paper",
        "row 4 (Retyped): 'Заключение' is not on line 3 of the paper",
    ]


def test_an_editorial_row_without_its_line_is_caught(tmp_path):
    table = tmp_path / "slips.yaml"
    table.write_text('- at: "Abstract"\n  line: [0]\n  printed: "В данной работе."\n  correct: "x"\n', encoding="utf-8")
    with pytest.raises(ValueError, match=r"row 1 \(Abstract\): 'line' is a line number or a list of them"):
        load_editorial(table)


def shown_beside_proved(library: Library) -> list[str]:
    """Check every statement the errata chapter prints beside a correction's PROVED mark; return the failures.

    A claim shown as a correction is its own checked statement. A derivation is shown by the lines
    of ``shown_lines``; each line's relation (with the derivation's hypotheses, and its factor nonzero)
    is checked here as a claim of its own, so a chain shown as ``first = last`` when a step multiplied
    by a factor (not what was checked, and false in general) fails, with its counterexample.
    """
    from dataclasses import replace as dc_replace

    from litproof.checker import check_claim

    failures = []
    for item in errata_items(library):
        if isinstance(item, Departure) or not isinstance(library[item.corrects], Derivation):
            continue
        fixed = library[item.corrects]
        for n, (relation, extra) in enumerate(shown_relations(fixed), start=1):
            claim = Claim(
                id=f"{fixed.id}/shown-{n}",
                name=f"{fixed.name}_shown_{n}",
                chapter=fixed.chapter,
                source=fixed.source,
                statement=relation,
                hypotheses=fixed.hypotheses + extra,
                where=fixed.where,
                ranges=fixed.ranges,
            )
            result = check_claim(library, dc_replace(claim, cites=None), seed=0)
            if result.verdict is not Verdict.PROVED:
                failures.append(
                    f"{item.id}: line {n} shown for {fixed.id} ({fixed.source.relative}:{fixed.source.line}) "
                    f"beside PROVED is {result.verdict.value}: {result.message} {result.counterexample or ''}"
                )
    return failures


def test_every_formula_shown_beside_a_proved_correction_is_checked():
    assert shown_beside_proved(LIBRARY) == []
    out = errata_html(LIBRARY, ERRATA_PAGE)
    for item in errata_items(LIBRARY):
        if not isinstance(item, Departure):
            start = out.index('class="lp-errata-corrected"', out.index(f'id="{entry_anchor(item.id)}"'))
            assert _statement(LIBRARY[item.corrects]) in out[start : out.find("</div>", start + 30) + 6], item.id


def test_a_first_equals_last_shown_for_a_chain_with_a_factor_is_caught(monkeypatch):
    import litproof.errata as errata

    def first_last(item):  # the old display: a chain collapsed to its first and last expressions
        return [(item.start, "=", item.steps[-1].expr, None)]

    monkeypatch.setattr(errata, "shown_lines", first_last)
    failures = shown_beside_proved(LIBRARY)
    assert any(f.startswith("first-method-det-as-printed: line 1 shown for first-method") for f in failures), failures
    assert all("REFUTED" in f for f in failures if "first-method" in f), failures
