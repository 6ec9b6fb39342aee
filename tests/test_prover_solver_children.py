"""The solvers' forked children: each solver starts once per process, before the first child is
forked (the children's answers are what a fresh solver gives); the queries of one decision run
in one child, stopped at the decision's hard limit."""

import sympy as sp

from dsm_symbolic.decision.prover import nra, qe
from dsm_symbolic.decision.prover.cvc5nra import Cvc5Session
from dsm_symbolic.decision.prover.frontend import build_problem
from dsm_symbolic.decision.prover.z3nlsat import Z3Session

x, y, z = sp.symbols("x y z", real=True)


def test_each_solver_starts_once_per_process_and_still_decides(monkeypatch):
    calls = []
    monkeypatch.setattr(nra, "_WARM", set())
    for cls in (Z3Session, Cvc5Session):
        real = cls.warm_up
        monkeypatch.setattr(cls, "warm_up", staticmethod(lambda real=real, cls=cls: (calls.append(cls), real())))
    true = build_problem(x**2 + y**2 + z**2 >= x * y + y * z + z * x, (), max_variables=None)
    false = build_problem(x * y * z < 1, (x > 0,), max_variables=None)
    for _ in range(2):
        assert qe.run_z3_method(true).verdict == "VERIFIED"
        assert qe.run_cvc5_method(true).verdict == "VERIFIED"
        r = qe.run_z3_method(false)
        assert r.verdict == "REFUTED" and r.point[x] * r.point[y] * r.point[z] >= 1
        assert qe.run_cvc5_method(false).verdict == "REFUTED"
    assert calls == [Z3Session, Cvc5Session]


def _pf(statement, assumptions=()):
    from dsm_symbolic.decision.prover.polyform import ENCLOSURE_DIGITS

    return qe.polyform_of(build_problem(statement, assumptions, max_variables=None), ENCLOSURE_DIGITS[0])


def test_the_queries_of_one_decision_run_in_one_child(monkeypatch):
    from dsm_symbolic.decision.prover import isolated

    calls = []
    real = isolated.call
    monkeypatch.setattr(isolated, "call", lambda fn, limit: (calls.append(limit), real(fn, limit))[1])
    # a denominator: a definedness condition, so the decision asks more than one query
    pf = _pf(x / (x * y - z) + sp.sqrt(z**2 + 1) > 0, (x * y > z, x > 0))
    got = nra.decide(Z3Session, pf, timeout=20)
    assert got["verdict"] == "VERIFIED" and len(calls) == 1
    assert calls[0] == nra.HARD_FACTOR * 20 + nra.HARD_MARGIN
    wrong = nra.decide(Cvc5Session, _pf(x / (x * y - z) > 0, (x > 0,)), timeout=20)
    assert wrong["verdict"] in ("REFUTED", "UNDEFINED") and len(calls) == 2


def test_a_decision_past_its_hard_limit_is_unknown(monkeypatch):
    import time

    def stuck(*args):
        time.sleep(30)

    monkeypatch.setattr(nra, "_check", stuck)
    monkeypatch.setattr(nra, "HARD_MARGIN", 0.5)
    t0 = time.perf_counter()
    got = nra.decide(Z3Session, _pf(x * y * z < 1, (x > 0,)), timeout=0.2)
    assert got["verdict"] == "UNKNOWN" and "hard limit" in got["reason"]
    assert time.perf_counter() - t0 < 10
