"""The claims ledger: every item of the report on one page, by pure functions.

Explanation
===========
A reader of checked mathematics wants one page that lists every statement
with its status, as Lean blueprints give. :func:`ledger_markdown` builds that
page from the entries of ``build/report.json`` (see :func:`litproof.verify.write_report`):
id, paper number, a one-line meaning, verdict, seconds, the page that shows
the item, what it depends on and what uses it. :func:`used_by` turns the
report's ``depends_on`` around; the claim blocks print it too.

Every reader-facing word comes from the ``strings`` mapping (the keys are in
:data:`LEDGER_KEYS`), never from here. The meaning of an item is, first, the
words after ``|`` on the block line that shows it (``var-t1 | the centre of
camera 1``), then the gloss its content module gives it under ``Main
statements`` or ``Main definitions``, then a step's rule.

Examples
--------
>>> entries = [{"id": "d", "depends_on": []}, {"id": "c/step-1", "depends_on": ["d"]}, {"id": "e", "depends_on": ["d"]}]
>>> used_by(entries)
{'d': ['c', 'e']}
>>> owner("c/step-1")
'c'
"""

from __future__ import annotations

import ast
import functools
import html
import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from .library import Library
from .model import Derivation
from .render import KINDS, anchor, expand_ids, scan_fences

__all__ = [
    "CATEGORIES",
    "LEDGER_KEYS",
    "Ledger",
    "category",
    "docstring_glosses",
    "ledger_markdown",
    "meanings",
    "owner",
    "used_by",
]

#: Colours of status, in the order of the legend.
CATEGORIES = ("proved", "printed", "witness", "definition", "departure", "figure", "other")

LEDGER_KEYS = (
    "ledger_title",
    "ledger_intro",
    "ledger_counts",
    "ledger_machine",
    "ledger_pdf",
    "filter_chapter",
    "filter_verdict",
    "filter_all",
    "filter_shown",
    "sort_seconds",
    "number",
    "shown_on",
    "depends_on",
    "cat_proved",
    "cat_printed",
    "cat_witness",
    "cat_departure",
    "cat_definition",
    "cat_figure",
    "cat_other",
    "graph_title",
    "graph_intro",
    "graph_chapters",
    "graph_chapter_title",
    "graph_chapter_intro",
    "graph_phone",
    "graph_legend",
    "graph_external",
    "graph_link",
    "page_ref",
    "ledger_more",
    "pdf_contents",
    "graph_as_list",
    "graph_uses",
)

_INLINE = re.compile(r"(?<!\\)\$([^$\n]+)\$")


def owner(id: str) -> str:
    """Return the derivation that a step id belongs to (any other id: itself)."""
    return id.split("/step-")[0]


def category(entry: Mapping[str, Any]) -> str:
    """Return the status colour of a report entry: proved, printed, witness, departure, definition, figure or other.

    A departure is recorded, not decided: its verdict is DEFINED, as expected, and it has a colour of its own.
    """
    if entry["kind"] in {"variable", "definition"}:
        return "definition"
    if entry["kind"] == "figure":
        return "figure"
    if entry["verdict"] != entry["expected"]:
        return "other"
    if entry["kind"] == "departure":
        return "departure"
    if entry["verdict"] == "PROVED":
        return "proved"
    if entry["verdict"] == "REFUTED":
        return "printed" if entry["as_printed"] else "witness"
    return "other"


def used_by(entries: Iterable[Mapping[str, Any]]) -> dict[str, list[str]]:
    """Return, for every id, the items that depend on it directly (a step counts as its derivation)."""
    out: dict[str, list[str]] = {}
    for entry in entries:
        user = owner(entry["id"])
        for dep in entry["depends_on"]:
            if dep != user and user not in out.setdefault(dep, []):
                out[dep].append(user)
    return out


def docstring_glosses(source: str, known: Iterable[str]) -> dict[str, str]:
    r"""Return ``{id: gloss}`` from the ``Main definitions`` and ``Main statements`` of a module docstring.

    A bullet names ids (a ``*`` matches any ending) and then says what they are.

    >>> doc = (
    ...     "T.\n\nMain statements\n---------------\n"
    ...     "* eq-1, eq-2   the projection (1); x is printed wrongly\n* lc-k*   rank by rank\n"
    ... )
    >>> docstring_glosses(repr(doc), ["eq-1", "eq-2", "lc-k3", "x"])
    {'eq-1': 'the projection (1)', 'eq-2': 'the projection (1)', 'lc-k3': 'rank by rank'}
    """
    try:
        doc = ast.get_docstring(ast.parse(source)) or ""
    except SyntaxError:
        return {}
    known = list(known)
    out: dict[str, str] = {}
    section = False
    bullets: list[str] = []
    for line in doc.splitlines():
        if line.strip() in {"Main definitions", "Main statements"}:
            section = True
        elif line.strip() and not line.startswith((" ", "*", "-")):
            section = False
        elif section and line.startswith("* "):
            bullets.append(line[2:].strip())
        elif section and line.startswith("  ") and bullets:
            bullets[-1] += " " + line.strip()
    for bullet in bullets:
        ids, rest = _split_ids(bullet, set(known))
        gloss = re.sub(r"^\w+ : ", "", rest).strip()
        # a clause that names other ids ("; eq-2-v-as-printed REFUTED") is about them, not about these
        gloss = "; ".join(
            part
            for part in gloss.split("; ")
            if not any(re.search(rf"(?<![\w-]){re.escape(k)}(?![\w-])", part) for k in known)
        )
        if not gloss:
            continue
        for pattern in ids:
            regex = re.compile(re.escape(pattern).replace(r"\*", r"[^/]*") + r"\Z")
            for id in known:
                if regex.match(id):
                    out.setdefault(id, gloss)
    return out


def _split_ids(bullet: str, known: set[str]) -> tuple[list[str], str]:
    """Split ``"eq-1, eq-2   the projection"`` into the ids and the words."""
    m = re.match(r"((?:[\w.*{}-]+(?: \(\S+\))?,\s*)*[\w.*{}-]+)(?:\s{2,}|\s*$)(.*)", bullet)
    if not m:
        return [], bullet
    ids = [re.sub(r" \(\S+\)$", "", x.strip()) for x in m.group(1).split(",")]
    return [x for x in ids if x in known or "-" in x or "*" in x], m.group(2)


@functools.lru_cache(maxsize=32)
def _module_source(path: str) -> str:
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except OSError:
        return ""


def _block_meanings(pages: Mapping[str, str], out: dict[str, str]) -> None:
    """Add to ``out`` the words after ``|`` on the block lines of the pages (a timing block's are no meaning)."""
    for text in pages.values():
        for fence in scan_fences(text):  # the renderer's own reader: any depth, backticks or tildes
            if fence.kind not in KINDS or fence.kind == "timing":
                continue
            for raw in fence.body.splitlines():
                ids, sep, words = raw.partition("|")
                if sep and words.strip():
                    for id in expand_ids(ids.strip()):
                        out.setdefault(id, words.strip())


def meanings(library: Library, pages: Mapping[str, str]) -> dict[str, str]:
    """Return a one-line meaning for every item that has one, from the pages first, then the content."""
    out: dict[str, str] = {}
    _block_meanings(pages, out)
    files: dict[str, list[str]] = {}
    for item in library:
        files.setdefault(item.source.file, []).append(item.id)
    for path, ids in files.items():
        for id, gloss in docstring_glosses(_module_source(path), ids).items():
            out.setdefault(id, gloss)
    for item in library:
        if isinstance(item, Derivation):
            for n, step in enumerate(item.steps, start=1):
                if step.rule:
                    out.setdefault(f"{item.id}/step-{n}", step.rule)
    return out


@dataclass
class Ledger:
    """What the ledger page needs besides the report: words, links and page titles."""

    strings: Mapping[str, str]
    href: Callable[[str], str | None]
    """The link to an item's anchor from the ledger page, or None if no page shows it."""
    page_title: Mapping[str, str] = field(default_factory=dict)
    """The nav title of each page, by source path."""
    page_href: Mapping[str, str] = field(default_factory=dict)
    """The link to each page from the ledger page, by source path."""
    meaning: Mapping[str, str] = field(default_factory=dict)
    links: Mapping[str, str] = field(default_factory=dict)
    """Links to the graphs, the report, its schema and the PDF, by name."""

    def s(self, key: str, **kw: Any) -> str:
        """Return the reader-facing string ``key``, formatted."""
        return self.strings[key].format(**kw) if kw else self.strings[key]


def _inline(text: str) -> str:
    """Escape ``text`` for HTML; ``$...$`` becomes a math span for the build-time renderer."""
    parts, last = [], 0
    for m in _INLINE.finditer(text):
        parts.append(html.escape(text[last : m.start()]))
        tex = html.escape("\\(" + m.group(1) + "\\)", quote=False)
        parts.append(f'<span class="arithmatex">{tex}</span>')
        last = m.end()
    parts.append(html.escape(text[last:]))
    return "".join(parts)


def _id_links(ledger: Ledger, ids: Iterable[str], keep: int = 6) -> str:
    """Links to the ids; past ``keep`` of them, the rest fold into a drawer that says how many."""
    ids = list(ids)
    if len(ids) > keep + 2:
        more = ledger.s("ledger_more", n=len(ids) - keep)
        rest = _id_links(ledger, ids[keep:], keep=len(ids))
        return f"{_id_links(ledger, ids[:keep])}<details><summary>{more}</summary>{rest}</details>"
    out = []
    for id in ids:
        url = ledger.href(id)
        text = html.escape(id)
        out.append(f'<a href="{html.escape(url)}">{text}</a>' if url else text)
    return ", ".join(out)


def _chapter_of(entry: Mapping[str, Any], chapter_page: Mapping[str, str]) -> str:
    return chapter_page.get(entry["chapter"], "")


def chapter_pages(entries: Iterable[Mapping[str, Any]]) -> dict[str, str]:
    """Return, for each content chapter, the page that shows most of its items."""
    votes: dict[str, dict[str, int]] = {}
    for e in entries:
        if e.get("shown_on"):
            tally = votes.setdefault(e["chapter"], {})
            tally[e["shown_on"]] = tally.get(e["shown_on"], 0) + 1
    return {ch: max(tally, key=lambda p: tally[p]) for ch, tally in votes.items()}


def ledger_rows(report: Mapping[str, Any], ledger: Ledger) -> list[str]:
    """Return one ``<tr>`` per report item, in the report's order."""
    entries = report["items"]
    users = used_by(entries)
    chapter_page = chapter_pages(entries)
    rows = []
    for e in entries:
        id, cat = e["id"], category(e)
        url = ledger.href(id)
        name = f'<a href="{html.escape(url)}">{html.escape(id)}</a>' if url else html.escape(id)
        # a departure is shown in the errata chapter, not on a page of its own: name the chapter it belongs to
        page = e.get("shown_on") or (chapter_page.get(e["chapter"], "") if e["kind"] == "departure" else "")
        shown = (
            f'<a href="{html.escape(ledger.page_href[page])}">{html.escape(ledger.page_title.get(page, page))}</a>'
            if page in ledger.page_href
            else "—"
        )
        deps = [d for d in e["depends_on"] if d != owner(id)]
        step = ' class="lp-ledger-step"' if e["kind"] == "step" else ""
        cells = [
            ("item", "lp-ledger-id", name),
            ("number", "lp-ledger-number", html.escape(e["label"] or "")),
            ("meaning", "lp-ledger-meaning", _inline(ledger.meaning.get(id, ""))),
            ("verdict", "", f'<span class="lp-ledger-cat lp-cat-{cat}">{html.escape(ledger.s("cat_" + cat))}</span>'),
            ("seconds", "lp-ledger-seconds", f"{e['seconds']:.2f}"),
            ("shown_on", "lp-ledger-page", shown),
            ("depends_on", "lp-ledger-ids", _id_links(ledger, deps)),
            ("used_by", "lp-ledger-ids", _id_links(ledger, users.get(id, []))),
        ]
        tds = "".join(
            f'<td class="{cls}" data-label="{html.escape(ledger.s(key))}">{body}</td>' for key, cls, body in cells
        )
        data = (
            f'data-chapter="{html.escape(_chapter_of(e, chapter_page))}" '
            f'data-category="{cat}" data-seconds="{e["seconds"]}"'
        )
        rows.append(f'<tr id="ledger-{anchor(id)}" {data}{step}>{tds}</tr>')
    return rows


def _filter_form(report: Mapping[str, Any], ledger: Ledger) -> str:
    """Return the chapter and verdict filters, hidden until the script shows them (without it, every row shows)."""
    chapter_page = chapter_pages(report["items"])
    pages = [p for p in ledger.page_title if p in set(chapter_page.values())]
    cats = [c for c in CATEGORIES if any(category(e) == c for e in report["items"])]
    chapters = "".join(f'<option value="{html.escape(p)}">{html.escape(ledger.page_title[p])}</option>' for p in pages)
    verdicts = "".join(f'<option value="{c}">{html.escape(ledger.s("cat_" + c))}</option>' for c in cats)
    return (
        '<form class="lp-ledger-filter" hidden>'
        f'<label>{ledger.s("filter_chapter")} <select name="chapter">'
        f'<option value="">{ledger.s("filter_all")}</option>{chapters}</select></label> '
        f'<label>{ledger.s("filter_verdict")} <select name="category">'
        f'<option value="">{ledger.s("filter_all")}</option>{verdicts}</select></label> '
        f'<button type="button" class="lp-ledger-sort" aria-pressed="false">{ledger.s("sort_seconds")}</button> '
        f'<output class="lp-ledger-shown" data-template="{html.escape(ledger.s("filter_shown"))}"></output>'
        "</form>"
    )


def ledger_markdown(report: Mapping[str, Any], ledger: Ledger) -> str:
    """Return the Markdown of the ledger page: title, counts, links, filters and the table."""
    entries = report["items"]
    counts = {c: sum(1 for e in entries if category(e) == c) for c in CATEGORIES}
    summary = ledger.s("ledger_counts", total=len(entries), **counts)
    seconds = sum(e["seconds"] for e in entries if e["kind"] != "derivation")
    head = "".join(
        f"<th>{ledger.s(k)}</th>"
        for k in ("item", "number", "meaning", "verdict", "seconds", "shown_on", "depends_on", "used_by")
    )
    body = "".join(ledger_rows(report, ledger))
    table = (
        '<div class="lp-ledger-wrap" markdown="0"><table class="lp-ledger">'
        f"<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table></div>"
    )
    links = ledger.links
    return "\n\n".join(
        [
            "---\nhide:\n  - toc\n---",
            f"# {ledger.s('ledger_title')}",
            ledger.s("ledger_intro", graph=links.get("graph", ""), seconds=f"{seconds:.0f}"),
            summary,
            ledger.s("ledger_machine", report=links.get("report", ""), schema=links.get("schema", "")),
            ledger.s("ledger_pdf", pdf=links.get("pdf", "")),
            f'<div markdown="0">{_filter_form(report, ledger)}</div>',
            table,
            "",
        ]
    )
