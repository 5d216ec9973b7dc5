"""The checker: PROVED, REFUTED with a counterexample, or UNKNOWN.

Explanation
===========
:func:`check_claim` decides a :class:`~litproof.model.Claim` in stages, each
a module of :mod:`litproof.decide`:

1. **Prepare** (:mod:`~litproof.decide.prepare`, :mod:`~litproof.decide.expand`).
   Definitions are expanded, matrix algebra cancels what it can, and the
   sides are written out into explicit SymPy objects.
2. **Exact** (:mod:`~litproof.decide.exact`). Every denominator must be
   covered by a hypothesis; then ``=``, ``!=`` and the inequalities are
   decided by SymPy, under a time limit; running out is UNKNOWN.
3. **Refutation** (:mod:`~litproof.decide.sampling`). Exact rational points
   that satisfy the hypotheses are sampled; a point where the statement fails
   is a counterexample, reported with both sides' exact values there.
4. **Falsifier** (:mod:`~litproof.decide.numeric`). A PROVED claim is
   evaluated at ``samples`` further points by the independent numeric
   evaluator. A disagreement is an engine error (verdict ERROR), never a pass.

A claim over many index values (``ranges`` with more than :data:`WALK_ABOVE`
points, or ``permutations``) is decided by walking the indices instead
(:mod:`~litproof.decide.walked`).

Nothing undecided is ever reported as PROVED. This module is the thin
orchestrator; it re-exports what the rest of the engine imports from it.
"""

from __future__ import annotations

import random
import time
from collections.abc import Callable
from dataclasses import replace
from typing import Any

from .decide.citations import Book, Scope, narrowed, scope_of, unneeded_citations
from .decide.confirm import RECONFIRM_POINTS, numeric_counterexample, reconfirm
from .decide.exact import decide_by_matrix_algebra, decide_exactly, uncovered_divisor
from .decide.limits import CheckTimeout, time_limit
from .decide.prepare import WALK_ABOVE, Prepared, prepare_claim, prepare_for_sampling, walks
from .decide.sampling import (
    MIN_SAMPLES,
    falsify,
    hypotheses_hold,
    numeric_confirms,
    one_point,
    refute,
    sample_points,
    shown,
    value_at,
)
from .decide.walked import check_walked
from .model import Claim, Derivation, Item
from .verdict import Result, Verdict, aggregate, expected_verdict

__all__ = [
    "MIN_SAMPLES",
    "RECONFIRM_POINTS",
    "WALK_ABOVE",
    "CheckTimeout",
    "Result",
    "Verdict",
    "aggregate",
    "check",
    "check_claim",
    "cited",
    "expected_verdict",
    "numeric_counterexample",
    "reconfirm",
    "walks",
]


def check_claim(
    library: Book, claim: Claim, *, timeout: float | None = 20.0, samples: int = 24, seed: int | None = None
) -> Result:
    """Check one claim; see the module docstring for the stages.

    Before any stage: an empty index range is an ERROR, and every denominator
    and inverted matrix of the claim and of each definition it expands, taken
    from the trees as written (before SymPy cancels anything), must be nonzero
    by a hypothesis or by assumptions, or the verdict is UNKNOWN.

    A derivation step (``claim.cites`` is not None) is checked from what it
    cites: defined symbols no citation reaches stay opaque. If the step then
    fails but holds with every definition expanded, it is UNKNOWN, naming the
    definitions it needs; citations that reach nothing the step uses are
    reported as warnings.

    Examples
    --------
    >>> from sympy import symbols
    >>> from litproof import Chapter, Library, eq
    >>> x, y = symbols("x y", real=True)
    >>> ch = Chapter("demo")
    >>> good = ch.claim("sq", eq((x + y) ** 2, x**2 + 2 * x * y + y**2), name="sq_expand")
    >>> bad = ch.claim("bad", eq((x + y) ** 2, x**2 + y**2), name="sq_wrong")
    >>> lib = Library([ch])
    >>> check_claim(lib, good).verdict.value, check_claim(lib, bad).verdict.value
    ('PROVED', 'REFUTED')
    """
    if samples < MIN_SAMPLES:
        raise ValueError(
            f"samples={samples}: the numeric evaluator must confirm every PROVED claim at {MIN_SAMPLES} points at least"
        )
    start = time.perf_counter()
    empty = [f"{v} = {lo} .. {hi}" for v, lo, hi in claim.ranges if int(lo) > int(hi)]
    if empty:
        return Result(
            id=claim.id,
            verdict=Verdict.ERROR,
            message=f"the index range {', '.join(empty)} is empty; an empty range proves nothing",
        )
    scope = narrowed(library, claim)
    result = _check_claim(scope, timeout, samples, seed, start)
    if scope.opaque and result.verdict is not Verdict.PROVED:
        full = _check_claim(scope_of(library, replace(claim, cites=None)), timeout, samples, seed, start)
        if full.verdict is Verdict.PROVED:
            needed = [library.definitions[x].id for x in scope.opaque]
            result = Result(
                id=claim.id,
                verdict=Verdict.UNKNOWN,
                message=f"the step holds only by definitions it does not cite: {', '.join(needed)}; add them to by=",
            )
        else:
            result = full
    if claim.cites:
        result.warnings = result.warnings + unneeded_citations(library, scope.claim)
    result.seconds = time.perf_counter() - start
    return result


def _check_claim(scope: Scope, timeout: float | None, samples: int, seed: int | None, start: float) -> Result:
    """Decide ``scope.claim`` as it stands (its ``keep`` already holds the opaque symbols), stage by stage."""
    claim = scope.claim
    rng = random.Random(seed if seed is not None else claim.id)
    result = Result(id=claim.id, verdict=Verdict.UNKNOWN)
    try:
        with time_limit(timeout):
            uncovered = uncovered_divisor(scope)
    except CheckTimeout:
        result.message = f"timed out after {timeout} s while checking the denominators"
        return result
    if uncovered is not None:
        result.message = uncovered
    elif walks(claim):
        return check_walked(scope, timeout, samples, rng, result, start)
    else:
        decision = _decide(scope, timeout, result)
        if decision is not None:
            p, decided, detail = decision
            if decided is True:
                _confirm(scope, p, rng, samples, result)
            else:
                _refute(scope, p, decided, detail, rng, timeout, result)
    result.seconds = time.perf_counter() - start
    return result


def _decide(scope: Scope, timeout: float | None, result: Result) -> tuple[Prepared, bool | None, str | None] | None:
    """Stages 1 and 2: prepare and decide exactly; return (prepared, decided, detail), or None with ``result`` set."""
    claim = scope.claim
    decided: bool | None
    try:
        with time_limit(timeout):
            by_algebra, missing = decide_by_matrix_algebra(scope)
            if by_algebra:
                p, decided, detail = prepare_for_sampling(scope), True, None
            else:
                p = prepare_claim(scope)
                decided, detail = (None, missing) if missing else decide_exactly(p)
    except CheckTimeout:
        result.message = f"timed out after {timeout} s"
        return None
    except Exception as exc:  # a malformed statement is loud, never a pass
        result.verdict = Verdict.ERROR
        result.message = f"the statement could not be expanded: {type(exc).__name__}: {exc}"
        return None
    result.method = (
        "matrix algebra"
        if by_algebra
        else {"=": "expand and cancel", "!=": "factors nonzero"}.get(claim.statement.op, "sign by assumptions")
    )
    return p, decided, detail


def _confirm(scope: Scope, p: Prepared, rng: random.Random, samples: int, result: Result) -> None:
    """Stage 4 for an exact PROVED: the independent numeric evaluator must agree at ``samples`` points."""
    try:
        points, disagreement = falsify(scope, p, rng, samples)
    except Exception as exc:
        points, disagreement = 0, f"the numeric evaluator failed: {type(exc).__name__}: {exc}"
    result.points = points
    if disagreement:
        result.verdict, result.message = Verdict.ERROR, f"engines disagree: exact says PROVED, {disagreement}"
    elif points == 0:
        result.verdict = Verdict.ERROR
        result.message = "the hypotheses exclude every point sampled; a claim about nothing proves nothing"
    elif points < samples and not one_point(p):
        result.verdict = Verdict.ERROR
        result.message = (
            f"the numeric evaluator confirmed it at only {points} of {samples} points satisfying the hypotheses"
        )
    else:
        result.verdict = Verdict.PROVED


def _refute(
    scope: Scope,
    p: Prepared,
    decided: bool | None,
    detail: str | None,
    rng: random.Random,
    timeout: float | None,
    result: Result,
) -> None:
    """Stage 3 for anything not proved: an exact rational counterexample, confirmed by the numeric evaluator."""
    if p.opaque:  # look for a counterexample in the faithful form, entries of Q^{-1} from Q
        try:
            with time_limit(timeout):
                p = prepare_claim(scope, opaque_inverses=False)
                decided, detail = decide_exactly(p)
        except CheckTimeout:
            result.message = f"timed out after {timeout} s"
            return
    result.residual = detail
    point = refute(p, rng) if decided is not True else None
    if point is None:
        if p.symbols and next(sample_points(p, rng, wanted=1, attempts=200), None) is None:
            result.verdict = Verdict.ERROR
            result.message = "the hypotheses exclude every point sampled; a claim about nothing proves nothing"
        else:
            result.message = (
                detail if decided is None else f"exact check failed ({detail}) but no counterexample was found"
            )
    elif not hypotheses_hold(scope, {x: float(v) for x, v in point.items()}):
        result.verdict = Verdict.ERROR  # held to the test a cached counterexample must pass (decide.confirm)
        result.message = (
            f"engines disagree: exact sampling takes the hypotheses to hold at {shown(point)}, "
            "the numeric evaluator does not find them true there"
        )
    elif not numeric_confirms(scope, p, point):
        result.verdict = Verdict.ERROR
        result.message = (
            f"engines disagree: exact finds a counterexample at {shown(point)}, "
            "the numeric evaluator finds the sides equal there"
        )
    else:
        result.verdict = Verdict.REFUTED
        result.counterexample = shown(point)
        lhs_at, rhs_at = value_at(p.lhs, point), value_at(p.rhs, point)
        result.lhs_value, result.rhs_value = str(lhs_at), str(rhs_at)


def cited(library: Book, claim: Claim, result: Result, verdict_of: Callable[[str], Result]) -> Result:
    """Return UNKNOWN for a step that cites anything but a definition or a PROVED claim, whatever its check said.

    ``verdict_of(id)`` is the result of a cited claim or derivation in this run (the verifier's, cached or not).
    """
    for id in claim.cites or ():
        target = library.items[id]
        if isinstance(target, (Claim, Derivation)):
            verdict = verdict_of(id).verdict
            if verdict is not Verdict.PROVED:
                return Result(
                    id=claim.id,
                    verdict=Verdict.UNKNOWN,
                    seconds=result.seconds,
                    message=f"it cites {id}, which is {verdict.value}; "
                    "a step may cite only definitions and PROVED claims",
                )
    return result


def check(library: Book, item: Item, **kwargs: Any) -> Result:
    """Check any item: a claim, every step of a derivation, or a definition."""
    if isinstance(item, Claim):
        return check_claim(library, item, **kwargs)
    if isinstance(item, Derivation):
        return aggregate(item, [check_claim(library, c, **kwargs) for c in item.step_claims()])
    return Result(id=item.id, verdict=Verdict.DEFINED)
