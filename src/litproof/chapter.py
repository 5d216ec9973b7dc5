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

Each method takes what its item is made of positionally and the item's other
fields by keyword; one helper, :meth:`Chapter._register`, turns them into the
frozen item of :mod:`litproof.model`, with the file and line of the call. The
fields are listed once, by the item's dataclass: an unknown one is a located
error with the nearest names (``hypothesis=``: did you mean hypotheses?). Nothing global
remembers a chapter: the library finds it in the module that holds it.
"""

from __future__ import annotations

import difflib
import sys
from collections.abc import Callable, Iterable
from dataclasses import fields
from pathlib import Path
from typing import Any

from sympy import Basic, sympify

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

    def _register(self, kind: type[Item], **given: Any) -> Any:
        """Build a ``kind`` from a registering method's arguments, add it, return it: the one registration helper.

        The fields are the frozen item's own (:mod:`litproof.model`), and nowhere
        else: a field the item does not have is a located error with the nearest
        names, and so is one it needs and was not given. ``where`` (a dict) becomes
        its pairs, the fields of :data:`_TUPLES` tuples, those of
        :data:`_EXPRESSIONS` SymPy objects; the source is the line that called the
        registering method.
        """
        source = caller_source(3)
        allowed = sorted(f.name for f in fields(kind) if f.init and f.name not in ("chapter", "source"))
        what = f"{source}: {kind.__name__.lower()} {given.get('id')!r}"
        for key in given:
            if key not in allowed:
                near = difflib.get_close_matches(key, allowed, n=2, cutoff=0.6)
                hint = f"did you mean {', '.join(near)}?" if near else f"its fields are {', '.join(allowed)}"
                raise LibraryError(f"{what} has no field {key!r}; {hint}")
        values: dict[str, Any] = {}
        for key, value in given.items():
            if key == "where":
                value = tuple((value or {}).items())
            elif key in _TUPLES:
                value = tuple(value)
            elif key in _EXPRESSIONS:
                value = sympify(value)
            values[key] = value
        try:
            item = kind(chapter=self.id, source=source, **values)
        except TypeError as exc:  # a field it needs: "missing 1 required keyword-only argument: 'name'"
            raise LibraryError(f"{what}: {str(exc).split('__init__() ', 1)[-1]}") from None
        if item.id in self.items:
            raise LibraryError(
                f"{item.source}: duplicate id {item.id!r} in chapter {self.id!r} (also at {self.items[item.id].source})"
            )
        self.items[item.id] = item
        return item

    # Each method takes what its item is made of positionally, and its other fields (those of the item's class
    # in litproof.model: name=, hypotheses=, label=, doc=, ...) by keyword, checked by _register.

    def variable(self, id: str, symbol: Basic, **given: Any) -> Basic:
        """Register a free symbol of the vocabulary and return it (fields: :class:`~litproof.model.Definition`)."""
        return self._register(Definition, id=id, symbol=symbol, **given).symbol

    def define(self, id: str, symbol: Basic, expr: Basic, **given: Any) -> Basic:
        """Register ``symbol := expr`` and return the symbol (the fields of a :class:`~litproof.model.Definition`)."""
        return self._register(Definition, id=id, symbol=symbol, expr=expr, **given).symbol

    def claim(self, id: str, statement: Relation, **given: Any) -> Claim:
        """Register the claim ``statement`` and return it (the fields of a :class:`~litproof.model.Claim`).

        ``hypotheses=[ne(x), ...]``, ``where={symbol: value}``, ``keep``, ``ranges``,
        ``permutations``, ``label``, ``as_printed``/``corrects``, ``expect="REFUTED"``, ``doc``.
        """
        return self._register(Claim, id=id, statement=statement, **given)

    def derivation(self, id: str, start: Basic, steps: Iterable[Step], **given: Any) -> Derivation:
        """Register the chain ``start = steps[0].expr = ...`` and return it (fields: a model.Derivation's)."""
        return self._register(Derivation, id=id, start=start, steps=steps, **given)

    def figure(self, id: str, draw: Callable[[Path], None], **given: Any) -> Figure:
        """Register a figure drawn by ``draw(path)`` and return it (the fields of a :class:`~litproof.model.Figure`)."""
        return self._register(Figure, id=id, draw=draw, **given)

    def departure(self, id: str, **given: Any) -> Departure:
        """Register a departure from the printed text and return it (:class:`~litproof.model.Departure`).

        ``title``, ``printed``, ``used`` and ``why`` are needed; ``name`` defaults to the id in
        snake case, ``section`` to this chapter.
        """
        missing = [k for k in ("title", "printed", "used", "why") if k not in given]
        if missing:
            raise LibraryError(f"{caller_source(2)}: departure {id!r} needs {', '.join(f'{k}=' for k in missing)}")
        given["name"] = given.get("name") or id.replace("-", "_")
        given["section"] = given.get("section") or self.id
        return self._register(Departure, id=id, **given)
