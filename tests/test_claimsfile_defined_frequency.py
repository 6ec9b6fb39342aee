"""An HB amplitude at a frequency an earlier hb_frequency claim ``define``s, on a loop with an
input delay (no closed-form frequencies): the name stands for the printed frequency once that
claim verifies it, so the amplitude is decided; a printed frequency that is not verified gives
the name no value (UNDECIDED, saying so), never an amplitude decided at a wrong frequency."""

from _claimsfile import run_paper

PAPER = r"""
\documentclass{article}
\begin{document}
\begin{equation}
  \Omega_0 = \frac{\pi}{2\theta} , \qquad \bar a_0 = \frac{8ck\theta}{\pi^2} . \label{eq:int}
\end{equation}
\end{document}
"""

HEAD = r"""
[symbols]
k = { assume = "positive", example = "12.5" }
c = { assume = "positive", example = "0.5" }
theta = { assume = "positive", example = "0.0127" }
Omega0 = { assume = "positive", latex = '\Omega_0' }
abar0 = { assume = "positive", latex = '\bar a_0' }

[models.int]
loop = { transfer_function = '\frac{k}{s}', delay = "theta" }
nonlinearity = { kind = "relay", amplitude = "c" }
"""

CLAIMS = """
[[claims]]
id = "freq"
kind = "hb_frequency"
at = { label = "eq:int", equation = 1 }
model = "int"
define = "Omega0"

[[claims]]
id = "amp"
kind = "hb_amplitude"
at = { label = "eq:int", equation = 2 }
model = "int"
frequency = '\\Omega_0'
depends_on = ["freq"]
"""


def _verdicts(tmp_path, paper):
    out = run_paper(tmp_path, paper, HEAD, CLAIMS)
    return {k: str(r.verdict) for k, r in out.items()}, out


def test_the_amplitude_at_the_defined_frequency_is_verified(tmp_path):
    got, out = _verdicts(tmp_path, PAPER)
    assert got == {"freq": "VERIFIED", "amp": "VERIFIED"}, out["amp"].outcome.why


def test_a_wrong_amplitude_there_is_refuted(tmp_path):
    got, out = _verdicts(tmp_path, PAPER.replace(r"\frac{8ck\theta}", r"\frac{4ck\theta}"))
    assert got == {"freq": "VERIFIED", "amp": "REFUTED"}, out["amp"].outcome.why


def test_an_unverified_frequency_gives_the_name_no_value(tmp_path):
    got, out = _verdicts(tmp_path, PAPER.replace(r"\frac{\pi}{2\theta}", r"\frac{\pi}{\theta}"))
    assert got["freq"] == "REFUTED" and got["amp"] != "VERIFIED" and got["amp"] != "REFUTED", got
    assert "not verified" in out["amp"].outcome.why, out["amp"].outcome.why
