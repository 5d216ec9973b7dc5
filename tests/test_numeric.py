"""The numeric evaluator on its own: the checker's second opinion shares no code path with the exact one."""

from __future__ import annotations

import itertools
import random

import numpy as np
import pytest
from sympy import Determinant, Function, Integer, Inverse, LeviCivita, Rational, Sum, symbols

from litproof import Chapter, Cross, Dot, HStack, Library, Skew, components, eq, free_components, matrix, scalar, vector
from litproof.decide.numeric import FLOOR, PRECISE_DIGITS, NumericEvaluator, close, judge_each

x, y = scalar("x_num", "x"), scalar("y_num", "y")
a, b = vector("a_num", r"\mathbf{a}"), vector("b_num", r"\mathbf{b}")
A = matrix("A_num", r"\mathbf{A}")


def at(library: Library | None = None, **values: float) -> NumericEvaluator:
    point = {x: values.get("x", 2.0), y: values.get("y", -3.0)}
    for leaf, entries in ((a, (1.0, 2.0, 3.0)), (b, (-1.0, 0.5, 4.0))):
        point.update(dict(zip(free_components(leaf), entries, strict=True)))
    point.update(dict(zip(free_components(A), (2.0, 1.0, 0.0, 0.0, 3.0, 1.0, 1.0, 0.0, 1.0), strict=True)))
    return NumericEvaluator(library or Library([]), point)


def test_vector_operations_match_numpy():
    ev = at()
    va, vb = np.array([1.0, 2.0, 3.0]), np.array([-1.0, 0.5, 4.0])
    assert np.allclose(ev.value(Cross(a, b)).ravel(), np.cross(va, vb))
    assert ev.value(Dot(a, b)) == pytest.approx(va @ vb)
    assert np.allclose(ev.value(Skew(a) * b).ravel(), np.cross(va, vb))
    assert ev.value(HStack(a, b)).shape == (3, 2)


def test_inverse_and_determinant_come_from_numpy_linalg():
    ev = at()
    m = np.array([[2.0, 1.0, 0.0], [0.0, 3.0, 1.0], [1.0, 0.0, 1.0]])
    assert ev.value(Determinant(A)) == pytest.approx(np.linalg.det(m))
    assert np.allclose(ev.value(Inverse(A) * A), np.eye(3))


def test_a_definition_is_computed_from_its_own_expression():
    ch = Chapter("num")
    z = ch.define("def-z", scalar("z_num", "z"), x**2 + y, name="z_def")
    w = ch.define("def-w", scalar("w_num", "w"), z * 2, name="w_def")
    lib = Library([ch])
    assert at(lib).value(w) == pytest.approx(2 * (2.0**2 - 3.0))
    assert lib.evaluate(w, at={x: 1.0, y: 1.0}) == pytest.approx(4.0)


def test_an_index_sum_is_evaluated_over_arrays():
    i, j, k = symbols("i j k", integer=True)
    ev = at()
    P, Q = components(a), components(b)
    triple = Sum(LeviCivita(i, j, k) * P[i] * Q[j] * P[k], (i, 1, 3), (j, 1, 3), (k, 1, 3))
    assert ev.value(triple) == pytest.approx(0.0)  # (a, b, a) = 0
    cross_1 = Sum(LeviCivita(1, j, k) * P[j] * Q[k], (j, 1, 3), (k, 1, 3))
    assert ev.value(cross_1) == pytest.approx(np.cross([1.0, 2.0, 3.0], [-1.0, 0.5, 4.0])[0])
    count = Sum(LeviCivita(i, j, k) ** 2, (i, 1, 3), (j, 1, 3), (k, 1, 3))
    assert ev.value(count) == pytest.approx(6.0)  # 3! nonzero components
    assert np.asarray(ev.over(LeviCivita(i, j, k), [(i, 1, 3), (j, 1, 3), (k, 1, 3)])).sum() == pytest.approx(0.0)


def test_levi_civita_is_computed_by_counting_inversions_not_by_sympy():
    ev = at()
    for perm in itertools.product(range(1, 5), repeat=4):
        got = ev.value(LeviCivita(*(Integer(v) for v in perm), evaluate=False))
        assert got == float(LeviCivita(*perm)), perm


def test_the_precise_evaluation_carries_sixty_digits():
    ev = NumericEvaluator(Library([]), {x: Rational(1, 3), y: Rational(10) ** 20}, precise=True)
    value = ev.value((x + y) - y)
    assert abs(float(value) - 1 / 3) < 1e-15  # float64 would lose x entirely next to 1e20
    assert PRECISE_DIGITS >= 50


def test_judge_each_decides_relations_relatively_and_says_when_it_cannot_tell():
    assert judge_each("=", 1.0, 1.0 + 1e-12).item() == 1
    assert judge_each("=", 1e-12, 2e-12).item() != 1  # relative: tiny values that differ are not equal
    assert judge_each("=", 1.0, 1.0 + 1e-8).item() == -1  # could be rounding: the caller asks the precise engine
    assert judge_each("=", 1.0, 2.0).item() == 0
    assert judge_each("!=", 1.0, 2.0).item() == 1
    assert judge_each("<", 1.0, 2.0).item() == 1
    assert judge_each("<", 2.0, 1.0).item() == 0
    assert judge_each("<", 1.0, 1.0).item() != 1  # a strict < never accepts equal values (the drift issue 9 names)
    assert judge_each("<=", 1.0, 1.0).item() == -1  # at the boundary float64 cannot tell ...
    assert judge_each("<=", 1.0, 1.0, precise=True).item() == 1  # ... the precise evaluation can
    assert judge_each("<", 1.0, 1.0, precise=True).item() == 0
    assert judge_each(">", 1.0, 1.0).item() != 1
    assert judge_each("=", 0.0, FLOOR / 10, precise=True).item() == 1
    assert judge_each("=", 0.0, FLOOR * 10, precise=True).item() == 0
    assert list(judge_each("=", np.array([1.0, 2.0]), np.array([1.0, 3.0]))) == [1, 0]


def test_close_compares_shapes_and_tuples():
    assert close((1, 2), (1, 2)) and not close((1, 2), (1, 3)) and not close(np.ones(2), np.ones(3))


def test_a_function_without_a_rule_is_an_error_not_a_guess():
    mystery = Function("mystery")
    with pytest.raises(TypeError, match="no rule for mystery"):
        at().value(mystery(x))


def test_an_unknown_leaf_is_drawn_once_and_then_kept():
    t = scalar("t_num_free", "t")
    ev = NumericEvaluator(Library([]), {}, rng=random.Random(1))
    first = ev.value(t)
    assert ev.value(t + 0) == first and ev.point[t] == first


def test_checker_and_evaluator_agree_on_a_claim():
    ch = Chapter("agree")
    ch.claim("bac-cab", eq(Cross(a, Cross(b, a)), Dot(a, a) * b - Dot(a, b) * a), name="bac_cab")
    lib = Library([ch])
    ev = at(lib)
    claim = lib["bac-cab"]
    assert np.allclose(ev.value(claim.statement.lhs), ev.value(claim.statement.rhs))


def test_each_operation_carries_its_own_numeric_rule():
    from litproof.algebra import operations

    ours = [cls for cls in operations() if cls.__module__.startswith("litproof")]
    assert len(ours) > 10
    missing = [cls.__name__ for cls in ours if not any("_numeric" in vars(k) for k in cls.__mro__)]
    assert not missing, f"operations without a NumPy rule (_numeric): {missing}"


def test_the_rule_is_found_along_the_mro_so_a_matrix_sum_is_not_an_add():
    from sympy import Add, MatAdd

    from litproof.decide.numeric import _rule

    assert issubclass(MatAdd, Add)
    assert _rule(MatAdd) is not _rule(Add)
    m = at().value(A + A)
    assert isinstance(m, np.ndarray) and m.shape == (3, 3)


def test_a_new_operation_needs_only_its_own_rule():
    import gc

    from sympy import Expr, sympify

    from litproof.algebra import Operation, operations

    class Twice(Operation, Expr):
        def __new__(cls, arg):
            return Expr.__new__(cls, sympify(arg))

        def _numeric(self, ev):
            return 2 * ev.value(self.args[0])

    class Unruled(Operation, Expr):
        def __new__(cls, arg):
            return Expr.__new__(cls, sympify(arg))

    assert Twice in operations() and Unruled in operations()  # found, not registered
    assert at().value(Twice(x) + 1) == pytest.approx(5.0)
    with pytest.raises(TypeError, match="no rule for Unruled"):
        at().value(Unruled(x))
    del Twice, Unruled
    gc.collect()
