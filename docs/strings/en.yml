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
checked: "Decided exactly by the checker in {seconds} s."
falsifier: "The independent numeric evaluator agreed at {points} random rational points."
source: "Defined at"
rerun: "Re-run this proof:"
counterexample: "Counterexample: at the exact rational point"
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
for_indices: "for"
for_permutations: "for every permutation {indices} of {n}"
item: "Item"
statement: "Statement"
verdict: "Verdict"
seconds: "Seconds"
at: "At"
rank_or_size: "Rank k or size n"
