"""The pinhole camera in homogeneous coordinates (the paper's first section).

A camera ``f`` sits at ``t_f`` with a right-handed orthonormal frame
``i_f, j_f, k_f`` (``k_f`` looking at the scene). A scene point ``s_p`` projects
to the image plane by similar triangles; in dimensionless units this is (1),
in homogeneous coordinates it becomes (5)-(7), and (9) splits the camera
matrix into ``Q_f`` and ``q_f`` for the next chapter.

Main definitions
----------------
* var-*      the vocabulary: scene point, camera centre, rotation parameters,
             focal length, pixel sizes, image width, metric image coordinates
* def-frame  i_f, j_f, k_f from a unit-free quaternion (covers every rotation)
* def-u-metric, def-v-metric   similar triangles on the front image plane
* def-g, def-u, def-v-printed   the dimensionless quantities under (1), as printed
* def-v, def-alpha   v in pixel heights and the aspect ratio the notes use (departures);
  def-alpha-printed  the printed aspect ratio
* def-tau, def-tau-v, def-cos-fov   tan of the half fields of view theta_f, phi_f; cos theta_f
* def-u-grid  the horizontal image coordinate on a sheared pixel grid
* def-lambda (2), def-K (3), def-R (3), def-ubar (4), def-S (4),
  def-P, def-M, def-Q, def-q (6)

Main statements
---------------
* frame-orthonormal      rotation_mul_transpose_eq_one : R_f R_f^T = I
* frame-right-handed     frame_cross_eq_k : i_f x j_f = k_f
* rotation-det           det_rotation_eq_one : det R_f = 1
* eq-1-u, eq-1-v         the projection (1), as printed, for pixels of any shape
* eq-1-v-general         v_fp = alpha g_f (j . d)/(k . d): (1) for v in pixel heights
* range-u-*              1/2 -+ u = g_f (tan(theta_f/2) -+ (i . d)/(k . d)): u in [-1/2, 1/2] exactly in the field of view
* range-v-upper, range-v-lower   1/2 -+ v = g_f (tan(theta_f/2) -+ alpha (j . d)/(k . d)): v, in pixel heights, in
                         [-1/2, 1/2] exactly where alpha times the vertical tangent is within tan(theta_f/2)
* range-vhat-*           the printed v lies in [-1/2, 1/2] exactly within the *horizontal* half-angle;
                         at the top edge its margin is (width - height)/(2 width) (range-vhat-top-edge)
* range-v-as-printed     REFUTED: the printed v, over the image width, in [-1/2, 1/2] for every point on the sensor;
                         false on a sensor taller than wide
* range-g-as-printed     REFUTED: g_f <= 1/2 fails for ordinary lenses
* cos-fov-is-cosine      cos(2 atan tau) is the half-angle form of cos theta_f
* g-positive             g_f > 0
* g-half-sign, g-half-weight-pos   1/2 - g_f = -cos theta_f * (positive weight): g_f <= 1/2 iff theta_f >= pi/2
* g-of-fov               g_f = 1 / (2 tan(theta_f/2))
* eq-2-u, eq-2-v, eq-2-v-as-printed   (2); the printed second line REFUTED (aspect ratio inverted)
* aspect-ratio-reciprocal  the printed ratio is the reciprocal of the one used
* KR-rows, KR-product    K_f R_f = (g i, alpha g j, k)^T, stated and derived
* eq-5                   lambda u = K R (s - t) = K (R | -R t) S
* eq-6, shape-*          M = (Q | q) and the sizes; shape-Q-as-printed REFUTED
* eq-7, eq-8, eq-9       the camera equation, its projective meaning, its split form
* line-depth             the point at mu on the line has depth mu lambda: (8) covers a line, not a ray
* dep-*                  departures from the print, shown in the errata chapter
* principal-point        the optical axis images to the origin
* grid-cells, grid-K-sheared, grid-K-rectangular   on a grid sheared by sigma, K gains -sigma g; (3) is sigma = 0

Notation
--------
Bold letters are vectors and matrices; a bar marks a homogeneous vector;
``d`` abbreviates ``s_p - t_f`` in words only, never in the formulas.

References
----------
* [seed] "On the fundamental matrix", section "Equations for the pinhole camera", eqs. (1)-(9)
"""

from __future__ import annotations

from pathlib import Path

from sympy import Determinant, ImmutableMatrix, Integer, MatMul, Rational, Transpose, atan, cos

from litproof import Chapter, Cross, Dims, Dot, HStack, Library, Shape, Step, VStack, eq, free_components, gt, le, matrix, ne, paper_latex, scalar, vector

chapter = Chapter("pinhole")
c = chapter

# -- vocabulary ---------------------------------------------------------------

s = c.variable("var-s", vector("s_p", r"\mathbf{s}_p"), name="scene_point")
t = c.variable("var-t", vector("t_f", r"\mathbf{t}_f"), name="camera_centre")
qw, qx, qy, qz = (c.variable(f"var-q{n}", scalar(f"q_{n}", rf"q_{{{n}}}"), name=f"rotation_parameter_{n}") for n in "wxyz")
l = c.variable("var-l", scalar("l_f", "l_f", positive=True), name="focal_length")
ue = c.variable("var-ue", scalar("ue_f", r"\tilde{u}^{e}_f", positive=True), name="pixel_width")
ve = c.variable("var-ve", scalar("ve_f", r"\tilde{v}^{e}_f", positive=True), name="pixel_height")
N = c.variable("var-N", scalar("N", "N", positive=True), name="image_width_in_pixels")
H = c.variable("var-H", scalar("H", "H", positive=True), name="image_height_in_pixels")
mu = c.variable("var-mu", scalar("mu", r"\mu"), name="ray_parameter")

# -- the camera frame: a general rotation, rationally parameterised -----------

qn = qw**2 + qx**2 + qy**2 + qz**2
rotation_ok = ne(qn, 0)
i = c.define(
    "def-frame-i",
    vector("i_f", r"\mathbf{i}_f"),
    MatMul(1 / qn, ImmutableMatrix([qw**2 + qx**2 - qy**2 - qz**2, 2 * (qx * qy + qw * qz), 2 * (qx * qz - qw * qy)])),
    name="frame_i_of_quaternion",
    hypotheses=[rotation_ok],
)
j = c.define(
    "def-frame-j",
    vector("j_f", r"\mathbf{j}_f"),
    MatMul(1 / qn, ImmutableMatrix([2 * (qx * qy - qw * qz), qw**2 - qx**2 + qy**2 - qz**2, 2 * (qy * qz + qw * qx)])),
    name="frame_j_of_quaternion",
    hypotheses=[rotation_ok],
)
k = c.define(
    "def-frame-k",
    vector("k_f", r"\mathbf{k}_f"),
    MatMul(1 / qn, ImmutableMatrix([2 * (qx * qz + qw * qy), 2 * (qy * qz - qw * qx), qw**2 - qx**2 - qy**2 + qz**2])),
    name="frame_k_of_quaternion",
    hypotheses=[rotation_ok],
)
R = c.define("def-R", matrix("R_f", r"\mathbf{R}_f"), Transpose(HStack(i, j, k)), name="rotation_rows_are_frame", label="(3a)")

c.claim("frame-orthonormal", eq(MatMul(R, Transpose(R)), ImmutableMatrix.eye(3)), name="rotation_mul_transpose_eq_one")
c.claim("frame-right-handed", eq(Cross(i, j), k), name="frame_cross_eq_k")
c.claim("rotation-det", eq(Determinant(R), 1), name="det_rotation_eq_one")

# -- similar triangles and the dimensionless quantities under (1) -------------

d = s - t
depth = Dot(k, d)
in_front = ne(depth, 0)
ut = c.define("def-u-metric", scalar("ut_fp", r"\tilde{u}_{fp}"), l * Dot(i, d) / depth, name="metric_u_by_similar_triangles", hypotheses=[in_front])
vt = c.define("def-v-metric", scalar("vt_fp", r"\tilde{v}_{fp}"), l * Dot(j, d) / depth, name="metric_v_by_similar_triangles", hypotheses=[in_front])
g = c.define("def-g", scalar("g_f", "g_f"), l / (ue * N), name="g_eq_focal_over_image_width", label="(1b)")
u = c.define("def-u", scalar("u_fp", "u_{fp}"), ut / (ue * N), name="u_eq_metric_over_image_width", label="(1c)")
#: v as the paper prints it under (1): divided by the image *width*, like u
v_printed = c.define("def-v-printed", scalar("vhat_fp", r"\hat{v}_{fp}"), vt / (ue * N), name="v_printed_eq_metric_over_image_width", label="(1d), as printed")
#: v as these notes use it: in pixel heights, the unit (2) and (3) need
v = c.define("def-v", scalar("v_fp", "v_{fp}"), vt / (ve * N), name="v_eq_metric_over_pixel_height_times_width", label="(1d)")
alpha_printed = c.define(
    "def-alpha-printed", scalar("alphahat", r"\hat{\alpha}"), ve / ue, name="aspect_ratio_printed_eq_pixel_height_over_width", label="(2c), as printed"
)
alpha = c.define("def-alpha", scalar("alpha", r"\alpha"), ue / ve, name="aspect_ratio_eq_pixel_width_over_height", label="(2c)")

c.claim("aspect-ratio-reciprocal", eq(alpha_printed * alpha, 1), name="aspect_ratio_printed_mul_aspect_ratio_eq_one")
c.claim("eq-1-u", eq(u, g * Dot(i, d) / depth), name="u_eq_g_mul_ratio_of_projections", label="(1)")
c.claim("eq-1-v", eq(v_printed, g * Dot(j, d) / depth), name="v_printed_eq_g_mul_ratio_of_projections", label="(1a)")
c.claim("eq-1-v-general", eq(v, alpha * g * Dot(j, d) / depth), name="v_eq_alpha_g_mul_ratio_of_projections", label="(1e)")
c.departure(
    "dep-v-pixel-heights",
    title="The unit of the vertical image coordinate",
    printed=eq(v_printed, vt / (ue * N)),
    used=eq(v, vt / (ve * N)),
    why=(
        "The paper divides both image coordinates by the image width. With that $v$ the second half of (1) holds for pixels "
        "of any shape, but the second line of (2) and the matrix (3) carry the factor $\\alpha$, which is right only when $v$ "
        "counts pixel heights. The notes keep (2) and (3) and measure $v$ in pixel heights; (1) then carries $\\alpha$."
    ),
    uses=("def-v-printed", "def-v", "eq-1-v", "eq-1-v-general", "eq-2-v"),
)

tau = c.define("def-tau", scalar("tau_f", r"\left(\tan\frac{\theta_f}{2}\right)"), ue * N / (2 * l), name="tan_half_fov_eq_half_width_over_focal")
tau_v = c.define("def-tau-v", scalar("tau_v_f", r"\left(\tan\frac{\phi_f}{2}\right)"), ve * H / (2 * l), name="tan_half_vertical_fov_eq_half_height_over_focal")
# the point's direction in the camera: horizontal and vertical tangents of its angle to the optical axis
across, up = Dot(i, d) / depth, Dot(j, d) / depth
c.claim("range-u-upper", eq(Rational(1, 2) - u, g * (tau - across)), name="half_sub_u_eq_g_mul_tan_margin")
c.claim("range-u-lower", eq(u + Rational(1, 2), g * (tau + across)), name="u_add_half_eq_g_mul_tan_margin")
c.claim("range-v-upper", eq(Rational(1, 2) - v, g * (tau - alpha * up)), name="half_sub_v_eq_g_mul_tan_margin")
c.claim("range-v-lower", eq(v + Rational(1, 2), g * (tau + alpha * up)), name="v_add_half_eq_g_mul_tan_margin")
c.claim("range-vhat-upper", eq(Rational(1, 2) - v_printed, g * (tau - up)), name="half_sub_v_printed_eq_g_mul_tan_margin")
c.claim("range-vhat-lower", eq(v_printed + Rational(1, 2), g * (tau + up)), name="v_printed_add_half_eq_g_mul_tan_margin")
# at the sensor's top edge the vertical tangent is tan(phi_f/2): the margin left to the printed v
c.claim(
    "range-vhat-top-edge",
    eq(g * (tau - tau_v), (ue * N - ve * H) / (2 * ue * N)),
    name="g_mul_sub_tan_half_fovs_eq_width_sub_height_over_twice_width",
)
c.claim(
    "range-v-as-printed",
    le(v_printed, Rational(1, 2)),
    name="v_printed_le_half_of_in_view",
    hypotheses=[le(vt, ve * H / 2)],
    keep=[vt],
    as_printed=True,
    corrects="range-vhat-upper",
    doc="The vertical coordinate, divided by the image width, lies in [-1/2, 1/2] for every point on the sensor",
)
c.claim("range-g-as-printed", le(g, Rational(1, 2)), name="g_le_half", as_printed=True, corrects="g-half-sign", doc="The dimensionless focal length lies in [-1/2, 1/2]")
cos_fov = c.define("def-cos-fov", scalar("cos_theta_f", r"\cos\theta_f"), (1 - tau**2) / (1 + tau**2), name="cos_fov_by_half_angle")
c.claim("cos-fov-is-cosine", eq(cos(2 * atan(tau)), cos_fov), name="cos_two_atan_half_tan_eq_cos_fov")
fov_weight = (1 + tau**2) / (2 * tau * (1 + tau))
c.claim("g-half-sign", eq(Rational(1, 2) - g, -cos_fov * fov_weight), name="half_sub_g_eq_neg_cos_fov_mul_weight")
c.claim("g-half-weight-pos", gt(fov_weight, 0), name="fov_weight_pos")
c.claim("g-positive", gt(g, 0), name="g_pos")
c.claim("g-of-fov", eq(g, 1 / (2 * tau)), name="g_eq_inv_two_tan_half_fov")

# -- (2): the projection with the depth lambda --------------------------------

lam = c.define("def-lambda", scalar("lambda_fp", r"\lambda_{fp}"), depth, name="lambda_eq_depth", label="(2b)")
c.claim("eq-2-u", eq(lam * u, g * Dot(i, d)), name="lambda_u_eq_g_i_dot", label="(2)")
c.claim("eq-2-v", eq(lam * v, alpha * g * Dot(j, d)), name="lambda_v_eq_alpha_g_j_dot", label="(2a)")
c.claim(
    "eq-2-v-as-printed",
    eq(lam * v_printed, alpha_printed * g * Dot(j, d)),
    name="lambda_v_printed_eq_alpha_printed_g_j_dot",
    label="(2a), as printed",
    as_printed=True,
    corrects="eq-2-v",
    doc="The second line of (2), with the printed v and aspect ratio",
)
c.departure(
    "dep-aspect-ratio",
    title="The aspect ratio, upside down",
    printed=eq(alpha_printed, ve / ue),
    used=eq(alpha, ue / ve),
    why=(
        "Whichever of the two $v$ is meant, the printed ratio, pixel height over pixel width, makes the second line of (2) "
        "false for pixels that are not square (the counterexample beside it). Pixel width over pixel height makes (2) and (3) hold."
    ),
    uses=("def-alpha-printed", "def-alpha", "eq-2-v", "def-K"),
)

# -- (3)-(4): matrices and homogeneous vectors --------------------------------

K = c.define("def-K", matrix("K_f", r"\mathbf{K}_f"), ImmutableMatrix([[g, 0, 0], [0, alpha * g, 0], [0, 0, 1]]), name="calibration_is_diagonal", label="(3)")
ubar = c.define("def-ubar", vector("ubar_fp", r"\bar{\mathbf{u}}_{fp}"), Transpose(ImmutableMatrix([[u, v, 1]])), name="homogeneous_image_point", label="(4)")
S = c.define("def-S", vector("S_p", r"\mathbf{S}_p", 4), VStack(s, Integer(1)), name="homogeneous_scene_point", label="(4a)")

KR_rows = Transpose(HStack(g * i, alpha * g * j, k))
c.claim("KR-rows", eq(MatMul(K, R), KR_rows), name="calibration_mul_rotation_eq_scaled_frame")
c.derivation(
    "KR-product",
    MatMul(K, R),
    [
        Step(MatMul(K, Transpose(HStack(i, j, k))), by=("def-R",)),
        Step(MatMul(K, VStack(Transpose(i), Transpose(j), Transpose(k))), rule="the transpose of a row of columns is a column of rows"),
        Step(VStack(g * Transpose(i), alpha * g * Transpose(j), Transpose(k)), by=("def-K",), rule="a diagonal matrix scales the rows"),
        Step(KR_rows, rule="undo the transpose"),
    ],
    name="calibration_mul_rotation_eq_scaled_frame_by_rows",
)

# -- (5)-(7): the camera equation ---------------------------------------------

P = c.define("def-P", matrix("P_f", r"\mathbf{P}_f", 3, 4), HStack(R, -MatMul(R, t)), name="pose_matrix", label="(6a)")
M = c.define("def-M", matrix("M_f", r"\mathbf{M}_f", 3, 4), MatMul(K, P), name="camera_matrix", label="(6b)")
Q = c.define("def-Q", matrix("Q_f", r"\mathbf{Q}_f"), MatMul(K, R), name="camera_matrix_left_block", label="(6c)")
q = c.define("def-q", vector("q_f", r"\bar{\mathbf{q}}_f"), -MatMul(K, R, t), name="camera_matrix_last_column", label="(6d)")

c.derivation(
    "eq-5",
    lam * ubar,
    [
        Step(MatMul(K, R, d), by=("def-ubar", "eq-2-u", "eq-2-v", "def-lambda", "KR-rows"), rule="the three lines of (2), stacked"),
        Step(MatMul(K, HStack(R, -MatMul(R, t)), S), by=("def-S",), rule="block multiplication"),
    ],
    name="lambda_ubar_eq_calibration_mul_pose_mul_point",
    label="(5)",
)
c.derivation(
    "eq-6",
    M,
    [
        Step(MatMul(K, P), by=("def-M",)),
        Step(HStack(MatMul(K, R), -MatMul(K, R, t)), by=("def-P",), rule="block multiplication"),
        Step(HStack(Q, q), by=("def-Q", "def-q")),
    ],
    name="camera_matrix_eq_left_block_and_column",
    label="(6)",
)
c.claim("shape-P", eq(Shape(P), Dims(3, 4)), name="pose_matrix_is_three_by_four", label="(6e)")
c.claim("shape-M", eq(Shape(M), Dims(3, 4)), name="camera_matrix_is_three_by_four", label="(6f)")
c.claim("shape-Q", eq(Shape(Q), Dims(3, 3)), name="left_block_is_three_by_three", label="(6g)")
c.claim(
    "shape-Q-as-printed",
    eq(Shape(Q), Dims(3, 4)),
    name="left_block_is_three_by_four",
    label="(6g), as printed",
    as_printed=True,
    corrects="shape-Q",
    doc="The size of the block Q_f, on the line of M_f",
)
c.claim("shape-q", eq(Shape(q), Dims(3, 1)), name="last_column_is_a_three_vector", label="(6h)")
c.claim("eq-7", eq(lam * ubar, MatMul(M, S)), name="lambda_ubar_eq_camera_matrix_mul_point", label="(7)")

# -- (8): equality up to a factor ---------------------------------------------

on_ray = VStack(t + mu * d, Integer(1))
c.claim("eq-8", eq(MatMul(M, on_ray), mu * lam * ubar), name="camera_matrix_mul_ray_point_eq_multiple_of_ubar", label="(8)")
c.claim("line-depth", eq(Dot(k, (t + mu * d) - t), mu * lam), name="depth_of_line_point_eq_mu_mul_depth")
c.departure(
    "dep-ray-is-a-line",
    title="A ray, where the camera sees a line",
    printed="Under (8): (1) images every point of the ray from the lens centre to the scene point.",
    used="Every point of the whole line through the lens centre and the scene point, except the centre itself.",
    why=(
        "The camera equation cannot tell the two sides of the lens apart: a point behind it has negative depth "
        "and the same image, so (8) holds for every nonzero position along the line, not only on the ray."
    ),
    uses=("eq-8", "line-depth"),
)
c.departure(
    "dep-figure-reference",
    title="The figure of the similar triangles",
    printed="Before (1): the similar triangles are referred to Figure 2.",
    used="Figure 1, the setup of the camera, which is where the triangles are.",
    why="The paper has one figure in all, «Рис. 1»; these notes' Figure 2 (epipolar lines) is their own.",
    uses=("fig-1", "def-u-metric", "def-v-metric"),
)
c.departure(
    "dep-scene-point-bar",
    title="A bar on the scene point",
    printed="In (9), (10) and (11) the scene point carries a bar, where (1)-(6) wrote it without one.",
    used="One symbol for the scene point throughout, without a bar.",
    why=(
        "The paper's bars do not mark one kind of vector: the image vector of (4) is homogeneous, while the last column of (6) "
        "and the vector of (15) are ordinary three-vectors. A new mark on the same point reads as a new object, so the notes keep the symbol of (1)."
    ),
    section="fundamental",
    uses=("eq-9", "eq-10-1", "eq-10-2", "eq-11-1", "eq-11-2"),
)

c.departure(
    "dep-barrel-wording",
    title="'Spherical' distortion, of the 'barrel' kind",
    printed="The last paragraph of the section: (7) assumes no 'spherical' distortion of the lens, with 'barrel' in parentheses.",
    used="No radial distortion, of which barrel distortion is one kind: straight lines away from the centre of the image bow outwards.",
    why=(
        "Spherical aberration is another defect of a lens: it blurs the image rather than bending it. The paper's example, "
        "barrel distortion, shows that radial distortion is meant; the pinhole page keeps the paper's words and says so."
    ),
    section="editorial",
    uses=("principal-point",),
)

# -- (9): the split form ------------------------------------------------------

c.derivation(
    "eq-9",
    lam * ubar,
    [
        Step(MatMul(M, S), by=("eq-7",)),
        Step(MatMul(HStack(Q, q), S), by=("eq-6",)),
        Step(MatMul(Q, s) + q, by=("def-S",), rule="block multiplication"),
    ],
    name="lambda_ubar_eq_left_block_mul_point_add_column",
    label="(9)",
)

# -- the stated assumptions: the principal point ------------------------------

c.claim(
    "principal-point",
    eq(ubar, Transpose(ImmutableMatrix([[0, 0, 1]]))),
    name="optical_axis_images_to_origin",
    where={s: t + mu * k},
    hypotheses=[ne(mu)],
)

# -- the stated assumptions: the rectangular pixel grid ------------------------
# A grid whose rows are sheared: one step along a row is (ue, 0) on the image plane, one step to the next row
# is (sigma ve, ve); sigma is the cotangent of the angle between the grid's axes, 0 for a rectangular grid.

shear = c.variable("var-shear", scalar("sigma_f", r"\sigma_f"), name="grid_shear")
u_grid = c.define("def-u-grid", scalar("u_grid", r"u^{\sigma}_{fp}"), (ut - shear * vt) / (ue * N), name="u_on_sheared_grid")
c.claim(
    "grid-cells",
    eq(
        u_grid * N * ImmutableMatrix([ue, 0]) + v * N * ImmutableMatrix([shear * ve, ve]),
        ImmutableMatrix([ut, vt]),
    ),
    name="grid_steps_reach_metric_point",
)
K_sheared = ImmutableMatrix([[g, -shear * g, 0], [0, alpha * g, 0], [0, 0, 1]])
c.claim(
    "grid-K-sheared",
    eq(lam * ImmutableMatrix([u_grid, v, 1]), MatMul(K_sheared, R, d)),
    name="lambda_grid_image_eq_sheared_calibration_mul_camera_point",
    hypotheses=[in_front],
)
c.claim("grid-K-rectangular", eq(K_sheared, K), name="sheared_calibration_eq_calibration_of_rectangular", where={shear: Integer(0)})


# -- Figure 1 -----------------------------------------------------------------

FIGURE_POINT = {
    "t_f": (Rational(4), Rational(-3), Rational(2)),
    "s_p": (Rational(1, 2), Rational(1), Rational(1, 2)),
    "q": (Rational(1), Rational(-1), Rational(-7, 8), Rational(1, 10)),
    "l_f": Rational(3, 2),
}


#: the definitions whose vectors Figure 1 draws from the centre, each labelled with its own symbol
FIGURE_FRAME = ("def-frame-i", "def-frame-j", "def-frame-k")


def figure_1_labels():
    """Return the TeX of each frame vector, the centre, the scene point and the image, printed from their symbols."""
    frame = [paper_latex(chapter.items[d].symbol) for d in FIGURE_FRAME]
    return frame, paper_latex(t), paper_latex(s), f"({paper_latex(ut)}, {paper_latex(vt)})"


def figure_1_values():
    """Return the concrete frame, centre, point and image of Figure 1, computed from the definitions."""
    library = Library([chapter])
    point = {qw: 0.0, qx: 0.0, qy: 0.0, qz: 0.0}
    point.update(dict(zip((qw, qx, qy, qz), (float(x) for x in FIGURE_POINT["q"]), strict=True)))
    comps = {}
    for leaf, key in ((t, "t_f"), (s, "s_p")):
        for sym, val in zip(free_components(leaf), FIGURE_POINT[key], strict=True):
            comps[sym] = float(val)
    point.update(comps)
    point.update({l: float(FIGURE_POINT["l_f"]), ue: 0.01, ve: 0.01, N: 160.0, H: 120.0})

    def value(x):
        return library.evaluate(x, at=point)

    frame = [value(chapter.items[d].symbol).ravel() for d in FIGURE_FRAME]
    centre, scene = value(t).ravel(), value(s).ravel()
    image = centre + value(l) * frame[2] + value(ut) * frame[0] + value(vt) * frame[1]
    return frame, centre, scene, image, float(value(l)), (float(value(ue * N)), float(value(ve * H)))


def draw_figure_1(path: Path) -> None:
    """Draw the world frame, the camera frame, the image plane, a scene point and its image, labels clear of each other."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.transforms import Bbox
    from mpl_toolkits.mplot3d import proj3d
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    (fi, fj, fk), centre, scene, image, focal, (width, height) = figure_1_values()
    fig = plt.figure(figsize=(7, 7))
    ax = fig.add_axes((0, 0, 1, 1), projection="3d")
    ax.set_proj_type("ortho")
    middle = centre + focal * fk
    corners = [middle + a * width / 2 * fi + b * height / 2 * fj for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    ax.add_collection3d(Poly3DCollection([corners], facecolor=(0.58, 0.4, 0.74, 0.15), edgecolor="tab:purple", linewidth=1.5))
    for axis in np.eye(3):
        ax.quiver(0, 0, 0, *axis, color="0.45", arrow_length_ratio=0.15, linewidth=1.5)
    frame_colours = ("tab:red", "tab:green", "tab:blue")
    for axis, colour in zip((fi, fj, fk), frame_colours, strict=True):
        ax.quiver(*centre, *axis, color=colour, arrow_length_ratio=0.15, linewidth=2)
    ax.plot(*zip(centre, scene, strict=True), color="0.25", linestyle="--", linewidth=1.2)
    ax.scatter(*centre, color="black", s=30, depthshade=False)
    ax.scatter(*scene, color="tab:orange", s=50, depthshade=False)
    ax.scatter(*image, color="tab:purple", s=40, depthshade=False)
    cloud = np.array([np.zeros(3), np.eye(3)[2], centre, scene, *corners, centre + fi, centre + fj])
    low, high = cloud.min(axis=0) - 0.3, cloud.max(axis=0) + 0.3
    for setter, lo, hi in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), low, high, strict=True):
        setter(lo, hi)
    ax.set_box_aspect(high - low, zoom=1.0)
    ax.view_init(elev=20, azim=35)
    ax.set_axis_off()
    fig.canvas.draw()

    labels = []

    def label(point, text, offset, colour="black", **kw):
        x, y, _ = proj3d.proj_transform(*point, ax.get_proj())
        labels.append(ax.annotate(text, xy=(x, y), xytext=offset, textcoords="offset points", color=colour, ha="center", va="center", fontsize=17, **kw))

    for axis, name, off in zip(np.eye(3), "xyz", ((-8, -10), (10, -8), (0, 10)), strict=True):
        label(axis * 1.05, name, off, "0.35")
    frame_tex, centre_tex, scene_tex, image_tex = figure_1_labels()  # each printed from the symbol it names
    for axis, tex, colour, off in zip((fi, fj, fk), frame_tex, frame_colours, ((-2, 12), (14, -4), (6, -14)), strict=True):
        label(centre + axis, f"${tex}$", off, colour)
    label(centre, f"${centre_tex}$", (-16, -4))
    label(scene, f"${scene_tex}$", (-4, 16))
    label(image, f"${image_tex}$", (34, 16), "tab:purple")
    bottom = min(corners, key=lambda p: proj3d.proj_transform(*p, ax.get_proj())[1])
    label(bottom, "image plane", (30, -6), "tab:purple")
    # crop to what is drawn, the projected points and the labels, so the picture fills its frame
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    xy = [ax.transData.transform(proj3d.proj_transform(*p, ax.get_proj())[:2]) for p in cloud]
    boxes = [Bbox.from_extents(*np.min(xy, axis=0), *np.max(xy, axis=0))] + [t.get_window_extent(renderer) for t in labels]
    frame = Bbox.union(boxes).transformed(fig.dpi_scale_trans.inverted()).padded(0.08)
    fig.savefig(path, format="svg", bbox_inches=frame, metadata={"Date": None})
    plt.close(fig)


c.figure("fig-1", draw_figure_1, name="pinhole_camera_setup", uses=("def-frame-i", "def-frame-j", "def-frame-k", "def-u-metric", "def-v-metric"))
