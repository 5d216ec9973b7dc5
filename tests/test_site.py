"""The site builds under --strict, references nothing remote, and shows what it should."""

from __future__ import annotations

import json
import re
from html.parser import HTMLParser
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
REMOTE = re.compile(r"^(https?:)?//", re.IGNORECASE)


class Refs(HTMLParser):
    """Collect the URLs a page loads: scripts, styles, fonts, icons, images."""

    def __init__(self) -> None:
        super().__init__()
        self.loads: list[str] = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag in {"script", "img", "source", "iframe", "audio", "video"} and a.get("src"):
            self.loads.append(a["src"])
        if (
            tag == "link"
            and a.get("href")
            and set((a.get("rel") or "").split())
            & {"stylesheet", "preload", "icon", "preconnect", "modulepreload", "manifest"}
        ):
            self.loads.append(a["href"])
        if tag == "image" and (a.get("href") or a.get("xlink:href")):
            self.loads.append(a.get("href") or a.get("xlink:href"))


def pages(site: Path) -> list[Path]:
    return sorted(site.rglob("*.html"))


def test_no_page_loads_anything_remote(built_site):
    for page in pages(built_site):
        refs = Refs()
        refs.feed(page.read_text(encoding="utf-8"))
        remote = [u for u in refs.loads if REMOTE.match(u)]
        assert not remote, f"{page.relative_to(built_site)} loads {remote}"
        assert "fonts.googleapis" not in page.read_text(encoding="utf-8")


def test_no_stylesheet_imports_remote_urls(built_site):
    for css in built_site.rglob("*.css"):
        text = css.read_text(encoding="utf-8")
        for url in re.findall(r"url\(\s*['\"]?([^'\")]+)", text) + re.findall(r"@import\s+['\"]([^'\"]+)", text):
            assert not REMOTE.match(url), f"{css.name} references {url}"


def test_math_is_prerendered_and_no_tex_is_left(built_site):
    html = (built_site / "pinhole" / "index.html").read_text(encoding="utf-8")
    assert html.count("<mjx-container") > 100
    assert 'class="arithmatex' not in html
    assert "MathJax.js" not in html and "tex-svg" not in html


def test_every_claim_block_has_anchor_badge_and_proof(built_site):
    html = (built_site / "pinhole" / "index.html").read_text(encoding="utf-8")
    for id in ("eq-1-u", "eq-5", "eq-7", "range-g-as-printed", "shape-Q-as-printed"):
        assert f'id="{id}"' in html
    assert html.count("lp-badge-refuted") == 4  # (2a), (6g), the range of g and the range of v, as printed
    assert html.count('<details class="lp-proof"') > 30


def test_figure_is_drawn_and_local(built_site):
    figures = list((built_site / "figures").glob("fig-1-*.svg"))
    assert len(figures) == 1
    svg = figures[0].read_text(encoding="utf-8")
    assert "<svg" in svg and "@font-face" not in svg


def test_report_lists_every_shown_item(built_site):
    report = json.loads((ROOT / "build" / "report.json").read_text())
    entries = {e["id"]: e for e in report["items"]}
    shown = {e["id"] for e in report["items"] if e.get("shown_on")}
    claims = {i for i, e in entries.items() if e["kind"] in {"claim", "derivation"}}
    assert claims <= shown, f"not shown on any page: {sorted(claims - shown)}"
    assert report["failures"] == []


# MkDocs' own lines on a clean build; anything else it logs is a message for the author
OWN_LINES = re.compile(r"Cleaning site directory|Building documentation to directory|Documentation built in")


def test_a_clean_build_prints_nothing_but_its_own_lines(built_site_log):
    said = [
        line
        for line in built_site_log.splitlines()
        if re.match(r"\s*(INFO|WARNING|ERROR|DEBUG)\b", line) and not OWN_LINES.search(line)
    ]
    assert not said, "a clean mkdocs build printed more than its own lines:\n" + "\n".join(said)
