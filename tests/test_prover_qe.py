"""QEPCAD B, Z3 nlsat and cvc5: statements in three and four variables, constants, thin sets, regions.

This file runs QEPCAD B (CI installs it); tests/test_prover_without_qepcad.py runs the same kinds of
statement with QEPCAD hidden from PATH."""

import json
from pathlib import Path

import pytest
import sympy as sp

from dsm_symbolic.cli import main
from dsm_symbolic.errors import ProverError
from dsm_symbolic.reading.latex.convert import parse_math
from dsm_symbolic.decision.prover.core import prove
from dsm_symbolic.decision.prover.core import qe_methods

FIRST_PAPER = Path(__file__).resolve().parents[1] / "proofs" / "paper" / "paper.tex"

QE = ("qepcad", "z3", "cvc5")
x, y, z, w = sp.symbols("x y z w", real=True)
a, b, c = sp.symbols("a b c", positive=True)

STW_FREQ = r"\frac{1}{\mu}\sqrt{\frac{\pi c^2 k_1^2}{\pi c^2 k_1^2 + 16 k_2}} < \frac{1}{\mu}"
STW_AMP = r"6.3137 \mu^2 L < \frac{2 M \mu}{\pi}"
GAMMA = r"\frac{2\Gamma(5/4)}{\sqrt{\pi}\Gamma(7/4)}"  # about 1.1128


def _latex(statement, *assume):
    return parse_math(statement, source="statement"), [parse_math(h, source="--assume") for h in assume]


def _truth(relation, vals):
    """A relation at a rational point: exact where SymPy decides it, else at 60 digits."""
    got = relation.subs(vals)
    if not isinstance(got, sp.logic.boolalg.BooleanAtom):
        got = type(got)(got.lhs.n(60), got.rhs.n(60))
    return bool(got)


def _falsified(statement, assumptions, point):
    """An independent spot check at a reported counterexample: the assumptions hold there and
    the statement does not (SymPy substitution, apart from the prover's re-check)."""
    names = statement.free_symbols.union(*[h.free_symbols for h in assumptions])
    vals = {s: sp.Rational(point[s.name]) for s in names if s.name in point}
    return all(_truth(h, vals) for h in assumptions) and not _truth(statement, vals)


def test_the_super_twisting_frequency_is_below_one_over_mu_for_all_positive_gains():
    st, hyps = _latex(STW_FREQ, r"\mu > 0", "c > 0", "k_1 > 0", "k_2 > 0")
    res = prove(st, hyps)
    assert res.verdict == "VERIFIED"
    assert res.method == "+".join(qe_methods()) == "qepcad+z3+cvc5"
    assert res.methods["z3"]["certificate"]["answer"] == "unsat"
    assert res.methods["qepcad"]["certificate"]["formula"] == "TRUE"
    kinds = [s["kind"] for s in res.methods["z3"]["certificate"]["reductions"]]
    assert "name-constant" in kinds and "square-radical" in kinds


def test_the_tuned_super_twisting_amplitude_is_not_below_the_first_order_one():
    st, hyps = _latex(STW_AMP, r"\mu < 0.2 M/L", r"\mu > 0", "M > 0", "L > 0")
    res = prove(st, hyps)
    assert res.verdict == "REFUTED"
    assert res.method == "+".join(qe_methods()) == "qepcad+z3+cvc5"
    assert _falsified(st, hyps, res.counterexample)
    assert set(res.counterexample) == {"L", "M", "mu"}


def test_the_frequency_bound_without_a_sign_on_k2_is_not_verified():
    # k2 < 0 makes the radicand's denominator vanish or the radicand exceed 1
    st, hyps = _latex(STW_FREQ, r"\mu > 0", "c > 0", "k_1 > 0")
    res = prove(st, hyps)
    assert res.verdict != "VERIFIED"


def test_a_tight_three_variable_inequality_is_verified():
    res = prove(x**2 + y**2 + z**2 >= x * y + y * z + z * x)
    assert res.verdict == "VERIFIED"
    res = prove(a**3 + b**3 + c**3 >= 3 * a * b * c)
    assert res.verdict == "VERIFIED"


def test_a_statement_false_only_at_one_point_is_refuted_there():
    res = prove((x - y) ** 2 + (y - z) ** 2 + sp.Abs(z - sp.Rational(1, 3)) > 0)
    assert res.verdict == "REFUTED"
    assert res.counterexample == {"x": "1/3", "y": "1/3", "z": "1/3"}


def test_a_statement_false_only_on_a_plane_through_pi_is_never_verified():
    # x + y + z = pi has no rational point: no counterexample re-checks, so not REFUTED either
    res = prove(sp.Ne(x + y + z, sp.pi), (x > 0, y > 0, z > 0))
    assert res.verdict == "UNDECIDED"
    assert "re-check" in res.reason


def test_four_variables_with_pi_and_gamma_true_and_false():
    g = parse_math(GAMMA, source="gamma")
    assert isinstance(g, sp.Expr) and g.has(sp.gamma)
    # on the simplex x + y + z + w < 2 the sup of x y + z w is 1 (x = y = 1); g = 1.1128
    box = (x > 0, y > 0, z > 0, w > 0, x + y + z + w < 2)
    true_st = x * y + z * w < sp.pi * g / 3  # 1.165
    res = prove(true_st, box)
    assert res.verdict == "VERIFIED" and res.method == "qepcad+z3+cvc5"
    false_st = x * y + z * w < g * sp.pi / 4  # 0.874
    res = prove(false_st, box)
    assert res.verdict == "REFUTED"
    assert _falsified(false_st, list(box), res.counterexample)


def test_a_verdict_that_depends_on_the_enclosure_is_decided_after_tightening():
    # 3 * 1.0471975 = 3.1415925 < pi = 3.14159265..., inside the first enclosure's width
    bound = sp.Rational("1.0471975")
    res = prove(x + y + z < sp.pi, (x > 0, y > 0, z > 0, x < bound, y < bound, z < bound))
    assert res.verdict == "VERIFIED"
    (enc,) = res.methods["z3"]["certificate"]["system"]["enclosures"].values()
    lo, hi = (sp.Rational(v) for v in enc)
    assert hi - lo < sp.Rational(1, 10**12)
    assert lo < -sp.pi < hi  # the constant named is the coefficient -pi of x + y + z - pi < 0


def test_a_verdict_finer_than_every_enclosure_is_undecided():
    third = sp.Rational(str(sp.pi.n(60))[:52]) / 3  # pi/3 to 50 digits, below pi/3
    res = prove(x + y + z < sp.pi, (x > 0, y > 0, z > 0, x < third, y < third, z < third))
    assert res.verdict == "UNDECIDED"
    assert "depends on where the constants lie" in res.reason


def test_methods_that_disagree_give_undecided(monkeypatch):
    from dsm_symbolic.decision.prover import core
    from dsm_symbolic.verdicts.registry import VERIFIED
    from dsm_symbolic.decision.prover.result import MethodResult

    monkeypatch.setitem(core.METHODS, "z3", lambda p, **kw: MethodResult("z3", VERIFIED, {}))
    res = prove(x**2 + y**2 + z**2 > 0, methods=QE)
    assert res.verdict == "UNDECIDED"
    assert "disagree" in res.reason


def test_a_qepcad_time_out_gives_undecided(monkeypatch):
    from dsm_symbolic.decision.prover import qepcad

    monkeypatch.setattr(qepcad, "run_qepcad", lambda text, timeout=None, cells=0: ("timeout", None, ""))
    res = prove(x**2 + y**2 + z**2 >= x * y + y * z + z * x, methods=QE)
    assert res.verdict == "UNDECIDED"
    assert "timeout" in res.methods["qepcad"]["reason"]


def test_the_certificate_holds_the_qepcad_formula_the_z3_answer_and_the_reductions(capsys):
    code = main(["prove", r"\frac{x}{x y - z} + \sqrt{z^2 + 1} > 0", "--assume", "x y > z",
                 "--assume", "x > 0", "--method", "qepcad", "--method", "z3", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["verdict"] == "VERIFIED"
    q, z3c = out["certificate"]["qepcad"], out["certificate"]["z3"]
    assert q["formula"] == "TRUE" and q["sentences"][0]["input"].startswith("[ dsm prove ]")
    assert z3c["answer"] == "unsat"
    kinds = {r["kind"] for r in z3c["reductions"]}
    assert {"square-radical", "clear-denominator"} <= kinds


def test_the_refuted_certificate_holds_the_z3_model(capsys):
    code = main(["prove", STW_AMP, "--assume", r"\mu < 0.2 M/L", "--assume", r"\mu > 0",
                 "--assume", "M > 0", "--assume", "L > 0", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 1
    model = out["certificate"]["z3"]["model"]
    assert {"L", "M", "mu"} < set(model)  # and the one named constant 20000/(63137 pi)
    assert out["certificate"]["qepcad"]["counterexample_exists"] is True


def test_dsm_prove_region_prints_the_exact_discriminant_region(capsys):
    code = main(["prove", r"x^2 + p x + q > 0", "--region", "p,q", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0
    from dsm_symbolic.decision.prover.qepcad import parse_formula

    p, q = sp.symbols("p q")
    region = parse_formula(out["qepcad_formula"], {"p": p, "q": q})
    for pv in range(-4, 5):
        for qv in (sp.Rational(k, 2) for k in range(-6, 12)):
            inside = bool(region.subs({p: pv, q: qv}))
            assert inside == (pv**2 - 4 * qv < 0), (pv, qv)


def test_dsm_prove_region_prints_the_amplitude_region_in_words(capsys):
    code = main(["prove", STW_AMP, "--assume", r"\mu > 0", "--assume", "M > 0", "--assume", "L > 0",
                 "--region", r"\mu,M,L"])
    out = capsys.readouterr().out
    assert code == 0
    assert out.startswith("REGION in mu, M, L")
    assert "63137" in out and "pi" in out


def test_a_region_parameter_that_is_not_a_variable_is_named():
    with pytest.raises(ProverError, match="--region parameter w"):
        from dsm_symbolic.decision.prover.frontend import build_problem
        from dsm_symbolic.decision.prover.qe import region

        region(build_problem(x**2 + y**2 + z**2 >= 0, (), max_variables=None), [w])


def test_the_paper_prover_calls_get_the_same_verdicts_through_qepcad_and_z3():
    from dsm_symbolic.decision.prover.replay import paper_prover_calls

    calls = paper_prover_calls(FIRST_PAPER)
    assert len(calls) >= 25
    for call in calls:
        res = prove(call.statement, call.assumptions, methods=QE)
        assert str(res.verdict) == call.verdict, (call.claim, call.statement, res.reason)


def test_an_existential_statement_gets_a_witness_that_satisfies_it(capsys):
    code = main(["prove", "--exists", r"x^2 + y^2 + z^2 < 1", "--assume", "x + y + z > 1.5", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["verdict"] == "VERIFIED" and out["quantifier"] == "exists"
    v = {k: sp.Rational(s) for k, s in out["witness"].items()}
    assert v["x"] ** 2 + v["y"] ** 2 + v["z"] ** 2 < 1 and v["x"] + v["y"] + v["z"] > sp.Rational(3, 2)


def test_an_existential_statement_with_no_point_is_refuted(capsys):
    code = main(["prove", "--exists", r"x^2 + y^2 + z^2 < 1", "--assume", "x + y + z > 2"])
    out = capsys.readouterr().out
    assert code == 1
    assert out.startswith("REFUTED: x**2 + y**2 + z**2 < 1")


@pytest.mark.parametrize("statement, assumptions, verdict", [
    (sp.sqrt(x) + y**2 + z**2 > -1, (), "UNDECIDED"),  # undefined for x < 0
    (sp.Max(x, y, z) >= (x + y + z) / 3, (), "VERIFIED"),
    (sp.Max(x, y, z) > (x + y + z) / 3, (), "REFUTED"),  # equal where x = y = z
    (sp.Min(x, y) + z <= sp.Max(x, z) + y, (), "VERIFIED"),
    (sp.Abs(x - y) + sp.Abs(y - z) >= sp.Abs(x - z), (), "VERIFIED"),
    (sp.Abs(x - y) + sp.Abs(y - z) > sp.Abs(x - z), (), "REFUTED"),
    (1 / (x - y) + z**2 > -100, (), "REFUTED"),  # x - y = -1/128
    (x / (x**2 + y**2 + z**2 + 1) <= sp.Rational(1, 2), (), "VERIFIED"),
    (x / (x**2 + y**2 + z**2 + 1) < sp.Rational(1, 2), (), "REFUTED"),  # equal at x = 1
    (sp.cbrt(x * y * z) <= (x + y + z) / 3, (x > 0, y > 0, z > 0), "VERIFIED"),
    (sp.cbrt(x * y * z) < (x + y + z) / 3, (x > 0, y > 0, z > 0), "REFUTED"),
])
def test_abs_max_min_radicals_and_denominators_in_three_variables(statement, assumptions, verdict):
    res = prove(statement, assumptions, methods=QE)
    assert res.verdict == verdict, res.reason
    if verdict == "REFUTED":
        pt = {s: sp.Rational(v) for s, v in zip((x, y, z), (res.counterexample[n] for n in "xyz"))}
        assert statement.xreplace(pt) == sp.false


def test_dsm_check_can_run_every_prover_claim_through_all_five_methods(tmp_path, capsys):
    from dsm_symbolic.decision.prover import core

    out = tmp_path / "proofs.json"
    try:
        code = main(["check", str(FIRST_PAPER), "--label", "dsm:routh-hurwitz", "--label", "thm1:g-bound", "--workers", "1",
                     "--prover-methods", "exact,interval,qepcad,z3,cvc5", "--out", str(out)])
    finally:
        core.set_default_methods(None)
    capsys.readouterr()
    assert code == 0
    claims = {c["id"]: c for c in json.loads(out.read_text())["claims"]}
    # the Routh-Hurwitz equivalence is stated in the loop's five parameters: beyond the two
    # variables of the exact and interval methods, QEPCAD B, Z3 and cvc5 decide it
    assert claims["dsm:routh-hurwitz"]["method"] == "prover: qepcad+z3+cvc5"
    assert claims["dsm:routh-hurwitz"]["verdict"] == "VERIFIED"
    assert claims["thm1:g-bound"]["method"] == "prover: exact+interval+qepcad+z3+cvc5"
    assert claims["thm1:g-bound"]["verdict"] == "REFUTED"


def test_an_unknown_prover_method_for_dsm_proofs_is_named():
    from dsm_symbolic.decision.prover import core

    with pytest.raises(ProverError, match="unknown method 'cad'"):
        core.set_default_methods(["exact", "cad"])


def test_a_sphere_with_rational_points_is_refuted_at_one_of_them():
    # nlsat's first model is algebraic, (0, 0, -sqrt(3)); a short search finds a rational one
    res = prove(sp.Ne(x**2 + y**2 + z**2, 3), methods=QE)
    assert res.verdict == "REFUTED"
    v = [sp.Rational(res.counterexample[n]) for n in "xyz"]
    assert sum(t**2 for t in v) == 3


def test_a_statement_defined_and_true_everywhere_takes_one_qepcad_run(qepcad_runs):
    runs = qepcad_runs
    res = prove(x / (x * y - z) + sp.sqrt(z**2 + 1) > 0, [x * y > z, x > 0], methods=("qepcad",))
    assert res.verdict == "VERIFIED" and len(runs) == 1
    assert "/=" in runs[0][0]  # the one sentence holds the definedness conditions


def test_true_where_defined_but_undefined_somewhere_is_never_verified(qepcad_runs):
    runs = qepcad_runs
    res = prove(sp.sqrt(x - y) + z**2 >= 0, methods=("qepcad",))
    assert res.methods["qepcad"]["verdict"] != "VERIFIED" and res.verdict == "UNDECIDED"
    assert "undefined" in res.methods["qepcad"]["reason"]
    assert len(runs) == len(set(runs)) == 2  # the combined sentence, then "true where defined"


def test_a_false_statement_with_a_denominator_is_refuted_by_qepcad(qepcad_runs):
    runs = qepcad_runs
    res = prove(x * y / (x - z) > 0, methods=("qepcad",))
    assert res.methods["qepcad"]["verdict"] == "REFUTED"
    assert len(runs) == len(set(runs))  # no sentence is sent twice
