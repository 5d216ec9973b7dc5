"""The content's checks bite: every definition and claim, made false, is caught.

These are the mutation tests: flip one sign in a definition and some claim
that depends on it must stop being PROVED; flip one sign in a claim and that
claim must stop being PROVED. They also check that the report covers the
paper's numbered equations.
"""

from __future__ import annotations

import json
import re
from dataclasses import replace
from pathlib import Path

import pytest
import yaml
from sympy import Add, ImmutableMatrix, Indexed, Integer, KroneckerDelta, LeviCivita, MatAdd, Rational, Symbol, sympify
from sympy.matrices.expressions.matexpr import MatrixExpr

from litproof import Library, Verdict
from litproof.algebra import Dims, Inversions, InversionsBy, Shape
from litproof.checker import check, numeric_counterexample
from litproof.model import Claim, Definition, Derivation, Relation

ROOT = Path(__file__).resolve().parents[1]
LIBRARY = Library.from_package("derivations")
DEFINITIONS = [i.id for i in LIBRARY if isinstance(i, Definition) and i.expr is not None]
CLAIMS = [i.id for i in LIBRARY if isinstance(i, Claim) and not i.as_printed]
FLIP_OP = {"<=": ">", "<": ">=", ">=": "<", ">": "<=", "!=": "=", "=": "!="}


def flip(expr):
    """Return ``expr`` with one sign flipped: a matrix entry, one term of a sum, or the whole.

    Flipping a single entry or term changes what is defined even where only the
    direction matters (an epipole, a homogeneous point), which a global sign would not.
    """
    if isinstance(expr, ImmutableMatrix):
        entries = list(expr)
        n = next(k for k, e in enumerate(entries) if e != 0)
        entries[n] = -entries[n]
        return ImmutableMatrix(expr.rows, expr.cols, entries)
    if isinstance(expr, (Add, MatAdd)):
        first, *rest = expr.args
        return expr.func(-first, *rest)
    return -expr


def mutate_claim(claim: Claim) -> Claim:
    rel = claim.statement
    if isinstance(rel.lhs, Shape) and isinstance(rel.rhs, Dims):
        rhs = Dims(*(int(d) + (1 if k == 0 else 0) for k, d in enumerate(rel.rhs.args)))
        return Claim(**{**claim.__dict__, "statement": Relation(rel.lhs, rel.op, rhs)})
    if rel.op != "=":
        return Claim(**{**claim.__dict__, "statement": Relation(rel.lhs, FLIP_OP[rel.op], rel.rhs)})
    rhs = rel.rhs
    if getattr(rhs, "is_ZeroMatrix", False):
        rhs = ImmutableMatrix.ones(*rhs.shape) * 0
    zero = rhs == 0 or (isinstance(rhs, ImmutableMatrix) and all(e == 0 for e in rhs))
    if zero:
        rhs = rhs + Integer(1) if not isinstance(rhs, ImmutableMatrix) else rhs.applyfunc(lambda e: e + 1)
    else:
        rhs = flip(rhs)
    return Claim(**{**claim.__dict__, "statement": Relation(rel.lhs, rel.op, rhs)})


def caught(library: Library, item) -> bool:
    """Return True when the mutated ``item`` is not PROVED: by the numeric evaluator alone when it
    sees the mutant false (milliseconds), else by the full check."""
    claims = [item] if isinstance(item, Claim) else item.step_claims()
    if any(numeric_counterexample(library, c) is not None for c in claims):
        return True
    return check(library, item, timeout=20.0).verdict is not Verdict.PROVED


@pytest.mark.parametrize("id", DEFINITIONS)
def test_a_sign_flip_in_a_definition_is_caught(id):
    changed = LIBRARY.with_definition(id, flip(LIBRARY[id].expr))
    dependents = [
        d for d in changed.dependents(id) if not changed[d].as_printed and changed[d].kind in {"claim", "derivation"}
    ]
    assert dependents, f"{id}: no claim depends on it, so nothing checks it"
    # one caught dependent proves the point: stop there
    assert any(caught(changed, changed[d]) for d in dependents), f"{id}: flipping a sign broke none of {dependents}"


STEPS = [(d.id, n) for d in LIBRARY if isinstance(d, Derivation) and not d.as_printed for n in range(len(d.steps))]


def off_by_one(expr):
    """Return ``expr + 1`` (entry by entry for a matrix): unlike a sign flip, never equal to ``expr``."""
    if isinstance(expr, (MatrixExpr, ImmutableMatrix)):  # an Indexed entry has a shape that raises: test types
        return expr + ImmutableMatrix.ones(*expr.shape)
    return expr + 1


@pytest.mark.parametrize(("id", "n"), STEPS, ids=[f"{id}/step-{n + 1}" for id, n in STEPS])
def test_an_off_by_one_in_a_derivation_step_is_caught(id, n):
    derivation = LIBRARY[id]
    steps = list(derivation.steps)
    steps[n] = replace(steps[n], expr=off_by_one(steps[n].expr))
    changed = LIBRARY.with_item(replace(derivation, steps=tuple(steps)))
    assert caught(changed, changed[id]), f"{id}/step-{n + 1}: the chain with {steps[n].expr} is still PROVED"


@pytest.mark.parametrize("id", CLAIMS)
def test_a_sign_flip_in_a_claim_is_caught(id):
    changed = LIBRARY.with_item(mutate_claim(LIBRARY[id]))
    assert caught(changed, changed[id]), f"{id}: the mutated claim {changed[id].statement} is still PROVED"


def test_every_numbered_equation_of_chapter_1_is_covered():
    labels = {i.label for i in LIBRARY if i.chapter == "pinhole" and i.label}
    assert {f"({n})" for n in range(1, 10)} <= labels


def test_every_printed_slip_has_a_proved_correction():
    for item in LIBRARY:
        if item.as_printed:
            assert item.corrects in LIBRARY.items, f"{item.id} names no correction"
            assert not LIBRARY[item.corrects].as_printed


def test_the_report_matches_the_library(built_site):
    report = json.loads((ROOT / "build" / "report.json").read_text())
    ids = {e["id"] for e in report["items"]}
    assert {i.id for i in LIBRARY} <= ids
    for entry in report["items"]:
        assert entry["verdict"] == entry["expected"], entry["id"]


# -- Appendix A: every claim and every derivation step, a sign flipped or an index swapped ----------

APPENDIX = [i for i in LIBRARY if i.chapter == "appendix-a" and not i.as_printed and isinstance(i, (Claim, Derivation))]
APPENDIX_CLAIMS = [c for i in APPENDIX for c in ([i] if isinstance(i, Claim) else i.step_claims())]
INDEXED_NODES = (LeviCivita, KroneckerDelta, Indexed, Inversions, InversionsBy)


def _index_args(node):
    return (
        list(node.indices)
        if isinstance(node, Indexed)
        else list(node.args[1:] if isinstance(node, InversionsBy) else node.args)
    )


def _rebuilt(node, args):
    if isinstance(node, Indexed):
        return node.base[tuple(args)]
    if isinstance(node, InversionsBy):
        return InversionsBy(node.args[0], *args, evaluate=False)
    return node.func(*args, evaluate=False)


#: Claims whose indexed entries form a symmetric matrix, so that exchanging two indices changes nothing; one
#: index is changed to another instead, as for a Kronecker delta.
SYMMETRIC = {
    "a15-rank-two": "adj [a]_x = a a^T is symmetric: the sum of its squared entries is the same with i and j exchanged",
}


def _swapped(node, claim):
    """Swap one index of ``node``: exchange its first two different indices or, where that changes
    nothing (a Kronecker delta is symmetric, as are the claims of ``SYMMETRIC``; a repeated index stays
    repeated), change one index to another.
    """
    args = _index_args(node)
    if isinstance(node, InversionsBy):  # the entry asked about changes place with the last entry
        args[0], args[-1] = args[-1], args[0]
        return _rebuilt(node, args), ()
    if len(args) >= 2 and args[0] != args[1] and not isinstance(node, KroneckerDelta) and claim.id not in SYMMETRIC:
        args[0], args[1] = args[1], args[0]
        return _rebuilt(node, args), ()
    spot = 1 if len(args) >= 2 else 0
    old = args[spot]
    if old.is_Integer:  # another value in range: 1 .. rank for a symbol, 1 .. 3 for a component
        top = len(args) if isinstance(node, (LeviCivita, Inversions, InversionsBy)) else 3
        args[spot] = Integer(int(old) % top + 1)
        return _rebuilt(node, args), ()
    names = [v for v, _, _ in claim.ranges] + list(claim.permutations)
    names += sorted(
        (s for s in (claim.statement.lhs.atoms(Symbol) | claim.statement.rhs.atoms(Symbol)) if s.is_integer), key=str
    )
    other = next((v for v in names if v not in args), None)
    extra = ()
    if other is None:  # no other index in the claim: a fresh one over the same values
        other = Symbol(f"{old}_swapped", integer=True)
        lo, hi = next(((a, b) for v, a, b in claim.ranges if v == old), (1, 3))
        extra = ((other, lo, hi),)
    args[spot] = other
    return _rebuilt(node, args), extra


def _replace_first(expr, claim):
    """Return ``expr`` with the first index-carrying node swapped (one occurrence only), or None."""
    if (
        isinstance(expr, INDEXED_NODES)
        and len(_index_args(expr)) >= 1
        and not (isinstance(expr, Indexed) and not _index_args(expr))
    ):
        return _swapped(expr, claim)
    if isinstance(expr, ImmutableMatrix):
        entries = list(expr)
        for n, entry in enumerate(entries):
            out = _replace_first(entry, claim)
            if out is not None:
                entries[n] = out[0]
                return ImmutableMatrix(expr.rows, expr.cols, entries), out[1]
        return None
    for n, arg in enumerate(expr.args):
        out = _replace_first(arg, claim)
        if out is not None:
            args = list(expr.args)
            args[n] = out[0]
            try:
                return expr.func(*args, evaluate=False), out[1]
            except TypeError:
                return expr.func(*args), out[1]
    return None


#: Claims where the first index of the left side cannot matter, and why; their right side is mutated instead.
RHS_FIRST = {
    "a5-printed-middle": (
        "the first row of the printed determinant is multiplied by zero minors, so its deltas may be anything"
    ),
}


def swap_index(claim: Claim) -> Claim | None:
    """The claim with one index swapped, or None when it has no index to swap."""
    rel = claim.statement
    for side in ("rhs", "lhs") if claim.id in RHS_FIRST else ("lhs", "rhs"):
        out = _replace_first(getattr(rel, side), claim)
        if out is not None:
            new, extra = out
            statement = Relation(new, rel.op, rel.rhs) if side == "lhs" else Relation(rel.lhs, rel.op, new)
            return Claim(**{**claim.__dict__, "statement": statement, "ranges": claim.ranges + extra})
    return None


@pytest.mark.parametrize("claim", APPENDIX_CLAIMS, ids=lambda c: c.id)
def test_appendix_sign_flip_is_caught(claim):
    mutated = mutate_claim(claim)
    assert caught(LIBRARY, mutated), f"{claim.id} ({claim.source}): {mutated.statement} is still PROVED"


@pytest.mark.parametrize("claim", APPENDIX_CLAIMS, ids=lambda c: c.id)
def test_appendix_index_swap_is_caught(claim):
    if claim.id.split("/")[0].endswith(("-k1", "-n1")):
        pytest.skip("rank 1 or size 1: each index takes one value, so there is nothing to swap")
    mutated = swap_index(claim)
    if mutated is None:
        assert not any(claim.statement.lhs.has(t) or claim.statement.rhs.has(t) for t in INDEXED_NODES)
        pytest.skip(f"{claim.id} has no index to swap")
    assert caught(LIBRARY, mutated), f"{claim.id} ({claim.source}): {mutated.statement} is still PROVED"


def test_every_numbered_equation_of_appendix_a_is_covered():
    labels = {i.label for i in LIBRARY if i.chapter == "appendix-a" and i.label}
    assert {f"(a.{n})" for n in range(1, 16)} <= labels


def test_every_rank_the_issue_names_is_checked():
    for family, ranks in [("lc-count-k", range(1, 8)), ("lc-sign-k", range(1, 8))]:
        assert all(f"{family}{r}" in LIBRARY.items for r in ranks)
    # the cyclic rule: proved where it holds, a proved failure where it does not
    assert all(f"cyclic-rule-k{r}" in LIBRARY.items or f"cyclic-rule-fails-k{r}" in LIBRARY.items for r in range(1, 8))
    for family in ("a1-rows-n", "a1-cols-n", "a2-rows-n", "a2-cols-n"):
        assert all(f"{family}{n}" in LIBRARY.items for n in range(1, 7))


# -- no check of the paper holds by construction ------------------------------------------------------

READING = yaml.safe_load((ROOT / "derivations" / "reading.yaml").read_text(encoding="utf-8"))
#: the ids the sentence table gives as checks of what the paper says
LISTED = {i for row in READING if row["status"] in ("checked", "corrected") for i in row.get("ids") or ()}
#: a label with one of the paper's numbers: (1), (16a), (a.15d); not "(6g), as printed"
PAPER_NUMBER = re.compile(r"^\((a\.)?\d+[a-z]?\)$")


def presented_as_checks(library: Library) -> list[Claim]:
    """Return the claims labelled with a paper number or listed as a check in reading.yaml."""
    return [
        c
        for c in library
        if isinstance(c, Claim) and not c.as_printed and ((c.label and PAPER_NUMBER.match(c.label)) or c.id in LISTED)
    ]


def by_construction(library: Library, claim: Claim) -> str | None:
    """Return why ``claim`` holds by construction, or None.

    Two kinds are recognised. Its two sides are the same expression, or two numbers (``-1 != 1``): it is
    decided before any definition is read. Or it is one of its hypotheses rearranged: the hypothesis does not
    hold on its own, the statement does not hold without it, and yet each follows from the other (the
    others kept), as ``u <= 1/2`` given ``u~ <= u~e N / 2`` with ``u = u~ / (u~e N)``.
    """
    rel = claim.statement
    if rel.lhs == rel.rhs or (sympify(rel.lhs).is_Number and sympify(rel.rhs).is_Number):
        return f"its sides are decided before any definition is read: {rel}"
    for n, h in enumerate(claim.hypotheses):
        others = tuple(x for k, x in enumerate(claim.hypotheses) if k != n)

        def proved(statement, hypotheses):
            probe = replace(claim, statement=statement, hypotheses=hypotheses)
            return check(library, probe, timeout=20.0).verdict is Verdict.PROVED

        if proved(h, (rel, *others)) and not proved(h, others) and not proved(rel, others):
            return f"it is its hypothesis {h} rearranged: each follows from the other"
    return None


@pytest.mark.slow
@pytest.mark.parametrize("claim", presented_as_checks(LIBRARY), ids=lambda c: c.id)
def test_no_check_of_the_paper_holds_by_construction(claim):
    why = by_construction(LIBRARY, claim)
    assert why is None, f"{claim.id} ({claim.source}) is labelled {claim.label!r} or listed as a check, but {why}"


def test_a_claim_that_holds_by_construction_is_caught():
    from sympy import symbols

    from litproof import Chapter, eq, le, ne, scalar

    x = symbols("x", real=True)
    ch = Chapter("planted")
    u = ch.define("def-x-half", scalar("y", "y"), x * Rational(1, 2), name="y_eq_half_x")
    ch.claim("range", le(u, 1), name="y_le_one_of_x_le_two", hypotheses=[le(x, 2)], label="(1)")
    ch.claim("closed", ne(Integer(-1), Integer(1)), name="neg_one_ne_one", label="(2)")
    ch.claim("real", eq(2 * u, x), name="two_y_eq_x", label="(3)")
    ch.claim("real-hyp", le(u, 1), name="y_le_one_of_x_le_one", hypotheses=[le(x, 1)], label="(4)")
    planted = Library([ch])
    assert "rearranged" in by_construction(planted, planted["range"])
    assert "decided before any definition" in by_construction(planted, planted["closed"])
    assert by_construction(planted, planted["real"]) is None
    assert by_construction(planted, planted["real-hyp"]) is None  # x <= 1 does not follow from y <= 1


def test_the_old_range_claim_is_caught():
    """The range check this test replaced, 'u <= 1/2 given u~ <= u~e N / 2', is its hypothesis over u~e N."""
    from litproof import le

    u, ut, ue, n = (LIBRARY[k].symbol for k in ("def-u", "def-u-metric", "var-ue", "var-N"))
    old = replace(
        LIBRARY["range-u-upper"], statement=le(u, Rational(1, 2)), hypotheses=(le(ut, ue * n / 2),), keep=(ut,)
    )
    assert "rearranged" in by_construction(LIBRARY, old)
