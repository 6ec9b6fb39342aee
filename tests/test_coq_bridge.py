"""Export items from decisions and from plain (statement, hypotheses, kind) records."""

import pytest
import sympy as sp

from dsm_symbolic.verdicts.registry import REFUTED, VERIFIED, Outcome
from dsm_symbolic.outputs.coq.items import CoqCounterexample, CoqItem, NoLemma
from dsm_symbolic.outputs.coq.numbers import CoqRounding
from dsm_symbolic.outputs.coq.runner import export
from dsm_symbolic.outputs.coq.bridge import item_from_outcome, item_from_record, pole_hypotheses
from dsm_symbolic.outputs.coq.printer import NotExportable
from dsm_symbolic.loops.symbols import K, f, g, h, l, tau


def test_an_exact_identity_becomes_an_equation_with_its_poles_excluded():
    o = Outcome(VERIFIED, "exact: cancel(paper - derived) = 0", f - g * h / l, (f * l - g * h) / l)
    item = item_from_outcome("id:x", o)
    assert isinstance(item, CoqItem) and item.kind == "identity"
    assert sp.Ne(l, 0) in item.hypotheses
    assert isinstance(item.statement, sp.Equality)


def test_a_positive_denominator_gives_no_pole_hypothesis():
    assert pole_hypotheses([K / tau]) == []
    assert pole_hypotheses([1 / (tau * (f - 1))]) == [sp.Ne(f - 1, 0)]


def test_matrices_are_exported_entrywise():
    o = Outcome(VERIFIED, "exact: entrywise cancel(paper - derived) = 0",
                sp.Matrix([[f, g]]), sp.Matrix([[f, g]]))
    item = item_from_outcome("m", o)
    assert isinstance(item.statement, sp.And) and len(item.statement.args) == 2


def test_a_rounding_decision_becomes_a_rounding_item_with_its_verdict():
    cert = {"printed": "0.0064", "accepted_interval": ["1", "2"]}
    item = item_from_outcome("cell", Outcome(VERIFIED, "arb", sp.Rational(4, 625), 1 / (50 * sp.pi),
                                             certificate=cert))
    assert isinstance(item, CoqRounding) and item.rounds is True
    item = item_from_outcome("cell", Outcome(REFUTED, "arb", sp.Rational(4, 625), 1 / (50 * sp.pi),
                                             certificate=cert))
    assert item.rounds is False


def test_a_statement_sympy_already_evaluated_is_not_exported_and_says_why():
    o = Outcome(VERIFIED, "prover: exact+interval", None, sp.true)
    with pytest.raises(NotExportable, match="no statement"):
        item_from_outcome("t", o)


def test_a_symbol_compared_with_itself_is_an_identity_not_an_equivalence():
    u = sp.Symbol("u", real=True)
    item = item_from_outcome("u", Outcome(VERIFIED, "exact: cancel(paper - derived) = 0", u, u))
    assert isinstance(item.statement, sp.Equality)


def test_records_of_each_kind_give_their_items_and_an_unknown_kind_is_refused():
    assert isinstance(item_from_record({"id": "a", "kind": "statement", "statement": f < 0,
                                        "hypotheses": [sp.true]}), CoqItem)
    cex = item_from_record({"id": "b", "kind": "counterexample", "statement": f < 0,
                            "values": {f: "1/2"}})
    assert isinstance(cex, CoqCounterexample) and cex.values[f] == sp.Rational(1, 2)
    with pytest.raises(NotExportable, match="'lemma'"):
        item_from_record({"id": "c", "kind": "lemma"})


def test_a_claim_without_a_lemma_is_recorded_in_the_manifest_with_its_reason(tmp_path):
    import json

    export([NoLemma("n", "decided by simulation")], tmp_path)
    entry = json.loads((tmp_path / "manifest.json").read_text())["items"]["n"]
    assert entry["exportable"] is False and entry["reason"] == "decided by simulation"
    assert entry["file"] is None
