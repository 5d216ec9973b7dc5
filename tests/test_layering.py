"""The one-way rule, executable: no engine module imports the content, or a module above it.

The layers, bottom to top, are listed in :data:`LAYERS` (ARCHITECTURE.md draws
them). A module may import modules of lower layers only, never one of its own
layer or above, and never the content package. Every import counts, including
those inside functions.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"

#: Bottom to top. A module may import only from layers below its own.
LAYERS: list[set[str]] = [
    {"litproof._version", "litproof._files", "litproof._browser"},
    {"litproof.algebra", "litproof.texclass"},
    {
        "litproof.printing",
        "litproof.decide.indices",
        "litproof.decide.numeric",
        "litproof.decide.rings",
        "litproof.decide.substitute",
        "litproof.numbering",
        "litproof.coverage",
    },
    {"litproof.items"},
    {"litproof.verdict", "litproof.decide.expand", "litproof.decide.limits"},
    {"litproof.decide.prepare"},
    {"litproof.decide.exact", "litproof.decide.sampling"},
    {"litproof.decide.walked"},
    {"litproof.decide.confirm"},
    {"litproof.checker", "litproof.verdict_words"},
    {"litproof.verify"},
    {"litproof.settings", "litproof.render", "litproof.mathjax", "litproof.pages"},
    {"litproof.errata", "litproof.ledger"},
    {"litproof.graph"},
    {"litproof.generated"},
    {"litproof.pdf", "litproof.words", "litproof.scaffold", "litproof.sitecheck"},
    {"litproof.cli", "litproof.pytest_plugin", "litproof.mkdocs_plugin"},
    {"litproof", "litproof.__main__", "litproof.decide"},
]
CONTENT = "derivations"


def module_name(path: Path) -> str:
    parts = list(path.relative_to(SRC).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports(path: Path) -> list[tuple[int, str]]:
    """Every module ``path`` imports (absolute names), with its line; ``from . import x`` names ``pkg.x`` too."""
    name = module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([node.module] if node.module else []))
            out.append((node.lineno, base))
            out += [(node.lineno, f"{base}.{a.name}") for a in node.names]
    return out


def layer_of(name: str) -> int | None:
    return next((n for n, layer in enumerate(LAYERS) if name in layer), None)


MODULES = sorted(SRC.rglob("*.py"))


def test_every_module_has_a_layer():
    missing = [module_name(p) for p in MODULES if layer_of(module_name(p)) is None]
    assert not missing, f"add these modules to LAYERS (and to ARCHITECTURE.md): {missing}"


@pytest.mark.parametrize("path", MODULES, ids=module_name)
def test_no_module_imports_the_content_or_a_module_above_it(path):
    name = module_name(path)
    own = layer_of(name)
    assert own is not None
    bad = []
    for line, target in imports(path):
        if target == CONTENT or target.startswith(CONTENT + "."):
            bad.append(
                f"{path.relative_to(SRC)}:{line}: imports the content ({target}); the engine knows nothing about it"
            )
        other = layer_of(target)
        if target.startswith("litproof") and other is not None and other >= own and target != name:
            bad.append(
                f"{path.relative_to(SRC)}:{line}: {name} (layer {own}) imports {target} (layer {other}), "
                "which is not below it"
            )
    assert not bad, "\n".join(bad)


def test_the_walk_sees_a_planted_upward_import(tmp_path):
    fake = tmp_path / "litproof" / "algebra.py"
    fake.parent.mkdir()
    fake.write_text("def f():\n    from .checker import check\n    import derivations.ch1_pinhole\n")
    globals()["SRC"], saved = tmp_path, SRC  # the planted tree stands in for src/
    try:
        found = imports(fake)
        assert (2, "litproof.checker") in found and (3, "derivations.ch1_pinhole") in found
        with pytest.raises(AssertionError, match="imports the content") as info:
            test_no_module_imports_the_content_or_a_module_above_it(fake)
        assert "layer 1) imports litproof.checker" in str(info.value)
    finally:
        globals()["SRC"] = saved


# -- issue 19, hole 54: the content imports litproof itself, never one of its modules ---------------------

ROOT = SRC.parent
CONTENT_FILES = sorted((ROOT / CONTENT).rglob("*.py")) + sorted((SRC / "litproof" / "template").rglob("*.py-tpl"))


def content_imports(path: Path) -> list[str]:
    """Return what ``path`` imports from litproof other than the package itself, each at its file:line."""
    bad = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        names = [a.name for a in node.names] if isinstance(node, ast.Import) else []
        if isinstance(node, ast.ImportFrom):
            names = [node.module or ""] if not node.level else []
        for name in names:
            if name.startswith("litproof."):
                bad.append(
                    f"{path.relative_to(ROOT)}:{node.lineno}: the content imports {name}, a module of the engine; "
                    "import from litproof itself (from litproof import ...), whose names are the public API"
                )
    return bad


@pytest.mark.parametrize("path", CONTENT_FILES, ids=lambda p: p.name)
def test_the_content_imports_only_the_package(path):
    bad = content_imports(path)
    assert not bad, "\n".join(bad)


def test_soundness_a_content_import_of_an_engine_module_is_located(tmp_path):
    chapter = tmp_path / "ch.py"
    chapter.write_text("from litproof import Chapter\nfrom litproof.algebra import Cross\nimport litproof.items\n")
    globals()["ROOT"], saved = tmp_path, ROOT
    try:
        assert [line.split(": ")[0] for line in content_imports(chapter)] == ["ch.py:2", "ch.py:3"]
    finally:
        globals()["ROOT"] = saved
