"""Two cameras, one scene point: eliminating the point (the section "Fundamental matrix").

Two cameras with invertible left blocks ``Q_1, Q_2`` and centres ``t_1, t_2``
see one scene point ``s_p``. Writing (9) for both, (10), and eliminating
``s_p`` leaves (12); the notation (13) turns it into the vector equation (14)
in the two unknown depths. Three equations in two unknowns: one equation must
remain, and the chapters that follow find it.

Main definitions
----------------
* var-Q1, var-Q2, var-t1, var-t2   two general cameras: invertible 3x3 blocks and centres
* var-u1, var-u2, var-lam1, var-lam2   the two images of the point and their depths
* def-q1, def-q2   q_f = -Q_f t_f, the last column of (6) in terms of the centre
* def-H, def-p21, def-n   the notation (13)

Main statements
---------------
* det-Q-eq, det-Q-ne-zero   det(K_f R_f) = alpha g_f^2 != 0: Q_f is invertible (text before (11))
* eq-10-1, eq-10-2          the camera equations (10)
* eq-11-1, eq-11-2          solving (10) for the scene point
* eq-12                     the scene point eliminated
* eq-14                     lambda_2 u_2 + lambda_1 n_2 = p_21
* p21-eq-image-of-centre    p_21 = Q_2 (t_1 - t_2): the image of camera 1's centre in camera 2
* p21-baseline              Q_2^-1 p_21 = t_1 - t_2: p_21 = 0 exactly when the centres coincide
* one-equation-remains      |u x n|^2 p - ... = (p . (u x n)) (u x n), for all u, n, p
* collinear-equation-is-empty   p . (u x n) = 0 for collinear u, n: then the one equation says nothing
* elimination-needs-noncollinear   a witness (REFUTED on purpose): without u x n != 0 the one equation says nothing
* dep-*                  departures from the print, shown in the errata chapter

Notation
--------
The scene point is placed by the depths: ``t_f = s_p - lambda_f Q_f^{-1} u_f`` is
(10) solved for the centre, so every configuration with invertible ``Q_f`` and
nonzero depths is covered while ``u_f`` and ``lambda_f`` stay free.

References
----------
* [seed] section "Fundamental matrix", eqs. (9)-(14)
"""

from __future__ import annotations

from sympy import Determinant, Inverse, MatMul

from litproof import Chapter, Cross, Dot, eq, matrix, ne, scalar, vector

from . import ch1_pinhole as pinhole

chapter = Chapter("fundamental")
c = chapter

# -- invertibility of Q_f = K_f R_f -------------------------------------------

c.claim("det-Q-eq", eq(Determinant(pinhole.Q), pinhole.alpha * pinhole.g**2), name="det_camera_block_eq_alpha_g_sq")
c.claim("det-Q-ne-zero", ne(Determinant(pinhole.Q)), name="det_camera_block_ne_zero")

# -- two general cameras ------------------------------------------------------

_Q1, _Q2 = matrix("Q_1", r"\mathbf{Q}_1", component="Q_1"), matrix("Q_2", r"\mathbf{Q}_2", component="Q_2")
invertible = [ne(Determinant(_Q1)), ne(Determinant(_Q2))]
Q1 = c.variable("var-Q1", _Q1, name="camera_1_block", hypotheses=invertible[:1])
Q2 = c.variable("var-Q2", _Q2, name="camera_2_block", hypotheses=invertible[1:])
t1 = c.variable("var-t1", vector("t_1", r"\mathbf{t}_1", component="t_1"), name="camera_1_centre")
t2 = c.variable("var-t2", vector("t_2", r"\mathbf{t}_2", component="t_2"), name="camera_2_centre")
s = pinhole.s
u1 = c.variable("var-u1", vector("u_1p", r"\bar{\mathbf{u}}_{1p}", component="u_{1p}"), name="image_in_camera_1")
u2 = c.variable("var-u2", vector("u_2p", r"\bar{\mathbf{u}}_{2p}", component="u_{2p}"), name="image_in_camera_2")
lam1 = c.variable("var-lam1", scalar("lambda_1p", r"\lambda_{1p}"), name="depth_in_camera_1")
lam2 = c.variable("var-lam2", scalar("lambda_2p", r"\lambda_{2p}"), name="depth_in_camera_2")

q1 = c.define("def-q1", vector("q_1", r"\bar{\mathbf{q}}_1", component="q_1"), -MatMul(Q1, t1), name="column_1_eq_neg_block_mul_centre")
q2 = c.define("def-q2", vector("q_2", r"\bar{\mathbf{q}}_2", component="q_2"), -MatMul(Q2, t2), name="column_2_eq_neg_block_mul_centre")

#: (10) solved for the centres: the images and depths are free, the centres follow.
SEEN = {t1: s - lam1 * MatMul(Inverse(Q1), u1), t2: s - lam2 * MatMul(Inverse(Q2), u2)}

c.claim("eq-10-1", eq(lam1 * u1, MatMul(Q1, s) + q1), name="camera_1_equation", label="(10)", where=SEEN, hypotheses=invertible)
c.claim("eq-10-2", eq(lam2 * u2, MatMul(Q2, s) + q2), name="camera_2_equation", label="(10a)", where=SEEN, hypotheses=invertible)
c.claim(
    "eq-11-1",
    eq(MatMul(Inverse(Q1), lam1 * u1 - q1), s),
    name="scene_point_from_camera_1",
    label="(11)",
    where=SEEN,
    hypotheses=invertible,
)
c.claim(
    "eq-11-2",
    eq(MatMul(Inverse(Q2), lam2 * u2 - q2), s),
    name="scene_point_from_camera_2",
    label="(11a)",
    where=SEEN,
    hypotheses=invertible,
)
c.claim(
    "eq-12",
    eq(MatMul(Q2, Inverse(Q1), lam1 * u1 - q1), lam2 * u2 - q2),
    name="scene_point_eliminated",
    label="(12)",
    where=SEEN,
    hypotheses=invertible,
)

# -- the notation (13) and the equation (14) -----------------------------------

H = c.define("def-H", matrix("H_12", r"\mathbf{H}_{12}", component="H_{12}"), MatMul(Q2, Inverse(Q1)), name="homography_eq_block_2_mul_inv_block_1", label="(13)")
p21 = c.define("def-p21", vector("p_21", r"\mathbf{p}_{21}", component="p_{21}"), q2 - MatMul(H, q1), name="p21_eq_column_2_sub_homography_column_1", label="(13a)")
n2 = c.define("def-n", vector("n_2p", r"\bar{\mathbf{n}}_{2p}", component="n_{2p}"), -MatMul(H, u1), name="n_eq_neg_homography_mul_image_1", label="(13b)")

c.claim("eq-14", eq(lam2 * u2 + lam1 * n2, p21), name="depths_solve_vector_equation", label="(14)", where=SEEN, hypotheses=invertible)
c.claim(
    "p21-eq-image-of-centre",
    eq(p21, MatMul(Q2, t1 - t2)),
    name="p21_eq_block_2_mul_baseline",
    hypotheses=invertible,
)
c.claim(
    "p21-baseline",
    eq(MatMul(Inverse(Q2), p21), t1 - t2),
    name="inv_block_2_mul_p21_eq_baseline",
    hypotheses=invertible,
)
c.departure(
    "dep-image-accents",
    title="The accents of the image vectors",
    printed=(
        r"The image vector is bold with a bar, $\bar{\mathbf{u}}$, in (4), (10)–(14), the first method's (15) "
        r"and (24); with an arrow, $\vec{u}$, in the second method's (15) and (16) and in (18), (19) and (21); "
        r"bare bold, $\mathbf{u}_{2p}$, in (17), beside $\vec{u}_{1p}$. The carried image is bare bold, "
        r"$\mathbf{n}_{2p}$, in (13) and (17), with a bar in (14) and the first method's (15), and with an arrow in "
        r"the second method's (15), (16) and (18)."
    ),
    used="One symbol each, bold with a bar, throughout.",
    why=(
        "Each is one vector, the accent changing with the section, not with the quantity: the homogeneous image "
        "of (4), and the first image carried into the second camera with a minus sign, defined once in (13)."
    ),
    uses=("def-n", "eq-14", "eq-15-components", "eq-16", "eq-17", "eq-18", "eq-21", "eq-24"),
)

# -- "one equation remains" ---------------------------------------------------

u = c.variable("var-u", vector("u", r"\bar{\mathbf{u}}", component="u"), name="first_column")
n = c.variable("var-n", vector("n", r"\bar{\mathbf{n}}", component="n"), name="second_column")
p = c.variable("var-p", vector("p", r"\bar{\mathbf{p}}", component="p"), name="right_side")
mu = c.variable("var-c", scalar("c_col", r"\kappa"), name="collinearity_factor")
w = Cross(u, n)

c.claim(
    "one-equation-remains",
    eq(Dot(w, w) * p - Dot(Cross(p, n), w) * u - Dot(Cross(u, p), w) * n, Dot(p, w) * w),
    name="right_side_decomposes_along_columns_and_normal",
)
c.claim(
    "elimination-needs-noncollinear",
    eq(Cross(p, u), 0 * u),
    name="triple_zero_implies_parallel_of_collinear",
    where={n: mu * u},
    expect="REFUTED",
)
c.claim("collinear-equation-is-empty", eq(Dot(p, Cross(u, n)), 0), name="triple_product_vanishes_of_collinear", where={n: mu * u})
