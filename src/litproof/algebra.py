r"""Symbols and unevaluated vector operations that print like the paper.

Explanation
===========
Content modules build statements from three kinds of leaves:

* :func:`scalar` -- a SymPy ``Symbol`` that carries its LaTeX (:class:`NamedSymbol`);
* :func:`vector` and :func:`matrix` -- ``MatrixSymbol`` leaves that carry theirs (:class:`NamedMatrix`);
* the operation classes :class:`Cross`, :class:`Dot`, :class:`Skew` and
  :class:`Stack`, which stay unevaluated so that the printer can show them as
  written, and which :meth:`doit` turns into explicit matrices for the checker.

A leaf's notation is part of the leaf (see :func:`latex_of`): there is no
table of notation, so how a formula prints cannot depend on what was imported
or checked before it. A vector or matrix that no definition gives a value is
*free*: the checker replaces it by a matrix of fresh scalar symbols, see
:func:`free_components`.

Examples
--------
>>> a, b = vector("a", r"\mathbf{a}"), vector("b", r"\mathbf{b}")
>>> Cross(a, b).shape
(3, 1)
>>> Dot(a, a).doit(deep=True).subs({})  # doctest: +SKIP
"""

from __future__ import annotations

import functools
from typing import Any, ClassVar

import numpy as np
from sympy import (
    Add,
    Basic,
    Expr,
    Function,
    ImmutableMatrix,
    IndexedBase,
    Integer,
    MatrixSymbol,
    Mul,
    Sum,
    Symbol,
    Tuple,
    sympify,
)
from sympy.combinatorics import Permutation
from sympy.core.symbol import Str
from sympy.matrices.expressions.matexpr import MatrixExpr
from sympy.printing.precedence import PRECEDENCE, precedence_traditional

__all__ = [
    "Adj",
    "Cross",
    "Dims",
    "Dot",
    "HStack",
    "IndexLabel",
    "IndexMatrix",
    "Inversions",
    "InversionsBy",
    "JacobianRank",
    "NamedMatrix",
    "NamedSymbol",
    "Operation",
    "PermutationSum",
    "Rank",
    "Shape",
    "Skew",
    "Triple",
    "VStack",
    "component_latex",
    "components",
    "free_components",
    "has_index_sums",
    "indexed",
    "is_explicit",
    "latex_of",
    "matrix",
    "plus",
    "scalar",
    "target_of",
    "times",
    "vector",
    "without_notation",
    "writes_out",
]

# -- leaves: each carries its own notation ------------------------------------------------------------
#
# A leaf's TeX is part of what the leaf is, never a table beside it: a scalar ``y`` declared as
# ``\upsilon`` and one declared as ``y`` are two different symbols, as SymPy's ``Dummy`` symbols with
# two indices are. It must take part in equality: SymPy's cache hands back any object *equal* to the one
# asked for, so notation kept outside equality would let one library's ``x + 1`` come back, printed as
# that library declared ``x``, when another library builds its own. Each class keeps the ``__name__`` of
# the SymPy class it extends, because SymPy orders the terms of a sum or product by class name; so terms
# are ordered, and formulas print, exactly as with SymPy's own leaves.


class NamedSymbol(Symbol):
    """A scalar symbol that carries the TeX it prints as (:func:`scalar` makes them).

    Two named symbols are equal when their names, assumptions and TeX are.
    """

    __slots__ = ("latex",)
    latex: str

    def __new__(cls, name: str, latex: str, **assumptions: bool) -> NamedSymbol:
        cls._sanitize(assumptions, cls)
        out = Symbol.__xnew__(cls, name, **assumptions)
        out.latex = latex
        return out

    def __getnewargs_ex__(self) -> tuple[tuple[str, str], dict[str, bool]]:
        return (self.name, self.latex), self._assumptions_orig

    def _hashable_content(self) -> tuple:
        return (*Symbol._hashable_content(self), self.latex)


class NamedMatrix(MatrixSymbol):
    """A vector or matrix symbol that carries its TeX and the TeX of its entries' letter (:func:`matrix`).

    Both are arguments, ``(name, rows, columns, latex, component)``, so that every
    SymPy rebuild (``func(*args)``, as ``doit`` does) keeps them; ``component`` is
    empty when none was given.
    """

    def __new__(
        cls, name: str | Str, n: Any, m: Any, latex: str | Str, component: str | Str | None = None
    ) -> NamedMatrix:
        n, m = sympify(n), sympify(m)
        cls._check_dim(n)
        cls._check_dim(m)
        return Basic.__new__(cls, _str(name), n, m, _str(latex), _str(component or ""))

    @property
    def latex(self) -> str:
        """Return the TeX the leaf prints as."""
        return self.args[3].name

    @property
    def component(self) -> str | None:
        """Return the TeX of its entries' letter (``u`` gives ``u_{1}``), or None."""
        return self.args[4].name or None


class IndexLabel(Symbol):
    """The label of an indexed base: it carries what the base stands for and, for :func:`indexed`, its TeX.

    The label itself prints as its name; the base prints as ``latex`` (see :func:`latex_of`).
    """

    __slots__ = ("latex", "target")
    latex: str
    target: Basic

    def __new__(cls, name: str, target: Any, latex: str = "") -> IndexLabel:
        out = Symbol.__xnew__(cls, name)
        out.target, out.latex = sympify(target), latex  # a mutable Matrix becomes immutable: it is hashed
        return out

    def __getnewargs_ex__(self) -> tuple[tuple[str, Basic, str], dict[str, bool]]:
        return (self.name, self.target, self.latex), {}

    def _hashable_content(self) -> tuple:
        return (*Symbol._hashable_content(self), self.latex, self.target)


NamedSymbol.__name__ = IndexLabel.__name__ = "Symbol"  # sorted and printed as SymPy's own leaves (see above)
NamedMatrix.__name__ = "MatrixSymbol"


def _str(text: str | Str) -> Str:
    return text if isinstance(text, Str) else Str(text)


def latex_of(leaf: Basic) -> str | None:
    """Return the TeX a leaf carries, or None when it was not made by a constructor here."""
    if isinstance(leaf, (NamedSymbol, NamedMatrix)):
        return leaf.latex
    label = getattr(leaf, "label", None) if isinstance(leaf, IndexedBase) else None
    return label.latex or None if isinstance(label, IndexLabel) else None


def target_of(base: Basic) -> Basic | None:
    """Return the vector, matrix or array a :func:`components` or :func:`indexed` base stands for, or None."""
    label = getattr(base, "label", None) if isinstance(base, IndexedBase) else None
    return label.target if isinstance(label, IndexLabel) else None


def without_notation(leaf: Basic) -> Basic:
    """Return the SymPy leaf that ``leaf`` is apart from its notation (itself when it carries none).

    Two leaves of one library with the same bare leaf but other notation are an
    error: the checker and the proof cache know a symbol by its name.
    """
    if isinstance(leaf, NamedSymbol):
        return Symbol(leaf.name, **leaf._assumptions_orig)
    if isinstance(leaf, NamedMatrix):
        return MatrixSymbol(leaf.name, *leaf.shape)
    return leaf


def scalar(name: str, latex: str | None = None, **assumptions: bool) -> Symbol:
    """Return a real scalar symbol that prints as ``latex``."""
    assumptions.setdefault("real", True)
    return NamedSymbol(name, latex if latex is not None else name, **assumptions)


def vector(name: str, latex: str, n: int = 3, component: str | None = None) -> MatrixSymbol:
    """Return an ``n``-by-1 column vector symbol that prints as ``latex``.

    ``component`` is the LaTeX of its entries' base letter (``u`` for ``u_1``).
    """
    return NamedMatrix(name, n, 1, latex, component)


def matrix(name: str, latex: str, n: int = 3, m: int = 3, component: str | None = None) -> MatrixSymbol:
    """Return an ``n``-by-``m`` matrix symbol that prints as ``latex``."""
    return NamedMatrix(name, n, m, latex, component)


def component_latex(leaf: Basic, index: str) -> str:
    """Return the LaTeX of entry ``index`` of a vector or matrix leaf."""
    base = leaf.component if isinstance(leaf, NamedMatrix) else None
    if base is None:
        return rf"\left({latex_of(leaf) or str(leaf)}\right)_{{{index}}}"
    simple = "_" not in base and "^" not in base
    return rf"{base}_{{{index}}}" if simple else rf"\left({base}\right)_{{{index}}}"


def components(m: Basic) -> IndexedBase:
    """Return an indexed base whose entry ``[i]`` (or ``[i, j]``) is entry i (i, j) of ``m``, from 1.

    ``m`` is a vector or matrix symbol, or any matrix expression. Use it inside
    ``Sum`` to write the paper's component formulas, such as
    ``Sum(LeviCivita(i, j, k) * components(p)[i] ..., (i, 1, 3), ...)``.
    The base carries ``m`` itself (:func:`target_of`).
    """
    import hashlib

    from sympy import srepr

    name = m.name if isinstance(m, MatrixSymbol) else "x" + hashlib.sha256(srepr(m).encode()).hexdigest()[:10]
    return IndexedBase(IndexLabel(f"{name}__c", m))


def indexed(name: str, latex: str, value: Basic) -> IndexedBase:
    """Return an indexed name: entry ``[i, j, ...]`` is entry (i, j, ...) of ``value``, from 1; printed as ``latex``.

    ``value`` is an explicit array or matrix, such as a tensor of symbols; the
    checker reads an entry with integer indices off ``value`` itself.
    """
    return IndexedBase(IndexLabel(name, value, latex))


def times(*factors: Basic) -> Basic:
    """Return a product that keeps its factors as written, in order (``e e`` stays a product, not a square)."""
    return Mul(*factors, evaluate=False)


def plus(*terms: Basic) -> Basic:
    """Return a sum that keeps its terms as written, in order."""
    return Add(*terms, evaluate=False)


@functools.cache
def free_components(leaf: MatrixSymbol) -> ImmutableMatrix:
    """Return the explicit matrix of scalar symbols that stands for a free leaf (a pure function of the leaf)."""
    name = leaf.name
    rows, cols = leaf.shape
    entries = []
    for i in range(rows):
        for j in range(cols):
            index = f"{i + 1}" if cols == 1 else f"{i + 1}{j + 1}"
            entries.append(scalar(f"{name}[{index}]", component_latex(leaf, index)))
    return ImmutableMatrix(rows, cols, entries)


def written_out(m: Basic) -> Basic:
    """Return ``m`` as an explicit matrix when every entry is known, else ``m`` unchanged."""
    if isinstance(m, MatrixExpr) and not isinstance(m, ImmutableMatrix) and not m.atoms(MatrixSymbol):
        return ImmutableMatrix(m.as_explicit())
    return m


def is_explicit(m: Basic) -> bool:
    """Return True when ``m`` is an explicit matrix (entries known)."""
    return isinstance(m, ImmutableMatrix) or (getattr(m, "is_Matrix", False) and not isinstance(m, MatrixExpr))


class Operation:
    """What the checker needs to know about an operation class, carried by the class itself.

    ``writes_out``: the expander (:mod:`litproof.decide.expand`) writes it out
    into an explicit matrix or number once its arguments are explicit.
    ``walked``: an index sum, written out by :mod:`litproof.decide.indices`
    (SymPy's ``doit`` on it is slow), so matrix algebra leaves it alone.
    ``_numeric(evaluator)``: its value in NumPy floats at the evaluator's point,
    computed from the arguments' values (``evaluator.value``) and never from
    SymPy's ``doit``: the rule :class:`litproof.decide.numeric.NumericEvaluator`
    finds for it along the MRO. :func:`operations` finds every subclass (nothing registers them).
    """

    __slots__ = ()
    writes_out: ClassVar[bool] = False
    walked: ClassVar[bool] = False


def operations() -> list[type[Operation]]:
    """Return every operation class: the subclasses of :class:`Operation`, found, not registered."""
    out: list[type[Operation]] = []
    todo = list(Operation.__subclasses__())
    while todo:
        cls = todo.pop(0)
        if cls not in out:
            out.append(cls)
            todo.extend(cls.__subclasses__())
    return out


def writes_out(e: Basic) -> bool:
    """Return True when ``e`` holds what the expander writes out: a matrix expression, a sum, a flagged operation."""
    return e.has(MatrixExpr, Sum, *(c for c in operations() if c.writes_out))


def has_index_sums(e: object) -> bool:
    """Return True when ``e`` has an index sum: a SymPy ``Sum`` or an operation that is walked."""
    return isinstance(e, Basic) and e.has(Sum, *(c for c in operations() if c.walked))


def _wrap(printer, arg: Basic, level: int = PRECEDENCE["Mul"] - 1) -> str:
    """Print an operand of a product (cross, dot), parenthesized by precedence as SymPy's printers do."""
    return printer.parenthesize(arg, level, strict=False)


def prefix_latex(printer, op: str, arg: Basic, followed: bool = False) -> str:
    """Print a prefix operator (det, adj, rank) and its operand.

    The operand goes in parentheses when it binds more loosely than a power, or
    when more factors follow, so that ``det(K) K^{-T}`` and ``adj([p]x G)`` read
    as they mean.
    """
    inner = printer._print(arg)
    if followed or precedence_traditional(arg) < PRECEDENCE["Pow"]:
        return rf"{op}\left({inner}\right)"
    return rf"{op} {inner}"


def entry_pick(m: Basic) -> tuple[Basic, int, int] | None:
    """Return ``(X, r, c)`` (from 1) when ``m`` is ``e_r^T X e_c`` with explicit standard unit vectors, else None."""
    from sympy import MatMul, Transpose

    if not (isinstance(m, MatMul) and len(m.args) == 3):
        return None
    left, x, right = m.args
    left = (
        left.arg
        if isinstance(left, Transpose)
        else left.T
        if isinstance(left, ImmutableMatrix) and left.shape[0] == 1
        else None
    )
    unit = []
    for v in (left, right):
        if not isinstance(v, ImmutableMatrix) or v.shape[1] != 1 or sorted(v) != [0] * (v.shape[0] - 1) + [1]:
            return None
        unit.append(list(v).index(1) + 1)
    return x, unit[0], unit[1]


class Cross(Operation, MatrixExpr):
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

    def _numeric(self, ev):
        a, b = (ev.value(x).ravel() for x in self.args)
        return np.cross(a, b).reshape(3, 1)

    def _latex(self, printer):
        a, b = self.args
        return rf"{_wrap(printer, a)} \times {_wrap(printer, b)}"


class Dot(Operation, Expr):
    """The scalar product ``a . b`` of two column vectors, kept unevaluated."""

    writes_out = True

    is_commutative = True

    def __new__(cls, a, b):
        return Expr.__new__(cls, sympify(a), sympify(b))

    def doit(self, **hints):
        a, b = (x.doit(**hints) for x in self.args)
        if is_explicit(a) and is_explicit(b):
            return sum((a[i, 0] * b[i, 0] for i in range(a.shape[0])), Integer(0))
        return Dot(a, b)

    def _numeric(self, ev):
        a, b = (ev.value(x).ravel() for x in self.args)
        return ev.scalar(a @ b)

    def _latex(self, printer):
        a, b = self.args
        return rf"{_wrap(printer, a)} \cdot {_wrap(printer, b)}"


class Skew(Operation, MatrixExpr):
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

    def _numeric(self, ev):
        a = ev.value(self.args[0]).ravel()
        return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]], dtype=ev.dtype)

    def _latex(self, printer):
        return rf"\left[{printer._print(self.args[0])}\right]_\times"


class _Stack(Operation, MatrixExpr):
    """Blocks side by side (:class:`HStack`) or on top of each other (:class:`VStack`)."""

    axis = 1

    def __new__(cls, *blocks):
        return Basic.__new__(cls, *(sympify(b) for b in blocks))

    @property
    def blocks(self):
        return self.args

    @staticmethod
    def _dims(block: Basic) -> tuple[int, int]:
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

    def _numeric(self, ev):
        blocks = [np.atleast_2d(ev.array(ev.value(b))) for b in self.blocks]
        return np.hstack(blocks) if self.axis == 1 else np.vstack(blocks)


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
        scalars = all(not hasattr(b, "shape") or tuple(b.shape) == (1, 1) for b in self.blocks)
        if scalars and len(self.blocks) > 3:  # a long column of numbers: vec X, or a transposed row
            picks = [entry_pick(b) for b in self.blocks]
            found = [p for p in picks if p is not None]
            if len(found) == len(picks) and len({p[0] for p in found}) == 1:
                x = found[0][0]
                rows, cols = (int(d) for d in x.shape)
                if [(p[1], p[2]) for p in found] == [(r, c) for c in range(1, cols + 1) for r in range(1, rows + 1)]:
                    return rf"\operatorname{{vec}} {printer.parenthesize(x, PRECEDENCE['Pow'], strict=True)}"
            return rf"{self._row(printer)}^{{T}}"
        column = r" \\ ".join(printer._print(b) for b in self.blocks)
        return rf"\begin{{pmatrix}} {column} \end{{pmatrix}}"

    def _row(self, printer) -> str:
        """Print the column's entries as one row: ``(a, b, ...)``."""
        return r"\left(" + ", ".join(printer._print(b) for b in self.blocks) + r"\right)"


class Shape(Operation, Expr):
    """The shape of a matrix expression, compared with :class:`Dims` in claims."""

    writes_out = True

    def __new__(cls, m):
        return Expr.__new__(cls, sympify(m))

    def doit(self, **hints):
        # SymPy checks shapes when it builds a matrix expression, so the
        # structural shape of the expanded definition is the shape of its value.
        return Dims(*self.args[0].shape)

    def _numeric(self, ev):
        return tuple(float(x) for x in np.atleast_2d(ev.value(self.args[0])).shape)

    def _latex(self, printer):
        return printer._print(self.args[0])


class Dims(Operation, Expr):
    """A matrix space ``R^(n x m)``, the value of :class:`Shape`."""

    def __new__(cls, *dims):
        return Expr.__new__(cls, *(Integer(d) for d in dims))

    def _numeric(self, ev):
        return tuple(float(x) for x in self.args)

    def _latex(self, printer):
        inner = r" \times ".join(printer._print(d) for d in self.args)
        return rf"\mathbb{{R}}^{{{inner}}}"


class Triple(Operation, Expr):
    """The triple product ``(a, b, c) = a . (b x c)``, kept unevaluated."""

    writes_out = True

    is_commutative = True

    def __new__(cls, a, b, c):
        return Expr.__new__(cls, sympify(a), sympify(b), sympify(c))

    def doit(self, **hints):
        a, b, c = (x.doit(**hints) for x in self.args)
        if all(is_explicit(x) for x in (a, b, c)):
            return Dot(a, Cross(b, c).doit()).doit()
        return Triple(a, b, c)

    def _numeric(self, ev):
        return ev.det(np.hstack([ev.array(ev.value(x)).reshape(3, 1) for x in self.args]))

    def _latex(self, printer):
        return r"\left(" + ", ".join(printer._print(x) for x in self.args) + r"\right)"


class Adj(Operation, MatrixExpr):
    """The adjugate (classical adjoint) of a square matrix: ``adj(M) M = det(M) I``."""

    def __new__(cls, m):
        return Basic.__new__(cls, sympify(m))

    @property
    def shape(self):
        return self.args[0].shape

    def _entry(self, i, j, **kwargs):
        return self.doit().as_explicit()[i, j]

    def doit(self, **hints):
        m = written_out(self.args[0].doit(**hints))
        return ImmutableMatrix(m.adjugate()) if is_explicit(m) else Adj(m)

    def _numeric(self, ev):
        """Compute the adjugate by cofactors (defined for singular matrices too), not by SymPy's ``adjugate``."""
        m = ev.array(ev.value(self.args[0]))
        n = m.shape[0]
        out = np.empty_like(m)
        for i in range(n):
            for j in range(n):
                minor = np.delete(np.delete(m, i, axis=0), j, axis=1)
                out[j, i] = (-1) ** (i + j) * (ev.det(minor) if minor.size else 1)
        return out

    def _latex(self, printer, followed=False):
        return prefix_latex(printer, r"\operatorname{adj}", self.args[0], followed)


class Rank(Operation, Expr):
    """The rank of a matrix with numeric entries (stays unevaluated while entries are symbols)."""

    writes_out = True

    def __new__(cls, m):
        m = sympify(m)
        if isinstance(m, ImmutableMatrix) and not m.free_symbols:
            return Integer(m.rank())
        return Expr.__new__(cls, m)

    def doit(self, **hints):
        m = written_out(self.args[0].doit(**hints))
        if is_explicit(m) and not m.free_symbols:
            return Integer(m.rank())
        return Rank(m)

    def _numeric(self, ev):
        return float(np.linalg.matrix_rank(np.asarray(ev.value(self.args[0]), dtype=float)))

    def _latex(self, printer, followed=False):
        return prefix_latex(printer, r"\operatorname{rank}", self.args[0], followed)


class JacobianRank(Operation, Expr):
    """The rank of the Jacobian of ``f`` with respect to ``wrt`` at the point ``at``.

    ``theta`` is only a name for the parameter vector, used when printing.
    """

    writes_out = True

    def __new__(cls, f, wrt, at, theta):
        return Expr.__new__(cls, sympify(f), Tuple(*wrt), Tuple(*at), sympify(theta))

    def doit(self, **hints):
        f = written_out(self.args[0].doit(**hints))
        if not is_explicit(f):
            return self
        wrt, at = list(self.args[1]), list(self.args[2])
        point = dict(zip(wrt, at, strict=True))
        columns = []
        for x in wrt:  # one column at a time: every other parameter at its value first
            others = {y: v for y, v in point.items() if y != x}
            column = ImmutableMatrix(f).xreplace(others)
            columns.append([e.diff(x).xreplace({x: point[x]}) for e in column])
        jac = ImmutableMatrix(columns).T
        return Integer(jac.rank())

    def _numeric(self, ev):
        """Estimate the rank by central differences: independent of SymPy's exact Jacobian."""
        f, wrt, at = self.args[0], list(self.args[1]), [float(x) for x in self.args[2]]
        base = {**ev.point, **dict(zip(wrt, at, strict=True))}
        h, columns = 1e-5, []
        for k, x in enumerate(wrt):
            up, down = dict(base), dict(base)
            up[x], down[x] = at[k] + h, at[k] - h
            high, low = (np.asarray(ev.at(p).value(f), dtype=float).ravel() for p in (up, down))
            columns.append((high - low) / (2 * h))
        jac = np.column_stack(columns)
        return float(np.linalg.matrix_rank(jac, tol=1e-6 * max(1.0, np.abs(jac).max())))

    def _latex(self, printer):
        f, theta = printer._print(self.args[0]), printer._print(self.args[3])
        return rf"\operatorname{{rank}} \left.\frac{{\partial\, {f}}}{{\partial {theta}}}\right|_{{{theta}_0}}"


# -- permutations and index notation -----------------------------------------------


def _permutation_of(args) -> list[int] | None:
    """Return the 0-based array form when ``args`` are the integers 1..n in some order."""
    if not all(getattr(a, "is_Integer", False) or isinstance(a, int) for a in args):
        return None
    values = [int(a) for a in args]
    return [v - 1 for v in values] if sorted(values) == list(range(1, len(values) + 1)) else None


def _count_inversions(values: list[Any], of: Any = None) -> Any:
    """Count, entry by entry over arrays, the pairs that stand out of order (those led by ``of`` only, when given)."""
    arrays = np.broadcast_arrays(*[np.asarray(x, dtype=float) for x in values])
    total = np.zeros(arrays[0].shape)
    for n, a in enumerate(arrays):
        for b in arrays[n + 1 :]:
            hit = a > b
            total = total + (hit & (a == of) if of is not None else hit)
    return float(total) if total.ndim == 0 else total


class Inversions(Operation, Function):
    """``N(i_1, ..., i_n)``: the number of pairs that stand out of order in a permutation.

    Evaluated by SymPy's :meth:`sympy.combinatorics.Permutation.inversions` once
    every argument is a number and the arguments are ``1 .. n`` in some order.

    >>> Inversions(2, 4, 3, 1)
    4
    """

    @classmethod
    def eval(cls, *args):
        form = _permutation_of(args)
        if form is not None:
            return Integer(Permutation(form).inversions())
        return None

    def _numeric(self, ev):
        return _count_inversions([ev.value(a) for a in self.args])

    def _latex(self, printer):
        return "N(" + ", ".join(printer._print(a) for a in self.args) + ")"


class InversionsBy(Operation, Function):
    """The number of smaller entries standing to the right of entry ``x`` of a permutation.

    Evaluated by SymPy's :meth:`~sympy.combinatorics.Permutation.inversion_vector`.

    >>> [InversionsBy(x, 2, 4, 3, 1) for x in (1, 2, 3, 4)]
    [0, 1, 1, 2]
    """

    @classmethod
    def eval(cls, x, *perm):
        form = _permutation_of(perm)
        if form is None or not getattr(x, "is_Integer", isinstance(x, int)):
            return None
        position = form.index(int(x) - 1)
        vector = Permutation(form).inversion_vector()
        return Integer(vector[position]) if position < len(vector) else Integer(0)

    def _numeric(self, ev):
        return _count_inversions([ev.value(a) for a in self.args[1:]], of=ev.value(self.args[0]))

    def _latex(self, printer):
        x, *perm = self.args
        return rf"N_{{{printer._print(x)}}}(" + ", ".join(printer._print(a) for a in perm) + ")"


class PermutationSum(Operation, Expr):
    """The sum of ``f`` over every permutation ``(i_1, ..., i_n)`` of ``1 .. n``.

    >>> from sympy import symbols
    >>> i, j = symbols("i j", integer=True)
    >>> PermutationSum(i * 10 + j, (i, j)).doit()
    33
    """

    writes_out = True
    walked = True

    def __new__(cls, f, variables):
        return Expr.__new__(cls, sympify(f), Tuple(*variables))

    @property
    def function(self):
        return self.args[0]

    @property
    def variables(self):
        return tuple(self.args[1])

    @property
    def free_symbols(self):
        return self.function.free_symbols - set(self.variables)

    def doit(self, **hints):
        import itertools

        f, names = self.function, self.variables
        terms = [
            f.xreplace({v: Integer(x) for v, x in zip(names, perm, strict=True)})
            for perm in itertools.permutations(range(1, len(names) + 1))
        ]
        return Add(*terms)

    def _numeric(self, ev):
        return ev.sum_over_permutations(self.function, self.variables)

    def _latex(self, printer):
        under = " ".join(printer._print(v) for v in self.variables)
        body = printer._print(self.function)
        if self.function.is_Add:
            body = rf"\left({body}\right)"
        return rf"\sum_{{({under})}} {body}"


class IndexMatrix(Operation, Expr):
    """The matrix whose entry ``(r, c)`` is ``f`` with row index ``r`` and column index ``c``, from 1.

    Printed as the paper writes it, ``(e_{ijk} a_j)_{ik}``.
    """

    writes_out = True
    walked = True

    def __new__(cls, f, row, col, n=3, m=3):
        return Expr.__new__(cls, sympify(f), sympify(row), sympify(col), Integer(n), Integer(m))

    @property
    def free_symbols(self):
        return self.args[0].free_symbols - {self.args[1], self.args[2]}

    def doit(self, **hints):
        f, r, c, n, m = self.args
        f = f.doit(**hints) if hints.get("deep", True) else f
        return ImmutableMatrix(int(n), int(m), lambda a, b: f.xreplace({r: Integer(a + 1), c: Integer(b + 1)}))

    def _numeric(self, ev):
        f, r, c, n, m = self.args
        return np.asarray(ev.over(f, ((r, 1, int(n)), (c, 1, int(m))))).reshape(int(n), int(m))

    def _latex(self, printer):
        f, r, c = self.args[:3]
        return rf"\left({printer._print(f)}\right)_{{{printer._print(r)}{printer._print(c)}}}"
