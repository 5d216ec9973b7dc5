"""Finite index sums and index ranges, walked one index at a time.

Explanation
===========
The component formulas of tensor algebra are finite sums, ``sum over i_1 ... i_k
of e_{i_1 ... i_k} a_{1 i_1} ... a_{k i_k}``, and statements "for every value of
the indices". Written out naively, rank 7 means ``7^7 = 823543`` terms.

This module walks the indices depth first instead. Each term of the summand is
split into *selectors* -- factors such as ``LeviCivita(...)`` or
``KroneckerDelta(...)`` that depend on the indices alone -- and the rest. After
each index is given a value, every selector is re-evaluated by SymPy's own
``eval`` (so ``LeviCivita(1, 1, i_3)`` is 0 because SymPy says so, not because
this module knows anything about permutations; once every argument is a number,
:data:`AT_INTEGERS` computes SymPy's own formula in machine integers). A term with a vanishing
selector is dropped, and a branch with no terms left is skipped whole. The
rest of each surviving term is substituted only at the leaves.

Nothing here is specific to any symbol: a selector is any SymPy ``Function``
application (or an integer power of one) whose free symbols are indices.

Main definitions
================
* :func:`enumerate_sum` -- the value of a ``Sum`` with integer limits.
* :func:`walk` -- every assignment of a list of index domains whose terms
  do not all vanish, with the surviving terms.
* :func:`leaf_value` -- the value of the surviving terms at one assignment.

Examples
--------
>>> from sympy import LeviCivita, Sum, symbols
>>> i, j, k = symbols("i j k", integer=True)
>>> enumerate_sum(Sum(LeviCivita(i, j, k) ** 2, (i, 1, 3), (j, 1, 3), (k, 1, 3)))
6
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from sympy import Add, Basic, Function, Integer, LeviCivita, Mul, Pow, Rational, S, Sum, Symbol

__all__ = ["Domain", "enumerate_sum", "grid_size", "leaf_value", "split_terms", "walk"]


@dataclass(frozen=True)
class Domain:
    """Values for some index symbols: a box of integer ranges, or all permutations.

    ``ranges`` is ``((i, 1, 3), (j, 1, 3))``; ``permutations`` is a tuple of
    symbols that run together over every permutation of ``1 ... len``.
    """

    ranges: tuple[tuple[Symbol, int, int], ...] = ()
    permutations: tuple[Symbol, ...] = ()

    @property
    def variables(self) -> tuple[Symbol, ...]:
        """Return the index symbols, ranges first."""
        return tuple(v for v, _, _ in self.ranges) + self.permutations

    def size(self) -> int:
        """Return the number of assignments."""
        n = 1
        for _, lo, hi in self.ranges:
            n *= max(0, hi - lo + 1)
        if self.permutations:
            for m in range(1, len(self.permutations) + 1):
                n *= m
        return n


def grid_size(ranges: Sequence[tuple[Symbol, int, int]]) -> int:
    """Return the number of points of a box of integer ranges."""
    return Domain(tuple(ranges)).size()


def _levi_civita_at_integers(*args: int) -> Basic:
    """SymPy's own ``eval_levicivita`` formula, ``prod_{i<j} (a_j - a_i) / prod_i i!``, in machine integers.

    SymPy divides by a SymPy ``factorial`` at every step, which is most of a
    rank-7 walk; the quotient is the same exact rational (a test compares the
    two on every argument tuple of ranks 1 to 4, repeated and out-of-range ones included).
    """
    num = den = 1
    for i in range(len(args)):
        for j in range(i + 1, len(args)):
            num *= args[j] - args[i]
        den *= math.factorial(i)
    return Rational(num, den)


#: Fast values at machine-integer arguments, each the same formula as SymPy's ``eval`` there.
AT_INTEGERS: dict[type, Callable[..., Basic]] = {LeviCivita: _levi_civita_at_integers}


def _evaluate(func: Any, args: tuple) -> Basic:
    """Return ``func.eval(*args)``, with machine integers where SymPy's ``eval`` takes them."""
    if func in AT_INTEGERS and all(isinstance(a, int) for a in args):
        return AT_INTEGERS[func](*args)
    if all(isinstance(a, int) for a in args):
        try:
            return func.eval(*args)
        except (AttributeError, TypeError):  # an eval that wants SymPy integers: nothing is remembered
            pass
    return func.eval(*(Integer(a) if isinstance(a, int) else a for a in args))


def _put(a: Basic | int, var: Symbol, value: int) -> Basic | int:
    """Return argument ``a`` with ``var = value``: a machine integer once it is a number.

    A symbol is compared by equality, not identity: SymPy's cache may hand back
    a selector built earlier from an equal symbol that is another object.
    """
    if a is var or isinstance(a, int):
        return value if a is var else a
    if isinstance(a, Symbol):
        return value if a == var else a
    out = a.xreplace({var: Integer(value)}) if a.has(var) else a
    return int(out) if out.is_Integer else out


@dataclass
class _Selector:
    func: type
    args: tuple  # machine integers where an index has been given its value
    exp: int
    free: frozenset

    def assign(self, var: Symbol, value: int):  # noqa: ANN202 - a selector, a term, or None
        """Return the selector with ``var = value``: a new selector, or its value."""
        if var not in self.free:
            return self
        args = tuple(_put(a, var, value) for a in self.args)
        out = _evaluate(self.func, args)
        if out is None:
            return _Selector(self.func, args, self.exp, self.free - {var})
        return out**self.exp if self.exp != 1 else out

    def expr(self) -> Basic:
        out = self.func(*(Integer(a) if isinstance(a, int) else a for a in self.args))
        return out**self.exp if self.exp != 1 else out


@dataclass
class _Term:
    constant: Basic
    selectors: list
    rest: Basic

    def assign(self, var: Symbol, value: int) -> _Term | None:
        """Return the term with ``var = value``, or None when it vanishes."""
        constant, selectors, rest = self.constant, [], self.rest
        for s in self.selectors:
            out = s.assign(var, value)
            if out is s or isinstance(out, _Selector):
                selectors.append(out)
            elif out == 0:
                return None
            elif not out.free_symbols:
                constant = constant * out
            else:  # SymPy rewrote it (a canonical argument order, say): keep it as a selector
                again = _selector(out, out.free_symbols)
                if again is not None:
                    selectors.append(again)
                else:
                    rest = rest * out
        return _Term(constant, selectors, rest)


def _selector(factor: Basic, indices: frozenset) -> _Selector | None:
    base, exp = (factor.base, factor.exp) if isinstance(factor, Pow) else (factor, S.One)
    if not isinstance(base, Function) or not exp.is_Integer or exp <= 0:
        return None
    if not base.free_symbols or not base.free_symbols <= indices:
        return None
    return _Selector(type(base), tuple(base.args), int(exp), frozenset(base.free_symbols))


def split_terms(expr: Basic, indices: Sequence[Symbol]) -> list[_Term]:
    """Split ``expr`` into terms of selectors (index-only functions) and the rest."""
    keys = frozenset(indices)
    terms = []
    for term in Add.make_args(expr):
        selectors, rest, constant = [], [], S.One
        for factor in Mul.make_args(term):
            s = _selector(factor, keys)
            if s is None:
                rest.append(factor)
                continue
            value = _evaluate(s.func, s.args)  # SymPy may decide already: e_{i i k} = 0
            if value is None:
                selectors.append(s)
            elif value.free_symbols:
                rest.append(value**s.exp)
            else:
                constant *= value**s.exp
        if constant != 0:
            terms.append(_Term(constant, _merged(selectors), Mul(*rest)))
    return terms


def _merged(selectors: list[_Selector]) -> list[_Selector]:
    """Write a selector that occurs twice once, with the powers added (``e e`` is evaluated once)."""
    out: dict[tuple, _Selector] = {}
    for s in selectors:
        key = (s.func, s.args)
        out[key] = _Selector(s.func, s.args, out[key].exp + s.exp, s.free) if key in out else s
    return list(out.values())


def _order(domain_vars: Sequence[Symbol], terms: list[_Term]) -> list[Symbol]:
    """Index order: as the selectors first mention them, so that prefixes prune early."""
    seen: list[Symbol] = []
    for t in terms:
        for s in t.selectors:
            for a in s.args:
                for x in sorted(a.free_symbols, key=str) if not isinstance(a, Symbol) else [a]:
                    if x in domain_vars and x not in seen:
                        seen.append(x)
    return seen + [v for v in domain_vars if v not in seen]


def walk(terms: list[_Term], domain: Domain) -> Iterator[tuple[dict[Symbol, Integer], list[_Term]]]:
    """Yield ``(assignment, surviving terms)`` for every assignment that keeps a term alive."""
    if domain.permutations:
        box = walk(terms, Domain(domain.ranges))
        n = len(domain.permutations)
        for outer, alive in box:
            for perm in itertools.permutations(range(1, n + 1)):
                current = alive
                for var, value in zip(domain.permutations, perm, strict=True):
                    current = [t2 for t in current if (t2 := t.assign(var, value)) is not None]
                    if not current:
                        break
                if current:
                    yield {**outer, **{v: Integer(x) for v, x in zip(domain.permutations, perm, strict=True)}}, current
        return
    bounds = {v: (lo, hi) for v, lo, hi in domain.ranges}
    order = _order(list(bounds), terms)

    def rec(depth: int, assignment: dict, alive: list[_Term]) -> Iterator[tuple[dict[Symbol, Integer], list[_Term]]]:
        if depth == len(order):
            yield dict(assignment), alive
            return
        var = order[depth]
        lo, hi = bounds[var]
        for value in range(lo, hi + 1):
            nxt = [t2 for t in alive if (t2 := t.assign(var, value)) is not None]
            if nxt:
                assignment[var] = Integer(value)
                yield from rec(depth + 1, assignment, nxt)
                del assignment[var]

    yield from rec(0, {}, terms)


def leaf_value(terms: list[_Term], assignment: dict[Symbol, Integer]) -> Basic:
    """Return the sum of the surviving terms at a full assignment."""
    out = []
    for t in terms:
        rest = t.rest.xreplace(assignment) if t.rest.free_symbols else t.rest
        out.append(Mul(t.constant, *[s.expr() for s in t.selectors], rest))
    return Add(*out)


def enumerate_sum(e: Sum) -> Basic:
    """Return the value of a finite ``Sum`` with integer limits, walking its indices.

    The summand is written out only for index values where no selector vanishes.
    A ``Sum`` whose limits are not integers is returned as ``e.doit()``.
    """
    limits = []
    for var, lo, hi in e.limits:
        if not (getattr(lo, "is_Integer", False) and getattr(hi, "is_Integer", False)):
            return e.doit()
        limits.append((var, int(lo), int(hi)))
    domain = Domain(tuple(limits))
    terms = split_terms(e.function, domain.variables)
    return Add(*[leaf_value(alive, assignment) for assignment, alive in walk(terms, domain)])
