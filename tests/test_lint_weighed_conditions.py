r"""A sign condition the prose weighs rather than states ("$c_2 > 0$ is sufficient for
stability") is no fact of the paper: lint used it as one, so a step true only under it
(``c_1 + c_2\tau > 0``) came out VERIFIED "under the paper's sign facts c2 > 0"."""

import pytest

from _lint import lint_text, show
from dsm_symbolic.verdicts.lint import VERIFIED

BODY = r"""Let $c_1 > 0$ and $\tau > 0$. The sliding motion is stable if and only if
\begin{equation}
  c_1 + c_2\tau > 0 .
\end{equation}
In particular $c_2 > 0$ %s
"""


@pytest.mark.parametrize("after", ["is sufficient for stability.", "would suffice.",
                                   "is not necessary.", "guarantees it."])
def test_a_weighed_condition_is_no_fact(tmp_path, after):
    rep = lint_text(tmp_path, BODY % after)
    step = next(s for s in rep.steps if s.latex.strip().startswith(r"c_1 + c_2\tau"))
    assert step.verdict != VERIFIED, show(rep)


def test_a_stated_condition_is_a_fact(tmp_path):
    rep = lint_text(tmp_path, BODY.replace("In particular $c_2 > 0$ %s", "") .replace(
        r"Let $c_1 > 0$ and $\tau > 0$.", r"Let $c_1 > 0$, $c_2 > 0$ and $\tau > 0$."))
    step = next(s for s in rep.steps if s.latex.strip().startswith(r"c_1 + c_2\tau"))
    assert step.verdict == VERIFIED, show(rep)
