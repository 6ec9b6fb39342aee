"""Every claim of the first paper gets a Coq lemma, or says why it has none (no coqc here)."""

import pytest

from dsm_symbolic.commands.proofs import kernel_entry
from dsm_symbolic.outputs.coq.items import CoqCounterexample, NoLemma


@pytest.fixture(scope="module")
def exported(paper_context, paper_results):
    """``coq_items()`` and the decisions it records.  It decides every claim of the paper
    (``claims.run`` on the registry, with a new context); here it gets the session's decisions
    instead (the same run on the same registry, in the session's context, shared with the other
    modules that need them), so the paper is not decided twice in one process."""
    import proofs.context
    from proofs import coq_items as M

    from dsm_symbolic.verdicts import registry as C

    def decided(registry, ctx, ids=None, progress=None):
        assert ctx is paper_context
        wanted = None if ids is None else set(ids)
        assert {c.id for c in registry} == set(paper_results)
        return [r for cid, r in paper_results.items() if wanted is None or cid in wanted]

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(proofs.context, "PaperContext", lambda: paper_context)
        mp.setattr(C, "run", decided)
        items = M.coq_items()
    return items, dict(M.DECIDED)


def test_every_verified_claim_not_decided_by_the_orbit_has_a_lemma(exported):
    items, decided = exported
    have = {i.id.split("#")[0] for i in items if not isinstance(i, NoLemma)}
    missing = [c for c, (v, m) in decided.items()
               if v == "VERIFIED" and not m.startswith("exact symmetric orbit") and c not in have]
    assert missing == []


def test_both_theorems_are_composed_from_their_steps(exported):
    items, _ = exported
    thms = {i.id: i for i in items if type(i).__name__ == "CoqTheorem"}
    assert sorted(thms) == ["lemma:mag_sigma", "theorem:magnitude_x"]
    labels = [s[0] for s in thms["lemma:mag_sigma"].steps]
    assert labels == ["dsm_freq", "dsm_re", "dsm_amp", "ssm_freq", "ssm_re", "ssm_amp", "inequality"]


def test_every_refuted_or_erratum_claim_has_its_counterexample_or_correction(exported):
    items, decided = exported
    by_id = {}
    for i in items:
        by_id.setdefault(i.id.split("#")[0], []).append(i)
    for cid, (v, m) in decided.items():
        if v == "VERIFIED" or m.startswith("exact symmetric orbit"):
            continue
        parts = by_id.get(cid, [])
        assert parts and not any(isinstance(p, NoLemma) for p in parts), cid
        if v == "ERRATUM":
            assert {p.id for p in parts} == {cid + "#corrected", cid + "#printed"}, cid
        else:
            assert any(isinstance(p, CoqCounterexample) for p in parts), cid


def test_the_simulation_cells_name_why_they_have_no_lemma(exported):
    items, _ = exported
    sims = [i for i in items if i.id.endswith("-sim")]
    assert len(sims) == 8 and all(isinstance(i, NoLemma) and "orbit" in i.reason for i in sims)


def test_a_claim_in_parts_is_accepted_only_when_every_part_is():
    data = {"c#corrected": {"accepted": True, "exportable": True, "file": "a.v", "lemma": "a"},
            "c#printed": {"accepted": False, "exportable": True, "file": "b.v", "lemma": "b"},
            "n": {"accepted": False, "exportable": False, "reason": "decided by simulation"}}
    assert kernel_entry("c", data)["accepted"] is False
    assert set(kernel_entry("c", data)["parts"]) == {"c#corrected", "c#printed"}
    data["c#printed"]["accepted"] = True
    assert kernel_entry("c", data)["accepted"] is True
    assert kernel_entry("n", data) == {"kernel": None, "reason": "decided by simulation"}
    assert kernel_entry("n", {})["reason"] == "dsm coq has not been run on this paper"
