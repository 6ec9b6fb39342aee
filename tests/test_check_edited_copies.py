"""``dsm check COPY.tex`` reads every claim from the copy it is given.

Each case edits a copy of a paper (the first paper, or an example paper with its claims file)
and checks one claim of it (``--label``): a false edit must move the claim's decision away from
VERIFIED (to REFUTED where the claim is located by its label, so that the edited text is what
is decided), an equivalent rewrite must keep it VERIFIED, and the JSON must name the copy as the
claim's ``source_file`` and show the edited LaTeX.  With ``--label`` only the named claim runs,
so the dependency rule (which needs the claims it rests on) is left out of the comparison: the
assertions read the claim's own ``decision``.
"""

import json
import shutil
from pathlib import Path

import pytest

from dsm_symbolic.cli import main

ROOT = Path(__file__).resolve().parents[1]
FIRST = ROOT / "proofs" / "paper"
PAPERS = ROOT / "examples" / "papers"

#: (paper directory, claim id, printed text, replacement), false edits: each claim is VERIFIED
#: on the paper as shipped (test_unedited_copies_decide_the_claims_verified)
FALSE = {
    "first/transfer function sign": (FIRST, "eq:SMC_SOL_transfer_function",
                                     r"G_{\mathrm{S}}(s) &= -\frac{K}", r"G_{\mathrm{S}}(s) &= \frac{K}"),
    "first/hb frequency": (FIRST, "eq:SMC_periodic_frequency",
                           r"&=\frac{1}{\tau} .\label{eq:SMC_periodic_frequency}",
                           r"&=\frac{2}{\tau} .\label{eq:SMC_periodic_frequency}"),
    "first/hb amplitude factor": (FIRST, "eq:SMC_Amp_sigma", r"\left| - \frac{2 K \tau} {\pi}\right|",
                                  r"\left| - \frac{3 K \tau} {\pi}\right|"),
    "first/chain step": (FIRST, "thm1:inequality", r"&\Leftrightarrow& 2 \tilde{f}^2 -5 \tilde{f} &> 0,",
                         r"&\Leftrightarrow& 2 \tilde{f}^2 +5 \tilde{f} &> 0,"),
    "first/inequality factor": (FIRST, "eqn:lars_inequality", r"&> 2 (1-\tilde{f})\label",
                                r"&> 4 (1-\tilde{f})\label"),
    "first/table cell": (FIRST, "table1:ssm-0.1:sigma-hb", r"SSM, $\tau = \SI{0.1}{s}$ & $0.0637$",
                         r"SSM, $\tau = \SI{0.1}{s}$ & $0.0737$"),
    "first/python claim (plant)": (FIRST, "eq:system", r"\dot x (t) &= u(t)", r"\dot x (t) &= 2 u(t)"),
    "third order/transfer function": (PAPERS / "smc_third_order", "tf", r"\frac{K}{s(\tau s + 1)^3}",
                                      r"\frac{K}{s(\tau s + 1)^2}"),
    "third order/hb frequency": (PAPERS / "smc_third_order", "frequency", r"\frac{1}{\sqrt{3}\,\tau}",
                                 r"\frac{1}{\sqrt{2}\,\tau}"),
    "third order/chain step": (PAPERS / "smc_third_order", "imag-part", r"= \omega - 3\omega^3\tau^2 =",
                               r"= \omega - 2\omega^3\tau^2 ="),
    "third order/table cell": (PAPERS / "smc_third_order", "table:tau=0.01:omega-hb", "0.01 & 57.74",
                               "0.01 & 58.74"),
    "super twisting/transfer function": (PAPERS / "super_twisting", "tf", r"\frac{1}{s(\mu s + 1)^2}",
                                         r"\frac{1}{s(\mu s - 1)^2}"),
    "super twisting/hb frequency": (PAPERS / "super_twisting", "sta-frequency",
                                    r"\frac{\gamma k_1}{\mu\sqrt{\gamma^2 k_1^2 + 16 k_2/\pi}}",
                                    r"\frac{\gamma k_1}{\mu\sqrt{\gamma^2 k_1^2 + 8 k_2/\pi}}"),
    "super twisting/hb amplitude": (PAPERS / "super_twisting", "smc-amplitude",
                                    r"\hat\sigma_{\mathrm{S}} = \frac{2M\mu}{\pi}",
                                    r"\hat\sigma_{\mathrm{S}} = \frac{4M\mu}{\pi}"),
    "super twisting/table cell": (PAPERS / "super_twisting", "table:sta:mu=0.01:sigma-hb",
                                  "57.63 & 0.0006314", "57.63 & 0.0006414"),
    "servo/transfer function": (PAPERS / "servo_relay", "tf", r"\frac{k}{s(Ts + 1)(\mu s + 1)}",
                                r"\frac{k}{s(Ts + 1)(\mu s - 1)}"),
    "servo/frequency response": (PAPERS / "servo_relay", "imag-part", r"= -\frac{k(1 - \omega^2 T\mu)}",
                                 r"= -\frac{k(1 + \omega^2 T\mu)}"),
    "servo/hb frequency": (PAPERS / "servo_relay", "relay-frequency", r"\omega^\star = \frac{1}{\sqrt{T\mu}}",
                           r"\omega^\star = \frac{1}{\sqrt{2T\mu}}"),
    "servo/hb amplitude": (PAPERS / "servo_relay", "relay-amplitude", r"A^\star = \frac{4kMT\mu}{\pi(T + \mu)}",
                           r"A^\star = \frac{2kMT\mu}{\pi(T + \mu)}"),
    "servo/quintic": (PAPERS / "servo_relay", "quintic", r"+ \pi b\,\omega_{\mathrm{h}} = 4kM",
                      r"+ \pi b\,\omega_{\mathrm{h}} = 2kM"),
    "servo/hysteresis amplitude": (PAPERS / "servo_relay", "hysteresis-amplitude",
                                   r"A_{\mathrm{h}} = \frac{4M}{\pi}", r"A_{\mathrm{h}} = \frac{2M}{\pi}"),
    "servo/table cell": (PAPERS / "servo_relay", "table:mu=0.01:Ah-hb", r"\num{1.841e-2}", r"\num{1.851e-2}"),
    "hysteresis/hb amplitude": (PAPERS / "hysteresis_first_order", "amplitude",
                                r"\hat\sigma = b\sqrt{1 + \omega_p^2\tau^2}",
                                r"\hat\sigma = 2b\sqrt{1 + \omega_p^2\tau^2}"),
    "hysteresis/hb frequency": (PAPERS / "hysteresis_first_order", "switch-alone",
                                r"\omega_0 = \frac{4K}{\pi b}", r"\omega_0 = \frac{2K}{\pi b}"),
    "hysteresis/identity": (PAPERS / "hysteresis_first_order", "scaled-amplitude",
                            r"= b\sqrt{1 + \tilde\omega_p^2}", r"= b\sqrt{1 + 2\tilde\omega_p^2}"),
    "hysteresis/table cell": (PAPERS / "hysteresis_first_order", "table:tau=0.01:omega0",
                              "0.002345 & 1273", "0.002345 & 1373"),
}

#: equivalent rewrites of the printed text: the claim stays VERIFIED
REWRITES = {
    "first/hb frequency as a power": (FIRST, "eq:SMC_periodic_frequency",
                                      r"&=\frac{1}{\tau} .\label{eq:SMC_periodic_frequency}",
                                      r"&=\tau^{-1} .\label{eq:SMC_periodic_frequency}"),
    "first/transfer function, factors reordered": (FIRST, "eq:SMC_SOL_transfer_function",
                                                   r"-\frac{K}{s {\left(s^2 \tau^2 +2 s \tau +1\right)}}",
                                                   r"-\frac{K}{{\left(1 + 2 \tau s + \tau^2 s^2\right)} s}"),
    "first/chain step, factors reordered": (FIRST, "thm1:inequality",
                                            r"&< \frac{2 K \tau}{\pi}\\", r"&< \frac{2 \tau K}{\pi}\\"),
    "first/inequality, sides expanded": (FIRST, "eqn:lars_inequality", r"&> 2 (1-\tilde{f})\label",
                                         r"&> 2 - 2\tilde{f}\label"),
    "third order/transfer function, factors reordered": (PAPERS / "smc_third_order", "tf",
                                                         r"\frac{K}{s(\tau s + 1)^3}", r"\frac{K}{(1 + \tau s)^3 s}"),
    "third order/hb frequency as a power": (PAPERS / "smc_third_order", "frequency",
                                            r"\frac{1}{\sqrt{3}\,\tau}", r"3^{-1/2}\tau^{-1}"),
    "super twisting/hb amplitude, factors reordered": (PAPERS / "super_twisting", "smc-amplitude",
                                                       r"\frac{2M\mu}{\pi}", r"\frac{2\mu M}{\pi}"),
    "servo/hb amplitude, factors reordered": (PAPERS / "servo_relay", "relay-amplitude",
                                              r"\frac{4kMT\mu}{\pi(T + \mu)}", r"\frac{4MkT\mu}{\pi(\mu + T)}"),
    "servo/hysteresis amplitude, modulus moved": (PAPERS / "servo_relay", "hysteresis-amplitude",
                                                  r"\frac{4M}{\pi}\left|W(j\omega_{\mathrm{h}})\right|",
                                                  r"\frac{4M\left|W(\mathrm{j}\omega_{\mathrm{h}})\right|}{\pi}"),
    "hysteresis/hb amplitude, factors reordered": (PAPERS / "hysteresis_first_order", "amplitude",
                                                   r"\hat\sigma = b\sqrt{1 + \omega_p^2\tau^2}",
                                                   r"\hat\sigma = \sqrt{\tau^2\omega_p^2 + 1}\, b"),
}


def _copy(tmp_path, paper_dir, old=None, new=None, *, claims_beside):
    """A copy of ``paper_dir/paper.tex`` in ``tmp_path`` with ``old`` (once) replaced by ``new``,
    and its claims file beside it if ``claims_beside``."""
    text = (paper_dir / "paper.tex").read_text()
    if old is not None:
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    tex = tmp_path / "paper.tex"
    tex.write_text(text)
    if claims_beside:
        shutil.copy(paper_dir / "claims.toml", tmp_path / "claims.toml")
    return tex


def _check(capsys, tex, *args):
    """``dsm check TEX ARGS --json`` in this process: (exit code, JSON or None, stderr)."""
    code = main(["check", str(tex), "--json", "--workers", "1", *args])
    out, err = capsys.readouterr()
    return code, (json.loads(out) if out.strip() else None), err


def _bare(latex):
    return "".join(latex.split())


def _one(capsys, tmp_path, case, edit=True, **how):
    paper_dir, cid, old, new = case
    tex = _copy(tmp_path, paper_dir, *((old, new) if edit else ()),
                claims_beside=how.get("claims_beside", True))
    code, doc, err = _check(capsys, tex, "--label", cid, *how.get("args", ()))
    assert doc is not None, err
    (claim,) = [c for c in doc["claims"] if c["id"] == cid]
    assert claim["source_file"] == str(tex)
    if edit and claim["label"]:  # the edited text is what was read (spacing aside)
        assert _bare(new.split("\\label")[0]) in _bare(claim["paper_latex"]), claim["paper_latex"]
    return code, claim


@pytest.mark.parametrize("name", sorted(FALSE))
def test_a_false_edit_of_a_copy_is_refuted(name, capsys, tmp_path):
    code, claim = _one(capsys, tmp_path, FALSE[name])
    assert claim["decision"] == "REFUTED" and claim["verdict"] == "REFUTED", claim["why"]
    assert code == 1  # it was expected VERIFIED


@pytest.mark.parametrize("name", sorted(REWRITES))
def test_an_equivalent_rewrite_in_a_copy_stays_verified(name, capsys, tmp_path):
    _, claim = _one(capsys, tmp_path, REWRITES[name])
    assert claim["decision"] == "VERIFIED", claim["why"]


def test_unedited_copies_decide_the_claims_verified(capsys, tmp_path):
    """The false edits start from claims the shipped papers state correctly."""
    for k, name in enumerate(sorted(FALSE)):
        d = tmp_path / str(k)
        d.mkdir()
        _, claim = _one(capsys, d, FALSE[name], edit=False)
        assert claim["decision"] == "VERIFIED", (name, claim["why"])


@pytest.mark.parametrize("how", [{"claims_beside": True}, {"args": ("--claims", str(FIRST / "claims.toml"))}],
                         ids=["claims file copied beside", "--claims the shipped file"])
def test_the_first_papers_claims_file_runs_beside_a_copy(how, capsys, tmp_path):
    """A copy of the claims file rests on the paper's Python claims, which complete it."""
    code, claim = _one(capsys, tmp_path, FALSE["first/hb frequency"], **{"claims_beside": False, **how})
    # (no claims file beside a copy and none given: nothing to check, see test_proofs.py)
    assert claim["decision"] == "REFUTED" and code == 1
    if how.get("claims_beside"):  # the copied file's claims run with the Python claims they rest on
        _, doc, _ = _check(capsys, tmp_path / "paper.tex", "--label", "eq:SMC_control_law",
                           "--label", "eq:system")
        assert {c["id"]: c["decision"] for c in doc["claims"]} == {"eq:SMC_control_law": "VERIFIED",
                                                                  "eq:system": "VERIFIED"}


def test_an_edit_that_unlocates_a_claim_is_named_never_read_elsewhere(capsys, tmp_path):
    # example:g is found by its own printed text ('g = 0.98 f = 39.6'): edited, it is not in the copy
    tex = _copy(tmp_path, FIRST, r"g = 0.98 f = 39.6", r"g = 0.98 f = 38.6", claims_beside=True)
    code, doc, err = _check(capsys, tex, "--label", "example:g")
    # the claims file is compiled against the copy as any paper's: each claim that reads the
    # edited text (example:g, and example:stability through its readings of g) is one line
    # naming the copy, then their count; nothing is decided
    lines = err.strip().splitlines()
    assert code == 2 and doc is None and "Traceback" not in err
    assert any("example:g" in l for l in lines) and all(str(tex) in l for l in lines[:-1])
    assert lines[-1] == f"dsm check: {len(lines) - 1} refusals"


def test_every_claim_of_a_copy_is_read_from_the_copy(capsys, tmp_path):
    """The whole first paper, on a copy with a false frequency: every result names the copy and
    the frequency is refuted; with a phrase a claim is found after edited away as well, the
    claims file (the shipped one, compiled as any paper's) names that claim and the phrase in
    one line, exit code 2, and nothing is decided from the shipped paper."""
    text = (FIRST / "paper.tex").read_text()
    old, new = FALSE["first/hb frequency"][2:]
    tex = tmp_path / "paper.tex"
    tex.write_text(text.replace(old, new))
    code, doc, _ = _check(capsys, tex, "--claims", str(FIRST / "claims.toml"))
    assert code == 1
    by_id = {c["id"]: c for c in doc["claims"]}
    assert {c["source_file"] for c in doc["claims"]} == {str(tex)}
    assert len(by_id) == 75
    assert by_id["eq:SMC_periodic_frequency"]["decision"] == "REFUTED"
    assert r"\frac{2}{\tau}" in by_id["eq:SMC_periodic_frequency"]["paper_latex"]
    tex.write_text(text.replace(old, new).replace("into the real part of the limit", "into the limit's real part"))
    code, doc, err = _check(capsys, tex, "--claims", str(FIRST / "claims.toml"))
    assert code == 2 and doc is None and len(err.strip().splitlines()) == 1
    assert "thm1:real-limit" in err and "into the real part of the limit" in err and str(tex) in err


def test_a_copied_claims_file_names_a_claim_the_copy_does_not_hold(capsys, tmp_path):
    """Beside a copy, a copy of the claims file is the user's: read eagerly, a claim it cannot
    locate is one line naming it, exit code 2."""
    tex = _copy(tmp_path, FIRST, "into the real part of the limit", "into the limit's real part",
                claims_beside=True)
    code, doc, err = _check(capsys, tex, "--label", "eq:SMC_periodic_frequency")
    assert code == 2 and doc is None and len(err.strip().splitlines()) == 1
    assert "thm1:real-limit" in err and "into the real part of the limit" in err
