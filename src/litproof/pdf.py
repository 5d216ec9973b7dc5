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
invisible text twin laid over it (as a scanned book's text layer is).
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
_ID = re.compile(r'\bid="((?!MJX-)[^"]+)"')  # MathJax's glyph ids name the glyph: the same on every page
_HREF = re.compile(r'<a ([^>]*?)href="([^"]*)"([^>]*)>(.*?)</a>', re.DOTALL)
_SRC = re.compile(r'(<img [^>]*?src=")([^"]+)(")')
_H1 = re.compile(r"<h1[^>]*>(.*?)</h1>", re.DOTALL)
_H2 = re.compile(r'<h2 id="([^"]+)"[^>]*>(.*?)</h2>', re.DOTALL)
_TAG = re.compile(r'(<mjx-container [^>]*display="true"[^>]*>)(<svg .*?data-latex="[^"]*?\\tag\{([^}]*)\})')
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
    seen: set[str] = set()
    rename: dict[tuple[str, str], str] = {}
    for c in chapters:
        for id in _ID.findall(c.html):
            new = id if id not in seen else f"{c.slug}--{id}"
            rename[(c.url, id)] = new
            seen.add(new)
    body = [_chapter_section(c, site_dir, urls, rename, pages, strings) for c in chapters]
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


def _chapter_section(
    c: Chapter,
    site_dir: Path,
    urls: Mapping[str, Chapter],
    rename: Mapping[tuple[str, str], str],
    pages: Mapping[str, int],
    strings: Mapping[str, str],
) -> str:
    """Return one chapter of the book: its ids renamed, its drawers open, its images and links pointing home."""
    base = (site_dir / c.url).as_uri() + "/"
    text = _HEADERLINK.sub("", c.html)
    text = _ID.sub(lambda m: f'id="{rename[(c.url, m.group(1))]}"', text)
    text = text.replace("<details ", "<details open ")
    text = _SRC.sub(lambda m: m.group(1) + urljoin(base, m.group(2)) + m.group(3), text)
    text = _HREF.sub(lambda m: _link(m, c, urls, rename, pages, strings), text)
    text = _TAG.sub(
        lambda m: f'{m.group(1)}<span class="lp-print-tag" aria-hidden="true">({m.group(3)})</span>{m.group(2)}',
        text,
    )
    return f'<section class="lp-print-chapter" id="ch-{c.slug}">{text}</section>'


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
mjx-container[jax="SVG"][display="true"] { position: relative; }
.lp-print-tag {
  position: absolute; right: 0; top: 50%; transform: translateY(-50%); color: transparent; font-size: .9em;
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
    if remember is not None:
        write_atomically(remember, json.dumps(dict(pages), sort_keys=True))  # {} if no pass ran
    return PdfResult(
        out, count, time.perf_counter() - start, passes, {c.title: pages.get(f"ch-{c.slug}", 0) for c in chapters}
    )
