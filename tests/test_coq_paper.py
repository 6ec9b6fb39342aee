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

from dsm_symbolic.coq import find_coqc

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
