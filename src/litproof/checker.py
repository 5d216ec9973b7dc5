"""The checker: PROVED, REFUTED with a counterexample, or UNKNOWN.

Explanation
===========
:func:`check_claim` decides a :class:`~litproof.items.Claim` in three stages.

1. **Exact.** Both sides are expanded into explicit SymPy objects. For ``=``
   every entry of ``lhs - rhs`` is put over one denominator; the claim holds
   when each numerator expands to zero, and every denominator factor is
   nonzero by a hypothesis or by the symbols' assumptions. For ``<=``-type
   claims each inequality hypothesis is turned into a nonnegative slack
   variable and the difference must be nonnegative by SymPy's assumptions.
   For ``!=`` every factor of the difference must be nonzero by a hypothesis.
   All of this runs under a time limit; running out is UNKNOWN.
2. **Refutation.** Exact rational points that satisfy the hypotheses are
   sampled; a point where the statement fails is a counterexample, reported
   with both sides' exact values there.
3. **Falsifier.** A PROVED claim is evaluated at ``samples`` further points by
   the independent :mod:`~litproof.numeric` evaluator. A disagreement is an
   engine error (verdict ERROR), never a pass.

A claim over many index values (``ranges`` with more than :data:`WALK_ABOVE`
points, or ``permutations``) is decided by walking the indices instead
(:mod:`litproof.indices`): entry by entry, ``lhs - rhs`` must vanish at every
assignment, branches where SymPy evaluates a factor to zero are skipped, and
the first failing assignment is the counterexample. The numeric evaluator then
evaluates both sides at every index value at once, as NumPy arrays.

Nothing undecided is ever reported as PROVED.
"""

from __future__ import annotations

import contextlib
import itertools
import math
import random
import signal
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import asdict, dataclass, field, replace
from enum import Enum
from typing import Any

import mpmath
import numpy as np
from sympy import (
    Basic,
    Determinant,
    Dummy,
    ImmutableMatrix,
    IndexedBase,
    Integer,
    Inverse,
    MatAdd,
    MatMul,
    MatPow,
    MatrixSymbol,
    Pow,
    Rational,
    Sum,
    Symbol,
    Transpose,
    Tuple,
    ZeroMatrix,
    cancel,
    cos,
    cot,
    csc,
    expand,
    factor,
    factor_list,
    fraction,
    log,
    nan,
    oo,
    preorder_traversal,
    sec,
    simplify,
    sin,
    tan,
    together,
    zoo,
)
from sympy.matrices.expressions.matexpr import MatrixExpr
from sympy.tensor.array import NDimArray

from .algebra import INDEXED, NOTATION, Dims, IndexMatrix, JacobianRank, PermutationSum, Skew, components, free_components
from .indices import Domain, grid_size, leaf_value, split_terms, walk
from .items import Claim, Definition, Derivation, Figure, Item, Library
from .numeric import NumericEvaluator, judge_each

__all__ = ["CheckTimeout", "Result", "Verdict", "aggregate", "check", "check_claim", "expected_verdict", "numeric_counterexample", "reconfirm"]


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
    counterexample_latex: dict[str, str] | None = None
    lhs_latex: str | None = None
    rhs_latex: str | None = None
    warnings: list[str] = field(default_factory=list)
    reconfirmed: int = 0

    def to_json(self) -> dict[str, Any]:
        """Return a JSON-ready dict."""
        out = asdict(self)
        out["verdict"] = self.verdict.value
        return out

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Result:
        """Rebuild a result from :meth:`to_json` output (unknown fields are an error)."""
        return cls(**{**data, "verdict": Verdict(data["verdict"])})


#: The fewest numeric points a PROVED claim with free symbols may be confirmed at.
MIN_SAMPLES = 8


class CheckTimeout(Exception):
    """Raised inside a check when its time limit runs out."""


@contextlib.contextmanager
def time_limit(seconds: float | None) -> Iterator[None]:
    """Raise :class:`CheckTimeout` in the block after ``seconds`` of CPU time (main thread only)."""
    if not seconds or threading.current_thread() is not threading.main_thread():
        yield
        return

    state = {"done": False}

    def handler(signum, frame):
        if not state["done"]:
            raise CheckTimeout

    # CPU time of this process, not wall time: a loaded machine must not turn a proof into UNKNOWN
    previous = signal.signal(signal.SIGPROF, handler)
    # keep firing every 50 ms: a signal that lands in a finaliser is swallowed, the next one is not
    signal.setitimer(signal.ITIMER_PROF, seconds, 0.05)
    try:
        yield
    finally:
        state["done"] = True  # first, so that a late signal cannot interrupt the clean-up
        signal.setitimer(signal.ITIMER_PROF, 0)
        signal.signal(signal.SIGPROF, previous)


def expected_verdict(item: Item) -> Verdict:
    """Return the verdict an item must get: REFUTED for an as-printed statement."""
    if isinstance(item, (Definition, Figure)):
        return Verdict.DEFINED
    if item.expect is not None:
        return Verdict(item.expect)
    return Verdict.REFUTED if item.as_printed else Verdict.PROVED


# -- preparing a claim ---------------------------------------------------------


@dataclass
class _Prepared:
    lhs: Basic
    rhs: Basic
    op: str
    hyps: list[tuple[Basic, str, Basic]]
    opaque: dict[Basic, Basic]
    symbols: list[Symbol]
    constant_sides: bool = False


_FORMS: dict[tuple[int, str], tuple] = {}


def _symbolic_forms(library: Library, claim: Claim):
    """Return lhs, rhs and hypotheses with definitions expanded but matrices kept whole (memoised per check)."""
    key = (id(library), claim.key())
    if key not in _FORMS:
        _FORMS.clear()
        _FORMS[key] = _symbolic_forms_uncached(library, claim)
    return _FORMS[key]


def _symbolic_forms_uncached(library: Library, claim: Claim):
    keep = frozenset(claim.keep)
    where = {target: library.symbolic(value, keep) for target, value in claim.where}

    def sym(e: Basic) -> Basic:
        out = library.symbolic(e, keep)
        return out.xreplace(where) if where else out

    hyps = [(sym(h.lhs), h.op, sym(h.rhs)) for h in claim.hypotheses + library.inherited_hypotheses(claim)]
    ranges = () if walks(claim) else claim.ranges
    lhs, rhs = sym(gridded(claim.statement.lhs, ranges)), sym(gridded(claim.statement.rhs, ranges))
    used = set().union(*(e.free_symbols for e in [lhs, rhs] + [x for h in hyps for x in (h[0], h[2])]))
    entries: dict[Basic, Basic] = {}
    for target, value in where.items():  # entries written out elsewhere follow their vector
        if isinstance(target, MatrixSymbol) and used & set(free_components(target)):
            entries.update(dict(zip(free_components(target), library.explicit(value, keep), strict=True)))
    if entries:
        lhs, rhs = lhs.xreplace(entries), rhs.xreplace(entries)
        hyps = [(a.xreplace(entries), op, b.xreplace(entries)) for a, op, b in hyps]
    return lhs, rhs, hyps


#: A claim over more index values than this is walked (see :mod:`litproof.indices`), not written out as one column.
WALK_ABOVE = 64


def walks(claim: Claim) -> bool:
    """Return True when a claim's index ranges are checked by walking them one index at a time.

    A claim whose hypotheses speak of its indices is always walked: only the
    walker honours a hypothesis at each index value.
    """
    if claim.permutations:
        return True
    if not claim.ranges:
        return False
    indices = {v for v, _, _ in claim.ranges}
    on_indices = any((h.lhs.free_symbols | h.rhs.free_symbols) & indices for h in claim.hypotheses)
    return on_indices or grid_size(claim.ranges) > WALK_ABOVE or claim.statement.op not in {"=", "!="}


def gridded(e: Basic, ranges) -> Basic:
    """Return ``e`` for every value of the index ranges, as one column (or ``e`` itself)."""
    if not ranges:
        return e
    combos = itertools.product(*(range(lo, hi + 1) for _, lo, hi in ranges))
    values = [e.xreplace({v: Integer(n) for (v, _, _), n in zip(ranges, combo, strict=True)}) for combo in combos]
    return ImmutableMatrix(len(values), 1, values)


def _walked_sums(e: Basic) -> bool:
    """Return True when ``e`` has an index sum: SymPy's ``doit`` on those is slow; :mod:`litproof.indices` writes them out."""
    return isinstance(e, Basic) and e.has(Sum, PermutationSum, IndexMatrix)


def _matrix_simplify(e: Basic) -> Basic:
    """Distribute products and let SymPy's matrix algebra cancel (``Q^{-1} Q = I``, scalars).

    Two facts about the cross-product matrix are applied too: ``[a]_x a = 0``
    and ``a^T [a]_x = 0`` (a vector is orthogonal to its cross product with anything).
    Index sums are left alone: they are written out by :mod:`litproof.indices`.
    """
    if isinstance(e, NDimArray) or _walked_sums(e):
        return e
    out = e.doit()
    if out.has(Skew):
        out = _skew_rules(out).doit()
    out = out.expand().doit()
    return _skew_rules(out).doit() if out.has(Skew) else out


_SIMPLE: dict[Basic, Basic] = {}


def _simplified(e: Basic) -> Basic:
    """:func:`_matrix_simplify`, remembered for the expressions of the claim being checked."""
    if e not in _SIMPLE:
        if len(_SIMPLE) > 64:
            _SIMPLE.clear()
        _SIMPLE[e] = _matrix_simplify(e)
    return _SIMPLE[e]


def _skew_rules(e: Basic) -> Basic:
    if not e.args:
        return e
    e = e.func(*[_skew_rules(a) for a in e.args]) if any(a.args for a in e.args) else e
    if isinstance(e, MatMul):
        args = list(e.args)
        for n in range(len(args) - 1):
            left, right = args[n], args[n + 1]
            skew_left = left.args[0] if isinstance(left, Skew) else left.arg.args[0] if isinstance(left, Transpose) and isinstance(left.arg, Skew) else None
            if skew_left is not None and skew_left == right:
                return ZeroMatrix(*e.shape)
            if isinstance(left, Transpose) and isinstance(right, Skew) and left.arg == right.args[0]:
                return ZeroMatrix(*e.shape)
    return e


def _is_matrix(e: Basic) -> bool:
    """Return True for a matrix (an ``Indexed`` entry has a ``shape`` that raises, so test types)."""
    return isinstance(e, (MatrixExpr, ImmutableMatrix))


def _zero_by_matrix_algebra(lhs: Basic, rhs: Basic) -> bool:
    """Return True when ``lhs - rhs`` simplifies to zero without writing out entries."""
    if any(_walked_sums(e) for e in (lhs, rhs)):
        return False
    if _is_matrix(lhs) != _is_matrix(rhs):
        return False
    if _simplified(lhs) == _simplified(rhs):
        return True
    if _is_matrix(lhs):
        if tuple(lhs.shape) != tuple(rhs.shape):
            return False
        d = _matrix_simplify(MatAdd(lhs, MatMul(Integer(-1), rhs)))
        return bool(getattr(d, "is_ZeroMatrix", False)) or (isinstance(d, ImmutableMatrix) and all(x == 0 for x in d))
    return _matrix_simplify(lhs - rhs) == 0


def _divisors(exprs) -> list[Basic]:
    """Return what must be nonzero for ``exprs`` to make sense: denominators, determinants of inverses."""
    out: list[Basic] = []
    for e in exprs:
        for node in preorder_traversal(e):
            if isinstance(node, Pow) and node.exp.is_negative:
                out.append(node.base)
            elif isinstance(node, Inverse) or (isinstance(node, MatPow) and node.exp.is_negative):
                out.append(Determinant(node.args[0]))
            elif isinstance(node, (tan, sec)):  # sin/cos and 1/cos: undefined where cos vanishes
                out.append(cos(node.args[0]))
            elif isinstance(node, (cot, csc)):
                out.append(sin(node.args[0]))
            elif isinstance(node, log):
                out.append(node.args[0])
    return list(dict.fromkeys(out))


def _opaque_inverses(exprs, hyps) -> dict[Basic, Basic]:
    """Map ``Inverse(Q)`` to a free matrix wherever the free matrix ``Q`` occurs only inverted.

    An identity that holds for every matrix ``W`` holds for ``W = Q^{-1}``, so the
    entries of ``Q^{-1}`` may be fresh symbols instead of ``adj(Q)/det(Q)``. The
    hypothesis ``det Q != 0`` becomes ``det W != 0``.
    """
    if any(e.has(JacobianRank) for e in exprs):
        return {}  # a Jacobian is taken with respect to named entries: keep them
    inverses = {n for e in exprs for n in preorder_traversal(e) if isinstance(n, Inverse) and isinstance(n.arg, MatrixSymbol)}
    out: dict[Basic, Basic] = {}
    for inv in inverses:
        q = inv.arg
        hidden = [e.xreplace({inv: ZeroMatrix(*q.shape)}) for e in exprs]
        det_hyps = [h for h in hyps if h[1] == "!=" and h[0] == Determinant(q) and h[2] == 0]
        others = [x for h in hyps if h not in det_hyps for x in (h[0], h[2])]
        if any(q in e.atoms(MatrixSymbol) for e in hidden + others):
            continue
        name = f"{q.name}^-1"
        NOTATION.setdefault(name, rf"{NOTATION.get(q.name, q.name)}^{{-1}}")
        out[inv] = MatrixSymbol(name, *q.shape)
        out[Determinant(q)] = Determinant(out[inv])
    return out


def _prepare(library: Library, claim: Claim, opaque_inverses: bool = True) -> _Prepared:
    keep = frozenset(claim.keep)
    slhs, srhs, shyps = _symbolic_forms(library, claim)
    slhs, srhs = _simplified(slhs), _simplified(srhs)
    # entries taken through components(...) come from their own expanded definitions
    targets = {b: _matrix_simplify(library.symbolic(INDEXED[b], keep)) for e in (slhs, srhs) for b in e.atoms(IndexedBase) if b in INDEXED}
    opaque = _opaque_inverses([slhs, srhs, *targets.values()], shyps) if opaque_inverses else {}
    if targets:
        rebased = {b: components(t.xreplace(opaque)) for b, t in targets.items()}
        slhs, srhs = slhs.xreplace(rebased), srhs.xreplace(rebased)
    if opaque:
        slhs, srhs = slhs.xreplace(opaque), srhs.xreplace(opaque)
        shyps = [(a.xreplace(opaque), op, b.xreplace(opaque)) for a, op, b in shyps]
    lhs, rhs = library.explicit(slhs, keep), library.explicit(srhs, keep)
    hyps = [(library.explicit(a, keep), op, library.explicit(b, keep)) for a, op, b in shyps]
    symbols: set[Symbol] = set()
    for e in [lhs, rhs] + [x for h in hyps for x in (h[0], h[2])]:
        symbols |= {s for s in e.free_symbols if isinstance(s, Symbol)}
    return _Prepared(lhs, rhs, claim.statement.op, hyps, opaque, sorted(symbols, key=lambda s: s.name))


def _prepare_for_sampling(library: Library, claim: Claim) -> _Prepared:
    """What the falsifier needs once matrix algebra has decided: the symbols and the hypotheses."""
    keep = frozenset(claim.keep)
    slhs, srhs, shyps = _symbolic_forms(library, claim)
    hyps = [(library.explicit(a, keep), op, library.explicit(b, keep)) for a, op, b in shyps]
    symbols: set[Symbol] = set()
    exprs = [slhs, srhs] + [library.symbolic(INDEXED[b], keep) for e in (slhs, srhs) for b in e.atoms(IndexedBase) if b in INDEXED]
    for e in exprs:
        symbols |= {x for x in e.free_symbols if isinstance(x, Symbol) and not str(x).endswith("__c")}
        for leaf in e.atoms(MatrixSymbol):
            symbols |= set(free_components(leaf))
    constant = not symbols
    for a, _, b in hyps:
        symbols |= {x for x in (a.free_symbols | b.free_symbols) if isinstance(x, Symbol)}
    zero = Integer(0)
    return _Prepared(zero, zero, claim.statement.op, hyps, {}, sorted(symbols, key=lambda x: x.name), constant)


def _decide_by_matrix_algebra(library: Library, claim: Claim) -> tuple[bool, str | None]:
    """Try to prove an equality before writing out entries; return (proved, missing hypothesis)."""
    if claim.statement.op != "=":
        return False, None
    slhs, srhs, shyps = _symbolic_forms(library, claim)
    if not _zero_by_matrix_algebra(slhs, srhs):
        return False, None
    keep = frozenset(claim.keep)
    stated = {a for a, op, b in shyps if op == "!=" and b == 0}
    pending = [d for d in _divisors([slhs, srhs]) if d not in stated]  # a divisor stated nonzero as it stands
    if not pending:
        return True, None
    known = _nonzero_factors([(library.explicit(a, keep), op, library.explicit(b, keep)) for a, op, b in shyps])
    for divisor in pending:
        num, _ = fraction(together(library.explicit(divisor, keep)))
        bad = _uncovered_denominator(num, known)
        if bad is not None:
            return False, f"{bad} is not known to be nonzero; state a hypothesis"
    return True, None


def _uncovered_divisor(library: Library, claim: Claim) -> str | None:
    """Name the first denominator or inverted matrix that no hypothesis or assumption shows nonzero.

    The divisors are collected from the claim and from every definition it
    expands *as written*, before any substitution lets SymPy cancel a factor:
    ``w := l/(k (s - t))`` needs ``k (s - t) != 0`` wherever ``w`` is used,
    even in a claim such as ``k (s - t) w = l`` whose two sides cancel it.
    """
    keep = frozenset(claim.keep)
    sources = [(e, claim.id) for e in (claim.statement.lhs, claim.statement.rhs)] + [(v, claim.id) for _, v in claim.where]
    sources += [(d.expr, d.id) for d in library.expanded_definitions(claim, keep)]
    divisors = list(dict.fromkeys((d, origin) for e, origin in sources for d in _divisors([e])))
    if not divisors:
        return None
    _, _, shyps = _symbolic_forms(library, claim)
    stated = {a for a, op, b in shyps if op == "!=" and b == 0}
    where = {target: library.symbolic(value, keep) for target, value in claim.where}
    # a Jacobian rank is a statement at one point: what it divides by must be nonzero there
    at = {x: v for j in claim.statement.lhs.atoms(JacobianRank) | claim.statement.rhs.atoms(JacobianRank) for x, v in zip(j.args[1], j.args[2], strict=True)}
    known: list[Basic] | None = None
    for divisor, origin in divisors:
        symbolic = library.symbolic(divisor, keep)
        symbolic = symbolic.xreplace(where) if where else symbolic
        if divisor.is_number or divisor in stated or symbolic in stated:
            continue
        if at:  # put the point's numbers in first: writing out numbers is cheap, polynomials are not
            value = library.explicit(symbolic.xreplace(_numeric_leaves(symbolic, at)), keep).xreplace(at)
            if value.is_number:
                if value == 0:
                    return f"the divisor {divisor} (written in {origin}) is zero at the point where the rank is taken"
                continue
        if known is None:
            known = _nonzero_factors([(library.explicit(a, keep), op, library.explicit(b, keep)) for a, op, b in shyps])
        num, _ = fraction(together(library.explicit(symbolic, keep)))
        bad = _uncovered_denominator(expand(num), known) if num != 0 else num
        if bad is not None:
            return f"the divisor {divisor} (written in {origin}) is not known to be nonzero: no hypothesis or assumption rules out {bad} = 0; state it"
    return None


def _numeric_leaves(e: Basic, at: dict[Basic, Basic]) -> dict[Basic, Basic]:
    """Map each leaf of ``e`` whose entries all have values in ``at`` to the matrix (or number) of those values."""
    out: dict[Basic, Basic] = {}
    for leaf in e.atoms(Symbol, MatrixSymbol):
        if isinstance(leaf, MatrixSymbol):
            entries = list(free_components(leaf))
            if all(x in at for x in entries):
                out[leaf] = ImmutableMatrix(*leaf.shape, [at[x] for x in entries])
        elif leaf in at:
            out[leaf] = at[leaf]
    return out


def _entries(e: Basic) -> list[Basic]:
    if isinstance(e, ImmutableMatrix):
        return list(e)
    if isinstance(e, (Tuple, Dims)):
        return list(e.args)
    return [e]


def _shape(e: Basic) -> tuple:
    if isinstance(e, ImmutableMatrix):
        return tuple(e.shape)
    if isinstance(e, (Tuple, Dims)):
        return (len(e.args),)
    return ()


# -- exact decision ------------------------------------------------------------


def _nonzero_factors(hyps) -> list[Basic]:
    out = []
    for lhs, op, rhs in hyps:
        if op in {"!=", "<", ">"} and not isinstance(lhs, ImmutableMatrix):
            num, _ = fraction(together(lhs - rhs))
            out.extend(f for f, _ in factor_list(num)[1])
    return out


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
        return None
    for f, _ in factor_list(den)[1]:
        if not _covered(f, known):
            return f
    return None


def _decide_equal(p: _Prepared) -> tuple[bool | None, str | None]:
    """Return (True, None), (False, residual) or (None, reason)."""
    if _shape(p.lhs) != _shape(p.rhs):
        return False, f"shapes differ: {_shape(p.lhs)} vs {_shape(p.rhs)}"
    known = _nonzero_factors(p.hyps)
    undecided = None
    cols = _shape(p.lhs)[1] if len(_shape(p.lhs)) == 2 else 1
    for n, (a, b) in enumerate(zip(_entries(p.lhs), _entries(p.rhs), strict=True)):
        where = f"entry ({n // cols + 1}, {n % cols + 1}): " if _shape(p.lhs) and _shape(p.lhs) != (1, 1) else ""
        e = a - b
        num, den = (expand(e), Integer(1)) if not _divides(e) else fraction(together(e))
        num = expand(num)
        if num == 0:
            bad = _uncovered_denominator(den, known)
            if bad is not None:
                undecided = f"denominator factor {bad} is not known to be nonzero; state a hypothesis"
            continue
        if num.is_polynomial(*p.symbols) and not num.atoms(Dummy):
            shown = str(factor(num) / den) if len(str(num)) < 4000 else str(num)
            return False, where + "lhs - rhs = " + (shown if len(shown) < 600 else shown[:600] + " ...")
        if simplify(e) == 0:
            continue
        undecided = f"could not decide whether {e} is zero"
    return (None, undecided) if undecided else (True, None)


def _slack(d: Basic, hyps) -> Basic:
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
                sigma = Symbol(f"slack_{x.name}", nonnegative=True) if op in {"<=", ">="} else Symbol(f"slack_{x.name}", positive=True)
                value = (sigma - rest) / coeff
                d = d.xreplace({x: value})
                pending = [(a.xreplace({x: value}), o, b.xreplace({x: value})) for a, o, b in pending]
                break
    return d


def _decide_inequality(p: _Prepared) -> tuple[bool | None, str | None]:
    strict = p.op in {"<", ">"}
    d = (p.rhs - p.lhs) if p.op in {"<=", "<"} else (p.lhs - p.rhs)
    d = _slack(d, p.hyps)
    for form in (d, expand(d), factor(d), cancel(d)):
        if (form.is_positive if strict else form.is_nonnegative) is True:
            return True, None
        if (form.is_nonpositive if strict else form.is_negative) is True:
            return False, str(form)
    return None, f"could not decide the sign of {d}"


def _decide_nonzero(p: _Prepared) -> tuple[bool | None, str | None]:
    known = _nonzero_factors(p.hyps)
    for a, b in zip(_entries(p.lhs), _entries(p.rhs), strict=True):
        num, _ = fraction(together(a - b))
        num = expand(num)
        if num == 0:
            return False, "0"
        if all(_covered(f, known) for f, _ in factor_list(num)[1]):
            return True, None
    return None, "no factorisation shows the difference is nonzero"


def _decide(p: _Prepared) -> tuple[bool | None, str | None]:
    if p.op == "=":
        return _decide_equal(p)
    if p.op == "!=":
        return _decide_nonzero(p)
    return _decide_inequality(p)


# -- sampling ------------------------------------------------------------------


def _random_rational(rng: random.Random, s: Symbol, small: bool = False) -> Rational:
    if small:  # small integers first, so that counterexamples are easy to read
        return Rational(rng.randint(1, 3)) if (s.is_positive or s.is_nonnegative) else Rational(rng.randint(-2, 3))
    q = rng.randint(1, 7)
    if s.is_positive or s.is_nonnegative:
        return Rational(rng.randint(1, 40), q)
    return Rational(rng.randint(-40, 40), q)


def _is_finite(v: Basic) -> bool:
    return not any(x in {zoo, nan, oo, -oo} for x in _entries(v)) and not v.has(zoo, nan)


def _holds(lhs: Basic, op: str, rhs: Basic) -> bool:
    if not (_is_finite(lhs) and _is_finite(rhs)):
        return False
    if op == "=":
        return all(a == b for a, b in zip(_entries(lhs), _entries(rhs), strict=True))
    if op == "!=":
        return any(a != b for a, b in zip(_entries(lhs), _entries(rhs), strict=True))
    d = lhs - rhs
    return bool({"<=": d <= 0, "<": d < 0, ">=": d >= 0, ">": d > 0}[op])


def _at(e: Basic, point: dict[Symbol, Rational]) -> Basic:
    out = e.xreplace(point)
    if isinstance(out, ImmutableMatrix):
        return out.applyfunc(lambda x: cancel(x) if not x.is_number else x)
    return out if out.is_number else cancel(out)


def _divides(e: Basic) -> bool:
    """Return True when ``e`` divides by something (so it may be undefined somewhere)."""
    return any((isinstance(n, Pow) and n.exp.is_negative) or isinstance(n, Inverse) for n in preorder_traversal(e))


def _linear_bounds(p: _Prepared) -> list[tuple[Basic, str]]:
    """Return the inequality hypotheses that are linear in the symbols, as ``(lhs - rhs, op)``."""
    out = []
    for a, op, b in p.hyps:
        if op in {"<=", "<", ">=", ">"} and not isinstance(a, ImmutableMatrix):
            d = expand(a - b)
            poly = d.as_poly(*p.symbols) if p.symbols and d.free_symbols else None
            if poly is not None and poly.total_degree() == 1:
                out.append((d, op))
    return out


def _bounded_rational(rng: random.Random, s: Symbol, lo: Rational | None, hi: Rational | None, small: bool) -> Rational:
    """A random rational in ``(lo, hi)`` (either end may be open), within the symbol's sign."""
    if s.is_positive or s.is_nonnegative:
        lo = max(lo, Integer(0)) if lo is not None else Integer(0)
    if lo is None and hi is None:
        return _random_rational(rng, s, small)
    q = rng.randint(1, 7)
    if lo is not None and hi is not None:
        return lo + (hi - lo) * Rational(rng.randint(1, 8 * q - 1), 8 * q) if hi > lo else lo
    step = Rational(rng.randint(1, 3 if small else 40), 1 if small else q)
    return lo + step if lo is not None else hi - step


def _sample(p: _Prepared, rng: random.Random, linear: list[tuple[Basic, str]], small: bool) -> dict[Symbol, Rational]:
    """A random rational point; each symbol is drawn inside the bounds the linear hypotheses put on it,
    given the symbols drawn before it, so that a satisfiable ``N >= 1000`` or ``x + y > 50`` is met."""
    point: dict[Symbol, Rational] = {}
    for s in p.symbols:
        lo = hi = None
        for d, op in linear:
            rest = d.xreplace(point)
            if rest.free_symbols != {s}:
                continue
            c1 = rest.coeff(s)
            c0 = expand(rest - c1 * s)
            if not (c1.is_number and c0.is_number) or c1 == 0:
                continue
            bound = -c0 / c1  # c1 s + c0 op 0
            upper = (op in {"<=", "<"}) == (c1 > 0)
            if upper:
                hi = bound if hi is None else min(hi, bound)
            else:
                lo = bound if lo is None else max(lo, bound)
        point[s] = _bounded_rational(rng, s, lo, hi, small) if (lo is not None or hi is not None) else _random_rational(rng, s, small)
    return point


def _points(p: _Prepared, rng: random.Random, wanted: int, attempts: int) -> Iterator[dict[Symbol, Rational]]:
    found = 0
    polynomial = not (_divides(p.lhs) or _divides(p.rhs))  # defined everywhere: no need to evaluate
    linear = _linear_bounds(p)
    for n in range(attempts):
        small = n < attempts // 4
        point = _sample(p, rng, linear, small) if linear and n % 2 == 0 else {s: _random_rational(rng, s, small=small) for s in p.symbols}
        if not polynomial or _has_poles(p.lhs) or _has_poles(p.rhs):
            lhs, rhs = _at(p.lhs, point), _at(p.rhs, point)
            if not (_is_finite(lhs) and _is_finite(rhs)):
                continue  # where a side is undefined the claim says nothing
        if all(_holds(_at(a, point), op, _at(b, point)) for a, op, b in p.hyps):
            found += 1
            yield point
            if found >= wanted:
                return


def _has_poles(e: Basic) -> bool:
    """Return True when ``e`` has a function that is undefined somewhere (tan, log, ...)."""
    return isinstance(e, Basic) and bool(e.atoms(tan, cot, sec, csc, log))


def _zero_point(p: _Prepared, rng: random.Random) -> dict[Symbol, Rational] | None:
    """For a ``!=`` claim: look for a point where the two sides coincide."""
    e = p.lhs - p.rhs
    num, _ = fraction(together(e))
    num = expand(num)
    if num == 0:  # the sides coincide everywhere: any admissible point will do
        return next(_points(p, rng, wanted=1, attempts=400), None)
    for x in p.symbols:
        if num.has(x) and expand(num).as_poly(x) is not None and num.as_poly(x).degree() == 1:
            c1, c0 = num.as_poly(x).all_coeffs()
            for _ in range(200):
                point = {s: _random_rational(rng, s) for s in p.symbols if s != x}
                denom = c1.xreplace(point)
                if denom == 0:
                    continue
                point[x] = -c0.xreplace(point) / denom
                if all(_holds(_at(a, point), op, _at(b, point)) for a, op, b in p.hyps) and _is_finite(_at(e, point)):
                    return point
    return None


def _refute(p: _Prepared, rng: random.Random) -> dict[Symbol, Rational] | None:
    if p.op == "!=":
        return _zero_point(p, rng)
    for point in _points(p, rng, wanted=400, attempts=800):
        if not _holds(_at(p.lhs, point), p.op, _at(p.rhs, point)):
            return point
    return None


def _one_point(p: _Prepared) -> bool:
    """Return True when nothing varies: the sides are constants, so one evaluation decides."""
    return not p.symbols or p.constant_sides or (not (p.lhs.free_symbols | p.rhs.free_symbols) and p.lhs != 0)


def _falsify(library: Library, claim: Claim, p: _Prepared, rng: random.Random, samples: int) -> tuple[int, str | None]:
    """Evaluate ``claim`` numerically at fresh points; return (points, disagreement)."""
    if _one_point(p):
        # nothing to vary: one evaluation decides, but only if some point satisfies the hypotheses
        points: list[dict] = [{}] if not p.hyps else [{} for _ in _points(p, rng, wanted=1, attempts=200)]
    else:
        points = list(_points(p, rng, wanted=samples, attempts=samples * 60))
    for point in points:
        sides = _sides_at(library, claim, point, random.Random(rng.random()))
        if not _numeric_holds(claim.statement.op, sides):
            return len(points), f"numeric evaluation finds {p.op} false at {_show(point)}: lhs = {sides(False)[0]!r}, rhs = {sides(False)[1]!r}"
    return len(points), None


def _sides_at(library: Library, claim: Claim, point: dict[Symbol, Any], rng: random.Random) -> Callable[[bool], tuple[Any, Any]]:
    """Return ``evaluate(precise)``: both sides of the claim at ``point``, in float64 or at PRECISE_DIGITS digits."""
    memo: dict[bool, tuple[Any, Any]] = {}
    drawn: dict[Symbol, Any] = {}  # values the evaluator draws on demand: the same in both precisions

    def evaluate(precise: bool) -> tuple[Any, Any]:
        if precise not in memo:
            values = {**drawn, **point} if precise else {s: float(v) for s, v in point.items()}
            ev = NumericEvaluator(library, values, dict(claim.where), rng=random.Random(rng.random()), free=frozenset(claim.keep), precise=precise)
            memo[precise] = (ev.value(gridded(claim.statement.lhs, claim.ranges)), ev.value(gridded(claim.statement.rhs, claim.ranges)))
            if not precise:
                drawn.update({k: v for k, v in ev.point.items() if k not in point})
        return memo[precise]

    return evaluate


def _numeric_holds(op: str, evaluate: Callable[[bool], tuple[Any, Any]]) -> bool:
    """Decide ``lhs op rhs`` numerically: in float64, and at PRECISE_DIGITS digits where float64 cannot tell."""
    verdict = _judge(op, *evaluate(False))
    if verdict is not True:  # undecided, or a disagreement that cancellation in float64 could fake
        try:
            verdict = _judge(op, *evaluate(True), precise=True)
        except (TypeError, ValueError, ZeroDivisionError, AttributeError):
            if verdict is None:
                raise
    return bool(verdict)


def _judge(op: str, lhs: Any, rhs: Any, precise: bool = False) -> bool | None:
    """True, False, or None when float64 rounding could explain what it sees (see :func:`judge_each`)."""
    if isinstance(lhs, list):
        verdicts = [_judge(op, a, b, precise) for a, b in zip(lhs, rhs, strict=True)]
        if op == "!=":
            return True if True in verdicts else None if None in verdicts else False
        return False if False in verdicts else None if None in verdicts else True
    if isinstance(lhs, tuple) or isinstance(rhs, tuple):  # shapes and dimensions: whole numbers
        same = isinstance(lhs, tuple) and isinstance(rhs, tuple) and lhs == rhs
        return same if op == "=" else not same
    if np.shape(lhs) != np.shape(rhs) and np.ndim(lhs) and np.ndim(rhs):
        return op == "!="
    each = judge_each(op, lhs, rhs, precise)
    if op == "!=":  # two matrices differ when one entry does
        return True if np.any(each == 1) else None if np.any(each == -1) else False
    return False if np.any(each == 0) else None if np.any(each == -1) else True


def _numeric_confirms(library: Library, claim: Claim, p: _Prepared, point: dict[Symbol, Rational]) -> bool:
    """Return True when the numeric evaluator also sees the statement fail at ``point``."""
    try:
        return not _numeric_holds(p.op, _sides_at(library, claim, point, random.Random(0)))
    except (TypeError, ValueError, ZeroDivisionError, np.linalg.LinAlgError, mpmath.libmp.NoConvergence):
        return True  # the evaluator cannot judge; the exact values stand on their own


def _latex_counterexample(result: Result, point: dict[Symbol, Rational], lhs: Basic, rhs: Basic) -> None:
    """Record the counterexample and both sides there as LaTeX, printed by the one printer."""
    from .printing import paper_latex

    result.counterexample_latex = {paper_latex(s): paper_latex(v) for s, v in sorted(point.items(), key=lambda kv: kv[0].name)}
    result.lhs_latex, result.rhs_latex = paper_latex(lhs), paper_latex(rhs)


def _show(point: dict[Symbol, Rational]) -> dict[str, str]:
    return {s.name: str(v) for s, v in sorted(point.items(), key=lambda kv: kv[0].name)}


# -- claims over index ranges, walked -----------------------------------------


def _index_domain(claim: Claim) -> Domain:
    return Domain(tuple(claim.ranges), tuple(claim.permutations))


def _walk_claim(library: Library, claim: Claim, rng: random.Random):
    """Decide a claim for every index value; return (decided, detail, counterexample, lhs, rhs, symbols).

    ``=`` is decided entry by entry on ``lhs - rhs``, skipping the index
    prefixes where every term vanishes; other relations are checked at every
    assignment. The first failing assignment is the counterexample.
    """
    keep = frozenset(claim.keep)
    slhs, srhs, shyps = _symbolic_forms(library, claim)
    lhs, rhs = library.explicit(slhs, keep), library.explicit(srhs, keep)
    domain = _index_domain(claim)
    indices = set(domain.variables)
    hyps = [(library.explicit(a, keep), op, library.explicit(b, keep)) for a, op, b in shyps]
    if any(not (a.free_symbols | b.free_symbols) <= indices for a, _, b in hyps):
        return None, "a claim over index ranges may only assume conditions on its indices", None, None, None, []
    symbols = sorted({x for e in (lhs, rhs) for x in e.free_symbols if isinstance(x, Symbol) and x not in indices}, key=lambda x: x.name)
    if _shape(lhs) != _shape(rhs):
        return False, f"shapes differ: {_shape(lhs)} vs {_shape(rhs)}", None, None, None, symbols

    def at(e: Basic, assignment: dict) -> Basic:
        return library._resolve_indexed(e.xreplace(assignment), keep)

    def admissible(assignment: dict) -> bool:
        return all(_holds(at(a, assignment), op, at(b, assignment)) for a, op, b in hyps)

    if hyps and not any(admissible(a) for a, _ in walk(split_terms(Integer(1), domain.variables), domain)):
        return None, "the hypotheses exclude every index value; a claim about nothing proves nothing", None, None, None, symbols

    def failure(assignment: dict):
        point = dict(assignment)
        l, r = at(lhs, point), at(rhs, point)
        if symbols:  # a nonzero polynomial: find a rational point where it shows
            for n in range(200):
                values = {x: _random_rational(rng, x, small=n < 50) for x in symbols}
                if not _holds(_at(l, values), claim.statement.op, _at(r, values)):
                    point.update(values)
                    l, r = _at(l, values), _at(r, values)
                    break
        return False, None, point, l, r, symbols

    if claim.statement.op == "=":
        for a, b in zip(_entries(lhs), _entries(rhs), strict=True):
            terms = split_terms(a - b, domain.variables)
            for assignment, alive in walk(terms, domain):
                residual = library._resolve_indexed(leaf_value(alive, assignment), keep)
                if expand(residual) != 0 and admissible(assignment):
                    if symbols or not residual.is_number:
                        num, _ = fraction(together(residual))
                        if expand(num) == 0:
                            continue
                    decided, _, point, l, r, _ = failure(assignment)
                    return decided, "lhs - rhs = " + str(residual)[:600], point, l, r, symbols
        return True, None, None, None, None, symbols
    if symbols:
        return None, f"{claim.statement.op} over index ranges is decided only for numbers", None, None, None, symbols
    for assignment, _ in walk(split_terms(Integer(1), domain.variables), domain):
        if admissible(assignment) and not _holds(at(lhs, assignment), claim.statement.op, at(rhs, assignment)):
            decided, _, point, l, r, _ = failure(assignment)
            return decided, f"fails at {_show(assignment)}", point, l, r, symbols
    return True, None, None, None, None, symbols


def _rational_of(v: float) -> Rational:
    """The exact rational a float stands for (sampled values are small rationals, so nothing is lost)."""
    return Rational(v).limit_denominator(10**12)


def _falsify_walked(library: Library, claim: Claim, symbols: list[Symbol], rng: random.Random, samples: int) -> tuple[int, str | None]:
    """Evaluate both sides at every index value at once, with NumPy, at fresh points."""
    domain = _index_domain(claim)
    count = samples if symbols else 1
    for _ in range(count):
        point = {x: float(_random_rational(rng, x)) for x in symbols}
        ev = NumericEvaluator(library, dict(point), dict(claim.where), rng=random.Random(rng.random()), free=frozenset(claim.keep))
        exact = NumericEvaluator(library, {x: _rational_of(v) for x, v in point.items()}, dict(claim.where), free=frozenset(claim.keep), precise=True)

        def over(e: Basic, ev: NumericEvaluator = ev) -> np.ndarray:
            return np.asarray(ev.over(e, domain.ranges, domain.permutations), dtype=ev.dtype)

        admissible: Any = True  # the index values where every hypothesis holds
        for h in claim.hypotheses:
            admissible = admissible & _agree_each(h.op, over(h.lhs), over(h.rhs), lambda h=h, x=exact: (over(h.lhs, x), over(h.rhs, x)))
        if not np.any(admissible):
            return count, "the hypotheses exclude every index value"
        sides = [claim.statement.lhs, claim.statement.rhs]
        pairs = zip(*(list(x) if isinstance(x, ImmutableMatrix) else [x] for x in sides), strict=True)
        for a, b in pairs:  # entry by entry: each is an array over the index values, broadcast lazily
            lhs, rhs = over(a), over(b)
            fails = ~_agree_each(claim.statement.op, lhs, rhs, lambda a=a, b=b, x=exact: (over(a, x), over(b, x))) & admissible
            if np.any(fails):
                return count, f"numeric evaluation finds {claim.statement.op} false at some index values, at {point}"
    return count, None


def _agree_each(op: str, lhs: Any, rhs: Any, precise: Callable[[], tuple[Any, Any]] | None = None) -> Any:
    """Return, value by value, whether ``lhs op rhs`` holds numerically; undecided values go to ``precise()``."""
    each = judge_each(op, lhs, rhs)
    if np.any(each == -1) and precise is not None:
        each = np.where(each == -1, judge_each(op, *precise(), precise=True), each)
    return each == 1


def _numeric_confirms_walked(library: Library, claim: Claim, point: dict) -> bool:
    """Return True when the numeric evaluator also sees the statement fail at ``point`` (indices included)."""

    def evaluate(precise: bool) -> tuple[Any, Any]:
        values = dict(point) if precise else {s: float(v) for s, v in point.items()}
        ev = NumericEvaluator(library, values, dict(claim.where), rng=random.Random(0), free=frozenset(claim.keep), precise=precise)
        return ev.value(claim.statement.lhs), ev.value(claim.statement.rhs)

    return not _numeric_holds(claim.statement.op, evaluate)


def _check_walked(library: Library, claim: Claim, timeout: float | None, samples: int, rng: random.Random, result: Result, start: float) -> Result:
    try:
        with time_limit(timeout):
            decided, detail, point, lhs, rhs, symbols = _walk_claim(library, claim, rng)
    except CheckTimeout:
        result.message = f"timed out after {timeout} s"
    except Exception as exc:
        result.verdict, result.message = Verdict.ERROR, f"the statement could not be expanded: {type(exc).__name__}: {exc}"
    else:
        result.method = "walked"
        result.walked = grid_size(claim.ranges) * math.factorial(len(claim.permutations)) if claim.ranges else math.factorial(len(claim.permutations))
        if decided is True:
            try:
                result.points, disagreement = _falsify_walked(library, claim, symbols, rng, samples)
            except Exception as exc:
                disagreement = f"the numeric evaluator failed: {type(exc).__name__}: {exc}"
            result.verdict = Verdict.ERROR if disagreement else Verdict.PROVED
            result.message = f"engines disagree: exact says PROVED, {disagreement}" if disagreement else None
        elif point is not None:
            if _numeric_confirms_walked(library, claim, point):
                result.verdict, result.residual = Verdict.REFUTED, detail
                result.counterexample, result.lhs_value, result.rhs_value = _show(point), str(lhs), str(rhs)
                _latex_counterexample(result, point, lhs, rhs)
            else:
                result.verdict = Verdict.ERROR
                result.message = f"engines disagree: exact finds a counterexample at {_show(point)}, the numeric evaluator finds the sides equal there"
        else:
            result.message = detail
            if detail and "exclude every" in detail:
                result.verdict = Verdict.ERROR
    result.seconds = time.perf_counter() - start
    return result


def check_claim(library: Library, claim: Claim, *, timeout: float | None = 20.0, samples: int = 24, seed: int | None = None) -> Result:
    """Check one claim; see the module docstring for the stages.

    Before any stage: an empty index range is an ERROR, and every denominator
    and inverted matrix of the claim and of each definition it expands, taken
    from the trees as written (before SymPy cancels anything), must be nonzero
    by a hypothesis or by assumptions, or the verdict is UNKNOWN.

    A derivation step (``claim.cites`` is not None) is checked from what it
    cites: defined symbols no citation reaches stay opaque. If the step then
    fails but holds with every definition expanded, it is UNKNOWN, naming the
    definitions it needs; citations that reach nothing the step uses are
    reported as warnings.

    Examples
    ========
    >>> from sympy import symbols
    >>> from litproof.items import Chapter, Library, eq
    >>> x, y = symbols("x y", real=True)
    >>> ch = Chapter("demo")
    >>> good = ch.claim("sq", eq((x + y) ** 2, x**2 + 2 * x * y + y**2), name="sq_expand")
    >>> bad = ch.claim("bad", eq((x + y) ** 2, x**2 + y**2), name="sq_wrong")
    >>> lib = Library([ch])
    >>> check_claim(lib, good).verdict.value, check_claim(lib, bad).verdict.value
    ('PROVED', 'REFUTED')
    """
    if samples < MIN_SAMPLES:
        raise ValueError(f"samples={samples}: the numeric evaluator must confirm every PROVED claim at {MIN_SAMPLES} points at least")
    start = time.perf_counter()
    empty = [f"{v} = {lo} .. {hi}" for v, lo, hi in claim.ranges if int(lo) > int(hi)]
    if empty:
        return Result(id=claim.id, verdict=Verdict.ERROR, message=f"the index range {', '.join(empty)} is empty; an empty range proves nothing")
    opaque = library.opaque_for(claim)
    narrow = replace(claim, keep=claim.keep + opaque) if opaque else claim
    result = _check_claim(library, narrow, timeout, samples, seed, start)
    if opaque and result.verdict is not Verdict.PROVED:
        full = _check_claim(library, replace(claim, cites=None), timeout, samples, seed, start)
        if full.verdict is Verdict.PROVED:
            needed = [library.definitions[x].id for x in opaque]
            result = Result(
                id=claim.id,
                verdict=Verdict.UNKNOWN,
                message=f"the step holds only by definitions it does not cite: {', '.join(needed)}; add them to by=",
            )
        else:
            result = full
    if claim.cites:
        result.warnings = result.warnings + _unneeded_citations(library, narrow)
    result.seconds = time.perf_counter() - start
    return result


def _unneeded_citations(library: Library, claim: Claim) -> list[str]:
    """Return a warning for each citation that reaches no definition the step expands."""
    used = {d.id for d in library.expanded_definitions(claim, frozenset(claim.keep))}
    out = []
    for cited in claim.cites or ():
        if not (library.citation_closure([cited], about=claim) & used):
            out.append(f"{claim.id} cites {cited}, which the check did not need")
    return out


def _check_claim(library: Library, claim: Claim, timeout: float | None, samples: int, seed: int | None, start: float) -> Result:
    """Decide ``claim`` as it stands (its ``keep`` already holds the opaque symbols)."""
    rng = random.Random(seed if seed is not None else claim.id)
    result = Result(id=claim.id, verdict=Verdict.UNKNOWN)
    try:
        with time_limit(timeout):
            uncovered = _uncovered_divisor(library, claim)
    except CheckTimeout:
        uncovered = None
        result.message = f"timed out after {timeout} s while checking the denominators"
        return result
    if uncovered is not None:
        result.message = uncovered
        result.seconds = time.perf_counter() - start
        return result
    if walks(claim):
        return _check_walked(library, claim, timeout, samples, rng, result, start)
    try:
        with time_limit(timeout):
            by_algebra, missing = _decide_by_matrix_algebra(library, claim)
            if by_algebra:
                p, decided, detail = _prepare_for_sampling(library, claim), True, None
            else:
                p = _prepare(library, claim)
                decided, detail = (None, missing) if missing else _decide(p)
    except CheckTimeout:
        result.message = f"timed out after {timeout} s"
        result.seconds = time.perf_counter() - start
        return result
    except Exception as exc:  # a malformed statement is loud, never a pass
        result.verdict, result.message = Verdict.ERROR, f"the statement could not be expanded: {type(exc).__name__}: {exc}"
        result.seconds = time.perf_counter() - start
        return result
    result.method = "matrix algebra" if by_algebra else {"=": "expand and cancel", "!=": "factors nonzero"}.get(claim.statement.op, "sign by assumptions")
    if decided is True:
        try:
            points, disagreement = _falsify(library, claim, p, rng, samples)
        except Exception as exc:
            points, disagreement = 0, f"the numeric evaluator failed: {type(exc).__name__}: {exc}"
        result.points = points
        if disagreement:
            result.verdict, result.message = Verdict.ERROR, f"engines disagree: exact says PROVED, {disagreement}"
        elif points == 0:
            result.verdict, result.message = Verdict.ERROR, "the hypotheses exclude every point sampled; a claim about nothing proves nothing"
        elif points < samples and not _one_point(p):
            result.verdict = Verdict.ERROR
            result.message = f"the numeric evaluator confirmed it at only {points} of {samples} points satisfying the hypotheses"
        else:
            result.verdict = Verdict.PROVED
    else:
        if p.opaque:  # look for a counterexample in the faithful form, entries of Q^{-1} from Q
            try:
                with time_limit(timeout):
                    p = _prepare(library, claim, opaque_inverses=False)
                    decided, detail = _decide(p)
            except CheckTimeout:
                result.message = f"timed out after {timeout} s"
                result.seconds = time.perf_counter() - start
                return result
        result.residual = detail
        point = _refute(p, rng) if decided is not True else None
        agrees = point is not None and _numeric_confirms(library, claim, p, point)
        if point is not None and not agrees:
            result.verdict = Verdict.ERROR
            result.message = f"engines disagree: exact finds a counterexample at {_show(point)}, the numeric evaluator finds the sides equal there"
        elif point is not None:
            result.verdict = Verdict.REFUTED
            result.counterexample = _show(point)
            lhs_at, rhs_at = _at(p.lhs, point), _at(p.rhs, point)
            result.lhs_value, result.rhs_value = str(lhs_at), str(rhs_at)
            _latex_counterexample(result, point, lhs_at, rhs_at)
        elif p.symbols and next(_points(p, rng, wanted=1, attempts=200), None) is None:
            result.verdict = Verdict.ERROR
            result.message = "the hypotheses exclude every point sampled; a claim about nothing proves nothing"
        else:
            result.message = detail if decided is None else f"exact check failed ({detail}) but no counterexample was found"
    result.seconds = time.perf_counter() - start
    return result


#: How many fresh points a cached PROVED is re-confirmed at, each time the cache serves it.
RECONFIRM_POINTS = 3


def _named_symbols(library: Library, claim: Claim) -> dict[str, Symbol]:
    """Return every scalar a claim can be evaluated at, by name, without expanding anything."""
    leaves: set[Basic] = set()
    exprs = [claim.statement.lhs, claim.statement.rhs] + [x for h in claim.hypotheses for x in (h.lhs, h.rhs)]
    exprs += [x for pair in claim.where for x in pair]
    exprs += [d.expr for d in library.expanded_definitions(claim, frozenset(claim.keep))]
    exprs += [x for h in library.inherited_hypotheses(claim) for x in (h.lhs, h.rhs)]
    for e in exprs:
        leaves |= library._leaves(e)
    out: dict[str, Symbol] = {}
    for leaf in leaves:
        if isinstance(leaf, MatrixSymbol):
            out.update({x.name: x for x in free_components(leaf)})
        elif isinstance(leaf, Symbol):
            out[leaf.name] = leaf
    return out


def _point_symbols(names: dict[str, Symbol]) -> list[Symbol]:
    """The symbols a point gives values to: not the integer ones, which index sums and ranges bind."""
    return [x for x in names.values() if not x.is_integer]


def _hypotheses_hold(library: Library, claim: Claim, point: dict[Symbol, float]) -> bool:
    """Return True when every hypothesis, stated and inherited, holds numerically at ``point``."""
    ev = NumericEvaluator(library, dict(point), dict(claim.where), rng=random.Random(0), free=frozenset(claim.keep))
    return all(_judge(h.op, ev.value(h.lhs), ev.value(h.rhs)) is True for h in claim.hypotheses + library.inherited_hypotheses(claim))


def numeric_counterexample(library: Library, claim: Claim, points: int = 3, seed: int = 0) -> str | None:
    """Return where the numeric evaluator alone finds ``claim`` false, or None.

    It costs milliseconds and decides nothing: None is no proof. A mutation
    test uses it to catch a mutant without the symbolic work.
    """
    rng = random.Random(seed)
    names = _point_symbols(_named_symbols(library, claim))
    try:
        if walks(claim):
            symbols = sorted(set(names) - set(_index_domain(claim).variables), key=lambda x: x.name)
            return _falsify_walked(library, claim, symbols, rng, points)[1]
        for _ in range(points * 20):
            point = {x: _random_rational(rng, x) for x in names}
            if not _hypotheses_hold(library, claim, {x: float(v) for x, v in point.items()}):
                continue
            if not _numeric_holds(claim.statement.op, _sides_at(library, claim, point, random.Random(rng.random()))):
                return f"false at {_show(point)}"
            points -= 1
            if points <= 0:
                return None
    except (TypeError, ValueError, ZeroDivisionError, KeyError, np.linalg.LinAlgError):
        return None
    return None


def reconfirm(library: Library, claim: Claim, result: Result, rng: random.Random) -> str | None:
    """Re-confirm a cached verdict with the numeric evaluator; return None, or why it does not stand.

    A PROVED is evaluated at :data:`RECONFIRM_POINTS` fresh points that satisfy
    the hypotheses; a REFUTED at its stored counterexample, which must satisfy
    the hypotheses and make the statement fail.
    """
    names = _named_symbols(library, claim)
    try:
        if result.verdict is Verdict.PROVED:
            if walks(claim):
                return _reconfirm_by_falsifier(library, claim, rng)
            confirmed = 0
            symbols = _point_symbols(names)
            for n in range(RECONFIRM_POINTS * 20):
                if n == 0:  # zero wherever a symbol may be zero: where "!=" and strict claims fail first
                    point = {x: 0.0 if not x.is_positive else 1.0 for x in symbols}
                else:
                    point = {x: float(_random_rational(rng, x, small=n <= RECONFIRM_POINTS)) for x in symbols}
                if not _hypotheses_hold(library, claim, point):
                    continue
                if not _numeric_holds(claim.statement.op, _sides_at(library, claim, point, random.Random(rng.random()))):
                    return f"the numeric evaluator finds the statement false at {point}"
                confirmed += 1
                if confirmed >= RECONFIRM_POINTS:
                    result.reconfirmed = confirmed
                    return None
            return _reconfirm_by_falsifier(library, claim, rng)
        if result.verdict is Verdict.REFUTED:
            if not result.counterexample:
                return "a cached REFUTED carries no counterexample"
            point: dict[Symbol, float] = {}
            for name, value in result.counterexample.items():
                symbol = names.get(name) or next((v for v, *_ in claim.ranges if v.name == name), None) or next((v for v in claim.permutations if v.name == name), None)
                if symbol is None:
                    return f"the cached counterexample names {name!r}, which the claim does not use"
                point[symbol] = float(Rational(value))
            if walks(claim):
                outside = [v.name for v, lo, hi in claim.ranges if not (int(lo) <= point.get(v, lo) <= int(hi))]
                if outside or (claim.permutations and sorted(point.get(v, 0) for v in claim.permutations) != list(range(1, len(claim.permutations) + 1))):
                    return f"the cached counterexample puts {', '.join(outside) or 'the permutation'} outside its range"
                if not _hypotheses_hold(library, claim, point):
                    return "the cached counterexample does not satisfy the hypotheses"
                return None if _numeric_confirms_walked(library, claim, point) else "the cached counterexample does not refute the claim"
            if not _hypotheses_hold(library, claim, point):
                return "the cached counterexample does not satisfy the hypotheses"
            exact = {x: Rational(result.counterexample[x.name]) for x in point}
            refuted = not _numeric_holds(claim.statement.op, _sides_at(library, claim, exact, random.Random(0)))
            return None if refuted else "the cached counterexample does not refute the claim"
    except (TypeError, ValueError, ZeroDivisionError, KeyError, np.linalg.LinAlgError) as exc:
        return f"the numeric evaluator could not re-confirm it: {type(exc).__name__}: {exc}"
    return f"a cached {result.verdict.value} is never served"


def _reconfirm_by_falsifier(library: Library, claim: Claim, rng: random.Random) -> str | None:
    """Re-confirm by the full falsifier, for claims whose points need the exact sampler."""
    if walks(claim):
        symbols = sorted(set(_named_symbols(library, claim).values()) - set(_index_domain(claim).variables), key=lambda x: x.name)
        _, disagreement = _falsify_walked(library, claim, symbols, rng, RECONFIRM_POINTS)
        return disagreement
    p = _prepare_for_sampling(library, claim)
    points, disagreement = _falsify(library, claim, p, rng, RECONFIRM_POINTS)
    if disagreement:
        return disagreement
    return None if points >= 1 else "no point satisfies the hypotheses"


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


def check(library: Library, item: Item, **kwargs: Any) -> Result:
    """Check any item: a claim, every step of a derivation, or a definition."""
    if isinstance(item, Claim):
        return check_claim(library, item, **kwargs)
    if isinstance(item, Derivation):
        return aggregate(item, [check_claim(library, c, **kwargs) for c in item.step_claims()])
    return Result(id=item.id, verdict=Verdict.DEFINED)
