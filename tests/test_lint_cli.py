"""dsm lint on the command line: table, --json, exit codes 0 / 1 / 2."""

from __future__ import annotations

import json
from pathlib import Path

from dsm_symbolic.cli import main

DATA = Path(__file__).parent / "data" / "lint"


def test_a_refuted_step_exits_1_and_is_in_the_table(capsys):
    assert main(["lint", str(DATA / "wrong_factor.tex")]) == 1
    out = capsys.readouterr().out
    assert "REFUTED" in out and "eq:gain" in out and "2 REFUTED" in out


def test_nothing_refuted_exits_0(capsys):
    assert main(["lint", str(DATA / "unknown_notation.tex")]) == 0
    assert "0 REFUTED" in capsys.readouterr().out


def test_json_output_has_sorted_keys_and_every_step(capsys):
    assert main(["lint", str(DATA / "wrong_factor.tex"), "--json"]) == 1
    text = capsys.readouterr().out
    data = json.loads(text)
    assert data["counts"] == {"NOT-CHECKABLE": 7, "REFUTED": 2, "VERIFIED": 6}
    assert text == json.dumps(data, indent=1, sort_keys=True) + "\n"
    assert {s["verdict"] for s in data["steps"]} == {"VERIFIED", "REFUTED", "NOT-CHECKABLE"}


def test_a_missing_file_is_one_line_and_exit_2(capsys, tmp_path):
    assert main(["lint", str(tmp_path / "missing.tex")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "missing.tex" in err and err.startswith("dsm lint: error:")


def test_a_binary_file_is_one_line_and_exit_2(capsys, tmp_path):
    f = tmp_path / "bin.tex"
    f.write_bytes(b"\\begin{document}\x00\x01\\end{document}")
    assert main(["lint", str(f)]) == 2
    assert capsys.readouterr().err.count("\n") == 1
