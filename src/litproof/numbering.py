"""The paper's numbering: what a label may be, and the reading table's rows with their lines.

Explanation
===========
A label is one of the paper's equation numbers, written as the paper prints
it in parentheses, with at most two documented suffixes:

* a letter, ``(6a)``, ``(a.15d)``: a further statement the notes read off the
  same numbered display (its second line, a size, a step). The letters of one
  number run ``a, b, c, ...`` without a gap, so a mistyped letter that matches
  no other label (``(1f)`` where ``(1e)`` was meant) leaves a gap and is caught;
* ``", as printed"``, ``(21), as printed``: the statement or definition exactly
  as the paper prints it, kept beside the corrected one, which carries the same
  number without the suffix.

The paper's numbers are a closed list: they are the ``eq`` fields of the
content's reading table (``reading.yaml`` beside the content package's
``__init__.py``), one row for each number the paper prints. The functions here
take the library's items as they are (anything with ``id``, ``label``,
``chapter``, ``corrects`` and ``source``) and return located messages;
:meth:`~litproof.library.Library.from_package` raises on them.

Examples
--------
>>> parse_label("(a.15d)")
Label(number='(a.15)', letter='d', printed=False)
>>> parse_label("(21), as printed")
Label(number='(21)', letter='', printed=True)
>>> parse_label("eq. 7") is None
True
>>> suffix_gaps({"(1)": ["", "a", "b", "d"]})
{'(1)': ('c', 'd')}
"""

from __future__ import annotations

import difflib
import re
from pathlib import Path
from typing import Any, NamedTuple

import yaml

__all__ = [
    "LABEL_GRAMMAR",
    "READING_FILE",
    "Label",
    "departure_problems",
    "label_problems",
    "package_verdict_problems",
    "parse_label",
    "reading_problems",
    "reading_rows",
    "reading_table",
    "suffix_gaps",
    "verdict_problems",
]

#: A label: a number in parentheses ending in a digit (``(7)``, ``(a.15)``), a letter or not, ", as printed" or not.
LABEL_GRAMMAR = re.compile(r"\((?P<number>[^()\s]*\d)(?P<letter>[a-z]?)\)(?P<printed>, as printed)?")

#: The reading table's file name, beside the content package's ``__init__.py``.
READING_FILE = "reading.yaml"


class Label(NamedTuple):
    """A parsed label: the paper's number (with its parentheses), its letter, and whether it says "as printed"."""

    number: str
    letter: str
    printed: bool

    @property
    def stem(self) -> str:
        """The label without ", as printed": ``(6g)`` for ``(6g), as printed``."""
        return f"{self.number[:-1]}{self.letter})"


def parse_label(label: str) -> Label | None:
    """Return the parts of ``label``, or None when it is not of the documented form."""
    m = LABEL_GRAMMAR.fullmatch(label)
    if m is None:
        return None
    return Label(f"({m['number']})", m["letter"], bool(m["printed"]))


def suffix_gaps(letters: dict[str, list[str]]) -> dict[str, tuple[str, str]]:
    """Return, per number, the first letter missing from its run ``a, b, ...`` and the letter after the gap."""
    out = {}
    for number, used in letters.items():
        have = sorted({x for x in used if x})
        for n, letter in enumerate(have):
            expected = chr(ord("a") + n)
            if letter != expected:
                out[number] = (expected, letter)
                break
    return out


class _LineLoader(yaml.SafeLoader):
    """A safe loader that records the line of every mapping (a row of the table) as ``__line__``."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        mapping = super().construct_mapping(node, deep=deep)
        mapping["__line__"] = node.start_mark.line + 1
        return mapping


def reading_rows(path: Path) -> list[dict[str, Any]]:
    """Return the rows of a reading table, each with the ``__line__`` it starts on (1-based)."""
    rows = yaml.load(path.read_text(encoding="utf-8"), Loader=_LineLoader) or []
    if not isinstance(rows, list) or not all(isinstance(r, dict) for r in rows):
        raise ValueError(f"{path}:1: the reading table is a list of rows")
    return rows


def _grammar_problem(item: Any) -> str:
    return (
        f"{item.source}: {item.id}: the label {item.label!r} is not one of the paper's numbers: write it as the "
        "paper prints it, '(7)' or '(a.15)', with at most a letter after it, '(7a)', or ', as printed' for the "
        "statement as printed, '(7), as printed'"
    )


def label_problems(items: list[Any]) -> list[str]:
    """Return what is wrong with the labels alone, each at its item's file and line.

    A label follows :data:`LABEL_GRAMMAR`; two items never share one; the letters
    of a number run ``a, b, c, ...`` with no gap; an ", as printed" label has a
    corrected twin with the bare label; a statement kept as printed and the claim
    it ``corrects`` carry the same number.
    """
    out: list[str] = []
    by_label: dict[str, Any] = {}
    letters: dict[str, list[str]] = {}
    parsed: dict[str, Label] = {}
    for item in (i for i in items if i.label):
        label = parse_label(item.label)
        if label is None:
            out.append(_grammar_problem(item))
            continue
        parsed[item.id] = label
        other = by_label.setdefault(item.label, item)
        if other is not item:
            out.append(
                f"{item.source}: {item.id} carries the label {item.label}, like {other.id} at {other.source}; "
                "one paper label, one statement (give one of them a letter, or no label)"
            )
        letters.setdefault(label.number, []).append(label.letter)
    for number, (missing, found) in suffix_gaps(letters).items():
        head = number[:-1]
        item = next(i for i in items if i.id in parsed and parsed[i.id][:2] == (number, found))
        out.append(
            f"{item.source}: {item.id}: the label {head}{found}) skips {head}{missing}): the letters after "
            f"{number} run a, b, c, ... without a gap; did you mean {head}{missing})?"
        )
    for item in (i for i in items if i.label and i.expect not in (None, "DEFINED")):
        if not (item.as_printed and item.expect == "REFUTED"):
            out.append(
                f"{item.source}: {item.id} carries the paper's label {item.label} but expect={item.expect!r}: a paper "
                "label names a statement the notes check as it reads; keep a statement the paper prints wrong with "
                "as_printed=True and a label ', as printed' beside its correction, and give a witness refuted on "
                "purpose (expect=) no label"
            )
    by_id = {i.id: i for i in items}
    for item in (i for i in items if i.id in parsed):
        label = parsed[item.id]
        if label.printed and label.stem not in by_label:
            out.append(
                f"{item.source}: {item.id}: the label {item.label} has no corrected statement labelled "
                f"{label.stem}; label the corrected one {label.stem}"
            )
        target = by_id.get(item.corrects) if item.corrects else None
        theirs = parsed.get(target.id) if target is not None else None
        if target is not None and theirs is not None and theirs.stem != label.stem:
            out.append(
                f"{item.source}: {item.id} is labelled {item.label} but corrects {target.id}, labelled "
                f"{target.label} at {target.source}; a correction is of the same statement: one number"
            )
    return out


def _eq_rows(rows: list[dict[str, Any]], table: str) -> tuple[dict[str, dict[str, Any]], list[str]]:
    """Return the rows with an ``eq`` by number (the paper's numbers), and what is wrong with the ``eq`` fields."""
    numbers: dict[str, dict[str, Any]] = {}
    out = []
    for row in (r for r in rows if "eq" in r):
        where, eq = f"{table}:{row['__line__']}", str(row["eq"])
        label = parse_label(eq)
        if label is None or label.letter or label.printed:
            out.append(f"{where}: eq {eq!r} is not one of the paper's numbers as printed, such as '(7)'")
        elif eq in numbers:
            out.append(f"{where}: a second row for {eq} (the first is at {table}:{numbers[eq]['__line__']})")
        else:
            numbers[eq] = row
    return numbers, out


def _row_problems(items: dict[str, Any], eq: str, row: dict[str, Any], table: str) -> list[str]:
    """Return what is wrong with a row with an ``eq``: no id labelled so, or an id of another number and section."""
    where, section = f"{table}:{row['__line__']}", row.get("section")
    named = [items[i] for i in row.get("ids") or [] if i in items]
    out = []
    if not any(i.label == eq for i in named):
        listed = ", ".join(f"{i.id} (labelled {i.label or 'nothing'})" for i in named) or "no item at all"
        out.append(f"{where}: the row for {eq} names no item labelled {eq}: {listed}")
    for item in named:
        label = parse_label(item.label) if item.label else None
        if (label is None or label.number != eq) and item.chapter != section:
            out.append(
                f"{where}: the row for {eq} (section {section}) names {item.id}, labelled {item.label or 'nothing'}, "
                f"of chapter {item.chapter} at {item.source}: neither its number nor its section"
            )
    return out


def reading_problems(items: dict[str, Any], rows: list[dict[str, Any]], table: str) -> list[str]:
    """Return what breaks the paper's numbering against its reading table, each at its file and line.

    * The ``eq`` fields are the paper's numbers, a closed list: every ``eq`` is a
      bare number, once, and every label's number is one of them.
    * A row with an ``eq`` is about that number: an id it names carries it as its
      label, and each id carries it (a letter after it too) or is of the row's
      section (the chapter that retells it).
    * An item labelled with a bare number is named in that number's row; so is
      one with a letter, when it is named in rows with an ``eq`` at all.
    * A statement kept as printed and the claim it corrects share a row.
    """
    numbers, out = _eq_rows(rows, table)
    for eq, row in numbers.items():
        out += _row_problems(items, eq, row, table)
    named: dict[str, list[dict[str, Any]]] = {}
    for row in rows:
        for id in row.get("ids") or []:
            named.setdefault(str(id), []).append(row)
    closed = f"its numbers are the eq rows of {table}: " + ", ".join(numbers)
    for item in items.values():
        label = parse_label(item.label) if item.label else None
        if label is None:
            continue
        if label.number not in numbers:
            near = difflib.get_close_matches(label.number, list(numbers), n=2)
            hint = f"; did you mean {' or '.join(near)}?" if near else ""
            out.append(
                f"{item.source}: {item.id}: the label {item.label}: the paper prints no number {label.number} "
                f"({closed}){hint}"
            )
            continue
        own, in_rows = numbers[label.number], [r for r in named.get(item.id, []) if "eq" in r]
        if (in_rows or not (label.letter or label.printed)) and own not in in_rows:
            out.append(
                f"{item.source}: {item.id} is labelled {item.label}, but the reading table's row for "
                f"{label.number} ({table}:{own['__line__']}) does not name it; it names "
                + (", ".join(str(i) for i in own.get("ids") or []) or "nothing")
            )
    for item in items.values():
        if item.corrects in items and not any(item.corrects in (r.get("ids") or []) for r in named.get(item.id, [])):
            out.append(
                f"{item.source}: {item.id} corrects {item.corrects}, but no row of {table} names both: "
                "a correction is of the same sentence of the paper; name both in its row"
            )
    return out


def reading_table(package: str) -> Path | None:
    """Return the reading table beside the content package's ``__init__.py``, or None when it has none."""
    import importlib

    root = importlib.import_module(package)
    table = Path(str(root.__file__)).parent / READING_FILE if getattr(root, "__file__", None) else None
    return table if table is not None and table.is_file() else None


def _is_witness(item: Any) -> bool:
    """Say whether ``item`` is a claim refuted on purpose: no paper label, not as printed, ``expect="REFUTED"``."""
    return not item.label and not item.as_printed and item.expect == "REFUTED"


def verdict_problems(
    items: dict[str, Any], rows: list[dict[str, Any]], verdicts: dict[str, str], table: str
) -> list[str]:
    """Return the reading table's rows whose status the computed verdicts contradict, each at its line.

    A row with status ``checked`` says the paper's sentence holds as printed: every
    item it names must be PROVED (or DEFINED); the one exception is a witness
    refuted on purpose (:func:`_is_witness`), which shows a hypothesis is needed.
    In any row, a labelled statement that is not kept as printed must be PROVED:
    a paper number on a refuted claim says the paper is wrong with no correction.
    ``verdicts`` maps ids to the verdict words of this run (ids it lacks are skipped).
    """
    out = []
    for row in rows:
        where, status = f"{table}:{row.get('__line__', 0)}", row.get("status")
        for id in (str(i) for i in row.get("ids") or []):
            item, verdict = items.get(id), verdicts.get(id)
            if item is None or verdict is None or verdict in ("PROVED", "DEFINED"):
                continue
            labelled = f", labelled {item.label}," if item.label else ""
            if status == "checked" and not _is_witness(item):
                out.append(
                    f"{where}: the row at {row.get('at', '?')!r} has status checked, but {id}{labelled} "
                    f"({item.source}) is {verdict}: a checked row names only statements that hold (status "
                    "corrected names the statement kept as printed and its correction)"
                )
            elif item.label and not item.as_printed:
                out.append(
                    f"{where}: {id}{labelled} ({item.source}) is {verdict}: a paper label on a statement that "
                    "does not hold; keep it as printed (as_printed=True, label ', as printed') beside its correction"
                )
    return out


def package_verdict_problems(package: str, items: dict[str, Any], verdicts: dict[str, str]) -> list[str]:
    """Return :func:`verdict_problems` for the reading table of ``package`` (none when it has no table)."""
    table = reading_table(package)
    if table is None:
        return []
    try:
        name = str(table.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        name = str(table)
    return verdict_problems(items, reading_rows(table), verdicts, name)


def _leaves(item: Any) -> set[Any]:
    """Return the free symbols of what ``item`` states: its statement, expression, steps, printed and used forms."""
    out: set[Any] = set()
    for attr in ("statement", "expr", "printed", "used", "start", "symbol"):
        value = getattr(item, attr, None)
        for part in (getattr(value, "lhs", None), getattr(value, "rhs", None), value):
            out |= set(getattr(part, "free_symbols", ()) or ())
    for step in getattr(item, "steps", ()) or ():
        out |= set(getattr(step.expr, "free_symbols", ()) or ())
    return out


def departure_problems(items: dict[str, Any], dependencies: Any) -> list[str]:
    """Return each id of a departure's ``uses`` that is about something else, at the departure's file and line.

    The items a departure names must be about the statement it departs from. Of
    its uses that state something symbolic, each must share a symbol with the
    departure's printed or used form, be registered in the departure's own chapter
    module (the part of the paper it departs in), or be related to another such
    use: share a symbol with it, carry a label of the same number, or depend on it
    (or it on this one) through ``dependencies(id)``, the ids an item uses directly. A
    departure with one symbolic use, or whose uses state numbers only, is not
    judged. ``items`` maps ids to items; departures are those whose ``kind`` is
    ``departure``.
    """

    def closure(id: str) -> set[str]:
        seen: set[str] = set()
        todo = [id]
        while todo:
            for d in dependencies(items[todo.pop()]):
                if d not in seen and d in items:
                    seen.add(d)
                    todo.append(d)
        return seen

    def number(id: str) -> str | None:
        label = parse_label(items[id].label) if items[id].label else None
        return label.number if label else None

    out = []
    for dep in (i for i in items.values() if getattr(i, "kind", "") == "departure"):
        own = _leaves(dep)
        symbolic = {u: _leaves(items[u]) for u in dep.uses if u in items and _leaves(items[u])}
        if len(symbolic) < 2:
            continue
        home = str(dep.source).rsplit(":", 1)[0]
        for u, leaves in symbolic.items():
            if leaves & own or str(items[u].source).rsplit(":", 1)[0] == home:
                continue
            related = [
                v
                for v, theirs in symbolic.items()
                if v != u
                and (leaves & theirs or (number(u) and number(u) == number(v)) or u in closure(v) or v in closure(u))
            ]
            if not related:
                others = ", ".join(v for v in symbolic if v != u)
                out.append(
                    f"{dep.source}: {dep.id} uses {u} ({items[u].source}), which shares no symbol, number or "
                    f"dependency with its other uses ({others}): a departure names the items about the statement "
                    "it departs from"
                )
    return out
