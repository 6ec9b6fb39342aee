"""``dsm coq PAPER``: any paper with a claims file exported to Coq, checked by coqc, and its
kernel result shown by ``dsm check`` only for the statement coqc checked.

The export runs without coqc; the tests marked ``coqc`` need it (skipped without it, as only
they need it)."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from dsm_symbolic.outputs.coq.runner import find_coqc

ROOT = Path(__file__).resolve().parent.parent
PAPER = ROOT / "examples" / "papers" / "smc_third_order"
PRINTED_TF = r"G(s) = \frac{K}{s(\tau s + 1)^3}"
FALSE_TF = r"G(s) = \frac{2 K}{s(\tau s + 1)^3}"

coqc = pytest.mark.skipif(find_coqc() is None, reason="coqc is not on PATH")


def _dsm(cwd, *args):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, "-m", "dsm_symbolic.cli", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=600)


def _copy(tmp_path, edit=None):
    d = tmp_path / "smc_third_order"
    shutil.copytree(PAPER, d)
    if edit is not None:
        tex = d / "paper.tex"
        text = tex.read_text()
        assert edit[0] in text
        tex.write_text(text.replace(edit[0], edit[1]))
    return d / "paper.tex"


def _check_json(cwd, paper):
    r = _dsm(cwd, "check", str(paper), "--json", "--no-timings", "--label", "tf")
    assert r.returncode in (0, 1), r.stderr  # 1: a verdict other than the expected one
    return {c["id"]: c for c in json.loads(r.stdout)["claims"]}


def test_coq_without_a_paper_is_a_one_line_usage_error(tmp_path):
    r = _dsm(tmp_path, "coq")
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
    assert "PAPER.tex" in r.stderr


def test_a_paper_without_claims_file_is_a_one_line_error(tmp_path):
    (tmp_path / "lone.tex").write_text("x\n")
    r = _dsm(tmp_path, "coq", "lone.tex", "--export-only")
    assert r.returncode == 2 and "no claims file" in r.stderr


def test_the_export_of_an_example_paper_works_without_coqc(tmp_path):
    paper = _copy(tmp_path)
    r = _dsm(tmp_path, "coq", str(paper), "--export-only", "--out", "out")
    assert r.returncode == 0, r.stderr
    manifest = json.loads((tmp_path / "out" / "manifest.json").read_text())["items"]
    assert manifest["tf"]["file"] and "field" in (tmp_path / "out" / manifest["tf"]["file"]).read_text()
    # a REFUTED identity exports its counterexample, not the printed statement
    assert manifest["amplitude"]["lemma"].endswith("_refuted")
    orbit = manifest["table:tau=0.01:omega-orbit"]
    assert orbit["file"] is None and "floating-point" in orbit["reason"]
    record = json.loads((tmp_path / "out" / "export.json").read_text())
    assert record["paper"] == str(paper.resolve()) and set(record["digests"]) >= {"tf", "amplitude"}


def test_a_false_edit_exports_the_counterexample_not_the_old_statement(tmp_path):
    paper = _copy(tmp_path, (PRINTED_TF, FALSE_TF))
    r = _dsm(tmp_path, "coq", str(paper), "--export-only", "--out", "out", "--only", "tf")
    assert r.returncode == 0, r.stderr
    entry = json.loads((tmp_path / "out" / "manifest.json").read_text())["items"]["tf"]
    assert entry["lemma"] == "tf_refuted"
    text = (tmp_path / "out" / entry["file"]).read_text()
    assert "~ (forall" in text and "2 * K" in text


@coqc
def test_an_example_paper_is_kernel_checked_and_shown_by_check(tmp_path):
    paper = _copy(tmp_path)
    r = _dsm(tmp_path, "coq", str(paper), "--only", "tf", "--only", "amplitude", "--jobs", "1")
    assert r.returncode == 0, r.stdout + r.stderr
    results = json.loads((tmp_path / "build" / "coq" / "smc_third_order" / "results.json").read_text())
    assert results["items"]["tf"]["accepted"] and results["items"]["amplitude"]["accepted"]
    assert results["paper"] == str(paper.resolve())
    claims = _check_json(tmp_path, paper)
    assert claims["tf"]["kernel"]["accepted"] is True and not claims["tf"]["kernel"].get("stale")


@coqc
def test_a_false_edit_gets_no_accepted_lemma_of_the_old_statement(tmp_path):
    paper = _copy(tmp_path, (PRINTED_TF, FALSE_TF))
    r = _dsm(tmp_path, "coq", str(paper), "--only", "tf", "--jobs", "1", "--out", "out")
    assert r.returncode == 0, r.stdout + r.stderr
    tf = json.loads((tmp_path / "out" / "results.json").read_text())["items"]["tf"]
    # what coqc accepted is the refutation of the edited statement, not the identity
    assert tf["accepted"] and tf["lemma"] == "tf_refuted"


@coqc
def test_editing_the_paper_after_dsm_coq_shows_stale(tmp_path):
    paper = _copy(tmp_path)
    r = _dsm(tmp_path, "coq", str(paper), "--only", "tf", "--jobs", "1")
    assert r.returncode == 0, r.stdout + r.stderr
    paper.write_text(paper.read_text().replace(PRINTED_TF, FALSE_TF))
    tf = _check_json(tmp_path, paper)["tf"]
    assert tf["verdict"] == "REFUTED"
    assert tf["kernel"]["stale"] is True and tf["kernel"]["accepted"] is False


def test_the_report_shows_the_kernel_column():
    from dsm_symbolic.outputs import report as R
    from dsm_symbolic.outputs.source import entries_from_json

    def claim(cid, kernel):
        return {"id": cid, "verdict": "VERIFIED", "expected": "VERIFIED", "method": "exact",
                "kernel": kernel}

    doc = {"claims": [claim("a", {"kernel": "coq", "accepted": True}),
                      claim("b", {"kernel": "coq", "accepted": False}),
                      claim("c", {"kernel": "coq", "accepted": False, "stale": True}),
                      claim("d", {"kernel": None, "reason": "dsm coq has not been run on this paper"})]}
    entries = entries_from_json(doc)
    assert [e.coq for e in entries] == ["accepted", "rejected", "stale", "none"]
    md = R.render_markdown(entries, source="sample")
    assert "| `c` |  |  | **VERIFIED** | VERIFIED | stale | exact |" in md
    html = R.render_html(entries, source="sample")
    assert "<th>coq</th>" in html and "<td>stale</td>" in html


def _decided(verdict, method, **kw):
    import sympy as sp

    from dsm_symbolic.verdicts.registry import Claim, Outcome, Result, Verdict

    v = Verdict(verdict)
    claim = Claim(id="c", section="1", where="eq. (1)", statement="x", expected=v, reason="a test",
                  decide=lambda ctx: None)
    return Result(claim, Outcome(v, method, **kw), v, 0.0, None), sp


def test_each_verdict_gets_its_own_kind_of_lemma():
    import sympy as sp

    from dsm_symbolic.outputs.coq.items import CoqCounterexample, CoqItem, NoLemma
    from dsm_symbolic.outputs.coq.paper import result_items

    x = sp.Symbol("x", positive=True)
    ok, _ = _decided("VERIFIED", "exact: cancel(paper - derived) = 0", paper=2 / (2 * x), derived=1 / x)
    assert isinstance(result_items(ok)[0], CoqItem)
    bad, _ = _decided("REFUTED", "exact: cancel(paper - derived) != 0", paper=2 / x, derived=1 / x,
                      counterexample={"x": "3"})
    (cex,) = result_items(bad)
    assert isinstance(cex, CoqCounterexample) and cex.values == {x: 3}
    err, _ = _decided("ERRATUM", "exact", paper=2 / x, derived=1 / x, corrected=1 / x,
                      counterexample={"x": "1/2"})
    assert [i.id for i in result_items(err)] == ["c#corrected", "c#printed"]
    orbit, _ = _decided("VERIFIED", "exact symmetric orbit (matrix exponentials) +-1e-9 rel.",
                        paper=sp.Rational(1, 3), derived=sp.Float(0.333))
    (none,) = result_items(orbit)
    assert isinstance(none, NoLemma) and "floating-point" in none.reason


def test_coverage_counts_accepted_lemmas_and_leaves_orbits_out():
    from dsm_symbolic.outputs.coq.paper import coverage

    decided = {"a": ("VERIFIED", "exact: x"), "b": ("VERIFIED", "prover: exact"),
               "c": ("VERIFIED", "shooting orbit +- its error"), "d": ("ERRATUM", "exact"),
               "e": ("UNDECIDED", "error")}
    results = {"a": {"accepted": True, "exportable": True},
               "b": {"accepted": False, "exportable": True, "reason": ""},
               "d#corrected": {"accepted": True, "exportable": True},
               "d#printed": {"accepted": False, "exportable": False, "reason": "no point"}}
    c = coverage(decided, results)
    assert c["verified"] == ["a", "b"] and c["verified_accepted"] == ["a"]
    assert c["refuted"] == ["d"] and c["refuted_accepted"] == []
    assert set(c["without"]) == {"b", "d"}


def test_without_coqc_the_check_is_a_one_line_error_and_the_export_still_works(tmp_path):
    paper = _copy(tmp_path)
    env = {**os.environ, "PYTHONPATH": str(ROOT), "DSM_COQC": str(tmp_path / "no-coqc")}
    run = [sys.executable, "-m", "dsm_symbolic.cli", "coq", str(paper), "--only", "tf"]
    r = subprocess.run(run, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "coqc" in r.stderr
    r = subprocess.run(run + ["--export-only"], cwd=tmp_path, env=env, capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "build" / "coq" / "smc_third_order" / "tf.v").is_file()


@coqc
def test_the_hysteresis_paper_has_an_accepted_lemma_for_at_least_90_percent_of_its_claims(tmp_path):
    # its HB table cells are exact values with cube roots (Rpower of a positive constant)
    d = tmp_path / "hysteresis_first_order"
    shutil.copytree(PAPER.parent / "hysteresis_first_order", d)
    r = _dsm(tmp_path, "coq", str(d / "paper.tex"), "--jobs", "1", "--out", str(tmp_path / "out"))
    assert r.returncode == 0, r.stdout + r.stderr
    cov = json.loads((tmp_path / "out" / "results.json").read_text())["coverage"]
    assert cov["verified"] and len(cov["verified_accepted"]) >= 0.9 * len(cov["verified"]), cov
    assert "table:tau=0.01:omega-hb" in cov["verified_accepted"]


def test_a_chain_through_definitions_and_a_limit_by_continuity_are_exported(tmp_path):
    # the chain's decision carries each step with the definitions expanded, the limit its
    # function: both get a lemma of what was decided, not of the printed names
    paper = _copy(tmp_path)
    r = _dsm(tmp_path, "coq", str(paper), "--export-only", "--out", "out",
             "--only", "imag-part", "--only", "amplitude-limit")
    assert r.returncode == 0, r.stderr
    manifest = json.loads((tmp_path / "out" / "manifest.json").read_text())["items"]
    assert manifest["amplitude-limit"]["kind"] == "limit"
    limit = (tmp_path / "out" / manifest["amplitude-limit"]["file"]).read_text()
    assert "is_lim (fun tau : R =>" in limit
    chain = (tmp_path / "out" / manifest["imag-part"]["file"]).read_text()
    lemma = next(ln for ln in chain.splitlines() if ln.startswith("Lemma imag_part"))
    assert "tilde" not in lemma and "omega" in lemma and "tau" in lemma


def test_a_chain_outcome_without_decided_steps_and_a_limit_without_its_function_get_no_lemma():
    from dsm_symbolic.outputs.coq.extend import extended_item
    from dsm_symbolic.verdicts.registry import VERIFIED, Outcome
    import sympy as sp

    x, y = sp.symbols("x y", positive=True)
    eq = sp.Eq(x * (x + y), x ** 2 + x * y, evaluate=False)
    chain = Outcome(VERIFIED, "every step: exact: cancel(paper - derived) = 0", eq, eq, ())
    assert extended_item("c", chain).statement == eq
    bare = Outcome(VERIFIED, "every step: exact: cancel(paper - derived) = 0", eq, None, ())
    assert extended_item("c", bare) is None  # an identity step may rest on definitions
    lim = Outcome(VERIFIED, "limit by continuity; exact: cancel(paper - derived) = 0", sp.Integer(0),
                  sp.Integer(0), ())
    assert extended_item("l", lim) is None
    lim.certificate = {"limit": {"of": x * y / (y + 1), "var": x, "to": sp.Integer(0)}}
    item = extended_item("l", lim)
    assert item.function == x * y / (y + 1) and item.value == 0


@coqc
def test_the_sign_hints_prove_a_square_in_a_root_and_a_scaled_hypothesis_and_nothing_false(tmp_path):
    import sympy as sp

    from dsm_symbolic.outputs.coq.items import CoqItem
    from dsm_symbolic.outputs.coq.runner import check, export

    x, y, z, p = sp.symbols("x y z p", real=True)
    pos = [sp.StrictGreaterThan(v, 0) for v in (x, y, z, p)]
    hyp = sp.StrictLessThan(p * (x + y) ** 3 / z, 5 * x / (y * z), evaluate=False)

    def le(a, b):
        return sp.LessThan(a, b, evaluate=False)

    items = [
        CoqItem("square", le(0, x + 1 - 2 * sp.sqrt(x)), pos[:1]),           # (sqrt x - 1)^2
        CoqItem("square-false", le(0, x + 1 - 3 * sp.sqrt(x)), pos[:1]),     # x = 1: -1
        # the hypothesis times y z^2 / (7 x): no sum in the factor
        CoqItem("scaled", sp.StrictLessThan(p * y * z * (x + y) ** 3 / (7 * x), 5 * z / 7,
                                            evaluate=False), pos + [hyp]),
        CoqItem("scaled-false", sp.StrictLessThan(p * y * z * (x + y) ** 3 / (7 * x), 4 * z / 7,
                                                  evaluate=False), pos + [hyp]),
    ]
    export(items, tmp_path)
    r = check(tmp_path, timeout=120)
    assert r["square"]["accepted"] and r["scaled"]["accepted"], r
    assert not r["square-false"]["accepted"] and not r["scaled-false"]["accepted"]


def test_a_limit_digest_follows_the_function_it_was_taken_of():
    import sympy as sp

    from dsm_symbolic.outputs.coq.digest import claim_digest
    from dsm_symbolic.verdicts.registry import VERIFIED, Outcome

    x, y = sp.symbols("x y", positive=True)

    def result(f):
        o = Outcome(VERIFIED, "limit by continuity; exact", sp.Integer(0), sp.Integer(0), (),
                    certificate={"limit": {"of": f, "var": x, "to": sp.Integer(0)}})
        claim = type("C", (), {"id": "l"})()
        return type("R", (), {"outcome": o, "claim": claim, "verdict": VERIFIED, "source_file": None,
                              "paper_latex": r"\lim_{x \to 0} F = 0"})()

    assert claim_digest(result(x * y)) != claim_digest(result(2 * x * y))
    assert claim_digest(result(x * y)) == claim_digest(result(x * y))
