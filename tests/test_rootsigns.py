"""Coefficient signs and positive-root counts of polynomials with parameters
(:mod:`dsm_symbolic.decision.exact.rootsigns`)."""

import sympy as sp

from dsm_symbolic.decision.exact import rootsigns as R

alpha = sp.Symbol("alpha", positive=True)
tau = sp.Symbol("tau", positive=True)
f = sp.Symbol("f", real=True)
w = sp.Symbol("w", positive=True)
DOMAIN = ((0 < alpha) & (alpha < 1) & (f * tau < 0),)


def test_a_sign_taken_both_ways_in_the_domain_is_unknown_without_the_prover(monkeypatch):
    def no_prover(*a, **k):
        raise AssertionError("the prover was asked")

    monkeypatch.setattr("dsm_symbolic.decision.exact.decide.holds", no_prover)
    # alpha = 1/2, f tau = -1/2: -1/8 - 1/2 + 1/4 - 1 < 0; alpha = 1/10, f tau = -10: > 0
    c = -alpha * f**2 * tau**2 + 2 * alpha * f * tau + f**2 * tau**2 - 1
    assert R._signs_seen(c, DOMAIN) == {1, -1}
    assert R._sign(c, DOMAIN) is None


def test_a_sign_that_holds_on_the_domain_is_still_proved():
    # 2 f tau - 1 < 0 wherever f tau < 0; only the points of one sign are seen, the prover shows it
    assert R._signs_seen(2 * f * tau - 1, DOMAIN) == {-1}
    assert R._sign(2 * f * tau - 1, DOMAIN) == -1
    assert R._sign(2 * f * tau - 1, ()) is None  # f of either sign: both signs


def test_points_outside_the_domain_are_never_seen():
    # alpha - 1 < 0 on the domain: points with alpha >= 1 are not in it
    assert R._signs_seen(alpha - 1, DOMAIN) == {-1}
    assert R._sign(alpha - 1, DOMAIN) == -1


def test_counts_of_positive_roots():
    assert R.count_positive_roots((w**2 - 1) * (w + tau), w) == 1
    assert R.count_positive_roots(w**2 + alpha, w) == 0
