"""Symbols and unevaluated vector operations that print like the paper.

Explanation
===========
Content modules build statements from three kinds of leaves:

* :func:`scalar` -- a SymPy ``Symbol`` with a LaTeX name;
* :func:`vector` and :func:`matrix` -- ``MatrixSymbol`` leaves with a LaTeX name;
* the operation classes :class:`Cross`, :class:`Dot`, :class:`Skew` and
  :class:`Stack`, which stay unevaluated so that the printer can show them as
  written, and which :meth:`doit` turns into explicit matrices for the checker.

A vector or matrix that no definition gives a value is *free*: the checker
replaces it by a matrix of fresh scalar symbols, see :func:`free_components`.

Examples
========
>>> a, b = vector("a", r"\\mathbf{a}"), vector("b", r"\\mathbf{b}")
>>> Cross(a, b).shape
(3, 1)
>>> Dot(a, a).doit(deep=True).subs({})  # doctest: +SKIP
"""

from __future__ import annotations

from sympy import (
    Basic,
    Expr,
    ImmutableMatrix,
    Integer,
    MatrixSymbol,
    Symbol,
    sympify,
)
from sympy.matrices.expressions.matexpr import MatrixExpr

__all__ = [
    "NOTATION",
    "Cross",
    "Dims",
    "Dot",
    "Shape",
    "HStack",
    "Skew",
    "VStack",
    "free_components",
    "is_explicit",
    "matrix",
    "scalar",
    "vector",
]

#: LaTeX for every leaf created through :func:`scalar`, :func:`vector`, :func:`matrix`.
NOTATION: dict[str, str] = {}


def scalar(name: str, latex: str | None = None, **assumptions: bool) -> Symbol:
    """Return a real scalar symbol that prints as ``latex``."""
    assumptions.setdefault("real", True)
    NOTATION[name] = latex if latex is not None else name
    return Symbol(name, **assumptions)


def vector(name: str, latex: str, n: int = 3) -> MatrixSymbol:
    """Return an ``n``-by-1 column vector symbol that prints as ``latex``."""
    NOTATION[name] = latex
    return MatrixSymbol(name, n, 1)


def matrix(name: str, latex: str, n: int = 3, m: int = 3) -> MatrixSymbol:
    """Return an ``n``-by-``m`` matrix symbol that prints as ``latex``."""
    NOTATION[name] = latex
    return MatrixSymbol(name, n, m)


_FREE: dict[MatrixSymbol, ImmutableMatrix] = {}


def free_components(leaf: MatrixSymbol) -> ImmutableMatrix:
    """Return the explicit matrix of scalar symbols that stands for a free leaf."""
    if leaf not in _FREE:
        name, latex = leaf.name, NOTATION.get(leaf.name, leaf.name)
        rows, cols = leaf.shape
        entries = []
        for i in range(rows):
            for j in range(cols):
                index = f"{i + 1}" if cols == 1 else f"{i + 1}{j + 1}"
                entries.append(scalar(f"{name}[{index}]", rf"\left({latex}\right)_{{{index}}}"))
        _FREE[leaf] = ImmutableMatrix(rows, cols, entries)
    return _FREE[leaf]


def is_explicit(m: Basic) -> bool:
    """Return True when ``m`` is an explicit matrix (entries known)."""
    return isinstance(m, ImmutableMatrix) or getattr(m, "is_Matrix", False) and not isinstance(m, MatrixExpr)


def _wrap(printer, arg: Basic) -> str:
    text = printer._print(arg)
    if arg.is_Add or arg.__class__.__name__ in {"MatAdd", "Cross"}:
        return rf"\left({text}\right)"
    return text


class Cross(MatrixExpr):
    """The cross product ``a x b`` of two 3-vectors, kept unevaluated."""

    def __new__(cls, a, b):
        return Basic.__new__(cls, sympify(a), sympify(b))

    @property
    def shape(self):
        return (Integer(3), Integer(1))

    def _entry(self, i, j, **kwargs):
        a, b = self.args
        i1, i2 = (i + 1) % 3, (i + 2) % 3
        return a[i1, 0] * b[i2, 0] - a[i2, 0] * b[i1, 0]

    def doit(self, **hints):
        a, b = (x.doit(**hints) for x in self.args)
        if is_explicit(a) and is_explicit(b):
            return Cross(a, b).as_explicit()
        return Cross(a, b)

    def _latex(self, printer):
        a, b = self.args
        return rf"{_wrap(printer, a)} \times {_wrap(printer, b)}"


class Dot(Expr):
    """The scalar product ``a . b`` of two column vectors, kept unevaluated."""

    is_commutative = True

    def __new__(cls, a, b):
        return Expr.__new__(cls, sympify(a), sympify(b))

    def doit(self, **hints):
        a, b = (x.doit(**hints) for x in self.args)
        if is_explicit(a) and is_explicit(b):
            return sum((a[i, 0] * b[i, 0] for i in range(a.shape[0])), Integer(0))
        return Dot(a, b)

    def _latex(self, printer):
        a, b = self.args
        return rf"{_wrap(printer, a)} \cdot {_wrap(printer, b)}"


class Skew(MatrixExpr):
    """The cross-product matrix ``[a]_x`` of a 3-vector: ``[a]_x b = a x b``."""

    def __new__(cls, a):
        return Basic.__new__(cls, sympify(a))

    @property
    def shape(self):
        return (Integer(3), Integer(3))

    def _entry(self, i, j, **kwargs):
        (a,) = self.args
        if i == j:
            return Integer(0)
        k = 3 - i - j
        sign = 1 if (i, j) in {(1, 0), (2, 1), (0, 2)} else -1
        return sign * a[k, 0]

    def doit(self, **hints):
        a = self.args[0].doit(**hints)
        return Skew(a).as_explicit() if is_explicit(a) else Skew(a)

    def _latex(self, printer):
        return rf"\left[{printer._print(self.args[0])}\right]_\times"


class _Stack(MatrixExpr):
    """Blocks side by side (:class:`HStack`) or on top of each other (:class:`VStack`)."""

    axis = 1

    def __new__(cls, *blocks):
        return Basic.__new__(cls, *(sympify(b) for b in blocks))

    @property
    def blocks(self):
        return self.args

    @staticmethod
    def _dims(block):
        return tuple(block.shape) if hasattr(block, "shape") else (Integer(1), Integer(1))

    @property
    def shape(self):
        dims = [self._dims(b) for b in self.blocks]
        if self.axis == 1:
            return (dims[0][0], sum((d[1] for d in dims), Integer(0)))
        return (sum((d[0] for d in dims), Integer(0)), dims[0][1])

    def _entry(self, i, j, **kwargs):
        for block in self.blocks:
            rows, cols = self._dims(block)
            if self.axis == 1:
                if j < cols:
                    return block[i, j] if hasattr(block, "shape") else block
                j -= cols
            else:
                if i < rows:
                    return block[i, j] if hasattr(block, "shape") else block
                i -= rows
        raise IndexError("stack index out of range")

    def doit(self, **hints):
        blocks = [b.doit(**hints) for b in self.blocks]
        if all(is_explicit(b) or not hasattr(b, "shape") for b in blocks):
            return type(self)(*blocks).as_explicit()
        return type(self)(*blocks)


class HStack(_Stack):
    """Blocks side by side, printed ``(A | b)``: ``HStack(R, -R*t)`` is ``(R | -R t)``."""

    axis = 1

    def _latex(self, printer):
        parts = r" \mid ".join(printer._print(b) for b in self.blocks)
        return rf"\left({parts}\right)"


class VStack(_Stack):
    """Blocks on top of each other: ``VStack(s, 1)`` is the homogeneous point ``(s | 1)^T``."""

    axis = 0

    def _latex(self, printer):
        rows = r" \\ ".join(printer._print(b) for b in self.blocks)
        return rf"\begin{{pmatrix}} {rows} \end{{pmatrix}}"


class Shape(Expr):
    """The shape of a matrix expression, compared with :class:`Dims` in claims."""

    def __new__(cls, m):
        return Expr.__new__(cls, sympify(m))

    def doit(self, **hints):
        # SymPy checks shapes when it builds a matrix expression, so the
        # structural shape of the expanded definition is the shape of its value.
        return Dims(*self.args[0].shape)

    def _latex(self, printer):
        return printer._print(self.args[0])


class Dims(Expr):
    """A matrix space ``R^(n x m)``, the value of :class:`Shape`."""

    def __new__(cls, *dims):
        return Expr.__new__(cls, *(Integer(d) for d in dims))

    def _latex(self, printer):
        inner = r" \times ".join(printer._print(d) for d in self.args)
        return rf"\mathbb{{R}}^{{{inner}}}"
