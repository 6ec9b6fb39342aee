"""The SymPy -> Coq printer and the exportability test (no coqc needed)."""

import pytest
import sympy as sp

from dsm_symbolic.outputs.coq.items import CoqItem
from dsm_symbolic.outputs.coq.printer import (CoqPrinter, NotExportable, coq_ident, coq_names, exportable,
                                              lemma_ident)
from dsm_symbolic.outputs.coq.emit import ItemWriter
from proofs.symbols import K, ftilde, s, tau

ft = ftilde
D = 2 * ft ** 2 - 5 * ft + 2


@pytest.fixture
def P():
    return CoqPrinter(coq_names({ft, K, tau, s}))


def test_theorem1_prints_as_a_strict_inequality_of_rational_terms(P):
    text = P.boolean(4 * K * tau / (sp.pi * D) < 2 * K * tau / sp.pi)
    assert text == ("(4 * K * tau / (PI * ((2 * (ft ^ 2)) - (5 * ft) + 2))) < (2 * K * tau / PI)")


def test_greater_than_is_printed_as_less_than_with_the_sides_swapped(P):
    assert P.boolean(2 * ft ** 2 - 5 * ft > 0) == "0 < ((2 * (ft ^ 2)) - (5 * ft))"
    assert P.boolean(sp.Ge(ft, 1)) == "1 <= ft"


def test_rationals_and_negative_integers_are_parenthesised(P):
    assert P.expr(sp.Rational(1, 2)) == "(1/2)"
    assert P.expr(sp.Rational(-3, 7)) == "(-3/7)"
    assert P.expr(sp.Integer(-3)) == "(-3)"


def test_half_integer_powers_become_powers_of_sqrt(P):
    assert P.expr(sp.sqrt(1 - 2 * ft)) == "(sqrt (1 - (2 * ft)))"
    assert P.expr((1 - 2 * ft) ** sp.Rational(3, 2)) == "((sqrt (1 - (2 * ft))) ^ 3)"
    assert P.expr((1 - 2 * ft) ** sp.Rational(-1, 2)) == "(1 / (sqrt (1 - (2 * ft))))"


def test_negative_integer_powers_become_divisions(P):
    assert P.expr(K / tau ** 2) == "(K / (tau ^ 2))"
    assert P.expr(1 / (s * (tau * s + 1))) == "(1 / (s * ((s * tau) + 1)))"


def test_abs_sign_and_pi_map_to_rabs_dsm_sgn_and_PI(P):
    assert P.expr(sp.Abs(ft - 1, evaluate=False)) == "(Rabs (ft - 1))"
    assert P.expr(sp.sign(ft)) == "(dsm_sgn ft)"
    assert P.expr(2 * sp.pi) == "(2 * PI)"


def test_connectives_are_printed_with_coq_notation(P):
    a, b = ft < 0, sp.Eq(K, tau, evaluate=False)
    x, y = sp.And(a, b).args          # SymPy sorts the arguments of And/Or/Equivalent
    px, py = P.boolean(x), P.boolean(y)
    assert {px, py} == {"ft < 0", "K = tau"}
    assert P.boolean(sp.And(a, b)) == f"({px}) /\\ ({py})"
    assert P.boolean(sp.Or(a, b)) == f"({px}) \\/ ({py})"
    assert P.boolean(sp.Equivalent(a, b)) == f"({px}) <-> ({py})"
    assert P.boolean(sp.Implies(a, b)) == "(ft < 0) -> (K = tau)"
    assert P.boolean(sp.Not(sp.And(a, b))) == f"~ (({px}) /\\ ({py}))"
    assert P.boolean(sp.Ne(s, 0)) == "s <> 0"


def test_substitution_prints_values_in_place_without_evaluating(P):
    Q = P.with_subs({ft: sp.Integer(-1)})
    assert Q.expr(2 * ft - 5) == "((2 * ((-1))) - 5)"


def test_symbol_names_become_valid_distinct_coq_identifiers():
    assert coq_ident("ftilde") == "ft"
    assert coq_ident("omegatilde") == "omegat"
    assert coq_ident("fun") == "fun_"
    assert coq_ident("PI") == "PI_"
    assert coq_ident("1x") == "v_1x"
    assert coq_ident("H1") == "H1_"
    a, b = sp.Symbol("ftilde"), sp.Symbol("ft")
    names = coq_names({a, b})
    assert len(set(names.values())) == 2


def test_claim_ids_become_lemma_names():
    assert lemma_ident("thm1:inequality") == "thm1_inequality"
    assert lemma_ident("eq:DSM_SOL_transfer function") == "eq_DSM_SOL_transfer_function"
    assert lemma_ident("7:x") == "c_7_x"


@pytest.mark.parametrize("stmt, reason", [
    (sp.sin(ft) > 0, "transcendental content (sin)"),
    (sp.exp(ft) < 2, "transcendental content (exp)"),
    (sp.log(K) < ft, "transcendental content (log)"),
    (sp.re(s) > 0, "complex part (re)"),
    (ft ** sp.Rational(1, 3) > 0, "rational power 1/3"),
    (sp.Float("0.98") * ft < 3, "floating-point literal"),
    (ft ** K > 0, "symbolic exponent"),
])
def test_exportable_refuses_what_coq_reals_cannot_state_with_a_reason(stmt, reason):
    ok, why = exportable(stmt)
    assert ok is False
    assert reason in why


def test_exportable_calls_a_float_only_comparison_a_numeric_table_cell():
    stmt = sp.StrictLessThan(sp.Float("0.0406"), sp.Float("0.0637"), evaluate=False)
    ok, why = exportable(stmt)
    assert ok is False and "numeric table cell" in why


def test_exportable_refuses_a_bare_expression_and_a_statement_sympy_already_decided():
    assert exportable(ft + 1) == (False, "not a statement (a bare expression)")
    ok, why = exportable(sp.Eq(ft, ft))
    assert ok is False and "evaluated to True" in why


def test_exportable_accepts_rational_functions_with_sqrt_abs_and_pi():
    stmt = sp.Abs(2 * (ft - 1) / (sp.sqrt(1 - 2 * ft) * D), evaluate=False) < 1
    assert exportable(stmt) == (True, "")
    assert exportable(4 * K * tau / (sp.pi * D) < 2 * K * tau / sp.pi) == (True, "")


def test_printer_raises_not_exportable_for_a_transcendental_function(P):
    with pytest.raises(NotExportable, match="transcendental content \\(cos\\)"):
        P.expr(sp.cos(ft))


def test_an_inequality_over_a_complex_symbol_is_not_exportable():
    with pytest.raises(NotExportable, match="non-real symbol s"):
        ItemWriter(CoqItem(id="x", statement=s > 0), "x")


def test_symbol_assumptions_become_hypotheses_of_the_lemma():
    text, main, _ = ItemWriter(CoqItem(id="thm1:quadratic", statement=2 * ft ** 2 - 5 * ft > 0,
                                       hypotheses=[ft < 0, K > ft]), "thm1_quadratic").text()
    assert main == "thm1_quadratic"
    assert ("Lemma thm1_quadratic : forall K ft : R, 0 < K -> ft < 0 -> ft < K -> "
            "0 < ((2 * (ft ^ 2)) - (5 * ft)).") in text


def test_export_is_deterministic(tmp_path, paper_results):
    from dsm_symbolic.outputs.coq.paper import claim_items
    from dsm_symbolic.outputs.coq.runner import export
    items = [i for i in claim_items(list(paper_results.values()))[0]
             if i.id in ("thm2:inequality", "dsm:hurwitz-sufficient")]
    assert len(items) == 2
    a, b = tmp_path / "a", tmp_path / "b"
    export(items, a)
    export(items, b)
    files = sorted(p.name for p in a.iterdir())
    assert files == sorted(p.name for p in b.iterdir())
    assert "thm2_inequality.v" in files and "manifest.json" in files
    for name in files:
        assert (a / name).read_text() == (b / name).read_text()


def test_a_cube_root_of_a_positive_constant_is_rpower_and_of_a_symbol_or_negative_is_refused():
    # SymPy's principal root is Coq's Rpower only at a positive base (Rpower 0 y = 1)
    pos = (sp.pi + sp.sqrt(3)) ** sp.Rational(1, 3)
    assert exportable(pos < ft) == (True, "")
    assert "Rpower" in CoqPrinter({}).expr(pos) and "(1 / 3)" in CoqPrinter({}).expr(pos)
    neg = sp.Pow(1 - sp.pi, sp.Rational(1, 3), evaluate=False)
    ok, why = exportable(sp.Eq(neg, ft, evaluate=False))
    assert ok is False and "rational power 1/3" in why
    with pytest.raises(NotExportable):
        CoqPrinter({}).expr(neg)
