"""The sparse-field ``cancel``/``factor`` against SymPy's own, and its fallbacks."""

import random

import pytest
import sympy as sp
from _example_models import paper_loop

from dsm_symbolic.loops import models
from dsm_symbolic.decision.exact import ratfunc
from dsm_symbolic.loops import symbols as S

x, y, z = sp.symbols("x y z")
p = sp.Symbol("p", positive=True)


def _random_rational(rng, depth=3):
    """A random unsimplified rational expression in x, y, z, p (nested sums, products, powers)."""
    if depth == 0 or rng.random() < 0.25:
        return rng.choice([x, y, z, p, sp.Rational(rng.randint(-5, 5), rng.randint(1, 4))])
    a, b = _random_rational(rng, depth - 1), _random_rational(rng, depth - 1)
    op = rng.randrange(4)
    if op == 0:
        return a + b
    if op == 1:
        return a * b
    if op == 2:
        return a ** rng.choice([2, 3, -1])
    return a / (b + rng.choice([x, y, 7]))


@pytest.mark.parametrize("seed", range(40))
def test_cancel_is_the_canonical_form_sympy_gives(seed):
    rng = random.Random(seed)
    while True:  # draw until the expression is defined (no division by an identical 0)
        e = _random_rational(rng)
        if not e.has(sp.zoo, sp.nan):
            break
    ref = sp.cancel(sp.together(e))
    got = ratfunc.cancel(e)
    # same rational function, and in lowest terms: numerator and denominator coprime
    assert sp.expand(sp.cancel(got - ref)) == 0
    num, den = sp.fraction(got)
    assert sp.gcd(num, den).is_number
    assert ratfunc.is_zero(e - ref) is True


def test_cancel_matches_sympys_printed_form_on_simple_cases():
    for e in [(x**2 - 1) / (3 * (x - 1)), (x - y) / (y - x), x / (2 * (sp.Rational(3, 4) * y + 1)),
              sp.Rational(3, 2), -x / (2 * y)]:
        assert ratfunc.cancel(e) == sp.cancel(e)


def test_is_zero_decides_identities_and_refuses_non_rational_input():
    assert ratfunc.is_zero((x + y) ** 2 - x**2 - 2 * x * y - y**2) is True
    assert ratfunc.is_zero(1 / (x - 1) - 1 / (x + 1) - 2 / (x**2 - 1)) is True
    assert ratfunc.is_zero(1 / (x - 1) - 1 / (x + 1)) is False
    # not rational functions of their symbols: not decided here (None), never "zero"
    assert ratfunc.is_zero(sp.sqrt(x) * (x + 1) - x * sp.sqrt(x) - sp.sqrt(x)) is None
    assert ratfunc.is_zero(sp.I * x) is None
    assert ratfunc.is_zero(sp.Float(0.5) * x) is None
    assert ratfunc.is_zero(sp.sign(x) - sp.sign(x) + 1) is False  # evaluates to 1 before we see it


def test_non_rational_input_falls_back_to_sympy():
    e = (sp.sqrt(x) * (x + 1) + sp.sqrt(x)) / sp.sqrt(x)
    assert ratfunc.cancel(e) == sp.cancel(sp.together(e))
    assert ratfunc.factor(sp.sqrt(2) * x + sp.sqrt(2)) == sp.factor(sp.sqrt(2) * x + sp.sqrt(2))


def test_division_by_an_identically_zero_expression_is_an_error():
    zero = sp.Add(x * y, -y * x, evaluate=False)
    with pytest.raises(ZeroDivisionError):
        ratfunc.cancel(sp.Mul(1, sp.Pow(zero, -1, evaluate=False), evaluate=False))


@pytest.mark.parametrize("e", [
    (x**2 - 1) * (y + 2) ** 2 / (4 * x**3 - 4 * x),
    x**4 - y**4,
    (6 * x**2 * y - 6 * y) / (2 * z + 2),
    sp.Integer(12),
])
def test_factor_agrees_with_sympy_factor(e):
    got, ref = ratfunc.factor(e), sp.factor(e)
    assert sp.cancel(got - ref) == 0
    assert _monic_factors(got) == _monic_factors(ref)


def _monic_factors(v):
    """The non-constant irreducible factors (monic, with multiplicity) of numerator and denominator."""
    out = []
    for part in sp.fraction(sp.together(v)):
        _, facs = sp.factor_list(part, x, y, z)
        out += [(str(sp.Poly(f, x, y, z).monic().as_expr()), k) for f, k in facs]
    return sorted(out)


def test_resolvent_in_the_field_equals_cramers_rule():
    for L in (paper_loop("static"), paper_loop("dynamic")):  # the first paper's model files
        for C in (L.C, L.C_x):
            fast = models.resolvent_tf(L.A, L.B, C)
            n = L.A.rows
            M = S.s * sp.eye(n) - L.A
            num = 0
            for j in range(n):
                Mj = M.copy()
                Mj[:, j] = L.B[:, 0]
                num += C[0, j] * Mj.det(method="berkowitz")
            cramer = num / M.det(method="berkowitz")
            assert sp.cancel(sp.together(fast - cramer)) == 0


@pytest.mark.parametrize("seed", range(15))
def test_the_determinant_lemma_resolvent_is_lu_in_the_field(seed):
    """Random triples with parameters and denominators (1/p, 1/(x + 2)): the fraction-free
    resolvent is the same expression as LU in the field (both canonical in one field)."""
    rng = random.Random(500 + seed)
    s = S.s
    n = rng.randint(1, 4)
    atoms = [0, 0, 1, -2, sp.Rational(1, 3), x, p, 1 / p, x * y, 1 / (x + 2)]
    A = sp.Matrix(n, n, lambda i, j: rng.choice(atoms))
    B = sp.Matrix(n, 1, lambda i, j: rng.choice(atoms[2:]))
    C = sp.Matrix(1, n, lambda i, j: rng.choice(atoms[2:]))
    got = ratfunc.siso_resolvent(A, B, C, s)
    DM, DB, DC = ratfunc.matrices_in_field([s * sp.eye(n) - A, B, C])
    lu = ratfunc.to_expr((DC * DM.lu_solve(DB)).to_list()[0][0])
    assert got == lu
    pt = {x: sp.Rational(3, 5), y: -2, p: sp.Rational(7, 2), s: sp.Rational(11, 13)}
    M = (s * sp.eye(n) - A).subs(pt)
    if M.det() != 0:  # the value at a rational point, by SymPy's exact linear algebra
        assert got.subs(pt) == (C.subs(pt) * M.LUsolve(B.subs(pt)))[0, 0]


def test_matrices_in_field_refuses_radicals():
    M = sp.Matrix([[sp.sqrt(x), 1], [0, x]])
    assert ratfunc.matrices_in_field([M]) is None
    got = ratfunc.matrices_in_field([sp.Matrix([[x, 1 / y]])])
    assert got is not None


@pytest.mark.parametrize("seed", range(20))
def test_diff_in_the_field_is_sympys_derivative(seed):
    rng = random.Random(100 + seed)
    while True:
        e = _random_rational(rng) * rng.choice([1, sp.pi])
        if not e.has(sp.zoo, sp.nan):
            break
    for v in (x, p):
        got = ratfunc.diff(e, v)
        assert sp.cancel(got - sp.diff(e, v)) == 0
        num, den = sp.fraction(got)
        assert sp.gcd(num, den).is_number  # in lowest terms


def test_diff_falls_back_to_sympy_outside_the_field():
    e = sp.sqrt(x) / (x + 1)
    assert ratfunc.diff(e, x) == sp.diff(e, x)
    assert ratfunc.diff(x * y / (y + 1), z) == 0


def test_the_field_paths_refuse_what_is_not_rational_and_the_callers_fall_back():
    s, w = S.s, sp.Symbol("omega", positive=True)
    A = sp.Matrix([[0, 1], [-sp.sqrt(2), -x]])
    B, C = sp.Matrix([0, 1]), sp.Matrix([[1, 0]])
    assert ratfunc.siso_resolvent(A, B, C, s) is None
    G = models.resolvent_tf(A, B, C)  # Cramer's rule with Berkowitz determinants
    assert sp.simplify(G - 1 / (s**2 + x * s + sp.sqrt(2))) == 0
    assert ratfunc.imaginary_axis_parts(G, s, w) is None
    assert ratfunc.imaginary_axis_parts(1 / (s + w), s, w) is None  # already holds w
    assert ratfunc.imaginary_axis_parts(x / (x + 1), s, w) is None  # no s
    from dsm_symbolic.analysis.hb import derive as hb

    re, im = hb.frequency_response(G, s, w)
    z = G.subs({s: sp.I * 3, x: 2})
    assert sp.simplify(re.subs({w: 3, x: 2}) - sp.re(z)) == 0
    assert sp.simplify(im.subs({w: 3, x: 2}) - sp.im(z)) == 0
