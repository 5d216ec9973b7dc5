"""Exact test vectors, generated from the model (the derivations' own definitions).

Each camera pair is given by rational quaternions, centres and sensor numbers.
Every published number is computed by substituting those rationals into the
SymPy definitions the checker proved (def-R, def-K, def-F, def-e1, impl-def-F-px,
impl-def-P-px, impl-def-r, impl-def-sampson, ...), so it is exact. The files are committed and
``tests/test_reference.py`` regenerates them and requires byte equality.

Regenerate with ``.venv/bin/python -m reference.vectors --write``.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
from dataclasses import dataclass
from fractions import Fraction
from functools import cache
from pathlib import Path

from sympy import ImmutableMatrix, MatMul, Rational

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "vectors"
FIGURE = ROOT / "docs" / "assets" / "implementers" / "figure-data.js"
TABLE = ROOT / "docs" / "vectors" / "table.md"
FIGURE_PAIR = "general"

R_ = Rational


@dataclass(frozen=True)
class Camera:
    """One camera: a quaternion (unnormalised), a centre, focal length and pixel sizes, sensor size and principal point."""

    quaternion: tuple
    centre: tuple
    focal: Rational = R_(8)
    pixel_width: Rational = R_(1, 100)
    pixel_height: Rational = R_(1, 100)
    width: int = 640
    height: int = 480
    principal: tuple | None = None  # pixels; None: the sensor's centre, ((N - 1)/2, (H - 1)/2)

    def pp(self):
        return self.principal or (R_(self.width - 1, 2), R_(self.height - 1, 2))


@dataclass(frozen=True)
class Pair:
    name: str
    description: str
    cameras: tuple
    short: str  # a few words for the page's table
    scene: tuple  # scene points, world coordinates
    offsets: tuple = ((R_(1, 2), R_(-1, 3)), (R_(-2), R_(1)), (R_(0), R_(3, 2)))  # pixel offsets added to x2


def _grid(origin, depth):
    ox, oy, oz = origin
    pts = [(-1, -1, 0), (1, -1, 1), (1, 1, 0), (-1, 1, 1), (0, 0, R_(1, 2)), (R_(1, 2), -R_(1, 2), 2), (-R_(1, 3), R_(2, 3), -R_(1, 2)), (R_(3, 4), R_(1, 4), R_(3, 2))]
    return tuple((ox + R_(x), oy + R_(y), oz + depth + R_(z)) for x, y, z in pts)


FAR = 5_000_000
PAIRS = (
    Pair(
        "general",
        "a general pair: both cameras turned, a baseline with all three components",
        (Camera((1, 0, 0, 0), (0, 0, 0)), Camera((20, 1, -3, 1), (1, R_(1, 5), R_(1, 10)))),
        "general pair",
        _grid((0, 0, 0), 7),
    ),
    Pair(
        "alpha",
        "non-square pixels in camera 2 (alpha = 4/5)",
        (Camera((1, 0, 0, 0), (0, 0, 0)), Camera((20, -1, -2, 0), (R_(4, 5), 0, R_(1, 5)), pixel_height=R_(1, 80))),
        "alpha of 4/5 in camera 2",
        _grid((0, 0, 0), 7),
    ),
    Pair(
        "offset",
        "principal points away from the sensor's centre",
        (Camera((1, 0, 0, 0), (0, 0, 0), principal=(R_(300), R_(260))), Camera((20, 1, -2, 0), (1, 0, R_(1, 5)), principal=(R_(350), R_(220)))),
        "offset principal points",
        _grid((0, 0, 0), 7),
    ),
    Pair(
        "convergent",
        "optical axes that meet at the origin, so F_33 = 0 in centred coordinates",
        (Camera((3, 0, 1, 0), (-3, 0, -4)), Camera((3, 0, -1, 0), (3, 0, -4))),
        "axes meet, so the centred F_33 is 0",
        _grid((0, 0, -1), 1),
    ),
    Pair(
        "sideways",
        "a baseline perpendicular to both optical axes: both epipoles at infinity (e_3 = 0)",
        (Camera((1, 0, 0, 0), (0, 0, 0)), Camera((1, 0, 0, 0), (1, 0, 0))),
        "both epipoles at infinity",
        _grid((0, 0, 0), 7),
    ),
    Pair(
        "far",
        "near-degenerate in floating point: centres near 5e6, a baseline of 1",
        (Camera((1, 0, 0, 0), (FAR, FAR, FAR)), Camera((40, 1, -1, 1), (FAR + 1, FAR + R_(1, 5), FAR + R_(1, 10)))),
        "centres near 5e6",
        _grid((FAR, FAR, FAR), 7),
    ),
    Pair(
        "short-baseline",
        "near-degenerate: a baseline of 1e-6 of the depth",
        (Camera((1, 0, 0, 0), (0, 0, 0)), Camera((1, 0, 0, 0), (R_(7, 1_000_000), R_(3, 1_000_000), R_(2, 1_000_000)))),
        "baseline 1e-6 of the depth",
        _grid((0, 0, 0), 7),
    ),
)


@cache
def _model():
    """The library and its explicit, fully expanded expressions (computed once)."""
    from derivations import ch1_pinhole as pinhole
    from derivations import ch2_fundamental as two
    from derivations import ch4_second_method as second
    from derivations import ch5_epipolar as epi
    from derivations import ch7_implementation as impl
    from litproof import Library

    library = Library.from_package("derivations")
    return library, pinhole, two, second, epi, impl


def _leaves(values):
    """Map each leaf to its value: a matrix symbol's free components to the entries."""
    from litproof import free_components

    out = {}
    for leaf, value in values.items():
        if getattr(leaf, "is_Symbol", False):
            out[leaf] = value
        else:
            out.update(dict(zip(free_components(leaf), ImmutableMatrix(value), strict=True)))
    return out


def _substituted(expr, rule):
    """Return ``expr.xreplace(rule)``, rebuilding each distinct subexpression once.

    The expanded definitions share their subexpressions many times over (every entry of F
    holds the same products), and ``xreplace`` walks each occurrence anew.
    """
    from sympy import Basic
    from sympy.matrices import MatrixBase

    memo = {}

    def image(e):
        if e in rule:
            return rule[e]
        if e not in memo:
            args = [image(a) if isinstance(a, Basic) else a for a in e.args]
            memo[e] = e.func(*args) if any(n is not a for n, a in zip(args, e.args, strict=True)) else e
        return memo[e]

    if isinstance(expr, MatrixBase):  # what MatrixBase.xreplace does: entry by entry
        return ImmutableMatrix(expr.rows, expr.cols, [image(e) for e in expr])
    return image(expr)


@cache
def _explicit(expr, keep: frozenset):
    """Return ``expr`` expanded through its definitions (once per expression: every row re-uses it)."""
    from litproof import expand

    return expand(_model()[0], expr, keep)


def model_value(expr, values, keep=()):
    """Return ``expr`` expanded through its definitions and evaluated exactly at ``values``."""
    out = _substituted(_explicit(expr, frozenset(keep)), _leaves(values))
    return ImmutableMatrix(out).applyfunc(lambda e: e.doit()) if hasattr(out, "shape") else out.doit()


def camera_values(cam: Camera):
    """Return the exact R, K (centred), A (pixel map), K in pixels and Q = K R of one camera."""
    _, pinhole, _, _, _, impl = _model()
    point = {pinhole.qw: R_(cam.quaternion[0]), pinhole.qx: R_(cam.quaternion[1]), pinhole.qy: R_(cam.quaternion[2]), pinhole.qz: R_(cam.quaternion[3])}
    optics = {pinhole.l: cam.focal, pinhole.ue: cam.pixel_width, pinhole.ve: cam.pixel_height, pinhole.N: R_(cam.width)}
    R = model_value(pinhole.R, point)
    K = model_value(pinhole.K, optics)
    cx, cy = cam.pp()
    pixels = {pinhole.N: R_(cam.width), impl.cx: cx, impl.cy: cy}
    A = model_value(impl.A, pixels)
    Kpx = model_value(MatMul(impl.A, pinhole.K), {**optics, **pixels})  # impl-K-pixels
    t = ImmutableMatrix([R_(x) for x in cam.centre])
    P_px = model_value(impl.P_px, {**point, **optics, **pixels, pinhole.t: t})  # impl-def-P-px = K_pixels (R | tvec)
    return {"R": R, "K": K, "A": A, "K_pixels": Kpx, "Q": K * R, "t": t, "P_pixels": P_px}


@cache
def pair_values(pair: Pair) -> dict:
    """Return every published quantity of one pair, exactly (computed once per pair; treat it as read-only)."""
    _, pinhole, two, second, epi, impl = _model()
    c1, c2 = (camera_values(c) for c in pair.cameras)
    cams = {two.Q1: c1["Q"], two.t1: c1["t"], two.Q2: c2["Q"], two.t2: c2["t"]}
    F = model_value(second.F, cams)
    e1, e2 = model_value(epi.e1, cams), model_value(epi.e2, cams)
    F_px = model_value(impl.F_px, {**cams, impl.A1: c1["A"], impl.A2: c2["A"]})
    out = {"F": F, "F_pixels": F_px, "e1": e1, "e2": e2, "e1_pixels": c1["A"] * e1, "e2_pixels": c2["A"] * e2}
    rows = []
    for s in pair.scene:
        s = ImmutableMatrix(s)
        u = []
        for cam in (c1, c2):
            h = cam["Q"] * (s - cam["t"])
            assert h[2] > 0, f"{pair.name}: a scene point is behind a camera"
            u.append(h / h[2])
        x = [c1["A"] * u[0], c2["A"] * u[1]]
        for xi, spec in zip(x, pair.cameras, strict=True):
            assert -R_(1, 2) <= xi[0] <= spec.width - R_(1, 2) and -R_(1, 2) <= xi[1] <= spec.height - R_(1, 2), f"{pair.name}: {list(xi)} is off the sensor"
        rows.append({"kind": "exact", "scene": s, "u1": u[0], "u2": u[1], "x1": x[0], "x2": x[1]})
    for (dx, dy), base in zip(pair.offsets, rows, strict=False):
        x2 = base["x2"] + ImmutableMatrix([dx, dy, 0])
        rows.append({"kind": "perturbed", "scene": base["scene"], "u1": base["u1"], "u2": None, "x1": base["x1"], "x2": x2})
    for row in rows:
        at = {impl.F_px: F_px, two.u1: row["x1"], two.u2: row["x2"]}
        row["residual"] = _residual_px(at)
        row["sampson"] = _sampson_px(at)
        row["symmetric"] = _symmetric_px(at)
    out["correspondences"] = rows
    out["cameras"] = (c1, c2)
    return out


#: how many correspondences per pair the OpenCV cross-checks use (published in epipolar-opencv-points.csv)
OPENCV_POINTS = 60


@cache
def opencv_points(pair: Pair, count: int = OPENCV_POINTS) -> tuple:
    """Return ``count`` exact (scene point, x1, x2) of the pair: seeded scene points near its scene, on both sensors.

    Each scene point is the mean of the pair's scene plus offsets of k/100, k drawn from
    ``random.Random(pair.name)``; it is kept when it is in front of both cameras and both
    images fall within the pixel centres [0, N - 1] x [0, H - 1]. Its pixels are
    P_pixels (s; 1) (impl-def-P-px), dehomogenised, in exact Fractions.
    """
    import random

    values = pair_values(pair)
    rng = random.Random(pair.name)
    centre = [sum(Fraction(str(s[i])) for s in pair.scene) / len(pair.scene) for i in range(3)]
    cams = [[[Fraction(str(x)) for x in row] for row in cam["P_pixels"].tolist()] for cam in values["cameras"]]
    out = []
    while len(out) < count:
        s = [c + Fraction(rng.randint(-300, 300), 100) for c in centre]
        xs = []
        for P, spec in zip(cams, pair.cameras, strict=True):
            h = [row[0] * s[0] + row[1] * s[1] + row[2] * s[2] + row[3] for row in P]
            if h[2] <= 0:
                break
            x = (h[0] / h[2], h[1] / h[2])
            if not (0 <= x[0] <= spec.width - 1 and 0 <= x[1] <= spec.height - 1):
                break
            xs.append(x)
        if len(xs) == 2:
            out.append((tuple(s), xs[0], xs[1]))
    return tuple(out)


def _residual_px(at):
    _, _, _, second, _, impl = _model()
    return model_value(impl.r, {second.F: at[impl.F_px], **{k: v for k, v in at.items() if k is not impl.F_px}}, keep=[second.F])


def _sampson_px(at):
    _, _, _, second, _, impl = _model()
    return model_value(impl.sampson, {second.F: at[impl.F_px], **{k: v for k, v in at.items() if k is not impl.F_px}}, keep=[second.F])


def _symmetric_px(at):
    _, _, _, second, _, impl = _model()
    return model_value(impl.symmetric, {second.F: at[impl.F_px], **{k: v for k, v in at.items() if k is not impl.F_px}}, keep=[second.F])


# -- writing -------------------------------------------------------------------------------


def _exact(x) -> str:
    q = Fraction(int(x.p), int(x.q)) if isinstance(x, Rational) else Fraction(str(x))
    return str(q)


def _float(x) -> float:
    return float(Fraction(_exact(x)))


def _matrix(m, f):
    m = ImmutableMatrix(m)
    if m.cols == 1:
        return [f(v) for v in m]
    return [[f(m[i, j]) for j in range(m.cols)] for i in range(m.rows)]


def _both(key, m, out):
    out[key] = _matrix(m, _exact)
    out[key + "_float"] = _matrix(m, _float)


def document() -> dict:
    """Return the whole set of vectors as a JSON-ready dict."""
    pairs = []
    for pair in PAIRS:
        v = pair_values(pair)
        cams = []
        for spec, cam in zip(pair.cameras, v["cameras"], strict=True):
            entry = {"quaternion": [_exact(R_(x)) for x in spec.quaternion], "width": spec.width, "height": spec.height}
            entry["centred"] = spec.principal is None
            for key in ("R", "t", "K", "A", "K_pixels", "Q"):
                entry[key] = _matrix(cam[key], _exact)
            entry["tvec"] = _matrix(-cam["R"] * cam["t"], _exact)
            _both("P_pixels", cam["P_pixels"], entry)
            cams.append(entry)
        item = {"name": pair.name, "description": pair.description, "short": pair.short, "cameras": cams}
        for key in ("F", "F_pixels", "e1", "e2", "e1_pixels", "e2_pixels"):
            _both(key, v[key], item)
        rows = []
        for row in v["correspondences"]:
            r = {"kind": row["kind"], "scene": _matrix(row["scene"], _exact)}
            for key in ("x1", "x2"):
                _both(key, row[key][:2, 0], r)
            for key in ("residual", "sampson", "symmetric"):
                r[key] = _exact(row[key])
                r[key + "_float"] = _float(row[key])
            rows.append(r)
        item["correspondences"] = rows
        pairs.append(item)
    return {
        "about": "Exact test vectors for the fundamental matrix, generated from the checked model. Exact numbers are strings p/q; *_float are the nearest doubles.",
        "conventions": {
            "constraint": "x2^T F x1 = 0, as OpenCV findFundamentalMat(pts1, pts2)",
            "F": "centred coordinates: F = [Q2 (t1 - t2)]x Q2 Q1^-1 with Q = K R",
            "pixels": "x = N u + c_x, y = N v + c_y, with N the image width in pixels for both; A = (N, 0, c_x; 0, N, c_y; 0, 0, 1); "
            "a centred sensor (centred: true) has c_x = (N - 1)/2, c_y = (H - 1)/2, H the height in pixels: OpenCV puts pixel "
            "centres at integers",
            "relative": "the relative pose from camera 1 to camera 2: R = R2 R1^T, t = R2 (t1 - t2); E = [t]x R, and F = det(K2) "
            "K2^-T E K1^-1 (the site's F is det(K2) times the textbook form)",
            "F_pixels": "A2^-T F A1^-1, pixels x = N u + c_x, y = N v + c_y, rows downward (A maps centred coordinates to pixels); "
            "the site's formula applied to the pixel cameras, [P2_pixels (c1; 1)]x Q2_pixels Q1_pixels^-1, is det(A2) F_pixels",
            "camera": "quaternion (w, x, y, z), not normalised: R is the transpose of its rotation matrix, so R has rows i, j, k "
            "(camera axes in world coordinates); rvec = Rodrigues(R); t is the centre; tvec = -R t; Q = K R; K_pixels = A K; "
            "P_pixels = K_pixels (R | tvec)",
            "epipoles": "e1 = Q1 (t2 - t1), the image of centre 2 in camera 1, and e2 = Q2 (t1 - t2), the image of centre 1 in camera 2, "
            "with these signs and not normalised; e1_pixels = A1 e1, e2_pixels = A2 e2; F e1 = 0, F^T e2 = 0",
            "distances": "squared, in pixels^2, for the pixel points and F_pixels: residual = x2^T F_pixels x1, Sampson (HZ 11.9), symmetric (HZ 11.10)",
        },
        "pairs": pairs,
    }


def json_text(doc: dict) -> str:
    return json.dumps(doc, indent=1, sort_keys=False) + "\n"


def correspondences_csv(doc: dict) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(
        [
            "pair",
            "index",
            "kind",
            "x1",
            "y1",
            "x2",
            "y2",
            "residual",
            "sampson",
            "symmetric",
            "x1_float",
            "y1_float",
            "x2_float",
            "y2_float",
            "residual_float",
            "sampson_float",
            "symmetric_float",
        ]
    )
    for pair in doc["pairs"]:
        for n, r in enumerate(pair["correspondences"]):
            w.writerow(
                [
                    pair["name"],
                    n,
                    r["kind"],
                    *r["x1"],
                    *r["x2"],
                    r["residual"],
                    r["sampson"],
                    r["symmetric"],
                    *r["x1_float"],
                    *r["x2_float"],
                    r["residual_float"],
                    r["sampson_float"],
                    r["symmetric_float"],
                ]
            )
    return buf.getvalue()


def matrices_csv(doc: dict) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["pair", "quantity", "exact (row by row)", "float (row by row)"])
    for pair in doc["pairs"]:
        for key in ("F", "F_pixels", "e1", "e2", "e1_pixels", "e2_pixels"):
            flat = [x for row in pair[key] for x in (row if isinstance(row, list) else [row])]
            flat_f = [x for row in pair[key + "_float"] for x in (row if isinstance(row, list) else [row])]
            w.writerow([pair["name"], key, " ".join(flat), " ".join(repr(x) for x in flat_f)])
        for n, cam in enumerate(pair["cameras"], start=1):
            for key in ("K_pixels", "R", "t", "tvec"):
                flat = [x for row in cam[key] for x in (row if isinstance(row, list) else [row])]
                w.writerow([pair["name"], f"camera {n} {key}", " ".join(flat), " ".join(repr(float(Fraction(x))) for x in flat)])
    return buf.getvalue()


def opencv_points_csv() -> str:
    """Return the OpenCV cross-checks' correspondences: exact scene points and pixels, and the nearest doubles."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["pair", "index", "X", "Y", "Z", "x1", "y1", "x2", "y2", "x1_float", "y1_float", "x2_float", "y2_float"])
    for pair in PAIRS:
        for n, (s, x1, x2) in enumerate(opencv_points(pair)):
            pixels = [*x1, *x2]
            w.writerow([pair.name, n, *(str(v) for v in s), *(str(v) for v in pixels), *(repr(float(v)) for v in pixels)])
    return buf.getvalue()


def _g(x: float) -> str:
    return f"{x:.6g}"


def _epipole(e) -> str:
    if e[2] == 0:
        return "at infinity, direction (" + ", ".join(_g(v) for v in e[:2]) + ")"
    return "(" + ", ".join(_g(v / e[2]) for v in e[:2]) + ")"


def table_md(doc: dict) -> str:
    lines = [
        "| pair | what it exercises | e1 (pixels) | e2 (pixels) | centred F_33 | squared Sampson distance of the moved points (pixels squared) |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for pair in doc["pairs"]:
        moved = [r for r in pair["correspondences"] if r["kind"] == "perturbed"]
        res = ", ".join(_g(r["sampson_float"]) for r in moved)  # squared, as in the JSON and OpenCV's sampsonDistance
        f33 = pair["F"][2][2] if len(pair["F"][2][2]) < 18 else _g(pair["F_float"][2][2])
        e1, e2 = _epipole(pair["e1_pixels_float"]), _epipole(pair["e2_pixels_float"])
        lines.append(f"| `{pair['name']}` | {pair['short']} | {e1} | {e2} | `{f33}` | {res} |")
    return "\n".join(lines) + "\n"


def figure_js(doc: dict) -> str:
    pair = next(p for p in doc["pairs"] if p["name"] == FIGURE_PAIR)
    data = {
        "pair": pair["name"],
        "F": pair["F_pixels_float"],
        "sizes": [[c["width"], c["height"]] for c in pair["cameras"]],
        "x1": [r["x1_float"] for r in pair["correspondences"] if r["kind"] == "exact"],
        "x2": [r["x2_float"] for r in pair["correspondences"] if r["kind"] == "exact"],
        "e1": pair["e1_pixels_float"],
        "e2": pair["e2_pixels_float"],
    }
    return "// Generated by reference/vectors.py from the checked model; do not edit.\nwindow.litproofEpipolarData = " + json.dumps(data) + ";\n"


def outputs() -> dict[Path, str]:
    """Return every generated file and its text."""
    doc = document()
    return {
        OUT / "epipolar-vectors.json": json_text(doc),
        OUT / "epipolar-correspondences.csv": correspondences_csv(doc),
        OUT / "epipolar-matrices.csv": matrices_csv(doc),
        OUT / "epipolar-opencv-points.csv": opencv_points_csv(),
        TABLE: table_md(doc),
        FIGURE: figure_js(doc),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--write", action="store_true", help="write the files (default: only report which differ)")
    args = parser.parse_args()
    stale = []
    for path, text in outputs().items():
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            stale.append(path)
            if args.write:
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_text(text, encoding="utf-8")
    for path in stale:
        print(("wrote " if args.write else "stale: ") + str(path.relative_to(ROOT)))
    if stale and not args.write:
        raise SystemExit(1)


if __name__ == "__main__":
    main()
