"""The report's section for refuted numeric claims, rendered from `dsm explain` JSON."""

import pytest

from dsm_symbolic.outputs import report as R
from _samples import sample_results
from dsm_symbolic.outputs.source import entries_from_results


@pytest.fixture(scope="module")
def entries():
    return entries_from_results(sample_results(extra=True))


def _doc(cid, hypotheses):
    return {cid: {"claim_id": cid, "printed": "0.0068", "stated": {"value": 0.006583, "reproduces": False},
                  "verdict": "none in the space" if not hypotheses else "1 hypotheses reproduce it",
                  "hypotheses": hypotheses}}


def test_a_refuted_claim_shows_its_ranked_hypotheses_and_the_cells_they_also_explain(entries):
    refuted = next(e for e in entries if e.verdict == "REFUTED")
    hyp = {"changes": ["integrator: euler, dt = 0.0001"], "value": 0.0068146, "reproduces": [refuted.id, "other:cell"]}
    page = R.render_html(entries, explain=_doc(refuted.id, [hyp]))
    sec = page[page.index("id='explain'"):]
    assert f"id='explain-{refuted.id}'" in sec
    assert "integrator: euler, dt = 0.0001" in sec and "other:cell" in sec and "0.0068146" in sec


def test_a_refuted_claim_without_hypotheses_says_none_in_the_space(entries):
    refuted = next(e for e in entries if e.verdict == "REFUTED")
    page = R.render_html(entries, explain=_doc(refuted.id, []))
    assert "none in the space" in page[page.index("id='explain'"):]


def test_claims_that_are_not_refuted_get_no_explain_section(entries):
    verified = next(e for e in entries if e.verdict == "VERIFIED")
    page = R.render_html(entries, explain=_doc(verified.id, []))
    assert "id='explain'" not in page
    assert "id='explain'" not in R.render_html(entries)
