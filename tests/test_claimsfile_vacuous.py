"""A claim whose assumptions contradict the declarations is not VERIFIED vacuously."""

import json

from dsm_symbolic.cli import main

PAPER = "\\begin{equation} \\frac{1}{\\tau} > 2\\tau . \\label{eq:x} \\end{equation}\n"
CLAIMS = """[symbols]
tau = "positive"

[[claims]]
id = "x"
kind = "statement"
at = "eq:x"
assume = ['%s']
"""


def _verdict(tmp_path, capsys, assume):
    (tmp_path / "p.tex").write_text(PAPER)
    (tmp_path / "p.claims.toml").write_text(CLAIMS % assume)
    main(["check", str(tmp_path / "p.tex"), "--json", "--no-timings"])
    (c,) = json.loads(capsys.readouterr().out)["claims"]
    return c["verdict"], c["why"]


def test_contradictory_assumptions_leave_the_claim_undecided(tmp_path, capsys):
    verdict, why = _verdict(tmp_path, capsys, r"\tau < 0")
    assert verdict == "UNDECIDED" and "vacuously" in why


def test_assumptions_with_points_decide_as_usual(tmp_path, capsys):
    assert _verdict(tmp_path, capsys, r"\tau < \frac{1}{2}")[0] == "VERIFIED"
    assert _verdict(tmp_path, capsys, r"\tau < 1")[0] == "REFUTED"
