"""The report of a claims-file paper (`dsm check PAPER --report FILE.html`) holds the figures of
`dsm figures PAPER` (embedded, captioned, with their numbers), the recomputed tables of
`dsm table PAPER` and the kernel column; a model without a periodic orbit is said, not a
failure.  One example paper, coarse sweeps: the hysteresis paper has a model with an orbit and
one without."""

import base64
import json
import math
import re
from html import escape as html_escape
from pathlib import Path

import pytest

from dsm_symbolic import cli

ROOT = Path(__file__).resolve().parents[1]
HYST = ROOT / "examples/papers/hysteresis_first_order/paper.tex"
TAU, K, B = 0.01, 1.0, 0.001  # the example values of hysteresis_first_order/claims.toml


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    d = tmp_path_factory.mktemp("report")
    html, run = d / "paper.html", d / "run.json"
    rc = cli.main(["check", str(HYST), "--out", str(run), "--report", str(html), "--report-points", "3",
                   "--quiet"])
    assert rc == 0
    return {"dir": d, "html": html.read_text(), "md": html.with_suffix(".md").read_text(), "run": run,
            "manifest": json.loads((d / "paper-figures" / "figures.json").read_text())}


def _section(html, start, end):
    i = html.index(start)
    return html[i:html.index(end, i)]


def test_every_figure_of_dsm_figures_is_embedded_with_its_caption(report):
    from dsm_symbolic.outputs.paper import Paper
    from dsm_symbolic.outputs.paper_figures import figures

    wanted, _ = figures(Paper(HYST, HYST.parent / "claims.toml"), points=3)
    assert set(wanted) == {"fig:nyquist-hyst", "fig:sweep-hyst-tau", "fig:orbit-hyst", "fig:nyquist-switch_only"}
    html, md = report["html"], report["md"]
    shown = re.findall(r"<figure id='([^']+)'><img alt='[^']*' src='data:image/png;base64,([A-Za-z0-9+/=]+)'>", html)
    assert [fid for fid, _ in shown] == list(wanted)
    for _, data in shown:
        assert base64.b64decode(data)[:8] == b"\x89PNG\r\n\x1a\n"
    by_id = {f["id"]: f for f in report["manifest"]}
    for fid in wanted:
        cap = by_id[fid]["caption"]
        assert cap and html_escape(cap) in html and cap in md
        assert f"Numbers of {fid}" in html and f"Numbers of {fid}" in md
        assert f"]({Path('paper-figures') / Path(by_id[fid]['png']).name})" in md


def test_the_nyquist_numbers_are_the_harmonic_balance_of_the_loop(report):
    # the imaginary balance K/(w (1 + w^2 tau^2)) = pi b/4, solved here by bisection; the
    # amplitude from |G(jw)| |N(a)| = 1 with |N| = 4/(pi a): a = 4 |G(jw)|/pi
    lo, hi = 1.0, 1e4
    for _ in range(200):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if K / (mid * (1 + (mid * TAU) ** 2)) > math.pi * B / 4 else (lo, mid)
    w = (lo + hi) / 2
    a = 4 * K / (w * math.sqrt(1 + (w * TAU) ** 2)) / math.pi
    block = _section(report["html"], "Numbers of fig:nyquist-hyst", "</details>")
    assert f"{w:.6g}" in block and f"{a:.6g}" in block


def test_the_recomputed_table_and_the_kernel_column_are_in_the_report(report, tmp_path):
    from dsm_symbolic.outputs import paper_table
    from dsm_symbolic.outputs.paper import Paper

    html, md = report["html"], report["md"]
    assert "<th>coq</th>" in html and "| coq |" in md
    tables = _section(html, "<h2 id='tables'>", "<h2 id='figures'>")
    # the same cells decided again through `dsm table`'s own path
    doc = paper_table.compute(Paper(HYST, HYST.parent / "claims.toml"))
    cells = [c for t in doc["tables"] for r in t["rows"] for c in r["cells"].values()]
    assert len(cells) == doc["cells"] >= 10
    for c in cells:
        assert c["value"] is not None
        assert f"{c['printed']} / {c['value']:.6g}" in tables
        assert f"{c['printed']} / {c['value']:.6g} {c['verdict']}" in md


def test_a_model_without_an_orbit_is_said_not_a_failure(report):
    html, md = report["html"], report["md"]
    assert "fig:orbit-switch_only" not in html
    note = re.search(r"model switch_only: no orbit figure \([^)]*\)", html)
    assert note and note.group(0) in md
    assert "<figure id='fig:orbit-hyst'>" in html


def test_no_figures_keeps_the_tables(report, tmp_path):
    from dsm_symbolic.outputs.check_report import table_layout, write_check_report
    from dsm_symbolic.outputs.paper import Paper

    paper = Paper(HYST, HYST.parent / "claims.toml")
    out = tmp_path / "bare.html"
    write_check_report(out, report["run"], [], source=str(HYST), layout=table_layout(paper.spec), paper=paper,
                       figures=False)
    html = out.read_text()
    assert "<img" not in html and "--report-no-figures" in html and "<h2 id='tables'>" in html
    assert not (tmp_path / "bare-figures").exists()
    # without a paper (the first paper's report, its client's): neither section is added
    write_check_report(out, report["run"], [], source=str(HYST))
    assert "<h2 id='tables'>" not in out.read_text()


def test_too_few_report_points_is_a_one_line_error(capsys, tmp_path):
    rc = cli.main(["check", str(HYST), "--report", str(tmp_path / "r.html"), "--report-points", "1"])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and err == ["dsm check: error: --report-points 1: a sweep needs at least 2 points"]


def test_a_claims_file_whose_python_is_not_run_still_gets_its_tables(tmp_path, capsys):
    # a claim resting on a Python claim that does not run: the tables and figures are built
    # from the claims file compiled as dsm check compiles it (the Python ids known, not run)
    (tmp_path / "paper.tex").write_text(HYST.read_text())
    text = (HYST.parent / "claims.toml").read_text()
    text = text.replace("[paper]\n", '[paper]\npython = "not_imported_here"\npython_claims = ["thm:x"]\n', 1)
    text = text.replace('id = "tf"\nkind = "transfer_function"\n',
                        'id = "tf"\nkind = "transfer_function"\ndepends_on = ["thm:x"]\n', 1)
    (tmp_path / "claims.toml").write_text(text)
    out = tmp_path / "r.html"
    rc = cli.main(["check", str(tmp_path / "paper.tex"), "--report", str(out), "--report-no-figures", "--quiet"])
    assert rc == 1  # tf is UNDECIDED (it rests on a claim that did not run), not as expected
    html = out.read_text()
    assert "<h2 id='tables'>" in html and "10 cells, 10 as expected" in html
    import sys

    assert "not_imported_here" not in sys.modules
