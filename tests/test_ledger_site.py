"""The generated pages in the built site, and in a real browser.

The ledger's filter and sort work, and a graph node lands on its claim.
"""

from __future__ import annotations

import json
import re


def test_the_ledger_lists_every_item_of_the_published_report_and_both_graphs_are_linked(built_site):
    report = json.loads((built_site / "report.json").read_text(encoding="utf-8"))
    assert report["failures"] == [] and json.loads((built_site / "report.schema.json").read_text())["title"]
    ledger = (built_site / "claims" / "index.html").read_text(encoding="utf-8")
    rows = re.findall(r'<tr id="ledger-([^"]+)"', ledger)
    assert rows == [re.sub(r"[^A-Za-z0-9_.-]", "-", e["id"]) for e in report["items"]]
    assert 'href="../graphs/"' in ledger and 'href="../report.json"' in ledger and 'href="../notes.pdf"' in ledger
    home = (built_site / "index.html").read_text(encoding="utf-8")
    assert 'href="claims/"' in home and 'href="graphs/"' in home
    whole = (built_site / "graphs" / "index.html").read_text(encoding="utf-8")
    chapters = re.findall(r'<a href="([a-z0-9-]+/)">', whole)
    assert len(chapters) >= 6 and all((built_site / "graphs" / c / "index.html").exists() for c in chapters)
    for page in ["graphs/index.html"] + [f"graphs/{c}index.html" for c in chapters]:
        html = (built_site / page).read_text(encoding="utf-8")
        assert html.count('<svg role="img"') == 1 and "lp-graph-legend" in html and "lp-graph-list" in html, page
    used = (built_site / "second-method" / "index.html").read_text(encoding="utf-8")
    line = re.search(r'id="def-F".*?<p class="lp-used-by">Used by (.*?)</p>', used, re.DOTALL).group(1)
    assert 'href="#eq-21"' in line and 'href="../epipolar/#' in line  # users on this page and on the next


def test_ledger_filters_by_chapter_and_verdict_and_sorts_by_seconds(built_site, server, tab):
    page = tab
    page.goto(server + "claims/", wait_until="load")
    form = page.locator("form.lp-ledger-filter")
    form.wait_for(state="visible")  # the ledger script shows it once the whole table is parsed and read
    rows = page.locator("table.lp-ledger tbody tr")
    total = rows.count()
    assert total > 300
    form.locator('select[name="category"]').select_option("printed")
    visible = page.locator("table.lp-ledger tbody tr:not([hidden])")
    printed = visible.count()
    assert 0 < printed < total
    assert set(visible.evaluate_all("rows => rows.map(r => r.dataset.category)")) == {"printed"}
    assert form.locator(".lp-ledger-shown").inner_text().startswith(f"{printed} of {total}")
    form.locator('select[name="chapter"]').select_option("appendix-a.md")
    both = visible.evaluate_all("rows => rows.map(r => [r.dataset.chapter, r.dataset.category])")
    assert both and all(row == ["appendix-a.md", "printed"] for row in both) and len(both) < printed
    form.locator('select[name="category"]').select_option("")
    form.locator('select[name="chapter"]').select_option("")
    form.locator(".lp-ledger-sort").click()
    seconds = page.locator("table.lp-ledger tbody tr").evaluate_all(
        "rows => rows.map(r => parseFloat(r.dataset.seconds))"
    )
    assert seconds == sorted(seconds, reverse=True) and seconds[0] > 0


def test_a_graph_node_links_to_its_claim(built_site, server, tab):
    page = tab
    page.goto(server + "graphs/", wait_until="load")  # the graph is inline SVG, there at load
    assert page.locator(".lp-graph svg g.node").count() > 50
    node = page.locator('.lp-graph svg g.node a[*|href$="#def-F"]')
    assert node.count() == 1
    node.click()
    page.wait_for_url("**/second-method/#def-F")
    assert page.locator("#def-F").is_visible()
    assert page.locator("#def-F .lp-used-by a").count() > 3  # the fundamental matrix is used by much of chapter 5
    page.goto(server + "graphs/second-method/", wait_until="load")
    step = page.locator('.lp-graph svg g.node a[*|href$="#second-method-step-1"]')
    assert step.count() == 1
    step.click()
    page.wait_for_url("**/second-method/#second-method-step-1")
    assert page.locator("#second-method-step-1").is_visible()  # the step's row of the chain


def test_search_reads_a_graph_page_from_its_list_not_from_graphviz_names(built_site):
    index = json.loads((built_site / "search" / "search_index.json").read_text(encoding="utf-8"))
    graphs = {d["location"]: d["text"] for d in index["docs"] if d["location"].startswith("graphs/")}
    assert "def-F" in graphs["graphs/"], "the graph page's list of items is not in the search index"
    # Graphviz names every cluster cluster_<id> and every edge a->b in the drawing's <title>s
    junk = {loc: m.group(0) for loc, text in graphs.items() if (m := re.search(r"cluster_\S+|\S+-(&gt;|>)\S+", text))}
    assert not junk, f"the search index holds the drawing's Graphviz names: {junk}"
