"""The content's contract, checked where it is written: ids, names, the Main statements table, keyword-only items."""

from __future__ import annotations

import dataclasses
import importlib
import pkgutil
import types

import pytest
from sympy import symbols

import derivations
from litproof import Chapter, Claim, Library, eq
from litproof.library import main_statements
from litproof.model import LibraryError

x, y = symbols("x y", real=True)


def chapter_modules() -> list[types.ModuleType]:
    names = [info.name for info in pkgutil.walk_packages(derivations.__path__, prefix="derivations.")]
    modules = [importlib.import_module(n) for n in sorted(names)]
    return [m for m in modules if any(isinstance(v, Chapter) for v in vars(m).values())]


def module(doc: str, *claims: tuple[str, str]) -> types.ModuleType:
    mod = types.ModuleType("planted", doc)
    ch = Chapter("planted")
    for id, name in claims:
        ch.claim(id, eq(x + y, y + x), name=name)
    mod.chapter = ch
    return mod


DOC = "Planted.\n\nMain statements\n---------------\n* one, fam-*   facts\n\nReferences\n----------\n* none\n"


@pytest.mark.parametrize("mod", chapter_modules(), ids=lambda m: m.__name__)
def test_every_chapter_module_has_a_main_statements_table(mod):
    assert main_statements(mod.__doc__ or ""), f"{mod.__file__}: no 'Main statements' section in the module docstring"


def test_the_table_must_list_exactly_what_is_registered():
    Library.from_modules([module(DOC, ("one", "one_holds"), ("fam-1", "fam_one_holds"))])  # the table matches
    with pytest.raises(LibraryError, match="does not list two"):
        Library.from_modules([module(DOC, ("one", "one_holds"), ("fam-1", "fam_one_holds"), ("two", "two_holds"))])
    with pytest.raises(LibraryError, match="lists 'fam-\\*', which no claim"):
        Library.from_modules([module(DOC, ("one", "one_holds"))])


def test_names_are_unique_and_ids_follow_the_grammar():
    ch = Chapter("c")
    ch.claim("a", eq(x, x), name="same_name")
    ch.claim("b", eq(y, y), name="same_name")
    with pytest.raises(LibraryError, match="named 'same_name', like a"):
        Library([ch])
    bad = Chapter("c")
    bad.claim("eq 5", eq(x, x), name="x_eq_x")
    with pytest.raises(LibraryError, match="the id 'eq 5' is not of the form"):
        Library([bad])
    worse = Chapter("c")
    worse.claim("eq-5", eq(x, x), name="x__eq x")
    with pytest.raises(LibraryError, match="not words joined by single underscores"):
        Library([worse])


def test_items_take_keywords_only_and_have_no_defaulted_required_fields():
    assert all(f.kw_only for f in dataclasses.fields(Claim))
    with pytest.raises(TypeError):
        Claim("a", "n", "c")  # type: ignore[misc]
    with pytest.raises(TypeError, match="statement"):
        Claim(id="a", name="n", chapter="c", source=None)  # type: ignore[call-arg, arg-type]
    # a keyword the item does not have is refused, located, with the nearest field (chapter._register)
    with pytest.raises(
        LibraryError, match=r"test_contract\.py:\d+: claim 'a' has no field 'labl'; did you mean label\?"
    ):
        Chapter("c").claim("a", eq(x, x), name="n", labl="(1)")


def test_a_claim_carries_its_meaning_and_the_failure_repeats_it():
    from litproof.pytest_plugin import ClaimFailure
    from litproof.verdict import Result, Verdict

    ch = Chapter("c")
    claim = ch.claim(
        "sq", eq((x + y) ** 2, x**2 + y**2), name="sq_wrong", doc="The square of a sum is the sum of the squares."
    )
    assert claim.doc.startswith("The square")
    failure = ClaimFailure(claim, claim.id, Result(id="sq", verdict=Verdict.REFUTED), "PROVED", claim)
    assert "The square of a sum is the sum of the squares." in failure.describe()
