"""litproof: literate, verified derivations.

The engine knows nothing about any particular subject. Content modules
register definitions, claims, derivations and figures on a :class:`Chapter`;
the checker decides each claim (PROVED, REFUTED with a counterexample, or
UNKNOWN); :func:`paper_latex` prints the very objects that were checked; the
MkDocs plugin shows them and the pytest plugin runs them as tests.
"""

from ._version import __version__
from .algebra import (
    Adj,
    Cross,
    Dims,
    Dot,
    HStack,
    IndexMatrix,
    Inversions,
    InversionsBy,
    JacobianRank,
    PermutationSum,
    Rank,
    Shape,
    Skew,
    Triple,
    VStack,
    components,
    free_components,
    indexed,
    matrix,
    plus,
    scalar,
    times,
    vector,
)
from .chapter import Chapter
from .checker import Result, Verdict, check, check_claim
from .decide.expand import explicit as expand
from .library import Library
from .model import (
    Claim,
    Definition,
    Derivation,
    Figure,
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
    "Adj",
    "Chapter",
    "Claim",
    "Cross",
    "Definition",
    "Derivation",
    "Dims",
    "Dot",
    "Figure",
    "HStack",
    "IndexMatrix",
    "Inversions",
    "InversionsBy",
    "JacobianRank",
    "Library",
    "PermutationSum",
    "Rank",
    "Relation",
    "Result",
    "Shape",
    "Skew",
    "Step",
    "Triple",
    "VStack",
    "Verdict",
    "Verifier",
    "__version__",
    "check",
    "check_claim",
    "components",
    "eq",
    "expand",
    "free_components",
    "ge",
    "gt",
    "indexed",
    "le",
    "lt",
    "matrix",
    "ne",
    "paper_latex",
    "plus",
    "scalar",
    "times",
    "vector",
]


def __getattr__(name: str) -> object:
    """Say which export is nearest a name litproof does not have (``litproof.scalr``: did you mean scalar?)."""
    import difflib

    near = difflib.get_close_matches(name, __all__, n=3, cutoff=0.6)
    hint = f"; did you mean {', '.join(near)}?" if near else "; its exports are listed in litproof.__all__"
    raise AttributeError(f"module 'litproof' has no attribute {name!r}{hint}")
