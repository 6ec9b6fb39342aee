"""The generic Coq export of a claims-file paper: every decision becomes a lemma of its own
printed and derived forms, or NO LEMMA with the reason, and never a traceback.

The forms checked here are those the first paper's claims file needs beyond identities: a
statement at a witness, a monotone claim (its derivative's sign, or its two values), an
identity with ``|x|`` (squared), a statement the prover refuted at a point, two constants that
differ, an ERRATUM whose corrected form is a statement.  The tests marked ``coqc`` run the
kernel (skipped without it)."""

from types import SimpleNamespace

import pytest
import sympy as sp

from _claimsfile import run_paper
from dsm_symbolic.outputs.coq import paper as CP
from dsm_symbolic.outputs.coq.items import CoqCounterexample, CoqItem, NoLemma
from dsm_symbolic.outputs.coq.numbers import CoqNumeric
from dsm_symbolic.outputs.coq.runner import check, export, find_coqc
from dsm_symbolic.verdicts.registry import ERRATUM, REFUTED, VERIFIED, Outcome

coqc = pytest.mark.skipif(find_coqc() is None, reason="coqc is not on PATH")

PAPER = r"""
\documentclass{article}
\begin{document}
Some $\tau$ has $\tau^2 = 2\tau$, and, written otherwise, $\tau \cdot \tau = \tau + \tau$.
The amplitude $K\tau^2$ grows with $\tau$.
For every gain, $K \tau < 1$.
\end{document}
"""

HEAD = r"""
[symbols]
tau = { assume = "positive", example = "1" }
K = { assume = "positive", example = "3" }
"""

WITNESS = """{ sentence = 'Some $\\tau$ has', latex = '%s' }"""
AMPLITUDE = """{ sentence = "The amplitude", latex = 'K\\tau^2' }"""


def _claim(cid, kind, at, **keys):
    """One ``[[claims]]`` entry (values already in TOML)."""
    lines = ["[[claims]]", f'id = "{cid}"', f'kind = "{kind}"', f"at = {at}"]
    return "\n".join(lines + [f"{k} = {v}" for k, v in keys.items()]) + "\n"


EXISTS = {"quantifier": '"exists"'}
CLAIMS = "".join([
    _claim("w", "statement", WITNESS % "\\tau^2 = 2\\tau", **EXISTS, witness='{ tau = "2" }'),
    _claim("w-rewritten", "statement", WITNESS % "\\tau \\cdot \\tau = \\tau + \\tau", **EXISTS,
           witness='{ tau = "2" }'),
    _claim("grows", "monotone", AMPLITUDE, over='"tau"', direction='"increasing"'),
    _claim("grows-pair", "monotone", AMPLITUDE, over='"tau"', direction='"increasing"',
           values='{ K = "3" }', between='["1", "2"]'),
    _claim("kt", "statement", """{ sentence = "For every gain", latex = 'K \\tau < 1' }""",
           expected='"REFUTED"', reason='"K tau can be large"'),
])
#: false edits of the claims above: each must be REFUTED and get no VERIFIED lemma
FALSE = "".join([
    _claim("w-false", "statement", WITNESS % "\\tau^2 = 2\\tau", **EXISTS, witness='{ tau = "3" }',
           expected='"REFUTED"', reason='"9 is not 6"'),
    _claim("shrinks", "monotone", AMPLITUDE, over='"tau"', direction='"decreasing"',
           expected='"REFUTED"', reason='"its derivative 2 K tau is positive"'),
])


@pytest.fixture(scope="module")
def decided(tmp_path_factory):
    out = run_paper(tmp_path_factory.mktemp("generic"), PAPER, HEAD, CLAIMS + FALSE)
    return out, {cid: CP.result_items(r) for cid, r in out.items()}


def test_a_witness_is_its_relations_at_the_point_unevaluated(decided):
    out, items = decided
    for cid in ("w", "w-rewritten"):
        assert str(out[cid].verdict) == "VERIFIED"
        (item,) = items[cid]
        assert isinstance(item, CoqNumeric), item
        rels = item.statement.atoms(sp.Eq) | ({item.statement} if isinstance(item.statement, sp.Eq) else set())
        assert rels and not item.statement.free_symbols and item.statement is not sp.true
        # the sides at tau = 2, as the claim prints them, not SymPy's True
        assert {sp.simplify(r.lhs) for r in rels} == {4}
    (false,) = items["w-false"]
    assert str(out["w-false"].verdict) == "REFUTED" and not isinstance(false, CoqNumeric)


def test_a_monotone_claim_states_its_derivative_or_its_two_values(decided):
    out, items = decided
    (grows,) = items["grows"]
    assert isinstance(grows, CoqItem) and grows.statement.func is sp.StrictGreaterThan
    assert sp.simplify(grows.statement.lhs - 2 * sp.Symbol("K", positive=True)
                       * sp.Symbol("tau", positive=True)) == 0 and grows.statement.rhs == 0
    (pair,) = items["grows-pair"]
    assert isinstance(pair, CoqNumeric) and pair.statement.func is sp.StrictGreaterThan
    assert (pair.statement.lhs, pair.statement.rhs) == (12, 3)
    (shrinks,) = items["shrinks"]
    assert str(out["shrinks"].verdict) == "REFUTED"
    # false everywhere (no point to give): never a lemma that it holds
    assert not isinstance(shrinks, (CoqItem, CoqNumeric))


def test_a_refuted_statement_exports_its_counterexample_point(decided):
    out, items = decided
    (kt,) = items["kt"]
    assert isinstance(kt, CoqCounterexample)
    K, tau = (sp.Symbol(n, positive=True) for n in ("K", "tau"))
    assert kt.statement == out["kt"].outcome.derived
    assert kt.values[K] * kt.values[tau] >= 1


@coqc
def test_the_kernel_accepts_the_true_forms_and_the_counterexamples(decided, tmp_path):
    _, items = decided
    chosen = [i for cid in ("w", "w-rewritten", "grows", "grows-pair", "kt")
              for i in items[cid]]
    export(chosen, tmp_path)
    res = check(tmp_path, timeout=60, jobs=1)
    assert all(res[i.id]["accepted"] for i in chosen), {k: v.get("log") for k, v in res.items()}


def _result(cid, outcome):
    return SimpleNamespace(claim=SimpleNamespace(id=cid), outcome=outcome, verdict=outcome.verdict,
                           note="")


def test_an_exporter_failure_is_no_lemma_naming_the_error(monkeypatch):
    o = Outcome(VERIFIED, "exact: cancel(paper - derived) = 0", sp.Integer(1), sp.Integer(1))

    def broken(r):
        raise TypeError("unsupported operand type(s) for -: 'And' and 'Rational'")

    monkeypatch.setattr(CP, "_result_items", broken)
    (item,) = CP.result_items(_result("c", o))
    assert isinstance(item, NoLemma) and "TypeError" in item.reason and "'And'" in item.reason


def test_a_writer_failure_is_recorded_in_the_manifest(monkeypatch, tmp_path):
    import json

    from dsm_symbolic.outputs.coq import runner

    x = sp.Symbol("x", real=True)
    item = CoqItem(id="c", statement=sp.Eq(x, x, evaluate=False), kind="identity")

    def broken(item, name):
        raise ValueError("a writer's own bug")

    monkeypatch.setattr(runner, "item_text", broken)
    assert export([item], tmp_path) == []
    entry = json.loads((tmp_path / "manifest.json").read_text())["items"]["c"]
    assert entry["exportable"] is False and "ValueError" in entry["reason"]


def _rounding(printed, lo, hi):
    return {"printed": printed, "accepted_interval": [lo, hi]}


def test_an_erratum_corrected_as_a_statement_without_its_decision_is_no_lemma():
    a, b = sp.Symbol("a", real=True), sp.Symbol("b", real=True)
    chain = sp.And(sp.Eq(b, -a / 2), sp.Eq(-a / 2, sp.Rational(5, 2)))
    # printed: a/2 = 2.6 at a = -5 (wrong: -5/2); corrected: b = -a/2 = 2.5
    o = Outcome(ERRATUM, "arb enclosure vs printed digits", sp.Rational(13, 5), sp.Rational(-5, 2),
                corrected=chain, certificate=_rounding("2.6", "51/20", "53/20"))
    corrected, printed = CP.result_items(_result("e", o))
    assert isinstance(corrected, NoLemma) and "statement" in corrected.reason
    # the printed decimal does not round from the derived value: that, as a lemma
    lo, hi = sp.Rational(51, 20), sp.Rational(53, 20)
    v = sp.Rational(-5, 2)
    assert printed.id == "e#printed"
    assert printed.statement == sp.Or(sp.StrictLessThan(v, lo, evaluate=False),
                                      sp.StrictLessThan(hi, v, evaluate=False), evaluate=False)


def test_an_erratum_corrected_by_its_own_decision_exports_that_decision():
    fix = Outcome(VERIFIED, "arb enclosure vs printed digits", sp.Rational(5, 2), sp.Rational(5, 2),
                  certificate=_rounding("2.5", "49/20", "51/20"))
    o = Outcome(ERRATUM, "arb enclosure vs printed digits", sp.Rational(13, 5), sp.Rational(-5, 2),
                corrected=sp.Eq(sp.Symbol("b"), sp.Rational(5, 2)), corrected_outcome=fix,
                certificate=_rounding("2.6", "51/20", "53/20"))
    corrected, _ = CP.result_items(_result("e", o))
    v, lo, hi = sp.Rational(5, 2), sp.Rational(49, 20), sp.Rational(51, 20)
    assert corrected.id == "e#corrected"
    assert corrected.statement == sp.And(sp.LessThan(lo, v, evaluate=False),
                                         sp.LessThan(v, hi, evaluate=False), evaluate=False)


def test_two_different_constants_refuted_without_a_point_are_an_inequation():
    o = Outcome(REFUTED, "exact: the printed constant differs from the loop's", sp.Integer(-1), sp.Integer(1))
    (item,) = CP.result_items(_result("c", o))
    assert isinstance(item, CoqNumeric) and item.statement == sp.Ne(-1, 1, evaluate=False)


def test_steps_sharing_one_premise_state_it_once_as_a_hypothesis():
    from dsm_symbolic.outputs.coq.extend import _hoisted

    x = sp.Symbol("x", real=True)
    P = sp.StrictLessThan(x, 0)
    a, b = sp.StrictLessThan(x, 1), sp.StrictLessThan(2 * x, 1)
    steps, hyps = _hoisted(sp.And(sp.Implies(P, a, evaluate=False), sp.Implies(P, b, evaluate=False),
                                  evaluate=False))
    assert hyps == [P] and set(steps.args) == {a, b}
    other = sp.And(sp.Implies(P, a, evaluate=False), sp.Implies(sp.StrictLessThan(x, 5), b, evaluate=False),
                   evaluate=False)
    assert _hoisted(other) == (other, [])


@coqc
@pytest.mark.parametrize("rhs, accepted", [(2 - 2 * sp.Symbol("x", real=True), True),
                                           (2 * sp.Symbol("x", real=True) - 2, False)])
def test_an_identity_with_an_absolute_value_is_squared_and_a_false_one_rejected(tmp_path, rhs, accepted):
    from dsm_symbolic.outputs.coq.squared import CoqSquared, squared_item

    x = sp.Symbol("x", real=True)
    st = sp.Eq(2 * sp.Abs(x - 1), rhs, evaluate=False)
    item = squared_item("abs", st, [sp.StrictLessThan(x, 1)])
    assert isinstance(item, CoqSquared)
    export([item], tmp_path)
    assert check(tmp_path, timeout=60, jobs=1)["abs"]["accepted"] is accepted


def test_the_digest_covers_every_printed_form_the_lemma_states():
    from dsm_symbolic.outputs.coq.digest import claim_digest

    w = sp.Symbol("w", positive=True)

    def result(second):
        forms = [(1 / (w ** 2 + 1), 1 / (w ** 2 + 1)), (sp.Integer(0), second)]
        o = Outcome(VERIFIED, "exact: cancel(paper - derived) = 0", sp.Integer(0), second,
                    certificate={"forms": forms})
        return SimpleNamespace(claim=SimpleNamespace(id="im"), outcome=o, verdict=o.verdict,
                               source_file=None, paper_latex="x")

    same, other = claim_digest(result(sp.Integer(0))), claim_digest(result(sp.Integer(0)))
    assert same == other
    # the last form unchanged, an earlier one edited: the lemma is another one, so is the digest
    edited = result(sp.Integer(0))
    edited.outcome.certificate["forms"][0] = (2 / (w ** 2 + 1), 2 / (w ** 2 + 1))
    assert claim_digest(edited) != same


def _claims_file_alone(tmp_path):
    """The first paper with its claims file alone: the ``[paper] python`` claims (if any are
    left) and the dependencies on them taken out, so ``dsm coq`` takes the generic export."""
    import re
    import shutil
    from pathlib import Path

    src = Path(__file__).resolve().parent.parent / "proofs" / "paper"
    shutil.copy(src / "paper.tex", tmp_path / "paper.tex")
    text = (src / "claims.toml").read_text()
    listed = re.search(r"python_claims = \[(.*?)\]\n", text, flags=re.S)
    for cid in re.findall(r'"([^"]+)"', listed.group(1)) if listed else []:
        text = re.sub(r'(?<=[\[ ])"%s",? ?' % re.escape(cid), "", text)
    text = re.sub(r'python = "[^"]*"\npython_claims = \[.*?\]\n', "", text, flags=re.S)
    text = re.sub(r"depends_on = \[[\s,]*\]\n", "", text)
    (tmp_path / "claims.toml").write_text(text)
    return tmp_path / "paper.tex"


def test_the_first_papers_claims_file_alone_exports_without_a_traceback(tmp_path):
    import json
    import os
    import subprocess
    import sys
    from pathlib import Path

    paper = _claims_file_alone(tmp_path)
    root = Path(__file__).resolve().parent.parent
    r = subprocess.run([sys.executable, "-m", "dsm_symbolic.cli", "coq", str(paper), "--export-only",
                        "--out", str(tmp_path / "out")], cwd=tmp_path, capture_output=True, text=True,
                       env={**os.environ, "PYTHONPATH": str(root)}, timeout=900)
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr[-2000:]
    items = json.loads((tmp_path / "out" / "manifest.json").read_text())["items"]
    assert all(e["file"] or e["reason"] for e in items.values())
    # a witness, a chain in scaled variables, a monotone claim, an erratum's corrected value and
    # a refuted necessary condition: each a lemma of its own
    for cid in ("lemma:mag_sigma", "thm1:inequality", "example:ssm-amplitude-grows-with-tau",
                "example:g#corrected", "thm1:g-bound"):
        assert items[cid]["file"], (cid, items[cid]["reason"])


def test_a_statement_of_numbers_is_a_lemma_whatever_decided_it():
    lt = lambda a, b: sp.StrictLessThan(a, b, evaluate=False)  # noqa: E731
    numbers = sp.And(lt(-3, 0), lt(0, sp.Rational(7, 2)), evaluate=False)
    o = Outcome(VERIFIED, "exact rational evaluation", None, numbers)
    (item,) = CP.result_items(_result("n", o))
    assert isinstance(item, CoqNumeric) and item.statement == numbers
    # with a variable left it is not a statement of numbers: the method has no form for it
    W = sp.Symbol("W", positive=True)
    o = Outcome(VERIFIED, "exact: degree and Descartes' rule", None, sp.Eq(W ** 2 - 1, 0))
    (item,) = CP.result_items(_result("p", o))
    assert isinstance(item, NoLemma)
