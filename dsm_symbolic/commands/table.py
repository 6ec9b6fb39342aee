"""``dsm table PAPER``: every table of a paper's claims file recomputed, cell by cell."""

from __future__ import annotations

from ._output import emit


def register(subparsers):
    p = subparsers.add_parser(
        "table", help="every table of a paper's claims file recomputed cell by cell",
        description="Recompute every table claim of PAPER's claims file (beside it, or --claims): per "
                    "cell the printed number, the exact HB value or the orbit, the verdict and the "
                    "method.  A paper whose claims file names a client keeps the client's table "
                    "(HB, exact orbit, event-driven simulation and what explains each value the orbit does not "
                    "reproduce; --x0 and --no-search are for it).")
    from ..outputs.paper import add_paper_arguments

    add_paper_arguments(p, required=False, decides=True)
    p.add_argument("--out", default=None, metavar="FILE.json", help="also write the JSON here")
    p.add_argument("--x0", type=float, default=None,
                   help="a client's paper: initial x = z of the simulation column")
    p.add_argument("--no-search", action="store_true",
                   help="a client's paper: skip the search for explanations")
    p.add_argument("--explain", action="store_true",
                   help="a claims-file paper: also the setups that reproduce each refuted simulated cell "
                        "(the search of dsm explain; seconds per cell)")
    p.set_defaults(func=run)
    return p


def run(args) -> int:
    import math

    from ..errors import DsmError, NumericError
    from ..outputs.paper import resolve

    paper = resolve(args, "table")
    if paper.via_client:
        if args.explain:
            raise DsmError("--explain is for a claims file's tables: a client's table searches "
                           "its explanations itself (--no-search skips it)")
        if args.x0 is not None and not (math.isfinite(args.x0) and args.x0 != 0):
            raise NumericError(f"x0={args.x0!r} must be finite and non-zero")
        table = paper.client.need("table")(args.x0, search=not args.no_search)
        payload, text = table.to_json(), table.render_text()
    else:
        if args.x0 is not None or args.no_search:
            raise DsmError("--x0 and --no-search are options of a client's table; "
                           f"{paper.tex} has its tables in {paper.claims}")
        from ..outputs import paper_table
        from ..outputs.progress import bar

        payload = paper_table.compute(paper, progress=bar(args, label="table "), explain=args.explain)
        text = paper_table.render_text(payload)
    if args.out:
        from pathlib import Path

        from ..analysis.orbits._json import dumps

        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(dumps(payload) + "\n")
    emit(args, payload, text)
    return 0
