"""Claims exported to Coq and judged by coqc: true ones accepted, false ones rejected.

These tests need ``coqc`` (Debian: ``apt-get install coq``).  Without it they fail with that
message, unless ``DSM_ALLOW_NO_COQ=1``, in which case they are skipped (and say so).
"""

import json
import os
import warnings

import pytest
import sympy as sp

from dsm_symbolic.cli import main
from dsm_symbolic.outputs.coq.items import CoqCounterexample, CoqItem
from dsm_symbolic.outputs.coq.runner import check, export, find_coqc
from proofs.coq import paper_items
from proofs.symbols import K, f, ftilde, g, h, l, s, tau

FIRST_PAPER = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "proofs", "paper", "paper.tex")
ft = ftilde
D = 2 * ft ** 2 - 5 * ft + 2
w, x, y, z = sp.symbols("w x y z", real=True)


def _need_coqc():
    if find_coqc() is not None:
        return
    msg = "coqc not found: install Coq (apt-get install coq) or set DSM_COQC"
    if os.environ.get("DSM_ALLOW_NO_COQ") == "1":
        warnings.warn(f"SKIPPING the Coq kernel tests: {msg}")
        pytest.skip(f"DSM_ALLOW_NO_COQ=1 and {msg}; the Coq kernel checks did NOT run")
    pytest.fail(f"{msg} (or set DSM_ALLOW_NO_COQ=1 to skip the Coq kernel tests)")


@pytest.fixture(scope="module")
def coq():
    _need_coqc()
    return True


def _verify(items, outdir):
    export(items, outdir)
    return check(outdir, timeout=120)


#: built once, at collection (the parametrized ids) and for the export (the items are frozen)
PAPER_ITEMS = paper_items()
PAPER_IDS = [i.id for i in PAPER_ITEMS]


@pytest.fixture(scope="module")
def paper_results(coq, tmp_path_factory):
    out = tmp_path_factory.mktemp("coq_paper")
    return out, _verify(PAPER_ITEMS, out)


@pytest.mark.parametrize("claim_id", PAPER_IDS)
def test_every_paper_claim_is_accepted_by_coqc(paper_results, claim_id):
    out, results = paper_results
    r = results[claim_id]
    assert r["kernel"] == "coq"
    assert r["exportable"], r["reason"]
    assert r["accepted"], r["log"]
    text = (out / os.path.basename(r["file"])).read_text()
    assert f"Lemma {r['lemma']} :" in text
    assert f"claim {claim_id}" in text


def test_the_paper_lemmas_rest_only_on_the_axioms_of_the_real_numbers(paper_results):
    _, results = paper_results
    for r in results.values():
        assert set(r["axioms"]) <= {"ClassicalDedekindReals.sig_forall_dec",
                                    "ClassicalDedekindReals.sig_not_dec",
                                    "FunctionalExtensionality.functional_extensionality_dep"}
        assert r["axioms"], "the audit printed no assumptions at all"


def test_theorem2_is_checked_through_its_reduction_chain(paper_results):
    out, results = paper_results
    text = (out / "thm2_inequality.v").read_text()
    for lemma in ("thm2_inequality_step1_sc1", "thm2_inequality_step1", "thm2_inequality_step2",
                  "thm2_inequality_fact1", "thm2_inequality_fact2", "thm2_inequality_leaf"):
        assert f"Lemma {lemma} :" in text
    assert "apply (proj2 (thm2_inequality_step1 ft H1))." in text
    assert "Rabs_left" in text          # |E| = -E with E < 0 is a checked step
    assert results["thm2:inequality"]["methods"]["thm2_inequality_leaf"] in ("nra", "positivity", "certificate")


def test_the_counterexample_lemma_is_accepted_and_refutes_the_universal_claim(paper_results):
    out, results = paper_results
    r = results["dsm:hurwitz-sufficient"]
    assert r["accepted"], r["log"]
    assert r["lemma"] == "dsm_hurwitz_sufficient_refuted"
    text = (out / "dsm_hurwitz_sufficient.v").read_text()
    assert "Lemma dsm_hurwitz_sufficient_cex :" in text
    assert "Lemma dsm_hurwitz_sufficient_refuted : ~ (forall f g h l tau : R," in text


# --------------------------------------------------------------------------- small items
# The small tests' items are exported into one directory and judged by one ``check`` (the
# library batches them: coqc loads the library and prints the assumptions once for all, and an
# item that fails is taken out and checked alone, so each verdict is still the item's own).
# Each test reads its own items' results.

A3, A2, A1, A0 = l * tau ** 2, 2 * l * tau - f * l * tau ** 2, l - 2 * f * l * tau, g * h - f * l
CEX_CLAIM = sp.Implies(sp.And(f < 0, sp.Eq(sp.sign(h), -sp.sign(l)), f - g * h / l < 0), A2 * A1 > A3 * A0)
GS = -K / (s * (s ** 2 * tau ** 2 + 2 * s * tau + 1))
TF_HYPS = [sp.Ne(s, 0), sp.Ne(tau * s + 1, 0)]
T1 = 4 * K * tau / (sp.pi * D) < 2 * K * tau / sp.pi
# x y (z - 1) + (w - 1) > 0: irreducible, so no factor-by-factor positivity, and nra only
# multiplies pairs of hypotheses, so it never sees the product x * y * (z - 1)
CERT_STMT, CERT_HYPS = x * y * (z - 1) + (w - 1) > 0, [x > 0, y > 0, z > 1, w > 1]
#: the items of test_batched_and_file_by_file_checking_give_the_same_verdicts
SAME_VERDICT_ITEMS = [
    CoqItem(id="true:quadratic", statement=2 * ft ** 2 - 5 * ft > 0, hypotheses=[ft < 0]),
    CoqItem(id="false:quadratic", statement=2 * ft ** 2 - 5 * ft < 0, hypotheses=[ft < 0]),
    CoqItem(id="true:lars", statement=D > 2 * (1 - ft), hypotheses=[ft < 0])]


def _small_items():
    return SAME_VERDICT_ITEMS + [
        # 2 ft^2 - 5 ft > 0 fails for 0 < ft < 5/2
        CoqItem(id="false:quadratic_pos", statement=2 * ft ** 2 - 5 * ft > 0, hypotheses=[ft > 0]),
        CoqItem(id="good", statement=sp.Eq(GS, (-K / tau ** 2) / (s ** 3 + 2 * s ** 2 / tau + s / tau ** 2),
                                           evaluate=False), hypotheses=TF_HYPS),
        CoqItem(id="bad", statement=sp.Eq(GS, (K / tau ** 2) / (s ** 3 + 2 * s ** 2 / tau + s / tau ** 2),
                                          evaluate=False), hypotheses=TF_HYPS),
        CoqItem(id="thm1:wrong_chain", statement=T1, hypotheses=[ft < 0],
                reductions=[("clear_denominator", T1, D < 2, [])]),
        # g = +100 breaks f - g h/l < 0; and at these values the conclusion holds anyway
        CoqCounterexample(id="cex:bad", statement=CEX_CLAIM, values={tau: 1, l: 1, h: -1, f: -1, g: 100}),
        CoqCounterexample(id="cex:good", statement=CEX_CLAIM, values={tau: 1, l: 1, h: -1, f: -1, g: -100}),
        CoqItem(id="cert:auto", statement=CERT_STMT, hypotheses=CERT_HYPS),
        CoqItem(id="cert:tactics_only", statement=CERT_STMT, hypotheses=CERT_HYPS, proof="tactic"),
        # 4 (1 - ft)^2 < (1 - 2 ft) D^2 for ft < 0; with t = -ft the difference is
        # 20 t + 69 t^2 + 86 t^3 + 44 t^4 + 8 t^5: a Handelman certificate in powers of -ft
        CoqItem(id="thm2:poly", statement=4 * (1 - ft) ** 2 < (1 - 2 * ft) * D ** 2, hypotheses=[ft < 0],
                proof="certificate"),
        # both rewritten below, before the check
        CoqItem(id="tampered", statement=2 * ft ** 2 - 5 * ft > 0, hypotheses=[ft > 0]),
        CoqItem(id="extra_axiom", statement=2 * ft ** 2 - 5 * ft > 0, hypotheses=[ft < 0])]


@pytest.fixture(scope="module")
def small(coq, tmp_path_factory):
    """``(directory, {id: result})`` of every small item, exported and checked together."""
    out = tmp_path_factory.mktemp("coq_small")
    export(_small_items(), out)
    # a file that admits its lemma
    path = out / "tampered.v"
    text = path.read_text()
    head = text[: text.index("Lemma tampered :")]
    path.write_text(head + "Lemma tampered : forall ft : R, 0 < ft -> 0 < 2 * ft ^ 2 - 5 * ft.\nAdmitted.\n")
    # a proof that uses excluded middle
    (out / "extra_axiom.v").write_text(
        "Require Import Reals Classical Lra Psatz.\nOpen Scope R_scope.\n"
        "Lemma extra_axiom : forall ft : R, ft < 0 -> 0 < 2 * ft ^ 2 - 5 * ft.\n"
        "Proof. intros ft H. destruct (classic (0 <= ft)); nra. Qed.\n")
    return out, check(out, timeout=120)


def test_a_false_inequality_is_rejected(small):
    r = small[1]["false:quadratic"]
    assert r["exportable"] is True
    assert r["accepted"] is False
    assert r["log"]


def test_the_quadratic_with_the_wrong_sign_hypothesis_is_rejected(small):
    assert small[1]["false:quadratic_pos"]["accepted"] is False


def test_a_sign_flipped_transfer_function_identity_is_rejected(small):
    res = small[1]
    assert res["good"]["accepted"] is True
    assert res["bad"]["accepted"] is False


def test_a_wrong_reduction_step_is_rejected_even_if_the_claim_is_true(small):
    r = small[1]["thm1:wrong_chain"]
    assert r["accepted"] is False


def test_a_counterexample_whose_premises_fail_at_the_values_is_rejected(small):
    res = small[1]
    assert res["cex:bad"]["accepted"] is False
    assert res["cex:good"]["accepted"] is True


def test_a_degree_three_positivstellensatz_fact_needs_a_certificate_and_gets_one(small):
    out, res = small
    assert res["cert:tactics_only"]["accepted"] is False
    assert res["cert:auto"]["accepted"] is True, res["cert:auto"]["log"]
    assert res["cert:auto"]["certificates"] == ["cert_auto"]
    text = (out / "cert_auto.v").read_text()
    assert "Hcert1" in text and "by (field)" in text


def test_the_squared_theorem2_polynomial_is_also_checked_by_an_explicit_certificate(small):
    out, res = small
    r = res["thm2:poly"]
    assert r["accepted"] is True, r["log"]
    assert r["methods"] == {"thm2_poly": "certificate"}
    text = (out / "thm2_poly.v").read_text()
    assert "(0 - ft) * (0 - ft) * (0 - ft) * (0 - ft) * (0 - ft)" in text


def test_a_file_with_admitted_is_refused_without_running_coqc(small):
    r = small[1]["tampered"]
    assert r["accepted"] is False
    assert "Admitted" in r["log"]


def test_a_proof_that_uses_an_extra_axiom_is_refused_by_the_audit(small):
    r = small[1]["extra_axiom"]
    assert r["accepted"] is False
    assert "Classical_Prop.classic" in r["log"]


def test_claims_that_cannot_be_exported_say_why(coq, tmp_path):
    items = [CoqItem(id="trig", statement=sp.sin(ft) < 1),
             CoqItem(id="cell", statement=sp.StrictLessThan(sp.Float("0.04"), sp.Float("0.06"), evaluate=False))]
    res = _verify(items, tmp_path)
    assert res["trig"]["exportable"] is False and "transcendental content (sin)" in res["trig"]["reason"]
    assert res["cell"]["exportable"] is False and "numeric table cell" in res["cell"]["reason"]
    assert res["trig"]["accepted"] is False and res["trig"]["file"] is None


def test_the_coq_command_checks_selected_claims_and_prints_json(coq, tmp_path, capsys):
    code = main(["coq", FIRST_PAPER, "--out", str(tmp_path), "--only", "thm1:quadratic",
                 "--only", "eqn:lars_inequality", "--json"])
    data = json.loads(capsys.readouterr().out)
    assert code == 0
    assert sorted(data["items"]) == ["eqn:lars_inequality", "thm1:quadratic"]
    assert all(r["accepted"] and r["kernel"] == "coq" for r in data["items"].values())
    assert json.loads((tmp_path / "results.json").read_text())["items"].keys() == data["items"].keys()


def test_the_coq_command_rejects_an_unknown_claim_id_in_one_line(tmp_path, capsys):
    code = main(["coq", FIRST_PAPER, "--out", str(tmp_path), "--only", "no:such-claim"])
    err = capsys.readouterr().err
    assert code == 2
    assert err.strip() == "dsm coq: error: unknown claim id 'no:such-claim'"


def test_batched_and_file_by_file_checking_give_the_same_verdicts(small, tmp_path):
    # batched: the shared check (its items among the others); file by file: these items alone
    ids = [i.id for i in SAME_VERDICT_ITEMS]
    batched = {i: small[1][i] for i in ids}
    export(SAME_VERDICT_ITEMS, tmp_path)
    single = check(tmp_path, batch=False)
    verdicts = {i: r["accepted"] for i, r in batched.items()}
    assert verdicts == {"true:quadratic": True, "false:quadratic": False, "true:lars": True}
    assert {i: r["accepted"] for i, r in single.items()} == verdicts
    assert batched["true:lars"]["axioms"] == single["true:lars"]["axioms"] != []
