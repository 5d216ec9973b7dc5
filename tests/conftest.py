"""Shared fixtures: the site, built once per test session; one MathJax process per session."""

from __future__ import annotations

import fcntl
import gc
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def pytest_addoption(parser: pytest.Parser) -> None:
    """``--screenshots``: the browser pass shoots every page, not only the home page (``make screenshots``)."""
    parser.addoption(
        "--screenshots",
        action="store_true",
        help="take full-page screenshots of every page (light, dark, phone) into build/screenshots/",
    )


def pytest_configure(config: pytest.Config) -> None:
    """Collect garbage less often: SymPy makes many small objects, few of them cyclic garbage.

    The youngest generation is collected every 20000 allocations instead of 700 (a tenth of
    the fast tier's time went to the collector); every cycle is still collected.
    """
    gc.set_threshold(20_000, 10, 10)


def pytest_collection_finish(session: pytest.Session) -> None:
    """Freeze what collection built (the content, its library, SymPy's caches): it lives to the end of
    the run, so the collector need not walk it again."""
    gc.collect()
    gc.freeze()


@pytest.fixture(scope="session")
def built_site(tmp_path_factory) -> Path:
    """Build the site under --strict once per run and return it.

    Under pytest-xdist every worker asks for it; the first builds it into the
    run's shared temporary folder while holding a lock, and the others wait and
    reuse it (or repeat its failure, without building again).
    """
    base = tmp_path_factory.getbasetemp()
    shared = base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base
    out, failed = shared / "site", shared / "site.failed"
    with (shared / "site.lock").open("w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if failed.exists():
            pytest.fail(failed.read_text(encoding="utf-8"), pytrace=False)
        if not (out / ".built").exists():
            env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
            run = subprocess.run(
                [sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(out)],
                cwd=ROOT,
                env=env,
                capture_output=True,
                text=True,
                timeout=600,
            )
            if run.returncode != 0:
                failed.write_text(f"mkdocs build --strict failed:\n{run.stdout}\n{run.stderr}", encoding="utf-8")
                pytest.fail(failed.read_text(encoding="utf-8"), pytrace=False)
            (shared / "site.log").write_text(run.stderr, encoding="utf-8")
            (out / ".built").touch()
    return out


@pytest.fixture
def built_site_log(built_site: Path) -> str:
    """Return what the run's ``mkdocs build --strict`` printed (its log goes to standard error)."""
    return (built_site.parent / "site.log").read_text(encoding="utf-8")


@pytest.fixture(scope="session")
def server(built_site):
    """Serve the built site from 127.0.0.1 on a free port for the run; return its URL."""
    import functools
    import http.server
    import threading

    from test_browser import Quiet

    handler = functools.partial(Quiet, directory=str(built_site))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    httpd.shutdown()
    httpd.server_close()


@pytest.fixture(scope="session")
def browser():
    """Return the Chromium that ``litproof._browser`` chooses, driven by playwright: one per run (per worker).

    Each test opens its own context or page and closes it; launching the browser once, not once a
    module, saves about a second of CPU a module.
    """
    from test_browser import CHROMIUM, FLAGS

    assert Path(CHROMIUM).exists(), (
        f"no Chromium at {CHROMIUM}; install one with `apt-get install -y chromium-headless-shell` (or chromium)"
    )
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        yield b
        b.close()


@pytest.fixture(scope="session")
def _one_tab(browser):
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    yield context.new_page()
    context.close()


@pytest.fixture
def tab(_one_tab):
    """Return a browser tab, 1280 by 900 px, that goes from test to test as a reader's tab goes from page to page.

    A new tab costs about a second and a half of CPU (a renderer started, the theme's scripts
    compiled). A test that needs a context of its own (a system setting) opens one; one that listens
    to the tab (a page error log, a request log) removes its listener when done.
    """
    _one_tab.set_viewport_size({"width": 1280, "height": 900})
    return _one_tab


@pytest.fixture(scope="session")
def mathjax(tmp_path_factory):
    """Return one MathJax renderer (a node process, about a second to start) for the run's math and graph tests.

    It keeps a disk cache in the run's temporary folder, which the cache test reads back, and reads
    formulas aloud with the English strings' speech words, as the site does.
    """
    from litproof.mathjax import MathRenderer, speech_words
    from litproof.words import load_strings

    strings = load_strings(ROOT / "docs" / "strings" / "en.yml")
    cache = tmp_path_factory.mktemp("mathjax") / "math.json"
    renderer = MathRenderer(ROOT / "node_modules", cache=cache, words=speech_words(strings))
    yield renderer
    renderer.close()


#: The modules that take longest, in the order they start. pytest-xdist hands each worker two
#: modules at first (the 1st and 3rd to one, the 2nd and 4th to the other), so one worker builds
#: the site and looks at every page while the other runs the mutation tests, then prints the PDF.
#: The next ones go, longest first, to whichever worker is free, so that the run ends on small
#: modules and both workers finish together.
FIRST = (
    "test_browser_pages.py",
    "test_content.py",
    "test_layering.py",
    "test_pdf.py",
    "test_ledger_site.py",
    "test_browser.py",
    "test_mkdocs_plugin.py",
    "test_soundness.py",
    "test_browser_implementers.py",
    "test_reference.py",
    "test_rings.py",
    "test_graph.py",
    "test_opencv.py",
)


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Mark the tiers by what a test needs (a site, a browser; mutation tests are slow); group the heavy ones.

    Under pytest-xdist (``make test`` runs ``--dist loadfile
    --no-loadscope-reorder``) a module runs on one worker; the modules of
    :data:`FIRST` move to the front, in its order, and the small modules fill in
    around them.
    """
    for item in items:
        fixtures = set(getattr(item, "fixturenames", ()))
        if "browser" in fixtures or "page" in fixtures:
            item.add_marker(pytest.mark.browser)
        if "built_site" in fixtures or "server" in fixtures:
            item.add_marker(pytest.mark.site)
        if item.path.name == "test_content.py" and any(
            k in item.name for k in ("sign_flip", "index_swap", "off_by_one")
        ):
            item.add_marker(pytest.mark.slow)
    items.sort(key=lambda item: FIRST.index(item.path.name) if item.path.name in FIRST else len(FIRST))
