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
    Infinities, ``nan``, floats, matrices and anything else are refused.
    """
    if isinstance(node, (Symbol, Indexed, NumberSymbol, ImaginaryUnit)):
        return True
    if isinstance(node, Function):
        return True
    return isinstance(node, Pow) and isinstance(node.exp, Rational) and not node.exp.is_Integer


def generators(e: Basic) -> list[Basic]:
    """Return the nodes of ``e`` that :func:`polynomial` treats as generators, in a fixed order."""
    out: dict[Basic, None] = {}
    stack = [e]
    seen: set[int] = set()
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if isinstance(node, (Add, Mul)):
            stack.extend(node.args)
        elif isinstance(node, Pow) and node.exp.is_Integer and node.exp >= 0:
            stack.append(node.base)
        elif isinstance(node, Rational):
            continue
        elif _opaque(node):
            out[node] = None
        else:
            raise _NotPolynomial(node)
    return sorted(out, key=lambda g: (type(g).__name__, str(g)))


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
    try:
        gens = generators(e)
    except _NotPolynomial:
        return None
    ring = PolyRing(gens or ["_"], QQ)  # a rational number: a ring with one unused generator
    index = {g: ring.gens[n] for n, g in enumerate(gens)}
    memo: dict[int, PolyElement] = {}

    def convert(node: Basic) -> PolyElement:
        key = id(node)
        if key in memo:
            return memo[key]
        if isinstance(node, Rational):
            out = ring.ground_new(QQ(int(node.p), int(node.q)))
        elif isinstance(node, Add):
            out = ring.zero
            for a in node.args:
                out = out + convert(a)
        elif isinstance(node, Mul):
            out = ring.one
            for a in node.args:
                out = out * convert(a)
        elif isinstance(node, Pow) and node.exp.is_Integer and node.exp >= 0:
            out = convert(node.base) ** int(node.exp)
        elif node in index:
            out = index[node]
        else:
            raise _NotPolynomial(node)
        memo[key] = out
        return out

    try:
        return convert(e)
    except _NotPolynomial:
        return None


def is_zero(e: Basic) -> bool | None:
    """Return True when ``e`` is zero as a polynomial in its generators, False when not, None when not a polynomial.

    True is a proof that ``e`` is zero (see the module docstring); False proves nothing.
    """
    p = polynomial(e)
    return None if p is None else not p
