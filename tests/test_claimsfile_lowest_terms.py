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
