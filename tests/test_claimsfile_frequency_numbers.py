r"""A frequency equation printed with numbers for the parameters (``0.1\Omega^2 - 1 = 0``) is
the loop's at the parameters' values (the claim's assumptions ``T_2 = 1/10``, then the
examples): it was UNDECIDED, "no parameter occurs linearly in both frequency equations"."""

import pytest

from _claimsfile import run_paper

HEAD = r"""
[symbols]
K = { assume = "positive", example = "2" }
T_1 = { assume = "positive", latex = 'T_1', example = "1" }
T_2 = { assume = "positive", latex = 'T_2'%s }
Omega = { assume = "positive", latex = '\Omega' }

[models.m]
loop = { transfer_function = '\frac{K}{s(T_1 s + 1)(T_2 s + 1)}' }
nonlinearity = { kind = "relay", amplitude = "1" }
"""

PAPER = r"""
\documentclass{article}
\begin{document}
At the example values the phase condition reads $%s$.
\end{document}
"""

CLAIM = """
[[claims]]
id = "eq"
kind = "hb_frequency"
at = { after = "reads", math = '%s' }
model = "m"
variable = "Omega"
%s
"""


@pytest.mark.parametrize("printed, verdict", [
    (r"0.1\,\Omega^2 - 1 = 0", "VERIFIED"),
    (r"\Omega^2 = 10", "VERIFIED"),                       # a rewrite
    (r"\frac{1}{10}\Omega^2 = 1", "VERIFIED"),
    (r"\Omega^2 = 11", "REFUTED"),                        # a false edit, exact
    (r"0.11\,\Omega^2 - 1 = 0", "UNDECIDED"),             # decimals: perhaps rounded
])
def test_a_numeric_frequency_equation_at_the_values(tmp_path, printed, verdict):
    got = run_paper(tmp_path, PAPER % printed, HEAD % ', example = "1/10"', CLAIM % (printed, ""))["eq"]
    assert got.verdict.value == verdict, got.outcome.why
    got = run_paper(tmp_path, PAPER % printed, HEAD % "", CLAIM % (printed, "assume = ['T_2 = 1/10']"))["eq"]
    assert got.verdict.value == verdict, got.outcome.why


def test_a_parameter_without_a_value_is_undecided(tmp_path):
    got = run_paper(tmp_path, PAPER % r"\Omega^2 = 10", HEAD % "", CLAIM % (r"\Omega^2 = 10", ""))["eq"]
    assert got.verdict.value == "UNDECIDED" and "no value" in got.outcome.why, got.outcome.why
