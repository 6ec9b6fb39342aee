"""dsm init: the draft compiles as a claims file, refutes a planted error, refutes nothing in a
true paper; bad input is one line and exit code 2."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from dsm_symbolic.reading.claimsfile.build import compile_file
from dsm_symbolic.reading.claimsfile import schema
from dsm_symbolic.cli import main
from dsm_symbolic.reading.draft import draft_file

ROOT = Path(__file__).resolve().parents[1]
DATA = Path(__file__).parent / "data" / "init"
EXAMPLES = sorted((ROOT / "examples" / "papers").glob("*/paper.tex"))


@pytest.mark.parametrize("tex", EXAMPLES, ids=lambda p: p.parent.name)
def test_the_draft_of_each_example_parses_and_compiles_as_a_claims_file(tex, tmp_path):
    out = tmp_path / "draft.toml"
    out.write_text(draft_file(tex).toml())
    spec = schema.load(out)
    assert spec.claims and spec.models
    reg, _ = compile_file(tex, out)
    assert len(list(reg)) >= len(spec.claims)


def _check(tex, tmp_path, capsys):
    draft = tmp_path / "draft.toml"
    json_out = tmp_path / "check.json"
    rc = main(["check", str(tex), "--init", "--claims", str(draft), "--out", str(json_out),
               "--no-timings", "--quiet"])
    capsys.readouterr()
    return rc, {c["id"]: c for c in json.loads(json_out.read_text())["claims"]}


def test_a_planted_error_is_refuted(tmp_path, capsys):
    rc, claims = _check(DATA / "planted_paper.tex", tmp_path, capsys)
    assert rc == 1
    refuted = {i for i, c in claims.items() if c["verdict"] == "REFUTED"}
    assert refuted == {"amplitude-sigmahat", "chain"}
    assert claims["tf"]["verdict"] == "VERIFIED" and claims["frequency-omega_p"]["verdict"] == "VERIFIED"


def test_a_true_paper_draft_refutes_nothing(tmp_path, capsys):
    rc, claims = _check(DATA / "true_paper.tex", tmp_path, capsys)
    assert rc == 0
    assert {c["verdict"] for c in claims.values()} == {"VERIFIED"}
    assert {c["kind"] for c in claims.values()} >= {"transfer_function", "describing_function", "hb_frequency",
                                                    "hb_amplitude", "chain", "value"}


def test_the_draft_marks_its_claims_and_lists_what_it_did_not_place(tmp_path):
    text = draft_file(ROOT / "examples" / "papers" / "hysteresis_first_order" / "paper.tex").toml()
    assert "where = 'draft, eq:G'" in text
    assert "# model relay_hysteresis_no_actuator:" in text  # the switch alone, for omega_0
    text = draft_file(DATA / "planted_paper.tex").toml()
    assert "# line 7: G(s) is a rational function of s; the loop of model relay" in text
    first = draft_file(ROOT / "proofs" / "paper" / "paper.tex")
    assert any("limit" in why for _, _, why in first.notes)
    mono = [c for c in first.claims if c.kind == "monotone"]  # "The amplitude increases with $\tau$ for the SSM."
    assert [(c.keys, c.at["latex"]) for c in mono] == [({"over": "tau", "direction": "increasing"},
                                                         r"\hat \sigma_{\mathrm{S}}")]


@pytest.mark.parametrize("name", ["missing.tex", "prose.tex", "binary.tex"])
def test_bad_input_is_one_line_and_exit_2(name, tmp_path, capsys):
    tex = DATA / name if name == "prose.tex" else tmp_path / name
    if name == "binary.tex":
        tex.write_bytes(b"\x00\x01\x02 binary")
    assert main(["init", str(tex), "--out", str(tmp_path / "d.toml")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("dsm init: error:") and "Traceback" not in err


@pytest.mark.parametrize("tex", sorted((Path(__file__).parent / "data" / "lint").glob("*.tex")), ids=lambda p: p.stem)
def test_hostile_and_unusual_papers_give_a_draft_that_compiles(tex, tmp_path):
    d = draft_file(tex)  # every part the draft cannot read is a note, never an exception
    out = tmp_path / "draft.toml"
    out.write_text(d.toml())
    if d.claims:
        schema.load(out)
        compile_file(tex, out)
    else:
        assert "# Claims-file draft" in out.read_text()


def test_an_existing_draft_is_not_overwritten_without_force(tmp_path, capsys):
    out = tmp_path / "d.toml"
    out.write_text("# edited by hand\n")
    assert main(["init", str(DATA / "true_paper.tex"), "--out", str(out)]) == 2
    assert out.read_text() == "# edited by hand\n"
    assert capsys.readouterr().err.count("\n") == 1
    assert main(["init", str(DATA / "true_paper.tex"), "--out", str(out), "--force", "--quiet"]) == 0
    assert "[[claims]]" in out.read_text()


def test_the_readme_paper_draft_refutes_its_one_misprinted_value(tmp_path, capsys):
    rc, claims = _check(DATA / "readme_paper.tex", tmp_path, capsys)  # README, "Check your own paper"
    assert rc == 1
    assert {i for i, c in claims.items() if c["verdict"] != "VERIFIED"} == {"value"}
    assert {c["kind"] for c in claims.values()} >= {"transfer_function", "hb_equation", "describing_function"}


def test_a_frequency_printed_before_the_harmonic_balance_is_not_drafted_as_one(tmp_path, capsys):
    text = (DATA / "true_paper.tex").read_text().replace(
        "\\section{Harmonic balance}",
        "The actuator's corner frequency is\n\\begin{equation}\n  \\omega_c = \\frac{1}{2\\tau} . \\label{eq:corner}\n"
        "\\end{equation}\n\\section{Harmonic balance}")
    tex = tmp_path / "paper.tex"
    tex.write_text(text)
    rc, claims = _check(tex, tmp_path, capsys)
    assert rc == 0 and "frequency-omega_c" not in claims
    assert "eq:corner" not in json.dumps([c["where"] for c in claims.values()])


ST = ROOT / "examples" / "papers" / "super_twisting" / "paper.tex"
SLOWER = "The super-twisting loop always oscillates more slowly than the relay loop."


@pytest.mark.parametrize("sentence, latex", [
    (SLOWER, r"\omega_{\mathrm{ST}} < \omega_{\mathrm{S}}"),
    ("The relay loop oscillates faster than the super-twisting loop.", r"\omega_{\mathrm{S}} > \omega_{\mathrm{ST}}"),
    ("The super-twisting loop need not oscillate more slowly than the relay loop.", None),
    ("The super-twisting loop may oscillate more slowly than the relay loop.", None),
])
def test_a_comparison_in_words_is_drafted_only_as_stated(sentence, latex, tmp_path):
    tex = tmp_path / "paper.tex"
    tex.write_text(ST.read_text().replace(SLOWER, sentence))
    found = [c.at["latex"] for c in draft_file(tex, prune=False).claims
             if c.kind == "statement" and c.at["sentence"].startswith(sentence.split(" than")[0][:20])]
    assert found == ([latex] if latex else [])


def test_json_lists_the_drafted_claims_and_what_was_not_placed(tmp_path, capsys):
    assert main(["init", str(DATA / "true_paper.tex"), "--out", str(tmp_path / "d.toml"), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["models"] == ["relay"] and data["not_placed"] == []
    assert [c["kind"] for c in data["claims"]][:3] == ["transfer_function", "describing_function", "hb_equation"]


def test_the_draft_of_an_example_with_its_errors_corrected_refutes_nothing(tmp_path, capsys):
    text = (ROOT / "examples" / "papers" / "smc_third_order" / "paper.tex").read_text()
    for old, new in [(r"= -\frac{9}{8\tau} , \label{eq:real}", r"= -\frac{8}{9\tau} , \label{eq:real}"),
                     (r"\hat\sigma = \frac{9 K \tau}{\pi} .", r"\hat\sigma = \frac{9 K \tau}{2\pi} ."),
                     ("0.1532", "0.1432")]:
        assert old in text
        text = text.replace(old, new)
    tex = tmp_path / "paper.tex"
    tex.write_text(text)
    rc, claims = _check(tex, tmp_path, capsys)
    assert rc == 0 and len(claims) == 22
    assert {c["verdict"] for c in claims.values()} == {"VERIFIED"}


def test_the_servo_loop_is_read_in_another_notation(tmp_path, capsys):
    """The loop comes from the equations the paper prints, not from its names: the servo paper
    with its transfer functions called H and L and the actuator's output v drafts the same two
    loops and refutes exactly its three deliberate errors."""
    text = (ROOT / "examples" / "papers" / "servo_relay" / "paper.tex").read_text()
    for old, new in [("P(s)", "H(s)"), ("W(", "L("), ("u_a", "v")]:
        assert old in text
        text = text.replace(old, new)
    tex = tmp_path / "paper.tex"
    tex.write_text(text)
    d = draft_file(tex)
    assert sorted(m.kind for m in d.models) == ["relay", "relay_hysteresis"]
    rc, claims = _check(tex, tmp_path, capsys)
    refuted = {c["kind"] for c in claims.values() if c["verdict"] == "REFUTED"}
    assert rc != 0 and len([c for c in claims.values() if c["verdict"] == "REFUTED"]) == 3
    assert refuted == {"chain", "extremum", "table"}
    assert {c["verdict"] for c in claims.values()} <= {"VERIFIED", "REFUTED"}


def test_check_init_keeps_an_existing_claims_file(tmp_path, capsys):
    tex = tmp_path / "paper.tex"
    tex.write_text((DATA / "true_paper.tex").read_text())
    edited = tmp_path / "claims.toml"
    edited.write_text("# edited by hand\n")
    rc = main(["check", str(tex), "--init", "--claims", str(edited), "--quiet"])
    err = capsys.readouterr().err
    assert rc == 2 and "exists" in err and "--force" in err
    assert edited.read_text() == "# edited by hand\n"
    rc = main(["check", str(tex), "--init", "--force", "--claims", str(edited), "--quiet", "--no-timings"])
    capsys.readouterr()
    assert rc == 0 and edited.read_text() != "# edited by hand\n"
