"""The README's "Adding a claim" recipe, applied as written to a copy of the project.

The snippets are read from README.md by their fences (each says where it goes in
its title: ``append to FILE`` or ``add to Main statements in FILE``), pasted into a
temporary copy of the content, the pages and the configuration, and the
recipe's own shell commands are run there, line by line: ``litproof verify``
on the new ids and ``ruff format --check`` on the content.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SECTION = "## Adding a claim and showing it on a page"
FENCE = re.compile(
    r'^(?P<fence>`{3,})(?P<lang>\w+)(?: title="(?P<title>[^"]*)")?\n(?P<body>.*?)^(?P=fence)$', re.M | re.S
)
TARGET = re.compile(r"(?P<how>append to|add to Main statements in) (?P<file>\S+)")


def recipe() -> tuple[str, int]:
    """Return the README's recipe section and the line it starts on."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    start = text.index(SECTION)
    end = text.find("\n## ", start + len(SECTION))
    return text[start : end if end >= 0 else len(text)], text.count("\n", 0, start) + 1


def fences() -> list[tuple[int, str, str | None, str]]:
    """Every fence of the recipe: README line, language, title and body."""
    section, first = recipe()
    return [
        (first + section.count("\n", 0, m.start()), m["lang"], m["title"], m["body"]) for m in FENCE.finditer(section)
    ]


def add_to_main_statements(text: str, rows: str, where: str) -> str:
    """Insert ``rows`` after the last row of the module docstring's Main statements list."""
    head = re.search(r"^Main statements\n-+\n", text, re.M)
    assert head, f"{where}: the module docstring has no Main statements section to add to"
    end = text.index("\n\n", head.end())
    return text[: end + 1] + rows + text[end + 1 :]


def apply(copy: Path) -> list[str]:
    """Paste every snippet into ``copy`` as its fence's title says; return the shell lines to run."""
    commands: list[str] = []
    for line, lang, title, body in fences():
        where = f"README.md:{line}"
        if lang == "sh":
            commands += [c.split("#")[0].strip() for c in body.splitlines() if c.split("#")[0].strip()]
            continue
        target = TARGET.fullmatch(title or "")
        if target is None:
            continue  # an illustration, not a step of the recipe
        path = copy / target["file"]
        assert path.is_file(), f"{where}: the recipe edits {target['file']}, which the project does not have"
        text = path.read_text(encoding="utf-8")
        if target["how"] == "append to":
            text = text.rstrip("\n") + "\n" + ("\n" if lang == "markdown" else "") + body
        else:
            text = add_to_main_statements(text, body, where)
        path.write_text(text, encoding="utf-8")
    return commands


@pytest.fixture
def project(tmp_path):
    """A copy of what the recipe touches and what verify reads; the venv is this repository's."""
    copy = tmp_path / "project"
    ignore = shutil.ignore_patterns("__pycache__", ".ruff_cache")
    for name in ("derivations", "docs"):
        shutil.copytree(ROOT / name, copy / name, ignore=ignore)
    for name in ("mkdocs.yml", "pyproject.toml"):
        shutil.copy2(ROOT / name, copy / name)
    for name in (".venv", "src"):  # the engine, by which ruff also knows litproof as first-party
        (copy / name).symlink_to(ROOT / name)
    return copy


def test_the_recipe_has_its_steps():
    kinds = [(lang, TARGET.fullmatch(title or "")) for _, lang, title, _ in fences()]
    hows = {(lang, m["how"]) for lang, m in kinds if m}
    assert ("python", "append to") in hows, "no snippet to append to a chapter module"
    assert ("text", "add to Main statements in") in hows, "no Main statements row"
    assert ("markdown", "append to") in hows, "no claim block for the page"
    assert any(lang == "sh" for lang, _ in kinds), "no command to check the result"
    section, _ = recipe()
    for needed in ('doc="', 'expect="REFUTED"', "Main statements", "Ids are global"):
        assert needed in section, f"the recipe does not say {needed!r}"


@pytest.mark.slow
def test_the_recipe_works_as_written(project):
    commands = apply(project)
    assert any("litproof verify" in c for c in commands) and any("ruff format --check" in c for c in commands)
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    outputs = []
    for command in commands:
        done = subprocess.run(
            command, shell=True, cwd=project, env=env, capture_output=True, text=True, timeout=600, check=False
        )
        assert done.returncode == 0, f"README's `{command}` failed in the copy:\n{done.stdout}\n{done.stderr}"
        outputs.append(done.stdout)
    summary = next(o for c, o in zip(commands, outputs, strict=True) if "litproof verify" in c)
    assert re.search(r"^PROVED\s+1\b", summary, re.M) and re.search(r"^REFUTED\s+1\b", summary, re.M), summary
    lint = subprocess.run(
        [".venv/bin/ruff", "check", "derivations"], cwd=project, capture_output=True, text=True, check=False
    )
    assert lint.returncode == 0, f"the pasted snippet fails make check's linter:\n{lint.stdout}"
    page = (project / "docs" / "pinhole.md").read_text(encoding="utf-8")
    assert page.endswith("```claim\ndet-K-without-alpha\n```\n")
