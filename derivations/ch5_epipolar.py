"""Epipolar geometry and the fundamental matrix (the section of that name, eq. (24)).

The constraint (24) ties the two images of every scene point. This chapter
checks what the paper says about it: F is defined up to a factor, it has seven
independent parameters of its nine entries, and ``F u_1`` is a line that the
second image must lie on. It then adds what implementers need: the epipoles,
the rank of F, the degenerate configurations, and the exact relation, scale
included, to the two forms found in Hartley and Zisserman.

Main definitions
----------------
* def-e1, def-e2       the epipoles: each camera's image of the other's centre
* def-M1, def-M2, def-C1, def-X   the 3x4 camera matrices, camera 1's centre, a right inverse

Main statements
---------------
* eq-24, eq-24-det               the constraint and det F = 0
* F-up-to-scale                   u_2^T (c F) u_1 = c u_2^T F u_1
* F-eight-before-scale, F-seven-parameters   Jacobian ranks 8 and 7 at a rational camera pair
* ray-image-is-line, epipolar-line-contains-ray-image   every point of the ray of u_1 images onto F u_1
* fundamental-transpose-mul-epipole-eq-zero, fundamental-mul-epipole-eq-zero
* epipole-2-eq-p21                e_2 = p_21: the epipole is the image of the other centre
* epipolar-line-through-epipole   every line F u_1 passes through e_2
* epipole-constrains-nothing      u_2^T F e_1 = 0 for every u_2: at the epipole there is no line
* adj-skew-mul, det-adj, trace-outer   the rank-two argument
* rank-F-example, rank-F-coincident   rank F = 2 at a camera pair, 0 when the centres coincide
* adj-F, trace-H-adj-F     the argument applied to F itself: tr(H adj F) = det H |p_21|^2
* det-H, det-H-ne-zero     det H_12 = det Q_2 / det Q_1 != 0: invertible blocks give an invertible homography
* coincident-centres-F-zero, coincident-centres-homography
* hz-centre, hz-epipole, hz-right-inverse, hz-right-inverse-form, hz-pinv, hz-F   F = [e']x P' P^+, scale 1
* skew-mul-matrix, hz-essential, hz-essential-1   F = det(K_2) K_2^-T [t]x R K_1^-1
* dep-*                  departures from the print, shown in the errata chapter

References
----------
* [seed] section "Epipolar geometry and the fundamental matrix", eq. (24)
* [HZ] R. Hartley, A. Zisserman, Multiple View Geometry, 2nd ed., sec. 9.2, eqs. (9.1), (9.2); result 9.9
"""

from __future__ import annotations

from pathlib import Path

from sympy import Determinant, Identity, ImmutableMatrix, Integer, Inverse, MatMul, Trace, Transpose, ZeroMatrix

from litproof import Adj, Chapter, Dot, HStack, JacobianRank, Library, Rank, Skew, VStack, eq, free_components, matrix, ne, scalar, vector

from .ch2_fundamental import Q1, Q2, SEEN, H, invertible, p, p21, q1, q2, s, t1, t2, u1, u2
from .ch4_second_method import F

chapter = Chapter("epipolar")
c = chapter

form = MatMul(Transpose(u2), F, u1)
c.claim("eq-24", eq(form, ZeroMatrix(1, 1)), name="epipolar_constraint_restated", label="(24)", where=SEEN)
c.claim("eq-24-det", eq(Determinant(F), 0), name="det_fundamental_eq_zero_restated", label="(24a)")
c.departure(
    "dep-eq-24-transpose",
    title="The missing transpose in (24)",
    printed=(
        r"(24) prints the product $\bar{\mathbf{u}}_{2p} \mathbf{F} \bar{\mathbf{u}}_{1p}$, set to zero: "
        "the second image vector, a column, stands left of F with no transpose, as in (21)."
    ),
    used="The transpose of the second image on the left, as in the notes' (21) and in the paper's own line equation below (24).",
    why="The image vectors are columns (4); a column times a 3 x 3 matrix is not defined. As in (21), the printed form is no statement at all, so it is a departure.",
    uses=("eq-24", "eq-21"),
)

# -- defined up to a factor; seven parameters -------------------------------------

k = c.variable("var-k", scalar("k_scale", "k"), name="scale_factor")
c.claim("F-up-to-scale", eq(MatMul(Transpose(u2), k * F, u1), k * form), name="constraint_scales_with_fundamental")

#: a generic rational camera pair, for the Jacobian
CAMERA_PAIR = {
    Q1: ImmutableMatrix([[2, 1, 0], [0, 3, 1], [1, 0, 2]]),
    Q2: ImmutableMatrix([[1, 0, 2], [1, 2, 0], [0, 1, 3]]),
    t1: ImmutableMatrix([1, 2, 3]),
    t2: ImmutableMatrix([3, -1, 2]),
}
theta = c.variable("var-theta", scalar("theta_cam", r"\theta"), name="camera_parameters")
# Parameterise camera 1 by W = Q_1^{-1}: inversion is a local diffeomorphism of the invertible
# matrices, so the rank is the same, and F becomes a polynomial in the parameters.
W = c.variable("var-W", matrix("W_1", r"\mathbf{W}_1", component="W_1"), name="inverse_of_camera_1_block")
BY_INVERSE = {Q1: Inverse(W)}
params = [x for leaf in (W, Q2, t1, t2) for x in free_components(leaf)]
values = [x for leaf in (W, Q2, t1, t2) for x in (CAMERA_PAIR[Q1].inv() if leaf is W else CAMERA_PAIR[leaf])]
F_flat = VStack(*(MatMul(Transpose(ImmutableMatrix.eye(3)[:, r]), F, ImmutableMatrix.eye(3)[:, col]) for col in range(3) for r in range(3)))  # vec F
c.claim(
    "F-eight-before-scale",
    eq(JacobianRank(F_flat, params, values, theta), 8),
    name="jacobian_rank_of_fundamental_eq_eight",
    where=BY_INVERSE,
    hypotheses=[ne(Determinant(W))],
)
F33 = MatMul(Transpose(ImmutableMatrix.eye(3)[:, 2]), F, ImmutableMatrix.eye(3)[:, 2])
F_ratios = VStack(*(MatMul(Transpose(ImmutableMatrix.eye(3)[:, r]), F, ImmutableMatrix.eye(3)[:, col]) for r in range(3) for col in range(3) if (r, col) != (2, 2)))
c.claim(
    "F-seven-parameters",
    eq(JacobianRank(MatMul(Inverse(F33), F_ratios.T).T, params, values, theta), 7),
    name="jacobian_rank_of_fundamental_up_to_scale_eq_seven",
    where=BY_INVERSE,
    hypotheses=[ne(Determinant(W))],
)

# -- the epipolar line ------------------------------------------------------------------

mu = c.variable("var-mu2", scalar("mu_ray", r"\mu_{1}"), name="depth_along_ray")
ray_image = MatMul(Q2, t1 + mu * MatMul(Inverse(Q1), u1)) + q2
c.claim("ray-image-is-line", eq(ray_image, p21 + mu * MatMul(H, u1)), name="image_of_ray_eq_epipole_add_multiple")
c.claim("epipolar-line-contains-ray-image", eq(Dot(ray_image, MatMul(F, u1)), 0), name="ray_image_on_epipolar_line")
c.departure(
    "dep-epipolar-line-index",
    title="The point index of the epipolar line",
    printed="The epipolar line is introduced for a point with the first image indexed 0, then written with the first image indexed p.",
    used="One scene point p throughout: the line of the first image of point p.",
    why="The line belongs to the point whose first image is fixed; the two indices name the same point.",
    uses=("ray-image-is-line", "epipolar-line-contains-ray-image"),
)

# -- epipoles ----------------------------------------------------------------------------

e2 = c.define("def-e2", vector("e_2", r"\bar{\mathbf{e}}_2"), MatMul(Q2, t1) + q2, name="epipole_2_eq_image_of_centre_1")
e1 = c.define("def-e1", vector("e_1", r"\bar{\mathbf{e}}_1"), MatMul(Q1, t2) + q1, name="epipole_1_eq_image_of_centre_2")
c.claim("epipole-2-eq-p21", eq(e2, p21), name="epipole_2_eq_p21")
c.claim("fundamental-transpose-mul-epipole-eq-zero", eq(MatMul(Transpose(F), e2), ZeroMatrix(3, 1)), name="fundamental_transpose_mul_epipole_eq_zero")
c.claim("fundamental-mul-epipole-eq-zero", eq(MatMul(F, e1), ZeroMatrix(3, 1)), name="fundamental_mul_epipole_eq_zero")
c.claim("epipolar-line-through-epipole", eq(Dot(e2, MatMul(F, u1)), 0), name="epipolar_line_through_epipole")
c.claim("epipole-constrains-nothing", eq(MatMul(Transpose(u2), F, e1), ZeroMatrix(1, 1)), name="every_image_satisfies_constraint_of_epipole")
c.departure(
    "dep-epipolar-line-at-epipole",
    title="No epipolar line at the epipole",
    printed="The last paragraph: for a first image, the second image satisfies the equation of a line whose coefficients are F times the first image.",
    used="A line for every first image except the epipole of the first camera, where F times the image is zero and the equation holds for every second image.",
    why=(
        "The camera's own epipole is a null vector of F, so the 'line' has all three coefficients zero: every point of the second "
        "image satisfies it. The paper's sentence holds for every other first image."
    ),
    uses=("fundamental-mul-epipole-eq-zero", "epipole-constrains-nothing", "epipolar-line-contains-ray-image"),
)

# -- rank two ------------------------------------------------------------------------------

G = c.variable("var-G", matrix("G", r"\mathbf{G}", component="G"), name="any_matrix")
c.claim("adj-skew-mul", eq(Adj(MatMul(Skew(p), G)), MatMul(Adj(G), p, Transpose(p))), name="adj_skew_mul_eq_adj_mul_outer")
c.claim("det-adj", eq(Determinant(Adj(G)), Determinant(G) ** 2), name="det_adj_eq_det_sq")
c.claim("trace-outer", eq(Trace(MatMul(p, Transpose(p))), Dot(p, p)), name="trace_outer_eq_norm_sq")
# F = [p_21]x H_12 itself, for every value of p_21 and H_12 (kept free: a stronger statement than for the cameras' values)
c.claim("adj-F", eq(Adj(F), MatMul(Adj(H), p21, Transpose(p21))), name="adj_fundamental_eq_adj_homography_mul_outer_p21", keep=[H, p21])
c.claim(
    "trace-H-adj-F",
    eq(Trace(MatMul(H, Adj(F))), Determinant(H) * Dot(p21, p21)),
    name="trace_homography_mul_adj_fundamental_eq_det_mul_norm_sq",
    keep=[H, p21],
)
# Q_1, Q_2 invertible => det H_12 != 0, so the trace above is zero exactly when p_21 is
c.claim("det-H", eq(Determinant(H), Determinant(Q2) / Determinant(Q1)), name="det_homography_eq_det_2_over_det_1", hypotheses=invertible)
c.claim("det-H-ne-zero", ne(Determinant(H)), name="det_homography_ne_zero_of_invertible", hypotheses=invertible)
c.claim("rank-F-example", eq(Rank(F), 2), name="rank_fundamental_eq_two_of_example", where=CAMERA_PAIR)
c.claim("rank-F-coincident", eq(Rank(F), 0), name="rank_fundamental_eq_zero_of_coincident_example", where={**CAMERA_PAIR, t2: CAMERA_PAIR[t1]})

# -- degenerate configurations --------------------------------------------------------------

c.claim("coincident-centres-F-zero", eq(F, ZeroMatrix(3, 3)), name="fundamental_eq_zero_of_coincident_centres", where={t2: t1})
c.claim(
    "coincident-centres-homography",
    eq(MatMul(Q2, s) + q2, MatMul(H, MatMul(Q1, s) + q1)),
    name="images_related_by_homography_of_coincident_centres",
    where={t2: t1},
)

# -- Hartley and Zisserman: F = [e']x P' P^+ ---------------------------------------------------

M1 = c.define("def-M1", matrix("M_1", r"\mathbf{M}_1", 3, 4), HStack(Q1, q1), name="camera_matrix_1")
M2 = c.define("def-M2", matrix("M_2", r"\mathbf{M}_2", 3, 4), HStack(Q2, q2), name="camera_matrix_2")
C1 = c.define("def-C1", vector("C_1", r"\mathbf{C}_1", 4), VStack(t1, Integer(1)), name="homogeneous_centre_1")
y = c.variable("var-y", vector("y", r"\mathbf{y}", component="y"), name="free_row")
X = c.define("def-X", matrix("X", r"\mathbf{X}", 4, 3), VStack(Inverse(Q1) + MatMul(t1, Transpose(y)), Transpose(y)), name="right_inverse_of_camera_1")
A = c.variable("var-A", matrix("A", r"\mathbf{A}", component="A"), name="top_block")
b = c.variable("var-b", vector("b", r"\mathbf{b}", component="b"), name="bottom_row")

c.claim("hz-centre", eq(MatMul(M1, C1), ZeroMatrix(3, 1)), name="camera_1_annihilates_its_centre")
c.claim("hz-epipole", eq(MatMul(M2, C1), p21), name="camera_2_image_of_centre_1_eq_p21")
c.claim("hz-right-inverse", eq(MatMul(M1, X), Identity(3)), name="camera_1_mul_right_inverse_eq_one")
c.claim(
    "hz-right-inverse-form",
    eq(A - (Inverse(Q1) + MatMul(t1, Transpose(b))), MatMul(Inverse(Q1), MatMul(M1, VStack(A, Transpose(b))) - Identity(3))),
    name="every_right_inverse_has_the_form",
)
M1_pinv = MatMul(Transpose(M1), Inverse(MatMul(M1, Transpose(M1))))
c.claim("hz-pinv", eq(MatMul(M1, M1_pinv), Identity(3)), name="pseudo_inverse_is_a_right_inverse", hypotheses=[ne(Determinant(MatMul(M1, Transpose(M1))))])
c.claim("hz-F", eq(MatMul(Skew(MatMul(M2, C1)), M2, X), F), name="skew_epipole_mul_camera_2_mul_right_inverse_eq_fundamental")

# -- Hartley and Zisserman: F = K2^-T [t]x R K1^-1 ----------------------------------------------

_KK = matrix("K_any", r"\mathbf{K}", component="K")  # any invertible matrix: the lemma below
_K1, _K2 = matrix("K_1", r"\mathbf{K}_1", component="K_1"), matrix("K_2", r"\mathbf{K}_2", component="K_2")
K1 = c.variable("var-K1", _K1, name="calibration_1", hypotheses=[ne(Determinant(_K1))])
K2 = c.variable("var-K2", _K2, name="calibration_2", hypotheses=[ne(Determinant(_K2))])
_R1 = matrix("R_1", r"\mathbf{R}_1", component="R_1")
R1 = c.variable("var-R1", _R1, name="rotation_1", hypotheses=[ne(Determinant(_R1))])
R2 = c.variable("var-R2", matrix("R_2", r"\mathbf{R}_2", component="R_2"), name="rotation_2")
Rrel = c.define("def-Rrel", matrix("R_21", r"\mathbf{R}"), MatMul(R2, Inverse(R1)), name="relative_rotation")
trel = c.define("def-trel", vector("t_21", r"\mathbf{t}"), MatMul(R2, t1 - t2), name="relative_translation")
a_vec = c.variable("var-a", vector("a_any", r"\mathbf{a}", component="a"), name="any_vector")
KK = c.variable("var-KK", _KK, name="any_invertible_matrix", hypotheses=[ne(Determinant(_KK))])
c.claim(
    "skew-mul-matrix",
    eq(MatMul(Skew(MatMul(KK, a_vec)), KK), Determinant(KK) * MatMul(Transpose(Inverse(KK)), Skew(a_vec))),
    name="skew_of_product_mul_matrix_eq_det_mul_inverse_transpose_skew",
)
KR = {Q1: MatMul(K1, R1), Q2: MatMul(K2, R2)}
c.claim(
    "hz-essential-1",
    eq(F, MatMul(Skew(MatMul(K2, trel)), K2, Rrel, Inverse(K1))),
    name="fundamental_eq_skew_calibrated_translation_mul_calibrated_rotation",
    where=KR,
)
c.claim(
    "hz-essential",
    eq(MatMul(Skew(MatMul(K2, trel)), K2, Rrel, Inverse(K1)), Determinant(K2) * MatMul(Transpose(Inverse(K2)), Skew(trel), Rrel, Inverse(K1))),
    name="fundamental_eq_det_calibration_mul_hartley_zisserman",
    keep=[trel, Rrel],
)


# -- Figure 2 ----------------------------------------------------------------------------------


#: Figure 2's convergent pair: both optical axes pass through the origin, camera 2 stands further back
#: and to the side, so each camera sees the other's centre inside its picture (the epipoles).
FIGURE_2_CENTRES = ((0.0, 0.0, -5.0), (1.6, 0.35, -10.0))
FIGURE_2_SCENE = ((0.0, 0.0, 0.0), (1.1, 0.7, 0.4), (-1.0, 0.8, -0.5), (0.8, -0.9, 0.7), (-0.7, -0.6, 0.3), (0.3, 1.0, -0.8))


def _looking_at_origin(centre):
    """Return the unnormalised quaternion that turns the z axis to look from ``centre`` at the origin."""
    import numpy as np

    k = -np.asarray(centre) / np.linalg.norm(centre)
    return (1.0 + k[2], -k[1], k[0], 0.0)  # the shortest rotation taking e_3 to k


def figure_2_values():
    """Return both images of a few scene points, the fundamental matrix (23) and the epipoles, all from the definitions."""
    import numpy as np

    from . import ch1_pinhole as pinhole
    from . import ch2_fundamental as fundamental
    from . import ch3_first_method as first
    from . import ch4_second_method as second

    library = Library([pinhole.chapter, fundamental.chapter, first.chapter, second.chapter, chapter])
    centres = [np.array(x) for x in FIGURE_2_CENTRES]
    blocks = []
    for centre in centres:
        point = dict(zip((pinhole.qw, pinhole.qx, pinhole.qy, pinhole.qz), _looking_at_origin(centre), strict=True))
        point.update({pinhole.l: 1.0, pinhole.ue: 1 / 640, pinhole.ve: 1 / 640, pinhole.N: 640.0})
        blocks.append(library.evaluate(pinhole.Q, at=point))
    point = {}
    for leaf, value in ((Q1, blocks[0]), (Q2, blocks[1]), (t1, centres[0]), (t2, centres[1])):
        point.update(dict(zip(free_components(leaf), np.ravel(value), strict=True)))
    fundamental_matrix, epipole_2, epipole_1 = (library.evaluate(x, at=point) for x in (F, e2, e1))
    epipole_2, epipole_1 = epipole_2.ravel(), epipole_1.ravel()
    scene = [np.array(x) for x in FIGURE_2_SCENE]
    images = [[b @ (x - c) for x in scene] for b, c in zip(blocks, centres, strict=True)]
    return fundamental_matrix, images, (epipole_1, epipole_2)


def draw_figure_2(path: Path) -> None:
    """Draw the two images one above the other: numbered points, each one's epipolar line from its partner, the epipoles."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fundamental_matrix, (first, second), epipoles = figure_2_values()
    half_width, half_height = 0.5, 0.375  # u in [-1/2, 1/2]; a 640 x 480 sensor
    fig, axes = plt.subplots(2, 1, figsize=(5.2, 7.6))
    colours = plt.cm.tab10(np.arange(len(first)))
    us = np.linspace(-half_width, half_width, 2)
    for n, (ax, own, other) in enumerate(((axes[0], first, second), (axes[1], second, first))):
        for number, (colour, x_own, x_other) in enumerate(zip(colours, own, other, strict=True), start=1):
            line = fundamental_matrix.T @ x_other if n == 0 else fundamental_matrix @ x_other
            ax.plot(us, -(line[0] * us + line[2]) / line[1], color=colour, linewidth=1.3)
            u, v = x_own[0] / x_own[2], x_own[1] / x_own[2]
            ax.scatter(u, v, color=colour, s=36, zorder=3, edgecolor="white", linewidth=0.8)
            ax.annotate(str(number), (u, v), xytext=(5, 5), textcoords="offset points", fontsize=13, color=colour, fontweight="bold")
        e = epipoles[n]
        eu, ev = e[0] / e[2], e[1] / e[2]
        if abs(eu) <= half_width and abs(ev) <= half_height:
            ax.scatter(eu, ev, marker="x", s=70, color="black", zorder=4, linewidth=2)
            ax.annotate(rf"$\bar{{\mathbf{{e}}}}_{n + 1}$", (eu, ev), xytext=(8, -16), textcoords="offset points", fontsize=14)
        ax.set_xlim(-half_width, half_width)
        ax.set_ylim(-half_height, half_height)
        ax.set_aspect("equal")
        ax.set_title(f"image {n + 1}", fontsize=14)
        ax.set_xlabel(rf"$u_{{{n + 1}p}}$", fontsize=13, labelpad=1)
        ax.set_ylabel(rf"$v_{{{n + 1}p}}$", fontsize=13, labelpad=1)
        ax.set_xticks([-0.5, -0.25, 0, 0.25, 0.5])
        ax.set_yticks([-0.25, 0, 0.25])
        ax.tick_params(labelsize=11)
        ax.grid(color="0.9", linewidth=0.6)
    fig.tight_layout(h_pad=1.0)
    fig.savefig(path, format="svg", bbox_inches="tight", pad_inches=0.04, metadata={"Date": None})
    plt.close(fig)


c.figure("fig-2", draw_figure_2, name="epipolar_lines_of_two_views", uses=("def-F", "def-e1", "def-e2"))
