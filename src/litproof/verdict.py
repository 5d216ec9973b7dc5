"""Verdicts and results: what the checker says about an item.

:class:`Verdict` is PROVED, REFUTED, UNKNOWN (or DEFINED for a definition, ERROR
for an engine failure); :class:`Result` carries it with the evidence: residual,
counterexample, both sides' values, the points confirmed, the method.
:func:`expected_verdict` says what an item must get, :func:`aggregate` combines
the steps of a derivation.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from enum import Enum
from typing import Any

from .model import Definition, Derivation, Figure, Item

__all__ = ["Result", "Verdict", "aggregate", "expected_verdict"]


class Verdict(str, Enum):
    """The outcome of checking an item."""

    PROVED = "PROVED"
    REFUTED = "REFUTED"
    UNKNOWN = "UNKNOWN"
    DEFINED = "DEFINED"
    ERROR = "ERROR"


@dataclass
class Result:
    """What the checker found about one item."""

    id: str
    verdict: Verdict
    seconds: float = 0.0
    residual: str | None = None
    counterexample: dict[str, str] | None = None
    lhs_value: str | None = None
    rhs_value: str | None = None
    message: str | None = None
    points: int = 0
    cached: bool = False
    steps: list[str] = field(default_factory=list)
    method: str | None = None
    walked: int = 0
    warnings: list[str] = field(default_factory=list)
    reconfirmed: int = 0
    #: why this run dropped the proof cache's entry for the claim, which was then checked afresh (never stored)
    cache_rejected: str | None = None

    def to_json(self) -> dict[str, Any]:
        """Return a JSON-ready dict.

        A counterexample is values, by symbol name, never TeX: deciding never
        prints, and the pages print it (:mod:`litproof.render`), from the cache
        as from a fresh check.
        """
        out = asdict(self)
        out["verdict"] = self.verdict.value
        return out

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Result:
        """Rebuild a result from :meth:`to_json` output (unknown fields are an error)."""
        return cls(**{**data, "verdict": Verdict(data["verdict"])})


def expected_verdict(item: Item) -> Verdict:
    """Return the verdict an item must get: REFUTED for an as-printed statement."""
    if isinstance(item, (Definition, Figure)):
        return Verdict.DEFINED
    if item.expect is not None:
        return Verdict(item.expect)
    return Verdict.REFUTED if item.as_printed else Verdict.PROVED


def aggregate(item: Derivation, results: list[Result]) -> Result:
    """Combine the results of a derivation's steps: PROVED only when every step is."""
    verdicts = {r.verdict for r in results}
    if Verdict.ERROR in verdicts:
        verdict = Verdict.ERROR
    elif verdicts == {Verdict.PROVED}:
        verdict = Verdict.PROVED
    elif Verdict.REFUTED in verdicts:
        verdict = Verdict.REFUTED
    else:
        verdict = Verdict.UNKNOWN
    failed = next((r for r in results if r.verdict != Verdict.PROVED), None)
    return Result(
        id=item.id,
        verdict=verdict,
        seconds=sum(r.seconds for r in results),
        residual=failed.residual if failed else None,
        counterexample=failed.counterexample if failed else None,
        lhs_value=failed.lhs_value if failed else None,
        rhs_value=failed.rhs_value if failed else None,
        message=f"{failed.id}: {failed.message or failed.verdict.value}" if failed else None,
        points=sum(r.points for r in results),
        steps=[r.verdict.value for r in results],
        cached=all(r.cached for r in results),
    )
