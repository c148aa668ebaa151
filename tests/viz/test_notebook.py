"""A rendered pitch inline in Jupyter: the HTML video tag carries the MP4 itself."""

import base64
import re

import pytest
from test_render import read_video

import ballthrow

SMALL = dict(size=(160, 90), fps=10, hold=0.0)


def _embedded(html):
    m = re.search(r'src="data:video/mp4;base64,([^"]+)"', html)
    assert m, html[:200]
    return base64.b64decode(m.group(1))


def test_show_returns_a_video_that_jupyter_displays(tmp_path):
    v = ballthrow.show("four-seam", **SMALL)
    html = v._repr_html_()  # what Jupyter calls for the last expression of a cell
    assert "<video" in html and 'width="160" height="90"' in html and "four-seam" in html
    data = _embedded(html)
    assert data == v.data and data[4:8] == b"ftyp"  # an MP4
    meta, frames = read_video(v.save(tmp_path / "v.mp4"))
    assert meta["size"] == (160, 90) and len(frames) > 30


def test_show_overlays_several_pitches_and_takes_overrides():
    v = ballthrow.show(["four-seam", "curveball"], camera="side", overrides=["release.hand=L"], **SMALL)
    assert v.title == "four-seam + curveball" and len(v.data) > 1000
    with pytest.raises(ballthrow.InputError, match="unknown camera"):
        ballthrow.show("four-seam", camera="blimp", **SMALL)
