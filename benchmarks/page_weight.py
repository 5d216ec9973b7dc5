"""Benchmark a built site in the browser: HTML bytes per page and the time until its math is laid out.

Run with ``.venv/bin/python benchmarks/page_weight.py [SITE_DIR] [--runs 3]`` after
``make site`` (the default SITE_DIR is ``site``). Each page is loaded at 1280 and
390 px from a local HTTP server in Debian's Chromium; "math ready" is the
navigation's load event plus one forced layout of every formula, the median of
the runs. It also prints what the browser test asserts (pixels wider than the
viewport, unnamed formulas, repeated ids, the lowest badge contrast, chain rows
drawn small), so an older build can be compared. Nothing is asserted.
"""

from __future__ import annotations

import argparse
import functools
import http.server
import statistics
import sys
import threading
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from test_browser import CHROMIUM, FLAGS, site_pages  # noqa: E402
from test_browser_pages import BADGES, CHAIN_MATH, PROBE, QUIET  # noqa: E402


class Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("site", nargs="?", default=str(ROOT / "site"))
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    site = Path(args.site)
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(site)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{httpd.server_address[1]}/"
    from playwright.sync_api import sync_playwright

    print(
        f"{'page':14} {'KB':>6} {'width':>5} {'ready ms':>8} {'formulas':>8} {'too wide':>8} {'unnamed':>7} {'dup ids':>7} {'badge':>5} {'small':>5}"
    )
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        for rel in site_pages(site):
            size = (site / rel / "index.html").stat().st_size / 1024
            for width in (1280, 390):
                ready, probe = [], {}
                for _ in range(args.runs):
                    page = browser.new_page(viewport={"width": width, "height": 900})
                    page.goto(base + rel, wait_until="load")
                    probe = page.evaluate(PROBE, {"badges": BADGES, "chain": CHAIN_MATH, "quiet": QUIET})
                    ready.append((probe["loadMs"] or 0) + probe["layoutMs"])
                    page.close()
                wide = max(0, probe["scrollWidth"] - probe["clientWidth"])
                contrast = min((b["ratio"] for b in probe["badges"]), default=0)
                counts = f"{probe['formulas']:8} {wide:8} {probe['unnamed']:7} {len(probe['duplicateIds']):7} {contrast:5.2f} {len(probe['small']):5}"
                print(f"{rel or 'index':14} {size:6.0f} {width:5} {statistics.median(ready):8.0f} {counts}")
        browser.close()
    httpd.shutdown()


if __name__ == "__main__":
    main()
