r"""TeX to SVG at build time: one MathJax 4 node process per build.

Explanation
===========
:class:`MathRenderer` starts ``node mathjax_svg.cjs`` once and streams JSON
lines to it, so a whole site costs one node start-up. Pages then carry plain
SVG: no math JavaScript and no fonts to fetch.
:func:`replace_math` finds the ``arithmatex`` spans in a page's HTML (those
that pymdownx.arithmatex writes for ``$...$`` and those our blocks write) and
swaps each for its SVG. A TeX error raises :class:`MathError` with the TeX.

Each formula also carries its words: MathJax's speech rule engine speaks it
(``clearspeak``), the container gets ``role="img"`` and that speech as its
``aria-label``, and a hidden copy of the words lets the search index read the
formula instead of a gap. Glyph outlines are shared: an SVG ``<use>``\ s a glyph
by id, and :func:`replace_math` puts each glyph the page uses once at its top.
Rendered formulas are kept in an optional JSON cache keyed by the script, the
MathJax version, the speech locale and the speech words, because speech costs far more than SVG.

The speech reads the notation of these notes, not the guesses of the speech
rule engine: the script's speech rules (see ``mathjax_svg.cjs``) read a
subscript as a list of indices, a superscript T as "transpose", [a]_x as the
cross-product matrix of a, and so on, with the words given as ``words`` (the
strings file's ``speech_*`` keys, without the prefix). A numbered formula's
name ends with its number: the renderer writes it on the math element as
``data-lp-number`` and :func:`replace_math` adds ``number_words`` of it.
A process first reads a canary formula with and without the rules; one in
which they change nothing (seen under load: every formula of that process was
read without them) is stopped and another started, three times at most.

:meth:`MathRenderer.render_dot` lays out a Graphviz graph in the same process.
Its drawings go in the same cache, by their DOT text (and the cache's key then
holds @viz-js/viz's version too): a build whose formulas and graphs are all
cached starts no node process.
"""

from __future__ import annotations

import hashlib
import html
import json
import re
import shutil
import subprocess
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import IO

from ._files import read_cache, write_atomically

__all__ = [
    "MathError",
    "MathRenderer",
    "drop_speech_text",
    "find_math",
    "glyph_defs",
    "replace_math",
    "share_groups",
    "speech_words",
]

SCRIPT = Path(__file__).with_name("mathjax_svg.cjs")
_MATH = re.compile(r'<(span|div) class="arithmatex([^"]*)"(?: data-lp-number="([^"]*)")?>(.*?)</\1>', re.DOTALL)
_USE = re.compile(r'href="#(mj-[^"]+)"')
_GROUP = re.compile(r'<g transform="([^"]*)">((?:<use [^>]*/>)+)</g>')
_NESTED = re.compile(r'<svg width="([\d.]+)" height="([\d.]+)"')
_SPEECH = re.compile(r'<span class="lp-speech" hidden>[^<]*</span>')
_EQN = re.compile(r'\sid="mjx-eqn:([^"]*)"')
#: A display formula wider than this, in ex, its number included, is set so that it can break (:func:`_flowing`):
#: a phone's column, and half the column of a wide page (the errata's pairs), hold about 39 ex (of 8.4 px, Roboto's).
FLOW_EX = 36.0
_MIN_WIDTH = re.compile(r'<mjx-container [^>]*?style="min-width: ([\d.]+)ex;')
_SVG_WIDTH = re.compile(r'<svg [^>]*?width="([\d.]+)ex"')
_TEX_TAG = re.compile(r"\s*\\tag(\*?)\{((?:[^{}]|\{[^{}]*\})*)\}\s*$")


class MathError(Exception):
    """A formula that MathJax could not render."""

    def __init__(self, tex: str, message: str) -> None:
        super().__init__(f"TeX error: {message} in {tex!r}")
        self.tex = tex
        self.message = message


class MathRenderer:
    """A long-lived MathJax process that renders TeX to SVG with spoken words."""

    def __init__(
        self,
        node_modules: Path,
        node: str | None = None,
        cache: Path | None = None,
        locale: str = "en",
        words: Mapping[str, str] | None = None,
    ) -> None:
        self.node_modules = Path(node_modules)
        self.node = node or shutil.which("node") or "node"
        self.locale = locale
        self.words = dict(sorted((words or {}).items()))
        self.process: subprocess.Popen[str] | None = None
        self.memo: dict[tuple[str, bool], str] = {}
        self.glyphs: dict[str, str] = {}
        self.css = ""
        self.started = 0
        self.cache = Path(cache) if cache else None
        self._stored: dict[str, dict[str, str]] = {}
        self._used: set[str] = set()
        self._drawn: dict[str, str] = {}  # Graphviz SVG by the SHA-256 of its DOT text
        self._drawn_used: set[str] = set()
        self._load()

    # -- the disk cache ------------------------------------------------------

    def _engine(self) -> str:
        versions = []
        for name in ("mathjax", "@viz-js/viz"):
            package = self.node_modules / name / "package.json"
            versions.append(
                json.loads(package.read_text(encoding="utf-8")).get("version", "") if package.exists() else ""
            )
        return hashlib.sha256(
            json.dumps([SCRIPT.read_text(encoding="utf-8"), *versions, self.locale, self.words]).encode()
        ).hexdigest()

    def _load(self) -> None:
        data = read_cache(self.cache, self._engine())
        self._stored = data.get("formulas", {})
        self._drawn = data.get("graphs", {})
        self.glyphs.update(data.get("glyphs", {}))
        self.css = data.get("css", "")

    def save(self) -> None:
        """Write the formulas and graphs rendered or reused by this renderer (and no others) to the cache."""
        if self.cache is None or not self._used:  # a build that failed before its first formula keeps the cache
            return
        self.cache.parent.mkdir(parents=True, exist_ok=True)
        formulas = {k: self._stored[k] for k in sorted(self._used) if k in self._stored}
        data = {
            "engine": self._engine(),
            "css": self.css,
            "formulas": formulas,
            "glyphs": dict(sorted(self.glyphs.items())),
            "graphs": {k: self._drawn[k] for k in sorted(self._drawn_used) if k in self._drawn},
        }
        write_atomically(self.cache, json.dumps(data, sort_keys=True))

    # -- the node process ------------------------------------------------------

    def _start(self) -> subprocess.Popen[str]:
        if self.process is None or self.process.poll() is not None:
            if self.process is not None:  # it died (a TeX error can end it): close its pipes before the next one
                for pipe in (self.process.stdin, self.process.stdout):
                    if pipe is not None:
                        pipe.close()
            if not (self.node_modules / "mathjax").is_dir():
                raise FileNotFoundError(f"MathJax is not installed under {self.node_modules}; run `npm ci`")
            for _ in range(3):  # a process whose speech rules do not take effect is stopped, and another started
                self.process = subprocess.Popen(
                    [self.node, str(SCRIPT), str(self.node_modules), self.locale, json.dumps(self.words)],
                    stdin=subprocess.PIPE,
                    stdout=subprocess.PIPE,
                    text=True,
                    encoding="utf-8",
                )
                ready = json.loads(_pipes(self.process)[1].readline() or "{}")
                if not ready.get("ready"):
                    raise RuntimeError("the MathJax process did not start")
                if ready.get("steered"):
                    self.started += 1
                    break
                self._stop()
            else:
                raise RuntimeError("the speech rules did not take effect in three MathJax processes")
            self.css = ready.get("css", "")
        return self.process

    def stylesheet(self) -> str:
        """Return the CSS that MathJax's SVG output expects (line breaks in inline math, tables)."""
        if not self.css:
            self._start()
        return self.css

    def render_many(self, formulas: list[tuple[str, bool]]) -> list[str]:
        """Return the SVG for each ``(tex, display)``; raise :class:`MathError` on the first bad one."""
        todo = []
        for f in dict.fromkeys(formulas):
            if f in self.memo:
                continue
            key = json.dumps(list(f))
            if key in self._stored:
                self._used.add(key)
                self.memo[f] = _finish(**self._stored[key], tex=f[0])
            else:
                todo.append(f)
        if todo:
            stdin, stdout = _pipes(self._start())
            for n, (tex, display) in enumerate(todo):
                stdin.write(json.dumps({"id": n, "tex": tex, "display": display}) + "\n")
            stdin.flush()
            errors = []
            for n, formula in enumerate(todo):
                reply = json.loads(stdout.readline())
                if reply.get("id") != n:
                    raise RuntimeError(f"MathJax replied out of order: {reply!r}")
                if "error" in reply:
                    errors.append(MathError(formula[0], reply["error"]))
                    continue
                self.glyphs.update(reply.get("glyphs", {}))
                key = json.dumps(list(formula))
                self._stored[key] = {"svg": reply["svg"], "speech": reply.get("speech", "")}
                self._used.add(key)
                self.memo[formula] = _finish(reply["svg"], reply.get("speech", ""), formula[0])
            if errors:
                raise errors[0]
        return [self.memo[f] for f in formulas]

    def render_dot(self, dot: str) -> str:
        """Return Graphviz's SVG for the DOT text ``dot`` (laid out by @viz-js/viz in the same process, or cached)."""
        if not (self.node_modules / "@viz-js" / "viz").is_dir():
            raise FileNotFoundError(f"@viz-js/viz is not installed under {self.node_modules}; run `npm ci`")
        key = hashlib.sha256(dot.encode()).hexdigest()
        if key not in self._drawn:
            stdin, stdout = _pipes(self._start())
            stdin.write(json.dumps({"id": "dot", "dot": dot}) + "\n")
            stdin.flush()
            reply = json.loads(stdout.readline())
            if "error" in reply:
                raise MathError(dot[:200], f"Graphviz: {reply['error']}")
            self._drawn[key] = reply["svg"]
        self._drawn_used.add(key)
        return self._drawn[key]

    def _stop(self) -> None:
        """Stop the node process, if it runs, and close its pipes."""
        if self.process is not None and self.process.poll() is None:
            if self.process.stdin is not None:
                self.process.stdin.close()
            self.process.wait(timeout=10)
        if self.process is not None and self.process.stdout is not None:
            self.process.stdout.close()
        self.process = None

    def close(self) -> None:
        """Stop the node process and write the cache."""
        self._stop()
        self.save()


def speech_words(strings: Mapping[str, str]) -> dict[str, str]:
    """Return the speech rules' words from the strings: ``speech_transpose`` gives ``transpose`` (not the number)."""
    return {
        k.removeprefix("speech_"): v for k, v in strings.items() if k.startswith("speech_") and k != "speech_number"
    }


def _pipes(process: subprocess.Popen[str]) -> tuple[IO[str], IO[str]]:
    """Return the stdin and stdout of the MathJax process (it is always started with both piped)."""
    if process.stdin is None or process.stdout is None:
        raise RuntimeError("the MathJax process has no pipes")
    return process.stdin, process.stdout


def _finish(svg: str, speech: str, tex: str) -> str:
    """Name the formula for assistive technology and the search index: its words, else its TeX."""
    speech = " ".join(speech.split())
    words = html.escape(speech or tex, quote=True)
    svg = svg.replace(' role="img"', "")  # the container is the image; its SVGs are its presentation
    # A nested <svg> (a stretched delimiter) sizes itself in its parent's units; pin its height, which
    # a theme's `svg {height: auto}` would otherwise turn into the whole formula's height.
    svg = _NESTED.sub(lambda m: f'{m.group(0)} style="height:{m.group(2)}px"', svg)
    svg = svg.replace("<mjx-container ", f'<mjx-container role="img" aria-label="{words}" ', 1)
    return svg.replace(
        "</mjx-container>", f'<span class="lp-speech" hidden>{html.escape(speech or tex)}</span></mjx-container>'
    )


def _strip(tex: str) -> tuple[str, bool]:
    tex = tex.strip()
    if tex.startswith(r"\[") and tex.endswith(r"\]"):
        return tex[2:-2].strip(), True
    if tex.startswith(r"\(") and tex.endswith(r"\)"):
        return tex[2:-2].strip(), False
    if tex.startswith("$$") and tex.endswith("$$"):
        return tex[2:-2].strip(), True
    return tex, False


def find_math(page_html: str) -> list[tuple[str, bool]]:
    """Return every ``(tex, display)`` in a page's arithmatex spans, in order."""
    return [_strip(html.unescape(m.group(4))) for m in _MATH.finditer(page_html)]


def _numbered(svg: str, words: str) -> str:
    """End a rendered formula's name (its ``aria-label`` and its hidden words) with ``words``, its number."""
    if not words:
        return svg
    said = html.escape(words, quote=True)
    svg = re.sub(r'(<mjx-container role="img" aria-label="[^"]*)"', lambda m: f'{m.group(1)}, {said}"', svg, count=1)
    return svg.replace("</span></mjx-container>", f", {html.escape(words)}</span></mjx-container>", 1)


def share_groups(page_html: str, rounds: int = 8, min_length: int = 48) -> tuple[str, str]:
    """Return the page with each repeated group of glyphs drawn once, and the ``<g>`` definitions it now uses.

    A group is a ``<g transform=...>`` holding only ``<use>`` elements (a subscripted
    symbol, a row of a vector). When the same content appears twice or more, it
    becomes ``<g id="ms-N">`` in the page's definitions and every copy a ``<use>``
    with the group's transform. Repeating this lets whole entries be shared.
    """
    shared: dict[str, str] = {}
    for _ in range(rounds):
        counts: dict[str, int] = {}
        for m in _GROUP.finditer(page_html):
            counts[m.group(2)] = counts.get(m.group(2), 0) + 1
        fresh = [inner for inner, n in counts.items() if n > 1 and len(inner) >= min_length and inner not in shared]
        if not fresh:
            break
        for inner in fresh:
            shared[inner] = f"ms-{len(shared) + 1}"

        def swap(m: re.Match[str]) -> str:
            id = shared.get(m.group(2))
            return f'<use href="#{id}" transform="{m.group(1)}"/>' if id else m.group(0)

        page_html = _GROUP.sub(swap, page_html)
    return page_html, "".join(f'<g id="{id}">{inner}</g>' for inner, id in shared.items())


def glyph_defs(page_html: str, glyphs: Mapping[str, str], groups: str = "") -> str:
    """Return one hidden ``<svg>`` holding every glyph the page's formulas ``<use>``, and the shared ``groups``."""
    glyph_ids = list(dict.fromkeys(_USE.findall(page_html + groups)))
    missing = [g for g in glyph_ids if g not in glyphs]
    if missing:
        raise MathError("", f"no outline for the glyphs {', '.join(missing)}")
    if not glyph_ids and not groups:
        return ""
    paths = "".join(glyphs[g] for g in glyph_ids)
    return f'<svg class="lp-glyphs" aria-hidden="true" style="display:none"><defs>{paths}{groups}</defs></svg>'


def drop_speech_text(page_html: str) -> str:
    """Remove the hidden copy of each formula's words once the search index has read it (``aria-label`` stays)."""
    return _SPEECH.sub("", page_html)


def _number_ids(page_html: str) -> str:
    """Give each equation number one page-unique id ``eqn-<number>``; repeats keep only ``data-eqn``."""
    seen: set[str] = set()

    def swap(m: re.Match[str]) -> str:
        number = m.group(1)
        target = "eqn-" + re.sub(r"[^A-Za-z0-9_.-]", "-", html.unescape(number))
        if target in seen:
            return f' data-eqn="{number}"'
        seen.add(target)
        return f' id="{target}" data-eqn="{number}"'

    return _EQN.sub(swap, page_html)


def _display_width(svg: str) -> float:
    """Return the width of a rendered display formula in ex: a numbered one's least width, number included."""
    m = _MIN_WIDTH.search(svg) or _SVG_WIDTH.search(svg)
    return float(m.group(1)) if m else 0.0


def _flow_tex(tex: str) -> tuple[str, str]:
    r"""Return a display formula's TeX set as pieces that can break, and the words of its number (or ``""``).

    MathJax breaks inline math at its top-level relations and operators, one
    SVG per piece; ``\displaystyle`` keeps the display's sizes. Inline math
    has no ``\tag``: the number is printed apart.

    >>> _flow_tex(r"a = b \tag{6a}")
    ('\\displaystyle a = b', '(6a)')
    >>> _flow_tex(r"a = b \tag*{(6), as printed}")
    ('\\displaystyle a = b', '(6), as printed')
    >>> _flow_tex(r"{} = b + c")
    ('\\displaystyle = b + c', '')
    """
    # a chain's line starts "{} = ...", the empty group giving the relation its space as in align; set as
    # pieces, it would be a piece of its own, alone on a line of its own when the next does not fit
    tex = re.sub(r"^\s*\{\}\s*", "", tex)
    m = _TEX_TAG.search(tex)
    if m is None:
        return rf"\displaystyle {tex.strip()}", ""
    number = m.group(2) if m.group(1) else f"({m.group(2)})"
    return rf"\displaystyle {tex[: m.start()].strip()}", number


def _number_tex(number: str) -> str:
    """Return the TeX of an equation number printed apart from its formula, in the math font as a tag is."""
    return rf"\text{{{number}}}"


def _flowing(formulas: list[tuple[str, bool]], svgs: list[str], render: Callable[..., list[str]]) -> dict[int, str]:
    """Return, for each display formula wider than :data:`FLOW_EX`, the HTML that replaces its box.

    It is the formula set as pieces (:func:`_flow_tex`), which the browser keeps on
    one line where it fits and breaks at a top-level relation or operator where
    it does not, and its number in a box of its own beside it (the style sheet puts
    the box under the formula when both do not fit on one line). The number's box
    carries the id MathJax gave the tag, so a link to the number still finds it.
    """
    wide = [n for n, (_, display) in enumerate(formulas) if display and _display_width(svgs[n]) > FLOW_EX]
    if not wide:
        return {}
    split = {n: _flow_tex(formulas[n][0]) for n in wide}
    extra = list(dict.fromkeys(f for n in wide for f in [(split[n][0], False), (_number_tex(split[n][1]), False)]))
    drawn = dict(zip(extra, render(extra), strict=True))
    out = {}
    for n in wide:
        flow, number = split[n]
        row = f'<div class="lp-math lp-flow">{drawn[flow, False]}</div>'
        if number:
            eqn = _EQN.search(svgs[n])
            target = f' id="mjx-eqn:{eqn.group(1)}"' if eqn else ""
            shown = drawn[_number_tex(number), False]
            row += f'<div class="lp-eqno"{target} aria-hidden="true"><span class="lp-math">{shown}</span></div>'
        out[n] = f'<div class="lp-flow-row">{row}</div>'
    return out


def replace_math(
    page_html: str,
    render: Callable[[list[tuple[str, bool]]], list[str]],
    glyphs: Mapping[str, str] | None = None,
    number_words: Callable[[str], str] | None = None,
) -> str:
    """Return the page with every arithmatex span replaced by rendered SVG (and, given ``glyphs``, their outlines).

    A display formula too wide for a phone is set so that it can break (:func:`_flowing`).
    A span with ``data-lp-number`` (an equation number the renderer wrote there) has a name
    that ends with ``number_words`` of that number, set as pieces or not.
    """
    formulas = find_math(page_html)
    if not formulas:
        return page_html
    rendered = render(formulas)
    flowing = _flowing(formulas, rendered, render)
    svgs = iter(enumerate(rendered))

    def swap(m: re.Match[str]) -> str:
        tag, extra, number = m.group(1), m.group(2), m.group(3)
        n, svg = next(svgs)
        words = number_words(html.unescape(number)) if number and number_words is not None else ""
        if n in flowing:  # the first formula of the row is the pieces; the number's own box is hidden from speech
            return _numbered(flowing[n], words)
        svg = _numbered(svg, words)
        return f'<{tag} class="lp-math{extra}">{svg}</{tag}>'

    out = _number_ids(_MATH.sub(swap, page_html))
    if glyphs is None:
        return out
    out, groups = share_groups(out)
    return compact_uses(glyph_defs(out, glyphs, groups) + out)


#: a ``<use>`` moved by a translation alone: ``<use href="#ms-3" transform="translate(778,-150)"/>``
_USE_MOVED = re.compile(r'<use href="(#[^"]+)" transform="translate\((-?[\d.]+)(?:,(-?[\d.]+))?\)"/>')


def compact_uses(svg: str) -> str:
    """Write each ``<use>`` that a translation alone moves with ``x`` and ``y`` instead of a transform.

    SVG applies a ``<use>``'s ``x`` and ``y`` as one more translation after its
    transform, so with no other transform the two are the same drawing; the short
    form saves about twenty bytes a use, a twentieth of a long page.

    >>> compact_uses('<use href="#ms-3" transform="translate(778,-150)"/>')
    '<use href="#ms-3" x="778" y="-150"/>'
    >>> compact_uses('<use href="#mj-N-31" transform="translate(5)"/>')
    '<use href="#mj-N-31" x="5"/>'
    >>> compact_uses('<use href="#a" transform="translate(1,2) scale(.7)"/>')
    '<use href="#a" transform="translate(1,2) scale(.7)"/>'
    """

    def short(m: re.Match[str]) -> str:
        y = f' y="{m.group(3)}"' if m.group(3) is not None and float(m.group(3)) != 0 else ""
        return f'<use href="{m.group(1)}" x="{m.group(2)}"{y}/>'

    return _USE_MOVED.sub(short, svg)
