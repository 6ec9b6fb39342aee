"""A claim's derived quantity, named by ``define`` and used by later claims, reaches them in
lowest terms when it is a rational function (an extremum over an unreduced form sent the prover
a sum of a dozen fractions)."""

import sympy as sp

from dsm_symbolic.reading.claimsfile.mathtext import _lowest_terms

M, T, c, k, m = sp.symbols("M T c k m", positive=True)


def test_a_rational_quantity_is_reduced_and_unchanged_in_value():
    unreduced = 4 * M * (c * (T * k + c) / m - k + (T * k + c) / T) / (sp.pi * ((T * k + c) ** 2 / T**2 - k**2))
    got = _lowest_terms(unreduced)
    assert sp.cancel(got - unreduced) == 0
    num, den = sp.fraction(got)  # one fraction of two coprime polynomials
    syms = (M, T, c, k, m, sp.pi)
    assert num.is_polynomial(*syms) and den.is_polynomial(*syms)
    assert sp.gcd(num, den).is_number


def test_anything_else_is_left_as_it_is():
    radical = sp.sqrt(M**2 + T) / c
    assert _lowest_terms(radical) == radical
    assert _lowest_terms(sp.Rational(3, 4)) == sp.Rational(3, 4)
    assert _lowest_terms(sp.Matrix([[M]])) == sp.Matrix([[M]])


def test_a_quantity_with_roots_of_positive_names_and_gamma_is_reduced_and_unchanged_in_value():
    """The form a super-twisting derivation leaves (W^{3/2} sqrt(b) ... over ...): b cancels."""
    from dsm_symbolic.reading.claimsfile.mathtext import _lowest_terms

    b, W, lam, mu = sp.symbols("b W lambda mu_a", positive=True)
    g5, g7 = sp.gamma(sp.Rational(5, 4)), sp.gamma(sp.Rational(7, 4))
    inner = sp.sqrt(b) * lam * g5 / (sp.sqrt(W) * mu * g7) + b ** sp.Rational(3, 2) * lam ** 3 * g5 ** 3 / (W ** sp.Rational(3, 2) * mu * g7 ** 3)
    den = b * lam ** 2 * g5 ** 2 / (W * mu ** 2 * g7 ** 2) + b ** 2 * lam ** 4 * g5 ** 4 / (W ** 2 * mu ** 2 * g7 ** 4)
    e = 4 * W ** sp.Rational(3, 2) * sp.sqrt(b) * mu * inner * g7 / (sp.pi * lam * den * g5)
    low = _lowest_terms(e)
    assert low == 4 * W ** 2 * mu ** 2 * g7 ** 2 / (sp.pi * lam ** 2 * g5 ** 2)
    at = {b: 3, W: sp.Rational(5, 2), lam: 7, mu: sp.Rational(1, 9)}
    assert abs(sp.N((e - low).xreplace(at), 40)) < sp.Float("1e-35")


def test_a_root_of_a_name_of_unknown_sign_is_left_as_it_is():
    from dsm_symbolic.reading.claimsfile.mathtext import _lowest_terms

    x = sp.Symbol("x", real=True)
    e = sp.sqrt(x) ** 3 / (x * sp.sqrt(x) + sp.sqrt(x))
    assert _lowest_terms(e) == e  # sqrt(x) for x < 0 is imaginary: no substitution x = y^2
