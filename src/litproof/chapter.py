"""The authoring API: a :class:`Chapter` and the items a content module registers on it.

Explanation
===========
A content module creates a :class:`Chapter` and registers items on it:

* :meth:`Chapter.variable` -- a free symbol of the vocabulary;
* :meth:`Chapter.define` -- a symbol and the expression that defines it;
* :meth:`Chapter.claim` -- a statement ``lhs op rhs`` under explicit hypotheses;
* :meth:`Chapter.derivation` -- a chain of expressions, each step with its reason;
* :meth:`Chapter.figure` -- a picture drawn from the chapter's own definitions;
* :meth:`Chapter.departure` -- a place where the notes depart from the printed text.

Each method names its parameters for the author (and the type checker); one
helper, :meth:`Chapter._register`, turns them into the frozen item of
:mod:`litproof.model`, with the file and line of the call. Nothing global
remembers a chapter: the library finds it in the module that holds it.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterable
from dataclasses import fields
from pathlib import Path
from typing import Any

from sympy import Basic, Symbol, sympify

from .model import Claim, Definition, Departure, Derivation, Figure, Item, LibraryError, Relation, Step, caller_source

__all__ = ["CHAPTERS", "Chapter", "chapters_of"]

#: the name under which a content module holds every chapter it created (:func:`chapters_of` reads it)
CHAPTERS = "__litproof_chapters__"

#: the fields an author may give as any iterable, kept as tuples (the items are frozen)
_TUPLES = frozenset({"hypotheses", "keep", "ranges", "permutations", "steps", "uses"})
#: the fields that are SymPy expressions, sympified
_EXPRESSIONS = frozenset({"expr", "start"})


def chapters_of(module: Any) -> list[Chapter]:
    """Return the chapters ``module`` created, in order: those it holds, and those whose name it later rebound."""
    held = [v for v in vars(module).values() if isinstance(v, Chapter)]
    out = [c for c in vars(module).get(CHAPTERS, []) if isinstance(c, Chapter)]
    return out + [c for c in held if c not in out]


class Chapter:
    """The items of one content module, in the order they were registered."""

    def __init__(self, id: str) -> None:
        self.id = id
        self.items: dict[str, Item] = {}
        creator = sys._getframe(1).f_globals
        self.module = creator.get("__name__", "")
        # the module that creates a chapter holds it, even once its name is rebound; nothing global does, so a
        # re-import (mkdocs serve) starts from a fresh module with no chapters
        creator.setdefault(CHAPTERS, []).append(self)

    def replacing(self, item: Item) -> Chapter:
        """Return a copy of this chapter in which ``item`` replaces the item of the same id (no module holds it)."""
        copy = object.__new__(Chapter)
        copy.id, copy.module = self.id, self.module
        copy.items = {k: (item if k == item.id else v) for k, v in self.items.items()}
        return copy

    def _register(self, kind: type[Item], given: dict[str, Any]) -> Any:
        """Build a ``kind`` from a registering method's own arguments (its ``locals()``), add it, return it.

        ``where`` (a dict) becomes its pairs, the fields of :data:`_TUPLES` tuples,
        those of :data:`_EXPRESSIONS` SymPy objects; the source is the line that
        called the registering method.
        """
        names = {f.name for f in fields(kind)}
        values: dict[str, Any] = {}
        for key, value in given.items():
            if key not in names:
                continue
            if key == "where":
                value = tuple((value or {}).items())
            elif key in _TUPLES:
                value = tuple(value)
            elif key in _EXPRESSIONS:
                value = sympify(value)
            values[key] = value
        item = kind(chapter=self.id, source=caller_source(3), **values)
        if item.id in self.items:
            raise LibraryError(
                f"{item.source}: duplicate id {item.id!r} in chapter {self.id!r} (also at {self.items[item.id].source})"
            )
        self.items[item.id] = item
        return item

    def variable(
        self,
        id: str,
        symbol: Basic,
        *,
        name: str,
        hypotheses: Iterable[Relation] = (),
        label: str | None = None,
        doc: str | None = None,
    ) -> Basic:
        """Register a free symbol of the vocabulary and return it."""
        return self._register(Definition, locals()).symbol

    def define(
        self,
        id: str,
        symbol: Basic,
        expr: Basic,
        *,
        name: str,
        hypotheses: Iterable[Relation] = (),
        label: str | None = None,
        doc: str | None = None,
    ) -> Basic:
        """Register ``symbol := expr`` and return the symbol."""
        return self._register(Definition, locals()).symbol

    def claim(
        self,
        id: str,
        statement: Relation,
        *,
        name: str,
        hypotheses: Iterable[Relation] = (),
        where: dict[Basic, Basic] | None = None,
        keep: Iterable[Basic] = (),
        ranges: Iterable[tuple[Symbol, int, int]] = (),
        permutations: Iterable[Symbol] = (),
        label: str | None = None,
        as_printed: bool = False,
        corrects: str | None = None,
        expect: str | None = None,
        doc: str | None = None,
    ) -> Claim:
        """Register the claim ``statement`` under ``hypotheses`` and return it."""
        return self._register(Claim, locals())

    def derivation(
        self,
        id: str,
        start: Basic,
        steps: Iterable[Step],
        *,
        name: str,
        hypotheses: Iterable[Relation] = (),
        where: dict[Basic, Basic] | None = None,
        ranges: Iterable[tuple[Symbol, int, int]] = (),
        label: str | None = None,
        as_printed: bool = False,
        corrects: str | None = None,
        doc: str | None = None,
    ) -> Derivation:
        """Register a chain ``start = steps[0].expr = ...`` and return it."""
        return self._register(Derivation, locals())

    def figure(
        self,
        id: str,
        draw: Callable[[Path], None],
        *,
        name: str,
        uses: Iterable[str] = (),
        label: str | None = None,
        doc: str | None = None,
    ) -> Figure:
        """Register a figure drawn by ``draw(path)`` and return it."""
        return self._register(Figure, locals())

    def departure(
        self,
        id: str,
        *,
        title: str,
        printed: Any,
        used: Any,
        why: str,
        section: str | None = None,
        uses: Iterable[str] = (),
        name: str | None = None,
        label: str | None = None,
    ) -> Departure:
        """Register a departure from the printed text and return it (:class:`~litproof.model.Departure`).

        ``name`` defaults to the id in snake case, ``section`` to this chapter.
        """
        name, section = name or id.replace("-", "_"), section or self.id
        return self._register(Departure, locals())
