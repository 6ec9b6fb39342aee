"""Readings a claims file may leave open, refuted only when every reading is refuted: a name
the paper gives a value elsewhere, an amplitude printed at a frequency the claim does not name,
and a quantity derived by a claim that is itself undecided.  The paper (tests/data/readings/)
is a relay loop through a damped second-order actuator with an ideal relay and a relay with
hysteresis; its claims file is its draft by ``dsm init``, unedited, whose guesses (a frequency
left free, the hysteresis amplitude given to the ideal relay's model) once gave three false
REFUTED."""

import json
import shutil
from pathlib import Path

import pytest

from dsm_symbolic.cli import main

DATA = Path(__file__).resolve().parent / "data" / "readings"


def _check(tmp_path, capsys, edit=None, claims_extra=""):
    text = (DATA / "paper.tex").read_text()
    if edit is not None:
        old, new = edit
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    (tmp_path / "paper.tex").write_text(text)
    shutil.copy(DATA / "draft.toml", tmp_path / "claims.toml")
    if claims_extra:
        with open(tmp_path / "claims.toml", "a") as f:
            f.write(claims_extra)
    main(["check", str(tmp_path / "paper.tex"), "--json", "--workers", "1", "--no-timings"])
    return {c["id"]: c for c in json.loads(capsys.readouterr().out)["claims"]}


@pytest.fixture(scope="module")
def shipped(tmp_path_factory):
    import contextlib
    import io

    tmp = tmp_path_factory.mktemp("readings")
    shutil.copy(DATA / "paper.tex", tmp / "paper.tex")
    shutil.copy(DATA / "draft.toml", tmp / "claims.toml")
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        main(["check", str(tmp / "paper.tex"), "--json", "--workers", "1", "--no-timings"])
    return {c["id"]: c for c in json.loads(out.getvalue())["claims"]}


def test_the_draft_refutes_only_the_planted_chain_step(shipped):
    refuted = {i for i, c in shipped.items() if c["verdict"] == "REFUTED"}
    assert refuted == {"chain"}  # step 3 of the L(j nu) chain has 2 zeta^2 for 4 zeta^2
    assert "step 3" in shipped["chain"]["why"]


def test_a_name_the_paper_gives_a_value_elsewhere_is_a_reading(shipped):
    c = shipped["identity-3"]  # Re L(j nu*) = -kT/(2 zeta), with nu* = 1/T printed earlier
    assert c["verdict"] == "UNDECIDED"
    assert "nustar = 1/T" in c["why"] and "line 54" in c["why"]


def test_false_under_the_papers_value_too_is_refuted(tmp_path, capsys):
    got = _check(tmp_path, capsys, (r"= -\frac{kT}{2\zeta} , \label{eq:Restar}",
                                    r"= -\frac{kT}{4\zeta} , \label{eq:Restar}"))
    assert got["identity-3"]["verdict"] == "REFUTED"


def test_the_value_declared_in_the_file_decides_it(tmp_path, capsys):
    got = _check(tmp_path, capsys, claims_extra="\n[[definitions]]\nlatex = '\\nu^\\star := \\frac{1}{T}'\n")
    assert got["identity-3"]["verdict"] == "VERIFIED"


def test_an_amplitude_at_a_frequency_the_claim_does_not_name_is_a_reading(shipped):
    c = shipped["amplitude-A_varepsilon"]  # 4U/pi |L(j nu_eps)|, given to the ideal relay's model
    assert c["verdict"] == "UNDECIDED" and "nu_varepsilon is no parameter of model relay" in c["why"]


def test_an_amplitude_refuted_at_the_loops_frequency_too_stays_refuted(tmp_path, capsys):
    got = _check(tmp_path, capsys, (r"A_\varepsilon = \frac{4U}{\pi}\left|", r"A_\varepsilon = \frac{8U}{\pi}\left|"))
    c = got["amplitude-A_varepsilon"]
    assert c["verdict"] == "REFUTED" and "HB frequency too" in c["why"]


def test_a_value_of_a_quantity_an_undecided_claim_derives_is_not_refuted(shipped):
    c = shipped["value-2"]  # A_eps at the example, from the amplitude claim above
    assert c["verdict"] == "UNDECIDED" and "amplitude-A_varepsilon" in c["note"]


def test_the_papers_value_rewritten_equivalently_is_the_same_reading(tmp_path, capsys):
    got = _check(tmp_path, capsys, (r"\nu^\star = \frac{1}{T} ,", r"\nu^\star = T^{-1} ,"))
    c = got["identity-3"]
    assert c["verdict"] == "UNDECIDED" and "holds with nustar = 1/T" in c["why"]


def test_a_statement_false_under_the_declarations_alone_says_so():
    import sympy as sp

    from dsm_symbolic.decision.exact.decide import holds

    T = sp.Symbol("T", positive=True)
    out = holds(-1 / T**2 > 0, ())  # SymPy already knows it is False: no point to choose
    assert str(out.verdict) == "REFUTED" and "false at every point of the domain" in out.why
    assert str(holds(1 / T**2 > 0, ()).verdict) == "VERIFIED"
