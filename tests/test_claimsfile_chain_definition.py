"""A chain whose first ``=`` introduces a name the file leaves free (``V = a b = ...``, ``V``
declared, with no definition, example or value) is read both ways: the first step as the
definition of ``V``, and as a claim about a free ``V``.  It is VERIFIED when the later steps
hold (saying how step 1 was read), REFUTED only when a later step fails too, UNDECIDED when
only the free reading fails; a name the file defines or gives a value keeps the free reading."""

import pytest

from _claimsfile import run_paper

PAPER = r"""
The product of the gains,
\begin{equation}
  %s \label{eq:v}
\end{equation}
is what matters.%s
"""
HEAD = r"""
[symbols]
a = "positive"
b = "positive"
V = { assume = "positive"%s }
%s
"""
CLAIMS = """
[[claims]]
id = "v"
kind = "chain"
at = "eq:v"
"""


def _run(tmp_path, latex, symbol="", extra="", prose=""):
    out = run_paper(tmp_path, PAPER % (latex, prose), HEAD % (symbol, extra), CLAIMS)["v"]
    return out.verdict.value, out


@pytest.mark.parametrize("latex", [
    r"V = a b = \frac{a^2 b + a b^2}{a + b}",
    r"V = a b = \frac{b^2 a + b a^2}{b + a}",   # an equivalent rewrite keeps the verdict
    r"V = \sqrt{a^2 b^2} = a b",
])
def test_first_step_read_as_the_definition(tmp_path, latex):
    verdict, out = _run(tmp_path, latex)
    assert verdict == "VERIFIED"
    assert "read as the definition of V" in out.outcome.why
    assert out.outcome.extra["reading"] == "step 1 defines V"


def test_a_false_later_step_is_refuted_under_both_readings(tmp_path):
    verdict, out = _run(tmp_path, r"V = a b = \frac{a^2 b + a b}{a + b}")
    assert verdict == "REFUTED"
    assert "step 2 of 2" in out.outcome.why and "free V" in out.outcome.why
    # the counterexample is a point of the parameters, V not among them (it is defined)
    assert set(out.outcome.counterexample) == {"a", "b"}


def test_a_lone_first_step_claims_nothing_as_a_definition(tmp_path):
    verdict, out = _run(tmp_path, r"V = a b")
    assert verdict == "UNDECIDED"
    assert "may be the definition of V" in out.outcome.why
    assert out.outcome.counterexample is None


@pytest.mark.parametrize("symbol, extra, prose, verdict", [
    # the file defines V as a b: the chain holds as written
    ("", "[[definitions]]\nlatex = 'V := a b'\n", "", "VERIFIED"),
    # the file defines V otherwise: step 1 is false
    ("", "[[definitions]]\nlatex = 'V := 2 a b'\n", "", "REFUTED"),
    # an example value makes V a parameter: the free reading alone
    (', example = "3"', "", "", "REFUTED"),
    # the paper states another value of V elsewhere: the free reading alone
    ("", "", r" Elsewhere $V = a + b$.", "REFUTED"),
])
def test_a_name_the_file_or_paper_gives_keeps_the_free_reading(tmp_path, symbol, extra, prose, verdict):
    got, out = _run(tmp_path, r"V = a b = \frac{a^2 b + a b^2}{a + b}", symbol, extra, prose)
    assert got == verdict
    assert "read as the definition" not in (out.outcome.why or "")


def test_a_name_that_stays_in_the_chain_is_no_new_name(tmp_path):
    # V on both sides: the first relation is no definition
    verdict, out = _run(tmp_path, r"V = a b = V + 1")
    assert verdict == "REFUTED"
    assert "read as the definition" not in (out.outcome.why or "")


def test_a_later_step_left_open_leaves_the_chain_undecided_naming_both_readings(tmp_path):
    # the value before \approx still holds a and b: open under the definition reading, while the
    # free reading refutes step 1; refuted under one reading only, the chain is UNDECIDED
    verdict, out = _run(tmp_path, r"V = a b \approx 0.5")
    assert verdict == "UNDECIDED"
    assert "read as the definition of V" in out.outcome.why and "free V" in out.outcome.why
    assert out.outcome.extra["as_read"] == "REFUTED" and len(out.outcome.extra["readings"]) == 2
    assert out.outcome.counterexample is None
