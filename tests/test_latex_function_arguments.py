"""A fraction right after a function is its argument: ``\\arcsin\\frac{\\varepsilon}{A}`` is
asin(epsilon/A) (it was refused as "missing its argument"); parentheses still delimit it."""

import pytest
import sympy as sp

from dsm_symbolic.reading.latex.convert import parse_chain

x, t, e, A = sp.symbols("x t e A")


@pytest.mark.parametrize("text, value", [
    (r"\arcsin\frac{e}{A}", sp.asin(e / A)),
    (r"\sin\dfrac{x}{2}", sp.sin(x / 2)),
    (r"\cos\tfrac{x}{t} + 1", sp.cos(x / t) + 1),
    (r"\sin(x) t", t * sp.sin(x)),
    (r"\arcsin\left(\frac{e}{A}\right)", sp.asin(e / A)),
])
def test_a_fraction_or_a_parenthesis_is_the_argument(text, value):
    (got,) = parse_chain(text).parts
    plain = got.xreplace({s: sp.Symbol(s.name) for s in got.free_symbols})  # the same names
    assert sp.simplify(plain - value) == 0, got
