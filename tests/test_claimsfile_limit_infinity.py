r"""A limit of a rational function at infinity is taken by the degrees (lower: 0; equal: the
leading coefficients' quotient), never "by continuity": the value at infinity was NaN, and a
true ``\lim_{T\to\infty}\frac{2T+1}{T+3} = 2`` came out REFUTED."""

import pytest

from _claimsfile import run_paper

HEAD = r"""
[symbols]
T = "positive"
a = "positive"
b = "positive"
"""

PAPER = r"""
\documentclass{article}
\begin{document}
For large $T$, $%s$.
\end{document}
"""

CLAIM = """
[[claims]]
id = "l"
kind = "limit"
at = { after = "For large", math = '%s' }
"""


@pytest.mark.parametrize("text, verdict", [
    (r"\lim_{T \to \infty} \frac{2T + 1}{T + 3} = 2", "VERIFIED"),
    (r"\lim_{T \to \infty} \frac{2T + 1}{T + 3} = 3", "REFUTED"),
    (r"\lim_{T \to \infty} \frac{T + 1}{T^2 + 1} = 0", "VERIFIED"),
    (r"\lim_{T \to \infty} \frac{T + 1}{T^2 + 1} = 1", "REFUTED"),
    (r"\lim_{T \to \infty} \frac{a T + 1}{b T + 3} = \frac{a}{b}", "VERIFIED"),
    (r"\lim_{T \to \infty} \frac{a T + 1}{b T + 3} = \frac{b}{a}", "REFUTED"),
    (r"\lim_{T \to -\infty} \frac{2T + 1}{T + 3} = 2", "VERIFIED"),
    (r"\lim_{T \to 0} \frac{2T + 1}{T + 3} = \frac{1}{3}", "VERIFIED"),    # a finite point: continuity
])
def test_a_rational_limit_at_infinity(tmp_path, text, verdict):
    got = run_paper(tmp_path, PAPER % text, HEAD, CLAIM % text)["l"]
    assert got.verdict.value == verdict, got.outcome.why
    assert "nan" not in str(got.outcome.derived).lower()
