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


#: Schemes a built page may link to; any other (``claim:`` above all) is a litproof link left unresolved.
WEB_SCHEMES = {"http", "https", "mailto", "data"}
SCHEME = re.compile(r"^([A-Za-z][A-Za-z0-9+.-]*):")


class Links(HTMLParser):
    """Collect every ``<a href>`` of a page with its text and the line it starts on."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.links: list[tuple[str, str, int]] = []
        self._open: list[tuple[str, list[str], int]] = []

    def handle_starttag(self, tag, attrs):
        if tag == "a":
            self._open.append((dict(attrs).get("href") or "", [], self.getpos()[0]))

    def handle_data(self, data):
        for _, text, _ in self._open:
            text.append(data)

    def handle_endtag(self, tag):
        if tag == "a" and self._open:
            href, text, line = self._open.pop()
            self.links.append((href, " ".join("".join(text).split()), line))


def unresolved_links(site: Path) -> list[str]:
    """Return one located line per link whose scheme a browser cannot follow: page:line, text, href."""
    bad = []
    for page in pages(site):
        parser = Links()
        parser.feed(page.read_text(encoding="utf-8"))
        for href, text, line in parser.links:
            m = SCHEME.match(href)
            if m and m.group(1).lower() not in WEB_SCHEMES:
                bad.append(f"{page.relative_to(site)}:{line}: link {text!r} points to {href!r}")
    return bad


def test_no_page_keeps_an_unresolved_claim_link(built_site):
    """A ``[text](claim:ID)`` the build did not rewrite is a dead link (href="claim:..."): none may be left.

    The words of a proof wrap their lines, so a link's text may run over two lines; the rewrite
    once went line by line and left three such links on second-method/ unresolved.
    """
    bad = unresolved_links(built_site)
    assert not bad, "unresolved links on the built site:\n" + "\n".join(bad)


def test_an_unresolved_link_is_found_and_located(tmp_path):
    """The scan itself: a planted href="claim:..." is reported with its page, line and text."""
    (tmp_path / "p").mkdir()
    (tmp_path / "p" / "index.html").write_text(
        '<p>ok <a href="../x/#eq-1">(1)</a>\n<a href="claim:def-F">the\nfundamental matrix</a></p>', encoding="utf-8"
    )
    assert unresolved_links(tmp_path) == ["p/index.html:2: link 'the fundamental matrix' points to 'claim:def-F'"]
