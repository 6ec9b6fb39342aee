"""A ``[loop]`` model given as a transfer function (no ``C_x``) names no output ``x``: the model
file then takes ``C_x = C``, so an "amplitude of x" computed on it is sigma's.  The outputs give
none for it (the table's row loops, the figures' numbers), and a declared figure of ``x`` on it
is a one-line error; an ``[smc]`` model, whose ``x`` is the plant's output, keeps its ``x``."""

import json
import shutil
from pathlib import Path

import pytest

from dsm_symbolic import cli

ROOT = Path(__file__).resolve().parents[1]
SERVO = ROOT / "examples/papers/servo_relay/paper.tex"     # [loop] transfer functions only
THIRD = ROOT / "examples/papers/smc_third_order/paper.tex"  # an [smc] model


def _table(capsys, tex, tmp_path):
    rc = cli.main(["table", str(tex), "--out", str(tmp_path / "t.json"), "--quiet"])
    assert rc == 0
    capsys.readouterr()
    doc = json.loads((tmp_path / "t.json").read_text())
    from dsm_symbolic.outputs.paper_table import render_text

    return doc, [n for t in doc["tables"] for r in t["rows"] for n in r["numbers"]], render_text(doc)


def test_the_table_gives_no_x_for_a_transfer_function_loop(capsys, tmp_path):
    doc, numbers, text = _table(capsys, SERVO, tmp_path)
    assert {n["model"] for n in numbers} == {"relay", "hyst"} and len(numbers) == 4
    for n in numbers:
        assert n["defines_x"] is False
        assert n["hb"]["amplitude_sigma"] > 0 and n["hb"]["amplitude_x"] is None
        assert n["orbit"]["amplitude_sigma"] > 0 and n["orbit"]["amplitude_x"] is None
    loops = [line for line in text.splitlines() if line.startswith("    mu=")]
    assert len(loops) == 4 and all("sigma" in line and ", x " not in line for line in loops), loops


def test_the_table_keeps_x_for_an_smc_loop(capsys, tmp_path):
    doc, numbers, text = _table(capsys, THIRD, tmp_path)
    assert numbers and all(n["defines_x"] is True and n["hb"]["amplitude_x"] > 0 for n in numbers)
    assert all(", x " in line for line in text.splitlines() if line.startswith("    tau="))


def test_the_sweep_numbers_give_no_x_for_a_transfer_function_loop(capsys, tmp_path):
    rc = cli.main(["figures", str(SERVO), "--model", "relay", "--only", "fig:sweep-relay-mu", "--points", "2",
                   "--out", str(tmp_path), "--format", "png", "--json"])
    assert rc == 0
    (fig,) = json.loads(capsys.readouterr().out)
    rows = fig["numbers"]["rows"]
    assert len(rows) == 2 and all(r["hb_amplitude"] > 0 for r in rows)
    assert all(r["hb_amplitude_x"] is None and r["orbit_amplitude_x"] is None for r in rows), rows


def test_a_declared_figure_of_x_on_a_transfer_function_loop_is_one_line(capsys, tmp_path):
    shutil.copytree(SERVO.parent, tmp_path, dirs_exist_ok=True)
    claims = tmp_path / "claims.toml"
    claims.write_text(claims.read_text() + '\n[[figures]]\nkind = "orbit"\nmodels = ["relay"]\noutputs = ["x"]\n')
    assert cli.main(["figures", str(tmp_path / "paper.tex"), "--out", str(tmp_path / "fig")]) == 2
    err = capsys.readouterr().err
    assert err == "dsm figures: error: figures[0].outputs: model relay defines no output x (its [loop] gives no C_x)\n"


def test_dsm_analyze_gives_no_x_for_a_loop_without_c_x(capsys):
    """The textbook relay loop gives no C_x: analyze prints no a_x nor max|x| (they were sigma's
    numbers again) and says why; a model with a plant output keeps them."""
    from dsm_symbolic import cli

    root = Path(__file__).resolve().parents[1] / "examples"
    assert cli.main(["analyze", str(root / "textbook_relay.toml")]) in (0, None)
    out = capsys.readouterr().out
    assert "a_x =" not in out and "max|x|" not in out
    assert "no plant output x" in out
    assert cli.main(["analyze", str(root / "paper_ssm.toml")]) in (0, None)
    out = capsys.readouterr().out
    assert "a_x =" in out and "no plant output x" not in out
    # and the JSON holds no number for it either
    assert cli.main(["hb", str(root / "textbook_relay.toml"), "--json"]) in (0, None)
    (hb,) = json.loads(capsys.readouterr().out)["hb"]
    assert hb["amplitude_x"] is None and hb["amplitude_x_exact"] is None and hb["amplitude"] > 0
