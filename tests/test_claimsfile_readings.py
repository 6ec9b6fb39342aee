"""A claim is REFUTED only under every plausible reading of its printed LaTeX: a name before
parentheses that may be a function applied to its argument, a declared letter the paper uses as
the imaginary unit.  Where a reading is unsettled a refutation becomes UNDECIDED with the
construct named; where the text settles it, a false claim is still REFUTED and a true one
VERIFIED."""

import pytest

from _claimsfile import run_paper
from dsm_symbolic.reading.claimsfile.readings import applications, imaginary_letters

PAPER = r"""
\documentclass{article}
\begin{document}
The actuator is $W(s) = \frac{1}{s(\mu s + 1)}$, so with $s = j\omega$
\begin{equation}
  W(j\omega) = \frac{1}{j\omega(1 + j\mu\omega)} \label{eq:wjw}
\end{equation}
\begin{equation}
  |1 + j\mu\omega|^2 = 1 + \mu^2\omega^2 \label{eq:mod}
\end{equation}
\begin{equation}
  K(\mu + 1) = K\mu + 2K \label{eq:prod}
\end{equation}
\begin{equation}
  K(\mu + 1) = K\mu + K \label{eq:prodok}
\end{equation}
\begin{equation}
  \sigma(0) = 2\sigma \label{eq:sig0}
\end{equation}
\end{document}
"""

HEAD = r"""
[symbols]
mu = "positive"
omega = "positive"
K = "positive"
W = "real"
j = "real"
sigma = "real"
"""


def _run(tmp_path, claims, head=HEAD):
    return run_paper(tmp_path, PAPER, head, claims)


def _claim(cid, at, expected="VERIFIED"):
    return f'[[claims]]\nid = "{cid}"\nkind = "identity"\nat = "{at}"\nexpected = "{expected}"\nreason = "r"\n'


def test_a_name_before_parentheses_refuted_as_a_product_is_undecided(tmp_path):
    # W(j w) read as W * j * w differs from the right side at some point: that says nothing of
    # the function W the paper defines one sentence above
    r = _run(tmp_path, _claim("w", "eq:wjw", "UNDECIDED"))["w"]
    assert str(r.verdict) == "UNDECIDED"
    assert "W(j\\omega) is read as a product" in r.outcome.why
    assert r.outcome.extra["as_read"] == "REFUTED"
    assert r.outcome.counterexample is None and r.outcome.extra["counterexample_as_read"]


def test_a_declared_letter_the_paper_uses_as_the_imaginary_unit_cannot_refute(tmp_path):
    # |1 + j mu w|^2 = 1 + mu^2 w^2 is true for the imaginary unit j, false for a real j
    r = _run(tmp_path, _claim("m", "eq:mod", "UNDECIDED"))["m"]
    assert str(r.verdict) == "UNDECIDED"
    assert "imaginary_unit = \"j\"" in r.outcome.why


def test_the_imaginary_unit_named_in_the_file_decides_the_same_claim(tmp_path):
    head = HEAD.replace('j = "real"\n', "") + '\n[paper]\nimaginary_unit = "j"\n'
    r = _run(tmp_path, _claim("m", "eq:mod"), head=head)["m"]
    assert str(r.verdict) == "VERIFIED"
    wrong = PAPER.replace(r"= 1 + \mu^2\omega^2 \label{eq:mod}", r"= 1 + \mu\omega^2 \label{eq:mod}")
    out = run_paper(tmp_path, wrong, head, _claim("m", "eq:mod", "REFUTED"))["m"]
    assert str(out.verdict) == "REFUTED"


def test_a_product_of_a_sum_is_settled_and_refuted_when_false(tmp_path):
    out = _run(tmp_path, _claim("p", "eq:prod", "REFUTED") + _claim("q", "eq:prodok"))
    assert str(out["p"].verdict) == "REFUTED"
    assert str(out["q"].verdict) == "VERIFIED"


def test_a_signal_at_zero_is_not_refuted_as_a_product_with_zero(tmp_path):
    r = _run(tmp_path, _claim("s", "eq:sig0", "UNDECIDED"))["s"]
    assert str(r.verdict) == "UNDECIDED" and "\\sigma(0)" in r.outcome.why


@pytest.mark.parametrize("latex, found", [
    (r"W(j\omega)", [r"W(j\omega)"]),
    (r"\frac{4M}{\pi}|W(j\omega_1)|", [r"W(j\omega_1)"]),
    (r"N_1(A)", ["N_1(A)"]),                       # a numeric subscript: the reader's N is not a function
    (r"N(A,\omega)\,W(j\omega) = -1", [r"W(j\omega)"]),
    (r"L\left(\mathrm{i}\omega\right)", [r"L(\mathrm{i}\omega)"]),
    (r"\hat G(s)", [r"\hat G(s)"]),
    (r"f(-x)", ["f(-x)"]),
    (r"G(i\omega) + G_c(s)", []),                  # functions for the reader
    (r"K(\tau s + 1)", []),                        # a sum: the product is the reading
    (r"k(1 - x) + s(Ts+1)", []),
    (r"x(t) + \dot\sigma(t_0)", []),               # signals at time t
    (r"\operatorname{sign}(\sigma) + \sin(\omega t) + \Gamma(5/4)", []),
])
def test_applications_found_in_printed_latex(latex, found):
    assert applications(latex) == found


def test_a_defined_function_is_settled():
    assert applications(r"W(j\omega)", defined=frozenset({"W"})) == []


def test_imaginary_letters_need_the_papers_own_use():
    assert imaginary_letters(r"1 + j\omega", r"with $s = j\omega$", {"j"}, "i") == ["j"]
    assert imaginary_letters(r"1 + j\omega", r"\mathrm{j}", {"j"}, "i") == ["j"]
    assert imaginary_letters(r"x_j + j", "j indexes the agents", {"j"}, "i") == []
    assert imaginary_letters(r"1 + j\omega", r"s = j\omega", {"j"}, "j") == []  # the file's unit
    assert imaginary_letters(r"1 + j\omega", r"s = j\omega", set(), "i") == []  # not a declared name


FUNCTION_PAPER = r"""
\documentclass{article}
\begin{document}
The actuator and plant give
\begin{equation}
  W(s) = \frac{1}{s(\mu s + 1)} \label{eq:w}
\end{equation}
and on the imaginary axis
\begin{equation}
  W(j\omega) = \frac{1}{j\omega(1 + j\mu\omega)} = \frac{-\mu\omega - j}{\omega(1 + \mu^2\omega^2)} \label{eq:wjw}
\end{equation}
\begin{equation}
  |W(j\omega)| = \frac{1}{\omega\sqrt{1 + \mu^2\omega^2}} \label{eq:mag}
\end{equation}
\end{document}
"""

FUNCTION_HEAD = r"""
[paper]
imaginary_unit = "j"
[symbols]
mu = "positive"
omega = "positive"
[models.act]
loop = { transfer_function = '\frac{1}{s(\mu s + 1)}' }
"""

DEFINE_W = '''
[[claims]]
id = "w"
kind = "transfer_function"
at = "eq:w"
model = "act"
input = "feedback"
define = "W"
'''


def test_a_function_defined_by_a_claim_is_applied_where_the_paper_applies_it(tmp_path):
    claims = DEFINE_W + '[[claims]]\nid = "wjw"\nkind = "chain"\nat = "eq:wjw"\n' \
        + '[[claims]]\nid = "mag"\nkind = "identity"\nat = "eq:mag"\n'
    out = run_paper(tmp_path, FUNCTION_PAPER, FUNCTION_HEAD, claims)
    assert [str(out[k].verdict) for k in ("w", "wjw", "mag")] == ["VERIFIED"] * 3


def test_a_wrong_step_after_a_defined_function_is_refuted(tmp_path):
    # the missing square of the chain: 1 + mu w^2 instead of 1 + mu^2 w^2
    wrong = FUNCTION_PAPER.replace(r"{\omega(1 + \mu^2\omega^2)}", r"{\omega(1 + \mu\omega^2)}")
    claims = DEFINE_W + '[[claims]]\nid = "wjw"\nkind = "chain"\nat = "eq:wjw"\nexpected = "REFUTED"\nreason = "r"\n'
    r = run_paper(tmp_path, wrong, FUNCTION_HEAD, claims)["wjw"]
    # the complex rational functions differ exactly (cancel of the difference is not 0), at step 2
    assert str(r.verdict) == "REFUTED" and r.outcome.extra["step"] == 2


POWER_PAPER = r"""
\documentclass{article}
\begin{document}
%s
\begin{equation}
  \frac{1}{1 + T^2(\omega\mu)^2} = \frac{1}{1 + T^2\omega^2\mu} \label{eq:pow}
\end{equation}
\end{document}
"""
POWER_HEAD = """
[symbols]
T = "positive"
omega = "positive"
mu = "positive"
"""
POWER_CLAIM = '[[claims]]\nid = "p"\nkind = "identity"\nat = "eq:pow"\nexpected = "%s"\nreason = "r"\n'


@pytest.mark.parametrize("prose, right, verdict", [
    ("The actuator's time constant is $T$.", r"\omega^2\mu", "REFUTED"),  # T^2 times (omega mu)^2
    ("The actuator's time constant is $T$.", r"\omega^2\mu^2", "VERIFIED"),  # the true right side
    ("The filter $T(s) = 1/(s + 1)$ is applied.", r"\omega^2\mu", "UNDECIDED"),  # T^2(.) may be T(.)^2
])
def test_a_power_of_a_value_before_a_parenthesis_is_a_product(tmp_path, prose, right, verdict):
    paper = (POWER_PAPER % prose).replace(r"T^2\omega^2\mu}", "T^2" + right + "}")
    out = run_paper(tmp_path, paper, POWER_HEAD, POWER_CLAIM % verdict)["p"]
    assert str(out.verdict) == verdict, out.outcome.why
    if verdict == "UNDECIDED":
        assert "T^2(\\omega\\mu) is read as a product" in out.outcome.why


def test_a_claim_without_a_section_takes_the_number_of_the_papers_section(tmp_path):
    paper = POWER_PAPER.replace(r"\begin{document}", "\\begin{document}\n\\section{One}\ntext\n\\section{Two}")
    out = run_paper(tmp_path, paper % "The time constant is $T$.", POWER_HEAD, POWER_CLAIM % "REFUTED")["p"]
    assert out.claim.section == "2"
    named = POWER_CLAIM % "REFUTED" + 'section = "II"\n'
    assert run_paper(tmp_path, paper % "The time constant is $T$.", POWER_HEAD, named)["p"].claim.section == "II"
