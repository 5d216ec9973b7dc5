"""The PDF edition: print the built site with Chromium, then read it back with PDFium.

The book is read back with another library than the one :func:`build_pdf` reads its
page numbers with (pypdf): PDFium (through ``pypdfium2``) takes about a second to
extract the text of the 200-odd pages, pypdf about twenty, as it parses every
vector path of every formula in Python.
"""

from __future__ import annotations

import re
from pathlib import Path

import pypdfium2
import yaml

from litproof.pdf import build_pdf, load_chapters

ROOT = Path(__file__).resolve().parents[1]
NUMBERS = [f"({n})" for n in range(1, 25)] + [f"(a.{n})" for n in range(1, 16)]


def test_pdf_holds_every_chapter_number_and_open_proof_with_a_table_of_contents(built_site, tmp_path):
    strings = yaml.safe_load((ROOT / "docs" / "strings" / "en.yml").read_text(encoding="utf-8"))
    result = build_pdf(ROOT / "mkdocs.yml", built_site, tmp_path / "notes.pdf", strings, work_dir=tmp_path)
    document = pypdfium2.PdfDocument(str(result.path))
    pages = [re.sub(r"\s+", " ", page.get_textpage().get_text_bounded()) for page in document]
    text = " ".join(pages)
    chapters, _ = load_chapters(ROOT / "mkdocs.yml", built_site)
    assert len(chapters) >= 7 and result.pages == len(document) > len(chapters)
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
