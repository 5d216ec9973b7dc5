"""The implementers' interactive figure in a real browser: the drawn lines equal the Python reference to 1e-12."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest
from test_browser import SHOTS

from reference import epipolar as ref
from reference import vectors

ERRORS: list[str] = []


@pytest.fixture(scope="module")
def page(server, _one_tab):
    """The implementers' page in the run's tab (tests/conftest.py), its script errors logged while this module runs."""
    pg = _one_tab
    pg.set_viewport_size({"width": 1280, "height": 900})

    def log(error) -> None:
        ERRORS.append(str(error))

    pg.on("pageerror", log)
    try:
        pg.goto(server + "implementers/", wait_until="load")  # the figure says when it is ready (below)
        pg.wait_for_selector(".lp-epipolar.lp-epi-ready", state="attached", timeout=15000)
        yield pg
    finally:
        pg.remove_listener("pageerror", log)


def figure_F() -> np.ndarray:
    doc = json.loads(vectors.json_text(vectors.document()))
    return np.array(next(p for p in doc["pairs"] if p["name"] == vectors.FIGURE_PAIR)["F_pixels_float"])


def drawn(page, image: int):
    """Return the point of `image` and the line drawn in the other image: coefficients and end points."""
    point = page.locator(f'circle.lp-epi-point[data-image="{image}"]')
    other = page.locator(f'svg[data-image="{3 - image}"] line.lp-epi-line')
    xy = np.array([float(point.get_attribute(k)) for k in ("cx", "cy")])
    abc = np.array([float(other.get_attribute(f"data-{k}")) for k in "abc"])
    ends = np.array(
        [[float(other.get_attribute(k)) for k in ("x1", "y1")], [float(other.get_attribute(k)) for k in ("x2", "y2")]]
    )
    return xy, abc, ends


def assert_line_matches(page, image: int) -> None:
    xy, abc, ends = drawn(page, image)
    python = ref.epipolar_lines(figure_F(), xy[None, :], which=image)[0]
    assert np.abs(abc - python).max() <= 1e-12 * np.abs(python).max(), (
        f"image {image} at {xy}: browser {abc}, Python {python}"
    )
    on_line = np.abs(ends @ python[:2] + python[2])
    assert on_line.max() <= 1e-12 * 640, f"the drawn end points {ends} are {on_line} px off the Python line"


def test_figure_draws_lines_equal_to_the_python_reference(page):
    assert ERRORS == []
    assert page.locator(".lp-epipolar.lp-epi-ready").count() == 1
    assert not page.locator(".lp-epipolar-fallback").is_visible()
    for image in (1, 2):
        assert_line_matches(page, image)


def test_dragging_a_point_redraws_its_line(page):
    svg = page.locator('svg[data-image="1"]')
    svg.scroll_into_view_if_needed()
    box = svg.bounding_box()
    before = drawn(page, 1)[1]
    page.mouse.move(box["x"] + box["width"] * 0.3, box["y"] + box["height"] * 0.3)
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] * 0.71, box["y"] + box["height"] * 0.62, steps=5)
    page.mouse.up()
    xy, after, _ = drawn(page, 1)
    assert np.abs(after - before).max() > 1e-3, "the line did not move with the point"
    assert abs(xy[0] - 0.71 * 640) < 5 and abs(xy[1] - 0.62 * 480) < 5, f"the point is at {xy}, not under the pointer"
    assert_line_matches(page, 1)
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.locator(".lp-epipolar").screenshot(path=str(SHOTS / "implementers-figure-dragged.png"))


def test_arrow_keys_move_the_point_of_image_2(page):
    dot = page.locator('circle.lp-epi-point[data-image="2"]')
    start = drawn(page, 2)[0]
    dot.focus()
    page.keyboard.press("ArrowRight")
    page.keyboard.press("Shift+ArrowDown")
    xy = drawn(page, 2)[0]
    assert np.allclose(xy - start, [1, 10]), f"moved by {xy - start}"
    assert_line_matches(page, 2)
    assert "image 2" in page.locator(".lp-epi-readout").inner_text()


#: The luminance contrast of each mark of the figure against the image's background, as WCAG computes it
#: (a translucent colour is first laid over the background).
CONTRAST = """() => {
  const parse = (c) => c.match(/[\\d.]+/g).map(Number);
  const lin = (v) => { v /= 255; return v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; };
  const lum = ([r, g, b]) => 0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b);
  const bg = parse(getComputedStyle(document.querySelector('.lp-epi-image svg')).backgroundColor);
  const out = {};
  for (const [sel, prop] of [['.lp-epi-sample', 'fill'], ['.lp-epi-point', 'fill'], ['.lp-epi-line', 'stroke'],
                             ['.lp-epi-frame', 'stroke']]) {
    const c = parse(getComputedStyle(document.querySelector(sel))[prop]);
    const a = c.length > 3 ? c[3] : 1;
    const mixed = [0, 1, 2].map((i) => c[i] * a + bg[i] * (1 - a));
    const [hi, lo] = [lum(mixed), lum(bg)].sort((x, y) => y - x);
    out[sel] = (hi + 0.05) / (lo + 0.05);
  }
  return out;
}"""


@pytest.mark.parametrize("palette", ["default", "slate"])
def test_every_mark_of_the_figure_meets_three_to_one(page, palette):
    """Each mark against the image's background, in Material's light and dark palettes (the attribute they key on)."""
    before = page.evaluate("document.body.getAttribute('data-md-color-scheme')")
    try:
        page.evaluate("p => document.body.setAttribute('data-md-color-scheme', p)", palette)
        contrast = page.evaluate(CONTRAST)
    finally:
        page.evaluate("p => document.body.setAttribute('data-md-color-scheme', p)", before)
    low = {sel: round(c, 2) for sel, c in contrast.items() if c < 3}
    assert len(contrast) == 4 and not low, f"{palette}: marks below 3:1 against the image: {low}"


def test_the_readout_rounds_to_what_matters(page):
    text = page.locator(".lp-epi-readout").inner_text()
    numbers = re.findall(r"[\u2212-]?\d+(?:\.\d+)?", text.replace("image 1", "").replace("image 2", ""))
    assert len(numbers) == 10, text  # x, y, a, b, c for each image
    places = [len(n.partition(".")[2]) for n in numbers]
    assert places == [1, 1, 4, 4, 1] * 2, f"decimal places {places} in {text!r}"
    assert "-" not in text.replace("rows downward", ""), "negative numbers take the minus sign"


def test_a_link_near_the_top_reaches_the_figure(page):
    page.goto(page.url.split("#")[0], wait_until="load")
    page.wait_for_selector(".lp-epipolar.lp-epi-ready", state="attached", timeout=15000)
    link = page.locator('article a[href="#epipolar-figure"]').first
    assert link.count() == 1, "the page's first paragraph links the figure"
    presses = 0
    page.keyboard.press("Tab")  # the theme's own first stop, "Skip to content"
    page.keyboard.press("Enter")
    # before: no such link, and 207 presses of Tab from the top of the page to the figure's first point
    while presses < 10 and not page.evaluate("document.activeElement.getAttribute('href') === '#epipolar-figure'"):
        page.keyboard.press("Tab")
        presses += 1
    assert presses < 10, "the link to the figure is among the first stops after 'Skip to content'"
    page.keyboard.press("Enter")
    page.keyboard.press("Tab")
    focused = page.evaluate("document.activeElement.getAttribute('class') || ''")
    assert "lp-epi-point" in focused.split(), (
        f"one Tab after the link lands on the figure's first point, not {focused!r}"
    )
    assert page.evaluate("document.activeElement.dataset.image") == "1"
