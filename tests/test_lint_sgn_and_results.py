r"""``dsm lint`` reads the sign function in every spelling ``dsm check`` reads
(``\mathrm{sgn}``, ``\mathrm{sign}``, ``\operatorname{sgn}``, ``\operatorname{sign}``, ``\sgn``,
applied to a parenthesis or to one name); and a number printed for a name that an earlier
equation ``X^n = e`` determines ("the unstable balance lies at $a_- = 0.1$" after the balance's
root ``a_-^2 = ...``) is a result to check, not a definition, while the paper's own parameters
("With $b = 0.2$") stay definitions."""

import pytest

from _lint import lint_text, show
from dsm_symbolic.verdicts.lint import NOT_CHECKABLE, REFUTED, VERIFIED

SIGNS = [r"\mathrm{sgn}(x)", r"\mathrm{sign}(x)", r"\operatorname{sgn}(x)", r"\operatorname{sign}(x)",
         r"\sgn(x)", r"\sign(x)", r"\mathrm{sgn}\,x", r"\mathrm{sgn}\left(x\right)", r"\sgn x"]


def _step(tmp_path, math):
    rep = lint_text(tmp_path, r"Let $x > 0$. Then $%s$." % math)
    (got,) = [s for s in rep.steps if not s.role]
    return got, rep


@pytest.mark.parametrize("sign", SIGNS)
def test_every_spelling_of_the_sign_is_the_sign_function(tmp_path, sign):
    got, rep = _step(tmp_path, sign + r"\, x^2 = x|x|")
    assert got.verdict == VERIFIED, show(rep)
    assert "function application" not in got.reason and "upright" not in got.reason


@pytest.mark.parametrize("sign", SIGNS)
def test_a_false_edit_through_the_sign_is_not_verified(tmp_path, sign):
    got, rep = _step(tmp_path, sign + r"\, x^2 = 2x|x|")
    assert got.verdict != VERIFIED, show(rep)
    assert all(s.verdict != REFUTED for s in rep.steps)  # (lint refutes nothing through a sign)


def test_the_law_of_the_trial_paper_is_no_function_application(tmp_path):
    rep = lint_text(tmp_path, r"\begin{equation} v = -M\,\mathrm{sgn}(\varsigma) \label{eq:law} \end{equation}")
    assert "function application" not in rep.steps[0].reason, show(rep)


def test_a_paper_that_defines_sgn_otherwise_is_read_as_it_defines_it(tmp_path):
    rep = lint_text(tmp_path, "\\newcommand{\\sgn}{\\operatorname{sat}}\n"
                              r"Let $x > 0$. Then $\sgn(x)\, x^2 = x|x|$.")
    got = [s for s in rep.steps if not s.role][0]
    assert r"\operatorname{sat}" in got.latex and got.verdict != VERIFIED, show(rep)


def test_an_upright_sgn_applied_to_nothing_stays_upright_text(tmp_path):
    got, rep = _step(tmp_path, r"u_{\mathrm{sgn}} + \mathrm{sgn} = \mathrm{sgn} + u_{\mathrm{sgn}}")
    assert got.verdict == NOT_CHECKABLE and "upright text" in got.reason, show(rep)


# ------------------------------------------------------------------ values a result determines

BALANCE = r"""
\section{Balance}
The balance has the root
\begin{equation}
  a_{-}^2 = \frac{b^2}{4} . \label{eq:root}
\end{equation}
%s
\section{Example}
With $b = 0.2$ the unstable balance lies at $a_{-} = %s$.
"""


def _lint(path, body):
    path.mkdir(exist_ok=True)
    return lint_text(path, body)


def _value(tmp_path, value, before=""):
    rep = _lint(tmp_path, BALANCE % (before, value))
    (got,) = [s for s in rep.steps if s.latex.startswith("a_{-} =")]
    b = [s for s in rep.steps if s.latex.startswith("b =")]
    assert b and b[0].role == "definition" and b[0].method == "definition", show(rep)  # a parameter
    return got, rep


def test_a_value_of_a_root_the_paper_derived_is_checked_with_the_stated_sign(tmp_path):
    got, rep = _value(tmp_path, "0.1", r"Here $a_{-} > 0$.")
    assert got.verdict == VERIFIED and "following from the paper's a_{-}^2" in got.reason, show(rep)
    got, rep = _value(tmp_path / "x", "0.12", r"Here $a_{-} > 0$.")
    assert got.verdict == NOT_CHECKABLE and got.reason.startswith("does not follow"), show(rep)


def test_a_value_of_a_root_of_unstated_sign_is_a_result_but_not_verified(tmp_path):
    got, rep = _value(tmp_path, "0.1")
    assert got.role != "definition" and got.method != "definition", show(rep)
    assert got.verdict == NOT_CHECKABLE and "the positive root" in got.reason
    assert "does not state the sign of aminus" in got.reason
    got, rep = _value(tmp_path / "x", "0.12")
    assert got.verdict == NOT_CHECKABLE and got.reason.startswith("does not follow"), show(rep)


def test_an_odd_power_fixes_the_root_and_its_sign(tmp_path):
    body = (BALANCE % ("", "0.1")).replace(r"a_{-}^2 = \frac{b^2}{4}", r"a_{-}^3 = \frac{b^3}{8}")
    rep = lint_text(tmp_path, body)
    (got,) = [s for s in rep.steps if s.latex.startswith("a_{-} =")]
    assert got.verdict == VERIFIED, show(rep)
    rep = _lint(tmp_path / "x", body.replace("a_{-} = 0.1$", "a_{-} = -0.1$"))
    (got,) = [s for s in rep.steps if s.latex.startswith("a_{-} =")]
    assert got.verdict == NOT_CHECKABLE and got.reason.startswith("does not follow"), show(rep)


def test_a_value_the_values_in_force_do_not_fix_stays_a_definition(tmp_path):
    # a_-^2 = b d with d given no number: the value of a_- is the paper's choice
    body = (BALANCE % ("", "0.1")).replace(r"\frac{b^2}{4}", r"b d")
    rep = lint_text(tmp_path, body)
    (got,) = [s for s in rep.steps if s.latex.startswith("a_{-} =")]
    assert got.method == "definition", show(rep)
