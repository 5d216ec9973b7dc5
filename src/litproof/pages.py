"""Page-level finishing touches: ids that do not repeat, and search entries for claims.

Explanation
===========
Markdown's table of contents gives headings ids that are unique among
headings, but it cannot see the ids of claim blocks (they are raw HTML), so a
heading and a claim can share one. :func:`unique_heading_ids` renames such a
heading and its table-of-contents entry. :func:`claim_entries` reads a
finished page and returns one search entry per claim anchor, so that a search
for a claim's id, its number, its name or a word of the sentence that
introduces it lands on the claim itself, not just on the section.
:func:`add_search_entries` appends them to the theme's search index.
"""

from __future__ import annotations

import html
import json
import re
from collections.abc import Iterable, Iterator, Mapping
from html.parser import HTMLParser
from pathlib import Path
from typing import TYPE_CHECKING, TypedDict

if TYPE_CHECKING:
    from mkdocs.structure.toc import AnchorLink

__all__ = [
    "add_search_entries",
    "break_names_at_underscores",
    "claim_entries",
    "figure_alt_in_words",
    "name_search_dialog",
    "unique_code_ids",
    "unique_heading_ids",
]

_ID = re.compile(r'\sid="([^"]+)"')
_HEADING = re.compile(r'<(h[1-6]) id="([^"]+)"')


def _toc_items(toc: Iterable[AnchorLink] | None) -> Iterator[AnchorLink]:
    for item in toc or ():
        yield item
        yield from _toc_items(getattr(item, "children", ()))


def unique_heading_ids(page_html: str, toc: Iterable[AnchorLink] | None = None) -> str:
    """Rename every heading whose id another element also has (``x`` becomes ``x_1``), in the page and its toc."""
    ids = _ID.findall(page_html)
    taken = set(ids)
    renames: dict[str, str] = {}
    for _, id in _HEADING.findall(page_html):
        if ids.count(id) > 1 and id not in renames:
            n = 1
            while f"{id}_{n}" in taken:
                n += 1
            renames[id] = f"{id}_{n}"
            taken.add(renames[id])
    for old, new in renames.items():
        page_html = re.sub(
            rf'(<h[1-6] id="){re.escape(old)}(">.*?href="#){re.escape(old)}"',
            rf'\g<1>{new}\g<2>{new}"',
            page_html,
            count=1,
            flags=re.DOTALL,
        )
        for item in _toc_items(toc):
            if item.id == old:
                item.id = new  # its url is derived from the id
    return page_html


_NAME = re.compile(r"(<code[^>]*>)([A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9]+)+)(</code>)")
_FIGURE = re.compile(
    r'(<figure class="lp-figure"[^>]*>\s*<img [^>]*?alt=")([^"]*)("[^>]*>\s*<figcaption>)(.*?)(</figcaption>)',
    re.DOTALL,
)
_SPOKEN = re.compile(r'<mjx-container[^>]*?aria-label="([^"]*)".*?</mjx-container>', re.DOTALL)


def unique_code_ids(page_html: str) -> str:
    """Give every ``<pre>`` an id of its own.

    The theme names a code block after its nearest id, and a claim holds two.
    """
    count = iter(range(1, 1_000_000))
    return re.sub(r"<pre(?![^>]*\sid=)", lambda m: f'<pre id="lp-code-{next(count)}"', page_html)


def break_names_at_underscores(page_html: str) -> str:
    """Let a long code name such as ``u_eq_g_mul_ratio`` wrap after an underscore, never inside a word."""
    return _NAME.sub(lambda m: m.group(1) + m.group(2).replace("_", "_<wbr>") + m.group(3), page_html)


def figure_alt_in_words(page_html: str) -> str:
    """Give each figure the words of its caption as alt text, each formula read as its spoken form."""

    def swap(m: re.Match) -> str:
        words = _SPOKEN.sub(lambda f: f.group(1), m.group(4))
        words = " ".join(html.unescape(re.sub(r"<[^>]+>", "", words)).split())
        return m.group(1) + html.escape(words, quote=True) + m.group(3) + m.group(4) + m.group(5)

    return _FIGURE.sub(swap, page_html)


_SEARCH_DIALOG = re.compile(r'<div class="md-search" data-md-component="search" role="dialog"(?![^>]*aria-label)')
_SEARCH_INPUT = re.compile(r'<input [^>]*class="md-search__input"[^>]*aria-label="([^"]+)"')


def name_search_dialog(page_html: str) -> str:
    """Give the theme's search dialog an accessible name: the words its own search field is labelled with.

    Examples
    --------
    >>> page = ('<div class="md-search" data-md-component="search" role="dialog">'
    ...         '<input type="text" class="md-search__input" name="query" aria-label="Search">')
    >>> name_search_dialog(page).split(">")[0]
    '<div class="md-search" data-md-component="search" role="dialog" aria-label="Search"'
    """
    field = _SEARCH_INPUT.search(page_html)
    if field is None:
        return page_html
    return _SEARCH_DIALOG.sub(lambda m: f'{m.group(0)} aria-label="{field.group(1)}"', page_html, count=1)


def _words(name: str) -> str:
    return name.replace("_", " ")


def _first_sentence(text: str) -> str:
    text = re.sub(r"\s+", " ", text).strip()
    m = re.match(r"(.+?[.:;!?])(\s|$)", text)
    return m.group(1) if m else text


class _Found(TypedDict):
    """A claim anchor met on the page, with the words around it."""

    id: str
    heading: str
    prose: str
    speech: list[str]


class _Reader(HTMLParser):
    """Walk a finished page: prose paragraphs, headings, spoken formulas and the blocks with a claim anchor."""

    VOID = frozenset(
        {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "track", "wbr"}
    )

    def __init__(self, anchors: set[str]) -> None:
        super().__init__(convert_charrefs=True)
        self.anchors = anchors
        self.stack: list[tuple[str, str | None, bool]] = []  # (tag, claim anchor it opens, is a speech span)
        self.prose: list[str] | None = None
        self.heading: list[str] | None = None
        self.last_prose = self.last_heading = ""
        self.found: list[_Found] = []

    def _open(self) -> list[_Found]:
        ids = {anchor for _, anchor, _ in self.stack if anchor}
        return [e for e in self.found if e["id"] in ids]

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        if tag in self.VOID:
            return
        a = dict(attrs)
        anchor = a.get("id") if a.get("id") in self.anchors else None
        inside = any(x for _, x, _ in self.stack)
        self.stack.append((tag, anchor, tag == "span" and a.get("class") == "lp-speech"))
        if anchor:
            self.found.append({"id": anchor, "heading": self.last_heading, "prose": self.last_prose, "speech": []})
        label = a.get("aria-label")
        if tag == "mjx-container" and label:
            for entry in self._open():
                entry["speech"].append(label + " ")
        if tag == "p" and not inside and not anchor and not a.get("class"):
            self.prose = []
        if re.fullmatch(r"h[1-6]", tag):
            self.heading = []

    def handle_endtag(self, tag: str) -> None:
        if tag in self.VOID or not any(t == tag for t, _, _ in self.stack):
            return
        while self.stack and self.stack.pop()[0] != tag:
            pass
        if tag == "p" and self.prose is not None:
            self.last_prose = " ".join("".join(self.prose).split())
            self.prose = None
        if re.fullmatch(r"h[1-6]", tag) and self.heading is not None:
            self.last_heading = " ".join("".join(self.heading).replace("\u00b6", "").split())
            self.heading = None

    def handle_data(self, data: str) -> None:
        if self.prose is not None:
            self.prose.append(data)
        if self.heading is not None:
            self.heading.append(data)


def claim_entries(page_html: str, url: str, items: Mapping[str, tuple[str, str | None, str]]) -> list[dict[str, str]]:
    """Return a search entry for each claim anchor on the page: id, number and name as the title; the words as text.

    ``items`` maps each anchor on this page to ``(id, label, name)``.
    """
    reader = _Reader(set(items))
    reader.feed(page_html)
    reader.close()
    out = []
    for found in reader.found:
        id, label, name = items[found["id"]]
        title = " ".join(x for x in (label, id, _words(name)) if x)
        speech = " ".join("".join(found["speech"]).split())
        text = " ".join(x for x in (_first_sentence(found["prose"]), found["heading"], speech[:600]) if x)
        out.append({"location": f"{url}#{found['id']}", "title": title, "text": text})
    return out


def add_search_entries(index: Path, entries: list[dict[str, str]]) -> None:
    """Append ``entries`` to the theme's search index, replacing any with the same location."""
    if not index.exists() or not entries:
        return
    data = json.loads(index.read_text(encoding="utf-8"))
    mine = {e["location"] for e in entries}
    data["docs"] = [d for d in data["docs"] if d.get("location") not in mine] + entries
    index.write_text(json.dumps(data, separators=(",", ":")), encoding="utf-8")
