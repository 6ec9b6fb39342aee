r"""A limit statement ``\lim_{\tau \to \infty} \omega_p = 0`` gives ``\omega_p`` no value: lint
recorded it as ``\omega_p = 0``, and a later step in ``\omega_p`` was excused as "omega_p is
given by an equation at the limit's line"."""

from _lint import lint_text, show
from dsm_symbolic.verdicts.lint import REFUTED

BODY = r"""Let $a > 0$ and $\tau > 0$. For a slow sensor
\begin{equation}
  \lim_{\tau \to \infty} \omega_p = 0 .
\end{equation}
Then
\begin{equation}
  \omega_p a + \omega_p a = 2\omega_p a = 3\omega_p a .
\end{equation}
"""


def test_a_limit_gives_its_name_no_value(tmp_path):
    rep = lint_text(tmp_path, BODY)
    step = next(s for s in rep.steps if s.latex.strip().startswith(r"2\omega_p a"))
    assert step.verdict == REFUTED, show(rep)
    assert "given by an equation" not in step.reason
