"""``litproof init DIR``: write a minimal project for another paper, from the packaged template.

The template (``litproof/template/``) holds a ``mkdocs.yml``, one chapter module
with a definition, a true claim, a claim refuted on purpose and a two-step
derivation, its page, the npm manifest and lock for MathJax and Graphviz, a
Makefile and a README. Files are stored under names no tool picks up in the
package (``*.py-tpl``, ``_gitignore``) and written under their real names;
``${title}`` in the Markdown and YAML files becomes the project's title.

Examples
--------
>>> import tempfile
>>> with tempfile.TemporaryDirectory() as d:
...     written = write_project(Path(d) / "notes", "Notes")
...     sorted(p.name for p in written)[:3]
['.gitignore', 'Makefile', 'README.md']
"""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path
from string import Template
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from importlib.abc import Traversable

__all__ = ["ScaffoldError", "template_files", "write_project"]

#: a template file's stored name, and the name it is written under
_RENAMES = {"_gitignore": ".gitignore"}
_SUFFIX = "-tpl"
_SUBSTITUTED = (".md", ".yml")


class ScaffoldError(ValueError):
    """The target cannot take the project (a file there would be overwritten)."""


def _walk(folder: Traversable, prefix: str = "") -> list[tuple[str, Traversable]]:
    out: list[tuple[str, Traversable]] = []
    for entry in sorted(folder.iterdir(), key=lambda e: e.name):
        if entry.name == "__pycache__" or entry.name.startswith("."):  # caches a tool left in the package
            continue
        if entry.is_dir():
            out += _walk(entry, f"{prefix}{entry.name}/")
        else:
            out.append((f"{prefix}{entry.name}", entry))
    return out


def template_files() -> dict[str, Traversable]:
    """Return every file of the template, by the relative path it is written to."""
    files = {}
    for stored, entry in _walk(resources.files("litproof") / "template"):
        head, _, name = stored.rpartition("/")
        name = _RENAMES.get(name, name.removesuffix(_SUFFIX))
        files[f"{head}/{name}" if head else name] = entry
    return files


def write_project(target: Path, title: str) -> list[Path]:
    """Write the template into ``target`` (new or without any of its files); return the paths written."""
    files = template_files()
    clash = sorted(rel for rel in files if (target / rel).exists())
    if clash:
        raise ScaffoldError(
            f"litproof: {target / clash[0]} exists; init writes only into a new folder or one without "
            f"the project's files ({len(clash)} of {len(files)} are there already)"
        )
    values = {"title": title, "title_yaml": json.dumps(title, ensure_ascii=False)}
    written = []
    for rel, entry in files.items():
        path = target / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        if rel.endswith(_SUBSTITUTED):
            path.write_text(Template(entry.read_text(encoding="utf-8")).safe_substitute(values), encoding="utf-8")
        else:
            path.write_bytes(entry.read_bytes())
        written.append(path)
    return written
