"""An inequality between two positive sides with radicals, left open by the prover, is decided
between their squares (``\\Omega^\\star > \\Omega_0`` with ``\\Omega_0 = 1/\\sqrt{T\\varepsilon}``);
a method that gives no answer says what ran out on what, and which methods did agree."""

from types import SimpleNamespace

import pytest
import sympy as sp

from dsm_symbolic.decision.prover.core import _combine
from dsm_symbolic.decision.prover.qepcad import _no_answer
from dsm_symbolic.decision.prover.result import MethodResult
from dsm_symbolic.reading.claimsfile.compiled import squared_sides
from dsm_symbolic.verdicts.registry import UNDECIDED, VERIFIED

T, e, a, b = sp.symbols("T e a b", positive=True)
#: the larger root of a T e w^2 - b (T + e) w - a = 0, and the root of b = 0
BIG = (b * (T + e) + sp.sqrt(b**2 * (T + e)**2 + 4 * a**2 * T * e)) / (2 * a * T * e)
SMALL = 1 / sp.sqrt(T * e)


@pytest.mark.parametrize("st, verdict", [
    (sp.StrictGreaterThan(BIG, SMALL), "VERIFIED"),
    (sp.StrictLessThan(SMALL, BIG), "VERIFIED"),              # the same, written the other way
    (sp.StrictGreaterThan(BIG, 2 * SMALL), "REFUTED"),        # a false edit
    (sp.GreaterThan(SMALL, BIG), "REFUTED"),
])
def test_squares_decide_the_inequality(st, verdict):
    out = squared_sides(st, ())
    assert out is not None and out.verdict.value == verdict
    assert "squares of its sides" in out.method
    assert out.derived == st  # the statement decided is the printed one
    if verdict == "REFUTED":
        point = {s: sp.Rational(out.counterexample[s.name]) for s in (T, e, a, b)}
        assert st.xreplace(point) == sp.false  # the point refutes the statement itself


@pytest.mark.parametrize("st", [
    sp.StrictGreaterThan(BIG - 2 * SMALL, 0),   # a side of unknown sign: squaring would not be sound
    sp.StrictGreaterThan(a + b, a),             # no radical: nothing to gain
    sp.Eq(BIG, SMALL),
])
def test_squares_only_where_they_keep_the_truth(st):
    assert squared_sides(st, ()) is None


def test_a_timeout_says_what_ran_out_on_what():
    pf = SimpleNamespace(names=["Tm", "alpha", "r1"], kinds={"Tm": "variable", "alpha": "variable",
                                                             "r1": "radical"})
    why = _no_answer(pf, "timeout", "", 60.2)
    assert why.startswith("QEPCAD B reached its timeout after 60 s on a sentence in 3 variables (Tm, alpha, r1; 1 of them radicals) (each decision procedure has its own limit")
    assert "no output" in _no_answer(pf, "error", " ", 1.0)


def test_undecided_names_the_methods_that_agreed():
    results = {"qepcad": MethodResult("qepcad", UNDECIDED, reason="QEPCAD B reached its timeout"),
               "z3": MethodResult("z3", VERIFIED, reason="unsat"),
               "cvc5": MethodResult("cvc5", VERIFIED, reason="unsat")}
    verdict, _, reason, _ = _combine(results, {})
    assert verdict == UNDECIDED
    assert reason.startswith("qepcad: QEPCAD B reached its timeout")
    assert "z3 and cvc5 VERIFIED it" in reason


SQ_PAPER = r"""
\documentclass{article}
\begin{document}
The larger root exceeds the other one:
\begin{equation}
  \frac{b(T + e) + \sqrt{b^2 (T + e)^2 + 4 a^2 T e}}{2 a T e} > \frac{1}{\sqrt{T e}} \label{eq:big}
\end{equation}
\end{document}
"""
SQ_HEAD = """
[symbols]
T = "positive"
e = "positive"
a = "positive"
b = "positive"
"""


@pytest.mark.parametrize("printed, verdict", [(r"\frac{1}{\sqrt{T e}}", "VERIFIED"),
                                              (r"\frac{1}{\sqrt{e}\sqrt{T}}", "VERIFIED"),  # the same side
                                              (r"\frac{2}{\sqrt{T e}}", "REFUTED")])
def test_a_statement_with_radicals_goes_to_the_prover_squared_first(tmp_path, monkeypatch, printed, verdict):
    """The squares first: the decision procedures never see the radical the squares clear (QEPCAD
    B can spend its whole time limit on it), and the verdict is the statement's."""
    from dsm_symbolic.decision.prover import core
    from tests._claimsfile import run_paper

    asked = []
    real = core.prove

    def prove(statement, *args, **kw):
        asked.append(statement)
        return real(statement, *args, **kw)

    monkeypatch.setattr(core, "prove", prove)
    claims = '[[claims]]\nid = "big"\nkind = "statement"\nat = "eq:big"\nexpected = "%s"\nreason = "r"\n' % verdict
    out = run_paper(tmp_path, SQ_PAPER.replace(r"\frac{1}{\sqrt{T e}}", printed), SQ_HEAD, claims)["big"]
    assert str(out.verdict) == verdict and "squares of its sides" in out.outcome.method
    # what reached the prover is the squares' inequality: the radical sqrt(T e) is gone
    assert asked and not any(p.base == T * e and not p.exp.is_Integer for st in asked for p in st.atoms(sp.Pow))


def test_positive_by_form_alone():
    from dsm_symbolic.reading.claimsfile.compiled import _plainly_positive

    x = sp.Symbol("x", real=True)
    assert _plainly_positive(BIG) and _plainly_positive(SMALL) and _plainly_positive(sp.pi * a / 3)
    assert not _plainly_positive(BIG - SMALL)       # positive or not, its form does not say
    assert not _plainly_positive(x**2 + 1)          # x of either sign: not by form
    assert not _plainly_positive(-a) and not _plainly_positive(sp.Integer(0))
