"""The exports on real claims of the paper: a fast subset of ``proofs/`` decided in process.

The subset covers every shape the export prints (rational functions, matrices, radicals,
relations, connectives, undefined functions, errata with corrected forms, refutations); the
whole registry is exercised by ``dsm latex --check`` after ``make proofs``.
"""

import sys

import pytest

from dsm_symbolic.verdicts import registry as C
from dsm_symbolic.outputs import latex as L
from dsm_symbolic.outputs import report as R
from dsm_symbolic.outputs.source import entries_from_json, entries_from_results

IDS = ("eq:SMC_control_law", "eq:SMC_SOL_partially_closed_loop", "eq:SMC_SOL_transfer_function",
       "eq:HB_intersection", "ssm:imag", "eq:DSM_control_law", "dsm:hurwitz-polynomial",
       "thm1:g-bound", "eq:DSM_periodic_frequency", "eq:DSM_SOL_transfer_function_lim", "example:g")


@pytest.fixture(scope="module")
def entries():
    from proofs import _context, load

    from dsm_symbolic.errors import DsmError

    try:
        ctx = _context()
    except (DsmError, ImportError) as exc:
        msg = f"SKIPPED LOUDLY: the paper's displays are not readable here: {exc}"
        sys.stderr.write(msg + "\n")
        pytest.skip(msg)
    registry = load()
    results = C.run(registry, ctx, ids=[i for i in IDS if i in registry])
    return entries_from_results(results), results


def test_the_real_claims_decide_and_export(entries):
    es, _ = entries
    assert {e.id for e in es} == set(IDS)
    exports = L.exported_expressions(es)
    assert len(exports) >= len(IDS)
    roles = {x.role for x in exports}
    assert {"derived", "corrected"} <= roles


def test_every_exported_expression_of_the_real_claims_reads_back_equal(entries):
    from dsm_symbolic.reading.latex.convert import parse_math

    es, _ = entries
    trips = L.roundtrip(L.exported_expressions(es), parse_math)
    bad = [(t.item.label, t.item.latex, t.reason) for t in trips if not t.ok]
    assert not bad


def test_the_json_of_the_real_claims_gives_the_same_exported_latex(entries):
    es, results = entries
    via_json = entries_from_json(C.to_json(results))
    a = {x.label: x.latex for x in L.exported_expressions(es) if x.role == "derived"}
    b = {x.label: x.latex for x in L.exported_expressions(via_json) if x.role == "derived"}
    assert a == b


def test_the_report_of_the_real_claims_shows_the_paper_side_as_mathml(entries):
    pytest.importorskip("latex2mathml", reason="latex2mathml (a dependency of the report) is not installed")
    es, _ = entries
    page = R.render_html(es)
    for e in es:
        if e.paper_latex:
            start = page.index(f"id='{e.anchor}'")
            side = page[page.index("<h4>Paper</h4>", start):page.index("<h4>Derived</h4>", start)]
            assert "<math" in side, e.id
