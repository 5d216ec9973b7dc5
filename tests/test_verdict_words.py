"""Verdict words cannot be renamed: a badge says the verdict the checker computed, in any edit of the words.

The words live in one table the engine owns (:data:`litproof.verdict_words.WORDS`).
Each ``test_soundness_verdict_words_*`` plants a rename, in the strings file or in
the table, and asserts the located failure that ``make site`` would stop on.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest
import yaml
from mkdocs.exceptions import PluginError
from sympy import symbols

from litproof import Chapter, Library, eq
from litproof.mkdocs_plugin import load_strings
from litproof.render import PageContext, render_page
from litproof.verdict_words import SOURCE, WORDS, VerdictWordsError, bare, check_table
from litproof.verify import Verifier

ROOT = Path(__file__).resolve().parents[1]
# the engine's packaged defaults: they hold the ledger's verdict categories and the drawer's words
STRINGS_FILE = ROOT / "src" / "litproof" / "strings" / "en.yml"
x, y = symbols("x y", real=True)


def test_the_table_keeps_every_verdict_apart():
    check_table()
    for table in WORDS.values():
        words = [bare(w) for w in table.values()]
        assert len(set(words)) == len(words), table


def planted_table(tmp_path: Path, old: str, new: str) -> tuple[dict[str, dict[str, str]], Path, int]:
    """Return the table with one line edited, the edited module, and the edited line."""
    text = SOURCE.read_text(encoding="utf-8")
    assert text.count(old) == 1, old
    line = text[: text.index(old)].count("\n") + 1
    source = tmp_path / "verdict_words.py"
    source.write_text(text.replace(old, new), encoding="utf-8")
    node = next(
        n
        for n in ast.walk(ast.parse(source.read_text(encoding="utf-8")))
        if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name) and n.target.id == "WORDS"
    )
    assert node.value is not None
    return ast.literal_eval(node.value), source, line


@pytest.mark.parametrize(
    ("old", "new", "what"),
    [
        ('"proved": "PROVED"', '"proved": "REFUTED"', "the English word for proved is 'REFUTED'"),
        ('"refuted": "REFUTED"', '"refuted": "NOT PROVED"', "the English word for refuted is 'NOT PROVED'"),
        ('"unknown": "UNKNOWN"', '"unknown": "Proved?"', "the English word for unknown is 'Proved?'"),
        ('"as_printed": "as printed"', '"as_printed": "and PROVED"', "the English word for as_printed"),
        (
            '"as_printed": "as printed",\n    },',
            '"as_printed": "as printed",\n    },\n    "ru": {"proved": "ДОКАЗАНО", "refuted": "НЕ ДОКАЗАНО", '
            '"unknown": "НЕИЗВЕСТНО", "error": "ОШИБКА", "definition": "ОПРЕДЕЛЕНИЕ", "as_printed": "как напечатано"},',
            "the ru word for refuted, 'НЕ ДОКАЗАНО', reads as proved (ru 'доказано')",
        ),
        (
            '"as_printed": "as printed",\n    },',
            '"as_printed": "as printed",\n    },\n    "de": {"proved": "BEWIESEN", "refuted": "WIDERLEGT", '
            '"unknown": "UNBEWIESEN", "error": "FEHLER", "definition": "Definition", "as_printed": "wie gedruckt"},',
            "the de word for unknown, 'UNBEWIESEN', reads as proved (de 'bewiesen')",
        ),
    ],
)
def test_soundness_verdict_words_a_renamed_table_word_is_located(tmp_path, old, new, what):
    words, source, line = planted_table(tmp_path, old, new)
    with pytest.raises(VerdictWordsError) as info:
        check_table(words, source)
    message = str(info.value)
    assert info.value.line in (line, line + 2), message  # the edited key's line (a new block: its first key's)
    assert message.startswith(f"{info.value.path}:{info.value.line}: ") and what in message, message
    assert "verdict_words.py" in info.value.path


def test_a_decorated_english_word_still_reads_as_its_verdict(tmp_path):
    words, source, _ = planted_table(tmp_path, '"proved": "PROVED"', '"proved": "Proved ✓"')
    check_table(words, source)


def planted_strings(tmp_path: Path, edit) -> tuple[str, int]:
    text = STRINGS_FILE.read_text(encoding="utf-8")
    new, key = edit(text)
    broken = tmp_path / "en.yml"
    broken.write_text(new, encoding="utf-8")
    line = next(n for n, t in enumerate(new.splitlines(), 1) if t.startswith(f"{key}:"))
    return str(broken), line


@pytest.mark.parametrize(
    ("edit", "what"),
    [
        (lambda t: (t + "refuted: PROVED\n", "refuted"), "'refuted' is a verdict word (the verdict REFUTED)"),
        (lambda t: (t + "as_printed: as printed\n", "as_printed"), "'as_printed' is a verdict word"),
        (
            lambda t: (t.replace('cat_proved: "PROVED"', 'cat_proved: "REFUTED"'), "cat_proved"),
            "the string 'cat_proved' is 'REFUTED'; it names a verdict and must read 'PROVED'",
        ),
        (
            lambda t: (t.replace('cat_printed: "REFUTED as printed"', 'cat_printed: "PROVED"'), "cat_printed"),
            "must read 'REFUTED as printed'",
        ),
        (
            lambda t: (
                t.replace('no_hypotheses: "No hypotheses', 'no_hypotheses: "PROVED. No hypotheses'),
                "no_hypotheses",
            ),
            "the string 'no_hypotheses' holds 'PROVED', the badge word of the verdict PROVED",
        ),
    ],
)
def test_soundness_verdict_words_a_verdict_word_in_the_strings_file_is_located(tmp_path, edit, what):
    path, line = planted_strings(tmp_path, edit)
    with pytest.raises(PluginError) as info:
        load_strings(path)
    message = str(info.value)
    assert f"en.yml:{line}: " in message and what in message, message


def test_soundness_verdict_words_an_unknown_language_is_named():
    with pytest.raises(PluginError, match=re.escape("for the language 'xx'")):
        load_strings(str(STRINGS_FILE), language="xx")


def test_a_badge_prints_the_table_word_whatever_the_strings_say(tmp_path):
    ch = Chapter("t")
    ch.claim("good", eq(x + y, y + x), name="good")
    ch.claim("bad", eq(x + y, x), name="bad_as_printed", as_printed=True, corrects="good")
    lib = Library([ch])
    strings = yaml.safe_load(STRINGS_FILE.read_text(encoding="utf-8"))
    strings |= {"proved": "REFUTED", "refuted": "PROVED", "as_printed": "fine"}  # what load_strings refuses
    ctx = PageContext(lib, Verifier(lib, cache_dir=tmp_path).run(), strings, "page.md")
    out, _ = render_page("```claim\ngood\n```\n\n```claim\nbad\n```\n", ctx)
    badges = re.findall(r'<span class="lp-badge lp-badge-(\w+)">([^<]*)</span>', out)
    assert badges == [("proved", "PROVED"), ("refuted", "REFUTED · as printed")], badges


# -- issue 19, hole 33: a sentence that states a verdict is held to it, as the badge words are -----------


@pytest.mark.parametrize(
    ("key", "new", "what"),
    [
        (  # the hostile tester's: every refuted claim's drawer says it was proved
            "checked_refuted",
            "The checker proved it exactly, in {seconds} s; the point shown above is only an illustration.",
            "is printed for the verdict REFUTED but does not say so",
        ),
        (
            "checked_refuted",
            "The checker refuted it in {seconds} s, but the statement holds in general.",
            "is printed for the verdict REFUTED but says 'holds', which states the verdict PROVED",
        ),
        (
            "checked",
            "The checker found a counterexample in {seconds} s.",
            "is printed for the verdict PROVED but does not say so",
        ),
        (
            "checked_by",
            "The checker proved it by {method} in {seconds} s, though the case remains undecided.",
            "says 'undecided', which states the verdict UNKNOWN",
        ),
    ],
)
def test_soundness_verdict_words_a_sentence_that_states_another_verdict_is_located(tmp_path, key, new, what):
    def edit(text):
        old = next(t for t in text.splitlines() if t.startswith(f"{key}:"))
        return text.replace(old, f'{key}: "{new}"'), key

    path, line = planted_strings(tmp_path, edit)
    with pytest.raises(PluginError) as info:
        load_strings(path)
    message = str(info.value)
    assert f"en.yml:{line}: " in message and what in message, message
