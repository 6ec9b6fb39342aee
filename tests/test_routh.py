"""Routh-Hurwitz conditions: the minors in the field against SymPy's determinant."""

import random

import sympy as sp

from dsm_symbolic.analysis.stability import routh

a, b, c, x = sp.symbols("a b c x")


def test_the_minor_in_the_field_is_sympys_determinant():
    rng = random.Random(7)
    atoms = [a, b, c, sp.Rational(1, 3), sp.Integer(-2), 1 / (a + 1)]
    for _ in range(10):
        M = sp.Matrix(3, 3, lambda i, j: rng.choice(atoms) * rng.choice(atoms) + rng.choice(atoms))
        assert sp.cancel(routh._det(M) - M.det()) == 0


def test_a_minor_with_a_radical_is_left_to_sympy():
    M = sp.Matrix([[sp.sqrt(a), 1], [1, sp.sqrt(a)]])
    assert sp.expand(routh._det(M)) == a - 1


def test_the_cubic_conditions_are_lienard_chipart():
    p = x**3 + a * x**2 + b * x + c
    conds = routh.hurwitz_conditions(p, x)
    assert conds == [a > 0, b > 0, c > 0, a * b - c > 0]
