"""The second method: the triple product, and the fundamental matrix (the section "Second method").

Dotting (15) with ``u x n`` kills its left side at once and leaves (16)
without a single division. Going back to the two-camera notation gives (18),
(19); writing (19) in components gives (20), and the matrix in the middle is
the fundamental matrix (22), which (23) writes as ``[p_21]_x H_12``.

Main definitions
----------------
* def-F   F = [p_21]_x H_12, the fundamental matrix (23)

Main statements
---------------
* second-method            (lambda_2 u + lambda_1 n) . (u x n) = 0, step by step
* eq-16                    p . (u x n) = 0 whenever (15) holds
* eq-16-triple, eq-16-as-printed   p . (u x n) = -(p, n, u) = det(p u n); the printed sign REFUTED
* triple-eq-det            (p, n, u) = det(p n u)
* eq-17                    u_2 x n_2 = -u_2 x H_12 u_1 = -u_2 x Q_2 Q_1^-1 u_1
* collinear-image-is-epipole   u_2 x p_21 = lambda_1 (u_2 x n_2): when (17) fails, u_2 is the epipole
* coincident-image, eq-17-fails-of-coincident   t_1 = t_2: (17) fails for every scene point
* eq-18, eq-19             the constraint in the two-camera notation
* eq-20                    its component form, derivation
* eq-21, eq-21-shape       u_2^T F u_1 = 0, a 1 x 1 product; printed without the transpose (dep-eq-21-transpose)
* eq-22                    F_jl = -sum_ik e_ijk (p_21)_i (H_12)_kl
* eq-23-skew, eq-23        [p_21]_x by the Levi-Civita symbol, and F written out
* constraint-by-vectors    -p_21 . (u_2 x H_12 u_1) = u_2 . (p_21 x H_12 u_1) = u_2 . [p_21]_x H_12 u_1 = u_2 . F u_1
* det-F-eq-zero            det F = 0
* dep-*                  departures from the print, shown in the errata chapter

References
----------
* [seed] section "Second method", eqs. (15)-(23)
"""

from __future__ import annotations

from sympy import Determinant, ImmutableMatrix, Inverse, LeviCivita, MatMul, Sum, Transpose, ZeroMatrix, symbols

from litproof import Chapter, Cross, Dims, Dot, HStack, Shape, Skew, Step, Triple, components, eq, matrix, ne

from .ch2_fundamental import Q1, Q2, SEEN, H, invertible, lam1, lam2, n, n2, p, p21, q2, s, t1, t2, u, u1, u2
from .ch3_first_method import SYSTEM, l1, l2, m

chapter = Chapter("second-method")
c = chapter


# -- (15)-(16) by the triple product ------------------------------------------

normal = Cross(u, n)
c.derivation(
    "second-method",
    Dot(l2 * u + l1 * n, normal),
    [
        Step(l2 * Dot(u, normal) + l1 * Dot(n, normal), rule="the scalar product is linear"),
        Step(0, rule="a cross product is orthogonal to both of its factors"),
    ],
    name="left_side_dot_normal_eq_zero",
)
c.claim("eq-16", eq(Dot(p, normal), 0), name="triple_product_eq_zero_of_system", where=SYSTEM, label="(16)")
c.derivation(
    "eq-16-triple",
    Dot(p, normal),
    [
        Step(-Triple(p, n, u), rule="swapping two factors of a triple product changes its sign"),
        Step(
            Determinant(HStack(p, u, n)),
            by=("triple-eq-det",),
            rule="a triple product is the determinant of its columns; a swap of two columns changes the sign",
        ),
    ],
    name="dot_normal_eq_neg_triple",
    label="(16a)",
)
c.claim(
    "eq-16-as-printed",
    eq(Dot(p, normal), Triple(p, n, u)),
    name="dot_normal_eq_triple",
    label="(16a), as printed",
    as_printed=True,
    corrects="eq-16-triple",
    doc="The order of the factors in the triple product of (16)",
)
c.claim("triple-eq-det", eq(Triple(p, n, u), Determinant(HStack(p, n, u))), name="triple_eq_det", label="(16b)")

# -- (17): when the method fails -----------------------------------------------

Hu1 = MatMul(H, u1)
c.derivation(
    "eq-17",
    Cross(u2, n2),
    [Step(-Cross(u2, Hu1), by=("def-n",)), Step(-Cross(u2, MatMul(Q2, Q1.inv(), u1)), by=("def-H",))],
    name="image_cross_n_eq_neg_image_cross_homography",
    label="(17)",
    hypotheses=invertible,
)
c.claim(
    "collinear-image-is-epipole",
    eq(Cross(u2, p21), lam1 * Cross(u2, n2)),
    name="image_cross_p21_eq_depth_mul_image_cross_n",
    where=SEEN,
    hypotheses=invertible,
)
#: both cameras at camera 1's centre, placed by (10) as in SEEN: camera 2 sees Q_2 (s - t_1)
SHARED_CENTRE = {t1: s - lam1 * MatMul(Inverse(Q1), u1), t2: s - lam1 * MatMul(Inverse(Q1), u1)}
c.claim(
    "coincident-image",
    eq(MatMul(Q2, s) + q2, lam1 * Hu1),
    name="camera_2_image_eq_depth_mul_homography_image_of_coincident_centres",
    where=SHARED_CENTRE,
    hypotheses=invertible,
)
#: ... and camera 2's own image of the point, by the camera equation (5), lambda u = Q (s - t), at that centre
SHARED_CENTRE_IMAGE = {**SHARED_CENTRE, u2: MatMul(Q2, s - SHARED_CENTRE[t2]) / lam2}
c.claim(
    "eq-17-fails-of-coincident",
    eq(Cross(u2, n2), ZeroMatrix(3, 1)),
    name="image_cross_n_eq_zero_of_coincident_centres",
    where=SHARED_CENTRE_IMAGE,
    hypotheses=[*invertible, ne(lam2)],
)

# -- (18)-(19) ------------------------------------------------------------------

c.claim("eq-18", eq(Dot(p21, Cross(u2, n2)), 0), name="p21_dot_image_cross_n_eq_zero", label="(18)", where=SEEN, hypotheses=invertible)
c.claim("eq-19", eq(-Dot(p21, Cross(u2, Hu1)), 0), name="neg_p21_dot_image_cross_homography_eq_zero", label="(19)", where=SEEN, hypotheses=invertible)

# -- (20)-(23): components and the fundamental matrix ------------------------------

F = c.define("def-F", matrix("F", r"\mathbf{F}", component="F"), MatMul(Skew(p21), H), name="fundamental_eq_skew_mul_homography", label="(23)")
c.departure(
    "dep-F-two-meanings",
    title="One letter for two things",
    printed=(r"$F$ is the number of images in §1 (the index $f$ runs from 1 to $F$) and the fundamental matrix $\mathbf{F}$ from (21) on."),
    used=r"$\mathbf{F}$ is the fundamental matrix only; the notes need no count of images.",
    why=(
        "Every claim concerns one camera, or the pair of cameras 1 and 2, so the number of images is never used; "
        "the letter keeps the meaning the paper gives it from (21) to the end."
    ),
    uses=("def-F", "eq-21"),
)

c.derivation(
    "constraint-by-vectors",
    -Dot(p21, Cross(u2, Hu1)),
    [
        Step(Dot(u2, Cross(p21, Hu1)), rule="a cyclic shift of the triple product, then a swap of the cross product's factors"),
        Step(Dot(u2, MatMul(Skew(p21), Hu1)), rule="a cross product with a vector is its cross-product matrix applied"),
        Step(Dot(u2, MatMul(F, u1)), by=("def-F",)),
    ],
    name="constraint_eq_image_dot_fundamental_image",
    doc="The vector route from (19) to the fundamental matrix, with no components.",
)

i, j, k, l = symbols("i j k l", integer=True)
P, U1, U2, Hc, Fc = components(p21), components(u1), components(u2), components(H), components(F)
four = Sum(m(LeviCivita(i, j, k), P[i], U2[j], Hc[k, l], U1[l]), (i, 1, 3), (j, 1, 3), (k, 1, 3), (l, 1, 3))
F_entry = -Sum(m(LeviCivita(i, j, k), P[i], Hc[k, l]), (i, 1, 3), (k, 1, 3))

c.derivation(
    "eq-20",
    -Dot(p21, Cross(u2, Hu1)),
    [
        Step(-four, rule="write the cross product and the matrix-vector product in components"),
        Step(Sum(m(U2[j], F_entry, U1[l]), (j, 1, 3), (l, 1, 3)), rule="gather the sums over $i$ and $k$"),
        Step(Sum(m(U2[j], Fc[j, l], U1[l]), (j, 1, 3), (l, 1, 3)), by=("eq-22",)),
    ],
    name="constraint_in_components_eq_bilinear_form",
    label="(20)",
)
c.departure(
    "dep-eq-20-summation",
    title="The summation letters of (20)",
    printed="The first sum of (20) runs over i, j and k, while its terms carry a fourth index l.",
    used="A sum over i, j, k and l.",
    why="The matrix-vector product inside the cross product sums over l as well; without it the left side would have a free index.",
    uses=("eq-20",),
)
c.claim("eq-21", eq(MatMul(Transpose(u2), F, u1), ZeroMatrix(1, 1)), name="epipolar_constraint", label="(21)", where=SEEN, hypotheses=invertible)
c.claim("eq-21-shape", eq(Shape(MatMul(Transpose(u2), F, u1)), Dims(1, 1)), name="epipolar_form_is_a_number")
c.departure(
    "dep-eq-21-transpose",
    title="The missing transpose in (21)",
    printed=(
        r"(21) prints the product $\vec{u}_{2p} \mathbf{F} \vec{u}_{1p}$, set to zero, with arrows on the image "
        "vectors: the second image vector, a column, stands left of F with no transpose."
    ),
    used="The transpose of the second image on the left: a row, times F, times the first image, a 1 x 1 product.",
    why=(
        "The image vectors are columns (4); a column times a 3 x 3 matrix is not defined. The printed form is not a "
        "false statement but no statement at all, so it is a departure, as is the same slip in (24)."
    ),
    uses=("eq-21", "eq-21-shape", "eq-20"),
)
c.departure(
    "dep-p21-accents",
    title="Three faces of one vector",
    printed=(
        r"The vector of (13) is printed bold, $\mathbf{p}_{21}$, in (13) and (14), with an arrow, $\vec{p}_{21}$, "
        r"in (18) and (19), and bold with a bar, $\bar{\mathbf{p}}_{21}$, in the cross-product matrix of (23)."
    ),
    used="One symbol, bold without a bar, as (13) defines it, throughout.",
    why="It is one vector, the image in the second camera of the first camera's centre, defined once in (13); a new accent would suggest a new quantity.",
    uses=("def-p21", "eq-14", "eq-18", "eq-19", "def-F"),
)
c.claim("eq-22", eq(Fc[j, l], F_entry), name="fundamental_entry_eq_levi_civita_sum", label="(22)", ranges=[(j, 1, 3), (l, 1, 3)])
c.claim(
    "eq-23-skew",
    eq(components(Skew(p21))[j, k], -Sum(m(LeviCivita(i, j, k), P[i]), (i, 1, 3))),
    name="skew_entry_eq_neg_levi_civita_sum",
    label="(23a)",
    ranges=[(j, 1, 3), (k, 1, 3)],
)
c.claim(
    "eq-23",
    eq(F, MatMul(ImmutableMatrix([[0, -P[3], P[2]], [P[3], 0, -P[1]], [-P[2], P[1], 0]]), H)),
    name="fundamental_written_out",
    label="(23b)",
)
c.claim("det-F-eq-zero", eq(Determinant(F), 0), name="det_fundamental_eq_zero", label="(23c)")
c.departure(
    "dep-eq-23-twice",
    title="The number (23), printed twice",
    printed="The number (23) tags two displays: the cross-product matrix with F, and F written out with the definitions it uses.",
    used="(23) for F, (23a) for the cross-product matrix, (23b) for F written out, (23c) for its determinant.",
    why="One number, one statement: a link that shows (23) must land in one place.",
    uses=("def-F", "eq-23-skew", "eq-23", "det-F-eq-zero"),
)
