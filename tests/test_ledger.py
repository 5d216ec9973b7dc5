"""The claims ledger and the Used by line: pure functions over a small library and its report."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from sympy import symbols

from litproof import Chapter, Library, Step, eq, scalar
from litproof.ledger import LEDGER_KEYS, Ledger, category, docstring_glosses, ledger_markdown, meanings, used_by
from litproof.render import PageContext, render_page
from litproof.verify import Verifier, write_report
from litproof.words import load_strings

ROOT = Path(__file__).resolve().parents[1]
STRINGS = load_strings(ROOT / "docs" / "strings" / "en.yml")
x, y = symbols("x y", real=True)


@pytest.fixture(scope="module")
def book(tmp_path_factory):
    """A small library, its verdicts and its report, made once for the module (the tests only read them)."""
    tmp_path = tmp_path_factory.mktemp("book")
    ch = Chapter("t")
    ch.variable("var-x", x, name="the_x")
    a = ch.define("def-a", scalar("ra", "a"), x + y, name="a_def", label="(1)")
    ch.claim("good", eq(a, y + x), name="a_comm", label="(2)")
    ch.claim("printed", eq(a, 2 * x), name="a_wrong", as_printed=True, corrects="good", label="(3)")
    ch.claim("witness", eq(a, 2 * x), name="a_not_double", expect="REFUTED")
    ch.derivation("chain", a, [Step(x + y, by=("def-a",)), Step(y + x, rule="add in the other order")], name="a_chain")
    lib = Library([ch])
    results = Verifier(lib, cache_dir=tmp_path / "cache").run()
    shown = {
        i: "t.md" for i in ("var-x", "def-a", "good", "printed", "witness", "chain", "chain/step-1", "chain/step-2")
    }
    report = write_report(lib, results, tmp_path / "report.json", 0.1, shown=shown)
    return lib, results, report


def _ledger(report, meaning=None):
    href = lambda id: f"../t/#{id}"  # noqa: E731
    return Ledger(
        STRINGS,
        href,
        page_title={"t.md": "The chapter"},
        page_href={"t.md": "../t/"},
        meaning=meaning or {},
        links={"pdf": "notes.pdf"},
    )


def test_every_ledger_string_is_in_the_english_file():
    assert set(LEDGER_KEYS) <= set(STRINGS)


def test_ledger_lists_every_item_of_the_report_with_its_colour(book):
    _, _, report = book
    page = ledger_markdown(report, _ledger(report))
    rows = re.findall(r'<tr id="ledger-([^"]+)" data-chapter="[^"]*" data-category="([a-z]+)"', page)
    assert [r[0] for r in rows] == [e["id"].replace("/", "-") for e in report["items"]]
    colours = dict(rows)
    assert colours["good"] == "proved" and colours["printed"] == "printed" and colours["witness"] == "witness"
    assert colours["def-a"] == colours["var-x"] == "definition" and colours["chain-step-2"] == "proved"
    assert page.startswith("---\nhide:") and "lp-ledger-filter" in page


def test_ledger_links_each_item_and_says_what_uses_it(book):
    _, _, report = book
    page = ledger_markdown(report, _ledger(report))
    row = re.search(r'<tr id="ledger-def-a".*?</tr>', page).group(0)
    assert 'href="../t/#def-a"' in row and "(1)" in row
    for user in ("good", "printed", "witness", "chain"):
        assert f'href="../t/#{user}">{user}</a>' in row.split('data-label="Used by"')[1]


def test_used_by_folds_steps_into_their_derivation_and_notices_a_lost_dependency(book):
    _, _, report = book
    users = used_by(report["items"])
    assert "chain" in users["def-a"] and "chain/step-1" not in users["def-a"]
    # a planted fault: the report forgets that `good` uses def-a; the reverse list must change with it
    broken = json.loads(json.dumps(report))
    next(e for e in broken["items"] if e["id"] == "good")["depends_on"] = []
    assert "good" not in used_by(broken["items"])["def-a"]


def test_category_refuses_a_verdict_that_is_not_as_expected():
    entry = {"kind": "claim", "verdict": "REFUTED", "expected": "PROVED", "as_printed": False}
    assert category(entry) == "other"
    assert category({**entry, "expected": "REFUTED"}) == "witness"
    assert category({**entry, "expected": "REFUTED", "as_printed": True}) == "printed"


def test_a_departure_has_its_own_colour_and_its_chapter(tmp_path):
    """A departure is recorded (DEFINED, as expected): not 'not as expected', and it names its chapter's page."""
    ch = Chapter("t")
    a = ch.define("def-a", scalar("ra", "a"), x + y, name="a_def")
    ch.claim("good", eq(a, y + x), name="a_comm")
    ch.departure("dep-t", title="A slip", printed="the word ray", used="line", why="because", uses=("good",))
    lib = Library([ch])
    report = write_report(
        lib, Verifier(lib, cache_dir=tmp_path).run(), tmp_path / "r.json", 0.1, shown={"good": "t.md"}
    )
    entry = next(e for e in report["items"] if e["id"] == "dep-t")
    assert category(entry) == "departure"
    page = ledger_markdown(report, _ledger(report))
    row = re.search(r'<tr id="ledger-dep-t" data-chapter="([^"]*)" data-category="([a-z]+)".*?</tr>', page)
    assert row.group(1) == "t.md" and row.group(2) == "departure"
    assert f'lp-cat-departure">{STRINGS["cat_departure"]}<' in row.group(0)
    assert 'href="../t/">The chapter</a>' in row.group(0).split('data-label="' + STRINGS["shown_on"] + '"')[1]
    assert STRINGS["cat_other"] not in row.group(0)
    # a departure that somehow failed its expectation is still 'not as expected'
    assert category({**entry, "verdict": "ERROR"}) == "other"
    css = (ROOT / "src" / "litproof" / "assets" / "litproof.css").read_text(encoding="utf-8")
    assert css.count(".lp-cat-departure") == 2  # light and dark


def test_claim_block_prints_used_by_links_only_to_shown_items(book):
    lib, results, report = book
    ctx = PageContext(
        lib, results, STRINGS, "t.md", anchors={"good": "", "chain": "", "def-a": ""}, used_by=used_by(report["items"])
    )
    out, _ = render_page("```claim\ndef-a\n```\n", ctx)
    line = re.search(r'<p class="lp-used-by">(.*?)</p>', out).group(1)
    assert line.startswith(STRINGS["used_by"])
    assert '<a href="#good">(2)</a>' in line and '<a href="#chain">chain</a>' in line
    assert "witness" not in line  # not shown on any page: no dead link
    out, _ = render_page("```claim\ngood\n```\n", ctx)
    assert "lp-used-by" not in out  # nothing uses it: no line


def test_meanings_come_from_the_page_then_the_module_then_the_rule(book):
    lib, _, _ = book
    found = meanings(lib, {"t.md": "```vocabulary\nvar-x | the unknown, $x$\n```\n"})
    assert found["var-x"] == "the unknown, $x$"
    assert found["chain/step-2"] == "add in the other order"
    doc = '"""T.\n\nMain statements\n---------------\n* good, printed   a + b, both ways\n* lc-*   rank by rank\n"""\n'
    assert docstring_glosses(doc, ["good", "printed", "lc-k1", "var-x"]) == {
        "good": "a + b, both ways",
        "printed": "a + b, both ways",
        "lc-k1": "rank by rank",
    }


def test_report_schema_describes_every_key_the_report_writes(book):
    _, _, report = book
    schema = json.loads((ROOT / "src" / "litproof" / "report.schema.json").read_text())
    assert set(schema["required"]) <= set(report)
    item = schema["properties"]["items"]["items"]
    types = {
        "string": str,
        "number": (int, float),
        "integer": int,
        "boolean": bool,
        "object": dict,
        "array": list,
        "null": type(None),
    }
    for entry in report["items"]:
        assert set(item["required"]) <= set(entry), entry["id"]
        for key, value in entry.items():
            assert key in item["properties"], f"the schema does not describe {key!r}"
            spec = item["properties"][key]
            if "enum" in spec:
                assert value in spec["enum"], (entry["id"], key, value)
            else:
                allowed = spec["type"] if isinstance(spec["type"], list) else [spec["type"]]
                assert isinstance(
                    value, tuple(t for a in allowed for t in (types[a] if isinstance(types[a], tuple) else (types[a],)))
                ), (entry["id"], key, value)


def test_the_ledger_reads_blocks_with_the_renderers_reader_at_any_depth():
    # one reader of claim blocks (render.scan_fences): a block inside an admonition, or fenced with tildes, gives
    # its meanings to the ledger as it gives its items to the page; a timing block's words are no meanings
    from litproof.ledger import _block_meanings

    pages = {
        "a.md": "!!! note\n\n    ```vocabulary\n    var-x | the first meaning\n    ```\n",
        "b.md": "~~~table\neq-{1..2} | a family\n~~~\n\n```timing\neq-3 | not a meaning\n```\n",
    }
    out: dict[str, str] = {}
    _block_meanings(pages, out)
    assert out == {"var-x": "the first meaning", "eq-1": "a family", "eq-2": "a family"}


def test_used_by_names_each_user_once_and_a_printed_statement_as_an_aside(tmp_path):
    from litproof.verify import Verifier

    ch = Chapter("u")
    a = ch.define("def-a", scalar("ra", "a"), x + y, name="a_def", label="(1)")
    ch.claim("good", eq(a, y + x), name="a_comm", label="(2)")
    ch.claim("printed", eq(a, 2 * x), name="a_wrong", as_printed=True, corrects="good", label="(2), as printed")
    lib = Library([ch])
    results = Verifier(lib, cache_dir=tmp_path).run()
    users = {"def-a": ["good", "printed"]}
    ctx = PageContext(
        lib, results, STRINGS, "u.md", anchors=dict.fromkeys(users["def-a"] + ["def-a"], ""), used_by=users
    )
    out, _ = render_page("```claim\ndef-a\n```\n", ctx)
    line = re.search(r'<p class="lp-used-by">(.*?)</p>', out).group(1)
    # one entry, "(2) (as printed)", where the old line read "(2), (2), as printed"
    assert line == f'{STRINGS["used_by"]} <a href="#good">(2)</a> (<a href="#printed">as printed</a>)', line
    # shown without the statement it corrects, a printed statement keeps its number, with no comma after it
    alone = PageContext(lib, results, STRINGS, "u.md", anchors={"printed": "", "def-a": ""}, used_by=users)
    out, _ = render_page("```claim\ndef-a\n```\n", alone)
    assert f'{STRINGS["used_by"]} <a href="#printed">(2) as printed</a></p>' in out
