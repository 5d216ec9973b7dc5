"""Index ranges that cover what they index: a claim "for every entry" must walk every entry.

Explanation
-----------
A claim or a sum may index a vector or matrix through :func:`litproof.algebra.components`
(``components(F)[j, l]``). An index that runs over a narrower range than the
entries it indexes proves the statement for part of the matrix only, while the page
prints it as the paper's statement about all of it. :func:`coverage_problems`
finds every such index, in the claim's ``ranges`` and in the limits of each
``Sum`` of its statement, and names the claim's file and line.
"""

from __future__ import annotations

from typing import Any

from sympy import Indexed, Integer, Sum

from .algebra import target_of

__all__ = ["coverage_problems"]


def _limits(item: Any) -> dict[Any, tuple[Any, Any, str]]:
    """Return each index the item walks, with its bounds and where they are written."""
    out = {idx: (lo, hi, "its ranges") for idx, lo, hi in getattr(item, "ranges", ()) or ()}
    statement = getattr(item, "statement", None)
    for side in (getattr(statement, "lhs", None), getattr(statement, "rhs", None)):
        for s in side.atoms(Sum) if side is not None else ():
            for idx, lo, hi in s.limits:
                out.setdefault(idx, (lo, hi, f"a sum over {idx}"))
    return out


def coverage_problems(items: Any) -> list[str]:
    """Return each index range narrower or wider than the entries it indexes, at its item's file and line.

    Only an index that stands alone at a position of ``components(m)[...]`` for an
    ``m`` of known, numeric size is judged: it must run from 1 to that size.
    """
    out = []
    items = list(items)
    items += [claim for item in items if hasattr(item, "step_claims") for claim in item.step_claims()]
    for item in items:
        statement = getattr(item, "statement", None)
        if statement is None:
            continue
        limits = _limits(item)
        seen = set()
        for side in (statement.lhs, statement.rhs):
            for entry in side.atoms(Indexed):
                target = target_of(entry.base)
                shape = getattr(target, "shape", None)
                if shape is None:
                    continue
                sizes = [n for n in shape if n != 1] if len(entry.indices) == 1 else list(shape)
                for idx, size in zip(entry.indices, sizes, strict=False):
                    if idx not in limits or not isinstance(size, (int, Integer)) or (idx, entry.base) in seen:
                        continue
                    seen.add((idx, entry.base))
                    lo, hi, where = limits[idx]
                    if (lo, hi) != (1, size):
                        out.append(
                            f"{item.source}: {item.id}: {idx} runs from {lo} to {hi} in {where}, but it indexes "
                            f"{entry}, an entry of a {' x '.join(str(n) for n in shape)} {type(target).__name__}: "
                            f"let it run from 1 to {size}, or the claim covers part of it"
                        )
    return out
