"""The true extremum of a function with one square root, shown exactly in the radical
(:func:`dsm_symbolic.reading.claimsfile.extremal.nonnegative_through_radical`).

``Re N = 4U sqrt(X^2 - h^2)/(pi X^2)`` over ``X > h`` has ``f' = 0`` at ``X = sqrt(2) h`` (after
clearing the radical), and ``2U/(pi h) - f`` is ``2U (r - h)^2/(pi h (r^2 + h^2))`` with
``r = sqrt(X^2 - h^2)``: the maximum is ``2U/(pi h)``, at ``sqrt(2) h``.  ``x - 2 sqrt(x)`` over
``x > 0`` is ``(r - 1)^2 - 1`` with ``r = sqrt(x)``: the minimum is ``-1``, at ``x = 1``.
"""

import math

import pytest
import sympy as sp

from _claimsfile import run_paper
from dsm_symbolic.reading.claimsfile.extremal import nonnegative_through_radical

PAPER = r"""
\documentclass{article}
\begin{document}
The real part of the describing function has the maximum
\begin{equation}
  \max_{X_0} \operatorname{Re} N(X_0) = VALUE . \label{eq:max}
\end{equation}
The other function has the minimum
\begin{equation}
  \min_{x} (x - 2\sqrt{x}) = MIN . \label{eq:min}
\end{equation}
\end{document}
"""

HEAD = r"""
[symbols]
U = "positive"
h = "positive"
X0 = { assume = "positive", latex = 'X_0' }
x = "positive"
"""

CLAIMS = r"""
[[claims]]
id = "max"
kind = "extremum"
at = "eq:max"
of = '\frac{4U}{\pi X_0^2}\sqrt{X_0^2 - h^2}'
over = "X0"
find = "max"
assume = ['X_0 > h']

[[claims]]
id = "min"
kind = "extremum"
at = "eq:min"
of = 'x - 2\sqrt{x}'
over = "x"
find = "min"
"""


def _run(tmp_path, value, low):
    return run_paper(tmp_path, PAPER.replace("VALUE", value).replace("MIN", low), HEAD, CLAIMS)


def test_the_numbers_of_the_docstring():
    U, h = 1.0, 0.01
    f = lambda X: 4 * U * math.sqrt(X * X - h * h) / (math.pi * X * X)
    best = max(f(h * (1 + k / 1000)) for k in range(1, 5000))
    assert abs(best - 2 * U / (math.pi * h)) < 1e-4 and f(math.sqrt(2) * h) == pytest.approx(best)
    assert min(x - 2 * math.sqrt(x) for x in (k / 1000 for k in range(1, 5000))) == pytest.approx(-1)


@pytest.mark.parametrize("value, low, expected", [
    (r"\dfrac{2U}{\pi h}", "-1", ("VERIFIED", "VERIFIED")),
    (r"\dfrac{U}{\pi h}", "-2", ("REFUTED", "REFUTED")),       # half the maximum; twice the minimum
    (r"\dfrac{4U}{\pi h}", "0", ("REFUTED", "REFUTED")),       # a bound never attained; not a bound
])
def test_the_extremum_is_decided_against_the_true_one(tmp_path, value, low, expected):
    r = _run(tmp_path, value, low)
    assert (r["max"].verdict.value, r["min"].verdict.value) == expected, (r["max"].outcome.why, r["min"].outcome.why)


def test_a_wrong_maximum_names_the_true_one_and_its_argument(tmp_path):
    r = _run(tmp_path, r"\dfrac{U}{\pi h}", "-2")
    out = r["max"].outcome
    assert out.extra["true_value"] == "2*U/(pi*h)" and out.extra["argument"] == {"X0": "sqrt(2)*h"}, out.why
    assert "the max is 2*U/(pi*h), attained at X0 = sqrt(2)*h" in out.why
    low = r["min"].outcome
    assert low.extra["true_value"] == "-1" and low.extra["argument"] == {"x": "1"}, low.why


def test_the_radical_argument_needs_the_whole_dependence_through_it():
    X, h, U = sp.symbols("X h U", positive=True)
    f = 4 * U * sp.sqrt(X**2 - h**2) / (sp.pi * X**2)
    assert nonnegative_through_radical(2 * U / (sp.pi * h) - f, X, [X > h])
    assert not nonnegative_through_radical(U / (sp.pi * h) - f, X, [X > h])          # false: not shown
    assert not nonnegative_through_radical(2 * U / (sp.pi * h) - f + X, X, [X > h])  # X odd outside
    x = sp.Symbol("x", positive=True)
    assert nonnegative_through_radical(x - 2 * sp.sqrt(x) + 1, x, [])
    assert not nonnegative_through_radical(x - 2 * sp.sqrt(x) + sp.Rational(1, 2), x, [])
