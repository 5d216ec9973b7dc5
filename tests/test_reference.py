"""The NumPy reference is bound to the proofs: exact inputs, exact equality with the proved formulas.

Each function of ``reference/epipolar.py`` runs unchanged on NumPy object arrays of
``Fraction`` (or SymPy ``Rational`` where it takes a square root) and must equal,
entry for entry, the value of the checked SymPy definition at the same rationals.
The published vectors are regenerated from the model and compared byte for byte.
"""

from __future__ import annotations

import inspect
import json
import math
import warnings
from fractions import Fraction
from pathlib import Path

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


def source(fn) -> str:
    """Return where a reference function is written, ``reference/epipolar.py:NN (name)``."""
    line = inspect.getsourcelines(fn)[1]
    return f"{Path(inspect.getsourcefile(fn)).resolve().relative_to(vectors.ROOT)}:{line} ({fn.__name__})"


def assert_exact(code, model, what: str, fn=None) -> None:
    """Fail, naming ``what``, the reference function's file:line and the first differing entry, unless code == model."""
    __tracebackhide__ = True
    if fn is not None:
        what = f"{source(fn)}: {what}"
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
    fn = ref.fundamental_from_cameras
    assert_exact(code, frac(values["F"]), f"{p.name}: F (def-F)", fn)
    claim = impl.chapter.items["impl-F-well-conditioned"].statement.rhs
    assert_exact(code, frac(vectors.model_value(claim, cameras(c1, c2))), f"{p.name}: F (impl-F-well-conditioned)", fn)


def test_fundamental_from_projections_eq_proved_form(pair):
    p, values, c1, c2 = pair
    P = [frac(c["Q"].row_join(-c["Q"] * c["t"])) for c in (c1, c2)]
    code = ref.fundamental_from_projections(P[0], P[1])
    claim = impl.chapter.items["impl-F-from-projections"].statement.lhs
    fn = ref.fundamental_from_projections
    assert_exact(code, frac(vectors.model_value(claim, cameras(c1, c2))), f"{p.name}: F (impl-F-from-projections)", fn)
    assert_exact(code, frac(values["F"]), f"{p.name}: F (def-F)", fn)


def test_pixel_projection_gives_det_A2_times_pixel_F(pair):
    p, values, c1, c2 = pair
    P = [frac(c["P_pixels"]) for c in (c1, c2)]
    code = ref.fundamental_from_projections(P[0], P[1])
    assert_exact(
        code,
        frac(c2["A"].det() * values["F_pixels"]),
        f"{p.name}: F of pixel cameras (impl-F-px-cameras)",
        ref.fundamental_from_projections,
    )


def test_epipoles_are_the_proved_epipoles(pair):
    p, values, c1, c2 = pair
    F = rationals(values["F"])
    e1, e2 = ref.epipoles(F)
    adj = ref.adjugate3(F)
    H = vectors.model_value(two.H, cameras(c1, c2))
    assert_exact(
        adj,
        rationals(-H.det() * values["e1"] * values["e2"].T),
        f"{p.name}: adj F (adj-skew-mul, impl-adj-H-epipole)",
        ref.adjugate3,
    )
    for code, model, name in ((e1, values["e1"], "e1 (def-e1)"), (e2, values["e2"], "e2 (def-e2)")):
        # the sign rule: a unit vector along the proved epipole whose last nonzero entry is positive
        last = next(x for x in reversed(list(model)) if x != 0)
        unit = sympy.sign(last) * model / sympy.sqrt(sum(x**2 for x in model))
        assert_exact(code, rationals(unit), f"{p.name}: {name}, unit, last nonzero entry positive", ref.epipoles)
    assert_exact(F @ e1, np.zeros(3, dtype=object), f"{p.name}: F e1", ref.epipoles)
    assert_exact(F.T @ e2, np.zeros(3, dtype=object), f"{p.name}: F^T e2", ref.epipoles)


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
        assert_exact(fn(F, x1, x2), model, f"{p.name}: {fn.__name__} ({definition})", fn)
    # homogeneous rows with w != 1 give the same distances
    x1h = np.array([[3 * a, 3 * b, 3] for a, b in x1], dtype=object)
    for fn in (ref.sampson_distance, ref.symmetric_epipolar_distance):
        assert_exact(fn(F, x1h, x2), fn(F, x1, x2), f"{p.name}: {fn.__name__} of N x 3 rows", fn)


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
            assert_exact(line, rationals(model / norm), f"{p.name}: epipolar line, which={which}", ref.epipolar_lines)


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
    assert ref.det3(a) == m.det(), f"{source(ref.det3)}: {ref.det3(a)} != {m.det()}"
    assert_exact(ref.adjugate3(a), frac(m.adjugate()), "adjugate3", ref.adjugate3)
    assert_exact(ref.skew(a[0]) @ a[1], ref._cross(a[0], a[1]), "skew", ref.skew)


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

    # a whole-vector sign flip of an epipole (its direction is right, its sign rule broken)
    e1, _ = ref.epipoles(rationals(values["F"]))
    with pytest.raises(
        AssertionError, match=r"reference/epipolar\.py:\d+ \(epipoles\): general: e1\[0\]: reference gives -"
    ):
        last = values["e1"][2]
        unit = sympy.sign(last) * values["e1"] / sympy.sqrt(sum(x**2 for x in values["e1"]))
        assert_exact(-e1, rationals(unit), "general: e1", ref.epipoles)


# -- the published vectors ------------------------------------------------------------------


def json_difference(model, published, path: str = "") -> str | None:
    """Return the first JSON path where two trees differ, the pair named (``pairs[3] (convergent).F[0][1]``)."""
    if isinstance(model, dict) and isinstance(published, dict):
        for key in model.keys() | published.keys():
            if key not in model or key not in published:
                return f"{path}.{key}: {'only the file' if key in published else 'only the model'} has it"
            found = json_difference(model[key], published[key], f"{path}.{key}" if path else key)
            if found:
                return found
        return None
    if isinstance(model, list) and isinstance(published, list):
        if len(model) != len(published):
            return f"{path}: the model has {len(model)} entries, the file {len(published)}"
        for n, (a, b) in enumerate(zip(model, published, strict=True)):
            name = f" ({a['name']})" if path == "pairs" and isinstance(a, dict) and "name" in a else ""
            found = json_difference(a, b, f"{path}[{n}]{name}")
            if found:
                return found
        return None
    return None if model == published else f"{path}: the model gives {model!r}, the file has {published!r}"


def drift(path: Path, text: str) -> str | None:
    """Return where a published file differs from the model's text: the JSON path, else file:line."""
    published = path.read_text(encoding="utf-8")
    if published == text:
        return None
    rel = path.relative_to(vectors.ROOT)
    if path.suffix == ".json":
        try:
            where = json_difference(json.loads(text), json.loads(published))
        except json.JSONDecodeError as exc:
            where = f"not JSON: {exc}"
        if where:
            return f"{rel}: {where}"
    for n, (a, b) in enumerate(zip(text.splitlines(), published.splitlines(), strict=False), start=1):
        if a != b:
            return f"{rel}:{n}: the model gives {a!r}, the file has {b!r}"
    return f"{rel}: the model has {len(text.splitlines())} lines, the file {len(published.splitlines())}"


def test_published_vectors_are_regenerated_exactly():
    stale = []
    for path, text in vectors.outputs().items():
        if not path.exists():
            stale.append(f"{path.relative_to(vectors.ROOT)} is missing")
        elif found := drift(path, text):
            stale.append(found)
    if stale:
        pytest.fail(
            "the published vectors drifted from the model (run .venv/bin/python -m reference.vectors --write "
            "and review the diff):\n  " + "\n  ".join(stale),
            pytrace=False,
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


def test_integer_arrays_are_taken_as_float64():
    F = np.array([[0, -2, 3], [2, 0, -1], [-3, 1, 0]]) @ np.diag([1, 2, 3])  # [a]x D: rank two
    x1, x2 = np.array([[1, 2], [3, -1], [4, 4]]), np.array([[2, 1], [-1, 3], [5, 2]])
    Q, t1, t2 = np.array([[2, 0, 1], [0, 3, 0], [0, 0, 1]]), np.array([0, 0, 0]), np.array([1, 2, 3])
    P1, P2 = np.c_[Q, -Q @ t1], np.c_[Q, -Q @ t2]
    lines = np.array([[3, 4, 5], [0, 1, -2], [1, 0, 1]])
    for fn, args in (
        (ref.fundamental_from_cameras, (Q, t1, Q, t2)),
        (ref.fundamental_from_projections, (P1, P2)),
        (ref.epipoles, (F,)),
        (ref.epipolar_lines, (F, x1)),
        (ref.algebraic_residual, (F, x1, x2)),
        (ref.sampson_distance, (F, x1, x2)),
        (ref.symmetric_epipolar_distance, (F, x1, x2)),
        (ref.point_line_distance, (lines, x1)),
        (ref.mismatch, (F, 2 * F + 1)),
    ):
        try:
            ints = fn(*args)
        except Exception as exc:  # the old reference: "Cannot cast ufunc 'divide' output ... to dtype('int64')"
            pytest.fail(f"{source(fn)} refuses integer arrays: {type(exc).__name__}: {exc}", pytrace=False)
        floats = fn(*(np.asarray(a, dtype=float) for a in args))
        same = all(np.array_equal(a, b) for a, b in zip(np.atleast_1d(ints), np.atleast_1d(floats), strict=True))
        assert same, f"{source(fn)}: integer input gives {ints}, the same as floats gives {floats}"


def quietly(fn, *args, kind: str = ""):
    """Call a reference function with warnings as errors; fail, naming its file:line, if it raises or warns."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            return fn(*args)
        except (ArithmeticError, RuntimeWarning, ValueError) as exc:
            pytest.fail(f"{source(fn)}, {kind}: raised {type(exc).__name__}: {exc}", pytrace=False)


def moved_rows():
    """The general pair's exact F_pixels, its pixel epipoles, and its correspondences x1, x2 as Fractions."""
    values = vectors.pair_values(PAIRS["general"])
    rows = values["correspondences"]
    x1 = np.array([frac(r["x1"])[:2] for r in rows], dtype=object)
    x2 = np.array([frac(r["x2"])[:2] for r in rows], dtype=object)
    e1, e2 = (frac(values[k]) for k in ("e1_pixels", "e2_pixels"))
    return frac(values["F_pixels"]), e1[:2] / e1[2], e2[:2] / e2[2], x1, x2


def test_points_at_infinity_have_a_residual_and_a_line_but_no_distance():
    F, _, _, x1, x2 = moved_rows()
    x1h = np.array([[a, b, 1] for a, b in x1], dtype=object)
    x1h[2] = [x1[2][0] - x1[3][0], x1[2][1] - x1[3][1], 0]  # a direction: the point at infinity of a line
    for kind, (G, p1, p2) in (
        ("exact", (F, x1h, x2)),
        ("float", (np.array(F, float), np.array(x1h, float), np.array(x2, float))),
    ):
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # no division by w = 0, no RuntimeWarning
            for fn in (ref.sampson_distance, ref.symmetric_epipolar_distance):
                d, finite = quietly(fn, G, p1, p2, kind=kind), fn(G, p1[[0, 1, 3]], p2[[0, 1, 3]])
                assert math.isnan(d[2]), f"{source(fn)}, {kind}: a point at infinity has distance {d[2]}, not NaN"
                assert all(a == b for a, b in zip(d[[0, 1, 3]], finite, strict=True)), (
                    f"{source(fn)}, {kind}: other rows moved"
                )
            r = ref.algebraic_residual(G, p1, p2)[2]
            expected = np.array([*p2[2], 1]) @ G @ p1[2]
            ok = r == expected if kind == "exact" else math.isclose(r, expected, rel_tol=1e-12)
            assert ok, f"{source(ref.algebraic_residual)}, {kind}: {r} != x2^T F x1 = {expected} for w1 = 0"
            line = ref.epipolar_lines(G, p1[2:3], which=1)[0]
            assert not any(isinstance(x, float) and math.isnan(x) for x in line), (
                f"{source(ref.epipolar_lines)}: no line"
            )


def test_points_at_their_epipoles_have_no_distance_but_no_warning():
    F, e1, e2, x1, x2 = moved_rows()
    both = (np.array([e1, x1[0]], dtype=object), np.array([e2, x2[0]], dtype=object))
    one = (np.array([e1, x1[0]], dtype=object), np.array([x2[8], x2[0]], dtype=object))  # x1 at e1, x2 anywhere
    for kind, cast in (("exact", lambda a: a), ("float", lambda a: np.array(a, dtype=float))):
        G = cast(F)  # 0/0 must not reach the division: no ZeroDivisionError, no RuntimeWarning
        s_both, s_one = (quietly(ref.sampson_distance, G, cast(a), cast(b), kind=kind) for a, b in (both, one))
        y_both, y_one = (
            quietly(ref.symmetric_epipolar_distance, G, cast(a), cast(b), kind=kind) for a, b in (both, one)
        )
        where_s, where_y = source(ref.sampson_distance), source(ref.symmetric_epipolar_distance)
        assert math.isnan(s_both[0]), f"{where_s}, {kind}: both points at their epipoles give {s_both[0]}, not NaN"
        # one point at its epipole: r = 0 and the other line carries the gradient, so Sampson is 0
        assert abs(s_one[0]) <= 1e-20, f"{where_s}, {kind}: x1 at its epipole gives {s_one[0]}, not 0"
        assert math.isnan(y_both[0]) and math.isnan(y_one[0]), f"{where_y}, {kind}: {y_both[0]}, {y_one[0]}, not NaN"
        assert not math.isnan(s_both[1]) and not math.isnan(y_one[1]), f"{kind}: an ordinary row became NaN"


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


def test_against_the_true_F_the_error_is_the_rounding_of_the_centres():
    """The page's second measurement: the float path against the exact F at the published rationals (not doubles)."""
    values = vectors.pair_values(PAIRS["far"])
    c1, c2 = values["cameras"]
    exact = [frac(x) for x in (c1["Q"], c1["t"], c2["Q"], c2["t"])]
    floats = [np.array(x, dtype=float) for x in exact]
    rounded = [np.array([Fraction(x) for x in a.reshape(-1)], dtype=object).reshape(a.shape) for a in floats]
    true_F = frac(values["F"])

    def rel(F, G) -> float:
        d = np.array(F, dtype=object) - G
        return math.sqrt(float((d * d).sum()) / float((G * G).sum()))

    fn = ref.fundamental_from_cameras
    good = rel(np.array([Fraction(x) for x in fn(*floats).reshape(-1)], dtype=object).reshape(3, 3), true_F)
    inputs = rel(fn(*rounded), true_F)  # the rounding of the inputs alone, carried exactly
    Q1, t1, Q2, t2 = floats
    column = ref.skew(-Q2 @ t2 - (Q2 @ np.linalg.inv(Q1)) @ (-Q1 @ t1)) @ Q2 @ np.linalg.inv(Q1)  # p21 = q2 - H12 q1
    naive = rel(np.array([Fraction(x) for x in column.reshape(-1)], dtype=object).reshape(3, 3), true_F)
    print(
        f"\nF near 5e6 against the true F: {source(fn)} {good:.2e}, the inputs' rounding {inputs:.2e},"
        f" column form {naive:.2e}"
    )
    assert 2e-10 < inputs < 5e-10, f"far: rounding 5e6 + 1/5 to a double moves F by {inputs:.2e}, the page says 3.4e-10"
    assert abs(good - inputs) <= 1e-3 * inputs, (
        f"{source(fn)}: {good:.3e} against the true F, the inputs' rounding {inputs:.3e}"
    )
    assert 6e-10 < naive < 1.2e-9, f"far: the column form is off the true F by {naive:.2e}, the page says 8.5e-10"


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
