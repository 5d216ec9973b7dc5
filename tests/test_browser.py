"""A real browser: Debian's chromium, driven by playwright, loads every page from 127.0.0.1."""

from __future__ import annotations

import http.server
from pathlib import Path

from litproof._browser import chromium

ROOT = Path(__file__).resolve().parents[1]
SHOTS = ROOT / "build" / "screenshots"
CHROMIUM = chromium()  # $LITPROOF_CHROMIUM, else chromium-headless-shell or chromium on PATH
FLAGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
RAW_TEX = ("\\(", "\\[", "$$", "\\begin{", "\\mathbf", "\\frac")


class Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def site_pages(site: Path) -> list[str]:
    out = []
    for page in sorted(site.rglob("index.html")):
        rel = page.parent.relative_to(site).as_posix()
        out.append("" if rel == "." else rel + "/")
    return out


def test_claim_blocks_show_svg_math_and_open_their_proof(built_site, server, tab):
    page = tab
    page.goto(server + "pinhole/#eq-7", wait_until="load")
    block = page.locator("#eq-7")
    assert block.locator("svg").count() >= 1
    assert block.locator(".lp-badge-proved").inner_text().strip() == "PROVED"
    block.locator("summary").click()
    assert "verify --only eq-7" in block.locator(".lp-proof").inner_text()
    link = page.locator('a[href="#eq-2-u"]').first
    assert link.count() == 1


def test_appendix_tables_show_each_rank_and_link_times_to_rows(built_site, server, tab):
    page = tab
    page.goto(server + "appendix-a/", wait_until="load")
    row = page.locator("tr#lc-count-k7")
    assert row.locator("svg").count() >= 1 and row.locator(".lp-badge-proved").count() == 1
    witness = page.locator("tr#cyclic-rule-k2")  # the rank-2 row: a witness, refuted on purpose, not the paper's
    assert witness.locator(".lp-badge-refuted").count() == 1
    assert "as printed" not in witness.locator(".lp-badge-refuted").inner_text()
    assert witness.locator(".lp-table-notes").inner_text().strip() != ""  # the counterexample, in the row
    page.locator('table.lp-timing a[href="#lc-count-k7"]').click()
    assert page.evaluate("location.hash") == "#lc-count-k7"
    assert page.locator("tr#lc-count-k7").is_visible()
