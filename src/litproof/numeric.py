"""An independent numeric evaluator, the checker's second opinion.

Explanation
===========
The exact checker expands definitions and cancels polynomials with SymPy.
This module shares none of that path: it walks the *unexpanded* expression
tree and evaluates each node with NumPy floats (``numpy.linalg`` for inverses
and determinants), computing every definition from its own defining
expression at the sampled point. If the exact checker says PROVED and this
evaluator sees the two sides differ, the engines disagree and the run fails.

Index sums and claims over index ranges are evaluated with every index bound
to a NumPy array along an axis of its own (:meth:`NumericEvaluator.over`), so
rank 7 costs one pass over arrays of ``7^7`` entries, not ``7^7`` tree walks.
The Levi-Civita symbol here is computed from its definition, zero on a repeated
index and otherwise ``(-1)`` to the number of inversions; it shares no code with
SymPy's ``LeviCivita``.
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
from sympy.tensor.array import NDimArray

from .algebra import (
    INDEXED,
    Adj,
    Cross,
    Dims,
    Dot,
    IndexMatrix,
    Inversions,
    InversionsBy,
    JacobianRank,
    PermutationSum,
    Rank,
    Shape,
    Skew,
    Triple,
    _Stack,
    free_components,
)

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


def _levi_civita(indices: list[Any]) -> Any:
    """Zero with a repeated index, else (-1) to the number of inversions; works on arrays of indices."""
    if all(np.ndim(x) == 0 for x in indices):
        n = len(indices)
        if len(set(int(x) for x in indices)) < n:
            return 0.0
        inversions = sum(1 for a, b in itertools.combinations(indices, 2) if a > b)
        return -1.0 if inversions % 2 else 1.0
    arrays = np.broadcast_arrays(*[np.asarray(x) for x in indices])
    repeated = np.zeros(arrays[0].shape, dtype=bool)
    inversions = np.zeros(arrays[0].shape, dtype=np.int64)
    for a, b in itertools.combinations(arrays, 2):
        repeated |= a == b
        inversions += a > b
    return np.where(repeated, 0.0, np.where(inversions % 2 == 1, -1.0, 1.0))


def _inversions(values: list[Any], of: Any = None) -> Any:
    """Count the pairs that stand out of order (those led by ``of`` only, when given)."""
    arrays = np.broadcast_arrays(*[np.asarray(x, dtype=float) for x in values])
    total = np.zeros(arrays[0].shape)
    for n, a in enumerate(arrays):
        for b in arrays[n + 1 :]:
            hit = a > b
            total = total + (hit & (a == of) if of is not None else hit)
    return float(total) if total.ndim == 0 else total


#: Index variables bound to whole arrays of values occupy one axis each, out of this many.
SLOTS = 24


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
            entries = [[self.value(x) for x in row] for row in e.tolist()]
            if all(np.ndim(x) == 0 for row in entries for x in row):
                return np.array(entries, dtype=float)
            # entries that vary over index arrays: a batch of matrices, the batch axes first
            flat = np.broadcast_arrays(*[np.asarray(x, dtype=float) for row in entries for x in row])
            return np.stack(flat, axis=-1).reshape(flat[0].shape + (e.rows, e.cols))
        if isinstance(e, NDimArray):
            return np.array([self.value(x) for x in e], dtype=float).reshape(e.shape)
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
            return np.swapaxes(self.value(e.arg), -1, -2)
        if isinstance(e, Determinant):
            out = np.linalg.det(self.value(e.arg))
            return out if np.ndim(out) else float(out)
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
            target = INDEXED[e.base]
            m = np.asarray(self.value(target), dtype=float)
            if isinstance(target, NDimArray):
                out = m[tuple(np.rint(self.value(i)).astype(int) - 1 for i in e.indices)]
                return out if np.ndim(out) else float(out)
            m = np.atleast_2d(m)
            if m.ndim == 2 and m.shape[1] == 1 and len(e.indices) == 1:
                m = m.ravel()
            rows = [np.rint(self.value(i)).astype(int) - 1 for i in e.indices]
            if m.ndim == 1:
                return m[rows[0]] if np.ndim(rows[0]) else float(m[rows[0]])
            out = m[tuple(rows)] if len(rows) == m.ndim else m[rows[0], 0]
            return out if np.ndim(out) else float(out)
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
            if len(set(e.args)) < len(e.args):  # the same index twice: zero wherever it points
                return 0.0
            return _levi_civita([np.rint(self.value(a)) for a in e.args])
        if isinstance(e, KroneckerDelta):
            i, j = (self.value(a) for a in e.args[:2])
            out = np.where(np.asarray(i) == np.asarray(j), 1.0, 0.0)
            return out if out.ndim else float(out)
        if isinstance(e, Inversions):
            return _inversions([self.value(a) for a in e.args])
        if isinstance(e, InversionsBy):
            return _inversions([self.value(a) for a in e.args[1:]], of=self.value(e.args[0]))
        if isinstance(e, PermutationSum):
            return self._permutation_sum(e)
        if isinstance(e, IndexMatrix):
            f, r, c, n, m = e.args
            return np.asarray(self.over(f, ((r, 1, int(n)), (c, 1, int(m))))).reshape(int(n), int(m))
        if isinstance(e, factorial):
            n = self.value(e.args[0])
            if np.ndim(n):
                return np.vectorize(lambda x: float(math.factorial(int(round(x)))))(n)
            return float(math.factorial(int(round(n))))
        if isinstance(e, Abs):
            return abs(self.value(e.args[0]))
        if isinstance(e, Sum):
            return self._sum(e)
        if isinstance(e, Function):
            args = [self.value(a) for a in e.args]
            fn = getattr(np, e.func.__name__.lower(), None)
            if fn is None:
                raise TypeError(f"numeric evaluator has no rule for {e.func.__name__}")
            out = fn(*args)
            return out if np.ndim(out) else float(out)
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

    def bind(self, ranges, permutations=()) -> tuple[tuple[int, ...], dict]:
        """Bind index symbols to arrays, one axis each (a permutation block shares one axis).

        Return the axes used and the previous memo entries, for :meth:`unbind`.
        """
        saved = {v: self.memo.get(v) for v, _, _ in ranges}
        saved.update({v: self.memo.get(v) for v in permutations})
        axes = []
        for var, lo, hi in ranges:
            slot = self._next_slot()
            shape = [1] * SLOTS
            shape[slot] = int(hi) - int(lo) + 1
            self.memo[var] = np.arange(int(lo), int(hi) + 1, dtype=float).reshape(shape)
            axes.append(slot)
        if permutations:
            slot = self._next_slot()
            table = np.array(list(itertools.permutations(range(1, len(permutations) + 1))), dtype=float)
            shape = [1] * SLOTS
            shape[slot] = table.shape[0]
            for n, var in enumerate(permutations):
                self.memo[var] = table[:, n].reshape(shape)
            axes.append(slot)
        return tuple(axes), saved

    def _next_slot(self) -> int:
        used = {int(np.argmax(np.shape(v))) for v in self.memo.values() if isinstance(v, np.ndarray) and v.ndim == SLOTS and max(v.shape) > 1}
        return next(n for n in range(SLOTS) if n not in used)

    def unbind(self, saved: dict) -> None:
        """Undo :meth:`bind`."""
        for var, old in saved.items():
            if old is None:
                self.memo.pop(var, None)
            else:
                self.memo[var] = old

    def over(self, e: Basic, ranges, permutations=()) -> np.ndarray:
        """Return the value of ``e`` at every assignment of the index symbols, one axis each."""
        if isinstance(e, ImmutableMatrix):
            return np.stack([self.over(x, ranges, permutations) for x in e])
        axes, saved = self.bind(ranges, permutations)
        try:
            value = np.asarray(self.value(e), dtype=float)
        finally:
            self.unbind(saved)
        value = value.reshape(value.shape + (1,) * (SLOTS - value.ndim)) if 0 < value.ndim < SLOTS else value
        full = [1] * SLOTS
        for (_, lo, hi), axis in zip(ranges, axes, strict=False):
            full[axis] = int(hi) - int(lo) + 1
        if permutations:
            full[axes[-1]] = math.factorial(len(permutations))
        return np.broadcast_to(value if value.ndim else value.reshape([1] * SLOTS), full)

    def _permutation_sum(self, e: PermutationSum) -> Any:
        axes, saved = self.bind((), tuple(e.variables))
        try:
            value = np.asarray(self.value(e.function), dtype=float)
        finally:
            self.unbind(saved)
        if value.ndim == 0:
            return float(value) * math.factorial(len(e.variables))
        out = np.sum(value, axis=axes, keepdims=True)
        return out if any(d > 1 for d in out.shape) else float(out.ravel()[0])

    def _sum(self, e: Sum) -> Any:
        """Add up the terms: the index symbols bound to arrays, one axis each."""
        try:
            ranges = [(var, int(self.value(lo)), int(self.value(hi))) for var, lo, hi in e.limits]
        except TypeError:
            return self._sum_by_loop(e)
        axes, saved = self.bind(ranges)
        try:
            value = np.asarray(self.value(e.function), dtype=float)
        finally:
            self.unbind(saved)
        if value.ndim == 0:
            return float(value) * math.prod(hi - lo + 1 for _, lo, hi in ranges)
        value = value.reshape(value.shape + (1,) * (SLOTS - value.ndim)) if value.ndim < SLOTS else value
        shape = list(value.shape)
        for (_, lo, hi), axis in zip(ranges, axes, strict=True):
            shape[axis] = hi - lo + 1
        out = np.sum(np.broadcast_to(value, shape), axis=axes, keepdims=True)
        return out if any(d > 1 for d in out.shape) else float(out.ravel()[0])

    def _sum_by_loop(self, e: Sum) -> float:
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
