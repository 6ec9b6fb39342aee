"""``dsm hb MODEL.toml`` and ``dsm cycle MODEL.toml``: the harmonic balance or the periodic orbit
of any loop a model file describes (the same analysis as ``dsm analyze``, its one part).

Without a model file these commands analyse the first paper's loop, chosen with ``--manifold``
and its parameters; with one, those options are refused (they name the paper's parameters, not
the model's: use ``--set NAME=VALUE``)."""

from __future__ import annotations

PAPER_OPTIONS = ("tau", "K", "f", "g", "h", "l")


def add_model_argument(p, what):
    p.add_argument("model", nargs="?", default=None, metavar="MODEL.toml",
                   help=f"a model file: the {what} of its loop (default: the first paper's loop, "
                        "chosen with --manifold and the parameters below)")
    p.add_argument("--set", action="append", default=None, metavar="NAME=VALUE",
                   help="with MODEL.toml: override a parameter value of its [values] (exact); repeatable")


def run_model(args, part):
    """The ``part`` (``"hb"`` or ``"cycle"``) of ``dsm analyze`` on ``args.model``, printed."""
    import json

    from ..analysis.analyze import analyze, render
    from ..errors import DsmError
    from ..reading.modelfile.read import load_model, parse_overrides

    given = [f"--{o}" for o in PAPER_OPTIONS if getattr(args, o, None) is not None]
    if given or args.manifold != "dynamic":
        raise DsmError(f"{given[0] if given else '--manifold'}: an option of the first paper's loop; "
                       f"with {args.model} give the model's values with --set NAME=VALUE")
    model = load_model(args.model, overrides=parse_overrides(args.set))
    result = analyze(model, orbit=part == "cycle")
    doc = {"command": part, "model": result["model"], "convention": result["convention"],
           part: result[part]}
    if part == "cycle" and result.get("cycle_note"):
        doc["cycle_note"] = result["cycle_note"]
    if args.json:
        print(json.dumps(doc, indent=2, sort_keys=True, default=str))
    elif not args.quiet:
        keep = ("  HB:", "    note:", "    closed form", "      w =", "      a =", "  harmonic balance:") \
            if part == "hb" else ("  exact orbit:", "  periodic orbit", "  orbit:")
        lines = render(result).splitlines()
        print("\n".join([lines[0]] + [x for x in lines[1:] if x.startswith(keep)]))
    if part == "hb" and not result["hb"]:
        return 1
    return 0
