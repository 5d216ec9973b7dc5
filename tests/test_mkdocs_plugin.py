"""The blocks are real Markdown fences: superfences hands them to the plugin wherever a fence works.

Most tests run the plugin's functions on a bare ``markdown.Markdown``; a few build a
tiny site as ``mkdocs build --strict`` does, in this process, to see a planted fault fail
with page:line and a good page build. Those are site builds (marked ``site``): ``make check``
leaves them out, ``make test`` runs them.
"""

from __future__ import annotations

import logging
import sys
import textwrap
from pathlib import Path
from typing import Any

import markdown
import pytest
import yaml
from sympy import symbols

from litproof import Chapter, Library, Step, eq, scalar
from litproof.mkdocs_plugin import FenceError, custom_fences
from litproof.render import PageContext, RenderError, format_fence, prepare_page, scan_fences, unrendered
from litproof.verify import Verifier
from litproof.words import load_strings

ROOT = Path(__file__).resolve().parents[1]
STRINGS = load_strings(ROOT / "docs" / "strings" / "en.yml")
x, y = symbols("x y", real=True)


@pytest.fixture
def ctx(tmp_path):
    ch = Chapter("t")
    a = ch.define("def-a", scalar("fa", "a"), x + y, name="a_def", label="(1)")
    ch.claim("good", eq(a, y + x), name="a_comm", label="(2)")
    ch.derivation("chain", a, [Step(x + y, by=("def-a",)), Step(y + x, rule="commute")], name="a_chain", label="(3)")
    lib = Library([ch])
    return PageContext(lib, Verifier(lib, cache_dir=tmp_path).run(), STRINGS, "page.md")


def convert(text: str, ctx: PageContext) -> tuple[str, list]:
    """Run the plugin's path on one page: the docs rule and links, then Markdown with our fences."""
    fences = scan_fences(text)

    def fmt(source, language, css_class, options, md, **kwargs):
        try:
            return format_fence(ctx, fences, language, source)
        except RenderError as exc:
            raise FenceError(str(exc)) from exc

    md = markdown.Markdown(
        extensions=["admonition", "pymdownx.details", "pymdownx.superfences", "md_in_html"],
        extension_configs={"pymdownx.superfences": {"custom_fences": custom_fences(fmt)}},
    )
    return md.convert(prepare_page(text, ctx, fences)), fences


def test_a_claim_fence_renders_at_top_level(ctx):
    html, fences = convert("# T\n\n```claim\ngood\n```\n", ctx)
    assert 'id="good"' in html and "lp-badge-proved" in html and not unrendered(fences, html)


def test_a_claim_fence_renders_inside_an_admonition_and_with_tildes(ctx):
    text = '!!! note "A note"\n\n    Some words.\n\n    ~~~claim\n    good\n    ~~~\n\n~~~~claim\nchain\n~~~~\n'
    html, fences = convert(text, ctx)
    assert 'class="admonition note"' in html
    assert 'id="good"' in html and 'id="chain"' in html and "<pre" not in html.split('id="good"')[0]
    assert not unrendered(fences, html)


def test_soundness_fence_unknown_id_inside_an_admonition_fails_with_page_and_line(ctx):
    text = "# T\n\n!!! note\n\n    ~~~claim\n    nope\n    ~~~\n"
    with pytest.raises(FenceError, match=r"page.md:6: unknown id 'nope'"):
        convert(text, ctx)


def test_soundness_fence_a_block_that_markdown_reads_as_code_is_caught_with_its_line(ctx):
    for text, start in (
        ("para\n\n    ```claim\n    good\n    ```\n", 3),
        ("!!! note\n\n        ```claim\n        good\n        ```\n", 3),
    ):
        html, fences = convert(text, ctx)  # an indented code block, at the top or inside an admonition
        assert [(f.kind, f.start) for f in unrendered(fences, html)] == [("claim", start)]


def test_scan_fences_sees_every_form_with_lines():
    text = "a\n\n```claim\neq-1\n```\n\n> ```figure\n> fig-1 | c\n> ```\n\n"
    text += "!!! note\n\n    ~~~vocabulary\n    var-x | an x\n    ~~~\n\n"
    text += "````markdown\n```claim\nnot-a-block\n```\n````\n"
    found = [(f.kind, f.body, f.line) for f in scan_fences(text)]
    assert found == [
        ("claim", "eq-1", 4),
        ("figure", "fig-1 | c", 8),
        ("vocabulary", "var-x | an x", 14),
        ("markdown", "```claim\nnot-a-block\n```", 18),
    ]


TINY = """
from sympy import symbols
from litproof import Chapter, eq, scalar

x, y = symbols("x y", real=True)
chapter = Chapter("tiny")
a = chapter.define("def-a", scalar("ta", "a"), x + y, name="a_def", label="(1)")
chapter.claim("good", eq(a, y + x), name="a_comm", label="(2)")
chapter.claim("plain", eq(a - y, x), name="a_sub_y_eq_x")
"""


def _site(
    tmp_path: Path,
    page: str,
    monkeypatch,
    files: dict[str, str] | None = None,
    plugin: dict[str, Any] | None = None,
    **extra: Any,
) -> str | None:
    """Build a tiny site as ``mkdocs build --strict`` does, in this process; return what it printed, or None.

    ``files`` are written beside mkdocs.yml, ``plugin`` overrides the plugin's options
    and ``extra`` the config's keys (``nav``, ``markdown_extensions``).

    The steps are those of MkDocs' build command (load the config in strict mode, start the
    plugins, build, shut them down), and a failure returns what its command line prints: the
    errors and warnings MkDocs logged, then the exception it exits 1 with. Each
    build has a package of its own name: chapters are registered by module name for the whole
    process. No interpreter starts; MathJax runs in node, as in a real build.
    """
    from mkdocs.commands.build import build
    from mkdocs.config import load_config
    from mkdocs.exceptions import MkDocsException

    package = f"tiny_{tmp_path.name}"  # pytest names the folder after the test, in word characters
    (tmp_path / package).mkdir()
    (tmp_path / package / "__init__.py").write_text(TINY, encoding="utf-8")
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "index.md").write_text(page, encoding="utf-8")
    config = {
        "site_name": "tiny",
        "theme": {"name": "material", "font": False},
        "markdown_extensions": ["admonition", "pymdownx.superfences", {"pymdownx.arithmatex": {"generic": True}}],
        "plugins": [
            {
                "litproof": {
                    "package": package,
                    "strings": str(ROOT / "docs" / "strings" / "en.yml"),
                    "node_modules": str(ROOT / "node_modules"),
                    "cache_dir": "build/cache",
                    "report": "build/report.json",
                }
                | (plugin or {})
            }
        ],
    } | extra
    for name, text in (files or {}).items():
        (tmp_path / name).write_text(text, encoding="utf-8")
    (tmp_path / "mkdocs.yml").write_text(yaml.safe_dump(config), encoding="utf-8")
    monkeypatch.setenv("NO_MKDOCS_2_WARNING", "1")
    monkeypatch.syspath_prepend(str(tmp_path))
    printed: list[str] = []
    handler = logging.Handler(logging.WARNING)
    handler.emit = lambda record: printed.append(record.getMessage())
    logging.getLogger("mkdocs").addHandler(handler)
    try:
        cfg = load_config(str(tmp_path / "mkdocs.yml"), strict=True)
        cfg.plugins.on_startup(command="build", dirty=False)
        try:
            build(cfg)
        finally:
            cfg.plugins.on_shutdown()
    except MkDocsException as exc:
        return "\n".join([*printed, str(exc)])
    finally:
        logging.getLogger("mkdocs").removeHandler(handler)
        for name in [m for m in sys.modules if m.split(".")[0] == package]:
            del sys.modules[name]
    return None


@pytest.mark.site
def test_soundness_fence_make_site_fails_with_page_and_line_for_a_tilde_block_in_an_admonition(tmp_path, monkeypatch):
    page = textwrap.dedent(
        """\
        # Tiny

        !!! note

            ~~~claim
            good
            nope
            ~~~
        """
    )
    error = _site(tmp_path, page, monkeypatch)
    assert error is not None and "index.md:7: unknown id 'nope'" in error


@pytest.mark.site
@pytest.mark.parametrize(
    ("text", "where"),
    [
        ("# Tiny\n\nwords\n\nso that $a \\lt b$ holds\n", "index.md:5: inline math states a relation"),
        ("# Tiny\n\nsee [(3)](claim:good)\n", "index.md:3: link text '(3)' shows (3), but good is labelled (2)"),
        ("# Tiny\n\npara\n\n    ```claim\n    good\n    ```\n", "index.md:5: this claim block was not rendered"),
    ],
)
def test_soundness_docs_rule_make_site_fails_with_page_and_line(tmp_path, text, where, monkeypatch):
    error = _site(tmp_path, text, monkeypatch)
    assert error is not None and where in error


#: the proof in words of the tiny chapter's numbered claim, beside its block (at the left margin, as md_in_html needs)
WHY = "Addition of real numbers commutes, so both sides are the same sum."
WORDS = f'\n<div class="lp-words" data-for="good" markdown>\n{WHY}\n</div>\n'
MD_IN_HTML = ["admonition", "md_in_html", "pymdownx.superfences", {"pymdownx.arithmatex": {"generic": True}}]


@pytest.mark.site
def test_a_good_tiny_site_builds_and_shows_its_block_inside_an_admonition(tmp_path, monkeypatch):
    page = '# Tiny\n\n!!! note "Checked"\n\n    ~~~claim\n    plain\n    ~~~\n\n~~~claim\ngood\n~~~\n' + WORDS
    error = _site(tmp_path, page, monkeypatch, markdown_extensions=MD_IN_HTML)
    assert error is None, error
    html = (tmp_path / "site" / "index.html").read_text(encoding="utf-8")
    assert 'id="good"' in html and 'id="plain"' in html and "lp-badge-proved" in html and "<mjx-container" in html
    note = html.index('class="admonition note"')
    assert note < html.index('id="plain"') < html.index('id="good"'), "the unnumbered claim needs no words"
    item = html[html.index('id="good"') : html.index("</details>", html.index('id="good"'))]
    assert item.index('class="lp-words"') < item.index("<details"), "the words are in the block, above the drawer"
    assert "Proof.</span> Addition of real numbers commutes" in item


@pytest.mark.site
@pytest.mark.parametrize(
    ("words", "extensions", "where"),
    [
        ("", MD_IN_HTML, "index.md:4: good (2) is shown with no proof in words"),
        (WORDS, None, "the proof in words of good was not read as Markdown; add md_in_html"),
    ],
    ids=["no-words", "no-md_in_html"],
)
def test_soundness_words_make_site_fails_without_the_words_or_their_markdown(
    tmp_path, monkeypatch, words, extensions, where
):
    page = "# Tiny\n\n~~~claim\ngood\n~~~\n" + words
    error = _site(tmp_path, page, monkeypatch, **({"markdown_extensions": extensions} if extensions else {}))
    assert error is not None and where in error, error
