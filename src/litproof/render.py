"""Pure functions that turn claim blocks in Markdown into HTML.

Explanation
===========
A chapter shows items with fenced blocks::

    ```claim
    eq-5
    ```

    ```vocabulary
    var-s | a scene point, in world coordinates
    ```

    ```figure
    fig-1 | The camera, its frame and its image plane.
    ```

and links to them with ``[text](claim:eq-5)`` (empty text prints the paper's
label). The blocks are real Markdown fences: the MkDocs plugin registers them
as pymdownx.superfences custom fences, so they work wherever a fence works
(inside admonitions, fenced with ``~~~``), and :func:`format_fence` renders
one. :func:`scan_fences` finds every fence of a page with its line, so that
every error names the page and line. :func:`check_prose` is the docs rule:
prose types no display math, and its inline math only names symbols.
:func:`render_page` does all of it on one page's Markdown without MkDocs, and
raises :class:`RenderError` naming the page and line of any problem. All
reader-facing words come from the ``strings`` mapping, never from here.
"""

from __future__ import annotations

import html
import itertools
import re
import unicodedata
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from sympy import Basic

from .checker import Result, Verdict, expected_verdict
from .library import Library
from .model import Claim, Definition, Derivation, Figure, Item, Relation
from .numbering import parse_label
from .printing import RELATIONS, paper_latex, relation_latex
from .texclass import TexClassError, TexClasses, default_classes
from .verdict_words import key_of, word

__all__ = [
    "KINDS",
    "LINK",
    "Fence",
    "PageContext",
    "RenderError",
    "check_prose",
    "check_words",
    "check_words_beside",
    "format_fence",
    "needs_words",
    "place_words",
    "prepare_page",
    "render_block",
    "render_page",
    "scan_blocks",
    "scan_fences",
    "scan_words",
]

#: The kinds of block a page may show; each is a fence whose info string is the kind.
KINDS = ("claim", "vocabulary", "figure", "table", "timing", "errata", "sentences")
BRACES = re.compile(r"\{(\d+)\.\.(\d+)\}")
LINK = re.compile(r"\[([^\]]*)\]\(claim:([^)\s]+)\)")
#: Inline math as pymdownx.arithmatex finds it: ``$...$`` (no space inside the dollars) or ``\(...\)``.
INLINE = re.compile(r"(?<![\\$])\$(?![\s$])((?:\\.|[^\\$])+?)(?<!\s)\$|\\\((.+?)\\\)", re.DOTALL)
#: Display math typed by hand.
DISPLAY = re.compile(r"\$\$|\\\[|\\begin\{")
#: Markup in which a relation sign is syntax, not words: an HTML tag (the words of its alt, title and
#: aria-label stay), a link's destination, an attribute list or format field, a setext underline, a quote marker.
_TAG = re.compile(r"<[A-Za-z/!?][^<>]*>")
_READ_ATTR = re.compile(r"""\b(?:alt|title|aria-label)\s*=\s*(?:"([^"]*)"|'([^']*)')""")
_MARKUP = re.compile(
    r"\]\(\s*<?[^\s)>]*>?"  # [text](destination "title"): the title stays
    r"|^[ \t]*\[[^\]\n]+\]:[ \t]*\S+"  # [label]: destination
    r"|\{:?[ \t]*[#.:\w][^{}\n]*\}"  # { #id .class key=value }, {field}
    r"|^[ \t]*(?:=+|-+)[ \t]*$"  # a setext heading's underline
    r"|^(?:[ \t]*>)+"  # blockquote markers
    r"|^[ \t]*-+8<-+[ \t].*$",  # a snippet to include (pymdownx.snippets); its own text is checked as a page
    re.MULTILINE,
)
_ENTITY = re.compile(r"&(?:#[0-9]+|#[xX][0-9a-fA-F]+|[A-Za-z][A-Za-z0-9]*);")
#: A paper number in link text: (3), (16a), (a.10).
NUMBER = re.compile(r"\((?:[a-z]\.)?\d+[a-z]?\)")
_OPEN = re.compile(r"^(?P<prefix>(?:[ \t]*>)*[ \t]*)(?P<fence>`{3,}|~{3,})[ \t]*(?P<info>[^\n]*?)[ \t]*$")
_CODE_SPAN = re.compile(r"(`+)(?!`).+?(?<!`)\1(?!`)")

#: The fields each string is formatted with; a string must use exactly these (a key not listed, none).
STRING_FIELDS: dict[str, frozenset[str]] = {
    "checked": frozenset({"seconds"}),
    "checked_by": frozenset({"method", "seconds"}),
    "checked_refuted": frozenset({"seconds"}),
    "method_walked": frozenset({"walked"}),
    "falsifier": frozenset({"points"}),
    "step_mark": frozenset({"n", "verdict"}),
    "for_permutations": frozenset({"indices", "n"}),
    "jacobian_at": frozenset({"theta", "point", "blocks"}),
    "declared_as": frozenset({"assumption"}),
    # the ledger, the graphs and the PDF edition (filter_shown is filled in by the ledger's script)
    "ledger_intro": frozenset({"graph", "seconds"}),
    "ledger_counts": frozenset({"definition", "departure", "figure", "printed", "proved", "total", "witness"}),
    "ledger_machine": frozenset({"report", "schema"}),
    "ledger_pdf": frozenset({"pdf"}),
    "filter_shown": frozenset({"shown", "total"}),
    "graph_intro": frozenset({"ledger"}),
    "graph_chapter_title": frozenset({"chapter"}),
    "graph_chapter_intro": frozenset({"chapter", "ledger", "whole"}),
    "page_ref": frozenset({"page"}),
    "ledger_more": frozenset({"n"}),
    "speech_number": frozenset({"number"}),
}

#: The reader-facing strings a page needs (the verdict words are not among them: litproof.verdict_words owns those).
STRING_KEYS = (
    "provided",
    "where",
    "for_every",
    "proof",
    "checked",
    "checked_by",
    "checked_refuted",
    "method_matrix_algebra",
    "method_expand_and_cancel",
    "method_walked",
    "method_sign_by_assumptions",
    "method_factors_nonzero",
    "falsifier",
    "falsifier_once",
    "hypotheses_used",
    "no_hypotheses",
    "declared",
    "declared_as",
    "sizes",
    "source",
    "rerun",
    "counterexample",
    "counterexample_constant",
    "lhs_at",
    "rhs_at",
    "corrected_by",
    "corrects",
    "by",
    "carried",
    "symbol",
    "meaning",
    "code",
    "step",
    "step_mark",
    "for_indices",
    "for_permutations",
    "jacobian_at",
    "item",
    "statement",
    "verdict",
    "seconds",
    "at",
    "rank_or_size",
    "used_by",
    # how formulas are read aloud (litproof.mathjax): the speech rules' words, and the number a name ends with
    "speech_number",
    "speech_transpose",
    "speech_transpose_of",
    "speech_inverse",
    "speech_inverse_transpose",
    "speech_cross_matrix",
    "speech_by",
    "speech_columns",
    "speech_times",
    "words_proved",
    "words_refuted",
)


class RenderError(Exception):
    """A problem in a page: an unknown id, a claim that may not be shown, ..."""

    def __init__(self, page: str, line: int, message: str) -> None:
        super().__init__(f"{page}:{line}: {message}")
        self.page, self.line, self.message = page, line, message


@dataclass
class PageContext:
    """What rendering a page needs: items, verdicts, words and where things live.

    ``source_url``, when set, is a template such as
    ``https://example.org/repo/blob/HEAD/{path}#L{line}``: the proof drawer then
    links the source line instead of naming it.
    """

    library: Library
    results: dict[str, Result]
    strings: dict[str, str]
    page: str
    anchors: dict[str, str] = field(default_factory=dict)
    figure_url: dict[str, str] = field(default_factory=dict)
    rerun: str = ".venv/bin/python -m litproof verify --only {id}"
    source_url: str | None = None
    used_by: dict[str, list[str]] = field(default_factory=dict)
    """For each id, the items that use it directly (:func:`litproof.ledger.used_by`)."""
    sources: dict[str, str] = field(default_factory=dict)
    """For each id shown on another page, that page's Markdown file relative to this one (``pinhole.md``):
    the target of a claim link in the prose, which MkDocs then resolves and checks, anchor included."""
    hooks: Mapping[str, Callable[..., str]] = field(default_factory=dict)
    """Renderers that modules above this one hand in, so that this module never imports them:
    ``"block:<kind>"`` and ``"back_links"`` (:func:`litproof.errata.renderers`). Nothing registers them globally."""
    classes: TexClasses | None = None
    """Who decides which atoms are relations (MathJax, :mod:`litproof.texclass`); None: the repository's."""
    language: str = "en"
    """The language of the verdict words (:data:`litproof.verdict_words.WORDS`)."""
    generated: bool = False
    """A page the engine wrote (the ledger, the graphs): its math is checked, its words are the content's."""

    def s(self, key: str) -> str:
        """Return the reader-facing string ``key``."""
        return self.strings[key]

    def href(self, id: str) -> str:
        """Return the link to item ``id`` from this page."""
        return self.anchors.get(id, "") + f"#{anchor(id)}"


def anchor(id: str) -> str:
    """Return the HTML anchor of an item id."""
    return re.sub(r"[^A-Za-z0-9_.-]", "-", id)


def expand_ids(text: str) -> list[str]:
    """Expand ``lc-count-k{1..7}`` into the seven ids it names (no braces: the id itself)."""
    m = BRACES.search(text)
    if not m:
        return [text]
    lo, hi = int(m.group(1)), int(m.group(2))
    return [x for n in range(lo, hi + 1) for x in expand_ids(text[: m.start()] + str(n) + text[m.end() :])]


# -- fences -------------------------------------------------------------------


@dataclass
class Fence:
    """One fenced block of a page: its kind (the info string's first word), body and lines."""

    kind: str
    body: str
    line: int  # the first line of the body, from 1
    start: int  # the opening line
    end: int  # the closing line (the last line when the fence is never closed)
    prefix: str = ""  # indentation and blockquote markers before the fence
    used: bool = False


def _strip_prefix(raw: str, prefix: str) -> str:
    if raw.startswith(prefix):
        return raw[len(prefix) :]
    n = 0
    while n < len(prefix) and n < len(raw) and raw[n] in " \t>":
        n += 1
    return raw[n:]


def scan_fences(markdown: str) -> list[Fence]:
    r"""Return every fenced block of a page, of any kind and at any depth, with its lines.

    A fence may be indented (inside an admonition or a list), quoted, and made
    of backticks or tildes; it closes with at least as many of the same.

    >>> [(f.kind, f.body, f.line) for f in scan_fences("a\n    ~~~claim\n    eq-1\n    ~~~\n")]
    [('claim', 'eq-1', 3)]
    """
    lines = markdown.split("\n")
    out: list[Fence] = []
    i = 0
    while i < len(lines):
        m = _OPEN.match(lines[i])
        if not m or (m.group("fence")[0] == "`" and "`" in m.group("info")):
            i += 1
            continue
        prefix, fence = m.group("prefix"), m.group("fence")
        info = re.match(r"\{?\s*\.?([\w-]*)", m.group("info"))
        assert info is not None, "every part of the pattern is optional"
        kind = info.group(1)
        close = re.compile(rf"[ \t]*{re.escape(fence[0])}{{{len(fence)},}}[ \t]*$")
        body: list[str] = []
        j = i + 1
        while j < len(lines) and not close.match(_strip_prefix(lines[j], prefix)):
            body.append(_strip_prefix(lines[j], prefix))
            j += 1
        out.append(Fence(kind, "\n".join(body), i + 2, i + 1, min(j, len(lines) - 1) + 1, prefix))
        i = j + 1
    return out


def scan_blocks(markdown: str) -> list[tuple[str, str, int]]:
    """Return ``(kind, id, line)`` for every item a page shows."""
    out = []
    for f in scan_fences(markdown):
        if f.kind not in KINDS or f.kind == "timing":  # a timing block links to rows shown elsewhere
            continue
        if f.kind in ("errata", "sentences"):  # generated pages: one pseudo-id marks where they live
            out.append((f.kind, "@" + f.kind, f.line))
            continue
        for offset, line in enumerate(f.body.splitlines()):
            if line.strip():
                for id in expand_ids(line.split("|", 1)[0].strip()):
                    out.append((f.kind, id, f.line + offset))
    return out


def _normal(body: str) -> str:
    return "\n".join(line.rstrip() for line in body.strip("\n").split("\n"))


def format_fence(ctx: PageContext, fences: list[Fence], kind: str, source: str) -> str:
    """Render the block that superfences hands over, located by matching it to a scanned fence."""
    key = _normal(source)
    for f in fences:
        if f.kind == kind and not f.used and _normal(f.body) == key:
            f.used = True
            return render_block(ctx, kind, f.body, f.line)
    return render_block(ctx, kind, source, 0)


def unrendered(fences: list[Fence], page_html: str) -> list[Fence]:
    """Return the blocks of our kinds that are not in the page's HTML as blocks (Markdown made them code)."""
    return [f for f in fences if f.kind in KINDS and f'data-lp-line="{f.line}"' not in page_html]


# -- the docs rule --------------------------------------------------------------


def _blank(text: str) -> str:
    return re.sub(r"[^\n]", " ", text)


def prose_of(markdown: str, fences: list[Fence] | None = None) -> str:
    """Return the page with fences, code spans and HTML comments blanked out, lines kept."""
    fences = scan_fences(markdown) if fences is None else fences
    lines = markdown.split("\n")
    for f in fences:
        for n in range(f.start - 1, f.end):
            lines[n] = ""
    text = "\n".join(lines)
    text = re.sub(r"<!--.*?-->", lambda m: _blank(m.group(0)), text, flags=re.DOTALL)
    return _CODE_SPAN.sub(lambda m: _blank(m.group(0)), text)


def _line_at(text: str, offset: int, first_line: int = 1) -> int:
    return first_line + text.count("\n", 0, offset)


def _decoded(text: str) -> str:
    """Return ``text`` as a reader sees it: HTML entities decoded, compatibility forms (full-width ``＝``) folded."""
    return unicodedata.normalize("NFKC", html.unescape(text))


def _words_only(text: str, fragments: list[tuple[int, int]]) -> str:
    """Return ``text`` with its math fragments and its markup blanked, offsets kept."""
    chars = list(text)

    def blank(a: int, b: int) -> None:
        chars[a:b] = [c if c == "\n" else " " for c in chars[a:b]]

    for a, b in fragments:
        blank(a, b)
    for m in _TAG.finditer(text):
        keep = [(r.start(g), r.end(g)) for r in _READ_ATTR.finditer(m.group(0)) for g in (1, 2) if r.group(g)]
        last = m.start()
        for a, b in sorted(keep):
            blank(last, m.start() + a)
            last = m.start() + b
        blank(last, m.end())
    for m in _MARKUP.finditer("".join(chars)):
        blank(m.start(), m.end())
    return "".join(chars)


def _is_sign(c: str) -> bool:
    """Return True for a character that words hold only as a sign: a symbol or a mark, by Unicode's category."""
    return unicodedata.category(c)[0] in "SM"


def _relations_in_words(words: str, classes: TexClasses) -> list[tuple[int, str, str]]:
    """Return ``(offset, as typed, as read)`` for each relation sign in ``words`` (an entity reads as what it means)."""
    pieces = []
    for m in re.finditer(rf"{_ENTITY.pattern}|[^\s]", words):
        read = _decoded(m.group(0))
        if read != m.group(0) or _is_sign(read[:1]):
            pieces.append((m.start(), m.group(0), read))
    relations = classes.relation_chars("".join(read for _, _, read in pieces))
    return [(at, typed, c) for at, typed, read in pieces for c in read if c in relations and _is_sign(c)]


def _named(c: str) -> str:
    return f"U+{ord(c):04X} {unicodedata.name(c, 'no name')}"


def _check_math(
    page: str, text: str, first_line: int, where: str, classes: TexClasses | None = None, words: bool = True
) -> None:
    """Refuse display math typed by hand, and inline math or words that state a relation.

    A relation is what TeX's class REL says, as MathJax decides it (:mod:`litproof.texclass`):
    in inline math, any atom of that class; in the words, any symbol that is one, HTML
    entities decoded first; between two formulas, any such sign, punctuation too (``$a$ : $b$``).
    """
    classes = classes or default_classes()
    m = DISPLAY.search(text)
    if m:
        line = _line_at(text, m.start(), first_line)
        what = f"display math typed by hand ({m.group(0)!r}) {where}"
        raise RenderError(page, line, f"{what}; show a checked claim in a claim block")
    found = list(INLINE.finditer(text))
    spans = [(m.start(), m.end()) for m in found]
    tex = [m.group(1) if m.group(1) is not None else m.group(2) for m in found]
    problems: list[tuple[int, str]] = []
    try:
        relations = classes.relations(_decoded(t) for t in tex)
    except TexClassError as exc:
        m = found[[_decoded(t) for t in tex].index(exc.tex)]
        raise RenderError(page, _line_at(text, m.start(), first_line), f"{exc} {where}") from None
    texts = classes.words(_decoded(t) for t in tex)
    for m, body, rels, words_set in zip(found, tex, relations, texts, strict=True):
        if words_set:
            typed, said = words_set[0]
            at = max(body.find(typed), 0) if typed else 0
            what = f"inline math sets words as text ({typed or said!r}, in {m.group(0)!r}) {where}"
            advice = (
                "inline math only names symbols: write the words outside the formula, "
                "and state a relation as a checked claim"
            )
            problems.append((m.start(1 if m.group(1) is not None else 2) + at, f"{what}; {advice}"))
        rels = [(typed, c) for typed, c in rels if typed or _is_sign(c)]
        if rels:
            typed, c = rels[0]
            shown = typed or c
            at = body.find(shown) if body.find(shown) >= 0 else 0
            what = f"inline math states a relation ({shown!r}, TeX class REL, in {m.group(0)!r}) {where}"
            advice = "inline math only names symbols: state it as a checked claim and link to it"
            problems.append((m.start(1 if m.group(1) is not None else 2) + at, f"{what}; {advice}"))
    plain = _words_only(text, spans)
    for at, typed, c in _relations_in_words(plain, classes) if words else []:
        read = f" (read as {c!r})" if typed != c else ""
        what = f"the words {where} type a relation sign, {typed!r}{read}, {_named(c)}, TeX class REL"
        problems.append((at, f"{what}; say it in words, or state it as a checked claim and link to it"))
    for (_, a), (b, _) in itertools.pairwise(spans if words else []):
        if not any(ch.isalnum() for ch in _decoded(plain[a:b])):
            signs = sorted(classes.relation_chars("".join(_decoded(text[a:b]).split())))
            if signs:
                what = f"a relation ({''.join(signs)!r}) is typed between two formulas {where}, {text[a:b]!r}"
                problems.append((a, f"{what}; say it in words, or state it as a checked claim and link to it"))
    if problems:
        at, message = min(problems)
        raise RenderError(page, _line_at(text, at, first_line), message)


def check_prose(
    markdown: str,
    page: str,
    fences: list[Fence] | None = None,
    classes: TexClasses | None = None,
    words: bool = True,
) -> None:
    """Apply the docs rule: the prose of a page types no display math, and its inline math only names symbols.

    With ``words`` (the default), its words type no relation sign either, and none
    stands between two formulas.
    """
    _check_math(page, prose_of(markdown, fences), 1, "in the prose", classes, words)


def check_words(text: str, source: str, line: int, where: str, classes: TexClasses | None = None) -> None:
    """Apply the docs rule to words kept outside a page (a string of the strings file, a nav title)."""
    _check_math(source, prose_of(text, []), line, where, classes)


# -- pieces of a block -------------------------------------------------------------


def _math(tex: str, display: bool = False, number: str | None = None) -> str:
    """Return a math span for the renderer; a ``number`` (``19``, ``2c, as printed``) ends its spoken name."""
    body = rf"\[{tex}\]" if display else rf"\({tex}\)"
    tag = "div" if display else "span"
    said = f' data-lp-number="{html.escape(number, quote=True)}"' if number else ""
    return f'<{tag} class="arithmatex"{said}>{html.escape(body, quote=False)}</{tag}>'


def _inline_markdown(text: str) -> str:
    r"""Escape ``text`` for HTML, turning ``$...$`` and ``\(...\)`` into math spans."""
    parts, last = [], 0
    for m in INLINE.finditer(text):
        parts.append(html.escape(text[last : m.start()]))
        parts.append(_math(m.group(1) if m.group(1) is not None else m.group(2)))
        last = m.end()
    parts.append(html.escape(text[last:]))
    return "".join(parts)


def _words(ctx: PageContext, text: str, line: int, where: str) -> str:
    """Return the words of a block row (a meaning, a caption), checked by the docs rule, then escaped."""
    _check_math(ctx.page, text, line, where, ctx.classes)
    return _inline_markdown(text)


def _badge(ctx: PageContext, item: Item, result: Result) -> str:
    """Return an item's badge: its verdict's word from the engine's table, never from the strings file."""
    if isinstance(item, Definition):
        return f'<span class="lp-badge lp-badge-defined">{word(ctx.language, "definition")}</span>'
    text = word(ctx.language, key_of(result.verdict))
    if item.as_printed and result.verdict == Verdict.REFUTED:
        text = f"{text} · {word(ctx.language, 'as_printed')}"
    return f'<span class="lp-badge lp-badge-{result.verdict.value.lower()}">{text}</span>'


def _mark(ctx: PageContext, step_id: str, n: int, result: Result | None) -> str:
    """Return a small mark for one step: its verdict in its title, and a link to the step."""
    if result is None:
        return ""
    verdict = result.verdict.value.lower()
    title = html.escape(ctx.s("step_mark").format(n=n, verdict=word(ctx.language, key_of(result.verdict))), quote=True)
    # the sign (a check, a cross, a ring) is drawn by the style sheet, as the block's verdict mark is
    link = f'class="lp-mark lp-mark-{verdict}" href="#{anchor(step_id)}"'
    return f'<a {link} title="{title}" aria-label="{title}"></a>'


def _tag(item: Item) -> str:
    if not item.label:
        return ""
    bare = re.fullmatch(r"\(([^()]*)\)", item.label)  # "(6a)" prints as a tag; "(6), as printed" as it is
    return rf" \tag{{{bare.group(1)}}}" if bare else rf" \tag*{{{item.label}}}"


def _relation(rel: Relation) -> str:
    return relation_latex(rel.lhs, rel.op, rel.rhs)


def _conditions(ctx: PageContext, item: Item) -> str:
    parts = []
    hyps = getattr(item, "hypotheses", ())
    if hyps:
        parts.append(f"{ctx.s('provided')} " + ", ".join(_math(_relation(h)) for h in hyps))
    where = getattr(item, "where", ())
    if where:
        equations = (_math(f"{paper_latex(a)} = {paper_latex(b)}") for a, b in where)
        parts.append(f"{ctx.s('where')} " + ", ".join(equations))
    keep = getattr(item, "keep", ())
    if keep:
        parts.append(f"{ctx.s('for_every')} " + ", ".join(_math(paper_latex(k)) for k in keep))
    parts.extend(_index_conditions(ctx, item))
    out = f'<p class="lp-conditions">{"; ".join(parts)}</p>' if parts else ""
    return out + _jacobian_point(ctx, item)


def _jacobian_point(ctx: PageContext, item: Item) -> str:
    """Give the point at which a Jacobian rank is taken, in numbers, one matrix per parameter block."""
    from .algebra import JacobianRank

    statement = getattr(item, "statement", None)
    if statement is None:
        return ""
    out = []
    for jac in sorted(statement.lhs.atoms(JacobianRank) | statement.rhs.atoms(JacobianRank), key=str):
        wrt, at, theta = list(jac.args[1]), list(jac.args[2]), jac.args[3]
        blocks = _group_entries(ctx.library, dict(zip(wrt, at, strict=True)))
        names = ", ".join(_math(tex) for tex, _ in blocks)
        values = "".join(f"<li>{_math(f'{tex} = {value}')}</li>" for tex, value in blocks)
        words = ctx.s("jacobian_at").format(
            theta=_math(paper_latex(theta)), point=_math(paper_latex(theta) + "_0"), blocks=names
        )
        out.append(f'<p class="lp-conditions">{words}</p><ul class="lp-point">{values}</ul>')
    return "".join(out)


def _group_entries(library: Library, values: Mapping[Basic, object] | Mapping[str, object]) -> list[tuple[str, str]]:
    """Return ``(symbol LaTeX, value LaTeX)``, gathering the entries of a free vector or matrix into one matrix.

    ``values`` is keyed by symbols, or by their names (a counterexample read back
    from the cache), which the library resolves to its own symbols.
    """
    from sympy import ImmutableMatrix, Symbol, sympify

    from .algebra import free_components

    given: dict[Any, object] = dict(values)
    leaf_of = {k: k if isinstance(k, Basic) else library.symbol_named(k) or Symbol(k) for k in given}
    by_leaf = {leaf: given[k] for k, leaf in leaf_of.items()}
    order = list(by_leaf)
    out: list[tuple[int, str, str]] = []  # (first position among the values, symbol, value)
    done: set[Basic] = set()
    parents = {p for leaf in order if (p := library.matrix_of(leaf)) is not None}
    for parent in sorted(parents, key=str):
        entries = free_components(parent)
        if all(e in by_leaf for e in entries):
            first = min(order.index(e) for e in entries)
            matrix = ImmutableMatrix(entries.shape[0], entries.shape[1], [sympify(by_leaf[e]) for e in entries])
            out.append((first, paper_latex(parent), paper_latex(matrix)))
            done.update(entries)
    for leaf in order:
        if leaf not in done:
            out.append((order.index(leaf), _symbol_tex(leaf), _value_tex(by_leaf[leaf])))
    return [(tex, value) for _, tex, value in sorted(out, key=lambda t: t[0])]


def _value_tex(value: object) -> str:
    """Print an exact value (or the text of one: ``Matrix([[2], [-3]])``, ``Dims(3, 4)``, ``-9/10``) as maths."""
    from sympy import ImmutableMatrix, SympifyError, sympify

    from .algebra import Dims

    try:
        names = {"Matrix": ImmutableMatrix, "ImmutableMatrix": ImmutableMatrix, "Dims": Dims}
        obj = sympify(value, locals=names) if isinstance(value, str) else value
        return paper_latex(obj)
    except (SympifyError, SyntaxError, TypeError, ValueError, AttributeError):
        escaped = str(value).replace("_", r"\_")
        return rf"\mathtt{{{escaped}}}"


def _index_conditions(ctx: PageContext, item: Item) -> list[str]:
    """Say which index values a claim is checked for: ranges, then permutations."""
    parts = []
    groups: dict[tuple[int, int], list[Any]] = {}
    for var, lo, hi in getattr(item, "ranges", ()):
        groups.setdefault((lo, hi), []).append(var)
    for (lo, hi), names in groups.items():
        span = f"{lo}, \\dots, {hi}" if hi - lo > 2 else ", ".join(str(n) for n in range(lo, hi + 1))
        parts.append(f"{ctx.s('for_indices')} " + _math(", ".join(paper_latex(v) for v in names) + f" = {span}"))
    perm = getattr(item, "permutations", ())
    if perm:
        n = len(perm)
        tex = "(" + ", ".join(paper_latex(v) for v in perm) + ")"
        count = f"1, \\dots, {n}" if n > 3 else ", ".join(str(x) for x in range(1, n + 1))
        parts.append(ctx.s("for_permutations").format(indices=_math(tex), n=_math(count)))
    return parts


def _links(ctx: PageContext, ids: Iterable[str]) -> str:
    return ", ".join(f'<a href="{ctx.href(i)}">{html.escape(_label(ctx.library[i]))}</a>' for i in ids)


def _label(item: Item) -> str:
    return item.label or item.id


# -- the proof drawer ---------------------------------------------------------------


def _method(ctx: PageContext, result: Result) -> str:
    """Say how the checker decided: the method's words, or nothing when the checker did not say."""
    method = getattr(result, "method", None)
    if not method:
        return ""
    key = "method_" + re.sub(r"\W+", "_", str(method)).strip("_").lower()
    if key not in ctx.strings:
        raise RenderError(ctx.page, 0, f"the strings file has no words for the checker's method {method!r}; add {key}")
    return ctx.s(key).format(walked=getattr(result, "walked", 0) or 0)


def _how(ctx: PageContext, result: Result) -> str:
    """One sentence on what the checker did, and one on the numeric evaluator."""
    seconds = f"{result.seconds:.2f}"
    if result.verdict == Verdict.REFUTED:
        words = ctx.s("checked_refuted").format(seconds=seconds)
    else:
        method = _method(ctx, result)
        if method:
            words = ctx.s("checked_by").format(method=method, seconds=seconds)
        else:
            words = ctx.s("checked").format(seconds=seconds)
    if result.verdict == Verdict.PROVED and result.points > 1:
        words += " " + ctx.s("falsifier").format(points=result.points)
    elif result.verdict == Verdict.PROVED and result.points == 1:
        words += " " + ctx.s("falsifier_once")
    return words


def _used_hypotheses(ctx: PageContext, item: Item) -> str:
    own: list[Relation] = []
    claims = item.step_claims() if isinstance(item, Derivation) else [item]
    for claim in claims:
        for h in getattr(claim, "hypotheses", ()):
            if h not in own:
                own.append(h)
    carried = [h for h in ctx.library.inherited_hypotheses(item) if h not in own]
    parts = []
    if own:
        parts.append(f"{ctx.s('hypotheses_used')} " + ", ".join(_math(_relation(h)) for h in own))
    if carried:
        parts.append(f"{ctx.s('carried')} " + ", ".join(_math(_relation(h)) for h in carried))
    parts += _declared(ctx, item)
    return "<p>" + ("; ".join(parts) if parts else ctx.s("no_hypotheses")) + "</p>"


#: How a declared assumption reads as a condition: a relation to 0, or membership of a number set.
_SIGNS = {
    ("positive", True): ">",
    ("negative", True): "<",
    ("nonnegative", True): ">=",
    ("nonpositive", True): "<=",
    ("nonzero", True): "!=",
    ("zero", True): "=",
    ("positive", False): "<=",
    ("negative", False): ">=",
    ("zero", False): "!=",
    ("nonzero", False): "=",
}


def _declared(ctx: PageContext, item: Item) -> list[str]:
    """Return what the check may use without a hypothesis: the symbols' declared assumptions, the matrices' sizes."""
    from sympy import Contains, Integer, S

    scalars, matrices = ctx.library.declared(item)
    sets = {"integer": S.Integers, "rational": S.Rationals, "natural": S.Naturals}
    conditions = []
    for leaf, key, value in scalars:
        if (key, value) in _SIGNS:
            conditions.append(_math(relation_latex(leaf, _SIGNS[key, value], Integer(0))))
        elif value and key in sets:
            conditions.append(_math(paper_latex(Contains(leaf, sets[key], evaluate=False))))
        else:
            words = ctx.s("declared_as").format(assumption=key if value else f"not {key}")
            conditions.append(f"{_math(paper_latex(leaf))} {words}")
    parts = [f"{ctx.s('declared')} " + ", ".join(conditions)] if conditions else []
    shapes: dict[tuple[int, int], list[str]] = {}
    for leaf in matrices:
        shapes.setdefault((int(leaf.shape[0]), int(leaf.shape[1])), []).append(paper_latex(leaf))
    if shapes:
        sizes = (_math(rf"{', '.join(names)} \in \mathbb{{R}}^{{{n} \times {m}}}") for (n, m), names in shapes.items())
        parts.append(f"{ctx.s('sizes')} " + ", ".join(sizes))
    return parts


def _proof(ctx: PageContext, item: Item, result: Result) -> str:
    rows = [_ident(item)]
    if isinstance(item, Derivation):
        steps = []
        for n, claim in enumerate(item.step_claims(), start=1):
            step_result = ctx.results.get(claim.id)
            if step_result is not None:
                link = f'<a href="#{anchor(claim.id)}">{ctx.s("step")} {n}</a>'
                steps.append(f"<li>{link}: {_how(ctx, step_result)}</li>")
        rows.append(f'<ol class="lp-proof-steps">{"".join(steps)}</ol>')
    else:
        rows.append(f"<p>{_how(ctx, result)}</p>")
    rows.append(_used_hypotheses(ctx, item))
    where = f"{item.source.relative}:{item.source.line}"
    if ctx.source_url:
        url = html.escape(ctx.source_url.format(path=item.source.relative, line=item.source.line), quote=True)
        link = f'<a href="{url}"><code>{html.escape(where)}</code></a>'
    else:
        link = f"<code>{html.escape(where)}</code>"
    rows.append(f"<p>{ctx.s('source')} {link}</p>")
    rows.append(f'<pre class="lp-source"><code class="language-python">{html.escape(item.source.text())}</code></pre>')
    rerun = html.escape(ctx.rerun.format(id=item.id))
    rows.append(f'<p>{ctx.s("rerun")}</p><pre class="lp-rerun"><code>{rerun}</code></pre>')
    # the drawer says how the claim was decided, where it is written and how to re-run it, in the same
    # words for every claim: kept out of the search index (the theme's search honours the attribute),
    # where it made a search for "checker" or "points" list every section of the notes
    summary = f"<summary>{ctx.s('proof')}</summary>"
    drawer = f'<details class="lp-proof" data-search-exclude>{summary}{"".join(rows)}</details>'
    return drawer


# -- counterexamples ----------------------------------------------------------------


def _point(ctx: PageContext, result: Result) -> list[tuple[str, str]]:
    """Return the counterexample as ``(symbol LaTeX, value LaTeX)`` pairs, vectors and matrices whole.

    The result carries values by symbol name (deciding never prints); the page's library says what each name is.
    """
    return _group_entries(ctx.library, dict(result.counterexample or {}))


def _sides(result: Result) -> tuple[str, str]:
    return _value_tex(result.lhs_value or ""), _value_tex(result.rhs_value or "")


def _counterexample(ctx: PageContext, result: Result) -> str:
    if result.counterexample is None:
        return ""
    point = _point(ctx, result)
    lhs, rhs = _sides(result)
    if point:
        values = "".join(f"<li>{_math(f'{k} = {v}')}</li>" for k, v in point)
        head = f'<p>{ctx.s("counterexample")}</p><ul class="lp-point">{values}</ul>'
    else:
        head = f"<p>{ctx.s('counterexample_constant')}</p>"
    first = ctx.s("lhs_at")
    sides = f"{first[:1].upper() + first[1:]} {_math(lhs)}; {ctx.s('rhs_at')} {_math(rhs)}."
    return f'<div class="lp-refutation">{head}<p>{sides}</p></div>'


def _symbol_tex(leaf: Basic) -> str:
    """Print a symbol of a counterexample: as declared, else SymPy's own printing of a short name, else as code."""
    from sympy import Symbol

    from .algebra import latex_of

    # declared, not a plain symbol, or an index such as i_1 or beta: the printer's own way
    if latex_of(leaf) is not None or not isinstance(leaf, Symbol) or re.fullmatch(r"[A-Za-z]+(_\d+)?", leaf.name):
        return paper_latex(leaf)
    escaped = leaf.name.replace("_", r"\_")
    return rf"\mathtt{{{escaped}}}"


def _errata(ctx: PageContext, item: Item) -> str:
    back_links = ctx.hooks.get("back_links", lambda ctx, item: "")

    if item.as_printed and item.corrects:
        corrected_by = f'<p class="lp-errata">{ctx.s("corrected_by")} {_links(ctx, [item.corrects])}</p>'
        return corrected_by + back_links(ctx, item)
    corrected = [other.id for other in ctx.library if other.as_printed and other.corrects == item.id]
    if corrected:
        return f'<p class="lp-errata">{ctx.s("corrects")} {_links(ctx, corrected)}</p>' + back_links(ctx, item)
    return back_links(ctx, item)


def _head(ctx: PageContext, item: Item, result: Result) -> str:
    """Return the block's quiet verdict mark: a small sign in the margin that is the block's permalink.

    The sign itself is drawn by the style sheet (``lp-verdict-<kind>``). The
    verdict's word is the badge inside it, hidden from sight but read by
    assistive technology; the id and the code name are the link's title, shown
    on hover, and the first line of the proof drawer (:func:`_ident`).
    """
    kind = "definition" if isinstance(item, Definition) else result.verdict.value.lower()
    title = html.escape(f"{item.id} · {item.name}", quote=True)
    link = f'class="lp-verdict lp-verdict-{kind}" href="#{anchor(item.id)}" title="{title}"'
    return f"<a {link}>{_badge(ctx, item, result)}</a>"


def _ident(item: Item) -> str:
    """Return the line that names a block in its drawer: its id, as a permalink (the code name is in the listing)."""
    return f'<p class="lp-ident"><a class="lp-anchor" href="#{anchor(item.id)}">{html.escape(item.id)}</a></p>'


def _claim_html(ctx: PageContext, item: Claim, result: Result) -> str:
    body = _math(_relation(item.statement) + _tag(item), display=True, number=_said(item)) + _head(ctx, item, result)
    words = _slot(item.id)  # the proof in words (place_words) follows the statement, before the details
    return (
        body
        + _conditions(ctx, item)
        + words
        + _counterexample(ctx, result)
        + _errata(ctx, item)
        + _proof(ctx, item, result)
    )


def _width(tex: str) -> int:
    """Return a rough width of printed TeX, in characters: enough to choose a layout."""
    tex = re.sub(r"\\frac\{", "{", tex)
    tex = re.sub(
        r"\\(?:left|right|mathbf|bar|tilde|operatorname|mathrm|displaystyle|text|begin\{\w+\}|end\{\w+\})", "", tex
    )
    tex = re.sub(r"\\[A-Za-z]+", "x", tex)
    return len(re.sub(r"[{}_^ &]", "", tex))


def _derivation_html(ctx: PageContext, item: Derivation, result: Result) -> str:
    """One aligned display: the start, then one ``= ...`` per line, each with its reason and mark."""
    from sympy import Mul

    cells = []
    claims = item.step_claims()
    previous = item.start
    first = item.steps[0]
    start = Mul(first.factor, item.start, evaluate=False) if first.factor is not None else item.start
    start_tex = paper_latex(start)
    widest = max(_width(paper_latex(step.expr)) for step in item.steps)
    alone = _width(start_tex) + widest > 40  # a long start stands on its own line, as in align*
    under = widest > 40  # lines too wide for a column beside them: each reason goes under its line
    if alone:
        cells.append(f'<div class="lp-lhs lp-start">{_math(start_tex, display=True)}</div>')
    for n, (step, claim) in enumerate(zip(item.steps, claims, strict=True)):
        if n == 0:
            left = "" if alone else start_tex
        elif step.factor is not None:
            left = paper_latex(Mul(step.factor, previous, evaluate=False))
        else:
            left = ""
        why = []
        if step.by:
            why.append(f"{ctx.s('by')} {_links(ctx, step.by)}")
        if step.rule:  # words, with $...$ for a symbol, under the docs rule, as a vocabulary row's meaning
            where = f"in the reason of step {n + 1} of {item.id} ({_where(step, item)})"
            why.append(_words(ctx, step.rule, 0, where))
        lhs_cell = _math(left, display=True) if left else ""
        last = n == len(item.steps) - 1  # the chain's number ends the name of its last line
        rhs_cell = _math(
            f"{{}} {RELATIONS[step.op]} {paper_latex(step.expr)}", display=True, number=_said(item) if last else None
        )
        mark = _mark(ctx, claim.id, n + 1, ctx.results.get(claim.id))
        cells.append(
            f'<div class="lp-lhs">{lhs_cell}</div><div class="lp-rhs" id="{anchor(claim.id)}">{rhs_cell}</div>'
            f'<div class="lp-why">{"; ".join(why)} {mark}</div>'
        )
        previous = step.expr
    number = html.escape((item.label or "").strip("()").replace("), as printed", ", as printed"), quote=True)
    # the id becomes the page-unique link target eqn-<number>, as for the numbers MathJax sets (mathjax._number_ids)
    label = ""
    if item.label:
        # the number is shown here and spoken at the end of the last line's name, so it is hidden from speech here
        label = (
            f'<div class="lp-chain-label" id="mjx-eqn:{number}" aria-hidden="true">{_math(_number(item.label))}</div>'
        )
    chain = (
        f'<div class="lp-chain-wrap"><div class="lp-chain{" lp-notes-under" if under else ""}">'
        f"{''.join(cells)}</div>{label}</div>"
    )
    # the proof in words (place_words) follows the statement and its conditions, before the details
    words = _slot(item.id)
    return (
        chain
        + _head(ctx, item, result)
        + _conditions(ctx, item)
        + words
        + _counterexample(ctx, result)
        + _errata(ctx, item)
        + _proof(ctx, item, result)
    )


def _said(item: Item) -> str | None:
    """Return the number a formula's spoken name ends with: the label without its parentheses, ``2c, as printed``."""
    return (item.label or "").strip("()").replace("), as printed", ", as printed") or None


def _where(step: Any, item: Item) -> str:
    """Return ``file:line`` of a step (else of its derivation), for an error about its words."""
    source = getattr(step, "source", None) or item.source
    return f"{source.relative}:{source.line}"


def _number(label: str) -> str:
    """Print a paper number in the math font, as MathJax prints a tag."""
    return r"\text{" + label + "}"


def _definition_html(ctx: PageContext, item: Definition, result: Result) -> str:
    body = _math(
        f"{paper_latex(item.symbol)} := {paper_latex(item.expr)}{_tag(item)}", display=True, number=_said(item)
    )
    return body + _head(ctx, item, result) + _conditions(ctx, item) + _errata(ctx, item)


def _item_html(ctx: PageContext, item: Item, line: int) -> str:
    result = _checked(ctx, item, line)
    if isinstance(item, Claim):
        inner = _claim_html(ctx, item, result)
    elif isinstance(item, Derivation):
        inner = _derivation_html(ctx, item, result)
    elif isinstance(item, Definition) and item.expr is not None:
        inner = _definition_html(ctx, item, result)
    else:
        raise RenderError(ctx.page, line, f"{item.id} is a {item.kind}; show it in a vocabulary or figure block")
    inner += _used_by(ctx, item)
    status = "printed" if item.as_printed else result.verdict.value.lower()
    attrs = f'class="lp-item lp-{item.kind} lp-status-{status}" id="{anchor(item.id)}" markdown="0"'
    return f"<div {attrs}>{inner}</div>"


def _used_by(ctx: PageContext, item: Item) -> str:
    """Return the reverse dependencies under a claim block, as blueprints show them: the shown items using it.

    Each user is named once. A statement kept as printed is named by its number and the label's
    own words after it, with no comma ("(2a) as printed"), so that it never reads as a second
    entry; beside the statement it corrects, it is that entry's aside: "(6g) (as printed)".
    """
    users = [ctx.library[u] for u in ctx.used_by.get(item.id, []) if u in ctx.anchors and u in ctx.library.items]
    users = list(dict.fromkeys(users))
    labels = [u.label for u in users]
    # a paper number names a user only when no other user shares it: eq-21 and eq-21-shape are both (21)
    words = {u.id: u.label if u.label and labels.count(u.label) == 1 else u.id for u in users}
    shown = {u.id for u in users}
    asides: dict[str, list[Item]] = {}
    for u in users:
        if u.as_printed and u.corrects in shown:
            asides.setdefault(u.corrects, []).append(u)
    aside_ids = {a.id for group in asides.values() for a in group}

    def link(u: Item, text: str) -> str:
        return f'<a href="{ctx.href(u.id)}">{html.escape(text)}</a>'

    entries = []
    for u in users:
        if u.id in aside_ids:
            continue
        entry = link(u, _unbroken(words[u.id]))
        for printed in asides.get(u.id, []):
            entry += f" ({link(printed, _printed_words(printed))})"
        entries.append(entry)
    return f'<p class="lp-used-by">{ctx.s("used_by")} {", ".join(entries)}</p>' if users else ""


def _printed_words(item: Item) -> str:
    """Return the words of an as-printed label after its number: ``as printed`` of ``(6g), as printed``."""
    return re.sub(r"^\([^()]*\),?\s*", "", item.label or "") or item.id


def _unbroken(label: str) -> str:
    """Return a label with no comma of its own, for a list of labels: ``(2a) as printed``."""
    return re.sub(r"^(\([^()]*\)),\s*", r"\1 ", label)


def _vocabulary_html(ctx: PageContext, rows: list[tuple[Definition, str, int]]) -> str:
    out = []
    for item, words, line in rows:
        assumptions = ""
        sym = getattr(item, "symbol", None)
        if sym is not None and getattr(sym, "is_positive", False):
            assumptions = _math(rf"{paper_latex(sym)} > 0")
        meaning = _words(ctx, words, line, "of a vocabulary row")
        out.append(
            f'<tr id="{anchor(item.id)}"><td>{_math(paper_latex(sym))}</td><td>{meaning} {assumptions}</td>'
            f"<td><code>{html.escape(item.name)}</code></td></tr>"
        )
    head = f"<tr><th>{ctx.s('symbol')}</th><th>{ctx.s('meaning')}</th><th>{ctx.s('code')}</th></tr>"
    return f'<table class="lp-vocabulary" markdown="0"><thead>{head}</thead><tbody>{"".join(out)}</tbody></table>'


def _figure_html(ctx: PageContext, item: Figure, caption: str, line: int) -> str:
    words = _words(ctx, caption, line, "of a figure caption")
    url = ctx.figure_url.get(item.id)
    if url is None:
        raise RenderError(ctx.page, line, f"figure {item.id} was not drawn")
    alt = html.escape(re.sub(r"\$", "", caption), quote=True)
    return (
        f'<figure class="lp-figure" id="{anchor(item.id)}" markdown="0"><img src="{url}" alt="{alt}">'
        f"<figcaption>{words}</figcaption></figure>"
    )


def _checked(ctx: PageContext, item: Item, line: int) -> Result:
    """Return the item's result, refusing one whose verdict is not the expected one."""
    result = ctx.results.get(item.id)
    if result is None:
        raise RenderError(ctx.page, line, f"{item.id} has not been checked")
    want = expected_verdict(item)
    if result.verdict != want:
        reason = result.message or result.residual or ""
        what = f"{item.id} is {result.verdict.value}, not {want.value}"
        raise RenderError(ctx.page, line, f"{what}; it may not be shown ({reason})")
    return result


def _table_html(ctx: PageContext, entries: list[tuple[str, str, int]]) -> str:
    """One row per claim: the statement, the index values it covers, the verdict and the time."""
    rows = []
    for id, _, line in entries:
        item = _lookup(ctx, id, line)
        if not isinstance(item, (Claim, Derivation)):
            raise RenderError(ctx.page, line, f"{id} is a {item.kind}; a table shows claims")
        result = _checked(ctx, item, line)
        if isinstance(item, Claim):
            statement = _math(_relation(item.statement))
        else:  # a short chain, on one line
            steps = "".join(f" {RELATIONS[st.op]} {paper_latex(st.expr)}" for st in item.steps)
            statement = _math(paper_latex(item.start) + steps)
        notes = "; ".join(_index_conditions(ctx, item))
        if result.counterexample is not None:
            point = ", ".join(_math(f"{k} = {v}") for k, v in _point(ctx, result))
            lhs, rhs = _sides(result)
            sides = f"{ctx.s('lhs_at')} {_math(lhs)}, {ctx.s('rhs_at')} {_math(rhs)}"
            if point:
                notes += f"<br>{ctx.s('at')} {point}: {sides}"
            else:
                notes += f"<br>{ctx.s('counterexample_constant')} {sides}"
        errata = _errata(ctx, item)
        status = "printed" if item.as_printed else result.verdict.value.lower()
        rows.append(
            f'<tr id="{anchor(item.id)}" class="lp-status-{status}">'
            f'<td><a class="lp-anchor" href="#{anchor(item.id)}">{html.escape(item.id)}</a></td>'
            f'<td class="lp-table-statement">{statement}<div class="lp-table-notes">{notes}</div>{errata}</td>'
            f"<td>{_badge(ctx, item, result)}</td><td>{result.seconds:.2f}</td></tr>"
        )
    head = "".join(f"<th>{ctx.s(key)}</th>" for key in ("item", "statement", "verdict", "seconds"))
    return (
        '<div class="lp-table-wrap" markdown="0"><table class="lp-table">'
        f"<thead><tr>{head}</tr></thead><tbody>{''.join(rows)}</tbody></table></div>"
    )


def _timing_html(ctx: PageContext, body: str, first_line: int) -> str:
    """Seconds to check each family of claims, one column per rank or size."""
    families = []
    for offset, raw in enumerate(body.splitlines()):
        if raw.strip():
            pattern, _, words = raw.partition("|")
            m = BRACES.search(pattern)
            if not m:
                raise RenderError(ctx.page, first_line + offset, "a timing row needs a {lo..hi} range in its id")
            values = list(range(int(m.group(1)), int(m.group(2)) + 1))
            ids = {n: pattern.strip()[: m.start()] + str(n) + pattern.strip()[m.end() :] for n in values}
            for id in ids.values():
                _checked(ctx, _lookup(ctx, id, first_line + offset), first_line + offset)
            families.append((_words(ctx, words.strip(), first_line + offset, "of a timing row"), ids))
    columns = sorted({n for _, ids in families for n in ids})
    head = f"<tr><th>{ctx.s('rank_or_size')}</th>{''.join(f'<th>{n}</th>' for n in columns)}</tr>"
    rows = []
    for words, ids in families:
        cells = "".join(
            f'<td><a href="{ctx.href(ids[n])}">{ctx.results[ids[n]].seconds:.2f}</a></td>' if n in ids else "<td></td>"
            for n in columns
        )
        rows.append(f"<tr><th>{words}</th>{cells}</tr>")
    return f'<table class="lp-timing" markdown="0"><thead>{head}</thead><tbody>{"".join(rows)}</tbody></table>'


def _lookup(ctx: PageContext, id: str, line: int) -> Item:
    try:
        return ctx.library[id]
    except KeyError:
        raise RenderError(ctx.page, line, f"unknown id {id!r}{_did_you_mean(ctx, id)}") from None


def _did_you_mean(ctx: PageContext, id: str) -> str:
    """Return ``; did you mean a, b?`` with the ids of the library nearest ``id``, or nothing."""
    import difflib

    near = difflib.get_close_matches(id, [*ctx.library.items, *ctx.library.steps], n=3, cutoff=0.6)
    return f"; did you mean {', '.join(near)}?" if near else ""


def render_block(ctx: PageContext, kind: str, body: str, first_line: int) -> str:
    """Return the HTML of one block whose body starts on line ``first_line`` of the page."""
    inner = _block_html(ctx, kind, body, first_line)
    return f'<div class="lp-block" data-lp-line="{first_line}" markdown="0">{inner}</div>'


def _entries(body: str, first_line: int) -> list[tuple[str, str, int]]:
    """Return ``(id, words, line)`` for every row of a block, with ``{lo..hi}`` ranges expanded."""
    entries: list[tuple[str, str, int]] = []
    for offset, raw in enumerate(body.splitlines()):
        if raw.strip():
            id, _, words = raw.partition("|")
            entries.extend((x, words.strip(), first_line + offset) for x in expand_ids(id.strip()))
    return entries


Rows = list[tuple[str, str, int]]


def _rows_of(ctx: PageContext, entries: Rows, kind: type, noun: str) -> list[tuple[Any, str, int]]:
    """Return ``(item, words, line)`` for each row of a block, refusing a row that names anything but a ``kind``."""
    rows = []
    for id, words, line in entries:
        item = _lookup(ctx, id, line)
        if not isinstance(item, kind):
            raise RenderError(ctx.page, line, f"{id} is a {item.kind}, not a {noun}")
        rows.append((item, words, line))
    return rows


def _vocabulary_block(ctx: PageContext, entries: list[tuple[str, str, int]]) -> str:
    """Return a vocabulary table, refusing a row that names anything but a symbol."""
    return _vocabulary_html(ctx, _rows_of(ctx, entries, Definition, "symbol"))


def _figure_block(ctx: PageContext, entries: list[tuple[str, str, int]]) -> str:
    """Return the figures of a block, refusing a row that names anything but a figure."""
    rows = _rows_of(ctx, entries, Figure, "figure")
    return "\n\n".join(_figure_html(ctx, item, words, line) for item, words, line in rows)


def _block_html(ctx: PageContext, kind: str, body: str, first_line: int) -> str:
    if f"block:{kind}" in ctx.hooks:
        return ctx.hooks[f"block:{kind}"](ctx, kind, body, first_line)
    if kind in ("errata", "sentences"):
        raise RenderError(ctx.page, first_line, f"the {kind} block needs litproof.errata's renderers in hooks=")
    if kind == "timing":
        return _timing_html(ctx, body, first_line)
    entries = _entries(body, first_line)
    if kind == "table":
        return _table_html(ctx, entries)
    if kind == "claim":
        return "\n\n".join(_item_html(ctx, _lookup(ctx, id, line), line) for id, _, line in entries)
    if kind == "vocabulary":
        return _vocabulary_block(ctx, entries)
    return _figure_block(ctx, entries)


_render_block = render_block


# -- pages ---------------------------------------------------------------------------


_HEADING = re.compile(r"^[ \t]{0,3}(#{1,6})[ \t]+(.*)$")
#: an equation number typed in the words: ``(7)``, ``(16a)``, ``(a.15)`` (at most three digits: ``(2004)`` is a year)
TYPED_NUMBER = re.compile(r"(?<![\w(])\((?:[a-z]\.)?\d{1,3}[a-z]?\)")


def _numbers_of(label: str | None) -> set[str]:
    """Return the numbers a label answers to: ``(16a), as printed`` answers to ``(16a)`` and ``(16)``."""
    parsed = parse_label(label) if label else None
    if parsed is None:
        return set()
    return {parsed.number, parsed.number[:-1] + parsed.letter + ")"}


def check_typed_numbers(markdown: str, page: str, library: Library, fences: list[Fence] | None = None) -> None:
    """Hold the equation numbers typed in a page's words to the labels of the items they name.

    A number typed in a heading, ``## Equal up to a factor: eq. (8)``, must be the
    label (or a label's number) of an item a block shows in that heading's section,
    up to the next heading of its level or above. A number typed in the prose must
    be one the content labels at all: the paper's numbering is a closed list.
    Numbers inside code, math, fences and claim links are not typed words (a claim
    link's text is held to its item's label where it is rewritten).
    """
    fences = scan_fences(markdown) if fences is None else fences
    text = prose_of(markdown, fences)
    text = INLINE.sub(lambda m: _blank(m.group(0)), text)
    text = LINK.sub(lambda m: _blank(m.group(0)), text)
    lines = text.split("\n")
    known: set[str] = set().union(*(_numbers_of(i.label) for i in library))
    headings = [(n, len(m.group(1))) for n, t in enumerate(lines, 1) if (m := _HEADING.match(t))]
    shown = scan_blocks(markdown)
    for n, words in enumerate(lines, 1):
        for m in TYPED_NUMBER.finditer(words):
            number = m.group(0)
            level = next((lv for h, lv in headings if h == n), None)
            if level is None:
                if number not in known:
                    raise RenderError(
                        page,
                        n,
                        f"the words type the equation number {number}, which no item is labelled with; "
                        "the paper's numbers are the labels of the content (write [](claim:ID) to print one)",
                    )
                continue
            end = next((h for h, lv in headings if h > n and lv <= level), len(lines) + 1)
            items = [library.items[i] for _, i, line in shown if n < line < end and i in library.items]
            if not any(number in _numbers_of(i.label) for i in items):
                labels = ", ".join(f"{i.id} {i.label}" for i in items if i.label) or "no numbered item"
                raise RenderError(
                    page,
                    n,
                    f"the heading types the equation number {number}, but its section "
                    f"(lines {n}-{end - 1}) shows {labels}; a heading's number is the label of a claim it shows",
                )


def prepare_page(markdown: str, ctx: PageContext, fences: list[Fence] | None = None) -> str:
    """Apply the docs rule and rewrite claim links; the blocks stay fences for Markdown to hand over."""
    fences = scan_fences(markdown) if fences is None else fences
    check_prose(markdown, ctx.page, fences, ctx.classes, words=not ctx.generated)
    if not ctx.generated:
        check_typed_numbers(markdown, ctx.page, ctx.library, fences)
    inside = {n for f in fences for n in range(f.start, f.end + 1)}
    lines = markdown.split("\n")
    for n, text in enumerate(lines, start=1):
        if n not in inside and "claim:" in text:
            lines[n - 1] = _rewrite_links(text, ctx, n)
    return "\n".join(lines)


def render_page(markdown: str, ctx: PageContext) -> tuple[str, list[str]]:
    """Return the page with its blocks and claim links rendered, and the ids it shows (no Markdown run)."""
    fences = scan_fences(markdown)
    shown = [id for _, id, _ in scan_blocks(markdown)]
    lines = prepare_page(markdown, ctx, fences).split("\n")
    out, last = [], 0
    for f in fences:
        if f.kind not in KINDS:
            continue
        out.extend(lines[last : f.start - 1])
        out.append(f.prefix + render_block(ctx, f.kind, f.body, f.line).replace("\n", "\n" + f.prefix))
        f.used = True
        last = f.end
    out.extend(lines[last:])
    return "\n".join(out), shown


def _rewrite_links(text: str, ctx: PageContext, line: int) -> str:
    def swap(m: re.Match[str]) -> str:
        words, id = m.group(1), m.group(2)
        owner_id, _, step = id.partition("/step-")
        owner = ctx.library.items.get(owner_id)
        if owner is None or (not step and "/" in id):
            raise RenderError(ctx.page, line, f"link to unknown id {id!r}{_did_you_mean(ctx, id)}")
        if step:
            count = len(owner.steps) if isinstance(owner, Derivation) else 0
            if not (step.isdigit() and 1 <= int(step) <= count):
                raise RenderError(ctx.page, line, f"link to unknown step {id!r}: {owner_id} has {count} steps")
        for number in NUMBER.findall(words):
            if number not in NUMBER.findall(owner.label or ""):
                labelled = f"labelled {owner.label}" if owner.label else "not numbered"
                what = f"link text {words!r} shows {number}, but {owner_id} is {labelled}"
                raise RenderError(ctx.page, line, f"{what}; write [](claim:{id}) to print its label")
        words = words or _label(owner)
        links = ctx.sources or ctx.anchors
        base = links.get(id) if id in links else links.get(owner.id, "")
        return f"[{words}]({base}#{anchor(id)})"

    return LINK.sub(swap, text)


# -- proofs in words ----------------------------------------------------------------
#
# A page argues each statement in its own words, right after the block that shows it:
#
#     ```claim
#     eq-7
#     ```
#
#     <div class="lp-words" data-for="eq-7" markdown>
#     Stack the three lines of [](claim:eq-2-u) ...
#     </div>
#
# Markdown renders the words where they stand; :func:`place_words` then moves them into the
# item's block, under the statement and its conditions, above the counterexample, the errata
# links and the drawer that says how the checker decided. Words under a table (``data-for``
# names its rows, ``{lo..hi}`` allowed) stay below the table.

#: The one way to open a proof in words: the class, then the ids it argues, then ``markdown``.
WORDS_OPEN = re.compile(
    r'^(?P<prefix>(?:[ \t]*>)*[ \t]*)<div class="lp-words" data-for="(?P<ids>[^"]*)" markdown>[ \t]*$'
)
_WORDS_ANY = re.compile(r"\blp-words\b")
_WORDS_HTML = re.compile(r'<div class="lp-words" data-for="(?P<ids>[^"]*)">')
_DIV_TAG = re.compile(r"<div\b|</div\s*>")
#: the fewest letters a proof in words may have: a sentence, not a placeholder
MIN_WORDS_LETTERS = 40


def needs_words(item: Item) -> bool:
    """Return True for an item a page must argue in words: every derivation, and every claim with a paper number."""
    return isinstance(item, Derivation) or (isinstance(item, Claim) and bool(item.label))


@dataclass
class Words:
    """One proof in words on a page: the ids it argues and its lines (opening, closing), from 1."""

    ids: list[str]
    line: int
    end: int
    text: str


def scan_words(markdown: str, page: str, fences: list[Fence] | None = None) -> list[Words]:
    """Return every proof in words of a page, refusing one that is malformed, unclosed or empty (page:line)."""
    fences = scan_fences(markdown) if fences is None else fences
    inside = {n for f in fences for n in range(f.start, f.end + 1)}
    lines = markdown.split("\n")
    out: list[Words] = []
    n = 0
    while n < len(lines):
        text, number = lines[n], n + 1
        n += 1
        if number in inside or not _WORDS_ANY.search(_CODE_SPAN.sub("", text)):  # code spans are not markup
            continue
        m = WORDS_OPEN.match(text)
        if m is None:
            form = '<div class="lp-words" data-for="ID" markdown>'
            what = f"a proof in words opens with {form} alone on its line"
            raise RenderError(page, number, f"{what}, not {text.strip()!r}")
        if m.group("prefix"):
            what = "a proof in words stands at the left margin, after a block at the left margin"
            raise RenderError(page, number, f"{what}: Markdown reads an indented or quoted <div> as text")
        ids = [x for raw in m.group("ids").split() for x in expand_ids(raw)]
        if not ids:
            raise RenderError(page, number, "this proof in words names no item: data-for is empty")
        body: list[str] = []
        while n < len(lines) and _strip_prefix(lines[n], m.group("prefix")).strip() != "</div>":
            if re.search(r"<div\b", lines[n]) or n + 1 in inside:
                what = "a block" if n + 1 in inside else "a <div>"
                raise RenderError(page, n + 1, f"{what} inside the proof in words of line {number}; close it first")
            body.append(lines[n])
            n += 1
        if n == len(lines):
            raise RenderError(page, number, "this proof in words is never closed: end it with </div> on its own line")
        words = "\n".join(body)
        prose = re.sub(r"\]\([^)]*\)", "]", words)  # a link's destination is not words the reader sees
        if sum(c.isalpha() for c in prose) < MIN_WORDS_LETTERS:
            raise RenderError(page, number, f"the proof in words of {', '.join(ids)} is empty; say why it holds")
        out.append(Words(ids, number, n + 1, words))
        n += 1
    return out


def _shown_by(blocks: list[Fence]) -> dict[str, tuple[Fence, int]]:
    """Return, for each id that a claim or table block shows, that block and the id's line."""
    shown: dict[str, tuple[Fence, int]] = {}
    for f in blocks:
        for offset, raw in enumerate(f.body.splitlines()):
            if raw.strip():
                for id in expand_ids(raw.split("|", 1)[0].strip()):
                    shown[id] = (f, f.line + offset)
    return shown


def _block_above(page: str, lines: list[str], blocks: list[Fence], found: list[Words], words: Words) -> Fence:
    """Return the block that ``words`` follows, with only blank lines and other proofs in words between."""
    before = [f for f in blocks if f.end < words.line]
    block = before[-1] if before else None
    others = {n for w in found for n in range(w.line, w.end + 1)}
    between = range(block.end, words.line - 1) if block else range(0)
    if block is None or any(lines[n].strip() and n + 1 not in others for n in between):
        where = f"line {block.start}" if block else "no line above"
        what = f"the proof in words of {', '.join(words.ids)} does not follow the block that shows it ({where})"
        raise RenderError(page, words.line, f"{what}; put it right after that block")
    return block


def check_words_beside(
    markdown: str, page: str, library: Library, fences: list[Fence] | None = None, required: bool = True
) -> list[Words]:
    """Refuse a page whose proofs in words do not sit beside their items, and, if ``required``, one that lacks any.

    Each proof in words follows the block that shows its items, with only blank lines and
    other proofs of the same block between; it argues one item of a claim block, or rows of a
    table; no item is argued twice. With ``required``, every item that :func:`needs_words`
    and that a claim or table block of the page shows has one. Every error names the page
    and line, and the id.
    """
    fences = scan_fences(markdown) if fences is None else fences
    found = scan_words(markdown, page, fences)
    blocks = [f for f in fences if f.kind in ("claim", "table")]
    lines = markdown.split("\n")
    shown = _shown_by(blocks)
    argued: dict[str, Words] = {}
    for words in found:
        block = _block_above(page, lines, blocks, found, words)
        if block.kind == "claim" and len(words.ids) > 1:
            raise RenderError(page, words.line, "a proof in words under a claim block argues one item; split it")
        for id in words.ids:
            item = library.items.get(id)
            if id not in shown or shown[id][0] is not block:
                raise RenderError(page, words.line, f"{id} is not shown by the block above (line {block.start})")
            if item is None or not needs_words(item):
                what = f"{id} is a {item.kind if item else 'unknown id'}"
                raise RenderError(page, words.line, f"{what}; only claims and derivations are argued in words")
            if id in argued:
                twice = f"lines {argued[id].line} and {words.line}"
                raise RenderError(page, words.line, f"{id} is argued in words twice ({twice})")
            argued[id] = words
    missing = [(id, f, line) for id, (f, line) in shown.items() if id not in argued]
    for id, f, line in missing if required else []:
        item = library.items.get(id)
        if item is not None and needs_words(item):
            what = f"{id}{' ' + item.label if item.label else ''} is shown with no proof in words"
            form = f'<div class="lp-words" data-for="{id}" markdown>'
            raise RenderError(page, line, f"{what}; after its block (line {f.end}) write {form}, why it holds, </div>")
    return found


def _div_end(text: str, start: int) -> int:
    """Return the offset just after the ``</div>`` that closes the ``<div`` at ``start``."""
    depth = 0
    for m in _DIV_TAG.finditer(text, start):
        depth += 1 if m.group(0).startswith("<div") else -1
        if depth == 0:
            return m.end()
    return len(text)


def place_words(page_html: str, page: str, lead: Callable[[str], str]) -> str:
    """Move each proof in words into its item's block, under the statement (above the drawer); words under a table stay.

    ``lead(id)`` gives the words that open the proof (``Proof.``). A proof in words whose
    item's block is not on the page is an error naming the page and the id.
    """
    raw = re.search(r'<div class="lp-words" data-for="([^"]*)" markdown>', page_html)
    if raw:  # Markdown left the div as raw HTML: its words were not read as Markdown
        what = f"the proof in words of {raw.group(1)} was not read as Markdown"
        raise RenderError(page, 0, f"{what}; add md_in_html to markdown_extensions in mkdocs.yml")
    moved: dict[str, str] = {}
    out, last = [], 0
    for m in _WORDS_HTML.finditer(page_html):
        if m.start() < last:
            continue
        end = _div_end(page_html, m.start())
        ids = [x for raw in m.group("ids").split() for x in expand_ids(raw)]
        div = page_html[m.start() : end]
        opener = f'<p><span class="lp-words-lead">{html.escape(lead(ids[0]))}</span> '
        div = div.replace("<p>", opener, 1)
        if len(ids) == 1 and _slot(ids[0]) in page_html:
            moved[ids[0]] = div
            out.append(page_html[last : m.start()])
        else:
            out.append(page_html[last : m.start()] + div)
        last = end
    out.append(page_html[last:])
    placed = "".join(out)
    for id, div in moved.items():
        placed = placed.replace(_slot(id), div, 1)
    for m in _WORDS_HTML.finditer(placed):
        for id in (x for raw in m.group("ids").split() for x in expand_ids(raw)):
            if _slot(id) not in page_html and f'id="{anchor(id)}"' not in page_html:
                raise RenderError(page, 0, f"the proof in words of {id} has no block of {id} on the page")
    return re.sub(r"<!--lp-words:[^>]*-->", "", placed)


def _slot(id: str) -> str:
    """Return the place in an item's block where its proof in words goes (under the statement, above the drawer)."""
    return f"<!--lp-words:{anchor(id)}-->"
