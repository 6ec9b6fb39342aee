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
                                   "each refuted simulated cell).  Without PAPER: the default client's report.")
    from ..outputs.paper import add_paper_arguments

    add_paper_arguments(p, required=False)
    p.add_argument("--out", default="build/report.html", help="HTML file (default %(default)s)")
    p.add_argument("--md", default=None, metavar="FILE", help="Markdown file (default: beside --out, .md)")
    from ..outputs.options import add_source_arguments

    add_source_arguments(p)
    p.add_argument("--figures", default=None, metavar="DIR",
                   help="figures directory (default: figures/ beside --out; made there if it has none)")
    p.add_argument("--no-figures", action="store_true", help="leave the figures out")
    p.add_argument("--points", type=int, default=25, metavar="N",
                   help="with PAPER: points of each sweep in the figures (default %(default)s)")
    p.add_argument("--table", default=None, metavar="FILE",
                   help="the table as computed by `dsm table --json` (default: results/table.json if it exists, "
                        "else the client's table when available)")
    p.add_argument("--no-table", action="store_true", help="the table from the claims only (no numeric table)")
    p.add_argument("--explain", default="results/explain.json", metavar="FILE",
                   help="hypotheses for the refuted numeric cells, from `dsm explain --all --out FILE` "
                        "(default %(default)s, used if it exists)")
    p.set_defaults(func=run)
    return p


#: the options of the default client's report, which a paper's report (dsm check PAPER --report) has not
CLIENT_ONLY = ("md", "results", "run", "figures", "table", "no_table")


def _of_paper(args):
    """``dsm report PAPER``: ``dsm check PAPER --report OUT`` (its exit code: 1 when a verdict
    differs from its expectation), the claims-file path every paper takes."""
    import argparse

    from ..errors import DsmError
    from . import check

    given = [k for k in CLIENT_ONLY if getattr(args, k)]
    if given:
        raise DsmError(f"--{given[0].replace('_', '-')} is an option of the default client's report; "
                       f"dsm report {args.paper} writes the report as dsm check PAPER --report does")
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


def run(args):
    if getattr(args, "paper", None):
        return _of_paper(args)
    from ..errors import DsmError
    from ..verdicts.client import default_client
    from ..outputs import report
    from ..outputs.figures import read_manifest, write_all
    from ..outputs.progress import bar
    from ..outputs.source import load_for_command

    loaded = load_for_command(args, what="report")
    client = default_client()
    out = Path(args.out)
    figures = []
    if not args.no_figures:
        fig_dir = Path(args.figures) if args.figures else out.parent / "figures"
        figures = read_manifest(fig_dir)
        if figures is None:
            if not (args.quiet or args.json):
                sys.stderr.write(f"dsm report: no figures in {fig_dir}; making them\n")
            figures = write_all(fig_dir, progress=bar(args, label="figures "))
    if args.no_table:
        table = None
    elif args.table:
        p = Path(args.table)
        if not p.exists():
            raise DsmError(f"{p}: no such table file")
        try:
            table = json.loads(p.read_text())
        except json.JSONDecodeError as exc:
            raise DsmError(f"{p}: not JSON ({exc.msg} at line {exc.lineno})") from None
    else:
        try:
            table = client.need("table_data")()
        except Exception as exc:  # noqa: BLE001 - the numeric table is optional in the report
            table = None
            if not (args.quiet or args.json):
                sys.stderr.write(f"dsm report: numeric table not available ({type(exc).__name__}: {exc})\n")
    explain = None
    if args.explain and Path(args.explain).exists():
        try:
            explain = json.loads(Path(args.explain).read_text()).get("explain")
        except (json.JSONDecodeError, AttributeError) as exc:
            raise DsmError(f"{args.explain}: not the JSON of dsm explain ({exc})") from None
        if not (isinstance(explain, dict) and all(isinstance(v, dict) and isinstance(v.get("hypotheses"), list)
                                                  for v in explain.values())):
            raise DsmError(f"{args.explain}: not the JSON of dsm explain (no 'explain' map of cells)")
    layout = client.table_layout() if client.table_layout else None
    html_path, md_path = report.write(loaded.entries, out, out_md=args.md, source=loaded.source,
                                      figures=figures, table=table, layout=layout, table_html=client.table_html,
                                      explain=explain)
    doc = {"html": str(html_path), "md": str(md_path), "source": loaded.source, "claims": len(loaded.entries),
           "figures": [f["id"] for f in figures], "table": table is not None}
    if args.json:
        print(json.dumps(doc, indent=2, sort_keys=True))
    elif not args.quiet:
        print(f"wrote {html_path} and {md_path}: {len(loaded.entries)} claims, {len(figures)} figures"
              + ("" if table is not None else ", the table from the claims only"))
    return 0
