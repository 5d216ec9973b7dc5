"""The repository stands on its own: no tracked file names a path outside it."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# the workplace's folders beside the repository: its root, and the shared folder next to the clone
OUTSIDE = re.compile(r"/" + r"work/|\.\./" + r"shared\b|\bshared/" + r"STYLE")


def tracked_files() -> list[Path]:
    """Return the files git tracks (the clone CI builds), or every file when there is no git."""
    try:
        out = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return [p for p in ROOT.rglob("*") if p.is_file() and ".git" not in p.parts]
    return [ROOT / name for name in out.decode().split("\0") if name]


def test_no_file_names_a_path_outside_the_repository():
    found = []
    for path in tracked_files():
        try:
            text = path.read_text(encoding="utf-8")
        except (UnicodeDecodeError, FileNotFoundError):
            continue
        for n, line in enumerate(text.splitlines(), 1):
            if OUTSIDE.search(line):
                found.append(f"{path.relative_to(ROOT)}:{n}: {line.strip()[:100]}")
    assert not found, "a file names a path outside the repository:\n" + "\n".join(found)
