"""Sampling: exact rational points for refutation, the numeric falsifier for confirmation.

Explanation
===========
:func:`sample_points` draws exact rational points that satisfy the hypotheses
(linear bounds are honoured while drawing); :func:`refute` looks among them for
a counterexample. :func:`falsify` evaluates a PROVED claim at fresh points with
the independent :class:`~litproof.decide.numeric.NumericEvaluator`, in float64
and, where float64 cannot tell, at ``PRECISE_DIGITS`` digits.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Iterator
from typing import Any

import mpmath
import numpy as np
from sympy import (
    Basic,
    Expr,
    ImmutableMatrix,
    Integer,
    MatrixSymbol,
    Rational,
    Symbol,
    cancel,
    expand,
    fraction,
    nan,
    oo,
    together,
    zoo,
)

from ..algebra import free_components
from .citations import Scope, leaves
from .numeric import NumericEvaluator, holds, judge_each
from .prepare import (
    Prepared,
    divides,
    entries_of,
    gridded,
    has_poles,
)
from .substitute import compiled

__all__ = [
    "MIN_SAMPLES",
    "falsify",
    "holds_exactly",
    "hypotheses_hold",
    "named_symbols",
    "numeric_confirms",
    "numeric_holds",
    "one_point",
    "point_symbols",
    "random_rational",
    "refute",
    "sample_points",
    "shown",
    "sides_at",
    "value_at",
]


#: The fewest numeric points a PROVED claim with free symbols may be confirmed at.
MIN_SAMPLES = 8


def random_rational(rng: random.Random, s: Symbol, small: bool = False) -> Rational:
    """Draw a random rational for ``s`` within its sign, an integer for an integer symbol.

    ``small`` draws small integers, easy to read.
    """
    if s.is_negative or s.is_nonpositive:  # drawn as for its mirror image, then negated
        return -random_rational(rng, Symbol("_mirror", positive=True, integer=s.is_integer), small)
    if small:  # small integers first, so that counterexamples are easy to read
        return Rational(rng.randint(1, 3)) if (s.is_positive or s.is_nonnegative) else Rational(rng.randint(-2, 3))
    q = 1 if s.is_integer else rng.randint(1, 7)
    if s.is_positive or s.is_nonnegative:
        return Rational(rng.randint(1, 40), q)
    return Rational(rng.randint(-40, 40), q)


def _is_finite(v: Basic) -> bool:
    return not any(x in {zoo, nan, oo, -oo} for x in entries_of(v)) and not v.has(zoo, nan)


def holds_exactly(lhs: Basic, op: str, rhs: Basic) -> bool:
    """Return True when ``lhs op rhs`` holds for exact values (an undefined value never holds)."""
    if not (_is_finite(lhs) and _is_finite(rhs)):
        return False
    if op == "=":
        return all(a == b for a, b in zip(entries_of(lhs), entries_of(rhs), strict=True))
    if op == "!=":
        return any(a != b for a, b in zip(entries_of(lhs), entries_of(rhs), strict=True))
    d = lhs - rhs
    return bool(holds(op, d))


def value_at(e: Basic, point: dict[Symbol, Rational]) -> Basic:
    """Return ``e`` at ``point``, exactly, each entry cancelled (compiled once where it can be: :mod:`.substitute`)."""
    symbols = tuple(point)
    if isinstance(e, ImmutableMatrix):
        fs = [compiled(x, symbols) for x in e]
        if all(f is not None for f in fs):
            values = list(point.values())
            return ImmutableMatrix(e.rows, e.cols, [_cancelled(f(values)) for f in fs if f is not None])
    elif isinstance(e, Expr) and (f := compiled(e, symbols)) is not None:
        return _cancelled(f(list(point.values())))
    out = e.xreplace(point)
    if isinstance(out, ImmutableMatrix):
        return out.applyfunc(lambda x: cancel(x) if not x.is_number else x)
    return out if out.is_number else cancel(out)


def _admissible(point: dict[Symbol, Rational]) -> bool:
    """Return True when every value is one its symbol's assumptions allow (integer, sign)."""
    for s, v in point.items():
        if (s.is_integer and not v.is_integer) or (s.is_positive and not v > 0) or (s.is_negative and not v < 0):
            return False
        if (s.is_nonnegative and v < 0) or (s.is_nonpositive and v > 0) or (s.is_nonzero and v == 0):
            return False
    return True


def _cancelled(v: Basic) -> Basic:
    """Return a value as :func:`value_at` returns it: cancelled unless a number (``f(1)``, ``f`` undefined)."""
    return v if v.is_number else cancel(v)


def _linear_bounds(p: Prepared) -> list[tuple[Basic, str]]:
    """Return the inequality hypotheses that are linear in the symbols, as ``(lhs - rhs, op)``."""
    out = []
    for a, op, b in p.hyps:
        if op in {"<=", "<", ">=", ">"} and not isinstance(a, ImmutableMatrix):
            d = expand(a - b)
            poly = d.as_poly(*p.symbols) if p.symbols and d.free_symbols else None
            if poly is not None and poly.total_degree() == 1:
                out.append((d, op))
    return out


def _bounded_rational(rng: random.Random, s: Symbol, lo: Rational | None, hi: Rational | None, small: bool) -> Rational:
    """Draw a random rational in ``(lo, hi)`` (either end may be open), within the symbol's sign."""
    if s.is_positive or s.is_nonnegative:
        lo = max(lo, Integer(0)) if lo is not None else Integer(0)
    if lo is None and hi is None:
        return random_rational(rng, s, small)
    q = rng.randint(1, 7)
    if lo is not None and hi is not None:
        return lo + (hi - lo) * Rational(rng.randint(1, 8 * q - 1), 8 * q) if hi > lo else lo
    step = Rational(rng.randint(1, 3 if small else 40), 1 if small else q)
    return lo + step if lo is not None else hi - step


def _sample(p: Prepared, rng: random.Random, linear: list[tuple[Basic, str]], small: bool) -> dict[Symbol, Rational]:
    """Draw a random rational point inside the bounds the linear hypotheses put on each symbol.

    Each symbol is drawn given the symbols drawn before it, so that a
    satisfiable ``N >= 1000`` or ``x + y > 50`` is met.
    """
    point: dict[Symbol, Rational] = {}
    for s in p.symbols:
        lo = hi = None
        for d, op in linear:
            rest = d.xreplace(point)
            if rest.free_symbols != {s}:
                continue
            c1 = rest.coeff(s)
            c0 = expand(rest - c1 * s)
            if not (c1.is_number and c0.is_number) or c1 == 0:
                continue
            bound = -c0 / c1  # c1 s + c0 op 0
            upper = (op in {"<=", "<"}) == (c1 > 0)
            if upper:
                hi = bound if hi is None else min(hi, bound)
            else:
                lo = bound if lo is None else max(lo, bound)
        point[s] = (
            _bounded_rational(rng, s, lo, hi, small)
            if (lo is not None or hi is not None)
            else random_rational(rng, s, small)
        )
    return point


def sample_points(p: Prepared, rng: random.Random, wanted: int, attempts: int) -> Iterator[dict[Symbol, Rational]]:
    """Yield up to ``wanted`` exact rational points, out of ``attempts`` draws, that satisfy the hypotheses."""
    found = 0
    # defined everywhere (no division, no tan or log): no need to evaluate the sides to see that they are finite
    anywhere = not (divides(p.lhs) or divides(p.rhs) or has_poles(p.lhs) or has_poles(p.rhs))
    linear = _linear_bounds(p)
    for n in range(attempts):
        small = n < attempts // 4
        point = (
            _sample(p, rng, linear, small)
            if linear and n % 2 == 0
            else {s: random_rational(rng, s, small=small) for s in p.symbols}
        )
        if not _admissible(point):
            continue  # a value its own symbol's assumptions rule out (a fraction for an integer, say)
        if not anywhere:
            lhs, rhs = value_at(p.lhs, point), value_at(p.rhs, point)
            if not (_is_finite(lhs) and _is_finite(rhs)):
                continue  # where a side is undefined the claim says nothing
        if all(holds_exactly(value_at(a, point), op, value_at(b, point)) for a, op, b in p.hyps):
            found += 1
            yield point
            if found >= wanted:
                return


def _zero_point(p: Prepared, rng: random.Random) -> dict[Symbol, Rational] | None:
    """For a ``!=`` claim: look for a point where the two sides coincide."""
    e = p.lhs - p.rhs
    num, _ = fraction(together(e))
    num = expand(num)
    if num == 0:  # the sides coincide everywhere: any admissible point will do
        return next(sample_points(p, rng, wanted=1, attempts=400), None)
    for x in p.symbols:
        if num.has(x) and expand(num).as_poly(x) is not None and num.as_poly(x).degree() == 1:
            c1, c0 = num.as_poly(x).all_coeffs()
            for _ in range(200):
                point = {s: random_rational(rng, s) for s in p.symbols if s != x}
                denom = c1.xreplace(point)
                if denom == 0:
                    continue
                point[x] = -c0.xreplace(point) / denom
                if all(holds_exactly(value_at(a, point), op, value_at(b, point)) for a, op, b in p.hyps) and _is_finite(
                    value_at(e, point)
                ):
                    return point
    return None


def refute(p: Prepared, rng: random.Random) -> dict[Symbol, Rational] | None:
    """Return an exact point where the statement fails, or None."""
    if p.op == "!=":
        return _zero_point(p, rng)
    for point in sample_points(p, rng, wanted=400, attempts=800):
        if not holds_exactly(value_at(p.lhs, point), p.op, value_at(p.rhs, point)):
            return point
    return None


def one_point(p: Prepared) -> bool:
    """Return True when nothing varies: the sides are constants, so one evaluation decides."""
    return not p.symbols or p.constant_sides or (not (p.lhs.free_symbols | p.rhs.free_symbols) and p.lhs != 0)


def falsify(scope: Scope, p: Prepared, rng: random.Random, samples: int) -> tuple[int, str | None]:
    """Evaluate the claim numerically at fresh points; return (points, disagreement)."""
    claim = scope.claim
    if one_point(p):
        # nothing to vary: one evaluation decides, but only if some point satisfies the hypotheses
        points: list[dict] = [{}] if not p.hyps else [{} for _ in sample_points(p, rng, wanted=1, attempts=200)]
    else:
        points = list(sample_points(p, rng, wanted=samples, attempts=samples * 60))
    for point in points:
        sides = sides_at(scope, point, random.Random(rng.random()))
        if not numeric_holds(claim.statement.op, sides):
            return (
                len(points),
                f"numeric evaluation finds {p.op} false at {shown(point)}: "
                f"lhs = {sides(False)[0]!r}, rhs = {sides(False)[1]!r}",
            )
    return len(points), None


def sides_at(scope: Scope, point: dict[Symbol, Any], rng: random.Random) -> Callable[[bool], tuple[Any, Any]]:
    """Return ``evaluate(precise)``: both sides of the claim at ``point``, in float64 or at PRECISE_DIGITS digits."""
    library, claim = scope.book, scope.claim
    memo: dict[bool, tuple[Any, Any]] = {}
    drawn: dict[Symbol, Any] = {}  # values the evaluator draws on demand: the same in both precisions

    def evaluate(precise: bool) -> tuple[Any, Any]:
        if precise not in memo:
            values = {**drawn, **point} if precise else {s: float(v) for s, v in point.items()}
            ev = NumericEvaluator(
                library,
                values,
                dict(claim.where),
                rng=random.Random(rng.random()),
                free=scope.keep,
                precise=precise,
            )
            memo[precise] = (
                ev.value(gridded(claim.statement.lhs, claim.ranges)),
                ev.value(gridded(claim.statement.rhs, claim.ranges)),
            )
            if not precise:
                drawn.update({k: v for k, v in ev.point.items() if k not in point})
        return memo[precise]

    return evaluate


def numeric_holds(op: str, evaluate: Callable[[bool], tuple[Any, Any]]) -> bool:
    """Decide ``lhs op rhs`` numerically: in float64, and at PRECISE_DIGITS digits where float64 cannot tell."""
    verdict = _judge(op, *evaluate(False))
    if verdict is not True:  # undecided, or a disagreement that cancellation in float64 could fake
        try:
            verdict = _judge(op, *evaluate(True), precise=True)
        except (TypeError, ValueError, ZeroDivisionError, AttributeError):
            if verdict is None:
                raise
    return bool(verdict)


def _judge(op: str, lhs: Any, rhs: Any, precise: bool = False) -> bool | None:
    """Return True, False, or None when float64 rounding could explain what it sees (see :func:`judge_each`)."""
    if isinstance(lhs, list):
        verdicts = [_judge(op, a, b, precise) for a, b in zip(lhs, rhs, strict=True)]
        if op == "!=":
            return True if True in verdicts else None if None in verdicts else False
        return False if False in verdicts else None if None in verdicts else True
    if isinstance(lhs, tuple) or isinstance(rhs, tuple):  # shapes and dimensions: whole numbers
        same = isinstance(lhs, tuple) and isinstance(rhs, tuple) and lhs == rhs
        return same if op == "=" else not same
    if np.shape(lhs) != np.shape(rhs) and np.ndim(lhs) and np.ndim(rhs):
        return op == "!="
    each = judge_each(op, lhs, rhs, precise)
    if op == "!=":  # two matrices differ when one entry does
        return True if np.any(each == 1) else None if np.any(each == -1) else False
    return False if np.any(each == 0) else None if np.any(each == -1) else True


def numeric_confirms(scope: Scope, p: Prepared, point: dict[Symbol, Rational]) -> bool:
    """Return True when the numeric evaluator also sees the statement fail at ``point``."""
    try:
        return not numeric_holds(p.op, sides_at(scope, point, random.Random(0)))
    except (TypeError, ValueError, ZeroDivisionError, np.linalg.LinAlgError, mpmath.libmp.NoConvergence):
        return True  # the evaluator cannot judge; the exact values stand on their own


def shown(point: dict[Symbol, Rational]) -> dict[str, str]:
    """Return a point as text, by symbol name, sorted."""
    return {s.name: str(v) for s, v in sorted(point.items(), key=lambda kv: kv[0].name)}


def named_symbols(scope: Scope) -> dict[str, Symbol]:
    """Return every scalar a claim can be evaluated at, by name, without expanding anything."""
    claim = scope.claim
    found: set[Basic] = set()
    exprs = [claim.statement.lhs, claim.statement.rhs] + [x for h in claim.hypotheses for x in (h.lhs, h.rhs)]
    exprs += [x for pair in claim.where for x in pair]
    exprs += [d.expr for d in scope.definitions]
    exprs += [x for h in scope.inherited for x in (h.lhs, h.rhs)]
    for e in exprs:
        found |= leaves(e)
    out: dict[str, Symbol] = {}
    for leaf in found:
        if isinstance(leaf, MatrixSymbol):
            out.update({x.name: x for x in free_components(leaf)})
        elif isinstance(leaf, Symbol):
            out[leaf.name] = leaf
    return out


def point_symbols(names: dict[str, Symbol]) -> list[Symbol]:
    """Return the symbols a point gives values to: not the integer ones, which index sums and ranges bind."""
    return [x for x in names.values() if not x.is_integer]


def hypotheses_hold(scope: Scope, point: dict[Symbol, float]) -> bool:
    """Return True when every hypothesis, stated and inherited, holds numerically at ``point``."""
    where = dict(scope.claim.where)
    ev = NumericEvaluator(scope.book, dict(point), where, rng=random.Random(0), free=scope.keep)
    return all(_judge(h.op, ev.value(h.lhs), ev.value(h.rhs)) is True for h in scope.hypotheses)
