"""The HB equation as papers write it: ``1 + N(a,\\omega)W(j\\omega) = 0``,
``W(j\\omega) = -1/N(a)``, ``N(a)W(j\\omega) = -1``, with the paper's own function name
(``[paper] functions``) and imaginary unit ``j``; the sign is decided against the loop."""

import pytest

from _claimsfile import run_paper
from dsm_symbolic.errors import DsmError

PAPER = r"""
\documentclass{article}
\begin{document}
With $s = j\omega$ the harmonic balance reads
\begin{equation}
  1 + N(a,\omega)\,W(j\omega) = 0 , \label{eq:hb1}
\end{equation}
or
\begin{equation}
  W(j\omega) = -\frac{1}{N(a)} \label{eq:hb2}
\end{equation}
or
\begin{equation}
  N(a)\,W(j\omega) = -1 . \label{eq:hb3}
\end{equation}
\end{document}
"""

HEAD = r"""
[paper]
imaginary_unit = "j"
functions = ["W"]
[symbols]
mu = { assume = "positive", example = "1/100" }
M = { assume = "positive", example = "1" }
a = "positive"
omega = "positive"
[models.smc]
loop = { transfer_function = '\frac{1}{s(\mu s + 1)^2}' }
nonlinearity = { kind = "relay", amplitude = "M" }
"""

FLIPS = {"hb1": (r"1 + N(a,\omega)", r"1 - N(a,\omega)"),
         "hb2": (r"= -\frac{1}{N(a)}", r"= \frac{1}{N(a)}"),
         "hb3": (r"W(j\omega) = -1 .", r"W(j\omega) = 1 .")}


def _claims(ids, transfer="feedback"):
    return "".join(f'[[claims]]\nid = "{i}"\nkind = "hb_equation"\nat = "eq:{i}"\nmodel = "smc"\n'
                   f'transfer = "{transfer}"\n' for i in ids)


def test_every_printed_form_with_the_loops_sign_is_verified(tmp_path):
    out = run_paper(tmp_path, PAPER, HEAD, _claims(FLIPS))
    assert {k: str(r.verdict) for k, r in out.items()} == {k: "VERIFIED" for k in FLIPS}


@pytest.mark.parametrize("cid", sorted(FLIPS))
def test_the_opposite_sign_is_refuted(tmp_path, cid):
    old, new = FLIPS[cid]
    out = run_paper(tmp_path, PAPER.replace(old, new), HEAD, _claims([cid]))
    assert str(out[cid].verdict) == "REFUTED" and "negative amplitude" in out[cid].outcome.why


def test_the_switch_form_takes_the_other_sign(tmp_path):
    out = run_paper(tmp_path, PAPER, HEAD, _claims(FLIPS, transfer="switch"))
    assert {k: str(r.verdict) for k, r in out.items()} == {k: "REFUTED" for k in FLIPS}
    old, new = FLIPS["hb1"]
    out = run_paper(tmp_path, PAPER.replace(old, new), HEAD, _claims(["hb1"], transfer="switch"))
    assert str(out["hb1"].verdict) == "VERIFIED"


def test_an_undeclared_function_name_says_how_to_declare_it(tmp_path):
    head = HEAD.replace('functions = ["W"]\n', "")
    with pytest.raises(DsmError, match=r"\[paper\] functions"):
        run_paper(tmp_path, PAPER, head, _claims(["hb3"]))


def test_a_function_entry_that_is_no_name_is_refused(tmp_path):
    head = HEAD.replace('functions = ["W"]', "functions = ['W + 1']")
    with pytest.raises(DsmError, match=r"paper.functions\[0\]: .* is not a single name"):
        run_paper(tmp_path, PAPER, head, _claims(["hb3"]))
