r"""The one printer through which verified mathematics becomes LaTeX.

Explanation
===========
:func:`paper_latex` is the only way a checked SymPy object reaches a page.
Notation lives here: a leaf prints as the TeX it carries
(:func:`litproof.algebra.latex_of`: part of the leaf itself, so nothing global
is read and the output cannot depend on import order or on what was checked
before), unless the caller's ``symbol_names`` (LatexPrinter's own setting) names it;
our own operation classes through their ``_latex`` methods, and a handful of
SymPy classes through ``_print_<Class>`` overrides on :class:`PaperLatexPrinter`.
Terms print in the order the content wrote them (``order="none"``), so an
expression built with ``evaluate=False`` reads like the paper.

Examples
--------
>>> from litproof.algebra import vector, Cross
>>> a, b = vector("a", r"\mathbf{a}"), vector("b", r"\mathbf{b}")
>>> paper_latex(Cross(a, b))
'\\mathbf{a} \\times \\mathbf{b}'
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, ClassVar

from sympy import (
    Basic,
    Determinant,
    ImmutableMatrix,
    Inverse,
    KroneckerDelta,
    LeviCivita,
    MatMul,
    MatPow,
    MatrixSymbol,
    Mul,
    Pow,
    Rel,
    Transpose,
)
from sympy.printing.latex import LatexPrinter
from sympy.printing.precedence import PRECEDENCE
from sympy.tensor.array import NDimArray

from .algebra import Adj, Dims, Rank, Shape, VStack, component_latex, entry_pick, latex_of, prefix_latex, target_of

if TYPE_CHECKING:
    from sympy import Add, Indexed, Sum, Symbol, ZeroMatrix

#: Operators written before their operand, whose operand needs parentheses when more factors follow.
PREFIX = (Determinant, Adj, Rank)

__all__ = ["RELATIONS", "PaperLatexPrinter", "paper_latex", "relation_latex"]


class PaperLatexPrinter(LatexPrinter):
    """A LaTeX printer for the paper's notation."""

    _default_settings: ClassVar[dict[str, Any]] = {**LatexPrinter._default_settings, "order": "none", "mat_delim": "("}

    def _named(self, leaf: Basic) -> str | None:
        """Return a leaf's TeX: the caller's ``symbol_names`` (LatexPrinter's own setting) first, then its own."""
        names = self._settings["symbol_names"]
        return str(names[leaf]) if leaf in names else latex_of(leaf)

    def _print_Symbol(self, expr: Symbol, style: str = "plain") -> str:
        tex = self._named(expr)
        return tex if tex is not None else super()._print_Symbol(expr, style=style)

    def _print_MatrixSymbol(self, expr: MatrixSymbol) -> str:
        tex = self._named(expr)
        return tex if tex is not None else str(expr.name)

    def _operand(self, expr: Basic) -> str:
        """Print an operand of det, transpose or inverse, in parentheses only when needed."""
        return self.parenthesize(expr, PRECEDENCE["Pow"], strict=True)

    def _print_Determinant(self, expr: Determinant, followed: bool = False) -> str:
        if isinstance(expr.arg, ImmutableMatrix):
            rows = r" \\ ".join(" & ".join(self._print(x) for x in row) for row in expr.arg.tolist())
            return rf"\begin{{vmatrix}} {rows} \end{{vmatrix}}"
        return prefix_latex(self, r"\det", expr.arg, followed)

    def _factors(self, args: Sequence[Basic]) -> list[str]:
        """Print the factors of a product, each parenthesized by precedence.

        A prefix operator followed by more factors gets parentheses.
        """
        out = []
        for n, a in enumerate(args):
            if isinstance(a, PREFIX):
                out.append(self._print(a, followed=n < len(args) - 1))
            elif isinstance(a, Mul) and not isinstance(a, MatMul) and not a.could_extract_minus_sign():
                out.append(self._print(a))
            else:
                out.append(self.parenthesize(a, PRECEDENCE["Mul"], strict=False))
        return out

    def _print_MatMul(self, expr: MatMul) -> str:
        pick = entry_pick(expr)
        if pick is not None:  # e_r^T X e_c is the entry X_rc
            x, r, c = pick
            if isinstance(x, Transpose) and isinstance(x.arg, MatrixSymbol):  # entry (r, c) of X^T is X_cr
                x, r, c = x.arg, c, r
            if isinstance(x, MatrixSymbol):
                return component_latex(x, f"{r}{c}")
            return rf"\left({self._print(x)}\right)_{{{r}{c}}}"
        args = list(expr.args)
        if expr.could_extract_minus_sign() or args[0].could_extract_minus_sign():
            args = args[1:] if args[0] == -1 else [-args[0], *args[1:]]
            return "- " + " ".join(self._factors(args))
        return " ".join(self._factors(args))

    def _print_Mul(self, expr: Mul) -> str:
        args = list(expr.args)
        if not any(isinstance(a, PREFIX) for a in args[:-1]):
            return super()._print_Mul(expr)
        if expr.could_extract_minus_sign():
            return "- " + self._print(-expr)
        return " ".join(self._factors(args))

    def _print_Add(self, expr: Add, order: str | None = None) -> str:
        """Print a sum in the order it was built, never writing ``+ -``.

        When the first term has a minus sign, the first term without one moves to the front.
        """
        texts = []
        for term in self._as_ordered_terms(expr, order=order):
            tex = self._print(term)
            texts.append(rf"\left({tex}\right)" if self._needs_add_brackets(term) else tex)
        if len(texts) > 1 and texts[0].startswith("-"):
            lead = next((n for n, t in enumerate(texts) if not t.startswith("-")), None)
            if lead is not None:
                texts.insert(0, texts.pop(lead))
        out = texts[0]
        for tex in texts[1:]:
            out += " - " + tex[1:].lstrip() if tex.startswith("-") else " + " + tex
        return out

    def _print_Indexed(self, expr: Indexed) -> str:
        target = target_of(expr.base)
        index = "".join(self._print(i) for i in expr.indices)
        if isinstance(target, NDimArray):  # an array of symbols: its name, as declared
            return rf"{latex_of(expr.base) or str(expr.base.label)}_{{{index}}}"
        if target is not None and not isinstance(target, MatrixSymbol):
            return rf"\left({self._print(target)}\right)_{{{index}}}"
        return component_latex(target if target is not None else expr.base, index)

    def _needs_mul_brackets(self, expr: Basic, first: bool = False, last: bool = False) -> bool:
        # SymPy brackets any factor that contains a Mod; a Mod inside a subscript is unambiguous
        if isinstance(expr, (KroneckerDelta, LeviCivita)):
            return False
        return super()._needs_mul_brackets(expr, first=first, last=last)

    def _needs_add_brackets(self, expr: Basic) -> bool:
        if isinstance(expr, Mul) and all(isinstance(a, (KroneckerDelta, LeviCivita)) or a.is_Number for a in expr.args):
            return False
        return super()._needs_add_brackets(expr)

    def _print_ZeroMatrix(self, expr: ZeroMatrix) -> str:
        """Print a zero vector or matrix as a bold 0, and the 1 x 1 zero as the number 0."""
        return "0" if tuple(expr.shape) == (1, 1) else r"\mathbf{0}"

    def _print_Sum(self, expr: Sum) -> str:
        variables = [limit[0] for limit in expr.limits]
        under = _indices(self, variables)
        body = self._print(expr.function)
        if expr.function.is_Add:
            body = rf"\left({body}\right)"
        return rf"\sum_{{{under}}} {body}"

    def _print_Transpose(self, expr: Transpose) -> str:
        column = expr.arg
        if (
            isinstance(column, VStack)
            and len(column.blocks) > 3
            and not column._latex(self).startswith(r"\operatorname{vec}")
        ):
            if all(not hasattr(b, "shape") or tuple(b.shape) == (1, 1) for b in column.blocks):
                return column._row(self)  # the transpose of a long column of numbers is a row
        if isinstance(expr.arg, Inverse):
            return rf"{self._operand(expr.arg.arg)}^{{-T}}"
        return rf"{self._scripted(expr.arg)}^{{T}}"

    def _print_Inverse(self, expr: Inverse) -> str:
        if isinstance(expr.arg, Transpose):
            return rf"{self._operand(expr.arg.arg)}^{{-T}}"
        return rf"{self._scripted(expr.arg)}^{{-1}}"

    def _scripted(self, expr: Basic) -> str:
        """Print an operand that will carry a superscript, in parentheses if it has one already."""
        if isinstance(expr, (Transpose, Inverse, MatPow, Pow)):
            return rf"\left({self._print(expr)}\right)"
        return self._operand(expr)

    def _print_LeviCivita(self, expr: LeviCivita, exp: str | None = None) -> str:
        indices = _indices(self, expr.args)
        tex = rf"e_{{{indices}}}"
        return rf"{tex}^{{{exp}}}" if exp else tex

    def _print_KroneckerDelta(self, expr: KroneckerDelta, exp: str | None = None) -> str:
        indices = _indices(self, expr.args)
        tex = rf"\delta_{{{indices}}}"
        return rf"{tex}^{{{exp}}}" if exp else tex


def _indices(printer: PaperLatexPrinter, args: Sequence[Basic]) -> str:
    r"""Print a run of indices: ``ijk``, ``\gamma k`` (a space after a command), or with commas when one is compound."""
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


def paper_latex(expr: Basic, **settings: Any) -> str:
    """Return the paper-style LaTeX for a SymPy object."""
    if isinstance(expr, Rel):
        return relation_latex(expr.lhs, expr.rel_op if expr.rel_op != "==" else "=", expr.rhs, **settings)
    return PaperLatexPrinter(settings).doprint(expr)


def relation_latex(lhs: Basic, op: str, rhs: Basic, **settings: Any) -> str:
    """Return ``lhs op rhs`` in LaTeX, with ``op`` one of ``= != <= < >= >``."""
    if isinstance(lhs, Shape) and isinstance(rhs, Dims):
        op = {"=": "in", "!=": "notin"}[op]
    return f"{paper_latex(lhs, **settings)} {RELATIONS[op]} {paper_latex(rhs, **settings)}"
