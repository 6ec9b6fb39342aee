"""dsm init reads a paper as dsm lint does: ``j`` is the imaginary unit where the paper's own use
says so (then ``imaginary_unit = 'j'``, and ``j`` is no symbol); a number printed for a quantity
the paper derives is no example value; a control law the draft does not read (one switching on
several signals, as the twisting law does) is named, and so is the law the model is built from."""

from __future__ import annotations

import tomllib

import pytest

from dsm_symbolic.reading.draft import draft_file

_PAPER = r"""\documentclass{article}
\begin{document}
\section{Loop}
The plant is
\begin{equation}
  T \ddot y + \dot y = k v , \label{eq:plant}
\end{equation}
driven through the lag
\begin{equation}
  \mu \dot v + v = u , \label{eq:lag}
\end{equation}
by the controller
\begin{equation}
  u = -a\,\mathrm{sign}(y)%(second)s , \label{eq:law}
\end{equation}
Throughout, $k, T, \mu, a > 0$. The linear part is
\begin{equation}
  W(s) = \frac{k}{s(T s + 1)(\mu s + 1)} , \label{eq:W}
\end{equation}
and the describing function of the switch is $N(A) = 4(a + %(unit)s b)/(\pi A)$, so that
\begin{equation}
  1 + N(A)\,W(%(unit)s\Omega) = 0 . \label{eq:HB}
\end{equation}
With $b = 0$ the switch is the relay $u = -a\,\mathrm{sign}(y)$, which oscillates at
\begin{equation}
  \Omega_0 = \frac{1}{\sqrt{T\mu}} , \label{eq:w0}
\end{equation}
where the gain of the linear part is
\begin{equation}
  |W(%(unit)s\Omega_0)| = \frac{k T\mu}{T + \mu} . \label{eq:gain}
\end{equation}
%(extra)s
\section{Numerical example}
Take $k = 4$, $T = 0.05$, $\mu = 0.005$ and $a = 1.5$. The relay oscillates at $\Omega_0 = 63.25$.
\end{document}
"""


def _line(text, piece):
    return next(n for n, line in enumerate(text.splitlines(), 1) if piece in line)


def _draft(tmp_path, **kw):
    fill = dict(second=r" - b\,\mathrm{sign}(\dot y)", unit="j", extra="")
    fill.update(kw)
    tex = tmp_path / "paper.tex"
    tex.write_text(_PAPER % fill)
    text = draft_file(tex).toml()
    return text, tomllib.loads(text)


def test_j_used_as_the_unit_is_declared_the_imaginary_unit_not_a_symbol(tmp_path):
    text, data = _draft(tmp_path)
    assert data["paper"].get("imaginary_unit") == "j", text
    assert "j" not in data["symbols"], text


def test_j_used_as_an_index_is_no_imaginary_unit(tmp_path):
    extra = r"The gains $k_j$, summed as $\sum_j k_j = 1$, are the weights."
    text, data = _draft(tmp_path, extra=extra)
    assert data["paper"].get("imaginary_unit", "i") == "i", text


def test_i_stays_the_default_unit(tmp_path):
    text, data = _draft(tmp_path, unit="i")
    assert data["paper"].get("imaginary_unit", "i") == "i", text


def test_a_derived_quantity_gets_no_example_value_but_the_parameters_do(tmp_path):
    text, data = _draft(tmp_path)
    sym = data["symbols"]
    assert "Omega0" in sym and "example" not in sym["Omega0"], text
    assert sym["T"]["example"] == "1/20" and sym["mu"]["example"] == "1/200", text
    # Omega_0 = 1/sqrt(T mu) is the relay's HB frequency: a claim derives it, and its number is checked
    by_kind = {c["kind"]: c for c in data["claims"]}
    assert by_kind["hb_frequency"]["define"] == "Omega0" and by_kind["value"]["exact"] == r"\Omega_0", text
    # a derived quantity no claim derives: its printed number is a result, said so
    paper = (_PAPER % dict(second=r" - b\,\mathrm{sign}(\dot y)", unit="j", extra="")).replace(r"\Omega_0", r"\kappa_0")
    tex = tmp_path / "kappa.tex"
    tex.write_text(paper)
    text = draft_file(tex).toml()
    sym = tomllib.loads(text)["symbols"]
    assert "kappa0" in sym and "example" not in sym["kappa0"], text
    assert "derives it at line" in text and "is a result" in text


def test_a_quantity_given_only_a_number_keeps_its_example(tmp_path):
    # no equation derives Omega_0 here: its number is the only value the paper gives it, and a
    # formula at it is not drafted
    paper = _PAPER.replace(r"\Omega_0 = \frac{1}{\sqrt{T\mu}}", r"\Omega_0 > 0")
    tex = tmp_path / "paper.tex"
    tex.write_text(paper % dict(second=r" - b\,\mathrm{sign}(\dot y)", unit="j", extra=""))
    text = draft_file(tex).toml()
    assert "derives it at line" not in text, text
    # |W(j Omega_0)| = k T mu/(T + mu) holds at the HB frequency only, which nothing derives now: it
    # is no identity in a free Omega_0 (that claim was REFUTED), so no claim uses Omega_0
    assert "an equation at a frequency the draft has not derived: it may hold there only" in text, text
    assert "Omega0" not in tomllib.loads(text)["symbols"], text
    # a parameter given only a number keeps it
    assert tomllib.loads(text)["symbols"]["mu"]["example"] == "1/200", text


def test_an_unread_control_law_is_named_and_so_is_the_law_the_model_uses(tmp_path):
    text, data = _draft(tmp_path)
    paper = (tmp_path / "paper.tex").read_text()
    law, relay = _line(paper, r"\label{eq:law}"), _line(paper, "the relay $u")
    assert "twisting law" in text and "several signals" in text, text
    (model,) = [line for line in text.splitlines() if line.startswith("# model ")]
    assert f"NOT READ: the control law at line {law}," in model, text
    assert f"built from the control law at line {relay} instead" in model, text


def test_a_single_switch_law_gives_no_unread_note(tmp_path):
    text, _ = _draft(tmp_path, second="")
    assert "several signals" not in text and "NOT READ" not in text, text


@pytest.mark.parametrize("second", [r" - b\,\mathrm{sign}(\dot y)", r" - b\,\mathrm{sign}(y)\,\mathrm{sign}(\dot y)"])
def test_the_unread_law_is_listed_once(tmp_path, second):
    text, _ = _draft(tmp_path, second=second)
    law = _line((tmp_path / "paper.tex").read_text(), r"\label{eq:law}")
    listed = [line for line in text.splitlines() if line.startswith(f"#   {law}:")]
    assert len(listed) == 1, text


_SECOND_ORDER = r"""\documentclass{article}
\DeclareMathOperator{\sign}{sign}
\begin{document}
The mass $m\ddot x + c\dot x + k x = u_a$ is driven through the lag $T\dot u_a + u_a = u$ by the
relay $u = -M\sign(x)$, with $m, c, k, T, M > 0$.
\end{document}
"""


def test_a_relay_on_the_output_of_a_second_order_plant_is_drafted_as_a_loop(tmp_path):
    # sigma = x of a plant with two states: a manifold c of one entry would not match the
    # plant's realization (the model was taken out); the loop's transfer function with the relay is
    tex = tmp_path / "paper.tex"
    tex.write_text(_SECOND_ORDER)
    doc = tomllib.loads(draft_file(tex).toml())
    (model,) = doc["models"].values()
    assert model["nonlinearity"]["kind"] == "relay" and "transfer_function" in model["loop"]


def test_a_quantity_derived_in_a_constant_the_paper_defines_in_closed_form_gets_no_example(tmp_path):
    """kappa_0 = gamma/sqrt(T mu) with gamma := 2 Gamma(5/4)/(sqrt(pi) Gamma(7/4)): gamma is no
    printed number but a constant, so kappa_0 is still derived and its number a result."""
    paper = (_PAPER % dict(second=r" - b\,\mathrm{sign}(\dot y)", unit="j", extra="")).replace(
        r"\Omega_0 = \frac{1}{\sqrt{T\mu}}", r"\kappa_0 = \frac{\gamma}{\sqrt{T\mu}}").replace(r"\Omega_0", r"\kappa_0")
    paper = paper.replace(r"\begin{document}", "\\begin{document}\nLet $\\gamma := \\frac{2\\Gamma(5/4)}"
                                               "{\\sqrt{\\pi}\\,\\Gamma(7/4)}$.\n", 1)
    tex = tmp_path / "gamma.tex"
    tex.write_text(paper)
    text = draft_file(tex).toml()
    sym = tomllib.loads(text)["symbols"]
    assert "kappa0" in sym and "example" not in sym["kappa0"], text
    assert "derives it at line" in text
