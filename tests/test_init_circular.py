"""dsm init never checks an equation against a model it read from that equation.

Without plant or actuator equations the draft's loop *is* the printed transfer function (closed
through the switch by the HB equation, whose sign it takes): a transfer_function claim on that
display, or an hb_equation claim on that HB equation, would restate the model and be VERIFIED
whatever the paper prints there.  They are drafted as not checked, saying why and what would make
them a check.  With the plant's and actuator's equations read, the printed transfer function the
HB equation closes is a claim against the loop they give, so a planted error in it is REFUTED.
"""

from __future__ import annotations

import json
import re
import shutil
import tomllib
from pathlib import Path

import pytest

from dsm_symbolic import cli
from dsm_symbolic.reading.draft import draft_file, write_draft

#: the loop printed alone: k/(s(Ts + 1)^2) seen by a relay of level M, with a planted error
#: (T s - 1) in one lag for the paper that prints no plant equation
PRINTED_ONLY = r"""\documentclass{article}
\begin{document}
\section{Loop}
A motor with gain $k > 0$ and lag $T > 0$ is switched by a relay of level $M > 0$.
Seen from the relay's output to its input, the loop is
\begin{equation}
  G(s) = \frac{k}{s(T s + 1)(T s %(sign)s 1)} , \label{eq:G}
\end{equation}
and the relay has the describing function
\begin{equation}
  N(a) = \frac{4M}{\pi a} . \label{eq:N}
\end{equation}
The oscillation satisfies
\begin{equation}
  G(i\omega) = -\frac{1}{N(a)} , \label{eq:HB}
\end{equation}
whose solution is $\omega_p = 1/T$ with the amplitude
\begin{equation}
  a_p = \frac{2MkT}{\pi} . \label{eq:ap}
\end{equation}
Take $k = 2$, $T = 0.5$ and $M = 1$.
\end{document}
"""

#: the same kind of loop from its equations: the plant \dot\sigma = b u_a (the sliding variable is
#: the plant's output), the lag \mu \dot u_a + u_a = u, the relay u = -K sign(sigma); then the
#: printed P(s), which the HB equation closes through the relay's N(a) = 4K/(\pi a), is b/(s(\mu s + 1))
WITH_PLANT = r"""\documentclass{article}
\begin{document}
\section{Loop}
The error obeys $\dot\sigma = b\,u_a$ with $b > 0$, where the actuator is the lag
$\mu \dot u_a + u_a = u$ with $\mu > 0$, and the relay is $u = -K\,\mathrm{sign}(\sigma)$ with $K > 0$.
The linear part seen by the relay is
\begin{equation}
  P(s) = \frac{b}{s(\mu s %(sign)s 1)} . \label{eq:P}
\end{equation}
With $N(a) = 4K/(\pi a)$ the harmonic balance reads
\begin{equation}
  1 + N(a)\,P(i\omega) = 0 . \label{eq:HB}
\end{equation}
Take $b = 400$, $\mu = 0.002$ and $K = 1$.
\end{document}
"""


def _draft(tmp_path, text):
    tex = tmp_path / "paper.tex"
    tex.write_text(text)
    out = tex.with_suffix(".claims.toml")
    d = draft_file(tex)
    out.write_text(d.toml())
    return tex, out, tomllib.loads(out.read_text()), d


def _verdicts(tex, claims, tmp_path):
    run = tmp_path / "run.json"
    cli.main(["check", str(tex), "--claims", str(claims), "--out", str(run), "--quiet", "--workers", "1"])
    return {c["id"]: (c["verdict"], c["where"]) for c in json.loads(run.read_text())["claims"]}


@pytest.mark.parametrize("sign", ["-", "+"])
def test_a_printed_transfer_function_the_model_is_read_from_is_not_checked(tmp_path, sign):
    # with (T s - 1) planted or (T s + 1) right: the draft's loop is whatever eq:G prints, so no claim
    # may compare eq:G (or the HB equation whose sign the loop takes) with it; the amplitude is
    # still decided on that loop (2MkT/pi is the HB amplitude of k/(s(Ts + 1)^2) with the relay)
    tex, out, data, d = _draft(tmp_path, PRINTED_ONLY % dict(sign=sign))
    (model,) = d.models
    assert model.printed_at == 7 and model.hb_at == 15
    assert {(c.kind, c.at) for c in d.unchecked} >= {("transfer_function", "eq:G"), ("hb_equation", "eq:HB")}
    assert not any(c["kind"] in ("transfer_function", "hb_equation") for c in data.get("claims", []))
    text = out.read_text()
    assert "# line 7: NOT CHECKED: model relay was read from this display" in text
    assert "give the plant's and actuator's equations, or the loop as a [models] form" in text
    assert "#   kind = 'transfer_function'" in text  # the entry, commented out, to use once the loop has a source
    verdicts = _verdicts(tex, out, tmp_path)
    assert not any("eq:G" in where or "eq:HB" in where for _, where in verdicts.values()), verdicts
    if sign == "+":
        assert verdicts["amplitude-a_p"][0] == "VERIFIED"


def test_the_summary_names_the_equations_each_model_comes_from(tmp_path, capsys):
    tex = tmp_path / "paper.tex"
    tex.write_text(PRINTED_ONLY % dict(sign="-"))
    write_draft(tex, None)
    err = capsys.readouterr().err
    assert "not checked" in err.splitlines()[0]
    assert "model relay: from the printed loop at line 7 (its sign from the HB equation at line 15), describing " \
           "function at line 11; no plant equations were read, so these are its definition" in err
    assert "not checked, each the definition of the model read from it: tf (line 7)" in err
    tex.with_name("other.tex").write_text(WITH_PLANT % dict(sign="+"))
    write_draft(tex.with_name("other.tex"), None)  # every model from the loop's equations: one line, as before
    assert capsys.readouterr().err.count("\n") == 1
    assert cli.main(["init", str(tex), "--force", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert {c["id"] for c in report["not_checked"]} >= {"tf", "hb-equation"}
    assert report["model_sources"]["relay"][0].startswith("loop, line 7:")


def test_with_the_plant_equations_a_wrong_printed_transfer_function_is_refuted(tmp_path):
    tex, out, data, d = _draft(tmp_path, WITH_PLANT % dict(sign="-"))
    (model,) = d.models
    assert model.printed_at == 0 and any(s.startswith("plant, line 4") for s in model.sources)
    (tf,) = [c for c in data["claims"] if c["kind"] == "transfer_function"]
    assert tf["at"] == "eq:P" and tf["input"] == "feedback" and not d.unchecked
    assert "the HB equation at line 12 closes P through the switch" in out.read_text()
    verdicts = _verdicts(tex, out, tmp_path)
    # b/(s(mu s - 1)) is not the loop b/(s(mu s + 1)) the equations give, nor K times it
    assert verdicts[tf["id"]][0] == "REFUTED"


def test_with_the_plant_equations_a_right_printed_transfer_function_is_verified(tmp_path):
    tex, out, data, d = _draft(tmp_path, WITH_PLANT % dict(sign="+"))
    (tf,) = [c for c in data["claims"] if c["kind"] == "transfer_function"]
    assert tf["define"] == "P" and not d.unchecked
    verdicts = _verdicts(tex, out, tmp_path)
    assert verdicts[tf["id"]][0] == "VERIFIED"
    assert verdicts["hb-equation"][0] == "VERIFIED"  # a check here: the loop's sign comes from the equations


def test_the_summary_sample_of_the_init_page_is_what_dsm_init_prints(tmp_path, monkeypatch, capsys):
    root = Path(__file__).resolve().parents[1]
    text = (root / "docs" / "INIT.md").read_text()
    (block,) = re.findall(r"```\n(\$ dsm init printed_loop_paper\.tex\n.*?)```", text, re.S)
    command, *sample = block.strip("\n").split("\n")
    shutil.copy(root / "tests" / "data" / "init" / "printed_loop_paper.tex", tmp_path / "printed_loop_paper.tex")
    monkeypatch.chdir(tmp_path)
    assert cli.main(command.split()[2:]) == 0
    assert capsys.readouterr().err.rstrip("\n").split("\n") == sample


def test_with_two_closed_transfer_functions_neither_is_put_on_the_one_loop_read(tmp_path):
    # a second loop Q(s), closed by its own HB equation, may be the one the equations give: P is
    # then no claim on it (left to the reader), rather than refuted for being another loop
    second = WITH_PLANT.replace(r"Take $b", r"""A slower loop is
\begin{equation}
  Q(s) = \frac{b}{s(2\mu s + 1)} , \qquad 1 + N(a)\,Q(i\omega) = 0 . \label{eq:Q}
\end{equation}
Take $b""")
    _, out, data, _ = _draft(tmp_path, second % dict(sign="-"))
    assert not any(c["kind"] == "transfer_function" for c in data["claims"])
    assert "P(s) is a transfer function, but equals no loop read from the paper's equations" in out.read_text()


def test_a_draft_with_only_unchecked_claims_says_so_instead_of_checking(tmp_path, capsys):
    text = PRINTED_ONLY % dict(sign="+")
    cut = text.index("whose solution")
    tex = tmp_path / "paper.tex"
    tex.write_text(text[:cut] + text[text.index("Take $k"):])
    assert cli.main(["init", str(tex), "--check"]) == 2
    assert capsys.readouterr().err.rstrip("\n").split("\n")[-1].endswith(
        "no claim to check: the 3 drafted are on the equations the models were read from (see its 'Not checked' "
        "entries)")
