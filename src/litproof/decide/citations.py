"""What a claim may use: its dependencies, the hypotheses it inherits, what a step's citations let it expand.

Explanation
===========
The citation policy, "a step is checked from what it cites", and the
dependency walk it rests on, over a book's items and definitions
(:class:`Book`: a :class:`~litproof.library.Library` is one). They decide
verdicts, so they live in :mod:`litproof.decide` and are covered by the engine
digest; the library calls them for its reports and fingerprints.

* :func:`direct_dependencies`, :func:`all_dependencies`: the definitions and claims an item uses;
* :func:`inherited_hypotheses`: the hypotheses its definitions carry;
* :func:`expanded_definitions`: the definitions the checker expands for a claim;
* :func:`citation_closure`, :func:`opaque_for`: what a derivation step may expand, and what stays opaque;
* :func:`unneeded_citations`: a warning for each citation the check did not need;
* :class:`Scope`: one claim as the checker decides it, built once (:func:`scope_of`, :func:`narrowed`)
  and handed to every stage, so that no stage returns to the library to ask what the claim may use.

Results are remembered per item in the book's ``memo`` (items are frozen, so
nothing goes stale); an item the book does not hold (a mutant built by a test)
is computed afresh.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, replace
from typing import Any, Protocol

from sympy import Basic, MatrixSymbol

from ..algebra import target_of
from ..model import Claim, Definition, Derivation, Figure, Item, Relation, atoms_of, expressions_of

__all__ = [
    "Book",
    "Scope",
    "all_dependencies",
    "citation_closure",
    "direct_dependencies",
    "expanded_definitions",
    "indirect_citations",
    "inherited_hypotheses",
    "leaves",
    "narrowed",
    "opaque_for",
    "scope_of",
    "unneeded_citations",
]


class Book(Protocol):
    """What deciding reads of a library: its items, its derivation steps, its definitions, and its memos."""

    @property
    def items(self) -> Mapping[str, Item]:
        """Every item by id."""

    @property
    def steps(self) -> Mapping[str, Claim]:
        """Every derivation step, as a claim, by id."""

    @property
    def definitions(self) -> Mapping[Basic, Definition]:
        """Every definition by its symbol."""

    @property
    def memo(self) -> dict[str, Any]:
        """The book's memos."""


def remembered(book: Book, what: str, item: Item, compute: Callable[[], Any]) -> Any:
    """Return ``compute()``, remembered per item of ``book``; an item the book does not hold is computed afresh."""
    if book.items.get(item.id) is not item and book.steps.get(item.id) is not item:  # built outside: a mutant
        return compute()
    memo = book.memo.setdefault("per-item", {})
    key = (what, item.id)
    if key not in memo:
        memo[key] = compute()
    return memo[key]


def leaves(expr: Basic) -> set[Basic]:
    """Return the symbols of ``expr``, and those of the arrays its indexed names stand for."""
    symbols, bases = atoms_of(expr)
    out = set(symbols)
    for base in bases:
        target = target_of(base)
        if target is not None:
            out |= {target} if isinstance(target, MatrixSymbol) else leaves(target)
    return out


def _sides(relations: Iterable[Relation]) -> list[Basic]:
    return [x for h in relations for x in (h.lhs, h.rhs)]


def direct_dependencies(book: Book, item: Item) -> list[str]:
    """Return the ids of the definitions and claims ``item`` uses directly."""
    return list(remembered(book, "direct", item, lambda: _direct_dependencies(book, item)))


def _direct_dependencies(book: Book, item: Item) -> list[str]:
    exprs: list[Basic] = []
    ids: list[str] = []
    if isinstance(item, Definition):
        exprs = ([item.expr] if item.expr is not None else []) + _sides(item.hypotheses)
    elif isinstance(item, Claim):
        exprs = [item.statement.lhs, item.statement.rhs, *_sides(item.hypotheses)]
        exprs += [x for pair in item.where for x in pair]
    elif isinstance(item, Derivation):
        exprs = [item.start] + [s.expr for s in item.steps] + [s.factor for s in item.steps if s.factor is not None]
        exprs += _sides(item.hypotheses) + [x for pair in item.where for x in pair]
        ids = [i for s in item.steps for i in s.by]
    elif isinstance(item, Figure):
        ids = list(item.uses)
    for expr in exprs:
        for leaf in sorted(leaves(expr), key=str):
            definition = book.definitions.get(leaf)
            if definition is not None and definition.id != item.id:
                ids.append(definition.id)
    return list(dict.fromkeys(ids))


def all_dependencies(book: Book, item: Item) -> list[str]:
    """Return the ids ``item`` depends on, directly or through other items."""
    return list(remembered(book, "all", item, lambda: _all_dependencies(book, item)))


def _all_dependencies(book: Book, item: Item) -> list[str]:
    seen: dict[str, None] = {}
    stack = direct_dependencies(book, item)
    while stack:
        current = stack.pop()
        if current in seen:
            continue
        if current not in book.items:
            raise KeyError(f"{item.source}: {item.id} refers to unknown id {current!r}")
        seen[current] = None
        stack.extend(direct_dependencies(book, book.items[current]))
    return sorted(seen)


def inherited_hypotheses(book: Book, item: Item) -> tuple[Relation, ...]:
    """Return the hypotheses carried by the definitions ``item`` depends on."""
    out: list[Relation] = []
    for id in all_dependencies(book, item):
        dep = book.items[id]
        if isinstance(dep, Definition):
            out.extend(dep.hypotheses)
    return tuple(dict.fromkeys(out))


def expanded_definitions(book: Book, claim: Claim, keep: frozenset = frozenset()) -> list[Definition]:
    """Return the definitions the checker expands for ``claim``: reached from its expressions, not via ``keep``."""
    exprs = [claim.statement.lhs, claim.statement.rhs, *_sides(claim.hypotheses)]
    exprs += [x for pair in claim.where for x in pair]
    stack = [leaf for e in exprs for leaf in leaves(e)]
    seen: dict[Basic, Definition] = {}
    while stack:
        leaf = stack.pop()
        definition = book.definitions.get(leaf)
        if leaf in keep or leaf in seen or definition is None or definition.expr is None:
            continue
        seen[leaf] = definition
        stack.extend(leaves(definition.expr))
        stack.extend(x for side in _sides(definition.hypotheses) for x in leaves(side))
    return sorted(seen.values(), key=lambda d: d.id)


def citation_closure(book: Book, ids: Iterable[str], about: Claim | None = None) -> set[str]:
    """Return the definitions a citation lets a step expand.

    A cited definition grants itself and every definition it is written in
    terms of. A cited claim or derivation grants the definitions its own
    statement names, and everything it rests on only when it speaks about
    the step (``about``) itself, sharing one of its symbols: a lemma about
    ``q`` does not let a step about ``s`` unfold what ``q`` is made of.
    """
    out: set[str] = set()
    step_leaves = {leaf for e in expressions_of(about) for leaf in leaves(e)} if about is not None else set()
    for id in ids:
        item = book.items[id]
        if isinstance(item, Definition):
            out.update(_grants(book, item))
            continue
        named = [d for d in direct_dependencies(book, item) if isinstance(book.items.get(d), Definition)]
        out.update([id, *named])
        if step_leaves & {leaf for e in expressions_of(item) for leaf in leaves(e)}:
            out.update(all_dependencies(book, item))
    return out


def _grants(book: Book, definition: Definition) -> list[str]:
    """Return what a cited definition grants: itself and every definition it is written in terms of."""
    return list(remembered(book, "grants", definition, lambda: [definition.id, *all_dependencies(book, definition)]))


def opaque_for(book: Book, claim: Claim) -> tuple[Basic, ...]:
    """Return the defined symbols a derivation step may not expand: those no citation reaches."""
    if claim.cites is None:
        return ()
    allowed = citation_closure(book, claim.cites, about=claim)
    keep = frozenset(claim.keep)
    return tuple(d.symbol for d in expanded_definitions(book, claim, keep) if d.id not in allowed)


def unneeded_citations(book: Book, claim: Claim) -> list[str]:
    """Return a warning for each citation that reaches no definition the step expands, or reaches one indirectly.

    The second kind (:func:`indirect_citations`): a step that unfolds a symbol it
    names must cite that symbol's definition, not one that merely reaches it.
    """
    used = {d.id for d in expanded_definitions(book, claim, frozenset(claim.keep))}
    unneeded = [
        f"{claim.id} cites {cited}, which the check did not need"
        for cited in claim.cites or ()
        if not (citation_closure(book, [cited], about=claim) & used)
    ]
    return unneeded + indirect_citations(book, claim)


def indirect_citations(book: Book, claim: Claim) -> list[str]:
    """Return a warning for each definition a step unfolds that it reaches only through another cited definition.

    A definition whose symbol the step names (in its sides, hypotheses or
    substitutions) and expands must be cited itself, or be granted by a cited
    claim; citing a definition the step does not name, which happens to be
    written in terms of it, would print "by (13b)" for a step that is (13).
    """
    if not claim.cites:
        return []
    named = {leaf for e in expressions_of(claim) for leaf in leaves(e)}
    lemmas = [c for c in claim.cites if not isinstance(book.items[c], Definition)]
    granted = citation_closure(book, lemmas, about=claim) if lemmas else set()
    out = []
    for definition in expanded_definitions(book, claim, frozenset(claim.keep)):
        if definition.symbol not in named or definition.id in claim.cites or definition.id in granted:
            continue
        cited = [d for d in (book.items[c] for c in claim.cites) if isinstance(d, Definition)]
        via = [
            d.id
            for d in cited
            if d.symbol not in named and definition.id in citation_closure(book, [d.id], about=claim)
        ]
        if via:
            out.append(
                f"{claim.id} unfolds {definition.id}, which it names, but cites {', '.join(via)}, which it does "
                f"not name and which only reaches {definition.id}; cite {definition.id}"
            )
    return out


@dataclass(frozen=True, eq=False)
class Scope:
    """One claim as the checker decides it: what every stage reads of it, built once (:func:`scope_of`).

    Parameters
    ----------
    book : the library the claim belongs to (its definitions, its memos).
    claim : the claim as checked: a derivation step's ``keep`` already holds the symbols no citation reaches.
    keep : the defined symbols that stay free (``claim.keep``).
    definitions : the definitions the check expands (:func:`expanded_definitions`, ``keep`` left out).
    inherited : the hypotheses those definitions carry (:func:`inherited_hypotheses`).
    opaque : the defined symbols the step may not expand, added to ``keep`` by :func:`narrowed`.
    """

    book: Book
    claim: Claim
    keep: frozenset[Basic]
    definitions: tuple[Definition, ...]
    inherited: tuple[Relation, ...]
    opaque: tuple[Basic, ...] = ()

    @property
    def hypotheses(self) -> tuple[Relation, ...]:
        """Return every hypothesis the check holds the claim to: its own, then those its definitions carry."""
        return self.claim.hypotheses + self.inherited


def scope_of(book: Book, claim: Claim, opaque: tuple[Basic, ...] = ()) -> Scope:
    """Return the :class:`Scope` of ``claim`` as it stands (its ``keep`` as given)."""
    keep = frozenset(claim.keep)
    definitions = tuple(expanded_definitions(book, claim, keep))
    return Scope(book, claim, keep, definitions, inherited_hypotheses(book, claim), opaque)


def narrowed(book: Book, claim: Claim) -> Scope:
    """Return the :class:`Scope` a derivation step is checked in: every defined symbol no citation reaches kept opaque.

    A plain claim (``cites`` is None) is checked as it stands.
    """
    opaque = opaque_for(book, claim)
    return scope_of(book, replace(claim, keep=claim.keep + opaque) if opaque else claim, opaque)
