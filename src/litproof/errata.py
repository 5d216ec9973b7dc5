"""Pure functions for the errata chapter and the sentence-by-sentence reading.

Explanation
===========
Two block kinds are rendered here, so that neither page can drift from the
items it reports on:

* an ``errata`` block lists the paper's sections, one ``section-id | heading``
  per line, and is replaced by one entry for every item kept as printed (its
  title in words, the item's ``doc``; the printed statement, REFUTED with its
  counterexample, beside the PROVED correction) and for every
  :class:`~litproof.model.Departure` (what is printed, what the notes use
  instead, and why), grouped by section. A line ``section-id | heading | table.yaml``
  adds, after that section's entries, a table of the slips no item can carry
  (a misspelling, a missing word), rows ``at, line, printed, correct`` (``note``
  optional), ``line`` being where the words stand in the paper's plain text;
* a ``sentences`` block names a YAML table on its first line (paper location,
  what it says, the ids that check it, a status), followed by the same
  ``section-id | heading`` lines, and is replaced by that table.

:func:`back_links` gives every item that an entry concerns a link to it, so a
reader can go both ways. All reader-facing words come from the page's strings
(keys in :data:`STRING_KEYS`); the section headings come from the page itself.
"""

from __future__ import annotations

import html
import re
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml
from sympy import Basic

from .library import Library
from .model import Claim, Definition, Departure, Derivation, Item, Relation
from .printing import paper_latex

if TYPE_CHECKING:
    from .render import PageContext

__all__ = [
    "ERRATA_KEY",
    "STATUSES",
    "STRING_KEYS",
    "back_links",
    "editorial_misquotes",
    "entry_anchor",
    "errata_items",
    "load_editorial",
    "load_reading",
    "reading_problems",
    "render_block",
    "section_of",
    "shown_lines",
    "shown_relations",
]

#: the key under which a page's anchors hold the errata page (a pseudo-id: never a real item id)
ERRATA_KEY = "@errata"
STATUSES = ("checked", "corrected", "departure", "prose")
STRING_KEYS = (
    "errata_printed",
    "errata_corrected",
    "errata_used",
    "errata_why",
    "errata_used_in",
    "errata_see",
    "reading_at",
    "reading_says",
    "reading_ids",
    "reading_status",
    *(f"status_{s}" for s in STATUSES),
    "editorial_at",
    "editorial_line",
    "editorial_lines",
    "editorial_printed",
    "editorial_correct",
)


def entry_anchor(id: str) -> str:
    """Return the HTML anchor of the errata entry for item ``id``."""
    from .render import anchor

    return "errata-" + anchor(id)


def section_of(item: Item) -> str:
    """Return the paper section an errata item belongs to: a departure's own, else its chapter."""
    return item.section if isinstance(item, Departure) else item.chapter


def errata_items(library: Library) -> list[Item]:
    """Return every item the errata chapter must show: the as-printed statements and the departures."""
    return [x for x in library if x.as_printed or isinstance(x, Departure)]


# -- the errata chapter ------------------------------------------------------------------


def _words(ctx: PageContext, key: str) -> str:
    from .render import RenderError

    if key not in ctx.strings:
        raise RenderError(
            ctx.page, 0, f"the strings lack {key!r}; add it (every key of litproof.errata.STRING_KEYS is needed)"
        )
    return ctx.strings[key]


def _formula(value: Any, display: bool = True) -> str:
    """Print a departure's ``printed`` or ``used`` field: words, a SymPy object or a relation."""
    from .render import _inline_markdown, _math, _relation

    if isinstance(value, Relation):
        return _math(_relation(value), display=display)
    if isinstance(value, Basic):
        return _math(paper_latex(value), display=display)
    return f"<p>{_inline_markdown(str(value))}</p>"


def shown_lines(item: Derivation) -> list[tuple[Basic | None, str, Basic, Basic | None]]:
    """Return the lines the errata chapter prints for a derivation: ``(left, op, right, factor)``.

    ``left`` is None where a line goes on from the right side of the line above; ``factor`` is the
    nonzero factor the line multiplies by, if any. A chain whose steps all say ``=`` and none has a
    factor is shown by its first and last expressions, a consequence of its checked steps. Any other
    chain is shown whole, a step with a factor on a line of its own, ``factor * previous = ...``, as
    on the chapter page: there ``start = last`` is not what was checked (and can be false).
    """
    from sympy import Mul

    if all(s.factor is None and s.op == "=" for s in item.steps):
        return [(item.start, "=", item.steps[-1].expr, None)]
    lines: list[tuple[Basic | None, str, Basic, Basic | None]] = []
    previous = item.start
    for n, step in enumerate(item.steps):
        if step.factor is not None:
            left: Basic | None = Mul(step.factor, previous, evaluate=False)
        else:
            left = item.start if n == 0 else None
        lines.append((left, step.op, step.expr, step.factor))
        previous = step.expr
    return lines


def shown_relations(item: Derivation) -> list[tuple[Relation, tuple[Relation, ...]]]:
    """Return what :func:`shown_lines` asserts: one ``(relation, extra hypotheses)`` per printed line.

    A line without a left side goes on from the line above; a line with a factor holds where the
    factor is nonzero. Each is a statement the checker can decide (tests/test_errata.py does).
    """
    from sympy import S

    out: list[tuple[Relation, tuple[Relation, ...]]] = []
    previous: Basic = item.start
    for left, op, right, factor in shown_lines(item):
        extra = (Relation(factor, "!=", S.Zero),) if factor is not None else ()
        out.append((Relation(previous if left is None else left, op, right), extra))
        previous = right
    return out


def _statement(item: Item) -> str:
    """Return the displayed statement of a claim, a derivation (see :func:`shown_lines`) or a definition."""
    from .render import RELATIONS, _math, _relation

    if isinstance(item, Claim):
        return _math(_relation(item.statement), display=True)
    if isinstance(item, Derivation):
        from .render import _width

        lines = shown_lines(item)
        if len(lines) == 1:
            left, op, right, _ = lines[0]
            return _math(f"{paper_latex(left)} {RELATIONS[op]} {paper_latex(right)}", display=True)
        rows = []
        for left, op, right, _ in lines:
            lhs, rhs = (paper_latex(left) if left is not None else ""), paper_latex(right)
            # a long left side stands on its own line, as on the chapter page
            lead = f"& {lhs} \\\\ " if lhs and _width(lhs) + _width(rhs) > 40 else lhs
            rows.append(f"{lead} &{RELATIONS[op]} {rhs}")
        return _math(r"\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}", display=True)
    if isinstance(item, Definition) and item.expr is not None:
        return _math(f"{paper_latex(item.symbol)} := {paper_latex(item.expr)}", display=True)
    return ""


def _title(item: Item) -> str:
    """Return what a link to ``item`` shows: a departure's title, an as-printed item's doc, else its label or id."""
    if isinstance(item, Departure) and item.title:
        return item.title
    if item.as_printed and item.doc:
        return item.doc
    return item.label or item.id


def _link(ctx: PageContext, id: str) -> str:
    item = ctx.library[id]
    text = html.escape(_title(item))
    href = _entry_href(ctx, id) if isinstance(item, Departure) else ctx.href(id)
    return f'<a href="{href}">{text}</a>'


def _entry_href(ctx: PageContext, id: str) -> str:
    return ctx.anchors.get(ERRATA_KEY, "") + "#" + entry_anchor(id)


def _users(library: Library, ids: Iterable[str]) -> list[str]:
    """Return the derivations whose steps cite one of ``ids``: where the notes use them."""
    wanted = set(ids)
    return [x.id for x in library if isinstance(x, Derivation) and any(wanted & set(s.by) for s in x.steps)]


def _used_in(ctx: PageContext, ids: list[str]) -> str:
    links = ", ".join(_link(ctx, i) for i in dict.fromkeys(ids) if i in ctx.library.items)
    return f'<p class="lp-errata-used-in">{_words(ctx, "errata_used_in")} {links}</p>' if links else ""


def _printed_entry(ctx: PageContext, item: Item, line: int) -> str:
    from .render import RenderError, _badge, _checked, _conditions, _counterexample

    result = _checked(ctx, item, line)
    if not item.corrects or item.corrects not in ctx.library.items:
        raise RenderError(ctx.page, line, f"{item.id} is kept as printed but names no correction (corrects=...)")
    if not item.doc:
        raise RenderError(
            ctx.page,
            line,
            f"{item.id} ({item.source.relative}:{item.source.line}) is kept as printed but has no title in words: "
            "give it doc=...",
        )
    fixed = ctx.library[item.corrects]
    fixed_result = _checked(ctx, fixed, line)
    printed = (
        '<div class="lp-errata-printed"><p class="lp-errata-side">'
        f"{_words(ctx, 'errata_printed')} {_badge(ctx, item, result)}</p>"
        f"{_statement(item)}{_conditions(ctx, item)}{_counterexample(ctx, result)}</div>"
    )
    corrected = (
        '<div class="lp-errata-corrected"><p class="lp-errata-side">'
        f"{_words(ctx, 'errata_corrected')} {_badge(ctx, fixed, fixed_result)}</p>"
        f"{_statement(fixed)}{_conditions(ctx, fixed)}</div>"
    )
    used = _used_in(ctx, [item.id, fixed.id, *_users(ctx.library, [fixed.id])])
    # a correction shown as a whole chain is too wide for half the column: the two sides stack
    wide = " lp-errata-wide" if isinstance(fixed, Derivation) and len(shown_lines(fixed)) > 1 else ""
    return _entry_shell(item, f'<div class="lp-errata-pair{wide}">{printed}{corrected}</div>{used}')


def _departure_entry(ctx: PageContext, item: Departure, line: int) -> str:
    from .render import RenderError

    missing = [u for u in item.uses if u not in ctx.library.items]
    if missing:
        raise RenderError(ctx.page, line, f"departure {item.id} uses unknown ids {missing}")
    rows = (
        '<div class="lp-errata-pair"><div class="lp-errata-printed">'
        f'<p class="lp-errata-side">{_words(ctx, "errata_printed")}</p>{_formula(item.printed)}</div>'
        '<div class="lp-errata-corrected">'
        f'<p class="lp-errata-side">{_words(ctx, "errata_used")}</p>{_formula(item.used)}</div></div>'
        f'<p class="lp-errata-why"><strong>{_words(ctx, "errata_why")}</strong> '
        f"{_formula(item.why, display=False)[3:-4]}</p>"
    )
    return _entry_shell(item, rows + _used_in(ctx, list(item.uses)))


def _entry_shell(item: Item, inner: str) -> str:
    title = html.escape(_title(item))
    kind = "departure" if isinstance(item, Departure) else "printed"
    label = f'<span class="lp-errata-label">{html.escape(item.label)}</span> ' if item.label else ""
    return (
        f'<div class="lp-errata-entry lp-errata-{kind}" id="{entry_anchor(item.id)}" markdown="0">'
        f'<p class="lp-errata-title"><a class="lp-anchor" href="#{entry_anchor(item.id)}">{title}</a> '
        f'{label}<code class="lp-name">{html.escape(item.id)}</code></p>{inner}</div>'
    )


def _sections(ctx: PageContext, body: str, first_line: int, skip: int = 0) -> list[tuple[str, str, int, str]]:
    """Return ``(key, heading, line, table)`` for each line ``key | heading`` or ``key | heading | table.yaml``."""
    from .render import RenderError

    out = []
    for offset, raw in enumerate(body.splitlines()):
        if offset < skip or not raw.strip():
            continue
        key, bar, rest = raw.partition("|")
        words, _, table = rest.partition("|")
        if not bar:
            raise RenderError(ctx.page, first_line + offset, "a section line reads `section-id | heading`")
        out.append((key.strip(), words.strip(), first_line + offset, table.strip()))
    return out


EDITORIAL_FIELDS = ("at", "line", "printed", "correct")
EDITORIAL_COLUMNS = ("at", "printed", "correct")


def load_editorial(path: str | Path) -> list[dict[str, Any]]:
    """Load a table of editorial slips: a YAML list of rows ``at, line, printed, correct`` (``note`` optional).

    ``line`` is the line of the paper's plain text where the printed words stand, or a list of lines when
    the row quotes pieces (joined by "…") from several.
    """
    rows = yaml.safe_load(Path(path).read_text(encoding="utf-8")) or []
    if not isinstance(rows, list) or not all(isinstance(r, dict) for r in rows):
        raise ValueError(f"{path}: the table of editorial slips is a list of rows")
    problems = [
        f"row {n} ({row.get('at', '?')}): no {key!r}"
        for n, row in enumerate(rows, start=1)
        for key in EDITORIAL_FIELDS
        if not row.get(key)
    ]
    for n, row in enumerate(rows, start=1):
        if "line" in row and not _editorial_lines(row["line"]):
            problems.append(f"row {n} ({row.get('at', '?')}): 'line' is a line number or a list of them")
    if problems:
        raise ValueError(f"{path}: " + "; ".join(problems))
    return rows


def _editorial_lines(value: Any) -> list[int]:
    """Return the lines of an editorial row's ``line`` field (one number or a list), or ``[]`` if malformed."""
    lines = value if isinstance(value, list) else [value]
    if not lines or not all(isinstance(n, int) and not isinstance(n, bool) and n >= 1 for n in lines):
        return []
    return lines


def _plain(text: str) -> str:
    """Return ``text`` as read: no Markdown emphasis or math delimiters, and single spaces."""
    return " ".join(text.replace("$", "").replace("*", "").split())


def editorial_misquotes(rows: list[dict[str, Any]], paper: str) -> list[str]:
    r"""Return one located message for each quoted piece of ``rows`` that is not on the line it names.

    ``paper`` is the paper's plain text; a row's ``printed`` is split at "…" and each piece must stand
    (up to Markdown emphasis, math delimiters and spacing) on one of the row's lines.

    Examples
    --------
    >>> editorial_misquotes([{"at": "x", "line": 2, "printed": "два … три"}], "один\nдва *три*\n")
    []
    >>> editorial_misquotes([{"at": "x", "line": 1, "printed": "два"}], "один\nдва\n")
    ["row 1 (x): 'два' is not on line 1 of the paper"]
    """
    text = paper.splitlines()
    out = []
    for n, row in enumerate(rows, start=1):
        lines = _editorial_lines(row.get("line"))
        for piece in (p.strip() for p in str(row.get("printed", "")).split("…")):
            if piece and not any(0 < k <= len(text) and _plain(piece) in _plain(text[k - 1]) for k in lines):
                where = ", ".join(map(str, lines)) or "?"
                out.append(f"row {n} ({row.get('at', '?')}): {piece!r} is not on line {where} of the paper")
    return out


def _lang(text: str) -> str:
    """Return the ``lang`` attribute of a quotation: Russian if it has a Cyrillic letter, else none (a Latin title)."""
    return ' lang="ru"' if re.search("[А-Яа-яЁё]", text) else ""


def _editorial_table(ctx: PageContext, path: str, line: int) -> str:
    """Return the table of the slips in ``path`` (a misspelling, a missing word): as printed, and the right form."""
    from .render import RenderError, _inline_markdown

    try:
        rows = load_editorial(path)
    except (OSError, ValueError, yaml.YAMLError) as exc:
        raise RenderError(ctx.page, line, f"cannot read the table of editorial slips {path!r}: {exc}") from None
    head = "".join(f"<th>{_words(ctx, 'editorial_' + k)}</th>" for k in EDITORIAL_COLUMNS)
    body = []
    for row in rows:
        note = f'<div class="lp-reading-why">{_inline_markdown(str(row["note"]))}</div>' if row.get("note") else ""
        lines = _editorial_lines(row["line"])
        key = "editorial_line" if len(lines) == 1 else "editorial_lines"
        where = f'<div class="lp-editorial-line">{_words(ctx, key)} {", ".join(map(str, lines))}</div>'
        body.append(
            f"<tr><td>{_inline_markdown(str(row['at']))}{where}</td>"
            f"<td{_lang(str(row['printed']))}>{html.escape(str(row['printed']))}</td>"
            f"<td>{_inline_markdown(str(row['correct']))}{note}</td></tr>"
        )
    return (
        '<div class="lp-table-wrap" markdown="0"><table class="lp-table lp-reading lp-editorial">'
        f"<thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table></div>"
    )


def render_errata(ctx: PageContext, body: str, first_line: int) -> str:
    """Return the errata chapter: every as-printed statement and departure, grouped by section."""
    from .render import RenderError, _inline_markdown

    sections = _sections(ctx, body, first_line)
    known = {key for key, _, _, _ in sections}
    items = errata_items(ctx.library)
    stray = [x.id for x in items if section_of(x) not in known]
    if stray:
        raise RenderError(
            ctx.page, first_line, f"errata items in no listed section: {stray}; add their sections to the block"
        )
    out = []
    for key, words, line, table in sections:
        entries = [x for x in items if section_of(x) == key]
        html_entries = [
            _departure_entry(ctx, x, line) if isinstance(x, Departure) else _printed_entry(ctx, x, line)
            for x in entries
        ]
        if table:
            html_entries.append(_editorial_table(ctx, table, line))
        out.append(f'<h2 id="errata-section-{html.escape(key)}">{_inline_markdown(words)}</h2>' + "".join(html_entries))
    return "\n\n".join(out)


# -- back links ----------------------------------------------------------------------------


def back_links(ctx: PageContext, item: Item) -> str:
    """Return links from ``item`` to the errata entries that concern it (empty without an errata page)."""
    if ERRATA_KEY not in ctx.anchors:
        return ""
    ids = [item.id] if item.as_printed else []
    ids += [x.id for x in ctx.library if x.as_printed and x.corrects == item.id]
    ids += [x.id for x in ctx.library if isinstance(x, Departure) and item.id in x.uses]
    if not ids:
        return ""
    links = ", ".join(
        f'<a href="{_entry_href(ctx, i)}">{html.escape(_title(ctx.library[i]))}</a>' for i in dict.fromkeys(ids)
    )
    return f'<p class="lp-errata-back">{_words(ctx, "errata_see")} {links}</p>'


# -- the reading, sentence by sentence --------------------------------------------------------


def load_reading(path: str | Path) -> list[dict[str, Any]]:
    """Load the reading table: a YAML list of rows ``at, section, says, ids, status`` (``eq``, ``why`` optional)."""
    rows = yaml.safe_load(Path(path).read_text(encoding="utf-8")) or []
    if not isinstance(rows, list):
        raise ValueError(f"{path}: the reading table is a list of rows")
    return rows


def reading_problems(rows: list[dict[str, Any]], library: Library) -> list[str]:
    """Return what is wrong with the reading table: unknown ids, bad statuses, missing reasons."""
    problems = []
    for n, row in enumerate(rows, start=1):
        where = f"row {n} ({row.get('at', '?')})"
        for key in ("at", "section", "says", "status"):
            if not row.get(key):
                problems.append(f"{where}: no {key!r}")
        status = row.get("status")
        if status not in STATUSES:
            problems.append(f"{where}: status {status!r} is not one of {STATUSES}")
        ids = row.get("ids") or []
        problems += [f"{where}: unknown id {i!r}" for i in ids if i not in library.items]
        if status in ("checked", "corrected") and not ids:
            problems.append(f"{where}: a {status} row names the ids that check it")
        if status == "prose" and not row.get("why"):
            problems.append(f"{where}: a prose-only row says why it is not checked")
        if status == "corrected" and not any(library.items[i].as_printed for i in ids if i in library.items):
            problems.append(f"{where}: a corrected row names the statement kept as printed")
        if status == "departure" and not any(isinstance(library.items.get(i), Departure) for i in ids):
            problems.append(f"{where}: a departure row names the departure")
    return problems


def render_sentences(ctx: PageContext, body: str, first_line: int) -> str:
    """Return the reading table, one section at a time."""
    from .render import RenderError, _inline_markdown

    path = body.strip().splitlines()[0].strip() if body.strip() else ""
    try:
        rows = load_reading(path)
    except (OSError, ValueError, yaml.YAMLError) as exc:
        raise RenderError(ctx.page, first_line, f"cannot read the reading table {path!r}: {exc}") from None
    problems = reading_problems(rows, ctx.library)
    if problems:
        raise RenderError(ctx.page, first_line, "; ".join(problems))
    sections = _sections(ctx, body, first_line, skip=1)
    stray = sorted({r["section"] for r in rows} - {k for k, _, _, _ in sections})
    if stray:
        raise RenderError(ctx.page, first_line, f"reading rows in no listed section: {stray}")
    head = (
        f"<tr><th>{_words(ctx, 'reading_at')}</th><th>{_words(ctx, 'reading_says')}</th>"
        f"<th>{_words(ctx, 'reading_ids')}</th><th>{_words(ctx, 'reading_status')}</th></tr>"
    )
    out = []
    for key, words, _, _ in sections:
        body_rows = []
        for row in (r for r in rows if r["section"] == key):
            ids = ", ".join(_link(ctx, i) for i in row.get("ids") or [])
            why = f'<div class="lp-reading-why">{_inline_markdown(row["why"])}</div>' if row.get("why") else ""
            status = row["status"]
            body_rows.append(
                f'<tr class="lp-reading-{status}"><td>{_inline_markdown(str(row["at"]))}</td>'
                f"<td>{_inline_markdown(row['says'])}</td><td>{ids}</td>"
                f'<td><span class="lp-reading-status">{_words(ctx, "status_" + status)}</span>{why}</td></tr>'
            )
        table = (
            '<div class="lp-table-wrap" markdown="0"><table class="lp-table lp-reading">'
            f"<thead>{head}</thead><tbody>{''.join(body_rows)}</tbody></table></div>"
        )
        out.append(f'<h2 id="reading-section-{html.escape(key)}">{_inline_markdown(words)}</h2>{table}')
    return "\n\n".join(out)


def render_block(ctx: PageContext, kind: str, body: str, first_line: int) -> str:
    """Render an ``errata`` or ``sentences`` block (the dispatch :mod:`litproof.render` calls)."""
    return render_errata(ctx, body, first_line) if kind == "errata" else render_sentences(ctx, body, first_line)


def renderers() -> dict[str, Callable[..., str]]:
    """Return this module's blocks and back links, for :class:`~litproof.render.PageContext`'s ``hooks``."""
    return {"block:errata": render_block, "block:sentences": render_block, "back_links": back_links}
