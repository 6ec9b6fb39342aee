"""The prover on the paper's near-tight claims and on false claims that fail only on tiny sets."""

from fractions import Fraction

import pytest
import sympy as sp

from proofs import symbols as S
from dsm_symbolic.decision.prover.core import prove

ft, K, tau = S.ftilde, S.K, S.tau
x = sp.Symbol("x", real=True)
third = sp.Rational(1, 3)
gap = sp.Rational(1, 10**9)
eps = sp.Rational(1, 10**12)

THEOREM2 = sp.Abs(2 * (ft - 1) / ((1 - 2 * ft) ** sp.Rational(1, 2) * (2 * ft**2 - 5 * ft + 2))) < 1

PAPER_TRUE = {
    "thm1_final": (2 * ft**2 - 5 * ft > 0, (ft < 0,)),
    "thm1_with_gains": (4 * K * tau / (sp.pi * (2 * ft**2 - 5 * ft + 2)) < 2 * K * tau / sp.pi, (ft < 0,)),
    "thm1_middle": (4 / (sp.pi * (2 * ft**2 - 5 * ft + 2)) < 2 / sp.pi, (ft < 0,)),
    "lars_inequality": (2 * ft**2 - 5 * ft + 2 > 2 * (1 - ft), (ft < 0,)),
    "thm2_final": (THEOREM2, (ft < 0,)),
    "sqrt_bound": (sp.sqrt(1 - 2 * ft) > 1, (ft < 0,)),
}


def _both(res):
    return {name: m["verdict"] for name, m in res.methods.items()}


@pytest.mark.parametrize("name", sorted(PAPER_TRUE))
def test_near_tight_paper_claims_are_verified_by_both_methods(name):
    statement, assumptions = PAPER_TRUE[name]
    res = prove(statement, assumptions)
    assert res.verdict == "VERIFIED", res.reason
    assert _both(res) == {"exact": "VERIFIED", "interval": "VERIFIED"}
    assert res.method == "exact+interval"
    assert res.counterexample is None


def test_theorem2_end_at_zero_is_closed_by_an_exact_local_argument():
    res = prove(*PAPER_TRUE["thm2_final"])
    ends = res.certificate["interval"]["ends_closed"]
    at_zero = [e for e in ends if e["variable"] == "ftilde" and e["at"] == "0"]
    assert at_zero, ends
    assert at_zero[0]["side"] == "left"
    assert at_zero[0]["order"] >= 1
    # few boxes: the end is closed, not approached by ever smaller boxes
    assert res.certificate["interval"]["boxes"] < 50


def test_theorem2_without_its_assumption_is_refuted_at_the_point_where_both_sides_meet():
    res = prove(THEOREM2)
    assert res.verdict == "REFUTED"
    assert res.counterexample == {"ftilde": "0"}


def test_a_root_pair_one_nanounit_apart_is_refuted_between_the_roots():
    res = prove((x - third) * (x - third - gap) > 0)
    assert res.verdict == "REFUTED"
    assert _both(res) == {"exact": "REFUTED", "interval": "REFUTED"}
    v = Fraction(res.counterexample["x"])
    assert Fraction(1, 3) <= v <= Fraction(1, 3) + Fraction(1, 10**9)


def test_the_root_pair_claim_outside_the_gap_is_verified():
    statement = (x - third) * (x - third - gap) > 0
    res = prove(statement, (sp.Or(x < third, x > third + gap),))
    assert res.verdict == "VERIFIED", res.reason
    assert _both(res) == {"exact": "VERIFIED", "interval": "VERIFIED"}


def test_a_perfect_square_perturbed_by_a_picounit_is_refuted_near_one_third():
    res = prove((x - third) ** 2 - eps >= 0)
    assert res.verdict == "REFUTED"
    assert _both(res) == {"exact": "REFUTED", "interval": "REFUTED"}
    v = Fraction(res.counterexample["x"])
    assert abs(v - Fraction(1, 3)) < Fraction(1, 10**6)


@pytest.mark.parametrize("domain", [
    (x >= third + sp.Rational(1, 10**6),),
    (sp.Abs(x - third) >= sp.Rational(1, 10**6),),
])
def test_the_perturbed_square_is_verified_where_it_is_true_with_tight_ends(domain):
    res = prove((x - third) ** 2 - eps >= 0, domain)
    assert res.verdict == "VERIFIED", res.reason
    assert _both(res) == {"exact": "VERIFIED", "interval": "VERIFIED"}


def test_the_unperturbed_square_is_verified():
    res = prove(sp.Ge((x - third) ** 2 + eps, 0, evaluate=False))
    assert res.verdict == "VERIFIED"


def test_a_counterexample_is_an_exact_rational_that_satisfies_the_assumptions():
    res = prove(2 * ft**2 - 5 * ft > 0, (ft < 3,))
    assert res.verdict == "REFUTED"
    v = Fraction(res.counterexample["ftilde"])
    assert v < 3 and 2 * v**2 - 5 * v <= 0


def test_a_claim_false_only_at_an_irrational_point_is_undecided_with_a_reason():
    res = prove(sp.Ne(x**2, 2))
    assert res.verdict == "UNDECIDED"
    assert "irrational" in res.methods["exact"]["reason"]
