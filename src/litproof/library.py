"""The library: every chapter of a book, loaded, validated, with its dependencies and fingerprints.

Explanation
===========
:meth:`Library.from_package` imports a content package and gathers the
chapters its modules hold (:meth:`Library.from_modules`); the library then
holds the content to its rules, each broken rule a located line
(:class:`~litproof.model.LibraryError`): citations, ranges, names, notation,
anchors, the ``Main statements`` table, labels and the reading table. It
resolves a symbol to its definition, infers dependencies (through
:mod:`litproof.decide.citations`, the policy the checker uses) and
fingerprints every item for the proof cache.
"""

from __future__ import annotations

import ast
import difflib
import fnmatch
import functools
import hashlib
import importlib
import importlib.util
import json
import pkgutil
import re
import sys
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import yaml
from sympy import Basic, IndexedBase, MatrixSymbol, Symbol, srepr, sympify

import litproof.decide.citations as citations

from .algebra import free_components, latex_of, target_of, without_notation
from .chapter import Chapter, chapters_of
from .decide.numeric import NumericEvaluator
from .model import (
    ID_GRAMMAR,
    NAME_GRAMMAR,
    Claim,
    Definition,
    Derivation,
    Figure,
    Item,
    LibraryError,
    Relation,
    Source,
    atoms_of,
    expressions_of,
)
from .numbering import READING_FILE, label_problems, reading_problems, reading_rows

__all__ = ["Library", "LibraryError", "main_statement_problems", "main_statements"]


@functools.lru_cache(maxsize=4096)
def _leaf_latex(printer: Callable[[Basic], str], leaf: Basic) -> str:
    """Print a leaf (a pure function of the leaf, whose notation is part of it: remembered)."""
    return printer(leaf)


def _notation(leaf: Basic) -> str:
    """Say how a leaf prints, and how its entries do."""
    component = getattr(leaf, "component", None) if isinstance(leaf, MatrixSymbol) else None
    entries = (
        ""
        if not isinstance(leaf, MatrixSymbol)
        else f" with entries {component}"
        if component
        else " with no entry letter"
    )
    return f"{latex_of(leaf)}{entries}"


def _tex_key(tex: str) -> str:
    r"""TeX up to grouping braces and spaces: ``{\alpha}`` and ``\alpha`` print alike."""
    return "".join(ch for ch in tex if ch not in "{} ")


def main_statements(doc: str) -> list[str] | None:
    r"""Return the ids (or patterns) listed in a docstring's ``Main statements`` section, or None without one.

    Each entry is a line ``* id[, id ...]  gloss``; the ids end at two spaces or at `` : ``.

    Examples
    --------
    >>> doc = "Title.\n\nMain statements\n---------------\n"
    >>> main_statements(doc + "* eq-1, eq-2   two facts\n* a.9 : one more\n")
    ['eq-1', 'eq-2', 'a.9']
    """
    match = re.search(r"^Main statements\n-+\n(.*?)(?=^\S[^\n]*\n-+\n|\Z)", doc, re.S | re.M)
    if match is None:
        return None
    out = []
    for line in match.group(1).splitlines():
        if line.startswith("* "):
            head = re.split(r"\s{2,}|\s:\s", line[2:].strip(), maxsplit=1)[0]
            out += [x.strip() for x in head.split(",") if x.strip()]
    return out


def main_statement_problems(module: Any, chapter: Chapter) -> list[str]:
    """Compare a chapter module's ``Main statements`` with the claims and derivations it registers."""
    where = getattr(module, "__file__", None) or module.__name__
    listed = main_statements(module.__doc__ or "")
    if (
        listed is None
    ):  # no table of contents to hold to (tests/test_contract.py requires one of every chapter of the book)
        return []
    registered = [
        i.id for i in chapter.items.values() if not isinstance(i, (Definition, Figure))
    ]  # claims, derivations, departures
    out = [
        f"{where}: Main statements lists {p!r}, which no claim of the chapter matches"
        for p in listed
        if not fnmatch.filter(registered, p)
    ]
    missing = [i for i in registered if not any(fnmatch.fnmatchcase(i, p) for p in listed)]
    if missing:
        out.append(f"{where}: Main statements does not list {', '.join(missing)}")
    return out


def _find_spec(package: str) -> Any:
    try:
        return importlib.util.find_spec(package)
    except (ImportError, ValueError):
        return None


def _engine_imports(path: Path) -> list[str]:
    """Return a located error for each import of an engine submodule: the content imports ``litproof`` only."""
    try:
        tree = ast.parse(path.read_text(encoding="utf-8"))
    except (OSError, SyntaxError, ValueError):
        return []  # importing it says what is wrong, with its line
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and not node.level:
            names = [node.module or ""]
        else:
            continue
        for name in names:
            if name.startswith("litproof."):
                out.append(
                    f"{path}:{node.lineno}: imports {name}; the content imports only litproof itself "
                    f"(from litproof import ...); what it needs belongs in litproof's public API"
                )
    return out


def _import_content(name: str, folders: list[Path]) -> Any:
    """Import a content module; any failure is one line at the content's own file and line, never a traceback."""
    try:
        return importlib.import_module(name)
    except LibraryError:
        raise
    except Exception as exc:
        raise LibraryError(_located(exc, name, folders)) from None


def _located(exc: BaseException, name: str, folders: list[Path]) -> str:
    """Say where in the content ``exc`` was raised (its deepest frame in ``folders``) and what it was."""
    where = name
    tb = exc.__traceback__
    while tb is not None:
        file = Path(tb.tb_frame.f_code.co_filename)
        if any(file.resolve().is_relative_to(f.resolve()) for f in folders):
            where = f"{Source(str(file), tb.tb_lineno).relative}:{tb.tb_lineno}"
        tb = tb.tb_next
    if isinstance(exc, SyntaxError) and exc.filename:
        where = f"{Source(exc.filename, exc.lineno or 0).relative}:{exc.lineno or 0}"
    missing = re.match(r"cannot import name '(\w+)' from 'litproof'", str(exc))
    if isinstance(exc, ImportError) and missing:
        public = list(getattr(sys.modules.get("litproof"), "__all__", []))
        near = difflib.get_close_matches(missing.group(1), public, n=3, cutoff=0.6)
        hint = f"; did you mean {', '.join(near)}?" if near else "; its exports are listed in litproof.__all__"
        return f"{where}: litproof has no {missing.group(1)!r}{hint}"
    return f"{where}: {type(exc).__name__}: {exc}"


@dataclass
class Library:
    """All chapters of a book: lookup, expansion and dependencies."""

    chapters: list[Chapter] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.items: dict[str, Item] = {}
        self.definitions: dict[Basic, Definition] = {}
        for chapter in self.chapters:
            for item in chapter.items.values():
                if item.id in self.items:
                    raise LibraryError(
                        f"{item.source}: duplicate id {item.id!r} (also at {self.items[item.id].source}); "
                        "ids are global across chapters"
                    )
                self.items[item.id] = item
                if isinstance(item, Definition):
                    if item.symbol in self.definitions:
                        raise LibraryError(
                            f"{item.source}: {item.symbol} is defined twice (also {self.definitions[item.symbol].id})"
                        )
                    self.definitions[item.symbol] = item
        #: memos the engine's stages keep for this library (expansions, prepared forms); they die with it
        self.memo: dict[str, Any] = {}
        self._closures: dict[str, list[str]] = {}
        self._memo: dict[tuple[str, str], Any] = {}  # per item: dependencies, keys, fingerprints
        #: every derivation step, as a claim, by its id (``<derivation>/step-<n>``)
        self.steps: dict[str, Claim] = {
            c.id: c for item in self.items.values() if isinstance(item, Derivation) for c in item.step_claims()
        }
        self._validate()

    # -- the rules every library obeys, checked where the content is written --

    def _validate(self) -> None:
        """Raise :class:`LibraryError` at the first broken rule: citations, ranges, notation."""
        problems: list[str] = []
        for item in self.items.values():
            problems += self._citation_problems(item)
            for var, lo, hi in getattr(item, "ranges", ()):
                if int(lo) > int(hi):
                    problems.append(
                        f"{item.source}: {item.id}: the range of {var} is empty ({lo} .. {hi}); "
                        "an empty range proves nothing"
                    )
        problems += self._naming_problems()
        problems += self._cycle_problems()
        problems += self._notation_problems()
        problems += self._anchor_problems()
        if problems:
            raise LibraryError("\n".join(problems))

    def _unknown(self, where: Source, owner: str, what: str, id: str) -> str:
        near = difflib.get_close_matches(id, list(self.items), n=3)
        hint = f"; did you mean {', '.join(near)}?" if near else ""
        return f"{where}: {owner} {what} unknown id {id!r}{hint}"

    def _citation_problems(self, item: Item) -> list[str]:
        out: list[str] = []
        if item.corrects is not None:
            target = self.items.get(item.corrects)
            if target is None:
                out.append(self._unknown(item.source, item.id, "corrects", item.corrects))
            elif target.as_printed or target.expect is not None:
                out.append(
                    f"{item.source}: {item.id} corrects {item.corrects}, which is itself kept as printed; "
                    "name the corrected claim"
                )
        if isinstance(item, Figure):
            out += [self._unknown(item.source, item.id, "uses", u) for u in item.uses if u not in self.items]
        if isinstance(item, Derivation):
            for n, step in enumerate(item.steps, start=1):
                where, sid = step.source or item.source, f"{item.id}/step-{n}"
                if not step.by and not step.rule:
                    out.append(f"{where}: {sid} has no justification; give by=(ids...) or rule=...")
                for cited in step.by:
                    target = self.items.get(cited)
                    if target is None:
                        out.append(self._unknown(where, sid, "cites", cited))
                    elif target.as_printed or target.expect is not None or isinstance(target, Figure):
                        why = (
                            "a figure"
                            if isinstance(target, Figure)
                            else "kept as printed"
                            if target.as_printed
                            else "a witness, REFUTED on purpose"
                        )
                        out.append(
                            f"{where}: {sid} cites {cited}, which is {why}; "
                            "a step may cite only definitions and proved claims"
                        )
                    elif cited == item.id:
                        out.append(
                            f"{where}: {sid} cites its own derivation {item.id}; a chain cannot be its own reason"
                        )
        return out

    def _cycle_problems(self) -> list[str]:
        """Return a located error for each citation cycle: A's step cites B, and B's step cites A."""
        cites = {
            d.id: {c for s in d.steps for c in s.by if c in self.items}
            for d in self.items.values()
            if isinstance(d, Derivation)
        }
        out, done = [], set()
        for start in cites:
            stack, path = [(start, iter(sorted(cites[start])))], [start]
            while stack:
                node, children = stack[-1]
                child = next(children, None)
                if child is None:
                    stack.pop()
                    path.pop()
                    continue
                if child in path and child != node and child not in done:
                    loop = [*path[path.index(child) :], child]
                    out.append(
                        f"{self.items[start].source}: the derivations cite each other in a cycle: {' -> '.join(loop)}"
                    )
                    done.update(loop)
                elif child in cites and child not in path and child not in done:
                    stack.append((child, iter(sorted(cites[child]))))
                    path.append(child)
        return out

    def _naming_problems(self) -> list[str]:
        """Every id follows :data:`ID_GRAMMAR`; every name is a snake_case name used once."""
        out = []
        named: dict[str, Item] = {}
        for item in self.items.values():
            if not ID_GRAMMAR.fullmatch(item.id):
                out.append(
                    f"{item.source}: the id {item.id!r} is not of the form eq-5, a.9, def-K: "
                    "letters and digits joined by '-' or '.'"
                )
            if not NAME_GRAMMAR.fullmatch(item.name):
                out.append(
                    f"{item.source}: {item.id}: the name {item.name!r} is not words joined by single underscores"
                )
            other = named.setdefault(item.name, item)
            if other is not item:
                out.append(
                    f"{item.source}: {item.id} is named {item.name!r}, like {other.id} at {other.source}; "
                    "a name states one conclusion"
                )
        return out

    def _notation_problems(self) -> list[str]:
        """Two different leaves that print alike (up to braces and spaces) are an error naming both.

        So is one leaf declared with two notations (``scalar("x", "a")`` and
        ``scalar("x", "b")``): they are two symbols that the checker and the proof
        cache, which know a symbol by its name, could not tell apart.
        """
        from .printing import paper_latex  # the printer decides what a reader sees

        owners: dict[Basic, Item] = {d.symbol: d for d in self.definitions.values()}
        looked: set[Basic] = set(owners)  # a leaf is looked at once, however many formulas hold it
        for item in self.items.values():  # leaves no definition declares still print
            for expr in expressions_of(item):
                for leaf in atoms_of(expr)[0]:
                    if leaf in looked:
                        continue
                    looked.add(leaf)
                    if not str(leaf).endswith("__c") and not getattr(leaf, "is_integer", False):
                        owners[leaf] = item
        seen: dict[str, Basic] = {}
        bare: dict[Basic, Basic] = {}
        out = []
        for leaf, owner in owners.items():
            other = bare.setdefault(without_notation(leaf), leaf)
            if other != leaf:
                first = owners[other]
                out.append(
                    f"{owner.source}: {owner.id} declares {leaf!r} as {_notation(leaf)}, but {first.id} at "
                    f"{first.source} declares it as {_notation(other)}; one symbol, one notation"
                )
                continue
            tex = _leaf_latex(paper_latex, leaf)
            other = seen.setdefault(_tex_key(tex), leaf)
            if other != leaf:
                first = owners[other]
                out.append(
                    f"{owner.source}: {owner.id} ({leaf!r}) prints as {tex}, the same as {first.id} ({other!r}) "
                    f"at {first.source}; a reader could not tell them apart"
                )
        return out

    def _anchor_problems(self) -> list[str]:
        """Two ids whose page anchors coincide (``d-step-1`` and the step ``d/step-1``) are an error."""
        seen: dict[str, str] = {}
        out = []
        for id in list(self.items) + list(self.steps):
            key = id.replace("/", "-")
            if seen.setdefault(key, id) != id:
                item = self.items.get(id) or self.steps[id]
                out.append(f"{item.source}: {id} has the same page anchor as {seen[key]}; rename one")
        return out

    def content_problems(self) -> list[str]:
        """Return what a book's content may not do, each at its file and line: claims that check nothing, bad labels.

        :meth:`from_package`, the way every front end loads the content (``make
        verify``, ``make site``, the pytest items), raises on them. A library built by hand, as in a unit
        test, may still state ``x = x`` as a placeholder.
        """
        return self._tautology_problems() + self._label_problems()

    def _tautology_problems(self) -> list[str]:
        """Return a located error for each claim or step whose sides are one expression once SymPy has built them.

        SymPy simplifies as it builds: ``a / b * b`` is ``a`` before the checker
        sees it, so the divisor ``b`` is gone and no hypothesis is asked for it.
        """
        out = []
        for claim in [c for c in self.items.values() if isinstance(c, Claim)] + list(self.steps.values()):
            s = claim.statement
            if s.op in ("=", "<=", ">=") and s.lhs == s.rhs:
                out.append(
                    f"{claim.source}: {claim.id}: both sides are {s.lhs} once SymPy has built them, so the "
                    "claim checks nothing (SymPy cancels as it builds: a / b * b is a, and b is never checked). "
                    "Write the division as a definition, c.define(id, symbol, a / b, ...), so that its divisor "
                    "is checked, and state the claim about that symbol"
                )
        return out

    def _label_problems(self) -> list[str]:
        """Return what is wrong with the labels alone (:func:`litproof.numbering.label_problems`)."""
        return label_problems(list(self.items.values()))

    def reading_problems(self, rows: list[dict[str, Any]], table: str) -> list[str]:
        """Return what breaks the paper's numbering against its table (:func:`litproof.numbering.reading_problems`).

        ``rows`` come from :func:`~litproof.numbering.reading_rows`, each with its
        ``__line__``; ``table`` is the table's path, for the messages.
        """
        return reading_problems(self.items, rows, table)

    @classmethod
    def from_package(cls, package: str) -> Library:
        """Import every module of ``package``, subpackages included, and gather its chapters.

        The content is then held to :meth:`content_problems`, and, when the package
        has a reading table (``reading.yaml`` beside its ``__init__.py``), to
        :meth:`reading_problems`: its ``eq`` rows are the paper's numbers.
        """
        spec = _find_spec(package)
        if spec is None or not spec.submodule_search_locations:
            raise LibraryError(
                f"{package}: no content package of that name on the path (from {Path.cwd()}); "
                "set the plugin's package: in mkdocs.yml, or --package"
            )
        folders = [Path(d) for d in spec.submodule_search_locations]
        problems = [p for d in folders for f in sorted(d.rglob("*.py")) for p in _engine_imports(f)]
        if problems:
            raise LibraryError("\n".join(problems))
        root = _import_content(package, folders)
        modules = [root]
        infos = pkgutil.walk_packages(root.__path__, prefix=f"{package}.")
        for info in sorted(infos, key=lambda i: i.name):
            modules.append(_import_content(info.name, folders))
        loaded = {Path(str(m.__file__)).resolve() for m in modules if getattr(m, "__file__", None)}
        for directory in (Path(d) for d in root.__path__):
            stray = [
                f
                for f in sorted(directory.rglob("*.py"))
                if f.resolve() not in loaded and "__pycache__" not in f.parts and not f.name.startswith("test_")
            ]
            if stray:
                raise LibraryError(
                    f"{stray[0]}:1: this module of {package!r} is never imported "
                    "(its folder has no __init__.py); add one, or move the file"
                )
        library = cls.from_modules(modules)
        problems = library.content_problems()
        table = Path(str(root.__file__)).parent / READING_FILE if getattr(root, "__file__", None) else None
        if not problems and table is not None and table.is_file():  # the paper's numbers, one row each
            try:
                rows = reading_rows(table)
            except (ValueError, yaml.YAMLError) as exc:
                raise LibraryError(f"{table}:1: cannot read the reading table: {exc}") from None
            problems = library.reading_problems(rows, Source(str(table), 0).relative)
        if problems:
            raise LibraryError("\n".join(problems))
        return library

    @classmethod
    def from_modules(cls, modules: Iterable[Any]) -> Library:
        """Gather every :class:`Chapter` found at module level in ``modules``.

        A module whose docstring has a ``Main statements`` section must list
        there exactly the claims and derivations it registers (a pattern such
        as ``lc-count-k*`` stands for a family).
        """
        chapters: list[Chapter] = []
        problems: list[str] = []
        for module in modules:
            # the chapters the module created (a chapter imported from another module is that module's)
            for value in chapters_of(module):
                if value not in chapters:
                    chapters.append(value)
                    problems += main_statement_problems(module, value)
        if problems:
            raise LibraryError("\n".join(problems))
        return cls(chapters)

    def __getitem__(self, id: str) -> Item:
        return self.items[id]

    def __iter__(self) -> Iterator[Item]:
        return iter(self.items.values())

    def with_item(self, item: Item) -> Library:
        """Return a copy of the library in which ``item`` replaces the item of the same id."""
        chapters = []
        for chapter in self.chapters:
            chapters.append(chapter.replacing(item))
        return Library(chapters)

    def with_definition(self, id: str, expr: Basic) -> Library:
        """Return a copy of the library in which definition ``id`` says ``expr``."""
        definition = self.items[id]
        if not isinstance(definition, Definition):
            raise TypeError(f"{id} is a {definition.kind}, not a definition")
        return self.with_item(replace(definition, expr=sympify(expr)))

    def evaluate(self, expr: Basic, *, at: dict[Basic, float]) -> Any:
        """Return the value of ``expr`` at the point ``at``, in floating point, every definition computed.

        For figures: the numbers a picture is drawn from come from the same
        definitions the checker proves things about. A leaf that ``at`` leaves
        out and no definition fixes is 0.5.
        """
        return NumericEvaluator(self, dict(at)).value(sympify(expr))

    # -- dependencies ------------------------------------------------------
    def _remembered(self, what: str, item: Item, compute: Callable[[], Any]) -> Any:
        """Return ``compute()``, remembered per item of this library (items are frozen, so it cannot go stale)."""
        return citations.remembered(self, what, item, compute)

    def direct_dependencies(self, item: Item) -> list[str]:
        """Return the ids of the definitions and claims ``item`` uses directly."""
        return citations.direct_dependencies(self, item)

    def all_dependencies(self, item: Item) -> list[str]:
        """Return the ids ``item`` depends on, directly or through other items."""
        return citations.all_dependencies(self, item)

    def inherited_hypotheses(self, item: Item) -> tuple[Relation, ...]:
        """Return the hypotheses carried by the definitions ``item`` depends on."""
        return citations.inherited_hypotheses(self, item)

    def expanded_definitions(self, claim: Claim, keep: frozenset = frozenset()) -> list[Definition]:
        """Return the definitions the checker expands for ``claim`` (:mod:`litproof.decide.citations`)."""
        return citations.expanded_definitions(self, claim, keep)

    def citation_closure(self, ids: Iterable[str], about: Claim | None = None) -> set[str]:
        """Return the definitions a citation lets a step expand (:mod:`litproof.decide.citations`)."""
        return citations.citation_closure(self, ids, about)

    def opaque_for(self, claim: Claim) -> tuple[Basic, ...]:
        """Return the defined symbols a derivation step may not expand: those no citation reaches."""
        return citations.opaque_for(self, claim)

    leaves = staticmethod(citations.leaves)

    def symbol_named(self, name: str) -> Basic | None:
        """Return the leaf of this library called ``name`` (an entry ``v[2]`` of a vector too), or None.

        For what only a name survived of (a counterexample read back from the
        proof cache): the library's own leaves, not a global table, say what it was.
        """
        return self._symbols()[0].get(name)

    def matrix_of(self, entry: Basic) -> MatrixSymbol | None:
        """Return the vector or matrix leaf of this library that ``entry`` is a free component of, or None."""
        return self._symbols()[1].get(entry)

    def _symbols(self) -> tuple[dict[str, Basic], dict[Basic, MatrixSymbol]]:
        """Return every leaf by name, and the matrix leaf of each free component (built once)."""
        if ("symbols", "") not in self._memo:
            named: dict[str, Basic] = {}
            parent: dict[Basic, MatrixSymbol] = {}
            for item in self:
                for expr in expressions_of(item):
                    for leaf in self.leaves(expr):
                        named.setdefault(str(leaf), leaf)
                        if isinstance(leaf, MatrixSymbol):
                            for e in free_components(leaf):
                                named[str(e)], parent[e] = e, leaf
            self._memo["symbols", ""] = (named, parent)
        return self._memo["symbols", ""]

    def declared(self, item: Item) -> tuple[list[tuple[Symbol, str, bool]], list[MatrixSymbol]]:
        """Return what a check of ``item`` may rely on without a hypothesis: its symbols' assumptions, its sizes.

        The first list holds ``(symbol, assumption, value)`` for every assumption a
        symbol the check reaches was declared with (``positive=True`` lets the
        checker take ``sqrt(x**2)`` to be ``x``, ``nonzero=True`` lets ``z / z``
        be 1), except ``real=True``, which every scalar of the notes is
        (:func:`~litproof.algebra.scalar`). The second holds every vector and
        matrix the check reaches, whose sizes the statement may depend on
        (``A B = B A`` holds for 1 by 1 matrices). "Reaches": the statement, the
        hypotheses, ``where``, and every definition the checker expands; index
        symbols bound by a sum, a permutation, an index matrix or a range are
        left out (the claim prints their values).
        """
        return self._remembered("declared", item, lambda: self._declared(item))

    def _declared(self, item: Item) -> tuple[list[tuple[Symbol, str, bool]], list[MatrixSymbol]]:
        claims = item.step_claims() if isinstance(item, Derivation) else [item] if isinstance(item, Claim) else []
        exprs: list[Basic] = []
        bound: set[Basic] = set()
        for claim in claims:
            exprs += [claim.statement.lhs, claim.statement.rhs]
            exprs += [x for h in claim.hypotheses for x in (h.lhs, h.rhs)] + [x for pair in claim.where for x in pair]
            exprs += [d.expr for d in self.expanded_definitions(replace(claim, cites=None)) if d.expr is not None]
            bound |= {v for v, _, _ in claim.ranges} | set(claim.permutations)
        leaves: set[Basic] = set()
        free: set[Basic] = set()  # what no sum, permutation or index matrix binds
        for expr in exprs:
            leaves |= self.leaves(expr)
            free |= expr.free_symbols
            targets = [target_of(b) for b in atoms_of(expr)[1]]
            free |= {x for t in targets if t is not None for x in t.free_symbols}
        scalars, matrices = [], []
        for leaf in sorted(leaves - bound, key=str):
            if isinstance(leaf, MatrixSymbol):
                matrices.append(leaf)
            elif isinstance(leaf, Symbol) and leaf in free and not str(leaf).endswith("__c"):
                told = dict(getattr(leaf, "_assumptions_orig", {}))
                told.pop("commutative", None)
                if told.get("real") is True:
                    told.pop("real")
                scalars += [(leaf, key, bool(value)) for key, value in sorted(told.items())]
        return scalars, matrices

    def fingerprint(self, item: Item) -> str:
        """Return a sha256 over what ``item`` says and what its dependencies say.

        It covers the arrays behind indexed names (``components(...)``) and the
        notation of every leaf, so editing either re-checks the claims that use it.
        """
        return self._remembered("fingerprint", item, lambda: self._fingerprint(item))

    def _fingerprint(self, item: Item) -> str:
        deps = self.all_dependencies(item)
        if isinstance(item, Claim) and item.cites:  # what a step may expand depends on what its citations say
            deps = sorted(
                set(deps) | set(item.cites) | {d for c in item.cites for d in self.all_dependencies(self.items[c])}
            )
        parts = {
            "item": self._own_key(item),
            "deps": {d: self._own_key(self.items[d]) for d in deps},
            "arrays": self._array_keys([item, *(self.items[d] for d in deps)]),
        }
        return hashlib.sha256(json.dumps(parts, sort_keys=True).encode()).hexdigest()

    def _array_keys(self, items: Iterable[Item]) -> dict[str, str]:
        """Return srepr of every array behind an indexed name, and the notation of each leaf, that ``items`` name."""
        out: dict[str, str] = {}
        for item in items:
            for expr in expressions_of(item):
                for base in expr.atoms(IndexedBase):
                    target = target_of(base)
                    out[srepr(base)] = srepr(target) if target is not None else "unbound"
                for leaf in self.leaves(expr):
                    out[f"notation:{leaf}"] = latex_of(leaf) or ""
        return out

    def _own_key(self, item: Item) -> str:
        return self._remembered("key", item, lambda: self._own_key_uncached(item))

    def _own_key_uncached(self, item: Item) -> str:
        if isinstance(item, (Definition, Claim)):
            return item.key()
        if isinstance(item, Derivation):
            return json.dumps([c.key() for c in item.step_claims()])
        return item.id

    def dependents(self, id: str) -> list[str]:
        """Return the ids of every item that depends on ``id``."""
        return [item.id for item in self if id in self.all_dependencies(item)]
