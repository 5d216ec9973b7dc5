"""litproof: literate, verified derivations.

The engine knows nothing about any particular subject. Content modules
register definitions, claims, derivations and figures on a :class:`Chapter`;
the checker decides each claim (PROVED, REFUTED with a counterexample, or
UNKNOWN); :func:`paper_latex` prints the very objects that were checked; the
MkDocs plugin shows them and the pytest plugin runs them as tests.
"""

from ._version import __version__
from .algebra import Cross, Dot, HStack, Skew, VStack, matrix, scalar, vector
from .checker import Result, Verdict, check, check_claim
from .items import (
    Chapter,
    Claim,
    Definition,
    Derivation,
    Figure,
    Library,
    Relation,
    Step,
    eq,
    ge,
    gt,
    le,
    lt,
    ne,
)
from .printing import paper_latex
from .verify import Verifier

__all__ = [
    "Chapter",
    "Claim",
    "Cross",
    "Definition",
    "Derivation",
    "Dot",
    "Figure",
    "Library",
    "Relation",
    "Result",
    "Skew",
    "HStack",
    "VStack",
    "Step",
    "Verdict",
    "Verifier",
    "__version__",
    "check",
    "check_claim",
    "eq",
    "ge",
    "gt",
    "le",
    "lt",
    "matrix",
    "ne",
    "paper_latex",
    "scalar",
    "vector",
]
