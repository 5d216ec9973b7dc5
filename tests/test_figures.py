"""Figure 1 labels what it draws with the symbols of the definitions it draws (issue 19, hole 50)."""

from __future__ import annotations

import re

import numpy as np

from derivations import ch1_pinhole as pinhole
from litproof import paper_latex


def test_the_frame_labels_are_printed_from_the_definitions_drawn(tmp_path):
    frame_tex, centre_tex, scene_tex, image_tex = pinhole.figure_1_labels()
    frame, *_ = pinhole.figure_1_values()
    assert pinhole.FIGURE_FRAME == tuple(u for u in pinhole.chapter.items["fig-1"].uses if u.startswith("def-frame"))
    for n, id in enumerate(pinhole.FIGURE_FRAME):
        symbol = pinhole.chapter.items[id].symbol
        assert frame_tex[n] == paper_latex(symbol), id
        assert np.linalg.norm(frame[n]) > 0.99, id  # a unit vector of the frame, the one this definition gives
    assert centre_tex == paper_latex(pinhole.t) and scene_tex == paper_latex(pinhole.s)
    path = tmp_path / "fig-1.svg"
    pinhole.draw_figure_1(path)
    drawn = re.findall(r"<!-- \$(.*?)\$ -->", path.read_text(encoding="utf-8"))  # matplotlib keeps each label's TeX
    assert drawn == [*frame_tex, centre_tex, scene_tex, image_tex], drawn
