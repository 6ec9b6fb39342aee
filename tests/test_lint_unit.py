"""dsm lint's imaginary unit: the paper's own use decides it, whatever its frequency is named.

A paper that writes ``L(\\mathrm{j}\\nu)`` for a function ``L(s)`` it defines, ``s = j\\nu`` or
``j^2 = -1`` uses ``j`` as the imaginary unit; the name ``\\nu`` (or ``w``, ``\\lambda``) plays no
part.  A ``j`` that is an index (``x_j``, ``\\sum_j``) stays an index.  For each reading a true
step is never REFUTED, a false one never VERIFIED, and a renamed frequency keeps every verdict.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from _lint import lint_text

from dsm_symbolic.verdicts.lint import NOT_CHECKABLE, REFUTED, VERIFIED, lint_file
from dsm_symbolic.verdicts.lint import functions as F

#: a paper whose frequency is ``\nu``, with one false step (a ``2\zeta^2`` for ``4\zeta^2``)
PAPER = Path(__file__).parent / "data" / "readings" / "paper.tex"
WRONG = r"\frac{k}{-2\zeta T\nu^2 + \mathrm{j}\nu\left(1 - T^2\nu^2\right)}"



def verdicts(rep):
    return [(s.line, s.verdict) for s in rep.steps]


def test_the_nu_paper_has_its_false_step_refuted_and_no_true_step_refuted():
    rep = lint_file(PAPER)
    refuted = [s for s in rep.steps if s.verdict == REFUTED]
    assert [s.latex.startswith(WRONG) for s in refuted] == [True], refuted
    chain = [s.verdict for s in rep.steps if s.line == 31]
    assert chain == [VERIFIED, VERIFIED, REFUTED]
    parts = [s for s in rep.steps if "operatorname{Re}" in s.latex or "operatorname{Im}" in s.latex]
    assert sum(s.verdict == VERIFIED for s in parts) >= 3
    assert not any("may be the imaginary unit" in s.reason for s in rep.steps)


@pytest.mark.parametrize("name", [r"\omega", r"\lambda", "w", r"\theta"])
def test_renaming_the_frequency_keeps_every_verdict(tmp_path, name):
    text = PAPER.read_text()
    renamed = re.sub(r"\\nu(?![A-Za-z])", lambda m: f" {name} ", text)  # (\varepsilon w _...)
    f = tmp_path / "renamed.tex"
    f.write_text(renamed)
    assert verdicts(lint_file(f)) == verdicts(lint_file(PAPER))


_FN = r"""Let $\mu > 0$ and
\begin{equation} G(s) = \frac{1}{s + \mu} . \end{equation}
Then
\begin{equation} G(%(u)s\nu) = \frac{1}{\mu + %(u)s\nu} = %(rhs)s . \end{equation}
"""
TRUE = r"\frac{\mu - %(u)s\nu}{\mu^2 + \nu^2}"
FALSE = r"\frac{\mu + %(u)s\nu}{\mu^2 + \nu^2}"


@pytest.mark.parametrize("u", ["j", r"\mathrm{j}", "i", r"\mathrm{i}"])
def test_a_function_of_s_at_the_unit_times_a_name_decides_both_ways(tmp_path, u):
    good = lint_text(tmp_path, _FN % {"u": u, "rhs": TRUE % {"u": u}})
    bad = lint_text(tmp_path, _FN % {"u": u, "rhs": FALSE % {"u": u}})
    assert good.steps[-1].verdict == VERIFIED, good.steps[-1].reason
    assert bad.steps[-1].verdict == REFUTED, bad.steps[-1].reason


def test_an_equivalent_rewrite_keeps_the_verdict(tmp_path):
    body = _FN % {"u": "j", "rhs": r"\frac{1}{\mu + j\nu}\cdot\frac{\mu - j\nu}{\mu - j\nu}"}
    assert lint_text(tmp_path, body).steps[-1].verdict == VERIFIED


@pytest.mark.parametrize("says", [r"$s = j\nu$", r"$j^2 = -1$", r"$j = \sqrt{-1}$"])
def test_the_paper_saying_what_j_is_makes_it_the_unit(tmp_path, says):
    body = (rf"With {says} we have $\frac{{1}}{{1 + j\nu}} = \frac{{1 - j\nu}}{{(1 + j\nu)(1 - j\nu)}}"
            r" = \frac{1 - j\nu}{1 + \nu^2}$.")
    assert F.imaginary_unit([says.strip("$")]) == "j"
    assert lint_text(tmp_path, body).steps[-1].verdict == VERIFIED
    false = body.replace(r"= \frac{1 - j\nu}{1 + \nu^2}", r"= \frac{1 + j\nu}{1 + \nu^2}")
    assert false != body
    assert lint_text(tmp_path, false).steps[-1].verdict == REFUTED


@pytest.mark.parametrize("index", [r"For each $x_j$ we have $x_j > 0$.",
                                   r"Summing, $\sum_j x_j = 1$.",
                                   r"For $j = 1$ the bound holds."])
def test_an_index_j_is_never_the_unit(tmp_path, index):
    body = _FN % {"u": "j", "rhs": FALSE % {"u": "j"}} + index
    rep = lint_text(tmp_path, body)
    assert rep.counts[REFUTED] == 0, [(s.latex, s.reason) for s in rep.steps]
    first, last = [s for s in rep.steps if "j\\nu" in s.latex and "mu +" in s.latex]
    assert first.verdict == VERIFIED  # G at j nu is its body there, whatever j is
    assert last.verdict == NOT_CHECKABLE and "imaginary unit" in last.reason
    assert F.imaginary_unit([r"G(s) = \frac{1}{s}", r"G(j\nu) = 1", index.split("$")[1]]) is None


def test_a_letter_before_a_name_without_such_use_is_not_the_unit():
    # a function of a, not of s, at j k; no s = j..., no j^2 = -1: nothing says j is the unit
    assert F.imaginary_unit([r"W(a) = \frac{1}{a}", r"W(j k) = \frac{1}{jk}"]) is None
    assert F.imaginary_unit([r"x = j\nu"]) is None
    assert F.imaginary_unit([r"G(s) = \frac{1}{s}", r"G(\sigma) = 1"]) is None
