"""The published test vectors, re-derived from their stated conventions alone.

Written from the conventions the JSON file and the implementers' page state, not
from the generator: nothing here imports ``reference/``. Every published file is
read as an implementer downloads it, and every number is recomputed with exact
``fractions.Fraction`` arithmetic (OpenCV for the float path) from the other
published numbers:

* a camera is ``R`` (rows: the camera axes; the transpose of the unit quaternion's
  rotation matrix), its centre ``t``, ``tvec = -R t``, ``Q = K R``, ``K_pixels = A K``
  and ``P_pixels = K_pixels (R | tvec)``; every scene point projects through
  ``P_pixels`` to its published pixel, exactly;
* ``F = [Q2 (t1 - t2)]x Q2 Q1^-1`` and ``F_pixels = A2^-T F A1^-1``;
* the epipoles, with their sign: ``e1 = Q1 (t2 - t1)``, ``e2 = Q2 (t1 - t2)``,
  ``e_pixels = A e``; ``F e1 = 0`` and ``F^T e2 = 0``;
* ``residual = x2^T F_pixels x1``, the squared Sampson and symmetric distances;
* every ``*_float`` is the nearest double of its exact value; the CSV files, the
  page's table and the figure's data say what the JSON says.

A failure names the JSON path (``pairs[3].cameras[1].P_pixels[2][1]``), the pair,
the value the convention gives and the value published, one line each.
"""

from __future__ import annotations

import contextlib
import csv
import json
import math
import re
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
VECTORS = ROOT / "docs" / "vectors"
JSON = VECTORS / "epipolar-vectors.json"
DOC = json.loads(JSON.read_text(encoding="utf-8"))
PAIRS = DOC["pairs"]
#: how many findings a failure lists before it says how many more there are
SHOWN = 12


# -- located findings --------------------------------------------------------------------


class Findings:
    """Collect every mismatch with its JSON path; fail once, listing them, with no traceback."""

    def __init__(self, file: str = "docs/vectors/epipolar-vectors.json") -> None:
        self.file = file
        self.lines: list[str] = []
        self.compared = 0

    def equal(self, path: str, found, expected, rule: str, derived: bool = False) -> None:
        """Record a finding unless ``found == expected``; ``derived``: ``found`` is computed from the file's values."""
        self.compared += 1
        if found != expected:
            has = "the file's values give" if derived else "the file has"
            self.lines.append(f"{path}: {rule} gives {fmt(expected)}, {has} {fmt(found)}")

    def true(self, path: str, ok: bool, message: str) -> None:
        self.compared += 1
        if not ok:
            self.lines.append(f"{path}: {message}")

    @contextlib.contextmanager
    def reading(self, path: str):
        """Record a value the file holds that cannot be read (not p/q, a missing key) as a finding at ``path``."""
        try:
            yield
        except (ValueError, TypeError, KeyError, IndexError, ZeroDivisionError) as exc:
            self.compared += 1
            self.lines.append(f"{path}: cannot be read: {type(exc).__name__}: {exc}")

    def close(self) -> None:
        assert self.compared, "nothing was compared"  # a check that reads nothing cannot fail
        if self.lines:
            more = len(self.lines) - SHOWN
            listed = "\n".join("  " + line for line in self.lines[:SHOWN])
            tail = f"\n  ... and {more} more" if more > 0 else ""
            pytest.fail(
                f"{self.file}: {len(self.lines)} of {self.compared} values break the stated conventions:"
                f"\n{listed}{tail}",
                pytrace=False,
            )


def fmt(x) -> str:
    if isinstance(x, Fraction):
        return f"{x} (~{float(x):.17g})"
    return repr(x)


def where(n: int, *keys) -> str:
    """Return the JSON path of ``pairs[n]`` and its keys, with the pair's name: ``pairs[3] (convergent).F[0][1]``."""
    out = f"pairs[{n}] ({PAIRS[n]['name']})"
    for k in keys:
        out += f"[{k}]" if isinstance(k, int) else f".{k}"
    return out


# -- exact 3x3 algebra on Fractions, written here (not the reference's) ------------------


def q(x) -> Fraction:
    return Fraction(x)


def mat(rows) -> np.ndarray:
    """Return a published matrix or vector as an object array of Fractions."""
    return np.array(
        [[q(x) for x in r] for r in rows] if isinstance(rows[0], list) else [q(x) for x in rows], dtype=object
    )


def det3(m: np.ndarray):
    return (
        m[0, 0] * (m[1, 1] * m[2, 2] - m[1, 2] * m[2, 1])
        - m[0, 1] * (m[1, 0] * m[2, 2] - m[1, 2] * m[2, 0])
        + m[0, 2] * (m[1, 0] * m[2, 1] - m[1, 1] * m[2, 0])
    )


def inverse(m: np.ndarray) -> np.ndarray:
    cof = np.array(
        [
            [
                m[(i + 1) % 3, (j + 1) % 3] * m[(i + 2) % 3, (j + 2) % 3]
                - m[(i + 1) % 3, (j + 2) % 3] * m[(i + 2) % 3, (j + 1) % 3]
                for j in range(3)
            ]
            for i in range(3)
        ],
        dtype=object,
    )
    det = sum(m[0, j] * cof[0, j] for j in range(3))
    return cof.T / det


def cross_matrix(a) -> np.ndarray:
    z = Fraction(0)
    return np.array([[z, -a[2], a[1]], [a[2], z, -a[0]], [-a[1], a[0], z]], dtype=object)


def quaternion_rotation(w, x, y, z) -> np.ndarray:
    """The rotation matrix of the unit quaternion (w, x, y, z)/|.|, columns the images of the axes."""
    n = w * w + x * x + y * y + z * z
    return (
        np.array(
            [
                [w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
                [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
                [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z],
            ],
            dtype=object,
        )
        / n
    )


def compare(found: Findings, path: str, published, expected: np.ndarray, rule: str) -> None:
    """Compare a published matrix or vector (strings p/q, or exact values derived from the file's) entry by entry."""
    derived = isinstance(published, np.ndarray)
    got = published if derived else mat(published)
    if got.shape != expected.shape:
        found.true(path, False, f"{rule} has shape {expected.shape}, the file has {got.shape}")
        return
    for index in np.ndindex(expected.shape):
        found.equal(path + "".join(f"[{i}]" for i in index), got[index], expected[index], rule, derived)


def homogeneous(point) -> np.ndarray:
    return np.array([*[q(x) for x in point], Fraction(1)], dtype=object)


def cameras(n: int):
    return [
        {k: mat(v) for k, v in cam.items() if k in ("R", "t", "K", "A", "K_pixels", "Q", "tvec", "P_pixels")}
        for cam in PAIRS[n]["cameras"]
    ]


# -- the tests -------------------------------------------------------------------------------


def test_the_file_states_the_conventions_this_test_checks():
    stated = DOC["conventions"]
    found = Findings()
    for key, words in (
        ("camera", "P_pixels = K_pixels (R | tvec)"),
        ("camera", "tvec = -R t"),
        ("F", "F = [Q2 (t1 - t2)]x Q2 Q1^-1"),
        ("F_pixels", "A2^-T F A1^-1"),
        ("epipoles", "e1 = Q1 (t2 - t1)"),
        ("epipoles", "e2 = Q2 (t1 - t2)"),
        ("constraint", "x2^T F x1 = 0"),
        ("distances", "squared"),
        ("pixels", "N the image width in pixels for both"),
        ("pixels", "A = (N, 0, c_x; 0, N, c_y; 0, 0, 1)"),
        ("pixels", "c_x = (N - 1)/2, c_y = (H - 1)/2"),
        ("relative", "R = R2 R1^T, t = R2 (t1 - t2)"),
        ("relative", "E = [t]x R"),
        ("relative", "F = det(K2) K2^-T E K1^-1"),
    ):
        found.true(f"conventions.{key}", words in stated.get(key, ""), f"does not state {words!r}: {stated.get(key)!r}")
    found.close()


def test_cameras_are_built_as_the_conventions_state():
    found = Findings()
    for n, pair in enumerate(PAIRS):
        with found.reading(where(n)):
            for f, (cam, spec) in enumerate(zip(cameras(n), pair["cameras"], strict=True)):

                def at(key: str, n: int = n, f: int = f) -> str:
                    return where(n, "cameras", f, key)

                R = cam["R"]
                compare(
                    found,
                    at("R"),
                    spec["R"],
                    quaternion_rotation(*[q(x) for x in spec["quaternion"]]).T,
                    "the transpose of the quaternion's rotation",
                )
                compare(
                    found,
                    at("R") + " R^T",
                    R @ R.T,
                    np.eye(3, dtype=int).astype(object) * Fraction(1),
                    "R R^T = I",
                )
                compare(found, at("tvec"), spec["tvec"], -(R @ cam["t"]), "tvec = -R t")
                compare(found, at("Q"), spec["Q"], cam["K"] @ R, "Q = K R")
                compare(found, at("K_pixels"), spec["K_pixels"], cam["A"] @ cam["K"], "K_pixels = A K")
                expected_P = cam["K_pixels"] @ np.column_stack([R, cam["tvec"]])
                compare(found, at("P_pixels"), spec["P_pixels"], expected_P, "K_pixels (R | tvec)")
    found.close()


def test_the_pixel_maps_follow_the_sensor_sizes():
    """A = (N, 0, c_x; 0, N, c_y; 0, 0, 1), N the width; a centred sensor's c is ((N - 1)/2, (H - 1)/2)."""
    found = Findings()
    half = Fraction(1, 2)
    for n, pair in enumerate(PAIRS):
        with found.reading(where(n)):
            for f, (cam, spec) in enumerate(zip(cameras(n), pair["cameras"], strict=True)):
                at, A = where(n, "cameras", f, "A"), cam["A"]
                N, H = Fraction(spec["width"]), Fraction(spec["height"])
                c = (A[0, 2], A[1, 2])
                expected = np.array([[N, 0, c[0]], [0, N, c[1]], [0, 0, 1]], dtype=object) * Fraction(1)
                compare(found, at, spec["A"], expected, "A = (N, 0, c_x; 0, N, c_y; 0, 0, 1), N the width")
                if spec["centred"] is True:
                    found.equal(at + "[0][2]", c[0], (N - 1) / 2, "a centred sensor: c_x = (N - 1)/2")
                    found.equal(at + "[1][2]", c[1], (H - 1) / 2, "a centred sensor: c_y = (H - 1)/2")
                else:
                    found.true(at, spec["centred"] is False, f"centred is {spec['centred']!r}, not true or false")
                    inside = -half <= c[0] <= N - half and -half <= c[1] <= H - half
                    found.true(at, inside and c != ((N - 1) / 2, (H - 1) / 2), f"an off-centre c = {c} on {N} x {H}")
    found.close()


def test_the_relative_pose_and_the_essential_matrix_give_the_published_F():
    """R = R2 R1^T, t = R2 (t1 - t2), E = [t]x R: F = det(K2) K2^-T E K1^-1, exactly."""
    found = Findings()
    for n, pair in enumerate(PAIRS):
        with found.reading(where(n)):
            c1, c2 = cameras(n)
            R, t = c2["R"] @ c1["R"].T, c2["R"] @ (c1["t"] - c2["t"])
            E = cross_matrix(t) @ R
            F = det3(c2["K"]) * inverse(c2["K"]).T @ E @ inverse(c1["K"])
            compare(found, where(n, "F"), pair["F"], F, "det(K2) K2^-T [R2 (t1 - t2)]x R2 R1^T K1^-1")
    found.close()


TABLE_SPAN = re.compile(r"`([^`]*=[^`]*)`")


def test_the_implementers_table_types_only_the_conventions_the_file_states():
    """Every formula of the page's conventions table is one the vectors' conventions state, which the tests above
    check against every published number: a formula typed in the table alone is checked by nothing."""
    page = ROOT / "docs" / "implementers.md"
    stated = " ".join(" ".join(DOC["conventions"].values()).split())
    lines = page.read_text(encoding="utf-8").splitlines()
    start = lines.index("## The conventions at a glance")
    found = Findings(file="docs/implementers.md")
    for n, line in enumerate(lines[start:], start + 1):
        if n > start + 2 and not line.startswith("|"):
            break
        answer = line.split("|")[2] if line.count("|") > 3 else ""
        for m in TABLE_SPAN.finditer(answer):
            formula = " ".join(m.group(1).split())
            whole = re.compile(r"(?<![\w^/()\[\]-])" + re.escape(formula) + r"(?![\w^/()\[\]-])")  # not a part of one
            found.true(
                f"docs/implementers.md:{n}",
                whole.search(stated) is not None,
                f"the table types `{formula}`, which the conventions of {JSON.name} do not state",
            )
    found.close()


def test_scene_points_project_through_the_published_cameras_to_the_published_pixels():
    found = Findings()
    for n, pair in enumerate(PAIRS):
        with found.reading(where(n)):
            cams = cameras(n)
            for m, row in enumerate(pair["correspondences"]):
                s = homogeneous(row["scene"])
                for f, (cam, spec) in enumerate(zip(cams, pair["cameras"], strict=True)):
                    h = cam["P_pixels"] @ s
                    path = where(n, "correspondences", m, f"x{f + 1}")
                    found.true(
                        path,
                        h[2] > 0,
                        f"the scene point {row['scene']} is not in front of camera {f + 1} (depth {h[2]})",
                    )
                    x = h[:2] / h[2]
                    half = Fraction(1, 2)
                    on_sensor = -half <= x[0] <= spec["width"] - half and -half <= x[1] <= spec["height"] - half
                    found.true(path, on_sensor, f"projects off the sensor, to {[str(v) for v in x]}")
                    if f == 0 or row["kind"] == "exact":
                        compare(found, path, row[f"x{f + 1}"], x, f"P_pixels of camera {f + 1} times the scene point")
                    else:  # a moved point: off its exact image, by the published offset
                        found.true(path, list(mat(row["x2"])) != list(x), "a moved point sits on its exact image")
    found.close()


def test_fundamental_matrices_follow_from_the_published_cameras():
    found = Findings()
    for n, pair in enumerate(PAIRS):
        with found.reading(where(n)):
            c1, c2 = cameras(n)
            F = cross_matrix(c2["Q"] @ (c1["t"] - c2["t"])) @ c2["Q"] @ inverse(c1["Q"])
            compare(found, where(n, "F"), pair["F"], F, "[Q2 (t1 - t2)]x Q2 Q1^-1")
            compare(
                found,
                where(n, "F_pixels"),
                pair["F_pixels"],
                inverse(c2["A"]).T @ F @ inverse(c1["A"]),
                "A2^-T F A1^-1",
            )
            # the site's formula on the pixel cameras: [P2 (c1; 1)]x Q2 Q1^-1, with c1 = -Q1^-1 q1, is det(A2) F_pixels
            P1, P2 = c1["P_pixels"], c2["P_pixels"]
            centre_1 = np.array([*(-(inverse(P1[:, :3]) @ P1[:, 3])), Fraction(1)], dtype=object)
            from_P = cross_matrix(P2 @ centre_1) @ P2[:, :3] @ inverse(P1[:, :3])
            rule = "[P2 c1]x Q2 Q1^-1 / det(A2), from P_pixels"
            compare(found, where(n, "F_pixels"), pair["F_pixels"], from_P / det3(c2["A"]), rule)
            found.equal(where(n, "F_pixels") + " det", det3(mat(pair["F_pixels"])), Fraction(0), "rank two")
    found.close()


def test_epipoles_follow_the_stated_sign_rule_and_are_null_vectors():
    found = Findings()
    zero = np.zeros(3, dtype=object) * Fraction(1)
    for n, pair in enumerate(PAIRS):
        with found.reading(where(n)):
            c1, c2 = cameras(n)
            compare(found, where(n, "e1"), pair["e1"], c1["Q"] @ (c2["t"] - c1["t"]), "e1 = Q1 (t2 - t1)")
            compare(found, where(n, "e2"), pair["e2"], c2["Q"] @ (c1["t"] - c2["t"]), "e2 = Q2 (t1 - t2)")
            for f, cam in ((1, c1), (2, c2)):
                compare(
                    found, where(n, f"e{f}_pixels"), pair[f"e{f}_pixels"], cam["A"] @ mat(pair[f"e{f}"]), f"A{f} e{f}"
                )
            F, Fp = mat(pair["F"]), mat(pair["F_pixels"])
            compare(found, where(n, "F") + " e1", F @ mat(pair["e1"]), zero, "F e1 = 0")
            compare(found, where(n, "F") + "^T e2", F.T @ mat(pair["e2"]), zero, "F^T e2 = 0")
            compare(
                found,
                where(n, "F_pixels") + " e1_pixels",
                Fp @ mat(pair["e1_pixels"]),
                zero,
                "F_pixels e1_pixels = 0",
            )
            compare(
                found,
                where(n, "F_pixels") + "^T e2_pixels",
                Fp.T @ mat(pair["e2_pixels"]),
                zero,
                "F_pixels^T e2_pixels = 0",
            )
    found.close()


def distances(F: np.ndarray, x1: np.ndarray, x2: np.ndarray) -> tuple[Fraction, Fraction, Fraction]:
    """The residual x2^T F x1 and the squared Sampson (HZ 11.9) and symmetric (HZ 11.10) distances, written out."""
    l2, l1 = F @ x1, F.T @ x2
    r = x2 @ l2
    sampson = r * r / (l1[0] ** 2 + l1[1] ** 2 + l2[0] ** 2 + l2[1] ** 2)
    symmetric = r * r / (l2[0] ** 2 + l2[1] ** 2) + r * r / (l1[0] ** 2 + l1[1] ** 2)
    return r, sampson, symmetric


def test_residuals_and_distances_are_those_of_the_published_points():
    found = Findings()
    for n, pair in enumerate(PAIRS):
        with found.reading(where(n)):
            Fp = mat(pair["F_pixels"])
            for m, row in enumerate(pair["correspondences"]):
                values = distances(Fp, homogeneous(row["x1"]), homogeneous(row["x2"]))
                for key, value in zip(("residual", "sampson", "symmetric"), values, strict=True):
                    found.equal(
                        where(n, "correspondences", m, key), q(row[key]), value, f"{key} of x1, x2 and F_pixels"
                    )
                if row["kind"] == "exact":
                    found.equal(
                        where(n, "correspondences", m, "residual"),
                        q(row["residual"]),
                        Fraction(0),
                        "an exact correspondence",
                    )
    found.close()


def floats(node, path: str, found: Findings) -> None:
    """Check every ``key_float`` in a JSON tree against ``key``, recursively."""
    if isinstance(node, list):
        for i, item in enumerate(node):
            floats(item, f"{path}[{i}]", found)
        return
    if not isinstance(node, dict):
        return
    for key, value in node.items():
        if key.endswith("_float"):
            exact = node.get(key[: -len("_float")])
            found.true(f"{path}.{key}", exact is not None, "has no exact value beside it")
            for index, x in np.ndenumerate(np.array(value, dtype=float)):
                e = np.array(exact, dtype=object)[index]
                nearest = float(Fraction(e))  # Fraction -> float rounds correctly, to nearest
                found.true(
                    f"{path}.{key}" + "".join(f"[{i}]" for i in index),
                    x == nearest,
                    f"{float(x)!r} is not the nearest double of {e} ({nearest!r})",
                )
        elif isinstance(value, (dict, list)):
            floats(value, f"{path}.{key}" if path else key, found)


def test_every_float_is_the_nearest_double_of_its_exact_value():
    found = Findings()
    for n, pair in enumerate(PAIRS):
        with found.reading(where(n)):
            floats(pair, where(n), found)
    found.close()


def test_the_csv_files_say_what_the_json_says():
    found = Findings("docs/vectors/*.csv")
    with (VECTORS / "epipolar-correspondences.csv").open(encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    published = [(pair, n, r) for pair in PAIRS for n, r in enumerate(pair["correspondences"])]
    found.true(
        "epipolar-correspondences.csv",
        len(rows) == len(published),
        f"{len(rows)} rows, the JSON has {len(published)} correspondences",
    )
    for line, (row, (pair, n, r)) in enumerate(zip(rows, published, strict=False), start=2):
        with found.reading(f"epipolar-correspondences.csv:{line}"):
            at = f"epipolar-correspondences.csv:{line} ({pair['name']}, correspondence {n})"
            found.equal(
                at + " pair, index, kind",
                (row["pair"], int(row["index"]), row["kind"]),
                (pair["name"], n, r["kind"]),
                "the JSON",
            )
            for col, value in (
                ("x1", r["x1"][0]),
                ("y1", r["x1"][1]),
                ("x2", r["x2"][0]),
                ("y2", r["x2"][1]),
                ("residual", r["residual"]),
                ("sampson", r["sampson"]),
                ("symmetric", r["symmetric"]),
            ):
                found.equal(f"{at} {col}", q(row[col]), q(value), "the JSON")
                found.equal(
                    f"{at} {col}_float",
                    float(row[col + "_float"]),
                    float(q(value)),
                    "the nearest double of the exact value",
                )
    with (VECTORS / "epipolar-matrices.csv").open(encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    seen = 0
    for line, row in enumerate(rows, start=2):
        with found.reading(f"epipolar-matrices.csv:{line}"):
            at = f"epipolar-matrices.csv:{line} ({row['pair']} {row['quantity']})"
            pair = next((p for p in PAIRS if p["name"] == row["pair"]), None)
            if pair is None:
                found.true(at, False, "names a pair the JSON does not have")
                continue
            m = re.fullmatch(r"camera (\d) (\w+)", row["quantity"])
            source = pair["cameras"][int(m[1]) - 1][m[2]] if m else pair[row["quantity"]]
            flat = [x for r in source for x in (r if isinstance(r, list) else [r])]
            exact, approx = row["exact (row by row)"].split(), row["float (row by row)"].split()
            found.true(
                at,
                len(exact) == len(approx) == len(flat),
                f"{len(exact)} and {len(approx)} entries, the JSON has {len(flat)}",
            )
            for k, (e, a, x) in enumerate(zip(exact, approx, flat, strict=False)):
                found.equal(f"{at} exact entry {k}", q(e), q(x), "the JSON")
                found.equal(f"{at} float entry {k}", float(a), float(q(x)), "the nearest double of the exact value")
            seen += 1
    found.true("epipolar-matrices.csv", seen == len(rows) > 0, "no rows")
    found.close()


def test_the_opencv_points_project_through_the_published_cameras():
    """epipolar-opencv-points.csv: 60 rows a pair, each scene point's exact pixels through P_pixels, on the sensor."""
    found = Findings("docs/vectors/epipolar-opencv-points.csv")
    with (VECTORS / "epipolar-opencv-points.csv").open(encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    for n, pair in enumerate(PAIRS):
        with found.reading(where(n)):
            mine = [(line, r) for line, r in enumerate(rows, start=2) if r["pair"] == pair["name"]]
            found.true(f"epipolar-opencv-points.csv ({pair['name']})", len(mine) == 60, f"{len(mine)} rows, not 60")
            cams = cameras(n)
            for line, r in mine:
                with found.reading(f"epipolar-opencv-points.csv:{line}"):
                    at = f"epipolar-opencv-points.csv:{line} ({pair['name']}, point {r['index']})"
                    s = homogeneous([r[k] for k in "XYZ"])
                    for f, (cam, spec) in enumerate(zip(cams, pair["cameras"], strict=True), start=1):
                        h = cam["P_pixels"] @ s
                        x = h[:2] / h[2] if h[2] > 0 else None
                        found.true(f"{at} camera {f}", x is not None, "behind the camera")
                        if x is None:
                            continue
                        inside = 0 <= x[0] <= spec["width"] - 1 and 0 <= x[1] <= spec["height"] - 1
                        found.true(f"{at} camera {f}", inside, f"off the pixel centres: {[str(v) for v in x]}")
                        for col, v in zip((f"x{f}", f"y{f}"), x, strict=True):
                            found.equal(
                                f"{at} {col}",
                                q(r[col]),
                                v,
                                f"pairs[{n}].cameras[{f - 1}].P_pixels times the scene point",
                            )
                            found.equal(f"{at} {col}_float", float(r[col + "_float"]), float(v), "the nearest double")
    found.close()


def table_rows() -> list[list[str]]:
    lines = (VECTORS / "table.md").read_text(encoding="utf-8").splitlines()
    return [[c.strip() for c in line.strip("|").split("|")] for line in lines if line.startswith("|")]


def six(x: float) -> str:
    return f"{x:.6g}"


def test_the_pages_table_shows_what_its_header_says():
    header, _, *rows = table_rows()
    found = Findings("docs/vectors/table.md")
    sampson_col = next(i for i, h in enumerate(header) if "Sampson" in h)
    squared = "squared" in header[sampson_col]
    found.true(
        "table.md header",
        squared or "square root" in header[sampson_col],
        f"the Sampson column {header[sampson_col]!r} says neither squared nor square root",
    )
    for line, (row, pair) in enumerate(zip(rows, PAIRS, strict=True), start=3):
        with found.reading(f"table.md:{line}"):
            at = f"table.md:{line} ({pair['name']})"
            found.equal(at + " pair", row[0], f"`{pair['name']}`", "the JSON")
            found.equal(at + " " + header[1], row[1], pair["short"], "the JSON's short description")
            f33, shown = q(pair["F"][2][2]), row[4].strip("`")
            expected = str(f33) if re.fullmatch(r"-?\d+(/\d+)?", shown) else six(float(f33))
            found.equal(f"{at} {header[4]}", shown, expected, "the JSON's F[2][2], exact or to 6 digits")
            for col, key in ((2, "e1_pixels"), (3, "e2_pixels")):
                e = [q(x) for x in pair[key]]
                shown = (
                    f"at infinity, direction ({six(float(e[0]))}, {six(float(e[1]))})"
                    if e[2] == 0
                    else f"({six(float(e[0] / e[2]))}, {six(float(e[1] / e[2]))})"
                )
                found.equal(f"{at} {header[col]}", row[col], shown, f"{key} dehomogenised, 6 digits")
            moved = [q(r["sampson"]) for r in pair["correspondences"] if r["kind"] == "perturbed"]
            shown = ", ".join(six(float(s) if squared else math.sqrt(float(s))) for s in moved)
            found.equal(
                f"{at} {header[sampson_col]}",
                row[sampson_col],
                shown,
                "the JSON's sampson of the moved points" + ("" if squared else ", square-rooted"),
            )
    found.close()


def test_the_figures_data_is_the_general_pairs():
    text = (ROOT / "docs" / "assets" / "implementers" / "figure-data.js").read_text(encoding="utf-8")
    data = json.loads(text.split("=", 1)[1].strip().rstrip(";"))
    pair = next(p for p in PAIRS if p["name"] == data["pair"])
    found = Findings("docs/assets/implementers/figure-data.js")
    exact = [r for r in pair["correspondences"] if r["kind"] == "exact"]
    for key, value in (
        ("F", pair["F_pixels_float"]),
        ("e1", pair["e1_pixels_float"]),
        ("e2", pair["e2_pixels_float"]),
        ("x1", [r["x1_float"] for r in exact]),
        ("x2", [r["x2_float"] for r in exact]),
        ("sizes", [[c["width"], c["height"]] for c in pair["cameras"]]),
    ):
        found.equal(f"litproofEpipolarData.{key}", data[key], value, f"the JSON's {pair['name']} pair")
    found.close()


# -- OpenCV, from the published floats --------------------------------------------------------


def test_opencv_projects_the_published_scene_points_with_rvec_from_R_and_the_published_tvec():
    """rvec = Rodrigues(R), the published tvec and K_pixels: projectPoints lands on the published pixels."""
    cv2 = pytest.importorskip("cv2")
    found = Findings()
    for n, pair in enumerate(PAIRS):
        with found.reading(where(n)):
            scene = np.array([[float(q(x)) for x in r["scene"]] for r in pair["correspondences"]])
            for f, spec in enumerate(pair["cameras"]):
                R = np.array([[float(q(x)) for x in r] for r in spec["R"]])
                K = np.array([[float(q(x)) for x in r] for r in spec["K_pixels"]])
                tvec = np.array([float(q(x)) for x in spec["tvec"]])
                rvec, _ = cv2.Rodrigues(R)
                projected = cv2.projectPoints(scene, rvec, tvec, K, None)[0].reshape(-1, 2)
                P = np.array(spec["P_pixels_float"])
                h = np.c_[scene, np.ones(len(scene))] @ P.T
                through_P = h[:, :2] / h[:, 2:]
                # 'far': tvec is 5e6 long, and rounding rvec and R moves the points by about 1e-4 pixels
                tol = 1e-3 if np.abs(tvec).max() > 1e6 else 1e-9
                for m, r in enumerate(pair["correspondences"]):
                    if f == 1 and r["kind"] != "exact":
                        continue
                    pixel = np.array(r[f"x{f + 1}_float"])
                    path = where(n, "correspondences", m, f"x{f + 1}_float")
                    for how, got in (
                        ("OpenCV projectPoints(rvec = Rodrigues(R), tvec, K_pixels)", projected[m]),
                        ("P_pixels_float times the scene point", through_P[m]),
                    ):
                        off = float(np.abs(got - pixel).max())
                        found.true(
                            path,
                            off <= tol,
                            f"{how} gives {got.tolist()}, {off:.2e} px from the file's {pixel.tolist()} (<= {tol:g})",
                        )
    found.close()


def test_opencv_sampson_distance_of_the_published_floats_is_the_published_sampson():
    cv2 = pytest.importorskip("cv2")
    found = Findings()
    for n, pair in enumerate(PAIRS):
        with found.reading(where(n)):
            F = np.array(pair["F_pixels_float"])
            for m, r in enumerate(pair["correspondences"]):
                a, b = (np.array([*r[k], 1.0]) for k in ("x1_float", "x2_float"))
                theirs = cv2.sampsonDistance(a, b, F)
                exact = r["sampson_float"]
                # floats rounded from the exact points: an exact correspondence gives rounding noise, not 0
                ok = abs(theirs - exact) <= 1e-9 * exact + 1e-20
                found.true(
                    where(n, "correspondences", m, "sampson_float"),
                    ok,
                    f"OpenCV sampsonDistance gives {theirs!r}, the file has {exact!r}",
                )
    found.close()
