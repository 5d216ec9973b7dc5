"""Rendering claim blocks: pure functions, no site build."""

from __future__ import annotations

import copy

import markdown
import pytest
from sympy import symbols

from litproof import Chapter, Dot, Library, Step, eq, ne, scalar
from litproof.render import STRING_KEYS, PageContext, RenderError, render_page, scan_blocks
from litproof.verify import Verifier
from litproof.words import load_strings

x, y = symbols("x y", real=True)
STRINGS = load_strings("docs/strings/en.yml")


@pytest.fixture(scope="module")
def checked(tmp_path_factory):
    """The small library and its verdicts, checked once for the module."""
    ch = Chapter("t")
    ch.variable("var-x", x, name="the_x")
    a = ch.define("def-a", scalar("ra", "a"), x + y, name="a_def", label="(1)")
    ch.claim("good", eq(a, y + x), name="a_comm", label="(2)")
    ch.claim("printed", eq(a, 2 * x), name="a_wrong", as_printed=True, corrects="good", label="(3)")
    ch.claim("bad", eq(a, 2 * x), name="a_wrong_not_printed")
    ch.derivation("chain", a, [Step(x + y, by=("def-a",)), Step(y + x, rule="commute")], name="a_chain")
    lib = Library([ch])
    return lib, Verifier(lib, cache_dir=tmp_path_factory.mktemp("proofs")).run()


@pytest.fixture
def ctx(checked):
    """A page of the small library, with its own copy of each verdict (a test may change one)."""
    lib, results = checked
    results = {id: copy.copy(result) for id, result in results.items()}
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


def test_a_block_opens_with_its_statement_and_its_verdict_is_a_quiet_mark_that_links_to_it(ctx):
    import re

    out, _ = render_page("```claim\ngood\n```\n\n```claim\nprinted\n```\n\n```claim\ndef-a\n```\n", ctx)
    for id, kind, word in (
        ("good", "proved", "PROVED"),
        ("printed", "refuted", "REFUTED · as printed"),
        ("def-a", "definition", "DEFINITION"),
    ):
        block = re.search(
            rf'<div class="lp-item [^"]*" id="{id}" markdown="0">(.*?)</div>(?=<div class="lp-item|</div>)',
            out,
            re.DOTALL,
        )
        assert block is not None, id
        inner = block.group(1)
        # the statement first, then the mark: a permalink whose title names the id and the code name, and
        # whose only text is the verdict's word (hidden from sight by the style sheet, read by a screen reader)
        assert inner.startswith('<div class="arithmatex"'), inner[:80]
        mark = re.search(r'<a class="lp-verdict lp-verdict-(\w+)" href="#([^"]+)" title="([^"]+)">(.*?)</a>', inner)
        assert mark is not None and mark.group(1) == kind and mark.group(2) == id, inner[:300]
        assert mark.group(3).startswith(f"{id} · ")
        assert re.sub(r"<[^>]+>", "", mark.group(4)) == word
        assert "lp-head" not in inner and '<code class="lp-name">' not in inner.split("<details")[0]
    # the drawer's first line names the block by its id, as a permalink
    drawer = f'<summary>{STRINGS["proof"]}</summary><p class="lp-ident"><a class="lp-anchor" href="#good">good</a></p>'
    assert drawer in out


def test_refuted_as_printed_shows_counterexample_and_correction(ctx):
    out, _ = render_page("```claim\nprinted\n```\n", ctx)
    assert "lp-badge-refuted" in out and "lp-refutation" in out and 'class="lp-point"' in out
    assert 'href="#good"' in out
    assert "Matrix(" not in out and "<table" not in out  # the point is maths, not a table of strings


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
    assert out.count('class="lp-rhs" id="chain-step-') == 2 and "commute" in out and 'href="../other/#def-a"' in out


def test_a_derivation_is_one_aligned_display_with_a_mark_per_step_and_one_badge(ctx):
    out, _ = render_page("```claim\nchain\n```\n", ctx)
    assert out.count("lp-badge ") == 1  # one badge for the block
    assert out.count('class="lp-mark lp-mark-proved"') == 2
    assert 'title="step 1: PROVED"' in out and 'href="#chain-step-2"' in out  # verdict in the title, a link to the step
    assert "\\[a\\]" in out  # the start expression, printed first, at display size
    assert out.count("\\[{} = ") == 2  # one "= ..." per line, each a display
    assert "\\displaystyle" not in out and "\\times\\," not in out


def test_a_chain_that_multiplies_shows_what_it_multiplies(tmp_path):
    # symbols of its own, so that the test reads apart from the content (notation is keyed by the leaf itself)
    mx, my = scalar("mx", "x"), scalar("my", "y")
    ch = Chapter("m")
    a = ch.define("def-w", scalar("mw", "w"), mx / my, name="w_def", hypotheses=[])
    ch.derivation(
        "times",
        a,
        [Step(mx, factor=my, by=("def-w",), rule="clear the denominator")],
        name="w_times_y",
        hypotheses=[ne(my)],
    )
    lib = Library([ch])
    ctx = PageContext(lib, Verifier(lib, cache_dir=tmp_path).run(), STRINGS, "page.md")
    out, _ = render_page("```claim\ntimes\n```\n", ctx)
    assert "\\[y w\\]" in out or "\\[w y\\]" in out, out  # the factor times the start: the start is shown


def test_the_proof_drawer_says_what_was_done_and_how_to_rerun(ctx):
    out, _ = render_page("```claim\ngood\n```\n", ctx)
    drawer = out[out.index("<details") :]
    assert "random rational points" in drawer or "computed both sides" in drawer
    assert "1 random rational points" not in drawer
    assert STRINGS["no_hypotheses"] in drawer
    assert ".venv/bin/python -m litproof verify --only good" in drawer
    assert "tests/test_render.py:" in drawer  # the source line


def test_the_drawer_names_the_method_when_the_checker_gives_one(ctx):
    ctx.results["good"].method = "walked"
    ctx.results["good"].walked = 27
    out, _ = render_page("```claim\ngood\n```\n", ctx)
    assert "walking all 27 index values" in out
    ctx.results["good"].method = "telepathy"
    with pytest.raises(RenderError, match="method_telepathy"):
        render_page("```claim\ngood\n```\n", ctx)


def test_definitions_have_no_proof_drawer(ctx):
    out, _ = render_page("```claim\ndef-a\n```\n", ctx)
    assert "lp-badge-defined" in out and "<details" not in out


def test_vocabulary_block(ctx):
    out, _ = render_page("```vocabulary\nvar-x | the first unknown\n```\n", ctx)
    assert "the first unknown" in out and "the_x" in out


def test_scan_blocks_reports_lines():
    text = "intro\n\n```claim\na\nb\n```\n\n```figure\nf | caption\n```\n"
    assert scan_blocks(text) == [("claim", "a", 4), ("claim", "b", 5), ("figure", "f", 9)]


@pytest.fixture
def family(tmp_path):
    from sympy import LeviCivita, Symbol

    ch = Chapter("f")
    n = Symbol("n", integer=True, positive=True)
    for k in (1, 2, 3):
        ix = symbols(f"i_1:{k + 1}", integer=True)
        ch.claim(f"unit-k{k}", eq(LeviCivita(*range(1, k + 1), evaluate=False), 1), name=f"unit_{k}", ranges=[])
        ch.claim(
            f"sign-k{k}",
            eq(LeviCivita(*ix, evaluate=False), 1),
            name=f"sign_{k}",
            permutations=ix,
            expect="REFUTED" if k > 1 else None,
        )
    ch.claim("fewer", eq(n, n), name="n_eq_n", ranges=[(n, 1, 7)])
    lib = Library([ch])
    results = Verifier(lib, cache_dir=tmp_path).run()
    return PageContext(lib, results, STRINGS, "page.md")


def test_brace_ranges_expand_in_every_block():
    assert scan_blocks("```table\nunit-k{1..3}\n```\n") == [("table", f"unit-k{k}", 2) for k in (1, 2, 3)]
    assert scan_blocks("```timing\nunit-k{1..3} | rows\n```\n") == []  # it links to rows shown elsewhere


def test_table_block_has_one_row_per_rank_with_verdict_time_and_counterexample(family):
    out, shown = render_page("```table\nsign-k{1..3}\nfewer\n```\n", family)
    assert shown == ["sign-k1", "sign-k2", "sign-k3", "fewer"]
    assert out.count('<tr id="sign-k') == 3
    assert "for every permutation" in out and "lp-badge-refuted" in out and "lp-badge-proved" in out
    assert STRINGS["at"] in out  # the refuted rows give their counterexample
    assert "= 1, \\dots, 7" in out


def test_timing_block_gives_seconds_per_rank(family):
    out, _ = render_page("```timing\nunit-k{1..3} | unit\nsign-k{1..3} | sign\n```\n", family)
    assert out.count("<tr>") == 3 and 'href="#sign-k2"' in out
    with pytest.raises(RenderError, match="needs a"):
        render_page("```timing\nunit-k1 | no range\n```\n", family)


def test_a_table_refuses_a_row_with_the_wrong_verdict(tmp_path):
    ch = Chapter("f")
    ch.claim("wrong", eq(x, x + 1), name="wrong")
    lib = Library([ch])
    ctx = PageContext(lib, Verifier(lib, cache_dir=tmp_path).run(), STRINGS, "page.md")
    with pytest.raises(RenderError, match=r"page\.md:2: wrong is REFUTED"):
        render_page("```table\nwrong\n```\n", ctx)


def test_values_print_as_maths_never_as_python():
    from litproof.render import _group_entries, _value_tex

    assert _value_tex("Matrix([[2], [-3], [-1]])") == r"\left(\begin{matrix}2\\-3\\-1\end{matrix}\right)"
    assert _value_tex("Dims(3, 4)") == r"\mathbb{R}^{3 \times 4}"
    assert _value_tex("-9/10") == r"- \frac{9}{10}"
    from litproof.algebra import free_components, vector

    v = vector("cex_v", r"\mathbf{v}")
    ch = Chapter("cex")
    ch.claim("cex-v", eq(Dot(v, v), Dot(v, v)), name="v_dot_v_eq_itself")
    names = [str(e) for e in free_components(v)]  # a counterexample read back from the cache has only names
    assert _group_entries(Library([ch]), {names[0]: "1", names[1]: "2", names[2]: "3"}) == [
        (r"\mathbf{v}", r"\left(\begin{matrix}1\\2\\3\end{matrix}\right)")
    ]


def test_a_reason_prints_its_symbols_as_maths_and_states_no_relation(tmp_path):
    ch = Chapter("r")
    a = ch.define("def-a", scalar("ra", "a"), x + y, name="a_def")
    ch.derivation("chain", a, [Step(x + y, by=("def-a",)), Step(y + x, rule="swap $x$ and $y$")], name="a_chain")
    ch.derivation("bad-chain", a, [Step(x + y, by=("def-a",)), Step(y + x, rule="3 - 1 = 2")], name="a_bad_chain")
    lib = Library([ch])
    ctx = PageContext(lib, Verifier(lib, cache_dir=tmp_path).run(), STRINGS, "page.md")
    out, _ = render_page("```claim\nchain\n```\n", ctx)
    why = out.split('<div class="lp-why">')[2]
    assert why.startswith('swap <span class="arithmatex">\\(x\\)</span> and <span class="arithmatex">\\(y\\)</span>')
    with pytest.raises(RenderError, match=r"reason of step 2 of bad-chain \(tests/test_render.py:\d+\).*'='"):
        render_page("```claim\nbad-chain\n```\n", ctx)


# -- issue 19, hole 56: every badge and mark a page renders says its item's verdict -----------------------


def test_soundness_every_badge_and_mark_says_its_verdict(tmp_path):
    """Proved, refuted as printed, refuted on purpose (a witness), unknown, a definition and a derivation's
    steps: each block's badge class and word, and each step's mark, are compared with the run's verdicts."""
    from litproof.render import anchor
    from litproof.sitecheck import html_problems

    ch = Chapter("t")
    a = ch.define("def-a", scalar("wa", "a"), x + y, name="a_def")
    ch.claim("good", eq(a, y + x), name="a_comm")
    ch.claim("printed", eq(a, 2 * x), name="a_wrong", as_printed=True, corrects="good")
    ch.claim("witness", eq(a, 3 * x), name="a_witness", expect="REFUTED")
    ch.claim("open", eq(a / (x - x + y), (x + y) / y), name="a_open", expect="UNKNOWN")
    ch.derivation("chain", a, [Step(x + y, by=("def-a",)), Step(y + x, rule="commute")], name="a_chain")
    steps = [Step(x + y, by=("def-a",)), Step(2 * x + y, rule="a slip")]
    ch.derivation("slip", a, steps, name="a_slip", as_printed=True, corrects="chain")
    lib = Library([ch])
    results = Verifier(lib, cache_dir=tmp_path).run()
    ids = ["def-a", "good", "printed", "witness", "open", "chain", "slip"]
    assert {results[i].verdict.value for i in ids} == {"DEFINED", "PROVED", "REFUTED", "UNKNOWN"}
    page = "# T\n\n" + "".join(f"```claim\n{i}\n```\n\n" for i in ids)
    html, _ = render_page(page, PageContext(lib, results, STRINGS, "page.md"))
    verdicts = {anchor(i): r.verdict for i, r in results.items()}
    entries = {anchor(i): {"id": i, "as_printed": lib[i.split("/")[0]].as_printed} for i in results}
    assert html.count("lp-badge lp-badge-") == len(ids) and html.count("lp-mark lp-mark-") == 4
    problems = html_problems(html, "page.md", verdicts, entries)
    assert not problems, "\n".join(problems)
