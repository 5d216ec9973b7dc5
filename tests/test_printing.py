"""The paper's notation, printed from SymPy objects."""

from __future__ import annotations

from sympy import Determinant, Inverse, LeviCivita, MatMul, Symbol, Transpose

from litproof import Cross, Dot, HStack, Skew, VStack, matrix, paper_latex, scalar, vector
from litproof.algebra import Dims, Shape
from litproof.printing import relation_latex

a, b = vector("pa", r"\mathbf{a}"), vector("pb", r"\bar{\mathbf{b}}")
Q = matrix("pQ", r"\mathbf{Q}")


def test_vectors_print_bold_and_homogeneous_ones_with_a_bar():
    assert paper_latex(a) == r"\mathbf{a}"
    assert paper_latex(b) == r"\bar{\mathbf{b}}"


def test_products_and_cross_matrix():
    assert paper_latex(Cross(a, b)) == r"\mathbf{a} \times \bar{\mathbf{b}}"
    assert paper_latex(Dot(a, Cross(a, b))) == r"\mathbf{a} \cdot \left(\mathbf{a} \times \bar{\mathbf{b}}\right)"
    assert paper_latex(Skew(a)) == r"\left[\mathbf{a}\right]_\times"


def test_det_transpose_inverse_without_needless_parentheses():
    assert paper_latex(Determinant(Q)) == r"\det \mathbf{Q}"
    assert paper_latex(Transpose(Q)) == r"\mathbf{Q}^{T}"
    assert paper_latex(Inverse(Q)) == r"\mathbf{Q}^{-1}"
    assert paper_latex(Transpose(MatMul(Q, Q))) == r"\left(\mathbf{Q} \mathbf{Q}\right)^{T}"


def test_blocks_and_sizes():
    assert paper_latex(HStack(Q, a)) == r"\left(\mathbf{Q} \mid \mathbf{a}\right)"
    assert paper_latex(VStack(a, 1)) == r"\begin{pmatrix} \mathbf{a} \\ 1 \end{pmatrix}"
    assert relation_latex(Shape(Q), "=", Dims(3, 3)) == r"\mathbf{Q} \in \mathbb{R}^{3 \times 3}"


def test_levi_civita_and_scalars():
    i, j, k = Symbol("i"), Symbol("j"), Symbol("k")
    assert paper_latex(LeviCivita(i, j, k)) == "e_{ijk}"
    assert paper_latex(scalar("pg", "g_f")) == "g_f"


def test_term_order_is_kept():
    from sympy import Add, Mul

    u, n = scalar("pu", "u_1"), scalar("pn", "n_2")
    assert paper_latex(Add(Mul(u, n, evaluate=False), -n, evaluate=False)) == "u_1 n_2 - n_2"
