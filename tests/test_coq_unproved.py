"""A lemma whose statement coqc accepts but whose proof the tactics do not close is NOT PROVED
(no kernel confirmation, no evidence against the claim, exit code 0); a statement coqc refuses
is REJECTED (a defect of the export, exit code 1)."""

from __future__ import annotations

import pytest

from dsm_symbolic.outputs.coq import runner

PRELUDE = "Require Import Reals Lra.\nOpen Scope R_scope.\n\n"

#: a true statement lra cannot close (it needs the square's sign)
TRUE_BUT_HARD = PRELUDE + "Lemma hard : forall x : R, 0 <= x * x + 1.\nProof.\n  intros x.\n  lra.\nQed.\n"
#: a statement that does not typecheck
ILL_TYPED = PRELUDE + "Lemma bad : forall x : R, x + true = x.\nProof.\n  intros x.\n  lra.\nQed.\n"
#: a false statement: the tactic fails as well; NOT PROVED says only that nothing was proved
FALSE = PRELUDE + "Lemma wrong : forall x : R, x < x.\nProof.\n  intros x.\n  lra.\nQed.\n"


@pytest.mark.parametrize("text, line, inside", [
    (TRUE_BUT_HARD, 7, True), (TRUE_BUT_HARD, 4, False), (ILL_TYPED, 4, False),
    (TRUE_BUT_HARD, 8, True), (TRUE_BUT_HARD, None, False),
])
def test_an_error_inside_a_proof_script_is_told_from_one_in_a_statement(text, line, inside):
    assert runner._in_proof(text.splitlines(), line) is inside


@pytest.mark.skipif(runner.find_coqc() is None, reason="coqc is not installed")
@pytest.mark.parametrize("text, lemma, unproved", [
    (TRUE_BUT_HARD, "hard", True), (FALSE, "wrong", True), (ILL_TYPED, "bad", False)])
def test_coqc_failures_are_classified(tmp_path, text, lemma, unproved):
    (tmp_path / f"{lemma}.v").write_text(text)
    res = runner._check_one(runner.find_coqc(), tmp_path, {"file": f"{lemma}.v", "lemma": lemma}, 60)
    assert res["accepted"] is False and res["log"].startswith("line ")
    assert res["unproved"] is unproved


def test_the_command_prints_not_proved_and_counts_it_apart():
    from dsm_symbolic.commands.coq import _line

    r = {"exportable": True, "accepted": False, "unproved": True, "file": "/x/a.v", "seconds": 1.0,
         "log": "line 9: Error: No applicable tactic."}
    assert _line("a", r).startswith("NOT PROVED  a  a.v")
    r["unproved"] = False
    assert _line("a", r).startswith("REJECTED  a  a.v")
