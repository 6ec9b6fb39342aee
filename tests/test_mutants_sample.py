"""A sample of 30 mutants of the paper's printed claims on every CI run (``make mutants`` runs all).

The sample is deterministic (seed 0, or ``DSM_MUTANT_SEED`` to rotate it); no mutant in it may be
falsely VERIFIED, every true (equivalent) one must be accepted, and every false one refuted.
"""

import os

import pytest

from dsm_symbolic.verdicts.mutants import run as MU
from dsm_symbolic.verdicts.mutants import ops as OPS
from dsm_symbolic.verdicts.mutants import targets as TGT

#: survivors the checker is known to leave, matched on its method text, with the reason.
#: (Empty: the one gap, differences holding sign(sigma), is closed in decide._equal_with_opaque_sign.)
KNOWN_GAPS = {}


@pytest.fixture(scope="module")
def targets(paper_compiled, paper_results):
    return TGT.paper_targets(*paper_compiled, results=list(paper_results.values()))


def test_the_paper_yields_at_least_200_mutants_of_its_printed_claims(targets):
    assert len(targets) >= 20
    assert sum(len(OPS.mutants_of(t)) for t in targets) >= 200
    assert {t.kind for t in targets} == {"equal", "holds"}


def test_a_sample_of_30_mutants_is_refuted_or_accepted_as_its_truth_demands(targets):
    seed = int(os.environ.get("DSM_MUTANT_SEED", "0"))
    rep = MU.run(targets, sample=30, seed=seed)
    assert rep["checked"] == 30
    assert rep["counts"]["false-verified"] == 0, rep["survivors"]
    unexpected = [f"{r['id']}: {r['class']} ({r['verdict']}; {r['truth_method']}; {r['checker_method']})"
                  for r in rep["survivors"]
                  if not (r["class"] == "survived" and any(k in r["checker_method"] for k in KNOWN_GAPS))]
    assert not unexpected, unexpected
