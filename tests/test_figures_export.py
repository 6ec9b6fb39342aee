"""The figure writer (:mod:`dsm_symbolic.outputs.figures`): grey-print looks, the region map's three
kinds of boxes, unknown ids, byte-for-byte files.  What a paper's declared figures show is
tested in ``tests/test_declared_outputs.py``."""


import matplotlib
import pytest
from matplotlib.colors import to_rgba

from dsm_symbolic.outputs import figures as F


def _greys_only(fig):
    for ax in fig.axes:
        for line in ax.get_lines():
            r, g, b, _ = to_rgba(line.get_color())
            assert r == g == b, f"line colour {line.get_color()} is not grey"
        for patch in ax.patches:
            r, g, b, _ = to_rgba(patch.get_facecolor())
            assert r == g == b, f"patch colour {patch.get_facecolor()} is not grey"
        for coll in ax.collections:
            for rgba in coll.get_facecolor():
                r, g, b, _ = rgba
                assert r == g == b, f"collection colour {rgba} is not grey"


def _boxes():
    return {"maps": {"sigma_lower": {"boxes": [(-50.0, -25.0, 0.0, 1.0, "true"), (-25.0, 0.0, 0.0, 0.5, "false"),
                                               (-25.0, 0.0, 0.5, 1.0, "undecided")], "areas": {}}},
            "source": "test"}


#: a registry of one figure: the region map drawn from the boxes above
REGION = {"fig:remark2_region_map": (_boxes, F.region_map_figure, lambda data: {}, "Region map")}


def test_the_region_map_shows_proved_true_false_and_undecided_boxes_apart():
    fig, caption = F.region_map_figure(_boxes())
    ax = fig.axes[0]
    looks = {(tuple(c.get_facecolor()[0]), c.get_hatch()) for c in ax.collections}
    assert len(looks) == 3
    assert "proved true" in caption and "undecided" in caption
    _greys_only(fig)
    matplotlib.pyplot.close(fig)


def test_an_unknown_figure_id_is_a_one_line_error(tmp_path):
    from dsm_symbolic.errors import DsmError

    with pytest.raises(DsmError, match="unknown figure id 'fig:nope'"):
        F.write_all(tmp_path, figures=REGION, only=["fig:nope"])


def test_the_figure_files_are_byte_for_byte_reproducible(tmp_path):
    for d in (tmp_path / "a", tmp_path / "b"):
        F.write_all(d, figures=REGION)
    for ext in ("svg", "png"):
        a = (tmp_path / "a" / f"remark2_region_map.{ext}").read_bytes()
        b = (tmp_path / "b" / f"remark2_region_map.{ext}").read_bytes()
        assert a == b, ext
