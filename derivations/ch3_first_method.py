"""The first method: Cramer's rule on two of the three equations (the section "First method").

Solve the first two component equations of (15) for the depths by Cramer's
rule, substitute into the third, clear the denominator and recognise the
result as a sum over the Levi-Civita symbol, a determinant and a triple
product. The chain shows, step by step, where the epipolar constraint comes
from; each step is checked on its own.

Main statements
---------------
* eq-15-components         the system (15), written out by components
* cramer-lambda-2, cramer-lambda-1   Cramer's formulas, where u_1 n_2 - u_2 n_1 != 0
* first-method             denominator_mul_third_equation_eq_triple_product: D (third equation) = (p, n, u)
* first-method-zero        the third equation holds: the chain's start is zero
* first-method-det-as-printed   REFUTED: the printed determinant repeats p_1 in every row
* cross-eq-cramer-denominators  u x n has the three Cramer determinants as components
* cramer-witness-cross, cramer-fails-of-witness   u x n != 0, yet u_1 n_2 - u_2 n_1 = 0
* cramer-remedy-of-witness, cramer-pair-13        equations 1 and 3 instead: -(p, n, u)
* dep-*                  departures from the print, shown in the errata chapter

References
----------
* [seed] section "First method", eqs. (15)-(16)
"""

from __future__ import annotations

from sympy import Determinant, ImmutableMatrix, LeviCivita, Sum, symbols

from litproof import Chapter, Cross, Dot, Step, Triple, components, eq, free_components, ne, scalar
from litproof import plus as a
from litproof import times as m

from .ch2_fundamental import n, p, u

chapter = Chapter("first-method")
c = chapter

l1 = c.variable("var-l1", scalar("lambda_1", r"\lambda_1"), name="first_unknown")
l2 = c.variable("var-l2", scalar("lambda_2", r"\lambda_2"), name="second_unknown")
u1, u2, u3 = free_components(u)
n1, n2, n3 = free_components(n)
p1, p2, p3 = free_components(p)

#: (15): the right side is what the unknowns produce.
SYSTEM = {p: l2 * u + l1 * n}
D = u1 * n2 - u2 * n1
solvable = ne(D)


c.claim(
    "eq-15-components",
    eq(l2 * u + l1 * n, ImmutableMatrix([a(l2 * u1, l1 * n1), a(l2 * u2, l1 * n2), a(l2 * u3, l1 * n3)])),
    name="system_by_components",
    label="(15)",
)

det_pn = Determinant(ImmutableMatrix([[p1, n1], [p2, n2]]))
det_up = Determinant(ImmutableMatrix([[u1, p1], [u2, p2]]))
det_un = Determinant(ImmutableMatrix([[u1, n1], [u2, n2]]))
A = a(m(p1, n2), -m(p2, n1))
B = a(m(u1, p2), -m(u2, p1))
Dp = a(m(u1, n2), -m(u2, n1))

c.derivation(
    "cramer-lambda-2",
    l2,
    [Step(det_pn / det_un, rule="Cramer's rule on the first two equations"), Step(A / Dp, rule="expand the determinants")],
    name="lambda_2_eq_cramer_ratio",
    where=SYSTEM,
    hypotheses=[solvable],
)
c.derivation(
    "cramer-lambda-1",
    l1,
    [Step(det_up / det_un, rule="Cramer's rule on the first two equations"), Step(B / Dp, rule="expand the determinants")],
    name="lambda_1_eq_cramer_ratio",
    where=SYSTEM,
    hypotheses=[solvable],
)

third = a(m(A / Dp, u3), m(B / Dp, n3), -p3)
i, j, k = symbols("i j k", integer=True)
P, N, U = components(p), components(n), components(u)
levi_civita_sum = Sum(m(LeviCivita(i, j, k), P[i], N[j], U[k]), (i, 1, 3), (j, 1, 3), (k, 1, 3))
pnu = ImmutableMatrix([[p1, n1, u1], [p2, n2, u2], [p3, n3, u3]])

c.derivation(
    "first-method",
    third,
    [
        Step(a(m(A, u3), m(B, n3), -m(p3, Dp)), factor=Dp, rule="multiply by the common denominator"),
        Step(
            a(m(p1, n2, u3), -m(p2, n1, u3), m(p2, n3, u1), -m(p1, n3, u2), -m(p3, n2, u1), m(p3, n1, u2)),
            rule="expand the products",
        ),
        Step(
            a(m(p1, n2, u3), m(p2, n3, u1), m(p3, n1, u2), -m(p1, n3, u2), -m(p2, n1, u3), -m(p3, n2, u1)),
            rule="collect the three positive and the three negative terms",
        ),
        Step(levi_civita_sum, rule="the six terms are the nonzero terms of the sum"),
        Step(Determinant(pnu), rule="the full expansion of a 3 × 3 determinant"),
        Step(Dot(p, Cross(n, u)), rule="a determinant of columns is their triple product"),
        Step(Triple(p, n, u), rule="notation for the triple product"),
    ],
    name="denominator_mul_third_equation_eq_triple_product",
    hypotheses=[solvable],
)
c.claim("first-method-zero", eq(third, 0), name="third_equation_holds_of_solvable", where=SYSTEM, hypotheses=[solvable])
c.claim(
    "first-method-det-as-printed",
    eq(levi_civita_sum, Determinant(ImmutableMatrix([[p1, n1, u1], [p1, n2, u2], [p1, n3, u3]]))),
    name="levi_civita_sum_eq_det_with_repeated_p1",
    as_printed=True,
    corrects="first-method",
    doc="The determinant of the first method, with p_1 in every row",
)

# -- when Cramer's rule on the first two equations is not available -------------------

#: u x n != 0, yet the first two equations cannot be solved: u_1 n_2 - u_2 n_1 = 0
WITNESS = {u: ImmutableMatrix([1, 0, 0]), n: ImmutableMatrix([1, 0, 1])}
D13 = u1 * n3 - u3 * n1
c.claim(
    "cross-eq-cramer-denominators",
    eq(Cross(u, n), ImmutableMatrix([u2 * n3 - u3 * n2, -D13, D])),
    name="cross_components_eq_cramer_denominators",
)
c.claim("cramer-witness-cross", eq(Cross(u, n), ImmutableMatrix([0, -1, 0])), name="cross_ne_zero_of_witness", where=WITNESS)
c.claim("cramer-fails-of-witness", eq(D, 0), name="cramer_denominator_eq_zero_of_witness", where=WITNESS)
c.claim("cramer-remedy-of-witness", ne(D13), name="cramer_denominator_13_ne_zero_of_witness", where=WITNESS)
lam2_13 = a(m(p1, n3), -m(p3, n1)) / D13
lam1_13 = a(m(u1, p3), -m(u3, p1)) / D13
c.claim(
    "cramer-pair-13",
    eq(m(D13, a(m(lam2_13, u2), m(lam1_13, n2), -p2)), -Triple(p, n, u)),
    name="denominator_13_mul_second_equation_eq_neg_triple_product",
    hypotheses=[ne(D13)],
)
c.departure(
    "dep-cramer-condition",
    title="The condition Cramer's rule needs",
    printed="Cramer's rule on the first two equations, with no condition stated.",
    used="The condition that the first two equations have a nonzero determinant, or another pair of equations when they do not.",
    why=(
        "The determinant of the first two equations is one component of the cross product of the two columns. "
        "The cross product can be nonzero while that component vanishes (the witness), and then the first method, "
        "as written, divides by zero; another pair of equations, whose determinant is another component, gives "
        "the same triple product up to sign."
    ),
    uses=("cramer-lambda-2", "cramer-lambda-1", "first-method", "cross-eq-cramer-denominators", "cramer-fails-of-witness", "cramer-pair-13"),
)
