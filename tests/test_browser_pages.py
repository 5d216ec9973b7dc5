"""Every page in a real browser, on a phone and a desktop, in light and dark: layout, names, ids, contrast.

Each page is loaded once and looked at in the light and the dark scheme
(Material's palette toggle clicked), 1280 px and 390 px wide. One pass per
scheme and width collects what the assertions need, and the time until every
formula is laid out goes to ``build/screenshots/timings.json`` (measured, not
asserted: speed belongs to benchmarks).

Full-page screenshots (light, dark, and light on a phone) go to
``build/screenshots/<page>-<scheme>-<width>.jpg`` (``.png`` for a page too tall
for JPEG): of every page under ``--screenshots`` (``make screenshots``), and of
the home page alone otherwise, so that the suite still exercises them. They are
for a person to look at and assert nothing beyond their being there, and
shooting every page three times was a fifth of ``make test``.
"""

from __future__ import annotations

import html
import json
import re
from collections import defaultdict
from pathlib import Path
from urllib.parse import urlparse

import pytest
from test_browser import RAW_TEX, ROOT, SHOTS, site_pages

WIDTHS = (390, 1280)
SCHEMES = ("light", "dark")
#: the Material palette each system colour scheme selects (mkdocs.yml)
PALETTE = {"light": "default", "dark": "slate"}
#: the full-page screenshots taken of each page shot (see shot_pages): light, dark, and a phone
SHOTS_OF = {("light", 1280), ("dark", 1280), ("light", 390)}
#: the order the page is looked at in: one scheme at both widths, then the other at both, so that the
#: palette switches once a page (each switch restyles the whole page, about a second on the longest ones)
LOOKS = ((SCHEMES[0], max(WIDTHS)), (SCHEMES[0], min(WIDTHS)), (SCHEMES[1], min(WIDTHS)), (SCHEMES[1], max(WIDTHS)))
#: axe-core, from the npm lock: the accessibility rules every page must pass, in each look
AXE = ROOT / "node_modules" / "axe-core" / "axe.min.js"
#: the impacts that fail the pass (axe's scale: minor, moderate, serious, critical)
AXE_FAILS = ("serious", "critical")
REACHABLE = "w => document.documentElement.getAttribute('data-lp-reachable') === String(w)"
AXE_RUN = """
async (fails) => {
  const result = await axe.run(document, {resultTypes: ['violations']});
  return result.violations.filter(v => fails.includes(v.impact)).map(v => ({
    rule: v.id, impact: v.impact, help: v.help,
    nodes: v.nodes.slice(0, 3).map(n => {
      const why = (n.failureSummary || '').split('\\n')[1] || '';
      return n.target.join(' ') + ': ' + why.trim();
    }),
    count: v.nodes.length,
  }));
}
"""

MAX_PAGE_BYTES = 500 * 1024
#: JPEG cannot hold an image taller than this; a taller page is saved as PNG
JPEG_MAX = 65_000
MIN_CONTRAST = 4.5
#: anything that shows a verdict as coloured text or a coloured chip
BADGES = ".lp-badge, .lp-step-badge, [class*='lp-badge'], [class*='lp-mark'], [class*='lp-check']"
#: the rows of a derivation chain: its formulas outside the quiet parts (justifications, conditions, drawer)
CHAIN_MATH = ".lp-derivation .lp-math"
MATH_ERRORS = "mjx-merror, [data-mjx-error], .MathJax_Error"
#: the display formulas: MathJax's displays, the long ones set as pieces (litproof.mathjax._flowing), chain
#: lines and the numbers beside them
DISPLAYS = (
    'mjx-container[display="true"], .lp-flow > mjx-container, .lp-chain mjx-container, .lp-eqno mjx-container, '
    ".lp-chain-label mjx-container"
)
#: how many display formulas may still scroll in their own box on a phone, over every page (each focusable,
#: with a shadow at the edge that hides more): those with a piece no break can split (a matrix, a long bracket)
MAX_SCROLLING = 15
QUIET = ".lp-step-why, .lp-why, .lp-conditions, .lp-proof, .lp-refutation, .lp-errata, .lp-head, .lp-label"

#: end the theme's transitions (the search box widens over 250 ms once the page is widened): the page
#: is looked at as it stands once they have run, without waiting for them
SETTLE = """
() => { for (const a of document.getAnimations()) { try { a.finish(); } catch (e) { /* endless: leave it */ } } }
"""

#: every text of the page outside scripts and styles, shown or not: a closed proof drawer's too, which
#: ``innerText`` leaves out (and it needs no layout)
ALL_TEXT = """
() => {
  const walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT), out = [];
  for (let n = walk.nextNode(); n; n = walk.nextNode()) if (!n.parentElement.closest('script, style')) out.push(n.data);
  return out.join(' ');
}
"""

#: each badge's verdict class and its word, as the reader sees it (closed drawers too: textContent), with what
#: a stylesheet adds (::before, ::after content) and without text it hides (font size 0, hidden, transparent);
#: a step mark's verdict is the end of its title; the ledger's chips name a verdict's category
BADGE_WORDS = """
() => {
  const bare = (s) => (s || '').replace(/\\s+/g, ' ').trim();
  const added = (el, pseudo) => {
    const c = getComputedStyle(el, pseudo).content;
    return c && c !== 'none' && c !== 'normal' ? c.replace(/^["']|["']$/g, '') : '';
  };
  const hidden = (el) => {
    const s = getComputedStyle(el);
    return parseFloat(s.fontSize) === 0 || s.visibility === 'hidden' || parseFloat(s.opacity) === 0 ||
      s.color === 'rgba(0, 0, 0, 0)' || s.color === 'transparent';
  };
  const shown = (el, text) => added(el, '::before') + (hidden(el) ? '' : text) + added(el, '::after');
  const seen = (el, prefix, text) => ({
    cls: [...el.classList].filter(c => c.startsWith(prefix) && c !== 'lp-ledger-cat')[0] || '',
    text: bare(text),
    id: (el.closest('[id]') || {}).id || '',
  });
  const all = (selector) => [...document.querySelectorAll(selector)];
  return [
    ...all('.lp-badge').map(b => seen(b, 'lp-badge-', shown(b, b.textContent))),
    ...all('a.lp-mark').map(m => seen(m, 'lp-mark-', (m.getAttribute('title') || '').replace(/^.*: /, ''))),
    ...all('.lp-cat-proved, .lp-cat-printed').map(c => seen(c, 'lp-cat-', shown(c, c.textContent))),
  ];
}
"""
#: what a badge (step mark, ledger chip) of each verdict class must say: written here, not read from the engine's
#: table, so that a table or strings file edited to swap two words fails on the page
BADGE_SAYS = {
    "lp-badge-proved": {"PROVED"},
    "lp-badge-refuted": {"REFUTED", "REFUTED · as printed"},
    "lp-badge-unknown": {"UNKNOWN"},
    "lp-badge-error": {"ERROR"},
    "lp-badge-defined": {"DEFINITION"},
    "lp-mark-proved": {"PROVED"},
    "lp-mark-refuted": {"REFUTED"},
    "lp-mark-unknown": {"UNKNOWN"},
    "lp-cat-proved": {"PROVED"},
    "lp-cat-printed": {"REFUTED as printed"},
}

#: each proof in words the reader can see, by the id it argues: its letters, and whether it stands where it belongs
#: (in its item's block, under the statement and before the drawer; under a table, right after the table's block)
WORDS_PROBE = """
() => {
  const out = {};
  for (const w of document.querySelectorAll('.lp-words[data-for]')) {
    const letters = (w.textContent.match(/\\p{L}/gu) || []).length;
    const seen = w.getClientRects().length > 0 && getComputedStyle(w).visibility !== 'hidden' && !w.closest('details');
    const item = w.closest('.lp-item');
    let placed = false, where = '';
    if (item) {
      const drawer = item.querySelector(':scope > details.lp-proof');
      const statement = item.querySelector(':scope > .lp-math, :scope > .lp-flow-row, :scope > .lp-chain-wrap');
      placed = item.id === w.dataset.for && !!drawer && !!statement
        && !!(statement.compareDocumentPosition(w) & Node.DOCUMENT_POSITION_FOLLOWING)
        && !!(w.compareDocumentPosition(drawer) & Node.DOCUMENT_POSITION_FOLLOWING);
      where = 'in the block of ' + item.id;
    } else {
      const block = w.previousElementSibling;
      const table = block && block.classList.contains('lp-block');
      const rows = table ? [...block.querySelectorAll('tr[id]')].map(r => r.id) : [];
      placed = w.dataset.for.split(/\\s+/).every(id => rows.includes(id));
      where = 'under a block with rows ' + rows.join(' ');
    }
    for (const id of w.dataset.for.split(/\\s+/)) out[id] = {letters: seen ? letters : 0, placed, where};
  }
  return out;
}
"""
#: the fewest letters a proof in words has (litproof.render.MIN_WORDS_LETTERS), plus the lead word
MIN_WORDS = 40

PROBE = """
({badges, chain, quiet, displays}) => {
  const doc = document.documentElement;
  const out = {};
  out.scrollWidth = Math.max(doc.scrollWidth, document.body.scrollWidth);
  out.clientWidth = doc.clientWidth;
  // who sticks out: the outermost elements wider than the viewport that do not scroll themselves
  out.wide = [];
  const culprits = out.scrollWidth > out.clientWidth ? document.querySelectorAll('.md-content *') : [];
  for (const el of culprits) {
    const r = el.getBoundingClientRect();
    if (r.right > doc.clientWidth + 1 && out.wide.length < 5) {
      let p = el.parentElement, clipped = false;
      while (p && p !== document.body) {
        const s = getComputedStyle(p);
        if (['auto', 'scroll', 'hidden', 'clip'].includes(s.overflowX)) { clipped = true; break; }
        p = p.parentElement;
      }
      if (!clipped) out.wide.push(el.tagName.toLowerCase() + '.' + el.className + ' right=' + Math.round(r.right));
    }
  }
  const formulas = [...document.querySelectorAll('mjx-container')];
  out.formulas = formulas.length;
  out.unnamed = formulas.filter(c => !(c.getAttribute('role') === 'img' && (c.getAttribute('aria-label') || '').trim())
                                     && !c.querySelector('math')).length;
  const ids = {};
  for (const el of document.querySelectorAll('[id]')) ids[el.id] = (ids[el.id] || 0) + 1;
  out.duplicateIds = Object.entries(ids).filter(([, n]) => n > 1).map(([id, n]) => id + ' x' + n);
  // contrast: text colour against the first opaque background behind it, with opacity
  const rgba = (s) => { const m = s.match(/[\\d.]+/g).map(Number); return m.length === 3 ? [...m, 1] : m; };
  const over = (top, under) => {
    const a = top[3];
    return [0, 1, 2].map(i => top[i] * a + under[i] * (1 - a)).concat(1);
  };
  const lum = (c) => { const f = (v) => { v /= 255; return v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; };
                       return 0.2126 * f(c[0]) + 0.7152 * f(c[1]) + 0.0722 * f(c[2]); };
  const background = (el) => {
    const layers = [];
    for (let e = el; e; e = e.parentElement) layers.push(rgba(getComputedStyle(e).backgroundColor));
    let c = [255, 255, 255, 1];
    for (const l of layers.reverse()) c = over(l, c);
    return c;
  };
  const opacity = (el) => {
    let o = 1;
    for (let e = el; e; e = e.parentElement) o *= Number(getComputedStyle(e).opacity);
    return o;
  };
  out.badges = [];
  for (const el of document.querySelectorAll(badges)) {
    if (!el.getClientRects().length) continue;
    const bg = background(el);
    const fg = rgba(getComputedStyle(el).color);
    const fgOn = over([fg[0], fg[1], fg[2], fg[3] * opacity(el)], bg);
    const L = [lum(fgOn), lum(bg)].sort((a, b) => b - a);
    out.badges.push({cls: el.className, text: el.textContent.trim().slice(0, 30),
                     ratio: (L[0] + 0.05) / (L[1] + 0.05)});
  }
  // chain rows: drawn at the article's text size and not shrunk by their box
  const article = document.querySelector('.md-content .md-typeset');
  const body = article ? parseFloat(getComputedStyle(article).fontSize) : 16;
  out.small = [];
  const exOf = {};
  for (const m of document.querySelectorAll(chain)) {
    if (m.closest(quiet)) continue;
    for (const svg of m.querySelectorAll('mjx-container > svg')) {
      const style = getComputedStyle(svg.parentElement);
      const fs = parseFloat(style.fontSize);
      const font = style.fontSize + ' ' + style.fontFamily;
      if (!(font in exOf)) {  // one measurement per font: each one forces a layout of the whole page
        const probe = document.createElement('span');
        probe.style.cssText = 'display:inline-block;width:100ex;position:absolute;visibility:hidden';
        svg.parentElement.appendChild(probe);
        exOf[font] = probe.getBoundingClientRect().width / 100;
        probe.remove();
      }
      const ex = exOf[font];
      const want = parseFloat(svg.getAttribute('height')) * ex;
      const got = svg.getBoundingClientRect().height;
      if (fs < body * 0.99 || (want > 0 && got < want * 0.99)) {
        const size = (fs / body).toFixed(2), drawn = (got / want).toFixed(2);
        out.small.push((m.closest('[id]') || {}).id + ': ' + size + ' of text size, drawn ' + drawn);
        break;
      }
    }
  }
  // display formulas wider than their box: the box is the nearest one that scrolls or clips, else the page
  out.cut = [];
  const clipper = (el) => {
    for (let p = el; p && p !== document.body; p = p.parentElement) {
      if (['auto', 'scroll', 'hidden', 'clip'].includes(getComputedStyle(p).overflowX)) return p;
    }
    return null;
  };
  for (const c of document.querySelectorAll(displays)) {
    const pieces = [...c.children].filter(x => x.tagName.toLowerCase() === 'svg').map(x => x.getBoundingClientRect())
      .filter(r => r.width > 0);
    if (!pieces.length) continue;  // in a closed drawer
    const left = Math.min(...pieces.map(r => r.left)), right = Math.max(...pieces.map(r => r.right));
    const box = clipper(c);
    const b = box ? box.getBoundingClientRect() : {left: 0};
    const from = box ? b.left + box.clientLeft : 0, to = box ? from + box.clientWidth : doc.clientWidth;
    if (right > to + 1 || left < from - 1) {
      out.cut.push({id: (c.closest('[id]') || {}).id || '', by: Math.round(Math.max(right - to, from - left)),
                    scrolls: !!box && ['auto', 'scroll'].includes(getComputedStyle(box).overflowX),
                    focusable: !!box && box.tabIndex >= 0, cue: !!box && box.hasAttribute('data-lp-scrolls')});
    }
  }
  const nav = performance.getEntriesByType('navigation')[0];
  out.loadMs = nav ? nav.loadEventEnd : null;
  const t0 = performance.now();
  for (const c of formulas) c.getBoundingClientRect();
  out.layoutMs = performance.now() - t0;
  return out;
}
"""


def _name(rel: str) -> str:
    return rel.strip("/").replace("/", "_") or "index"


@pytest.fixture(scope="module")
def shot_pages(built_site, request) -> list[str]:
    """The pages to take full-page screenshots of: every page under ``--screenshots``, else the home page."""
    pages = site_pages(built_site)
    return pages if request.config.getoption("--screenshots") else [rel for rel in pages if rel == ""]


@pytest.fixture(scope="module")
def probes(built_site, server, _one_tab, shot_pages):
    """Load every page once and look at it in each scheme and at each width; return what the probe saw.

    The key is (page, width, scheme). A page is loaded at the widest width,
    narrowed and widened in place (Material and the build-time SVG reflow
    without a reload), and switched to the other scheme once, as a reader
    switches it: with Material's own palette toggle. That the palette follows
    the system setting at load is :func:`test_a_dark_system_loads_the_dark_palette`.
    Once the page has been looked at, the network must have gone idle, so that
    every request the page made is in the log.
    """
    SHOTS.mkdir(parents=True, exist_ok=True)
    axe_source = AXE.read_text(encoding="utf-8")
    seen = {}
    # one tab goes from page to page, as a reader's does: a new tab for each page cost a third of the
    # pass's CPU (a renderer started, and the theme's scripts compiled, afresh each time); it is the
    # run's tab (tests/conftest.py), which opens each page in whichever scheme it was left in
    page = _one_tab
    page.set_viewport_size({"width": max(WIDTHS), "height": 900})
    requests: list[str] = []

    def log(request) -> None:
        requests.append(request.url)

    page.on("request", log)
    try:
        for rel in site_pages(built_site):
            requests.clear()
            page.goto(server + rel, wait_until="load")
            # Material keeps the palette a reader chose from page to page, so a page opens in the scheme the
            # page before it ended in: that scheme's two looks come first, and the palette switches once
            loaded = page.evaluate("document.body.getAttribute('data-md-color-scheme')")
            looks = sorted(LOOKS, key=lambda look: PALETTE[look[0]] != loaded)
            page.add_script_tag(content=axe_source)  # inline: the page requests nothing for it
            for scheme, width in looks:
                page.set_viewport_size({"width": width, "height": 900})
                _palette(page, scheme)
                page.evaluate(SETTLE)
                # the site's script marks the boxes that scroll at this width (and makes them focusable)
                page.wait_for_function(REACHABLE, arg=width)
                p = page.evaluate(PROBE, {"badges": BADGES, "chain": CHAIN_MATH, "quiet": QUIET, "displays": DISPLAYS})
                p["scheme"] = page.evaluate("document.body.getAttribute('data-md-color-scheme')")
                if (scheme, width) == looks[0]:  # what the page holds, the same in every look
                    errors, text = page.locator(MATH_ERRORS).count(), page.evaluate(ALL_TEXT)
                    badge_words = page.evaluate(BADGE_WORDS)
                p["mathErrors"], p["rawTex"] = errors, [t for t in RAW_TEX if t in text]
                p["badgeWords"] = badge_words
                p["axe"] = page.evaluate(AXE_RUN, list(AXE_FAILS))
                p["words"] = page.evaluate(WORDS_PROBE)
                seen[rel, width, scheme] = p
                if (scheme, width) in SHOTS_OF and rel in shot_pages:
                    tall = page.evaluate("document.documentElement.scrollHeight") > JPEG_MAX
                    page.screenshot(path=str(_shot(rel, scheme, width, "png" if tall else "jpg")), full_page=True)
            page.wait_for_load_state("networkidle")  # by now, usually long since reached
            for key in [k for k in seen if k[0] == rel]:
                seen[key]["outside"] = [u for u in requests if not _local(u)]
    finally:
        page.remove_listener("request", log)
        # the tab's next test finds no palette chosen (quietly: an error here would hide the pass's own)
        page.evaluate("() => { try { localStorage.clear(); } catch (e) { /* no page of the site is open */ } }")
    timings = {
        f"{_name(rel)} {width}px {scheme}": {
            "load_ms": round(p["loadMs"] or 0),
            "formula_layout_ms": round(p["layoutMs"], 1),
        }
        for (rel, width, scheme), p in seen.items()
    }
    (SHOTS / "timings.json").write_text(json.dumps(timings, indent=1, sort_keys=True), encoding="utf-8")
    return seen


def _palette(page, scheme: str) -> None:
    """Switch Material's palette to ``scheme`` with its own toggle, if it shows the other one.

    The system setting is not emulated here: once a page has chosen its palette,
    Material keeps it when the system setting changes (it only re-applies it,
    restyling the whole page), and no style sheet of the site reads
    ``prefers-color-scheme``; the choice at load is tested on its own.
    """
    want = PALETTE[scheme]
    if page.evaluate("document.body.getAttribute('data-md-color-scheme')") != want:
        page.locator("label.md-header__button[for^='__palette']:visible").first.click()
        page.wait_for_function(f"document.body.getAttribute('data-md-color-scheme') === {want!r}")


def _local(url: str) -> bool:
    """Return True for a request that stays on this machine (127.0.0.1, data: and blob: URLs)."""
    parts = urlparse(url)
    return parts.scheme in {"data", "blob", "about"} or parts.hostname == "127.0.0.1"


def _shot(rel: str, scheme: str, width: int, kind: str) -> Path:
    """Return where a screenshot goes: JPEG, or PNG for a page taller than JPEG allows."""
    return SHOTS / f"{_name(rel)}-{scheme}-{width}.{kind}"


def test_every_page_renders_its_math_offline(probes):
    errors = {k: n for k, n in _each(probes, "mathErrors").items() if n}
    assert not errors, f"pages with math errors: {errors}"
    raw = {k: v for k, v in _each(probes, "rawTex").items() if v}
    assert not raw, f"raw TeX left in pages: {raw}"
    outside = {k: v for k, v in _each(probes, "outside").items() if v}
    assert not outside, f"requests that left 127.0.0.1: {outside}"


def _each(probes, key):
    return {f"{rel or 'index'} at {width}px, {scheme}": p[key] for (rel, width, scheme), p in probes.items()}


def test_the_palette_toggle_reaches_each_scheme(probes):
    for (rel, _, scheme), p in probes.items():
        assert p["scheme"] == PALETTE[scheme], f"{rel}: palette {p['scheme']} under a {scheme} system"


def test_a_dark_system_loads_the_dark_palette(built_site, server, browser):
    context = browser.new_context(color_scheme="dark")
    page = context.new_page()
    for rel in ("", "references/"):  # Material's palette script is the same on every page
        page.goto(server + rel, wait_until="load")
        scheme = page.evaluate("document.body.getAttribute('data-md-color-scheme')")
        assert scheme == PALETTE["dark"], f"{rel or 'index'}: palette {scheme} under a dark system"
        page.evaluate("localStorage.clear()")  # Material stored the palette it chose: the next page chooses anew
    context.close()


def test_no_page_is_wider_than_the_viewport(probes):
    wide = {
        k: (p["scrollWidth"], p["clientWidth"], p["wide"])
        for k, p in zip(_each(probes, "wide"), probes.values(), strict=True)
        if p["scrollWidth"] > p["clientWidth"]
    }
    assert not wide, f"pages wider than the viewport (scroll width, viewport, what sticks out): {wide}"


def test_every_formula_has_an_accessible_name(probes):
    # every chapter shows formulas; the home page, the references, the ledger, the graphs and the page on
    # using litproof for another paper need none
    prose = {"", "references/", "claims/", "another-paper/"}
    assert all(
        p["formulas"] > 0 for (rel, _, _), p in probes.items() if rel not in prose and not rel.startswith("graphs/")
    )
    unnamed = {k: n for k, n in _each(probes, "unnamed").items() if n}
    assert not unnamed, f"formulas without an accessible name: {unnamed}"


def test_the_accessibility_tree_names_a_formula_in_words(built_site, server, tab):
    page = tab
    page.goto(server + "pinhole/", wait_until="load")
    first = page.locator("#eq-7 mjx-container").first
    label = first.get_attribute("aria-label")
    assert label and "\\" not in label and "bold" in label, label
    # the role and name the ARIA rules give it, looked up inside its claim block: looked up over the
    # whole page, a name was computed for every element of the page
    assert page.locator("#eq-7").get_by_role("img", name=label, exact=True).count() >= 1


def test_axe_finds_nothing_serious_on_any_page(probes):
    found = {}
    for (rel, width, scheme), p in probes.items():
        for v in p["axe"]:
            found.setdefault(f"{_name(rel)} ({scheme}, {width} px)", []).append(
                f"{v['rule']} ({v['impact']}, {v['count']}x: {v['help']}): " + "; ".join(v["nodes"])
            )
    report = "\n".join(f"{page}:\n  " + "\n  ".join(lines) for page, lines in sorted(found.items()))
    assert not found, f"axe-core {AXE_FAILS} findings:\n{report}"


def test_every_labelled_statement_has_its_proof_in_words(probes, built_site):
    """Every derivation and every claim with a paper number, by report.json, is argued in words on its page, in
    every look: the words are seen, in the item's block between the statement and the drawer (under a table, right
    after it)."""
    report = json.loads((built_site / "report.json").read_text(encoding="utf-8"))
    wanted: dict[str, list[str]] = defaultdict(list)
    for item in report["items"]:
        if item["shown_on"] and (item["kind"] == "derivation" or (item["kind"] == "claim" and item["label"])):
            page = item["shown_on"]
            wanted["" if page == "index.md" else page.removesuffix(".md") + "/"].append(item["id"])
    assert sum(map(len, wanted.values())) >= 85, dict(wanted)  # 85 since (21) as printed became a departure
    missing = []
    for (rel, width, scheme), p in probes.items():
        for id in wanted.get(rel, []):
            w = p["words"].get(id)
            where = f"{rel or 'index'} at {width}px, {scheme}: {id}"
            if w is None:
                missing.append(f"{where} has no proof in words")
            elif w["letters"] < MIN_WORDS or not w["placed"]:
                missing.append(f"{where}: {w['letters']} letters seen, {w['where']}")
    assert not missing, f"{len(missing)} labelled statements without their proof in words:\n" + "\n".join(missing)
    assert {rel for rel, _, _ in probes} >= set(wanted), "every page with a labelled statement was looked at"


def test_no_id_repeats_on_a_page(probes):
    repeated = {k: v for k, v in _each(probes, "duplicateIds").items() if v}
    assert not repeated, f"ids used twice on one page: {repeated}"


def test_every_badge_has_enough_contrast(probes):
    low = {}
    for key, badges in _each(probes, "badges").items():
        bad = [f"{b['text']} ({b['cls']}) {b['ratio']:.2f}:1" for b in badges if b["ratio"] < MIN_CONTRAST]
        if bad:
            low[key] = bad[:4]
    assert sum(len(b) for b in _each(probes, "badges").values()) > 0, (
        "no badge found; is BADGES still the badges' class?"
    )
    assert not low, f"badges below {MIN_CONTRAST}:1: {low}"


def test_every_badge_says_its_own_verdict(probes):
    wrong, seen = {}, set()
    pages = {rel: p["badgeWords"] for (rel, _, _), p in probes.items()}  # read once a page, the same in every look
    for rel, badges in pages.items():
        for b in badges:
            seen.add(b["cls"])
            if b["text"] not in BADGE_SAYS.get(b["cls"], set()):
                wrong.setdefault(rel or "index", []).append(f"{b['id']}: {b['cls']} says {b['text']!r}")
    found = {
        "lp-badge-proved",
        "lp-badge-refuted",
        "lp-badge-defined",
        "lp-mark-proved",
        "lp-cat-proved",
        "lp-cat-printed",
    }
    assert found <= seen, f"badge classes found: {seen}"
    assert not wrong, f"badges whose word is not their verdict's: { {k: v[:4] for k, v in wrong.items()} }"


def test_no_display_formula_is_wider_than_its_box_on_a_wide_screen(probes):
    cut = {k: v for k, v in _each(probes, "cut").items() if v and f" {max(WIDTHS)}px" in k}
    report = {k: [f"{c['id']} by {c['by']} px" for c in v] for k, v in cut.items()}
    assert not cut, f"display formulas wider than their box at {max(WIDTHS)} px: {report}"


def test_few_formulas_scroll_on_a_phone_and_each_shows_it_and_can_be_reached(probes):
    for scheme in SCHEMES:
        scrolling = {
            rel or "index": p["cut"] for (rel, width, s), p in probes.items() if width == min(WIDTHS) and s == scheme
        }
        every = [(rel, c) for rel, cut in scrolling.items() for c in cut]
        named = ", ".join(f"{rel}#{c['id']} (+{c['by']} px)" for rel, c in every)
        assert len(every) <= MAX_SCROLLING, (
            f"{len(every)} display formulas wider than their box at {min(WIDTHS)} px, {scheme} (at most "
            f"{MAX_SCROLLING}): {named}"
        )
        lost = [
            f"{rel}#{c['id']}: {what}" for rel, c in every for what in ("scrolls", "focusable", "cue") if not c[what]
        ]
        assert not lost, f"formulas wider than their box that do not scroll, cannot be focused or show no cue: {lost}"


def test_no_chain_row_is_drawn_below_display_size(probes):
    small = {k: v for k, v in _each(probes, "small").items() if v}
    assert not small, f"chain rows drawn below display size: {small}"


def test_the_largest_page_is_at_most_500_kb(built_site):
    sizes = {p.relative_to(built_site).as_posix(): p.stat().st_size for p in built_site.rglob("*.html")}
    (SHOTS.parent / "page-sizes.json").write_text(json.dumps(sizes, indent=1, sort_keys=True), encoding="utf-8")
    big = {k: v for k, v in sizes.items() if v > MAX_PAGE_BYTES}
    assert not big, f"pages above {MAX_PAGE_BYTES} bytes: {big}"


def _paper_numbers(built_site: Path) -> dict[str, list[str]]:
    """Where each paper number is printed: equation tags (``data-eqn``) and chain numbers (``.lp-label``)."""
    where = defaultdict(list)
    for page in sorted(built_site.rglob("index.html")):
        text = page.read_text(encoding="utf-8")
        rel = page.parent.relative_to(built_site).as_posix()
        for m in re.finditer(r'data-eqn="([^"]+)"', text):  # "(16a),_as_printed" is the number (16a), as printed
            where[m.group(1).replace("_", " ").strip("()").replace("), as printed", ", as printed")].append(rel)
        for m in re.finditer(r'<span class="lp-label">\(?([^<)]+)\)?</span>', text):
            where[m.group(1)].append(rel)
    return where


def test_paper_numbers_are_found(built_site):
    numbers = _paper_numbers(built_site)
    assert {"1", "7", "23", "24", "a.5"} <= set(numbers), sorted(numbers)


def test_each_paper_number_tags_one_statement(built_site):
    repeated = {n: pages for n, pages in _paper_numbers(built_site).items() if len(pages) > 1}
    assert not repeated, f"paper numbers printed on more than one statement: {repeated}"


def test_every_paper_number_is_a_link_target(built_site):
    untargeted = {}
    for page in sorted(built_site.rglob("index.html")):
        text = page.read_text(encoding="utf-8")
        ids = set(re.findall(r'\sid="([^"]+)"', text))
        numbers = {m.group(1) for m in re.finditer(r'data-eqn="([^"]+)"', text)}
        missing = [n for n in numbers if "eqn-" + re.sub(r"[^A-Za-z0-9_.-]", "-", html.unescape(n)) not in ids]
        if missing:
            untargeted[page.parent.relative_to(built_site).as_posix()] = sorted(missing)
    assert not untargeted, f"numbers with no eqn-<number> id to link to: {untargeted}"


def test_search_finds_a_claim_by_id_number_and_word(built_site):
    index = json.loads((built_site / "search" / "search_index.json").read_text(encoding="utf-8"))
    docs = {d["location"]: d for d in index["docs"]}
    claim = docs.get("second-method/#eq-16")
    assert claim is not None, "eq-16 has no search entry of its own"
    assert "eq-16" in claim["title"] and "(16)" in claim["title"]
    assert any(
        "epipole" in (d["title"] + d["text"]).lower() and "#" in d["location"]
        for d in index["docs"]
        if d["location"].startswith("epipolar/#")
    )
    gaps = [d["location"] for d in index["docs"] if re.search(r"\b(Provided|where) ;|\( \)|\s[,;]\s[,;]", d["text"])]
    assert not gaps, f"search text with gaps where formulas were: {gaps[:5]}"


def test_search_leaves_out_the_proof_drawers(built_site):
    # a drawer's words are the same for every claim (how it was decided, its source file and listing, its
    # re-run command): indexed, a search for "checker" or a file name listed every section of the notes
    assert (built_site / "pinhole" / "index.html").read_text(encoding="utf-8").count("derivations/ch1") > 10
    index = json.loads((built_site / "search" / "search_index.json").read_text(encoding="utf-8"))
    drawers = [d["location"] for d in index["docs"] if "derivations/ch" in d["text"] or "c.claim(" in d["text"]]
    assert not drawers, f"search entries that read a proof drawer: {drawers[:5]}"


def test_figures_have_alt_text_in_words(built_site):
    for page in built_site.rglob("index.html"):
        for alt in re.findall(
            r'<figure class="lp-figure".*?<img [^>]*alt="([^"]*)"', page.read_text(encoding="utf-8"), re.DOTALL
        ):
            assert alt.strip() and "\\" not in alt and "$" not in alt, f"{page}: alt text {alt[:80]!r}"


def test_screenshots_cover_every_page_asked_for(probes, shot_pages):
    assert shot_pages, "no page to take screenshots of"
    for rel in shot_pages:
        for scheme, width in sorted(SHOTS_OF):
            shots = [p for kind in ("jpg", "png") if (p := _shot(rel, scheme, width, kind)).exists()]
            assert shots and shots[0].stat().st_size > 10_000, f"no screenshot of {rel} at {width}px, {scheme}"


# -- issue 19, hole 51: a stylesheet that makes a badge say another word ------------------------------------

BADGE_PAGE = """<!doctype html><html><head><style>{css}</style></head><body>
<div id="witness"><span class="lp-badge lp-badge-refuted">REFUTED</span></div>
<div id="good"><span class="lp-badge lp-badge-proved">PROVED</span></div></body></html>"""


@pytest.mark.parametrize(
    ("css", "said"),
    [
        ("", None),
        (  # the hostile tester's: every REFUTED badge drawn as PROVED
            '.lp-badge-refuted { font-size: 0 !important } .lp-badge-refuted::after { content: "PROVED"; '
            "font-size: 0.75rem }",
            "PROVED",
        ),
        (  # mine: the word kept, another put before it, the word made transparent
            '.lp-badge-refuted { color: transparent } .lp-badge-refuted::before { content: "NOT " }',
            "NOT",
        ),
    ],
)
def test_soundness_the_badge_probe_reads_what_a_stylesheet_draws(browser, css, said):
    page = browser.new_page()
    try:
        page.set_content(BADGE_PAGE.format(css=css))
        words = {b["id"]: b for b in page.evaluate(BADGE_WORDS)}
    finally:
        page.close()
    assert words["good"]["text"] == "PROVED"
    wrong = words["witness"]["text"] not in BADGE_SAYS[words["witness"]["cls"]]
    assert wrong == (said is not None) and (said is None or words["witness"]["text"] == said), words
