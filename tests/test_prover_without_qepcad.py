"""The prover and the main job with QEPCAD B (and every other Debian tool) hidden from PATH.

Z3's nlsat and cvc5's cylindrical algebraic coverings come from the project's own dependencies;
together they are the two independent methods that must agree beyond two variables, so
``make proofs`` decides every claim on a machine with python3 and make only.
"""

import json
import os
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest
import sympy as sp

from dsm_symbolic.errors import ProverError
from dsm_symbolic.decision.prover.core import prove
from dsm_symbolic.decision.prover.core import qe_methods

ROOT = Path(__file__).resolve().parents[1]
x, y, z = sp.symbols("x y z", real=True)


@pytest.fixture
def no_tools(tmp_path, monkeypatch):
    """PATH names one empty directory: no qepcad, coqc, pdflatex or chromium."""
    empty = tmp_path / "empty-path"
    empty.mkdir()
    monkeypatch.setenv("PATH", str(empty))
    return str(empty)


def test_without_qepcad_the_default_procedures_are_z3_and_cvc5(no_tools):
    assert qe_methods() == ("z3", "cvc5")


@pytest.mark.parametrize("statement, assumptions, verdict", [
    (x**2 + y**2 + z**2 >= x * y + y * z + z * x, (), "VERIFIED"),
    (x**2 + y**2 + z**2 >= x * y + y * z + 2 * z * x, (), "REFUTED"),
    (x * y * z <= 1, (x**2 + y**2 + z**2 <= 3,), "VERIFIED"),  # AM-GM on the ball, tight at (1, 1, 1)
    (x * y * z < 1, (x**2 + y**2 + z**2 <= 3,), "REFUTED"),
    (sp.sqrt(x) + y**2 + z**2 > -1, (), "UNDECIDED"),  # undefined for x < 0
    (sp.Abs(x - y) + sp.Abs(y - z) >= sp.Abs(x - z), (), "VERIFIED"),
    (1 / (x - y) + z**2 > -100, (), "REFUTED"),
    (sp.cbrt(x * y * z) <= (x + y + z) / 3, (x > 0, y > 0, z > 0), "VERIFIED"),
    (sp.Ne(x**2 + y**2 + z**2, 3), (), "REFUTED"),  # first models are algebraic; a rational one is found
])
def test_z3_and_cvc5_decide_three_variables_without_qepcad(no_tools, statement, assumptions, verdict):
    res = prove(statement, assumptions)
    assert res.verdict == verdict, res.reason
    assert res.method == "z3+cvc5"
    assert set(res.methods) == {"z3", "cvc5"}
    if verdict == "REFUTED":
        pt = {s: sp.Rational(res.counterexample[s.name]) for s in (x, y, z) if s.name in res.counterexample}
        assert all(h.xreplace(pt) == sp.true for h in assumptions)
        assert statement.xreplace(pt) == sp.false


@pytest.mark.parametrize("statement, assumptions, verdict", [
    (x**2 + y**2 + z**2 >= x * y + y * z + z * x, (), "VERIFIED"),
    (x**3 + y**3 + z**3 >= 3 * x * y * z, (x > 0, y > 0, z > 0), "VERIFIED"),
    (x**3 + y**3 + z**3 > 3 * x * y * z, (x > 0, y > 0, z > 0), "REFUTED"),  # equal where x = y = z
    (sp.Max(x, y, z) > (x + y + z) / 3, (), "REFUTED"),
    (x / (x**2 + y**2 + z**2 + 1) <= sp.Rational(1, 2), (), "VERIFIED"),
])
def test_cvc5_alone_decides_as_the_statement_says(no_tools, statement, assumptions, verdict):
    res = prove(statement, assumptions, methods=("cvc5",))
    assert res.verdict == verdict, res.reason
    assert res.methods["cvc5"]["certificate"]["answer"] == ("unsat" if verdict == "VERIFIED" else "sat")


def test_the_paper_prover_calls_get_the_same_verdicts_through_z3_and_cvc5(no_tools):
    from dsm_symbolic.decision.prover.replay import paper_prover_calls

    calls = paper_prover_calls(ROOT / "proofs" / "paper" / "paper.tex")
    assert len(calls) >= 25
    for call in calls:
        res = prove(call.statement, call.assumptions, methods=("z3", "cvc5"))
        assert str(res.verdict) == call.verdict, (call.claim, call.statement, res.reason)


def test_methods_that_disagree_give_undecided_without_qepcad(no_tools, monkeypatch):
    from dsm_symbolic.decision.prover import core
    from dsm_symbolic.verdicts.registry import VERIFIED
    from dsm_symbolic.decision.prover.result import MethodResult

    # false at the origin: cvc5 refutes it, a z3 that says VERIFIED must not carry the verdict
    monkeypatch.setitem(core.METHODS, "z3", lambda p, **kw: MethodResult("z3", VERIFIED, {}))
    res = prove(x**2 + y**2 + z**2 > 0)
    assert res.verdict == "UNDECIDED" and "disagree" in res.reason


def test_a_cvc5_unknown_gives_undecided(no_tools, monkeypatch):
    from dsm_symbolic.decision.prover import cvc5nra

    monkeypatch.setattr(cvc5nra.Cvc5Session, "check", lambda self: "unknown")
    res = prove(x**2 + y**2 + z**2 >= x * y + y * z + z * x)
    assert res.verdict == "UNDECIDED"
    assert res.methods["cvc5"]["verdict"] == "UNDECIDED" and res.methods["z3"]["verdict"] == "VERIFIED"


def test_cvc5_missing_is_one_line_naming_the_pip_package(monkeypatch):
    monkeypatch.setitem(sys.modules, "cvc5", None)  # import cvc5 raises ImportError
    with pytest.raises(ProverError) as exc:
        prove(x**2 + y**2 + z**2 >= 0, methods=("cvc5",))
    msg = str(exc.value)
    assert "cvc5" in msg and "pip install" in msg and "\n" not in msg


def test_an_algebraic_model_value_is_narrowed_to_the_root_it_isolates():
    from dsm_symbolic.decision.prover import cvc5nra, logic as L
    from dsm_symbolic.decision.prover.frontend import build_problem
    from dsm_symbolic.decision.prover.polyform import polynomial_form

    # x^3 = 2 has the one real root 2^(1/3), irrational: cvc5 gives it as an algebraic number
    pf = polynomial_form(build_problem(sp.Ne(x**3, 2), (), max_variables=None), 6)
    answer, model = cvc5nra.check(pf, L.NOT(pf.statement))
    assert answer == "sat" and model["exact"] is False
    v = model["values"]["x"]
    # |v - 2^(1/3)| < 2^-90: v^3 - 2 is within 3 * 1.3^2 * 2^-90 of 0
    assert abs(v**3 - 2) < Fraction(1, 2**88)


def test_make_proofs_decides_every_claim_with_no_debian_tool_on_path(tmp_path):
    empty = tmp_path / "empty-path"
    empty.mkdir()
    env = {k: v for k, v in os.environ.items() if k != "PATH"}
    env["PATH"] = str(empty)
    out = tmp_path / "proofs.json"
    run = subprocess.run([sys.executable, "-m", "dsm_symbolic.cli", "check", "proofs/paper/paper.tex", "--out", str(out), "--no-timings"],
                         cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    assert "75/75 as expected" in run.stdout
    claims = json.loads(out.read_text())["claims"]
    methods = {c["id"]: c["method"] for c in claims}
    assert not any("qepcad" in m for m in methods.values())
    assert methods["dsm:routh-hurwitz"] == "prover: z3+cvc5"
