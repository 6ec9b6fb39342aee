"""dsm init on a relay paper with a transport delay and a dead-zone section (a copy of a trial
paper's sections): the printed loop ``k e^{-\\theta s}/(s(Ts+1))`` is a ``[loop]`` model with
``delay = "theta"``; the dead-zone describing function printed in the relay's amplitude and one
more name is a ``dead_zone_relay`` model's, its claim drafted (not checked: the switch is read from
it) with the condition printed beside it; a table that never names the dead zone is the ideal
relay's.  The draft is decided, all VERIFIED;
a misprinted dead-zone formula is no switch, so nothing is placed on it."""

from __future__ import annotations

import json
import tomllib

from _dead_zone import SECTION as DEAD_ZONE
from dsm_symbolic import cli
from dsm_symbolic.reading.draft import draft_file

PAPER = r"""\documentclass{article}
\begin{document}
\section{Loop and describing functions}
A valve-controlled hydraulic cylinder with piston position $y$ is commanded through a long
pilot line, which adds a pure transport delay $\theta > 0$. From the valve command $u$ to the
position $y$ the plant is
\begin{equation}
  W(s) = \frac{k\,e^{-\theta s}}{s(Ts + 1)} , \label{eq:W}
\end{equation}
with velocity gain $k > 0$ and valve time constant $T > 0$. The position is switched on by the
relay $u = -c\,\mathrm{sign}(y)$ of level $c > 0$, whose describing function is
\begin{equation}
  N(A) = \frac{4c}{\pi A} . \label{eq:N}
\end{equation}
A symmetric oscillation $y \approx A\sin(\Omega t)$ satisfies the harmonic-balance (HB) equation
\begin{equation}
  1 + N(A)\,W(j\Omega) = 0 . \label{eq:HB}
\end{equation}

%(dead_zone)sIt is largest at $A = \sqrt{2}\,\Delta$, where its maximum is
$N_\Delta^{\max} = \frac{2c}{\pi\Delta}$, and for $A > \sqrt{2}\,\Delta$ it decreases with $A$.

\section{Numerical example}
Take $k = 12.5$, $T = 4\times10^{-2}$, $c = 0.5$ and $\theta = 1.27\times10^{-2}$, and a dead zone
$\Delta = 2\times10^{-2}$. Table~\ref{tab:delay} lists the HB frequency for three delays.
\begin{table}[h]
\centering
\begin{tabular}{cc}
$\theta$ & $\Omega$ (HB) \\
$5\times10^{-3}$ & $69.27$ \\
$1.27\times10^{-2}$ & $42.15$ \\
$2\times10^{-2}$ & $32.66$ \\
\end{tabular}
\caption{HB frequency, $k = 12.5$, $T = 0.04$, $c = 0.5$.}
\label{tab:delay}
\end{table}
\end{document}
""".replace("%(dead_zone)s", DEAD_ZONE)


def _draft(tmp_path, text, whole=False):
    tex = tmp_path / "paper.tex"
    tex.write_text(text)
    out = tex.with_suffix(".claims.toml")
    d = draft_file(tex)
    out.write_text(d.toml())
    return (tex, out, tomllib.loads(out.read_text())) + ((d,) if whole else ())


def _verdicts(tex, claims, tmp_path):
    run = tmp_path / "run.json"
    cli.main(["check", str(tex), "--claims", str(claims), "--out", str(run), "--quiet", "--workers", "1"])
    return {c["id"]: c["verdict"] for c in json.loads(run.read_text())["claims"]}


def test_the_delay_and_the_dead_zone_make_models_and_the_section_gets_its_claim(tmp_path):
    tex, out, data, d = _draft(tmp_path, PAPER, whole=True)
    models = data["models"]
    assert models["relay"]["loop"]["delay"] == "theta"
    assert "e^" not in models["relay"]["loop"]["transfer_function"]
    assert models["dead_zone_relay"]["nonlinearity"] == {"kind": "dead_zone_relay", "dead_zone": "\\Delta",
                                                          "amplitude": "c"}
    # no plant equation and no control law the draft reads: both loops are read from W(s), from the
    # HB equation's sign and from the two describing functions, which are then their definition,
    # drafted as not checked (each would be VERIFIED whatever it printed)
    unchecked = {(c.kind, c.keys["model"]): c for c in d.unchecked}
    assert set(unchecked) == {("transfer_function", "relay"), ("hb_equation", "relay"),
                              ("describing_function", "relay"), ("describing_function", "dead_zone_relay")}
    assert "line 8: NOT CHECKED: model relay was read from this display" in out.read_text()
    dz = unchecked["describing_function", "dead_zone_relay"]
    assert dz.at["label"] == "eq:NDelta" and dz.keys["assume"] == ["A > \\Delta"]
    (table,) = [c for c in data["claims"] if c["kind"] == "table"]
    assert {r["model"] for r in table["rows"]} == {"relay"}
    verdicts = _verdicts(tex, out, tmp_path)
    assert len(verdicts) == 3 and set(verdicts.values()) == {"VERIFIED"}, verdicts  # the table's three cells


def test_a_misprinted_dead_zone_formula_is_no_switch(tmp_path):
    wrong = PAPER.replace(r"\sqrt{1 - \frac{\Delta^2}{A^2}}", r"\sqrt{1 - \frac{\Delta}{A}}")
    assert wrong != PAPER
    _, out, data = _draft(tmp_path, wrong)
    assert "dead_zone_relay" not in data["models"]
    assert not any("NDelta" in str(c.get("at")) for c in data["claims"])
    assert "N_\\Delta(A)" in out.read_text()  # listed among what is not placed


def test_the_paper_written_with_varpi_is_drafted_as_with_omega(tmp_path):
    (tmp_path / "o").mkdir()
    (tmp_path / "v").mkdir()
    _, _, omega, od = _draft(tmp_path / "o", PAPER, whole=True)
    _, _, varpi, vd = _draft(tmp_path / "v", PAPER.replace(r"\Omega", r"\varpi"), whole=True)
    assert varpi["models"] == omega["models"]
    assert [(c["id"], c["kind"]) for c in varpi["claims"]] == [(c["id"], c["kind"]) for c in omega["claims"]]
    assert [(c.id, c.keys) for c in vd.unchecked] == [(c.id, c.keys) for c in od.unchecked]
    assert varpi["symbols"] == omega["symbols"] and "Omega" not in varpi["symbols"]
