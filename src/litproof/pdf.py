"""The PDF edition: the built site's chapters, in nav order, printed by Chromium.

Explanation
===========
:func:`book_html` joins the article of every page named in the nav (the built
HTML, so the math is already MathJax's SVG and the figures are the site's)
into one document: a title page, a table of contents, then one chapter per
page, each starting on a new page. Links between chapters become links inside
the document; every proof drawer is opened; ids that two pages share are made
unique. :func:`build_pdf` prints it with Chromium through Playwright, reads
back with pypdf the page that each chapter and each linked item landed on, and
prints again with those numbers in the table of contents and after each link
to another chapter, until the numbers stand still. Given a file to remember
them in, it starts from the numbers the last print settled on: when nothing
that moves a page has changed, one print is enough (the numbers are still read
back and must stand still).

Chromium prints the paper's equation numbers inside the formulas' SVG, as
vectors. So that they can also be searched and copied, each one gets an
invisible text twin laid over it (as a scanned book's text layer is), and so
does each formula: its accessible name (the words a screen reader says, the
web page's ``aria-label``), in small transparent type across its middle, so
that a reader's search for "fundamental" or "bold F" lands on the formulas too.

The pages number the definitions their formulas draw from (glyphs, groups of
glyphs) each from one, so one id names different drawings on different pages;
:func:`book_html` gives each chapter's definitions their own names in the book
and points its ``<use>`` elements at them, sharing only a definition that is
the same drawing as the one the book already holds under that id. After the
last print, pypdf writes the document's title, subject and language, and puts
back the spaces Chromium drops from a bookmark whose heading wrapped.
"""

from __future__ import annotations

import contextlib
import html
import json
import re
import time
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any
from urllib.parse import urljoin, urlsplit

from ._browser import chromium as default_chromium
from ._files import write_atomically

if TYPE_CHECKING:
    from playwright.sync_api import Browser

__all__ = ["Chapter", "PdfResult", "book_html", "build_pdf", "load_chapters"]

_ARTICLE = re.compile(r'<article class="md-content__inner md-typeset">(.*?)</article>', re.DOTALL)
_HEADERLINK = re.compile(r'<a class="headerlink"[^>]*>.*?</a>', re.DOTALL)
_ID = re.compile(r'\bid="([^"]+)"')
_DEFS = re.compile(r'<svg class="lp-glyphs"[^>]*><defs>(.*?)</defs></svg>', re.DOTALL)
_DEF = re.compile(r'<path id="([^"]+)"[^>]*>(?:</path>)?|<g id="([^"]+)">(?:(?!<g[ >]).)*?</g>', re.DOTALL)
_REF = re.compile(r'(<use\b[^>]*?\bhref="#|url\(#)([^")]+)')  # what a drawing uses (links are _HREF's)
_HREF = re.compile(r'<a ([^>]*?)href="([^"]*)"([^>]*)>(.*?)</a>', re.DOTALL)
_SRC = re.compile(r'(<img [^>]*?src=")([^"]+)(")')
_H1 = re.compile(r"<h1[^>]*>(.*?)</h1>", re.DOTALL)
_H2 = re.compile(r'<h2 id="([^"]+)"[^>]*>(.*?)</h2>', re.DOTALL)
# a display formula and the paper's number it carries (MathJax's label group, <g data-eqn="24">)
_TAG = re.compile(
    r'(<mjx-container [^>]*display="true"[^>]*>)((?:(?!</mjx-container>).)*?data-eqn="([^"]*)")', re.DOTALL
)
# a long display formula set as pieces, with its number in a box beside it (litproof.mathjax._flowing)
_FLOW_TAG = re.compile(
    r'(<div class="lp-math lp-flow"><mjx-container [^>]*>)((?:(?!</mjx-container>).)*</mjx-container></div>'
    r'<div class="lp-eqno"[^>]*? data-eqn="([^"]*)")',
    re.DOTALL,
)
_NAMED = re.compile(r'<mjx-container [^>]*?aria-label="([^"]*)"[^>]*>')
_HEADING = re.compile(r"<h[1-6][^>]*>(.*?)</h[1-6]>", re.DOTALL)
_STYLES = re.compile(r'<link rel="stylesheet" href="([^"]+)"')


@dataclass
class Chapter:
    """One page of the site as a chapter of the book."""

    url: str
    """The page's URL in the site, such as ``pinhole/`` (``""`` for the home page)."""
    title: str
    """Its nav title, for the table of contents."""
    slug: str
    html: str = ""
    heading: str = ""


@dataclass
class PdfResult:
    """What :func:`build_pdf` made: where, how many pages, how long, which chapter starts where."""

    path: Path
    pages: int
    seconds: float
    passes: int
    chapter_pages: dict[str, int] = field(default_factory=dict)


def _text(fragment: str) -> str:
    return html.unescape(re.sub(r"<[^>]+>", "", fragment)).strip()


def load_chapters(config_file: Path, site_dir: Path) -> tuple[list[Chapter], Mapping[str, Any]]:
    """Return the nav's pages as chapters (read from the built site), and the MkDocs config."""
    from mkdocs.config import load_config

    from .generated import nav_titles

    config = load_config(str(config_file))
    chapters = []
    for src, title in nav_titles(config["nav"]).items():
        stem = src[: -len(".md")] if src.endswith(".md") else src
        url = "" if stem == "index" else (stem[: -len("/index")] if stem.endswith("/index") else stem) + "/"
        built = site_dir / url / "index.html"
        if not built.exists():
            raise FileNotFoundError(f"{built} is missing; build the site first (`make site`)")
        page = built.read_text(encoding="utf-8")
        m = _ARTICLE.search(page)
        if not m:
            raise ValueError(f"{built}: no <article> with the page's content")
        h1 = _H1.search(m.group(1))
        chapters.append(
            Chapter(
                url,
                title,
                re.sub(r"[^a-z0-9]+", "-", stem.lower()).strip("-") or "home",
                m.group(1),
                _text(_HEADERLINK.sub("", h1.group(1))) if h1 else title,
            )
        )
    return chapters, config


def _styles(site_dir: Path, first_url: str) -> list[str]:
    page = (site_dir / first_url / "index.html").read_text(encoding="utf-8")
    base = (site_dir / first_url).as_uri() + "/"
    return [urljoin(base, href) for href in _STYLES.findall(page)]


def book_html(
    chapters: list[Chapter],
    site_dir: Path,
    title: str,
    subtitle: str,
    strings: Mapping[str, str],
    pages: Mapping[str, int] | None = None,
) -> str:
    """Return the whole book as one HTML document; ``pages`` gives the page of each id, once known."""
    pages = pages if pages is not None else {}
    urls = {c.url: c for c in chapters}
    rename, shared = _renames(chapters)
    body = [_chapter_section(c, site_dir, urls, rename, shared, pages, strings) for c in chapters]
    toc = "".join(_toc_entry(c, rename, pages) for c in chapters)
    styles = "".join(f'<link rel="stylesheet" href="{html.escape(s)}">' for s in _styles(site_dir, chapters[0].url))
    return (
        f'<!doctype html><html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>'
        f"{styles}<style>{PRINT_CSS}</style></head>"
        '<body data-md-color-scheme="default" data-md-color-primary="indigo"><div class="md-typeset lp-print">'
        f'<section class="lp-print-title"><h1>{html.escape(title)}</h1><p>{html.escape(subtitle)}</p></section>'
        f'<nav class="lp-print-toc"><h2>{html.escape(strings["pdf_contents"])}</h2><ol>{toc}</ol></nav>'
        + "".join(body)
        + "</div></body></html>"
    )


def _renames(chapters: list[Chapter]) -> tuple[dict[tuple[str, str], str], set[tuple[str, str]]]:
    """Return the book's name for each id of each chapter (its own, unless an earlier chapter holds it), and the copies.

    Each page numbers its formulas' shared definitions (MathJax's glyphs ``mj-*``, the groups
    of glyphs ``ms-N`` that :func:`litproof.mathjax.share_groups` makes) on its own, so the same
    id names another drawing on another page. A definition keeps its name only where it is
    the same drawing as the one the book already holds under it: the same markup, once the
    ids it uses are the book's names too: such a copy is returned, and :func:`_chapter_section`
    drops it. Any other id that an earlier chapter holds is renamed ``<chapter>--<id>``.
    """
    held: dict[str, str] = {}  # the book's ids so far: a definition's markup (in the book's names), else ""
    rename: dict[tuple[str, str], str] = {}
    copies: set[tuple[str, str]] = set()
    for c in chapters:
        names = _Names(c, _definitions(c.html), held)
        for id in _ID.findall(c.html):
            rename[(c.url, id)] = names.of(id)
        copies.update((c.url, id) for id in names.copies)
    return rename, copies


@dataclass
class _Names:
    """The book's names for one chapter's ids, given the ids the book already ``held`` (which it adds to)."""

    chapter: Chapter
    defs: Mapping[str, str]
    held: dict[str, str]
    own: dict[str, str] = field(default_factory=dict)
    copies: set[str] = field(default_factory=set)

    def of(self, id: str, trail: tuple[str, ...] = ()) -> str:
        """Return the book's name for ``id``, deciding it (and the names of the ids its definition uses) once."""
        if id in self.own:
            return self.own[id]
        markup = self.defs.get(id)
        if markup is not None and id not in trail:
            markup = _REF.sub(lambda m: m.group(1) + self.of(m.group(2), (*trail, id)), markup)
            if self.held.get(id) == markup:  # the very drawing the book already holds: share it
                self.own[id] = id
                self.copies.add(id)
                return id
        new, n = id, 1
        while new in self.held:
            n += 1
            new = f"{self.chapter.slug}--{id}" + (f"-{n}" if n > 2 else "")
        self.held[new] = _ID.sub(f'id="{new}"', markup, count=1) if markup is not None else ""
        self.own[id] = new
        return new


def _definitions(page: str) -> dict[str, str]:
    """Return the page's shared definitions (its hidden glyph ``<svg>``) by id; {} when some cannot be read."""
    m = _DEFS.search(page)
    if not m:
        return {}
    items = {(d.group(1) or d.group(2)): d.group(0) for d in _DEF.finditer(m.group(1))}
    return items if not _DEF.sub("", m.group(1)) else {}  # markup we cannot read: share nothing


def _chapter_section(
    c: Chapter,
    site_dir: Path,
    urls: Mapping[str, Chapter],
    rename: Mapping[tuple[str, str], str],
    shared: set[tuple[str, str]],
    pages: Mapping[str, int],
    strings: Mapping[str, str],
) -> str:
    """Return one chapter of the book: its ids renamed, its drawers open, its images and links pointing home."""
    base = (site_dir / c.url).as_uri() + "/"
    text = _HEADERLINK.sub("", c.html)
    defs = _DEFS.search(text)
    if defs:  # a definition the book already holds (the same drawing under the same id) is drawn from there
        kept = _DEF.sub(lambda m: "" if (c.url, m.group(1) or m.group(2)) in shared else m.group(0), defs.group(1))
        text = text[: defs.start(1)] + kept + text[defs.end(1) :]
    text = _ID.sub(lambda m: f'id="{rename[(c.url, m.group(1))]}"', text)
    text = _REF.sub(lambda m: m.group(1) + rename.get((c.url, m.group(2)), m.group(2)), text)
    text = text.replace("<details ", "<details open ")
    text = _SRC.sub(lambda m: m.group(1) + urljoin(base, m.group(2)) + m.group(3), text)
    text = _HREF.sub(lambda m: _link(m, c, urls, rename, pages, strings), text)
    for tagged in (_TAG, _FLOW_TAG):
        text = tagged.sub(
            lambda m: (
                f'{m.group(1)}<span class="lp-print-tag" aria-hidden="true">{_tag_words(m.group(3))}</span>{m.group(2)}'
            ),
            text,
        )
    text = _NAMED.sub(lambda m: f'{m.group(0)}<span class="lp-print-name" aria-hidden="true">{m.group(1)}</span>', text)
    return f'<section class="lp-print-chapter" id="ch-{c.slug}">{text}</section>'


def _tag_words(number: str) -> str:
    r"""Return the words a formula's number prints: ``(6a)`` for ``\tag{6a}``, a ``\tag*`` label as it is.

    MathJax keeps the number in the label's id, its spaces made ``_``; a starred label such as
    "(6), as printed" brings its own brackets.
    """
    words = html.unescape(number).replace("_", " ")
    return html.escape(words if words.startswith("(") else f"({words})")


def _toc_entry(c: Chapter, rename: Mapping[tuple[str, str], str], pages: Mapping[str, int]) -> str:
    """Return one chapter of the contents, with its sections (the page's h2 headings) and their pages."""

    def line(target: str, words: str) -> str:
        number = _page_number(pages[target]) if target in pages else ""
        page = f'<span class="lp-toc-page">{number}</span>'
        return f'<a href="#{target}">{html.escape(words)}</a><span class="lp-toc-dots"></span>{page}'

    sections = [(rename.get((c.url, id), id), _text(_HEADERLINK.sub("", words))) for id, words in _H2.findall(c.html)]
    inner = "".join(f'<li class="lp-toc-section">{line(target, words)}</li>' for target, words in sections)
    return f'<li class="lp-toc-chapter">{line("ch-" + c.slug, c.title)}</li>{inner}'


def _page_number(n: int) -> str:
    """Return a page number in a box three digits wide, so that a pass that knows it lays out as the one before."""
    return f'<span class="lp-pn">{n}</span>'


def _link(
    m: re.Match[str],
    c: Chapter,
    urls: Mapping[str, Chapter],
    rename: Mapping[tuple[str, str], str],
    pages: Mapping[str, int],
    strings: Mapping[str, str],
) -> str:
    """Point a link at its target inside the book; a link to another chapter says the page it lands on."""
    before, href, after, words = m.groups()
    parts = urlsplit(href)
    if parts.scheme or parts.netloc:
        return m.group(0)
    target = urlsplit(urljoin("http://book/" + c.url, href))
    page = target.path.lstrip("/")
    if page not in urls:
        return words  # a page the book does not hold (the ledger, a graph): keep the words
    id = rename.get((page, target.fragment), target.fragment) if target.fragment else f"ch-{urls[page].slug}"
    out = f'<a {before}href="#{id}"{after}>{words}</a>'
    if page != c.url and id in pages:
        words = html.escape(strings["page_ref"].format(page=pages[id]))
        out += f'<span class="lp-pageref"> ({words})</span>'
    return out


PRINT_CSS = """
@page { size: A4; margin: 18mm 16mm 20mm 16mm; }
html { font-size: 125%; }
body {
  margin: 0; font-family: -apple-system, "Segoe UI", Roboto, Helvetica, Arial, sans-serif;
  -webkit-print-color-adjust: exact; print-color-adjust: exact;
}
.lp-print { max-width: none; }
.lp-print-title { text-align: center; padding-top: 30%; }
.lp-print-title h1 { font-size: 2rem; font-weight: 700; color: inherit; }
.lp-print-toc { break-before: page; }
.lp-print-toc ol { list-style: none; padding: 0; margin: 0 !important; }
.lp-print-toc li { display: flex; align-items: baseline; margin: .1rem 0 !important; font-size: .7rem; }
.lp-print-toc li.lp-toc-chapter { font-weight: 700; margin-top: .6rem !important; font-size: .75rem; }
.lp-print-toc li.lp-toc-section { padding-left: 1.2rem; }
.lp-print-toc li a { color: inherit; text-decoration: none; }
.lp-toc-dots { flex: 1; border-bottom: 1px dotted #999; margin: 0 .4rem; }
.lp-print-chapter { break-before: page; }
.md-typeset h1 { break-before: avoid; }
.md-typeset a { color: #283593; text-decoration: none; }
.lp-pageref { color: #666; font-size: .85em; white-space: nowrap; }
.lp-pn { display: inline-block; min-width: 3ch; font-variant-numeric: tabular-nums; text-align: right; }
mjx-container[jax="SVG"] { position: relative; }
/* the site strokes glyphs 3 units of 1000 wide (mathjax.css); a PDF viewer draws a stroke that thin a device
   pixel wide at every zoom, which made every formula bold on screen: print the outlines alone */
mjx-container[jax="SVG"] use { stroke: none; }
.lp-print-tag {
  position: absolute; right: 0; top: 50%; transform: translateY(-50%); color: transparent; font-size: .9em;
}
.lp-print-name {
  position: absolute; left: 0; right: 0; top: 50%; transform: translateY(-50%); color: transparent;
  font-size: 2.5px; line-height: 1; text-align: center; white-space: normal; font-weight: normal;
}
details.lp-proof > summary::before, details.lp-proof > summary::after { display: none; }
.md-typeset details { break-inside: auto; }
.md-typeset pre > code { white-space: pre-wrap; word-break: break-all; }
.lp-item, .lp-steps-wrap, figure, tr { break-inside: avoid; }
.md-typeset h2, .md-typeset h3 { break-after: avoid; }
"""


class _Placeholder(Mapping[str, int]):
    """Every id "is on" page 100: as wide as a real page number of a book of a hundred pages or more."""

    def __getitem__(self, key: str) -> int:
        return 100

    def __contains__(self, key: object) -> bool:
        return True

    def __iter__(self) -> Iterator[str]:
        return iter(())

    def __len__(self) -> int:
        return 0


def _destinations(path: Path) -> tuple[dict[str, int], int]:
    """Return the 1-based page of every named destination Chromium wrote (one per link target), and the page count."""
    from pypdf import PdfReader

    reader = PdfReader(str(path))  # reading the cross-references is most of the time: read them once
    out: dict[str, int] = {}
    for name, dest in reader.named_destinations.items():
        try:
            number = reader.get_destination_page_number(dest)
        except Exception:  # a destination pypdf cannot place
            continue
        if number is not None:  # a destination without a page
            out[name.lstrip("/")] = number + 1
    return out, len(reader.pages)


def _language(config: Mapping[str, Any]) -> str:
    """Return the language the site is written in (Material's ``theme.language``; English when unset)."""
    theme = config.get("theme")
    language = theme.get("language") if theme is not None else None
    return str(language or "en")


def _describe(path: Path, title: str, subject: str, language: str, headings: list[str]) -> None:
    """Write the PDF's title, subject and language, and give each bookmark its heading's words back.

    Chromium names a bookmark after its heading's lines joined without a space ("a verified
    reading" wrapped after "a" became "averified reading"); a bookmark that differs from a
    heading only in white space takes the heading's words. The changed objects (the document
    information, the catalog, those bookmarks) are appended to the file as an incremental
    update, so nothing else is read or written again (pypdf's own incremental writer reads and
    hashes every object of the book first: 3.5 s against 0.4).
    """
    import io

    from pypdf import PdfReader
    from pypdf.generic import DictionaryObject, IndirectObject, NameObject, TextStringObject

    data = path.read_bytes()
    reader = PdfReader(io.BytesIO(data))
    changed: dict[IndirectObject, DictionaryObject] = {}

    def edit(ref: Any) -> DictionaryObject:
        obj = ref.get_object()
        if not (isinstance(ref, IndirectObject) and isinstance(obj, DictionaryObject)):
            raise ValueError(f"{path}: {ref!r} is not an indirect dictionary, and cannot be updated in place")
        changed[ref] = obj
        return obj

    root = edit(reader.trailer.raw_get("/Root"))
    root[NameObject("/Lang")] = TextStringObject(language)
    if "/Info" in reader.trailer:
        info = edit(reader.trailer.raw_get("/Info"))
    else:  # Chromium writes one; a file without gets a new object
        fresh = IndirectObject(int(str(reader.trailer["/Size"])), 0, reader)
        reader.trailer[NameObject("/Info")] = fresh
        info = changed[fresh] = DictionaryObject()
    info.update({NameObject("/Title"): TextStringObject(title), NameObject("/Subject"): TextStringObject(subject)})
    words = {re.sub(r"\s+", "", h): h for h in headings}
    outlines = root.get("/Outlines")
    stack = [outlines.get_object().raw_get("/First")] if outlines and "/First" in outlines.get_object() else []
    while stack:
        ref = stack.pop()
        item = ref.get_object()
        now = str(item.get("/Title", ""))
        better = words.get(re.sub(r"\s+", "", now))
        if better is not None and better != now:
            edit(ref)[NameObject("/Title")] = TextStringObject(better)
        stack += [item.raw_get(k) for k in ("/First", "/Next") if k in item]
    path.write_bytes(_updated(data, reader.trailer, changed))


def _updated(data: bytes, trailer: Any, changed: Mapping[Any, Any]) -> bytes:
    """Return the PDF ``data`` with the ``changed`` objects appended as an incremental update (PDF 1.7, 7.5.6).

    ``trailer`` is the file's trailer (with an /Info added, if it had none): the new one
    keeps its /Root, /Info and /ID, and points back at the last cross-reference section.
    """
    import io

    from pypdf.generic import DictionaryObject, NameObject, NumberObject

    out = io.BytesIO()
    out.write(data if data.endswith(b"\n") else data + b"\n")
    offsets = {}
    for ref, obj in sorted(changed.items(), key=lambda kv: kv[0].idnum):
        offsets[ref.idnum] = (out.tell(), ref.generation)
        out.write(f"{ref.idnum} {ref.generation} obj\n".encode())
        obj.write_to_stream(out)
        out.write(b"\nendobj\n")
    xref = out.tell()
    out.write(b"xref\n0 1\n0000000000 65535 f \n")  # the head of the free list, as in the first section
    for number, (offset, generation) in offsets.items():
        out.write(f"{number} 1\n{offset:010d} {generation:05d} n \n".encode())
    previous = int(re.findall(rb"startxref\s+(\d+)", data[-1024:])[-1])
    size = max([int(str(trailer["/Size"]))] + [n + 1 for n in offsets])
    new = DictionaryObject({NameObject("/Size"): NumberObject(size), NameObject("/Prev"): NumberObject(previous)})
    for key in ("/Root", "/Info", "/ID"):
        if key in trailer:
            new[NameObject(key)] = trailer.raw_get(key)
    out.write(b"trailer\n")
    new.write_to_stream(out)
    out.write(f"\nstartxref\n{xref}\n%%EOF\n".encode())
    return out.getvalue()


def _remembered(path: Path | None) -> dict[str, int]:
    """Return the page numbers a previous print settled on ({} when there are none, or they are unreadable)."""
    if path is None or not path.exists():
        return {}
    try:
        pages = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    if not isinstance(pages, dict) or not all(isinstance(k, str) and type(v) is int for k, v in pages.items()):
        return {}
    return pages


def build_pdf(
    config_file: Path,
    site_dir: Path,
    out: Path,
    strings: Mapping[str, str],
    chromium: str | None = None,
    work_dir: Path | None = None,
    max_passes: int = 4,
    remember: Path | None = None,
    browser: Browser | None = None,
) -> PdfResult:
    """Print the book to ``out``; return its page count, the seconds it took and the passes it needed.

    ``remember`` is a JSON file of the page of every link target: read, when it exists, as the
    first pass's numbers, and written with the numbers the print settled on. It is only a
    starting point: whatever it holds, the book is printed until its numbers stand still.

    ``browser`` is a Playwright browser already running, to print in a context of its own
    (closed afterwards; the browser stays up); without one, ``chromium`` is started and stopped.
    """
    from playwright.sync_api import sync_playwright

    start = time.perf_counter()
    site_dir, out = site_dir.resolve(), out.resolve()
    chapters, config = load_chapters(config_file, site_dir)
    work = work_dir or out.parent / "pdf"
    work.mkdir(parents=True, exist_ok=True)
    source = work / "notes.html"
    browser_path = chromium or default_chromium()
    footer = (
        '<div style="width:100%;font-size:8px;text-align:center;color:#666;"><span class="pageNumber"></span></div>'
    )
    # the first pass prints a placeholder number wherever a page number goes, so that the numbers
    # the next pass prints take about the same room and move nothing: two passes, usually (the
    # contents' numbers sit in boxes three digits wide; a page reference in the text is as wide
    # as its number, which can move a line break, and then the loop takes another pass)
    pages: Mapping[str, int] = _Placeholder()
    remembered = _remembered(remember)
    if remembered:  # the numbers the last print settled on: probably right, so print in full at once
        pages = remembered
    passes = count = 0
    with contextlib.ExitStack() as stack:
        if browser is None:
            p = stack.enter_context(sync_playwright())
            browser = p.chromium.launch(executable_path=browser_path, args=["--no-sandbox", "--disable-gpu"])
            stack.callback(browser.close)
        context = browser.new_context()
        stack.callback(context.close)
        page = context.new_page()
        # laid out for print from the start: page.pdf() then restyles and lays out the whole book
        # neither into print media nor back out of it (two passes over 2 MB of HTML, a third of a print)
        page.emulate_media(media="print")
        while passes < max_passes:
            passes += 1
            source.write_text(
                book_html(
                    chapters, site_dir, config["site_name"], config.get("site_description") or "", strings, pages
                ),
                encoding="utf-8",
            )
            page.goto(source.as_uri(), wait_until="load")
            page.pdf(
                path=str(out),
                print_background=True,
                display_header_footer=True,
                header_template="<span></span>",
                footer_template=footer,
                prefer_css_page_size=True,
                # a first pass with placeholder numbers is never the last: it only finds the pages, and
                # bookmarks and tags do not move a line, so only later passes pay for them
                outline=passes > 1 or bool(remembered),
                tagged=passes > 1 or bool(remembered),
            )
            found, count = _destinations(out)
            if found == pages and (passes > 1 or remembered):
                break
            pages = found
    if passes:
        headings = [config["site_name"]] + [
            _text(_HEADERLINK.sub("", h)) for c in chapters for h in _HEADING.findall(c.html)
        ]
        _describe(out, config["site_name"], config.get("site_description") or "", _language(config), headings)
    if remember is not None:
        write_atomically(remember, json.dumps(dict(pages), sort_keys=True))  # {} if no pass ran
    return PdfResult(
        out, count, time.perf_counter() - start, passes, {c.title: pages.get(f"ch-{c.slug}", 0) for c in chapters}
    )
