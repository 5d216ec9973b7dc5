"""An independent numeric evaluator, the checker's second opinion.

Explanation
===========
The exact checker expands definitions and cancels polynomials with SymPy.
This module shares none of that path: it walks the *unexpanded* expression
tree and evaluates each node with NumPy floats (``numpy.linalg`` for inverses
and determinants), computing every definition from its own defining
expression at the sampled point. If the exact checker says PROVED and this
evaluator sees the two sides differ, the engines disagree and the run fails.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

import numpy as np
from sympy import (
    Abs,
    Add,
    Basic,
    Determinant,
    Function,
    Identity,
    ImmutableMatrix,
    Indexed,
    Inverse,
    KroneckerDelta,
    LeviCivita,
    MatAdd,
    MatMul,
    MatPow,
    MatrixSymbol,
    Mul,
    Number,
    Pow,
    Sum,
    Symbol,
    Trace,
    Transpose,
    Tuple,
    ZeroMatrix,
    factorial,
)
from sympy.matrices.expressions.matexpr import MatrixElement

from .algebra import INDEXED, Adj, Cross, Dims, Dot, JacobianRank, Rank, Shape, Skew, Triple, _Stack, free_components

__all__ = ["NumericEvaluator", "close"]


def _adjugate(m: np.ndarray) -> np.ndarray:
    """Return the adjugate by cofactors (defined for singular matrices too)."""
    n = m.shape[0]
    out = np.empty_like(m)
    for i in range(n):
        for j in range(n):
            minor = np.delete(np.delete(m, i, axis=0), j, axis=1)
            out[j, i] = (-1) ** (i + j) * (np.linalg.det(minor) if minor.size else 1.0)
    return out


def _levi_civita(indices: list[int]) -> float:
    n = len(indices)
    if len(set(indices)) < n:
        return 0.0
    inversions = sum(1 for a, b in itertools.combinations(indices, 2) if a > b)
    return -1.0 if inversions % 2 else 1.0


class NumericEvaluator:
    """Evaluate expressions of a library at one point, in floating point."""

    def __init__(self, library, point: dict[Symbol, float], overrides: dict[Basic, Basic] | None = None, rng=None, free: frozenset = frozenset()) -> None:
        self.library = library
        self.free = free
        self.point = point  # shared: values drawn on demand stay the same everywhere
        self.overrides = overrides or {}
        self.rng = rng
        self.memo: dict[Basic, Any] = {}
        # entries of a substituted vector follow the vector
        self.entry_of: dict[Symbol, tuple[Basic, int, int]] = {}
        for target in self.overrides:
            if isinstance(target, MatrixSymbol):
                cols = int(target.shape[1])
                for n, comp in enumerate(free_components(target)):
                    self.entry_of[comp] = (target, n // cols, n % cols)

    def leaf(self, leaf: Basic) -> Any:
        """Return the value of a symbol or matrix symbol at the point."""
        if leaf in self.memo:
            return self.memo[leaf]
        if leaf in self.overrides:
            value = self.value(self.overrides[leaf])
        elif leaf in self.entry_of:
            target, r, col = self.entry_of[leaf]
            value = float(np.atleast_2d(np.asarray(self.leaf(target), dtype=float))[r, col])
        elif leaf in self.free and isinstance(leaf, Symbol):
            value = self.point[leaf]
        elif leaf in self.free:
            value = self.value(free_components(leaf))
        else:
            definition = self.library.definitions.get(leaf)
            if definition is not None and definition.expr is not None:
                value = self.value(definition.expr)
            elif isinstance(leaf, MatrixSymbol):
                value = self.value(free_components(leaf))
            elif leaf in self.point:
                value = self.point[leaf]
            else:
                value = float(self.rng.uniform(-3, 3)) if self.rng is not None else 0.5
                self.point[leaf] = value
        self.memo[leaf] = value
        return value

    def value(self, e: Basic) -> Any:  # noqa: C901 - one dispatch table
        """Return the value of ``e`` at the point (float or ndarray)."""
        if isinstance(e, (Symbol, MatrixSymbol)):
            return self.leaf(e)
        if isinstance(e, Number):
            return float(e)
        if isinstance(e, ImmutableMatrix):
            return np.array([[self.value(x) for x in row] for row in e.tolist()], dtype=float)
        if isinstance(e, Tuple):
            return tuple(self.value(x) for x in e)
        if isinstance(e, MatAdd):
            return sum(self.value(a) for a in e.args)
        if isinstance(e, MatMul):
            out: Any = 1.0
            for a in e.args:
                v = self.value(a)
                out = out @ v if isinstance(out, np.ndarray) and isinstance(v, np.ndarray) else out * v
            return out
        if isinstance(e, MatPow):
            return np.linalg.matrix_power(self.value(e.args[0]), int(e.args[1]))
        # MatAdd, MatMul and MatPow subclass Add, Mul and Pow: test those first.
        if isinstance(e, Add):
            return sum((self.value(a) for a in e.args), 0.0)
        if isinstance(e, Mul):
            return math.prod(self.value(a) for a in e.args)
        if isinstance(e, Pow):
            base, exp = self.value(e.base), self.value(e.exp)
            return base**exp
        if isinstance(e, Inverse):
            return np.linalg.inv(self.value(e.arg))
        if isinstance(e, Transpose):
            return self.value(e.arg).T
        if isinstance(e, Determinant):
            return float(np.linalg.det(self.value(e.arg)))
        if isinstance(e, ZeroMatrix):
            return np.zeros(tuple(int(s) for s in e.shape))
        if isinstance(e, Identity):
            return np.eye(int(e.shape[0]))
        if isinstance(e, MatrixElement):
            return self.value(e.parent)[int(e.i), int(e.j)]
        if isinstance(e, Cross):
            a, b = (self.value(x).ravel() for x in e.args)
            return np.cross(a, b).reshape(3, 1)
        if isinstance(e, Dot):
            a, b = (self.value(x).ravel() for x in e.args)
            return float(a @ b)
        if isinstance(e, Skew):
            a = self.value(e.args[0]).ravel()
            return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]], dtype=float)
        if isinstance(e, _Stack):
            blocks = [np.atleast_2d(np.asarray(self.value(b), dtype=float)) for b in e.blocks]
            return np.hstack(blocks) if e.axis == 1 else np.vstack(blocks)
        if isinstance(e, Indexed):
            m = np.atleast_2d(np.asarray(self.value(INDEXED[e.base]), dtype=float))
            rows = [int(round(self.value(i))) - 1 for i in e.indices]
            return float(m[rows[0], rows[1] if len(rows) > 1 else 0])
        if isinstance(e, Triple):
            return float(np.linalg.det(np.hstack([np.asarray(self.value(x), dtype=float).reshape(3, 1) for x in e.args])))
        if isinstance(e, Adj):
            return _adjugate(np.asarray(self.value(e.args[0]), dtype=float))
        if isinstance(e, Trace):
            return float(np.trace(self.value(e.arg)))
        if isinstance(e, Rank):
            return float(np.linalg.matrix_rank(self.value(e.args[0])))
        if isinstance(e, JacobianRank):
            return self._jacobian_rank(e)
        if isinstance(e, Shape):
            return tuple(float(x) for x in np.atleast_2d(self.value(e.args[0])).shape)
        if isinstance(e, Dims):
            return tuple(float(x) for x in e.args)
        if isinstance(e, LeviCivita):
            return _levi_civita([int(round(self.value(a))) for a in e.args])
        if isinstance(e, KroneckerDelta):
            i, j = (self.value(a) for a in e.args)
            return 1.0 if i == j else 0.0
        if isinstance(e, factorial):
            return float(math.factorial(int(round(self.value(e.args[0])))))
        if isinstance(e, Abs):
            return abs(self.value(e.args[0]))
        if isinstance(e, Sum):
            return self._sum(e)
        if isinstance(e, Function):
            args = [self.value(a) for a in e.args]
            fn = getattr(np, e.func.__name__.lower(), None)
            if fn is None:
                raise TypeError(f"numeric evaluator has no rule for {e.func.__name__}")
            return float(fn(*args))
        if e.is_number:
            return float(e)
        raise TypeError(f"numeric evaluator has no rule for {type(e).__name__}")

    def _jacobian_rank(self, e: JacobianRank) -> float:
        """Estimate the rank by central differences: independent of SymPy's exact Jacobian."""
        f, wrt, at = e.args[0], list(e.args[1]), [float(x) for x in e.args[2]]
        base = {**self.point, **dict(zip(wrt, at, strict=True))}

        def value_at(point):
            ev = NumericEvaluator(self.library, point, self.overrides, self.rng, self.free)
            return np.asarray(ev.value(f), dtype=float).ravel()

        h, columns = 1e-5, []
        for k, x in enumerate(wrt):
            up, down = dict(base), dict(base)
            up[x], down[x] = at[k] + h, at[k] - h
            columns.append((value_at(up) - value_at(down)) / (2 * h))
        jac = np.column_stack(columns)
        return float(np.linalg.matrix_rank(jac, tol=1e-6 * max(1.0, np.abs(jac).max())))

    def _sum(self, e: Sum) -> float:
        """Add up the terms, with the index symbols bound one value at a time."""
        ranges = []
        for var, lo, hi in e.limits:
            ranges.append((var, range(int(self.value(lo)), int(self.value(hi)) + 1)))
        saved = {var: self.memo.get(var) for var, _ in ranges}
        total = 0.0
        try:
            for values in itertools.product(*(r for _, r in ranges)):
                for (var, _), v in zip(ranges, values, strict=True):
                    self.memo[var] = float(v)
                total += self.value(e.function)
        finally:
            for var, old in saved.items():
                if old is None:
                    self.memo.pop(var, None)
                else:
                    self.memo[var] = old
        return total


def close(a: Any, b: Any, rtol: float = 1e-7) -> bool:
    """Return True when two numeric values agree to a relative tolerance."""
    if isinstance(a, tuple) or isinstance(b, tuple):
        return isinstance(a, tuple) and isinstance(b, tuple) and len(a) == len(b) and all(close(x, y, rtol) for x, y in zip(a, b, strict=True))
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape:
        return False
    scale = 1.0 + max(float(np.max(np.abs(a), initial=0.0)), float(np.max(np.abs(b), initial=0.0)))
    return bool(np.all(np.abs(a - b) <= rtol * scale))
