"""Writing files that other processes may be reading: the proof cache, the math cache, the report."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any


def write_atomically(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` so that a reader sees the old file or the new one, never half of one.

    The text goes to a temporary file in the same folder, which then replaces
    ``path`` in one step (``os.replace``): two test workers, or a site build and
    a verify run, can share a cache folder.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as out:
            out.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def read_cache(path: Path | None, engine: str) -> dict[str, Any]:
    """Return the JSON cache at ``path`` if it was written by ``engine`` (a digest of what made it), else ``{}``.

    A missing, unreadable or half-written file, or one another engine wrote, reads as empty.
    """
    if path is None or not path.exists():
        return {}
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) and data.get("engine") == engine else {}
