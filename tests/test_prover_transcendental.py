"""Statements with asin, atan, tan, sin, cos, exp, log: reduced to algebraic leaves the prover's
methods decide (VERIFIED), refuted only at points certified in arb balls (REFUTED), else
UNDECIDED.  Each counterexample is re-checked here with mpmath at 50 digits, independently of
the checker's arb evaluation."""

import mpmath
import pytest
import sympy as sp

from dsm_symbolic.decision.prover import transcendental_sign as TS
from dsm_symbolic.decision.prover.core import prove
from dsm_symbolic.decision.prover.transcendental import MAX_POINTS, has_transcendental

r = sp.Symbol("r", positive=True)
x = sp.Symbol("x", real=True)
Om, T, th = sp.symbols("Omega T theta", positive=True)
FREQ = [sp.Eq(T * Om * sp.tan(th * Om), 1), th * Om < sp.pi / 2]


def _value(e, point):
    """``e`` at ``point`` with mpmath at 50 digits (a second evaluator, not arb)."""
    with mpmath.workdps(50):
        return mpmath.mpf(sp.N(e.xreplace(point), 50))


def _holds_at(rel, point):
    d = _value(rel.lhs - rel.rhs, point)
    return {sp.StrictGreaterThan: d > 0, sp.GreaterThan: d >= 0, sp.StrictLessThan: d < 0,
            sp.LessThan: d <= 0}[type(rel)]


def _point(res, *symbols):
    return {s: sp.Rational(res.counterexample[s.name]) for s in symbols}


def test_arcsin_bound_is_verified_by_its_derivative():
    res = prove(sp.asin(r) > r * sp.sqrt(1 - r**2), [r < 1])
    assert res.verdict == "VERIFIED", res.reason
    assert res.method.startswith("transcendental") and "exact+interval" in res.method
    assert "monotone" in res.reason and "= 0 at r = 0" in res.reason
    leaves = res.certificate["transcendental"]["leaves"]
    assert leaves and all(leaf["method"] == "exact+interval" for leaf in leaves)


def test_an_equivalent_rewrite_of_the_arcsin_bound_is_verified_too():
    res = prove(r * sp.sqrt(1 - r**2) - sp.asin(r) < 0, [r < 1])
    assert res.verdict == "VERIFIED", res.reason


@pytest.mark.parametrize("statement", [
    sp.asin(r) < r * sp.sqrt(1 - r**2),
    sp.asin(r) <= r * sp.sqrt(1 - r**2),
    sp.asin(r) > 2 * r,
])
def test_false_arcsin_bounds_are_refuted_at_a_certified_point(statement):
    res = prove(statement, [r < 1])
    assert res.verdict == "REFUTED", res.reason
    p = _point(res, r)
    assert 0 < p[r] < 1
    assert not _holds_at(statement, p)


def test_the_frequency_bound_is_verified_through_the_elimination_of_T():
    res = prove(Om**2 * T * th < 1, FREQ)
    assert res.verdict == "VERIFIED", res.reason
    kinds = [s.kind for s in res.steps]
    assert kinds[:2] == ["eliminate-linear", "change-of-variable"]
    assert "inverse tan" in res.reason and "monotone" in res.reason


def test_an_equivalent_rewrite_of_the_frequency_bound_is_verified_too():
    assert prove(1 - Om * th * Om * T > 0, FREQ).verdict == "VERIFIED"


@pytest.mark.parametrize("statement", [Om**2 * T * th > 1, Om**2 * T * th < sp.Rational(1, 2)])
def test_false_frequency_bounds_are_refuted_with_T_from_the_equation(statement):
    res = prove(statement, FREQ)
    assert res.verdict == "REFUTED", res.reason
    p = _point(res, Om, th)
    assert "T = 1/(Omega*tan(Omega*theta)) there" in res.reason
    assert _value(th * Om, p) < mpmath.pi / 2 and min(p.values()) > 0
    p[T] = 1 / (Om * sp.tan(Om * th)).xreplace(p)
    assert _value(p[T], {}) > 0
    assert not _holds_at(statement, p)


@pytest.mark.parametrize("statement, hyps", [
    (sp.tan(x) > x, [x > 0, x < sp.pi / 2]),
    (sp.atan(x) < x, [x > 0]),
    (sp.atan(x) < sp.pi / 2, []),
    (sp.acos(x) > 0, [x > -1, x < 1]),
    (sp.cos(x) > -1, [x > 0, x < sp.pi]),
    (sp.exp(x) > 1 + x, [x > 0]),
    (sp.log(1 + x) < x, [x > 0]),
    (sp.asin(x) < sp.pi / 2, [x > -1, x < 1]),
    (sp.asin(x) > x * sp.sqrt(1 - x**2), [x > 0, x <= 1]),  # a closed end where asin is defined
    (sp.sin(x) > 0, [x > 0, x < sp.pi]),  # halved at pi/2: inverse sin, then monotone
    (sp.exp(x) >= 1 + x, []),  # halved at 0, the minimum
    (sp.log(x) <= x - 1, [x > 0]),
    (sp.tan(x) > 0, [x > sp.pi, x < 3 * sp.pi / 2]),  # shifted by pi into the branch of atan
    (sp.cos(x) < 0, [x > sp.pi / 2, x < 3 * sp.pi / 2]),
])
def test_true_statements_are_verified(statement, hyps):
    res = prove(statement, hyps)
    assert res.verdict == "VERIFIED", res.reason


@pytest.mark.parametrize("statement, hyps", [
    (sp.asin(x) > x * sp.sqrt(1 - x**2), [x >= 0, x < 1]),  # equal at the closed end x = 0
    (sp.tan(x) > x, [x > 0, x < 2]),  # past pi/2, where tan is negative
    (sp.tan(x) < 0, [x > sp.pi, x < 3 * sp.pi / 2]),  # a branch of tan beyond its principal one
    (sp.cos(x) > 0, [x > 0, x < 2]),
    (sp.sin(x) > 0, [x > 0, x < 4]),
    (sp.exp(x) > 1, []),
])
def test_false_statements_are_refuted_at_certified_points(statement, hyps):
    res = prove(statement, hyps)
    assert res.verdict == "REFUTED", res.reason
    p = _point(res, x)
    assert all(_holds_at(h, p) for h in hyps)
    assert not _holds_at(statement, p)


@pytest.mark.parametrize("statement, hyps, why", [
    # true, but sin(x) - x has the derivative cos(x) - 1, which is 0 at every 2 k pi
    (sp.sin(x) < x, [x > 0], "no reduction proved sin(x) < x"),
    # asin(2 r) is undefined for r > 1/2: never VERIFIED, and no point refutes it
    (sp.asin(2 * x) > 0, [x > 0, x < 1], "1 - 2*x >= 0"),
    (sp.sin(x) < 1, [], "no reduction proved"),  # false at pi/2 alone: no rational point shows it
])
def test_what_no_rule_proves_stays_undecided_with_the_reason(statement, hyps, why):
    res = prove(statement, hyps)
    assert res.verdict == "UNDECIDED"
    assert why in res.reason


def test_a_verified_that_meets_a_certified_counterexample_is_undecided(monkeypatch):
    # a reduction that proves anything (a bug) is caught by the spot check's certified point
    monkeypatch.setattr(TS.SignProver, "holds", lambda self, f, op, depth=0: True)
    monkeypatch.setattr(TS.SignProver, "defined", lambda self, f, depth: True)
    res = prove(sp.tan(x) > x, [x > 0, x < 2])
    assert res.verdict == "UNDECIDED"
    assert res.reason.startswith("methods disagree: transcendental=VERIFIED")


def test_the_spot_check_alone_never_verifies(monkeypatch):
    monkeypatch.setattr(TS.SignProver, "holds", lambda self, f, op, depth=0: False)
    res = prove(sp.tan(x) > x, [x > 0, x < sp.pi / 2])
    assert res.verdict == "UNDECIDED"
    assert MAX_POINTS >= 10


def test_a_conjunction_is_decided_relation_by_relation():
    assert prove(sp.And(sp.tan(x) > x, sp.atan(x) < x), [x > 0, x < 1]).verdict == "VERIFIED"
    assert prove(sp.And(sp.tan(x) > x, sp.atan(x) > x), [x > 0, x < 1]).verdict == "REFUTED"


def test_forms_outside_the_method_keep_the_old_message():
    from dsm_symbolic.errors import ProverError

    assert has_transcendental(sp.sin(x) > 0) and not has_transcendental(x > 0)
    with pytest.raises(ProverError, match="unsupported function sin"):
        prove(sp.Or(sp.sinh(x) > 0, sp.sin(x) > 2))


def test_the_image_of_an_interval_holds_every_value():
    I = TS.Interval(sp.S.Zero, sp.pi / 2)
    img = TS._image(sp.tan, I, True)
    assert (img.lo, img.hi) == (0, sp.oo)
    img = TS._image(sp.cos, TS.Interval(sp.S.Zero, sp.Rational(1), False, False), False)
    assert img.lo <= sp.cos(1) and img.hi == 1 and not img.hi_open


def test_an_eliminated_equality_keeps_where_it_is_defined():
    # T/y = 1 holds only where y != 0: T = y, and y = 0 is no point of the domain
    y, S = sp.symbols("y S", real=True)
    res = prove(sp.exp(S) * y > 0, [sp.Eq(S / y, 1), y >= 0, y < 1])
    assert res.verdict == "VERIFIED", res.reason
    res = prove(sp.exp(S) * y < 0, [sp.Eq(S / y, 1), y >= 0, y < 1])
    assert res.verdict == "REFUTED"
    assert sp.Rational(res.counterexample["y"]) != 0


def test_a_cusp_inside_the_interval_is_no_point_of_a_monotone_argument():
    # ((x - 1/2)^2)^(1/3) is not differentiable at 1/2, where the statement fails
    res = prove(sp.atan(((x - sp.Rational(1, 2)) ** 2) ** sp.Rational(1, 3)) > 0, [x > 0, x < 1])
    assert res.verdict == "REFUTED" and res.counterexample == {"x": "1/2"}


def test_exists_gets_a_certified_witness_or_a_proof_that_none_is():
    from dsm_symbolic.decision.prover.core import prove_exists

    res = prove_exists(sp.tan(x) > 2 * x, [x > 0, x < sp.pi / 2])
    assert res.verdict == "VERIFIED"
    w = {x: sp.Rational(res.witness["x"])}
    assert _holds_at(sp.tan(x) > 2 * x, w) and 0 < w[x] < mpmath.pi / 2
    assert prove_exists(sp.tan(x) < x, [x > 0, x < sp.pi / 2]).verdict == "REFUTED"
