"""The dead-zone section of a trial relay paper, as printed (its opening and describing function),
shared by the lint and init tests of the dead-zone notation."""

SECTION = r"""
\section{A relay with a dead zone}
A three-level valve driver, $u = 0$ for $|y| \le \Delta$ and $u = -c\,\mathrm{sign}(y)$
otherwise, has the describing function
\begin{equation}
  N_\Delta(A) = \frac{4c}{\pi A}\sqrt{1 - \frac{\Delta^2}{A^2}} , \qquad A > \Delta . \label{eq:NDelta}
\end{equation}
"""
