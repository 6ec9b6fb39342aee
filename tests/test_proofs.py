"""The paper's claims end to end: every id decided, a mutated paper refuted, dsm check's errors."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from dsm_symbolic.verdicts import registry as C
from dsm_symbolic.verdicts.parallel import run_parallel
from dsm_symbolic.verdicts.registry import REFUTED, UNDECIDED, VERIFIED
from proofs import _context, load

ROOT = Path(__file__).resolve().parents[1]
SHARED_PAPER = ROOT / "proofs" / "paper" / "paper.tex"
CLAIMS = ROOT / "proofs" / "paper" / "claims.toml"

LABELS = ["eq:system", "eq:reaching_law", "eq:actuator_SOL", "eq:SM_static", "eq:SMC_control_law",
          "eq:SMC_SOL_partially_closed_loop", "eq:SMC_SOL_transfer_function", "eq:DF_sign",
          "eq:HB_intersection", "eq:SMC_periodic_frequency", "eq:SMC_transfer_function_real_wp",
          "eq:SMC_Amp_sigma", "eq:DSM", "eq:SM_dynamic", "eq:DSM_control_law", "eq:DSM_stability_reduced",
          "eq:DSM_SOL_partially_closed_loop", "eq:DSM_SOL_transfer function",
          "eq:DSM_transfer_function_scaled_subs", "eq:DSM_SOL_transfer_function_lim",
          "eq:DSM_periodic_frequency", "eq:DSM_magnitude_sigma", "eq:SMC_magnitude_x", "eq:magnitude_uHB",
          "eq:DSM_SOL_transferfunction_x", "eq:DSM_SOL_transfer_function_x", "eq:DSM_magnitude_x",
          "eqn:lars_inequality", "lemma:mag_sigma", "theorem:magnitude_x"]
PROSE = ["ssm:imag", "ssm:real", "ssm:equivalent-control-vanishes", "dsm:manifold-stable",
         "dsm:reduced-dynamics", "dsm:hurwitz-polynomial", "dsm:hurwitz-sufficient", "thm1:scaling-invariance",
         "thm1:g-bound", "thm1:limit-unreachable", "thm1:imag-limit", "thm1:real-limit", "thm1:inequality",
         "remark1:unscaled-limit", "thm2:inequality", "example:g", "example:z0", "example:stability",
         "example:ssm-amplitude-grows-with-tau", "example:dsm-amplitude-lower-for-larger-tau",
         "example:dsm-frequency-higher", "remark2:alpha", "thm2:sigma-vs-x"]
TABLE = [f"table1:{s}:{c}" for s in ("ssm-0.01", "ssm-0.1", "dsm-0.01", "dsm-0.1")
         for c in ("sigma-hb", "x-hb", "sigma-sim", "x-sim")]


@pytest.fixture(scope="module")
def results(paper_results):
    return paper_results  # every claim decided once per test process (tests/conftest.py)


def test_every_claim_of_the_issue_is_decided_and_none_is_undecided(results):
    missing = [i for i in LABELS + PROSE + TABLE if i not in results]
    assert missing == []
    assert [i for i, r in results.items() if r.verdict is UNDECIDED] == []


def test_every_computed_verdict_equals_its_expected_verdict(results):
    assert {i: str(r.verdict) for i, r in results.items() if not r.ok} == {}


def test_theorems_list_the_claims_they_rest_on(results):
    for tid in ("lemma:mag_sigma", "theorem:magnitude_x"):
        assert len(results[tid].claim.depends_on) >= 4


@pytest.mark.parametrize("old,new", [
    (r"2 s \tau +1\right)}}", r"3 s \tau +1\right)}}"),          # a changed coefficient
    (r"G_{\mathrm{S}}(s) &= -\frac{K}", r"G_{\mathrm{S}}(s) &= \frac{K}"),  # a flipped sign
    (r"s^2 \tau^2 +2 s \tau", r"s^3 \tau^2 +2 s \tau"),          # a changed exponent
])
def test_a_transfer_function_with_one_changed_coefficient_sign_or_exponent_is_refuted(tmp_path, old, new):
    (r,) = _run_mutated_claims_file(tmp_path, old, new, "eq:SMC_SOL_transfer_function")
    assert r.verdict is REFUTED
    assert r.outcome.counterexample and r.outcome.differing_term is not None


def _run_mutated_claims_file(tmp_path, old, new, cid):
    """A claim of the claims file, compiled against a copy of the full paper with ``old`` (its
    first occurrence) replaced by ``new``."""
    from dsm_symbolic.reading.claimsfile.build import compile_file
    from proofs import CLAIMS_TOML

    text = SHARED_PAPER.read_text()
    assert old in text, old
    tex = tmp_path / "paper.tex"
    tex.write_text(text.replace(old, new, 1))
    # lazily: only the claim under test is read from the mutated paper
    reg, ctx = compile_file(tex, CLAIMS_TOML, lazy=True)
    return C.run(reg, ctx, ids=[cid])


def test_a_wrong_inequality_direction_is_refuted(tmp_path):
    (r,) = _run_mutated_claims_file(tmp_path, r"&> 2 (1-\tilde{f})", r"&< 2 (1-\tilde{f})",
                                    "eqn:lars_inequality")
    assert r.verdict is REFUTED and r.outcome.counterexample


def _dsm(*args):
    return subprocess.run([sys.executable, "-m", "dsm_symbolic.cli", *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)


def test_dsm_check_on_a_missing_file_is_one_line_and_exit_2(tmp_path):
    # the program as a user runs it, in its own process: exit code 2, one line, no traceback
    p = _dsm("check", str(tmp_path / "nope.tex"))
    assert p.returncode == 2 and "nope.tex" in p.stderr and len(p.stderr.strip().splitlines()) == 1
    assert "Traceback" not in p.stderr


def _check(capsys, *args):
    """``dsm check ARGS`` in this process (the same code path as the program, without another
    SymPy import): (exit code, stderr)."""
    from dsm_symbolic.cli import main

    code = main(["check", *args])
    return code, capsys.readouterr().err


def test_dsm_check_on_a_missing_label_names_file_and_label(tmp_path, capsys):
    f = tmp_path / "one.tex"
    f.write_text("\\begin{align} x &= 1 \\label{eq:other} \\end{align}\n")
    code, err = _check(capsys, str(f), "--label", "eq:system", "--claims", str(CLAIMS))
    # the claims file is compiled against the file as a whole, as any paper's: every claim it
    # does not hold is refused in one line each (a compiler's report), then their count
    lines = err.strip().splitlines()
    assert code == 2 and "Traceback" not in err
    assert any("eq:system" in l and "one.tex" in l for l in lines)
    assert all(l.startswith("dsm check: ") for l in lines) and lines[-1].endswith(f"{len(lines) - 1} refusals")


def test_dsm_check_on_latex_that_does_not_parse_names_the_position(tmp_path, capsys):
    f = tmp_path / "bad.tex"
    f.write_text("\\begin{align}\n \\dot x (t) &= \\frac{u(t)}{ \\label{eq:system}\n\\end{align}\n")
    code, err = _check(capsys, str(f), "--label", "eq:system", "--claims", str(CLAIMS))
    assert code == 2 and "bad.tex" in err and "eq:system" in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_dsm_check_on_a_paper_without_a_claims_file_says_how_to_make_one(tmp_path, capsys):
    # every paper is found by the same rule: no claims file, no claims (the first paper's are
    # never run on a file by default)
    f = tmp_path / "one.tex"
    f.write_text("\\begin{align} x &= 1 \\label{eq:system} \\end{align}\n")
    code, err = _check(capsys, str(f))
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "one.tex: no claims file beside it" in err and "dsm init" in err


def test_dsm_check_on_the_full_paper_agrees_with_make_proofs(tmp_path, capsys):
    out = tmp_path / "check.json"
    code, err = _check(capsys, str(SHARED_PAPER), "--out", str(out), "--quiet")
    assert code == 0, err
    doc = json.loads(out.read_text())
    assert doc["totals"]["mismatches"] == []
    assert doc["totals"]["claims"] >= 60


def test_two_processes_give_the_same_verdicts_as_one(results):
    par = {r.claim.id: r for r in run_parallel(load(), _context, workers=2)}
    assert {i: str(r.verdict) for i, r in par.items()} == {i: str(r.verdict) for i, r in results.items()}


def test_claims_read_lazily_by_two_processes_show_the_latex_one_process_shows(results):
    from dsm_symbolic.reading.claimsfile.build import compile_file
    from proofs import CLAIMS_TOML, PAPER_TEX

    ids = ["eq:DF_sign", "eq:DSM_SOL_transfer function", "eq:DSM_SOL_transferfunction_x", "thm1:imag-limit"]
    one = {i: results[i] for i in ids}  # every claim read and decided in this process
    reg2, ctx2 = compile_file(PAPER_TEX, CLAIMS_TOML, lazy=True)
    assert not set(ids) & set(ctx2.latex)  # nothing read yet
    par = {r.claim.id: r for r in run_parallel(reg2, lambda: ctx2, ids=ids, workers=2)}
    assert set(ids) - set(ctx2.latex), "the forked process read none of the claims"
    # (the decisions' own verdicts: the dependency rule sees only ``ids`` in the second run)
    assert {i: str(r.outcome.verdict) for i, r in par.items()} == {i: str(r.outcome.verdict) for i, r in one.items()}
    assert {i: r.paper_latex for i, r in par.items()} == {i: r.paper_latex for i, r in one.items()}
    assert all(r.paper_latex for r in par.values())


def test_merging_registries_keeps_the_given_order_and_refuses_duplicate_or_lost_ids():
    def claim(i):
        return C.Claim(i, "I", "", "", VERIFIED, "", lambda ctx: None)

    a, b = C.Registry(), C.Registry()
    a.add(claim("x"))
    a.add(claim("z"))
    b.add(claim("y"))
    assert [c.id for c in a.merged(b, order=["y", "x"])] == ["y", "x", "z"]
    assert [c.id for c in a.merged(b)] == ["x", "z", "y"]
    with pytest.raises(ValueError, match="'w'"):
        a.merged(b, order=["w"])
    with pytest.raises(ValueError, match="duplicate claim id 'x'"):
        a.merged(a)


def test_the_papers_registry_is_its_claims_file_in_the_files_order():
    import tomllib

    from proofs import CLAIMS_TOML

    reg = load()
    spec = tomllib.loads(CLAIMS_TOML.read_text())
    assert "python" not in spec["paper"] and "python_claims" not in spec["paper"]
    assert len(reg) == 75
    assert {"eq:SMC_SOL_transfer_function", "eq:DF_sign", "table1:ssm-0.01:sigma-hb", "table1:dsm-0.1:x-sim",
            "eq:system", "example:stability", "remark2:hb-polynomial"} <= {c.id for c in reg}
    # three table claims share the prefix table1, each cell with its own dependencies and reason
    assert reg["table1:dsm-0.1:x-hb"].depends_on == ("eq:DSM_magnitude_sigma", "eq:DSM_magnitude_x")
    assert reg["table1:ssm-0.1:x-sim"].depends_on == ()
    assert reg["table1:ssm-0.1:sigma-hb"].reason.startswith("limit/SSM formula")


def test_a_wrong_sign_in_the_final_row_of_theorem_1s_chain_is_refuted_at_that_step(tmp_path):
    (r,) = _run_mutated_claims_file(tmp_path, r"2 \tilde{f}^2 -5 \tilde{f} &> 0",
                                    r"2 \tilde{f}^2 +5 \tilde{f} &> 0", "thm1:inequality")
    assert r.verdict is REFUTED
    assert r.outcome.why.startswith("step 2 of 3") and r.outcome.counterexample


def test_a_wrong_factor_in_theorem_2s_inequality_is_refuted_at_its_first_step(tmp_path):
    (r,) = _run_mutated_claims_file(tmp_path, r"\left|\frac{2  \left(\tilde{f}-1\right)}",
                                    r"\left|\frac{3  \left(\tilde{f}-1\right)}", "thm2:inequality")
    assert r.verdict is REFUTED
    assert r.outcome.why.startswith("step 1 of 2")
