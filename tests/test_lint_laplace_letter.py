r"""dsm lint on a paper that writes its Laplace variable as another letter (``W(p) = ...``, the
letter ``s`` being its sliding variable): ``W(\mathrm{j}\omega)`` is the response at an imaginary
argument, so ``j`` is the imaginary unit and the chain is decided; and an equation between two
names (``\Omega = \omega_n``) gives the left one, so a step in ``\omega_n`` alone is decided too
(it was NOT-CHECKABLE, "omega_n is given by an equation")."""

from __future__ import annotations

import pytest

from dsm_symbolic.verdicts.lint import NOT_CHECKABLE, REFUTED, VERIFIED, lint_file


def lint_text(tmp_path, body):
    f = tmp_path / "p.tex"
    f.write_text("\\documentclass{article}\n\\begin{document}\n" + body + "\n\\end{document}\n")
    return lint_file(f)


def step(rep, piece):
    got = [s for s in rep.steps if piece in s.latex]
    assert got, [s.latex for s in rep.steps]
    return got[-1]


_W = r"""The sliding variable is $s = y$, $LETTER$ is the Laplace variable, $\omega_n > 0$, $\zeta > 0$:
\begin{equation}
  NAME(LETTER) = \frac{\omega_n^2}{LETTER(LETTER^2 + 2\zeta\omega_n LETTER + \omega_n^2)} .
\end{equation}
The frequency response is
\begin{equation}
  NAME(\mathrm{j}\omega) = \frac{\omega_n^2}{\mathrm{j}\omega(\omega_n^2 - \omega^2 + 2\mathrm{j}\zeta\omega_n\omega)}
  = \frac{\omega_n^2}{DEN} .
\end{equation}
"""


def paper(den, name="W", letter="p"):
    return _W.replace("LETTER", letter).replace("NAME", name).replace("DEN", den)


@pytest.mark.parametrize("letter", ["p", "\\lambda"])
@pytest.mark.parametrize("name", ["W", "H_{\\mathrm{ol}}"])
@pytest.mark.parametrize("den, verdict", [
    (r"-2\zeta\omega_n\omega^2 + \mathrm{j}\omega(\omega_n^2 - \omega^2)", VERIFIED),
    (r"\mathrm{j}\omega\omega_n^2 - \mathrm{j}\omega^3 - 2\zeta\omega_n\omega^2", VERIFIED),   # a rewrite
    (r"2\zeta\omega_n\omega^2 + \mathrm{j}\omega(\omega_n^2 - \omega^2)", REFUTED),            # a sign
])
def test_a_function_of_another_laplace_letter_applied_at_j_omega(tmp_path, letter, name, den, verdict):
    rep = lint_text(tmp_path, paper(den, name, letter))
    assert step(rep, den).verdict == verdict, step(rep, den).reason
    first = step(rep, r"(\mathrm{j}\omega) = ")
    assert first.verdict == VERIFIED, first.reason


def test_j_as_an_index_is_not_the_unit(tmp_path):
    body = (paper(r"-2\zeta\omega_n\omega^2 + \mathrm{j}\omega(\omega_n^2 - \omega^2)")
            + "The gains add up:\n\\begin{equation}\n  \\sum_j k_j = 1 .\n\\end{equation}\n")
    rep = lint_text(tmp_path, body)
    assert step(rep, r"-2\zeta\omega_n\omega^2").verdict == NOT_CHECKABLE


_NAMED = r"""The natural frequency is $\omega_n > 0$; the relay oscillates at
\begin{equation}
  \Omega = \omega_n ,
\end{equation}
and the gain there is
\begin{equation}
  g = \frac{\omega_n^2}{\omega_n^3} = %s .
\end{equation}
"""


@pytest.mark.parametrize("right, verdict", [
    (r"\frac{1}{\omega_n}", VERIFIED),
    (r"\omega_n^{-1}", VERIFIED),
    (r"\frac{2}{\omega_n}", REFUTED),
])
def test_an_equation_between_two_names_gives_the_left_one(tmp_path, right, verdict):
    rep = lint_text(tmp_path, _NAMED % right)
    got = step(rep, right)
    assert got.verdict == verdict, got.reason


def test_a_step_in_the_left_name_may_still_use_the_equation(tmp_path):
    body = _NAMED.replace(r"g = \frac{\omega_n^2}{\omega_n^3} = %s", r"g = \frac{\Omega^2}{\Omega^3} = \frac{2}{\omega_n}")
    rep = lint_text(tmp_path, body)
    assert step(rep, r"\frac{2}{\omega_n}").verdict != VERIFIED
