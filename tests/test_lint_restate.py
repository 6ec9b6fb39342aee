"""dsm lint: an equation that restates an earlier one of its section, or its real or imaginary
part (:mod:`dsm_symbolic.verdicts.lint.premises`).

A true restatement is VERIFIED and names the earlier equation, a false edit of it is never
VERIFIED and never REFUTED (it may be a new condition) unless no values satisfy it with the earlier
equation (:mod:`dsm_symbolic.verdicts.lint.contradicts`), an equivalent rewrite keeps the verdict,
and a factor that may vanish (a name with no stated sign) keeps it undecided.
"""

from __future__ import annotations

import pytest

from dsm_symbolic.verdicts.lint import REFUTED, VERIFIED

from _lint import decided_as, last, lint_text, show

LOOP = r"""\section{Loop}
The plant has the gain $k > 0$ and the lag $T > 0$, the relay the level $M > 0$:
\begin{equation}
  W(s) = \frac{k}{s(Ts + 1)^2} .
\end{equation}
The relay has the describing function
\begin{equation}
  N(A) = \frac{4M}{\pi A} ,
\end{equation}
and a periodic motion requires
\begin{equation}
  1 + N(A)\,W(j\omega) = 0 .
\end{equation}
Its imaginary part vanishes where
\begin{equation}
  %s .
\end{equation}
"""


@pytest.mark.parametrize("step,verdict", [
    (r"\omega^2 T^2 = 1", VERIFIED),
    (r"1 = T^2\omega^2", VERIFIED),            # the same equation, sides swapped
    (r"T^2\omega^2 - 1 = 0", VERIFIED),        # ... and moved to one side
    (r"\omega^2 T^2 = 2", None),               # a false edit
    (r"\omega T = 1", None),                   # implied for positive values only: not a restatement
    (r"\omega^2 T = 1", None),
])
def test_the_imaginary_part_of_a_posed_equation(tmp_path, step, verdict):
    decided_as(lint_text(tmp_path, LOOP % step), verdict, "imaginary part of the paper's equation 1 + N(A)")


def test_a_factor_that_may_vanish_keeps_it_undecided(tmp_path):
    # without M > 0 the imaginary part also vanishes at M = 0
    rep = lint_text(tmp_path, (LOOP % r"\omega^2 T^2 = 1").replace(", the relay the level $M > 0$", ""))
    assert last(rep).verdict != VERIFIED, show(rep)


@pytest.mark.parametrize("step,verdict", [
    (r"x^2 + 2x - 3 = 0", VERIFIED),
    (r"(x + 1)^2 = 4", VERIFIED),
    (r"x + 3 = 0", None),                      # one of its roots: a consequence, not a restatement
])
def test_a_real_equation_written_again(tmp_path, step, verdict):
    decided_as(lint_text(tmp_path, _AGAIN % step), verdict)


_AGAIN = ("\\section{A}\nThe state satisfies\n\\begin{equation}\n  x^2 + 2x = 3 ,\n\\end{equation}\n"
          "which gives\n\\begin{equation}\n  %s .\n\\end{equation}\n")


@pytest.mark.parametrize("step", [r"x^2 + 2x - 4 = 0", r"(x + 1)^2 = 5"])
def test_a_real_equation_written_again_wrongly_is_refuted(tmp_path, step):
    # x^2 + 2x = 3 and x^2 + 2x = 4 together give 3 = 4: no x satisfies both, so the step that
    # "gives" the second from the first is false (once never REFUTED, see lint/contradicts.py)
    got = last(lint_text(tmp_path, _AGAIN % step))
    assert got.verdict == REFUTED and "cannot hold with" in got.reason, got.reason


def test_an_equation_of_another_section_is_not_used(tmp_path):
    body = ("\\section{A}\nThe state satisfies\n\\begin{equation}\n  x^2 + 2x = 3 ,\n\\end{equation}\n"
            "\\section{B}\nwhich gives\n\\begin{equation}\n  x^2 + 2x - 3 = 0 .\n\\end{equation}\n")
    rep = lint_text(tmp_path, body)
    assert last(rep).verdict != VERIFIED, show(rep)


def test_a_refuted_equation_is_no_premise(tmp_path):
    body = ("\\section{A}\nThen\n\\begin{equation}\n  y = x + x = 3x ,\n\\end{equation}\n"
            "which gives\n\\begin{equation}\n  y - 3x = 0 .\n\\end{equation}\n")
    rep = lint_text(tmp_path, body)
    assert any(s.verdict == REFUTED for s in rep.steps), show(rep)
    assert last(rep).verdict != VERIFIED, show(rep)


RESULTS = (LOOP % r"\omega^2 T^2 = 1") + r"""and its real part then fixes the amplitude:
\begin{equation}
  %s , \qquad %s .
\end{equation}
"""


def _step(rep, name):
    return next(s for s in rep.steps if s.latex.startswith(name))


@pytest.mark.parametrize("omega,amp,verdicts", [
    (r"\omega^\star = \frac{1}{T}", r"A^\star = \frac{2kMT}{\pi}", (VERIFIED, VERIFIED)),
    (r"\omega^\star = 1/T", r"A^\star = \frac{2MTk}{\pi}", (VERIFIED, VERIFIED)),   # rewritten
    (r"\omega^\star = \frac{1}{T}", r"A^\star = \frac{4kMT}{\pi}", (VERIFIED, None)),  # a wrong amplitude
    (r"\omega^\star = \frac{2}{T}", r"A^\star = \frac{2kMT}{\pi}", (None, None)),      # a wrong frequency
])
def test_results_that_solve_the_posed_equation(tmp_path, omega, amp, verdicts):
    rep = lint_text(tmp_path, RESULTS % (omega, amp))
    assert all(s.verdict != REFUTED for s in rep.steps), show(rep)
    for name, verdict in zip((r"\omega^\star", "A^\\star"), verdicts):
        got = _step(rep, name)
        if verdict is None:
            assert got.verdict != VERIFIED, show(rep)
        else:
            assert got.verdict == verdict, show(rep)
            assert "solves" in got.reason


def test_an_accented_name_is_another_quantity(tmp_path):
    # \tilde\omega is not the value of omega: no substitution, no verdict from the equation
    rep = lint_text(tmp_path, RESULTS % (r"\tilde\omega = \frac{1}{T}", r"\tilde A = \frac{2kMT}{\pi}"))
    assert all(s.verdict != VERIFIED for s in rep.steps if "tilde" in s.latex), show(rep)


HYSTERESIS = r"""\section{Harmonic balance}
The loop has $\tau > 0$ and
\begin{equation}
  G(s) = \frac{K}{s(\tau s + 1)} ,
\end{equation}
and for $a > b$ the switch has
\begin{equation}
  N(a) = \frac{4}{\pi a}\left(\sqrt{1 - \frac{b^2}{a^2}} - i\,\frac{b}{a}\right) ,
\end{equation}
and a periodic motion requires
\begin{equation}
  G(i\omega) = -\frac{1}{N(a)} .
\end{equation}
The imaginary part balances where
\begin{equation}
  %s .
\end{equation}
"""


@pytest.mark.parametrize("step,verdict", [
    (r"\frac{K}{\omega_p(1 + \omega_p^2\tau^2)} = \frac{\pi b}{4}", VERIFIED),   # at omega = omega_p
    (r"\frac{K}{\omega(1 + \omega^2\tau^2)} = \frac{\pi b}{4}", VERIFIED),
    (r"\tau^2\omega_p^3 + \omega_p = \frac{4K}{\pi b}", VERIFIED),             # rewritten
    (r"\tau^2\omega_p^3 + \omega_p = \frac{2K}{\pi b}", None),                 # a false edit
    (r"\frac{K}{\tilde\omega(1 + \tilde\omega^2\tau^2)} = \frac{\pi b}{4}", None),  # another quantity
])
def test_the_part_of_an_equation_with_a_radical_and_a_value_name(tmp_path, step, verdict):
    decided_as(lint_text(tmp_path, HYSTERESIS % step), verdict, "imaginary part")


TWO_ELEMENTS = r"""\section{Describing functions}
The gains are $M, k_1, k_2 > 0$, the actuator lag $\mu > 0$ and
\begin{equation}
  G(s) = \frac{1}{s(\mu s + 1)^2} .
\end{equation}
The relay has
\begin{equation}
  N_{\mathrm{S}}(a) = \frac{4M}{\pi a} ,
\end{equation}
the second element
\begin{equation}
  N_{\mathrm{ST}}(a, \omega) = \frac{k_1}{\sqrt{a}} - i\,\frac{4 k_2}{\pi a\omega} .
\end{equation}
A periodic motion requires
\begin{equation}
  G(i\omega) = -\frac{1}{N(a, \omega)} .
\end{equation}
Its real part reads
\begin{equation}
  %s .
\end{equation}
"""


@pytest.mark.parametrize("step,verdict", [
    (r"2\mu\omega^2 = k_1/\sqrt{a}", VERIFIED),       # the real part of N = -1/G(i w)
    (r"\frac{k_1}{\sqrt{a}} = 2\mu\omega^2", VERIFIED),
    (r"\mu\omega^2 = k_1/\sqrt{a}", None),
    (r"\omega(1 - \mu^2\omega^2) = 4k_2/(\pi a\omega)", VERIFIED),   # the imaginary part
    (r"\omega(1 - \mu^2\omega^2) = 2k_2/(\pi a\omega)", None),
])
def test_the_parts_of_an_equation_solved_for_the_element(tmp_path, step, verdict):
    decided_as(lint_text(tmp_path, TWO_ELEMENTS % step), verdict, "inverse of both sides")


def test_an_element_with_two_definitions_of_its_arity_is_not_guessed(tmp_path):
    two = TWO_ELEMENTS.replace(r"""A periodic motion""", r"""and a third one
\begin{equation}
  N_{\mathrm{T}}(a, \omega) = \frac{2 k_1}{\sqrt{a}} .
\end{equation}
A periodic motion""")
    rep = lint_text(tmp_path, two % r"2\mu\omega^2 = k_1/\sqrt{a}")
    assert last(rep).verdict != VERIFIED, show(rep)
