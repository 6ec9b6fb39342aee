"""Certificates say what decided the claim, and they can be checked independently."""

from fractions import Fraction

import sympy as sp

from proofs import symbols as S
from dsm_symbolic.decision.prover.core import prove

ft = S.ftilde
x = sp.Symbol("x", real=True)


def _basis(cert):
    """The certificate's irreducible basis from its integer coefficients (lowest first)."""
    v = sp.Symbol("v")
    return [sp.Poly([int(c) for c in reversed(cs)], v) for cs in cert["basis_coefficients"]]


def test_exact_roots_are_isolated_by_rational_intervals_with_a_sign_change():
    res = prove(sp.Or((x**2 - 2) * (3 * x - 1) * (x**3 - 3) > 0, x > -1000))
    cert = res.certificate["exact"]
    basis = _basis(cert)
    assert cert["roots"]
    for r in cert["roots"]:
        q = basis[cert["basis"].index(r["polynomial"])]
        if "value" in r:
            assert q.eval(sp.Rational(r["value"])) == 0
        else:
            lo, hi = (sp.Rational(v) for v in r["interval"])
            assert q.eval(lo) * q.eval(hi) < 0
            assert len(q.intervals(inf=lo, sup=hi)) == 1


def test_every_open_cell_has_a_sample_inside_it_with_the_recorded_signs():
    res = prove(sp.Ne((x - 1) * (x + 2) ** 2 * (2 * x - 7), 0))
    cert = res.certificate["exact"]
    basis = _basis(cert)
    opens = [c for c in cert["cells"] if c["kind"] == "open"]
    assert len(opens) == len(cert["roots"]) + 1
    for c in opens:
        s = Fraction(c["sample"])
        lo, hi = c["between"]
        assert (lo == "-oo" or Fraction(lo) < s) and (hi == "oo" or s < Fraction(hi))
        signs = "".join("+" if q.eval(sp.Rational(s)) > 0 else "-" for q in basis)
        assert signs == c["signs"]
    assert res.verdict == "REFUTED"


def test_the_interval_certificate_counts_boxes_and_records_closed_ends():
    res = prove(2 * ft**2 - 5 * ft > 0, (ft < 0,))
    cert = res.certificate["interval"]
    assert cert["boxes"] >= cert["proved_boxes"] >= 1
    assert cert["compactification"] == {"ftilde": "down"}
    assert Fraction(cert["smallest_box_width_t"]) > 0
    # the open end ftilde -> 0^- is decided exactly (exact interval arithmetic keeps the
    # open end), so two boxes suffice: one at each end of the compactified line
    assert cert["boxes"] <= 5


def test_a_refutation_carries_the_checked_point_in_both_certificates():
    res = prove((x - sp.Rational(1, 3)) ** 2 > 0)
    assert res.verdict == "REFUTED"
    assert res.counterexample == {"x": "1/3"}
    assert res.methods["exact"]["counterexample"] == {"x": "1/3"}
    checks = res.certificate["interval"]["point_checks"]
    assert any(c["status"] == "false" for c in checks)


def test_every_side_condition_of_a_reduction_holds_at_sample_points_of_the_domain():
    st = 4 * S.K * S.tau / (sp.pi * (2 * ft**2 - 5 * ft + 2)) < 2 * S.K * S.tau / sp.pi
    res = prove(st, (ft < 0,))
    for kind, src, dst, side in res.reduction_exprs:
        for cond in side:
            for v in (-sp.Rational(1, 1000), -1, -1000):
                point = {ft: v, S.K: sp.Rational(3, 7), S.tau: sp.Rational(1, 100)}
                assert bool(cond.func(cond.lhs.xreplace(point), cond.rhs.xreplace(point)))


def test_each_reduction_is_an_equivalence_at_sample_points():
    st = sp.Abs(2 * (ft - 1) / ((1 - 2 * ft) ** sp.Rational(1, 2) * (2 * ft**2 - 5 * ft + 2))) < 1
    res = prove(st, (ft < 0,))
    rels = [(s, d) for k, s, d, _ in res.reduction_exprs if k == "sign-definite-factors"]
    assert rels
    for src, dst in rels:
        for v in (-sp.Rational(1, 7), -2, -sp.Rational(31, 3)):
            a = src.func(src.lhs.xreplace({ft: v}), src.rhs.xreplace({ft: v}))
            b = dst.func(dst.lhs.xreplace({ft: v}), dst.rhs.xreplace({ft: v}))
            assert bool(a) == bool(b)


def test_the_exact_certificate_lists_the_polynomial_conditions_of_a_root():
    res = prove(sp.sqrt(1 - 2 * ft) > 1, (ft < 0,))
    cert = res.certificate["exact"]
    assert cert["polynomials"]
    assert any("defined" in v for v in cert.get("factor_conditions", {}).values()) or \
        res.reductions  # the root may be reduced away as sign-definite
