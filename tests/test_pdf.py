"""The PDF edition: print the built site with Chromium, then read it back with PDFium.

The book is read back with another library than the one :func:`build_pdf` reads its
page numbers with (pypdf): PDFium (through ``pypdfium2``) takes about a second to
extract the text of the 200-odd pages, pypdf about twenty, as it parses every
vector path of every formula in Python.
"""

from __future__ import annotations

import concurrent.futures
import json
import re
from pathlib import Path

import pypdfium2

from litproof.pdf import build_pdf, load_chapters
from litproof.settings import Settings
from litproof.words import load_strings

ROOT = Path(__file__).resolve().parents[1]
NUMBERS = [f"({n})" for n in range(1, 25)] + [f"(a.{n})" for n in range(1, 16)]


def _page_texts(path: Path) -> list[str]:
    """Return the text of each page of a PDF, read by PDFium, its runs of white space made single spaces."""
    return [re.sub(r"\s+", " ", page.get_textpage().get_text_bounded()) for page in pypdfium2.PdfDocument(str(path))]


def test_pdf_holds_every_chapter_number_and_open_proof_with_a_table_of_contents(built_site, tmp_path, browser):
    strings = load_strings(ROOT / "docs" / "strings" / "en.yml")
    remember = Settings.load(ROOT).pdf_pages  # as make pdf does: one print when no page has moved since the last
    result = build_pdf(
        ROOT / "mkdocs.yml",
        built_site,
        tmp_path / "notes.pdf",
        strings,
        work_dir=tmp_path,
        remember=remember,
        browser=browser,  # the run's Chromium (tests/conftest.py); the stale-map test starts one, as make pdf does
    )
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
