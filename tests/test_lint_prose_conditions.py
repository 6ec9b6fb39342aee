"""dsm lint and the prose around an equation: where an extremum is attained ("is largest when
$a = b$") is a condition, neither a definition nor a result; a definition made after a result
for the same name replaces it; a number printed for a name the paper derived, which the values
in force determine, is a value to check ("with the amplitude $A_0 = 0.0347$")."""

from __future__ import annotations

import pytest

from dsm_symbolic.verdicts.lint import NOT_CHECKABLE, REFUTED, VERIFIED

from _lint import lint_text, show


def step(rep, piece):
    got = [s for s in rep.steps if piece in s.latex]
    assert got, show(rep)
    return got[-1]


_GAIN = r"""\section{Analysis}
Throughout, $a, b > 0$. At the crossing
\begin{equation}
  (1 + a/b)(1 + b/a) = \frac{a + b}{b}\cdot\frac{a + b}{a} = \frac{%s}{a b} .
\end{equation}
The gain $g = \frac{2ab}{a^2 + b^2}$ is largest when the two are equal, $a = b$.

\section{Example}
Take $a = 0.5$ and $b = 2$. The gain is then $g = %s$.
"""


@pytest.mark.parametrize("num", ["(a + b)^2", "a^2 + 2ab + b^2", "b^2 + 2 a b + a^2"])
def test_an_extremum_condition_neither_fixes_a_name_nor_crosses_into_the_next_section(tmp_path, num):
    rep = lint_text(tmp_path, _GAIN % (num, "0.4706"))
    cond = step(rep, "a = b")
    assert cond.verdict == NOT_CHECKABLE and cond.method == "extremum condition", show(rep)
    assert cond.role != "definition"
    assert step(rep, "\\cdot").verdict == VERIFIED, show(rep)
    # 2ab/(a^2 + b^2) at a = 1/2, b = 2 is 8/17 = 0.470588..., not the 1 of a = b
    value = step(rep, "g = 0.4706")
    assert value.verdict == VERIFIED and "rounds to" in value.reason, show(rep)
    assert all(s.verdict != REFUTED for s in rep.steps), show(rep)


@pytest.mark.parametrize("num", ["a^2 + b^2", "(a + b)^2 - ab"])
def test_a_wrong_step_beside_an_extremum_condition_is_refuted(tmp_path, num):
    # (a + b)/b * (a + b)/a = (a + b)^2/(ab): the cross term dropped is wrong for every a, b > 0;
    # before, "a = b" was read as an equation fixing b, which left the step unchecked
    rep = lint_text(tmp_path, _GAIN % (num, "0.4706"))
    bad = [s for s in rep.steps if s.verdict == REFUTED]
    assert len(bad) == 1 and "\\cdot" in bad[0].latex, show(rep)


@pytest.mark.parametrize("value", ["0.48", "1"])
def test_a_wrong_value_after_an_extremum_condition_is_not_verified(tmp_path, value):
    rep = lint_text(tmp_path, _GAIN % ("(a + b)^2", value))
    got = step(rep, f"g = {value}")
    assert got.verdict == NOT_CHECKABLE and "does not follow" in got.reason, show(rep)


@pytest.mark.parametrize("prose", [r"its maximum is attained at", r"it attains its maximum for",
                                   r"is maximised by"])
def test_other_wordings_of_an_extremum_are_conditions(tmp_path, prose):
    body = (r"Let $a > 0$. The function $h = a x - x^2$ is concave in $x$ and " + prose
            + r" $x = a/2$. Hence $h = a^2/4 + 1$ there.")
    rep = lint_text(tmp_path, body)
    cond = step(rep, "x = a/2")
    assert cond.method == "extremum condition" and cond.role != "definition", show(rep)


def test_a_defining_sentence_without_an_extremum_still_defines(tmp_path):
    rep = lint_text(tmp_path, r"For $K = 1$ and $\tau = 0.02$ the product is $K\tau = 0.02$.")
    assert step(rep, "K = 1").method == "definition"
    assert step(rep, "K\\tau = 0.02").verdict == VERIFIED, show(rep)


_NEWER = r"""\section{Model}
Let $c > 0$. The balance gives $x = c^2$ and the output $y = \frac{x}{1 + x}$.

\section{Example}
Take $x = 3$. The output is $y = %s$.
"""


@pytest.mark.parametrize("value,verdict", [("0.75", VERIFIED), ("3/4", VERIFIED), ("0.71", NOT_CHECKABLE)])
def test_a_definition_after_a_result_for_the_same_name_replaces_it(tmp_path, value, verdict):
    # y = x/(1 + x) at the x = 3 given in the example, not at the earlier x = c^2
    rep = lint_text(tmp_path, _NEWER % value)
    assert step(rep, "x = 3").method == "definition", show(rep)
    got = step(rep, f"y = {value}")
    assert got.verdict == verdict, show(rep)


_DERIVED = r"""\section{Relay}
Let $k, T > 0$. The balance gives the amplitude
\begin{equation}
  A_0 = \frac{4 k T}{\pi} .
\end{equation}

\section{Example}
Take $k = 4$ and $T = 0.05$. The relay chatters with the amplitude $A_0 = %s$ and with the gain $g = 2$;
then $A_0 g = %s$.
"""


@pytest.mark.parametrize("value", ["0.2546", r"\num{2.546e-1}", r"2.546\cdot10^{-1}"])
def test_a_number_for_a_derived_name_after_with_is_a_value_to_check(tmp_path, value):
    # 4 * 4 * 0.05 / pi = 0.8/pi = 0.254647...
    rep = lint_text(tmp_path, _DERIVED % (value, "0.5093"))
    got = step(rep, "A_0 = ")
    assert got.verdict == VERIFIED and got.method != "definition", show(rep)
    assert got.role == "", show(rep)
    assert step(rep, "g = 2").method == "definition", show(rep)  # g was never derived: chosen


@pytest.mark.parametrize("value", ["0.2564", "0.35"])
def test_a_wrong_number_for_a_derived_name_is_not_verified_nor_used(tmp_path, value):
    rep = lint_text(tmp_path, _DERIVED % (value, "0.5093"))
    got = step(rep, "A_0 = ")
    assert got.verdict == NOT_CHECKABLE and "does not follow" in got.reason, show(rep)
    # the later step uses the derived A_0 (0.8/pi times 2), never the printed wrong value
    assert step(rep, "A_0 g").verdict == VERIFIED, show(rep)
    assert all(s.verdict != REFUTED for s in rep.steps), show(rep)


def test_the_extreme_value_after_the_condition_is_not_a_condition(tmp_path):
    body = (r"Let $k > 0$. Over $\rho > 0$ the velocity $V = \frac{4k}{\pi}\frac{\sqrt{\rho}}{1 + \rho}$ "
            r"is largest when the two lags are equal, at $\rho = 1$, where it reaches $V^{\max} = \frac{2k}{\pi}$.")
    rep = lint_text(tmp_path, body)
    assert step(rep, "\\rho = 1").method == "extremum condition", show(rep)
    assert step(rep, "V^{\\max}").method != "extremum condition", show(rep)


_EXPANDED = r"""Throughout, $k, T, \mu > 0$. The linear part is
\begin{equation}
  W(s) = \frac{k}{s(T s + 1)(\mu s + 1)} ,
\end{equation}
%s
\begin{equation}
  W(s) = \frac{k}{%s} .
\end{equation}
Its real part is
\begin{equation}
  \Re\{W(j\omega)\} = -\frac{k (T + \mu)}{(1 + \omega^2 T^2)(1 + \omega^2\mu^2)} .
\end{equation}
"""


@pytest.mark.parametrize("den", [r"T\mu s^3 + (T + \mu) s^2 + s", r"s + (\mu + T) s^2 + \mu T s^3",
                                 r"s(T\mu s^2 + (T + \mu) s + 1)"])
@pytest.mark.parametrize("prose", ["which, expanded, reads", "or, multiplied out,", "equivalently,"])
def test_a_function_restated_in_expanded_form_is_verified(tmp_path, den, prose):
    rep = lint_text(tmp_path, _EXPANDED % (prose, den))
    assert step(rep, "W(s) = \\frac{k}{" + den[:4]).verdict == VERIFIED, show(rep)
    assert step(rep, "\\Re").verdict == VERIFIED, show(rep)


@pytest.mark.parametrize("den", [r"T\mu s^3 + (T - \mu) s^2 + s", r"T\mu s^3 + T s^2 + s"])
def test_a_wrong_expansion_is_refuted_and_the_definition_stays(tmp_path, den):
    rep = lint_text(tmp_path, _EXPANDED % ("which, expanded, reads", den))
    bad = [s for s in rep.steps if s.verdict == REFUTED]
    assert len(bad) == 1 and den[:12] in bad[0].latex, show(rep)
    # the real part after it is of the W the paper defined, not of the wrong expansion
    assert step(rep, "\\Re").verdict == VERIFIED, show(rep)


@pytest.mark.parametrize("prose", ["For the second loop the linear part is", "that is,"])
def test_a_new_definition_of_the_function_is_not_refuted(tmp_path, prose):
    rep = lint_text(tmp_path, _EXPANDED % (prose, r"T\mu s^3 + (T - \mu) s^2 + s"))
    assert all(s.verdict != REFUTED for s in rep.steps), show(rep)


@pytest.mark.parametrize("prose", ["which simplifies to", "which, expanded, reads"])
def test_a_function_of_another_argument_is_no_restatement(tmp_path, prose):
    # W(\tilde s) in a scaled variable is another function of another argument: never refuted
    body = (_EXPANDED % (prose, r"T\mu s^3 + (T - \mu) s^2 + s")).replace(
        r"W(s) = \frac{k}{T", r"W(\tilde s) = \frac{k}{T")
    rep = lint_text(tmp_path, body.replace(r"{T\mu s^3", r"{T\mu \tilde s^3"))
    assert all(s.verdict != REFUTED for s in rep.steps), show(rep)


_SCALARS = r"""Let $a, b, k > 0$. The balance gives
\begin{equation}
  \Omega = \frac{1}{\sqrt{a b}} , \qquad A = \frac{4 k a}{\pi} ,
\end{equation}
so that the velocity amplitude is
\begin{equation}
  V = \Omega A = %s .
\end{equation}
"""


@pytest.mark.parametrize("rhs", [r"\frac{4 k a}{\pi\sqrt{a b}}", r"\frac{4 k}{\pi}\sqrt{\frac{a}{b}}"])
def test_capital_names_with_scalar_results_are_scalars(tmp_path, rhs):
    rep = lint_text(tmp_path, _SCALARS % rhs)
    got = step(rep, "\\Omega A = ")
    assert got.verdict == VERIFIED, show(rep)


@pytest.mark.parametrize("rhs", [r"\frac{4 k}{\pi\sqrt{a b}}", r"\frac{2 k a}{\pi\sqrt{a b}}"])
def test_a_wrong_product_of_scalar_results_is_not_verified(tmp_path, rhs):
    rep = lint_text(tmp_path, _SCALARS % rhs)
    assert step(rep, "\\Omega A = ").verdict != VERIFIED, show(rep)


def test_capital_names_whose_results_hold_capitals_stay_possible_matrices(tmp_path):
    body = (r"The gains are $P = B C$ and $Q = C B$, so that $P Q = B C C B$ and $P + Q = B C + B C$.")
    rep = lint_text(tmp_path, body)
    assert all(s.verdict != VERIFIED for s in rep.steps if "P + Q" in s.latex), show(rep)
