"""dsm lint and what the prose says of a name or a relation: a name called a time constant (a
delay, a mass ...) is positive; a relation the sentence assumes, names a condition, sets to zero
or chooses is no claim; a limit the paper states (``\\lim_{a \\to 0} X = e``, also solved after
``\\Rightarrow``) gives the value of that limit in later steps under the same limit process."""

from __future__ import annotations

import pytest

from dsm_symbolic.verdicts.lint import NOT_CHECKABLE, REFUTED, VERIFIED

from _lint import lint_text, show


def step(rep, piece):
    got = [s for s in rep.steps if piece in s.latex]
    assert got, show(rep)
    return got[-1]


# ---------------------------------------------------------------- positive by what it is

_LAG = r"""The actuator is a first-order lag with the %s $\tau$ and the gain $K > 0$.
Its output amplitude is
\begin{equation}
  |K\tau| = %s .
\end{equation}
"""


@pytest.mark.parametrize("noun", ["time constant", "time delay", "sampling period"])
def test_a_name_called_a_time_constant_is_positive(tmp_path, noun):
    rep = lint_text(tmp_path, _LAG % (noun, r"K\tau"))
    got = step(rep, r"|K\tau|")
    assert got.verdict == VERIFIED and "tau > 0" in got.reason, show(rep)
    assert f"tau > 0 (a {noun}, line 3)" in rep.facts, rep.facts  # where the fact comes from


def test_a_name_called_a_gain_or_nothing_gets_no_sign(tmp_path):
    rep = lint_text(tmp_path, (_LAG % ("time constant", r"K\tau")).replace("time constant $\\tau$",
                                                                           "coefficient $\\tau$"))
    got = step(rep, r"|K\tau|")
    assert got.verdict == NOT_CHECKABLE, show(rep)
    assert not any("tau" in f for f in rep.facts)


def test_the_wrong_amplitude_under_the_word_fact_is_no_verified(tmp_path):
    rep = lint_text(tmp_path, _LAG % ("time constant", r"2 K\tau"))
    assert step(rep, r"|K\tau|").verdict != VERIFIED, show(rep)


def test_is_the_mass_after_the_name(tmp_path):
    rep = lint_text(tmp_path, r"""Here $m$ is the mass of the cart, so that
\begin{equation}
  \sqrt{m^2} = m .
\end{equation}
""")
    assert step(rep, r"\sqrt{m^2}").verdict == VERIFIED, show(rep)


# ---------------------------------------------------------------- what the sentence makes of it


def test_an_assumed_display_is_an_assumption(tmp_path):
    rep = lint_text(tmp_path, r"""Assume that there is no phase shift and that
\begin{equation}
  -\sigma = a \sin(\omega t) .
\end{equation}
""")
    assert step(rep, r"\sin").role == "assumption", show(rep)


def test_assuming_then_obtaining_is_a_claim(tmp_path):
    rep = lint_text(tmp_path, r"""Assuming $K > 0$ we obtain
\begin{equation}
  y = \frac{K^2}{K} .
\end{equation}
""")
    got = step(rep, "y =")
    assert got.role == "", show(rep)


def test_every_condition_of_an_if_list_is_a_condition(tmp_path):
    rep = lint_text(tmp_path, r"""This holds if $f<0$, $\sign(h) = -\sign(l)$ and $g < h$ hold.""")
    for piece in (r"\sign(h)", "g < h"):
        assert step(rep, piece).role == "assumption", show(rep)


def test_a_named_condition_is_a_condition_and_a_result_after_if_then_is_not(tmp_path):
    rep = lint_text(tmp_path, r"""Condition $|g| < |f|$ must hold. If $a > 0$, then $a^2 + 1 > 1$.""")
    assert step(rep, "|g| < |f|").role == "assumption", show(rep)
    assert step(rep, "a^2 + 1 > 1").role == "", show(rep)


def test_a_side_set_to_zero_is_posed_and_the_identity_before_it_is_claimed(tmp_path):
    rep = lint_text(tmp_path, r"""First, we set the imaginary part of the response to zero
\begin{equation}
  \Im\{F\} = \frac{w^2 - 1}{w} = 0 .
\end{equation}
""")
    zero = [s for s in rep.steps if s.latex.rstrip(" .").endswith("= 0")]
    assert zero and zero[-1].role == "assumption", show(rep)


def test_a_selection_chooses_every_value_of_its_chain(tmp_path):
    rep = lint_text(tmp_path, r"""We choose the same selection $h = -l = -1$ as before.""")
    assert all(s.role == "definition" for s in rep.steps if "=" in s.latex), show(rep)


def test_a_computed_value_after_a_choice_is_still_checked(tmp_path):
    rep = lint_text(tmp_path, r"""We choose $f = -40$ and $g = 0.98 f = 39.6$.""")
    got = step(rep, "39.6")
    assert got.role == "" and got.verdict == REFUTED, show(rep)  # 0.98 (-40) = -39.2


# ---------------------------------------------------------------- limits the paper states

_LIMITS = r"""Let $b > 0$. In the limit the amplitude is
\begin{equation}
  \lim_{a \to 0} X = \frac{1}{1 + b} ,
\end{equation}
and so
\begin{equation}
  \lim_{a \to 0} X < %s .
\end{equation}
"""


def test_a_stated_limit_decides_a_later_inequality_of_the_same_limit(tmp_path):
    rep = lint_text(tmp_path, _LIMITS % "1")
    got = step(rep, "X < 1")
    assert got.verdict == VERIFIED and "following from" in got.reason, show(rep)


@pytest.mark.parametrize("bound", [r"\frac{1}{2 + b}", r"\frac{1}{1 + b}"])
def test_a_false_inequality_of_the_limit_is_not_verified_and_not_refuted(tmp_path, bound):
    rep = lint_text(tmp_path, _LIMITS % bound)
    got = step(rep, "X <")
    assert got.verdict == NOT_CHECKABLE, show(rep)


def test_another_limit_process_is_not_the_stated_one(tmp_path):
    rep = lint_text(tmp_path, (_LIMITS % "1").replace(r"\lim_{a \to 0} X < 1", r"\lim_{a \to 1} X < 1"))
    assert step(rep, "X < 1").verdict == NOT_CHECKABLE, show(rep)


_SOLVED = r"""Let $f < 0$. The crossing is where
\begin{align}
  0 &= \lim_{g \to -f} \Im\{F\} = \frac{w^2 + 2 f - 1}{w} \\
  &\Rightarrow \lim_{g \to -f} w_{p} = \sqrt{1 - 2 f} .
\end{align}
Inserting it gives
\begin{align}
  \lim_{g \to -f} R &= \frac{2 - f}{(w_{p}^2 + 2 f - 1)^2 + (2 - f)^2 w_{p}^2} = %s .
\end{align}
"""


def test_a_limit_solved_after_an_implication_is_inserted_under_the_same_limit(tmp_path):
    rep = lint_text(tmp_path, _SOLVED % r"\frac{1}{(1 - 2 f)(2 - f)}")
    got = step(rep, "= \\frac{1}{(1 - 2 f)(2 - f)}")
    assert got.verdict == VERIFIED and "following from" in got.reason, show(rep)


def test_a_wrong_form_after_the_inserted_limit_is_not_verified(tmp_path):
    rep = lint_text(tmp_path, _SOLVED % r"\frac{1}{(1 - 2 f)(3 - f)}")
    got = step(rep, "= \\frac{1}{(1 - 2 f)(3 - f)}")
    assert got.verdict != VERIFIED, show(rep)
    assert all(s.verdict != REFUTED for s in rep.steps if "w_{p}" in s.latex), show(rep)


def test_the_values_a_caption_names_are_the_figure_s_parameters(tmp_path):
    rep = lint_text(tmp_path, r"""Take $K = 0.5$ and $T = 4$.
\begin{figure}\caption{The orbit ($K = 0.5$, $T = 4$); the HB gives $A = 0.51$.}\end{figure}
""")
    caption = [s for s in rep.steps if s.line == 4]
    assert [s.role for s in caption if s.latex.startswith(("K", "T"))] == ["definition"] * 2, show(rep)
    assert [s.role for s in caption if s.latex.startswith("A")] == [""], show(rep)  # a result


def test_setting_to_zero_then_obtaining_is_a_result(tmp_path):
    rep = lint_text(tmp_path, r"""Setting the input to zero, we obtain
\begin{equation}
  \frac{a^2 - a^2}{a} = 0 .
\end{equation}
""")
    got = step(rep, "= 0")
    assert got.role == "" and got.verdict == VERIFIED, show(rep)


_RESPONSE = r"""The plant obeys $\dot\sigma = b u$ with $b = V_{\mathrm{in}}/L > 0$ and
the lag $\mu > 0$. The loop is
\begin{equation}
  P(s) = \frac{b}{s(\mu s + 1)} \label{eq:P}
\end{equation}
Its frequency response is
\begin{equation}
  P(\mathrm{j}\omega) = \frac{b}{\mathrm{j}\omega(1 + \mathrm{j}\mu\omega)} = \frac{b}{\mathrm{j}\omega %s} .
\end{equation}
"""


@pytest.mark.parametrize("last, verdict", [(r"+ \mu\omega^2", REFUTED), (r"- \mu\omega^2", VERIFIED)])
def test_the_markup_of_the_display_before_is_no_prose_about_an_equation(tmp_path, last, verdict):
    """``\\end{equation}`` before "Its frequency response is" says nothing of solving: a wrong
    step after it (jw(1 + j mu w) = jw + mu w^2) is refuted, with b a quotient ordered against 0
    (b = V/L > 0: numbers, not matrices); the right one verified."""
    rep = lint_text(tmp_path, _RESPONSE % last)
    steps = [s for s in rep.steps if s.line == 10]
    assert [s.verdict for s in steps] == [VERIFIED, verdict], show(rep)
