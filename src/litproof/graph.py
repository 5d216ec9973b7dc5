"""The dependency graph as Graphviz DOT text, by pure functions.

Explanation
===========
:func:`paper_graph` draws every definition, claim and derivation of the
report, clustered by chapter; a derivation is one node (its steps collapse
into their chain), and a family of per-rank claims such as ``lc-count-k1`` ...
``lc-count-k7`` with one verdict is one node. :func:`chapter_graph` draws one
chapter with the steps of each derivation in a box of their own, and the items
of other chapters that it uses as dashed nodes. Both drop every edge that a
longer path already implies (a transitive reduction), so that the picture
shows the road and the ledger keeps the full list.

Nodes carry ``class="lp-g-<category>"`` (see :func:`litproof.ledger.category`)
so that the site's stylesheet colours them for either colour scheme; the DOT
colours are the light-scheme fallback. Every node is a link (``URL``) to its
item. The layout itself is Graphviz's, run by
:meth:`litproof.mathjax.MathRenderer.render_dot`; :func:`clean_svg` makes its
output fit to inline in a page.

Examples
--------
>>> reduce_edges({("a", "b"), ("b", "c"), ("a", "c")})
[('a', 'b'), ('b', 'c')]
>>> family("lc-count-k3"), family("a12-entry-31"), family("eq-10-1")
('lc-count-k', 'a12-entry-', None)
"""

from __future__ import annotations

import html
import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from itertools import pairwise
from typing import Any

from .ledger import CATEGORIES, category, owner
from .library import Library
from .model import Derivation

__all__ = ["Graph", "as_list", "chapter_graph", "clean_svg", "family", "paper_graph", "reduce_edges", "to_dot"]

#: Light-scheme fill and border of each category (the stylesheet overrides them).
COLOURS = {
    "proved": ("#e8f5e9", "#2e7d32"),
    "printed": ("#ffebee", "#c62828"),
    "witness": ("#fff3e0", "#e65100"),
    "definition": ("#e3f2fd", "#1565c0"),
    "figure": ("#f5f5f5", "#616161"),
    "other": ("#efebe9", "#6d4c41"),
    "external": ("#ffffff", "#9e9e9e"),
}

_FAMILY = re.compile(r"(.+[a-z]-?)(\d+)\Z")


def family(id: str) -> str | None:
    """Return the prefix of an id that ends in a number after a letter (``lc-count-k3`` -> ``lc-count-k``), or None."""
    m = _FAMILY.match(id)
    return m.group(1) if m and not m.group(1)[-2:-1].isdigit() else None


@dataclass
class Node:
    """One box of the graph: an item, a family of items, a step or an item of another chapter."""

    id: str
    label: str
    category: str
    url: str | None = None
    tooltip: str = ""
    cluster: str | None = None


@dataclass
class Graph:
    """Nodes, edges and the titles of the clusters they sit in."""

    nodes: dict[str, Node] = field(default_factory=dict)
    edges: list[tuple[str, str]] = field(default_factory=list)
    clusters: dict[str, str] = field(default_factory=dict)
    """Cluster id -> its title, in drawing order."""
    inner: dict[str, str] = field(default_factory=dict)
    """Cluster id -> the cluster it sits in (a derivation's steps inside a chapter)."""


def reduce_edges(edges: Iterable[tuple[str, str]]) -> list[tuple[str, str]]:
    """Return the edges that no longer path implies (kept as they are where the graph has a cycle)."""
    succ: dict[str, set[str]] = {}
    for a, b in edges:
        if a != b:
            succ.setdefault(a, set()).add(b)
    reach: dict[str, set[str]] = {}

    def reachable(n: str, path: frozenset) -> set[str]:
        if n in reach:
            return reach[n]
        out: set[str] = set()
        for m in succ.get(n, ()):
            if m not in path:
                out |= {m} | reachable(m, path | {m})
        reach[n] = out
        return out

    kept = []
    for a in sorted(succ):
        for b in sorted(succ[a]):
            if not any(b in reachable(c, frozenset({a, c})) for c in succ[a] if c != b):
                kept.append((a, b))
    return kept


def _label(entry: Mapping[str, Any]) -> str:
    label = entry.get("label")
    return f"{entry['id']}\n{label}" if label and label.strip("()") not in entry["id"] else entry["id"]


def _group_key(entry: Mapping[str, Any]) -> tuple[str, str, str] | None:
    """Items that share a paper number (or an id family) and a verdict share one node of the paper graph."""
    prefix = entry.get("label") or family(entry["id"])
    return (entry["chapter"], prefix, category(entry)) if prefix else None


def _group_label(prefix: str, members: list[Mapping[str, Any]]) -> str:
    """``(a.15) ×5`` for a paper number, ``lc-count-k1…7`` for a family of consecutive ranks."""
    if prefix.startswith("("):
        return f"{prefix} ×{len(members)}\n{members[0]['id']} …"
    numbers = sorted(int(m["id"][len(prefix) :]) for m in members)
    if numbers == list(range(numbers[0], numbers[-1] + 1)):
        return f"{prefix}{numbers[0]}…{numbers[-1]}"
    return f"{prefix}… ×{len(numbers)}"


def paper_graph(
    report: Mapping[str, Any],
    href: Callable[[str], str | None],
    chapter_title: Mapping[str, str],
    meaning: Mapping[str, str] | None = None,
) -> Graph:
    """Return the whole-paper graph: definitions, claims and derivations, clustered by chapter."""
    meaning = meaning or {}
    entries = [e for e in report["items"] if e["kind"] in {"definition", "claim", "derivation"}]
    groups: dict[tuple[str, str, str], list[Mapping[str, Any]]] = {}
    for e in entries:
        key = _group_key(e)
        if key:
            groups.setdefault(key, []).append(e)
    merged: dict[str, str] = {}
    g = Graph()
    for e in entries:
        key = _group_key(e)
        members = groups.get(key, []) if key else []
        if key is not None and len(members) >= (2 if key[1].startswith("(") else 3):
            node_id = "/".join(key)
            merged[e["id"]] = node_id
            if node_id not in g.nodes:
                first = members[0]
                g.nodes[node_id] = Node(
                    node_id,
                    _group_label(key[1], members),
                    category(e),
                    href(first["id"]),
                    meaning.get(first["id"], first["name"]),
                    e["chapter"],
                )
            continue
        g.nodes[e["id"]] = Node(
            e["id"], _label(e), category(e), href(e["id"]), meaning.get(e["id"], e["name"]), e["chapter"]
        )
    for e in entries:
        g.clusters.setdefault(e["chapter"], chapter_title.get(e["chapter"], e["chapter"]))
    edges = set()
    for e in entries:
        target = merged.get(e["id"], e["id"])
        for dep in e["depends_on"]:
            source = merged.get(owner(dep), owner(dep))
            if source in g.nodes and source != target:
                edges.add((source, target))
    g.edges = reduce_edges(edges)
    return g


def _chapter_nodes(
    g: Graph,
    mine: list[Mapping[str, Any]],
    home: str,
    href: Callable[[str], str | None],
    step_word: str,
    meaning: Mapping[str, str],
) -> tuple[set[tuple[str, str]], dict[str, str]]:
    """Add a chapter's nodes and derivation boxes to ``g``; return the step-to-step edges and the last steps."""
    last_step: dict[str, str] = {}
    edges: set[tuple[str, str]] = set()
    for e in mine:
        if e["kind"] == "derivation":
            g.clusters[f"derivation:{e['id']}"] = f"{e['id']} {e['label'] or ''}".strip()
            g.inner[f"derivation:{e['id']}"] = home
        elif e["kind"] == "step":
            n = e["id"].rsplit("/step-", 1)[1]
            g.nodes[e["id"]] = Node(
                e["id"],
                f"{step_word} {n}",
                category(e),
                href(e["id"]),
                meaning.get(e["id"], ""),
                f"derivation:{owner(e['id'])}",
            )
            previous = f"{owner(e['id'])}/step-{int(n) - 1}"
            if previous in g.nodes:
                edges.add((previous, e["id"]))
            last_step[owner(e["id"])] = e["id"]
        else:
            g.nodes[e["id"]] = Node(
                e["id"], _label(e), category(e), href(e["id"]), meaning.get(e["id"], e["name"]), home
            )
    return edges, last_step


def _uses(library: Library, entry: Mapping[str, Any]) -> list[str]:
    """Return the ids a report entry draws edges from: a step's citations, else the item's dependencies."""
    if entry["kind"] == "step":
        item = library.items.get(owner(entry["id"]))
        n = int(entry["id"].rsplit("/step-", 1)[1])
        return list(item.steps[n - 1].by) if isinstance(item, Derivation) else []
    return list(entry["depends_on"])


def chapter_graph(
    report: Mapping[str, Any],
    library: Library,
    chapter: str,
    href: Callable[[str], str | None],
    step_word: str,
    chapter_title: Mapping[str, str],
    meaning: Mapping[str, str] | None = None,
) -> Graph:
    """Return one chapter's graph: its items, each derivation's steps in a box, and what it uses from elsewhere."""
    meaning = meaning or {}
    by_id = {e["id"]: e for e in report["items"]}
    mine = [
        e
        for e in report["items"]
        if e["chapter"] == chapter and e["kind"] in {"definition", "claim", "derivation", "step"}
    ]
    g = Graph()
    home = f"chapter:{chapter}"  # cluster keys are prefixed: a derivation may share its chapter's id
    g.clusters[home] = chapter_title.get(chapter, chapter)
    edges, last_step = _chapter_nodes(g, mine, home, href, step_word, meaning)

    def node_for(dep: str) -> str | None:
        """Return the node an edge from ``dep`` starts at: the item, a derivation's last step, or a dashed outsider."""
        if dep in last_step:
            return last_step[dep]
        if dep in g.nodes:
            return dep
        e = by_id.get(dep) or by_id.get(owner(dep))
        if e is None or e["kind"] == "variable":
            return None
        if e["chapter"] != chapter:
            g.nodes.setdefault(
                e["id"], Node(e["id"], _label(e), "external", href(e["id"]), meaning.get(e["id"], e["name"]), None)
            )
            return e["id"]
        return None

    for e in mine:
        if e["kind"] == "derivation":
            continue
        for dep in _uses(library, e):
            source = node_for(dep)
            if source is not None and source != e["id"]:
                edges.add((source, e["id"]))
    g.edges = reduce_edges(edges)
    return g


def _q(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def _node_dot(node: Node) -> str:
    fill, border = COLOURS[node.category]
    style = "rounded,filled,dashed" if node.category == "external" else "rounded,filled"
    attrs = [
        f"label={_q(node.label)}",
        f'class="lp-g-{node.category}"',
        f"fillcolor={_q(fill)}",
        f"color={_q(border)}",
        f'style="{style}"',
    ]
    if node.url:
        attrs += [f"URL={_q(node.url)}", 'target="_top"', f"tooltip={_q(node.tooltip or node.label)}"]
    return f"  {_q(node.id)} [{', '.join(attrs)}];"


def _rows(graph: Graph, cid: str, width: int) -> list[str]:
    """Invisible edges that set a cluster's unconnected nodes out in rows of ``width``, not one long column."""
    linked = {n for edge in graph.edges for n in edge}
    alone = [n.id for n in graph.nodes.values() if n.cluster == cid and n.id not in linked]
    out = []
    for start in range(0, len(alone), width):
        row = alone[start : start + width]
        out += [f"  {_q(a)} -> {_q(b)} [style=invis];" for a, b in pairwise(row)]
    return out


def to_dot(graph: Graph, rankdir: str = "TB", row: int = 6) -> str:
    """Return the DOT text of ``graph``: clusters as boxes, nodes as coloured links."""
    lines = [
        "digraph litproof {",
        f'  graph [rankdir={rankdir}, bgcolor="transparent", fontname="Helvetica,Arial,sans-serif", fontsize=12, '
        "nodesep=0.12, ranksep=0.3, compound=true];",
        '  node [shape=box, fontname="Helvetica,Arial,sans-serif", fontsize=10, height=0.28, margin="0.08,0.03", '
        "penwidth=1.4];",
        '  edge [arrowsize=0.55, color="#90a4ae", class="lp-g-edge"];',
    ]

    def cluster(cid: str, indent: str) -> list[str]:
        out = [
            f"{indent}subgraph {_q('cluster_' + cid)} {{",
            f'{indent}  label={_q(graph.clusters[cid])}; class="lp-g-cluster"; color="#b0bec5"; style="rounded";',
        ]
        out += [indent + _node_dot(n) for n in graph.nodes.values() if n.cluster == cid]
        for inner, parent in graph.inner.items():
            if parent == cid:
                out += cluster(inner, indent + "  ")
        out.append(f"{indent}}}")
        return out

    for cid in graph.clusters:
        if cid not in graph.inner:
            lines += cluster(cid, "  ")
    lines += [_node_dot(n) for n in graph.nodes.values() if n.cluster is None or n.cluster not in graph.clusters]
    lines += [f"  {_q(a)} -> {_q(b)};" for a, b in graph.edges]
    for cid in graph.clusters:
        lines += _rows(graph, cid, row)
    lines.append("}")
    return "\n".join(lines) + "\n"


def clean_svg(svg: str, title: str) -> str:
    """Return Graphviz's SVG ready to inline: no prolog or comments, no ids that could clash, a title.

    The drawing is kept out of the site's search index (``data-search-exclude``, which the
    theme's search honours): its texts are Graphviz's names for nodes, edges and clusters
    (``def-F->eq-24``, ``cluster_pinhole``), and the list beside it says the same in words.
    """
    svg = svg[svg.find("<svg") :]
    svg = re.sub(r"<!--.*?-->", "", svg, flags=re.DOTALL)
    svg = re.sub(r' id="[^"]*"', "", svg).replace("&#45;", "-")  # Graphviz writes every hyphen as an entity
    svg = svg.replace("<svg ", f'<svg role="img" aria-label="{title}" class="lp-graph-svg" data-search-exclude ', 1)
    return svg.strip()


def as_list(graph: Graph, strings: Mapping[str, str]) -> str:
    """Return the graph as nested lists, cluster by cluster: each node, its status and what it uses.

    The lists serve phones and screen readers, where the drawing does not.
    """
    uses: dict[str, list[str]] = {}
    for a, b in graph.edges:
        uses.setdefault(b, []).append(a)

    def link(node: Node) -> str:
        text = html.escape(node.label.replace("\n", " "))
        return f'<a href="{html.escape(node.url)}">{text}</a>' if node.url else text

    def item(node: Node) -> str:
        badge = ""
        if node.category != "external":
            words = html.escape(strings["cat_" + node.category])
            badge = f' <span class="lp-ledger-cat lp-cat-{node.category}">{words}</span>'
        used = ", ".join(link(graph.nodes[u]) for u in uses.get(node.id, []) if u in graph.nodes)
        tail = f"; {strings['graph_uses']} {used}" if used else ""
        return f"<li>{link(node)}{badge}{tail}</li>"

    def cluster(cid: str) -> str:
        inner = "".join(item(n) for n in graph.nodes.values() if n.cluster == cid)
        inner += "".join(
            f"<li>{html.escape(graph.clusters[c])}{cluster(c)}</li>"
            for c, parent in graph.inner.items()
            if parent == cid
        )
        return f"<ul>{inner}</ul>"

    parts = [f"<h2>{html.escape(graph.clusters[c])}</h2>{cluster(c)}" for c in graph.clusters if c not in graph.inner]
    outside = [n for n in graph.nodes.values() if n.cluster is None or n.cluster not in graph.clusters]
    if outside:
        parts.append(f"<h2>{html.escape(strings['graph_external'])}</h2><ul>{''.join(item(n) for n in outside)}</ul>")
    summary = f"<summary>{html.escape(strings['graph_as_list'])}</summary>"
    return f'<details class="lp-graph-list">{summary}{"".join(parts)}</details>'


def legend(strings: Mapping[str, str], categories: Iterable[str] = CATEGORIES[:4]) -> str:
    """Return the legend: one swatch per category, with its words."""
    items = "".join(f'<li><span class="lp-swatch lp-g-{c}"></span>{strings["cat_" + c]}</li>' for c in categories)
    return f'<ul class="lp-graph-legend" aria-label="{strings["graph_legend"]}">{items}</ul>'
