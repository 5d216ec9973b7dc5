"""For implementers: pixels, OpenCV's conventions, residuals and their exact forms.

The earlier chapters prove the fundamental matrix in the site's own
coordinates: dimensionless, centred on the principal point, a camera given by
its block ``Q_f`` and its centre ``t_f``. An implementer meets pixels, OpenCV's
``tvec``, an essential matrix, and residuals to threshold. This chapter checks
each bridge: how centred coordinates map to pixels and which way the axes point;
how ``t_f`` relates to ``tvec`` and the relative pose; which calibration sits on
which side of ``E``; why comparing two fundamental matrices must not divide by
``F_33``; and the exact forms of the algebraic residual, the point-line distance,
the Sampson distance and the symmetric epipolar distance that the NumPy reference
``reference/epipolar.py`` computes.

Main definitions
----------------
* impl-def-A, impl-def-xbar      the pixel map x = N u + c_x, y = N v + c_y
* impl-def-tvec, impl-def-tvec1, impl-def-tvec2   OpenCV's tvec = -R t
* impl-def-P-px                  the camera matrix in pixels, A_f M_f
* impl-def-E                     the essential matrix E = [t]x R
* impl-def-F-px                  the fundamental matrix in pixels, A_2^-T F A_1^-1
* impl-def-W                     g f^T - f g^T, the scale-free mismatch of two matrices
* impl-def-l1, impl-def-l2, impl-def-r   the two epipolar lines and the algebraic residual
* impl-def-grad, impl-def-step, impl-def-sampson, impl-def-symmetric   Sampson and symmetric distances

Main statements
---------------
* impl-j-down              frame_j_eq_k_cross_i : j_f = k_f x i_f (rows grow downward)
* impl-pixels              pixel_point_eq_width_mul_image_add_principal_point
* impl-pixel-edges         sensor edges u = -1/2, 1/2 are pixel edges -1/2, N - 1/2 when c_x = (N - 1)/2
* impl-K-pixels            pixel_map_mul_calibration_eq_opencv_camera_matrix : A K = (f_x, f_y, c_x, c_y)
* impl-opencv-P            camera_matrix_eq_calibration_mul_rotation_and_tvec : M = K (R | tvec)
* impl-P-px-opencv         pixel_camera_matrix_eq_opencv_camera_matrix_mul_rotation_and_tvec : A M = (A K) (R | tvec)
* impl-relative-pose       camera_2_coordinates_eq_relative_pose_of_camera_1_coordinates
* impl-relative-tvec       relative_translation_eq_tvec_2_sub_rotation_mul_tvec_1
* impl-F-from-E            fundamental_eq_det_K2_mul_K2_inv_transpose_mul_essential_mul_K1_inv
* impl-E-order-witness     REFUTED on purpose: R [t]x in place of [t]x R
* impl-swap-transpose      swapping the images transposes F
* impl-F-px-constraint, impl-F-px-cameras   the constraint in pixels, and det(A_2) from the site's formula
* impl-F33-zero-of-axes-meet   F_33 = 0 whenever the optical axes meet
* impl-scale-residual, impl-scale-gap, impl-scale-multiple   the rule for "equal up to scale and sign"
* impl-F-well-conditioned  F = [Q_2 (t_1 - t_2)]x Q_2 Q_1^-1, the form the reference computes
* impl-F-from-projections  F from the two 3x4 camera matrices
* impl-F-mul-adj, impl-adj-mul-F   F adj F = adj F F = det F I: both epipoles from F alone
* impl-adj-H-epipole       adj(H_12) p_21 = -det(H_12) e_1, so adj F = -det(H_12) e_1 e_2^T
* impl-epipole-third       the third coordinate of Q b is k . b (an epipole at infinity)
* impl-residual-symmetric, impl-foot-on-line, impl-foot-distance
* impl-residual-expansion, impl-sampson-step, impl-sampson-shortest, impl-symmetric

Notation
--------
``A_f`` maps centred image coordinates to pixels; a superscript cv marks OpenCV's
quantities; ``l_1 = F^T u_2`` and ``l_2 = F u_1`` are the epipolar lines in images
1 and 2; ``r`` is the algebraic residual ``u_2^T F u_1``.

References
----------
* [seed] sections "Fundamental matrix" and "Epipolar geometry", eqs. (13), (23), (24)
* [HZ] R. Hartley, A. Zisserman, Multiple View Geometry, 2nd ed., sec. 9.6 (eq. 9.8), sec. 11.4.3 (eqs. 11.9, 11.10)
* [OpenCV] calib3d: findFundamentalMat, computeCorrespondEpilines, sampsonDistance, recoverPose, projectPoints
"""

from __future__ import annotations

from sympy import Determinant, ImmutableMatrix, Integer, Inverse, MatMul, Rational, Trace, Transpose, ZeroMatrix

from litproof import Adj, Chapter, Cross, Dot, HStack, Skew, VStack, components, eq, matrix, ne, scalar, vector

from . import ch1_pinhole as pinhole
from .ch2_fundamental import Q1, Q2, H, invertible, lam1, lam2, p21, q1, s, t1, t2, u1, u2
from .ch4_second_method import F
from .ch5_epipolar import K1, K2, M2, R1, R2, Rrel, a_vec, e1, k, trel
from .ch5_epipolar import W as W1

chapter = Chapter("implementation")
c = chapter

E3 = ImmutableMatrix([0, 0, 1])

# -- image axes and pixels ------------------------------------------------------

c.claim("impl-j-down", eq(Cross(pinhole.k, pinhole.i), pinhole.j), name="frame_j_eq_k_cross_i")

cx = c.variable("impl-var-cx", scalar("c_x", "c_x"), name="principal_point_column")
cy = c.variable("impl-var-cy", scalar("c_y", "c_y"), name="principal_point_row")
A = c.define(
    "impl-def-A",
    matrix("A_f", r"\mathbf{A}_f"),
    ImmutableMatrix([[pinhole.N, 0, cx], [0, pinhole.N, cy], [0, 0, 1]]),
    name="pixel_map_of_width_and_principal_point",
)
xbar = c.define("impl-def-xbar", vector("x_fp", r"\bar{\mathbf{x}}_{fp}"), MatMul(A, pinhole.ubar), name="pixel_point_eq_pixel_map_mul_image")
c.claim(
    "impl-pixels",
    eq(xbar, ImmutableMatrix([pinhole.N * pinhole.u + cx, pinhole.N * pinhole.v + cy, 1])),
    name="pixel_point_eq_width_mul_image_add_principal_point",
)
half = Rational(1, 2)
c.claim(
    "impl-pixel-edges",
    eq(MatMul(A, ImmutableMatrix([[-half, half], [0, 0], [1, 1]])), ImmutableMatrix([[-half, pinhole.N - half], [cy, cy], [1, 1]])),
    name="sensor_edges_eq_outer_pixel_edges_of_centred_principal_point",
    where={cx: (pinhole.N - 1) / 2},
)
c.claim(
    "impl-K-pixels",
    eq(MatMul(A, pinhole.K), ImmutableMatrix([[pinhole.l / pinhole.ue, 0, cx], [0, pinhole.l / pinhole.ve, cy], [0, 0, 1]])),
    name="pixel_map_mul_calibration_eq_opencv_camera_matrix",
)

# -- OpenCV's tvec and the relative pose -------------------------------------------

tvec = c.define("impl-def-tvec", vector("tvec_f", r"\mathbf{t}^{\mathrm{cv}}_f"), -MatMul(pinhole.R, pinhole.t), name="opencv_tvec_eq_neg_rotation_mul_centre")
c.claim("impl-opencv-P", eq(pinhole.M, MatMul(pinhole.K, HStack(pinhole.R, tvec))), name="camera_matrix_eq_calibration_mul_rotation_and_tvec")
P_px = c.define("impl-def-P-px", matrix("P_px", r"\mathbf{P}^{\mathrm{px}}_f", 3, 4), MatMul(A, pinhole.M), name="pixel_camera_matrix_eq_pixel_map_mul_camera_matrix")
c.claim(
    "impl-P-px-opencv",
    eq(P_px, MatMul(MatMul(A, pinhole.K), HStack(pinhole.R, tvec))),
    name="pixel_camera_matrix_eq_opencv_camera_matrix_mul_rotation_and_tvec",
)

tvec1 = c.define("impl-def-tvec1", vector("tvec_1", r"\mathbf{t}^{\mathrm{cv}}_1"), -MatMul(R1, t1), name="opencv_tvec_1_eq_neg_rotation_mul_centre")
tvec2 = c.define("impl-def-tvec2", vector("tvec_2", r"\mathbf{t}^{\mathrm{cv}}_2"), -MatMul(R2, t2), name="opencv_tvec_2_eq_neg_rotation_mul_centre")
c.claim(
    "impl-relative-pose",
    eq(MatMul(R2, s - t2), MatMul(Rrel, R1, s - t1) + trel),
    name="camera_2_coordinates_eq_relative_pose_of_camera_1_coordinates",
)
c.claim("impl-relative-tvec", eq(trel, tvec2 - MatMul(Rrel, tvec1)), name="relative_translation_eq_tvec_2_sub_rotation_mul_tvec_1")

E = c.define("impl-def-E", matrix("E_ess", r"\mathbf{E}"), MatMul(Skew(trel), Rrel), name="essential_eq_skew_translation_mul_rotation")
c.claim(
    "impl-F-from-E",
    eq(MatMul(Skew(MatMul(K2, trel)), K2, Rrel, Inverse(K1)), Determinant(K2) * MatMul(Transpose(Inverse(K2)), E, Inverse(K1))),
    name="fundamental_eq_det_K2_mul_K2_inv_transpose_mul_essential_mul_K1_inv",
    keep=[trel, Rrel],
)
c.claim(
    "impl-E-order-witness",
    eq(MatMul(Skew(MatMul(K2, trel)), K2, Rrel, Inverse(K1)), Determinant(K2) * MatMul(Transpose(Inverse(K2)), Rrel, Skew(trel), Inverse(K1))),
    name="fundamental_eq_with_rotation_before_skew",
    keep=[trel, Rrel],
    expect="REFUTED",
)

# -- orientation, pixels and scale -----------------------------------------------------

c.claim(
    "impl-swap-transpose",
    eq(MatMul(Transpose(u1), Transpose(F), u2), MatMul(Transpose(u2), F, u1)),
    name="swapped_constraint_eq_transpose",
    keep=[F],
)

_A1, _A2 = matrix("A_1", r"\mathbf{A}_1", component="A_1"), matrix("A_2", r"\mathbf{A}_2", component="A_2")
A1 = c.variable("impl-var-A1", _A1, name="pixel_map_1", hypotheses=[ne(Determinant(_A1))])
A2 = c.variable("impl-var-A2", _A2, name="pixel_map_2", hypotheses=[ne(Determinant(_A2))])
F_px = c.define(
    "impl-def-F-px",
    matrix("F_px", r"\mathbf{F}^{\mathrm{px}}"),
    MatMul(Transpose(Inverse(A2)), F, Inverse(A1)),
    name="pixel_fundamental_eq_inverse_transpose_map_2_mul_fundamental_mul_inverse_map_1",
)
c.claim(
    "impl-F-px-constraint",
    eq(MatMul(Transpose(MatMul(A2, u2)), F_px, MatMul(A1, u1)), MatMul(Transpose(u2), F, u1)),
    name="pixel_constraint_eq_centred_constraint",
    keep=[F],
)
c.claim(
    "impl-F-px-cameras",
    eq(MatMul(Skew(MatMul(A2, p21)), A2, H, Inverse(A1)), Determinant(A2) * F_px),
    name="fundamental_of_pixel_cameras_eq_det_map_2_mul_pixel_fundamental",
    keep=[p21, H],
)
c.claim(
    "impl-F33-zero-of-axes-meet",
    eq(MatMul(Transpose(E3), F, E3), ZeroMatrix(1, 1)),
    name="fundamental_33_eq_zero_of_optical_axes_meet",
    where={t1: s - lam1 * MatMul(Inverse(Q1), E3), t2: s - lam2 * MatMul(Inverse(Q2), E3)},
    hypotheses=invertible,
)

# -- equal up to scale and sign --------------------------------------------------------

f = c.variable("impl-var-f", vector("f_9", r"\mathbf{f}", 9, component="f"), name="entries_of_first_matrix")
g = c.variable("impl-var-g", vector("g_9", r"\mathbf{g}", 9, component="g"), name="entries_of_second_matrix")
W = c.define("impl-def-W", matrix("W_fg", r"\mathbf{W}", 9, 9), MatMul(g, Transpose(f)) - MatMul(f, Transpose(g)), name="mismatch_eq_antisymmetric_outer_product")
c.claim("impl-scale-residual", eq(Dot(f, f) * g - Dot(f, g) * f, MatMul(W, f)), name="projection_residual_eq_mismatch_mul_f")
c.claim("impl-scale-gap", eq(Trace(MatMul(Transpose(W), W)), 2 * (Dot(f, f) * Dot(g, g) - Dot(f, g) ** 2)), name="mismatch_norm_sq_eq_twice_lagrange_gap")
c.claim("impl-scale-multiple", eq(W, ZeroMatrix(9, 9)), name="mismatch_eq_zero_of_multiple", where={g: k * f})

# -- the forms the reference computes -----------------------------------------------------

c.claim(
    "impl-F-well-conditioned",
    eq(F, MatMul(Skew(MatMul(Q2, t1 - t2)), Q2, Inverse(Q1))),
    name="fundamental_eq_skew_block_2_mul_baseline_mul_homography",
    hypotheses=invertible,
)
centre_1 = VStack(-MatMul(Inverse(Q1), q1), Integer(1))
c.claim(
    "impl-F-from-projections",
    eq(MatMul(Skew(MatMul(M2, centre_1)), Q2, Inverse(Q1)), F),
    name="fundamental_eq_skew_camera_2_image_of_centre_1_mul_homography",
    hypotheses=invertible,
)
#: camera 1 by the inverse of its block, as in Chapter 5: H_12 = Q_2 W_1 is then polynomial
BY_INVERSE = {Q1: Inverse(W1)}
c.claim(
    "impl-adj-H-epipole",
    eq(MatMul(Adj(H), p21), -Determinant(H) * e1),
    name="adj_homography_mul_p21_eq_neg_det_mul_epipole_1",
    where=BY_INVERSE,
    hypotheses=[*invertible, ne(Determinant(W1))],
)
c.claim("impl-F-mul-adj", eq(MatMul(F, Adj(F)), Determinant(F) * ImmutableMatrix.eye(3)), name="fundamental_mul_adj_eq_det_mul_one", keep=[F])
c.claim("impl-adj-mul-F", eq(MatMul(Adj(F), F), Determinant(F) * ImmutableMatrix.eye(3)), name="adj_mul_fundamental_eq_det_mul_one", keep=[F])
c.claim("impl-epipole-third", eq(Dot(E3, MatMul(pinhole.Q, a_vec)), Dot(pinhole.k, a_vec)), name="third_image_coordinate_eq_axis_dot")

# -- residuals and distances ---------------------------------------------------------------

l2 = c.define("impl-def-l2", vector("l_2", r"\boldsymbol{\ell}_2", component=r"\ell_2"), MatMul(F, u1), name="line_in_image_2_eq_fundamental_mul_image_1")
l1 = c.define(
    "impl-def-l1", vector("l_1", r"\boldsymbol{\ell}_1", component=r"\ell_1"), MatMul(Transpose(F), u2), name="line_in_image_1_eq_fundamental_transpose_mul_image_2"
)
r = c.define("impl-def-r", scalar("r_alg", "r"), Dot(u2, l2), name="algebraic_residual_eq_image_2_dot_line_2")
c.claim("impl-residual-symmetric", eq(r, Dot(u1, l1)), name="algebraic_residual_eq_image_1_dot_line_1", keep=[F])

line = c.variable("impl-var-line", vector("l_any", r"\boldsymbol{\ell}", component=r"\ell"), name="any_line")
px, py = (c.variable(f"impl-var-{n}", scalar(f"{n}_pt", n), name=f"point_{n}") for n in ("x", "y"))
L = components(line)
point = ImmutableMatrix([px, py, 1])
normal_sq = L[1] ** 2 + L[2] ** 2
offset = (Dot(line, point) / normal_sq) * ImmutableMatrix([L[1], L[2], 0])
c.claim("impl-foot-on-line", eq(Dot(line, point - offset), 0), name="foot_of_perpendicular_on_line", hypotheses=[ne(normal_sq)])
c.claim(
    "impl-foot-distance", eq(Dot(offset, offset), Dot(line, point) ** 2 / normal_sq), name="squared_distance_eq_residual_sq_over_normal_sq", hypotheses=[ne(normal_sq)]
)

delta = c.variable("impl-var-delta", vector("delta_4", r"\boldsymbol{\delta}", 4, component=r"\delta"), name="step_of_both_points")
D = components(delta)
L1, L2 = components(l1), components(l2)
grad = c.define(
    "impl-def-grad", vector("grad_r", r"\boldsymbol{\gamma}", 4), ImmutableMatrix([L1[1], L1[2], L2[1], L2[2]]), name="residual_gradient_eq_line_coefficients"
)
d1, d2 = ImmutableMatrix([D[1], D[2], 0]), ImmutableMatrix([D[3], D[4], 0])
c.claim(
    "impl-residual-expansion",
    eq(Dot(u2 + d2, MatMul(F, u1 + d1)), r + Dot(grad, delta) + Dot(d2, MatMul(F, d1))),
    name="moved_residual_eq_residual_add_gradient_dot_step_add_bilinear",
    keep=[F],
)
gg = Dot(grad, grad)
moving = ne(gg)
step = c.define(
    "impl-def-step",
    vector("delta_star", r"\boldsymbol{\delta}^{*}", 4),
    -(r / gg) * grad,
    name="shortest_step_eq_neg_residual_over_gradient_sq_mul_gradient",
    hypotheses=[moving],
)
sampson = c.define("impl-def-sampson", scalar("d_sampson", r"d_{\mathrm{S}}^2"), r**2 / gg, name="sampson_eq_residual_sq_over_gradient_sq", hypotheses=[moving])
c.claim(
    "impl-sampson-step",
    eq(ImmutableMatrix([r + Dot(grad, step), Dot(step, step)]), ImmutableMatrix([0, sampson])),
    name="shortest_step_zeroes_linear_residual_and_has_length_sq_sampson",
    keep=[F],
    hypotheses=[moving],
)
c.claim(
    "impl-sampson-shortest",
    eq(Dot(delta, delta), sampson + Dot(delta - step, delta - step) - 2 * (r / gg) * (r + Dot(grad, delta))),
    name="step_length_sq_eq_sampson_add_square_sub_linear_residual",
    keep=[F],
    hypotheses=[moving],
)
n1, n2 = L1[1] ** 2 + L1[2] ** 2, L2[1] ** 2 + L2[2] ** 2
symmetric = c.define(
    "impl-def-symmetric",
    scalar("d_symmetric", r"d_{\mathrm{sym}}^2"),
    r**2 / n2 + r**2 / n1,
    name="symmetric_distance_eq_sum_of_squared_point_line_distances",
    hypotheses=[ne(n1), ne(n2)],
)
c.claim(
    "impl-symmetric",
    eq(symmetric, Dot(l2, u2) ** 2 / n2 + Dot(l1, u1) ** 2 / n1),
    name="symmetric_distance_eq_sum_of_point_line_distances",
    keep=[F],
    hypotheses=[ne(n1), ne(n2)],
)
