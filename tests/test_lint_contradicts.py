"""dsm lint: a derived equation that cannot hold together with an established earlier one is
REFUTED (:mod:`dsm_symbolic.verdicts.lint.contradicts`); a true one, a rewrite of it and a new
condition consistent with the earlier equation never are."""

from __future__ import annotations

import pytest
import sympy as sp

from _lint import last, lint_text

from dsm_symbolic.verdicts.lint import REFUTED, VERIFIED
from dsm_symbolic.verdicts.lint import contradicts as CT

_HB = r"""\section{Harmonic balance}
The linear part is \begin{equation} G(s) = \frac{K}{s(\tau s + 1)} . \end{equation}
For $\sigma = a\sin(\omega t)$ with $a > b$ the describing function is
\begin{equation}
  N(a) = \frac{4}{\pi a}\left(\sqrt{1 - \frac{b^2}{a^2}} - i\,\frac{b}{a}\right) ,
\end{equation}
and a periodic motion requires \begin{equation} G(i\omega) = -\frac{1}{N(a)} . \end{equation}
The imaginary part balances where
\begin{equation*} \frac{K}{\omega_p(1 + \omega_p^2\tau^2)} = \frac{\pi b}{4} , \end{equation*}
%s
\begin{equation} %s \end{equation}
"""
DERIVED = r"which fixes the frequency $\omega_p$ as the positive root of"




@pytest.mark.parametrize("step", [r"\tau^2\omega_p^3 + \omega_p = \frac{4K}{\pi b}",
                                  r"\omega_p(1 + \tau^2\omega_p^2) = \frac{4K}{\pi b}",
                                  r"\omega_p + \omega_p^3\tau^2 - \frac{4K}{b\pi} = 0"])
def test_a_true_restatement_is_never_refuted_and_rewrites_keep_the_verdict(tmp_path, step):
    rep = lint_text(tmp_path, _HB % (DERIVED, step))
    assert rep.steps[-2].verdict == VERIFIED, rep.steps[-2].reason  # the balance itself
    assert last(rep).verdict == VERIFIED, last(rep).reason


@pytest.mark.parametrize("step", [r"\tau^2\omega_p^3 + \omega_p = \frac{2K}{\pi b}",
                                  r"\omega_p(1 + \tau^2\omega_p^2) = \frac{2K}{\pi b}",
                                  r"\omega_p + \omega_p^3\tau^2 - \frac{2K}{b\pi} = 0"])
def test_a_false_step_is_refuted_and_rewrites_keep_the_verdict(tmp_path, step):
    rep = lint_text(tmp_path, _HB % (DERIVED, step))
    assert last(rep).verdict == REFUTED and "cannot hold with" in last(rep).reason, last(rep).reason


@pytest.mark.parametrize("prose, step", [
    (DERIVED, r"\omega_p = \frac{1}{\tau}"),                        # consistent: a condition on K, b
    (DERIVED, r"\omega_p^2 = \frac{4K}{\pi b}"),                    # consistent at tau, K, b apart
    ("Consider instead", r"\tau^2\omega_p^3 + \omega_p = \frac{2K}{\pi b}"),  # not derived
    (DERIVED, r"\tau^2\omega_p^3 + \omega_p = \frac{2K}{\pi c}"),   # a new name: another quantity
])
def test_a_step_that_may_hold_is_never_refuted(tmp_path, prose, step):
    rep = lint_text(tmp_path, _HB % (prose, step))
    assert last(rep).verdict != REFUTED, last(rep).reason


def test_a_case_value_is_no_premise_for_a_refutation(tmp_path):
    # (posed, so an assumption; a value of one name, so not a premise that a later case contradicts)
    body = r"A periodic motion requires $\omega = 1$. The next crossing then gives $\omega = 3$."
    rep = lint_text(tmp_path, body)
    assert all(s.verdict != REFUTED for s in rep.steps), [(s.latex, s.verdict, s.role) for s in rep.steps]
    x = sp.Symbol("x")
    store = {}
    CT.note(store, 1, "x = 1", x - 1)
    assert CT.contradicted(x - 3, store) is None


def test_the_ideal_test_itself():
    x, y = sp.symbols("x y")
    store = {}
    CT.note(store, 1, "x y = 1", x * y - 1)
    assert CT.contradicted(x * y - 2, store) == (1, "x y = 1")
    assert CT.contradicted(x - 1, store) is None          # x = 1, y = 1 satisfy both
    CT.note(store, 2, "1/x = y", 1 / x - y)
    assert CT.contradicted(x, store) == (2, "1/x = y")    # x = 0 is where 1/x is not defined
    assert CT.contradicted(x * sp.I - 1, store) is None   # complex: not looked at
