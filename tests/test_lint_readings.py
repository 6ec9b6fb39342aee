"""dsm lint's readings of a paper's own functions, imaginary unit and real/imaginary parts, and
the roles of its steps: each reading decides a true step and a false one soundly (a true step is
never REFUTED, a false one never VERIFIED), and equivalent rewrites keep the verdict."""

from __future__ import annotations

import pytest

from dsm_symbolic.verdicts.lint import NOT_CHECKABLE, REFUTED, VERIFIED, lint_file


def lint_text(tmp_path, body, preamble=""):
    f = tmp_path / "p.tex"
    f.write_text("\\documentclass{article}\n" + preamble + "\\begin{document}\n" + body
                 + "\n\\end{document}\n")
    return lint_file(f)


def step(rep, piece):
    got = [s for s in rep.steps if piece in s.latex]
    assert got, [s.latex for s in rep.steps]
    return got[-1]


_W = r"""The actuator has $\mu > 0$ and the linear part is
\begin{equation}
  W(s) = \frac{1}{s(\mu s + 1)^2} .
\end{equation}
On the imaginary axis
\begin{equation}
  W(j\omega) = \frac{1}{j\omega(1 + j\omega\mu)^2} = \frac{1}{%s} .
\end{equation}
"""


@pytest.mark.parametrize("den", [r"j\omega(1 - \mu^2\omega^2) - 2\mu\omega^2",
                                 r"-2\mu\omega^2 + j\omega(1 - \mu^2\omega^2)",
                                 r"j\omega - j\mu^2\omega^3 - 2\mu\omega^2"])
def test_a_defined_function_is_applied_and_a_true_complex_chain_verified(tmp_path, den):
    rep = lint_text(tmp_path, _W % den)
    d = step(rep, "W(s)")
    assert d.role == "definition" and d.method == "function definition"
    first, second = [s for s in rep.steps if "j\\omega" in s.latex]
    assert first.verdict == VERIFIED and second.verdict == VERIFIED
    assert "Q(i)" in second.reason


@pytest.mark.parametrize("den", [r"j\omega(1 - \mu\omega^2) - 2\mu\omega^2",
                                 r"-2\mu\omega^2 + j\omega(1 - \mu\omega^2)"])
def test_a_missing_square_in_a_complex_chain_is_refuted(tmp_path, den):
    rep = lint_text(tmp_path, _W % den)
    bad = [s for s in rep.steps if s.verdict == REFUTED]
    assert len(bad) == 1 and "\\mu\\omega^2)" in bad[0].latex
    assert rep.counts[VERIFIED] == 1


def test_the_imaginary_unit_written_upright_is_read_the_same(tmp_path):
    body = (_W % r"j\omega(1 - \mu^2\omega^2) - 2\mu\omega^2").replace("j\\omega", "\\mathrm{j}\\omega")
    rep = lint_text(tmp_path, body)
    assert [s.verdict for s in rep.steps if "omega" in s.latex] == [VERIFIED, VERIFIED]


def test_i_used_as_an_index_is_not_the_imaginary_unit(tmp_path):
    body = (_W % r"j\omega(1 - \mu\omega^2) - 2\mu\omega^2") + r"For each $x_j$ we have $x_j > 0$."
    rep = lint_text(tmp_path, body)
    assert rep.counts[REFUTED] == 0
    first, second = [s for s in rep.steps if "j\\omega" in s.latex]
    assert first.verdict == VERIFIED  # the same expression on both sides, whatever j is
    assert second.verdict == NOT_CHECKABLE


_IM = r"""Let $\tau > 0$ and $K > 0$, and
\begin{equation}
  G(s) = \frac{K}{s(\tau s + 1)^3} .
\end{equation}
On the imaginary axis,
\begin{equation}
  \Im\{G(i\omega)\} = %s .
\end{equation}
"""


@pytest.mark.parametrize("rhs", [r"\frac{K(3\omega^2\tau^2 - 1)}{\omega(1 + \omega^2\tau^2)^3}",
                                 r"\frac{3K\omega\tau^2}{(1 + \omega^2\tau^2)^3} - \frac{K}{\omega(1 + \omega^2\tau^2)^3}",
                                 r"-\frac{K(1 - 3\omega^2\tau^2)}{\omega(\omega^2\tau^2 + 1)^3}"])
def test_an_imaginary_part_of_a_defined_function_is_verified(tmp_path, rhs):
    rep = lint_text(tmp_path, _IM % rhs)
    s = step(rep, "\\Im")
    assert s.verdict == VERIFIED and "names read as real" in s.reason


@pytest.mark.parametrize("rhs", [r"\frac{K(3\omega^2\tau^2 + 1)}{\omega(1 + \omega^2\tau^2)^3}",
                                 r"\frac{K(3\omega^2\tau^2 - 1)}{\omega(1 + \omega^2\tau^2)^2}"])
def test_a_wrong_imaginary_part_is_never_verified(tmp_path, rhs):
    rep = lint_text(tmp_path, _IM % rhs)
    s = step(rep, "\\Im")
    assert s.verdict == NOT_CHECKABLE


def test_the_real_part_in_operatorname_spelling_is_verified(tmp_path):
    rep = lint_text(tmp_path, r"""Let $\tau > 0$ and $K > 0$ with
\begin{equation} G(s) = \frac{K}{s(\tau s + 1)} . \end{equation}
Then
\begin{equation} \operatorname{Re} G(i\omega) = -\frac{K\tau}{1 + \omega^2\tau^2} . \end{equation}""")
    assert step(rep, "Re").verdict == VERIFIED


def test_a_name_with_a_sign_condition_before_a_parenthesis_is_a_factor(tmp_path):
    rep = lint_text(tmp_path, r"Let $K > 0$. Then $3K(x + 1) - K(x + 1) = 2K(x + 1)$.")
    assert rep.steps[-1].verdict == VERIFIED
    rep = lint_text(tmp_path, r"Then $3K(x + 1) - K(x + 1) = 2K(x + 1)$.")
    assert rep.steps[-1].verdict == NOT_CHECKABLE  # K may be a function: no verdict


def test_roles_definitions_assumptions_and_claims(tmp_path):
    rep = lint_text(tmp_path, r"""The plant is $\dot x = v$ with $\mu > 0$ and the sliding variable is
$\sigma = x$. With $k = 2$ the frequency is $\omega_1 = 57.7$. We set $f = -40$.
Whenever $a^2 < b$, the loop is stable.
Hence
\begin{equation} \omega_2 = \frac{1}{\mu} . \end{equation}""")
    roles = {s.latex: s.role for s in rep.steps}
    assert roles["\\dot x = v"] == "definition"
    assert roles["\\mu > 0"] == "assumption"
    assert roles["\\sigma = x"] == "definition"
    assert roles["k = 2"] == "definition"
    assert roles["\\omega_1 = 57.7"] == ""       # a value after "is": a claim, not a definition
    assert roles["f = -40"] == "definition"
    assert roles["a^2 < b"] == "assumption"
    assert roles["\\omega_2 = \\frac{1}{\\mu}"] == ""  # a result after "Hence"
    assert step(rep, "\\omega_1").method != "definition"


def test_a_list_of_names_with_one_condition_is_a_condition_on_each(tmp_path):
    rep = lint_text(tmp_path, r"""With gains $K, \tau > 0$,
\begin{equation} K\tau + K > 0 \end{equation}""")
    assert [s.latex for s in rep.steps[:2]] == ["K > 0", "\\tau > 0"]
    assert all(s.role == "assumption" for s in rep.steps[:2])
    assert rep.steps[-1].verdict == VERIFIED and "K > 0" in rep.steps[-1].reason


def test_several_relations_in_one_row_are_steps_each(tmp_path):
    rep = lint_text(tmp_path, r"""Hence
\begin{equation} a = (x + 1)^2 - x^2 = 2x + 1 , \qquad b = (x - 1)^2 = x^2 - 2x + 2 . \end{equation}""")
    verdicts = [(s.latex, s.verdict) for s in rep.steps]
    assert ("(x + 1)^2 - x^2 = 2x + 1", VERIFIED) in verdicts
    assert ("(x - 1)^2 = x^2 - 2x + 2", REFUTED) in verdicts


def test_a_control_law_and_a_posed_equation_are_not_claims(tmp_path):
    rep = lint_text(tmp_path, r"""The plant is $\dot x = u$ and the control is $u = -K\operatorname{sign}\sigma$.
A periodic motion requires
\begin{equation} G(i\omega) = -\frac{1}{N(a)} . \end{equation}
In the limit $g \to -f$ the loop is slow.""")
    roles = {s.latex: s.role for s in rep.steps}
    assert roles["u = -K\\operatorname{sign}\\sigma"] == "definition"
    assert roles["G(i\\omega) = -\\frac{1}{N(a)}"] == "assumption"
    assert roles["g \\to -f"] == "assumption"


@pytest.mark.parametrize("rhs, verdict", [(r"b\sqrt{1 + \tilde\omega^2}", VERIFIED),
                                          (r"b\sqrt{\tilde\omega^2 + 1}", VERIFIED),
                                          (r"b\sqrt{1 + \tilde\omega}", NOT_CHECKABLE),
                                          (r"b(1 + \tilde\omega^2)^{1/2}", VERIFIED)])
def test_a_radical_restated_through_a_definition_is_the_same_expression(tmp_path, rhs, verdict):
    rep = lint_text(tmp_path, r"""With the scaled frequency $\tilde\omega := \omega\tau$ the amplitude reads
\begin{equation} b\sqrt{1 + \omega^2\tau^2} = %s . \end{equation}""" % rhs)
    assert rep.steps[-1].verdict == verdict


def test_a_radical_identity_that_needs_a_sign_is_not_verified_by_expansion(tmp_path):
    rep = lint_text(tmp_path, r"Hence $\sqrt{x^2} = x = \sqrt{x^2}$.")
    assert rep.steps[0].verdict == NOT_CHECKABLE


@pytest.mark.parametrize("printed, verdict", [("1.1128", VERIFIED), ("1.113", VERIFIED),
                                              ("1.1182", NOT_CHECKABLE), ("1.2", NOT_CHECKABLE)])
def test_a_constant_with_the_gamma_function_and_its_printed_value(tmp_path, printed, verdict):
    rep = lint_text(tmp_path, r"with the constant $\gamma = 2\Gamma(5/4)/(\sqrt{\pi}\,\Gamma(7/4))$, "
                              r"numerically $\gamma = %s$." % printed)
    assert rep.steps[0].method == "definition"
    assert rep.steps[1].verdict == verdict and rep.steps[1].role == ""


def test_a_new_value_for_a_name_stated_as_a_result_is_never_refuted(tmp_path):
    rep = lint_text(tmp_path, r"We set $f = -40$. The gain then is $f = -30$.")
    assert rep.steps[1].verdict == NOT_CHECKABLE and "new value" in rep.steps[1].reason


@pytest.mark.parametrize("text, verdict", [(r"$\tilde\omega = 1/\sqrt{3} = \sqrt{3}/3$", VERIFIED),
                                           (r"$x = 1/\sqrt{3} y = y/\sqrt{3}$", NOT_CHECKABLE)])
def test_a_slash_before_a_radical_alone_is_not_ambiguous(tmp_path, text, verdict):
    rep = lint_text(tmp_path, "Hence " + text + ".")
    assert rep.steps[-1].verdict == verdict


_RESULT = r"""Let $K > 0$ and $\tau > 0$. The real part of the balance gives the amplitude
\begin{equation} \hat\sigma = \frac{9 K \tau}{2\pi} . \end{equation}
For $K = 1$ and $\tau = 0.01$ the amplitude is $\hat\sigma = %s$."""


@pytest.mark.parametrize("printed", ["0.0143", "0.01432", r"1.432\cdot10^{-2}"])
def test_a_value_that_follows_from_a_stated_result_is_verified_naming_it(tmp_path, printed):
    rep = lint_text(tmp_path, _RESULT % printed)
    s = rep.steps[-1]
    assert s.role == "" and s.verdict == VERIFIED and "following from the paper's" in s.reason
    assert "line 2" in s.reason or "(line" in s.reason


@pytest.mark.parametrize("printed", ["0.0286", "0.0144"])
def test_a_value_that_does_not_follow_from_a_result_is_never_refuted(tmp_path, printed):
    rep = lint_text(tmp_path, _RESULT % printed)
    s = rep.steps[-1]
    assert s.verdict == NOT_CHECKABLE and "does not follow" in s.reason


def test_a_closed_form_constant_holds_in_later_sections(tmp_path):
    rep = lint_text(tmp_path, r"""\section{A}
with the constant $\gamma = 2\Gamma(5/4)/(\sqrt{\pi}\,\Gamma(7/4))$.
\section{B}
Eliminating $a$,
\begin{equation} \omega_1 = \frac{\gamma k}{\mu} . \end{equation}
\section{C}
With $k = 1.5$ and $\mu = 0.01$ the loop oscillates at $\omega_1 = 166.9$, not at $\omega_1 = 166.0$.""")
    right, wrong = rep.steps[-2:]
    assert right.verdict == VERIFIED and wrong.verdict == NOT_CHECKABLE


@pytest.mark.parametrize("text, verdict", [
    (r"$\lim_{x \to 1} \frac{x^2 - 1}{x - 1} = 2$", VERIFIED),        # removable: reduced first
    (r"$\lim_{x \to 1} \frac{x^2 - 1}{x - 1} = 3$", NOT_CHECKABLE),   # wrong: never refuted
    (r"$\lim_{x \to 0} \frac{a x + b}{x + 1} = b$", VERIFIED),
    (r"$\lim_{x \to 0} \frac{1}{x} = 0$", NOT_CHECKABLE),              # a pole: not by substitution
    (r"$\lim_{x \to 0} \frac{\sin x}{x} = 1$", NOT_CHECKABLE)])       # not rational
def test_a_limit_of_a_rational_function_is_its_value_where_it_is_continuous(tmp_path, text, verdict):
    rep = lint_text(tmp_path, "Hence " + text + ".")
    assert rep.steps[-1].verdict == verdict


def test_a_limit_through_a_stated_result(tmp_path):
    rep = lint_text(tmp_path, r"""Let $K > 0$. The balance gives
\begin{equation} \hat\sigma = \frac{9 K \tau}{2\pi} , \end{equation}
so that $\lim_{\tau \to 0} \hat\sigma = 0$ and not $\lim_{\tau \to 0} \hat\sigma = K$.""")
    right, wrong = rep.steps[-2:]
    assert right.verdict == VERIFIED and "following from" in right.reason
    assert wrong.verdict == NOT_CHECKABLE
    assert not any(s.role == "assumption" for s in rep.steps[-2:])


def test_a_function_defined_again_is_the_new_expression_from_there_on(tmp_path):
    rep = lint_text(tmp_path, r"""The relay has
\begin{equation} N(a) = \frac{4}{\pi a} . \end{equation}
With hysteresis the describing function is
\begin{equation} N(a) = \frac{4}{\pi a} - \frac{4 i b}{\pi a^2} . \end{equation}
Then
\begin{equation} a N(a) = \frac{4}{\pi} - \frac{4 i b}{\pi a} = \frac{4(a - i b)}{\pi a} . \end{equation}""",
                    preamble="")
    last = [s for s in rep.steps if "a N(a)" in s.latex or "4(a - i b)" in s.latex]
    assert rep.counts[REFUTED] == 0
    assert [s.verdict for s in last] == [VERIFIED, VERIFIED]
    assert "from here on" in step(rep, "4 i b}{\\pi a^2}").reason


def test_a_real_part_of_a_name_is_not_read_with_the_name_real(tmp_path):
    rep = lint_text(tmp_path, r"Let $G(s) = \frac{1}{s + 1}$. Then $\Im\{z\} = 0$ and "
                              r"$\Im\{G(i\omega)\} = -\frac{\omega}{1 + \omega^2}$.")
    assert step(rep, "\\Im\\{z").verdict == NOT_CHECKABLE
    assert step(rep, "G(i").verdict == VERIFIED


@pytest.mark.parametrize("bound, verdict", [(r"4kMT/\pi", VERIFIED), (r"4kM\mu/\pi", VERIFIED),
                                            (r"2kMT\mu/\pi", NOT_CHECKABLE)])
def test_an_inequality_through_a_stated_result_is_verified_or_left_open(tmp_path, bound, verdict):
    rep = lint_text(tmp_path, r"""Let $k, M, T, \mu > 0$. The real part then fixes the amplitude
\begin{equation} A = \frac{4kMT\mu}{\pi(T + \mu)} . \end{equation}
The position amplitude grows with $\mu$ and stays below the bound $A < %s$.""" % bound)
    s = rep.steps[-1]
    assert s.role == "" and s.verdict == verdict


def test_a_condition_after_with_far_from_it_is_a_claim(tmp_path):
    rep = lint_text(tmp_path, r"It vanishes with the lag, and stays below the bound: $x^2 + 1 > 0$.")
    assert rep.steps[-1].role == "" and rep.steps[-1].verdict == VERIFIED


def test_a_name_taking_a_set_of_numbers_is_a_number(tmp_path):
    body = r"We take $\tau \in \lbrace 0.01\, , 0.1 \rbrace$. Then $3\tau(x + 1) - \tau(x + 1) = 2\tau(x + 1)$."
    rep = lint_text(tmp_path, body)
    assert rep.steps[0].role == "assumption"
    assert rep.steps[-1].verdict == VERIFIED
    rep = lint_text(tmp_path, body.replace(r"We take $\tau \in \lbrace 0.01\, , 0.1 \rbrace$. ", ""))
    assert rep.steps[-1].verdict == NOT_CHECKABLE
