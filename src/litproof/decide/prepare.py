"""Preparing a claim: its sides and hypotheses, expanded, with matrix algebra applied.

Explanation
===========
:func:`symbolic_forms` expands the definitions a claim reaches, matrices kept
whole; :func:`matrix_simplify` lets SymPy's matrix algebra cancel what it can
(``Q^{-1} Q = I``, ``[a]_x a = 0``); :func:`prepare_claim` writes everything
out into explicit entries (a free matrix that occurs only inverted becomes a
free matrix of its own, :func:`opaque_inverses`). :func:`walks` says when a
claim over index ranges is walked (:mod:`litproof.decide.walked`) instead.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from sympy import (
    Basic,
    Determinant,
    ImmutableMatrix,
    IndexedBase,
    Integer,
    Inverse,
    MatMul,
    MatPow,
    MatrixSymbol,
    Pow,
    Symbol,
    Transpose,
    Tuple,
    ZeroMatrix,
    cos,
    cot,
    csc,
    log,
    preorder_traversal,
    sec,
    sin,
    tan,
)
from sympy.matrices.expressions.matexpr import MatrixExpr
from sympy.tensor.array import NDimArray

from ..algebra import Dims, JacobianRank, Skew, components, free_components, has_index_sums, latex_of, matrix, target_of
from ..model import Claim
from .citations import Scope
from .expand import expander, explicit, symbolic
from .indices import grid_size

__all__ = [
    "WALK_ABOVE",
    "Prepared",
    "divides",
    "divisors_of",
    "entries_of",
    "gridded",
    "is_matrix",
    "matrix_simplify",
    "numeric_leaves",
    "prepare_claim",
    "prepare_for_sampling",
    "shape_of",
    "simplified",
    "symbolic_forms",
    "walked_sums",
    "walks",
]


@dataclass
class Prepared:
    """A claim written out: both sides, the relation, the hypotheses, the opaque inverses, the symbols."""

    lhs: Basic
    rhs: Basic
    op: str
    hyps: list[tuple[Basic, str, Basic]]
    opaque: dict[Basic, Basic]
    symbols: list[Symbol]
    constant_sides: bool = False


def symbolic_forms(scope: Scope) -> tuple[Basic, Basic, list[tuple[Basic, str, Basic]]]:
    """Return lhs, rhs and hypotheses with definitions expanded but matrices kept whole (remembered by the library)."""
    forms = expander(scope.book).forms
    key = scope.claim.key()
    if key not in forms:
        forms[key] = _symbolic_forms_uncached(scope)
    return forms[key]  # type: ignore[return-value]


def _symbolic_forms_uncached(scope: Scope) -> tuple[Basic, Basic, list[tuple[Basic, str, Basic]]]:
    library, claim, keep = scope.book, scope.claim, scope.keep
    where = {target: symbolic(library, value, keep) for target, value in claim.where}

    def sym(e: Basic) -> Basic:
        out = symbolic(library, e, keep)
        return out.xreplace(where) if where else out

    hyps = [(sym(h.lhs), h.op, sym(h.rhs)) for h in scope.hypotheses]
    ranges = () if walks(claim) else claim.ranges
    lhs, rhs = sym(gridded(claim.statement.lhs, ranges)), sym(gridded(claim.statement.rhs, ranges))
    used = set().union(*(e.free_symbols for e in [lhs, rhs] + [x for h in hyps for x in (h[0], h[2])]))
    entries: dict[Basic, Basic] = {}
    for target, value in where.items():  # entries written out elsewhere follow their vector
        if isinstance(target, MatrixSymbol) and used & set(free_components(target)):
            entries.update(dict(zip(free_components(target), explicit(library, value, keep), strict=True)))
    if entries:
        lhs, rhs = lhs.xreplace(entries), rhs.xreplace(entries)
        hyps = [(a.xreplace(entries), op, b.xreplace(entries)) for a, op, b in hyps]
    return lhs, rhs, hyps


#: A claim over more index values than this is walked (:mod:`litproof.decide.indices`), not written out as a column.
WALK_ABOVE = 64


def walks(claim: Claim) -> bool:
    """Return True when a claim's index ranges are checked by walking them one index at a time.

    A claim whose hypotheses speak of its indices is always walked: only the
    walker honours a hypothesis at each index value.
    """
    if claim.permutations:
        return True
    if not claim.ranges:
        return False
    indices = {v for v, _, _ in claim.ranges}
    on_indices = any((h.lhs.free_symbols | h.rhs.free_symbols) & indices for h in claim.hypotheses)
    return on_indices or grid_size(claim.ranges) > WALK_ABOVE or claim.statement.op not in {"=", "!="}


def gridded(e: Basic, ranges: Sequence[tuple[Symbol, int, int]]) -> Basic:
    """Return ``e`` for every value of the index ranges, as one column (or ``e`` itself); remembered."""
    if not ranges:
        return e
    return _gridded(e, tuple(ranges))


@functools.lru_cache(maxsize=256)
def _gridded(e: Basic, ranges: tuple[tuple[Symbol, int, int], ...]) -> Basic:
    combos = itertools.product(*(range(lo, hi + 1) for _, lo, hi in ranges))
    values = [e.xreplace({v: Integer(n) for (v, _, _), n in zip(ranges, combo, strict=True)}) for combo in combos]
    return ImmutableMatrix(len(values), 1, values)


def walked_sums(e: Basic) -> bool:
    """Return True when ``e`` has an index sum (SymPy's ``doit`` is slow there; :mod:`.indices` writes it out)."""
    return has_index_sums(e)


def matrix_simplify(e: Basic) -> Basic:
    """Distribute products and let SymPy's matrix algebra cancel (``Q^{-1} Q = I``, scalars).

    Two facts about the cross-product matrix are applied too: ``[a]_x a = 0``
    and ``a^T [a]_x = 0`` (a vector is orthogonal to its cross product with anything).
    Index sums are left alone: they are written out by :mod:`litproof.decide.indices`.
    """
    if isinstance(e, NDimArray) or walked_sums(e):
        return e
    out = e.doit()
    if out.has(Skew):
        out = _skew_rules(out).doit()
    out = out.expand().doit()
    return _skew_rules(out).doit() if out.has(Skew) else out


@functools.lru_cache(maxsize=64)
def simplified(e: Basic) -> Basic:
    """:func:`matrix_simplify`, remembered for the expressions of the claims being checked."""
    return matrix_simplify(e)


def _skew_rules(e: Basic) -> Basic:
    if not e.args:
        return e
    e = e.func(*[_skew_rules(a) for a in e.args]) if any(a.args for a in e.args) else e
    if isinstance(e, MatMul):
        args = list(e.args)
        for n in range(len(args) - 1):
            left, right = args[n], args[n + 1]
            skew_left = (
                left.args[0]
                if isinstance(left, Skew)
                else left.arg.args[0]
                if isinstance(left, Transpose) and isinstance(left.arg, Skew)
                else None
            )
            if skew_left is not None and skew_left == right:
                return ZeroMatrix(*e.shape)
            if isinstance(left, Transpose) and isinstance(right, Skew) and left.arg == right.args[0]:
                return ZeroMatrix(*e.shape)
    return e


def is_matrix(e: Basic) -> bool:
    """Return True for a matrix (an ``Indexed`` entry has a ``shape`` that raises, so test types)."""
    return isinstance(e, (MatrixExpr, ImmutableMatrix))


def divisors_of(exprs: Iterable[Basic]) -> list[Basic]:
    """Return what must be nonzero for ``exprs`` to make sense: denominators, determinants of inverses."""
    out: list[Basic] = []
    for e in exprs:
        for node in preorder_traversal(e):
            if isinstance(node, Pow) and node.exp.is_negative:
                out.append(node.base)
            elif isinstance(node, Inverse) or (isinstance(node, MatPow) and node.exp.is_negative):
                out.append(Determinant(node.args[0]))
            elif isinstance(node, (tan, sec)):  # sin/cos and 1/cos: undefined where cos vanishes
                out.append(cos(node.args[0]))
            elif isinstance(node, (cot, csc)):
                out.append(sin(node.args[0]))
            elif isinstance(node, log):
                out.append(node.args[0])
    return list(dict.fromkeys(out))


def has_poles(e: Basic) -> bool:
    """Return True when ``e`` has a function that is undefined somewhere (tan, log, ...)."""
    return isinstance(e, Basic) and bool(e.atoms(tan, cot, sec, csc, log))


def _opaque_inverses(exprs: list[Basic], hyps: list[tuple[Basic, str, Basic]]) -> dict[Basic, Basic]:
    """Map ``Inverse(Q)`` to a free matrix wherever the free matrix ``Q`` occurs only inverted.

    An identity that holds for every matrix ``W`` holds for ``W = Q^{-1}``, so the
    entries of ``Q^{-1}`` may be fresh symbols instead of ``adj(Q)/det(Q)``. The
    hypothesis ``det Q != 0`` becomes ``det W != 0``.
    """
    if any(e.has(JacobianRank) for e in exprs):
        return {}  # a Jacobian is taken with respect to named entries: keep them
    inverses = {
        n for e in exprs for n in preorder_traversal(e) if isinstance(n, Inverse) and isinstance(n.arg, MatrixSymbol)
    }
    out: dict[Basic, Basic] = {}
    for inv in inverses:
        q = inv.arg
        hidden = [e.xreplace({inv: ZeroMatrix(*q.shape)}) for e in exprs]
        det_hyps = [h for h in hyps if h[1] == "!=" and h[0] == Determinant(q) and h[2] == 0]
        others = [x for h in hyps if h not in det_hyps for x in (h[0], h[2])]
        if any(q in e.atoms(MatrixSymbol) for e in hidden + others):
            continue
        # a leaf of its own, declared as the constructors declare theirs: it prints as the inverse it hides
        out[inv] = matrix(f"{q.name}^-1", rf"{latex_of(q) or q.name}^{{-1}}", *q.shape)
        out[Determinant(q)] = Determinant(out[inv])
    return out


def prepare_claim(scope: Scope, opaque_inverses: bool = True) -> Prepared:
    """Expand a claim into explicit sides, hypotheses and symbols; free matrices seen only inverted become opaque."""
    library, claim, keep = scope.book, scope.claim, scope.keep
    slhs, srhs, shyps = symbolic_forms(scope)
    slhs, srhs = simplified(slhs), simplified(srhs)
    # entries taken through components(...) come from their own expanded definitions
    targets = {
        b: matrix_simplify(symbolic(library, target_of(b), keep))
        for e in (slhs, srhs)
        for b in e.atoms(IndexedBase)
        if target_of(b) is not None
    }
    opaque = _opaque_inverses([slhs, srhs, *targets.values()], shyps) if opaque_inverses else {}
    if targets:
        rebased = {b: components(t.xreplace(opaque)) for b, t in targets.items()}
        slhs, srhs = slhs.xreplace(rebased), srhs.xreplace(rebased)
    if opaque:
        slhs, srhs = slhs.xreplace(opaque), srhs.xreplace(opaque)
        shyps = [(a.xreplace(opaque), op, b.xreplace(opaque)) for a, op, b in shyps]
    lhs, rhs = explicit(library, slhs, keep), explicit(library, srhs, keep)
    hyps = [(explicit(library, a, keep), op, explicit(library, b, keep)) for a, op, b in shyps]
    symbols: set[Symbol] = set()
    for e in [lhs, rhs] + [x for h in hyps for x in (h[0], h[2])]:
        symbols |= {s for s in e.free_symbols if isinstance(s, Symbol)}
    return Prepared(lhs, rhs, claim.statement.op, hyps, opaque, sorted(symbols, key=lambda s: s.name))


def prepare_for_sampling(scope: Scope) -> Prepared:
    """Return what the falsifier needs once matrix algebra has decided: the symbols and the hypotheses."""
    library, claim, keep = scope.book, scope.claim, scope.keep
    slhs, srhs, shyps = symbolic_forms(scope)
    hyps = [(explicit(library, a, keep), op, explicit(library, b, keep)) for a, op, b in shyps]
    symbols: set[Symbol] = set()
    exprs = [slhs, srhs] + [
        symbolic(library, target_of(b), keep)
        for e in (slhs, srhs)
        for b in e.atoms(IndexedBase)
        if target_of(b) is not None
    ]
    for e in exprs:
        symbols |= {x for x in e.free_symbols if isinstance(x, Symbol) and not str(x).endswith("__c")}
        for leaf in e.atoms(MatrixSymbol):
            symbols |= set(free_components(leaf))
    constant = not symbols
    for a, _, b in hyps:
        symbols |= {x for x in (a.free_symbols | b.free_symbols) if isinstance(x, Symbol)}
    zero = Integer(0)
    return Prepared(zero, zero, claim.statement.op, hyps, {}, sorted(symbols, key=lambda x: x.name), constant)


def numeric_leaves(e: Basic, at: dict[Basic, Basic]) -> dict[Basic, Basic]:
    """Map each leaf of ``e`` whose entries all have values in ``at`` to the matrix (or number) of those values."""
    out: dict[Basic, Basic] = {}
    for leaf in e.atoms(Symbol, MatrixSymbol):
        if isinstance(leaf, MatrixSymbol):
            entries = list(free_components(leaf))
            if all(x in at for x in entries):
                out[leaf] = ImmutableMatrix(*leaf.shape, [at[x] for x in entries])
        elif leaf in at:
            out[leaf] = at[leaf]
    return out


def entries_of(e: Basic) -> list[Basic]:
    """Return the entries of a matrix or tuple, or ``[e]`` for a scalar."""
    if isinstance(e, ImmutableMatrix):
        return list(e)
    if isinstance(e, (Tuple, Dims)):
        return list(e.args)
    return [e]


def shape_of(e: Basic) -> tuple:
    """Return the shape of a matrix or tuple, or ``()`` for a scalar."""
    if isinstance(e, ImmutableMatrix):
        return tuple(e.shape)
    if isinstance(e, (Tuple, Dims)):
        return (len(e.args),)
    return ()


def divides(e: Basic) -> bool:
    """Return True when ``e`` divides by something (so it may be undefined somewhere)."""
    return any((isinstance(n, Pow) and n.exp.is_negative) or isinstance(n, Inverse) for n in preorder_traversal(e))
