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
label). :func:`render_page` rewrites one page's Markdown; it needs no MkDocs
and raises :class:`RenderError` naming the page and line of any problem. All
reader-facing words come from the ``strings`` mapping, never from here.
"""

from __future__ import annotations

import html
import re
from collections.abc import Iterable
from dataclasses import dataclass, field

from .checker import Result, Verdict, expected_verdict
from .items import Claim, Definition, Derivation, Figure, Item, Library, Relation
from .printing import RELATIONS, paper_latex, relation_latex

__all__ = ["BLOCK", "LINK", "PageContext", "RenderError", "render_page", "scan_blocks"]

BLOCK = re.compile(r"^```(claim|vocabulary|figure|table|timing)[ \t]*\n(.*?)^```[ \t]*$", re.MULTILINE | re.DOTALL)
BRACES = re.compile(r"\{(\d+)\.\.(\d+)\}")
LINK = re.compile(r"\[([^\]]*)\]\(claim:([^)\s]+)\)")
INLINE = re.compile(r"(?<!\\)\$([^$\n]+)\$")

STRING_KEYS = (
    "proved",
    "refuted",
    "unknown",
    "error",
    "definition",
    "as_printed",
    "provided",
    "where",
    "for_every",
    "proof",
    "checked",
    "falsifier",
    "source",
    "rerun",
    "counterexample",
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
    "for_indices",
    "for_permutations",
    "item",
    "statement",
    "verdict",
    "seconds",
    "at",
    "rank_or_size",
    "used_by",
)


class RenderError(Exception):
    """A problem in a page: an unknown id, a claim that may not be shown, ..."""

    def __init__(self, page: str, line: int, message: str) -> None:
        super().__init__(f"{page}:{line}: {message}")
        self.page, self.line, self.message = page, line, message


@dataclass
class PageContext:
    """What rendering a page needs: items, verdicts, words and where things live."""

    library: Library
    results: dict[str, Result]
    strings: dict[str, str]
    page: str
    anchors: dict[str, str] = field(default_factory=dict)
    figure_url: dict[str, str] = field(default_factory=dict)
    rerun: str = "python -m litproof verify --only {id}"
    used_by: dict[str, list[str]] = field(default_factory=dict)
    """For each id, the items that use it directly (:func:`litproof.ledger.used_by`)."""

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


def scan_blocks(markdown: str) -> list[tuple[str, str, int]]:
    """Return ``(kind, id, line)`` for every item a page shows."""
    out = []
    for m in BLOCK.finditer(markdown):
        if m.group(1) == "timing":  # it links to rows shown elsewhere
            continue
        first = markdown.count("\n", 0, m.start(2)) + 1
        for offset, line in enumerate(m.group(2).splitlines()):
            if line.strip():
                for id in expand_ids(line.split("|", 1)[0].strip()):
                    out.append((m.group(1), id, first + offset))
    return out


def _math(tex: str, display: bool = False) -> str:
    body = rf"\[{tex}\]" if display else rf"\({tex}\)"
    tag = "div" if display else "span"
    return f'<{tag} class="arithmatex">{html.escape(body, quote=False)}</{tag}>'


def _inline_markdown(text: str) -> str:
    """Escape ``text`` for HTML, turning ``$...$`` into math spans."""
    parts, last = [], 0
    for m in INLINE.finditer(text):
        parts.append(html.escape(text[last : m.start()]))
        parts.append(_math(m.group(1)))
        last = m.end()
    parts.append(html.escape(text[last:]))
    return "".join(parts)


def _badge(ctx: PageContext, item: Item, result: Result) -> str:
    if isinstance(item, Definition):
        return f'<span class="lp-badge lp-badge-defined">{ctx.s("definition")}</span>'
    word = ctx.s(result.verdict.value.lower())
    if item.as_printed and result.verdict == Verdict.REFUTED:
        word = f"{word} · {ctx.s('as_printed')}"
    return f'<span class="lp-badge lp-badge-{result.verdict.value.lower()}">{word}</span>'


def _tag(item: Item) -> str:
    return rf" \tag{{{item.label.strip('()')}}}" if item.label else ""


def _relation(rel: Relation) -> str:
    return relation_latex(rel.lhs, rel.op, rel.rhs)


def _conditions(ctx: PageContext, item: Item) -> str:
    parts = []
    hyps = getattr(item, "hypotheses", ())
    if hyps:
        parts.append(f"{ctx.s('provided')} " + ", ".join(_math(_relation(h)) for h in hyps))
    where = getattr(item, "where", ())
    if where:
        parts.append(f"{ctx.s('where')} " + ", ".join(_math(f"{paper_latex(a)} = {paper_latex(b)}") for a, b in where))
    keep = getattr(item, "keep", ())
    if keep:
        parts.append(f"{ctx.s('for_every')} " + ", ".join(_math(paper_latex(k)) for k in keep))
    parts.extend(_index_conditions(ctx, item))
    return f'<p class="lp-conditions">{"; ".join(parts)}</p>' if parts else ""


def _index_conditions(ctx: PageContext, item: Item) -> list[str]:
    """Say which index values a claim is checked for: ranges, then permutations."""
    parts = []
    groups: dict[tuple[int, int], list] = {}
    for var, lo, hi in getattr(item, "ranges", ()):
        groups.setdefault((lo, hi), []).append(var)
    for (lo, hi), names in groups.items():
        span = f"{lo}, \\dots, {hi}" if hi - lo > 2 else ", ".join(str(n) for n in range(lo, hi + 1))
        parts.append(f"{ctx.s('for_indices')} " + _math(", ".join(paper_latex(v) for v in names) + f" = {span}"))
    perm = getattr(item, "permutations", ())
    if perm:
        n = len(perm)
        tex = "(" + ", ".join(paper_latex(v) for v in perm) + ")"
        parts.append(ctx.s("for_permutations").format(indices=_math(tex), n=_math(f"1, \\dots, {n}" if n > 3 else ", ".join(str(x) for x in range(1, n + 1)))))
    return parts


def _links(ctx: PageContext, ids: Iterable[str]) -> str:
    return ", ".join(f'<a href="{ctx.href(i)}">{html.escape(_label(ctx.library[i]))}</a>' for i in ids)


def _label(item: Item) -> str:
    return item.label or item.id


def _proof(ctx: PageContext, item: Item, result: Result) -> str:
    rows = []
    if result.verdict == Verdict.PROVED:
        rows.append(f"<p>{ctx.s('checked').format(seconds=f'{result.seconds:.2f}')} {ctx.s('falsifier').format(points=result.points)}</p>")
    carried = ctx.library.inherited_hypotheses(item)
    if carried:
        rows.append(f"<p>{ctx.s('carried')} " + ", ".join(_math(_relation(h)) for h in carried) + "</p>")
    code = html.escape(item.source.text())
    rows.append(f"<p>{ctx.s('source')} <code>{html.escape(item.source.relative)}:{item.source.line}</code></p>")
    rows.append(f'<pre class="lp-source"><code class="language-python">{code}</code></pre>')
    rows.append(f'<p>{ctx.s("rerun")}</p><pre class="lp-rerun"><code>{html.escape(ctx.rerun.format(id=item.id))}</code></pre>')
    return f'<details class="lp-proof"><summary>{ctx.s("proof")}</summary>{"".join(rows)}</details>'


def _counterexample(ctx: PageContext, result: Result) -> str:
    if result.counterexample is None:
        return ""
    cells = "".join(f"<tr><td>{_math(_symbol_tex(ctx, k))}</td><td>{_math(v)}</td></tr>" for k, v in result.counterexample.items())
    return (
        f'<div class="lp-refutation"><p>{ctx.s("counterexample")}</p><table class="lp-counterexample">{cells}</table>'
        f"<p>{ctx.s('lhs_at')} <code>{html.escape(result.lhs_value or '')}</code>; "
        f"{ctx.s('rhs_at')} <code>{html.escape(result.rhs_value or '')}</code></p></div>"
    )


def _symbol_tex(ctx: PageContext, name: str) -> str:
    from .algebra import NOTATION

    if name in NOTATION:
        return NOTATION[name]
    entry = re.fullmatch(r"(\w+)\[(\d+)\]", name)  # an entry of a free vector or matrix: v[2], Q_1[13]
    if entry and entry.group(1) in NOTATION:
        from .algebra import component_latex

        return component_latex(entry.group(1), entry.group(2))
    if re.fullmatch(r"[A-Za-z]+(_\d+)?", name):  # an index such as i_1 or beta: SymPy's own name printing
        from sympy import Symbol, latex

        return latex(Symbol(name))
    escaped = name.replace("_", r"\_")
    return rf"\mathtt{{{escaped}}}"


def _errata(ctx: PageContext, item: Item) -> str:
    if item.as_printed and item.corrects:
        return f'<p class="lp-errata">{ctx.s("corrected_by")} {_links(ctx, [item.corrects])}</p>'
    corrected = [other.id for other in ctx.library if other.as_printed and other.corrects == item.id]
    if corrected:
        return f'<p class="lp-errata">{ctx.s("corrects")} {_links(ctx, corrected)}</p>'
    return ""


def _head(ctx: PageContext, item: Item, result: Result) -> str:
    return (
        f'<div class="lp-head"><a class="lp-anchor" href="#{anchor(item.id)}">{html.escape(item.id)}</a> '
        f'<code class="lp-name">{html.escape(item.name)}</code> {_badge(ctx, item, result)}</div>'
    )


def _claim_html(ctx: PageContext, item: Claim, result: Result) -> str:
    body = _math(_relation(item.statement) + _tag(item), display=True)
    return body + _conditions(ctx, item) + _counterexample(ctx, result) + _errata(ctx, item) + _proof(ctx, item, result)


def _derivation_html(ctx: PageContext, item: Derivation, result: Result) -> str:
    rows = []
    claims = item.step_claims()
    for n, (step, claim) in enumerate(zip(item.steps, claims, strict=True)):
        left = paper_latex(item.start) if n == 0 else ""
        if step.factor is not None:
            left = rf"\times\, {paper_latex(step.factor)}"
        verdict = ctx.results.get(claim.id)
        mark = f'<span class="lp-step-badge lp-badge-{verdict.verdict.value.lower()}">{ctx.s(verdict.verdict.value.lower())}</span>' if verdict else ""
        op = RELATIONS[step.op]
        why = []
        if step.by:
            why.append(f"{ctx.s('by')} {_links(ctx, step.by)}")
        if step.rule:
            why.append(html.escape(step.rule))
        lhs_cell = _math(rf"\displaystyle {left}") if left else ""
        rhs_cell = _math(rf"\displaystyle {op} {paper_latex(step.expr)}")
        rows.append(
            f'<tr id="{anchor(claim.id)}"><td class="lp-step-lhs">{lhs_cell}</td>'
            f'<td class="lp-step-rhs">{rhs_cell}</td>'
            f'<td class="lp-step-why">{"; ".join(why)} {mark}</td></tr>'
        )
    label = f'<span class="lp-label">{html.escape(item.label)}</span>' if item.label else ""
    table = f'<div class="lp-steps-wrap"><table class="lp-steps">{"".join(rows)}</table>{label}</div>'
    return table + _conditions(ctx, item) + _counterexample(ctx, result) + _errata(ctx, item) + _proof(ctx, item, result)


def _definition_html(ctx: PageContext, item: Definition, result: Result) -> str:
    body = _math(f"{paper_latex(item.symbol)} := {paper_latex(item.expr)}{_tag(item)}", display=True)
    return body + _conditions(ctx, item) + _proof(ctx, item, result)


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
    return f'<div class="lp-item lp-{item.kind} lp-status-{status}" id="{anchor(item.id)}" markdown="0">{_head(ctx, item, result)}{inner}</div>'


def _used_by(ctx: PageContext, item: Item) -> str:
    """The reverse dependencies under a claim block, as blueprints show them: the shown items that use this one."""
    users = [ctx.library[u] for u in ctx.used_by.get(item.id, []) if u in ctx.anchors and u in ctx.library.items]
    labels = [u.label for u in users]
    # a paper number names a user only when no other user shares it: eq-21 and eq-21-shape are both (21)
    words = [u.label if u.label and labels.count(u.label) == 1 else u.id for u in users]
    links = ", ".join(f'<a href="{ctx.href(u.id)}">{html.escape(w)}</a>' for u, w in zip(users, words, strict=True))
    return f'<p class="lp-used-by">{ctx.s("used_by")} {links}</p>' if users else ""


def _vocabulary_html(ctx: PageContext, rows: list[tuple[Item, str]]) -> str:
    out = []
    for item, words in rows:
        assumptions = ""
        sym = getattr(item, "symbol", None)
        if sym is not None and getattr(sym, "is_positive", False):
            assumptions = _math(rf"{paper_latex(sym)} > 0")
        out.append(
            f'<tr id="{anchor(item.id)}"><td>{_math(paper_latex(sym))}</td><td>{_inline_markdown(words)} {assumptions}</td>'
            f"<td><code>{html.escape(item.name)}</code></td></tr>"
        )
    head = f"<tr><th>{ctx.s('symbol')}</th><th>{ctx.s('meaning')}</th><th>{ctx.s('code')}</th></tr>"
    return f'<table class="lp-vocabulary" markdown="0"><thead>{head}</thead><tbody>{"".join(out)}</tbody></table>'


def _figure_html(ctx: PageContext, item: Figure, caption: str, line: int) -> str:
    url = ctx.figure_url.get(item.id)
    if url is None:
        raise RenderError(ctx.page, line, f"figure {item.id} was not drawn")
    alt = html.escape(re.sub(r"\$", "", caption), quote=True)
    return f'<figure class="lp-figure" id="{anchor(item.id)}" markdown="0"><img src="{url}" alt="{alt}"><figcaption>{_inline_markdown(caption)}</figcaption></figure>'


def _checked(ctx: PageContext, item: Item, line: int) -> Result:
    """Return the item's result, refusing one whose verdict is not the expected one."""
    result = ctx.results.get(item.id)
    if result is None:
        raise RenderError(ctx.page, line, f"{item.id} has not been checked")
    want = expected_verdict(item)
    if result.verdict != want:
        reason = result.message or result.residual or ""
        raise RenderError(ctx.page, line, f"{item.id} is {result.verdict.value}, not {want.value}; it may not be shown ({reason})")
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
            statement = _math(paper_latex(item.start) + "".join(f" {RELATIONS[st.op]} {paper_latex(st.expr)}" for st in item.steps))
        notes = "; ".join(_index_conditions(ctx, item))
        if result.counterexample is not None:
            at = ", ".join(f"{_math(_symbol_tex(ctx, k))} = {html.escape(v)}" for k, v in result.counterexample.items())
            sides = f"{ctx.s('lhs_at')} <code>{html.escape(result.lhs_value or '')}</code>, {ctx.s('rhs_at')} <code>{html.escape(result.rhs_value or '')}</code>"
            notes += f"<br>{ctx.s('at')} {at}: {sides}"
        errata = _errata(ctx, item)
        status = "printed" if item.as_printed else result.verdict.value.lower()
        rows.append(
            f'<tr id="{anchor(item.id)}" class="lp-status-{status}"><td><a class="lp-anchor" href="#{anchor(item.id)}">{html.escape(item.id)}</a></td>'
            f'<td class="lp-table-statement">{statement}<div class="lp-table-notes">{notes}</div>{errata}</td>'
            f"<td>{_badge(ctx, item, result)}</td><td>{result.seconds:.2f}</td></tr>"
        )
    head = f"<tr><th>{ctx.s('item')}</th><th>{ctx.s('statement')}</th><th>{ctx.s('verdict')}</th><th>{ctx.s('seconds')}</th></tr>"
    return f'<div class="lp-table-wrap" markdown="0"><table class="lp-table"><thead>{head}</thead><tbody>{"".join(rows)}</tbody></table></div>'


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
            families.append((words.strip(), ids))
    columns = sorted({n for _, ids in families for n in ids})
    head = f"<tr><th>{ctx.s('rank_or_size')}</th>{''.join(f'<th>{n}</th>' for n in columns)}</tr>"
    rows = []
    for words, ids in families:
        cells = "".join(f'<td><a href="{ctx.href(ids[n])}">{ctx.results[ids[n]].seconds:.2f}</a></td>' if n in ids else "<td></td>" for n in columns)
        rows.append(f"<tr><th>{_inline_markdown(words)}</th>{cells}</tr>")
    return f'<table class="lp-timing" markdown="0"><thead>{head}</thead><tbody>{"".join(rows)}</tbody></table>'


def _lookup(ctx: PageContext, id: str, line: int) -> Item:
    try:
        return ctx.library[id]
    except KeyError:
        raise RenderError(ctx.page, line, f"unknown id {id!r}") from None


def _render_block(ctx: PageContext, kind: str, body: str, first_line: int) -> str:
    if kind == "timing":
        return _timing_html(ctx, body, first_line)
    entries = []
    for offset, raw in enumerate(body.splitlines()):
        if raw.strip():
            id, _, words = raw.partition("|")
            entries.extend((x, words.strip(), first_line + offset) for x in expand_ids(id.strip()))
    if kind == "table":
        return _table_html(ctx, entries)
    if kind == "claim":
        return "\n\n".join(_item_html(ctx, _lookup(ctx, id, line), line) for id, _, line in entries)
    if kind == "vocabulary":
        rows = []
        for id, words, line in entries:
            item = _lookup(ctx, id, line)
            if not isinstance(item, Definition):
                raise RenderError(ctx.page, line, f"{id} is a {item.kind}, not a symbol")
            rows.append((item, words))
        return _vocabulary_html(ctx, rows)
    out = []
    for id, words, line in entries:
        item = _lookup(ctx, id, line)
        if not isinstance(item, Figure):
            raise RenderError(ctx.page, line, f"{id} is a {item.kind}, not a figure")
        out.append(_figure_html(ctx, item, words, line))
    return "\n\n".join(out)


def render_page(markdown: str, ctx: PageContext) -> tuple[str, list[str]]:
    """Return the page with its blocks and claim links rendered, and the ids it shows."""
    shown = [id for _, id, _ in scan_blocks(markdown)]
    pieces, last = [], 0
    for m in BLOCK.finditer(markdown):
        first = markdown.count("\n", 0, m.start(2)) + 1
        pieces.append(_rewrite_links(markdown[last : m.start()], ctx, markdown.count("\n", 0, last) + 1))
        pieces.append(_render_block(ctx, m.group(1), m.group(2), first))
        last = m.end()
    pieces.append(_rewrite_links(markdown[last:], ctx, markdown.count("\n", 0, last) + 1))
    return "".join(pieces), shown


def _rewrite_links(text: str, ctx: PageContext, first_line: int) -> str:
    def swap(m: re.Match) -> str:
        id = m.group(2)
        if id not in ctx.library.items and id.split("/step-")[0] not in ctx.library.items:
            line = first_line + text.count("\n", 0, m.start())
            raise RenderError(ctx.page, line, f"link to unknown id {id!r}")
        owner = ctx.library.items.get(id) or ctx.library.items[id.split("/step-")[0]]
        words = m.group(1) or _label(owner)
        base = ctx.anchors.get(id) if id in ctx.anchors else ctx.anchors.get(owner.id, "")
        return f"[{words}]({base}#{anchor(id)})"

    return LINK.sub(swap, text)
