"""The words litproof prints: the packaged defaults per language, and a project's own over them.

The engine ships one YAML file per language in ``litproof/strings/`` (``en.yml``;
a translation adds ``ru.yml`` beside it), each with every key the blocks, the
ledger, the graphs, the errata and the PDF print, and no paper's prose. A
project's own file (the plugin's ``strings`` option) overrides some of them
with its paper's words; a key the defaults lack is an error, so a typo cannot
pass silently. Every string must use exactly the fields it is formatted with,
and keep the docs rule. The badges' verdict words are in neither file: the
engine owns them (:mod:`litproof.verdict_words`), and a file that defines one,
or holds one as a badge prints it, is refused with its line.

Examples
--------
>>> words = load_strings()
>>> words["proof"]
'How the checker decided'
>>> "en" in languages()
True
"""

from __future__ import annotations

import difflib
import re
import string
from importlib import resources
from pathlib import Path

import yaml

from .errata import STRING_KEYS as ERRATA_KEYS
from .generated import GENERATED_KEYS
from .render import STRING_FIELDS, STRING_KEYS, RenderError, check_words
from .texclass import TexClasses
from .verdict_words import VerdictWordsError, check_strings, check_table

__all__ = ["REQUIRED", "StringsError", "defaults_file", "languages", "load_strings"]

#: every key the engine formats; each language's defaults must have them all
REQUIRED = (*STRING_KEYS, *GENERATED_KEYS, *ERRATA_KEYS)

_KEY = re.compile(r"^([A-Za-z_][\w-]*)\s*:", re.MULTILINE)


class StringsError(ValueError):
    """A located problem in a strings file: ``file:line: what is wrong``."""


def languages() -> list[str]:
    """Return the languages whose defaults ship with litproof, such as ``['en']``."""
    folder = resources.files("litproof") / "strings"
    return sorted(p.name[: -len(".yml")] for p in folder.iterdir() if p.name.endswith(".yml"))


def defaults_file(language: str = "en") -> Path:
    """Return the packaged defaults of ``language``; a language without one is a StringsError."""
    path = Path(str(resources.files("litproof") / "strings" / f"{language}.yml"))
    if not path.is_file():
        raise StringsError(
            f"litproof: no default strings for the language {language!r}; "
            f"litproof ships {', '.join(languages())} (add {language}.yml beside en.yml in litproof/strings/)"
        )
    return path


def _read(path: Path, language: str, classes: TexClasses | None) -> tuple[dict[str, str], dict[str, int]]:
    """Read one strings file: its values and the line of each key; check its verdict words, fields and docs rule."""
    text = path.read_text(encoding="utf-8")
    try:
        data = yaml.safe_load(text) or {}
    except yaml.YAMLError as exc:
        raise StringsError(f"{path}:1: not readable as YAML: {exc}") from None
    if not isinstance(data, dict):
        raise StringsError(f"{path}:1: a strings file maps keys to words; this one holds {type(data).__name__}")
    lines = {m.group(1): text.count("\n", 0, m.start()) + 1 for m in _KEY.finditer(text)}
    try:
        check_strings(data, str(path), lines, language)
    except (VerdictWordsError, KeyError) as exc:
        raise StringsError(f"litproof: {exc}") from None
    for key, value in data.items():
        where = f"{path}:{lines.get(key, 0)}"
        try:
            check_words(str(value), str(path), lines.get(key, 0), f"of the string {key!r}", classes)
        except RenderError as exc:
            raise StringsError(f"litproof: {exc}") from None
        try:
            used = {name for _, name, _, _ in string.Formatter().parse(str(value)) if name is not None}
        except ValueError as exc:
            raise StringsError(f"litproof: {where}: the string {key!r} is not a valid format string: {exc}") from None
        wanted = STRING_FIELDS.get(key, frozenset())
        if used != wanted:
            unknown, lost = ", ".join(sorted(used - wanted)), ", ".join(sorted(wanted - used))
            parts = (
                f"no field {{{unknown}}} is passed to it" if unknown else "",
                f"it must show {{{lost}}}" if lost else "",
            )
            raise StringsError(f"litproof: {where}: the string {key!r}: {'; '.join(x for x in parts if x)}")
    return {str(k): str(v) for k, v in data.items()}, lines


def load_strings(
    path: str | Path | None = None, language: str = "en", classes: TexClasses | None = None
) -> dict[str, str]:
    """Return the packaged defaults of ``language`` with the project's file ``path`` (if any) over them."""
    try:
        check_table()
    except VerdictWordsError as exc:
        raise StringsError(f"litproof: {exc}") from None
    base = defaults_file(language)
    words, _ = _read(base, language, classes)
    missing = [k for k in REQUIRED if k not in words]
    if missing:
        raise StringsError(f"litproof: {base}:1: the {language} defaults lack the strings {', '.join(missing)}")
    if path is None:
        return words
    own, lines = _read(Path(path), language, classes)
    for key in own:
        if key not in words:
            near = difflib.get_close_matches(key, list(words), n=1)
            hint = f"; did you mean {near[0]!r}?" if near else ""
            raise StringsError(
                f"litproof: {path}:{lines.get(key, 0)}: no string {key!r} to override{hint} "
                f"(the keys are those of {base.name} in litproof/strings/)"
            )
    return {**words, **own}
