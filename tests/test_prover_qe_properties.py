"""Property tests of QEPCAD B, Z3 nlsat and cvc5: families of statements in three variables whose truth
is known from how they were built (computed here in exact rationals, apart from the prover).

* weighted sums of squares ``a x^2 + b y^2 + c z^2 + d > 0`` (or ``>= 0``) for all x, y, z: true
  iff ``a, b, c >= 0`` and ``d > 0`` (``d >= 0``);
* shifted squares ``(x - p)^2 + (y - q)^2 + (z - r)^2 > e``: false exactly on a ball, for
  ``e = 0`` only at the single point ``(p, q, r)`` (a thin set);
* linear forms on the unit cube ``a x + b y + c z < d``: true iff
  ``max(a, 0) + max(b, 0) + max(c, 0) < d`` (tight when equal: false at a vertex).

Every REFUTED verdict carries a counterexample, checked here once more by substitution.
"""

from fractions import Fraction

import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dsm_symbolic.decision.prover.core import prove

x, y, z = sp.symbols("x y z", real=True)
QE = ("qepcad", "z3", "cvc5")
SETTINGS = settings(max_examples=12, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])
small = st.fractions(min_value=-3, max_value=3, max_denominator=4)


def _q(f: Fraction):
    return sp.Rational(f.numerator, f.denominator)


def _point(res):
    return {s: sp.Rational(res.counterexample[s.name]) for s in (x, y, z) if s.name in res.counterexample}


@SETTINGS
@given(st.lists(small, min_size=4, max_size=4), st.booleans())
def test_a_weighted_sum_of_squares_is_decided_as_its_signs_say(coeffs, strict):
    a, b, c, d = (_q(f) for f in coeffs)
    lhs = a * x**2 + b * y**2 + c * z**2 + d
    statement = lhs > 0 if strict else lhs >= 0
    truth = min(a, b, c) >= 0 and (d > 0 if strict else d >= 0)
    res = prove(statement, methods=QE)
    assert res.verdict == ("VERIFIED" if truth else "REFUTED"), (statement, res.reason)
    if not truth:
        pt = _point(res)
        assert statement.xreplace({s: pt.get(s, 0) for s in (x, y, z)}) == sp.false


@SETTINGS
@given(st.lists(small, min_size=3, max_size=3), st.sampled_from([0, Fraction(1, 4), 1]))
def test_shifted_squares_above_a_level_fail_exactly_on_a_ball(centre, level):
    p, q, r = (_q(f) for f in centre)
    e = _q(Fraction(level))
    statement = (x - p) ** 2 + (y - q) ** 2 + (z - r) ** 2 > e
    res = prove(statement, methods=QE)
    assert res.verdict == "REFUTED", res.reason
    pt = _point(res)
    dist = (pt[x] - p) ** 2 + (pt[y] - q) ** 2 + (pt[z] - r) ** 2
    assert dist <= e
    if e == 0:  # the thin set: the single point
        assert (pt[x], pt[y], pt[z]) == (p, q, r)


@SETTINGS
@given(st.lists(small, min_size=3, max_size=3), st.sampled_from([-1, 0, 1]), st.booleans())
def test_a_linear_form_on_the_unit_cube_is_decided_by_its_largest_vertex(coeffs, shift, strict):
    a, b, c = (_q(f) for f in coeffs)
    top = max(a, 0) + max(b, 0) + max(c, 0)
    d = top + sp.Rational(shift, 8)  # shift 0: the tight case, reached at a vertex
    cube = (x >= 0, y >= 0, z >= 0, x <= 1, y <= 1, z <= 1)
    lhs = a * x + b * y + c * z
    statement = lhs < d if strict else lhs <= d
    truth = top < d if strict else top <= d
    res = prove(statement, cube, methods=QE)
    assert res.verdict == ("VERIFIED" if truth else "REFUTED"), (statement, res.reason)
    if not truth:
        pt = {s: _point(res).get(s, 0) for s in (x, y, z)}
        assert all(0 <= v <= 1 for v in pt.values())
        assert statement.xreplace(pt) == sp.false


@SETTINGS
@given(st.lists(small, min_size=3, max_size=3))
def test_both_procedures_agree_with_the_exact_method_on_two_of_three_variables(coeffs):
    # z absent: the exact and interval methods apply too; all four must reach one verdict
    a, b, c = (_q(f) for f in coeffs)
    statement = a * x**2 + b * x * y + c * y**2 >= 0
    truth = a >= 0 and c >= 0 and b**2 <= 4 * a * c
    res = prove(statement, methods=("exact", "interval", "qepcad", "z3"))
    assert res.verdict == ("VERIFIED" if truth else "REFUTED"), (statement, res.reason)
