"""The table and figures of a claims-file paper as the paper prints them: the table claims of one
LaTeX table merged with the numbers of each row's loops and the readings of an ambiguous
parameter (the first paper's Table I without its Python claims), and the figures a claims file
declares (``[[figures]]``), each number checked against the loop recomputed here."""

import json
import math
import re
import shutil
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from dsm_symbolic import cli

ROOT = Path(__file__).resolve().parents[1]
THIRD = ROOT / "examples/papers/smc_third_order"


def _without_python(tmp):
    """The first paper and its claims file without the Python claims (the generic path)."""
    shutil.copy(ROOT / "proofs/paper/paper.tex", tmp / "paper.tex")
    text = (ROOT / "proofs/paper/claims.toml").read_text()
    m = re.search(r"python_claims = \[(.*?)\]\n", text, flags=re.S)
    ids = re.findall(r'"([^"]+)"', m.group(1)) if m else []
    text = re.sub(r'python = "proofs"\npython_claims = \[.*?\]\n', "", text, flags=re.S)
    for i in ids:
        text = text.replace(f'"{i}", ', "").replace(f', "{i}"', "").replace(f'"{i}"', "")
    (tmp / "claims.toml").write_text(re.sub(r"depends_on = \[\s*\]\n", "", text))
    return tmp / "paper.tex"


@pytest.fixture(scope="module")
def table_one(tmp_path_factory):
    from dsm_symbolic.outputs import paper_table
    from dsm_symbolic.outputs.paper import Paper

    tex = _without_python(tmp_path_factory.mktemp("first"))
    paper = Paper(tex, tex.parent / "claims.toml")
    return paper, paper_table.compute(paper)


def test_the_table_claims_of_one_latex_table_are_one_table_in_print_order(table_one):
    _, doc = table_one
    (t,) = doc["tables"]
    assert t["table"] == "tab:compare_magnitudes" and len(t["claims"]) == 3
    # the printed column order (2..5) and row order (2..5), each row with all four cells
    assert t["columns"] == ["sigma-hb", "sigma-sim", "x-hb", "x-sim"]
    assert [r["name"] for r in t["rows"]] == ["ssm-0.01", "ssm-0.1", "dsm-0.01", "dsm-0.1"]
    assert doc["cells"] == 16 == sum(len(r["cells"]) for r in t["rows"])
    for r in t["rows"]:
        for c in r["cells"].values():
            want = 100 * (Fraction(c["printed"]) - Fraction(c["value"])) / Fraction(c["value"])
            assert c["deviation_percent"] == pytest.approx(float(want), rel=1e-12)


def test_each_rows_loops_agree_with_its_cells_by_other_routes(table_one):
    _, doc = table_one
    (t,) = doc["tables"]
    for r in t["rows"]:
        by_claim = {cl: n for n in r["numbers"] for cl in n["claims"]}
        hb, sim = by_claim[r["sources"][0]["claim"]], by_claim[r["sources"][-1]["claim"]]
        # the numeric HB at the HB cells' model equals the exact closed form the cells hold
        assert hb["hb"]["amplitude_sigma"] == pytest.approx(r["cells"]["sigma-hb"]["value"], rel=1e-9)
        assert hb["hb"]["amplitude_x"] == pytest.approx(r["cells"]["x-hb"]["value"], rel=1e-9)
        # the paper's initial state reaches the exact orbit the Sim cells are decided against
        s = sim["simulation"]
        assert s["steady"] and sim["orbit_vs_simulation"] < 1e-6
        assert s["amplitude_sigma"] == pytest.approx(r["cells"]["sigma-sim"]["value"], rel=1e-6)
        assert s["amplitude_x"] == pytest.approx(r["cells"]["x-sim"]["value"], rel=1e-6)


def _orbit_amplitudes(paper, model, values):
    """The exact orbit's amplitudes of ``model`` at ``values`` by the numeric layer's own
    switching condition (not the claims file's dispatch)."""
    from dsm_symbolic.analysis.analyze import numeric_matrices
    from dsm_symbolic.analysis.orbits.orbit import limit_cycle

    pm = paper.compiled()[1].model_at(model, values, "test")
    lc = limit_cycle(*numeric_matrices(pm.model))
    return lc.amplitude_sigma, lc.amplitude_x


def test_the_readings_of_g_are_the_printed_cells_against_each_orbit(table_one):
    paper, doc = table_one
    rows = {d["value"]: d for d in doc["readings"]["g"]}
    assert set(rows) == {"39.6", "-39.2", "39.2"} and sum(d["supported"] for d in rows.values()) == 1
    (t,) = doc["tables"]
    printed = [(r["values"]["tau"], r["cells"]["sigma-sim"]["printed"], r["cells"]["x-sim"]["printed"])
               for r in t["rows"] if r["name"].startswith("dsm")]
    for g, d in rows.items():
        devs = []
        for tau, ps, px in printed:
            a_s, a_x = _orbit_amplitudes(paper, "dsm", {"tau": tau, "g": g})
            devs += [100 * (float(ps) / a_s - 1), 100 * (float(px) / a_x - 1)]
        assert d["cells"] == 4
        assert d["rms_percent"] == pytest.approx(math.sqrt(sum(x * x for x in devs) / 4), rel=1e-6)
    best = min(rows.values(), key=lambda d: d["rms_percent"])
    assert best["supported"]


def test_the_text_and_the_report_show_the_rows_loops_and_the_readings(table_one):
    from dsm_symbolic.outputs.paper_table import render_text
    from dsm_symbolic.outputs.report_paper import tables_html, tables_markdown

    _, doc = table_one
    text = render_text(doc)
    assert "(claims table1-ssm-hb, table1-dsm-hb, table1-sim)" in text and "readings of g" in text
    sup = next(d for d in doc["readings"]["g"] if d["supported"])
    assert f"g = {sup['value']}, rms deviation {sup['rms_percent']:.2f} %" in text
    html = tables_html(doc)
    # the cells' row, and one row per loop it is computed on (the limit model, the printed g)
    assert html.count("<tr><th>dsm-0.1</th>") == 3
    assert f"{sup['rms_percent']:.2f}" in html and "(supported)" in html
    assert "Readings of g" in tables_markdown(doc)


# --------------------------------------------------------------------------- declared figures

FIGURES = '''
[[figures]]
id = "fig:two-taus"
kind = "nyquist"
models = ["smc", { model = "smc", values = { tau = "1/10" }, label = "tau = 0.1" }]

[[figures]]
kind = "sweep"
models = ["smc", { model = "smc", values = { K = "2" }, label = "K = 2" }]
over = "tau"
range = ["1/1000", "1/10"]
points = 3

[[figures]]
id = "fig:orbits"
kind = "orbit"
models = ["smc"]
panels = { tau = ["1/100", "1/10"] }
outputs = ["sigma", "x"]
'''


def _third_copy(tmp, extra):
    shutil.copytree(THIRD, tmp, dirs_exist_ok=True)
    (tmp / "claims.toml").write_text((tmp / "claims.toml").read_text() + extra)
    return tmp / "paper.tex"


@pytest.fixture(scope="module")
def declared(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("declared")
    tex = _third_copy(tmp, FIGURES)
    assert cli.main(["figures", str(tex), "--out", str(tmp / "fig"), "--format", "png", "--quiet"]) == 0
    return tex, {m["id"]: m for m in json.loads((tmp / "fig" / "figures.json").read_text())}


def _hb(tau, K=1.0):
    """The third-order relay loop's HB: w = 1/(sqrt(3) tau), a = 9 K tau/(2 pi)."""
    return 1 / (math.sqrt(3) * tau), 9 * K * tau / (2 * math.pi)


def test_declared_figures_replace_the_per_model_ones(declared):
    _, man = declared
    assert list(man) == ["fig:two-taus", "fig:sweep-smc-smc", "fig:orbits"]
    for m in man.values():
        assert Path(m["png"]).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and m["caption"]


def test_a_compared_nyquist_marks_each_models_own_solution(declared):
    _, man = declared
    rows = man["fig:two-taus"]["numbers"]["intersections"]
    assert [r["label"] for r in rows] == ["smc", "tau = 0.1"]
    for p, tau in zip(rows, (0.01, 0.1)):
        w, a = _hb(tau)
        assert p["frequency"] == pytest.approx(w, rel=1e-9) and p["amplitude"] == pytest.approx(a, rel=1e-9)
        assert p["hb_residual"] < 1e-9


def test_a_compared_sweep_holds_each_models_own_values(declared):
    _, man = declared
    rows = man["fig:sweep-smc-smc"]["numbers"]["rows"]
    a, b = [r for r in rows if r["label"] == "smc"], [r for r in rows if r["label"] == "K = 2"]
    assert [r["value"] for r in a] == pytest.approx([0.001, 0.01, 0.1]) and len(b) == 3
    for ra, rb in zip(a, b):
        assert ra["hb_amplitude"] == pytest.approx(_hb(ra["value"])[1], rel=1e-9)
        assert rb["hb_amplitude"] == pytest.approx(_hb(rb["value"], K=2.0)[1], rel=1e-9)
        assert rb["hb_frequency"] == pytest.approx(ra["hb_frequency"], rel=1e-9)  # K scales a alone


def test_orbit_panels_give_sigma_and_x_over_two_periods(declared, tmp_path):
    _, man = declared
    rows = man["fig:orbits"]["numbers"]["orbits"]
    assert [r["panel"] for r in rows] == ["tau = 1/100", "tau = 1/10"]
    for m, tau in zip(rows, (0.01, 0.1)):
        assert m["symmetry_residual"] < 1e-9
        # the orbit is slower than the HB's frequency and larger than its amplitude, as in dsm table
        w, a = _hb(tau)
        assert m["frequency"] < w and m["amplitude"] > a
    from dsm_symbolic.outputs.declared_figures import orbit_data, check
    from dsm_symbolic.outputs.paper import Paper

    tex, _ = declared
    paper = Paper(tex, tex.parent / "claims.toml")
    ctx = paper.compiled()[1]
    decl = paper.spec.figures[2]
    _, _, models, where = check(decl, ctx, 2)
    run = orbit_data(decl, ctx, models, where)["panels"][1]["runs"][0]
    x = np.asarray(run["x"])
    assert len(x) == len(run["t"]) and np.max(np.abs(x)) == pytest.approx(run["orbit"]["amplitude_x"], rel=1e-3)


def test_command_line_models_still_give_the_per_model_figures(declared, tmp_path):
    tex, _ = declared
    assert cli.main(["figures", str(tex), "--model", "smc", "--out", str(tmp_path), "--points", "2",
                     "--no-orbits", "--format", "png", "--quiet"]) == 0
    ids = [m["id"] for m in json.loads((tmp_path / "figures.json").read_text())]
    assert ids == ["fig:nyquist-smc", "fig:sweep-smc-tau", "fig:orbit-smc"]


@pytest.mark.parametrize("decl, match", [
    ('kind = "bode"\nmodels = ["smc"]', "figures[0].kind: 'bode' is not one of"),
    ('kind = "nyquist"\nmodels = ["nope"]', "no model 'nope'"),
    ('kind = "nyquist"\nmodels = ["smc"]\nvalues = { h = "1" }', "'h' is no parameter"),
    ('kind = "orbit"\nmodels = ["smc"]\ncolour = "red"', "unknown key 'colour'"),
    ('kind = "sweep"\nmodels = ["smc"]\nover = "tau"', "figures[0].range: must be [LO, HI]"),
    ('kind = "orbit"\nmodels = ["smc"]\noutputs = ["y"]', "figures[0].outputs"),
])
def test_a_bad_declaration_is_one_line_naming_it(tmp_path, capsys, decl, match):
    tex = _third_copy(tmp_path, "\n[[figures]]\n" + decl + "\n")
    assert cli.main(["figures", str(tex), "--out", str(tmp_path / "fig")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and match in err, err


# --------------------------------------------------------------------------- dsm report PAPER


def test_dsm_report_of_a_paper_is_its_checks_report(tmp_path, capsys):
    hyst = ROOT / "examples/papers/hysteresis_first_order/paper.tex"
    out = tmp_path / "r.html"
    rc = cli.main(["report", str(hyst), "--out", str(out), "--no-figures", "--quiet"])
    assert rc == 0
    html = out.read_text()
    # the recomputed tables of dsm table and the kernel column, the figures left out as asked
    assert "<h2 id='tables'>" in html and "--report-no-figures" in html and "<img" not in html
    assert out.with_suffix(".md").exists()
    capsys.readouterr()
    assert cli.main(["report", str(hyst), "--out", str(out), "--no-table"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--no-table is an option of the report of an earlier run" in err


# --------------------------------------------------------------------------- latex names


def test_a_defined_functions_latex_is_the_papers_own_spelling(table_one):
    from dsm_symbolic.outputs.paper import function_spellings

    paper, _ = table_one
    # the claims file defines G_S (define = "G_S"); the paper writes G_{\mathrm{S}}
    assert paper.latex_names()["G_S"] == r"G_{\mathrm{S}}"
    notation = paper.compiled()[1].notation
    text = r"with $G_x$ and $G_{\mathrm{D},\sigma}(s)$, then $W_{\mathrm{ol}}(j\omega)$ and $W_o$"
    got = function_spellings(text, ["G_Dsigma", "W_ol", "G_q"], notation)
    # each the first spelling that reads back as the name; a name never spelled keeps the default
    assert got == {"G_Dsigma": r"G_{\mathrm{D},\sigma}", "W_ol": r"W_{\mathrm{ol}}"}


# --------------------------------------------------------------------------- the first paper's figures


@pytest.fixture(scope="module")
def first_figures(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("firstfig")
    tex = _without_python(tmp)
    assert cli.main(["figures", str(tex), "--out", str(tmp / "fig"), "--only", "fig:harmonic_balance",
                     "--only", "fig:Simulation_tau_010", "--format", "png", "--quiet"]) == 0
    return tex, {m["id"]: m for m in json.loads((tmp / "fig" / "figures.json").read_text())}


def test_the_first_paper_declares_a_figure_for_every_figure_it_plots(first_figures):
    from dsm_symbolic.outputs.paper import Paper

    tex, _ = first_figures
    declared = {d["id"] for d in Paper(tex, tex.parent / "claims.toml").spec.figures}
    labels = set(re.findall(r"\\label\{(fig:[^}]*)\}", tex.read_text()))
    # every figure of the paper but its block diagram of the loop
    assert labels - declared == {"fig:partially_closed_loop"}
    assert "fig:remark2_region_map" in declared  # Remark 2's map, from its [[regions]] table


def test_the_first_papers_nyquist_panels_hold_both_loops_hb(first_figures):
    _, man = first_figures
    rows = man["fig:harmonic_balance"]["numbers"]["intersections"]
    assert [r["panel"] for r in rows] == ["tau = 1/100"] * 2 + ["tau = 1/10"] * 2
    for (s, d), tau in zip((rows[:2], rows[2:]), (0.01, 0.1)):
        # the static manifold's HB in closed form: omega = 1/tau, sigma_hat = 2 K tau/pi (K = 1)
        assert s["frequency"] == pytest.approx(1 / tau, rel=1e-9)
        assert s["amplitude"] == pytest.approx(2 * tau / math.pi, rel=1e-9)
        assert d["hb_residual"] < 1e-9 and d["amplitude"] < s["amplitude"] and d["frequency"] > s["frequency"]
        assert "g = 198/5" in d["values"] and "g" not in s["values"]  # each model's own parameters


def test_the_first_papers_orbit_figure_shows_both_loops_sigma_and_x(first_figures):
    _, man = first_figures
    ssm, dsm = man["fig:Simulation_tau_010"]["numbers"]["orbits"]
    for m in (ssm, dsm):
        assert m["symmetry_residual"] < 1e-9 and m["amplitude_x"] > 0
    # the static manifold's sigma is x
    assert ssm["amplitude_x"] == pytest.approx(ssm["amplitude"], rel=1e-12)
    assert dsm["amplitude"] < ssm["amplitude"]


def test_table_explain_gives_the_setups_of_each_refuted_simulated_cell(capsys):
    from dsm_symbolic.analysis.orbits.explain import rounds_to

    paper = ROOT / "tests/data/papers/sim_forensics/paper.tex"
    assert cli.main(["table", str(paper), "--explain", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    refuted = {c["id"]: c for t in doc["tables"] for r in t["rows"] for c in r["cells"].values()
               if c["verdict"] == "REFUTED"}
    assert refuted and set(doc["explain"]) == set(refuted)
    for cid, found in doc["explain"].items():
        assert found["hypotheses"], cid
        # every hypothesis listed reproduces the printed digits of its cell
        assert all(rounds_to(h["value"], refuted[cid]["printed"]) for h in found["hypotheses"])


# --------------------------------------------------------------------------- a region figure


def test_a_region_figure_draws_the_declared_map_and_every_proved_box_holds(tmp_path):
    import sympy as sp

    from dsm_symbolic.outputs.declared_figures import check, region_data
    from dsm_symbolic.outputs.paper import Paper
    from dsm_symbolic.reading.claimsfile.regions import region_named

    st = ROOT / "examples/papers/super_twisting"
    shutil.copytree(st, tmp_path, dirs_exist_ok=True)
    decl = ('\n[[figures]]\nkind = "region"\nregion = "gains"\ndepth = 4\n'
            'markers = [{ k1 = "2", k2 = "1", label = "a gain pair" }]\n')
    (tmp_path / "claims.toml").write_text((tmp_path / "claims.toml").read_text() + decl)
    paper = Paper(tmp_path / "paper.tex", tmp_path / "claims.toml")
    ctx = paper.compiled()[1]
    fid, kind, _, _ = check(paper.spec.figures[-1], ctx, 0)
    assert (fid, kind) == ("fig:region-gains", "region")
    data = region_data(paper.spec.figures[-1], ctx)
    region = region_named(paper.spec, "gains", ctx.notation)
    (k1, (x0, x1)), (k2, (y0, y1)) = region.box.items()
    assert set(data["maps"]) == set(region.predicates) and data["markers"] == [(2.0, 1.0, "a gain pair")]
    assert any(b[4] in ("true", "false") for m in data["maps"].values() for b in m["boxes"])
    for name, m in data["maps"].items():
        area = sum((b[1] - b[0]) * (b[3] - b[2]) for b in m["boxes"])
        assert area == pytest.approx(float((x1 - x0) * (y1 - y0)), rel=1e-12)  # the boxes tile the box
        for b in m["boxes"]:
            if b[4] in ("true", "false"):  # a proved box: the predicate has that value at its centre
                at = {k1: sp.Rational((b[0] + b[1]) / 2), k2: sp.Rational((b[2] + b[3]) / 2)}
                assert bool(region.predicates[name].subs(at)) == (b[4] == "true"), (name, b)
    assert cli.main(["figures", str(tmp_path / "paper.tex"), "--out", str(tmp_path / "fig"), "--only", fid,
                     "--format", "png", "--quiet"]) == 0


def test_a_region_figure_names_a_missing_region(tmp_path, capsys):
    tex = _third_copy(tmp_path, '\n[[figures]]\nkind = "region"\nregion = "nope"\n')
    assert cli.main(["figures", str(tex), "--out", str(tmp_path / "fig")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "region" in err, err
