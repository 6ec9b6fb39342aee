"""A certified point where two expressions with radicals differ (dsm_symbolic/decision/exact/points.py):
what it accepts as a real value, the domain it keeps to, and ``equal`` refuting at such a point
before it squares the sides, while identities written differently stay VERIFIED."""

import mpmath
import sympy as sp

from dsm_symbolic.decision.exact.decide import equal, find_difference_point
from dsm_symbolic.decision.exact.points import certified_difference_point, real_ball
from dsm_symbolic.verdicts.registry import REFUTED, VERIFIED

a, b, c = sp.symbols("a b c", positive=True)
x = sp.Symbol("x", real=True)


def _mp(e, point):
    """``e`` at the point in mpmath at 50 digits, independently of arb (None if complex)."""
    with mpmath.workdps(50):
        v = complex(sp.N(e.xreplace({s: sp.Rational(point[s.name]) for s in e.free_symbols}), 50))
    return None if abs(v.imag) > 1e-30 else v.real


def test_real_ball_takes_only_real_defined_numbers():
    root2 = real_ball(sp.sqrt(2))
    assert root2 > sp.Rational(14142, 10000) and root2 < sp.Rational(14143, 10000)
    assert real_ball(sp.Abs(3 + 4 * sp.I)).contains(5)
    z = sp.Abs(-sp.sqrt(805) * sp.I / 6 + 29 * sp.I / 6)  # a modulus SymPy leaves as it is
    assert isinstance(z, sp.Abs)
    assert real_ball(z) > sp.Rational(1045, 10000) and real_ball(z) < sp.Rational(1046, 10000)
    for bad in (sp.sqrt(-2), sp.Integer(-8) ** sp.Rational(1, 3), sp.sqrt(1 - sp.sqrt(5)),
                1 / (sp.sqrt(2) - sp.sqrt(2)), sp.I, sp.log(1 - sp.sqrt(3)), sp.zoo):
        assert real_ball(bad) is None, bad


def test_a_point_keeps_to_the_declared_signs_and_the_assumptions():
    # sqrt(x^2) = x is false for a real x (x < 0), true for a positive one
    pt = certified_difference_point(sp.sqrt(x**2), x)
    assert pt is not None and sp.Rational(pt["x"]) < 0
    assert certified_difference_point(sp.sqrt(a**2), a) is None
    # under x > 0 the same sides never differ
    assert certified_difference_point(sp.sqrt(x**2), x, (x > 0,)) is None
    # sqrt(x - 1) = sqrt(x) sqrt(1 - 1/x) where both are real (x >= 1): no point, though at
    # x < 0 the principal roots differ (both complex there)
    assert certified_difference_point(sp.sqrt(x - 1), sp.sqrt(x) * sp.sqrt(1 - 1 / x)) is None
    # an assumption on a symbol neither side holds is part of the point
    pt = certified_difference_point(sp.sqrt(a), 2 * sp.sqrt(a), (c > a + 1,))
    assert pt is not None and sp.Rational(pt["c"]) > sp.Rational(pt["a"]) + 1


def test_a_wrong_factor_is_refuted_at_a_point_mpmath_confirms():
    r = sp.sqrt(b**2 * (a + c) ** 2 + 4 * a * c)
    w = (b * (a + c) + r) / (2 * a * c)
    right = 4 / (sp.pi * (a + c) * w**2)
    out = equal(2 / (sp.pi * (a + c) * w**2), right, (a > b,))
    assert out.verdict is REFUTED and "rational point" in out.method
    pt = out.counterexample
    assert sp.Rational(pt["a"]) > sp.Rational(pt["b"])
    p, d = _mp(2 / (sp.pi * (a + c) * w**2), pt), _mp(right, pt)
    assert p is not None and d is not None and abs(p - d) > 1e-6 * abs(d)


def test_identities_written_differently_stay_verified():
    r = sp.sqrt(a**2 + b**2)
    for lhs, rhs in ((sp.sqrt(4 * a), 2 * sp.sqrt(a)),
                     (1 / (r - b), (r + b) / a**2),
                     (sp.sqrt(a**2 * b**2 + a**2), a * sp.sqrt(b**2 + 1))):
        out = equal(lhs, rhs)
        assert out.verdict is VERIFIED, (lhs, rhs, out.method)
        assert certified_difference_point(lhs, rhs) is None
    # and the same pairs with a wrong factor are refuted
    assert equal(1 / (r - b), 2 * (r + b) / a**2).verdict is REFUTED


def test_zero_modulo_the_radicands_needs_no_squares_and_no_signs():
    from dsm_symbolic.decision.exact.radicals import equal_modulo_radicals

    r = sp.sqrt(b**2 * (a + c) ** 2 + 4 * a * c)            # the same radicand, spelled
    r_exp = sp.sqrt(sp.expand(b**2 * (a + c) ** 2 + 4 * a * c))  # two ways
    w = (b * (a + c) + r_exp) / (2 * a * c)
    closed = 16 * a**2 * c**2 / (sp.pi * (a + c) * (b * (a + c) + r) ** 2)
    assert equal_modulo_radicals(closed, 4 / (sp.pi * (a + c) * w**2))
    assert not equal_modulo_radicals(closed, 2 / (sp.pi * (a + c) * w**2))
    # a radicand with a denominator
    q = sp.sqrt(1 + b**2 / a**2)
    assert equal_modulo_radicals(1 / (q - b / a), q + b / a)
    # what it leaves alone: a relation between different radicands, |.|, a cube root
    z = sp.Symbol("z", real=True)
    assert not equal_modulo_radicals(sp.sqrt(x) * sp.sqrt(z), sp.sqrt(x * z))  # false at x, z < 0
    assert not equal_modulo_radicals(sp.sqrt(x**2), x)
    assert not equal_modulo_radicals(sp.Abs(x), sp.sqrt(x**2))
    assert not equal_modulo_radicals(sp.cbrt(a) ** 3, a + 0 * sp.sqrt(a))
    out = equal(closed, 4 / (sp.pi * (a + c) * w**2))
    assert out.verdict is VERIFIED and "modulo y^2 = radicand" in out.method


def test_a_point_gives_a_declared_integer_an_integer_and_a_nonpositive_symbol_no_positive_value():
    n = sp.Symbol("n", integer=True, positive=True)
    # sin(pi n) = 0 for every integer n; a fraction n would make the sides differ
    assert certified_difference_point(sp.sin(sp.pi * n, evaluate=False), sp.Integer(0)) is None
    assert find_difference_point(sp.sin(sp.pi * n, evaluate=False), sp.Integer(0)) is None
    m = sp.Symbol("m", nonpositive=True)
    assert certified_difference_point(sp.sqrt(-m) ** 2, -m + 0 * sp.sqrt(1 - m)) is None
    pt = certified_difference_point(sp.sqrt(1 - m), sp.sqrt(1 + m))
    assert pt is not None and sp.Rational(pt["m"]) < 0
