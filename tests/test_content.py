"""The content's checks bite: every definition and claim, made false, is caught.

These are the mutation tests: flip one sign in a definition and some claim
that depends on it must stop being PROVED; flip one sign in a claim and that
claim must stop being PROVED. They also check that the report covers the
paper's numbered equations.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from sympy import Add, ImmutableMatrix, Integer, MatAdd

from litproof import Library, Verdict
from litproof.algebra import Dims, Shape
from litproof.items import Claim, Definition, Relation
from litproof.verify import Verifier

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


@pytest.mark.parametrize("id", DEFINITIONS)
def test_a_sign_flip_in_a_definition_is_caught(id, tmp_path):
    changed = LIBRARY.with_definition(id, flip(LIBRARY[id].expr))
    dependents = [d for d in changed.dependents(id) if not changed[d].as_printed and changed[d].kind in {"claim", "derivation"}]
    assert dependents, f"{id}: no claim depends on it, so nothing checks it"
    results = Verifier(changed, cache_dir=tmp_path).run(ids=dependents)
    caught = [d for d in dependents if results[d].verdict is not Verdict.PROVED]
    assert caught, f"{id}: flipping a sign broke none of {dependents}"


@pytest.mark.parametrize("id", CLAIMS)
def test_a_sign_flip_in_a_claim_is_caught(id, tmp_path):
    changed = LIBRARY.with_item(mutate_claim(LIBRARY[id]))
    result = Verifier(changed, cache_dir=tmp_path).run(ids=[id])[id]
    assert result.verdict is not Verdict.PROVED, f"{id}: the mutated claim {changed[id].statement} is still PROVED"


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
