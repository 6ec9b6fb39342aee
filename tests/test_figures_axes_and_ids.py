"""A sweep's y axis is logarithmic only for positive data spanning a decade or more: within one
decade matplotlib labels a log axis's minor ticks ``4.75x10^-1`` one under another, and a linear
axis shows the same curve with plain numbers."""

import pytest

from dsm_symbolic.outputs.figures import log_scale_if_wide, pyplot


@pytest.mark.parametrize("ys, scale", [
    ([0.32, 0.48], "linear"),           # within a decade
    ([1e-4, 3e-2], "log"),              # two decades
    ([0.1, 1.0], "log"),                # exactly one
    ([-1.0, 5.0], "linear"),            # not positive
    ([None, float("nan"), 2e-3, 4e-1], "log"),   # gaps ignored
    ([], "linear"),
])
def test_log_only_across_a_decade(ys, scale):
    plt = pyplot()
    fig, ax = plt.subplots()
    log_scale_if_wide(ax, ys)
    assert ax.get_yscale() == scale
    plt.close(fig)


def _registry():
    def data():
        return {"x": [1, 2]}

    def figure(d):
        plt = pyplot()
        fig, ax = plt.subplots()
        ax.plot(d["x"])
        return fig, "a line"

    return {"fig:sweep-m-h": (data, figure, lambda d: d, "a sweep"),
            "fig:nyquist-m": (data, figure, lambda d: d, "a Nyquist plot")}


@pytest.mark.parametrize("asked", ["fig:sweep-m-h", "sweep-m-h"])
def test_a_figure_is_asked_by_its_id_or_its_file_name(tmp_path, asked):
    from dsm_symbolic.outputs.figures import write_all

    manifest = write_all(tmp_path, figures=_registry(), only=[asked], formats=("svg",))
    assert [m["id"] for m in manifest] == ["fig:sweep-m-h"]
    assert (tmp_path / "sweep-m-h.svg").is_file() and not (tmp_path / "nyquist-m.svg").exists()


def test_an_unknown_figure_names_the_known_ids(tmp_path):
    from dsm_symbolic.errors import DsmError
    from dsm_symbolic.outputs.figures import write_all

    with pytest.raises(DsmError, match=r"unknown figure id 'sweep-m-x' \(known: fig:sweep-m-h, fig:nyquist-m\)"):
        write_all(tmp_path, figures=_registry(), only=["sweep-m-x"], formats=("svg",))


@pytest.mark.parametrize("xs, scale", [([0.03, 0.05], "linear"), ([1e-3, 1e-1], "log")])
def test_a_log_x_axis_only_across_a_decade(xs, scale):
    plt = pyplot()
    fig, ax = plt.subplots()
    log_scale_if_wide(ax, xs, axis="x")
    assert ax.get_xscale() == scale and ax.get_yscale() == "linear"
    plt.close(fig)
