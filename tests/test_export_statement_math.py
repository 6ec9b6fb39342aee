r"""A claim's statement in the LaTeX export: its printed math in math mode when it holds only
LaTeX's and amsmath's own commands and is whole; otherwise the text escaped, as before (a macro
of the paper's preamble, ``\sign``, or a statement cut short would not compile)."""

import pytest

from dsm_symbolic.outputs.printing import escape_text, statement_latex


@pytest.mark.parametrize("text, out", [
    (r"equation of the signals of model m: T \ddot y + \dot y = K u , \label{eq:plant}",
     r"equation of the signals of model m: $T \ddot y + \dot y = K u$"),
    (r"limit as T_a -> 0: \lim_{T_a \to 0} \hat y_{\mathrm{r}} = 0",
     r"limit as T\_a -\textgreater{} 0: $\lim_{T_a \to 0} \hat y_{\mathrm{r}} = 0$"),
    (r"equation: u = -r_1\,\operatorname{sign}(y)", r"equation: $u = -r_1\,\operatorname{sign}(y)$"),
])
def test_whole_standard_math_is_typeset(text, out):
    assert statement_latex(text) == out


@pytest.mark.parametrize("text", [
    r"value: \sign(x) = 1",                                # a macro of the paper
    r"chain of 2 steps: \left(1 + \frac{a}{b}\right) = \frac{a}{",   # cut short
    r"statement: a = 1 $ b",
    r"statement: 50 % of x",
    "no math at all",
    r"value: x = 1 \\ y = 2",                              # a row break
])
def test_anything_else_stays_text(text):
    assert statement_latex(text) == escape_text(text)
