"""Relations between constants holding certified roots (:mod:`dsm_symbolic.decision.exact.constants`)
and the text of a polynomial in a message (:func:`~dsm_symbolic.decision.exact.rootsigns.polynomial_text`).

The roots: ``p = (x^2 - 2)(x - pi)`` has the real roots ``-sqrt 2 < sqrt 2 < pi``, ``q = (x^2 - 2)(x + pi)``
the roots ``-pi < -sqrt 2 < sqrt 2``: ``root_1(p) = root_2(q) = sqrt 2`` (one number from two
different polynomials), ``root_0(p) = root_1(q) = -sqrt 2``, ``root_2(p) = pi``."""

from fractions import Fraction

import pytest
import sympy as sp

from dsm_symbolic.decision.exact import constants as C
from dsm_symbolic.decision.exact.certroot import CertifiedRoot
from dsm_symbolic.decision.exact.decide import holds
from dsm_symbolic.decision.exact.rootsigns import polynomial_text

x = sp.Dummy("x", real=True)
P = sp.expand((x**2 - 2) * (x - sp.pi))
Q = sp.expand((x**2 - 2) * (x + sp.pi))


def r(poly, k):
    return CertifiedRoot(poly, x, k)


def test_one_root_of_two_polynomials_is_equal_exactly():
    assert C.same_root(r(P, 1), r(Q, 2)) and C.same_root(r(P, 0), r(Q, 1))
    assert not C.same_root(r(P, 1), r(Q, 1)) and not C.same_root(r(P, 2), r(Q, 2))
    assert C.sign_of(r(P, 1) - r(Q, 2))[0] == 0
    assert C.sign_of(r(P, 2) - r(Q, 2)) == (1, "arb enclosure at 128 bits")


@pytest.mark.parametrize("rel, verdict", [
    (sp.Eq(r(P, 1), r(Q, 2), evaluate=False), "VERIFIED"),
    (sp.StrictLessThan(r(P, 1), r(Q, 2), evaluate=False), "REFUTED"),
    (sp.LessThan(r(P, 1), r(Q, 2), evaluate=False), "VERIFIED"),
    (sp.StrictGreaterThan(r(P, 2), sp.Rational(314, 100), evaluate=False), "VERIFIED"),  # pi > 3.14
    (sp.StrictGreaterThan(r(P, 2), sp.Rational(315, 100), evaluate=False), "REFUTED"),
    (sp.Or(sp.StrictLessThan(r(P, 2), 3, evaluate=False), sp.StrictGreaterThan(r(Q, 0), -4, evaluate=False)),
     "VERIFIED"),
])
def test_statements_of_certified_numbers(rel, verdict):
    out = holds(rel, ())
    assert out.verdict.value == verdict, out.why
    assert out.method == "arb enclosures of certified numbers"


def test_the_reason_prints_the_numbers_and_an_open_equality_stays_undecided():
    out = holds(sp.StrictLessThan(r(P, 2), 3, evaluate=False), ())
    assert out.why == "3.14159 > 3 (arb enclosure at 128 bits)"
    # sqrt 2 as a root and as a radical: no common polynomial shown, the balls never separate
    out = holds(sp.StrictLessThan(r(P, 1), sp.sqrt(2), evaluate=False), ())
    assert out.verdict.value == "UNDECIDED" and "equality not shown" in out.why


def test_a_false_assumption_at_the_values_leaves_it_vacuous():
    out = holds(sp.StrictLessThan(r(P, 1), 2, evaluate=False),
                (sp.StrictGreaterThan(r(P, 1), 2, evaluate=False),))
    assert out.verdict.value == "UNDECIDED" and "vacuously" in out.why


@pytest.mark.parametrize("q, n, text", [(Fraction(478040123, 10**9), 5, "0.47804"), (Fraction(9999999, 10**7), 3, "1.00"),
                                        (Fraction(-2469, 200), 2, "-12"), (Fraction(1, 200000), 2, "0.0000050")])
def test_rounded_decimals_are_exact(q, n, text):
    assert C._rounded(q, n) == text


def test_certified_decimals_round_both_ends():
    assert C.certified_decimal(r(P, 1)) == "1.41421"
    assert C.certified_decimal(sp.pi, 3) == "3.14"


def test_a_polynomial_in_a_message_is_whole_or_cut_between_terms():
    w = sp.Dummy("w", positive=True)
    K, M, h = sp.symbols("K M h", positive=True)
    E = sp.pi * h * w**5 + 4 * K * M * w**2 + sp.pi * h * w - 4 * K * M
    assert polynomial_text(E, w) == "pi*h*w**5 + 4*K*M*w**2 + pi*h*w - 4*K*M"
    short = polynomial_text(E, w, limit=30)
    assert short == "pi*h*w**5 + 4*K*M*w**2 + ... (degree 5 in w, 4 terms)"
    assert "_" not in short
