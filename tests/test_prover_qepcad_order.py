"""Z3 and cvc5 run before QEPCAD B, which is run only where its answer can change the verdict:
a short budget where the two decided, its full limit where one verified and the other was
inconclusive, not at all where they disagree or neither decided.  The
soundness rules stand: no VERIFIED without two methods that verify, a disagreement UNDECIDED.

QEPCAD B is replaced here by a fake (slow, or with a forced answer), so these tests run the
same with or without it installed; Z3 and cvc5 are the real ones unless a test says otherwise."""

import time

import pytest
import sympy as sp

from dsm_symbolic.decision.prover import core
from dsm_symbolic.decision.prover.result import MethodResult
from dsm_symbolic.verdicts.registry import REFUTED, UNDECIDED, VERIFIED

x, y, z = sp.symbols("x y z", real=True)
#: true for all reals (three variables: the decision procedures, not exact and interval)
TRUE = x**2 + y**2 + z**2 >= x * y + y * z + z * x
#: false at x = y = z = 1
FALSE = x**2 + y**2 + z**2 > x * y + y * z + z * x


class FakeQepcad:
    """A QEPCAD B that records the deadline of each call and answers ``verdict``; ``slow``: it
    works until its deadline (at most 20 s) and then gives up, as a run that times out."""

    def __init__(self, verdict=UNDECIDED, slow=False):
        self.verdict, self.slow, self.calls = verdict, slow, []

    def __call__(self, problem, *, max_depth=None, deadline=None):
        t0 = time.perf_counter()
        self.calls.append((t0, deadline))
        if self.slow:
            end = min(deadline if deadline is not None else t0 + 20.0, t0 + 20.0)
            while time.perf_counter() < end:
                time.sleep(0.01)
            return MethodResult("qepcad", UNDECIDED, seconds=time.perf_counter() - t0,
                                reason="QEPCAD B reached its timeout")
        cert = {"counterexample_exists": True} if self.verdict == REFUTED else {}
        return MethodResult("qepcad", self.verdict, cert, reason=f"forced {self.verdict}")


def _forced(name, verdict):
    def run(problem, *, max_depth=None, deadline=None):
        return MethodResult(name, verdict, reason=f"forced {verdict}")
    return run


@pytest.fixture
def fake_qepcad(monkeypatch):
    """QEPCAD B among the default methods (whether or not it is installed), as a fake."""
    def install(**kw):
        fake = FakeQepcad(**kw)
        monkeypatch.setattr(core, "qe_methods", lambda: ("qepcad",) + core.PIP_QE_METHODS)
        monkeypatch.setitem(core.METHODS, "qepcad", fake)
        return fake
    return install


def test_a_slow_qepcad_is_stopped_once_z3_and_cvc5_verified(fake_qepcad):
    fake = fake_qepcad(slow=True)
    t0 = time.perf_counter()
    r = core.prove(TRUE)
    took = time.perf_counter() - t0
    assert r.verdict == VERIFIED, r.reason
    assert r.method == "z3+cvc5 (qepcad inconclusive)"
    assert "z3: unsat" in r.reason and "cvc5: unsat" in r.reason
    assert f"given {core.AGREED_QEPCAD_SECONDS:g} s once z3 and cvc5 had decided" in r.reason
    (start, deadline), = fake.calls
    assert deadline is not None and deadline - start <= core.AGREED_QEPCAD_SECONDS + 0.1
    assert took < core.AGREED_QEPCAD_SECONDS + 10  # not the fake's 20 s


def test_a_quick_qepcad_that_disagrees_still_makes_it_undecided(fake_qepcad):
    fake = fake_qepcad(verdict=REFUTED)
    r = core.prove(TRUE)
    assert len(fake.calls) == 1
    assert r.verdict == UNDECIDED and "methods disagree" in r.reason, r.reason


def test_a_quick_qepcad_that_agrees_is_one_of_three(fake_qepcad):
    fake_qepcad(verdict=VERIFIED)
    r = core.prove(TRUE)
    assert r.verdict == VERIFIED and r.method == "qepcad+z3+cvc5", r.method


def test_a_slow_qepcad_is_stopped_once_z3_and_cvc5_refuted_with_exact_counterexamples(fake_qepcad):
    fake = fake_qepcad(slow=True)
    r = core.prove(FALSE)
    assert r.verdict == REFUTED and r.method == "z3+cvc5", (r.method, r.reason)
    (start, deadline), = fake.calls
    assert deadline - start <= core.AGREED_QEPCAD_SECONDS + 0.1
    assert all(r.methods[m]["verdict"] == str(REFUTED) for m in ("z3", "cvc5"))
    assert r.counterexample and "re-checked exactly" in r.reason


def test_qepcad_gets_its_full_limit_where_it_can_make_the_second_verification(fake_qepcad, monkeypatch):
    fake = fake_qepcad(verdict=VERIFIED)
    monkeypatch.setitem(core.METHODS, "cvc5", _forced("cvc5", UNDECIDED))
    r = core.prove(TRUE)
    assert fake.calls[0][1] is None  # the caller set no timeout: QEPCAD B's own limit
    assert r.verdict == VERIFIED and r.method == "qepcad+z3 (cvc5 inconclusive)", r.method


def test_qepcad_is_not_run_where_neither_decided_and_the_verdict_stays_undecided(fake_qepcad, monkeypatch):
    fake = fake_qepcad(verdict=VERIFIED)
    monkeypatch.setitem(core.METHODS, "z3", _forced("z3", UNDECIDED))
    monkeypatch.setitem(core.METHODS, "cvc5", _forced("cvc5", UNDECIDED))
    r = core.prove(TRUE)
    assert fake.calls == [] and r.verdict == UNDECIDED


def test_a_disagreement_between_z3_and_cvc5_is_undecided_without_qepcad(fake_qepcad, monkeypatch):
    fake = fake_qepcad(verdict=VERIFIED)
    monkeypatch.setitem(core.METHODS, "cvc5", _forced("cvc5", VERIFIED))  # against z3's exact point
    r = core.prove(FALSE)
    assert fake.calls == []
    assert r.verdict == UNDECIDED and "methods disagree" in r.reason, r.reason


def test_methods_the_caller_names_all_run_to_their_limit(fake_qepcad):
    fake = fake_qepcad(verdict=UNDECIDED)
    r = core.prove(TRUE, methods=("qepcad", "z3", "cvc5"), timeout=30)
    (start, deadline), = fake.calls
    assert deadline - start > core.AGREED_QEPCAD_SECONDS + 10
    assert r.verdict == UNDECIDED and "needs every method" in r.reason, r.reason
