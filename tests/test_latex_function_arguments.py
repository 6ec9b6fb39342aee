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


w, theta, thetadot, y, f, K, mu = sp.symbols("omega theta thetadot y f K mu")


@pytest.mark.parametrize("text, value", [
    (r"\sin\omega t", sp.sin(w * t)),                   # the names juxtaposed after it
    (r"\sin 2x", sp.sin(2 * x)),
    (r"\sin 2\pi f t", sp.sin(2 * sp.pi * f * t)),
    (r"\cos\omega t\,\sin\omega t", sp.cos(w * t) * sp.sin(w * t)),
    (r"\cos\mu\,K", K * sp.cos(mu)),                    # a space ends it
    (r"\sin\omega t / 2", sp.sin(w * t) / 2),           # an operator ends it
    (r"\cos\theta\dot\theta", thetadot * sp.cos(theta)),  # a decorated name is a factor of its own
    (r"\sin x\cos y", sp.sin(x) * sp.cos(y)),           # another function
])
def test_a_bare_argument_runs_over_the_names_after_it(text, value):
    (got,) = parse_chain(text).parts
    plain = got.xreplace({s: sp.Symbol(s.name) for s in got.free_symbols})
    assert sp.simplify(plain - value) == 0, got


@pytest.mark.parametrize("text", [r"\sin\omega t^2", r"\sin x^2"])
def test_a_power_inside_a_bare_argument_is_ambiguous(text):
    from dsm_symbolic.errors import ParseError

    with pytest.raises(ParseError, match="ambiguous"):
        parse_chain(text)
