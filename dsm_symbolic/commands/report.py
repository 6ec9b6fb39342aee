"""``dsm report``: one static HTML page of the run, and its Markdown twin (make report)."""

from __future__ import annotations

import json
import sys
from pathlib import Path


def register(sub):
    p = sub.add_parser("report", help="static HTML report with verdicts, math, the paper's table and figures (make report)",
                       description="dsm report PAPER.tex [--claims FILE.toml]: decide the paper's claims and write "
                                   "its report, as dsm check PAPER --report FILE does (the recomputed tables, the "
                                   "figures the claims file declares or of each model, the setups that reproduce "
                                   "each refuted simulated cell).  dsm report --results FILE.json: the report of "
                                   "an earlier run (dsm check PAPER --out FILE.json) of the paper that JSON names.")
    from ..outputs.paper import add_paper_arguments

    add_paper_arguments(p, required=False)
    p.add_argument("--out", default="build/report.html", help="HTML file (default %(default)s)")
    p.add_argument("--md", default=None, metavar="FILE", help="Markdown file (default: beside --out, .md)")
    p.add_argument("--results", default=None, metavar="FILE",
                   help="the JSON of an earlier run (dsm check PAPER --out FILE) to report, without deciding "
                        "again; its paper is the one the JSON names (its claims' source_file)")
    p.add_argument("--figures", default=None, metavar="DIR",
                   help="with --results: figures directory (default: figures/ beside --out; the paper's "
                        "figures are drawn there if it has none)")
    p.add_argument("--no-figures", action="store_true", help="leave the figures out")
    p.add_argument("--points", type=int, default=25, metavar="N",
                   help="points of each sweep in the figures (default %(default)s)")
    p.add_argument("--table", default=None, metavar="FILE",
                   help="with --results: the table as computed by `dsm table PAPER --json` (default: the "
                        "paper's tables recomputed from the run)")
    p.add_argument("--no-table", action="store_true", help="with --results: the table from the claims only")
    p.add_argument("--explain", default="results/explain.json", metavar="FILE",
                   help="hypotheses for the refuted numeric cells, from `dsm explain --all --out FILE` "
                        "(default %(default)s, used if it exists)")
    p.set_defaults(func=run)
    return p


#: the options of the report of an earlier run (``--results``), which a paper's report (dsm
#: check PAPER --report) has not
RESULTS_ONLY = ("md", "results", "figures", "table", "no_table")


def _of_paper(args):
    """``dsm report PAPER``: ``dsm check PAPER --report OUT`` (its exit code: 1 when a verdict
    differs from its expectation), the claims-file path every paper takes."""
    import argparse

    from ..errors import DsmError
    from . import check

    given = [k for k in RESULTS_ONLY if getattr(args, k)]
    if given:
        raise DsmError(f"--{given[0].replace('_', '-')} is an option of the report of an earlier run "
                       f"(dsm report --results FILE, without PAPER); dsm report {args.paper} writes the "
                       "report as dsm check PAPER --report does")
    argv = [args.paper, "--report", args.out, "--report-points", str(args.points)]
    for flag, on in (("--claims", args.claims), ("--allow-python", args.allow_python),
                     ("--report-no-figures", args.no_figures), ("--quiet", args.quiet or args.json)):
        if on:
            argv += [flag] + ([on] if isinstance(on, str) else [])
    parser = argparse.ArgumentParser(prog="dsm report")
    p = check.register(parser.add_subparsers())
    p.add_argument("--json", action="store_true")
    p.add_argument("--quiet", action="store_true")
    inner = parser.parse_args(["check"] + argv)
    return check.run(inner)


def _results_paper(args, doc):
    """The :class:`~dsm_symbolic.outputs.paper.Paper` the run's JSON names (found as dsm check
    finds it, ``--claims`` too); a one-line error when it names none or the file is gone."""
    from ..errors import DsmError
    from ..outputs.paper import of_claims
    from ..outputs.source import paper_of_results
    from ..reading.claimsfile.paper import for_paper

    tex = paper_of_results(doc)
    if tex is None:
        raise DsmError(f"--results {args.results}: the JSON names no paper (no source_file of its claims); "
                       "give the paper: dsm report PAPER.tex")
    if not tex.is_file():
        raise DsmError(f"--results {args.results}: its paper {tex} is no file here; give the paper: dsm report PAPER.tex")
    if args.claims and not Path(args.claims).is_file():
        raise DsmError(f"--claims {args.claims}: no such file")
    return of_claims(for_paper(tex, args.claims, allow_python=args.allow_python))


def _figures(args, paper, out):
    """``(manifest, notes)`` of the report's figures: those already in ``--figures DIR`` (or
    figures/ beside ``out``), else the paper's, drawn there."""
    from ..outputs.figures import read_manifest, write_all
    from ..outputs.progress import bar
    from ..outputs.report_paper import report_figures

    if args.no_figures:
        return [], ["Figures left out (--no-figures)."]
    fig_dir = Path(args.figures) if args.figures else out.parent / "figures"
    figures = read_manifest(fig_dir)
    if figures is not None:
        return figures, []
    if not (args.quiet or args.json):
        sys.stderr.write(f"dsm report: no figures in {fig_dir}; drawing those of {paper.tex}\n")
    progress = bar(args, label="figures ")
    if paper.via_client and paper.client.figures is not None:
        return write_all(fig_dir, figures=paper.client.figures(), progress=progress), []
    return report_figures(paper, fig_dir, points=args.points, progress=progress)


def _explain(args):
    """The hypotheses of ``--explain FILE`` (``None`` when the file is absent)."""
    from ..errors import DsmError

    from ..outputs.source import read_json

    if not (args.explain and Path(args.explain).exists()):
        return None
    doc = read_json(args.explain, "--explain")
    explain = doc.get("explain") if isinstance(doc, dict) else None
    if not (isinstance(explain, dict) and all(isinstance(v, dict) and isinstance(v.get("hypotheses"), list)
                                              for v in explain.values())):
        raise DsmError(f"{args.explain}: not the JSON of dsm explain (no 'explain' map of cells)")
    return explain


def _tables(args, paper, entries):
    """``(table, layout, table_html, sections)`` of the report: ``--table FILE`` or the
    client's computed table, and the paper's tables recomputed from the run's entries."""
    from ..outputs.check_report import table_layout
    from ..outputs.source import read_json

    client = paper.client
    if paper.via_client:
        layout = client.table_layout() if client.table_layout else None
        table = None if args.no_table else (read_json(args.table, "--table") if args.table else
                                            client.table_data() if client.table_data else None)
        return table, layout, client.table_html, []
    from ..outputs.paper_table import from_entries, with_numbers
    from ..outputs.report_paper import tables_html, tables_markdown

    table = read_json(args.table, "--table") if args.table and not args.no_table else None
    doc = None if args.no_table else with_numbers(from_entries(paper.tex, paper.claims, paper.spec, entries),
                                                  paper.compiled()[1], paper.spec)
    sections = [] if doc is None else [(tables_html(doc), tables_markdown(doc))]
    return table, table_layout(paper.spec), None, sections


def _of_results(args):
    """``dsm report --results FILE``: the report of an earlier run, in the notation of the
    paper its JSON names, with that paper's tables and figures; nothing is decided again."""
    from ..errors import DsmError
    from ..outputs import report
    from ..outputs.source import entries_from_json, read_results

    if args.points < 2:
        raise DsmError(f"--points {args.points}: a sweep needs at least 2 points")
    doc = read_results(args.results)
    paper = _results_paper(args, doc)
    entries = entries_from_json(doc)
    out = Path(args.out)
    table, layout, table_html, sections = _tables(args, paper, entries)
    figures, notes = _figures(args, paper, out)
    html_path, md_path = report.write(entries, out, out_md=args.md, source=str(paper.tex), figures=figures,
                                      table=table, layout=layout, table_html=table_html, explain=_explain(args),
                                      notes=notes, numbers=True, sections=sections, names=paper.latex_names())
    return html_path, md_path, paper, entries, figures, table


def run(args):
    if getattr(args, "paper", None):
        return _of_paper(args)
    from ..errors import DsmError

    if not args.results:
        raise DsmError("give the paper: dsm report PAPER.tex")
    html_path, md_path, paper, entries, figures, table = _of_results(args)
    doc = {"html": str(html_path), "md": str(md_path), "source": str(paper.tex), "results": str(args.results),
           "claims": len(entries), "figures": [f["id"] for f in figures], "table": table is not None}
    if args.json:
        print(json.dumps(doc, indent=2, sort_keys=True))
    elif not args.quiet:
        print(f"wrote {html_path} and {md_path}: {len(entries)} claims of {paper.tex}, {len(figures)} figures")
    return 0
