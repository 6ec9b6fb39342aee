"""Claims, outcomes and results render as LaTeX in Jupyter (``_repr_latex_``)."""

import pytest

from _samples import sample_results


@pytest.fixture(scope="module")
def results():
    return {r.claim.id: r for r in sample_results()}


def test_a_result_renders_its_id_verdict_and_derived_expression(results):
    tex = results["eq:SMC_SOL_transfer_function"]._repr_latex_()
    assert tex.startswith("$") and tex.endswith("$")
    assert r"\mathtt{eq{:}SMC\_SOL\_transfer\_function}" in tex
    assert r"\mathbf{VERIFIED}" in tex and r"\frac{K}" in tex


def test_an_erratum_renders_its_corrected_form(results):
    tex = results["eq:SMC_transfer_function_real_wp"].outcome._repr_latex_()
    assert r"\mathbf{ERRATUM}" in tex and r"\text{corrected: }\frac{K \tau}{3}" in tex


def test_a_claim_renders_its_statement_with_the_characters_that_break_latex_removed(results):
    tex = results["eq:SMC_SOL_transfer_function"].claim._repr_latex_()
    assert r"\text{" in tex and "expected VERIFIED" in tex
    body = tex.split(r"\text{", 1)[1]
    assert "_" not in body and "^" not in body


def test_a_not_checkable_claim_renders_without_an_expression(results):
    tex = results["sample:prose"]._repr_latex_()
    assert r"\mathbf{NOT\text{-}CHECKABLE}" in tex
