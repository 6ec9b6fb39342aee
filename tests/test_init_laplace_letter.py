"""dsm init on a paper that writes its Laplace variable as ``p`` (``G_{\\mathrm{o}}(p) = ...``): the
draft reads the letter as ``s``, as ``dsm lint`` reads it, so it drafts the same loop as from the
paper spelled with ``s``, declares ``p`` (a located ``G(p) = ...`` prints it) and the draft
checks.  Also: a frequency or amplitude harmonic balance derives gets no example value from a
number printed for it (an orbit's), and a describing function's condition stated after it, in
its sentence, counts as stated."""

from __future__ import annotations

import tomllib

import pytest
import sympy as sp

from dsm_symbolic.reading.draft import draft_file
from dsm_symbolic.reading.latex.convert import parse_chain

from test_init_printed_loop import _verdicts

PAPER = r"""\documentclass{article}
\begin{document}
\title{A relay with hysteresis around two lags}
\section{Loop}
A motor with gain $k_m > 0$ and lags $T_1, T_2 > 0$ is switched by a relay with hysteresis of
half-width $h > 0$ and level $U > 0$. In negative feedback the relay sees the linear part
\begin{equation}
  G_{\mathrm{o}}(L) = \dfrac{k_m}{L(T_1 L + 1)(T_2 L + 1)} . \label{eq:Go}
\end{equation}
Its imaginary part is
\begin{equation}
  \operatorname{Im} G_{\mathrm{o}}(\mathrm{j}\Omega) = \dfrac{k_m(\Omega^2 T_1 T_2 - 1)}{\Omega(1 + \Omega^2 T_1^2)(1 + \Omega^2 T_2^2)} . \label{eq:ImG}
\end{equation}
The relay with hysteresis has the describing function
\begin{equation}
  N(X_0) = \dfrac{4U}{\pi X_0}\left(\sqrt{1 - \dfrac{h^2}{X_0^2}} - \mathrm{j}\dfrac{h}{X_0}\right) , \label{eq:DF}
\end{equation}
COND and an oscillation requires
\begin{equation}
  G_{\mathrm{o}}(\mathrm{j}\Omega) = -\dfrac{1}{N(X_0)} . \label{eq:HB}
\end{equation}
\section{Numeric example}
Take $k_m = 5$, $T_1 = 0.1$, $T_2 = 0.02$, $U = 1$ and $h = 0.01$. The exact periodic orbit has
$\Omega = 19.63$ and $X_0 = 0.1352$.
\end{document}
"""


def _draft(tmp_path, letter="p", cond="for $X_0 \\ge h$,"):
    tex = tmp_path / "paper.tex"
    tex.write_text(PAPER.replace("(L", "(" + letter).replace("L(", letter + "(").replace("L + 1", letter + " + 1")
                   .replace("COND", cond))
    d = draft_file(tex)
    out = tmp_path / "paper.claims.draft.toml"
    out.write_text(d.toml())
    return tex, out, tomllib.loads(out.read_text()), d


def _tf(model):
    text = model["loop"]["transfer_function"]
    return parse_chain(text, symbols={}).parts[0]


@pytest.mark.parametrize("letter", ["p", "s", "\\lambda"])
def test_the_loop_is_drafted_whichever_letter_the_paper_writes(tmp_path, letter):
    tex, out, data, _ = _draft(tmp_path, letter)
    (name, model), = data["models"].items()
    assert name == "relay_hysteresis"
    s, k, T1, T2 = (sp.Symbol(n) for n in ("s", "k_m", "T1", "T2"))
    got = _tf(model).xreplace({x: sp.Symbol(x.name) for x in _tf(model).free_symbols})
    assert sp.cancel(got - k / (s * (T1 * s + 1) * (T2 * s + 1))) == 0, model
    assert (letter.lstrip("\\") in data["symbols"]) == (letter != "s"), data["symbols"]
    assert model["loop"]["transfer_function"] == r"\dfrac{k_m}{s(T_1 s + 1)(T_2 s + 1)}"  # as printed, in s
    verdicts = _verdicts(tex, out, tmp_path)
    assert verdicts, data
    assert set(verdicts.values()) == {"VERIFIED"}, verdicts
    assert any(c["kind"] == "frequency_response" for c in data["claims"]), data["claims"]


def test_an_error_in_the_p_paper_is_refuted(tmp_path):
    tex, out, data, _ = _draft(tmp_path)
    tex.write_text(tex.read_text().replace(r"k_m(\Omega^2 T_1 T_2 - 1)", r"k_m(\Omega^2 T_1 T_2 + 1)"))
    verdicts = _verdicts(tex, out, tmp_path)
    assert "REFUTED" in verdicts.values(), verdicts


def test_the_located_transfer_function_in_p_checks_once_uncommented(tmp_path):
    tex, out, _, _ = _draft(tmp_path)
    text = out.read_text()
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line == "#   id = 'tf'") - 1
    end = next(i for i in range(start, len(lines)) if lines[i].startswith("#   define"))
    lines[start:end + 1] = [line[4:] for line in lines[start:end + 1]]
    out.write_text("\n".join(lines) + "\n")
    assert _verdicts(tex, out, tmp_path)["tf"] == "VERIFIED"


def test_a_printed_orbit_frequency_is_no_example_value(tmp_path):
    _, _, data, _ = _draft(tmp_path)
    for name in ("Omega", "X0"):
        spec = data["symbols"].get(name, {})
        assert "example" not in spec, data["symbols"]
    assert data["symbols"]["T1"]["example"] == "1/10"
    assert "harmonic balance derives" in (tmp_path / "paper.claims.draft.toml").read_text()


@pytest.mark.parametrize("cond,stated", [
    ("for $X_0 \\ge h$,", True),                          # right after it, in its sentence
    ("valid for $X_0 > h$.", True),
    ("It is bounded. Its domain is $X_0 \\ge h$,", True),   # in the next sentence
    ("It is bounded. It is odd. Its domain is $X_0 \\ge h$,", False),  # two sentences later
    ("", False),
])
def test_a_condition_after_the_describing_function(tmp_path, cond, stated):
    _, out, _, d = _draft(tmp_path, cond=cond)
    text = out.read_text()
    assert ("which the text before it does not state" not in text) == stated, text


FREQ = r"""The frequency with hysteresis solves
\begin{equation}
  \pi h\,\Omega_{\mathrm{h}}(1 + \Omega_{\mathrm{h}}^2 T_1^2)(1 + \Omega_{\mathrm{h}}^2 T_2^2) = 4 U k_m (1 - \Omega_{\mathrm{h}}^2 T_1 T_2) , \label{eq:freqh}
\end{equation}
and without it $\Omega^{\ast} = 1/\sqrt{T_1 T_2}$.
\section{Numeric example}
Take $k_m = 5$, $T_1 = 0.1$, $T_2 = 0.02$, $U = 1$. The ideal relay gives $\Omega^{\ast} = 22.36$.
With $h = 0.01$ the quintic gives $\Omega_{\mathrm{h}} = %s$."""


@pytest.mark.parametrize("printed,verdict", [("20.17", "VERIFIED"), ("20.71", "REFUTED")])
def test_a_result_printed_before_a_value_is_not_among_its_values(tmp_path, printed, verdict):
    tex = tmp_path / "paper.tex"
    body = PAPER.replace("(L", "(p").replace("L(", "p(").replace("L + 1", "p + 1").replace("COND", "for $X_0 \\ge h$,")
    head, _, _ = body.partition(r"\section{Numeric example}")
    tex.write_text(head + FREQ % printed + "\n\\end{document}\n")
    out = tmp_path / "paper.claims.draft.toml"
    out.write_text(draft_file(tex).toml())
    data = tomllib.loads(out.read_text())
    (value,) = [c for c in data["claims"] if c["kind"] == "value"]
    assert "Omegastar" not in value.get("values", {}) and value["values"]["h"] == "1/100", value
    assert _verdicts(tex, out, tmp_path)[value["id"]] == verdict
