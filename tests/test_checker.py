"""The checker decides: PROVED, REFUTED with a real counterexample, or UNKNOWN."""

from __future__ import annotations

import random

import pytest
from sympy import ImmutableMatrix, Rational, Symbol, symbols

from litproof import Chapter, Cross, Dot, Library, Verdict, check_claim, eq, ge, le, ne, scalar, vector
from litproof.decide import sampling

x, y, z = symbols("x y z", real=True)
p = Symbol("p", positive=True)


def decide(statement, **kw):
    ch = Chapter("t")
    claim = ch.claim("c", statement, name="c", **{k: v for k, v in kw.items() if k in {"hypotheses", "where", "keep"}})
    lib = Library([ch])
    return lib, claim, check_claim(lib, claim, **{k: v for k, v in kw.items() if k in {"timeout", "samples"}})


def test_true_identity_is_proved():
    _, _, r = decide(eq((x + y) ** 3, x**3 + 3 * x**2 * y + 3 * x * y**2 + y**3))
    assert r.verdict is Verdict.PROVED
    assert r.points >= 20


def test_false_identity_is_refuted_with_a_counterexample_that_violates_it():
    _, _, r = decide(eq((x + y) ** 2, x**2 + y**2))
    assert r.verdict is Verdict.REFUTED
    point = {Symbol(k, real=True): Rational(v) for k, v in r.counterexample.items()}
    assert ((x + y) ** 2).subs(point) != (x**2 + y**2).subs(point)
    assert Rational(r.lhs_value) == ((x + y) ** 2).subs(point)
    assert Rational(r.rhs_value) == (x**2 + y**2).subs(point)


def test_hard_identity_under_a_tiny_time_limit_is_unknown():
    from sympy import binomial

    a, b = sum(symbols("a0:8", real=True)), sum(symbols("b0:8", real=True))
    binomial_sum = sum(binomial(8, k) * a**k * b ** (8 - k) for k in range(9))
    _, _, r = decide(eq((a + b) ** 8, binomial_sum), timeout=0.05)
    assert r.verdict is Verdict.UNKNOWN
    assert "timed out" in r.message


def test_undeclared_denominator_is_unknown_not_proved():
    _, _, r = decide(eq((x**2 - 1) / (x - 1), x + 1))
    assert r.verdict is Verdict.UNKNOWN
    assert "x - 1" in r.message


def test_declared_denominator_is_proved():
    _, _, r = decide(eq((x**2 - 1) / (x - 1), x + 1), hypotheses=[ne(x - 1)])
    assert r.verdict is Verdict.PROVED


def test_inequality_uses_slack_for_hypotheses():
    _, _, r = decide(le(x / (2 * p), Rational(1, 2)), hypotheses=[le(x, p)])
    assert r.verdict is Verdict.PROVED


def test_false_inequality_is_refuted():
    _, _, r = decide(le(p, 1))
    assert r.verdict is Verdict.REFUTED
    assert Rational(r.counterexample["p"]) > 1


def test_nonzero_claim_needs_every_factor_covered():
    assert decide(ne(x * y), hypotheses=[ne(x), ne(y)])[2].verdict is Verdict.PROVED
    r = decide(ne(x + y), hypotheses=[ne(x), ne(y)])[2]
    assert r.verdict is Verdict.REFUTED
    assert Rational(r.counterexample["x"]) + Rational(r.counterexample["y"]) == 0


def test_where_substitutes_an_equational_hypothesis():
    a, b = vector("wa", "a"), vector("wb", "b")
    q = vector("wq", "q")
    l1, l2 = scalar("l1"), scalar("l2")
    _, _, r = decide(eq(Dot(q, Cross(a, b)), 0), where={q: l1 * a + l2 * b})
    assert r.verdict is Verdict.PROVED
    _, _, r = decide(eq(Dot(q, Cross(a, b)), 0))
    assert r.verdict is Verdict.REFUTED


def test_matrix_claims_are_checked_entry_by_entry():
    m = ImmutableMatrix([[x, 0], [0, y]])
    assert decide(eq(m * m, ImmutableMatrix([[x**2, 0], [0, y**2]])))[2].verdict is Verdict.PROVED
    r = decide(eq(m * m, ImmutableMatrix([[x**2, 0], [0, -(y**2)]])))[2]
    assert r.verdict is Verdict.REFUTED and "entry (2, 2)" in r.residual


def test_engines_that_disagree_are_an_error(monkeypatch):
    class Liar(sampling.NumericEvaluator):
        def value(self, e):
            v = super().value(e)
            return v + 1.0 if e == x * (y + 1) else v

    monkeypatch.setattr(sampling, "NumericEvaluator", Liar)
    _, _, r = decide(eq(x * (y + 1), x * y + x))
    assert r.verdict is Verdict.ERROR
    assert "engines disagree" in r.message


def test_unsatisfiable_hypotheses_give_no_falsifier_points():
    _, _, r = decide(eq(x, x), hypotheses=[ge(x, 1), le(x, 0)])
    assert r.verdict is Verdict.ERROR
    assert "exclude every point" in r.message


def test_sampling_is_reproducible():
    first = decide(eq((x + y) ** 2, x**2 + y**2))[2].counterexample
    second = decide(eq((x + y) ** 2, x**2 + y**2))[2].counterexample
    assert first == second
    random.seed(0)


@pytest.mark.parametrize("op", ["=", "!=", "<=", "<", ">=", ">"])
def test_every_relation_can_fail(op):
    from litproof.model import Relation

    statement = Relation(p, op, p) if op in {"!=", "<", ">"} else Relation(p, op, p + 1 if op == ">=" else p - 1)
    if op == "=":
        statement = Relation(p, op, p + 1)
    assert decide(statement)[2].verdict is Verdict.REFUTED


def test_a_definitions_hypothesis_is_carried_into_every_claim_that_expands_it():
    # w := l / k holds only where k != 0; a claim about w inherits that hypothesis from the definition, through
    # the claim's Scope (decide.citations), at every stage: the divisor check, the exact one and the sampler
    k, l = symbols("k l", real=True)
    ch = Chapter("inherit")
    w = ch.define("def-w", scalar("w"), l / k, name="w_def", hypotheses=[ne(k)])
    claim = ch.claim("k-w", eq(k * w, l), name="k_mul_w_eq_l")
    result = check_claim(Library([ch]), claim)
    assert result.verdict is Verdict.PROVED, result.message
