"""The PDF edition: print the built site with Chromium, then read it back with PDFium.

The book is read back with another library than the one :func:`build_pdf` reads its
page numbers with (pypdf): PDFium (through ``pypdfium2``) takes about a second to
extract the text of the 200-odd pages, pypdf about twenty, as it parses every
vector path of every formula in Python.

The book is printed once for the module. Its formulas are checked three ways: the
document Chromium printed is followed, <use> by <use>, down to the outlines each formula
draws, and compared with its web page; a sample of printed formulas, rendered by PDFium,
is compared pixel by pixel with a screenshot of the same formula in the browser; and the
PDF's text must hold each numbered formula's accessible name, level with its number.
"""

from __future__ import annotations

import concurrent.futures
import html
import html.parser
import io
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pypdfium2
import pytest
import yaml

from litproof.pdf import PdfResult, build_pdf, load_chapters
from litproof.settings import Settings
from litproof.words import load_strings

ROOT = Path(__file__).resolve().parents[1]
NUMBERS = [f"({n})" for n in range(1, 25)] + [f"(a.{n})" for n in range(1, 16)]


def _page_texts(path: Path) -> list[str]:
    """Return the text of each page of a PDF, read by PDFium, its runs of white space made single spaces."""
    return [re.sub(r"\s+", " ", page.get_textpage().get_text_bounded()) for page in pypdfium2.PdfDocument(str(path))]


@dataclass
class Printed:
    """The book as the PDF tests read it: one print for the module (a print costs about fifteen core-seconds)."""

    result: PdfResult
    source: Path
    """The HTML document Chromium printed (build_pdf's ``work_dir/notes.html``)."""
    strings: dict[str, str]


@pytest.fixture(scope="module")
def printed(built_site, tmp_path_factory, browser) -> Printed:
    """Print the book once for the module, as make pdf does, in the run's Chromium (tests/conftest.py)."""
    work = tmp_path_factory.mktemp("pdf")
    strings = load_strings(ROOT / "docs" / "strings" / "en.yml")
    remember = Settings.load(ROOT).pdf_pages  # as make pdf does: one print when no page has moved since the last
    result = build_pdf(
        ROOT / "mkdocs.yml", built_site, work / "notes.pdf", strings, work_dir=work, remember=remember, browser=browser
    )
    return Printed(result, work / "notes.html", strings)


@pytest.fixture(scope="module")
def pdf_pages(printed) -> tuple[pypdfium2.PdfDocument, list[tuple[str, pypdfium2.PdfTextPage]]]:
    """The printed book, and each page's text one character per PDFium character (read once for the module)."""
    document = pypdfium2.PdfDocument(str(printed.result.path))
    return document, [_chars(page) for page in document]


def test_pdf_holds_every_chapter_number_and_open_proof_with_a_table_of_contents(printed, built_site):
    result, strings = printed.result, printed.strings
    pages = _page_texts(result.path)
    text = " ".join(pages)
    chapters, _ = load_chapters(ROOT / "mkdocs.yml", built_site)
    assert len(chapters) >= 7 and result.pages == len(pages) > len(chapters)
    contents = " ".join(pages[1 : min(result.chapter_pages.values()) - 1])
    for chapter in chapters:
        assert chapter.title in contents, f"{chapter.title!r} is not in the table of contents"
        start = result.chapter_pages[chapter.title]
        assert chapter.heading in pages[start - 1], (
            f"{chapter.heading!r} does not start on page {start}, as the contents say"
        )
        assert re.search(re.escape(chapter.title) + r" \.*\s*" + str(start) + r"\b", contents), (
            f"the contents give no page {start} for {chapter.title!r}"
        )
    missing = [n for n in NUMBERS if n not in text]
    assert not missing, f"paper numbers missing from the PDF's text: {missing}"
    assert text.count(strings["rerun"]) > 100, "the proof drawers are not open"
    assert re.search(r"\(p\. \d+\)", text), "no link to another chapter shows its page"
    assert "lp-" not in text and "\\tag" not in text and "\\(" not in text


def _tiny_book(tmp_path: Path) -> tuple[Path, Path]:
    """A two-chapter site, built by hand: the first chapter fills three pages and links into the second."""
    (tmp_path / "docs").mkdir()
    for name in ("a", "b"):
        (tmp_path / "docs" / f"{name}.md").write_text(f"# {name}\n", encoding="utf-8")
    config = tmp_path / "mkdocs.yml"
    config.write_text("site_name: Tiny\nnav:\n  - Alpha: a.md\n  - Beta: b.md\n", encoding="utf-8")
    filler = "".join(f'<p style="margin:0 0 3cm">Paragraph {n}.</p>' for n in range(24))
    pages = {
        "a": f'<h1>Alpha</h1><h2 id="start">Start</h2>{filler}<p><a href="../b/#goal">the goal</a></p>',
        "b": '<h1>Beta</h1><h2 id="goal">Goal</h2><p>Here.</p>',
    }
    for name, body in pages.items():
        (tmp_path / "site" / name).mkdir(parents=True)
        (tmp_path / "site" / name / "index.html").write_text(
            f'<html><body><article class="md-content__inner md-typeset">{body}</article></body></html>',
            encoding="utf-8",
        )
    return config, tmp_path / "site"


def test_a_stale_remembered_page_map_is_printed_over_until_its_numbers_stand_still(tmp_path, browser):
    strings = {"pdf_contents": "Contents", "page_ref": "p. {page}"}
    config, site = _tiny_book(tmp_path)
    remember = tmp_path / "pages.json"
    remember.write_text(json.dumps({"ch-a": 40, "ch-b": 41, "start": 40, "goal": 41}), encoding="utf-8")  # wrong
    # this print starts a Chromium of its own, as make pdf does; on a thread of its own, since the run's
    # Playwright (the browser fixture) holds this one
    with concurrent.futures.ThreadPoolExecutor(1) as thread:
        stale = thread.submit(
            build_pdf, config, site, tmp_path / "stale.pdf", strings, work_dir=tmp_path, remember=remember
        ).result()
    text = _page_texts(stale.path)
    beta = stale.chapter_pages["Beta"]
    assert stale.passes >= 2 and beta > stale.chapter_pages["Alpha"] + 1, stale
    assert "Goal" in text[beta - 1] and f"Beta {beta}" in text[1] and f"p. {beta}" in " ".join(text), text[:2]
    settled = json.loads(remember.read_text(encoding="utf-8"))
    assert settled["ch-b"] == beta and "40" not in json.dumps(settled)
    again = build_pdf(
        config, site, tmp_path / "again.pdf", strings, work_dir=tmp_path, remember=remember, browser=browser
    )
    assert again.passes == 1 and again.chapter_pages == stale.chapter_pages


_Matrix = tuple[float, float, float, float, float, float]
_IDENTITY: _Matrix = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
_STEP = re.compile(r"([a-zA-Z]+)\s*\(([^)]*)\)")


@dataclass
class _Node:
    tag: str
    attrs: dict[str, str]
    children: list[_Node] = field(default_factory=list)
    text: str = ""


@dataclass
class _Formula:
    where: str
    name: str
    roots: list[_Node]


class _Svg(html.parser.HTMLParser):
    """Every formula of a document (its SVG trees) and every SVG element with an id (the first of each id)."""

    def __init__(self, scope: str) -> None:
        super().__init__(convert_charrefs=True)
        self.scope = scope  # "article": the web page's content; "section": the book's chapters
        self.where = ""
        self.ids: dict[str, _Node] = {}
        self.formulas: list[_Formula] = []
        self.open: list[_Node] = []
        self.formula: _Formula | None = None

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = {k: v or "" for k, v in attrs}
        if tag == "article" and self.scope == "article":
            self.where = "article"
        elif tag == "section" and self.scope == "section" and a.get("id", "").startswith("ch-"):
            self.where = a["id"]
        elif tag == "mjx-container" and self.where:
            self.formula = _Formula(self.where, a.get("aria-label", ""), [])
            self.formulas.append(self.formula)
        if tag != "svg" and not self.open:
            return
        node = _Node(tag, a)
        if self.open:
            self.open[-1].children.append(node)
        elif self.formula is not None:
            self.formula.roots.append(node)
        if "id" in a:
            self.ids.setdefault(a["id"], node)
        self.open.append(node)

    def handle_endtag(self, tag: str) -> None:
        if self.open and self.open[-1].tag == tag:
            self.open.pop()
        elif tag == "mjx-container":
            self.formula = None
        elif tag == "article" and self.scope == "article":
            self.where = ""

    def handle_data(self, data: str) -> None:
        if self.open:
            self.open[-1].text += data


def _mul(m: _Matrix, n: _Matrix) -> _Matrix:
    a, b, c, d, e, f = m
    p, q, r, s, t, u = n
    return (a * p + c * q, b * p + d * q, a * r + c * s, b * r + d * s, a * t + c * u + e, b * t + d * u + f)


def _transform(text: str) -> _Matrix:
    """The affine matrix of an SVG transform attribute (translate, scale, matrix, rotate)."""
    m = _IDENTITY
    for op, args in _STEP.findall(text):
        v = [float(x) for x in re.split(r"[\s,]+", args.strip()) if x]
        if op == "translate":
            step = (1.0, 0.0, 0.0, 1.0, v[0], v[1] if len(v) > 1 else 0.0)
        elif op == "scale":
            step = (v[0], 0.0, 0.0, v[1] if len(v) > 1 else v[0], 0.0, 0.0)
        elif op == "matrix":
            step = (v[0], v[1], v[2], v[3], v[4], v[5])
        elif op == "rotate":
            c, s = math.cos(math.radians(v[0])), math.sin(math.radians(v[0]))
            cx, cy = (v[1], v[2]) if len(v) == 3 else (0.0, 0.0)
            step = _mul(_mul((1, 0, 0, 1, cx, cy), (c, s, -s, c, 0, 0)), (1, 0, 0, 1, -cx, -cy))
        else:
            raise ValueError(f"transform {op}({args}) is not read by this test")
        m = _mul(m, step)
    return m


def _round(m: _Matrix) -> tuple[float, ...]:
    return tuple(round(x, 3) + 0.0 for x in m)


_SKIP = {"id", "transform", "href", "xlink:href"}


def _drawn(f: _Formula, ids: dict[str, _Node]) -> list[tuple]:
    """Return what a formula draws: each leaf (path, rect, text, ...) with its own attributes, its chain of
    viewports and composed transforms, and the paint it inherits; a <use> followed to what it names."""
    out: list[tuple] = []

    def walk(node: _Node, chain: tuple, m: _Matrix, paint: tuple, trail: tuple[str, ...]) -> None:
        own = tuple(sorted((k, v) for k, v in node.attrs.items() if k not in _SKIP and not k.startswith("data-")))
        if node.tag == "svg":
            chain, m = (*chain, _round(m), own), _IDENTITY
        m = _mul(m, _transform(node.attrs.get("transform", "")))
        if node.tag == "use":
            ref = node.attrs.get("href") or node.attrs.get("xlink:href") or ""
            m = _mul(m, (1, 0, 0, 1, float(node.attrs.get("x", 0)), float(node.attrs.get("y", 0))))
            target = ids.get(ref[1:]) if ref.startswith("#") else None
            if target is None or ref in trail:
                out.append(("unresolved <use>", ref, chain))
                return
            walk(target, chain, m, (*paint, own), (*trail, ref))
        elif node.tag in ("g", "svg", "defs", "symbol"):
            for child in node.children:
                walk(child, chain, m, (*paint, own) if node.tag == "g" else paint, trail)
        else:
            out.append((node.tag, own, node.text, (*chain, _round(m)), paint))

    for root in f.roots:
        walk(root, (), _IDENTITY, (), ())
    return out


def _formulas(document: str, scope: str) -> tuple[list[_Formula], dict[str, _Node]]:
    reader = _Svg(scope)
    reader.feed(document)
    reader.close()
    return reader.formulas, reader.ids


def _leaf(leaf: tuple) -> str:
    """A drawn leaf in a few words: its element, the start of its outline, where it lands."""
    tag, own, *rest = leaf
    attrs = ", ".join(f"{k}={v[:40]!r}" for k, v in own) if isinstance(own, tuple) else str(own)
    return f"<{tag} {attrs}> at {rest[-2][-1] if len(rest) >= 2 else rest}"


def _difference(web: list[tuple], book: list[tuple]) -> str:
    """Say where two drawings part: the first leaf that differs, or which one draws more."""
    for n, (w, b) in enumerate(zip(web, book, strict=False)):
        if w != b:
            return f"leaf {n + 1} of {len(web)}: the web page draws {_leaf(w)}; the book {_leaf(b)}"
    return f"the web page draws {len(web)} leaves, the book {len(book)}"


def test_every_formula_of_the_book_draws_what_its_web_page_draws(printed, built_site):
    """Follow every <use> of every formula, in the document Chromium printed and on the web page, to the
    paths it draws (each with its viewports and composed transforms): they must be the same.

    Each page numbers its shared glyph groups from ms-1; a book that keeps one definition of each id
    draws the others' groups (907 of 1,308 formulas before the fix).
    """
    chapters, _ = load_chapters(ROOT / "mkdocs.yml", built_site)
    book, book_ids = _formulas(printed.source.read_text(encoding="utf-8"), "section")
    differ: list[str] = []
    total = 0
    for chapter in chapters:
        web, web_ids = _formulas((built_site / chapter.url / "index.html").read_text(encoding="utf-8"), "article")
        ours = [f for f in book if f.where == f"ch-{chapter.slug}"]
        assert len(ours) == len(web), f"{chapter.title}: the book holds {len(ours)} formulas, the web page {len(web)}"
        for n, (w, b) in enumerate(zip(web, ours, strict=True)):
            total += 1
            if w.name != b.name:
                differ.append(f"{chapter.title}, formula {n + 1}: named {b.name!r}, on the web page {w.name!r}")
                continue
            seen, drawn = _drawn(w, web_ids), _drawn(b, book_ids)
            if seen != drawn:
                differ.append(f"{chapter.title}, formula {n + 1} ({w.name!r}): {_difference(seen, drawn)}")
    assert total > 1000, f"only {total} formulas found in the book"
    if differ:
        chapters_hit = sorted({d.split(", formula")[0] for d in differ})
        pytest.fail(
            f"{len(differ)} of {total} formulas of the book ({printed.source}) differ from their web page, in "
            + "; ".join(f"{c} ({sum(d.startswith(c + ',') for d in differ)})" for c in chapters_hit)
            + ":\n"
            + "\n".join(differ[:6]),
            pytrace=False,
        )


def test_pdf_names_its_title_subject_and_language_and_its_bookmarks_keep_their_spaces(printed, built_site):
    from pypdf import PdfReader

    config = yaml.safe_load((ROOT / "mkdocs.yml").read_text(encoding="utf-8").split("\ntheme:")[0])
    reader = PdfReader(str(printed.result.path))
    info = reader.metadata or {}
    assert info.get("/Title") == config["site_name"], info
    assert info.get("/Subject") == config["site_description"], info
    assert reader.trailer["/Root"].get("/Lang") == "en", "the catalog names no /Lang"
    chapters, _ = load_chapters(ROOT / "mkdocs.yml", built_site)
    headings = {config["site_name"]} | {
        re.sub(r"\s+", " ", re.sub(r"<[^>]+>", "", h)).replace("¶", "").strip()
        for c in chapters
        for h in re.findall(r"<h[1-6][^>]*>(.*?)</h[1-6]>", c.html, re.DOTALL)
    }

    def titles(items: list) -> list[str]:
        return [t for item in items for t in (titles(item) if isinstance(item, list) else [item.title])]

    bookmarks = titles(reader.outline)
    assert bookmarks[0] == config["site_name"], bookmarks[:2]
    squeezed = {re.sub(r"\s+", "", h): h for h in headings}
    lost = [b for b in bookmarks if b not in headings and re.sub(r"\s+", "", b) in squeezed]
    assert not lost, f"bookmarks that lost a space of their heading: {lost}"
    assert len(bookmarks) > 60


def _chars(page: pypdfium2.PdfPage) -> tuple[str, pypdfium2.PdfTextPage]:
    """Return a page's text, one character for each of PDFium's characters (so an index is a char box)."""
    text = page.get_textpage()
    count = text.count_chars()
    chars = text.get_text_range()  # one call; it may leave a character out or add one (then: one by one)
    if len(chars) != count:
        chars = "".join(chr(pypdfium2.raw.FPDFText_GetUnicode(text, i)) for i in range(count))
    return chars, text


def _spoken(name: str) -> re.Pattern[str]:
    """A formula's name as the PDF's text holds it: its words, with a line break or a space between any two."""
    return re.compile(r"\s+".join(re.escape(w) for w in name.split()))


def _middle(text: pypdfium2.PdfTextPage, start: int, end: int) -> float:
    """The height on the page (in points, from the bottom) of the middle of the characters start..end."""
    boxes = [text.get_charbox(i) for i in range(start, end)]
    return (min(b[1] for b in boxes) + max(b[3] for b in boxes)) / 2


def test_every_numbered_formula_has_its_accessible_name_as_text_laid_over_it(pdf_pages, built_site):
    """Search finds a formula by its words: the name a screen reader says on the web page is in the PDF's text,
    on the page of the formula and level with its equation number (both twins are laid across its middle)."""
    chapters, _ = load_chapters(ROOT / "mkdocs.yml", built_site)
    tagged = []  # (chapter, number, name) of each numbered formula, as its web page names it
    for chapter in chapters:
        page = (built_site / chapter.url / "index.html").read_text(encoding="utf-8")
        shown = re.findall(
            r'<mjx-container [^>]*?aria-label="([^"]*)"[^>]*display="true"[^>]*>'
            r'(?:(?!</mjx-container>).)*?data-eqn="([^"]*)"',
            page,
            re.DOTALL,
        )
        # a long formula set as pieces, its number in the box beside it (litproof.mathjax._flowing)
        shown += re.findall(
            r'<div class="lp-math lp-flow"><mjx-container [^>]*?aria-label="([^"]*)"[^>]*>'
            r'(?:(?!</mjx-container>).)*</mjx-container></div><div class="lp-eqno"[^>]*? data-eqn="([^"]*)"',
            page,
            re.DOTALL,
        )
        for name, label in shown:
            number = html.unescape(label).replace("_", " ")  # MathJax's id for the label: its spaces made _
            tagged.append((chapter.title, number if number.startswith("(") else f"({number})", html.unescape(name)))
    assert len(tagged) >= 80, tagged
    _, pages = pdf_pages
    missing = []
    for title, number, name in tagged:
        pattern = _spoken(name)
        near = False
        for chars, text in pages:
            for m in pattern.finditer(chars):
                level = _middle(text, m.start(), m.end())
                tags = [t.start() for t in re.finditer(re.escape(number), chars)]
                if any(abs(_middle(text, t, t + len(number)) - level) < 3 for t in tags):
                    near = True
        if not near:
            missing.append(f"{title}, formula {number}: {name!r}")
    assert not missing, "the PDF's text holds no name level with the formula's number for:\n" + "\n".join(missing)


#: The chapters whose printed formulas are compared, as images, with their web pages (chapter 2 on
#: drew other chapters' glyph groups), and how many claim statements of each. The appendix, the
#: heaviest page (a load takes 3-5 s on a busy machine), is left to the drawing test.
#: A chapter with fewer whole displays than that gives what it has and a later one makes up the rest
#: (the richest comes last); each gives at least one less.
LOOKED_AT, PER_CHAPTER = ("first-method/", "second-method/", "fundamental/"), 4


def _ink(gray: np.ndarray, what: str) -> np.ndarray:
    """Crop a grey image (1 is white) to its ink: the pixels darker than mid-grey."""
    ys, xs = np.nonzero(gray < 0.5)
    assert len(ys), f"{what}: no ink"
    return gray[ys.min() : ys.max() + 1, xs.min() : xs.max() + 1]


def _reach(ink: np.ndarray, start: int, gap: int, step: int) -> int:
    """From ``start``, walk along ``ink`` (one flag per row or column) until ``gap`` blank ones in a row."""
    at = start
    while 0 <= at + step < len(ink) and ink[min(at, at + step * gap) : max(at, at + step * gap) + 1].any():
        at += step
    return at


def _printed_formula(page: pypdfium2.PdfPage, text: pypdfium2.PdfTextPage, start: int, end: int) -> np.ndarray:
    """Render, at 288 dpi, the formula whose name twin is the characters start..end: the ink around the twin's
    middle, up to 4 pt of white above and below and 20 pt to each side (only a band of the page 300 pt high,
    centred on the twin, is rendered)."""
    scale, reach = 4.0, 150.0
    boxes = [text.get_charbox(i) for i in range(start, end)]
    height = page.get_height()
    middle = (min(b[1] for b in boxes) + max(b[3] for b in boxes)) / 2
    below, above = max(0.0, middle - reach), max(0.0, height - middle - reach)  # what the band leaves out
    x = int((min(b[0] for b in boxes) + max(b[2] for b in boxes)) / 2 * scale)
    y = int((height - middle - above) * scale)
    band = page.render(scale=scale, grayscale=True, crop=(0, below, 0, above)).to_pil().convert("L")
    gray = np.asarray(band, dtype=float) / 255
    rows = (gray[:, max(0, x - 1000) : x + 1000] < 0.5).any(axis=1)
    top, bottom = _reach(rows, y, int(4 * scale), -1), _reach(rows, y, int(4 * scale), 1)
    cols = (gray[top : bottom + 1] < 0.5).any(axis=0)
    left, right = _reach(cols, x, int(20 * scale), -1), _reach(cols, x, int(20 * scale), 1)
    return gray[top : bottom + 1, left : right + 1]


def _likeness(printed: np.ndarray, web: np.ndarray) -> tuple[float, float, np.ndarray]:
    """Return how the printed formula's aspect ratio compares with the web's (1 is the same), and the normalised
    cross-correlation of the two (1 is the same picture) once the print is scaled to the web's size and both are
    blurred by a pixel, at the best alignment within two pixels; and both side by side, to look at."""
    from PIL import Image, ImageFilter

    def picture(a: np.ndarray, size: tuple[int, int]) -> np.ndarray:
        image = Image.fromarray((a * 255).astype("uint8")).resize(size, Image.Resampling.LANCZOS)
        return 1 - np.asarray(image.filter(ImageFilter.GaussianBlur(1)), dtype=float) / 255

    aspect = (printed.shape[1] / printed.shape[0]) / (web.shape[1] / web.shape[0])
    a, b = picture(printed, (web.shape[1], web.shape[0])), picture(web, (web.shape[1], web.shape[0]))
    # the two crops may start a pixel apart (where the ink crosses mid-grey depends on where the formula sits
    # between device pixels): compare at the best of the shifts of up to two pixels each way
    m = 2
    padded = np.pad(a, m)
    ncc = max(
        float((s * b).sum() / np.sqrt((s * s).sum() * (b * b).sum()))
        for dy in range(2 * m + 1)
        for dx in range(2 * m + 1)
        for s in [padded[dy : dy + b.shape[0], dx : dx + b.shape[1]]]
    )
    return aspect, ncc, np.hstack([1 - a, np.ones((web.shape[0], 12)), 1 - b])


def test_printed_formulas_look_like_the_same_formulas_in_the_browser(pdf_pages, built_site, server, browser, tmp_path):
    """The pages of chapters 2, 3 and 4 rendered by PDFium: each sampled statement, found by
    the name laid over it, is scaled to its screenshot on the web page and compared pixel by pixel.

    A formula drawn with another chapter's glyph groups has another shape (the old book printed eq-16,
    p . (u x n) = 0, as p . g_f = 0): its aspect ratio or its correlation falls far below the bounds
    (0.30-0.81). The right book measures 0.98-1.00; one whose glyphs a PDF viewer thickens by a device
    pixel (a hairline stroke around each outline) 0.95-0.99, and fails too.
    """
    from PIL import Image

    document, pages = pdf_pages
    context = browser.new_context(device_scale_factor=2, color_scheme="light", viewport={"width": 1280, "height": 900})
    tab = context.new_page()
    looked, unlike = [], []
    try:
        for url in LOOKED_AT:
            source = (built_site / url / "index.html").read_text(encoding="utf-8")
            # the statements of claims and definitions that are MathJax's whole displays, with no number (the
            # number sits apart from the formula, at the margin). A long one set as pieces (litproof.mathjax.
            # _flowing) is left to the drawing test: the browser places each piece at its own fraction of a
            # pixel, in print and on screen apart, and the pieces of the same drawing measured 0.95 here
            names = [
                html.unescape(n)
                for n, rest in re.findall(
                    r'<div class="lp-item lp-(?:claim|definition)[^>]*><div class="lp-math"><mjx-container [^>]*?'
                    r'aria-label="([^"]*)"[^>]*display="true"[^>]*>((?:(?!</mjx-container>).)*)</mjx-container>',
                    source,
                    re.DOTALL,
                )
                if "data-eqn" not in rest
            ]
            tab.goto(server + url, wait_until="domcontentloaded")  # the math is SVG already: no script is needed
            sample, share = 0, PER_CHAPTER * (LOOKED_AT.index(url) + 1) - len(looked)
            for name in names:
                pattern = _spoken(name)
                found = [(n, m) for n, (chars, _) in enumerate(pages) for m in pattern.finditer(chars)]
                if len(found) != 1 or sample == share:
                    continue  # a name two formulas share, or enough of this chapter
                sample += 1
                n, m = found[0]
                print_ = _ink(_printed_formula(document[n], pages[n][1], m.start(), m.end()), f"{url} {name!r}")
                shot = tab.locator(f'mjx-container[aria-label="{html.escape(name, quote=True)}"]').first.screenshot()
                web = _ink(np.asarray(Image.open(io.BytesIO(shot)).convert("L"), dtype=float) / 255, name)
                aspect, ncc, both = _likeness(print_, web)
                looked.append(f"{url} p. {n + 1}")
                if not (0.95 < aspect < 1.05 and ncc > 0.97):
                    picture = tmp_path / f"{url.strip('/')}-{sample}.png"
                    Image.fromarray((both.clip(0, 1) * 255).astype("uint8")).save(picture)
                    unlike.append(
                        f"{url} formula {name!r}, PDF page {n + 1}: aspect {aspect:.2f} of the web's, "
                        f"correlation {ncc:.2f} (print and web side by side: {picture})"
                    )
    finally:
        context.close()
    assert len(looked) == PER_CHAPTER * len(LOOKED_AT), looked
    assert all(sum(x.startswith(url) for x in looked) >= PER_CHAPTER - 1 for url in LOOKED_AT), looked
    assert not unlike, "printed formulas that do not look like their web page:\n" + "\n".join(unlike)


def test_the_update_after_the_print_mends_a_squeezed_bookmark_and_adds_what_a_file_lacks(tmp_path):
    """Without a print: a PDF with no document information and a bookmark that lost its spaces gets both,
    appended as an update that pypdf (strict) and PDFium read; the pages before it are left byte for byte."""
    from pypdf import PdfReader, PdfWriter

    from litproof.pdf import _describe

    writer = PdfWriter()
    writer.add_blank_page(200, 200)
    writer.add_outline_item(title="Onthe fundamental matrix", page_number=0)
    writer.add_outline_item(title="Contents", page_number=0)
    writer.metadata = None
    path = tmp_path / "tiny.pdf"
    writer.write(path)
    before = path.read_bytes()
    _describe(path, "Tiny", "A test", "de", ["On the fundamental matrix", "Cont ents?"])
    after = path.read_bytes()
    assert after.startswith(before) and after.rstrip().endswith(b"%%EOF")
    reader = PdfReader(path, strict=True)
    assert reader.metadata == {"/Title": "Tiny", "/Subject": "A test"}, reader.metadata
    assert reader.trailer["/Root"]["/Lang"] == "de"
    assert [o.title for o in reader.outline] == ["On the fundamental matrix", "Contents"]
    assert pypdfium2.PdfDocument(str(path)).get_metadata_dict()["Subject"] == "A test"
