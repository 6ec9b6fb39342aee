"""An inconclusive default method (the interval method's box budget exhausted) does not block a
VERIFIED that two independent methods give: the decision procedures confirm it.  A false
statement is never VERIFIED, a refutation by the confirming procedure against a verifying
method is a disagreement (UNDECIDED), and methods the caller names must all verify."""

import pytest
import sympy as sp

from dsm_symbolic.decision.prover import core
from dsm_symbolic.decision.prover.result import MethodResult
from dsm_symbolic.verdicts.registry import REFUTED, UNDECIDED, VERIFIED

A, D, c = sp.symbols("A Delta c", positive=True)
#: a dead-zone relay's describing function: its maximum over A > Delta is at A = sqrt(2) Delta
F = 4 * c / (sp.pi * A) * sp.sqrt(1 - D**2 / A**2)
ARGMAX = F.subs(A, sp.sqrt(2) * D) - F >= 0


def test_a_true_statement_the_interval_method_leaves_open_is_verified_by_exact_and_z3():
    r = core.prove(ARGMAX, [A > D])
    assert r.verdict == VERIFIED, r.reason
    assert r.method.startswith("exact+z3") and "interval inconclusive" in r.method
    assert r.methods["interval"]["verdict"] == str(UNDECIDED)  # what was tolerated
    assert "two independent methods verified it" in r.reason


def test_methods_the_caller_names_must_all_verify():
    r = core.prove(ARGMAX, [A > D], methods=("exact", "interval"))
    assert r.verdict == UNDECIDED and "needs every method" in r.reason


def _fake(verdict):
    def run(problem, *, max_depth=None, deadline=None):
        return MethodResult("fake", verdict, reason=f"forced {verdict}")
    return run


@pytest.fixture
def exact_says_verified(monkeypatch):
    """The exact method made to answer VERIFIED, the interval method UNDECIDED, whatever the
    statement: what the combination does with the decision procedures' answers alone."""
    monkeypatch.setitem(core.METHODS, "exact", _fake(VERIFIED))
    monkeypatch.setitem(core.METHODS, "interval", _fake(UNDECIDED))


def test_a_false_statement_is_never_verified_and_a_disagreement_is_undecided(exact_says_verified):
    x = sp.Symbol("x", positive=True)
    r = core.prove(x**2 > 2, [x < 3])  # false at x = 1: z3 refutes against "exact"
    assert r.verdict == UNDECIDED and "methods disagree" in r.reason, r.reason
    assert r.methods["z3"]["verdict"] == str(REFUTED)


def test_one_verifying_method_with_no_confirmation_stays_undecided(exact_says_verified, monkeypatch):
    monkeypatch.setitem(core.METHODS, "z3", _fake(UNDECIDED))
    monkeypatch.setitem(core.METHODS, "cvc5", _fake(UNDECIDED))
    x = sp.Symbol("x", positive=True)
    r = core.prove(x**2 + 1 > 0, [x < 3])
    assert r.verdict == UNDECIDED, r.reason


def test_the_confirmation_is_cvc5_when_z3_is_inconclusive(exact_says_verified, monkeypatch):
    monkeypatch.setitem(core.METHODS, "z3", _fake(UNDECIDED))
    x = sp.Symbol("x", positive=True)
    r = core.prove(x**2 + 1 > x, [x < 3])
    assert r.verdict == VERIFIED and r.method.startswith("exact+cvc5"), (r.method, r.reason)
