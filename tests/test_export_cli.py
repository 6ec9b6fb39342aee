"""The export commands: ``dsm latex``, ``dsm report``, ``dsm figures`` from the command line;
``--json``/``--quiet``; progress bars; a claim added to a run reaches every output; the report
of an earlier run is in the notation of the paper its JSON names."""

import io
import json
from pathlib import Path

import pytest

from dsm_symbolic import cli
from dsm_symbolic.verdicts.registry import to_json
from dsm_symbolic.outputs import progress
from _samples import sample_results


#: the first paper, whose claims file gives the notation of the sample run's report
FIRST_PAPER = Path(__file__).resolve().parents[1] / "proofs" / "paper" / "paper.tex"


def _run_json(path, results, paper=FIRST_PAPER):
    """The JSON of a run of ``results``, naming ``paper`` (None: naming none)."""
    doc = json.loads(to_json(results))
    if paper is not None:
        doc["paper"] = str(paper)
    path.write_text(json.dumps(doc) + "\n")
    return path


@pytest.fixture
def results_file(tmp_path):
    return _run_json(tmp_path / "proofs.json", sample_results())


def test_dsm_latex_writes_both_files_and_reports_them_as_json(tmp_path, results_file, capsys):
    out = tmp_path / "b" / "derived.tex"
    assert cli.main(["latex", "--results", str(results_file), "--out", str(out), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["out"] == str(out) and doc["standalone"] == str(tmp_path / "b" / "derived-standalone.tex")
    assert doc["claims"] == 7 and doc["displays"] >= 6
    assert out.exists() and (tmp_path / "b" / "derived-standalone.tex").exists()


def test_quiet_commands_print_nothing(tmp_path, results_file, capsys):
    assert cli.main(["latex", "--results", str(results_file), "--out", str(tmp_path / "d.tex"), "--quiet"]) == 0
    assert cli.main(["report", "--results", str(results_file), "--out", str(tmp_path / "r.html"),
                     "--no-figures", "--no-table", "--quiet"]) == 0
    cap = capsys.readouterr()
    assert cap.out == "" and cap.err == ""


def test_dsm_latex_check_reads_every_display_back(tmp_path, results_file, capsys):
    pytest.importorskip("dsm_symbolic.reading.latex", reason="the LaTeX reader is not available")
    code = cli.main(["latex", "--results", str(results_file), "--out", str(tmp_path / "d.tex"), "--check", "--json"])
    doc = json.loads(capsys.readouterr().out)
    assert code == 0, doc["roundtrip"]["failed"]
    assert doc["roundtrip"]["checked"] == doc["displays"]


def test_a_missing_results_file_is_a_one_line_error_with_exit_code_2(tmp_path, capsys):
    code = cli.main(["report", "--results", str(tmp_path / "nope.json"), "--out", str(tmp_path / "r.html")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith("dsm report: error: ") and "nope.json" in err and err.count("\n") == 1


@pytest.mark.parametrize("option, content", [("--table", "{not json"), ("--explain", "[1, 2"),
                                             ("--results", "{\"claims\": ")])
def test_a_json_option_whose_file_is_not_json_is_a_one_line_error(tmp_path, results_file, capsys,
                                                                  option, content):
    bad = tmp_path / "bad.json"
    bad.write_text(content)
    args = {"--results": str(results_file), option: str(bad)}
    argv = ["report", "--out", str(tmp_path / "r.html"), "--no-figures"]
    for k, v in args.items():
        argv += [k, v]
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"dsm report: error: {option} {bad}: not JSON (") and err.count("\n") == 1


def test_dsm_report_writes_html_and_markdown(tmp_path, results_file, capsys):
    out = tmp_path / "r" / "report.html"
    assert cli.main(["report", "--results", str(results_file), "--out", str(out), "--no-figures", "--no-table", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["html"] == str(out) and doc["md"] == str(out.with_suffix(".md"))
    assert "<math" in out.read_text()


def test_dsm_figures_makes_the_chosen_figure(tmp_path, capsys, monkeypatch):
    # a figure the first paper's claims file declares ([[figures]]: its Remark 2 region map)
    assert cli.main(["figures", "proofs/paper/paper.tex", "--out", str(tmp_path), "--only", "fig:remark2_region_map",
                     "--json"]) == 0
    man = json.loads(capsys.readouterr().out)
    assert [m["id"] for m in man] == ["fig:remark2_region_map"]
    assert (tmp_path / "remark2_region_map.png").exists() and (tmp_path / "remark2_region_map.svg").exists()


def test_a_claim_added_to_a_run_appears_in_the_export_and_the_report(tmp_path, capsys):
    res = _run_json(tmp_path / "proofs.json", sample_results(extra=True))
    for args in (["latex", "--results", str(res), "--out", str(tmp_path / "d.tex")],
                 ["report", "--results", str(res), "--out", str(tmp_path / "r.html"), "--no-figures", "--no-table"]):
        assert cli.main(args + ["--quiet"]) == 0
    assert r"\label{sample:extra}" in (tmp_path / "d.tex").read_text()
    page = (tmp_path / "r.html").read_text()
    assert "id='claim-sample:extra'" in page and "<code>sample:extra</code>" in page
    assert "`sample:extra`" in (tmp_path / "r.md").read_text()


def test_the_report_of_a_run_prints_in_the_notation_of_the_paper_the_json_names(tmp_path, capsys):
    import sympy as sp

    doc = json.loads(to_json(sample_results()))
    # a derived side in a name the first paper's claims file spells (omegapS: \omega_{\mathrm{p,S}})
    doc["claims"][0]["derived_expr"] = sp.srepr(sp.Symbol("omegapS", positive=True) + 1)
    doc["claims"][0]["derived_latex"] = None
    for k, paper in enumerate((FIRST_PAPER, None)):
        if paper is None:
            doc.pop("paper")
        else:
            doc["paper"] = str(paper)
        res = tmp_path / f"run{k}.json"
        res.write_text(json.dumps(doc))
        code = cli.main(["report", "--results", str(res), "--out", str(tmp_path / f"r{k}.html"), "--no-figures",
                         "--no-table", "--quiet"])
        if paper is not None:
            assert code == 0
            assert r"\omega_{\mathrm{p,S}}" in (tmp_path / f"r{k}.md").read_text()
        else:  # a run that names no paper has no notation to print in: the paper is asked for
            err = capsys.readouterr().err
            assert code == 2 and err.count("\n") == 1 and "give the paper: dsm report PAPER.tex" in err


def test_dsm_report_without_the_paper_or_a_run_asks_for_the_paper(capsys):
    assert cli.main(["report"]) == 2
    err = capsys.readouterr().err
    assert err == "dsm report: error: give the paper: dsm report PAPER.tex\n"


def test_the_report_of_a_run_takes_the_source_file_its_claims_were_read_from(tmp_path, capsys):
    doc = json.loads(to_json(sample_results()))
    for c in doc["claims"]:
        c["source_file"] = str(FIRST_PAPER)
    res = tmp_path / "run.json"
    res.write_text(json.dumps(doc))
    assert cli.main(["report", "--results", str(res), "--out", str(tmp_path / "r.html"), "--no-figures",
                     "--no-table", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["source"] == str(FIRST_PAPER)
    doc["claims"][0]["source_file"] = str(tmp_path / "gone.tex")
    res.write_text(json.dumps(doc))
    assert cli.main(["report", "--results", str(res), "--out", str(tmp_path / "r.html")]) == 2


class _Tty(io.StringIO):
    def isatty(self):
        return True


class _Args:
    quiet = False
    json = False


def test_the_progress_bar_shows_on_a_terminal_and_erases_itself(monkeypatch):
    monkeypatch.delenv("CI", raising=False)
    s = _Tty()
    show = progress.bar(_Args(), stream=s, label="x ")
    assert show is not None
    show(1, 2, "a")
    assert "[" in s.getvalue() and "1/2" in s.getvalue()
    show(2, 2, "b")
    assert s.getvalue().endswith("\r")


def test_the_progress_bar_stays_quiet_under_ci_a_pipe_quiet_or_json(monkeypatch):
    monkeypatch.setenv("CI", "true")
    assert progress.bar(_Args(), stream=_Tty()) is None
    monkeypatch.delenv("CI")
    assert progress.bar(_Args(), stream=io.StringIO()) is None   # a pipe
    for flag in ("quiet", "json"):
        a = _Args()
        setattr(a, flag, True)
        assert progress.bar(a, stream=_Tty()) is None


def test_the_claims_progress_is_a_line_per_claim_when_asked_and_a_counter_on_a_terminal(monkeypatch):
    monkeypatch.delenv("CI", raising=False)
    asked = _Args()
    asked.progress, asked.json = True, True  # asked for: even with --json, on standard error
    s = io.StringIO()
    show = progress.claims(asked, stream=s)
    show(1, 2, "a", 0.5)
    show(2, 2, "b", 1.25)
    assert s.getvalue() == "[  1/2] a  0.50 s\n[  2/2] b  1.25 s\n"
    t = _Tty()
    show = progress.claims(_Args(), stream=t)
    show(1, 2, "a", 0.5)
    assert "1/2" in t.getvalue() and "\n" not in t.getvalue()
    show(2, 2, "b", 0.5)
    assert t.getvalue().endswith("\r")  # erased at the end
    assert progress.claims(_Args(), stream=io.StringIO()) is None  # a pipe, not asked
