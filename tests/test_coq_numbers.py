"""Printed decimals as Coq lemmas proved by the Interval library (coqc runs: no skips)."""

import pytest
import sympy as sp

from dsm_symbolic.outputs.coq.numbers import CoqRounding
from dsm_symbolic.outputs.coq.runner import check, export
from dsm_symbolic.outputs.coq.numbers import CoqNumeric, accepted_interval, interval_axiom
from dsm_symbolic.outputs.coq.printer import NotExportable


def _verify(items, out):
    export(items, out)
    return check(out, timeout=300)


def test_the_accepted_interval_of_a_printed_decimal_is_exact():
    assert accepted_interval("0.0064") == (sp.Rational(635, 100000), sp.Rational(645, 100000))
    assert accepted_interval("12") == (sp.Rational(23, 2), sp.Rational(25, 2))


def test_a_printed_value_that_is_not_a_decimal_is_refused_with_its_text():
    with pytest.raises(NotExportable, match="'0.0x'"):
        accepted_interval("0.0x")


def test_only_the_primitive_float_axioms_and_excluded_middle_belong_to_interval_proofs():
    assert interval_axiom("FloatAxioms.add_spec") and interval_axiom("Classical_Prop.classic")
    assert not interval_axiom("Classical_Prop.NNPP")
    assert not interval_axiom("dsm_unproved")


def test_interval_proves_a_correct_rounding_and_rejects_a_wrong_one(tmp_path):
    v = 1 / (50 * sp.pi)                      # 0.006366...
    items = [CoqRounding(id="good", value=v, printed="0.0064"),
             CoqRounding(id="bad", value=v, printed="0.0063"),
             CoqRounding(id="not", value=v, printed="0.0063", rounds=False),
             CoqRounding(id="not:wrong", value=v, printed="0.0064", rounds=False),
             CoqNumeric(id="num", statement=sp.StrictLessThan(7 * sp.sqrt(5) / (1620 * sp.pi),
                                                               sp.Rational(1, 300), evaluate=False))]
    res = _verify(items, tmp_path)
    assert res["good"]["accepted"] is True, res["good"]["log"]
    assert res["not"]["accepted"] is True, res["not"]["log"]
    assert res["num"]["accepted"] is True, res["num"]["log"]
    assert res["bad"]["accepted"] is False
    assert res["not:wrong"]["accepted"] is False
    assert all(interval_axiom(a) or a.startswith("ClassicalDedekindReals") or "Extensionality" in a
               for a in res["good"]["axioms"])
    text = (tmp_path / "good.v").read_text()
    assert "From Interval Require Import Tactic." in text
    assert "Lemma good : (127/20000) <= (1 / (50 * PI)) <= (129/20000)." in text
    assert "Proof. split; interval. Qed." in text
