"""An extremum's printed value is decided in two halves, the bound and its attainment; what a
prover method verified is named as the bound, not as the value (a bound that is not attained
is no maximum)."""

import pytest

from _claimsfile import run_paper
from dsm_symbolic.decision.prover import core

PAPER = r"""
\documentclass{article}
\begin{document}
The describing function is largest at $A = \sqrt{2}\,\Delta$, where its maximum is
$\frac{4c}{\pi\Delta}$.
\end{document}
"""

HEAD = r"""
[symbols]
c = "positive"
Delta = "positive"
A = "positive"
"""

CLAIMS = r"""
[[claims]]
id = "max"
kind = "extremum"
at = { sentence = "where its maximum is", latex = '\frac{4c}{\pi\Delta}' }
of = '\frac{4c}{\pi A}\sqrt{1 - \frac{\Delta^2}{A^2}}'
over = "A"
find = "max"
assume = ['A > \Delta']
"""


def test_a_bound_that_is_not_attained_is_refuted_with_the_true_maximum(tmp_path):
    r = run_paper(tmp_path, PAPER, HEAD, CLAIMS)["max"]
    assert str(r.verdict) == "REFUTED", r.outcome.why
    assert "is a bound but not the max" in r.outcome.why and "2*c/(pi*Delta)" in r.outcome.why


@pytest.fixture
def named_methods():
    core.set_default_methods(("exact", "interval"))
    yield
    core.set_default_methods(None)


def test_an_undecided_bound_says_it_is_the_bound(tmp_path, named_methods):
    r = run_paper(tmp_path, PAPER, HEAD, CLAIMS)["max"]
    assert str(r.verdict) == "UNDECIDED", r.outcome.why
    assert r.outcome.why.startswith("the bound 4*c*sqrt(1 - Delta**2/A**2)/(pi*A) <= 4*c/(pi*Delta)"), r.outcome.why
    assert "attainment not yet tried" in r.outcome.why
