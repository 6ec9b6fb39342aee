"""A kernel result counts only for the statement coqc checked: a claim decided otherwise since
``make coq`` (another printed form, derived side, verdict or file) shows ``stale``."""

import copy
import json

import pytest
import sympy as sp

from dsm_symbolic.verdicts.registry import ERRATUM, REFUTED, VERIFIED, Claim, Outcome, Result
from dsm_symbolic.commands.proofs import attach_kernel, render_table
from dsm_symbolic.outputs.coq.digest import claim_digest, digests


def _record(tmp_path, results, recorded):
    """A results.json as ``dsm coq`` writes it: every claim accepted, with ``recorded`` digests."""
    items = {r.claim.id: {"kernel": "coq", "accepted": True, "exportable": True,
                          "file": f"{r.claim.id}.v", "lemma": "l"} for r in results}
    path = tmp_path / "results.json"
    doc = {"kernel": "coq", "items": items}
    if recorded is not None:
        doc["digests"] = recorded
    path.write_text(json.dumps(doc))
    return path


def _result(derived, verdict=VERIFIED, source="paper.tex", latex=r"x = \frac{1}{s}"):
    x = sp.Symbol("x")
    claim = Claim(id="c", section="1", where="eq. (1)", statement="x", expected=verdict,
                  reason="a test claim", decide=lambda ctx: None)
    out = Outcome(verdict, "exact", paper=1 / x, derived=derived)
    return Result(claim, out, verdict, 0.0, latex, source_file=source)


def test_the_recorded_digest_keeps_the_kernel_result(tmp_path):
    r = _result(1 / sp.Symbol("x"))
    path = _record(tmp_path, [r], digests([r]))
    attach_kernel([r], path)
    assert r.kernel["accepted"] is True and not r.kernel.get("stale")


@pytest.mark.parametrize("change", ["derived", "verdict", "printed", "file"])
def test_a_claim_decided_otherwise_is_stale(tmp_path, change):
    x = sp.Symbol("x")
    before = _result(1 / x)
    path = _record(tmp_path, [before], digests([before]))
    after = {"derived": lambda: _result(2 / x),
             "verdict": lambda: _result(1 / x, verdict=REFUTED),
             "printed": lambda: _result(1 / x, latex=r"x = \frac{2}{s}"),
             "file": lambda: _result(1 / x, source="copy.tex")}[change]()
    attach_kernel([after], path)
    assert after.kernel["stale"] is True and after.kernel["accepted"] is False
    assert "dsm coq again" in after.kernel["reason"]
    assert "stale" in render_table([after], source="paper.tex")


def test_a_record_without_digests_is_stale(tmp_path):
    r = _result(1 / sp.Symbol("x"))
    attach_kernel([r], _record(tmp_path, [r], None))
    assert r.kernel["stale"] is True


def test_dummies_are_numbered_by_appearance_not_by_process():
    # a Dummy's index counts the dummies made before it in the process
    one = _result(1 / sp.Dummy("w", positive=True))
    sp.Dummy("spent")
    two = _result(1 / sp.Dummy("w", positive=True))
    assert sp.srepr(one.outcome.derived) != sp.srepr(two.outcome.derived)
    assert claim_digest(one) == claim_digest(two)
    other = _result(1 / sp.Dummy("v", positive=True))
    assert claim_digest(one) != claim_digest(other)


def test_the_first_paper_unchanged_keeps_every_kernel_result(tmp_path, paper_results):
    results = [copy.copy(r) for r in paper_results.values()]
    attach_kernel(results, _record(tmp_path, results, digests(paper_results.values())))
    assert not [r.claim.id for r in results if r.kernel.get("stale")]
    # the same claims decided once more (a new process would give new Dummy indices)
    eq10 = next(r for r in results if r.verdict in (REFUTED, ERRATUM))
    edited = copy.copy(eq10)
    edited.verdict = VERIFIED
    attach_kernel([edited], _record(tmp_path, results, digests(paper_results.values())))
    assert edited.kernel["stale"] is True
