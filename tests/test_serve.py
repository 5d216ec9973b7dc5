"""A real ``mkdocs serve`` survives edits: of the mathematics, of a page, one that breaks a claim, one that fixes it.

A claim the edit breaks may not be shown (``--strict``, as ``make serve`` runs): the rebuild fails with
one located line in the server's log, and the server stays up (MkDocs holds its requests while the last
build failed) until the fixing edit, which it then builds and serves without a restart. The server runs
as a subprocess on 127.0.0.1 and a free port, over a temporary copy of the project (its proof and formula
caches copied too, so only what the edits touch is checked afresh). Every wait is bounded; a failure
prints the server's log.
"""

from __future__ import annotations

import os
import re
import shutil
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from collections.abc import Callable
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

pytestmark = [pytest.mark.slow, pytest.mark.site]

#: the probe claim, added to chapter 1 below its first variable (``l``, a positive scalar, is defined above it)
PROBE = 'c.claim("serve-probe", eq((l + 1) ** 2, {rhs}), name="serve_probe_square", doc="A probe of the serve test.")\n'
TRUE_RHS, FALSE_RHS = "l**2 + 2 * l + 1", "l**2 + 1"
#: how long one rebuild may take on a loaded machine (the content is re-imported, every claim looked up, the site built)
REBUILD_SECONDS = 420


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def copy_project(to: Path) -> None:
    """Copy what a build reads: the config, the pages, the content, the reference code; share node_modules, src."""
    ignore = shutil.ignore_patterns("__pycache__")
    shutil.copy2(ROOT / "mkdocs.yml", to / "mkdocs.yml")
    for folder in ("docs", "derivations", "reference"):
        shutil.copytree(ROOT / folder, to / folder, ignore=ignore)
    (to / "node_modules").symlink_to(ROOT / "node_modules")
    (to / "src").symlink_to(ROOT / "src")  # read, never edited: the pages include files of init's template
    if (ROOT / "build" / "cache").is_dir():  # warm: only what the edits change is checked afresh
        shutil.copytree(ROOT / "build" / "cache", to / "build" / "cache", ignore=shutil.ignore_patterns("pdf"))


def fetch(url: str) -> str | None:
    try:
        with urllib.request.urlopen(url, timeout=10) as response:
            return str(response.read().decode("utf-8"))
    except (urllib.error.URLError, ConnectionError, TimeoutError, OSError):
        return None


def write(path: Path, text: str) -> None:
    """Replace ``path`` at once, as an editor saving by rename does: a rebuild sees the old file or the new one.

    (Written in place, a file is truncated and then grows; a rebuild that imports it meanwhile may see a part.)
    """
    part = path.with_name(path.name + ".part")
    part.write_text(text, encoding="utf-8")
    os.replace(part, path)


def edit(path: Path, old: str, new: str) -> None:
    text = path.read_text(encoding="utf-8")
    assert old in text, f"{path.name} no longer holds {old!r}; update the serve test"
    write(path, text.replace(old, new, 1))


def probe_block(page: str) -> str | None:
    m = re.search(r'<div class="lp-item lp-claim (lp-status-\w+)" id="serve-probe"', page)
    return m.group(1) if m else None


def test_serve_shows_each_edit_and_recovers_from_a_broken_claim(tmp_path):
    copy_project(tmp_path)
    port = free_port()
    log_path = tmp_path / "serve.log"
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1", "PYTHONDONTWRITEBYTECODE": "1"}
    with log_path.open("w") as log:
        server = subprocess.Popen(
            [sys.executable, "-m", "mkdocs", "serve", "--strict", "--dev-addr", f"127.0.0.1:{port}"],
            cwd=tmp_path,
            env=env,
            stdout=log,
            stderr=subprocess.STDOUT,
        )
    url = f"http://127.0.0.1:{port}/pinhole/"

    def log() -> str:
        return log_path.read_text(encoding="utf-8", errors="replace")

    def wait_for(what: str, ok: Callable[[str], bool]) -> str:
        deadline = time.monotonic() + REBUILD_SECONDS
        while time.monotonic() < deadline:
            if server.poll() is not None:
                pytest.fail(f"mkdocs serve exited ({server.returncode}) waiting for {what}:\n{log()[-4000:]}")
            page = fetch(url)
            if page is not None and ok(page):
                return page
            time.sleep(2)
        pytest.fail(f"no {what} within {REBUILD_SECONDS} s at {url}; the server's log:\n{log()[-4000:]}")

    def wait_in_log(what: str, ok: Callable[[str], bool]) -> str:
        deadline = time.monotonic() + REBUILD_SECONDS
        while time.monotonic() < deadline:
            if server.poll() is not None:
                pytest.fail(f"mkdocs serve exited ({server.returncode}) waiting for {what}:\n{log()[-4000:]}")
            if ok(log()):
                return log()
            time.sleep(2)
        pytest.fail(f"no {what} within {REBUILD_SECONDS} s; the server's log:\n{log()[-4000:]}")

    chapter, page = tmp_path / "derivations" / "ch1_pinhole.py", tmp_path / "docs" / "pinhole.md"
    try:
        wait_for("first build", lambda p: "serve-probe" not in p)
        # 1. the mathematics and the page: a new claim in chapter 1, shown by a new block and sentence
        text = chapter.read_text(encoding="utf-8")  # one write: a rebuild between two edits would see half of it
        text = text.replace("\n\n# -- the camera frame", f"\n{PROBE.format(rhs=TRUE_RHS)}\n\n# -- the camera frame", 1)
        head = "Main statements\n---------------\n"
        write(chapter, text.replace(head, f"{head}* serve-probe  a probe\n", 1))
        edit(page, "\n## ", "\nServed edit marker.\n\n```claim\nserve-probe\n```\n\n## ")
        shown = wait_for("page with the new claim", lambda p: probe_block(p) is not None)
        assert "Served edit marker." in shown and probe_block(shown) == "lp-status-proved"
        before_break = log()
        # 2. an edit that breaks the claim: the rebuild fails with one located line (page, line, id, residual)
        # and the server stays up (MkDocs holds its requests until a build succeeds again)
        edit(chapter, f"{TRUE_RHS}), name=", f"{FALSE_RHS}), name=")
        said = wait_in_log("located failure", lambda s: "serve-probe is REFUTED" in s[len(before_break) :])
        failure = next(line for line in said.splitlines() if "serve-probe is REFUTED" in line)
        assert re.search(r"litproof: pinhole\.md:\d+: serve-probe is REFUTED, not PROVED.*lhs - rhs = ", failure), (
            failure
        )
        assert server.poll() is None, "a broken claim stopped the server"
        # 3. the fix (and a page edit, so that the recovered build shows): PROVED again, without a restart
        edit(chapter, f"{FALSE_RHS}), name=", f"{TRUE_RHS}), name=")
        edit(page, "Served edit marker.", "Recovered edit marker.")
        recovered = wait_for(
            "recovered page", lambda p: "Recovered edit marker." in p and probe_block(p) == "lp-status-proved"
        )
        assert "serve-probe" in recovered
        assert server.poll() is None, "the server restarted or died"
        said = log()
        assert said.count("Building documentation") >= 4, f"fewer rebuilds than edits:\n{said[-4000:]}"
        assert "Traceback" not in said, said[-4000:]
        errors = [line for line in before_break.splitlines() if "ERROR" in line]
        assert not errors, "the server logged errors before any claim broke:\n" + "\n".join(errors)
        # after the break, the only errors are MkDocs' own two lines around ours, until the fix builds cleanly
        lines = said[len(before_break) :].splitlines()
        last = max(n for n, line in enumerate(lines) if "An error happened during the rebuild" in line)
        broken, after = lines[: last + 1], lines[last + 1 :]
        allowed = ("Error reading page 'pinhole.md'", "serve-probe is REFUTED", "An error happened during the rebuild")
        stray = [line for line in broken if "ERROR" in line and not any(a in line for a in allowed)]
        assert not stray, "unexpected errors while the claim was broken:\n" + "\n".join(broken)
        assert not [line for line in after if "ERROR" in line], "\n".join(after)
        assert any("Documentation built" in line for line in after), "\n".join(after)
    finally:
        server.terminate()
        try:
            server.wait(timeout=30)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait(timeout=30)
