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

import functools
import itertools
import math
import random
from collections.abc import Callable, Sequence
from typing import Any, cast

import mpmath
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
    Max,
    Mul,
    Number,
    Pow,
    Rational,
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

from ..algebra import free_components, target_of

__all__ = ["FLOOR", "PRECISE_DIGITS", "RTOL", "NumericEvaluator", "close", "holds", "judge_each"]


def _elimination_det(rows: list[list[Any]]) -> Any:
    """Return the determinant by Gaussian elimination with partial pivoting (zero for a singular matrix).

    mpmath's own ``det`` fails on a matrix with a zero column; this one does not.
    """
    a = [list(r) for r in rows]
    n, det = len(a), _MP.mpf(1)
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(a[r][c]))
        if a[p][c] == 0:
            return _MP.mpf(0)
        if p != c:
            a[c], a[p] = a[p], a[c]
            det = -det
        det *= a[c][c]
        for r in range(c + 1, n):
            f = a[r][c] / a[c][c]
            for k in range(c, n):
                a[r][k] -= f * a[c][k]
    return det


def _levi_civita(indices: list[Any]) -> Any:
    """Zero with a repeated index, else (-1) to the number of inversions; works on arrays of indices.

    Outside ``1 .. n`` the symbol is extended as SymPy extends it, by the
    Vandermonde quotient ``prod_{i<j} (a_j - a_i) / (j - i)``, which equals the
    sign on every permutation; it is computed here from that formula, not by SymPy.
    """
    n = len(indices)
    arrays = np.broadcast_arrays(*[np.asarray(x, dtype=float) for x in indices])
    inside = np.ones(arrays[0].shape, dtype=bool)
    repeated = np.zeros(arrays[0].shape, dtype=bool)
    inversions = np.zeros(arrays[0].shape, dtype=np.int64)
    for a in arrays:
        inside &= (a >= 1) & (a <= n)
    for a, b in itertools.combinations(arrays, 2):
        repeated |= a == b
        inversions += a > b
    sign = np.where(repeated, 0.0, np.where(inversions % 2 == 1, -1.0, 1.0))
    if not np.all(inside):
        quotient = np.ones(arrays[0].shape)
        for (i, a), (j, b) in itertools.combinations(enumerate(arrays), 2):
            quotient = quotient * (b - a) / (j - i)
        sign = np.where(inside, sign, quotient)
    return sign if sign.ndim else float(sign)


def _index(value: Any) -> Any:
    """Return a 1-based index value (a number or an array of them, float or mpmath) as a 0-based integer."""
    return np.rint(np.asarray(value, dtype=float)).astype(int) - 1


#: Index variables bound to whole arrays of values occupy one axis each, out of this many.
SLOTS = 24


class NumericEvaluator:
    """Evaluate expressions of a library at one point, in floating point."""

    def __init__(
        self,
        library: Any,  # a Library (library.py sits above this module): only its ``definitions`` are read
        point: dict[Symbol, float],
        overrides: dict[Basic, Basic] | None = None,
        rng: random.Random | None = None,
        free: frozenset = frozenset(),
        precise: bool = False,
    ) -> None:
        self.library = library
        self.precise = precise
        self.dtype: Any = object if precise else float
        if precise:  # exact rationals in, PRECISE_DIGITS digits through every operation
            point = {k: _MP.mpf(v.p) / v.q if isinstance(v, Rational) else _MP.mpf(v) for k, v in point.items()}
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

    # -- numbers: float64, or PRECISE_DIGITS-digit mpmath numbers in object arrays -------------

    def number(self, e: Basic) -> Any:
        """Return a SymPy number as float64, or at PRECISE_DIGITS digits."""
        if not self.precise:
            return float(e)
        if isinstance(e, Rational):
            return _MP.mpf(int(e.p)) / int(e.q)
        return _MP.mpf(str(e.evalf(PRECISE_DIGITS + 5)))

    def scalar(self, x: Any) -> Any:
        """Return a 0-d array or number as a plain number of the evaluator's kind."""
        x = x.item() if isinstance(x, np.ndarray) and x.ndim == 0 else x
        return x if self.precise else float(x)

    def array(self, x: Any) -> np.ndarray:
        """Return ``x`` as an array of the evaluator's kind (float64 or mpmath objects)."""
        return np.asarray(x, dtype=self.dtype)

    def det(self, m: Any) -> Any:
        """Return the determinant (of each matrix of a batch), by NumPy or by elimination at full precision."""
        m = self.array(m)
        if not self.precise:
            out = np.linalg.det(m)
            return out if np.ndim(out) else float(out)
        if m.ndim > 2:
            return np.array([self.det(x) for x in m.reshape((-1, *m.shape[-2:]))], dtype=object).reshape(m.shape[:-2])
        return _elimination_det(m.tolist()) if m.size else _MP.mpf(1)

    def inv(self, m: Any) -> Any:
        """Return the inverse, by NumPy or by mpmath at full precision."""
        m = self.array(m)
        if not self.precise:
            return np.linalg.inv(m)
        out = _MP.inverse(_MP.matrix(m.tolist()))
        return np.array(out.tolist(), dtype=object)

    def _function(self, name: str) -> Any:
        """Return the function called ``name``: NumPy's, or mpmath's applied entry by entry."""
        if name == "Mod":
            return np.vectorize(lambda a, b: a % b, otypes=[object]) if self.precise else np.mod
        if name in {"Max", "Min"}:
            pick = max if name == "Max" else min
            return (
                (lambda *xs: pick(xs))
                if self.precise
                else (lambda *xs: np.maximum.reduce(xs) if name == "Max" else np.minimum.reduce(xs))
            )
        fn = getattr(_MP, name.lower(), None) if self.precise else getattr(np, name.lower(), None)
        if fn is None:
            raise TypeError(f"numeric evaluator has no rule for {name}")
        return np.vectorize(fn, otypes=[object]) if self.precise else fn

    def leaf(self, leaf: Basic) -> Any:
        """Return the value of a symbol or matrix symbol at the point."""
        if leaf in self.memo:
            return self.memo[leaf]
        if leaf in self.overrides:
            value = self.value(self.overrides[leaf])
        elif leaf in self.entry_of:
            target, r, col = self.entry_of[leaf]
            value = self.scalar(np.atleast_2d(self.array(self.leaf(target)))[r, col])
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

    def value(self, e: Basic) -> Any:
        """Return the value of ``e`` at the point (float or ndarray).

        The rule is found along the class's MRO, as SymPy's printers find
        ``_print_<Class>``: an operation of ours carries its own
        ``_numeric(evaluator)``; a SymPy class has a ``_value_<Class>`` method
        here. So ``MatAdd`` meets its own rule before ``Add``'s, whatever the
        order the rules are written in.
        """
        rule = _rule(type(e))  # type: ignore[arg-type]  # a class is hashable
        if rule is not None:
            return rule(self, e)
        if e.is_number:
            return self.number(e)
        raise TypeError(f"numeric evaluator has no rule for {type(e).__name__}")

    # -- the rules for SymPy's classes (ours carry theirs: ``_numeric`` in algebra.py) -------

    def _value_Symbol(self, e: Symbol) -> Any:
        return self.leaf(e)

    _value_MatrixSymbol = _value_Symbol

    def _value_Number(self, e: Number) -> Any:
        return self.number(e)

    def _value_ImmutableDenseMatrix(self, e: ImmutableMatrix) -> Any:
        entries = [[self.value(x) for x in row] for row in e.tolist()]
        if all(np.ndim(x) == 0 for row in entries for x in row):
            return np.array(entries, dtype=self.dtype)
        # entries that vary over index arrays: a batch of matrices, the batch axes first
        flat = np.broadcast_arrays(*[self.array(x) for row in entries for x in row])
        return np.stack(flat, axis=-1).reshape((*flat[0].shape, e.rows, e.cols))

    def _value_NDimArray(self, e: NDimArray) -> Any:
        return np.array([self.value(x) for x in e], dtype=self.dtype).reshape(e.shape)

    def _value_Tuple(self, e: Tuple) -> Any:
        return tuple(self.value(x) for x in e)

    def _value_MatAdd(self, e: MatAdd) -> Any:
        return sum(self.value(a) for a in e.args)

    def _value_MatMul(self, e: MatMul) -> Any:
        out: Any = 1.0
        for a in e.args:
            v = self.value(a)
            out = out @ v if isinstance(out, np.ndarray) and isinstance(v, np.ndarray) else out * v
        return out

    def _value_MatPow(self, e: MatPow) -> Any:
        m, n = self.array(self.value(e.args[0])), int(e.args[1])
        m, n = (self.inv(m), -n) if n < 0 else (m, n)
        out = np.eye(m.shape[-1], dtype=self.dtype)
        for _ in range(n):
            out = out @ m
        return out

    def _value_Add(self, e: Add) -> Any:
        return sum((self.value(a) for a in e.args), 0.0)

    def _value_Mul(self, e: Mul) -> Any:
        return math.prod(self.value(a) for a in e.args)

    def _value_Pow(self, e: Pow) -> Any:
        return self.value(e.base) ** self.value(e.exp)

    def _value_Inverse(self, e: Inverse) -> Any:
        return self.inv(self.value(e.arg))

    def _value_Transpose(self, e: Transpose) -> Any:
        return np.swapaxes(self.value(e.arg), -1, -2)

    def _value_Determinant(self, e: Determinant) -> Any:
        return self.det(self.value(e.arg))

    def _value_ZeroMatrix(self, e: ZeroMatrix) -> Any:
        return np.zeros(tuple(int(s) for s in e.shape))

    def _value_Identity(self, e: Identity) -> Any:
        return np.eye(int(e.shape[0]))

    def _value_MatrixElement(self, e: MatrixElement) -> Any:
        return self.value(e.parent)[int(e.i), int(e.j)]

    def _value_Trace(self, e: Trace) -> Any:
        return self.scalar(np.trace(self.value(e.arg)))

    def _value_Indexed(self, e: Indexed) -> Any:
        target = target_of(e.base)
        m = self.array(self.value(target))
        if isinstance(target, NDimArray):
            out = m[tuple(_index(self.value(i)) for i in e.indices)]
            return out if np.ndim(out) else self.scalar(out)
        m = np.atleast_2d(m)
        if m.ndim == 2 and m.shape[1] == 1 and len(e.indices) == 1:
            m = m.ravel()
        rows = [_index(self.value(i)) for i in e.indices]
        if m.ndim == 1:
            return m[rows[0]] if np.ndim(rows[0]) else self.scalar(m[rows[0]])
        out = m[tuple(rows)] if len(rows) == m.ndim else m[rows[0], 0]
        return out if np.ndim(out) else self.scalar(out)

    def _value_LeviCivita(self, e: LeviCivita) -> Any:
        if len(set(e.args)) < len(e.args):  # the same index twice: zero wherever it points
            return 0.0
        return _levi_civita([_index(self.value(a)) + 1 for a in e.args])

    def _value_KroneckerDelta(self, e: KroneckerDelta) -> Any:
        i, j = (self.value(a) for a in e.args[:2])
        out = np.where(np.asarray(i) == np.asarray(j), 1.0, 0.0)
        return out if out.ndim else float(out)

    def _value_factorial(self, e: factorial) -> Any:
        n = self.value(e.args[0])
        if np.ndim(n):
            return np.vectorize(lambda x: float(math.factorial(round(x))))(n)
        return float(math.factorial(round(n)))

    def _value_Max(self, e: Max) -> Any:
        return self._function(type(e).__name__)(*(self.value(a) for a in e.args))

    _value_Min = _value_Max

    def _value_Abs(self, e: Abs) -> Any:
        return abs(self.value(e.args[0]))

    def _value_Sum(self, e: Sum) -> Any:
        return self._sum(e)

    def _value_Function(self, e: Function) -> Any:
        args = [self.value(a) for a in e.args]
        out = self._function(e.func.__name__)(*args)
        return out if np.ndim(out) else self.scalar(out)

    # -- for the operations' own rules ---------------------------------------------------

    def at(self, point: dict[Symbol, float]) -> NumericEvaluator:
        """Return an evaluator like this one at another point (same library, substitutions and free leaves)."""
        return NumericEvaluator(self.library, point, self.overrides, self.rng, self.free)

    def bind(
        self, ranges: Sequence[tuple[Symbol, int, int]], permutations: Sequence[Symbol] = ()
    ) -> tuple[tuple[int, ...], dict]:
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
        used = {
            int(np.argmax(np.shape(v)))
            for v in self.memo.values()
            if isinstance(v, np.ndarray) and v.ndim == SLOTS and max(v.shape) > 1
        }
        return next(n for n in range(SLOTS) if n not in used)

    def unbind(self, saved: dict) -> None:
        """Undo :meth:`bind`."""
        for var, old in saved.items():
            if old is None:
                self.memo.pop(var, None)
            else:
                self.memo[var] = old

    def over(
        self, e: Basic, ranges: Sequence[tuple[Symbol, int, int]], permutations: Sequence[Symbol] = ()
    ) -> np.ndarray:
        """Return the value of ``e`` at every assignment of the index symbols, one axis each."""
        if isinstance(e, ImmutableMatrix):
            return np.stack([self.over(x, ranges, permutations) for x in e])
        axes, saved = self.bind(ranges, permutations)
        try:
            value = self.array(self.value(e))
        finally:
            self.unbind(saved)
        value = value.reshape(value.shape + (1,) * (SLOTS - value.ndim)) if 0 < value.ndim < SLOTS else value
        full = [1] * SLOTS
        for (_, lo, hi), axis in zip(ranges, axes, strict=False):
            full[axis] = int(hi) - int(lo) + 1
        if permutations:
            full[axes[-1]] = math.factorial(len(permutations))
        return np.broadcast_to(value if value.ndim else value.reshape([1] * SLOTS), full)

    def sum_over_permutations(self, function: Basic, variables: Sequence[Symbol]) -> Any:
        """Return the sum of ``function`` over every permutation of ``1 .. n`` bound to ``variables``."""
        axes, saved = self.bind((), tuple(variables))
        try:
            value = self.array(self.value(function))
        finally:
            self.unbind(saved)
        if value.ndim == 0:
            return self.scalar(value) * math.factorial(len(variables))
        out = np.sum(value, axis=axes, keepdims=True)
        return out if any(d > 1 for d in out.shape) else self.scalar(out.ravel()[0])

    def _sum(self, e: Sum) -> Any:
        """Add up the terms: the index symbols bound to arrays, one axis each."""
        try:
            ranges = [(var, int(self.value(lo)), int(self.value(hi))) for var, lo, hi in e.limits]
        except TypeError:
            return self._sum_by_loop(e)
        axes, saved = self.bind(ranges)
        try:
            value = self.array(self.value(e.function))
        finally:
            self.unbind(saved)
        if value.ndim == 0:
            return self.scalar(value) * math.prod(hi - lo + 1 for _, lo, hi in ranges)
        value = value.reshape(value.shape + (1,) * (SLOTS - value.ndim)) if value.ndim < SLOTS else value
        shape = list(value.shape)
        for (_, lo, hi), axis in zip(ranges, axes, strict=True):
            shape[axis] = hi - lo + 1
        out = np.sum(np.broadcast_to(value, shape), axis=axes, keepdims=True)
        return out if any(d > 1 for d in out.shape) else self.scalar(out.ravel()[0])

    def _sum_by_loop(self, e: Sum) -> float:
        """Add up the terms, with the index symbols bound one value at a time."""
        ranges = []
        for var, lo, hi in e.limits:
            ranges.append((var, range(int(self.value(lo)), int(self.value(hi)) + 1)))
        saved = {var: self.memo.get(var) for var, _ in ranges}
        total: Any = 0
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


Rule = Callable[[NumericEvaluator, Any], Any]


@functools.cache
def _rule(cls: type) -> Rule | None:
    """Return the rule of a class: the first along its MRO, an operation's ``_numeric`` or a ``_value_<Class>``.

    A pure function of the class, remembered (classes are few and live as long as the process).
    """
    return _find_rule(cls)


def _find_rule(cls: type) -> Rule | None:
    for klass in cls.__mro__:
        if "_numeric" in vars(klass):
            return lambda ev, e: e._numeric(ev)
        own = vars(NumericEvaluator).get(f"_value_{klass.__name__}")
        if own is not None:
            return cast("Rule", own)
    return None


#: Two values are equal when they differ by at most RTOL times the larger of them ...
RTOL = 1e-9
#: ... or, in the PRECISE_DIGITS-digit evaluation, by at most FLOOR: an exact zero computed
#: through terms up to 1e20 in size comes out below 1e-40 there, a true difference above 1e-30.
FLOOR = 1e-30
#: Digits of the precise evaluation that settles what float64 cannot tell from rounding.
PRECISE_DIGITS = 60
_MP = mpmath.MPContext()
_MP.dps = PRECISE_DIGITS


def holds(op: str, d: Any, margin: Any = 0) -> Any:
    """Return whether ``d = lhs - rhs`` satisfies the order relation ``op``, within ``margin``: the one relation table.

    A strict relation needs ``d`` beyond the margin, so ``<`` never accepts equal
    values; exact values use ``margin = 0``. Works on numbers, NumPy arrays and
    SymPy numbers alike.

    Examples
    --------
    >>> holds("<", 0.0), holds("<=", 0.0), holds("<", -1e-12, margin=1e-9), holds(">=", -1e-12, margin=1e-9)
    (False, True, False, True)
    """
    if op == "<=":
        return d <= margin
    if op == "<":
        return d < -margin
    if op == ">=":
        return d >= -margin
    if op == ">":
        return d > margin
    raise ValueError(f"{op!r} is not an order relation")


def judge_each(op: str, a: Any, b: Any, precise: bool = False) -> np.ndarray:
    """Decide ``a op b`` entry by entry: 1 holds, 0 fails, -1 cannot tell (float64 rounding could explain it).

    Explanation
    ===========
    Equality is relative: ``|a - b| <= RTOL * max(|a|, |b|)``. In float64, a
    difference that is not relatively small but is below 1e-6 of the values'
    size could be rounding (a true zero computed as 1e-17), so it is undecided
    and the caller re-evaluates at PRECISE_DIGITS digits, where the floor is
    FLOOR. So ``x / 10**12`` and ``(x + 1) / 10**12`` differ, and ``(a + b)^2``
    and ``a^2 + 2ab + b^2`` agree however the rounding falls.
    """
    a, b = np.broadcast_arrays(
        np.asarray(a, dtype=object if precise else float), np.asarray(b, dtype=object if precise else float)
    )
    if not precise and op in {"=", "!="} and a.size > 64 and np.array_equal(a, b):
        # the common case over index arrays: the two sides agree to the last bit everywhere
        return np.broadcast_to(np.int8(1 if op == "=" else 0), a.shape)
    d = (a - b).astype(float) if not precise else np.vectorize(lambda x: float(x), otypes=[float])(a - b)
    size = np.maximum(np.abs(a.astype(float)), np.abs(b.astype(float)))
    small = np.abs(d) <= RTOL * size + (FLOOR if precise else 0.0)
    unsure = np.zeros(d.shape, dtype=bool) if precise else (np.abs(d) <= 1e-6 * (1.0 + size)) & ~small
    if op == "=":
        out = np.where(small, 1, 0)
    elif op == "!=":
        out = np.where(small, 0, 1)
    else:
        margin = RTOL * size + (FLOOR if precise else 0.0)
        out = np.where(holds(op, d, margin), 1, 0)
        unsure = np.zeros(d.shape, dtype=bool) if precise else (np.abs(d) <= 1e-6 * (1.0 + size))
    return np.where(unsure, -1, out)


def close(a: Any, b: Any, rtol: float = RTOL) -> bool:
    """Return True when two numeric values agree to a relative tolerance (no floor: see :func:`judge_each`)."""
    if isinstance(a, tuple) or isinstance(b, tuple):
        return (
            isinstance(a, tuple)
            and isinstance(b, tuple)
            and len(a) == len(b)
            and all(close(x, y, rtol) for x, y in zip(a, b, strict=True))
        )
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape:
        return False
    return bool(np.all(np.abs(a - b) <= rtol * np.maximum(np.abs(a), np.abs(b))))
