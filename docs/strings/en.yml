# Every word the claim blocks print. A translated edition supplies its own file
# (for example docs/strings/ru.yml) and names it in its mkdocs.yml.
proved: PROVED
refuted: REFUTED
unknown: UNKNOWN
error: ERROR
definition: DEFINITION
as_printed: as printed
provided: "Provided"
where: "where"
for_every: "for every value of"
proof: "Proof"
checked: "The checker proved it exactly, in {seconds} s."
checked_by: "The checker proved it exactly, by {method}, in {seconds} s."
checked_refuted: "The checker refuted it in {seconds} s, with the exact counterexample shown above."
# how the checker decided, one phrase per method it reports
method_matrix_algebra: "matrix algebra"
method_expand_and_cancel: "expanding both sides and cancelling"
method_walked: "walking all {walked} index values"
method_sign_by_assumptions: "the sign of each term, from the symbols' assumptions"
method_factors_nonzero: "showing every factor nonzero"
falsifier: "An independent numeric evaluator agreed at {points} random rational points."
falsifier_once: "An independent numeric evaluator computed both sides and agreed."
hypotheses_used: "Hypotheses used:"
no_hypotheses: "No hypotheses were needed."
source: "Source:"
rerun: "Re-run this proof:"
counterexample: "Counterexample, an exact rational point:"
counterexample_constant: "Both sides are constant, so no choice of values can save it:"
lhs_at: "the left side is"
rhs_at: "the right side is"
corrected_by: "The corrected statement is"
corrects: "This corrects the statement as printed:"
by: "by"
carried: "Conditions carried by the definitions used:"
symbol: "Symbol"
meaning: "Meaning"
code: "In code"
step: "step"
step_mark: "step {n}: {verdict}"
for_indices: "for"
for_permutations: "for every permutation {indices} of {n}"
jacobian_at: "The derivative is taken with respect to {theta}, the entries of {blocks}, at the point {point}:"
item: "Item"
statement: "Statement"
verdict: "Verdict"
seconds: "Seconds"
at: "At"
rank_or_size: "Rank k or size n"
