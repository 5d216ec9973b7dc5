# This paper's own words for what litproof prints. Every other word comes from the
# engine's defaults (src/litproof/strings/en.yml, picked by the plugin's `language`
# option); a key here overrides the default of the same name, and a key the
# defaults lack is an error. A Russian edition adds ru.yml beside this file.
# the header of the tables of Appendix A, one row per rank or size
rank_or_size: "Rank k or size n"
ledger_pdf: "The PDF edition, {pdf}, is written by `make pdf`."
graph_intro: "How the notes build up, from the camera's definitions to the fundamental matrix, the epipolar line and the epipoles. An arrow runs from what is used to what uses it; an arrow that a longer road already implies is left out, and the [ledger]({ledger}) lists every dependency. A derivation is one box here; each chapter's graph shows its steps. Every box links to its statement."
