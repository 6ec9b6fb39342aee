"""Theorems composed from step lemmas: accepted only when the steps give the conclusion."""

import pytest
import sympy as sp

from dsm_symbolic.outputs.coq.items import CoqItem
from dsm_symbolic.outputs.coq.runner import check, export
from dsm_symbolic.outputs.coq.theorems import CoqTheorem, theorem_text
from dsm_symbolic.outputs.coq.printer import NotExportable

x = sp.Symbol("x", positive=True)
y = sp.Symbol("y", positive=True)
a = sp.Symbol("a", real=True)


def _lt(p, q):
    return sp.StrictLessThan(p, q, evaluate=False)


def _steps():
    # x = 2 a  <->  x/2 = a, and a < 1 from a^2 < 1 ... kept simple: two equalities and a bound
    s1 = CoqItem(id="s1", statement=sp.Equivalent(sp.Eq(x / 2, a), sp.Eq(x, 2 * a)), kind="inequality")
    s2 = CoqItem(id="s2", statement=_lt(2 * a, 3), hypotheses=[_lt(a, 1)])
    return [("double", s1, sp.Eq(x, 2 * a)), ("bound", s2, None)]


def _theorem(conclusion):
    return CoqTheorem(id="toy:theorem", statement=conclusion,
                      hypotheses=[sp.Eq(x / 2, a, evaluate=False), _lt(a, 1)], steps=_steps(),
                      uses=("toy:s1", "toy:s2"))


@pytest.fixture(scope="module")
def toy(tmp_path_factory):
    out = tmp_path_factory.mktemp("coq_thm")
    export([_theorem(_lt(x, 3)), CoqTheorem(id="toy:false", statement=_lt(x, 1),
                                            hypotheses=_theorem(_lt(x, 3)).hypotheses,
                                            steps=_steps())], out)
    return out, check(out, timeout=300)


def test_a_theorem_that_follows_from_its_steps_is_accepted_with_its_assumptions_printed(toy):
    out, res = toy
    r = res["toy:theorem"]
    assert r["accepted"], r["log"]
    assert r["uses"] == ["toy:s1", "toy:s2"]
    assert "Axioms:" in r["print_assumptions"] or "Closed under" in r["print_assumptions"]
    text = (out / "toy_theorem.v").read_text()
    assert "Lemma toy_theorem__double :" in text and "Lemma toy_theorem__bound :" in text
    assert "assert (S1 : x = (2 * a))" in text


def test_a_theorem_its_steps_do_not_give_is_rejected(toy):
    _, res = toy
    assert res["toy:false"]["accepted"] is False


def test_a_step_whose_named_conclusion_is_not_a_side_of_its_equivalence_is_refused():
    bad = CoqTheorem(id="b", statement=_lt(x, 3), hypotheses=[_lt(a, 1)],
                     steps=[("s", _steps()[0][1], sp.Eq(x, 3 * a))])
    with pytest.raises(NotExportable, match="not a side"):
        theorem_text(bad, "b")
