"""``dsm latex``: displays in the paper's notation, labels, verdicts, the standalone file, the round trip."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp

from proofs import symbols as S
from dsm_symbolic.outputs import latex as L
from dsm_symbolic.outputs.printing import escape_text, paper_latex
from _samples import sample_results
from dsm_symbolic.outputs.source import entries_from_results


@pytest.fixture(scope="module")
def entries():
    return entries_from_results(sample_results(extra=True))


#: a paper's own spellings of its names (as its claims file's ``latex`` gives them to the printer)
NAMES = {"G_S": r"G_{\mathrm{S}}", "sigmahat_S": r"\hat{\sigma}_{\mathrm{S}}", "omega_pS": r"\omega_{\mathrm{p,S}}"}


def test_the_paper_macros_print_re_im_sign_and_the_imaginary_unit():
    w = S.omega
    assert paper_latex(sp.re(sp.Function("G_S")(sp.I * w)), NAMES) == r"\Real\lbrace G_{\mathrm{S}}\left(\imag \omega\right) \rbrace"
    assert paper_latex(sp.im(S.s)) == r"\Imag\lbrace s \rbrace"
    assert paper_latex(S.K * sp.sign(S.x)) == r"K \sign\left(x\right)"


def test_symbols_print_in_the_paper_notation():
    assert paper_latex(S.ftilde + S.gtilde) == r"\tilde{f} + \tilde{g}"
    assert paper_latex(sp.Symbol("sigmahat_S"), NAMES) == r"\hat{\sigma}_{\mathrm{S}}"
    assert paper_latex(sp.Symbol("omega_pS"), NAMES) == r"\omega_{\mathrm{p,S}}"
    assert paper_latex(sp.Matrix([[1, S.tau]])) == r"\begin{pmatrix}1 & \tau\end{pmatrix}"


def test_without_a_paper_the_printer_knows_the_library_names_alone():
    # no paper's spellings are looked up anywhere: a name the library does not know prints as
    # SymPy prints it, and the library's own (u_HB) as the library spells it
    assert paper_latex(sp.Symbol("omega_pS")) == r"\omega_{pS}"
    assert paper_latex(sp.Symbol("u_HB")) == r"u_{\mathrm{HB}}"


def test_the_first_paper_spells_its_names_through_its_claims_file():
    from dsm_symbolic.outputs.paper import of_claims
    from dsm_symbolic.reading.claimsfile.paper import for_paper

    root = Path(__file__).resolve().parents[1] / "proofs" / "paper"
    names = of_claims(for_paper(root / "paper.tex")).latex_names()
    assert paper_latex(sp.Symbol("omegapS"), names) == r"\omega_{\mathrm{p,S}}"
    assert paper_latex(sp.Symbol("omegapS")) != r"\omega_{\mathrm{p,S}}"


def test_text_is_escaped_for_latex():
    assert escape_text("a_b & 50% {x} ~ ^") == r"a\_b \& 50\% \{x\} \textasciitilde{} \textasciicircum{}"
    assert escape_text("σ ≤ 1") == r"\ensuremath{\sigma} \ensuremath{\le} 1"


def test_every_exported_expression_is_a_display_with_the_paper_label_or_the_claim_id(entries):
    text = L.body(entries)
    shown = dict(L.displays_in(text))
    exports = L.exported_expressions(entries)
    assert exports, "the sample exports expressions"
    for x in exports:
        assert shown.get(x.label) == x.latex, x.label
    labels = {x.label for x in exports}
    assert "eq:SMC_SOL_transfer_function" in labels            # the paper's label
    assert "sample:refuted" in labels                           # a claim id (no label)
    assert "eq:SMC_transfer_function_real_wp:corrected" in labels
    assert len(labels) == len(exports), "labels are unique"


def test_verdicts_stand_beside_the_claims_that_are_not_verified_and_errata_carry_their_correction(entries):
    text = L.body(entries)
    blocks = re.split(r"\n(?=\\paragraph\{)", text)
    by_id = {}
    for b in blocks:
        m = re.search(r"\\dsmid\{([^}]*)\}", b)
        if m:
            by_id[m.group(1).replace("\\_", "_")] = b
    for e in entries:
        b = by_id[e.id]
        if e.verdict == "VERIFIED":
            assert "\\dsmverdict" not in b.split("\n")[0], e.id
        else:
            assert f"\\dsmverdict{{{escape_text(e.verdict)}}}" in b, e.id
    erratum = by_id["eq:SMC_transfer_function_real_wp"]
    assert "Corrected form" in erratum and "\\label{eq:SMC_transfer_function_real_wp:corrected}" in erratum
    assert "Counterexample" in by_id["sample:refuted"]


def test_the_body_defines_the_paper_macros_so_it_can_be_input_anywhere(entries):
    text = L.body(entries)
    for macro in (r"\Real", r"\Imag", r"\imag", r"\sign"):
        assert f"\\providecommand{{{macro}}}" in text


def _pdflatex():
    exe = shutil.which("pdflatex")
    if exe is None:
        # CI installs texlive (.ci/run); say loudly where it could not.
        msg = "SKIPPED LOUDLY: pdflatex is not installed (apt-get install texlive-latex-base texlive-latex-recommended)"
        sys.stderr.write(msg + "\n")
        pytest.skip(msg)
    return exe


def test_the_standalone_file_compiles_with_pdflatex(entries, tmp_path):
    exe = _pdflatex()
    out, standalone = L.write(entries, tmp_path / "derived.tex")
    proc = subprocess.run([exe, "-interaction=nonstopmode", "-halt-on-error", standalone.name],
                          cwd=tmp_path, capture_output=True, text=True, timeout=120)
    errors = [ln for ln in proc.stdout.splitlines() if ln.startswith("!")]
    assert proc.returncode == 0, errors or proc.stdout[-2000:]
    assert (tmp_path / "derived-standalone.pdf").stat().st_size > 1000


def test_the_body_compiles_when_input_into_a_document_that_defines_the_macros_itself(entries, tmp_path):
    exe = _pdflatex()
    L.write(entries, tmp_path / "derived.tex")
    host = (r"\documentclass{article}\usepackage{amsmath}\usepackage{graphicx}"
            r"\DeclareMathOperator{\Real}{Re}\DeclareMathOperator{\Imag}{Im}\DeclareMathOperator{\imag}{i}"
            r"\DeclareMathOperator{\sign}{sign}\begin{document}\input{derived}\end{document}")
    (tmp_path / "host.tex").write_text(host)
    proc = subprocess.run([exe, "-interaction=nonstopmode", "-halt-on-error", "host.tex"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, [ln for ln in proc.stdout.splitlines() if ln.startswith("!")]


def _reader():
    try:
        from dsm_symbolic.reading.latex.convert import parse_math
    except ImportError as exc:
        msg = f"SKIPPED LOUDLY: the LaTeX reader is not available: {exc}"
        sys.stderr.write(msg + "\n")
        pytest.skip(msg)
    return parse_math


def test_every_exported_expression_reads_back_as_the_derived_expression(entries):
    parse = _reader()
    trips = L.roundtrip(L.exported_expressions(entries), parse)
    bad = [(t.item.label, t.item.latex, t.reason) for t in trips if not t.ok]
    assert not bad
    assert len(trips) == len(L.exported_expressions(entries))


def test_the_displays_in_the_written_file_read_back_as_well(entries, tmp_path):
    parse = _reader()
    out, _ = L.write(entries, tmp_path / "derived.tex")
    objs = {x.label: x.obj for x in L.exported_expressions(entries)}
    shown = L.displays_in(out.read_text())
    assert {lab for lab, _ in shown} == set(objs)
    for label, math in shown:
        ok, why = L.same(parse(math), objs[label])
        assert ok, (label, why)


def test_the_comparison_of_the_round_trip_notices_a_changed_expression():
    ok, _ = L.same(S.K * S.tau / 2, S.K * S.tau / 3)
    assert not ok
    ok, _ = L.same(sp.Lt(S.ftilde, 0), sp.Gt(0, S.ftilde))
    assert ok
    ok, _ = L.same(sp.Lt(S.ftilde, 0), sp.Le(S.ftilde, 0))
    assert not ok
    ok, _ = L.same(sp.Matrix([[1, S.tau]]), sp.Matrix([[1, 2 * S.tau]]))
    assert not ok
    ok, _ = L.same(sp.Symbol("tau"), S.tau)   # the reader's plain symbol is the canonical one
    assert ok
