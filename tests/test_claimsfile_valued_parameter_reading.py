r"""A name declared with an ``example`` value before a parenthesis is a number times it
(``T_a(\omega^\star)^2``), never a function applied: a false frequency polynomial so written was
UNDECIDED ("T_a(...) may be a function applied"), and written ``T_a\,(\omega^\star)^2`` REFUTED.
A declared name without a value keeps the doubt (it may be a signal ``x(\omega)``)."""

import pytest

from _claimsfile import run_paper

HEAD = r"""
[symbols]
T_a = { assume = "positive", latex = 'T_a', %s }
T_m = { assume = "positive", latex = 'T_m', example = "1/10" }
w = { assume = "positive", latex = '\omega^\star' }
"""

PAPER = r"""
\documentclass{article}
\begin{document}
Hence $%s$ for all values.
\end{document}
"""

CLAIM = """
[[claims]]
id = "c"
kind = "statement"
at = { after = "Hence", math = '%s' }
"""


@pytest.mark.parametrize("text, verdict", [
    (r"T_a(\omega^\star)^2 + T_m\omega^\star = \omega^\star(T_a\omega^\star + T_m)", "VERIFIED"),
    (r"T_a(\omega^\star)^2 - T_m\omega^\star = \omega^\star(T_a\omega^\star + T_m)", "REFUTED"),
    (r"T_a\,(\omega^\star)^2 - T_m\omega^\star = \omega^\star(T_a\omega^\star + T_m)", "REFUTED"),
])
def test_a_valued_parameter_before_a_parenthesis_is_a_factor(tmp_path, text, verdict):
    got = run_paper(tmp_path, PAPER % text, HEAD % 'example = "1/400"', CLAIM % text)["c"]
    assert got.verdict.value == verdict, got.outcome.why


def test_a_name_without_a_value_keeps_the_doubt(tmp_path):
    text = r"T_a(\omega^\star)^2 - T_m\omega^\star = \omega^\star(T_a\omega^\star + T_m)"
    head = HEAD.replace(", %s }", " }")
    assert 'latex = \'T_a\' }' in head
    got = run_paper(tmp_path, PAPER % text, head, CLAIM % text)["c"]
    assert got.verdict.value == "UNDECIDED", got.outcome.why
    assert "may be a function applied" in got.outcome.why
