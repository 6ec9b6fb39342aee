"""``dsm figures``: what the figures show, their size, grey-print look and files."""

import json
import math

import matplotlib
import pytest
from matplotlib.colors import to_rgba

from dsm_symbolic.outputs import figures as F
from proofs import figdata
from proofs import figures as PF


@pytest.fixture(scope="module")
def nyquist():
    return PF.nyquist(n=600)


def test_the_dsm_intersection_is_closer_to_the_origin_than_the_ssm_one_for_both_tau(nyquist):
    assert [p["tau"] for p in nyquist["panels"]] == [0.01, 0.1]
    for p in nyquist["panels"]:
        s, d = p["intersections"]["static"], p["intersections"]["dynamic"]
        assert s is not None and d is not None
        assert 0 < d["re_G"] < s["re_G"], p["tau"]
        assert d["amplitude_sigma"] < s["amplitude_sigma"]


def test_the_intersections_lie_on_the_locus_of_the_loop_convention(nyquist):
    # G(i w_p) = 1/N(a) = pi a / 4 on the positive real axis; the SSM's is K tau/2 at w = 1/tau
    for p in nyquist["panels"]:
        tau = p["tau"]
        s = p["intersections"]["static"]
        assert math.isclose(s["frequency"], 1 / tau, rel_tol=1e-9)
        assert math.isclose(s["re_G"], tau / 2, rel_tol=1e-9)
        for it in p["intersections"].values():
            assert math.isclose(math.pi * it["amplitude_sigma"] / 4, it["re_G"], rel_tol=1e-12)


def test_the_curves_come_from_the_composed_loops_not_from_retyped_formulas():
    import sympy as sp

    from dsm_symbolic.loops import symbols as S
    from proofs.models import paper_static_loop

    G = figdata.transfer_function("static", sp.Rational(1, 100))
    expected = paper_static_loop().transfer_function.subs({S.tau: sp.Rational(1, 100), S.K: 1})
    assert sp.cancel(G - expected) == 0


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


def test_the_harmonic_balance_figure_is_one_column_wide_grey_and_captioned_with_the_convention(nyquist):
    fig, caption = F.harmonic_balance_figure(nyquist)
    assert matplotlib.get_backend().lower() == "agg"
    w, h = fig.get_size_inches()
    assert w == pytest.approx(F.WIDTH)
    _greys_only(fig)
    styles = {ln.get_label(): ln.get_linestyle() for ln in fig.axes[0].get_lines()}
    assert styles[r"$G_{\mathrm{S}}(\mathrm{i}\omega)$"] != styles[r"$G_{\mathrm{D},\sigma}(\mathrm{i}\omega)$"]
    assert "1/N" in caption and "-1/N" in caption and "positive real axis" in caption
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert any("pi" in lab and "N(" in lab for lab in labels)
    assert fig.axes[0].get_xlabel() and fig.axes[0].get_ylabel()
    matplotlib.pyplot.close(fig)


def test_the_simulation_figure_draws_the_exact_orbit_amplitude_as_a_band():
    data = PF.simulation(0, t_end=0.8)
    for manifold, run in data["runs"].items():
        band = run["band"]
        assert band and band["sigma"] > 0
        peak = max(abs(v) for v in run["sigma"])
        # the event-driven run reaches the exact orbit: its peak |sigma| in the window matches
        assert peak == pytest.approx(band["sigma"], rel=2e-2), manifold
    assert data["runs"]["dynamic"]["band"]["sigma"] < data["runs"]["static"]["band"]["sigma"]
    fig, caption = F.simulation_figure(data)
    _greys_only(fig)
    assert len(fig.axes) == 2 and all(ax.get_xlabel() or ax is fig.axes[0] for ax in fig.axes)
    assert fig.axes[1].get_xlabel() == r"$t$ (s)"
    hatches = {p.get_hatch() for p in fig.axes[0].patches}
    assert len(hatches) == 2, "the two bands differ by hatch, not only by shade"
    assert "exact periodic orbit" in caption
    matplotlib.pyplot.close(fig)


def _boxes():
    return {"maps": {"sigma_lower": {"boxes": [(-50.0, -25.0, 0.0, 1.0, "true"), (-25.0, 0.0, 0.0, 0.5, "false"),
                                               (-25.0, 0.0, 0.5, 1.0, "undecided")], "areas": {}}},
            "source": "test"}


def test_the_region_map_shows_proved_true_false_and_undecided_boxes_apart():
    fig, caption = F.region_map_figure(_boxes())
    ax = fig.axes[0]
    looks = {(tuple(c.get_facecolor()[0]), c.get_hatch()) for c in ax.collections}
    assert len(looks) == 3
    assert "proved true" in caption and "undecided" in caption
    _greys_only(fig)
    matplotlib.pyplot.close(fig)


def test_a_region_map_file_of_dsm_region_is_read_box_by_box(tmp_path):
    doc = {"domain": {"ftilde": ["-50", "0"], "alpha": ["0", "1"]},
           "maps": {"hurwitz": {"boxes": [{"ftilde": ["-50", "-25"], "alpha": ["0", "1/2"], "status": "true"},
                                          {"box": [["-25", "0"], ["1/2", "1"]], "verdict": "UNDECIDED"}],
                                "true_area": 0.25}}}
    p = tmp_path / "region_map.json"
    p.write_text(json.dumps(doc))
    data = figdata.region_map(p)
    assert data["maps"]["hurwitz"]["boxes"] == [(-50.0, -25.0, 0.0, 0.5, "true"), (-25.0, 0.0, 0.5, 1.0, "undecided")]


def test_without_a_region_map_file_the_figure_data_are_computed_at_a_coarse_rigorous_depth(tmp_path):
    data = figdata.region_map(tmp_path / "absent.json", depth=6)
    assert "computed" in data["source"] and "depth 6" in data["source"]
    assert set(data["maps"]) == {"hurwitz", "sigma_lower", "x_lower"}
    for name, m in data["maps"].items():
        # the boxes tile the plane f~ in [-50, 0], alpha in [0, 1]: areas add up to the whole
        area = sum((fh - fl) * (ah - al) for fl, fh, al, ah, _ in m["boxes"])
        assert area == pytest.approx(50.0), name
        assert min(b[0] for b in m["boxes"]) == -50.0 and max(b[3] for b in m["boxes"]) == 1.0
    # even this coarse, the loop is proved Hurwitz on part of the plane, and sigma_D < sigma_S too
    assert any(b[4] == "true" for b in data["maps"]["hurwitz"]["boxes"])
    assert any(b[4] == "true" for b in data["maps"]["sigma_lower"]["boxes"])
    fig, caption = F.region_map_figure(data)
    assert "computed for this figure" in caption and len(fig.axes) == 3
    matplotlib.pyplot.close(fig)


def test_the_amplitude_figure_puts_both_amplitudes_against_tau():
    data = PF.amplitudes_vs_tau([0.003, 0.01, 0.1, 0.5])
    # the SSM's 2 K tau / pi
    assert data["ssm"][1] == pytest.approx(2 * 0.01 / math.pi)
    # Theorem 1 in the limit: the DSM's sigma amplitude is below the SSM's at every tau
    assert all(d < s for d, s in zip(data["dsm_limit_sigma"], data["ssm"]))
    fig, caption = F.amplitude_figure(data)
    _greys_only(fig)
    assert fig.axes[1].get_xlabel() == r"$\tau$ (s)" and fig.axes[0].get_xscale() == "log"
    matplotlib.pyplot.close(fig)


def test_write_all_writes_png_svg_and_a_manifest(tmp_path, nyquist):
    man = F.write_all(tmp_path, only=["fig:harmonic_balance", "fig:remark2_region_map"],
                      sources={"fig:harmonic_balance": lambda: nyquist, "fig:remark2_region_map": _boxes})
    assert [m["id"] for m in man] == ["fig:harmonic_balance", "fig:remark2_region_map"]
    for m in man:
        png, svg = tmp_path / (F.file_stem(m["id"]) + ".png"), tmp_path / (F.file_stem(m["id"]) + ".svg")
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        head = svg.read_text()[:2000]
        assert "<svg" in head
        width_pt = float(head.split('width="', 1)[1].split("pt", 1)[0])
        assert width_pt <= 3.6 * 72, "fits one IEEE column"
    assert json.loads((tmp_path / "figures.json").read_text())[0]["numbers"][0]["tau"] == 0.01
    assert F.read_manifest(tmp_path)[0]["png"].endswith("harmonic_balance.png")


def test_an_unknown_figure_id_is_a_one_line_error(tmp_path):
    from dsm_symbolic.errors import DsmError

    with pytest.raises(DsmError, match="unknown figure id 'fig:nope'"):
        F.write_all(tmp_path, only=["fig:nope"])


def test_where_the_dsm_amplitude_is_tiny_its_traces_get_rows_of_their_own():
    data = PF.simulation(1, t_end=8.0)
    fig, caption = F.simulation_figure(data)
    assert len(fig.axes) == 4, "sigma, sigma of the DSM alone, x, x of the DSM alone"
    a = data["runs"]["dynamic"]["band"]["sigma"]
    assert fig.axes[1].get_ylim()[1] < 2 * a < fig.axes[0].get_ylim()[1]
    assert "DSM alone" in caption
    matplotlib.pyplot.close(fig)


def test_the_region_map_of_the_prover_is_read_by_kind(tmp_path):
    doc = {"maps": {"sigma_lower": {
        "variables": ["ftilde", "alpha"], "true_area": 0.5,
        "true_boxes": [[["-50", "-25"], ["0", "1"]]], "false_boxes": [[["-25", "0"], ["0", "1/2"]]],
        "undecided_boxes": [[["-25", "0"], ["1/2", "3/4"]]], "undefined_boxes": [[["-25", "0"], ["3/4", "1"]]]}}}
    p = tmp_path / "region_map.json"
    p.write_text(json.dumps(doc))
    data = PF.region_map(p)
    kinds = [b[4] for b in data["maps"]["sigma_lower"]["boxes"]]
    assert kinds == ["true", "false", "undecided", "undefined"]
    assert data["maps"]["sigma_lower"]["boxes"][2][:4] == (-25.0, 0.0, 0.5, 0.75)
    fig, _ = F.region_map_figure(data)
    texts = [t.get_text() for t in fig.legends[0].get_texts()]
    assert {"proved true", "proved false", "undecided", "undefined"} <= set(texts)
    assert any(t.startswith("example") for t in texts), "the paper's example is marked"
    matplotlib.pyplot.close(fig)


def test_the_figure_files_are_byte_for_byte_reproducible(tmp_path):
    for d in (tmp_path / "a", tmp_path / "b"):
        F.write_all(d, only=["fig:remark2_region_map"], sources={"fig:remark2_region_map": _boxes})
    for ext in ("svg", "png"):
        a = (tmp_path / "a" / f"remark2_region_map.{ext}").read_bytes()
        b = (tmp_path / "b" / f"remark2_region_map.{ext}").read_bytes()
        assert a == b, ext
