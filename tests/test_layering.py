"""The one-way rule, executable: no engine module imports the content, or a module above it.

The layers, bottom to top, are listed in :data:`LAYERS` (ARCHITECTURE.md draws
them). A module may import modules of lower layers only, never one of its own
layer or above, and never the content package. Every import counts, including
those inside functions.
"""

from __future__ import annotations

import ast
import re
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
    {"litproof.model"},
    {"litproof.decide.citations", "litproof.chapter"},
    {"litproof.verdict", "litproof.library", "litproof.decide.expand", "litproof.decide.limits"},
    {"litproof.decide.prepare"},
    {"litproof.decide.exact", "litproof.decide.sampling"},
    {"litproof.decide.walked"},
    {"litproof.decide.confirm"},
    {"litproof.checker", "litproof.verdict_words"},
    {"litproof.verify"},
    {"litproof.settings", "litproof.render", "litproof.mathjax", "litproof.pages"},
    {"litproof.errata", "litproof.ledger"},
    {"litproof.graph", "litproof.pagecheck"},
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


# -- no module-level mutable state: nothing registers, nothing is handed over through a global ----------

#: the methods that change a list, dict or set in place
MUTATORS = frozenset({"append", "extend", "insert", "update", "add", "setdefault", "pop", "clear", "remove", "discard"})


def module_state(path: Path) -> list[str]:
    """Return each place ``path`` keeps state at module level: a ``global``, a write to a module-level name or
    to an imported engine name (``HOOKS.update(...)``, ``_CREATED.append(self)``, ``TABLE[k] = v``)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    shared = {t.id for node in tree.body if isinstance(node, (ast.Assign, ast.AnnAssign)) for t in _targets(node)}
    shared |= {
        a.asname or a.name
        for node in tree.body
        if isinstance(node, ast.ImportFrom) and (node.level or (node.module or "").startswith("litproof"))
        for a in node.names
    }
    where = path.relative_to(SRC)
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Global):
            out.append(f"{where}:{node.lineno}: global {', '.join(node.names)}: pass it as an argument instead")
        elif (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Attribute)
            and node.func.attr in MUTATORS
            and isinstance(node.func.value, ast.Name)
            and node.func.value.id in shared
        ):
            out.append(f"{where}:{node.lineno}: {node.func.value.id}.{node.func.attr}(...) changes module-level state")
        elif isinstance(node, (ast.Assign, ast.AugAssign)):
            for t in node.targets if isinstance(node, ast.Assign) else [node.target]:
                if isinstance(t, ast.Subscript) and isinstance(t.value, ast.Name) and t.value.id in shared:
                    out.append(f"{where}:{node.lineno}: {t.value.id}[...] = ... changes module-level state")
    return sorted(out, key=lambda line: int(line.split(":")[1]))


def _targets(node: ast.Assign | ast.AnnAssign) -> list[ast.Name]:
    targets = node.targets if isinstance(node, ast.Assign) else [node.target]
    return [t for t in targets if isinstance(t, ast.Name)]


@pytest.mark.parametrize("path", MODULES, ids=module_name)
def test_no_module_keeps_state_at_module_level(path):
    found = module_state(path)
    assert not found, "\n".join(found)


def test_the_state_scan_sees_a_registry_a_hook_table_and_a_worker_global(tmp_path):
    fake = tmp_path / "litproof" / "items.py"
    fake.parent.mkdir()
    fake.write_text(
        "from .render import HOOKS\n_CREATED = []\n_WORKER = None\n"
        "class Chapter:\n    def __init__(self):\n        _CREATED.append(self)\n"
        "def run(batch):\n    global _WORKER\n    _WORKER = batch\n    HOOKS['block:x'] = run\n"
    )
    globals()["SRC"], saved = tmp_path, SRC
    try:
        found = module_state(fake)
    finally:
        globals()["SRC"] = saved
    assert found == [
        "litproof/items.py:6: _CREATED.append(...) changes module-level state",
        "litproof/items.py:8: global _WORKER: pass it as an argument instead",
        "litproof/items.py:10: HOOKS[...] = ... changes module-level state",
    ]


# -- ARCHITECTURE.md's picture is LAYERS, drawn ---------------------------------------------------------------

ARCHITECTURE = SRC.parent / "ARCHITECTURE.md"


def drawn_layers(text: str) -> list[tuple[int, set[str]]]:
    """Return ``(line, modules)`` for each layer ARCHITECTURE.md draws below the content, top to bottom."""
    lines = text.splitlines()
    start = lines.index("```text") + 1
    out = []
    for n in range(start, len(lines)):
        line = lines[n]
        if line.startswith("```"):
            break
        if "derivations/" in line or set(line.strip()) <= {"─"}:
            continue
        names = re.split(r"\s{2,}", line.strip())[0]
        modules = set()
        for part in names.split(" · "):
            part = re.sub(r"\s*\(__init__\)$", "", part.strip())
            modules.add("litproof" if part == "litproof" else "litproof." + part.replace("/", "."))
        out.append((n + 1, modules))
    return out


def test_the_architecture_picture_is_the_layering_test():
    drawn = drawn_layers(ARCHITECTURE.read_text(encoding="utf-8"))
    wanted = list(reversed(LAYERS))
    problems = [
        f"ARCHITECTURE.md:{line}: draws {sorted(modules)}, LAYERS has {sorted(layer)} there"
        for (line, modules), layer in zip(drawn, wanted, strict=False)
        if modules != layer
    ]
    if len(drawn) != len(wanted):
        problems.append(f"ARCHITECTURE.md draws {len(drawn)} layers, LAYERS has {len(wanted)}")
    assert not problems, "\n".join(problems)


# -- deciding never prints: nothing under decide/ (nor the checker, nor the data model) imports a presentation module

#: the modules that print or present: what deciding may never import (their edits leave the proof cache warm)
PRESENTATION = frozenset(
    {
        "litproof.printing",
        "litproof.render",
        "litproof.mathjax",
        "litproof.pages",
        "litproof.pdf",
        "litproof.errata",
        "litproof.ledger",
        "litproof.graph",
        "litproof.generated",
        "litproof.pagecheck",
    }
)
DECIDING = frozenset({"litproof.checker", "litproof.verdict", "litproof.model", "litproof.algebra"})


def deciding_prints(path: Path) -> list[str]:
    """Return a located line for each import of a presentation module by a module that decides."""
    name = module_name(path)
    if not (name.startswith("litproof.decide") or name in DECIDING):
        return []
    where = path.relative_to(SRC)
    return [
        f"{where}:{line}: {name} imports {target}: deciding never prints; carry values in the Result, print them "
        "in the pages"
        for line, target in imports(path)
        if target in PRESENTATION
    ]


@pytest.mark.parametrize("path", MODULES, ids=module_name)
def test_deciding_never_imports_the_printer(path):
    found = deciding_prints(path)
    assert not found, "\n".join(found)


def test_the_printer_scan_sees_a_planted_import_in_a_function(tmp_path):
    fake = tmp_path / "litproof" / "decide" / "sampling.py"
    fake.parent.mkdir(parents=True)
    fake.write_text('"""x"""\n\n\ndef f():\n    from ..printing import paper_latex\n')
    globals()["SRC"], saved = tmp_path, SRC
    try:
        found = deciding_prints(fake)
    finally:
        globals()["SRC"] = saved
    assert found and found[0].startswith(
        "litproof/decide/sampling.py:5: litproof.decide.sampling imports litproof.printing"
    )
