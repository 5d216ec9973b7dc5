"""Claims over many index values, decided by walking the indices.

Explanation
===========
Entry by entry, ``lhs - rhs`` must vanish at every assignment of the indices
(:mod:`litproof.decide.indices`); branches where SymPy evaluates a factor such
as ``LeviCivita(1, 1, i_3)`` to zero are skipped, and the first failing
assignment is the counterexample. The numeric evaluator then evaluates both
sides at every index value at once, as NumPy arrays.
"""

from __future__ import annotations

import functools
import math
import random
import time
from collections.abc import Callable
from typing import Any

import numpy as np
from sympy import (
    Basic,
    ImmutableMatrix,
    Integer,
    Rational,
    Symbol,
    expand,
    fraction,
    together,
)

from ..model import Claim
from ..verdict import Result, Verdict
from .citations import Scope
from .expand import explicit, resolve_indexed
from .indices import Domain, grid_size, leaf_value, split_terms, walk
from .limits import CheckTimeout, time_limit
from .numeric import NumericEvaluator, judge_each
from .prepare import (
    entries_of,
    shape_of,
    symbolic_forms,
)
from .sampling import (
    holds_exactly,
    numeric_holds,
    random_rational,
    shown,
    value_at,
)

__all__ = ["check_walked", "falsify_walked", "index_domain", "numeric_confirms_walked"]


def index_domain(claim: Claim) -> Domain:
    """Return the index values a claim runs over."""
    return Domain(tuple(claim.ranges), tuple(claim.permutations))


def _walk_claim(  # noqa: C901 - one walk per relation, each with its early exits
    scope: Scope, rng: random.Random
) -> tuple[bool | None, str | None, dict | None, Basic | None, Basic | None, list[Symbol]]:
    """Decide a claim for every index value; return (decided, detail, counterexample, lhs, rhs, symbols).

    ``=`` is decided entry by entry on ``lhs - rhs``, skipping the index
    prefixes where every term vanishes; other relations are checked at every
    assignment. The first failing assignment is the counterexample.
    """
    library, claim, keep = scope.book, scope.claim, scope.keep
    slhs, srhs, shyps = symbolic_forms(scope)
    lhs, rhs = explicit(library, slhs, keep), explicit(library, srhs, keep)
    domain = index_domain(claim)
    indices = set(domain.variables)
    hyps = [(explicit(library, a, keep), op, explicit(library, b, keep)) for a, op, b in shyps]
    if any(not (a.free_symbols | b.free_symbols) <= indices for a, _, b in hyps):
        return None, "a claim over index ranges may only assume conditions on its indices", None, None, None, []
    symbols = sorted(
        {x for e in (lhs, rhs) for x in e.free_symbols if isinstance(x, Symbol) and x not in indices},
        key=lambda x: x.name,
    )
    if shape_of(lhs) != shape_of(rhs):
        return False, f"shapes differ: {shape_of(lhs)} vs {shape_of(rhs)}", None, None, None, symbols

    def at(e: Basic, assignment: dict) -> Basic:
        return resolve_indexed(library, e.xreplace(assignment), keep)

    def admissible(assignment: dict) -> bool:
        return all(holds_exactly(at(a, assignment), op, at(b, assignment)) for a, op, b in hyps)

    if hyps and not any(admissible(a) for a, _ in walk(split_terms(Integer(1), domain.variables), domain)):
        return (
            None,
            "the hypotheses exclude every index value; a claim about nothing proves nothing",
            None,
            None,
            None,
            symbols,
        )

    def failure(assignment: dict) -> tuple[bool, None, dict, Basic, Basic, list[Symbol]]:
        point = dict(assignment)
        l, r = at(lhs, point), at(rhs, point)
        if symbols:  # a nonzero polynomial: find a rational point where it shows
            for n in range(200):
                values = {x: random_rational(rng, x, small=n < 50) for x in symbols}
                if not holds_exactly(value_at(l, values), claim.statement.op, value_at(r, values)):
                    point.update(values)
                    l, r = value_at(l, values), value_at(r, values)
                    break
        return False, None, point, l, r, symbols

    if claim.statement.op == "=":
        for a, b in zip(entries_of(lhs), entries_of(rhs), strict=True):
            terms = split_terms(a - b, domain.variables)
            for assignment, alive in walk(terms, domain):
                residual = resolve_indexed(library, leaf_value(alive, assignment), keep)
                if expand(residual) != 0 and admissible(assignment):
                    if symbols or not residual.is_number:
                        num, _ = fraction(together(residual))
                        if expand(num) == 0:
                            continue
                    decided, _, point, l, r, _ = failure(assignment)
                    return decided, "lhs - rhs = " + str(residual)[:600], point, l, r, symbols
        return True, None, None, None, None, symbols
    if symbols:
        return None, f"{claim.statement.op} over index ranges is decided only for numbers", None, None, None, symbols
    for assignment, _ in walk(split_terms(Integer(1), domain.variables), domain):
        if admissible(assignment) and not holds_exactly(at(lhs, assignment), claim.statement.op, at(rhs, assignment)):
            decided, _, point, l, r, _ = failure(assignment)
            return decided, f"fails at {shown(assignment)}", point, l, r, symbols
    return True, None, None, None, None, symbols


def _rational_of(v: float) -> Rational:
    """Return the exact rational a float stands for (sampled values are small rationals, so nothing is lost)."""
    return Rational(v).limit_denominator(10**12)


def falsify_walked(scope: Scope, symbols: list[Symbol], rng: random.Random, samples: int) -> tuple[int, str | None]:
    """Evaluate both sides at every index value at once, with NumPy, at fresh points."""
    library, claim = scope.book, scope.claim
    domain = index_domain(claim)
    count = samples if symbols else 1
    for _ in range(count):
        point = {x: float(random_rational(rng, x)) for x in symbols}
        ev = NumericEvaluator(library, dict(point), dict(claim.where), rng=random.Random(rng.random()), free=scope.keep)
        exact = NumericEvaluator(
            library,
            {x: _rational_of(v) for x, v in point.items()},
            dict(claim.where),
            free=scope.keep,
            precise=True,
        )

        def over(e: Basic, ev: NumericEvaluator = ev) -> np.ndarray:
            return np.asarray(ev.over(e, domain.ranges, domain.permutations), dtype=ev.dtype)

        admissible: Any = True  # the index values where every hypothesis holds
        for h in claim.hypotheses:
            admissible = admissible & _agree_each(
                h.op, over(h.lhs), over(h.rhs), functools.partial(_both, over, h.lhs, h.rhs, exact)
            )
        if not np.any(admissible):
            return count, "the hypotheses exclude every index value"
        sides = [claim.statement.lhs, claim.statement.rhs]
        pairs = zip(*(list(x) if isinstance(x, ImmutableMatrix) else [x] for x in sides), strict=True)
        for a, b in pairs:  # entry by entry: each is an array over the index values, broadcast lazily
            lhs, rhs = over(a), over(b)
            fails = ~_agree_each(claim.statement.op, lhs, rhs, functools.partial(_both, over, a, b, exact)) & admissible
            if np.any(fails):
                return count, f"numeric evaluation finds {claim.statement.op} false at some index values, at {point}"
    return count, None


def _both(over: Callable[[Basic, NumericEvaluator], Any], a: Basic, b: Basic, ev: NumericEvaluator) -> tuple[Any, Any]:
    """Return both sides over the index values with evaluator ``ev`` (the precise one, when float64 cannot tell)."""
    return over(a, ev), over(b, ev)


def _agree_each(op: str, lhs: Any, rhs: Any, precise: Callable[[], tuple[Any, Any]] | None = None) -> Any:
    """Return, value by value, whether ``lhs op rhs`` holds numerically; undecided values go to ``precise()``."""
    each = judge_each(op, lhs, rhs)
    if np.any(each == -1) and precise is not None:
        each = np.where(each == -1, judge_each(op, *precise(), precise=True), each)
    return each == 1


def numeric_confirms_walked(scope: Scope, point: dict) -> bool:
    """Return True when the numeric evaluator also sees the statement fail at ``point`` (indices included)."""
    library, claim = scope.book, scope.claim

    def evaluate(precise: bool) -> tuple[Any, Any]:
        values = dict(point) if precise else {s: float(v) for s, v in point.items()}
        ev = NumericEvaluator(
            library, values, dict(claim.where), rng=random.Random(0), free=scope.keep, precise=precise
        )
        return ev.value(claim.statement.lhs), ev.value(claim.statement.rhs)

    return not numeric_holds(claim.statement.op, evaluate)


def check_walked(
    scope: Scope,
    timeout: float | None,
    samples: int,
    rng: random.Random,
    result: Result,
    start: float,
) -> Result:
    """Decide a claim over index values by walking them, then confirm it numerically at every index value."""
    claim = scope.claim
    try:
        with time_limit(timeout):
            decided, detail, point, lhs, rhs, symbols = _walk_claim(scope, rng)
    except CheckTimeout:
        result.message = f"timed out after {timeout} s"
    except Exception as exc:
        result.verdict, result.message = (
            Verdict.ERROR,
            f"the statement could not be expanded: {type(exc).__name__}: {exc}",
        )
    else:
        result.method = "walked"
        result.walked = (
            grid_size(claim.ranges) * math.factorial(len(claim.permutations))
            if claim.ranges
            else math.factorial(len(claim.permutations))
        )
        if decided is True:
            try:
                result.points, disagreement = falsify_walked(scope, symbols, rng, samples)
            except Exception as exc:
                disagreement = f"the numeric evaluator failed: {type(exc).__name__}: {exc}"
            result.verdict = Verdict.ERROR if disagreement else Verdict.PROVED
            result.message = f"engines disagree: exact says PROVED, {disagreement}" if disagreement else None
        elif point is not None:
            if numeric_confirms_walked(scope, point):
                result.verdict, result.residual = Verdict.REFUTED, detail
                result.counterexample, result.lhs_value, result.rhs_value = shown(point), str(lhs), str(rhs)
            else:
                result.verdict = Verdict.ERROR
                result.message = (
                    f"engines disagree: exact finds a counterexample at {shown(point)}, "
                    "the numeric evaluator finds the sides equal there"
                )
        else:
            result.message = detail
            if detail and "exclude every" in detail:
                result.verdict = Verdict.ERROR
    result.seconds = time.perf_counter() - start
    return result
