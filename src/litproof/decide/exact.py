"""The exact decision: SymPy cancels, factors and signs, under the hypotheses.

Explanation
===========
For ``=`` every entry of ``lhs - rhs`` is put over one denominator; the claim
holds when each numerator expands to zero and every denominator factor is
nonzero by a hypothesis or by the symbols' assumptions. For ``<=``-type claims
each inequality hypothesis becomes a nonnegative slack variable and the
difference must be nonnegative by SymPy's assumptions. For ``!=`` every factor
of the difference must be nonzero by a hypothesis. :func:`uncovered_divisor`
checks, before any of this, that every denominator and inverted matrix the
claim and its definitions write is covered.
"""

from __future__ import annotations

import functools

from sympy import (
    Basic,
    Dummy,
    ImmutableMatrix,
    Integer,
    MatAdd,
    MatMul,
    Symbol,
    cancel,
    expand,
    factor,
    factor_list,
    fraction,
    simplify,
    together,
)

from ..algebra import JacobianRank
from .citations import Scope
from .expand import explicit, symbolic
from .prepare import (
    Prepared,
    divides,
    divisors_of,
    entries_of,
    is_matrix,
    matrix_simplify,
    numeric_leaves,
    shape_of,
    simplified,
    symbolic_forms,
    walked_sums,
)
from .rings import is_zero, zero_where_defined

__all__ = ["decide_by_matrix_algebra", "decide_exactly", "uncovered_divisor"]


def _zero_by_matrix_algebra(lhs: Basic, rhs: Basic) -> bool:
    """Return True when ``lhs - rhs`` simplifies to zero without writing out entries."""
    if any(walked_sums(e) for e in (lhs, rhs)):
        return False
    if is_matrix(lhs) != is_matrix(rhs):
        return False
    if simplified(lhs) == simplified(rhs):
        return True
    if is_matrix(lhs):
        if tuple(lhs.shape) != tuple(rhs.shape):
            return False
        d = matrix_simplify(MatAdd(lhs, MatMul(Integer(-1), rhs)))
        return bool(getattr(d, "is_ZeroMatrix", False)) or (isinstance(d, ImmutableMatrix) and all(x == 0 for x in d))
    return matrix_simplify(lhs - rhs) == 0


def decide_by_matrix_algebra(scope: Scope) -> tuple[bool, str | None]:
    """Try to prove an equality before writing out entries; return (proved, missing hypothesis)."""
    library, claim, keep = scope.book, scope.claim, scope.keep
    if claim.statement.op != "=":
        return False, None
    slhs, srhs, shyps = symbolic_forms(scope)
    if not _zero_by_matrix_algebra(slhs, srhs):
        return False, None
    stated = {a for a, op, b in shyps if op == "!=" and b == 0}
    pending = [d for d in divisors_of([slhs, srhs]) if d not in stated]  # a divisor stated nonzero as it stands
    if not pending:
        return True, None
    known = _nonzero_factors([(explicit(library, a, keep), op, explicit(library, b, keep)) for a, op, b in shyps])
    for divisor in pending:
        num, _ = fraction(together(explicit(library, divisor, keep)))
        bad = _uncovered_denominator(num, known)
        if bad is not None:
            return False, f"{bad} is not known to be nonzero; state a hypothesis"
    return True, None


def uncovered_divisor(scope: Scope) -> str | None:
    """Name the first denominator or inverted matrix that no hypothesis or assumption shows nonzero.

    The divisors are collected from the claim and from every definition it
    expands *as written*, before any substitution lets SymPy cancel a factor:
    ``w := l/(k (s - t))`` needs ``k (s - t) != 0`` wherever ``w`` is used,
    even in a claim such as ``k (s - t) w = l`` whose two sides cancel it.
    """
    library, claim, keep = scope.book, scope.claim, scope.keep
    sources = [(e, claim.id) for e in (claim.statement.lhs, claim.statement.rhs)] + [
        (v, claim.id) for _, v in claim.where
    ]
    sources += [(d.expr, d.id) for d in scope.definitions]
    divisors = list(dict.fromkeys((d, origin) for e, origin in sources for d in divisors_of([e])))
    if not divisors:
        return None
    _, _, shyps = symbolic_forms(scope)
    stated = {a for a, op, b in shyps if op == "!=" and b == 0}
    where = {target: symbolic(library, value, keep) for target, value in claim.where}
    # a Jacobian rank is a statement at one point: what it divides by must be nonzero there
    at = {
        x: v
        for j in claim.statement.lhs.atoms(JacobianRank) | claim.statement.rhs.atoms(JacobianRank)
        for x, v in zip(j.args[1], j.args[2], strict=True)
    }
    known: list[Basic] | None = None
    for divisor, origin in divisors:
        expanded = symbolic(library, divisor, keep)
        expanded = expanded.xreplace(where) if where else expanded
        if divisor.is_number or divisor in stated or expanded in stated:
            continue
        if at:  # put the point's numbers in first: writing out numbers is cheap, polynomials are not
            value = explicit(library, expanded.xreplace(numeric_leaves(expanded, at)), keep).xreplace(at)
            if value.is_number:
                if value == 0:
                    return f"the divisor {divisor} (written in {origin}) is zero at the point where the rank is taken"
                continue
        if known is None:
            known = _nonzero_factors(
                [(explicit(library, a, keep), op, explicit(library, b, keep)) for a, op, b in shyps]
            )
        num, _ = fraction(together(explicit(library, expanded, keep)))
        bad = _uncovered_denominator(expand(num), known) if num != 0 else num
        if bad is not None:
            return (
                f"the divisor {divisor} (written in {origin}) is not known to be nonzero: "
                f"no hypothesis or assumption rules out {bad} = 0; state it"
            )
    return None


def _nonzero_factors(hyps: list[tuple[Basic, str, Basic]]) -> list[Basic]:
    out: list[Basic] = []
    for lhs, op, rhs in hyps:
        if op in {"!=", "<", ">"} and not isinstance(lhs, ImmutableMatrix):
            num, _ = fraction(together(lhs - rhs))
            if expand(num) == 0:
                raise ValueError(f"the hypothesis {lhs} {op} {rhs} is false everywhere: its two sides are identical")
            out.extend(_factors(num))
    return out


@functools.lru_cache(maxsize=4096)
def _factors(e: Basic) -> tuple[Basic, ...]:
    """Return the distinct irreducible factors of ``e`` (remembered: claims share hypotheses and denominators)."""
    return tuple(f for f, _ in factor_list(e)[1])


def _covered(f: Basic, known: list[Basic]) -> bool:
    if f.is_number:
        return f != 0
    if f.is_nonzero or f.is_positive or f.is_negative:
        return True
    if any(f == g or f == -g for g in known):
        return True
    return any(cancel(f / g).is_number for g in known if g.free_symbols == f.free_symbols)


def _uncovered_denominator(den: Basic, known: list[Basic]) -> Basic | None:
    if den.is_number:
        return den if den == 0 else None
    for f in _factors(den):
        if not _covered(f, known):
            return f
    return None


def _decide_equal(p: Prepared) -> tuple[bool | None, str | None]:
    """Return (True, None), (False, residual) or (None, reason)."""
    if shape_of(p.lhs) != shape_of(p.rhs):
        return False, f"shapes differ: {shape_of(p.lhs)} vs {shape_of(p.rhs)}"
    known = _nonzero_factors(p.hyps)
    undecided = None
    cols = shape_of(p.lhs)[1] if len(shape_of(p.lhs)) == 2 else 1
    for n, (a, b) in enumerate(zip(entries_of(p.lhs), entries_of(p.rhs), strict=True)):
        where = f"entry ({n // cols + 1}, {n % cols + 1}): " if shape_of(p.lhs) and shape_of(p.lhs) != (1, 1) else ""
        e = a - b
        # a zero numerator in a polynomial ring is a proof (see .rings); else SymPy puts it over one denominator
        bases = zero_where_defined(e) if divides(e) else None
        if bases is not None:
            # each base over one denominator: its own divisions are bases too, so its numerator is what must not vanish
            tops = [fraction(together(base))[0] for base in bases]
            bad = next((f for top in tops if (f := _uncovered_denominator(top, known)) is not None), None)
            if bad is not None:
                undecided = f"denominator factor {bad} is not known to be nonzero; state a hypothesis"
            continue
        num, den = (e, Integer(1)) if not divides(e) else fraction(together(e))
        num = Integer(0) if is_zero(num) else expand(num)
        if num == 0:
            bad = _uncovered_denominator(den, known)
            if bad is not None:
                undecided = f"denominator factor {bad} is not known to be nonzero; state a hypothesis"
            continue
        if num.is_polynomial(*p.symbols) and not num.atoms(Dummy):
            # factored when short enough to read whole: factoring a long residual (72 terms, say) takes seconds
            # and shows nothing more in the 600 characters kept
            shown = str(factor(num) / den) if len(str(num)) < 2000 else str(num)
            return False, where + "lhs - rhs = " + (shown if len(shown) < 600 else shown[:600] + " ...")
        if simplify(e) == 0:
            continue
        undecided = f"could not decide whether {e} is zero"
    return (None, undecided) if undecided else (True, None)


def _slack(d: Basic, hyps: list[tuple[Basic, str, Basic]]) -> Basic:
    """Replace symbols by nonnegative slacks of the inequality hypotheses, one by one."""
    pending = [h for h in hyps if h[1] in {"<=", "<", ">=", ">"}]
    while pending:
        lhs, op, rhs = pending.pop(0)
        h = expand((rhs - lhs) if op in {"<=", "<"} else (lhs - rhs))
        # Substituting an unconstrained symbol loses nothing; a positive one loses its sign.
        order = sorted(h.free_symbols, key=lambda x: (bool(x.is_nonnegative), not h.coeff(x).is_number, str(x)))
        for x in order:
            coeff = h.coeff(x)
            rest = expand(h - coeff * x)
            if coeff != 0 and not coeff.has(x) and not rest.has(x) and (coeff.is_positive or coeff.is_negative):
                sigma = (
                    Symbol(f"slack_{x.name}", nonnegative=True)
                    if op in {"<=", ">="}
                    else Symbol(f"slack_{x.name}", positive=True)
                )
                value = (sigma - rest) / coeff
                d = d.xreplace({x: value})
                pending = [(a.xreplace({x: value}), o, b.xreplace({x: value})) for a, o, b in pending]
                break
    return d


def _decide_inequality(p: Prepared) -> tuple[bool | None, str | None]:
    strict = p.op in {"<", ">"}
    d = (p.rhs - p.lhs) if p.op in {"<=", "<"} else (p.lhs - p.rhs)
    d = _slack(d, p.hyps)
    for form in (d, expand(d), factor(d), cancel(d)):
        if (form.is_positive if strict else form.is_nonnegative) is True:
            return True, None
        if (form.is_nonpositive if strict else form.is_negative) is True:
            return False, str(form)
    return None, f"could not decide the sign of {d}"


def _decide_nonzero(p: Prepared) -> tuple[bool | None, str | None]:
    known = _nonzero_factors(p.hyps)
    for a, b in zip(entries_of(p.lhs), entries_of(p.rhs), strict=True):
        num, _ = fraction(together(a - b))
        num = expand(num)
        if num == 0:
            return False, "0"
        if all(_covered(f, known) for f, _ in factor_list(num)[1]):
            return True, None
    return None, "no factorisation shows the difference is nonzero"


def decide_exactly(p: Prepared) -> tuple[bool | None, str | None]:
    """Decide a prepared claim exactly: (True, None), (False, residual) or (None, why undecided)."""
    if p.op == "=":
        return _decide_equal(p)
    if p.op == "!=":
        return _decide_nonzero(p)
    return _decide_inequality(p)
