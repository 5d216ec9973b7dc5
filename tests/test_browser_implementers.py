"""The implementers' interactive figure in a real browser: the drawn lines equal the Python reference to 1e-12."""

from __future__ import annotations

import json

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
