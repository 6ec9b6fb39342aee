"""A model parameter without an ``example``: ``dsm check`` decides the claims with it free, and
the outputs that need it as a number (figures, the report's figures) leave out that model's
figures with a one-line note naming the model and the parameter, and draw the rest.  Edited
copies of the example papers' claims files, each with one example value taken out."""

import json
import re
import shutil
from pathlib import Path

import pytest

from dsm_symbolic import cli

ROOT = Path(__file__).resolve().parents[1]
SERVO = ROOT / "examples/papers/servo_relay"      # models plant k/(s(Ts+1)), relay and hyst with mu
THIRD = ROOT / "examples/papers/smc_third_order"  # one [smc] model in tau and K
MU_LINE = 'mu = { assume = "positive", example = "0.01" }'
TAU_LINE = 'tau = { assume = "positive", example = "0.01" }'


def _copy(src, tmp, line, plain, extra=""):
    """``src`` copied into ``tmp`` with the symbol declared on ``line`` left without an example."""
    shutil.copytree(src, tmp, dirs_exist_ok=True)
    claims = tmp / "claims.toml"
    text = claims.read_text()
    assert text.count(line) == 1  # the example value this test takes out is there
    claims.write_text(text.replace(line, plain) + extra)
    return tmp / "paper.tex"


def _note(model, param):
    return (f"model {model}: no figures: parameter {param} has no example value; "
            f"give example = ... in [symbols] or --set {param}=... (dsm figures)")


@pytest.fixture(scope="module")
def servo(tmp_path_factory):
    return _copy(SERVO, tmp_path_factory.mktemp("servo"), MU_LINE, 'mu = "positive"')


def _figures(capsys, argv):
    rc = cli.main(["figures", *argv, "--points", "3", "--no-orbits", "--format", "png"])
    captured = capsys.readouterr()
    assert "Traceback" not in captured.err
    return rc, captured.out, captured.err


def test_figures_leave_out_the_models_without_the_value_and_draw_the_others(servo, tmp_path, capsys):
    rc, out, err = _figures(capsys, [str(servo), "--out", str(tmp_path)])
    assert rc == 0
    notes = [line for line in err.splitlines() if "no example value" in line]
    assert notes == [f"dsm figures: {_note('relay', 'mu')}", f"dsm figures: {_note('hyst', 'mu')}"]
    made = {m["id"] for m in json.loads((tmp_path / "figures.json").read_text())}
    assert made == {"fig:nyquist-plant"}  # the plant k/(s(Ts+1)) has no mu
    assert (tmp_path / "nyquist-plant.png").stat().st_size > 1000
    assert not list(tmp_path.glob("*relay*")) and not list(tmp_path.glob("*hyst*"))


def test_figures_of_nothing_drawable_exit_2_with_the_note(servo, tmp_path, capsys):
    rc, out, err = _figures(capsys, [str(servo), "--model", "relay", "--out", str(tmp_path), "--quiet"])
    assert rc == 2 and out == ""
    assert err == f"dsm figures: {_note('relay', 'mu')}\n"
    assert not (tmp_path / "figures.json").exists()


def test_set_gives_the_missing_value_and_the_figures_are_drawn_at_it(servo, tmp_path, capsys):
    rc, out, err = _figures(capsys, [str(servo), "--model", "relay", "--set", "mu=1/100", "--out", str(tmp_path),
                                     "--json"])
    assert rc == 0
    by_id = {m["id"]: m for m in json.loads(out)}
    assert {"fig:nyquist-relay", "fig:orbit-relay"} <= set(by_id)
    (hb,) = by_id["fig:nyquist-relay"]["numbers"]["intersections"]
    # k/(s(Ts+1)(mu s+1)) with the relay: the phase crossover w = 1/sqrt(T mu), k=1, T=1/2, mu=1/100
    assert hb["frequency"] == pytest.approx((1 / (0.5 * 0.01)) ** 0.5, rel=1e-9)


def test_a_sweep_of_the_missing_parameter_is_drawn_and_the_rest_is_said(servo, tmp_path, capsys):
    rc, out, err = _figures(capsys, [str(servo), "--model", "relay", "--sweep", "mu=1/1000:1/100", "--out",
                                     str(tmp_path)])
    assert rc == 0
    (fig,) = json.loads((tmp_path / "figures.json").read_text())
    assert fig["id"] == "fig:sweep-relay-mu"
    rows = fig["numbers"]["rows"]
    # k/(s(Ts+1)(mu s+1)) with the relay: HB frequency 1/sqrt(T mu) along the sweep (T = 1/2)
    assert [r["value"] for r in rows] == pytest.approx([0.001, (0.001 * 0.01) ** 0.5, 0.01], rel=1e-6)
    assert [r["hb_frequency"] for r in rows] == pytest.approx([(1 / (0.5 * r["value"])) ** 0.5 for r in rows])
    assert err == ("dsm figures: model relay: no Nyquist or orbit figure: parameter mu has no example value; "
                   "give example = ... in [symbols] or --set mu=... (dsm figures)\n")


@pytest.mark.parametrize("value, match", [
    ("q=1", "--set q=1: no parameter 'q' of the models relay"),
    ("mu=-1", "--set mu=-1: mu=-1 must be positive"),
    ("mu=abc", "--set mu=abc: 'abc' is not an exact decimal or rational"),
    ("mu", "--set 'mu': write NAME=VALUE"),
])
def test_a_bad_set_is_one_line_exit_2(servo, tmp_path, capsys, value, match):
    rc, out, err = _figures(capsys, [str(servo), "--model", "relay", "--set", value, "--out", str(tmp_path)])
    assert rc == 2 and err.count("\n") == 1 and match in err, err


def test_the_report_writes_the_other_figures_and_says_which_it_left_out(servo, tmp_path):
    from dsm_symbolic.outputs.paper import Paper
    from dsm_symbolic.outputs.report_paper import report_figures

    manifest, notes = report_figures(Paper(servo, servo.parent / "claims.toml"), tmp_path, points=3)
    assert [m["id"] for m in manifest] == ["fig:nyquist-plant"]
    assert _note("relay", "mu") in notes and _note("hyst", "mu") in notes


DECLARED = '''
[[figures]]
id = "fig:given"
kind = "nyquist"
models = [{ model = "smc", values = { tau = "1/10" } }]

[[figures]]
id = "fig:missing"
kind = "orbit"
models = ["smc"]

[[figures]]
id = "fig:swept"
kind = "sweep"
models = ["smc"]
over = "tau"
range = ["1/1000", "1/10"]
points = 2
'''


def test_a_declared_figure_needs_every_value_but_its_swept_one(tmp_path, capsys):
    tex = _copy(THIRD, tmp_path, TAU_LINE, 'tau = "positive"', DECLARED)
    rc, out, err = _figures(capsys, [str(tex), "--out", str(tmp_path / "fig")])
    assert rc == 0
    assert re.findall(r"model smc: no figure (\S+): parameter tau has no example value; "
                      r"give example = \.\.\. in \[symbols\]\n", err) == ["fig:missing"]
    made = [m["id"] for m in json.loads((tmp_path / "fig" / "figures.json").read_text())]
    assert made == ["fig:given", "fig:swept"]


def test_the_note_names_every_missing_parameter():
    from dsm_symbolic.outputs.unvalued import note

    assert note("lin", ["k", "T"], "no figures", hint=False) == (
        "model lin: no figures: parameters k, T have no example value; give example = ... in [symbols]")


def test_check_with_its_report_exits_as_the_check_and_writes_the_other_figures(servo, tmp_path, capsys):
    plain = cli.main(["check", str(servo), "--out", str(tmp_path / "plain.json"), "--quiet"])
    html = tmp_path / "r.html"
    rc = cli.main(["check", str(servo), "--out", str(tmp_path / "run.json"), "--report", str(html),
                   "--report-points", "3", "--quiet"])
    assert "Traceback" not in capsys.readouterr().err
    assert rc == plain
    page = html.read_text()
    assert _note("relay", "mu") in page and _note("hyst", "mu") in page
    made = [m["id"] for m in json.loads((tmp_path / "r-figures" / "figures.json").read_text())]
    assert made == ["fig:nyquist-plant"] and "<figure id='fig:nyquist-plant'>" in page
