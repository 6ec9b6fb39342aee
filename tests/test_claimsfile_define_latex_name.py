r"""A describing or transfer function claim may ``define`` its function by the name the paper
prints (``define = "N_0"`` for ``N_0(A)``), as well as by the reader's name (``N0``): the
defining display then reads ``N_0(A)`` as that function applied, and later claims may apply it.
Before, ``N_0`` was refused as an undeclared symbol ``N0`` unless also listed in
``[paper] functions``."""

import pytest

from _claimsfile import run_paper

HEAD = r"""
[symbols]
M = { assume = "positive", example = "1" }
A = "positive"
K = { assume = "positive", example = "2" }
Aw = { assume = "positive", latex = 'A_w' }

[models.m]
loop = { transfer_function = '\frac{K}{s(s + 1)^2}' }
nonlinearity = { kind = "relay", amplitude = "M" }
"""

PAPER = r"""
\documentclass{article}
\begin{document}
The relay's describing function is
\begin{equation}
  N_0(A) = %s \label{eq:N}
\end{equation}
and so $N_0(A_w) = \frac{4M}{\pi A_w}$ at the amplitude $A_w$.
\end{document}
"""

CLAIM = """
[[claims]]
id = "df"
kind = "describing_function"
at = "eq:N"
model = "m"
define = "%s"
"""

LATER = r"""
[[claims]]
id = "later"
kind = "statement"
at = { after = "and so", math = 'N_0(A_w) = \frac{4M}{\pi A_w}' }
depends_on = ["df"]
"""


@pytest.mark.parametrize("name", ["N_0", "N_{0}", "N0"])
@pytest.mark.parametrize("printed, verdict", [
    (r"\frac{4M}{\pi A}", "VERIFIED"),
    (r"\frac{4}{\pi}\,\frac{M}{A}", "VERIFIED"),   # a rewrite
    (r"\frac{2M}{\pi A}", "REFUTED"),              # a false edit
])
def test_a_latex_define_name_is_the_function_the_display_applies(tmp_path, name, printed, verdict):
    got = run_paper(tmp_path, PAPER % printed, HEAD, CLAIM % name)["df"]
    assert got.verdict.value == verdict, got.outcome.why


def test_a_later_claim_applies_the_defined_function(tmp_path):
    got = run_paper(tmp_path, PAPER % r"\frac{4M}{\pi A}", HEAD, CLAIM % "N_0" + LATER)
    assert got["later"].verdict.value == "VERIFIED", got["later"].outcome.why
    edited = (PAPER % r"\frac{4M}{\pi A}").replace(r"and so $N_0(A_w) = \frac{4M}{\pi A_w}$",
                                                   r"and so $N_0(A_w) = \frac{2M}{\pi A_w}$")
    later = LATER.replace(r"math = 'N_0(A_w) = \frac{4M}{\pi A_w}'", r"math = 'N_0(A_w) = \frac{2M}{\pi A_w}'")
    got = run_paper(tmp_path, edited, HEAD, CLAIM % "N_0" + later)
    assert got["later"].verdict.value == "REFUTED", got["later"].outcome.why
