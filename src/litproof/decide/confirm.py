"""Confirmation without proof: re-confirming a cached verdict, and the quick numeric falsifier.

:func:`reconfirm` evaluates a cached PROVED at fresh points, or a cached
REFUTED at its stored counterexample, with the numeric evaluator alone.
:func:`numeric_counterexample` looks for a point where a claim is false in
milliseconds; it decides nothing (None is no proof).
"""

from __future__ import annotations

import random
from typing import Any

import numpy as np
from sympy import (
    Rational,
    Symbol,
    SympifyError,
    sympify,
)

from ..model import Claim
from ..verdict import Result, Verdict
from .citations import Book, Scope, scope_of
from .prepare import (
    prepare_for_sampling,
    walks,
)
from .sampling import (
    falsify,
    hypotheses_hold,
    named_symbols,
    numeric_holds,
    point_symbols,
    random_rational,
    shown,
    sides_at,
)
from .walked import falsify_walked, index_domain, numeric_confirms_walked

__all__ = ["RECONFIRM_POINTS", "numeric_counterexample", "reconfirm"]


#: How many fresh points a cached PROVED is re-confirmed at, each time the cache serves it.
RECONFIRM_POINTS = 3


def numeric_counterexample(library: Book, claim: Claim, points: int = 3, seed: int = 0) -> str | None:
    """Return where the numeric evaluator alone finds ``claim`` false, or None.

    It costs milliseconds and decides nothing: None is no proof. A mutation
    test uses it to catch a mutant without the symbolic work.
    """
    rng = random.Random(seed)
    scope = scope_of(library, claim)
    names = point_symbols(named_symbols(scope))
    try:
        if walks(claim):
            symbols = sorted(set(names) - set(index_domain(claim).variables), key=lambda x: x.name)
            return falsify_walked(scope, symbols, rng, points)[1]
        for _ in range(points * 20):
            point = {x: random_rational(rng, x) for x in names}
            if not hypotheses_hold(scope, {x: float(v) for x, v in point.items()}):
                continue
            if not numeric_holds(claim.statement.op, sides_at(scope, point, random.Random(rng.random()))):
                return f"false at {shown(point)}"
            points -= 1
            if points <= 0:
                return None
    except (TypeError, ValueError, ZeroDivisionError, KeyError, np.linalg.LinAlgError):
        return None
    return None


def _nonzero_rational(rng: random.Random, s: Symbol, small: bool) -> Rational:
    """Draw as :func:`random_rational` does, but never zero: the zero point is tried once, on its own.

    A point with a zero coordinate is where a false identity is most often true
    by accident (``(x + y)^2 = x^2 + y^2`` holds wherever ``x y = 0``): drawn
    again and again, it let a forged PROVED through about once in 130 tries.
    """
    while True:
        value = random_rational(rng, s, small=small)
        if value != 0:
            return value


def reconfirm(  # noqa: C901 - PROVED and REFUTED, walked or not, each confirmed its own way
    library: Book, claim: Claim, result: Result, rng: random.Random
) -> str | None:
    """Re-confirm a cached verdict with the numeric evaluator; return None, or why it does not stand.

    A PROVED is evaluated at :data:`RECONFIRM_POINTS` fresh points that satisfy
    the hypotheses; a REFUTED at its stored counterexample, which must satisfy
    the hypotheses and make the statement fail. The claim is taken as it stands (a step's citations
    are not narrowed), as the cache entry's verdict was decided for it.
    """
    scope = scope_of(library, claim)
    names = named_symbols(scope)
    try:
        if result.verdict is Verdict.PROVED:
            if walks(claim):
                return _reconfirm_by_falsifier(scope, rng)
            confirmed = 0
            symbols = point_symbols(names)
            wanted = RECONFIRM_POINTS if symbols else 1  # nothing varies: one evaluation decides
            for n in range(RECONFIRM_POINTS * 20):
                if n == 0:  # zero wherever a symbol may be zero: where "!=" and strict claims fail first
                    point = {x: 0.0 if not x.is_positive else 1.0 for x in symbols}
                else:  # then small integers, then rationals (where a product of small integers would vanish)
                    point = {x: float(_nonzero_rational(rng, x, small=confirmed < 2)) for x in symbols}
                try:
                    if not hypotheses_hold(scope, point):
                        continue
                    sides = sides_at(scope, point, random.Random(rng.random()))
                    holds = numeric_holds(claim.statement.op, sides)
                except (ZeroDivisionError, np.linalg.LinAlgError):
                    continue  # a point where a side is undefined says nothing
                if not holds:
                    return f"the numeric evaluator finds the statement false at {point}"
                confirmed += 1
                if confirmed >= wanted:
                    result.reconfirmed = confirmed
                    return None
            return _reconfirm_by_falsifier(scope, rng)
        if result.verdict is Verdict.REFUTED:
            if result.counterexample is None:
                return "a cached REFUTED carries no counterexample"
            at: dict[Symbol, float] = {}
            for name, value in result.counterexample.items():
                symbol = (
                    names.get(name)
                    or next((v for v, *_ in claim.ranges if v.name == name), None)
                    or next((v for v in claim.permutations if v.name == name), None)
                )
                if symbol is None:
                    return f"the cached counterexample names {name!r}, which the claim does not use"
                at[symbol] = float(Rational(value))
            if walks(claim):
                outside = [v.name for v, lo, hi in claim.ranges if not (int(lo) <= at.get(v, lo) <= int(hi))]
                permutation = sorted(at.get(v, 0) for v in claim.permutations)
                if outside or (claim.permutations and permutation != list(range(1, len(claim.permutations) + 1))):
                    return f"the cached counterexample puts {', '.join(outside) or 'the permutation'} outside its range"
                if not hypotheses_hold(scope, at):
                    return "the cached counterexample does not satisfy the hypotheses"
                return (
                    None
                    if numeric_confirms_walked(scope, at)
                    else "the cached counterexample does not refute the claim"
                )
            if not hypotheses_hold(scope, at):
                return "the cached counterexample does not satisfy the hypotheses"
            exact = {x: Rational(result.counterexample[x.name]) for x in at}
            sides = sides_at(scope, exact, random.Random(0))
            refuted = not numeric_holds(claim.statement.op, sides)
            if not refuted:
                return "the cached counterexample does not refute the claim"
            return _printed_values_problem(result, sides(False))
    except (TypeError, ValueError, ZeroDivisionError, KeyError, np.linalg.LinAlgError) as exc:
        return f"the numeric evaluator could not re-confirm it: {type(exc).__name__}: {exc}"
    return f"a cached {result.verdict.value} is never served"


def _printed_values_problem(result: Result, sides: tuple[Any, Any]) -> str | None:
    """Return why the values the page prints at the counterexample are not the sides there, or None.

    The drawer prints ``lhs_value`` and ``rhs_value`` from the entry; each is
    compared with the numeric evaluator's side at the same point (float64,
    relative 1e-9), so an entry cannot show other values than its point gives.
    """
    for name, stored, side in (("left", result.lhs_value, sides[0]), ("right", result.rhs_value, sides[1])):
        if stored is None:
            continue
        try:
            value = sympify(stored)
            if not (getattr(value, "is_Matrix", False) or getattr(value, "is_number", False)):
                continue  # a size (Dims) or another value with no number to compare: not judged here
            shown = np.array(value.tolist() if hasattr(value, "tolist") else value, dtype=float)
            computed = np.asarray(side, dtype=float)
            same = shown.size == computed.size and np.allclose(shown.ravel(), computed.ravel(), rtol=1e-9, atol=1e-12)
        except (TypeError, ValueError, SympifyError) as exc:
            return f"the cached {name} side's value {stored!r} cannot be read ({type(exc).__name__})"
        if not same:
            return (
                f"the cached {name} side at the counterexample is {stored}, but the numeric evaluator finds "
                f"{computed.ravel().tolist() if computed.size > 1 else float(computed)} there"
            )
    return None


def _reconfirm_by_falsifier(scope: Scope, rng: random.Random) -> str | None:
    """Re-confirm by the full falsifier, for claims whose points need the exact sampler."""
    claim = scope.claim
    if walks(claim):
        symbols = sorted(set(named_symbols(scope).values()) - set(index_domain(claim).variables), key=lambda x: x.name)
        _, disagreement = falsify_walked(scope, symbols, rng, 1)
        return disagreement
    p = prepare_for_sampling(scope)
    points, disagreement = falsify(scope, p, rng, RECONFIRM_POINTS)
    if disagreement:
        return disagreement
    return None if points >= 1 else "no point satisfies the hypotheses"
