"""Appendix A: the Levi-Civita symbol, eqs. (a.1)-(a.15).

The appendix introduces the unit antisymmetric symbol ``e_{i_1 ... i_k}`` and
uses it for determinants, cross and triple products, the contraction of two
symbols, and the cross-product matrix ``[a]_x``. The symbol is SymPy's own
``LeviCivita``; this module checks that it has the properties the text gives it,
for every rank the text speaks of, and then checks each formula.

Statements about a general rank ``k`` are registered once per rank: ids end in
``-k<k>`` (or ``-n<n>`` for the size of a determinant). The ranks are those the
issue asks for: 1 to 7 for the counting and cyclic-rule statements, 1 to 6 for
the determinant formulas. Antisymmetry under every swap of a pair is checked up
to rank 5, where it is cheap (ten pairs of 3125 components); the sign rule
``e = (-1)^N``, from which it follows, is checked up to rank 7.

Main statements
---------------
* lc-unit-k*, lc-swap-k*, lc-repeat-k*     the defining properties, rank by rank
* lc-values-2, lc-values-3                  the tables for ranks 2 and 3
* lc-count-k*, lc-fewer, lc-fewer-k1, lc-fewer-as-printed   k! nonzero components of k^k; k! < k^k REFUTED as printed (k = 1)
* cyclic-rule-k*, cyclic-rule-fails-k*       the rule holds at ranks 1 and 3, fails above 3; at rank 2 (not in the paper) a witness
* inv-example, inv-example-by, inv-example-sign, lc-sign-k*   inversions, and e = (-1)^N
* lc-cyclic-shift, a3-swap                   e_ijk = e_kij; a swap of two indices changes the sign (a.3)
* a1-rows-n*, a1-cols-n*, a2-rows-n*, a2-cols-n*   the determinant (a.1)/(a.2), n = 1 ... 6
* a2-3x3-*, cross-components, triple-sum     (a.2) for 3x3, cross and triple products
* a4-*, a5, a5-printed-middle, a6, a7, a8, a7-a8-c, a9-*   the contraction, the constant c = 1
* a10, a10-vector, a10-as-printed            the double cross product; a sign slip in one printed line
* a12-*, a13-*, a14, a15-*                   [a]_x from the symbol, against the printed matrices
* rank-one-adj-zero                          adj (b c^T) = 0: a matrix of rank at most 1 has no nonzero 2 x 2 minor
* a15-rank-two                               the squared 2 x 2 minors of [a]_x sum to (a.a)^2: rank 2 for every a != 0
* dep-*                                      departures from the printed wording (errata chapter)

References
----------
* [seed] Appendix A, eqs. (a.1)-(a.15)
* [LL] L. D. Landau, E. M. Lifshitz, The Classical Theory of Fields, sec. 6
"""

from __future__ import annotations

import itertools

from sympy import (
    Add,
    Determinant,
    ImmutableMatrix,
    Integer,
    KroneckerDelta,
    LeviCivita,
    MatAdd,
    MatMul,
    Mod,
    Mul,
    Pow,
    Sum,
    Symbol,
    Transpose,
    ZeroMatrix,
    factorial,
    symbols,
)

from litproof import (
    Adj,
    Chapter,
    Cross,
    Dot,
    HStack,
    IndexMatrix,
    Inversions,
    InversionsBy,
    PermutationSum,
    Rank,
    Skew,
    Step,
    VStack,
    components,
    eq,
    lt,
    matrix,
    ne,
    scalar,
    times,
    vector,
)

chapter = Chapter("appendix-a")
c = chapter

RANKS = range(1, 8)  # the counting and cyclic-rule statements
SWAP_RANKS = range(2, 6)  # antisymmetry under every pair of positions
SIZES = range(1, 7)  # the determinant formulas


def indices(k: int) -> tuple[Symbol, ...]:
    """The index symbols ``i_1 ... i_k``."""
    return symbols(f"i_1:{k + 1}", integer=True)


def e(*args) -> LeviCivita:
    """The Levi-Civita symbol as written: it stays unevaluated until the checker evaluates it."""
    return LeviCivita(*args, evaluate=False)


def box(ix, k: int):
    return [(x, 1, k) for x in ix]


# -- the definition, rank by rank -------------------------------------------------

for k in RANKS:
    c.claim(f"lc-unit-k{k}", eq(e(*range(1, k + 1)), 1), name=f"levi_civita_{k}_of_identity_eq_one")

for k in SWAP_RANKS:
    ix = indices(k)
    pairs = list(itertools.combinations(range(k), 2))
    swapped = []
    for a, b in pairs:
        t = list(ix)
        t[a], t[b] = t[b], t[a]
        swapped.append(e(*t))
    c.claim(
        f"lc-swap-k{k}",
        eq(ImmutableMatrix(swapped), ImmutableMatrix([-e(*ix)] * len(pairs))),
        name=f"levi_civita_{k}_swap_any_pair_eq_neg",
        ranges=box(ix, k),
    )

for k in range(2, 8):
    ix = indices(k)
    tied = []
    for a, b in itertools.combinations(range(k), 2):
        t = list(ix)
        t[b] = t[a]
        tied.append(e(*t))
    used = sorted({x for x in ix if any(x in t.args for t in tied)}, key=str)
    c.claim(
        f"lc-repeat-k{k}",
        eq(ImmutableMatrix(tied), ImmutableMatrix([0] * len(tied))),
        name=f"levi_civita_{k}_of_repeated_index_eq_zero",
        ranges=box(used, k),
    )

c.claim(
    "lc-values-2",
    eq(ImmutableMatrix(2, 2, [e(1, 1), e(1, 2), e(2, 1), e(2, 2)]), ImmutableMatrix([[0, 1], [-1, 0]])),
    name="levi_civita_2_table",
)
RANK_3_LISTED = [(1, 2, 3), (2, 1, 3), (2, 3, 1), (3, 2, 1), (3, 1, 2), (1, 3, 2)]
c.claim(
    "lc-values-3",
    eq(ImmutableMatrix([e(*t) for t in RANK_3_LISTED]), ImmutableMatrix([1, -1, 1, -1, 1, -1])),
    name="levi_civita_3_nonzero_components",
)

# -- counting the nonzero components -----------------------------------------------

for k in RANKS:
    ix = indices(k)
    c.claim(
        f"lc-count-k{k}",
        eq(Sum(times(e(*ix), e(*ix)), *box(ix, k)), factorial(k)),
        name=f"levi_civita_{k}_nonzero_count_eq_factorial",
    )

rank = Symbol("k", integer=True, positive=True)
c.claim(
    "lc-fewer",
    lt(factorial(rank), rank**rank),
    name="factorial_lt_power_of_rank_ge_2",
    ranges=[(rank, 2, max(RANKS))],
)
c.claim(
    "lc-fewer-as-printed",
    lt(factorial(rank), rank**rank),
    name="factorial_lt_power_as_printed",
    ranges=[(rank, 1, max(RANKS))],
    as_printed=True,
    corrects="lc-fewer",
    doc="Fewer nonzero components than components, at every rank",
)
c.claim("lc-fewer-k1", eq(factorial(1, evaluate=False), Pow(1, 1, evaluate=False)), name="factorial_one_eq_one_pow_one")


# -- the cyclic rule ------------------------------------------------------------


def cyclic_rule(ix) -> Add:
    """The text's rule on permutations: +1 for a cyclic shift of (1 ... k), -1 otherwise.

    A permutation is a cyclic shift when each entry is followed by the next
    value round the circle: ``i_{m+1} = (i_m mod k) + 1``. On a permutation of
    numbers the next values are computed, so the deltas print as numbers.
    """
    k = len(ix)

    def after(x):
        return Integer(x % k + 1) if isinstance(x, int) else Add(Mod(x, k), 1, evaluate=False)

    follows = [KroneckerDelta(ix[m + 1], after(ix[m]), evaluate=False) for m in range(k - 1)]
    if not follows:  # rank 1: the one permutation is a shift of itself
        return Integer(1)
    return Add(times(2, *follows), -1, evaluate=False)


def first_failure(k: int) -> tuple[int, ...] | None:
    """The first permutation, in lexicographic order, where SymPy's symbol and the rule differ."""
    for perm in itertools.permutations(range(1, k + 1)):
        if LeviCivita(*perm) != cyclic_rule(perm).doit():
            return perm
    return None


for k in RANKS:
    ix = indices(k)
    if k <= 3:
        # rank 2: the paper states the rule for rank 3 and warns only above 3; it prints nothing about rank 2. That the
        # rule fails there is our own observation, a witness refuted on purpose, not a statement of the paper
        witness = {"expect": "REFUTED", "doc": "The cyclic rule tried at rank 2, which the paper does not speak of"} if k == 2 else {}
        c.claim(f"cyclic-rule-k{k}", eq(e(*ix), cyclic_rule(ix)), name=f"cyclic_rule_gives_levi_civita_{k}", permutations=ix, **witness)
    bad = first_failure(k) if k > 3 else None
    if bad is not None:  # above rank 3, where the paper warns: here is where the rule fails, found by computing
        c.claim(f"cyclic-rule-fails-k{k}", ne(e(*bad), cyclic_rule(bad)), name=f"cyclic_rule_fails_for_levi_civita_{k}")

# -- index letters --------------------------------------------------------------------
# The summation convention (a repeated index is summed) is notation: the pages keep every sum written out.

i, j, k_ = symbols("i j k", integer=True)

# -- inversions and the sign of a permutation --------------------------------------------

EXAMPLE = (2, 4, 3, 1)
c.claim("inv-example", eq(Inversions(*EXAMPLE, evaluate=False), 4), name="inversions_2431_eq_4")
c.claim(
    "inv-example-by",
    eq(ImmutableMatrix([InversionsBy(x, *EXAMPLE, evaluate=False) for x in (2, 3, 4, 1)]), ImmutableMatrix([1, 1, 2, 0])),
    name="inversions_2431_by_entry",
)
c.claim("inv-example-sign", eq(e(*EXAMPLE), (-1) ** Inversions(*EXAMPLE, evaluate=False)), name="levi_civita_2431_eq_sign")

for k in RANKS:
    ix = indices(k)
    c.claim(f"lc-sign-k{k}", eq(e(*ix), (-1) ** Inversions(*ix)), name=f"levi_civita_{k}_eq_neg_one_pow_inversions", permutations=ix)

# -- 1. the determinant: (a.1) and (a.2) for n = 1 ... 6 ----------------------------------

for n in SIZES:
    A = matrix(f"A_det{n}", rf"A_{{{n} \times {n}}}", n, n, component="a")
    c.variable(f"var-A{n}", A, name=f"matrix_{n}x{n}")
    a_ = components(A)
    ix = indices(n)
    rows = times(*[a_[q + 1, ix[q]] for q in range(n)])
    cols = times(*[a_[ix[q], q + 1] for q in range(n)])
    sign = (-1) ** Inversions(*ix)
    # the paper's number tags one statement of each family: size 3, the size the notes use
    primary = n == 3
    c.claim(f"a1-rows-n{n}", eq(PermutationSum(times(sign, rows), ix), Determinant(A)), name=f"det_{n}_eq_permutation_sum_rows", label="(a.1)" if primary else None)
    c.claim(f"a1-cols-n{n}", eq(PermutationSum(times(sign, cols), ix), Determinant(A)), name=f"det_{n}_eq_permutation_sum_columns")
    c.claim(f"a2-rows-n{n}", eq(Sum(times(e(*ix), rows), *box(ix, n)), Determinant(A)), name=f"det_{n}_eq_levi_civita_sum_rows")
    c.claim(f"a2-cols-n{n}", eq(Sum(times(e(*ix), cols), *box(ix, n)), Determinant(A)), name=f"det_{n}_eq_levi_civita_sum_columns", label="(a.2)" if primary else None)

va = c.variable("var-va", vector("va", r"\bar{\mathbf{a}}", component="a"), name="vector_a")
vb = c.variable("var-vb", vector("vb", r"\bar{\mathbf{b}}", component="b"), name="vector_b")
vc = c.variable("var-vc", vector("vc", r"\bar{\mathbf{c}}", component="c"), name="vector_c")
A_, B_, C_ = components(va), components(vb), components(vc)
beta, gamma = symbols("beta gamma", integer=True)
triple_sum = Sum(times(e(i, j, k_), A_[i], B_[j], C_[k_]), (i, 1, 3), (j, 1, 3), (k_, 1, 3))

columns = HStack(va, vb, vc)
rows_3 = VStack(Transpose(va), Transpose(vb), Transpose(vc))
c.claim("a2-3x3-cols", eq(Determinant(columns), triple_sum), name="det_columns_eq_levi_civita_sum", label="(a.2a)")
c.claim("a2-3x3-transpose", eq(rows_3, Transpose(columns)), name="rows_matrix_eq_transpose_of_columns")
c.claim("a2-3x3-rows", eq(Determinant(rows_3), triple_sum), name="det_rows_eq_levi_civita_sum", label="(a.2b)")

# -- 2., 3. cross and triple products ------------------------------------------------------

c.claim(
    "cross-components",
    eq(components(Cross(va, vb))[i], Sum(times(e(i, j, k_), A_[j], B_[k_]), (j, 1, 3), (k_, 1, 3))),
    name="cross_component_eq_levi_civita_sum",
    ranges=[(i, 1, 3)],
)
c.claim("triple-sum", eq(Dot(va, Cross(vb, vc)), triple_sum), name="dot_cross_eq_levi_civita_sum")

# -- 4. the contraction of two symbols: (a.3)-(a.9) ------------------------------------------

alpha = Symbol("alpha", integer=True)
c_lc = scalar("c_lc", "c")


def D(r, s) -> Determinant:
    """The determinant of Kronecker deltas in (a.4): row indices ``r``, column indices ``s``."""
    return Determinant(ImmutableMatrix(3, 3, [KroneckerDelta(x, y, evaluate=False) for x in r for y in s]))


six = [(x, 1, 3) for x in (i, j, k_, alpha, beta, gamma)]
c.claim(
    "a3-swap",
    eq(times(e(j, i, k_), e(alpha, beta, gamma)), -times(e(i, j, k_), e(alpha, beta, gamma))),
    name="levi_civita_product_swap_eq_neg",
    label="(a.3)",
    ranges=six,
)
c.claim("a4-swap-rows", eq(D((j, i, k_), (alpha, beta, gamma)), -D((i, j, k_), (alpha, beta, gamma))), name="delta_det_swap_rows_eq_neg", ranges=six, label="(a.4)")
c.claim("a4-swap-cols", eq(D((i, j, k_), (beta, alpha, gamma)), -D((i, j, k_), (alpha, beta, gamma))), name="delta_det_swap_columns_eq_neg", ranges=six, label="(a.4a)")
c.claim(
    "a4-repeat",
    eq(D((i, i, k_), (alpha, beta, gamma)), 0),
    name="delta_det_of_repeated_index_eq_zero",
    ranges=[(x, 1, 3) for x in (i, k_, alpha, beta, gamma)],
)


def delta(p, q):
    return KroneckerDelta(p, q, evaluate=False)


def dd(p, q, r, s):
    return KroneckerDelta(p, q, evaluate=False) * KroneckerDelta(r, s, evaluate=False)


pair = dd(j, beta, k_, gamma) - dd(j, gamma, k_, beta)
four = [(x, 1, 3) for x in (j, k_, beta, gamma)]
c.derivation(
    "a5",
    Sum(times(c_lc, D((i, j, k_), (i, beta, gamma))), (i, 1, 3)),
    [
        Step(
            times(
                c_lc,
                Add(
                    times(3, Add(dd(j, beta, k_, gamma), -dd(j, gamma, k_, beta), evaluate=False)),
                    Mul(-1, Add(dd(j, beta, k_, gamma), -dd(k_, beta, j, gamma), evaluate=False), evaluate=False),
                    Add(dd(j, gamma, k_, beta), -dd(j, beta, k_, gamma), evaluate=False),
                    evaluate=False,
                ),
            ),
            rule="expand along the first row, then sum over $i$ each of the three terms",
        ),
        Step(c_lc * pair, rule="collect the terms"),
    ],
    name="contract_first_pair_eq_c_mul_delta_pairs",
    label="(a.5)",
    ranges=tuple(four),
)
printed_middle = Determinant(
    ImmutableMatrix(
        [
            [1, KroneckerDelta(i, beta, evaluate=False), KroneckerDelta(i, gamma, evaluate=False)],
            [0, KroneckerDelta(j, beta, evaluate=False), KroneckerDelta(j, gamma, evaluate=False)],
            [0, KroneckerDelta(k_, beta, evaluate=False), KroneckerDelta(k_, gamma, evaluate=False)],
        ]
    )
)
c.claim("a5-printed-middle", eq(times(c_lc, printed_middle), times(c_lc, pair)), name="printed_middle_det_has_the_right_value", ranges=[(i, 1, 3), *four], label="(a.5a)")
c.derivation(
    "a6",
    Sum(c_lc * (dd(j, j, k_, gamma) - dd(j, gamma, k_, j)), (j, 1, 3)),
    [
        Step(
            times(c_lc, Add(times(Sum(KroneckerDelta(j, j, evaluate=False), (j, 1, 3)), delta(k_, gamma)), -Sum(dd(j, gamma, k_, j), (j, 1, 3)), evaluate=False)),
            rule="sum each term over $j$",
        ),
        Step(times(c_lc, Add(times(3, delta(k_, gamma)), -delta(k_, gamma), evaluate=False)), rule="the sum of the deltas on the diagonal is 3"),
        Step(times(2, c_lc, delta(k_, gamma)), rule="three of them less one is two"),
    ],
    name="contract_second_pair_eq_two_c_delta",
    label="(a.6)",
    ranges=((k_, 1, 3), (gamma, 1, 3)),
)
c.derivation(
    "a7",
    Sum(times(2, c_lc, delta(k_, k_)), (k_, 1, 3)),
    [Step(6 * c_lc, rule="the sum of the deltas on the diagonal is 3")],
    name="contract_third_pair_eq_six_c",
    label="(a.7)",
)
full = Sum(times(e(i, j, k_), e(i, j, k_)), (i, 1, 3), (j, 1, 3), (k_, 1, 3))
c.claim("a8", eq(full, factorial(3)), name="levi_civita_3_contracted_with_itself_eq_six", label="(a.8)")
c.claim(
    "a7-a8-c",
    eq(Add(Sum(times(c_lc, D((i, j, k_), (i, j, k_))), (i, 1, 3), (j, 1, 3), (k_, 1, 3)), -full, evaluate=False), times(6, c_lc - 1)),
    name="ansatz_minus_count_eq_six_times_c_minus_one",
)
c.claim("a9-1", eq(times(e(i, j, k_), e(alpha, beta, gamma)), D((i, j, k_), (alpha, beta, gamma))), name="levi_civita_product_eq_delta_det", label="(a.9)", ranges=six)
c.claim("a9-2", eq(Sum(times(e(i, j, k_), e(i, beta, gamma)), (i, 1, 3)), pair), name="levi_civita_contract_one_eq_delta_pairs", label="(a.9a)", ranges=four)
c.claim(
    "a9-3",
    eq(Sum(times(e(i, j, k_), e(i, j, gamma)), (i, 1, 3), (j, 1, 3)), times(2, delta(k_, gamma))),
    name="levi_civita_contract_two_eq_two_delta",
    label="(a.9b)",
    ranges=[(k_, 1, 3), (gamma, 1, 3)],
)
c.claim("a9-4", eq(full, 6), name="levi_civita_contract_three_eq_six", label="(a.9c)")

# -- (a.10) the double cross product ------------------------------------------------------

bac_cab = MatAdd(MatMul(Dot(va, vc), vb), MatMul(-1, Dot(va, vb), vc), evaluate=False)  # b (a.c) - c (a.b)
c.claim("lc-cyclic-shift", eq(e(i, j, k_), e(k_, i, j)), name="levi_civita_cyclic_shift_eq", ranges=[(i, 1, 3), (j, 1, 3), (k_, 1, 3)])
abc = (A_[j], B_[beta], C_[gamma])
inner = Sum(times(e(k_, beta, gamma), B_[beta], C_[gamma]), (beta, 1, 3), (gamma, 1, 3))  # (b x c)_k
by_deltas = Sum(times(dd(i, beta, j, gamma) - dd(i, gamma, j, beta), *abc), (j, 1, 3), (beta, 1, 3), (gamma, 1, 3))
c.derivation(
    "a10",
    components(Cross(va, Cross(vb, vc)))[i],
    [
        Step(Sum(times(e(i, j, k_), A_[j], inner), (j, 1, 3), (k_, 1, 3)), by=("cross-components",)),
        Step(Sum(times(e(i, j, k_), e(k_, beta, gamma), *abc), (j, 1, 3), (k_, 1, 3), (beta, 1, 3), (gamma, 1, 3)), rule="collect the sums"),
        Step(Sum(times(e(k_, i, j), e(k_, beta, gamma), *abc), (j, 1, 3), (k_, 1, 3), (beta, 1, 3), (gamma, 1, 3)), by=("lc-cyclic-shift",)),
        Step(by_deltas, by=("a9-2",)),
        Step(Sum(Add(times(A_[j], B_[i], C_[j]), -times(A_[j], B_[j], C_[i]), evaluate=False), (j, 1, 3)), rule="each delta picks one term of its sum"),
        Step(Add(times(B_[i], Dot(va, vc)), -times(C_[i], Dot(va, vb)), evaluate=False), rule="the definition of the scalar product"),
        Step(components(bac_cab)[i], rule="the two terms are the $i$-th component of one vector"),
    ],
    name="double_cross_component_eq_b_ac_minus_c_ab",
    label="(a.10)",
    ranges=((i, 1, 3),),
)
c.claim(
    "a10-as-printed",
    eq(by_deltas, Sum(Add(times(A_[j], B_[j], C_[i]), -times(A_[j], B_[i], C_[j]), evaluate=False), (j, 1, 3))),
    name="delta_contraction_as_printed",
    label="(a.10), as printed",
    ranges=[(i, 1, 3)],
    as_printed=True,
    corrects="a10",
    doc="The two terms of (a.10) after the deltas are applied",
)
c.claim("a10-vector", eq(Cross(va, Cross(vb, vc)), bac_cab), name="double_cross_eq_b_ac_minus_c_ab", label="(a.10a)")

# -- 5. the antisymmetric matrix: (a.11)-(a.15) -----------------------------------------------

M_j = IndexMatrix(Sum(times(e(i, j, k_), A_[j]), (j, 1, 3)), i, k_)  # (e_ijk a_j)_ik
M_k = IndexMatrix(Sum(times(e(i, j, k_), A_[k_]), (k_, 1, 3)), i, j)  # (e_ijk a_k)_ij
M_i = IndexMatrix(Sum(times(e(i, j, k_), A_[i]), (i, 1, 3)), j, k_)  # (e_ijk a_i)_jk

# -- the summation convention, where the paper uses it ------------------------------------------
#: Each formula the appendix writes with the convention, as printed (the line of the paper's plain text), and
#: the explicit sum these notes check in its place. tests/test_summation_convention.py reads the printed
#: term by the paper's rule (an index twice in a product is summed, once is free) and holds each sum to it:
#: summed over exactly the repeated indices, free in exactly the others. The paper's own example comes first.
CONVENTION = (
    ("the paper's example", 236, r"a_{ijk} b_{ki}", None),
    ("(a.2), second form", 266, r"e_{ijk} a_i b_j c_k", c.items["a2-3x3-cols"].statement.rhs),
    ("2., the cross product", 272, r"[a \times b]_i = e_{ijk} a_j b_k", c.items["cross-components"].statement.rhs),
    ("3., the triple product", 276, r"e_{ijk} a_i b_j c_k", c.items["triple-sum"].statement.rhs),
    ("(a.5)", 292, r"e_{ijk}e_{i\beta\gamma}", c.items["a9-2"].statement.lhs),
    ("(a.6)", 296, r"e_{ijk}e_{ij\gamma}", c.items["a9-3"].statement.lhs),
    ("(a.7), (a.8)", 300, r"e_{ijk}e_{ijk}", c.items["a8"].statement.lhs),
    ("(a.10), first line", 312, r"e_{ijk} a_j e_{k\beta\gamma} b_\beta c_\gamma", c.items["a10"].steps[1].expr),
    ("(a.10), by the deltas", 312, r"(\delta_{i\beta}\delta_{j\gamma} - \delta_{i\gamma}\delta_{j\beta}) a_j b_\beta c_\gamma", c.items["a10"].steps[3].expr),
    ("(a.10), the scalar products", 312, r"(a_j b_j c_i - a_j b_i c_j)", c.items["a10"].steps[4].expr),
    ("(a.11), (a.12)", 324, r"(e_{ijk} a_j)_{ik}", M_j),
    ("(a.13)", 330, r"(e_{ijk} a_k)_{ij}", M_k),
    ("(a.13)", 330, r"(e_{ijk} a_i)_{jk}", M_i),
)
PRINTED_J = ImmutableMatrix([[0, -A_[3], A_[2]], [A_[3], 0, -A_[1]], [-A_[2], A_[1], 0]])  # the matrix printed under (a.12)
PRINTED_KI = ImmutableMatrix([[0, A_[3], -A_[2]], [-A_[3], 0, A_[1]], [A_[2], -A_[1], 0]])  # the matrices printed under (a.13)

c.claim("a12-antisymmetric", eq(M_j, IndexMatrix(-Sum(times(e(k_, j, i), A_[j]), (j, 1, 3)), i, k_)), name="e_ijk_a_j_entry_eq_neg_e_kji_a_j", label="(a.11)")
c.claim("a12-matrix", eq(M_j, PRINTED_J), name="e_ijk_a_j_eq_printed_matrix", label="(a.12)")
c.claim("a13-k-antisymmetric", eq(M_k, IndexMatrix(-Sum(times(e(j, i, k_), A_[k_]), (k_, 1, 3)), i, j)), name="e_ijk_a_k_entry_eq_neg_e_jik_a_k", label="(a.13b)")
c.claim("a13-i-antisymmetric", eq(M_i, IndexMatrix(-Sum(times(e(i, k_, j), A_[i]), (i, 1, 3)), j, k_)), name="e_ijk_a_i_entry_eq_neg_e_ikj_a_i", label="(a.13c)")
c.claim("a13-k-matrix", eq(M_k, PRINTED_KI), name="e_ijk_a_k_eq_printed_matrix", label="(a.13)")
c.claim("a13-k-swap", eq(M_k, -IndexMatrix(Sum(times(e(i, k_, j), A_[k_]), (k_, 1, 3)), i, j)), name="e_ijk_a_k_eq_neg_e_ikj_a_k", label="(a.13d)")
c.claim("a13-i-matrix", eq(M_i, PRINTED_KI), name="e_ijk_a_i_eq_printed_matrix", label="(a.13a)")
c.claim("a13-i-swap", eq(M_i, -IndexMatrix(Sum(times(e(j, i, k_), A_[i]), (i, 1, 3)), j, k_)), name="e_ijk_a_i_eq_neg_e_jik_a_i", label="(a.13e)")


def component_lines(M, free: tuple, summed, table: str) -> list[str]:
    """One derivation per entry the paper lists: where e = +1, the entry is one component of a.

    The entries are found by computing: for each position, the value of the
    summed index that leaves a nonzero symbol.
    """
    ids = []
    row, col = free
    for r, s in itertools.product(range(1, 4), repeat=2):
        for v in range(1, 4):
            at = {row: Integer(r), col: Integer(s), summed: Integer(v)}
            value = LeviCivita(i, j, k_).xreplace(at)
            if value == 1:
                id = f"{table}-{r}{s}"
                term = times(e(*(x.xreplace(at) for x in (i, j, k_))), A_[v])
                steps = [Step(term, rule="only one term of the sum is nonzero"), Step(A_[v], rule="the symbol is $+1$ at this position")]
                c.derivation(id, components(M)[r, s], steps, name=f"{table.replace('-', '_')}_{r}{s}_eq_a_{v}")
                ids.append(id)
    return ids


component_lines(M_j, (i, k_), j, "a12-entry")
component_lines(M_k, (i, j), k_, "a13-k-entry")
component_lines(M_i, (j, k_), i, "a13-i-entry")

a1_, a2_, a3_ = (A_[n] for n in (1, 2, 3))
c.claim("a14", eq(Skew(va), ImmutableMatrix([[0, -a3_, a2_], [a3_, 0, -a1_], [-a2_, a1_, 0]])), name="skew_notation_eq_printed_definition", label="(a.14)")
c.claim("a15-j", eq(Skew(va), M_j), name="skew_eq_e_ijk_a_j", label="(a.15)")
c.claim("a15-i", eq(Skew(va), -M_i), name="skew_eq_neg_e_ijk_a_i", label="(a.15a)")
c.claim("a15-k", eq(Skew(va), -M_k), name="skew_eq_neg_e_ijk_a_k", label="(a.15b)")
c.claim("a15-det", eq(Determinant(Skew(va)), 0), name="det_skew_eq_zero", label="(a.15c)")
c.claim("a15-transpose", eq(Transpose(Skew(va)), -Skew(va)), name="skew_transpose_eq_neg")
c.claim("a15-adj", eq(Adj(Skew(va)), va * Transpose(va)), name="adj_skew_eq_outer")
# rank [a]x = 2 for every a != 0. The adjugate's entries are the 2 x 2 minors, up to sign, and a 3 x 3 matrix of
# rank at most 1 is an outer product b c^T ([6]), whose minors all vanish: so some nonzero minor means rank >= 2.
c.claim("rank-one-adj-zero", eq(Adj(MatMul(vb, Transpose(vc))), ZeroMatrix(3, 3)), name="adj_outer_eq_zero")
minors_squared = Sum(components(Adj(Skew(va)))[i, j] ** 2, (i, 1, 3), (j, 1, 3))
c.claim("a15-rank-two", eq(minors_squared, Dot(va, va) ** 2), name="sum_sq_minors_skew_eq_norm_sq_sq", label="(a.15d)")
# The paper's "for certain values of the components the rank can be 1" is a claim that some nonzero a exists. The
# checker decides statements for every value, so it cannot refute an existence claim; what rules it out is
# a15-rank-two for every a, with rank-one-adj-zero. The sentence is recorded as the departure dep-a15-rank-one.
c.claim("a15-rank-zero", eq(Rank(Skew(ImmutableMatrix([0, 0, 0]))), 0), name="rank_skew_of_zero_eq_zero")

# -- departures from the printed wording -------------------------------------------------------

c.departure(
    "dep-a15-rank-one",
    title="Rank 1 for some nonzero vector",
    printed=(
        "After (a.15): for certain values of the components the rank can be 1, and 0 for the zero vector "
        "(«при определенном значении компонент ранг может быть равным 1 и даже 0 – для нулевого вектора»)."
    ),
    used="The rank is 2 for every nonzero vector, and 0 only for the zero vector.",
    why=(
        "The printed sentence says that some nonzero vector gives rank 1, and no vector does. The squares of the nine "
        "2 × 2 minors of the matrix add up to the fourth power of the vector's length, proved for every vector, so for a "
        "nonzero vector some minor is not zero; a matrix of rank at most 1 has no nonzero minor, so the rank is at "
        "least 2, and with the zero determinant exactly 2. The checker decides statements for all values and so "
        "cannot refute a claim that some value exists: what refutes it is that proof for every vector, not one "
        "counterexample, and the entry records the sentence rather than a refuted formula."
    ),
    uses=("a15-rank-two", "rank-one-adj-zero", "a15-rank-zero"),
)

c.departure(
    "dep-lc-index-range",
    title="The range of the indices",
    printed="The symbol of rank k has indices i_j with, for all k, i_j = 1, 2, ..., k.",
    used="For every position j, the index i_j runs over 1, ..., k.",
    why="The quantifier is over the positions j; k is the fixed rank.",
    uses=("lc-count-k3", "lc-repeat-k3"),
)
c.departure(
    "dep-a1-source",
    title="The source of the quoted passage",
    printed="The passage on permutations that ends in the full expansion (a.1) is quoted as a fragment of reference 3.",
    used="Reference 6, Beklemishev's course of analytic geometry and linear algebra, cited in the sentence before.",
    why="Reference 3 is the report on the uncertainty of the fundamental matrix; the quoted text on permutations and inversions is a linear-algebra textbook's.",
    uses=("a1-rows-n3", "inv-example"),
)
c.departure(
    "dep-inversion-letter",
    title="The letter of a disordered entry",
    printed="A number i_n of the permutation is said to cause a disorder when it stands left of a smaller one.",
    used="Any entry of the permutation, not only the last one.",
    why="i_n names the last entry; the definition, and the example 2, 4, 3, 1, count the disorders of every entry.",
    uses=("inv-example-by", "inv-example"),
)
c.departure(
    "dep-a2-component-letter",
    title="The component letter under (a.2)",
    printed="Under (a.2): the i_n-th component of the k-th column.",
    used="The i_k-th component of the k-th column, as in the factor a_k i_k of (a.2).",
    why="The component index is that column's own summation letter i_k; the last index i_n belongs to the n-th column only.",
    uses=("a2-cols-n3",),
)
c.departure(
    "dep-a2-twice",
    title="The number (a.2), printed twice",
    printed="The number (a.2) tags two displays: the determinant of size n and the 3 x 3 case by columns and by rows.",
    used="(a.2) for the size-n formula, (a.2a) and (a.2b) for the two 3 x 3 forms.",
    why="One number, one statement.",
    uses=("a2-cols-n3", "a2-3x3-cols", "a2-3x3-rows"),
)
c.departure(
    "dep-a4-rows-only",
    title="Rows, or columns, under (a.4)",
    printed="Under (a.4): swapping a pair of indices, in the first symbol or in the second, amounts to swapping rows of the determinant.",
    used="The first symbol's indices label the rows, the second's the columns: a swap in the second symbol swaps two columns.",
    why="Each delta takes its row from its first index and its column from its second. Either swap changes the sign, as the two checked claims show.",
    section="editorial",
    uses=("a4-swap-rows", "a4-swap-cols"),
)
c.departure(
    "dep-a5-middle",
    title="The middle line of (a.5)",
    printed="The middle of (a.5) writes 1, 0, 0 in the first column while still summing over i.",
    used="Expand along the first row and sum each of the three terms over i.",
    why=(
        "The delta with two equal indices summed over i is 3, and the off-diagonal deltas are not zero for every i; "
        "the printed determinant has the right value nevertheless (a.5a), so only the step is mended."
    ),
    uses=("a5", "a5-printed-middle"),
)
