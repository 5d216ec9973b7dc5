"""Generated pages: the claims ledger, the dependency graphs and the report, as MkDocs files.

Explanation
===========
:func:`generated_files` turns the report (:func:`litproof.verify.write_report`)
into pages that no author writes by hand: ``claims.md`` (the ledger of
:mod:`litproof.ledger`), ``graphs/index.md`` (the whole-paper graph of
:mod:`litproof.graph`) and one ``graphs/<chapter>.md`` per chapter, plus
``report.json`` and ``report.schema.json`` for machines. :func:`add_nav` puts
the ledger and the graph into the nav. The MkDocs plugin calls both; the layout
of each graph is drawn by the ``render_dot`` callable it passes (Graphviz).
"""

from __future__ import annotations

import html
import json
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mkdocs.structure.files import File
from mkdocs.utils import get_relative_url

from .graph import Graph, as_list, chapter_graph, clean_svg, legend, paper_graph, to_dot
from .ledger import LEDGER_KEYS, Ledger, chapter_pages, ledger_markdown, meanings
from .library import Library
from .render import anchor

if TYPE_CHECKING:
    from mkdocs.config.defaults import MkDocsConfig

__all__ = ["GENERATED_KEYS", "GRAPH_PAGE", "LEDGER_PAGE", "SCHEMA", "add_nav", "generated_files", "nav_titles"]

GENERATED_KEYS = LEDGER_KEYS
LEDGER_PAGE = "claims.md"
GRAPH_PAGE = "graphs/index.md"
SCHEMA = Path(__file__).with_name("report.schema.json")


def nav_titles(nav: Any) -> dict[str, str]:
    """Return ``{source path: title}`` for every page named in a MkDocs nav, in nav order."""
    out: dict[str, str] = {}
    for entry in nav or []:
        if isinstance(entry, str):
            out.setdefault(entry, entry)
        elif isinstance(entry, dict):
            for title, value in entry.items():
                if isinstance(value, str):
                    out.setdefault(value, title)
                else:
                    out.update({k: v for k, v in nav_titles(value).items() if k not in out})
    return out


def add_nav(config: MkDocsConfig, strings: Mapping[str, str]) -> None:
    """Append the ledger and the whole-paper graph to an explicit nav (an automatic nav finds them itself)."""
    nav = config.get("nav")
    if not isinstance(nav, list):
        return
    have = nav_titles(nav)
    for title, page in ((strings["ledger_title"], LEDGER_PAGE), (strings["graph_title"], GRAPH_PAGE)):
        if page not in have:
            nav.append({title: page})


def _hrefs(
    report: Mapping[str, Any], shown: Mapping[str, str], page_urls: Mapping[str, str], here: str
) -> Callable[[str], str | None]:
    """Return a function giving the link from page URL ``here`` to an item's anchor (None: no page shows it)."""

    def href(id: str) -> str | None:
        page = shown.get(id)
        if page is None or page not in page_urls:
            return None
        return get_relative_url(page_urls[page], here) + "#" + anchor(id)

    return href


def _graph_page(
    title: str, intro: str, svg: str, graph: Graph, strings: Mapping[str, str], extra: str = "", external: bool = False
) -> str:
    cats = ["proved", "printed", "witness", "definition"]
    legend_html = legend(strings, cats)
    if external:
        legend_html = legend_html.replace(
            "</ul>", f'<li><span class="lp-swatch lp-g-external"></span>{strings["graph_external"]}</li></ul>'
        )
    body = "\n".join(line for line in svg.splitlines() if line.strip())
    return "\n\n".join(
        [
            "---\nhide:\n  - toc\n---",
            f"# {title}",
            intro,
            f'<div markdown="0">{legend_html}</div>',
            f'<div class="lp-graph" markdown="0">\n{body}\n</div>',
            strings["graph_phone"],
            f'<div markdown="0">{as_list(graph, strings)}</div>',
            extra,
            "",
        ]
    )


def generated_files(
    config: MkDocsConfig,
    report: Mapping[str, Any],
    library: Library,
    strings: Mapping[str, str],
    page_urls: Mapping[str, str],
    render_dot: Callable[[str], str],
) -> list[File]:
    """Return the generated files: ledger, graphs, report and schema."""
    titles = {k: v for k, v in nav_titles(config.get("nav")).items() if k in page_urls}
    shown = {e["id"]: e["shown_on"] for e in report["items"] if e.get("shown_on")}
    chapter_page = chapter_pages(report["items"])
    chapter_title = {ch: titles.get(page, ch) for ch, page in chapter_page.items()}
    docs = Path(config["docs_dir"])
    texts = {src: (docs / src).read_text(encoding="utf-8") for src in page_urls if (docs / src).is_file()}
    meaning = meanings(library, texts)
    out = []

    here = "claims/" if config.get("use_directory_urls", True) else "claims.html"
    pdf = f'<a href="{get_relative_url("notes.pdf", here)}">notes.pdf</a>'
    ledger = Ledger(
        strings,
        _hrefs(report, shown, page_urls, here),
        page_title=titles,
        page_href={src: get_relative_url(url, here) for src, url in page_urls.items()},
        meaning=meaning,
        links={"graph": "graphs/index.md", "report": "report.json", "schema": "report.schema.json", "pdf": pdf},
    )
    out.append(File.generated(config, LEDGER_PAGE, content=ledger_markdown(report, ledger)))

    chapters = [
        ch for ch in chapter_page if any(e["chapter"] == ch and e["kind"] != "variable" for e in report["items"])
    ]
    graph_here = "graphs/" if config.get("use_directory_urls", True) else "graphs/index.html"
    whole = paper_graph(report, _hrefs(report, shown, page_urls, graph_here), chapter_title, meaning)
    svg = clean_svg(render_dot(to_dot(whole)), html.escape(strings["graph_title"]))
    links = "\n".join(f"- [{chapter_title[ch]}]({ch}.md)" for ch in chapters)
    intro = strings["graph_intro"].format(ledger="../claims.md")
    out.append(
        File.generated(
            config,
            GRAPH_PAGE,
            content=_graph_page(
                strings["graph_title"], intro, svg, whole, strings, f"## {strings['graph_chapters']}\n\n{links}"
            ),
        )
    )

    for ch in chapters:
        page_here = f"graphs/{ch}/" if config.get("use_directory_urls", True) else f"graphs/{ch}.html"
        g = chapter_graph(
            report, library, ch, _hrefs(report, shown, page_urls, page_here), strings["step"], chapter_title, meaning
        )
        title = strings["graph_chapter_title"].format(chapter=chapter_title[ch])
        svg = clean_svg(render_dot(to_dot(g)), html.escape(title))
        intro = strings["graph_chapter_intro"].format(
            chapter=f"../{chapter_page[ch]}", whole="index.md", ledger="../claims.md"
        )
        out.append(
            File.generated(config, f"graphs/{ch}.md", content=_graph_page(title, intro, svg, g, strings, external=True))
        )

    out.append(File.generated(config, "report.json", content=json.dumps(report, indent=2, ensure_ascii=False) + "\n"))
    out.append(File.generated(config, "report.schema.json", content=SCHEMA.read_text(encoding="utf-8")))
    return out
