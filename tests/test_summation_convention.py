"""Each use of the summation convention in the appendix stands for the sum these notes check in its place.

The paper's rule (App. A, the paragraph before § 1): the sum sign is left out, and an index that appears twice
in a product is summed. ``derivations/ch6_levi_civita.py`` lists, in ``CONVENTION``, every formula the
appendix writes that way, as printed, with the explicit expression of a checked claim that stands for it.
Here the printed term is read by that rule alone, and the expression must sum over exactly the repeated
indices and leave free exactly the others, in the order a printed outer subscript gives them. The paper's
own example, ``a_{ijk} b_{ki}`` meaning the sum over ``k`` and ``i``, holds the reading to the paper.
"""

from __future__ import annotations

import re
from collections import Counter

import pytest
from sympy import Sum, Symbol

from derivations.ch6_levi_civita import CONVENTION
from litproof.algebra import IndexMatrix

SUBSCRIPT = re.compile(r"(?:\\[A-Za-z]+|[A-Za-z\]\)])_(\{[^}]*\}|\\[A-Za-z]+|[A-Za-z])")
LETTER = re.compile(r"\\[A-Za-z]+|[A-Za-z]")


def _letters(group: str) -> list[str]:
    return [x.lstrip("\\") for x in LETTER.findall(group.strip("{}"))]


def _first_terms(term: str) -> str:
    """Keep the first term of each bracketed difference and of the whole: every term carries the same indices."""
    term = re.sub(r"\(([^()]*?)\s-\s[^()]*\)", r"(\1)", term)
    return re.split(r"\s-\s", term)[0]


def read_convention(term: str) -> tuple[set[str], list[str]]:
    """Return the summed indices of a printed ``term`` and its free ones (in order of first appearance).

    An outer subscript, ``(e_{ijk} a_j)_{ik}``, names the free indices in their order (row, then column); a
    left side, ``[a \\times b]_i = ...``, names them too, and must agree.
    """
    names: list[str] | None = None
    if "=" in term:
        left, term = (t.strip() for t in term.split("=", 1))
        names = _letters(SUBSCRIPT.findall(left)[-1])
    outer = re.fullmatch(r"\((.*)\)_(\{[^}]*\}|[A-Za-z])", term.strip())
    if outer:
        term, names = outer.group(1), _letters(outer.group(2))
    counts = Counter(x for group in SUBSCRIPT.findall(_first_terms(term)) for x in _letters(group))
    if any(n > 2 for n in counts.values()):
        raise ValueError(f"{term!r}: an index appears more than twice: {dict(counts)}")
    free = [x for x in counts if counts[x] == 1]
    if names is not None and sorted(names) != sorted(free):
        raise ValueError(f"{term!r}: the subscript names {names}, the term leaves {free} free")
    return {x for x in counts if counts[x] == 2}, names if names is not None else free


def explicit_indices(expr) -> tuple[set[str], list[str]]:
    """Return the indices an explicit expression sums over, and its free indices (row and column of a matrix)."""
    if isinstance(expr, IndexMatrix):
        summed, _ = explicit_indices(expr.args[0])
        return summed, [str(expr.args[1]), str(expr.args[2])]
    summed = {str(v) for s in expr.atoms(Sum) for v in s.variables}
    free = sorted(str(x) for x in expr.free_symbols if isinstance(x, Symbol) and x.is_integer)
    return summed, free


def test_the_papers_own_example_reads_as_it_says():
    """«выражение a_ijk b_ki означает Σ_ki a_ijk b_ki»: summed over k and i, j free."""
    _, _, printed, expr = CONVENTION[0]
    assert expr is None and printed == r"a_{ijk} b_{ki}"
    assert read_convention(printed) == ({"k", "i"}, ["j"])
    assert len(CONVENTION) - 1 == 12  # docs/appendix-a.md says "twelve formulas"


@pytest.mark.parametrize("row", CONVENTION[1:], ids=lambda r: f"{r[0]} (line {r[1]})")
def test_each_use_of_the_convention_is_the_sum_it_stands_for(row):
    where, line, printed, expr = row
    summed, free = read_convention(printed)
    got_summed, got_free = explicit_indices(expr)
    assert got_summed == summed, f"{where}, line {line}: {printed!r} sums over {summed}, the notes over {got_summed}"
    if len(free) == 2 and isinstance(expr, IndexMatrix):
        assert got_free == free, (
            f"{where}, line {line}: {printed!r} has rows {free[0]}, columns {free[1]}; the notes {got_free}"
        )
    else:
        assert sorted(got_free) == sorted(free), (
            f"{where}, line {line}: {printed!r} leaves {free} free, the notes {got_free}"
        )


def test_a_sum_over_the_wrong_index_is_caught():
    from sympy import Indexed, IndexedBase, LeviCivita, symbols

    i, j, k = symbols("i j k", integer=True)
    a = IndexedBase("a")
    wrong = IndexMatrix(Sum(LeviCivita(i, j, k) * Indexed(a, k), (k, 1, 3)), i, k)
    assert explicit_indices(wrong)[0] != read_convention(r"(e_{ijk} a_j)_{ik}")[0]
    swapped = IndexMatrix(Sum(LeviCivita(i, j, k) * Indexed(a, j), (j, 1, 3)), k, i)
    assert explicit_indices(swapped)[1] != read_convention(r"(e_{ijk} a_j)_{ik}")[1]
    with pytest.raises(ValueError, match="more than twice"):
        read_convention(r"e_{iik} a_i")
    with pytest.raises(ValueError, match="the subscript names"):
        read_convention(r"[a \times b]_k = e_{ijk} a_j b_k")
