"""``dsm figures PAPER``: per model of a paper's claims file, the Nyquist plot with the HB
solutions, the HB against each swept parameter and the periodic orbit (PNG, SVG and the
plotted numbers in figures.json); a paper whose claims file names a client with figures
keeps the client's."""

from __future__ import annotations

import json


def register(sub):
    p = sub.add_parser("figures", help="a paper's figures: Nyquist and HB, HB sweeps, the periodic orbit",
                       description="For each model of PAPER's claims file (beside it, or --claims): the "
                                   "Nyquist plot in the convention of the paper's HB equation with the HB "
                                   "solutions marked, the HB frequency and amplitude against each parameter "
                                   "the claims file varies (or --sweep), and the periodic orbit's time series "
                                   "and phase portrait; figures.json holds the plotted numbers.")
    from ..outputs.paper import add_paper_arguments
    from ._output import IdList

    add_paper_arguments(p, required=False)
    p.add_argument("--out", default="build/figures", help="output directory (default %(default)s)")
    p.add_argument("--only", action=IdList, default=None, metavar="ID[,ID...]",
                   help="make only these figure ids (a comma-separated list, or the option repeated; an "
                        "unknown id is an error naming the known ones)")
    p.add_argument("--model", action="append", default=None, metavar="NAME",
                   help="only the figures of this model of the claims file (repeatable)")
    p.add_argument("--sweep", action="append", default=None, metavar="NAME=LO:HI",
                   help="also sweep this parameter over [LO, HI] (exact numbers; repeatable)")
    p.add_argument("--set", action="append", default=None, metavar="NAME=VALUE",
                   help="a parameter's value for the claims file's models (exact number; repeatable): "
                        "for a parameter without an example, or to draw at other values")
    p.add_argument("--points", type=int, default=25, help="points of each sweep (default %(default)s)")
    p.add_argument("--no-orbits", action="store_true", help="sweeps: the HB alone, no orbit per point")
    p.add_argument("--format", action="append", default=None, choices=("png", "svg", "pdf"),
                   help="file formats (repeatable; default png and svg)")
    p.set_defaults(func=run)
    return p


def _registry(args, paper):
    """The figures of ``paper``: those of the client its claims file names, when it has
    figures, or those its claims file declares (``[[figures]]``), or those of the claims file's
    models (every model, or those of ``--model`` or ``--sweep``; for a client's paper,
    ``--model`` chooses its claims file's models instead of the client's figures)."""
    import sys

    from ..errors import DsmError

    if paper.via_client and paper.client.figures is not None and not args.model:
        if args.sweep or args.no_orbits or args.set:
            raise DsmError(f"--sweep, --set and --no-orbits are for a claims file's models: {paper.tex} has its "
                           "client's figures (give --model NAME for the figures of one of its models)")
        return paper.client.figures()
    from ..outputs import paper_figures as PF
    from ..outputs.declared_figures import figures_of
    from ..outputs.unvalued import parse_set

    if args.points < 2:
        raise DsmError(f"--points {args.points}: a sweep needs at least 2 points")
    sweeps = dict(PF.parse_sweep(t) for t in args.sweep or ())
    reg, notes = figures_of(paper, args.model, sweeps, points=args.points, orbits=not args.no_orbits,
                            values=parse_set(args.set))
    if not (args.quiet or args.json) or not reg:
        for n in notes:
            sys.stderr.write(f"dsm figures: {n}\n")
    return reg


def run(args):
    from ..outputs.figures import write_all
    from ..outputs.paper import resolve
    from ..outputs.progress import bar

    paper = resolve(args, "figures")
    formats = tuple(args.format) if args.format else ("png", "svg")
    if "png" not in formats:
        formats = ("png",) + formats  # the report embeds the PNGs
    reg = _registry(args, paper)
    if not reg:  # every figure left out; the notes above say why
        return 2
    manifest = write_all(args.out, only=args.only, formats=formats, progress=bar(args, label="figures "),
                         figures=reg)
    if args.json:
        print(json.dumps(manifest, indent=2, sort_keys=True, default=str))
    elif not args.quiet:
        for f in manifest:
            files = ", ".join(f[k] for k in formats if f.get(k))
            print(f"{f['id']}: {files}")
    return 0
