"""Compiled exact values are the values ``xreplace`` gives, at defined and undefined points alike."""

from __future__ import annotations

import itertools

import pytest
from sympy import Abs, ImmutableMatrix, Indexed, IndexedBase, Rational, cos, pi, sqrt, symbols

from litproof.decide.sampling import value_at
from litproof.decide.substitute import compiled

x, y, z = symbols("x y z", real=True)

EXPRESSIONS = [
    (x + y) ** 3 - x * y * z,
    1 / (x - y) + 1 / (y - z) + x**2 / (z - x),
    1 / (1 + 1 / x),  # 0 where x = 0 for xreplace (1/zoo): the compiled value must agree
    (x**2 - x) / (x - 1),  # nan at x = 1
    x ** Rational(1, 2) * y + sqrt(z**2 + 1),
    cos(pi * x) * Abs(y - z) - y ** (-2),
    (x / y) ** -3 + 0 * z,
]
POINTS = [
    dict(zip((x, y, z), v, strict=True))
    for v in itertools.product([Rational(-1), Rational(0), Rational(1, 2), Rational(1)], repeat=3)
]


@pytest.mark.parametrize("e", EXPRESSIONS, ids=str)
def test_compiled_values_equal_xreplace_values_everywhere(e):
    f = compiled(e, (x, y, z))
    assert f is not None
    for point in POINTS:
        assert f(list(point.values())) == e.xreplace(point), point


def test_matrices_are_compiled_entry_by_entry():
    m = ImmutableMatrix([[x, 1 / y], [x * y, z - x]])
    for point in POINTS:
        assert value_at(m, point) == m.xreplace(point).applyfunc(lambda v: v), point


def test_what_is_not_compiled_falls_back_to_substitution():
    a = IndexedBase("a")
    assert compiled(Indexed(a, 1) + x, (x,)) is None  # an entry the point does not name
    assert compiled(x + y, (x,)) is None  # a symbol the point does not give
    assert value_at(x + y, {x: Rational(1)}) == 1 + y
