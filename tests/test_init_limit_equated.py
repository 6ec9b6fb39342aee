r"""A drafted limit never takes a quantity the paper equates to an expression for a constant:
``\lim_{\varpi_n\to\infty} \nu_{HB}/\varpi_n = 1`` after ``\nu_{HB} = \sqrt{\varpi_n(\varpi_n - 2\zeta c)}``
is true, but with ``nu_HB`` a plain symbol it would be decided as ``0 = 1`` and REFUTED."""

from dsm_symbolic.reading.draft import draft_file

PAPER = r"""
\documentclass{article}
\begin{document}
Let $\zeta > 0$, $c > 0$ and $\varpi_n > 0$.  The oscillation has the frequency
\begin{equation}
  \nu_{\mathrm{HB}} = \sqrt{\varpi_n(\varpi_n - 2\zeta c)} . \label{eq:nu}
\end{equation}
It grows like the actuator's, $\lim_{\varpi_n \to \infty} \nu_{\mathrm{HB}}/\varpi_n = 1$, and
$\lim_{\varpi_n \to \infty} \frac{\varpi_n + c}{\varpi_n} = 1$.
\end{document}
"""


def test_a_limit_of_an_equated_quantity_is_not_drafted_as_a_constant(tmp_path):
    tex = tmp_path / "paper.tex"
    tex.write_text(PAPER)
    d = draft_file(tex)
    limits = [c for c in d.claims if c.kind == "limit"]
    assert len(limits) == 1 and "varpi_n + c" in limits[0].at.get("math", "")
    note = [n for n in d.notes if "a limit of nu_HB" in n[2]]
    assert len(note) == 1 and "define" in note[0][2]
