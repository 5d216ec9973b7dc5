"""Exact values at points: an expression compiled once to Python over SymPy's own numbers.

Explanation
===========
Sampling asks for the exact value of the same sides and hypotheses at
hundreds of rational points. ``e.xreplace(point)`` rebuilds the whole tree at
every point, flattening and sorting each ``Add`` and ``Mul`` again.
:func:`compiled` writes ``e`` once as a Python expression whose operations are
SymPy's own number arithmetic (``Rational.__add__``, ``Pow``, ``cos``, ...), so
a value costs one pass of number operations.

The value is the one ``xreplace`` gives: exact rational arithmetic does not
depend on the order of the operations, and SymPy's numbers treat division by
zero as ``xreplace`` does (``1/0`` is ``zoo``, ``0*zoo`` is ``nan``). A test
compares the two at many points, undefined ones included. Two differences, both
on the side of evaluating: a part written with ``evaluate=False`` (``cos(pi,
evaluate=False)``) is evaluated here, and a value that is not a number (``f(1)``
of an undefined ``f``) comes back uncancelled, so :func:`~.sampling.value_at`
cancels it as it cancels what ``xreplace`` gives. An expression with
anything but numbers, symbols of the point, ``Add``, ``Mul``, ``Pow`` and
applied functions is not compiled: :func:`compiled` returns None and the
caller substitutes as before.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence

from sympy import Add, Basic, Function, Mul, Number, NumberSymbol, Pow, S, Symbol
from sympy.core.numbers import ImaginaryUnit

__all__ = ["compiled"]

_Value = Callable[[Sequence[Basic]], Basic]


class _NotCompiled(Exception):
    """A node this compiler does not write."""


class _Compiler:
    def __init__(self, symbols: Sequence[Symbol]) -> None:
        self.args = {s: f"a[{n}]" for n, s in enumerate(symbols)}
        self.constants: dict[str, object] = {}
        self.names: dict[int, str] = {}  # a constant or function, by id, once
        self.lines: list[str] = []
        self.shared: dict[int, str] = {}  # a subexpression seen before: its local name

    def constant(self, value: object) -> str:
        key = id(value)
        if key not in self.names:
            name = f"c{len(self.names)}"
            self.names[key], self.constants[name] = name, value
        return self.names[key]

    def write(self, e: Basic) -> str:
        if e in self.args:
            return self.args[e]
        if isinstance(e, (Number, NumberSymbol, ImaginaryUnit)):
            return self.constant(e)
        key = id(e)
        if key in self.shared:
            return self.shared[key]
        if isinstance(e, Add):
            text = "(" + " + ".join(self.write(a) for a in e.args) + ")"
        elif isinstance(e, Mul):
            text = "(" + " * ".join(self.write(a) for a in e.args) + ")"
        elif isinstance(e, Pow):
            text = f"{self.constant(Pow)}({self.write(e.base)}, {self.write(e.exp)})"
        elif isinstance(e, Function) and e.args:
            text = f"{self.constant(e.func)}({', '.join(self.write(a) for a in e.args)})"
        else:
            raise _NotCompiled(e)
        name = f"t{len(self.lines)}"
        self.lines.append(f"    {name} = {text}")
        self.shared[key] = name
        return name


@functools.lru_cache(maxsize=512)
def compiled(e: Basic, symbols: tuple[Symbol, ...]) -> _Value | None:
    """Return ``f`` with ``f([v_1, ...]) == e.xreplace({s_1: v_1, ...})`` for numbers ``v_i``, or None.

    Examples
    --------
    >>> from sympy import Rational, symbols
    >>> x, y = symbols("x y")
    >>> f = compiled(1 / (x - y) + x**2, (x, y))
    >>> f([Rational(1, 2), Rational(1, 3)])
    25/4
    >>> f([Rational(1), Rational(1)])
    zoo
    """
    if not e.free_symbols <= set(symbols):
        return None
    compiler = _Compiler(symbols)
    try:
        result = compiler.write(e)
    except (_NotCompiled, RecursionError):
        return None
    # each intermediate is named once: a subexpression shared in the tree is computed once
    source = "def value(a):\n" + "\n".join(compiler.lines) + f"\n    return {result}\n"
    namespace: dict[str, object] = {**compiler.constants, "S": S}
    exec(compile(source, "<litproof.decide.substitute>", "exec"), namespace)
    value = namespace["value"]
    assert callable(value)
    return value
