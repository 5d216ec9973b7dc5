"""Shared fixtures: the site, built once per test session."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def built_site(tmp_path_factory) -> Path:
    """Build the site under --strict into a temporary folder and return it."""
    out = tmp_path_factory.mktemp("site")
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    run = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(out)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert run.returncode == 0, f"mkdocs build --strict failed:\n{run.stdout}\n{run.stderr}"
    return out


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Mark the tiers by what a test needs: a built site, a browser; the mutation tests are slow."""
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
