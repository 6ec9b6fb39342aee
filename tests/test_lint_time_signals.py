"""dsm lint: a name applied to the time ``t`` alone is the signal's value at time t
(:func:`dsm_symbolic.verdicts.lint.functions.time_signals`), never the product ``x t``.

A state-space output equation that restates the paper's sliding variable written with ``(t)``
is VERIFIED; a false edit of it is not; a function the paper defines of ``t`` and a value at
one instant (``x(t_0)``) stay as printed.
"""

from __future__ import annotations

import pytest

from dsm_symbolic.verdicts.lint import NOT_CHECKABLE, REFUTED, VERIFIED
from dsm_symbolic.verdicts.lint.functions import time_signals

from _lint import last, lint_text, show

PAPER = r"""\section{Loop}
The plant has the state $x(t)$ and the actuator the state $\xi_1(t)$, with
\begin{equation}
  \sigma(t) = c\, x(t) + \xi_1(t) .
\end{equation}
Written with the state vector, the sliding variable is
\begin{equation}
  \sigma = \begin{pmatrix} %s \end{pmatrix} \begin{pmatrix} x \\ \xi_1 \end{pmatrix} .
\end{equation}
"""


@pytest.mark.parametrize("row,verdict", [
    (r"c & 1", VERIFIED),
    (r"c & 2", NOT_CHECKABLE),    # false: may be a new definition, never verified
    (r"2c & 1", NOT_CHECKABLE),
])
def test_a_restatement_of_a_signal_written_with_its_time_argument(tmp_path, row, verdict):
    rep = lint_text(tmp_path, PAPER % row)
    assert last(rep).verdict == verdict, show(rep)
    assert all(s.verdict != REFUTED for s in rep.steps), show(rep)


@pytest.mark.parametrize("text,read", [
    (r"u(t) = \xi_1(t)", r"u  = \xi_1 "),
    (r"\dot z(t) = f z(t) + g x\left(t\right)", r"\dot z  = f z  + g x "),
    (r"\sigma_{\mathrm{D}}(t) = h z(t)", r"\sigma_{\mathrm{D}}  = h z "),
    (r"\sigma_{\mathrm{D}}(t_0) = 0", r"\sigma_{\mathrm{D}}(t_0) = 0"),   # one instant
    (r"\sin(t) = x(t)", r"\sin(t) = x "),                                  # a function
    (r"W(t) = e^{-t}", r"W(t) = e^{-t}"),                                  # the paper's function
    (r"G(t) = 1", r"G(t) = 1"),                                            # the library's
])
def test_time_arguments_read(text, read):
    assert time_signals(text, {"W"}) == read
