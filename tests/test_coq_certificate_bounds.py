"""The certificate search of the Coq export is bounded: a problem whose multipliers or linear
program would be too large gets no certificate (the lemma tries the tactics alone), instead of
minutes of products and an allocation of terabytes (a reviewer's argmin of a quartic)."""

import sympy as sp

from dsm_symbolic.outputs.coq import algebra as A

x, y = sp.symbols("x y", real=True)
#: x > 0, y > 0 => x + y > 0: a certificate of degree 1 exists
GENS = [(x, True), (y, True), (-(x + y), False)]


def test_a_small_problem_still_gets_its_certificate():
    assert A.find_certificate(GENS, []) is not None


def test_too_many_multipliers_is_no_certificate(monkeypatch):
    monkeypatch.setattr(A, "MAX_MULTIPLIERS", 0)
    assert A.find_certificate(GENS, [x - y]) is None
    monkeypatch.undo()
    assert A.find_certificate(GENS, [x - y]) is not None


def test_too_large_a_linear_program_is_no_certificate(monkeypatch):
    monkeypatch.setattr(A, "MAX_LP_ENTRIES", 1)
    assert A.find_certificate(GENS, []) is None
