"""Definitions, claims, derivations and figures, and the library that holds them.

Explanation
===========
A content module creates a :class:`Chapter` and registers items on it:

* :meth:`Chapter.variable` -- a free symbol of the vocabulary;
* :meth:`Chapter.define` -- a symbol and the expression that defines it;
* :meth:`Chapter.claim` -- a statement ``lhs op rhs`` under explicit hypotheses;
* :meth:`Chapter.derivation` -- a chain of expressions, each step with its reason;
* :meth:`Chapter.figure` -- a picture drawn from the chapter's own definitions.

Every item has a stable ``id`` tied to the paper (``eq-5``, ``a.9``, or a
descriptive id), a ``name`` that states the conclusion, and the file and line
where it was registered. A :class:`Library` gathers chapters, resolves a
symbol to its definition, expands definitions into explicit SymPy objects and
infers dependencies.
"""

from __future__ import annotations

import ast
import difflib
import fnmatch
import functools
import hashlib
import importlib
import json
import pkgutil
import re
import sys
from collections.abc import Callable, Iterable, Iterator
from dataclasses import KW_ONLY, dataclass, field, replace
from pathlib import Path
from typing import Any, ClassVar

import yaml
from sympy import (
    Basic,
    IndexedBase,
    MatrixSymbol,
    Symbol,
    srepr,
    sympify,
)

from .algebra import free_components, latex_of, target_of, without_notation
from .decide.numeric import NumericEvaluator
from .numbering import READING_FILE, label_problems, reading_problems, reading_rows

__all__ = [
    "Chapter",
    "Claim",
    "Definition",
    "Derivation",
    "Figure",
    "Item",
    "Library",
    "LibraryError",
    "Relation",
    "Source",
    "Step",
    "eq",
    "ge",
    "gt",
    "le",
    "lt",
    "ne",
]

OPS = ("=", "!=", "<=", "<", ">=", ">")

#: An item id: letters and digits, joined by single hyphens or dots (``eq-5``, ``a.9``, ``def-K``, ``lc-count-k3``).
ID_GRAMMAR = re.compile(r"[A-Za-z0-9]+(?:[.-][A-Za-z0-9]+)*")
#: An item name: words joined by single underscores, stating the conclusion (``det_fundamental_eq_zero``).
NAME_GRAMMAR = re.compile(r"[A-Za-z0-9]+(?:_[A-Za-z0-9]+)*")


@dataclass(frozen=True)
class Relation:
    """A statement or hypothesis ``lhs op rhs``."""

    lhs: Basic
    op: str
    rhs: Basic

    def __post_init__(self) -> None:
        if self.op not in OPS:
            raise ValueError(f"unknown relation {self.op!r}; use one of {OPS}")

    def key(self) -> str:
        """Return a canonical text form, for hashing."""
        return f"{srepr(self.lhs)} {self.op} {srepr(self.rhs)}"


def eq(lhs: Any, rhs: Any) -> Relation:
    """Return the relation ``lhs = rhs``."""
    return Relation(sympify(lhs), "=", sympify(rhs))


def ne(lhs: Any, rhs: Any = 0) -> Relation:
    """Return the relation ``lhs != rhs``."""
    return Relation(sympify(lhs), "!=", sympify(rhs))


def le(lhs: Any, rhs: Any) -> Relation:
    """Return the relation ``lhs <= rhs``."""
    return Relation(sympify(lhs), "<=", sympify(rhs))


def lt(lhs: Any, rhs: Any) -> Relation:
    """Return the relation ``lhs < rhs``."""
    return Relation(sympify(lhs), "<", sympify(rhs))


def ge(lhs: Any, rhs: Any) -> Relation:
    """Return the relation ``lhs >= rhs``."""
    return Relation(sympify(lhs), ">=", sympify(rhs))


def gt(lhs: Any, rhs: Any) -> Relation:
    """Return the relation ``lhs > rhs``."""
    return Relation(sympify(lhs), ">", sympify(rhs))


class LibraryError(ValueError):
    """A rule of the library is broken: a citation, a range, a notation. The message is located."""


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


@dataclass(frozen=True)
class Source:
    """Where an item was registered: a file and a line."""

    file: str
    line: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}"

    @property
    def relative(self) -> str:
        """Return the file path relative to the working directory when possible."""
        try:
            return str(Path(self.file).resolve().relative_to(Path.cwd().resolve()))
        except ValueError:
            return self.file

    def text(self) -> str:
        """Return the source lines of the statement that registered the item."""
        return _statement_text(self.file, self.line)


@functools.lru_cache(maxsize=64)
def _statements(file: str) -> tuple[list[str], list[tuple[int, int]]]:
    text = Path(file).read_text(encoding="utf-8")
    spans = [(n.lineno, n.end_lineno or n.lineno) for n in ast.walk(ast.parse(text)) if isinstance(n, ast.stmt)]
    return text.splitlines(), spans


def _statement_text(file: str, line: int) -> str:
    lines, spans = _statements(file)
    inner = [s for s in spans if s[0] <= line <= s[1]]
    start, end = min(inner, key=lambda s: s[1] - s[0]) if inner else (line, line)
    block = lines[start - 1 : end]
    indent = min((len(x) - len(x.lstrip()) for x in block if x.strip()), default=0)
    return "\n".join(x[indent:] for x in block)


@functools.lru_cache(maxsize=16384)
def _atoms(expr: Basic) -> tuple[frozenset[Basic], frozenset[Basic]]:
    """Return the symbols and the indexed bases of ``expr`` (a pure function of the expression: remembered)."""
    return frozenset(expr.atoms(Symbol, MatrixSymbol)), frozenset(expr.atoms(IndexedBase))


def _expressions(item: Item) -> list[Basic]:
    """Return every expression an item states: sides, hypotheses, substitutions, steps."""
    out: list[Basic] = []
    if isinstance(item, Definition):
        out = [item.symbol] + ([item.expr] if item.expr is not None else [])
    elif isinstance(item, Claim):
        out = [item.statement.lhs, item.statement.rhs]
    elif isinstance(item, Derivation):
        out = [item.start] + [s.expr for s in item.steps] + [s.factor for s in item.steps if s.factor is not None]
    out += [x for h in getattr(item, "hypotheses", ()) for x in (h.lhs, h.rhs)]
    out += [x for pair in getattr(item, "where", ()) for x in pair]
    return [sympify(e) for e in out]


def _caller(depth: int = 2) -> Source:
    frame = sys._getframe(depth)
    return Source(frame.f_code.co_filename, frame.f_lineno)


@dataclass(frozen=True, kw_only=True)
class Item:
    """What every item has: identity, provenance and errata status.

    Parameters
    ----------
    id : the stable id, tied to the paper (``eq-5``, ``a.9``) or descriptive.
    name : a snake_case name that states the conclusion.
    label : the paper's equation label, such as ``(5)``, or ``None``.
    as_printed : True for a statement kept exactly as the paper prints it,
        expected to be REFUTED; ``corrects`` then names the corrected claim.
    expect : ``"REFUTED"`` for a witness: a statement shown false on purpose,
        to prove that a hypothesis elsewhere is needed.
    doc : one sentence of meaning, in the reader's words (mathlib's ``/-- -/``);
        repeated in failure messages. It is not part of what the item says, so
        editing it re-checks nothing.
    """

    id: str
    name: str
    chapter: str
    source: Source
    label: str | None = None
    as_printed: bool = False
    corrects: str | None = None
    expect: str | None = None
    doc: str | None = None

    kind: ClassVar[str] = "item"


@dataclass(frozen=True, kw_only=True)
class Definition(Item):
    """A symbol and the expression that defines it (``expr is None``: a free variable)."""

    symbol: Basic
    expr: Basic | None = None
    hypotheses: tuple[Relation, ...] = ()

    @property
    def kind(self) -> str:  # type: ignore[override]
        """Return ``variable`` for a free symbol, ``definition`` otherwise."""
        return "variable" if self.expr is None else "definition"

    def key(self) -> str:
        """Return a canonical text form of what this definition says."""
        hyps = [h.key() for h in self.hypotheses]
        return json.dumps(
            [
                srepr(self.symbol),
                srepr(self.expr),
                hyps,
                self.symbol.assumptions0 if isinstance(self.symbol, Symbol) else {},
            ],
            sort_keys=True,
            default=str,
        )


@dataclass(frozen=True, kw_only=True)
class Claim(Item):
    """A statement ``lhs op rhs`` under explicit hypotheses.

    ``where`` substitutes symbols before checking: it states an equational
    hypothesis solved for one of its symbols (``{p: lam2*u + lam1*n}``).
    ``keep`` lists defined symbols that stay free, so the claim is proved for
    every value they could take (a stronger statement than for the defined one).
    ``ranges`` gives free index symbols and their integer ranges, ``(j, 1, 3)``:
    the claim is checked for every value of each. ``permutations`` names index
    symbols that run together over every permutation of ``1 .. n``.
    ``cites`` (derivation steps only) lists the ids the step is checked from:
    only the definitions reachable from them are expanded, and every other
    defined symbol stays opaque. ``None`` (a plain claim) expands every definition.
    """

    statement: Relation
    hypotheses: tuple[Relation, ...] = ()
    where: tuple[tuple[Basic, Basic], ...] = ()
    keep: tuple[Basic, ...] = ()
    ranges: tuple[tuple[Symbol, int, int], ...] = ()
    permutations: tuple[Symbol, ...] = ()
    cites: tuple[str, ...] | None = None
    kind: ClassVar[str] = "claim"

    def key(self) -> str:
        """Return a canonical text form of what this claim says."""
        return json.dumps(
            [
                self.statement.key(),
                [h.key() for h in self.hypotheses],
                [[srepr(a), srepr(b)] for a, b in self.where],
                [srepr(k) for k in self.keep],
                [[srepr(v), lo, hi] for v, lo, hi in self.ranges],
                [srepr(v) for v in self.permutations],
                self.expect,
                list(self.cites) if self.cites is not None else None,
            ],
            sort_keys=True,
        )


@dataclass(frozen=True)
class Step:
    """One step of a derivation: ``previous op expr``, with its reason.

    ``by`` names the item ids the step uses; ``rule`` is a short reason in
    words (a translatable message). ``factor``, when given, says the step
    multiplies the previous expression by that nonzero factor.
    """

    expr: Basic
    _: KW_ONLY
    by: tuple[str, ...] = ()
    rule: str | None = None
    op: str = "="
    factor: Basic | None = None
    source: Source | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "expr", sympify(self.expr))
        if self.factor is not None:
            object.__setattr__(self, "factor", sympify(self.factor))
        if self.source is None:
            object.__setattr__(self, "source", _caller(3))


@dataclass(frozen=True, kw_only=True)
class Derivation(Item):
    """An ordered chain of expressions; PROVED only when every step is."""

    start: Basic
    steps: tuple[Step, ...] = ()
    hypotheses: tuple[Relation, ...] = ()
    where: tuple[tuple[Basic, Basic], ...] = ()
    ranges: tuple[tuple[Symbol, int, int], ...] = ()
    kind: ClassVar[str] = "derivation"

    def step_claims(self) -> list[Claim]:
        """Return one claim per step, with ids ``<id>/step-<n>`` (the same objects on every call)."""
        return list(_step_claims(self))

    def _make_step_claims(self) -> list[Claim]:
        claims, previous = [], self.start
        for n, step in enumerate(self.steps, start=1):
            lhs = previous if step.factor is None else step.factor * previous
            claims.append(
                Claim(
                    id=f"{self.id}/step-{n}",
                    name=f"{self.name}_step_{n}",
                    chapter=self.chapter,
                    source=step.source or self.source,
                    label=self.label,
                    as_printed=self.as_printed,
                    statement=Relation(lhs, step.op, step.expr),
                    hypotheses=self.hypotheses
                    + ((Relation(step.factor, "!=", sympify(0)),) if step.factor is not None else ()),
                    where=self.where,
                    ranges=self.ranges,
                    cites=tuple(step.by),
                    doc=self.doc,
                )
            )
            previous = step.expr
        return claims


@functools.lru_cache(maxsize=1024)
def _step_claims(derivation: Derivation) -> tuple[Claim, ...]:
    return tuple(derivation._make_step_claims())


@dataclass(frozen=True, kw_only=True)
class Figure(Item):
    """A picture drawn at build time by ``draw(path)`` from the chapter's definitions."""

    draw: Callable[[Path], None]
    uses: tuple[str, ...] = ()
    kind: ClassVar[str] = "figure"


#: Every chapter ever created, with the module that created it (:meth:`Library.from_modules` reads it).
_CREATED: list[Chapter] = []


class Chapter:
    """The items of one content module, in the order they were registered."""

    def __init__(self, id: str) -> None:
        self.id = id
        self.items: dict[str, Item] = {}
        self.module = sys._getframe(1).f_globals.get("__name__", "")
        _CREATED.append(self)

    def _add(self, item: Item) -> Item:
        if item.id in self.items:
            raise ValueError(f"{item.source}: duplicate id {item.id!r} in chapter {self.id!r}")
        self.items[item.id] = item
        return item

    def variable(
        self,
        id: str,
        symbol: Basic,
        *,
        name: str,
        hypotheses: Iterable[Relation] = (),
        label: str | None = None,
        doc: str | None = None,
    ) -> Basic:
        """Register a free symbol of the vocabulary and return it."""
        item = Definition(
            id=id,
            name=name,
            chapter=self.id,
            source=_caller(),
            symbol=symbol,
            hypotheses=tuple(hypotheses),
            label=label,
            doc=doc,
        )
        self._add(item)
        return symbol

    def define(
        self,
        id: str,
        symbol: Basic,
        expr: Basic,
        *,
        name: str,
        hypotheses: Iterable[Relation] = (),
        label: str | None = None,
        doc: str | None = None,
    ) -> Basic:
        """Register ``symbol := expr`` and return the symbol."""
        item = Definition(
            id=id,
            name=name,
            chapter=self.id,
            source=_caller(),
            symbol=symbol,
            expr=sympify(expr),
            hypotheses=tuple(hypotheses),
            label=label,
            doc=doc,
        )
        self._add(item)
        return symbol

    def claim(
        self,
        id: str,
        statement: Relation,
        *,
        name: str,
        hypotheses: Iterable[Relation] = (),
        where: dict[Basic, Basic] | None = None,
        keep: Iterable[Basic] = (),
        ranges: Iterable[tuple[Symbol, int, int]] = (),
        permutations: Iterable[Symbol] = (),
        label: str | None = None,
        as_printed: bool = False,
        corrects: str | None = None,
        expect: str | None = None,
        doc: str | None = None,
    ) -> Claim:
        """Register the claim ``statement`` under ``hypotheses`` and return it."""
        item = Claim(
            id=id,
            name=name,
            chapter=self.id,
            source=_caller(),
            statement=statement,
            hypotheses=tuple(hypotheses),
            where=tuple((where or {}).items()),
            keep=tuple(keep),
            ranges=tuple(ranges),
            permutations=tuple(permutations),
            label=label,
            as_printed=as_printed,
            corrects=corrects,
            expect=expect,
            doc=doc,
        )
        self._add(item)
        return item

    def derivation(
        self,
        id: str,
        start: Basic,
        steps: Iterable[Step],
        *,
        name: str,
        hypotheses: Iterable[Relation] = (),
        where: dict[Basic, Basic] | None = None,
        ranges: Iterable[tuple[Symbol, int, int]] = (),
        label: str | None = None,
        as_printed: bool = False,
        corrects: str | None = None,
        doc: str | None = None,
    ) -> Derivation:
        """Register a chain ``start = steps[0].expr = ...`` and return it."""
        item = Derivation(
            id=id,
            name=name,
            chapter=self.id,
            source=_caller(),
            start=sympify(start),
            steps=tuple(steps),
            hypotheses=tuple(hypotheses),
            where=tuple((where or {}).items()),
            ranges=tuple(ranges),
            label=label,
            as_printed=as_printed,
            corrects=corrects,
            doc=doc,
        )
        self._add(item)
        return item

    def figure(
        self,
        id: str,
        draw: Callable[[Path], None],
        *,
        name: str,
        uses: Iterable[str] = (),
        label: str | None = None,
        doc: str | None = None,
    ) -> Figure:
        """Register a figure drawn by ``draw(path)`` and return it."""
        item = Figure(
            id=id, name=name, chapter=self.id, source=_caller(), draw=draw, uses=tuple(uses), label=label, doc=doc
        )
        self._add(item)
        return item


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
                    raise ValueError(f"{item.source}: duplicate id {item.id!r} (also at {self.items[item.id].source})")
                self.items[item.id] = item
                if isinstance(item, Definition):
                    if item.symbol in self.definitions:
                        raise ValueError(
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
            for expr in _expressions(item):
                for leaf in _atoms(expr)[0]:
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
        root = importlib.import_module(package)
        modules = [root]
        infos = pkgutil.walk_packages(root.__path__, prefix=f"{package}.")
        for info in sorted(infos, key=lambda i: i.name):
            modules.append(importlib.import_module(info.name))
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
            # every chapter the module created, even one whose name was later rebound
            found = [c for c in _CREATED if c.module == module.__name__] + [
                v for v in vars(module).values() if isinstance(v, Chapter)
            ]
            for value in found:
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
            copy = Chapter(chapter.id)
            copy.items = {k: (item if k == item.id else v) for k, v in chapter.items.items()}
            chapters.append(copy)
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
        key = (what, item.id)
        if (
            self.items.get(item.id) is not item and self.steps.get(item.id) is not item
        ):  # built outside the library: a mutant
            return compute()
        if key not in self._memo:
            self._memo[key] = compute()
        return self._memo[key]

    def direct_dependencies(self, item: Item) -> list[str]:
        """Return the ids of the definitions and claims ``item`` uses directly."""
        return list(self._remembered("direct", item, lambda: self._direct_dependencies(item)))

    def _direct_dependencies(self, item: Item) -> list[str]:
        exprs: list[Basic] = []
        ids: list[str] = []
        if isinstance(item, Definition):
            exprs = [item.expr] if item.expr is not None else []
            exprs += [x for h in item.hypotheses for x in (h.lhs, h.rhs)]
        elif isinstance(item, Claim):
            exprs = [item.statement.lhs, item.statement.rhs]
            exprs += [x for h in item.hypotheses for x in (h.lhs, h.rhs)] + [x for pair in item.where for x in pair]
        elif isinstance(item, Derivation):
            exprs = [item.start] + [s.expr for s in item.steps] + [s.factor for s in item.steps if s.factor is not None]
            exprs += [x for h in item.hypotheses for x in (h.lhs, h.rhs)] + [x for pair in item.where for x in pair]
            ids = [i for s in item.steps for i in s.by]
        elif isinstance(item, Figure):
            ids = list(item.uses)
        for expr in exprs:
            for leaf in sorted(self.leaves(expr), key=str):
                definition = self.definitions.get(leaf)
                if definition is not None and definition.id != item.id:
                    ids.append(definition.id)
        return list(dict.fromkeys(ids))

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
                for expr in _expressions(item):
                    for leaf in self.leaves(expr):
                        named.setdefault(str(leaf), leaf)
                        if isinstance(leaf, MatrixSymbol):
                            for e in free_components(leaf):
                                named[str(e)], parent[e] = e, leaf
            self._memo["symbols", ""] = (named, parent)
        return self._memo["symbols", ""]

    @staticmethod
    def leaves(expr: Basic) -> set[Basic]:
        """Return the symbols of ``expr``, and those of the arrays its indexed names stand for."""
        symbols, bases = _atoms(expr)
        leaves = set(symbols)
        for base in bases:
            target = target_of(base)
            if target is not None:
                leaves |= {target} if isinstance(target, MatrixSymbol) else Library.leaves(target)
        return leaves

    def expanded_definitions(self, claim: Claim, keep: frozenset = frozenset()) -> list[Definition]:
        """Return the definitions the checker expands for ``claim``: reached from its expressions, not via ``keep``."""
        exprs = [claim.statement.lhs, claim.statement.rhs] + [x for h in claim.hypotheses for x in (h.lhs, h.rhs)]
        exprs += [x for pair in claim.where for x in pair]
        stack = [leaf for e in exprs for leaf in self.leaves(e)]
        seen: dict[Basic, Definition] = {}
        while stack:
            leaf = stack.pop()
            definition = self.definitions.get(leaf)
            if leaf in keep or leaf in seen or definition is None or definition.expr is None:
                continue
            seen[leaf] = definition
            stack.extend(self.leaves(definition.expr))
            stack.extend(x for h in definition.hypotheses for side in (h.lhs, h.rhs) for x in self.leaves(side))
        return sorted(seen.values(), key=lambda d: d.id)

    def citation_closure(self, ids: Iterable[str], about: Claim | None = None) -> set[str]:
        """Return the definitions a citation lets a step expand.

        A cited definition grants itself and every definition it is written in
        terms of. A cited claim or derivation grants the definitions its own
        statement names, and everything it rests on only when it speaks about
        the step (``about``) itself, sharing one of its symbols: a lemma about
        ``q`` does not let a step about ``s`` unfold what ``q`` is made of.
        """
        out: set[str] = set()
        step_leaves = {leaf for e in _expressions(about) for leaf in self.leaves(e)} if about is not None else set()
        for id in ids:
            item = self.items[id]
            if isinstance(item, Definition):
                out.update(self._grants(item))
                continue
            named = [d for d in self.direct_dependencies(item) if isinstance(self.items.get(d), Definition)]
            out.update([id, *named])
            if step_leaves & {leaf for e in _expressions(item) for leaf in self.leaves(e)}:
                out.update(self.all_dependencies(item))
        return out

    def _grants(self, definition: Definition) -> list[str]:
        """Return what a cited definition grants: itself and every definition it is written in terms of."""
        return list(self._remembered("grants", definition, lambda: [definition.id, *self.all_dependencies(definition)]))

    def opaque_for(self, claim: Claim) -> tuple[Basic, ...]:
        """Return the defined symbols a derivation step may not expand: those no citation reaches."""
        if claim.cites is None:
            return ()
        allowed = self.citation_closure(claim.cites, about=claim)
        keep = frozenset(claim.keep)
        return tuple(d.symbol for d in self.expanded_definitions(claim, keep) if d.id not in allowed)

    def all_dependencies(self, item: Item) -> list[str]:
        """Return the ids ``item`` depends on, directly or through other items."""
        return list(self._remembered("all", item, lambda: self._all_dependencies(item)))

    def _all_dependencies(self, item: Item) -> list[str]:
        seen: dict[str, None] = {}
        stack = self.direct_dependencies(item)
        while stack:
            current = stack.pop()
            if current in seen:
                continue
            if current not in self.items:
                raise KeyError(f"{item.source}: {item.id} refers to unknown id {current!r}")
            seen[current] = None
            stack.extend(self.direct_dependencies(self.items[current]))
        return sorted(seen)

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
            targets = [target_of(b) for b in _atoms(expr)[1]]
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

    def inherited_hypotheses(self, item: Item) -> tuple[Relation, ...]:
        """Return the hypotheses carried by the definitions ``item`` depends on."""
        out: list[Relation] = []
        for id in self.all_dependencies(item):
            dep = self.items[id]
            if isinstance(dep, Definition):
                out.extend(dep.hypotheses)
        return tuple(dict.fromkeys(out))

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
            for expr in _expressions(item):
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


# -- departures from the printed text (append-only: the errata) ------------------


@dataclass(frozen=True)
class Departure(Item):
    """A place where the notes depart from the printed text without a false statement to refute.

    Explanation
    ===========
    A wrong index letter, a repeated equation number, a missing transpose in a
    size, a word such as "ray" where the mathematics covers a whole line: none of
    these is a statement the checker can refute, yet a reader comparing the notes
    with the paper must be told. A departure records what is printed, what the
    notes use instead and why. Its words come from the content, never from the
    engine; ``printed`` and ``used`` may be SymPy objects or relations, which are
    printed like every other formula.

    Parameters
    ----------
    title : a short heading for the entry, in words.
    printed : what the paper prints (words, a SymPy object or a :class:`Relation`).
    used : what the notes use instead (words, a SymPy object or a :class:`Relation`).
    why : the reason, in words.
    section : the paper's section, as a chapter id (default: the registering chapter).
    uses : the ids of the items that rely on the departure; they link back to it.
    """

    title: str = ""
    printed: Any = None
    used: Any = None
    why: str = ""
    section: str = ""
    uses: tuple[str, ...] = ()
    expect: str | None = "DEFINED"  # nothing to check: a departure is recorded, not decided
    kind = "departure"


def _register_departure(
    self: Chapter,
    id: str,
    *,
    title: str,
    printed: Any,
    used: Any,
    why: str,
    section: str | None = None,
    uses: Iterable[str] = (),
    name: str | None = None,
    label: str | None = None,
) -> Departure:
    """Register a departure from the printed text and return it."""
    item = Departure(
        id=id,
        name=name or id.replace("-", "_"),
        chapter=self.id,
        source=_caller(),
        label=label,
        title=title,
        printed=printed,
        used=used,
        why=why,
        section=section or self.id,
        uses=tuple(uses),
    )
    self._add(item)
    return item


Chapter.departure = _register_departure  # type: ignore[attr-defined]
__all__.append("Departure")
