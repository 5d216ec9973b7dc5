"""The data model: relations, items, derivation steps, departures. Frozen, and nothing else.

Explanation
===========
Every item has a stable ``id`` tied to the paper (``eq-5``, ``a.9``, or a
descriptive id), a ``name`` that states the conclusion, and the file and line
where it was registered (:class:`Source`). Items are frozen dataclasses: the
authoring API (:mod:`litproof.chapter`) builds them, the library
(:mod:`litproof.library`) gathers them, the checker (:mod:`litproof.checker`)
decides them. Nothing here prints, loads or decides.
"""

from __future__ import annotations

import ast
import functools
import json
import re
import sys
from collections.abc import Callable
from dataclasses import KW_ONLY, dataclass
from pathlib import Path
from typing import Any, ClassVar

from sympy import Basic, IndexedBase, MatrixSymbol, Symbol, srepr, sympify

__all__ = [
    "ID_GRAMMAR",
    "NAME_GRAMMAR",
    "OPS",
    "Claim",
    "Definition",
    "Departure",
    "Derivation",
    "Figure",
    "Item",
    "LibraryError",
    "Relation",
    "Source",
    "Step",
    "atoms_of",
    "caller_source",
    "eq",
    "expressions_of",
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
def atoms_of(expr: Basic) -> tuple[frozenset[Basic], frozenset[Basic]]:
    """Return the symbols and the indexed bases of ``expr`` (a pure function of the expression: remembered)."""
    return frozenset(expr.atoms(Symbol, MatrixSymbol)), frozenset(expr.atoms(IndexedBase))


def expressions_of(item: Item) -> list[Basic]:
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


def caller_source(depth: int = 2) -> Source:
    """Return the file and line ``depth`` frames up: where the item being built was registered."""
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
            object.__setattr__(self, "source", caller_source(3))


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


@dataclass(frozen=True, kw_only=True)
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
