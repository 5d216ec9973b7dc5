"""Expanding definitions: from a claim as written to explicit SymPy objects.

Explanation
===========
The exact checker sees a claim in two forms. :func:`symbolic` replaces each
defined symbol by its definition and keeps matrix symbols whole, so that
matrix algebra (``Q^{-1} Q = I``) can act first. :func:`explicit` goes all
the way: every definition expanded, every matrix written out entry by entry,
every index sum enumerated (:func:`~litproof.decide.indices.enumerate_sum`).
The expansions of a library are remembered by an :class:`Expander` that the
library owns, so they cannot outlive it or leak into another library.
"""

from __future__ import annotations

import functools

from sympy import (
    Add,
    Basic,
    Determinant,
    Function,
    ImmutableMatrix,
    Indexed,
    Inverse,
    MatAdd,
    MatMul,
    MatrixSymbol,
    Mul,
    Sum,
    Symbol,
    Transpose,
)
from sympy.matrices.expressions.matexpr import MatrixExpr
from sympy.matrices.utilities import dotprodsimp
from sympy.tensor.array import NDimArray

from ..algebra import free_components, target_of, writes_out
from .citations import Book
from .indices import enumerate_sum

__all__ = ["Expander", "evaluated", "expander", "explicit", "resolve_indexed", "symbolic", "written_out"]


def written_out(e: Basic) -> Basic:
    """Evaluate bottom-up every matrix expression whose entries are all known."""
    if not e.args or not writes_out(e):
        return e
    if isinstance(e, ImmutableMatrix):
        return e.applyfunc(written_out) if any(writes_out(x) for x in e) else e
    args = [written_out(a) for a in e.args]
    explicit = [isinstance(a, ImmutableMatrix) for a in args]
    if any(explicit) and isinstance(e, (Add, MatAdd)) and all(explicit):
        return ImmutableMatrix(sum(args[1:], args[0]))
    if (
        any(explicit)
        and isinstance(e, (Mul, MatMul))
        and all(x or not isinstance(a, MatrixExpr) for a, x in zip(args, explicit, strict=True))
    ):
        out = args[0]
        for a in args[1:]:
            out = out * a
        return ImmutableMatrix(out)
    if isinstance(e, Inverse) and explicit[0]:
        m = args[0]  # adj/det keeps the entries polynomial over one denominator
        return ImmutableMatrix(m.adjugate(method="berkowitz")) / m.det(method="berkowitz")
    if isinstance(e, Transpose) and explicit[0]:
        return args[0].T
    if isinstance(e, Determinant) and explicit[0]:
        return determinant(args[0])
    rebuilt = e.func(*args)
    if isinstance(rebuilt, Sum):
        return enumerate_sum(rebuilt)
    if isinstance(rebuilt, MatrixExpr) and not rebuilt.atoms(MatrixSymbol):
        return ImmutableMatrix(rebuilt.doit().as_explicit())
    return rebuilt.doit()


def evaluated(e: Basic) -> Basic:
    """Evaluate functions written with ``evaluate=False`` once all their arguments are numbers."""
    if not isinstance(e, Basic) or not e.has(Function):
        return e
    ready = {f: f.func(*f.args) for f in e.atoms(Function) if f.args and all(a.is_number for a in f.args)}
    return e.xreplace(ready) if ready else e


@functools.lru_cache(maxsize=32)
def determinant(m: ImmutableMatrix) -> Basic:
    """SymPy's determinant: cofactor expansion up to 6 x 6 (fast on symbols), Berkowitz above; remembered.

    SymPy's intermediate simplification (``dotprodsimp``) is off: on symbolic
    entries it expands and cancels each product as it goes, which is most of
    the time a determinant takes; the exact stage expands what it needs once.
    """
    with dotprodsimp(False):
        return m.det(method="laplace" if m.rows <= 6 else "berkowitz")


def kept(leaf: Basic) -> Basic:
    """Return a kept leaf as it stays free: a matrix symbol becomes its matrix of entries."""
    return free_components(leaf) if isinstance(leaf, MatrixSymbol) else leaf


class Expander:
    """The expansions of one library, remembered (definitions are frozen, so nothing goes stale)."""

    def __init__(self, library: Book) -> None:
        self.library = library
        self._explicit: dict[Basic, Basic] = {}
        self._explicit_kept: dict[tuple[Basic, frozenset[Basic]], Basic] = {}
        #: per claim: its sides and hypotheses with definitions expanded symbolically (see decide.prepare)
        self.forms: dict[object, object] = {}

    def explicit(self, expr: Basic, keep: frozenset[Basic] = frozenset()) -> Basic:
        """Return ``expr`` with every definition expanded, as an explicit SymPy object.

        Leaves in ``keep`` stay free: a claim about them then holds for every value.
        """
        leaves = expr.atoms(Symbol, MatrixSymbol)
        mapping = {leaf: (kept(leaf) if leaf in keep else self.explicit_leaf(leaf, keep)) for leaf in leaves}
        out = written_out(expr.xreplace({k: v for k, v in mapping.items() if k != v}))
        if isinstance(out, MatrixExpr) and not isinstance(out, ImmutableMatrix):
            out = ImmutableMatrix(out.as_explicit())
        return evaluated(self.resolve_indexed(out, keep))

    def resolve_indexed(self, e: Basic, keep: frozenset[Basic]) -> Basic:
        """Replace ``components(v)[i]`` with integer indices by the entry of ``v``."""
        if not e.has(Indexed):
            return e
        matrices: dict[Basic, Basic] = {}
        mapping = {}
        for x in e.atoms(Indexed):
            leaf = target_of(x.base)
            if leaf is None or not all(i.is_Integer for i in x.indices):
                continue
            if leaf not in matrices:
                matrices[leaf] = self.explicit(leaf, keep)
            rows = [int(i) - 1 for i in x.indices]
            m = matrices[leaf]
            mapping[x] = m[tuple(rows)] if isinstance(m, NDimArray) else m[rows[0], rows[1] if len(rows) > 1 else 0]
        return e.xreplace(mapping) if mapping else e

    def symbolic(self, expr: Basic, keep: frozenset[Basic] = frozenset()) -> Basic:
        """Return ``expr`` with definitions expanded at the level of symbols, not components.

        Matrix symbols of free variables stay whole, so that matrix algebra
        (``Q^{-1} Q = I``, distributing products) can act before any entry is written out.
        """
        definitions = self.library.definitions
        for _ in range(100):
            leaves = {}
            for leaf in expr.atoms(Symbol, MatrixSymbol):
                definition = definitions.get(leaf)
                if leaf not in keep and definition is not None and definition.expr is not None:
                    leaves[leaf] = definition.expr
            if not leaves:
                return expr
            expr = expr.xreplace(leaves)
        raise RecursionError("definitions refer to each other in a cycle")

    def explicit_leaf(self, leaf: Basic, keep: frozenset[Basic] = frozenset()) -> Basic:
        """Return the explicit value of one leaf: its definition, or its free form."""
        definition = self.library.definitions.get(leaf)
        if keep and definition is not None and definition.expr is not None:
            key = (leaf, keep)
            if key not in self._explicit_kept:
                self._explicit_kept[key] = self.explicit(definition.expr, keep)
            return self._explicit_kept[key]
        if leaf not in self._explicit:
            if definition is not None and definition.expr is not None:
                self._explicit[leaf] = self.explicit(definition.expr)
            elif isinstance(leaf, MatrixSymbol):
                self._explicit[leaf] = free_components(leaf)
            else:
                self._explicit[leaf] = leaf
        return self._explicit[leaf]


def expander(library: Book) -> Expander:
    """Return the :class:`Expander` that ``library`` owns (made on first use)."""
    out = library.memo.get("expander")
    if out is None:
        out = library.memo["expander"] = Expander(library)
    assert isinstance(out, Expander)
    return out


def explicit(library: Book, expr: Basic, keep: frozenset[Basic] = frozenset()) -> Basic:
    """:meth:`Expander.explicit` of ``library``'s expander."""
    return expander(library).explicit(expr, keep)


def symbolic(library: Book, expr: Basic, keep: frozenset[Basic] = frozenset()) -> Basic:
    """:meth:`Expander.symbolic` of ``library``'s expander."""
    return expander(library).symbolic(expr, keep)


def resolve_indexed(library: Book, e: Basic, keep: frozenset[Basic] = frozenset()) -> Basic:
    """:meth:`Expander.resolve_indexed` of ``library``'s expander."""
    return expander(library).resolve_indexed(e, keep)
