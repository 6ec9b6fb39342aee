"""`dsm latex|figures|table PAPER` on the example papers: the numbers are checked against the
loop recomputed here (the HB equation at the marked intersection, the closed forms along a
sweep, the orbit's period), not only that files exist."""

import cmath
import json
import math
import shutil
import subprocess
from pathlib import Path

import pytest

from dsm_symbolic import cli

ROOT = Path(__file__).resolve().parents[1]
THIRD = ROOT / "examples/papers/smc_third_order/paper.tex"   # one model: K/(s (tau s + 1)^3), a relay
HYST = ROOT / "examples/papers/hysteresis_first_order/paper.tex"
TAU, K = 0.01, 1.0  # the example values of smc_third_order/claims.toml


def _json(capsys, argv):
    rc = cli.main(argv + ["--json"])
    return rc, json.loads(capsys.readouterr().out)


def _g_switch(w, tau=TAU):
    """G_sw(jw) of the third-order loop: the relay's output to sigma, -K inside."""
    s = 1j * w
    return -K / (s * (tau * s + 1) ** 3)


def test_latex_of_a_claims_file_paper_is_in_its_notation_reads_back_and_compiles(tmp_path, capsys):
    out = tmp_path / "derived.tex"
    rc, doc = _json(capsys, ["latex", str(HYST), "--out", str(out), "--check"])
    assert rc == 0 and doc["roundtrip"]["failed"] == [] and doc["displays"] >= doc["claims"] - 1
    text = out.read_text()
    from dsm_symbolic.outputs.latex import displays_in

    labels = [lab for lab, _ in displays_in(text)]
    assert "tf" in labels and "amplitude" in labels and len(labels) == len(set(labels))
    math_text = " ".join(m for _, m in displays_in(text))
    # the claims file spells omegap as \omega_p: the display uses it, never the bare name
    assert r"\omega_p" in math_text and "omegap" not in math_text
    exe = shutil.which("pdflatex")
    if exe is None:
        return  # the compilation alone needs pdflatex
    standalone = Path(doc["standalone"])
    proc = subprocess.run([exe, "-interaction=nonstopmode", "-halt-on-error", standalone.name],
                          cwd=standalone.parent, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout[-2000:]
    assert standalone.with_suffix(".pdf").stat().st_size > 1000


def test_table_recomputes_every_cell_and_the_deliberate_error_is_refuted(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(ROOT)  # the paper named as docs/OUTPUTS.md names it
    rc, doc = _json(capsys, ["table", str(THIRD), "--out", str(tmp_path / "t.json")])
    assert rc == 0 and json.loads((tmp_path / "t.json").read_text()) == doc
    (t,) = doc["tables"]
    assert doc["cells"] == 8 and doc["as_expected"] == 8 and t["table"] == "tab:values"
    for row in t["rows"]:
        tau = float(row["values"]["tau"])
        cells = row["cells"]
        # HB of K/(s (tau s + 1)^3) with a relay: w = 1/(sqrt(3) tau), sigma_hat = 9 K tau/(2 pi)
        assert cells["omega-hb"]["value"] == pytest.approx(1 / (math.sqrt(3) * tau), rel=1e-12)
        assert cells["sigma-hb"]["value"] == pytest.approx(9 * K * tau / (2 * math.pi), rel=1e-12)
        # the orbit is no HB value: slower and larger than the first harmonic predicts
        assert cells["omega-orbit"]["value"] < cells["omega-hb"]["value"]
        assert cells["sigma-orbit"]["value"] > cells["sigma-hb"]["value"]
    wrong = t["rows"][1]["cells"]["sigma-hb"]
    assert wrong["verdict"] == "REFUTED" and wrong["printed"] == "0.1532"
    cli.main(["table", str(THIRD.relative_to(ROOT))])
    text = capsys.readouterr().out
    assert "tab:values" in text and "table:tau=0.1:sigma-hb: REFUTED" in text
    # docs/OUTPUTS.md shows this run as it is
    doc = (ROOT / "docs/OUTPUTS.md").read_text()
    shown = doc.split("$ dsm table examples/papers/smc_third_order/paper.tex\n", 1)[1].split("```", 1)[0]
    assert shown == text


@pytest.fixture(scope="module")
def third_figures(tmp_path_factory):
    out = tmp_path_factory.mktemp("figures")
    assert cli.main(["figures", str(THIRD), "--out", str(out), "--points", "3", "--format", "png", "--quiet"]) == 0
    return out, {m["id"]: m for m in json.loads((out / "figures.json").read_text())}


def test_figures_are_the_models_nyquist_sweep_and_orbit_as_png(third_figures):
    out, man = third_figures
    assert list(man) == ["fig:nyquist-smc", "fig:sweep-smc-tau", "fig:orbit-smc"]
    for m in man.values():
        assert Path(m["png"]).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and m["caption"]


def test_the_marked_intersection_satisfies_the_hb_equation(third_figures):
    _, man = third_figures
    num = man["fig:nyquist-smc"]["numbers"]
    assert num["convention"] == "feedback"  # hb_equation's transfer: P(jw) against -1/N(a)
    (p,) = num["intersections"]
    g = _g_switch(p["frequency"])
    n = 4 / (math.pi * p["amplitude"])  # the ideal relay's describing function, M = 1
    assert abs(g * n - 1) < 1e-9 and p["hb_residual"] < 1e-9
    assert complex(p["re"], p["im"]) == pytest.approx(-g, rel=1e-9)
    assert complex(p["locus_re"], p["locus_im"]) == pytest.approx(-1 / n, rel=1e-9)
    # the curve drawn is -G_sw(jw) at its own frequencies
    c = num["curve"]
    for k in (0, len(c["omega"]) // 2, -1):
        assert complex(c["re"][k], c["im"][k]) == pytest.approx(-_g_switch(c["omega"][k]), rel=1e-9)


def test_the_sweep_follows_the_closed_form_and_the_table_rows(third_figures):
    _, man = third_figures
    num = man["fig:sweep-smc-tau"]["numbers"]
    # the rows of tab:values vary tau over 0.01 .. 0.1: the sweep covers it, widened by 2
    assert num["range"] == pytest.approx([0.005, 0.2]) and len(num["rows"]) == 3
    for r in num["rows"]:
        tau = r["value"]
        assert r["hb_frequency"] == pytest.approx(1 / (math.sqrt(3) * tau), rel=1e-9)
        assert r["hb_amplitude"] == pytest.approx(9 * K * tau / (2 * math.pi), rel=1e-9)
        assert r["closed_amplitude"] == pytest.approx(r["hb_amplitude"], rel=1e-12)
        # G_sw(jw) = 1/N(a) at each point too
        assert abs(_g_switch(r["hb_frequency"], tau) * 4 / (math.pi * r["hb_amplitude"]) - 1) < 1e-9
        assert r["orbit_frequency"] < r["hb_frequency"]


def test_the_orbit_is_periodic(third_figures):
    _, man = third_figures
    num = man["fig:orbit-smc"]["numbers"]
    o, chk = num["orbit"], num["check"]
    assert o["period"] == pytest.approx(2 * math.pi / o["frequency"], rel=1e-12)
    assert chk["symmetry_residual"] < 1e-9
    # simulated event-driven from the orbit's start, the loop keeps its period and amplitude
    assert chk["simulated_frequency"] == pytest.approx(o["frequency"], rel=1e-9)
    assert chk["simulated_amplitude"] == pytest.approx(o["amplitude"], rel=1e-9)
    t, sig = num["t"], num["sigma"]
    half = len(t) // 2  # two periods: the second repeats the first
    assert t[half] == pytest.approx(o["period"], rel=1e-12)
    assert sig[half:] == pytest.approx(sig[:half], abs=1e-12)
    assert max(map(abs, sig)) == pytest.approx(o["amplitude"], rel=1e-3)
    # dsigma/dt vanishes at the peak of sigma
    k = max(range(half), key=lambda i: sig[i])
    assert abs(num["dsigma"][k]) < 0.05 * max(map(abs, num["dsigma"]))


def _one_line_error(capsys, argv, match):
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and match in err and err.startswith(f"dsm {argv[0]}: error:"), err


@pytest.mark.parametrize("cmd", ["latex", "figures", "table"])
def test_without_a_paper_is_a_usage_error(capsys, cmd):
    _one_line_error(capsys, [cmd], "give the paper")


@pytest.mark.parametrize("cmd", ["latex", "figures", "table"])
def test_a_missing_paper_is_named(capsys, tmp_path, cmd):
    _one_line_error(capsys, [cmd, str(tmp_path / "nope.tex")], "nope.tex: no such file")


def test_bad_models_and_claims_files_are_one_line_errors(capsys, tmp_path):
    _one_line_error(capsys, ["figures", str(THIRD), "--model", "nope"], "no such model")
    _one_line_error(capsys, ["figures", str(THIRD), "--sweep", "tau"], "NAME=LO:HI")
    _one_line_error(capsys, ["figures", str(THIRD), "--sweep", "nope=1:2"], "no parameter 'nope'")
    paper = tmp_path / "paper.tex"
    paper.write_text("\\documentclass{article}\\begin{document}No models:\n"
                     "\\begin{equation} K + K = 2K \\label{eq:a} \\end{equation}\n\\end{document}\n")
    (tmp_path / "claims.toml").write_text('[symbols]\nK = "positive"\n\n[[claims]]\nid = "a"\n'
                                          'kind = "identity"\nat = { label = "eq:a" }\n')
    _one_line_error(capsys, ["figures", str(paper)], "declares no [models.NAME]")
    _one_line_error(capsys, ["table", str(paper)], "has no table claim")
    _one_line_error(capsys, ["latex", str(paper), "--claims", str(tmp_path / "absent.toml")], "no such file")
    (tmp_path / "claims.toml").unlink()
    _one_line_error(capsys, ["table", str(paper)], "no claims file beside it")


def test_the_hb_residual_is_that_of_the_loop_not_of_its_own_numbers():
    # the residual of a point off the HB solution is not small: the check can fail
    w = 1 / (math.sqrt(3) * TAU)
    a = 9 * K * TAU / (2 * math.pi)
    assert abs(_g_switch(w) * 4 / (math.pi * a) - 1) < 1e-12
    assert abs(_g_switch(1.01 * w) * 4 / (math.pi * a) - 1) > 1e-3
    assert abs(cmath.phase(-_g_switch(w))) == pytest.approx(math.pi, abs=1e-9)


def test_a_power_of_gamma_prints_as_the_reader_reads_it_back():
    import sympy as sp

    from dsm_symbolic.outputs.paper import Paper
    from dsm_symbolic.outputs.printing import paper_latex

    st = ROOT / "examples/papers/super_twisting"
    notation = Paper(st / "paper.tex", st / "claims.toml").compiled()[1].notation
    e = sp.gamma(sp.Rational(5, 4)) ** 2 / sp.gamma(sp.Rational(7, 4))
    tex = paper_latex(e)
    assert r"\Gamma^{" not in tex  # SymPy's \Gamma^{2}(x) reads as a power of a symbol Gamma
    assert sp.simplify(notation.expr(tex, "test") - e) == 0


def test_a_paper_in_the_switch_form_gets_g_sw_against_1_over_n(tmp_path):
    from dsm_symbolic.outputs import paper_figures as PF
    from dsm_symbolic.outputs.paper import Paper

    shutil.copy(THIRD, tmp_path / "paper.tex")
    text = (THIRD.parent / "claims.toml").read_text()
    assert text.count('transfer = "feedback"') == 1
    (tmp_path / "claims.toml").write_text(text.replace('transfer = "feedback"', 'transfer = "switch"'))
    paper = Paper(tmp_path / "paper.tex", tmp_path / "claims.toml")
    data = PF.nyquist(paper.models()["smc"], paper.spec)
    (p,) = data["intersections"]
    assert data["convention"] == "switch"
    assert complex(p["re"], p["im"]) == pytest.approx(_g_switch(p["frequency"]), rel=1e-9)
    assert p["re"] > 0 and p["locus_re"] == pytest.approx(math.pi * p["amplitude"] / 4, rel=1e-9)


def test_the_first_paper_keeps_its_figures_and_its_models_get_the_generic_ones(tmp_path, capsys):
    # --model: the figures of a model of proofs/paper/claims.toml (its HB equation is in the
    # switch form: G_sw(jw) against 1/N(a)); without it, the client's own figures (test_export_cli)
    rc, man = _json(capsys, ["figures", "proofs/paper/paper.tex", "--model", "ssm", "--only", "fig:nyquist-ssm",
                             "--out", str(tmp_path), "--format", "png"])
    assert rc == 0 and [m["id"] for m in man] == ["fig:nyquist-ssm"]
    num = man[0]["numbers"]
    (p,) = num["intersections"]
    assert num["convention"] == "switch" and p["re"] > 0 and p["hb_residual"] < 1e-9
    assert p["locus_re"] == pytest.approx(math.pi * p["amplitude"] / 4, rel=1e-9)


def test_the_nyquist_curve_is_named_as_the_paper_names_the_loop():
    """The servo paper calls its loop W (a transfer_function claim on the model defines it from
    the feedback input): the legend says W(j omega); a model no claim names keeps P(j omega)."""
    from dsm_symbolic.outputs import loop_figures as LF
    from dsm_symbolic.outputs import paper_figures as PF
    from dsm_symbolic.outputs.paper import Paper

    root = THIRD.parent.parent / "servo_relay"
    paper = Paper(root / "paper.tex", root / "claims.toml")
    assert PF.loop_function(paper.spec, "relay", "feedback") == "W"
    assert PF.loop_function(paper.spec, "relay", "switch") is None  # W is the feedback form
    # another model of the same linear part (a dead zone around the same loop) is W too; a model
    # of another loop is not
    spec = paper.spec
    spec.models["dz"] = {**spec.models["relay"], "nonlinearity": {"kind": "dead_zone_relay"}}
    spec.models["other"] = {**spec.models["relay"], "loop": {"A": [["-1"]], "B": [["1"]], "C": [["1"]]}}
    assert PF.loop_function(spec, "dz", "feedback") == "W"
    assert PF.loop_function(spec, "other", "feedback") is None
    del spec.models["dz"], spec.models["other"]
    reg, _ = PF.figures(paper, models=["relay"], orbits=False)
    data = reg["fig:nyquist-relay"][0]()
    assert data["head"] == "W"
    fig, _ = LF.nyquist_figure(data)
    labels = fig.axes[0].get_legend_handles_labels()[1]
    assert labels[0] == r"$W(j\omega)$"
    fig, _ = LF.nyquist_figure({**data, "head": None})
    assert fig.axes[0].get_legend_handles_labels()[1][0] == r"$P(j\omega)$"
