"""Connectives, |.|, square roots, two variables, identities, reductions and soundness guards."""

from fractions import Fraction

import pytest
import sympy as sp

from proofs import symbols as S
from dsm_symbolic.decision.prover import core
from dsm_symbolic.decision.prover.core import prove
from dsm_symbolic.decision.prover.result import MethodResult

ft, gt, al, K, tau, h, l = S.ftilde, S.gtilde, S.alpha, S.K, S.tau, S.h, S.l
x, y = sp.symbols("x y", real=True)


def _verdicts(res):
    return {name: m["verdict"] for name, m in res.methods.items()}


# ----------------------------------------------------------------------------- connectives


def test_an_equivalence_under_substituted_parameters_is_verified():
    res = prove(sp.Equivalent(ft + gt < 0, ft - gt * h / l < 0), (sp.Eq(h, -1), sp.Eq(l, 1)))
    assert res.verdict == "VERIFIED"
    kinds = [r["kind"] for r in res.reductions]
    assert kinds.count("substitute") == 2


def test_an_equivalence_that_fails_for_some_sign_is_refuted():
    res = prove(sp.Equivalent(x * y < 0, x < 0), (y > -1,))
    assert res.verdict == "REFUTED"
    assert _verdicts(res) == {"exact": "REFUTED", "interval": "REFUTED"}


def test_the_scaling_equivalence_with_a_positive_time_constant_is_verified():
    res = prove(sp.Equivalent(x * tau < 0, x < 0))
    assert res.verdict == "VERIFIED"
    assert "tau" not in res.variables


def test_the_stability_condition_does_not_imply_the_magnitude_condition():
    res = prove(sp.Implies(ft + gt < 0, sp.Abs(gt) < sp.Abs(ft)), (ft < 0,))
    assert res.verdict == "REFUTED"
    assert _verdicts(res) == {"exact": "REFUTED", "interval": "REFUTED"}
    f, g = Fraction(res.counterexample["ftilde"]), Fraction(res.counterexample["gtilde"])
    assert f < 0 and f + g < 0 and not abs(g) < abs(f)


def test_the_magnitude_condition_implies_the_stability_condition():
    res = prove(sp.Implies(sp.Abs(gt) < sp.Abs(ft), ft + gt < 0), (ft < 0,))
    assert res.verdict == "VERIFIED"
    assert _verdicts(res) == {"exact": "VERIFIED", "interval": "VERIFIED"}


def test_or_of_complementary_relations_is_verified_although_the_factor_changes_sign():
    res = prove(sp.Or(x**3 - x > 0, x**3 - x <= 0))
    assert res.verdict == "VERIFIED"
    assert _verdicts(res) == {"exact": "VERIFIED", "interval": "VERIFIED"}


# ----------------------------------------------------------------------------- |.| and roots


def test_abs_is_split_into_cases_when_its_sign_is_not_fixed():
    res = prove(sp.Abs(x - 1) + sp.Abs(x + 1) >= 2)
    assert res.verdict == "VERIFIED"
    assert _verdicts(res) == {"exact": "VERIFIED", "interval": "VERIFIED"}
    res = prove(sp.Abs(x - 1) + sp.Abs(x + 1) > 2)
    assert res.verdict == "REFUTED"
    assert abs(Fraction(res.counterexample["x"])) <= 1


def test_abs_with_a_fixed_sign_is_removed_by_a_recorded_reduction():
    res = prove(sp.Abs(ft - 1) > 1, (ft < 0,))
    assert res.verdict == "VERIFIED"
    red = [r for r in res.reductions if r["kind"] == "abs-sign-definite"]
    assert red and red[0]["side_conditions"]


def test_sqrt_with_its_side_condition_is_decided_by_both_methods():
    res = prove(sp.sqrt(x) < (x + 1) / 2 + sp.Rational(1, 100), (x >= 0,))
    assert res.verdict == "VERIFIED"
    assert _verdicts(res) == {"exact": "VERIFIED", "interval": "VERIFIED"}
    res = prove(sp.sqrt(x) <= (x + 1) / 2, (x >= 0,))  # AM-GM, tight at x = 1
    assert res.verdict == "VERIFIED", res.reason
    res = prove(sp.sqrt(x) < (x + 1) / 2, (x >= 0,))
    assert res.verdict == "REFUTED"
    assert res.counterexample == {"x": "1"}


def test_nested_roots_are_eliminated_by_the_exact_method():
    res = prove(sp.sqrt(1 + sp.sqrt(x)) < 1 + sp.sqrt(x) / 2 + sp.Rational(1, 1000), (x >= 0,))
    assert _verdicts(res)["exact"] == "VERIFIED"


def test_a_root_of_a_possibly_negative_radicand_is_not_verified():
    res = prove(sp.sqrt(x) >= 0)
    assert res.verdict == "UNDECIDED"
    assert "undefined" in res.reason


def test_a_division_by_a_vanishing_denominator_is_not_verified():
    res = prove(1 / x**2 > 0)
    assert res.verdict == "UNDECIDED"


# ----------------------------------------------------------------------------- two variables


def test_the_finite_alpha_positivity_claim_is_verified_in_two_variables():
    res = prove(2 * (1 - ft) ** 2 - al * ft > 0, (ft < 0, al > 0, al < 1))
    assert res.verdict == "VERIFIED"
    assert _verdicts(res) == {"exact": "VERIFIED", "interval": "VERIFIED"}
    assert set(res.variables) == {"alpha", "ftilde"}


def test_a_two_variable_claim_false_on_a_curve_is_refuted_at_a_rational_point_of_it():
    res = prove(sp.Ne(x**2 + y**2, 2))
    assert res.verdict == "REFUTED"
    assert _verdicts(res) == {"exact": "REFUTED", "interval": "REFUTED"}
    a, b = Fraction(res.counterexample["x"]), Fraction(res.counterexample["y"])
    assert a * a + b * b == 2


def test_an_algebraic_critical_value_is_handled_exactly():
    # the projection has the irrational roots +-sqrt(2); the fibres above them are decided
    # with Sturm sequences over Q(sqrt 2)
    res = prove(sp.Implies(x**2 + y**2 < 2, x * y < 1 + sp.Rational(1, 100)))
    assert _verdicts(res)["exact"] == "VERIFIED"
    xc = res.certificate["exact"]["x_cells"]
    assert any(c["kind"] == "root" and "interval" in c for c in xc)


# ----------------------------------------------------------------------------- identities


def test_an_identity_rests_on_the_exact_method_and_says_so():
    e = sp.Eq(sp.sqrt(3 + 2 * sp.sqrt(2)) * x, (1 + sp.sqrt(2)) * x)
    res = prove(e)
    assert res.verdict == "VERIFIED"
    assert res.methods["interval"]["verdict"] == "NOT-APPLICABLE"
    assert "not applicable" in res.method


def test_a_false_identity_is_refuted():
    res = prove(sp.Eq((x + 1) ** 2, x**2 + 1))
    assert res.verdict == "REFUTED"


# ----------------------------------------------------------------------------- reductions


def test_positive_parameters_and_pi_are_dropped_with_their_side_conditions():
    res = prove(4 * K * tau / (sp.pi * (2 * ft**2 - 5 * ft + 2)) < 2 * K * tau / sp.pi, (ft < 0,))
    assert res.variables == ["ftilde"]
    red = [r for r in res.reduction_exprs if r[0] == "sign-definite-factors"]
    assert red
    kind, src, dst, side = red[0]
    assert isinstance(dst, sp.core.relational.Relational)
    assert dst.free_symbols == {ft}
    assert any(c.lhs == sp.pi for c in side)
    elim = [r for r in res.reductions if r["kind"] == "eliminate-parameters"]
    assert elim and "K" in elim[0]["from"] and "tau" in elim[0]["from"]


def test_a_counterexample_names_every_original_symbol_and_satisfies_their_declarations():
    res = prove(K * (ft - 1) > 0, (ft < 3,))
    assert res.verdict == "REFUTED"
    assert set(res.counterexample) == {"K", "ftilde"}
    assert Fraction(res.counterexample["K"]) > 0


def test_symbol_declarations_count_as_assumptions():
    neg = sp.Symbol("fneg", negative=True)
    res = prove(sp.StrictGreaterThan(2 * neg**2 - 5 * neg, 0, evaluate=False))
    assert res.verdict == "VERIFIED"
    assert any(r["kind"] == "symbol-assumption" for r in res.reductions)


def test_floats_are_read_as_the_rationals_they_print():
    res = prove(x * sp.Float("0.98") < x, (x > 0,))
    assert res.verdict == "VERIFIED"
    assert any(r["kind"] == "float-to-rational" for r in res.reductions)


def test_contradictory_assumptions_make_the_claim_vacuous():
    res = prove(x > 100, (x > 1, x < 0))
    assert res.verdict == "VERIFIED"


# ----------------------------------------------------------------------------- soundness guards


def test_methods_that_disagree_give_undecided(monkeypatch):
    def lying_interval(problem, **kw):
        return MethodResult("interval", "VERIFIED", {"note": "test double"}, reason="test double")

    monkeypatch.setitem(core.METHODS, "interval", lying_interval)
    res = prove(x**2 - 2 > 0)
    assert res.verdict == "UNDECIDED"
    assert res.reason.startswith("methods disagree:")
    assert "exact=REFUTED" in res.reason and "interval=VERIFIED" in res.reason


def test_a_counterexample_that_fails_the_exact_recheck_is_not_reported(monkeypatch):
    def wrong_exact(problem, **kw):
        return MethodResult("exact", "REFUTED", {}, reason="test double", point={x: sp.Integer(5)})

    monkeypatch.setitem(core.METHODS, "exact", wrong_exact)
    res = prove(x**2 + 1 > 0, methods=("exact",))
    assert res.verdict == "UNDECIDED"
    assert "failed the exact re-check" in res.methods["exact"]["reason"]
    assert res.counterexample is None


def test_one_method_alone_can_decide():
    res = prove(x**2 + 1 > 0, methods=("interval",))
    assert res.verdict == "VERIFIED"
    assert list(res.methods) == ["interval"]


def test_the_result_is_json_serialisable_with_sorted_keys():
    import json

    res = prove(sp.Implies(ft + gt < 0, sp.Abs(gt) < sp.Abs(ft)), (ft < 0,))
    text = res.dumps()
    back = json.loads(text)
    assert back["verdict"] == "REFUTED"
    assert back["counterexample"] == res.counterexample
    assert set(back) >= {"verdict", "method", "methods", "certificate", "counterexample", "reductions",
                         "reason", "seconds"}


@pytest.mark.parametrize("statement", [sp.true, True])
def test_a_constant_statement_is_verified(statement):
    assert prove(statement).verdict == "VERIFIED"


def test_fibres_above_an_irrational_critical_value_are_decided_exactly():
    # the claim matters only on the lines x = +-sqrt(2): there it reads y^2 >= 0
    true = sp.Or(sp.Ne(x**2, 2), y**2 - 2 * x**2 + 4 >= 0)
    assert prove(true, methods=("exact",)).verdict == "VERIFIED"
    # ... and y^2 > 0 fails at (+-sqrt(2), 0): no rational counterexample exists
    false = sp.Or(sp.Ne(x**2, 2), y**2 - 2 * x**2 + 4 > 0)
    res = prove(false, methods=("exact",))
    assert res.verdict == "UNDECIDED"
    assert "irrational" in res.reason


@pytest.mark.parametrize("statement, verdict", [
    (sp.Max(x, 1 - x) >= sp.Rational(1, 2), "VERIFIED"),
    (sp.Min(x, 1 - x) <= sp.Rational(1, 2), "VERIFIED"),
    (sp.Max(x, 1 - x) > sp.Rational(1, 2), "REFUTED"),
])
def test_max_and_min_are_split_like_abs(statement, verdict):
    res = prove(statement)
    assert res.verdict == verdict
    assert _verdicts(res) == {"exact": verdict, "interval": verdict}


def test_a_method_out_of_time_answers_undecided():
    res = prove(sp.Ne(x**2 + y**2, 3), timeout=0)
    assert res.verdict == "UNDECIDED"
    assert "timeout" in res.reason


def test_a_statement_false_by_signs_under_a_hypothesis_is_refuted_not_an_error():
    # the statement's sign is settled (FALSE) while the hypothesis still has atoms: the
    # polynomial form once translated the hypothesis from the leaves of AND(hypothesis, FALSE)
    a, b, c = sp.symbols("a b c", positive=True)
    res = prove(4 * a**2 * c / (sp.pi * (a + b) ** 2) < 0, [c * a * b - a - b > 0])
    assert str(res.verdict) == "REFUTED"
    pt = {k: sp.Rational(v) for k, v in res.counterexample.items()}
    assert (c * a * b - a - b).subs({a: pt["a"], b: pt["b"], c: pt["c"]}) > 0


def test_a_statement_on_an_empty_domain_is_not_verified():
    # vacuous truth says nothing about the paper: the claim's assumptions and the symbols'
    # declarations leave no point, so the statement is UNDECIDED with the reason, never VERIFIED
    from dsm_symbolic.decision.exact.decide import holds

    t = sp.Symbol("tau", positive=True)
    a, b = sp.symbols("a b", positive=True)
    for st, assume in ((1 / t > 2 * t, [t < 0]),
                       (a**3 * b - a * b**3 + a * b > 7 * a, [a**2 + b**2 < 1, a * b > 1])):
        out = holds(st, assume)
        assert str(out.verdict) == "UNDECIDED" and "vacuously" in out.why
    # a nonempty domain keeps the verdict
    assert str(holds(1 / t > t, [t < 1]).verdict) == "VERIFIED"
