r"""The variable of a printed frequency equation is its unknown, even where a later claim names
the root (``define``): the equation was compared with the root substituted, so a true equation
came out UNDECIDED ("no parameter occurs linearly in both frequency equations")."""

import pytest

from _claimsfile import run_paper

HEAD = r"""
[symbols]
K = { assume = "positive", example = "2" }
T_1 = { assume = "positive", latex = 'T_1', example = "1" }
T_2 = { assume = "positive", latex = 'T_2', example = "1/10" }
Omega = { assume = "positive", latex = '\Omega' }

[models.m]
loop = { transfer_function = '\frac{K}{s(T_1 s + 1)(T_2 s + 1)}' }
nonlinearity = { kind = "relay", amplitude = "1" }
"""

PAPER = r"""
\documentclass{article}
\begin{document}
The phase condition is
\begin{equation}
  %s \label{eq:poly}
\end{equation}
whose positive root is
\begin{equation}
  \Omega = \frac{1}{\sqrt{T_1 T_2}} . \label{eq:root}
\end{equation}
\end{document}
"""

EQUATION = """
[[claims]]
id = "poly"
kind = "hb_frequency"
at = "eq:poly"
model = "m"
variable = "Omega"
"""

ROOT = """
[[claims]]
id = "root"
kind = "hb_frequency"
at = "eq:root"
model = "m"
define = "Omega"
"""


@pytest.mark.parametrize("later", [ROOT, ""])
@pytest.mark.parametrize("printed, verdict", [
    (r"T_1 T_2\Omega^2 - 1 = 0", "VERIFIED"),
    (r"\Omega^2 = \frac{1}{T_1 T_2}", "VERIFIED"),     # a rewrite
    (r"T_1 T_2\Omega^2 - 2 = 0", "REFUTED"),           # a false edit
])
def test_the_equation_is_in_its_variable_whatever_names_the_root(tmp_path, later, printed, verdict):
    got = run_paper(tmp_path, PAPER % printed, HEAD, EQUATION + later)
    assert got["poly"].verdict.value == verdict, got["poly"].outcome.why
    if later:
        assert got["root"].verdict.value == "VERIFIED", got["root"].outcome.why
