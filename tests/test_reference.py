"""The NumPy reference is bound to the proofs: exact inputs, exact equality with the proved formulas.

Each function of ``reference/epipolar.py`` runs unchanged on NumPy object arrays of
``Fraction`` (or SymPy ``Rational`` where it takes a square root) and must equal,
entry for entry, the value of the checked SymPy definition at the same rationals.
The published vectors are regenerated from the model and compared byte for byte.
"""

from __future__ import annotations

import math
import warnings
from fractions import Fraction

import numpy as np
import pytest
import sympy
from sympy import ImmutableMatrix, MatMul

from derivations import ch2_fundamental as two
from derivations import ch7_implementation as impl
from litproof import Skew
from reference import epipolar as ref
from reference import vectors

#: slow: the tests need the model's exact values at the camera pairs, seconds to compute (make check leaves them out)
pytestmark = pytest.mark.slow

PAIRS = {p.name: p for p in vectors.PAIRS}


def frac(m) -> np.ndarray:
    """Return a SymPy matrix (or number) as an object array of Fractions."""
    m = ImmutableMatrix(m) if not isinstance(m, sympy.Basic) or hasattr(m, "shape") else m
    if not hasattr(m, "shape"):
        return Fraction(str(m))
    a = np.array([[Fraction(str(x)) for x in row] for row in m.tolist()], dtype=object)
    return a[:, 0] if m.cols == 1 else a


def rationals(m) -> np.ndarray:
    """Return a SymPy matrix as an object array of SymPy Rationals."""
    m = ImmutableMatrix(m)
    a = np.array(m.tolist(), dtype=object)
    return a[:, 0] if m.cols == 1 else a


def assert_exact(code, model, what: str) -> None:
    """Fail, naming ``what`` and the first differing entry, unless code == model exactly."""
    code, model = np.asarray(code, dtype=object), np.asarray(model, dtype=object)
    assert code.shape == model.shape, f"{what}: shape {code.shape} != proved {model.shape}"
    for index in np.ndindex(code.shape):
        a, b = code[index], model[index]
        assert isinstance(a, (Fraction, int, sympy.Basic)), (
            f"{what}{list(index)}: {a!r} is not exact ({type(a).__name__})"
        )
        if (
            sympy.simplify(
                sympy.sympify(str(a) if isinstance(a, Fraction) else a)
                - sympy.sympify(str(b) if isinstance(b, Fraction) else b)
            )
            != 0
        ):
            raise AssertionError(f"{what}{list(index)}: reference gives {a}, the proved formula gives {b}")


@pytest.fixture(scope="module", params=sorted(PAIRS))
def pair(request):
    p = PAIRS[request.param]
    values = vectors.pair_values(p)
    c1, c2 = values["cameras"]
    return p, values, c1, c2


def cameras(c1, c2):
    return {two.Q1: c1["Q"], two.t1: c1["t"], two.Q2: c2["Q"], two.t2: c2["t"]}


# -- the binding ------------------------------------------------------------------------


def test_fundamental_from_cameras_eq_proved_form(pair):
    p, values, c1, c2 = pair
    code = ref.fundamental_from_cameras(frac(c1["Q"]), frac(c1["t"]), frac(c2["Q"]), frac(c2["t"]))
    assert_exact(code, frac(values["F"]), f"{p.name}: F (def-F)")
    claim = impl.chapter.items["impl-F-well-conditioned"].statement.rhs
    assert_exact(code, frac(vectors.model_value(claim, cameras(c1, c2))), f"{p.name}: F (impl-F-well-conditioned)")


def test_fundamental_from_projections_eq_proved_form(pair):
    p, values, c1, c2 = pair
    P = [frac(c["Q"].row_join(-c["Q"] * c["t"])) for c in (c1, c2)]
    code = ref.fundamental_from_projections(P[0], P[1])
    claim = impl.chapter.items["impl-F-from-projections"].statement.lhs
    assert_exact(code, frac(vectors.model_value(claim, cameras(c1, c2))), f"{p.name}: F (impl-F-from-projections)")
    assert_exact(code, frac(values["F"]), f"{p.name}: F (def-F)")


def test_pixel_projection_gives_det_A2_times_pixel_F(pair):
    p, values, c1, c2 = pair
    P = [frac(c["K_pixels"] * c["R"].row_join(-c["R"] * c["t"])) for c in (c1, c2)]
    code = ref.fundamental_from_projections(P[0], P[1])
    assert_exact(code, frac(c2["A"].det() * values["F_pixels"]), f"{p.name}: F of pixel cameras (impl-F-px-cameras)")


def test_epipoles_are_the_proved_epipoles(pair):
    p, values, c1, c2 = pair
    F = rationals(values["F"])
    e1, e2 = ref.epipoles(F)
    adj = ref.adjugate3(F)
    H = vectors.model_value(two.H, cameras(c1, c2))
    assert_exact(
        adj, rationals(-H.det() * values["e1"] * values["e2"].T), f"{p.name}: adj F (adj-skew-mul, impl-adj-H-epipole)"
    )
    for code, model, name in ((e1, values["e1"], "e1 (def-e1)"), (e2, values["e2"], "e2 (def-e2)")):
        assert_exact(ref._cross(code, rationals(model)), np.zeros(3, dtype=object), f"{p.name}: {name} direction")
        assert sympy.simplify(sum(x**2 for x in code)) == 1, f"{p.name}: {name} is not a unit vector"
    assert_exact(F @ e1, np.zeros(3, dtype=object), f"{p.name}: F e1")
    assert_exact(F.T @ e2, np.zeros(3, dtype=object), f"{p.name}: F^T e2")


def test_residuals_and_distances_eq_proved_definitions(pair):
    p, values, _, _ = pair
    rows = values["correspondences"]
    x1 = np.array([frac(r["x1"])[:2] for r in rows], dtype=object)
    x2 = np.array([frac(r["x2"])[:2] for r in rows], dtype=object)
    F = frac(values["F_pixels"])
    for fn, key, definition in (
        (ref.algebraic_residual, "residual", "impl-def-r"),
        (ref.sampson_distance, "sampson", "impl-def-sampson"),
        (ref.symmetric_epipolar_distance, "symmetric", "impl-def-symmetric"),
    ):
        model = np.array([frac(r[key]) for r in rows], dtype=object)
        assert_exact(fn(F, x1, x2), model, f"{p.name}: {fn.__name__} ({definition})")
    # homogeneous rows with w != 1 give the same distances
    x1h = np.array([[3 * a, 3 * b, 3] for a, b in x1], dtype=object)
    assert_exact(ref.sampson_distance(F, x1h, x2), ref.sampson_distance(F, x1, x2), f"{p.name}: Sampson of N x 3 rows")


def test_epipolar_lines_are_unit_and_eq_proved_lines(pair):
    p, values, _, _ = pair
    rows = values["correspondences"]
    F = rationals(values["F_pixels"])
    for which, key, proved in (
        (1, "x1", lambda x: values["F_pixels"] * x),
        (2, "x2", lambda x: values["F_pixels"].T * x),
    ):
        pts = np.array([rationals(r[key])[:2] for r in rows[:3]], dtype=object)
        lines = ref.epipolar_lines(F, pts, which=which)
        for line, r in zip(lines, rows[:3], strict=True):
            model = proved(r[key])  # impl-def-l2 (which=1), impl-def-l1 (which=2)
            norm = sympy.sqrt(model[0] ** 2 + model[1] ** 2)
            assert_exact(line, rationals(model / norm), f"{p.name}: epipolar line, which={which}")


def test_mismatch_eq_proved_gap_and_is_scale_free():
    F = frac(vectors.pair_values(PAIRS["convergent"])["F"])
    G = F.copy()
    G[0, 1] += Fraction(1, 1000)
    f, g = impl.f, impl.g
    at = {
        f: ImmutableMatrix([sympy.Rational(str(x)) for x in F.reshape(-1)]),
        g: ImmutableMatrix([sympy.Rational(str(x)) for x in G.reshape(-1)]),
    }
    gap = vectors.model_value(impl.chapter.items["impl-scale-gap"].statement.lhs, at)
    norms = vectors.model_value(sympy.Mul(2, impl.Dot(f, f), impl.Dot(g, g)), at)
    assert ref.mismatch(F, G) == frac(gap / norms)
    assert ref.mismatch(F, -Fraction(3, 7) * F) == 0 and ref.same_up_to_scale(F, -Fraction(3, 7) * F, rtol=0)
    assert F[2, 2] == 0, "the convergent pair's F_33 must be 0 (impl-F33-zero-of-axes-meet)"
    assert not ref.same_up_to_scale(F, G, rtol=Fraction(1, 10**6))
    assert not ref.same_up_to_scale(F, 0 * F)


def test_small_helpers_eq_sympy():
    m = ImmutableMatrix([[2, -1, 3], [5, 7, -2], [1, 4, 6]])
    a = frac(m)
    assert ref.det3(a) == m.det()
    assert_exact(ref.adjugate3(a), frac(m.adjugate()), "adjugate3")
    assert_exact(ref.skew(a[0]) @ a[1], ref._cross(a[0], a[1]), "skew")


# -- a planted fault is caught, and located -----------------------------------------------


def test_binding_catches_a_planted_fault():
    p = PAIRS["general"]
    values = vectors.pair_values(p)
    c1, c2 = values["cameras"]

    def swapped(Q1, t1, Q2, t2):
        return ref.skew(Q2 @ (t2 - t1)) @ Q2 @ ref._inv3(Q1)  # baseline the wrong way round

    with pytest.raises(AssertionError, match=r"general: F \(def-F\)\[0, 0\]: reference gives"):
        assert_exact(
            swapped(frac(c1["Q"]), frac(c1["t"]), frac(c2["Q"]), frac(c2["t"])), frac(values["F"]), "general: F (def-F)"
        )
    with pytest.raises(AssertionError, match="is not exact"):
        assert_exact(
            ref.fundamental_from_cameras(
                *(np.array(frac(x), dtype=float) for x in (c1["Q"], c1["t"], c2["Q"], c2["t"]))
            ),
            frac(values["F"]),
            "float",
        )
    rows = values["correspondences"]
    x1 = np.array([frac(r["x1"])[:2] for r in rows], dtype=object)
    x2 = np.array([frac(r["x2"])[:2] for r in rows], dtype=object)
    F = frac(values["F_pixels"])
    l2 = ref._apply(F, x1)
    one_sided = ref.algebraic_residual(F, x1, x2) ** 2 / (
        l2[:, 0] ** 2 + l2[:, 1] ** 2
    )  # a Sampson with one line's terms dropped
    model = np.array([frac(r["sampson"]) for r in rows], dtype=object)
    with pytest.raises(AssertionError, match=r"sampson\[8\]"):
        assert_exact(one_sided, model, "sampson")


# -- the published vectors ------------------------------------------------------------------


def test_published_vectors_are_regenerated_exactly():
    for path, text in vectors.outputs().items():
        assert path.exists(), f"{path} is missing; run .venv/bin/python -m reference.vectors --write"
        assert path.read_text(encoding="utf-8") == text, (
            f"{path.relative_to(vectors.ROOT)} drifted from the model; "
            "run .venv/bin/python -m reference.vectors --write and review the diff"
        )


def test_exact_correspondences_have_zero_residual_and_moved_ones_do_not(pair):
    p, values, _, _ = pair
    for n, row in enumerate(values["correspondences"]):
        if row["kind"] == "exact":
            assert row["residual"] == 0 and row["sampson"] == 0, f"{p.name}[{n}]"
        else:
            assert row["residual"] != 0 and row["sampson"] > 0, f"{p.name}[{n}]"


def test_float_path_agrees_with_the_exact_vectors(pair):
    p, _, c1, c2 = pair
    f = [np.array(frac(x), dtype=float) for x in (c1["Q"], c1["t"], c2["Q"], c2["t"])]
    F = ref.fundamental_from_cameras(*f)
    # exact F of the rounded inputs: the error of the formula, not of rounding 5e6 + 1/5 to a double
    exact = np.array(
        ref.fundamental_from_cameras(
            *(np.array([Fraction(x) for x in a.reshape(-1)], dtype=object).reshape(a.shape) for a in f)
        ),
        dtype=float,
    )
    assert np.linalg.norm(F - exact) <= 1e-14 * np.linalg.norm(exact), p.name


# -- floating point: conditioning and the degenerate cases ------------------------------------


def digits_lost(p_name: str = "far") -> tuple[float, float]:
    """Return the relative errors of p21 computed as Q2 (t1 - t2) and as q2 - H12 q1, in float64."""
    values = vectors.pair_values(PAIRS[p_name])
    c1, c2 = values["cameras"]
    Q1, t1, Q2, t2 = (np.array(frac(x), dtype=float) for x in (c1["Q"], c1["t"], c2["Q"], c2["t"]))
    exact_in = [np.array([Fraction(x) for x in a.reshape(-1)], dtype=object).reshape(a.shape) for a in (Q1, t1, Q2, t2)]
    exact = np.array(exact_in[2] @ (exact_in[1] - exact_in[3]), dtype=float)  # p21 of the rounded inputs, exactly
    good = Q2 @ (t1 - t2)
    q1, q2 = -Q1 @ t1, -Q2 @ t2
    naive = q2 - (Q2 @ np.linalg.inv(Q1)) @ q1
    err = [np.linalg.norm(x - exact) / np.linalg.norm(exact) for x in (good, naive)]
    return err[0], err[1]


def test_well_conditioned_form_keeps_the_digits_the_naive_form_loses():
    good, naive = digits_lost()
    assert good < 1e-14, f"Q2 (t1 - t2) lost digits: {good:.2e}"
    assert naive > 1e3 * max(good, 1e-17), f"q2 - H12 q1 should lose digits near 5e6: {naive:.2e} vs {good:.2e}"
    digits = math.log10(naive / max(good, 1e-17))
    print(f"\np21 relative error near 5e6: Q2(t1 - t2) {good:.1e}, q2 - H12 q1 {naive:.1e} ({digits:.1f} digits)")


def test_coincident_centres_raise():
    values = vectors.pair_values(PAIRS["general"])
    c1, _ = values["cameras"]
    Q, t = frac(c1["Q"]), frac(c1["t"])
    with pytest.raises(ref.DegenerateError):
        ref.fundamental_from_cameras(Q, t, Q, t)
    Qf, tf = np.array(Q, dtype=float), np.array([5e6, 5e6, 5e6])
    P = np.hstack([Qf, (-Qf @ tf)[:, None]])
    P2 = np.hstack([Qf @ np.diag([1, 1, 1]), (-(Qf @ tf) * (1 + 1e-16))[:, None]])
    with pytest.raises(ref.DegenerateError):
        ref.fundamental_from_projections(P, P2)


def test_point_at_the_epipole_has_no_line():
    values = vectors.pair_values(PAIRS["general"])
    F = rationals(values["F"])
    e1, _ = ref.epipoles(F)
    line = ref.epipolar_lines(F, e1[None, :], which=1)
    assert all(isinstance(x, float) and math.isnan(x) for x in line[0])
    Ff = np.array(F, dtype=float)
    ef = np.array(e1, dtype=float)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert np.isnan(ref.epipolar_lines(Ff, ef[None, :] / ef[2], which=1)).all()


def test_epipole_at_infinity_is_returned_without_dividing():
    F = rationals(vectors.pair_values(PAIRS["sideways"])["F"])
    e1, e2 = ref.epipoles(F)
    assert e1[2] == 0 and e2[2] == 0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ef = ref.epipoles(np.array(F, dtype=float))
    assert abs(ef[0][2]) < 1e-15 and abs(ef[1][2]) < 1e-15


def test_skew_of_the_model_eq_litproof_skew():
    a = ImmutableMatrix([1, -2, 5])
    assert_exact(
        ref.skew(rationals(a)), rationals(MatMul(Skew(a), ImmutableMatrix.eye(3)).doit().as_explicit()), "skew vs Skew"
    )
