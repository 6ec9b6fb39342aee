"""A refuted claim's counterexample is a point of every parameter its statement holds,
re-checked exactly, even when SymPy settles the sign from the declarations alone; its reason
is whole: a long formula is shortened (``...`` for whole subexpressions), never cut."""

import re

import pytest
import sympy as sp

from dsm_symbolic.reading.claimsfile.compiled import brief
from _claimsfile import run_paper

PAPER = r"""
The quantity $q$ increases with $x$.
"""
HEAD = r"""
[symbols]
a = "positive"
b = "positive"
c = "positive"
x = "positive"
"""
CLAIMS = r"""
[[claims]]
id = "m"
kind = "monotone"
at = { sentence = "increases with", latex = '%s' }
over = "x"
direction = "%s"
"""
#: long enough that its derivative does not fit on a line
LONG = r"\frac{a + b}{x + \sqrt{x^2 + 4 a b c x + (a + b + c)^2}}"


def _run(tmp_path, latex, direction):
    out = run_paper(tmp_path, PAPER, HEAD, CLAIMS % (latex, direction))["m"]
    return out.verdict.value, out.outcome


def _balanced(text):
    return text.count("(") == text.count(")")


@pytest.mark.parametrize("latex, direction, verdict", [
    (r"\frac{a b}{x}", "increasing", "REFUTED"),     # dq/dx = -ab/x^2 < 0 by the declarations
    (r"\frac{a b}{x}", "decreasing", "VERIFIED"),
    (r"\frac{b a}{x}", "decreasing", "VERIFIED"),    # an equivalent rewrite keeps the verdict
    (LONG, "increasing", "REFUTED"),
    (LONG, "decreasing", "VERIFIED"),
])
def test_verdicts(tmp_path, latex, direction, verdict):
    assert _run(tmp_path, latex, direction)[0] == verdict


@pytest.mark.parametrize("latex", [r"\frac{a b}{x}", LONG])
def test_the_counterexample_fixes_every_parameter(tmp_path, latex):
    verdict, out = _run(tmp_path, latex, "increasing")
    assert verdict == "REFUTED"
    q = {r"\frac{a b}{x}": {"a", "b", "x"}, LONG: {"a", "b", "c", "x"}}[latex]
    assert set(out.counterexample) == q
    # the point refutes: the derivative's sign there is not the claimed one
    a, b, c, x = sp.symbols("a b c x", positive=True)
    e = (a * b / x if latex != LONG else
         (a + b) / (x + sp.sqrt(x**2 + 4 * a * b * c * x + (a + b + c)**2)))
    point = {s: sp.Rational(out.counterexample[s.name]) for s in (a, b, c, x) if s.name in out.counterexample}
    assert sp.diff(e, x).xreplace(point) <= 0


def test_the_reason_is_whole(tmp_path):
    verdict, out = _run(tmp_path, LONG, "increasing")
    formula = re.match(r"d/dx = (.*?): counterexample", out.why).group(1)
    assert _balanced(formula) and "..." in formula and len(formula) <= 130
    assert "re-checked exactly" in out.why


def test_brief_shortens_whole_subexpressions():
    a, b, x = sp.symbols("a b x", positive=True)
    e = (a + b) / (x + sp.sqrt(x**2 + 4 * a * b * x + (a + b)**2))
    text = brief(e, 40)
    assert len(text) <= 40 and _balanced(text) and "..." in text
    assert brief(a + b, 40) == "a + b"  # short enough: as printed
