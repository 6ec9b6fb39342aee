"""``dsm analyze MODEL.toml``: transfer function, stability conditions, harmonic balance and the
exact orbit of a loop described in a model file (:mod:`dsm_symbolic.reading.modelfile.read`)."""

from __future__ import annotations


def register(sub):
    p = sub.add_parser("analyze", help="analyze your own loop from a TOML model file",
                       description=__doc__.splitlines()[0])
    p.add_argument("model", help="a TOML model file (see examples/ and dsm_symbolic/reading/modelfile/read.py)")
    p.add_argument("--set", action="append", default=None, metavar="NAME=VALUE",
                   help="override a parameter value of [values] (exact, e.g. tau=0.1); repeatable")
    p.add_argument("--no-orbit", action="store_true", help="skip the exact periodic orbit")
    p.add_argument("--out", default=None, help="also write the JSON here")
    p.add_argument("--figure", default=None, metavar="OUT.png",
                   help="write the Nyquist plot with the -1/N locus and the orbit here")
    p.set_defaults(func=run)
    return p


def run(args):
    import json
    from pathlib import Path

    from ..analysis.analyze import analyze, render
    from ..reading.modelfile.read import load_model, parse_overrides

    model = load_model(args.model, overrides=parse_overrides(args.set))
    result = analyze(model, orbit=not args.no_orbit)
    if args.figure:
        from ..outputs.nyquist import write_figure

        Path(args.figure).parent.mkdir(parents=True, exist_ok=True)
        write_figure(model, result, args.figure)
    doc = json.dumps(result, indent=2, sort_keys=True, default=str)
    if args.out:
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(doc + "\n")
    if args.json:
        print(doc)
    elif not args.quiet:
        print(render(result))
    return 0
