"""Items: ids, sources, dependencies, fingerprints."""

from __future__ import annotations

import pytest
from sympy import symbols

from litproof import Chapter, Library, Step, eq, scalar
from litproof.model import LibraryError

x, y = symbols("x y", real=True)


def small():
    ch = Chapter("t")
    a = ch.define("def-a", scalar("ia"), x + y, name="a_def")
    b = ch.define("def-b", scalar("ib"), 2 * a, name="b_def")
    ch.claim("c-b", eq(b, 2 * x + 2 * y), name="b_eq")
    ch.claim("c-free", eq(x, x), name="x_eq_x")
    ch.derivation(
        "d",
        b,
        [
            Step(2 * a, by=("def-b",)),
            Step(2 * x + 2 * y, by=("def-a",)),
        ],
        name="b_chain",
    )
    return ch, Library([ch])


def test_dependencies_are_inferred_transitively():
    _, lib = small()
    assert lib.direct_dependencies(lib["c-b"]) == ["def-b"]
    assert lib.all_dependencies(lib["c-b"]) == ["def-a", "def-b"]
    assert lib.dependents("def-a") == ["def-b", "c-b", "d"]


def test_fingerprint_changes_with_a_dependency():
    _, lib = small()
    changed = lib.with_definition("def-a", x - y)
    assert lib.fingerprint(lib["c-b"]) != changed.fingerprint(changed["c-b"])
    assert lib.fingerprint(lib["c-free"]) == changed.fingerprint(changed["c-free"])


def test_duplicate_ids_are_rejected():
    ch = Chapter("t")
    ch.claim("same", eq(x, x), name="one")
    with pytest.raises(ValueError, match="duplicate id 'same'"):
        ch.claim("same", eq(y, y), name="two")
    other = Chapter("u")
    other.claim("same", eq(y, y), name="three")
    with pytest.raises(ValueError, match="duplicate id 'same'"):
        Library([ch, other])


def test_source_points_at_the_registering_line():
    _, lib = small()
    item = lib["c-b"]
    assert item.source.file == __file__
    assert 'ch.claim("c-b"' in item.source.text()


def test_steps_become_claims_with_their_own_lines():
    _, lib = small()
    steps = lib["d"].step_claims()
    assert [s.id for s in steps] == ["d/step-1", "d/step-2"]
    assert steps[0].source.line != steps[1].source.line


def test_the_label_scheme_parses_the_labels_in_use_and_nothing_else():
    from litproof.numbering import parse_label

    assert parse_label("(1e)") == ("(1)", "e", False) and parse_label("(a.15d)") == ("(a.15)", "d", False)
    printed = parse_label("(6g), as printed")
    assert printed == ("(6)", "g", True) and printed is not None and printed.stem == "(6g)"
    for bad in ("(1ee)", "1e", "(1) as printed", "(e)", "(1E)", "(1e), as-printed", " (1)"):
        assert parse_label(bad) is None, bad


def test_a_gap_in_a_numbers_letters_is_found():
    from litproof.numbering import suffix_gaps

    assert suffix_gaps({"(1)": ["", "a", "b", "c", "d", "e"], "(6)": ["a", "b"]}) == {}
    assert suffix_gaps({"(1)": ["", "a", "b", "c", "d", "f"]}) == {"(1)": ("e", "f")}
    assert suffix_gaps({"(2)": ["", "b"]}) == {"(2)": ("a", "b")}


def test_the_content_loads_twice_in_one_process():
    # mkdocs serve re-imports the content on every edit: nothing global may remember the first import
    from litproof.mkdocs_plugin import import_library

    first = import_library("derivations")
    second = import_library("derivations")
    assert list(second.items) == list(first.items) and len(first.items) > 300
    assert not {id(c) for c in first.chapters} & {id(c) for c in second.chapters}
    assert [c.id for c in second.chapters] == [c.id for c in first.chapters]


def test_a_chapter_built_and_dropped_leaves_no_trace():
    ch = Chapter("t")
    ch.claim("c", eq(x + 1, 1 + x), name="c_holds")
    Chapter("t").claim("c", eq(x + 2, 2 + x), name="c_holds")  # built, never bound: not part of any library
    assert [i.id for i in Library([ch])] == ["c"]


def test_a_field_the_item_does_not_have_is_located_with_the_nearest_names():
    ch = Chapter("t")
    with pytest.raises(
        LibraryError, match=r"test_items\.py:\d+: claim 'c' has no field 'hypothesis'; did you mean hypotheses\?"
    ):
        ch.claim("c", eq(x + 1, 1 + x), name="c_holds", hypothesis=[])
    with pytest.raises(
        LibraryError, match=r"test_items\.py:\d+: claim 'd': missing 1 required keyword-only argument: 'name'"
    ):
        ch.claim("d", eq(x + 1, 1 + x))
    with pytest.raises(LibraryError, match=r"test_items\.py:\d+: departure 'dep-x' needs why="):
        ch.departure("dep-x", title="a title", printed="p", used="u")
    assert not ch.items
