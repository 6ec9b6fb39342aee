"""dsm init reads a loop printed as differential equations in the paper's own names.

The plant ``\\ddot\\theta = b u_a``, the actuator ``\\ddot u_a + 2\\zeta\\varpi_n\\dot u_a +
\\varpi_n^2 u_a = \\varpi_n^2 v`` and the relay ``v = -M sgn(\\varsigma)`` on ``\\varsigma =
\\dot\\theta + c\\theta`` are the ``[loop]`` model with the states ``(theta, theta', u_a, u_a')``:

    A = [[0, 1, 0, 0], [0, 0, b, 0], [0, 0, 0, 1], [0, 0, -varpi_n^2, -2 zeta varpi_n]],
    B = (0, 0, 0, varpi_n^2),  C = (c, 1, 0, 0),  C_x = (1, 0, 0, 0),

whose transfer function from ``v`` to ``varsigma`` is ``b varpi_n^2 (s + c)/(s^2 (s^2 + 2 zeta
varpi_n s + varpi_n^2))``.  The four equations are the model's definition: drafted as not
checked.  The printed transfer function the HB equation closes is checked against the loop,
so a sign error in its zero is refuted.
"""

from __future__ import annotations

import tomllib

import pytest
import sympy as sp

from dsm_symbolic import cli
from dsm_symbolic.reading.draft import draft_file

PAPER = r"""\documentclass{article}
\begin{document}
\section{The loop}
The plant is a double integrator with gain $b > 0$,
\begin{equation}
  \ddot\theta = b\,u_a , \label{eq:plant}
\end{equation}
driven through an actuator with $\zeta > 0$ and $\varpi_n > 0$,
\begin{equation}
  \ddot u_a + 2\zeta\varpi_n \dot u_a + \varpi_n^2 u_a = \varpi_n^2 v . \label{eq:act}
\end{equation}
The sliding variable and the relay are
\begin{equation}
  \varsigma = \dot\theta + c\theta , \qquad v = -M\,\mathrm{sgn}(\varsigma) , \label{eq:law}
\end{equation}
with $c > 0$ and $M > 0$. In negative feedback the relay sees
\begin{equation}
  W(s) = \frac{b\,\varpi_n^2 (s %s c)}{s^2 (s^2 + 2\zeta\varpi_n s + \varpi_n^2)} , \label{eq:W}
\end{equation}
and with $N(a) = 4M/(\pi a)$ an oscillation satisfies
\begin{equation}
  1 + N(a)\,W(\mathrm{i}\nu) = 0 . \label{eq:HB}
\end{equation}
Take $b = 2$, $c = 2$, $\zeta = 0.5$, $\varpi_n = 20$ and $M = 1$.
\end{document}
"""


def _paper(tmp_path, sign):
    p = tmp_path / "paper.tex"
    p.write_text(PAPER % sign)
    return p


def test_the_equations_are_a_loop_model_with_its_matrices(tmp_path):
    d = draft_file(_paper(tmp_path, "+"))
    (m,) = [m for m in d.models if m.name == "relay"]
    assert m.form == "loop" and m.nonlin == {"kind": "relay", "amplitude": sp.Symbol("M")}
    table = tomllib.loads(d.toml())["models"]["relay"]["loop"]
    assert table["C"] == [["c", "1", "0", "0"]] and table["C_x"] == [["1", "0", "0", "0"]]
    assert table["A"][1] == ["0", "0", "b", "0"] and table["A"][0] == ["0", "1", "0", "0"]
    b, c, z, w, s = sp.symbols("b c zeta varpi_n s")
    assert sp.cancel(m.loop_tf - b * w**2 * (s + c) / (s**2 * (s**2 + 2 * z * w * s + w**2))) == 0
    assert m.signals["thetaddot"] == "w1''" and m.signals["udot_a"] == "w3'"


def test_an_equation_the_model_was_read_from_is_never_checked_against_it(tmp_path):
    d = draft_file(_paper(tmp_path, "+"))
    unchecked = {(c.id, c.kind): c.at for c in d.unchecked}
    assert unchecked == {("plant", "model_equation"): "eq:plant", ("actuator", "model_equation"): "eq:act",
                         ("manifold", "model_equation"): {"label": "eq:law", "equation": 1},
                         ("control-law", "model_equation"): {"label": "eq:law", "equation": 2}}
    defining = {"eq:plant", "eq:act", "eq:law"}
    for c in d.claims:
        at = c.at if isinstance(c.at, str) else (c.at or {}).get("label")
        assert at not in defining, c
    assert all("not checked" in c.why for c in d.unchecked)


@pytest.mark.parametrize("sign, verdict", [("+", "VERIFIED"), ("-", "REFUTED")])
def test_the_printed_transfer_function_is_checked_against_the_loop(tmp_path, capsys, sign, verdict):
    paper = _paper(tmp_path, sign)
    assert cli.main(["init", str(paper)]) == 0
    (tmp_path / "paper.claims.toml").write_text((tmp_path / "paper.claims.draft.toml").read_text())
    cli.main(["check", str(paper), "--workers", "1", "--label", "tf"])
    out = capsys.readouterr().out
    row = [x for x in out.splitlines() if x.startswith("tf ")]
    assert row and row[0].split()[3] == verdict, out


def test_a_manifold_on_the_state_is_read_when_the_control_is_named_u(tmp_path, capsys):
    # spelled u and \sigma, the plant and actuator were read before, but the relay was put on
    # sigma = theta (the manifold's equation unread): the correct W was then REFUTED
    text = (PAPER % "+").replace(r"\varsigma", r"\sigma").replace(" v .", " u .").replace("v = -M", "u = -M")
    paper = tmp_path / "paper.tex"
    paper.write_text(text)
    d = draft_file(paper)
    (m,) = d.models
    assert m.matrices["C"] == [["c", "1", "0", "0"]] and m.signals["u"] == "u" and m.signals["sigma"] == "sigma"
    assert cli.main(["init", str(paper)]) == 0
    (tmp_path / "paper.claims.toml").write_text((tmp_path / "paper.claims.draft.toml").read_text())
    assert cli.main(["check", str(paper), "--workers", "1"]) == 0
    assert "3/3 as expected" in capsys.readouterr().out
