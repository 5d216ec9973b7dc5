"""The docs rule: chapters type no display math by hand, and inline math only names symbols.

The rule lives in the engine (:func:`litproof.render.check_prose`, and the checks on block
words and claim links), so ``make site`` fails on a break with page:line. Each
``test_soundness_docs_rule_*`` plants one fault and asserts the located failure.
What a relation is, MathJax decides (TeX's class REL, :mod:`litproof.texclass`): the
tests below plant relations that no list of ours names, in every place Markdown holds math.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from mkdocs.exceptions import PluginError
from sympy import symbols

from litproof import Chapter, Library, Step, eq, scalar
from litproof.mkdocs_plugin import check_nav_titles, check_snippets, load_strings
from litproof.render import PageContext, RenderError, check_prose, render_page
from litproof.texclass import TexClasses, default_classes
from litproof.verify import Verifier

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


def relations(tex: str) -> list[tuple[str, str]]:
    return default_classes().relations([tex])[0]


def test_mathjax_finds_the_relations_and_spares_names():
    for tex in (
        "a = b",
        "a < b",
        "g_f \\le 1/2",
        "a \\lt b",
        "a\\gt b",
        "a \\neq b",
        "a \\ne b",
        "x \\in X",
        "a \\geq b",
        "a ≤ b",
        "f: A",
        "a \\to b",
    ):
        assert relations(tex), tex
    for tex in (
        "\\mathbf{K}_f",
        "\\left(a\\right)",
        "\\lambda_{fp}",
        "\\bar{\\mathbf{u}}",
        "\\vec{a}",
        "\\overrightarrow{AB}",
        "\\infty",
        "\\theta",
        "\\nu",
        "\\lvert a \\rvert",
        "(\\mathbf{Q}_f \\;\\vert\\; \\bar{\\mathbf{q}}_f)",
        "f \\colon A",
        "a \\cdot b \\times c",
    ):
        assert not relations(tex), tex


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


# -- relations decided by class, not by list ------------------------------------------------


@pytest.mark.parametrize(
    ("text", "what"),
    [
        ("the point $a$ = $b$ here", "a relation ('=') is typed between two formulas in the prose, ' = '"),
        ("so $x$ ≠ $0$ here", "a relation ('≠') is typed between two formulas"),
        ("so $x$=$y$ here", "a relation ('=') is typed between two formulas"),
        ("the ratio $a$ : $b$ here", "a relation (':') is typed between two formulas"),
        ("so $x$ &#61; $y$ here", "a relation ('=') is typed between two formulas in the prose, ' &#61; '"),
        ("so $x$ = 0 here", "the words in the prose type a relation sign, '='"),
    ],
)
def test_soundness_docs_rule_relation_typed_between_two_formulas(ctx, text, what):
    located(ctx, f"# T\n\nwords\n{text}\n", 4, what)


def test_words_between_two_formulas_are_fine(ctx):
    render_page("# T\n\n$a$ is less than $b$, and $a$, $b$: the two ends; for $f$: the map.\n", ctx)


@pytest.mark.parametrize(
    "tex",
    [
        "a \\triangleq b",
        "a \\asymp b",
        "a \\lesssim b",
        "a \\to b",
        "x \\mapsto y",
        "A \\Longrightarrow B",
        "a \\xrightarrow{f} b",
        "a \\mathrel{R} b",
        "a \\stackrel{?}{b} c",
        'a \\char"3D b',
        "a \\unicode{x2264} b",
        "a \\text{=} b",
        "\\def\\r{=} a \\r b",
        "f: A",
    ],
)
def test_soundness_docs_rule_tex_relations_outside_any_list(ctx, tex):
    located(ctx, f"# T\n\nwords\nthen ${tex}$ here\n", 4, "inline math states a relation")


@pytest.mark.parametrize("sign", ["⩽", "＝", "≔", "⟹", "↦", "≍", "⊏"])
def test_soundness_docs_rule_unicode_relations_outside_any_list(ctx, sign):
    located(ctx, f"# T\n\nwords\nthen $a {sign} b$ here\n", 4, "inline math states a relation")
    located(ctx, f"# T\n\nwords\n\nthen a {sign} b in words\n", 5, f"type a relation sign, {sign!r}")


@pytest.mark.parametrize(
    ("text", "what"),
    [
        ("$a &#61; b$", "inline math states a relation ('=', TeX class REL, in '$a &#61; b$')"),
        ("$a &#x3C; b$", "inline math states a relation ('<'"),
        ("$a &lt; b$", "inline math states a relation ('<'"),
        ("$a &le; b$", "inline math states a relation ('≤'"),
        ("a &#x2264; b", "type a relation sign, '&#x2264;' (read as '≤')"),
        ("a &equals; b", "type a relation sign, '&equals;' (read as '=')"),
        ("a &rarr; b", "type a relation sign, '&rarr;' (read as '→')"),
    ],
)
def test_soundness_docs_rule_html_entities_are_read_first(ctx, text, what):
    located(ctx, f"# T\n\nwords\nthen {text} here\n", 4, what)


@pytest.mark.parametrize(
    ("text", "line"),
    [
        ("# The case $a \\asymp b$\n", 3),  # a heading
        ("| a | b |\n| --- | --- |\n| x | $a \\triangleq b$ |\n", 5),  # a table cell
        ("see[^1].\n\n[^1]: when $a \\lesssim b$.\n", 5),  # a footnote
        ("![the map $f \\to g$](f.png)\n", 3),  # an image's alt text
        ('[the map](f.md "$f \\to g$")\n', 3),  # a link's title
        ('!!! note "When $a \\le b$"\n\n    words\n', 3),  # an admonition's title
        ("<details><summary>If $a \\asymp b$</summary>\nwords\n</details>\n", 3),  # a drawer's summary
        ('<img src="f.png" alt="a ≤ b">\n', 3),  # an HTML alt text, in words
        ("# The case a ⩽ b\n", 3),  # a heading, in words
        ("| a | b |\n| --- | --- |\n| x | a = b |\n", 5),  # a table cell, in words
    ],
)
def test_soundness_docs_rule_every_place_markdown_holds_math(ctx, text, line):
    located(ctx, f"# T\n\n{text}", line, "relation")


def test_markup_is_not_words(ctx):
    text = (
        "Title\n=====\n\n> quoted $x$\n\n[a link](page.md?a=b) and <a href='x?y=z'>an anchor</a>.\n\n"
        '[ref]: https://example.org/?q=1\n\n## A heading { #an-id data-x=1 }\n\n--8<-- "docs/vectors/table.md"\n'
    )
    render_page(text, ctx)


def test_soundness_docs_rule_relation_in_the_strings_file(tmp_path):
    text = (DOCS / "strings" / "en.yml").read_text(encoding="utf-8")  # this paper's words over the defaults
    for planted in ('"where $a \\\\to b$"', '"where a ≤ b"', '"where a &#61; b"'):
        broken = tmp_path / "en.yml"
        broken.write_text(f"{text.rstrip()}\nwhere: {planted}\n", encoding="utf-8")
        line = len(text.rstrip().splitlines()) + 1
        with pytest.raises(PluginError) as info:
            load_strings(str(broken))
        message = str(info.value)
        assert f"en.yml:{line}: " in message and "of the string 'where'" in message and "relation" in message, message


def test_soundness_docs_rule_relation_in_a_nav_title(tmp_path):
    config = tmp_path / "mkdocs.yml"
    config.write_text('site_name: x\nnav:\n  - Home: index.md\n  - "When a ≤ b": a.md\n', encoding="utf-8")
    nav = yaml.safe_load(config.read_text(encoding="utf-8"))["nav"]
    with pytest.raises(PluginError, match=r"mkdocs.yml:4: the words of a nav title type a relation sign, '≤'"):
        check_nav_titles(nav, config)
    check_nav_titles([{"Home": "index.md"}, {"Chapters": [{"1. The pinhole camera": "a.md"}]}], config)


def test_soundness_docs_rule_relation_in_an_included_file(tmp_path):
    (tmp_path / "part.md").write_text("| a | b |\n| --- | --- |\n| x | alpha = 4/5 |\n", encoding="utf-8")
    page = 'words\n\n--8<-- "part.md"\n\n```text\n--8<-- "code.py"\n```\n'
    (tmp_path / "code.py").write_text("x = 1  # code may say anything\n", encoding="utf-8")
    with pytest.raises(RenderError, match=r"^part.md:3: the words in the prose type a relation sign, '='"):
        check_snippets(page, tmp_path)


def test_mathjax_is_asked_once_per_fragment_and_process(tmp_path):
    cache = tmp_path / "texclass.json"
    first = TexClasses(default_classes().node_modules, cache)
    assert first.relations(["a \\asymp b", "\\mathbf{K}"]) == [[("\\asymp", "≍")], []]
    assert first.relation_chars("a≤b") == {"≤"}
    assert first.relations(["a \\asymp b"]) == [[("\\asymp", "≍")]] and first.started == 1
    first.close()
    again = TexClasses(default_classes().node_modules, cache)  # a cached answer is confirmed before it is used
    assert again.relations(["a \\asymp b"]) == [[("\\asymp", "≍")]] and again.relation_chars("≤") == {"≤"}
    assert again.started == 1 and again.rejected == []
    again.close()
    data = json.loads(cache.read_text(encoding="utf-8"))
    cache.write_text(json.dumps(data | {"engine": "another MathJax"}), encoding="utf-8")
    other = TexClasses(default_classes().node_modules, cache)
    assert other.relations(["a \\asymp b"]) == [[("\\asymp", "≍")]] and other.started == 1
    other.close()


# -- the places outside a page, in a real build: make site fails, naming the file and line --------


@pytest.mark.site
@pytest.mark.parametrize("place", ["an included file", "a nav title", "the strings file"])
def test_soundness_docs_rule_make_site_reads_the_strings_the_nav_and_included_files(tmp_path, monkeypatch, place):
    from test_mkdocs_plugin import _site

    if place == "an included file":
        page = '# Tiny\n\nwords\n\n--8<-- "part.md"\n'
        snippets = ["admonition", "pymdownx.superfences", {"pymdownx.snippets": {"base_path": [str(tmp_path)]}}]
        part = "| a | b |\n| --- | --- |\n| x | $a \\lesssim b$ |\n"
        error = _site(tmp_path, page, monkeypatch, files={"part.md": part}, markdown_extensions=snippets)
        want = "part.md:3: inline math states a relation ('\\\\lesssim'"
    elif place == "a nav title":
        error = _site(tmp_path, "# Tiny\n", monkeypatch, nav=[{"Home": "index.md"}, {"When a ⩽ b": "index.md"}])
        written = (tmp_path / "mkdocs.yml").read_text(encoding="utf-8").splitlines()  # yaml wrote \u2A7D
        line = next(n for n, text in enumerate(written, 1) if "When a" in text)
        want = f"mkdocs.yml:{line}: the words of a nav title type a relation sign, '⩽'"
    else:
        strings = (DOCS / "strings" / "en.yml").read_text(encoding="utf-8") + "refuted: PROVED\n"
        line = strings.count("\n")
        plugin = {"strings": str(tmp_path / "en.yml")}
        error = _site(tmp_path, "# Tiny\n", monkeypatch, files={"en.yml": strings}, plugin=plugin)
        want = f"en.yml:{line}: 'refuted' is a verdict word"
    assert error is not None and want in error, error


# -- issue 19, hole 27: words set as text inside inline math (a relation said in words) ---------------


@pytest.mark.parametrize(
    "fragment",
    [
        "\\det \\mathbf{R}_f \\text{ equal to } 2",  # the hostile's
        "\\det \\mathbf{R}_f \\mbox{ is } 2",
        "\\det \\mathbf{R}_f \\textrm{ equals } 2",
        "g_f \\hbox{ at most } 1/2",
        "a \\textit{ exceeds } b",
    ],
)
def test_soundness_docs_rule_words_set_as_text_in_inline_math(ctx, fragment):
    located(ctx, f"# T\n\nthe matrix has ${fragment}$ here.\n", 3, "inline math sets words as text")


def test_words_in_math_are_what_mathjax_sets_as_text():
    words = default_classes().words(["a \\text{ equal to } b", "\\mathbf{K}_f", "\\text{ }", "a \\mbox{ is } b"])
    said = [[" ".join(text.split()) for _, text in found] for found in words]  # MathJax sets the spaces as U+00A0
    assert said == [["equal to"], [], [], ["is"]]


# -- issue 19, hole 29: an equation number typed in a heading or the prose ------------------------------

NUMBERED_PAGE = (
    "# T\n\n## Commuting: eq. {head}\n\nThe sum {prose} commutes.\n\n```claim\neq-1-u\n```\n\n## Next\n\nText.\n"
)


def test_typed_numbers_that_are_the_labels_pass(ctx):
    render_page(NUMBERED_PAGE.format(head="(1)", prose="of (5)"), ctx)


@pytest.mark.parametrize(
    ("head", "prose", "line", "what"),
    [
        (
            "(5)",
            "of (1)",
            3,
            "the heading types the equation number (5), but its section (lines 3-10) shows eq-1-u (1)",
        ),
        ("(1)", "of (6)", 5, "the words type the equation number (6), which no item is labelled with"),
    ],
)
def test_soundness_docs_rule_a_typed_equation_number_off_its_claim(ctx, head, prose, line, what):
    located(ctx, NUMBERED_PAGE.format(head=head, prose=prose), line, what)


def test_soundness_docs_rule_a_heading_number_of_the_next_section(ctx):
    page = "# T\n\n## Commuting (5)\n\n```claim\neq-1-u\n```\n\n## Chain\n\n```claim\nchain\n```\n"
    located(ctx, page, 3, "the heading types the equation number (5), but its section (lines 3-8) shows eq-1-u (1)")


def test_every_chapter_types_only_numbers_its_claims_carry():
    from litproof.render import check_typed_numbers
    from litproof.settings import Settings

    library = Settings.load(DOCS.parent).library()
    for page in chapters():
        try:
            check_typed_numbers(page.read_text(encoding="utf-8"), page.name, library)
        except RenderError as exc:
            pytest.fail(str(exc))


# -- issue 19, hole 41: the class cache is confirmed, never trusted ----------------------------------------


@pytest.mark.parametrize(
    ("forge", "fragment", "what"),
    [
        (  # the hostile tester's: '=' is no relation, and the fragment has none
            lambda data: (
                data["chars"].update({"=": False})
                or data["fragments"].update({"\\det \\mathbf{R}_f = 2": {"rel": [], "words": []}})
            ),
            "\\det \\mathbf{R}_f = 2",
            "inline math states a relation ('=', TeX class REL",
        ),
        (  # mine: words set as text, forged away
            lambda data: data["fragments"].update({"a \\text{ equal to } b": {"rel": [], "words": []}}),
            "a \\text{ equal to } b",
            "inline math sets words as text",
        ),
    ],
)
def test_soundness_docs_rule_a_forged_class_cache_hides_nothing(tmp_path, forge, fragment, what):
    cache = tmp_path / "texclass.json"
    first = TexClasses(default_classes().node_modules, cache)
    first.relations([fragment])
    first.relation_chars("=a")
    first.close()
    data = json.loads(cache.read_text(encoding="utf-8"))
    forge(data)
    cache.write_text(json.dumps(data), encoding="utf-8")
    forged = TexClasses(default_classes().node_modules, cache)
    with pytest.raises(RenderError) as info:
        check_prose(f"# T\n\nthe matrix has ${fragment}$ here.\n", "page.md", classes=forged)
    assert str(info.value).startswith("page.md:3: ") and what in str(info.value), str(info.value)
    assert any(entry[0] == fragment for entry in forged.rejected), forged.rejected
    forged.close()
