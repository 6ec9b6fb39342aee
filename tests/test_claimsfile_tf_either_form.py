r"""A transfer_function claim without ``input``: the paper's convention is either form (the
switch form ``G_sw`` or the feedback form ``P = -G_sw``), so the printed function is the form it
equals and is refuted only if it is neither.  It was compared with the switch form alone: a true
feedback-form ``G_0(s)`` came out REFUTED (or UNDECIDED), and a planted sign error was refuted
for the convention."""

import pytest

from _claimsfile import run_paper

HEAD = r"""
[symbols]
K = { assume = "positive", example = "2" }
mu = { assume = "positive", example = "1/10" }
omega = "positive"

[models.m]
loop = { A = [['0', '1'], ['0', '-1/\mu']], B = [['0'], ['K/\mu']], C = [['1', '0']] }
nonlinearity = { kind = "relay", amplitude = "1" }
"""

PAPER = r"""
\documentclass{article}
\begin{document}
The loop is
\begin{equation}
  W(s) = %s \label{eq:W}
\end{equation}
so that $\operatorname{Re} W(j\omega) = %s$.
\end{document}
"""

CLAIMS = """
[paper]
imaginary_unit = "j"

[[claims]]
id = "tf"
kind = "transfer_function"
at = "eq:W"
model = "m"
define = "W"
%s

[[claims]]
id = "re"
kind = "statement"
at = { after = "so that", math = '\\operatorname{Re} W(j\\omega) = %s' }
depends_on = ["tf"]
"""

# the feedback form P = K/(s(mu s + 1)); the switch form is its negative
FEEDBACK, SWITCH = r"\frac{K}{s(\mu s + 1)}", r"-\frac{K}{s(\mu s + 1)}"
RE_FEEDBACK, RE_SWITCH = r"-\frac{K\mu}{1 + \mu^2\omega^2}", r"\frac{K\mu}{1 + \mu^2\omega^2}"


@pytest.mark.parametrize("printed, re_, verdict", [
    (FEEDBACK, RE_FEEDBACK, "VERIFIED"),
    (SWITCH, RE_SWITCH, "VERIFIED"),
    (r"\frac{K}{s(\mu s - 1)}", RE_FEEDBACK, "REFUTED"),     # neither form
])
def test_without_input_the_function_is_the_form_it_equals(tmp_path, printed, re_, verdict):
    got = run_paper(tmp_path, PAPER % (printed, re_), HEAD, CLAIMS % ("", re_))
    assert got["tf"].verdict.value == verdict, got["tf"].outcome.why
    if verdict == "VERIFIED":
        # the defined W is the form that matched: its real part is the printed one
        assert got["re"].verdict.value == "VERIFIED", got["re"].outcome.why
    else:
        assert "neither form" in got["tf"].outcome.why


@pytest.mark.parametrize("inp, printed, verdict", [
    ("switch", FEEDBACK, "REFUTED"), ("switch", SWITCH, "VERIFIED"),
    ("feedback", FEEDBACK, "VERIFIED"), ("feedback", SWITCH, "REFUTED"),
])
def test_a_given_input_is_the_only_form(tmp_path, inp, printed, verdict):
    re_ = RE_FEEDBACK if printed == FEEDBACK else RE_SWITCH
    got = run_paper(tmp_path, PAPER % (printed, re_), HEAD, CLAIMS % (f'input = "{inp}"', re_))
    assert got["tf"].verdict.value == verdict, got["tf"].outcome.why
