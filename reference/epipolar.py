"""Epipolar geometry in NumPy: the reference implementation of the site's formulas.

Conventions (the chapter "For implementers" checks each one):

* a camera is its 3x3 block ``Q = K R`` and its centre ``t``; its 3x4 matrix is
  ``P = (Q | -Q t) = K (R | tvec)`` with OpenCV's ``tvec = -R t``;
* ``F`` satisfies ``x2^T F x1 = 0``, as OpenCV's ``findFundamentalMat(pts1, pts2)``;
* points are rows: ``N x 2`` (pixels, ``w = 1``) or ``N x 3`` (homogeneous);
* distances are squared, in the units of the points, as OpenCV's ``sampsonDistance``
  and Hartley-Zisserman (11.9), (11.10);
* ``epipoles`` returns unit vectors whose last nonzero entry is positive (the
  published vectors' ``e1 = Q1 (t2 - t1)`` and ``e2 = Q2 (t1 - t2)`` keep their own sign).

Integer arrays are taken as float64. Where a value has no meaning the row is NaN,
with no warning: an epipolar line of a point at its epipole, a distance of a point
at infinity (``w = 0``), and a distance whose denominator vanishes because a point
sits at its epipole (0/0).

Every function works on float64 arrays and, unchanged, on NumPy object arrays of
exact numbers (``fractions.Fraction``, or SymPy ``Rational`` where a square root is
taken). ``tests/test_reference.py`` evaluates them exactly and requires equality
with the proved formulas.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "DegenerateError",
    "adjugate3",
    "algebraic_residual",
    "det3",
    "epipolar_lines",
    "epipoles",
    "fundamental_from_cameras",
    "fundamental_from_projections",
    "mismatch",
    "point_line_distance",
    "same_up_to_scale",
    "sampson_distance",
    "skew",
    "symmetric_epipolar_distance",
]

#: relative size below which a baseline, an epipole or a line is rounding noise
RTOL = 1e-13


class DegenerateError(ValueError):
    """The input has no fundamental matrix: the centres coincide, or F has rank below two."""


def _array(a):
    """Return ``a`` as an array; integers and booleans as float64 (their results are not integers)."""
    a = np.asarray(a)
    return a.astype(np.float64) if a.dtype.kind in "biu" else a


def skew(a):
    """Return [a]x, the matrix with [a]x b = a x b."""
    a1, a2, a3 = a
    z = a1 * 0
    return np.array([[z, -a3, a2], [a3, z, -a1], [-a2, a1, z]])


def det3(m):
    """Return the determinant of a 3x3 matrix by cofactors (exact on exact entries)."""
    return m[0, 0] * (m[1, 1] * m[2, 2] - m[1, 2] * m[2, 1]) - m[0, 1] * (m[1, 0] * m[2, 2] - m[1, 2] * m[2, 0]) + m[0, 2] * (m[1, 0] * m[2, 1] - m[1, 1] * m[2, 0])


def adjugate3(m):
    """Return adj(m): its columns are the cross products of m's rows, so m adj(m) = det(m) I."""
    r1, r2, r3 = m[0], m[1], m[2]
    return np.array([_cross(r2, r3), _cross(r3, r1), _cross(r1, r2)]).T


def _cross(a, b):
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def _inv3(m):
    return adjugate3(m) / det3(m)


def _sumsq(a):
    return (np.asarray(a) ** 2).sum()


def _sqrt(x):
    """Square root, elementwise: NumPy's on floats, SymPy's exact root on object arrays."""
    x = np.asarray(x)
    if x.dtype == object:
        import sympy

        return np.vectorize(sympy.sqrt, otypes=[object])(x)
    return np.sqrt(x)


def fundamental_from_cameras(Q1, t1, Q2, t2, rtol=RTOL):
    """Return F = [Q2 (t1 - t2)]x Q2 Q1^-1 for cameras (Q_f, t_f) (claim impl-F-well-conditioned).

    The baseline is subtracted before anything is multiplied: q2 - H12 q1 gives the
    same F in exact arithmetic but cancels digits when the centres are far from the
    origin. Raises DegenerateError when |t1 - t2| <= rtol max(|t1|, |t2|).
    """
    Q1, t1, Q2, t2 = (_array(a) for a in (Q1, t1, Q2, t2))
    baseline = t1 - t2
    if _sumsq(baseline) <= rtol**2 * max(_sumsq(t1), _sumsq(t2)):
        raise DegenerateError("the camera centres coincide: F = 0, and the images are related by the homography H12")
    return skew(Q2 @ baseline) @ Q2 @ _inv3(Q1)


def fundamental_from_projections(P1, P2, rtol=RTOL):
    """Return the site's F from 3x4 camera matrices P = (Q | q) (claim impl-F-from-projections).

    Camera 1's centre is -Q1^-1 q1; its image P2 (c1; 1) in camera 2 is the epipole e2.
    Raises DegenerateError when |e2| is at the rounding level of Q2 c1 and q2.
    """
    P1, P2 = _array(P1), _array(P2)
    Q1, q1, Q2, q2 = P1[:, :3], P1[:, 3], P2[:, :3], P2[:, 3]
    Q1_inv = _inv3(Q1)
    moved = Q2 @ (-(Q1_inv @ q1))
    e2 = moved + q2
    if _sumsq(e2) <= rtol**2 * (_sumsq(moved) + _sumsq(q2)):
        raise DegenerateError("the camera centres coincide (to rounding): F would be noise")
    return skew(e2) @ Q2 @ Q1_inv


def _unit(e):
    """Scale a homogeneous vector to length one, with its last nonzero entry positive."""
    e = e / _sqrt(_sumsq(e))
    last = next(x for x in e[::-1] if x != 0)
    return -e if last < 0 else e


def epipoles(F, rtol=RTOL):
    """Return (e1, e2), unit homogeneous vectors with F e1 = 0 and F^T e2 = 0 (claims impl-F-mul-adj, impl-adj-mul-F).

    adj F = -det(H12) e1 e2^T: its largest column is e1, its largest row is e2. No
    entry is divided by e3, so an epipole at infinity (e3 = 0) is returned as it is.
    The sign: each is scaled so that its last nonzero entry is positive, so e3 > 0
    for a finite epipole (F fixes an epipole only up to a factor of either sign).
    """
    F = _array(F)
    adj = adjugate3(F)
    cols, rows = (adj**2).sum(axis=0), (adj**2).sum(axis=1)
    if max(cols) <= rtol**2 * _sumsq(F) ** 2:
        raise DegenerateError("F has rank below two: the epipoles are not defined")
    return _unit(adj[:, int(np.argmax(cols))]), _unit(adj[int(np.argmax(rows)), :])


#: rows per block: the temporaries of one block stay in cache, which makes 10^6 rows several times faster
BLOCK = 8192


def _columns(x):
    """Return the columns x, y, w of points given as N x 2 (w = 1) or N x 3 rows."""
    return (x[:, 0], x[:, 1], 1) if x.shape[-1] == 2 else (x[:, 0], x[:, 1], x[:, 2])


def _line(G, x, y, w, rows=3):
    """Return the coefficients (a, b, c) of the lines G (x, y, w), or only the first ``rows`` of them."""
    out = []
    for i in range(rows):
        a = G[i, 0] * x
        a += G[i, 1] * y
        a += G[i, 2] * w
        out.append(a)
    return out


def _blocked(kernel, F, x1, x2, *args):
    """Apply a row-wise kernel to corresponding rows, BLOCK rows at a time (``args`` passed on to each block)."""
    F, x1, x2 = _array(F), _array(x1), _array(x2)
    if len(x1) <= BLOCK:
        return kernel(F, x1, x2, *args)
    out = np.empty(len(x1), dtype=np.result_type(F, x1, x2))
    for start in range(0, len(x1), BLOCK):
        out[start : start + BLOCK] = kernel(F, x1[start : start + BLOCK], x2[start : start + BLOCK], *args)
    return out


def _floors(F, x1, x2, rtol):
    """Return rtol^2 |F|^2 and the size bounds of both sets of points: below that, a line is rounding noise."""
    F, x1, x2 = _array(F), _array(x1), _array(x2)
    return F, x1, x2, rtol**2 * _sumsq(F), _size_sq(x1), _size_sq(x2)


def _apply(G, x):
    """Return the rows G x_i for points x given as N x 2 (w = 1) or N x 3."""
    return np.stack(_line(G, *_columns(np.asarray(x))), axis=-1)


def _finite(x):
    """Return the columns x, y of points with w = 1, and where w = 0 (at infinity; divided by 1), or None for N x 2."""
    if x.shape[-1] == 2:
        return x[:, 0], x[:, 1], None
    w = x[:, 2]
    at_infinity = np.asarray(w == 0, dtype=bool)
    w = np.where(at_infinity, 1, w) if at_infinity.any() else w
    return x[:, 0] / w, x[:, 1] / w, at_infinity


def _size_sq(x):
    """Return a bound on |(x, y, 1)|^2 over points given as N x 2, or None for N x 3 (bounded block by block)."""
    if x.shape[-1] != 2 or not len(x):
        return None
    big = max(x.max(), -x.min())
    return 2 * big * big + 1


def _block_size_sq(size, X, Y):
    """Return ``size``, or the bound of this block's dehomogenised points when it is None."""
    if size is not None:
        return size
    if not len(X):
        return 1
    big = max(X.max(), -X.min(), Y.max(), -Y.min())
    return 2 * big * big + 1


def _undefined(den, floor, *masks):
    """Return where ``den <= floor`` or a mask is set (None: no point at infinity), or None when nowhere."""
    low = den.min() <= floor if len(den) else False
    masks = [m for m in masks if m is not None and m.any()]
    if not low and not masks:
        return None
    out = np.asarray(den <= floor, dtype=bool)
    for m in masks:
        out |= m
    return out


def _divided(num, den, undefined):
    """Return num / den, NaN where ``undefined`` (no 0/0, no warning); in place when nothing is undefined (None)."""
    if undefined is None:
        num /= den
        return num
    out = num / np.where(undefined, 1, den)
    out[undefined] = np.nan
    return out


def epipolar_lines(F, points, which=1, rtol=RTOL):
    """Return the epipolar lines (a, b, c) with a^2 + b^2 = 1 in the other image, one row per point.

    which=1: points in image 1, lines F x1 in image 2; which=2: points in image 2,
    lines F^T x2 in image 1 (OpenCV's computeCorrespondEpilines(points, which, F)).
    A point at the epipole has no line: where sqrt(a^2 + b^2) <= rtol |F| |x| the row is NaN.
    """
    F = _array(F)
    G = F if which == 1 else F.T
    x = _array(points)
    lines = _apply(G, x)
    norm_sq = lines[:, 0] ** 2 + lines[:, 1] ** 2
    size_sq = (x**2).sum(axis=1) + (1 if x.shape[-1] == 2 else 0)
    noise = norm_sq <= rtol**2 * _sumsq(F) * size_sq
    out = lines / _sqrt(np.where(noise, 1, norm_sq))[:, None]
    out[noise] = np.nan
    return out


def point_line_distance(lines, points):
    """Return the signed distances a x + b y + c of points (N x 2) from unit lines (N x 3)."""
    return lines[:, 0] * points[:, 0] + lines[:, 1] * points[:, 1] + lines[:, 2]


def _residual(F, x1, x2):
    a, b, c = _line(F, *_columns(x1))
    X, Y, W = _columns(x2)
    a *= X
    b *= Y
    c *= W
    a += b
    a += c
    return a


def algebraic_residual(F, x1, x2):
    """Return r_i = x2_i^T F x1_i for corresponding rows (definition impl-def-r); N x 3 rows are used as given."""
    return _blocked(_residual, F, x1, x2)


def _sampson(F, x1, x2, scale, size1, size2):
    X1, Y1, far1 = _finite(x1)
    X, Y, far2 = _finite(x2)
    a2, b2, c2 = _line(F, X1, Y1, 1)  # l2 = F x1
    a1, b1 = _line(F.T, X, Y, 1, rows=2)  # l1 = F^T x2
    r = a2 * X
    r += b2 * Y
    r += c2
    for t in (a2, b2, a1, b1):
        t *= t
    a2 += b2
    a2 += a1
    a2 += b1
    # both points at their epipoles: both lines vanish (to rounding), and r^2 / |grad|^2 is 0/0
    floor = scale * (_block_size_sq(size1, X1, Y1) + _block_size_sq(size2, X, Y))
    undefined = _undefined(a2, floor, far1, far2)
    r *= r
    return _divided(r, a2, undefined)  # r^2 / (a1^2 + b1^2 + a2^2 + b2^2)


def sampson_distance(F, x1, x2, rtol=RTOL):
    """Return the squared Sampson distance r^2 / (l1_1^2 + l1_2^2 + l2_1^2 + l2_2^2) (definition impl-def-sampson).

    Points are taken with w = 1 (N x 3 rows are divided by w). This is OpenCV's
    sampsonDistance and Hartley-Zisserman (11.9): the squared length of the shortest
    step of the four coordinates that zeroes the linearised residual. A row is NaN
    where either point is at infinity (w = 0), or where both sit at their epipoles,
    so that both lines vanish and the quotient is 0/0: where the squared gradient is
    at most rtol^2 |F|^2 times a bound on the points' squared sizes.
    """
    return _blocked(_sampson, *_floors(F, x1, x2, rtol))


def _symmetric(F, x1, x2, scale, size1, size2):
    X1, Y1, far1 = _finite(x1)
    X, Y, far2 = _finite(x2)
    a2, b2, c2 = _line(F, X1, Y1, 1)
    a1, b1 = _line(F.T, X, Y, 1, rows=2)
    r = a2 * X
    r += b2 * Y
    r += c2
    r *= r
    n2, n1 = a2 * a2 + b2 * b2, a1 * a1 + b1 * b1
    # a point at its epipole has no line: its distance to the other point's line is 0/0
    at2 = _undefined(n2, scale * _block_size_sq(size1, X1, Y1), far1, far2)
    at1 = _undefined(n1, scale * _block_size_sq(size2, X, Y), far1, far2)
    undefined = at1 if at2 is None else at2 if at1 is None else at1 | at2
    return _divided(r.copy(), n2, undefined) + _divided(r, n1, undefined)


def symmetric_epipolar_distance(F, x1, x2, rtol=RTOL):
    """Return r^2/(l2_1^2 + l2_2^2) + r^2/(l1_1^2 + l1_2^2), the sum of both squared point-line distances (impl-def-symmetric).

    A row is NaN where either point is at infinity (w = 0) or sits at its epipole, its line
    rounding noise (as in ``epipolar_lines``) and the distance to it 0/0.
    """
    return _blocked(_symmetric, *_floors(F, x1, x2, rtol))


def mismatch(F, G):
    """Return sin^2 of the angle between F and G as 9-vectors: |g f^T - f g^T|^2 / (2 |f|^2 |g|^2) (claim impl-scale-gap).

    It is 0 exactly when G = k F for some k of either sign, never divides by an
    entry (F_33 is 0 whenever the optical axes meet), and in floating point it is
    accurate down to about (1e-16)^2, where 1 - cos^2 would stop at 1e-16.
    """
    f, g = np.asarray(F).reshape(-1), np.asarray(G).reshape(-1)
    W = np.outer(g, f) - np.outer(f, g)
    return (W**2).sum() / (2 * (f**2).sum() * (g**2).sum())


def same_up_to_scale(F, G, rtol=1e-9):
    """Return True when G = k F for some nonzero k, to relative tolerance rtol (|sin angle| <= rtol); False for a zero matrix."""
    f, g = np.asarray(F).reshape(-1), np.asarray(G).reshape(-1)
    if not (f**2).sum() or not (g**2).sum():
        return False
    return bool(mismatch(F, G) <= rtol**2)
