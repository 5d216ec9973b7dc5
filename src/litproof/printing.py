"""The one printer through which verified mathematics becomes LaTeX.

Explanation
===========
:func:`paper_latex` is the only way a checked SymPy object reaches a page.
Notation lives here: leaves print through :data:`litproof.algebra.NOTATION`,
our own operation classes through their ``_latex`` methods, and a handful of
SymPy classes through ``_print_<Class>`` overrides on :class:`PaperLatexPrinter`.
Terms print in the order the content wrote them (``order="none"``), so an
expression built with ``evaluate=False`` reads like the paper.

Examples
========
>>> from litproof.algebra import vector, Cross
>>> a, b = vector("a", r"\\mathbf{a}"), vector("b", r"\\mathbf{b}")
>>> paper_latex(Cross(a, b))
'\\\\mathbf{a} \\\\times \\\\mathbf{b}'
"""

from __future__ import annotations

import re

from sympy import Basic, ImmutableMatrix, Inverse, KroneckerDelta, LeviCivita, MatPow, MatrixSymbol, Mul, Pow, Rel, Transpose
from sympy.printing.latex import LatexPrinter
from sympy.printing.precedence import PRECEDENCE
from sympy.tensor.array import NDimArray

from .algebra import INDEXED, NOTATION, Dims, Shape, component_latex

__all__ = ["RELATIONS", "PaperLatexPrinter", "paper_latex", "relation_latex"]


class PaperLatexPrinter(LatexPrinter):
    """A LaTeX printer for the paper's notation."""

    _default_settings = {**LatexPrinter._default_settings, "order": "none", "mat_delim": "("}

    def _print_Symbol(self, expr, style="plain"):
        if expr.name in NOTATION:
            return NOTATION[expr.name]
        return super()._print_Symbol(expr, style=style)

    def _print_MatrixSymbol(self, expr):
        return NOTATION.get(expr.name, expr.name)

    def _operand(self, expr) -> str:
        """Print an operand of det, transpose or inverse, in parentheses only when needed."""
        return self.parenthesize(expr, PRECEDENCE["Pow"], strict=True)

    def _print_Determinant(self, expr):
        if isinstance(expr.arg, ImmutableMatrix):
            rows = r" \\ ".join(" & ".join(self._print(x) for x in row) for row in expr.arg.tolist())
            return rf"\begin{{vmatrix}} {rows} \end{{vmatrix}}"
        return rf"\det {self._operand(expr.arg)}"

    def _print_Indexed(self, expr):
        target = INDEXED.get(expr.base)
        index = "".join(self._print(i) for i in expr.indices)
        if isinstance(target, NDimArray):  # an array of symbols: its name, as NOTATION gives it
            return rf"{NOTATION.get(str(expr.base.label), str(expr.base.label))}_{{{index}}}"
        if target is not None and not isinstance(target, MatrixSymbol):
            return rf"\left({self._print(target)}\right)_{{{index}}}"
        name = target.name if target is not None else str(expr.base.label)
        return component_latex(name, index)

    def _needs_mul_brackets(self, expr, first=False, last=False) -> bool:
        # SymPy brackets any factor that contains a Mod; a Mod inside a subscript is unambiguous
        if isinstance(expr, (KroneckerDelta, LeviCivita)):
            return False
        return super()._needs_mul_brackets(expr, first=first, last=last)

    def _needs_add_brackets(self, expr) -> bool:
        if isinstance(expr, Mul) and all(isinstance(a, (KroneckerDelta, LeviCivita)) or a.is_Number for a in expr.args):
            return False
        return super()._needs_add_brackets(expr)

    def _print_ZeroMatrix(self, expr):
        return "0"

    def _print_Sum(self, expr):
        variables = [limit[0] for limit in expr.limits]
        under = _indices(self, variables)
        body = self._print(expr.function)
        if expr.function.is_Add:
            body = rf"\left({body}\right)"
        return rf"\sum_{{{under}}} {body}"

    def _print_Transpose(self, expr):
        if isinstance(expr.arg, Inverse):
            return rf"{self._operand(expr.arg.arg)}^{{-T}}"
        return rf"{self._scripted(expr.arg)}^{{T}}"

    def _print_Inverse(self, expr):
        if isinstance(expr.arg, Transpose):
            return rf"{self._operand(expr.arg.arg)}^{{-T}}"
        return rf"{self._scripted(expr.arg)}^{{-1}}"

    def _scripted(self, expr) -> str:
        """Print an operand that will carry a superscript, in parentheses if it has one already."""
        if isinstance(expr, (Transpose, Inverse, MatPow, Pow)):
            return rf"\left({self._print(expr)}\right)"
        return self._operand(expr)

    def _print_LeviCivita(self, expr, exp=None):
        indices = _indices(self, expr.args)
        tex = rf"e_{{{indices}}}"
        return rf"{tex}^{{{exp}}}" if exp else tex

    def _print_KroneckerDelta(self, expr, exp=None):
        indices = _indices(self, expr.args)
        tex = rf"\delta_{{{indices}}}"
        return rf"{tex}^{{{exp}}}" if exp else tex


def _indices(printer, args) -> str:
    """Print a run of indices: ``ijk``, ``\\gamma k`` (a space after a command), or with commas when one is compound."""
    if not all(a.is_Symbol or a.is_Integer for a in args):
        return ", ".join(printer._print(a) for a in args)
    out: list[str] = []
    for a in args:
        tex = printer._print(a)
        if out and re.fullmatch(r"\\[A-Za-z]+", out[-1]) and tex[:1].isalpha():
            out.append(" ")
        out.append(tex)
    return "".join(out)


RELATIONS = {"in": r"\in", "notin": r"\notin", "=": "=", "!=": r"\neq", "<=": r"\le", "<": "<", ">=": r"\ge", ">": ">"}


def paper_latex(expr: Basic, **settings) -> str:
    """Return the paper-style LaTeX for a SymPy object."""
    if isinstance(expr, Rel):
        return relation_latex(expr.lhs, expr.rel_op if expr.rel_op != "==" else "=", expr.rhs, **settings)
    return PaperLatexPrinter(settings).doprint(expr)


def relation_latex(lhs: Basic, op: str, rhs: Basic, **settings) -> str:
    """Return ``lhs op rhs`` in LaTeX, with ``op`` one of ``= != <= < >= >``."""
    if isinstance(lhs, Shape) and isinstance(rhs, Dims):
        op = {"=": "in", "!=": "notin"}[op]
    return f"{paper_latex(lhs, **settings)} {RELATIONS[op]} {paper_latex(rhs, **settings)}"
