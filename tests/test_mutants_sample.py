"""A sample of 30 mutants of the paper's printed claims on every CI run (``make mutants`` runs all).

The sample is deterministic (seed 0, or ``DSM_MUTANT_SEED`` to rotate it); every false mutant in
it must be refuted, every true (equivalent) one accepted, and none falsely VERIFIED.
"""

import os

import pytest

from dsm_symbolic import mutants as MU


@pytest.fixture(scope="module")
def targets():
    return MU.paper_targets()


def test_the_paper_yields_at_least_200_mutants_of_its_printed_claims(targets):
    assert len(targets) >= 20
    assert sum(len(MU.mutants_of(t)) for t in targets) >= 200
    kinds = {t.kind for t in targets}
    assert kinds == {"equal", "holds"}


def test_a_sample_of_30_mutants_is_refuted_or_accepted_as_its_truth_demands(targets):
    seed = int(os.environ.get("DSM_MUTANT_SEED", "0"))
    rep = MU.run(targets, sample=30, seed=seed)
    assert rep["checked"] == 30
    bad = [f"{r['id']}: {r['class']} ({r['verdict']}; {r['truth_method']})" for r in rep["survivors"]]
    assert rep["counts"]["false-verified"] == 0, bad
    assert rep["counts"]["survived"] == 0, bad
    assert rep["counts"]["rejected"] == 0, bad
    assert rep["counts"]["unknown"] == 0, bad
