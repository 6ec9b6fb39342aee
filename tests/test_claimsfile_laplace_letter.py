"""A paper that writes the Laplace variable as another letter (``W(p) = ...``, where ``s`` is its
sliding variable) prints it as the function's argument: that letter is the model's ``s``.  Read
as an independent parameter instead, a true transfer function was REFUTED for its notation."""

import pytest

from _claimsfile import run_paper

HEAD = r"""
[paper]
functions = ["W"]

[symbols]
K = "positive"
tau = "positive"
p = "real"

[models.m]
loop = { transfer_function = '\frac{K}{s(\tau s + 1)}' }
nonlinearity = { kind = "relay", amplitude = "1" }
"""

PAPER = r"""
\documentclass{article}
\begin{document}
The sliding variable $s$ is driven through the lag; in the Laplace variable $p$ the loop is
\begin{equation}
  %s \label{eq:W}
\end{equation}
\end{document}
"""

CLAIM = """
[[claims]]
id = "tf"
kind = "transfer_function"
at = "eq:W"
model = "m"
input = "feedback"
"""


@pytest.mark.parametrize("printed, verdict", [
    (r"W(p) = \frac{K}{p(\tau p + 1)}", "VERIFIED"),
    (r"W(p) = \frac{K}{p\,(1 + p\tau)}", "VERIFIED"),          # a rewrite
    (r"W(p) = \frac{K}{p(\tau p - 1)}", "REFUTED"),            # a false edit
    (r"W(p) = \frac{2K}{p(\tau p + 1)}", "REFUTED"),
    (r"W(s) = \frac{K}{s(\tau s + 1)}", "VERIFIED"),           # the usual letter, unchanged
])
def test_the_function_s_argument_is_the_laplace_variable(tmp_path, printed, verdict):
    got = run_paper(tmp_path, PAPER % printed, HEAD, CLAIM)["tf"]
    assert got.verdict.value == verdict, got.outcome.why


def test_a_printed_side_with_no_s_and_no_argument_is_not_refuted(tmp_path):
    got = run_paper(tmp_path, PAPER % r"\frac{K}{p(\tau p + 1)}", HEAD, CLAIM)["tf"]
    assert got.verdict.value == "UNDECIDED", got.outcome.why
    assert "holds no s" in got.outcome.why
