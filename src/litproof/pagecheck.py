"""The fast page check: render every block of every page without MkDocs, so a page mistake surfaces in seconds.

Explanation
===========
:func:`check_pages` reads each Markdown page of the docs folder, finds which
page shows which item (an id shown twice is a problem), and renders the page's
blocks and claim links with :func:`litproof.render.render_page`, the renderer
the site uses, errata blocks included. Nothing is checked: each item is given
the verdict it must have, so the page check needs no proof cache and no
checker. What it finds is a list of located lines, ``page:line: message``: an
unknown id (with "did you mean"), a claim shown in a vocabulary block, a link
to a step a derivation does not have, a word of the docs rule, and a proof in
words that is missing or misplaced (:func:`litproof.render.check_words_beside`,
as the plugin checks it). MkDocs' own
checks (the nav, links between pages, anchors) stay with ``make site``.
"""

from __future__ import annotations

import fnmatch
import posixpath
from pathlib import Path
from typing import Any

from .errata import renderers
from .library import Library
from .model import Derivation, Figure
from .render import STRING_KEYS, PageContext, RenderError, check_words_beside, render_page, scan_blocks
from .verdict import Result, expected_verdict

__all__ = ["check_pages", "page_files", "placeholder_results"]


def page_files(docs: Path, exclude: str = "") -> list[Path]:
    """Return the Markdown pages below ``docs``, without those ``exclude`` (mkdocs.yml's ``exclude_docs``) names."""
    patterns = [p.strip() for p in exclude.splitlines() if p.strip() and not p.strip().startswith("#")]
    out = []
    for path in sorted(docs.rglob("*.md")):
        rel = path.relative_to(docs).as_posix()
        if any(rel.startswith(p) if p.endswith("/") else fnmatch.fnmatch(rel, p) for p in patterns):
            continue
        out.append(path)
    return out


def placeholder_results(library: Library) -> dict[str, Result]:
    """Every item and step with the verdict it must have: enough to render, nothing checked."""
    results = {}
    for item in library:
        results[item.id] = Result(id=item.id, verdict=expected_verdict(item))
        if isinstance(item, Derivation):
            for step in item.step_claims():
                results[step.id] = Result(id=step.id, verdict=expected_verdict(item))
    return results


def _url(page: str) -> str:
    """Return a page's directory URL, as MkDocs makes it (``pinhole.md`` is ``pinhole/``)."""
    stem = page.removesuffix(".md")
    return "" if stem == "index" else (stem.removesuffix("/index") + "/")


def check_pages(
    library: Library,
    strings: dict[str, Any],
    docs: Path,
    exclude: str = "",
    language: str = "en",
    proof_words: bool = True,
) -> list[str]:
    """Return every problem the pages below ``docs`` have, each one located line (``docs/page.md:12: ...``).

    ``proof_words`` is the plugin's option of that name: whether a labelled statement must have its words.
    """
    missing = [k for k in STRING_KEYS if k not in strings]
    if missing:
        return [f"{docs}: the strings lack {', '.join(missing)}; add them"]
    texts = {path.relative_to(docs).as_posix(): path.read_text(encoding="utf-8") for path in page_files(docs, exclude)}
    problems: list[str] = []
    shown: dict[str, str] = {}
    for page, text in texts.items():
        for _, id, line in scan_blocks(text):
            if id in shown:
                problems.append(f"{docs.name}/{page}:{line}: {id} is already shown on {shown[id]}")
                continue
            shown[id] = page
            item = library.items.get(id)
            if isinstance(item, Derivation):
                shown.update({step.id: page for step in item.step_claims()})
    results = placeholder_results(library)
    figures = {item.id: f"figures/{item.id}.svg" for item in library if isinstance(item, Figure)}
    for page, text in texts.items():
        here = _url(page)
        folder = posixpath.dirname(page) or "."
        ctx = PageContext(
            library,
            results,
            strings,
            f"{docs.name}/{page}",
            anchors={id: "" if src == page else f"{'../' * here.count('/')}{_url(src)}" for id, src in shown.items()},
            figure_url=figures,
            sources={id: "" if src == page else posixpath.relpath(src, folder) for id, src in shown.items()},
            hooks=renderers(),
            language=language,
        )
        try:
            render_page(text, ctx)
            check_words_beside(text, f"{docs.name}/{page}", library, required=proof_words)
        except RenderError as exc:
            problems.append(str(exc))
        except (KeyError, ValueError, TypeError) as exc:  # a block the renderer could not read: still located
            problems.append(f"{docs.name}/{page}:0: {type(exc).__name__}: {exc}")
    return problems
