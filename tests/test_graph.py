"""The dependency graphs: DOT built from a small library's report, then laid out by Graphviz (WebAssembly)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from sympy import symbols

from litproof import Chapter, Library, Step, eq, scalar
from litproof.graph import as_list, chapter_graph, clean_svg, paper_graph, reduce_edges, to_dot
from litproof.mathjax import MathError, MathRenderer
from litproof.verify import Verifier, write_report
from litproof.words import load_strings

ROOT = Path(__file__).resolve().parents[1]
STRINGS = load_strings(ROOT / "docs" / "strings" / "en.yml")
x, y = symbols("x y", real=True)


@pytest.fixture(scope="module")
def book(tmp_path_factory):
    """A two-chapter library and its report, made once for the module (the tests only read them)."""
    tmp_path = tmp_path_factory.mktemp("book")
    one = Chapter("one")
    one.variable("var-x", x, name="the_x")
    a = one.define("def-a", scalar("ra", "a"), x + y, name="a_def", label="(1)")
    one.claim("good", eq(a, y + x), name="a_comm", label="(2)")
    two = Chapter("two")
    two.claim("printed", eq(a, 2 * x), name="a_wrong", as_printed=True, corrects="good", label="(3)")
    two.derivation("chain", a, [Step(x + y, by=("def-a",)), Step(y + x, by=("good",))], name="a_chain", label="(4)")
    for k in (1, 2, 3):
        two.claim(f"fam-k{k}", eq(a * k, k * (x + y)), name=f"fam_{k}")
    lib = Library([one, two])
    results = Verifier(lib, cache_dir=tmp_path / "cache").run()
    shown = {i.id: ("one.md" if i.chapter == "one" else "two.md") for i in lib}
    shown.update({"chain/step-1": "two.md", "chain/step-2": "two.md"})
    report = write_report(lib, results, tmp_path / "report.json", 0.1, shown=shown)
    return lib, report


def href(id):
    return f"../page/#{id.replace('/', '-')}"


def test_reduction_keeps_the_road_and_drops_implied_edges():
    assert reduce_edges({("a", "b"), ("b", "c"), ("a", "c"), ("c", "d"), ("a", "d")}) == [
        ("a", "b"),
        ("b", "c"),
        ("c", "d"),
    ]
    assert sorted(reduce_edges({("a", "b"), ("b", "a")})) == [("a", "b"), ("b", "a")]  # a cycle stays as it is


def test_paper_graph_collapses_steps_and_families_and_clusters_by_chapter(book):
    _, report = book
    g = paper_graph(report, href, {"one": "1. One", "two": "2. Two"})
    assert "chain" in g.nodes and not any("/step-" in n for n in g.nodes)
    assert [n for n in g.nodes if "fam" in n] == ["two/fam-k/proved"] and g.nodes[
        "two/fam-k/proved"
    ].label == "fam-k1…3"
    assert "var-x" not in g.nodes
    assert {n.cluster for n in g.nodes.values()} == {"one", "two"} and g.clusters == {"one": "1. One", "two": "2. Two"}
    assert (
        g.nodes["printed"].category == "printed"
        and g.nodes["def-a"].category == "definition"
        and g.nodes["good"].category == "proved"
    )
    assert ("def-a", "good") in g.edges and ("good", "chain") in g.edges
    assert ("def-a", "chain") not in g.edges  # implied by def-a -> good -> chain
    assert all(n.url and n.url.startswith("../page/#") for n in g.nodes.values())


def test_chapter_graph_shows_steps_in_their_chain_and_outsiders_dashed(book):
    lib, report = book
    g = chapter_graph(report, lib, "two", href, "step", {"one": "1. One", "two": "2. Two"})
    assert g.nodes["chain/step-1"].cluster == "derivation:chain" and g.inner == {"derivation:chain": "chapter:two"}
    assert ("chain/step-1", "chain/step-2") in g.edges and ("good", "chain/step-2") in g.edges
    assert g.nodes["good"].category == "external" and g.nodes["def-a"].category == "external"
    assert g.nodes["chain/step-2"].url == "../page/#chain-step-2"
    listed = as_list(g, STRINGS)
    assert listed.startswith('<details class="lp-graph-list">') and "2. Two" in listed
    assert re.search(
        r'href="../page/#chain-step-2">step 2</a> <span[^>]*>PROVED</span>; '
        r'uses <a href="../page/#chain-step-1">step 1</a>, <a href="../page/#good">',
        listed,
    )


@pytest.fixture
def renderer(mathjax):
    return mathjax  # the session's (tests/conftest.py), shared with the math tests


def test_graphviz_lays_out_coloured_linked_nodes_in_the_mathjax_process(book, renderer):
    _, report = book
    dot = to_dot(paper_graph(report, href, {"one": "1. One", "two": "2. Two"}))
    svg = clean_svg(renderer.render_dot(dot), "The graph")
    assert svg.startswith('<svg role="img" aria-label="The graph" class="lp-graph-svg"')
    assert (
        re.search(r'class="node lp-g-proved"', svg)
        and 'class="node lp-g-printed"' in svg
        and 'class="cluster lp-g-cluster"' in svg
    )
    assert 'xlink:href="../page/#good"' in svg
    assert " id=" not in svg and "<!--" not in svg  # nothing that could clash with the page's anchors
    started = renderer.started
    [math] = renderer.render_many([(r"x_{\mathrm{graph}}", False)])  # the same process still renders math afterwards
    assert "<svg" in math and renderer.started == started


def test_a_drawn_graph_is_served_from_the_cache_and_a_changed_one_is_drawn_afresh(renderer):
    dot = 'digraph { "a" -> "b" }'
    svg = renderer.render_dot(dot)
    renderer.render_many([("x", False)])  # a build that rendered no formula leaves the cache as it was
    renderer.save()  # what close() writes, without stopping the shared process
    second = MathRenderer(ROOT / "node_modules", node="/nonexistent/node", cache=renderer.cache, words=renderer.words)
    assert second.render_dot(dot) == svg and second.started == 0  # no node process: the cache drew it
    with pytest.raises(OSError):  # another graph needs Graphviz, here a node that does not exist
        second.render_dot('digraph { "a" -> "c" }')
    second.save()  # a build that drew its graphs and failed before its first formula: the cache stays whole
    assert json.dumps(["x", False]) in json.loads(renderer.cache.read_text(encoding="utf-8"))["formulas"]


def test_the_cache_is_keyed_by_the_graphviz_version_too(tmp_path):
    def engine(viz: str) -> str:
        for name, version in (("mathjax", "4.0.0"), ("@viz-js/viz", viz)):
            (tmp_path / viz / name).mkdir(parents=True)
            (tmp_path / viz / name / "package.json").write_text(f'{{"version": "{version}"}}', encoding="utf-8")
        return MathRenderer(tmp_path / viz)._engine()

    assert engine("3.1.0") != engine("3.2.0")  # another Graphviz may lay a graph out otherwise


def test_a_broken_graph_fails_loudly(renderer):
    with pytest.raises(MathError, match="Graphviz"):
        renderer.render_dot("digraph { a -> }")


def test_every_node_is_drawn_even_when_a_derivation_shares_its_chapters_id(tmp_path):
    ch = Chapter("same")
    a = ch.define("def-a", scalar("ra", "a"), x + y, name="a_def")
    ch.derivation("same", a, [Step(x + y, by=("def-a",))], name="a_chain")
    lib = Library([ch])
    report = write_report(
        lib,
        Verifier(lib, cache_dir=tmp_path).run(),
        tmp_path / "r.json",
        0.1,
        shown={"def-a": "p.md", "same": "p.md", "same/step-1": "p.md"},
    )
    g = chapter_graph(report, lib, "same", href, "step", {"same": "Same"})
    dot = to_dot(g)
    for node in g.nodes:
        assert f'"{node}" [label=' in dot, f"{node} is never declared, so it is drawn without colour or link"
