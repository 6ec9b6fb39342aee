"""The mutation operators, the independent oracle and the kill classification, on small cases."""

import sympy as sp

from dsm_symbolic.verdicts.mutants import run as MU
from dsm_symbolic.verdicts.mutants import ops as OPS
from dsm_symbolic.verdicts.mutants import oracle as ORC
from dsm_symbolic.verdicts.mutants import targets as TGT
from proofs import symbols as S

K, tau, s, w, ft = S.K, S.tau, S.s, S.omega, S.ftilde
G_S = -K / (s * (tau * s + 1) ** 2)


def ops_of(expr):
    return {op for op, _, _ in OPS.expression_mutants(expr)}


def test_every_operator_applies_to_the_ssm_transfer_function():
    assert {"sign", "coefficient", "exponent", "drop", "swap"} <= ops_of(G_S)


def test_no_mutant_equals_the_original_and_none_repeats():
    muts = [m for _, _, m in OPS.expression_mutants(G_S)]
    assert G_S not in muts
    assert len(muts) == len(set(muts))


def test_an_absolute_value_is_dropped():
    e = sp.Abs(S.g - 2 * K) / sp.pi
    muts = {m for op, _, m in OPS.expression_mutants(e) if op == "abs"}
    assert muts == {sp.Abs(S.g - 2 * K).args[0] / sp.pi}  # SymPy writes the argument as 2K - g


def test_relation_mutants_swap_the_direction_and_the_strictness():
    rel = 2 * ft**2 - 5 * ft + 2 > 2 * (1 - ft)
    muts = {m for op, _, m in OPS.relation_mutants(rel) if op == "relation"}
    assert sp.Lt(rel.lhs, rel.rhs, evaluate=False) in muts
    assert sp.Ge(rel.lhs, rel.rhs, evaluate=False) in muts


def test_matrix_targets_mutate_entries_and_swap_rows():
    t = TGT.Target("m", None, "equal", sp.Matrix([[0, 1], [-1 / tau**2, -2 / tau]]),
                  sp.Matrix([[0, 1], [-1 / tau**2, -2 / tau]]), ())
    ops = {m.operator for m in OPS.mutants_of(t)}
    assert "swap" in ops and "coefficient" in ops


def test_oracle_finds_a_changed_coefficient_false_at_an_exact_point():
    truth, why = ORC.oracle_equal(-2 * K / (s * (tau * s + 1) ** 2), G_S, (K > 0, tau > 0))
    assert truth is False and "differs at" in why


def test_oracle_accepts_an_even_power_with_a_negated_base():
    e = -K / (s * (-tau * s - 1) ** 2)
    truth, _ = ORC.oracle_equal(e, G_S, (K > 0, tau > 0))
    assert truth is True


def test_oracle_tells_radical_expressions_apart_rigorously():
    truth, _ = ORC.oracle_equal(sp.sqrt(1 - 3 * ft), sp.sqrt(1 - 2 * ft), (ft < 0,))
    assert truth is False
    truth, _ = ORC.oracle_equal(sp.sqrt(4 - 8 * ft) / 2, sp.sqrt(1 - 2 * ft), (ft < 0,))
    assert truth is True


def test_oracle_for_inequalities_uses_a_counterexample_or_sympys_solver():
    truth, why = ORC.oracle_holds(sp.sqrt(1 - 2 * ft) > 2, (ft < 0,))
    assert truth is False and why.startswith("counterexample")
    truth, why = ORC.oracle_holds(2 * ft**2 - 5 * ft + 2 >= 2 * (1 - ft), (ft < 0,))
    assert truth is True and "solve_univariate_inequality" in why


def test_a_sign_flipped_transfer_function_is_killed_by_the_checker():
    t = TGT.Target("eq:SMC_SOL_transfer_function", None, "equal", G_S, G_S, (K > 0, tau > 0))
    m = OPS.Mutant(t, -G_S, "sign", "negate the whole side")
    MU.decide_truth(m)
    MU.check(m)
    assert m.truth is False and m.verdict == "REFUTED" and MU.classify(m) == "killed"


def test_an_equivalent_mutant_is_accepted_by_the_checker():
    t = TGT.Target("eq:SMC_SOL_transfer_function", None, "equal", G_S, G_S, (K > 0, tau > 0))
    m = OPS.Mutant(t, -K / (s * (-tau * s - 1) ** 2), "sign", "base negated")
    MU.decide_truth(m)
    MU.check(m)
    assert m.truth is True and MU.classify(m) == "accepted"


def test_classification_separates_false_verified_from_survivors():
    t = TGT.Target("x", None, "equal", K, K, ())
    m = OPS.Mutant(t, 2 * K, "coefficient", "")
    m.truth, m.verdict = False, "VERIFIED"
    assert MU.classify(m) == "false-verified"
    m.verdict = "UNDECIDED"
    assert MU.classify(m) == "survived"
    m.truth = None
    assert MU.classify(m) == "unknown"


def test_the_report_is_ok_only_without_survivors_and_false_verified():
    t = TGT.Target("x", None, "equal", K, K, ())
    good = OPS.Mutant(t, 2 * K, "coefficient", "", truth=False, verdict="REFUTED")
    bad = OPS.Mutant(t, 3 * K, "coefficient", "", truth=False, verdict="VERIFIED")
    assert MU.report([good], total=1, seconds=0, targets=[t])["ok"] is True
    rep = MU.report([good, bad], total=2, seconds=0, targets=[t])
    assert rep["ok"] is False and rep["counts"]["false-verified"] == 1 and rep["kill_rate"] == 0.5


def test_dsm_mutants_takes_a_paper_and_asks_for_one_without_it(tmp_path, capsys):
    import json
    from pathlib import Path

    from dsm_symbolic import cli

    assert cli.main(["mutants"]) == 2
    assert capsys.readouterr().err == "dsm mutants: error: give the paper: dsm mutants PAPER.tex [--claims FILE.toml]\n"
    paper = Path(__file__).resolve().parents[1] / "examples" / "papers" / "smc_third_order" / "paper.tex"
    out = tmp_path / "mutants.json"
    assert cli.main(["mutants", str(paper), "--sample", "5", "--out", str(out), "--quiet"]) == 0
    rep = json.loads(out.read_text())
    # the targets are that paper's printed claims (ids of its claims file), not the first paper's
    from dsm_symbolic.reading.claimsfile.paper import for_paper

    assert rep["checked"] == 5 and rep["counts"]["false-verified"] == 0
    ids = {t["claim"] for t in rep["targets"]}
    assert ids and ids <= {c["id"] for c in for_paper(paper).spec.claims}, ids
