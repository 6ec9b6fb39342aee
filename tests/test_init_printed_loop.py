"""dsm init on a paper that gives its loop only as a printed transfer function, closed through a
switch it describes in words and by the describing function it prints (no plant or actuator
equations, no control law): the draft's model is that transfer function in the ``[loop]`` form,
its sign fixed by the paper's HB equation (``1 + N P = 0``: ``P``; ``G = 1/N``: ``-G``), its switch
the one the describing function is (the relay with hysteresis of two names, the ideal relay of
one).  A paper without an HB equation gets no such model.  ``printed_loop_paper.tex``: a two-lag
process with an integrating valve and a hysteretic relay, with a planted sign error in the real
part of ``P(j Omega)`` and a misprinted HB amplitude in its table."""

from __future__ import annotations

import json
import shutil
import tomllib
from pathlib import Path

import pytest

from dsm_symbolic import cli
from dsm_symbolic.reading.draft import draft_file

DATA = Path(__file__).parent / "data" / "init"

RELAY = r"""\documentclass{article}
\begin{document}
\section{Loop}
A motor with gain $k > 0$ and two equal lags $T > 0$ is switched by a relay of level $M > 0$.
Seen from the relay's output to its input, the loop is
\begin{equation}
  G(s) = %(sign)s\frac{k}{s(T s + 1)^2} , \label{eq:G}
\end{equation}
and the relay has the describing function
\begin{equation}
  N(a) = \frac{4M}{\pi a} . \label{eq:N}
\end{equation}
%(hb)s
whose solution is
\begin{equation}
  \omega_p = \frac{1}{T} , \label{eq:wp}
\end{equation}
with the amplitude
\begin{equation}
  a_p = \frac{%(amp)sMkT}{\pi} . \label{eq:ap}
\end{equation}
Take $k = 2$, $T = 0.5$ and $M = 1$.
\end{document}
"""
HB_SWITCH = r"""The oscillation satisfies the harmonic-balance equation
\begin{equation}
  G(i\omega) = \frac{1}{N(a)} , \label{eq:HB}
\end{equation}"""


def _draft(tmp_path, text, name="paper.tex"):
    tex = tmp_path / name
    tex.write_text(text)
    d = draft_file(tex)
    out = tex.with_suffix(".claims.toml")
    out.write_text(d.toml())
    return tex, out, tomllib.loads(out.read_text()), d


def _verdicts(tex, claims, tmp_path):
    run = tmp_path / "run.json"
    cli.main(["check", str(tex), "--claims", str(claims), "--out", str(run), "--quiet"])
    return {c["id"]: c["verdict"] for c in json.loads(run.read_text())["claims"]}


@pytest.fixture(scope="module")
def hysteresis(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("printed")
    shutil.copy(DATA / "printed_loop_paper.tex", tmp / "paper.tex")
    return _draft(tmp, (tmp / "paper.tex").read_text()), tmp


def test_the_printed_transfer_function_and_the_hysteresis_df_make_the_model(hysteresis):
    (_, _, data, d), _ = hysteresis
    (name, model), = data["models"].items()
    assert name == "relay_hysteresis"
    assert model["loop"] == {"transfer_function": r"\frac{K}{s(T_1 s + 1)(T_2 s + 1)}"}
    assert model["nonlinearity"] == {"kind": "relay_hysteresis", "hysteresis": "h", "amplitude": "M"}
    by_id = {c["id"]: c for c in data["claims"]}
    # the model is read from the printed P(s), from the describing function (its switch) and from
    # the HB equation (the loop's sign): those three are its definition, drafted as not checked
    unchecked = {c.id: c for c in d.unchecked}
    assert set(unchecked) == {"tf", "df", "hb-equation"} and not set(unchecked) & set(by_id)
    assert unchecked["tf"].keys == {"model": "relay_hysteresis", "input": "feedback", "define": "P"}
    assert unchecked["df"].keys["assume"] == [r"A \ge h"]  # the condition printed beside the formula,
    assert "A \\ge h -- " not in d.toml()                   # which is then no claim left unplaced
    assert unchecked["hb-equation"].keys["transfer"] == "feedback"
    assert by_id["frequency-equation-Omega_h"]["variable"] == "Omega_h"
    assert by_id["amplitude-A_h"]["frequency"] == r"\Omega_h"
    assert "was read from this display" in unchecked["tf"].why and "not checked" in unchecked["tf"].why


def test_a_formula_without_the_hysteresis_is_not_put_on_the_hysteresis_model(hysteresis):
    (_, out, data, _), _ = hysteresis
    # Omega_0 = 1/sqrt(T_1 T_2) is the ideal relay's frequency (h = 0): on the hysteresis model
    # it would be refuted although the paper is right
    assert not any(c.get("define") == "Omega0" for c in data["claims"])
    assert "the ideal relay's (at h = 0)?" in out.read_text()


def test_the_draft_is_decided_and_refutes_only_the_planted_errors(hysteresis):
    (tex, out, data, _), tmp = hysteresis
    verdicts = _verdicts(tex, out, tmp)
    tables = [c for c in data["claims"] if c["kind"] == "table"]
    # a table claim: one per cell; the model's definition (P(s), N(A), the HB equation's sign) is not
    # checked, nor the chain P(j Omega) = ..., which needs the formula only the unchecked P(s) gives
    assert len(verdicts) == len(data["claims"]) - len(tables) + 16 == 21
    # Re P(j Omega) is -K(T_1 + T_2)/((1 + Omega^2 T_1^2)(1 + Omega^2 T_2^2)): the paper prints +;
    # the HB amplitude at h = 0.05 is 0.62103: the table prints 0.6120
    wrong = {"frequency-response", "table-tab-hb:h=1/20:sigma-hb"}
    assert {i for i, v in verdicts.items() if v != "VERIFIED"} == wrong
    assert {verdicts[i] for i in wrong} == {"REFUTED"}
    assert next(c for c in data["claims"] if c["id"] == "frequency-response")["at"] == "eq:re"
    assert sum(i.startswith("table-tab-hb:") for i in verdicts) == 16  # four rows of four cells


def test_the_table_row_the_paper_s_conditions_exclude_is_left_out(hysteresis):
    (_, out, data, _), _ = hysteresis
    (table,) = [c for c in data["claims"] if c["kind"] == "table"]
    assert [r["values"]["h"] for r in table["rows"]] == ["1/50", "1/20", "1/10", "1/5"]
    assert [c["quantity"] for c in table["columns"]] == ["hb_frequency", "hb_amplitude", "orbit_frequency",
                                                          "orbit_amplitude"]
    # h = 0 is the ideal relay's row; h > 0 is stated, so it is no row of the hysteresis model
    assert "row 2: 0 -- h = 0, which the paper's condition on h (positive) excludes" in out.read_text()


def test_the_switch_form_of_the_hb_equation_negates_the_printed_loop(tmp_path):
    tex, out, data, d = _draft(tmp_path, RELAY % dict(sign="-", hb=HB_SWITCH, amp="2"))
    (name, model), = data["models"].items()
    assert name == "relay" and model["nonlinearity"] == {"kind": "relay", "amplitude": "M"}
    from dsm_symbolic.reading.modelfile.grammar import read_transfer_function

    import sympy as sp

    num, den = read_transfer_function(model["loop"]["transfer_function"], "loop", {
        n: sp.Symbol(n, positive=True) for n in ("k", "T")})
    s, k, T = sp.Symbol("s"), sp.Symbol("k", positive=True), sp.Symbol("T", positive=True)
    assert sp.cancel(num / den - k / (s * (T * s + 1) ** 2)) == 0  # P = -G
    # G(s), N(a) and the HB equation are the model's definition: drafted, with G's form, as not checked
    by_kind = {c.kind: c for c in d.unchecked}
    assert by_kind["transfer_function"].keys["input"] == "switch" and by_kind["hb_equation"].keys["transfer"] == "switch"
    verdicts = _verdicts(tex, out, tmp_path)
    assert len(verdicts) == 2 and set(verdicts.values()) == {"VERIFIED"}, verdicts


def test_a_wrong_amplitude_on_the_printed_loop_is_refuted(tmp_path):
    # the HB amplitude of k/(s(Ts+1)^2) with the relay is 2MkT/pi: a printed 4MkT/pi is wrong
    tex, out, data, _ = _draft(tmp_path, RELAY % dict(sign="-", hb=HB_SWITCH, amp="4"))
    verdicts = _verdicts(tex, out, tmp_path)
    assert verdicts.pop("amplitude-a_p") == "REFUTED"
    assert set(verdicts.values()) == {"VERIFIED"}, verdicts


def test_without_an_hb_equation_the_printed_transfer_function_is_no_model(tmp_path):
    _, out, data, _ = _draft(tmp_path, RELAY % dict(sign="-", hb="The loop oscillates,", amp="2"))
    assert data.get("models", {}) == {} and data.get("claims", []) == []
    assert ("is a transfer function, but the loop's equations (plant, actuator) were not read and no HB "
            "equation closes it through a switch the paper gives, so no model is proposed") in out.read_text()
