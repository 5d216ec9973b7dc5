"""Index sums and index ranges: walked exactly, and every kind of check can fail.

The walker of :mod:`litproof.indices` skips index values where SymPy evaluates
a factor to zero. These tests make sure that skipping never hides a false
statement: each true statement below has a false twin that must be REFUTED,
with a counterexample naming the index values.
"""

from __future__ import annotations

import pytest
from sympy import Determinant, KroneckerDelta, LeviCivita, Mod, Mul, Sum, Symbol, factorial, symbols

from litproof import Chapter, Library, Verdict, check_claim, eq, lt, matrix
from litproof.algebra import IndexMatrix, Inversions, InversionsBy, PermutationSum, components
from litproof.decide.indices import Domain, enumerate_sum, leaf_value, split_terms, walk

i, j, k, l = symbols("i j k l", integer=True)


def check(statement, **kw):
    ch = Chapter("t")
    claim = ch.claim("c", statement, name="c", **kw)
    lib = Library([ch])
    return check_claim(lib, claim)


def e(*args):
    return LeviCivita(*args, evaluate=False)


def test_enumerated_sums_agree_with_sympy_on_small_cases():
    for summand, limits in [
        (LeviCivita(i, j, k) ** 2, [(i, 1, 3), (j, 1, 3), (k, 1, 3)]),
        (KroneckerDelta(i, j) * (i + 2 * j), [(i, 1, 3), (j, 1, 4)]),
        (i * j - k, [(i, 0, 2), (j, 1, 2), (k, -1, 1)]),
    ]:
        assert enumerate_sum(Sum(summand, *limits)) == Sum(summand, *limits).doit()


def test_the_walker_prunes_but_visits_every_permutation():
    ix = symbols("i_1:6", integer=True)
    leaves = list(walk(split_terms(LeviCivita(*ix), ix), Domain(tuple((v, 1, 5) for v in ix))))
    assert len(leaves) == 120  # 5! of the 3125 assignments keep the symbol nonzero


def test_count_of_nonzero_components_and_its_false_twin():
    ix = symbols("i_1:5", integer=True)
    total = Sum(Mul(e(*ix), e(*ix), evaluate=False), *[(v, 1, 4) for v in ix])
    assert check(eq(total, factorial(4))).verdict is Verdict.PROVED
    assert check(eq(total, 23)).verdict is Verdict.REFUTED


def test_a_false_ranged_claim_names_the_index_values():
    ix = symbols("i_1:5", integer=True)
    r = check(eq(e(*ix), e(ix[1], ix[0], ix[2], ix[3])), ranges=[(v, 1, 4) for v in ix])
    assert r.verdict is Verdict.REFUTED
    values = [int(r.counterexample[str(v)]) for v in ix]
    assert len(set(values)) == 4  # a permutation: with a repeat both sides vanish
    assert int(r.lhs_value) == -int(r.rhs_value) != 0


def test_swap_rule_is_proved_and_a_wrong_sign_is_refuted():
    ix = symbols("i_1:5", integer=True)
    ranges = [(v, 1, 4) for v in ix]
    assert check(eq(e(ix[2], ix[1], ix[0], ix[3]), -e(*ix)), ranges=ranges).verdict is Verdict.PROVED
    assert check(eq(e(ix[2], ix[1], ix[0], ix[3]), e(*ix)), ranges=ranges).verdict is Verdict.REFUTED


def test_repeated_index_claims_bite_when_the_index_is_changed():
    ix = symbols("i_1:5", integer=True)
    ranges = [(v, 1, 4) for v in ix]
    assert check(eq(e(ix[0], ix[0], ix[2], ix[3]), 0), ranges=ranges).verdict is Verdict.PROVED
    assert check(eq(e(ix[0], ix[1], ix[2], ix[3]), 0), ranges=ranges).verdict is Verdict.REFUTED


def test_permutation_claims_and_inversions():
    ix = symbols("i_1:6", integer=True)
    assert check(eq(e(*ix), (-1) ** Inversions(*ix)), permutations=ix).verdict is Verdict.PROVED
    r = check(eq(e(*ix), (-1) ** (Inversions(*ix) + 1)), permutations=ix)
    assert r.verdict is Verdict.REFUTED and sorted(int(r.counterexample[str(v)]) for v in ix) == [1, 2, 3, 4, 5]


def test_inversions_come_from_sympy_permutations():
    assert Inversions(2, 4, 3, 1) == 4
    assert [InversionsBy(v, 2, 4, 3, 1) for v in (2, 3, 4, 1)] == [1, 1, 2, 0]
    assert isinstance(Inversions(i, 2), Inversions)  # stays unevaluated with a symbol
    assert isinstance(Inversions(1, 3), Inversions)  # and on numbers that are not a permutation


def test_ranged_inequality_fails_at_its_first_bad_value():
    n = Symbol("n", integer=True, positive=True)
    assert check(lt(factorial(n), n**n), ranges=[(n, 2, 7)]).verdict is Verdict.PROVED
    r = check(lt(factorial(n), n**n), ranges=[(n, 1, 7)])
    assert r.verdict is Verdict.REFUTED and r.counterexample == {"n": "1"}


def test_a_walked_claim_with_free_symbols_is_refuted_at_a_point():
    v = matrix("walk_v", "v", 3, 1)
    ac = components(v)
    ch = Chapter("t")
    ch.variable("var-v", v, name="v")
    # the cross product of v with itself vanishes, for every component and every v
    good = ch.claim("good", eq(Sum(e(i, j, k) * ac[j] * ac[k], (j, 1, 3), (k, 1, 3)), 0), name="g", ranges=[(i, 1, 3)])
    bad = ch.claim("bad", eq(Sum(e(i, j, k) * ac[j] * ac[j], (j, 1, 3), (k, 1, 3)), 0), name="b", ranges=[(i, 1, 3)])
    lib = Library([ch])
    assert check_claim(lib, good).verdict is Verdict.PROVED
    assert check_claim(lib, bad).verdict is Verdict.REFUTED


def test_permutation_sum_is_the_determinant_and_a_wrong_sign_is_not():
    n = 4
    A = matrix("A_idx_test", "A", n, n, component="a")
    a = components(A)
    ix = symbols(f"i_1:{n + 1}", integer=True)
    rows = Mul(*[a[q + 1, ix[q]] for q in range(n)])
    ch = Chapter("t")
    ch.variable("var-A", A, name="A")
    good = ch.claim("good", eq(PermutationSum((-1) ** Inversions(*ix) * rows, ix), Determinant(A)), name="g")
    bad = ch.claim("bad", eq(PermutationSum(rows, ix), Determinant(A)), name="b")
    lib = Library([ch])
    assert check_claim(lib, good).verdict is Verdict.PROVED
    assert check_claim(lib, bad).verdict is Verdict.REFUTED


def test_index_matrix_writes_out_each_entry():
    v = matrix("im_v", "v", 3, 1)
    vc = components(v)
    M = IndexMatrix(Sum(e(i, j, k) * vc[j], (j, 1, 3)), i, k)
    ch = Chapter("t")
    ch.variable("var-v", v, name="v")
    good = ch.claim("good", eq(M, IndexMatrix(-Sum(e(k, j, i) * vc[j], (j, 1, 3)), i, k)), name="g")
    bad = ch.claim("bad", eq(M, IndexMatrix(Sum(e(k, j, i) * vc[j], (j, 1, 3)), i, k)), name="b")
    lib = Library([ch])
    assert check_claim(lib, good).verdict is Verdict.PROVED
    assert check_claim(lib, bad).verdict is Verdict.REFUTED


@pytest.mark.parametrize("wrong", [0, 1, 3])
def test_mod_inside_a_delta_is_evaluated(wrong):
    ix = symbols("i_1:4", integer=True)
    shift = Mul(*[KroneckerDelta(ix[m + 1], Mod(ix[m], 3) + 1, evaluate=False) for m in range(2)])
    assert check(eq(e(*ix), 2 * shift - 1), permutations=ix).verdict is Verdict.PROVED
    assert check(eq(e(*ix), wrong * shift - 1), permutations=ix).verdict is Verdict.REFUTED


def test_levi_civita_at_integers_is_sympys_own_value_on_every_small_tuple():
    """The walker's fast Levi-Civita values agree with SymPy's ``eval``: repeats, gaps and negatives too."""
    import itertools

    from litproof.decide.indices import AT_INTEGERS

    fast = AT_INTEGERS[LeviCivita]
    for n in range(1, 5):
        for args in itertools.product(range(-1, 5), repeat=n):
            assert fast(*args) == LeviCivita.eval(*args), args


def test_an_index_equal_to_the_walked_one_but_another_object_is_still_given_its_value():
    """SymPy's cache can hand back a selector built from an equal symbol that is another object."""
    from sympy import Symbol

    walked = symbols("w_1:3", integer=True)
    twins = tuple(Symbol.__xnew__(Symbol, s.name, integer=True) for s in walked)  # equal, not identical
    assert twins == walked and all(t is not s for t, s in zip(twins, walked, strict=True))
    values = [leaf_value(alive, a) for a, alive in walk(split_terms(e(*twins), walked), Domain((), walked))]
    assert sorted(values) == [-1, 1]
    assert check(eq(e(*twins), (-1) ** Inversions(*walked)), permutations=walked).verdict is Verdict.PROVED
