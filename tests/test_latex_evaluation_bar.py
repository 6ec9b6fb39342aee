r"""What papers print around a value: the evaluation bar ``\left. X \right|_{x = a}`` (``X`` at
``x = a``), and the dotless ``\jmath``/``\imath`` as the letters ``j``/``i`` (the imaginary unit
where the paper uses it so)."""

import pytest
import sympy as sp

from _claimsfile import run_paper
from dsm_symbolic.errors import ParseError
from dsm_symbolic.reading.latex.convert import parse_chain
from dsm_symbolic.reading.latex.source import dotless

x, y, a = sp.symbols("x y a")


@pytest.mark.parametrize("latex, value", [
    (r"\left.\frac{x^2}{y}\right|_{x = 2y}", 4 * y),
    (r"\left. x + 1 \right|_{x=0}", sp.Integer(1)),
    (r"2\left. x^2\right|_{x = a} + 1", 2 * a ** 2 + 1),
    (r"\left. x y \right\vert_{y = x}", x ** 2),
])
def test_the_evaluation_bar_is_the_value_at_its_point(latex, value):
    assert str(parse_chain(latex).parts[0]) == str(value)


@pytest.mark.parametrize("latex, why", [
    (r"\left. x \right|", "needs its point"),
    (r"\left. x \right|_{x}", "one equation"),
    (r"\left. x \right|_{1 = x}", "a name set to an expression"),
])
def test_an_evaluation_bar_without_a_point_is_refused_in_one_line(latex, why):
    with pytest.raises(ParseError, match=why):
        parse_chain(latex)


def test_the_dotless_letters_are_the_letters_offsets_kept():
    assert parse_chain(r"G(\jmath\Omega) + \imath x").parts[0] == parse_chain(r"G(j\Omega) + i x").parts[0]
    text = r"a \jmath\Omega, \jmathx"
    assert dotless(text) == "a j     \\Omega, \\jmathx" and len(dotless(text)) == len(text)


PAPER = r"""
\documentclass{article}
\begin{document}
\begin{equation}
  \left.\frac{K}{\jmath\Omega(\jmath\Omega T + 1)}\right|_{\Omega = 1/T}
    = -\frac{K T}{2}(1 + \jmath) . \label{eq:bar}
\end{equation}
\end{document}
"""

HEAD = r"""
[paper]
imaginary_unit = "j"

[symbols]
K = "positive"
T = "positive"
Omega = { assume = "positive", latex = '\Omega' }
"""

CLAIM = '\n[[claims]]\nid = "bar"\nkind = "identity"\nat = "eq:bar"\n'


def test_an_identity_with_an_evaluation_bar_and_jmath(tmp_path):
    assert str(run_paper(tmp_path, PAPER, HEAD, CLAIM)["bar"].verdict) == "VERIFIED"
    wrong = PAPER.replace(r"(1 + \jmath)", r"(1 - \jmath)")
    r = run_paper(tmp_path, wrong, HEAD, CLAIM.replace('"bar"\nkind', '"bar"\nexpected = "REFUTED"\nreason = "the sign"\nkind'))["bar"]
    assert str(r.verdict) == "REFUTED", r.outcome.why
