"""Harmonic balance: describing functions from their Fourier integrals, frequency responses."""

import mpmath
import pytest
import sympy as sp

from dsm_symbolic.analysis.hb import derive as hb
from proofs import symbols as S


def test_relay_describing_function_is_four_over_pi_a():
    assert sp.cancel(hb.relay_describing_function() - 4 / (sp.pi * S.sigmahat)) == 0


def test_relay_describing_function_scales_with_the_gain_for_any_amplitude_symbol():
    a, M = sp.Symbol("a", positive=True), sp.Symbol("M", positive=True)
    assert sp.cancel(hb.relay_describing_function(a, M) - 4 * M / (sp.pi * a)) == 0
    assert sp.cancel(hb.relay_describing_function(a, sp.Integer(3)) - 12 / (sp.pi * a)) == 0


def test_relay_describing_function_agrees_with_numerical_quadrature():
    a = 0.37
    b1 = mpmath.quad(lambda th: mpmath.sign(mpmath.sin(th)) * mpmath.sin(th), [0, mpmath.pi, 2 * mpmath.pi]) / mpmath.pi
    assert float(hb.relay_describing_function().subs(S.sigmahat, a)) == pytest.approx(float(b1) / a, rel=1e-12)


def test_hysteresis_describing_function_matches_the_textbook_form():
    b = sp.Symbol("b", positive=True)
    N = hb.hysteresis_relay_describing_function(S.sigmahat, 1, b)
    ref = 4 / (sp.pi * S.sigmahat) * (sp.sqrt(1 - b**2 / S.sigmahat**2) - sp.I * b / S.sigmahat)
    val = {S.sigmahat: sp.Rational(3), b: sp.Rational(1)}
    assert abs(complex(N.subs(val)) - complex(ref.subs(val))) < 1e-14


def test_saturation_describing_function_matches_quadrature():
    d = sp.Symbol("d", positive=True)
    N = hb.saturation_describing_function(S.sigmahat, 1, d)
    a, dd = 2.0, 0.5
    sat = lambda e: max(-dd, min(dd, e))  # noqa: E731
    t1 = mpmath.asin(dd / a)
    pts = [0, t1, mpmath.pi - t1, mpmath.pi, mpmath.pi + t1, 2 * mpmath.pi - t1, 2 * mpmath.pi]
    b1 = mpmath.quad(lambda th: sat(a * mpmath.sin(th)) * mpmath.sin(th), pts) / mpmath.pi
    assert float(N.subs({S.sigmahat: a, d: dd})) == pytest.approx(float(b1) / a, rel=1e-9)


def test_frequency_response_of_the_ssm_loop_matches_direct_complex_evaluation():
    G = -S.K / (S.s * (S.tau * S.s + 1) ** 2)
    re, im = hb.frequency_response(G)
    pt = {S.K: 2, S.tau: sp.Rational(1, 10), S.omega: sp.Rational(7)}
    direct = complex(G.subs({S.K: 2, S.tau: sp.Rational(1, 10)}).subs(S.s, 7j))
    assert float(re.subs(pt)) == pytest.approx(direct.real, rel=1e-13)
    assert float(im.subs(pt)) == pytest.approx(direct.imag, rel=1e-13)


def test_hb_frequency_of_the_ssm_is_one_over_tau():
    _, im = hb.frequency_response(-S.K / (S.s * (S.tau * S.s + 1) ** 2))
    roots, _ = hb.positive_roots(im, S.omega)
    assert roots == [1 / S.tau]


def _numeric_roots(expr, w):
    """The positive roots of ``expr`` computed in floating point (numpy), for comparison."""
    import numpy as np

    num, _ = sp.fraction(sp.cancel(expr))
    coeffs = [float(c) for c in sp.Poly(sp.sqf_part(num), w).all_coeffs()]  # simple roots
    return sorted(r.real for r in np.roots(coeffs) if abs(r.imag) < 1e-9 and r.real > 1e-12)


_W = sp.Symbol("w", positive=True)


@pytest.mark.parametrize("expr", [
    _W**4 - 852 * _W**2 - 64, _W**4 + 119900 * _W**2 - 6250000, (_W - 10) * (_W + 10),
    (_W**2 - 2) * (_W**3 + _W + 1) / (_W**2 + 1), (3 * _W**2 - sp.Rational(1, 7)) * (_W**2 + 5),
    _W * (_W - 1) ** 2 * (2 * _W + 3), _W**4 - 3 * _W**2 + 1,
    -5 * _W**3 + 25 * _W**2 + 10 * _W + 25,  # one real root of three: the others are complex
    -12 * _W**3 + 15 * _W**2 - 3 * _W - 6,   # no positive root at all
    sp.Rational(7, 3) * (_W**2 + 1) * (_W**2 - sp.Rational(9, 4)) / (_W + 5) ** 3,
])
def test_positive_roots_at_exact_values_are_the_real_positive_roots_and_no_others(expr):
    fast = hb._positive_roots_rational(expr, _W)
    assert fast is not None
    roots, _ = fast
    assert all(r.is_real is not False and float(r) > 0 for r in roots)
    assert sorted(float(r) for r in roots) == pytest.approx(_numeric_roots(expr, _W), rel=1e-9)
    assert hb.positive_roots(expr, _W)[0] == roots


def test_positive_roots_at_exact_values_agree_with_the_general_path_where_that_decides():
    # the general path keeps every root SymPy cannot show non-positive; where it shows each
    # root's sign (real radicals), both give the same roots (a polynomial in w^2 solved in u =
    # w^2 may print them differently: sqrt(426 + 2 sqrt(45385)) = 2 sqrt(213/2 + sqrt(45385)/2))
    for expr in [_W**4 - 852 * _W**2 - 64, (_W - 10) * (_W + 10), _W**4 - 3 * _W**2 + 1,
                 (2 * _W**2 - 3) * (_W + 4), (_W**4 - 10 * _W**2 + 1) * (_W**2 + 5)]:
        general = hb.positive_roots(sp.Mul(expr, sp.Symbol("k", positive=True)), _W)[0]
        fast = hb._positive_roots_rational(expr, _W)[0]
        assert len(fast) == len(general)
        for a, b in zip(sorted(fast, key=float), sorted(general, key=float)):
            assert sp.simplify(sp.sqrtdenest(a - b)) == 0 or abs(sp.N(a - b, 50)) < 1e-40


def test_a_polynomial_in_w_squared_is_solved_in_w_squared():
    f = sp.Poly(_W**4 + 119900 * _W**2 - 6250000, _W)
    got = hb._roots_of_even(f, _W)
    assert sum(got.values()) == 4
    for r in got:
        assert sp.expand(f.as_expr().xreplace({_W: r})) == 0
    assert hb._roots_of_even(sp.Poly(_W**3 + _W, _W), _W) is None
    assert hb._roots_of_even(sp.Poly(_W**2 - 2, _W), _W) is None  # degree 2: sympy.roots directly


def test_the_exact_value_path_leaves_parameters_and_irrational_coefficients_to_the_general_one():
    assert hb._positive_roots_rational(_W**2 - S.tau, _W) is None
    assert hb._positive_roots_rational(_W**2 - sp.sqrt(2), _W) is None
    assert hb._positive_roots_rational(_W**2 - sp.pi, _W) is None


def test_the_paper_sign_convention_gives_a_negative_amplitude_and_the_loop_convention_a_positive_one():
    re_wp = S.K * S.tau / 2
    assert hb.hb_amplitude(re_wp, "positive") == 2 * S.K * S.tau / sp.pi
    assert hb.hb_amplitude(re_wp, "negative") == -2 * S.K * S.tau / sp.pi
    with pytest.raises(ValueError, match="convention='sideways'"):
        hb.hb_amplitude(re_wp, "sideways")


def test_limit_by_continuity_and_scaling():
    scaled = hb.scale(S.s * S.tau - S.f * S.tau, params={S.f: S.ftilde})
    assert sp.expand(hb.scale(S.s * S.tau) - S.stilde) == 0
    assert sp.expand(scaled - (S.stilde - S.ftilde)) == 0
    val, how = hb.limit_rational((S.gtilde + S.ftilde - S.stilde) / (S.stilde * (S.gtilde + S.ftilde - S.stilde ** 2)),
                                 S.gtilde, -S.ftilde)
    assert sp.cancel(val - 1 / S.stilde ** 2) == 0 and how.startswith("continuity")


@pytest.mark.parametrize("seed", range(12))
def test_the_frequency_response_in_the_field_is_the_expression_path(seed, monkeypatch):
    """Random transfer functions with parameters: Re, Im and |G|^2 at s = i w formed on the
    field's polynomials equal (as expressions, not only in value) the expression path."""
    import random

    rng = random.Random(seed)
    s, w = sp.Symbol("s"), sp.Symbol("omega", positive=True)
    k, tau, f = sp.Symbol("k", positive=True), sp.Symbol("tau", positive=True), sp.Symbol("f", real=True)
    atoms = [k, tau, f, sp.Rational(rng.randint(1, 5), rng.randint(1, 3)), -1]

    def poly(deg):
        return sum(rng.choice(atoms) * rng.choice(atoms) * s**j for j in range(deg + 1))

    G = poly(rng.randint(0, 2)) / (s ** rng.randint(0, 1) * poly(rng.randint(1, 3)) + 1)
    fast = hb.frequency_response(G, s, w), hb.magnitude_squared(G, s, w)
    monkeypatch.setattr(hb, "imaginary_axis_parts", lambda *a: None)
    slow = hb.frequency_response(G, s, w), hb.magnitude_squared(G, s, w)
    assert fast == slow
    x = sp.Rational(3, 7)
    vals = {w: x, k: 2, tau: sp.Rational(1, 3), f: -5}
    z = G.subs(s, sp.I * x).subs(vals)
    assert sp.simplify(fast[0][0].subs(vals) - sp.re(z)) == 0
    assert sp.simplify(fast[0][1].subs(vals) - sp.im(z)) == 0
