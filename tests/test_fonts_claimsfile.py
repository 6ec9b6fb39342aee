r"""A claims file names a letter in a math alphabet as the paper prints it: a ``[symbols]``
spelling (``latex = '\mathcal{W}'``), a function a claim ``define``-s, a ``[paper] functions``
entry; the letter is a name of its own beside the plain one, and a paper that spells its loop
``\mathcal{W}`` gets the verdicts it gets with ``W``."""

import re
from pathlib import Path

import pytest

from _claimsfile import run_paper
from dsm_symbolic.reading.claimsfile.build import compile_file
from dsm_symbolic.reading.claimsfile.schema import ClaimsFileError
from dsm_symbolic.reading.claimsfile.second import CONFIRMED
from dsm_symbolic.verdicts import registry as C

SERVO = Path(__file__).resolve().parent.parent / "examples" / "papers" / "servo_relay"
#: the servo paper's claims through its W (the chain's step 2 is a deliberate error)
THROUGH_W = ["tf", "W-chain", "imag-part", "hb-equation", "amplitude-modulus", "real-part",
             "hb-equation-hysteresis", "imaginary-balance", "hysteresis-amplitude"]
_APPLIED_W = re.compile(r"(?<![A-Za-z\\])W(?=\s*\()")


def _servo(tmp_path, edit=None, ids=THROUGH_W):
    """The servo paper and its claims with W spelled \\mathcal{W} in both (the paper edited by
    ``edit``), the claims ``ids`` decided."""
    paper = _APPLIED_W.sub(r"\\mathcal{W}", (SERVO / "paper.tex").read_text())
    claims = (SERVO / "claims.toml").read_text().replace('define = "W"', "define = '\\mathcal{W}'")
    claims = _APPLIED_W.sub(r"\\mathcal{W}", claims)
    assert r"\mathcal{W}(s)" in paper and "define = '\\mathcal{W}'" in claims
    if edit is not None:
        paper, was = edit(paper), paper
        assert paper != was
    tmp_path.mkdir(exist_ok=True)
    (tmp_path / "paper.tex").write_text(paper)
    (tmp_path / "claims.toml").write_text(claims)
    reg, ctx = compile_file(tmp_path / "paper.tex", tmp_path / "claims.toml")
    return {r.claim.id: r for r in C.run(reg, ctx, ids=ids)}


def test_a_loop_spelled_calligraphic_gets_the_verdicts_of_its_plain_spelling(tmp_path):
    got = _servo(tmp_path)
    assert [i for i in THROUGH_W if not got[i].ok] == [], {i: got[i].outcome.why for i in THROUGH_W}
    assert str(got["W-chain"].verdict) == "REFUTED"      # the paper's deliberate error, still found
    # the second reading spells the function \mathcal{W} too: the refutation is confirmed
    assert got["W-chain"].outcome.extra["second_reading"] == CONFIRMED


def test_a_false_edit_of_the_calligraphic_loop_is_refuted_and_a_rewrite_is_not(tmp_path):
    tf = r"\mathcal{W}(s) = \frac{k}{s(Ts + 1)(\mu s + 1)}"
    false = _servo(tmp_path / "f", lambda p: p.replace(tf, r"\mathcal{W}(s) = \frac{2k}{s(Ts + 1)(\mu s + 1)}"),
                   ids=["tf"])
    assert str(false["tf"].verdict) == "REFUTED"
    same = _servo(tmp_path / "r", lambda p: p.replace(tf, r"\mathcal W(s) = \frac{k}{(\mu s + 1)\,s\,(1 + Ts)}"),
                  ids=["tf"])
    assert str(same["tf"].verdict) == "VERIFIED", same["tf"].outcome.why


PAPER = r"""
\documentclass{article}
\begin{document}
\begin{equation}
  %s \label{eq:a}
\end{equation}
\end{document}
"""

HEAD = r"""
[paper]
functions = ['\mathcal{H}']

[symbols]
W = "positive"
Wc = { assume = "positive", latex = '\mathcal{W}' }
x = { assume = "real", latex = '\mathbf{x}' }
"""


def _identity(tmp_path, latex):
    claim = '[[claims]]\nid = "a"\nkind = "identity"\nat = "eq:a"\nexpected = "VERIFIED"\n'
    return run_paper(tmp_path, PAPER % latex, HEAD, claim)["a"]


@pytest.mark.parametrize("latex, verdict", [
    (r"\mathcal{W} + W = W + \mathcal{W}", "VERIFIED"),
    (r"\mathcal{W}\,W = \mathcal{W}^2", "REFUTED"),          # true only if the two were one name
    (r"\mathcal{W}\,W = W\mathcal{W}", "VERIFIED"),
    (r"\mathbf{x}(1 + \mathcal{W}) = \bm{x} + \mathcal{W}\boldsymbol{x}", "VERIFIED"),
    (r"\mathbf{x}(1 + \mathcal{W}) = \bm{x} + W\boldsymbol{x}", "REFUTED"),
])
def test_a_font_spelling_is_a_symbol_of_its_own(tmp_path, latex, verdict):
    got = _identity(tmp_path, latex)
    assert got.verdict.value == verdict, got.outcome.why


def test_a_refutation_in_font_names_is_confirmed_by_the_second_reading(tmp_path):
    got = _identity(tmp_path, r"\mathcal{W}\,W = \mathcal{W}^2")
    assert got.outcome.extra["second_reading"] == CONFIRMED


def test_a_listed_font_function_is_applied_never_multiplied(tmp_path):
    # \mathcal{H}(W) is the listed function applied to W, which has no formula (so no identity
    # through it); the plain H before a parenthesis is no function of the file: a product
    with pytest.raises(ClaimsFileError, match=r"Hcal\(\.\.\.\) is not defined here"):
        _identity(tmp_path, r"\mathcal{H}(W) + \mathcal{W} = \mathcal{W} + \mathcal{H}(W)")
    with pytest.raises(ClaimsFileError, match=r"symbol H is not declared"):
        _identity(tmp_path, r"H(W) + \mathcal{W} = \mathcal{W} + H(W)")


@pytest.mark.parametrize("head, where", [
    (HEAD.replace(r"latex = '\mathcal{W}'", r"latex = '\mathcal{WX}'"), r"symbols.Wc.latex\[0\]"),
    (HEAD.replace(r"functions = ['\mathcal{H}']", r"functions = ['\mathcal{H + 1}']"), r"paper.functions\[0\]"),
])
def test_a_font_spelling_that_is_no_letter_is_one_line_naming_it(tmp_path, head, where):
    with pytest.raises(ClaimsFileError, match=where + r": .*must be applied to one letter") as exc:
        run_paper(tmp_path, PAPER % "W = W", head,
                  '[[claims]]\nid = "a"\nkind = "identity"\nat = "eq:a"\n')
    assert "\n" not in str(exc.value)


def test_an_application_is_found_whole_in_a_font_letter_and_nowhere_inside_a_subscript():
    from dsm_symbolic.reading.claimsfile.readings import applications

    assert applications(r"\Re\{\mathcal{W}(\mathrm{i}\nu)\}") == [r"\mathcal{W}(\mathrm{i}\nu)"]
    assert applications(r"\hat{\mathcal{W}}(s)") == [r"\hat{\mathcal{W}}(s)"]
    assert applications(r"\Re\{\mathcal{W}(\mathrm{i}\nu)\}", defined=frozenset({r"\mathcalW"})) == []
    # (the letter of a braced subscript is no name before a parenthesis: G_{\mathrm{S}}(...) is G's)
    assert applications(r"\frac{1}{N(a)} = G_{\mathrm{S}}(\imag \omega)") == []


def test_an_undeclared_font_letter_is_named_as_the_paper_prints_it(tmp_path):
    claim = '[[claims]]\nid = "a"\nkind = "identity"\nat = "eq:a"\n'
    with pytest.raises(ClaimsFileError) as exc:
        run_paper(tmp_path, PAPER % r"\mathcal{G}(W) = \mathcal{G} W", HEAD, claim)
    msg = str(exc.value)
    assert r"symbol Gcal (\mathcal{G}) is not declared in [symbols]" in msg
    assert r"list '\mathcal{G}' in [paper] functions" in msg and "\n" not in msg
