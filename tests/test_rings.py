"""The ring zero test: a zero is a proof, anything else decides nothing, and what the ring cannot take is refused."""

from __future__ import annotations

import pytest
from sympy import Float, I, MatrixSymbol, cos, nan, oo, sin, sqrt, symbols, zoo

from litproof import Chapter, Library, Verdict, check_claim, eq
from litproof.decide.rings import is_zero, polynomial

x, y = symbols("x y", real=True)
p = symbols("p", positive=True)


def verdict(statement):
    ch = Chapter("t")
    claim = ch.claim("c", statement, name="c")
    return check_claim(Library([ch]), claim).verdict


def test_an_identity_is_zero_and_a_false_one_is_not():
    assert is_zero((x + y) ** 2 - x**2 - 2 * x * y - y**2) is True
    assert is_zero((x + y) ** 2 - x**2 - y**2) is False
    assert is_zero(x - x + 3) is False  # SymPy has already made it 3


@pytest.mark.parametrize(
    "e",
    [Float(0.5) * x, 1 / x, x ** Float(2), oo * x, zoo * x + 1, nan, MatrixSymbol("A", 2, 2)],
    ids=["float", "reciprocal", "float power", "oo", "zoo", "nan", "matrix"],
)
def test_what_the_ring_cannot_take_exactly_is_refused(e):
    assert polynomial(e) is None
    assert is_zero(e) is None


def test_functions_and_roots_are_generators_so_relations_between_them_are_not_seen():
    """``sin^2 + cos^2 - 1`` and ``sqrt(p)^2 - p`` are nonzero polynomials in their generators: False, not a proof."""
    assert is_zero(sin(x) ** 2 + cos(x) ** 2 - 1) is False
    assert is_zero(sqrt(p) * (sqrt(p) + 1) - p - sqrt(p)) is False
    assert is_zero((1 + I) * (1 - I) - 2) is False
    assert is_zero(cos(x) * (x + 1) - x * cos(x) - cos(x)) is True


def test_the_checker_still_decides_what_the_ring_cannot():
    """Where the ring sees no zero, SymPy's expand decides as before: true claims PROVED, false ones REFUTED."""
    assert verdict(eq(sqrt(p) * (sqrt(p) + 1), p + sqrt(p))) is Verdict.PROVED
    assert verdict(eq(cos(x) * (x + 1), x * cos(x))) is Verdict.REFUTED
    assert verdict(eq((x + y) ** 3, x**3 + y**3)) is Verdict.REFUTED


def test_a_fraction_is_zero_where_defined_only_with_its_divisors_named():
    """Over one denominator without cancelling: the bases divided by are returned, for the caller to cover."""
    from litproof.decide.rings import zero_where_defined

    assert set(zero_where_defined(x / (x * y + y) - 1 / (y * (1 + 1 / x)))) == {x, 1 + 1 / x, x * y + y, y}
    assert zero_where_defined(1 / x - 1 / y) is None
    assert zero_where_defined(x / (x - y) + y / (y - x) - 1) is not None
    assert zero_where_defined(x / (x - y) + y / (y - x)) is None


def test_an_equality_that_divides_still_needs_its_denominators_covered():
    """The ring proves ``x/x``-free identities, but a divisor no hypothesis covers keeps the verdict UNKNOWN."""
    assert verdict(eq(x / (x - y) + y / (y - x), 1)) is Verdict.UNKNOWN


# -- found by a hostile review: each of these was a wrong verdict -------------------------------------------


def test_non_commuting_symbols_are_never_proved_to_commute():
    from sympy import Function, IndexedBase, Symbol

    from litproof import ne

    a, b = symbols("A B", commutative=False)
    f = Function("F", commutative=False)
    m = IndexedBase("M", commutative=False)
    assert is_zero(a * b - b * a) is None
    assert is_zero(f(x) * f(y) - f(y) * f(x)) is None
    assert is_zero(m[1] * m[2] - m[2] * m[1]) is None
    assert verdict(eq(a * b, b * a)) is not Verdict.PROVED
    ch = Chapter("t")
    c = ch.claim("c", eq(a * b / x, b * a / x), name="c", hypotheses=[ne(x)])
    assert check_claim(Library([ch]), c).verdict is not Verdict.PROVED
    assert Symbol("s", commutative=False).is_commutative is False


def test_a_hypothesis_that_only_cancels_to_its_value_does_not_make_a_false_counterexample():
    """``(f+1)^2 - f^2 - 2f - x`` is ``1 - x``; at ``x = 1`` it is 0 once cancelled, so the point is not admissible."""
    from sympy import Function, KroneckerDelta

    from litproof import ne

    f = Function("f")
    d = (f(x) + 1) ** 2 - f(x) ** 2 - 2 * f(x) - x
    ch = Chapter("t")
    c = ch.claim("c", eq(KroneckerDelta(x, 1), 0), name="c", hypotheses=[ne(d)])
    assert check_claim(Library([ch]), c).verdict is not Verdict.REFUTED


def test_an_integer_symbol_is_sampled_at_integers_only():
    from sympy import Symbol, floor

    k = Symbol("k", integer=True)
    assert verdict(eq(floor(k / 2) + floor((k + 1) / 2), k)) is not Verdict.REFUTED
    assert verdict(eq(floor(k / 2) + floor((k + 1) / 2), k + 1)) is Verdict.REFUTED


def test_a_hypothesis_false_everywhere_gives_no_counterexample():
    """``sin^2 + cos^2 != 1`` holds at no point, though its exact value at 1 is not literally 1."""
    from litproof import ne

    ch = Chapter("t")
    c = ch.claim("c", eq(x, x + 1), name="c", hypotheses=[ne(sin(x) ** 2 + cos(x) ** 2, 1)])
    assert check_claim(Library([ch]), c).verdict is Verdict.ERROR
    c2 = ch.claim("c2", eq(x, x + 1), name="c2", hypotheses=[ne((y + 1) ** 2 - y**2 - 2 * y - 1)])
    result = check_claim(Library([ch]), c2)
    assert result.verdict is Verdict.ERROR and "false everywhere" in result.message
