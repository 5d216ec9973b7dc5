"""The words a badge prints for each verdict, one small table per language, owned and checked by the engine.

Explanation
-----------
A badge says what the checker computed: PROVED, REFUTED, ... The word comes
from :data:`WORDS` and from nowhere else: no strings file (the packaged defaults,
``litproof/strings/en.yml``, nor a project's own, ``docs/strings/en.yml``)
may define these keys at all (:func:`check_strings` names the file and line
of one that does), so no edit of the prose can make a refuted claim's badge
say PROVED. The table itself is checked by :func:`check_table`, which the
build runs: in every language each word must read as its own verdict and as no
other, in any case and with any decoration (``Proved!``, ``NOT PROVED``,
``P R O V E D``). English is the anchor: its word for each key is that key,
read as letters (``proved`` is ``PROVED``). A new language adds a block to the
table; a word of it may not contain another verdict's word in any language.

Strings of the strings file that must repeat a verdict word (the ledger's
categories, :data:`STRINGS_OF`) must repeat it exactly; every other string may
not hold a badge's word as a badge prints it (``PROVED``), so prose cannot pass
for a badge.

Examples
--------
>>> word("en", "refuted")
'REFUTED'
>>> bare("  P.R.O.V.E.D! ")
'proved'
>>> check_table()
"""

from __future__ import annotations

import ast
import re
import unicodedata
from collections.abc import Mapping
from pathlib import Path

from .verdict import Verdict

__all__ = [
    "KEYS",
    "SENTENCES_OF",
    "STRINGS_OF",
    "VERBS",
    "WORDS",
    "VerdictWordsError",
    "bare",
    "check_strings",
    "check_table",
    "key_of",
    "word",
]

#: The verdict keys, and what each names. A badge prints one (with "as printed" after a refuted printed statement).
KEYS: dict[str, str] = {
    "proved": "the verdict PROVED",
    "refuted": "the verdict REFUTED",
    "unknown": "the verdict UNKNOWN",
    "error": "the verdict ERROR (the engine failed)",
    "definition": "a definition (verdict DEFINED): nothing to prove",
    "as_printed": "after REFUTED: the statement as the paper prints it",
}

#: The words, by language, then by key.
WORDS: dict[str, dict[str, str]] = {
    "en": {
        "proved": "PROVED",
        "refuted": "REFUTED",
        "unknown": "UNKNOWN",
        "error": "ERROR",
        "definition": "DEFINITION",
        "as_printed": "as printed",
    },
}

#: Strings of the strings file that repeat verdict words: each must read as exactly these keys' words, in order.
STRINGS_OF: dict[str, tuple[str, ...]] = {
    "cat_proved": ("proved",),
    "cat_printed": ("refuted", "as_printed"),
}

#: Strings that say what the checker decided, and the verdict each is printed for: each must say that verdict
#: (one of its VERBS) and no other (none of another verdict's), so an edit of the prose cannot contradict a badge.
SENTENCES_OF: dict[str, str] = {
    "checked": "proved",
    "checked_by": "proved",
    "checked_refuted": "refuted",
}

#: By language, the word stems that state each verdict in a sentence: a word of the sentence that starts with one.
VERBS: dict[str, dict[str, tuple[str, ...]]] = {
    "en": {
        "proved": ("prov", "proof", "hold", "true", "verif", "confirm", "establish", "valid", "correct", "right"),
        "refuted": ("refut", "disprov", "false", "fail", "wrong", "counterexampl", "incorrect", "invalid", "untrue"),
        "unknown": ("undecid", "unknown", "undetermin", "inconclusiv", "unsettl", "open"),
    },
}

SOURCE = Path(__file__)


class VerdictWordsError(Exception):
    """A verdict word that could read as another verdict, or one defined where the engine does not allow it."""

    def __init__(self, path: str, line: int, message: str) -> None:
        super().__init__(f"{path}:{line}: {message}")
        self.path, self.line, self.message = path, line, message


def key_of(verdict: Verdict) -> str:
    """Return the table key of a verdict (DEFINED is shown as ``definition``)."""
    return "definition" if verdict == Verdict.DEFINED else verdict.value.lower()


def word(language: str, key: str) -> str:
    """Return the badge word of ``key`` in ``language``."""
    try:
        words = WORDS[language]
    except KeyError:
        known = ", ".join(sorted(WORDS))
        raise KeyError(f"no verdict words for the language {language!r} (litproof.verdict_words has {known})") from None
    return words[key]


def bare(text: str) -> str:
    """Return ``text`` as letters only, case folded: how a word reads whatever its case and decoration."""
    return "".join(c for c in unicodedata.normalize("NFKC", text).casefold() if unicodedata.category(c)[0] == "L")


def _table_lines(source: Path = SOURCE) -> dict[tuple[str, str], int]:
    """Return the line of each ``(language, key)`` of :data:`WORDS` in this module's source."""
    lines: dict[tuple[str, str], int] = {}
    for node in ast.walk(ast.parse(source.read_text(encoding="utf-8"))):
        if not (isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name)):
            continue
        if node.target.id == "WORDS" and isinstance(node.value, ast.Dict):
            for lang, block in zip(node.value.keys, node.value.values, strict=True):
                if isinstance(lang, ast.Constant) and isinstance(block, ast.Dict):
                    for key in block.keys:
                        if isinstance(key, ast.Constant):
                            lines[str(lang.value), str(key.value)] = key.lineno
                    lines[str(lang.value), ""] = lang.lineno
    return lines


def _where(source: Path) -> str:
    try:
        return source.resolve().relative_to(Path.cwd().resolve()).as_posix()
    except ValueError:
        return source.name


def check_table(words: Mapping[str, Mapping[str, str]] = WORDS, source: Path = SOURCE) -> None:
    """Refuse a table in which a verdict's word could read as another verdict's, naming its file and line.

    Each language has a word for every key; English's word is its key, read as
    letters; and no word contains, read as letters, another key's English
    name or another key's word in any language.
    """
    lines = _table_lines(source)
    where = _where(source)

    def fail(lang: str, key: str, message: str) -> None:
        raise VerdictWordsError(where, lines.get((lang, key), lines.get((lang, ""), 0)), message)

    for lang, table in words.items():
        missing = [k for k in KEYS if k not in table]
        extra = [k for k in table if k not in KEYS]
        if missing or extra:
            fail(lang, extra[0] if extra else "", f"the {lang} verdict words lack {missing} or add {extra}")
    for lang, table in words.items():  # first each word alone, so that a rename is named on its own line
        for key, text in table.items():
            mine = bare(text)
            if not mine:
                fail(lang, key, f"the {lang} word for {key}, {text!r}, has no letters")
            if lang == "en" and mine != bare(key):
                fail(lang, key, f"the English word for {key} is {text!r}, which reads {mine!r}, not {bare(key)!r}")
    for lang, table in words.items():
        for key, text in table.items():
            mine = bare(text)
            others = {(o, "en"): bare(o) for o in KEYS if o != key}
            others |= {(o, other): bare(w) for other, t in words.items() for o, w in t.items() if o != key}
            for (o, other), theirs in others.items():
                if theirs and theirs in mine:
                    fail(
                        lang,
                        key,
                        f"the {lang} word for {key}, {text!r}, reads as {o} ({other} {theirs!r}): "
                        f"a badge would show {KEYS[o]} for {KEYS[key]}",
                    )


def check_strings(strings: Mapping[str, object], path: str, lines: Mapping[str, int], language: str = "en") -> None:
    """Refuse a strings file that defines a verdict word, repeats one wrongly, or holds one as a badge prints it."""
    table = {k: word(language, k) for k in KEYS}
    for key in strings:
        if key in KEYS:
            raise VerdictWordsError(
                path,
                lines.get(key, 0),
                f"{key!r} is a verdict word ({KEYS[key]}); the engine owns it (litproof.verdict_words.WORDS), "
                "so the strings file may not define it: remove the line",
            )
    for key, value in strings.items():
        text = str(value)
        if key in STRINGS_OF:
            want = " ".join(table[k] for k in STRINGS_OF[key])
            if bare(text) != bare(want):
                raise VerdictWordsError(
                    path,
                    lines.get(key, 0),
                    f"the string {key!r} is {text!r}; it names a verdict and must read {want!r}",
                )
            continue
        if key in SENTENCES_OF:
            _check_sentence(key, text, SENTENCES_OF[key], path, lines.get(key, 0), language)
        for k, w in table.items():
            if k != "as_printed" and w in text:
                raise VerdictWordsError(
                    path,
                    lines.get(key, 0),
                    f"the string {key!r} holds {w!r}, the badge word of {KEYS[k]}: words may not pass for a badge",
                )


def _stated(text: str, stems: tuple[str, ...]) -> list[str]:
    """Return the words of ``text`` (case folded) that start with one of ``stems``."""
    words = re.findall(r"[^\W\d_]+", unicodedata.normalize("NFKC", text).casefold())
    return [w for w in words if w.startswith(stems)]


def _check_sentence(key: str, text: str, verdict: str, path: str, line: int, language: str) -> None:
    """Refuse a sentence printed for ``verdict`` that does not say it, or says another verdict."""
    verbs = VERBS.get(language)
    if verbs is None:
        raise VerdictWordsError(
            path, line, f"no verdict verbs for the language {language!r} (litproof.verdict_words.VERBS)"
        )
    if not _stated(text, verbs[verdict]):
        raise VerdictWordsError(
            path,
            line,
            f"the string {key!r} is printed for {KEYS[verdict]} but does not say so ({text!r}); "
            f"say it with one of {', '.join(verbs[verdict])}...",
        )
    for other, stems in verbs.items():
        said = _stated(text, stems) if other != verdict else []
        if said:
            raise VerdictWordsError(
                path,
                line,
                f"the string {key!r} is printed for {KEYS[verdict]} but says {said[0]!r}, which states "
                f"{KEYS[other]}: a sentence may not contradict the badge beside it",
            )
