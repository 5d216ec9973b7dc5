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


# -- printing by precedence ------------------------------------------------------------

G = matrix("pG", r"\mathbf{G}", component="G")
s_, t_ = vector("ps", r"\mathbf{s}"), vector("pt", r"\mathbf{t}")


def test_a_prefix_operator_followed_by_more_factors_takes_parentheses():
    from litproof.algebra import Adj

    assert paper_latex(MatMul(Determinant(Q), Inverse(Transpose(Q)))) == r"\det\left(\mathbf{Q}\right) \mathbf{Q}^{-T}"
    assert (
        paper_latex(Adj(MatMul(Skew(a), G)))
        == r"\operatorname{adj}\left(\left[\mathbf{a}\right]_\times \mathbf{G}\right)"
    )
    assert paper_latex(MatMul(Adj(G), a)) == r"\operatorname{adj}\left(\mathbf{G}\right) \mathbf{a}"
    assert paper_latex(Determinant(Q)) == r"\det \mathbf{Q}"  # alone, no parentheses


def test_products_parenthesize_looser_operands_and_nothing_else():
    assert paper_latex(Cross(a, Cross(a, b))) == r"\mathbf{a} \times \left(\mathbf{a} \times \bar{\mathbf{b}}\right)"
    assert paper_latex(Cross(a, MatMul(Q, b))) == r"\mathbf{a} \times \mathbf{Q} \bar{\mathbf{b}}"
    assert paper_latex(-Dot(a, b) * a) == r"- \left(\mathbf{a} \cdot \bar{\mathbf{b}}\right) \mathbf{a}"


def test_no_plus_minus_and_a_sum_does_not_open_with_a_minus():
    k = scalar("pk", "k")
    assert paper_latex(k * (s_ - t_)) == r"k \left(\mathbf{s} - \mathbf{t}\right)"
    text = paper_latex(Dot(a, b) * a - Dot(b, b) * b)
    assert "+ -" not in text and "+ - " not in text and " - " in text
    assert not paper_latex(-Dot(a, b) * a + Dot(b, b) * b).startswith("-")


def test_a_zero_vector_is_bold_and_the_scalar_zero_is_not():
    from sympy import ZeroMatrix

    assert paper_latex(ZeroMatrix(3, 1)) == r"\mathbf{0}"
    assert paper_latex(ZeroMatrix(1, 1)) == "0"


def test_a_column_of_entries_prints_compactly():
    from sympy import ImmutableMatrix

    e = ImmutableMatrix.eye(3)
    pick = lambda r, c: MatMul(Transpose(e[:, r]), G, e[:, c])  # noqa: E731
    assert paper_latex(pick(0, 2)) == "G_{13}"
    assert paper_latex(VStack(*(pick(r, c) for c in range(3) for r in range(3)))) == r"\operatorname{vec} \mathbf{G}"
    by_rows = paper_latex(VStack(*(pick(r, c) for r in range(3) for c in range(3))))
    assert by_rows.startswith(r"\left(G_{11}, G_{12}") and by_rows.endswith("^{T}")


def test_jacobian_rank_is_compact():
    from sympy import ImmutableMatrix

    from litproof.algebra import JacobianRank, free_components

    e = ImmutableMatrix.eye(3)
    flat = VStack(*(MatMul(Transpose(e[:, r]), G, e[:, c]) for c in range(3) for r in range(3)))
    theta = scalar("ptheta", r"\theta")
    params = list(free_components(G))
    tex = paper_latex(JacobianRank(flat, params, [1] * 9, theta))
    derivative = r"\frac{\partial\, \operatorname{vec} \mathbf{G}}{\partial \theta}"
    assert tex == r"\operatorname{rank} \left." + derivative + r"\right|_{\theta_0}"


def test_notation_belongs_to_the_leaf_not_to_its_name():
    # a vector y of a chapter must not make a plain scalar y of a test print bold, or the other way round
    from sympy import Symbol

    from litproof import scalar, vector
    from litproof.printing import paper_latex

    bold = vector("y_leaf", r"\mathbf{y}")
    plain = Symbol("y_leaf")
    assert paper_latex(bold) == r"\mathbf{y}"
    assert paper_latex(plain) == "y_{leaf}"
    assert paper_latex(scalar("y_leaf", r"\upsilon")) == r"\upsilon"  # a real scalar: a leaf of its own
    assert paper_latex(plain, symbol_names={plain: "Y"}) == "Y"  # LatexPrinter's own setting names it


def test_one_leaf_declared_twice_in_a_library_is_an_error():
    import pytest

    from litproof import Chapter, Library, eq, scalar
    from litproof.model import LibraryError

    z, zeta = scalar("z_twice", "z"), scalar("z_twice", r"\zeta")
    assert z != zeta  # the notation is part of the leaf: two symbols
    ch = Chapter("twice")
    ch.variable("var-z", z, name="z_as_z")
    ch.claim("zz", eq(zeta, zeta), name="zeta_is_zeta")
    with pytest.raises(LibraryError, match=r"declares z_twice as \\zeta, but var-z .* declares it as z"):
        Library([ch])


def _book(tex: str, component: str):
    """Return a library of one chapter whose leaves are named as in every other book, but print as ``tex``."""
    from litproof import Chapter, Dot, Library, eq, ne, scalar, vector

    x, v = scalar("x_shared", tex), vector("v_shared", rf"\mathbf{{{tex}}}", component=component)
    ch = Chapter(f"book-{component}")
    ch.variable("var-x", x, name="x_shared")
    ch.variable("var-v", v, name="v_shared")
    ch.claim("sum", eq(x + 1, 1 + x), name="sum_commutes")  # SymPy's cache holds one x + 1 per equal x
    ch.claim("false", eq(Dot(v, v) * x, x), name="square_is_one", hypotheses=[ne(x)], as_printed=True)
    return Library([ch])


def test_two_libraries_with_a_same_named_leaf_print_apart():
    from litproof import check_claim, free_components

    first, second = _book(r"\xi", "u"), _book(r"\chi", "w")
    x1, x2 = first.symbol_named("x_shared"), second.symbol_named("x_shared")
    assert x1 != x2 and str(x1) == str(x2)
    # the second library's x + 1 is its own, not the first's from SymPy's cache
    assert paper_latex(first["sum"].statement.lhs) == r"1 + \xi"
    assert paper_latex(second["sum"].statement.lhs) == r"1 + \chi"
    v1, v2 = first.symbol_named("v_shared"), second.symbol_named("v_shared")
    assert paper_latex(free_components(v1)[0]) == "u_{1}" and paper_latex(free_components(v2)[0]) == "w_{1}"
    # a check of the first library does not change how the second prints, nor the other way round
    from litproof.render import _group_entries  # the page prints a counterexample: the result holds values by name

    libs = (first, second, first)
    refuted = [check_claim(lib, lib["false"]) for lib in libs]
    assert refuted[0].counterexample == refuted[1].counterexample  # the same names and values
    tex = [
        " ".join(k for k, _ in _group_entries(lib, r.counterexample or {}))
        for lib, r in zip(libs, refuted, strict=True)
    ]
    assert r"\xi" in tex[0] and r"\chi" not in tex[0] and tex[2] == tex[0]  # the vector whole, in its own notation
    assert r"\chi" in tex[1] and r"\xi" not in tex[1]
    assert paper_latex(second["sum"].statement.lhs) == r"1 + \chi"
    assert first.fingerprint(first["sum"]) != second.fingerprint(second["sum"])  # the notation is in the key


def test_named_leaves_sort_as_sympy_leaves():
    # SymPy orders the terms of a sum or product by class name (Symbol before Pow, before any unknown class):
    # a leaf that carries its notation must sort as SymPy's own, or formulas would print reordered
    from sympy import Add, Mul

    from litproof.algebra import without_notation

    s, y = scalar("s_order", "s"), Symbol("y_order")
    for f in (Mul, Add):
        ours = [without_notation(t) if t == s else t for t in f(Determinant(Q), s, y**2, 2).args]
        assert ours == list(f(Determinant(Q), without_notation(s), y**2, 2).args)
        assert ours.index(without_notation(s)) < ours.index(y**2) < ours.index(Determinant(Q))


def test_named_leaves_survive_sympy_rebuilds():
    # SymPy rebuilds objects from their arguments (doit, xreplace, pickling): the notation must come along
    import copy
    import pickle

    from sympy import ImmutableMatrix, Matrix

    from litproof import components
    from litproof.algebra import latex_of, target_of

    s, m = scalar("s_rebuilt", r"\sigma"), matrix("M_rebuilt", r"\mathbf{M}", component="m")
    for leaf in (s, m, components(m)):
        for again in (pickle.loads(pickle.dumps(leaf)), copy.deepcopy(leaf), leaf.doit()):
            assert again == leaf and latex_of(again) == latex_of(leaf)
    assert m.func(*m.args) == m and paper_latex(MatMul(m, m).doit()) == r"\mathbf{M}^{2}"
    assert target_of(components(m)) == m and target_of(Symbol("plain")) is None
    assert target_of(components(Matrix([[1], [2]]))) == ImmutableMatrix([[1], [2]])  # held immutable: it is hashed


# -- issue 19, hole 40: every operation prints its operands where they stand ------------------------------


def _operation_cases():
    from sympy import symbols

    from litproof.algebra import (
        Adj,
        IndexMatrix,
        Inversions,
        InversionsBy,
        JacobianRank,
        PermutationSum,
        Rank,
        Triple,
    )

    p, n, u = vector("op", r"\mathbf{p}"), vector("on", r"\mathbf{n}"), vector("ou", r"\bar{\mathbf{u}}")
    M = matrix("oM", r"\mathbf{M}")
    x, y = scalar("ox", "x"), scalar("oy", "y")
    i, j, k = symbols("i j k", integer=True)
    theta = Symbol(r"\theta")
    # operation: (expression, its TeX written by hand: each operand in its own place, none alike)
    return {
        Cross: (Cross(p, n), r"\mathbf{p} \times \mathbf{n}"),
        Dot: (Dot(p, n), r"\mathbf{p} \cdot \mathbf{n}"),
        Skew: (Skew(p), r"\left[\mathbf{p}\right]_\times"),
        HStack: (HStack(M, p), r"\left(\mathbf{M} \mid \mathbf{p}\right)"),
        VStack: (VStack(p, 1), r"\begin{pmatrix} \mathbf{p} \\ 1 \end{pmatrix}"),
        Shape: (Shape(M), r"\mathbf{M}"),
        Dims: (Dims(3, 4), r"\mathbb{R}^{3 \times 4}"),
        Triple: (Triple(p, n, u), r"\left(\mathbf{p}, \mathbf{n}, \bar{\mathbf{u}}\right)"),
        Adj: (Adj(M), r"\operatorname{adj} \mathbf{M}"),
        Rank: (Rank(M), r"\operatorname{rank} \mathbf{M}"),
        JacobianRank: (
            JacobianRank(VStack(x * y, y), (x, y), (1, 2), theta),
            r"\operatorname{rank} \left.\frac{\partial\, \begin{pmatrix} x y \\ y \end{pmatrix}}"
            r"{\partial \theta}\right|_{\theta_0}",
        ),
        Inversions: (Inversions(i, j, k), "N(i, j, k)"),
        InversionsBy: (InversionsBy(i, j, k), "N_{i}(j, k)"),
        PermutationSum: (PermutationSum(i - j, (i, j)), r"\sum_{(i j)} \left(i - j\right)"),
        IndexMatrix: (IndexMatrix(LeviCivita(i, j, k) * j, i, k), r"\left(j e_{ijk}\right)_{ik}"),
    }


def test_soundness_every_operation_prints_its_operands_in_their_places():
    import inspect

    from litproof.algebra import operations

    cases = _operation_cases()
    concrete = [c for c in operations() if c.__module__ == "litproof.algebra" and not c.__name__.startswith("_")]
    untested = [c.__name__ for c in concrete if c not in cases]
    assert not untested, f"operations of litproof.algebra with no printing case here: {untested}"
    wrong = []
    for op, (expr, tex) in cases.items():
        got = paper_latex(expr)
        if got != tex:
            line = inspect.getsourcelines(op._latex)[1] if "_latex" in vars(op) else inspect.getsourcelines(op)[1]
            wrong.append(
                f"src/litproof/algebra.py:{line} ({op.__name__}._latex): prints {got!r}, the paper writes {tex!r}"
            )
    assert not wrong, "\n".join(wrong)
