"""The MkDocs plugin: glue between MkDocs events and :mod:`litproof.render`.

Each hook names its event and calls pure functions:

* ``on_config``   -- import the content package, check every claim (cached), and
  register the blocks as pymdownx.superfences custom fences;
* ``on_files``    -- find which page shows which item; add the generated pages of
  :mod:`litproof.generated` (the claims ledger, the dependency graphs, ``report.json``);
* ``on_page_markdown`` -- apply the docs rule and rewrite claim links; the blocks
  stay fences, which superfences hands to :meth:`LitproofPlugin.format_fence`;
* ``on_page_content``  -- replace every formula by SVG (one MathJax process per build),
  make ids unique, and collect one search entry per claim;
* ``on_post_page``     -- drop the formulas' hidden words once the search index has read them;
* ``on_post_build``    -- add the claims to the search index, copy figures, write the report.
"""

from __future__ import annotations

import hashlib
import importlib
import inspect
import logging
import posixpath
import re
import shutil
import sys
import time
from collections.abc import Callable
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml
from mkdocs.config import config_options as opt
from mkdocs.config.base import Config
from mkdocs.config.config_options import ExtraScriptValue
from mkdocs.exceptions import PluginError
from mkdocs.plugins import BasePlugin, event_priority
from mkdocs.structure.files import File
from mkdocs.utils import get_relative_url
from pymdownx.superfences import SuperFencesException

from .coverage import coverage_problems
from .errata import renderers
from .generated import add_nav, generated_files
from .ledger import used_by
from .library import Library
from .mathjax import MathError, MathRenderer, drop_speech_text, replace_math, speech_words
from .model import Claim, Derivation, Figure, Item, LibraryError
from .numbering import departure_problems, package_verdict_problems
from .pages import (
    add_search_entries,
    break_names_at_underscores,
    claim_entries,
    figure_alt_in_words,
    name_search_dialog,
    unique_code_ids,
    unique_heading_ids,
)
from .render import (
    KINDS,
    PageContext,
    RenderError,
    anchor,
    check_prose,
    check_words,
    check_words_beside,
    format_fence,
    place_words,
    prepare_page,
    prose_of,
    render_page,
    scan_blocks,
    scan_fences,
    unrendered,
)
from .settings import Settings
from .texclass import TexClasses, default_classes
from .verify import failures, write_report
from .words import StringsError
from .words import load_strings as load_words

if TYPE_CHECKING:
    from mkdocs.config.defaults import MkDocsConfig
    from mkdocs.structure.files import Files
    from mkdocs.structure.pages import Page

__all__ = ["LitproofConfig", "LitproofPlugin"]

log = logging.getLogger("mkdocs.plugins.litproof")

#: the stylesheet MathJax's SVG output expects, written by MathJax itself (the plugin lists it in extra_css)
MATHJAX_CSS = "assets/mathjax-svg.css"
#: the packaged stylesheets and scripts (``litproof/assets/``), each at its URL in the site; the plugin adds them
ASSETS = ("assets/litproof/litproof.css", "assets/litproof/errata.css", "assets/litproof/ledger.js")


class FenceError(SuperFencesException, PluginError):
    """A located problem in a block; superfences lets it through instead of showing the block as code."""


def custom_fences(format: Callable[..., str]) -> list[dict[str, Any]]:
    """Return the superfences ``custom_fences`` entries for every block kind, all formatted by ``format``."""
    return [{"name": kind, "class": f"lp-{kind}", "format": format} for kind in KINDS]


def register_fences(config: MkDocsConfig, format: Callable[..., str]) -> None:
    """Add our blocks to the superfences configuration (which must be enabled)."""
    if "pymdownx.superfences" not in config.markdown_extensions:
        raise PluginError(
            "litproof: add pymdownx.superfences to markdown_extensions in mkdocs.yml; "
            "the claim blocks are its custom fences"
        )
    settings = config.mdx_configs.setdefault("pymdownx.superfences", {})
    theirs = [f for f in settings.get("custom_fences", []) if f.get("name") not in KINDS]
    settings["custom_fences"] = theirs + custom_fences(format)


class LitproofConfig(Config):
    """Options of the ``litproof`` plugin."""

    package = opt.Type(str, default="derivations")
    """The content package whose modules define the chapters."""

    strings = opt.Optional(opt.File(exists=True))
    """A YAML file of the paper's own words, each overriding a packaged default of the same key."""

    language = opt.Type(str, default="en")
    """The language of the packaged default words (``litproof/strings/<language>.yml``) and of the badges'
    verdict words (a key of ``litproof.verdict_words.WORDS``), e.g. ``ru``."""

    node_modules = opt.Type(str, default="node_modules")
    """Where ``npm ci`` installed MathJax, relative to mkdocs.yml."""

    cache_dir = opt.Type(str, default="build/cache")
    """Where proof results and drawn figures are cached, relative to mkdocs.yml."""

    report = opt.Type(str, default="build/report.json")
    """Where to write the report, relative to mkdocs.yml."""

    speech_locale = opt.Type(str, default="en")
    """The language in which MathJax's speech rule engine reads each formula (its aria-label), e.g. ``de``."""

    fresh = opt.Type(bool, default=False)
    """Ignore the proof cache (also set by the environment variable LITPROOF_FRESH=1)."""

    samples = opt.Type(int, default=24)
    """The numeric points every PROVED claim is confirmed at (8 at least; :class:`~litproof.settings.Settings`)."""

    timeout = opt.Type((int, float), default=20.0)
    """The time limit per claim, in seconds; read by :class:`~litproof.settings.Settings`."""

    proof_words = opt.Type(bool, default=True)
    """Refuse a page that shows a derivation, or a claim with a paper number, without a proof in words beside it."""


def load_strings(path: str | None, language: str = "en", classes: TexClasses | None = None) -> dict[str, str]:
    """Load the packaged words of ``language`` with the project's file ``path`` over them (see :mod:`.words`).

    Every string is checked: its fields, the docs rule, and the verdict words, which
    the engine owns (:mod:`litproof.verdict_words`) and no strings file may define.
    """
    try:
        return load_words(path, language, classes)
    except StringsError as exc:
        raise PluginError(str(exc)) from None


def add_assets(config: MkDocsConfig) -> None:
    """List the packaged stylesheets and scripts first in ``extra_css`` and ``extra_javascript``.

    The project's own come after, so that its rules win; one it lists itself is not listed twice.
    """
    css = [MATHJAX_CSS, *(a for a in ASSETS if a.endswith(".css"))]
    config.extra_css[:0] = [a for a in css if a not in config.extra_css]
    listed = {str(s) for s in config.extra_javascript}
    scripts: list[Any] = [ExtraScriptValue(a) for a in ASSETS if a.endswith(".js") and a not in listed]
    config.extra_javascript[:0] = scripts


def asset_files(config: MkDocsConfig) -> list[File]:
    """Return the packaged stylesheets and scripts as generated files of the site."""
    folder = resources.files("litproof") / "assets"
    return [File.generated(config, a, content=(folder / posixpath.basename(a)).read_bytes()) for a in ASSETS]


def _titles(nav: Any) -> list[str]:
    """Every title of a nav, at any depth."""
    if isinstance(nav, list):
        return [t for entry in nav for t in _titles(entry)]
    if isinstance(nav, dict):
        return [t for title, below in nav.items() for t in [str(title), *_titles(below)]]
    return []


def _nav_lines(text: str) -> dict[str, int]:
    """Return the line of mkdocs.yml on which each nav title is written (as YAML reads it: quoted, escaped, ...)."""
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError:
        return {}
    lines: dict[str, int] = {}

    def walk(node: yaml.Node) -> None:
        if isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                lines.setdefault(str(key.value), key.start_mark.line + 1)
                walk(value)
        elif isinstance(node, yaml.SequenceNode):
            for item in node.value:
                walk(item)

    if isinstance(root, yaml.MappingNode):
        for key, value in root.value:
            if key.value == "nav":
                walk(value)
    return lines


def check_nav_titles(nav: Any, config_file: Path, classes: TexClasses | None = None) -> None:
    """Apply the docs rule to the nav's titles, naming the line of mkdocs.yml that holds a broken one."""
    lines = _nav_lines(config_file.read_text(encoding="utf-8")) if config_file.exists() else {}
    for title in _titles(nav or []):
        try:
            check_words(title, config_file.name, lines.get(title, 0), "of a nav title", classes)
        except RenderError as exc:
            raise PluginError(f"litproof: {exc}") from exc


#: a line that includes another file (pymdownx.snippets): ``--8<-- "docs/vectors/table.md"``
SNIPPET = re.compile(r'^[ \t]*-+8<-+[ \t]+"([^"]+)"[ \t]*$', re.MULTILINE)


def check_snippets(markdown: str, root: Path, classes: TexClasses | None = None) -> None:
    """Apply the docs rule to every file a page's prose includes (not its code blocks), naming that file and line."""
    for name in SNIPPET.findall(prose_of(markdown)):
        path = root / name
        if path.is_file():
            check_prose(path.read_text(encoding="utf-8"), name, classes=classes)


def import_library(package: str) -> Library:
    """Import (or re-import, for ``mkdocs serve``) the content package."""
    for name in [m for m in sys.modules if m == package or m.startswith(package + ".")]:
        del sys.modules[name]
    importlib.invalidate_caches()
    return Library.from_package(package)


class LitproofPlugin(BasePlugin[LitproofConfig]):
    """Show checked claims on MkDocs pages."""

    def on_config(self, config: MkDocsConfig) -> MkDocsConfig:
        """MkDocs ``config`` event: import the content and check every claim."""
        self.root = Path(config.config_file_path).resolve().parent
        cache_dir, fresh = self.root / self.config.cache_dir, self.config.fresh or None
        try:
            self.settings = Settings.load(
                self.root, config_file=Path(config.config_file_path), cache_dir=cache_dir, fresh=fresh
            )
        except LibraryError as exc:  # a bad setting: one located line
            raise PluginError(f"litproof: {exc}") from None
        self.settings.put_root_on_path()
        self.classes = default_classes(
            self.root / self.config.node_modules, self.root / self.config.cache_dir / "texclass.json"
        )
        self.strings = load_strings(self.config.strings, self.config.language, self.classes)
        check_nav_titles(config.nav, Path(config.config_file_path), self.classes)
        try:
            self.library = import_library(self.config.package)
        except (ImportError, ValueError) as exc:
            raise PluginError(f"litproof: cannot load {self.config.package!r}: {exc}") from exc
        verifier = self.settings.verifier(self.library)
        start = time.perf_counter()
        self.results = verifier.run()
        self.verify_seconds = time.perf_counter() - start
        verdicts = {id: r.verdict.value for id, r in self.results.items()}
        for line in departure_problems(self.library.items, self.library.direct_dependencies):
            log.info("litproof: %s", line)  # as make verify, a warning: relatedness is judged, not decided
        contradicted = coverage_problems(self.library)
        contradicted += package_verdict_problems(self.config.package, self.library.items, verdicts)
        if contradicted:
            raise PluginError("litproof: " + "\n".join(contradicted))
        self.renderer = getattr(self, "renderer", None) or MathRenderer(
            self.root / self.config.node_modules,
            cache=self.root / self.config.cache_dir / "math.json",
            locale=self.config.speech_locale,
            words=speech_words(self.strings),
        )
        self.search_entries: list[dict[str, str]] = []
        self.figures: dict[str, Path] = {}
        register_fences(config, self.format_fence)
        repo = (config.repo_url or "").rstrip("/")
        self.source_url = f"{repo}/blob/HEAD/{{path}}#L{{line}}" if repo else None
        add_nav(config, self.strings)
        add_assets(config)
        return config

    def on_files(self, files: Files, config: MkDocsConfig) -> Files:
        """MkDocs ``files`` event: map every shown id to the page that shows it."""
        self.shown: dict[str, str] = {}
        for file in files.documentation_pages():
            assert file.abs_src_path is not None, "a documentation page is read from docs_dir"
            text = Path(file.abs_src_path).read_text(encoding="utf-8")
            for _, id, line in scan_blocks(text):
                if id in self.shown:
                    raise PluginError(f"litproof: {file.src_uri}:{line}: {id} is already shown on {self.shown[id]}")
                self.shown[id] = file.src_uri
                item = self.library.items.get(id)
                if isinstance(item, Derivation):
                    for step in item.step_claims():
                        self.shown[step.id] = file.src_uri
        self.page_urls = {f.src_uri: f.url for f in files.documentation_pages()}
        files.append(File.generated(config, MATHJAX_CSS, content=self.renderer.stylesheet()))
        for file in asset_files(config):
            files.append(file)
        report = write_report(
            self.library, self.results, self.root / self.config.report, self.verify_seconds, shown=self.shown
        )
        for file in generated_files(
            config, report, self.library, self.strings, self.page_urls, self.renderer.render_dot
        ):
            files.append(file)
        self.used_by = used_by(report["items"])
        return files

    def on_page_markdown(self, markdown: str, page: Page, config: MkDocsConfig, files: Files) -> str:
        """MkDocs ``page_markdown`` event: render blocks and claim links."""
        here = page.file.url
        anchors = {
            id: ("" if src == page.file.src_uri else get_relative_url(self.page_urls[src], here))
            for id, src in self.shown.items()
        }
        folder = posixpath.dirname(page.file.src_uri) or "."
        sources = {
            id: ("" if src == page.file.src_uri else posixpath.relpath(src, folder)) for id, src in self.shown.items()
        }
        figure_url: dict[str, str] = {}
        for _, id, _ in scan_blocks(markdown):
            if isinstance(self.library.items.get(id), Figure):
                figure_url[id] = get_relative_url(f"figures/{self._draw(id).name}", here)
        ctx = PageContext(
            self.library,
            self.results,
            self.strings,
            page.file.src_uri,
            anchors,
            figure_url,
            source_url=self.source_url,
            used_by=self.used_by,
            sources=sources,
            hooks=renderers(),
            classes=self.classes,
            language=self.config.language,
            generated=page.file.generated_by is not None,
        )
        self._page_ctx, self._fences = ctx, scan_fences(markdown)
        try:
            check_snippets(markdown, self.root, self.classes)
            self._markdown = markdown
            return prepare_page(markdown, ctx, self._fences)
        except RenderError as exc:
            raise PluginError(f"litproof: {exc}") from exc

    def format_fence(
        self, source: str, language: str, css_class: str, options: dict[str, Any], md: Any, **kwargs: Any
    ) -> str:
        """Render a block of any kind for superfences, or fail with its page and line."""
        try:
            return format_fence(self._page_ctx, self._fences, language, source)
        except RenderError as exc:
            raise FenceError(f"litproof: {exc}") from exc

    def _number_words(self, number: str) -> str:
        """Say an equation number at the end of a formula's name: ``equation 2c, as printed``."""
        return self.strings["speech_number"].format(number=number)

    def on_page_content(self, html: str, page: Page, config: MkDocsConfig, files: Files) -> str:
        """MkDocs ``page_content`` event: refuse blocks Markdown did not render; formulas become SVG."""
        lost = unrendered(self._fences, html)
        if lost:
            f = lost[0]
            raise PluginError(
                f"litproof: {page.file.src_uri}:{f.start}: this {f.kind} block was not rendered; "
                "Markdown read it as code (indent it as its container requires, or do not indent it)"
            )
        try:  # once the blocks are rendered: each proof in words beside its item, then into its block
            if page.file.generated_by is None:
                check_words_beside(
                    self._markdown, page.file.src_uri, self.library, self._fences, self.config.proof_words
                )
            html = place_words(html, page.file.src_uri, self._lead)
        except RenderError as exc:
            raise PluginError(f"litproof: {exc}") from exc
        # blocks are stashed HTML, unseen by MkDocs' anchor scan
        present = getattr(page, "present_anchor_ids", None)
        if present is not None:
            present |= set(re.findall(r'\bid="([^"]+)"', html))
        try:
            html = replace_math(html, self.renderer.render_many, self.renderer.glyphs, self._number_words)
        except MathError as exc:
            raise PluginError(f"litproof: {page.file.src_uri}:{self._tex_line(page, exc.tex)}: {exc}") from exc
        html = unique_code_ids(break_names_at_underscores(figure_alt_in_words(unique_heading_ids(html, page.toc))))
        items = [
            self.library.items[id]
            for id, src in self.shown.items()
            if src == page.file.src_uri and id in self.library.items
        ]
        here = {anchor(item.id): (item.id, item.label, item.name) for item in items}
        self.search_entries = [e for e in self.search_entries if not e["location"].startswith(page.url + "#")]
        self.search_entries += claim_entries(html, page.url, here)
        return html

    def on_post_page(self, output: str, page: Page, config: MkDocsConfig) -> str:
        """MkDocs ``post_page`` event: drop each formula's hidden words, which the search index has read.

        The formula keeps its ``aria-label``. The theme's search dialog is given a name.
        """
        return name_search_dialog(drop_speech_text(output))

    @event_priority(-50)  # after the theme's search plugin has written its index
    def on_post_build(self, config: MkDocsConfig) -> None:
        """MkDocs ``post_build`` event: copy figures, add claims to the search index, write the report."""
        add_search_entries(Path(config.site_dir) / "search" / "search_index.json", self.search_entries)
        target = Path(config.site_dir) / "figures"
        target.mkdir(parents=True, exist_ok=True)
        for path in self.figures.values():
            shutil.copy2(path, target / path.name)
        if (self.root / "build" / "notes.pdf").exists():  # written by `make pdf`; the ledger links to it
            shutil.copy2(self.root / "build" / "notes.pdf", Path(config.site_dir) / "notes.pdf")
        write_report(self.library, self.results, self.root / self.config.report, self.verify_seconds, shown=self.shown)
        unshown = [i.id for i in self.library if isinstance(i, (Claim, Derivation)) and i.id not in self.shown]
        if unshown:
            log.info("litproof: %d claims are shown on no page: %s", len(unshown), ", ".join(unshown))
        bad = failures(self.library, self.results)
        if bad:
            log.info("litproof: %d items are not as expected: %s", len(bad), ", ".join(r.id for r in bad))
        self.renderer.close()
        for what, cached, now in self.classes.rejected:
            log.warning(
                "litproof: %s: the TeX class cache said %r of %r, MathJax says %r; its answer was dropped",
                self.classes.cache,
                cached,
                what,
                now,
            )
        self.classes.save()

    def on_shutdown(self) -> None:
        """MkDocs ``shutdown`` event: stop the MathJax process."""
        if getattr(self, "renderer", None) is not None:
            self.renderer.close()

    # -- helpers -------------------------------------------------------------

    def _lead(self, id: str) -> str:
        """Return the words that open the proof in words of ``id``: "Proof.", or "Why it fails." as printed."""
        item = self.library.items.get(id)
        return self.strings["words_refuted" if item is not None and item.as_printed else "words_proved"]

    def _draw(self, id: str) -> Path:
        """Draw figure ``id`` once per content change, into the cache."""
        if id in self.figures:
            return self.figures[id]
        item = self.library[id]
        if not isinstance(item, Figure):
            raise TypeError(f"{id} is not a figure; only figures are drawn")
        code = inspect.getsource(item.draw)
        digest = hashlib.sha256((self.library.fingerprint(item) + code).encode()).hexdigest()[:16]
        path = self.settings.figures / f"{id}-{digest}.svg"
        if not path.exists():
            path.parent.mkdir(parents=True, exist_ok=True)
            for old in path.parent.glob(f"{id}-*.svg"):
                old.unlink()
            item.draw(path)
        self.figures[id] = path
        return path

    def _tex_line(self, page: Page, tex: str) -> int:
        """Return the source line that produced ``tex``, for error messages."""
        if page.file.abs_src_path is None:  # a generated page: no source line to name
            return 0
        source = Path(page.file.abs_src_path).read_text(encoding="utf-8")
        spot = source.find(tex)
        if spot >= 0:
            return source.count("\n", 0, spot) + 1
        for _, id, line in scan_blocks(source):
            item = self.library.items.get(id)
            if item is not None and tex in _all_tex(self, item, page):
                return line
        return 0


def _all_tex(plugin: LitproofPlugin, item: Item, page: Page) -> str:
    ctx = plugin._page_ctx
    try:
        html, _ = render_page(f"```claim\n{item.id}\n```\n", ctx)
    except RenderError:
        return ""
    import html as html_lib

    return html_lib.unescape(html)
