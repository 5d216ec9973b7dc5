# The paper, sentence by sentence: one row per sentence that states or uses mathematics.
#
#   at       where in the paper (section, equation or the sentence's place)
#   section  the paper's section, as the id of the chapter that retells it
#   eq       the equation number, for the row of a numbered equation
#   says     what it says, in our words
#   ids      the items of the notes that check it (claims, definitions, departures)
#   status   checked | corrected | departure | prose
#   why      for prose-only rows, why there is nothing to check; otherwise a note
#
# Rendered by the ```sentences``` block of docs/reading.md; tests/test_errata.py checks it. Loading the
# content holds every label to it: the eq rows are the paper's numbers, a closed list (see litproof.numbering).

# -- Equations for the pinhole camera ---------------------------------------------------

- at: "Abstract"
  section: pinhole
  says: "The abstract is one unfinished sentence."
  status: prose
  why: "No mathematics is stated."
- at: "§1, before (1)"
  section: pinhole
  says: "There are images numbered f = 1, …, F from cameras at unknown centres $\\mathbf{t}_f$, and scene points numbered p = 1, …, P at $\\mathbf{s}_p$; their metric image coordinates lie on the front image plane."
  ids: [var-s, var-t, def-u-metric, def-v-metric]
  status: checked
  why: "One camera and one point are enough to state every claim. The letter F is reused later for the fundamental matrix (a departure after (21)); the notes never need the number of images."
- at: "§1, before (1)"
  section: pinhole
  says: "The projection follows from similar triangles, see Figure 2."
  ids: [dep-figure-reference, fig-1, def-u-metric, def-v-metric]
  status: departure
- at: "§1, eq. (1)"
  section: pinhole
  eq: "(1)"
  says: "Each image coordinate is $g_f$ times the ratio of a frame vector and the optical axis, both dotted with $\\mathbf{s}_p - \\mathbf{t}_f$."
  ids: [eq-1-u, eq-1-v]
  status: checked
  why: "Both halves hold as printed, for pixels of any shape, with the paper's definitions under (1)."
- at: "§1, under (1)"
  section: pinhole
  says: "The dimensionless $g_f$, $u_{fp}$ and $v_{fp}$ are the focal length and the metric coordinates divided by the image width."
  ids: [def-g, def-u, def-v-printed]
  status: checked
- at: "§1, under (1)"
  section: pinhole
  says: "The vertical coordinate is divided by the image width, like the horizontal one."
  ids: [dep-v-pixel-heights, def-v-printed, def-v, eq-1-v-general]
  status: departure
- at: "§1, under (1)"
  section: pinhole
  says: "$\\mathbf{i}_f, \\mathbf{j}_f, \\mathbf{k}_f$ is a right-handed orthonormal frame; $\\mathbf{k}_f$ looks at the scene, the other two span the image plane."
  ids: [def-frame-i, def-frame-j, def-frame-k, frame-orthonormal, frame-right-handed, rotation-det]
  status: checked
  why: "The frame is written for every rotation at once, through a quaternion."
- at: "§1, under (1)"
  section: pinhole
  says: "$l_f$ is the focal length, $\\tilde{u}^{e}_f$ the width of a pixel, N the width of the image in pixels."
  ids: [var-l, var-ue, var-N]
  status: checked
- at: "§1, under (1)"
  section: pinhole
  says: "The horizontal image coordinate lies in [−1/2, 1/2]."
  ids: [def-tau, range-u-upper, range-u-lower, g-positive]
  status: checked
  why: "By (1) and the half-angle $\\tan(\\theta_f/2)$, it does exactly for the points inside the horizontal field of view, that is, for the points that land on the sensor."
- at: "§1, under (1)"
  section: pinhole
  says: "The vertical image coordinate, divided by the image width like the horizontal one, lies in [−1/2, 1/2]."
  ids: [range-v-as-printed, range-vhat-upper, range-vhat-lower, def-tau-v, range-v-upper, range-v-lower]
  status: corrected
  why: "It does exactly for the points whose vertical angle is inside the horizontal half-angle. A point in view lands on the sensor at most half the sensor's height from the centre, so the statement holds only when the sensor is no taller than it is wide; the paper leaves that unsaid. With v in pixel heights, as in these notes, the condition is that the image has no more rows than columns."
- at: "§1, under (1)"
  section: pinhole
  says: "The dimensionless focal length $g_f$ lies in [−1/2, 1/2]."
  ids: [range-g-as-printed, g-half-sign, g-half-weight-pos, cos-fov-is-cosine, g-of-fov]
  status: corrected
  why: "It holds exactly for lenses whose field of view is at least a right angle; a 50 mm lens on a 36 mm sensor has $g_f$ near 1.39."
- at: "§1, eq. (2)"
  section: pinhole
  eq: "(2)"
  says: "With the depth $\\lambda_{fp}$ as a factor, (1) loses its division; the second line carries the aspect ratio $\\alpha$, and the third says the depth is the distance along the optical axis."
  ids: [eq-2-u, def-lambda]
  status: checked
  why: "The first and third lines hold as printed."
- at: "§1, eq. (2), second line"
  section: pinhole
  says: "The vertical coordinate times the depth is the aspect ratio times $g_f$ times the second frame vector dotted with the point."
  ids: [eq-2-v-as-printed, eq-2-v]
  status: corrected
  why: "With the printed definitions it fails unless pixels are square."
- at: "§1, under (2)"
  section: pinhole
  says: "The aspect ratio is pixel height over pixel width."
  ids: [dep-aspect-ratio, def-alpha-printed, def-alpha, aspect-ratio-reciprocal]
  status: departure
- at: "§1, under (2)"
  section: pinhole
  says: "The pixel sizes along the two axes are taken to differ, which is why the aspect ratio enters (2)."
  ids: [def-alpha, eq-2-v]
  status: checked
  why: "This is the paper's reason for the aspect ratio, not a slip. Every claim that involves the two sizes holds for any positive ones, equal ones included."
- at: "§1, eq. (3)"
  section: pinhole
  eq: "(3)"
  says: "The calibration matrix is diagonal with $g_f$, $\\alpha g_f$, 1; the rotation has the frame vectors as rows."
  ids: [def-K, def-R]
  status: checked
- at: "§1, eq. (4)"
  section: pinhole
  eq: "(4)"
  says: "The homogeneous image point is $(u, v, 1)^T$, the homogeneous scene point $(\\mathbf{s}_p \\mid 1)^T$, in three and four dimensions."
  ids: [def-ubar, def-S]
  status: checked
- at: "§1, after (4)"
  section: pinhole
  says: "$\\mathbf{K}_f \\mathbf{R}_f$ is worked out row by row: the rows of the rotation scaled by $g_f$, $\\alpha g_f$ and 1."
  ids: [KR-product, KR-rows]
  status: checked
- at: "§1, eq. (5)"
  section: pinhole
  eq: "(5)"
  says: "The three lines of (2) stack into one matrix equation, first with the point relative to the centre, then with the homogeneous point."
  ids: [eq-5]
  status: checked
- at: "§1, eq. (6)"
  section: pinhole
  eq: "(6)"
  says: "The pose matrix, the camera matrix and its split into a square block and a last column, with their sizes."
  ids: [eq-6, def-P, def-M, def-Q, def-q, shape-P, shape-M, shape-q, shape-Q]
  status: checked
- at: "§1, eq. (6)"
  section: pinhole
  says: "On the line of the camera matrix, the square block is given 3 × 4 entries."
  ids: [shape-Q-as-printed, shape-Q]
  status: corrected
  why: "The size belongs to the camera matrix; the next line gives the block its right size, 3 × 3."
- at: "§1, eq. (7)"
  section: pinhole
  eq: "(7)"
  says: "The camera equation: the depth times the homogeneous image is the camera matrix times the homogeneous point; this is (1) in homogeneous coordinates."
  ids: [eq-7]
  status: checked
- at: "§1, eq. (8)"
  section: pinhole
  eq: "(8)"
  says: "Authors often write the image as equal to the camera matrix times the point only up to a factor."
  ids: [eq-8]
  status: checked
- at: "§1, under (8)"
  section: pinhole
  says: "This is reasonable because (1) images every point of the ray from the lens centre through the scene point in the same way."
  ids: [dep-ray-is-a-line, eq-8, line-depth]
  status: departure
- at: "§1, under (8)"
  section: pinhole
  says: "A homogeneous image vector can be read as the set of the points on that ray (or as one of them); the paper goes on with the form (7), to show which constant stands where and to keep the 'inessential' constant factors."
  status: prose
  why: "An interpretation and a choice of form; (8) is what is checked."
- at: "§1, last paragraph"
  section: pinhole
  says: "(7) assumes a rectangular pixel grid, an image origin where the optical axis meets the image plane, and no 'spherical' distortion of the lens, of the 'barrel' kind."
  ids: [principal-point, grid-cells, grid-K-sheared, grid-K-rectangular]
  status: checked
  why: "The principal point is checked, and so is the grid, by dropping it: on a sheared grid the calibration matrix gains the entry −σ g, and (3) is the case σ = 0. The distortion is a property of the lens that a pinhole model leaves out by definition: an assumption, not a statement, so nothing is checked."
- at: "§1, last paragraph"
  section: pinhole
  says: "The distortion the model leaves out is called 'spherical', with 'barrel' as its example."
  ids: [dep-barrel-wording]
  status: departure

# -- The fundamental matrix -----------------------------------------------------------------

- at: "§2, eq. (9)"
  section: fundamental
  eq: "(9)"
  says: "Following [3, 4], (7) splits into the block times the point plus the last column."
  ids: [eq-9]
  status: checked
- at: "§2, eqs. (9)–(11)"
  section: fundamental
  says: "The scene point is written with a bar in (9)–(11), where (1)–(6) wrote it without one; (12) has eliminated it."
  ids: [dep-scene-point-bar]
  status: departure
- at: "§2, eq. (10)"
  section: fundamental
  eq: "(10)"
  says: "Two cameras see the same point: one camera equation for each."
  ids: [eq-10-1, eq-10-2, def-q1, def-q2]
  status: checked
- at: "§2, before (11)"
  section: fundamental
  says: "The blocks $\\mathbf{Q}_f$, calibration times rotation, are invertible, by (3)."
  ids: [det-Q-eq, det-Q-ne-zero]
  status: checked
  why: "It needs $g_f$ and $\\alpha$ nonzero, which the positive lengths give."
- at: "§2, eq. (11)"
  section: fundamental
  eq: "(11)"
  says: "Each camera alone recovers the point from its image and depth."
  ids: [eq-11-1, eq-11-2]
  status: checked
- at: "§2, eq. (12)"
  section: fundamental
  eq: "(12)"
  says: "Equating the two recoveries removes the unknown point."
  ids: [eq-12]
  status: checked
- at: "§2, eq. (13)"
  section: fundamental
  eq: "(13)"
  says: "Names: the homography $\\mathbf{H}_{12}$, the vector $\\mathbf{p}_{21}$, and the first image carried into the second camera with a minus sign."
  ids: [def-H, def-p21, def-n, p21-eq-image-of-centre, p21-baseline]
  status: checked
- at: "§2, eqs. (13)–(14)"
  section: fundamental
  says: "The carried image is written without a bar in (13) and with one in (14); later sections write it, and the image vectors, with arrows or bare bold."
  ids: [dep-image-accents]
  status: departure
- at: "§2, eq. (14)"
  section: fundamental
  eq: "(14)"
  says: "In these names (12) becomes one vector equation, linear in the two depths, with $\\mathbf{p}_{21}$ on the right."
  ids: [eq-14]
  status: checked
- at: "§2, after (14)"
  section: fundamental
  says: "For each point this is three equations in two unknown depths, so one equation must remain."
  ids: [one-equation-remains, collinear-equation-is-empty, elimination-needs-noncollinear]
  status: checked
  why: "True when the two columns are not parallel; the witness shows the condition is needed."
- at: "§2, after (14)"
  section: fundamental
  says: "It is done twice: first in a way that shows a less prepared reader where each step comes from and why, then more compactly, by solving the vector equation without divisions, each of which raises the question of a zero denominator."
  status: prose
  why: "A plan of what follows."

# -- The first method ---------------------------------------------------------------------------

- at: "§3, eq. (15)"
  section: first-method
  eq: "(15)"
  says: "(14) with the indices dropped: two unknowns times two columns give a right side; written out by components."
  ids: [eq-15-components]
  status: checked
- at: "§3, after (15)"
  section: first-method
  says: "The first two equations give both unknowns by Cramer's rule."
  ids: [cramer-lambda-2, cramer-lambda-1]
  status: checked
- at: "§3, after (15)"
  section: first-method
  says: "Cramer's rule is used with no condition on its denominator."
  ids: [dep-cramer-condition, cross-eq-cramer-denominators, cramer-witness-cross, cramer-fails-of-witness, cramer-remedy-of-witness, cramer-pair-13]
  status: departure
- at: "§3, the last chain"
  section: first-method
  says: "Substituted into the third equation, multiplied by the denominator and collected, the six terms are a Levi-Civita sum, a determinant and a triple product, which is zero."
  ids: [first-method, first-method-zero]
  status: checked
  why: "The chain shows that the denominator times the third equation is the triple product."
- at: "§3, the last chain"
  section: first-method
  says: "The determinant of the chain has $p_1$ in every row of its first column."
  ids: [first-method-det-as-printed, first-method]
  status: corrected
- at: "§3, after the chain"
  section: first-method
  says: "$e_{ijk}$ is the unit antisymmetric tensor of rank 3."
  ids: [lc-values-3]
  status: checked

# -- The second method --------------------------------------------------------------------------

- at: "§4, (15) again"
  section: second-method
  says: "The same equation (15), now with arrows; dot both sides with a vector orthogonal to both columns, their cross product."
  ids: [second-method]
  status: checked
  why: "The number (15) is printed twice for one equation; the notes keep one (15)."
- at: "§4, eq. (16)"
  section: second-method
  eq: "(16)"
  says: "The left side vanishes, leaving the right side dotted with the cross product, equal to a triple product and to a determinant, and zero."
  ids: [eq-16, triple-eq-det, second-method]
  status: checked
  why: "The vanishing, and the triple product as a determinant, hold as printed."
- at: "§4, eq. (16), middle"
  section: second-method
  says: "The right side dotted with the cross product of the columns equals the triple product in the order right side, second column, first column."
  ids: [eq-16-as-printed, eq-16-triple]
  status: corrected
  why: "Swapping two factors of a triple product changes its sign."
- at: "§4, after (16)"
  section: second-method
  says: "The argument says nothing when both sides are multiplied by the zero vector, that is when the two columns are parallel."
  ids: [collinear-equation-is-empty, collinear-image-is-epipole]
  status: checked
- at: "§4, eq. (17)"
  section: second-method
  eq: "(17)"
  says: "In the two-camera notation the condition is that the second image crossed with the carried first image is not zero."
  ids: [eq-17, collinear-image-is-epipole, coincident-image, eq-17-fails-of-coincident]
  status: checked
  why: "It fails when the scene point is on the line through the two centres, and for every point when the centres coincide; the paper says neither."
- at: "§4, eq. (18)"
  section: second-method
  eq: "(18)"
  says: "Back in the two-camera notation, the triple product of (16) vanishes."
  ids: [eq-18]
  status: checked
- at: "§4, eq. (19)"
  section: second-method
  eq: "(19)"
  says: "The same with the carried image replaced by its definition (13)."
  ids: [eq-19]
  status: checked
- at: "§4, eq. (20)"
  section: second-method
  eq: "(20)"
  says: "(19) in components: the images come outside, the middle depends only on the cameras."
  ids: [eq-20]
  status: checked
- at: "§4, eq. (20)"
  section: second-method
  says: "The first sum names i, j, k but its terms also carry l."
  ids: [dep-eq-20-summation]
  status: departure
- at: "§4, eq. (21)"
  section: second-method
  eq: "(21)"
  says: "The main equation of epipolar geometry: the second image, F, the first image, product zero."
  ids: [eq-21, eq-21-shape]
  status: checked
  why: "Checked with the transpose the product needs; see the next row."
- at: "§4, eq. (21)"
  section: second-method
  says: "The second image stands on the left of F without a transpose."
  ids: [dep-eq-21-transpose, eq-21]
  status: departure
- at: "§4, after (21)"
  section: second-method
  says: "F is the fundamental matrix, the letter that counted the images in §1."
  ids: [dep-F-two-meanings, def-F]
  status: departure
- at: "§4, eq. (22)"
  section: second-method
  eq: "(22)"
  says: "Each entry of the fundamental matrix is a double sum of the symbol, $\\mathbf{p}_{21}$ and $\\mathbf{H}_{12}$."
  ids: [eq-22]
  status: checked
- at: "§4, eq. (23)"
  section: second-method
  eq: "(23)"
  says: "With (a.14), (a.15): the cross-product matrix of $\\mathbf{p}_{21}$ by the symbol; the fundamental matrix is it times $\\mathbf{H}_{12}$, written out, with zero determinant."
  ids: [def-F, eq-23-skew, eq-23, det-F-eq-zero]
  status: checked
- at: "§4, eq. (23)"
  section: second-method
  says: "The number (23) tags two displays."
  ids: [dep-eq-23-twice]
  status: departure
- at: "§4, after (23)"
  section: second-method
  says: "The definitions F rests on, with a pointer to (1)–(3)."
  ids: [def-H, def-Q, def-p21, def-q]
  status: checked

# -- Epipolar geometry --------------------------------------------------------------------------

- at: "§5, eq. (24)"
  section: epipolar
  eq: "(24)"
  says: "The constraint of (21) again, with the determinant of F zero."
  ids: [eq-24, eq-24-det]
  status: checked
- at: "§5, eq. (24)"
  section: epipolar
  says: "As in (21), the second image stands on the left without a transpose."
  ids: [dep-eq-24-transpose]
  status: departure
- at: "§5, after (24)"
  section: epipolar
  says: "F may be taken up to a factor, which does not change (24)."
  ids: [F-up-to-scale]
  status: checked
  why: "The factor must be nonzero for F to stay a fundamental matrix; the paper leaves that unsaid."
- at: "§5, after (24)"
  section: epipolar
  says: "So of its nine entries, seven are independent."
  ids: [F-eight-before-scale, F-seven-parameters]
  status: checked
  why: "Checked as a Jacobian rank at one rational camera pair, a lower bound at generic pairs; the vanishing determinant gives the matching upper bound."
- at: "§5, after (24)"
  section: epipolar
  says: "(24) ties the images of one scene point in cameras 1 and 2, taken at one time or of a scene that does not move."
  status: prose
  why: "The static-scene condition is the modelling assumption behind (10)."
- at: "§5, last paragraph"
  section: epipolar
  says: "Fix the first image; whatever the scene, the second image lies on the line whose coefficients are F times the first image: the epipolar line."
  ids: [ray-image-is-line, epipolar-line-contains-ray-image, epipolar-line-through-epipole]
  status: checked
- at: "§5, last paragraph"
  section: epipolar
  says: "The point is introduced with the first image indexed 0 and then written with index p."
  ids: [dep-epipolar-line-index]
  status: departure
- at: "§5, last paragraph"
  section: epipolar
  says: "F times the first image gives the coefficients of a line, for every first image."
  ids: [dep-epipolar-line-at-epipole, fundamental-mul-epipole-eq-zero, epipole-constrains-nothing]
  status: departure
- at: "Conclusion"
  section: epipolar
  says: "The conclusion is one unfinished sentence."
  status: prose
  why: "No mathematics is stated."

# -- Appendix A ---------------------------------------------------------------------------------

- at: "App. A, opening"
  section: appendix-a
  says: "The unit antisymmetric symbol of rank k has $k^k$ components, each −1, 0 or 1, written with k indices."
  ids: [lc-unit-k3, lc-count-k3]
  status: checked
- at: "App. A, opening"
  section: appendix-a
  says: "Each index runs from 1 to k, 'for all k'."
  ids: [dep-lc-index-range]
  status: departure
- at: "App. A, definition"
  section: appendix-a
  says: "The component with the indices in order is 1; swapping any two indices changes the sign; so a repeated index gives 0."
  ids: [lc-unit-k1, lc-unit-k7, lc-swap-k2, lc-swap-k5, lc-repeat-k2, lc-repeat-k7]
  status: checked
  why: "Rank by rank: see the appendix for the ranks checked."
- at: "App. A, ranks 1–3"
  section: appendix-a
  says: "The tables of the symbol of ranks 1, 2 and 3."
  ids: [lc-unit-k1, lc-values-2, lc-values-3]
  status: checked
- at: "App. A, counting"
  section: appendix-a
  says: "There are k! nonzero components, fewer than $k^k$."
  ids: [lc-count-k1, lc-count-k7, lc-fewer-as-printed, lc-fewer, lc-fewer-k1]
  status: corrected
  why: "k! nonzero components, checked; 'fewer' fails at rank 1."
- at: "App. A, the cyclic rule"
  section: appendix-a
  says: "For rank 3: 1 for a cyclic shift of 1, 2, 3, −1 otherwise, 0 with a repeated index; the rule does not apply above rank 3."
  ids: [cyclic-rule-k3, cyclic-rule-fails-k4]
  status: checked
  why: "As stated, for rank 3, it holds, and it fails above 3 as warned. The paper says nothing of rank 2; the notes show, as a witness of their own (cyclic-rule-k2), that the rule fails there too."
- at: "App. A, summation convention"
  section: appendix-a
  says: "The sum sign is left out: an index that appears twice in a product is summed."
  status: prose
  why: "Notation, with nothing in it to prove; these pages keep every sum written out. Its twelve uses in the appendix are each held to the explicit sum the notes check in their place: summed over the repeated indices, free in the others (tests/test_summation_convention.py)."
- at: "App. A §1, before (a.1)"
  section: appendix-a
  says: "The determinant is defined by minors or by the entries; one is the definition, the other a theorem. A fragment of reference 3 is quoted."
  ids: [dep-a1-source]
  status: departure
- at: "App. A §1, the quotation"
  section: appendix-a
  says: "A permutation is the numbers 1, …, n in some order; an entry causes a disorder for each smaller number to its right; in 2, 4, 3, 1 there are four; even and odd permutations."
  ids: [inv-example, inv-example-by, inv-example-sign]
  status: checked
- at: "App. A §1, the quotation"
  section: appendix-a
  says: "The entry causing a disorder is called $i_n$."
  ids: [dep-inversion-letter]
  status: departure
- at: "App. A §1, eq. (a.1)"
  section: appendix-a
  eq: "(a.1)"
  says: "The full expansion of the determinant: a sum over permutations of the sign $(-1)^N$ times one entry from each row."
  ids: [a1-rows-n3, a1-rows-n1, a1-rows-n6, a1-cols-n3]
  status: checked
  why: "Stated for every n; checked for sizes 1 to 6, rows and columns."
- at: "App. A §1, after (a.1)"
  section: appendix-a
  says: "That is exactly the definition of the symbol of rank n."
  ids: [lc-sign-k1, lc-sign-k3, lc-sign-k7]
  status: checked
- at: "App. A §1, eq. (a.2)"
  section: appendix-a
  eq: "(a.2)"
  says: "So the determinant is the sum of the symbol times one entry of each column, over every index value."
  ids: [a2-cols-n3, a2-cols-n1, a2-cols-n6, a2-rows-n3]
  status: checked
  why: "Checked for sizes 1 to 6; the same holds for rows, as the paper says."
- at: "App. A §1, under (a.2)"
  section: appendix-a
  says: "$\\vec{a}_k$ is the k-th column and its component is the '$i_n$-th'; each index runs from 1 to n."
  ids: [dep-a2-component-letter]
  status: departure
- at: "App. A §1, the second (a.2)"
  section: appendix-a
  says: "For 3 × 3 matrices of three columns, or of three rows (the transpose), the determinant is the same triple sum of the symbol."
  ids: [a2-3x3-cols, a2-3x3-transpose, a2-3x3-rows, dep-a2-twice]
  status: departure
  why: "Both statements hold; the number (a.2) is printed twice."
- at: "App. A §2"
  section: appendix-a
  says: "The i-th component of a cross product is a double sum of the symbol."
  ids: [cross-components]
  status: checked
- at: "App. A §3"
  section: appendix-a
  says: "The triple product is a triple sum of the symbol."
  ids: [triple-sum]
  status: checked
  why: "That the bracket of three vectors means the first dotted with the cross product of the others is notation."
- at: "App. A §4, eq. (a.3)"
  section: appendix-a
  eq: "(a.3)"
  says: "Consider the product of two symbols of rank 3."
  ids: [a3-swap]
  status: checked
  why: "(a.3) names an expression; the claim checks the property the text then uses, that a swap changes its sign."
- at: "App. A §4, eq. (a.4)"
  section: appendix-a
  eq: "(a.4)"
  says: "It equals a constant times the determinant of Kronecker deltas, because that determinant has every property of the product."
  ids: [a4-swap-rows, a4-swap-cols, a4-repeat, a9-1]
  status: checked
  why: "The properties are checked, and (a.9) checks the product with c = 1; that the properties force a constant multiple is argued in words."
- at: "App. A §4, under (a.4)"
  section: appendix-a
  says: "A swap of two indices, in either symbol, is a swap of two rows of the determinant."
  ids: [dep-a4-rows-only, a4-swap-rows, a4-swap-cols]
  status: departure
- at: "App. A §4, eq. (a.5)"
  section: appendix-a
  eq: "(a.5)"
  says: "Summing over the first pair of indices leaves c times a difference of two products of deltas."
  ids: [a5, a5-printed-middle, dep-a5-middle]
  status: departure
  why: "The result holds; the printed middle line replaces summed deltas by 1 and 0."
- at: "App. A §4, eq. (a.6)"
  section: appendix-a
  eq: "(a.6)"
  says: "Summing over the second pair leaves 2c times one delta."
  ids: [a6]
  status: checked
- at: "App. A §4, eq. (a.7)"
  section: appendix-a
  eq: "(a.7)"
  says: "Summing over the third pair leaves 6c."
  ids: [a7]
  status: checked
- at: "App. A §4, eq. (a.8)"
  section: appendix-a
  eq: "(a.8)"
  says: "Directly, the full contraction counts the nonzero components: 3! = 6."
  ids: [a8]
  status: checked
- at: "App. A §4, after (a.8)"
  section: appendix-a
  says: "Hence c = 1."
  ids: [a7-a8-c]
  status: checked
- at: "App. A §4, eq. (a.9)"
  section: appendix-a
  eq: "(a.9)"
  says: "The four contraction formulas with c = 1."
  ids: [a9-1, a9-2, a9-3, a9-4]
  status: checked
- at: "App. A §4, eq. (a.10)"
  section: appendix-a
  eq: "(a.10)"
  says: "The double cross product, the 'bac minus cab' rule, by an even permutation of indices and (a.9)."
  ids: [a10, lc-cyclic-shift, a10-vector]
  status: checked
  why: "The chain and the result hold as printed, except one middle line."
- at: "App. A §4, eq. (a.10), after 'by the definition of the scalar product'"
  section: appendix-a
  says: "After the deltas are applied, the sum is written with its two terms."
  ids: [a10-as-printed, a10]
  status: corrected
  why: "The two terms are the wrong way round; the next line recovers, so the result is right."
- at: "App. A §4, after (a.10)"
  section: appendix-a
  says: "Expressions of any complexity can be computed this way."
  status: prose
  why: "A remark, not a statement."
- at: "App. A §5, eq. (a.11)"
  section: appendix-a
  eq: "(a.11)"
  says: "The symbol summed against a vector on one index has two free indices: a square matrix."
  ids: [a12-antisymmetric, a12-matrix]
  status: checked
  why: "(a.11) names an expression; the notes check that it is antisymmetric, and (a.12) writes it out."
- at: "App. A §5, eq. (a.12)"
  section: appendix-a
  eq: "(a.12)"
  says: "Entry by entry, summing on the middle index gives the matrix with $-a_3, a_2$ in its first row; swapping the free indices flips the sign."
  ids: [a12-matrix, a12-entry-13, a12-entry-21, a12-entry-32]
  status: checked
- at: "App. A §5, eq. (a.13)"
  section: appendix-a
  eq: "(a.13)"
  says: "Summing on the last index or on the first gives the opposite matrix."
  ids: [a13-k-matrix, a13-i-matrix, a13-k-antisymmetric, a13-i-antisymmetric, a13-k-swap, a13-i-swap, a13-k-entry-12, a13-i-entry-23]
  status: checked
- at: "App. A §5, eq. (a.14)"
  section: appendix-a
  eq: "(a.14)"
  says: "Computer vision writes this matrix $[\\bar{\\mathbf{a}}]_\\times$."
  ids: [a14]
  status: checked
  why: "A definition: the claim checks that the notes' cross-product matrix is the printed one."
- at: "App. A §5, eq. (a.15)"
  section: appendix-a
  eq: "(a.15)"
  says: "$[\\bar{\\mathbf{a}}]_\\times$ by the symbol, three ways; its determinant is zero and its rank at most 2."
  ids: [a15-j, a15-i, a15-k, a15-det]
  status: checked
  why: "Rank at most 2 is the zero determinant: a 3 × 3 matrix of rank 3 has a nonzero one."
- at: "App. A §5, after (a.15)"
  section: appendix-a
  says: "The matrix is antisymmetric, changes sign when transposed, has zero determinant and rank 2."
  ids: [a15-transpose, a15-det, rank-one-adj-zero, a15-adj, a15-rank-two]
  status: checked
  why: "Rank 2 for every nonzero vector: the squared minors sum to the fourth power of its length, and a matrix of rank at most 1 has no nonzero minor. That such a matrix is a column times a row is a lemma of linear algebra, in words."
- at: "App. A §5, after (a.15)"
  section: appendix-a
  says: "For some values of the components the rank may be 1, and it is 0 for the zero vector."
  ids: [dep-a15-rank-one, a15-rank-two, rank-one-adj-zero, a15-rank-zero]
  status: departure
  why: "The sentence says some nonzero vector gives rank 1: a claim that something exists, which the checker, deciding statements for every value, cannot refute as a formula. The sum of the squared minors, PROVED for every vector, rules out every nonzero vector, and the errata record the sentence. Rank 0 for the zero vector is right."
- at: "References"
  section: appendix-a
  says: "Eleven references; [1, 2] for the projection, [3, 4] for the fundamental matrix, [5] for the symbol, [6] for linear algebra."
  status: prose
  why: "Bibliography. References 7–11 are cited nowhere in the text."
