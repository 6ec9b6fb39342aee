"""``dsm hb MODEL.toml`` and ``dsm cycle MODEL.toml``: the harmonic balance or the periodic orbit
of any loop a model file describes (the same analysis as ``dsm analyze``, its one part).

The model file is required; a parameter changes with ``--set NAME=VALUE`` (an exact value
replacing one of the file's ``[values]``).  The first paper's two loops are model files like
any other (``examples/paper_ssm.toml``, ``examples/paper_dsm.toml``)."""

from __future__ import annotations

#: the model file a usage error of ``dsm hb``/``dsm cycle`` names as an example
EXAMPLE_FILE = "examples/paper_dsm.toml"


def add_model_parser(subparsers, part, **kwargs):
    """The parser of ``dsm hb`` or ``dsm cycle`` (``part``), with its model file and ``--set``.

    Long options are not abbreviated (``--h`` is no ``--help``), so that an option these
    commands do not have is a usage error that names it."""
    p = subparsers.add_parser(part, allow_abbrev=False,
                              example=f"dsm {part} {EXAMPLE_FILE} --set K=2", **kwargs)
    what = "harmonic balance" if part == "hb" else "periodic orbit"
    p.add_argument("model", metavar="MODEL.toml",
                   help=f"a model file (see examples/*.toml): the {what} of its loop at its [values]")
    p.add_argument("--set", action="append", default=None, metavar="NAME=VALUE",
                   help="override a parameter value of its [values] (exact); repeatable")
    return p


def run_model(args, part):
    """The ``part`` (``"hb"`` or ``"cycle"``) of ``dsm analyze`` on ``args.model``, printed;
    exit code 1 when ``hb`` finds no solution."""
    import json

    from ..analysis.analyze import analyze, render
    from ..reading.modelfile.read import load_model, parse_overrides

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
