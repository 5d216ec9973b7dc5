"""The built site says what the report says: every badge and step mark, page by page.

Explanation
-----------
``make site`` writes ``site/`` and ``build/report.json`` from one run of the
checker. Anything that reads ``site/`` later (``litproof pdf``, a server)
trusts that the two still agree. :func:`site_problems` checks it: each claim
block's verdict class, its status class and its badge word, and each step
mark's class and title, against the verdict the report records for that id,
and names the page and line of each disagreement, so that a tampered or stale
site is never printed.
"""

from __future__ import annotations

import html
import json
import re
from pathlib import Path
from typing import Any

from .render import anchor
from .verdict import Verdict
from .verdict_words import WORDS, bare, key_of, word

__all__ = ["html_problems", "site_problems"]

_ITEM = re.compile(r'<div class="lp-item lp-(?P<kind>[\w-]+) lp-status-(?P<status>\w+)" id="(?P<anchor>[^"]+)"')
_BADGE = re.compile(r'<span class="lp-badge lp-badge-(?P<cls>\w+)">(?P<word>[^<]*)</span>')
_MARK = re.compile(r'<a class="lp-mark lp-mark-(?P<cls>\w+)" href="#(?P<anchor>[^"]+)" title="(?P<title>[^"]*)"')


def _line(text: str, at: int) -> int:
    return text.count("\n", 0, at) + 1


def _verdicts(report: Path) -> tuple[dict[str, Verdict], dict[str, dict[str, Any]]]:
    """Return the verdict of each id of the report, and each entry, keyed by its page anchor."""
    items = json.loads(report.read_text(encoding="utf-8"))["items"]
    return {anchor(e["id"]): Verdict(e["verdict"]) for e in items}, {anchor(e["id"]): e for e in items}


def _page_problems(
    page: Path, where: str, verdicts: dict[str, Verdict], entries: dict[str, Any], language: str
) -> list[str]:
    return html_problems(page.read_text(encoding="utf-8"), where, verdicts, entries, language)


def html_problems(
    text: str, where: str, verdicts: dict[str, Verdict], entries: dict[str, Any], language: str = "en"
) -> list[str]:
    """Return each badge, status and step mark of one page's HTML that the verdicts contradict, at ``where``:line.

    ``verdicts`` and ``entries`` are keyed by page anchor; an entry has the item's ``id`` and ``as_printed``.
    """
    out = []
    items = list(_ITEM.finditer(text))
    for n, m in enumerate(items):
        at, id_anchor = f"{where}:{_line(text, m.start())}", m.group("anchor")
        verdict = verdicts.get(id_anchor)
        if verdict is None:
            out.append(f"{at}: a block for {id_anchor!r}, which the report does not record")
            continue
        entry, cls = entries[id_anchor], verdict.value.lower()
        status = "printed" if entry.get("as_printed") else cls
        if m.group("status") != status:
            out.append(f"{at}: {entry['id']} is shown with status {m.group('status')}, the report says {status}")
        end = items[n + 1].start() if n + 1 < len(items) else len(text)
        badge = _BADGE.search(text, m.end(), end)
        if badge is None:
            out.append(f"{at}: {entry['id']} is shown with no badge")
            continue
        shown, said = badge.group("cls"), html.unescape(badge.group("word"))
        want = "defined" if verdict == Verdict.DEFINED else cls
        expected = word(language, key_of(verdict))
        if verdict == Verdict.REFUTED and entry.get("as_printed"):
            expected = f"{expected} · {word(language, 'as_printed')}"
        if shown != want or bare(said) != bare(expected):
            out.append(
                f"{where}:{_line(text, badge.start())}: the badge of {entry['id']} is {shown!r} saying {said!r}; "
                f"the report's verdict is {verdict.value} ({expected!r})"
            )
    for m in _MARK.finditer(text):
        at, verdict = f"{where}:{_line(text, m.start())}", verdicts.get(m.group("anchor"))
        if verdict is None:
            out.append(f"{at}: a step mark for {m.group('anchor')!r}, which the report does not record")
            continue
        title, expected = html.unescape(m.group("title")), word(language, key_of(verdict))
        others = [w for k, w in WORDS[language].items() if k != "as_printed" and w != expected and w in title]
        if m.group("cls") != verdict.value.lower() or expected not in title or others:
            step = entries[m.group("anchor")]["id"]
            out.append(
                f"{at}: the mark of {step} is {m.group('cls')!r} titled {title!r}; the report says {verdict.value}"
            )
    return out


def site_problems(site: Path, report: Path, language: str = "en") -> list[str]:
    """Return each badge, status and step mark of the built ``site`` that the ``report`` contradicts, at page:line.

    A site with no claim block at all, or a report that cannot be read, is a problem too.
    """
    try:
        verdicts, entries = _verdicts(report)
    except (OSError, ValueError, KeyError) as exc:
        return [f"{report}: cannot read the report ({type(exc).__name__}: {exc}); run make site"]
    out, blocks = [], 0
    for page in sorted(site.rglob("*.html")):
        where = page.relative_to(site.parent).as_posix() if page.is_relative_to(site.parent) else str(page)
        out += _page_problems(page, where, verdicts, entries, language)
        blocks += len(_ITEM.findall(page.read_text(encoding="utf-8")))
    if not blocks:
        out.append(f"{site}: no page shows a claim block; is this a built site?")
    return out
