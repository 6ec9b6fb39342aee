"""dsm init reads a quantity given to a name (``T_1 = \\SI{100}{\\milli\\second}``, ``\\num{...}``)
as the name's example value in the SI base unit, so the model that needs it compiles; a unit
with a prefix the reader does not know is left unread, with the reason listed."""

from __future__ import annotations

import tomllib

import pytest

from dsm_symbolic.reading.draft import draft_file

from test_init_laplace_letter import PAPER
from test_init_printed_loop import _verdicts

PLAIN = "Take $k_m = 5$, $T_1 = 0.1$, $T_2 = 0.02$, $U = 1$ and $h = 0.01$."
TABLE = r"""
\begin{table}[h]
\begin{tabular}{ccc}
$h$ & $\Omega$ HB & $X_0$ HB \\
\hline
$0.01$ & $20.17$ & $0.1301$ \\
\end{tabular}
\label{tab:hb}
\end{table}
"""


def _draft(tmp_path, example):
    tex = tmp_path / "paper.tex"
    text = PAPER.replace("(L", "(p").replace("L(", "p(").replace("L + 1", "p + 1").replace("COND", "for $X_0 \\ge h$,")
    tex.write_text(text.replace(PLAIN, example).replace("\\end{document}", TABLE + "\\end{document}"))
    d = draft_file(tex)
    out = tmp_path / "paper.claims.draft.toml"
    out.write_text(d.toml())
    return tex, out, tomllib.loads(out.read_text())


@pytest.mark.parametrize("t1,t2,u", [
    (r"\SI{100}{\milli\second}", r"\SI{20}{\milli\second}", r"\num{1}"),
    (r"\SI{0.1}{\second}", r"\SI{2e-2}{\second}", "1"),
    (r"\SI{100}{ms}", r"\SI{20000}{\micro\second}", r"\num{1.0}"),
])
def test_a_quantity_is_the_example_value_in_the_base_unit(tmp_path, t1, t2, u):
    tex, out, data = _draft(tmp_path, f"Take $k_m = 5$, $T_1 = {t1}$, $T_2 = {t2}$, $U = {u}$ and $h = 0.01$.")
    sym = data["symbols"]
    assert (sym["T1"]["example"], sym["T2"]["example"], sym["U"]["example"]) == ("1/10", "1/50", "1"), sym
    assert list(data["models"]) == ["relay_hysteresis"], data
    assert any(c["kind"] == "table" for c in data["claims"]), data["claims"]
    verdicts = _verdicts(tex, out, tmp_path)
    assert verdicts and set(verdicts.values()) == {"VERIFIED"}, verdicts


def test_a_prefix_on_an_unknown_unit_is_not_read(tmp_path):
    _, out, data = _draft(tmp_path, r"Take $k_m = 5$, $T_1 = \SI{100}{\milli\fortnight}$, $T_2 = 0.02$, "
                                    "$U = 1$ and $h = 0.01$.")
    assert "example" not in data["symbols"].get("T1", {}), data["symbols"]
    assert "the number is not read" in out.read_text()
