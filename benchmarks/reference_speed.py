"""Benchmark the NumPy reference on 10^6 float64 correspondences, against OpenCV, in one run.

Run with ``.venv/bin/python benchmarks/reference_speed.py [--n 1000000] [--runs 15]``.
BLAS and OpenCV are pinned to one thread before NumPy is imported; medians are
reported. Nothing here is a test: timings vary with the machine and its load.
It also prints the digits lost by computing p21 as q2 - H12 q1 instead of
Q2 (t1 - t2) at world coordinates near 5e6 (the test vector pair 'far'), against
the exact value for the rounded inputs, and both forms' error against the true F.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import math  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from fractions import Fraction  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from reference import epipolar as ref  # noqa: E402


def correspondences(n: int):
    """Return F (pixels) and n noisy correspondences of the 'general' test vector's cameras."""
    import json

    doc = json.loads((ROOT / "docs" / "vectors" / "epipolar-vectors.json").read_text())
    pair = next(p for p in doc["pairs"] if p["name"] == "general")
    F = np.array(pair["F_pixels_float"])
    rng = np.random.default_rng(0)
    x1 = rng.uniform([0, 0], [639, 479], size=(n, 2))
    lines = ref.epipolar_lines(F, x1)
    along = np.c_[-lines[:, 1], lines[:, 0]]  # walk along the line from its foot, then add 1 px of noise
    foot = -lines[:, 2:3] * lines[:, :2]
    x2 = foot + along * rng.uniform(-400, 400, size=(n, 1)) + rng.normal(0, 1, size=(n, 2))
    return F, np.ascontiguousarray(x1), np.ascontiguousarray(x2)


def digits_lost() -> tuple[float, float]:
    import json

    doc = json.loads((ROOT / "docs" / "vectors" / "epipolar-vectors.json").read_text())
    pair = next(p for p in doc["pairs"] if p["name"] == "far")
    c1, c2 = pair["cameras"]
    Q1, Q2 = (np.array([[float(Fraction(x)) for x in row] for row in c["Q"]]) for c in (c1, c2))
    t1, t2 = (np.array([float(Fraction(x)) for x in c["t"]]) for c in (c1, c2))
    exact_in = [np.array([Fraction(x) for x in a.reshape(-1)], dtype=object).reshape(a.shape) for a in (Q2, t1, t2)]
    exact = np.array(exact_in[0] @ (exact_in[1] - exact_in[2]), dtype=float)
    good = Q2 @ (t1 - t2)
    naive = -Q2 @ t2 - (Q2 @ np.linalg.inv(Q1)) @ (-Q1 @ t1)
    return tuple(float(np.linalg.norm(x - exact) / np.linalg.norm(exact)) for x in (good, naive))


def error_against_true_F() -> tuple[float, float]:
    """Return the relative errors of the float F of 'far' against the exact F at the published rationals."""
    import json

    doc = json.loads((ROOT / "docs" / "vectors" / "epipolar-vectors.json").read_text())
    pair = next(p for p in doc["pairs"] if p["name"] == "far")
    true_F = np.array([[Fraction(x) for x in row] for row in pair["F"]], dtype=object)
    c1, c2 = pair["cameras"]
    Q1, Q2 = (np.array([[float(Fraction(x)) for x in row] for row in c["Q"]]) for c in (c1, c2))
    t1, t2 = (np.array([float(Fraction(x)) for x in c["t"]]) for c in (c1, c2))
    good = ref.fundamental_from_cameras(Q1, t1, Q2, t2)
    column = ref.skew(-Q2 @ t2 - (Q2 @ np.linalg.inv(Q1)) @ (-Q1 @ t1)) @ Q2 @ np.linalg.inv(Q1)

    def rel(F) -> float:
        d = np.array([Fraction(x) for x in F.reshape(-1)], dtype=object).reshape(3, 3) - true_F
        return math.sqrt(float((d * d).sum()) / float((true_F * true_F).sum()))

    return rel(good), rel(column)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--n", type=int, default=1_000_000)
    parser.add_argument("--runs", type=int, default=15)
    args = parser.parse_args()
    import cv2

    cv2.setNumThreads(1)
    F, x1, x2 = correspondences(args.n)
    pts1 = x1.reshape(-1, 1, 2)

    def opencv_one_sided():
        lines = cv2.computeCorrespondEpilines(pts1, 1, F).reshape(-1, 3)
        return ref.point_line_distance(lines, x2)

    def opencv_both():
        l2 = cv2.computeCorrespondEpilines(pts1, 1, F).reshape(-1, 3)
        l1 = cv2.computeCorrespondEpilines(x2.reshape(-1, 1, 2), 2, F).reshape(-1, 3)
        return ref.point_line_distance(l2, x2) ** 2 + ref.point_line_distance(l1, x1) ** 2

    rows = [
        ("sampson_distance", lambda: ref.sampson_distance(F, x1, x2), 60.0),
        ("algebraic_residual", lambda: ref.algebraic_residual(F, x1, x2), 25.0),
        ("symmetric_epipolar_distance", lambda: ref.symmetric_epipolar_distance(F, x1, x2), None),
        ("epipolar_lines (which=1)", lambda: ref.epipolar_lines(F, x1), None),
        ("OpenCV computeCorrespondEpilines + point-line distance", opencv_one_sided, None),
        ("OpenCV, both images (symmetric)", opencv_both, None),
    ]
    print(
        f"n = {args.n}, runs = {args.runs}, cores = {os.cpu_count()}, BLAS threads pinned to 1, cv2.getNumThreads() = {cv2.getNumThreads()}"
    )
    print(f"numpy {np.__version__}, opencv {cv2.__version__}, load average {os.getloadavg()[0]:.1f}")
    times: dict[str, list[float]] = {name: [] for name, _, _ in rows}
    for fn in (r[1] for r in rows):
        fn()  # warm up
    for _ in range(args.runs):  # interleaved, so that a burst of load hits every row alike
        for name, fn, _ in rows:
            start = time.perf_counter()
            fn()
            times[name].append((time.perf_counter() - start) * 1e3)
    medians = {}
    for name, _, budget in rows:
        med = statistics.median(times[name])
        medians[name] = med
        note = f"  (budget {budget:.0f} ms: {'ok' if med <= budget else 'OVER'})" if budget else ""
        print(f"{name:58s} median {med:7.2f} ms  min {min(times[name]):7.2f}{note}")
    cv = medians["OpenCV computeCorrespondEpilines + point-line distance"]
    both = medians["OpenCV, both images (symmetric)"]
    print(f"ratio OpenCV one-sided / reference Sampson: {cv / medians['sampson_distance']:.2f}x")
    print(f"ratio OpenCV both images / reference symmetric: {both / medians['symmetric_epipolar_distance']:.2f}x")
    good, naive = digits_lost()
    lost = math.log10(naive / np.finfo(float).eps)
    print(
        f"p21 near 5e6, relative error: Q2 (t1 - t2) {good:.1e}, q2 - H12 q1 {naive:.1e}: {lost:.1f} digits lost against machine epsilon"
    )
    good, naive = error_against_true_F()
    print(
        f"F near 5e6 against the true F (exact rationals, not doubles): difference form {good:.1e}, column form {naive:.1e}"
    )


if __name__ == "__main__":
    main()
