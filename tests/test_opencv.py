"""Cross-checks against OpenCV, an independent implementation: ``pytest -k opencv``.

Every tolerance below is explained on the implementers' page: OpenCV rounds the
points of ``findFundamentalMat`` to float32, and works in float64 elsewhere.
"""

from __future__ import annotations

import csv
import functools
from fractions import Fraction

import numpy as np
import pytest
from sympy import ImmutableMatrix

from reference import epipolar as ref
from reference import vectors

cv2 = pytest.importorskip("cv2", reason="opencv-python-headless is a pinned test dependency: make setup installs it")

#: slow: the tests need the model's exact values at the camera pairs, seconds to compute (make check leaves them out)
pytestmark = pytest.mark.slow

PAIRS = {p.name: p for p in vectors.PAIRS}
#: pairs with a usable baseline in float32 (short-baseline: 1e-6 of the depth, float32 points cannot see it)
ESTIMABLE = sorted(set(PAIRS) - {"short-baseline"})


def as_float(m) -> np.ndarray:
    m = ImmutableMatrix(m)
    return np.array([[float(x) for x in row] for row in m.tolist()])


@pytest.fixture(scope="module", params=sorted(PAIRS))
def pair(request):
    return correspondences(request.param)


POINTS = vectors.OUT / "epipolar-opencv-points.csv"


@functools.cache
def published_points() -> dict[str, list[dict[str, str]]]:
    """Return the rows of the published epipolar-opencv-points.csv, by pair."""
    with POINTS.open(encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    out: dict[str, list[dict[str, str]]] = {}
    for row in rows:
        out.setdefault(row["pair"], []).append(row)
    return out


@functools.cache
def correspondences(name: str):
    """Return the pair's exact values and its published correspondences (epipolar-opencv-points.csv), as floats."""
    p = PAIRS[name]
    values = vectors.pair_values(p)
    rows = published_points()[name]
    assert len(rows) == vectors.OPENCV_POINTS, (
        f"{POINTS.name}: {len(rows)} rows for {name}, not {vectors.OPENCV_POINTS}"
    )
    x1 = np.array([[float(r["x1_float"]), float(r["y1_float"])] for r in rows])
    x2 = np.array([[float(r["x2_float"]), float(r["y2_float"])] for r in rows])
    scene = np.array([[float(Fraction(r[k])) for k in "XYZ"] for r in rows])
    return p, values, x1, x2, scene


def test_opencv_find_fundamental_mat_8point_eq_site_F_up_to_scale():
    worst = 0.0
    for name in ESTIMABLE:
        _, values, x1, x2, _ = correspondences(name)
        F_cv, _ = cv2.findFundamentalMat(x1, x2, cv2.FM_8POINT)
        F = as_float(values["F_pixels"])
        angle = ref.mismatch(F_cv, F) ** 0.5
        worst = max(worst, angle)
        assert ref.same_up_to_scale(F_cv, F, rtol=1e-5), (
            f"{name}: sin(angle) between OpenCV's F and ours is {angle:.2e}"
        )
        if not ref.same_up_to_scale(F.T, F, rtol=1e-2):  # 'sideways': F is antisymmetric, F^T = -F
            assert not ref.same_up_to_scale(F_cv.T, F, rtol=1e-2), (
                f"{name}: the transposed F must not match: OpenCV's orientation is x2^T F x1"
            )
    print(f"\nfindFundamentalMat (8-point, float32 points): worst sin(angle) {worst:.1e}", end=" ")


def test_opencv_compute_correspond_epilines_eq_reference_lines(pair):
    p, values, x1, x2, _ = pair
    F = as_float(values["F_pixels"])
    for which, pts in ((1, x1), (2, x2)):
        cv_lines = cv2.computeCorrespondEpilines(pts.reshape(-1, 1, 2), which, F).reshape(-1, 3)
        ours = ref.epipolar_lines(F, pts, which=which)
        worst = np.abs(cv_lines - ours).max()
        assert worst <= 1e-12 * max(1.0, np.abs(ours).max()), f"{p.name}, which={which}: lines differ by {worst:.1e}"


def test_opencv_sampson_distance_is_the_squared_reference_distance(pair):
    p, values, _, _, _ = pair
    F = as_float(values["F_pixels"])
    for row in values["correspondences"]:
        a = np.array([float(v) for v in row["x1"]])
        b = np.array([float(v) for v in row["x2"]])
        theirs = cv2.sampsonDistance(a, b, F)
        ours = ref.sampson_distance(F, a[None, :2], b[None, :2])[0]
        exact = float(Fraction(str(row["sampson"])))
        assert abs(theirs - ours) <= 1e-12 * max(exact, 1e-30) + 1e-24, (
            f"{p.name}: OpenCV {theirs!r}, reference {ours!r}"
        )
        assert abs(ours - exact) <= 1e-9 * max(exact, 1e-30) + 1e-24, f"{p.name}: reference {ours!r}, exact {exact!r}"


def test_opencv_project_points_eq_site_pixels_tvec_eq_neg_R_t(pair):
    p, values, x1, x2, scene = pair
    for n, (cam, pts) in enumerate(zip(values["cameras"], (x1, x2), strict=True), start=1):
        R, t, K = as_float(cam["R"]), as_float(cam["t"]).ravel(), as_float(cam["K_pixels"])
        rvec, _ = cv2.Rodrigues(R)
        projected, _ = cv2.projectPoints(scene, rvec, -R @ t, K, None)
        worst = np.abs(projected.reshape(-1, 2) - pts).max()
        scale = (
            1e-9 if p.name != "far" else 1e-3
        )  # 'far': R t is 5e6 in size, so rvec's rounding moves points by ~1e-4 px
        assert worst <= scale, f"{p.name}, camera {n}: projectPoints differs from the site's pixels by {worst:.1e} px"


def test_opencv_recover_pose_eq_relative_pose():
    for name in sorted(PAIRS):
        _, values, x1, x2, _ = correspondences(name)
        c1, c2 = values["cameras"]
        R1, R2 = as_float(c1["R"]), as_float(c2["R"])
        t1, t2 = as_float(c1["t"]).ravel(), as_float(c2["t"]).ravel()
        R, t = R2 @ R1.T, R2 @ (t1 - t2)  # def-Rrel, def-trel
        E = ref.skew(t) @ R  # impl-def-E
        n1 = np.c_[x1, np.ones(len(x1))] @ np.linalg.inv(as_float(c1["K_pixels"])).T
        n2 = np.c_[x2, np.ones(len(x2))] @ np.linalg.inv(as_float(c2["K_pixels"])).T
        inliers, R_cv, t_cv, _ = cv2.recoverPose(E, n1[:, :2] / n1[:, 2:], n2[:, :2] / n2[:, 2:])
        if name == "short-baseline":
            # recoverPose drops points more than distanceThresh = 50 baselines away: these are about 10^6 away
            assert inliers == 0, f"{name}: recoverPose kept {inliers} points; the page says it rejects all of them"
            continue
        assert inliers == len(x1), f"{name}: cheirality rejected {len(x1) - inliers} points"
        assert np.abs(R_cv - R).max() <= 1e-9, f"{name}: recoverPose R differs from R2 R1^T"
        assert np.abs(t_cv.ravel() - t / np.linalg.norm(t)).max() <= 1e-9, (
            f"{name}: recoverPose t is not +R2 (t1 - t2)/|.|"
        )


def test_opencv_silently_returns_an_F_for_coincident_centres():
    _, values, x1, _, _ = correspondences("general")
    c1, c2 = values["cameras"]
    H = as_float(c2["K_pixels"] * c2["R"] * (c1["K_pixels"] * c1["R"]).inv())  # same centre: x2 = H x1
    h = np.c_[x1, np.ones(len(x1))] @ H.T
    x2 = h[:, :2] / h[:, 2:]
    F_cv, _ = cv2.findFundamentalMat(x1, x2, cv2.FM_8POINT)
    assert F_cv is not None and F_cv.shape == (3, 3), "OpenCV now refuses this input; update the page"
    assert np.abs(ref.algebraic_residual(F_cv, x1, x2)).max() < 1e-3, "OpenCV's F fits the rotation-only data"
    Q1 = as_float(c1["K_pixels"] * c1["R"])
    Q2 = as_float(c2["K_pixels"] * c2["R"])
    t = as_float(c1["t"]).ravel()
    with pytest.raises(ref.DegenerateError):
        ref.fundamental_from_cameras(Q1, t, Q2, t.copy())
