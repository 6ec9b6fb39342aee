"""Each solver starts once per process, before the first child of ``nra.check`` is forked, and
the children's answers are what a fresh solver gives."""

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
