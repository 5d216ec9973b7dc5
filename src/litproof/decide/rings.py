"""Zero tests in sparse polynomial rings: SymPy's own ``polys.rings``, without ``Expr.expand``.

Explanation
===========
Expanding a product of written-out matrices with ``Expr.expand`` builds and
sorts every intermediate ``Add`` and ``Mul``; most of an exact check used to be
spent there. :func:`polynomial` maps an expression into a sparse polynomial ring
over the rationals instead (SymPy's ``PolyRing``, whose elements are dicts of
monomials), one node at a time: ``Add`` to ``+``, ``Mul`` to ``*``, a power
with a nonnegative integer exponent to ``**``. Every other node (a symbol, an
``Indexed`` entry, ``cos(x)``, ``sqrt(x)``, ``pi``) becomes a generator of the
ring.

Why a zero here is a proof: substituting each generator's own value is a ring
homomorphism from the polynomial ring to the expressions, and it sends the
polynomial built from ``e`` back to ``e``. So if the polynomial is zero, ``e``
is zero. The converse does not hold (``sin(x)**2 + cos(x)**2 - 1`` is a
nonzero polynomial in the generators ``sin(x)`` and ``cos(x)``), so a nonzero
polynomial decides nothing: the caller goes on as before. A node the ring
cannot take exactly (a float, a negative power, a matrix) gives ``None``.
"""

from __future__ import annotations

from sympy import Add, Basic, Function, Indexed, Mul, Pow, Rational, Symbol
from sympy.core.numbers import ImaginaryUnit, NumberSymbol
from sympy.polys.domains import QQ
from sympy.polys.rings import PolyElement, PolyRing

__all__ = ["generators", "is_zero", "polynomial"]


class _NotPolynomial(Exception):
    """A node the ring cannot take exactly."""


def _opaque(node: Basic) -> bool:
    """Return True for a node that stands for one commutative scalar: a generator of the ring.

    Only kinds known to be finite scalars where defined: symbols, indexed
    entries, applied functions, ``pi`` and ``E``, ``I``, a rational power.
    Infinities, ``nan``, floats, matrices and anything else are refused, and so is
    every node that is not commutative (:func:`generators` checks each node it visits).
    """
    if isinstance(node, (Symbol, Indexed, NumberSymbol, ImaginaryUnit)):
        return True
    if isinstance(node, Function):
        return True
    return isinstance(node, Pow) and isinstance(node.exp, Rational) and not node.exp.is_Integer


def generators(e: Basic, divisions: bool = False) -> list[Basic]:
    """Return the nodes of ``e`` that :func:`polynomial` treats as generators, in a fixed order.

    With ``divisions``, a negative integer power is walked into too (:func:`fraction`).
    """
    out: dict[Basic, None] = {}
    stack = [e]
    seen: set[int] = set()
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if getattr(node, "is_commutative", None) is not True:
            raise _NotPolynomial(node)  # the ring commutes: A B - B A is not zero for matrices or operators
        if isinstance(node, (Add, Mul)):
            stack.extend(node.args)
        elif isinstance(node, Pow) and node.exp.is_Integer and (divisions or node.exp >= 0):
            stack.append(node.base)
        elif isinstance(node, Rational):
            continue
        elif _opaque(node):
            out[node] = None
        else:
            raise _NotPolynomial(node)
    return sorted(out, key=lambda g: (type(g).__name__, str(g)))


#: A numerator with more terms than this is left to SymPy (the caller's old path): the ring is a shortcut, not a must.
MAX_TERMS = 20000


_Fraction = tuple[PolyElement, dict[PolyElement, int]]  # a numerator over a product {factor: power}


class _Writer:
    """Write one expression over a polynomial ring: each node once, as a numerator over a product of powers."""

    def __init__(self, e: Basic, gens: list[Basic], divisions: bool) -> None:
        self.e, self.divisions = e, divisions
        self.ring = PolyRing(gens or ["_"], QQ)  # a rational number: a ring with one unused generator
        self.index = {g: self.ring.gens[n] for n, g in enumerate(gens)}
        self.memo: dict[int, _Fraction] = {}
        self.bases: dict[Basic, None] = {}

    def over(self, num: PolyElement, den: dict[PolyElement, int], target: dict[PolyElement, int]) -> PolyElement:
        """Return ``num`` multiplied up from the denominator ``den`` to ``target``."""
        for f, k in target.items():
            if k > den.get(f, 0):
                num = num * f ** (k - den.get(f, 0))
        return self.bounded(num)

    def bounded(self, num: PolyElement) -> PolyElement:
        if len(num) > MAX_TERMS:
            raise _NotPolynomial(self.e)
        return num

    def convert(self, node: Basic) -> _Fraction:
        key = id(node)
        if key not in self.memo:
            self.memo[key] = self.node(node)
        return self.memo[key]

    def node(self, node: Basic) -> _Fraction:
        if isinstance(node, Rational):
            return self.ring.ground_new(QQ(int(node.p), int(node.q))), {}
        if isinstance(node, Add):
            return self.add(node)
        if isinstance(node, Mul):
            return self.mul(node)
        if isinstance(node, Pow) and node.exp.is_Integer and (node.exp >= 0 or self.divisions):
            return self.power(node)
        if node in self.index:
            return self.index[node], {}
        raise _NotPolynomial(node)

    def add(self, node: Add) -> _Fraction:
        """Put the terms over the greatest power of each factor, as ``together`` does."""
        terms = [self.convert(a) for a in node.args]
        common: dict[PolyElement, int] = {}
        for _, den in terms:
            for f, k in den.items():
                common[f] = max(common.get(f, 0), k)
        num = self.ring.zero
        for m, den in terms:
            num = num + self.over(m, den, common)
        return num, common

    def mul(self, node: Mul) -> _Fraction:
        num, common = self.ring.one, dict[PolyElement, int]()
        for a in node.args:
            m, den = self.convert(a)
            num = num * m
            for f, k in den.items():
                common[f] = common.get(f, 0) + k
        return self.bounded(num), common

    def power(self, node: Pow) -> _Fraction:
        m, den = self.convert(node.base)
        n = int(node.exp)
        if n >= 0:
            return self.bounded(m**n), {f: k * n for f, k in den.items()}
        if not m:
            raise _NotPolynomial(node)  # a division by zero: undefined everywhere
        self.bases[node.base] = None
        top = self.ring.one
        for f, k in den.items():
            top = top * f ** (-k * n)
        return (self.bounded(top * m.LC**n), {}) if m.is_ground else (self.bounded(top), {m: -n})


def _convert(e: Basic, divisions: bool) -> tuple[PolyElement, list[Basic]] | None:
    """Return the numerator of ``e`` over a product of powers of what it divides by, and those bases; or None.

    The denominator is kept as a product ``{factor: power}`` of the divided
    bases' own numerators, and sums are put over the greatest power of each,
    as ``together`` does; nothing is cancelled.
    """
    try:
        writer = _Writer(e, generators(e, divisions), divisions)
        num, _ = writer.convert(e)
    except _NotPolynomial:
        return None
    return num, list(writer.bases)


def polynomial(e: Basic) -> PolyElement | None:
    """Return ``e`` as an element of a polynomial ring over QQ, or None when the ring cannot take it.

    Examples
    --------
    >>> from sympy import cos, symbols
    >>> x, y = symbols("x y")
    >>> polynomial((x + y) ** 2 - x**2 - 2 * x * y - y**2) == 0
    True
    >>> polynomial(cos(x) * (x + 1) - x * cos(x)) == 0  # cos(x) is a generator
    False
    >>> polynomial(1 / x) is None
    True
    """
    out = _convert(e, divisions=False)
    return None if out is None else out[0]


def is_zero(e: Basic) -> bool | None:
    """Return True when ``e`` is zero as a polynomial in its generators, False when not, None when not a polynomial.

    True is a proof that ``e`` is zero (see the module docstring); False proves nothing.
    """
    p = polynomial(e)
    return None if p is None else not p


def zero_where_defined(e: Basic) -> list[Basic] | None:
    """Return the bases ``e`` divides by when ``e`` is zero wherever they are all nonzero; else None.

    ``e`` is written as one fraction over the ring without cancelling anything
    (so the denominator is a product of powers of those bases), and a zero
    numerator is the proof, as for :func:`is_zero`. None proves nothing.

    Examples
    --------
    >>> from sympy import symbols
    >>> x, y = symbols("x y")
    >>> zero_where_defined(1 / x + 1 / y - (x + y) / (x * y))
    [x, y]
    >>> zero_where_defined(1 / x - 1 / y) is None
    True
    """
    out = _convert(e, divisions=True)
    if out is None or out[0]:
        return None
    return out[1]
