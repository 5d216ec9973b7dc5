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
