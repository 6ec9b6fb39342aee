"""``dsm region PAPER.tex``: the rigorous region map of a two-parameter family of the paper.

The predicates and the box come from the ``[[regions]]`` section of the paper's claims file
(``--claims FILE``, else the file beside the paper as ``dsm check`` finds it;
:mod:`dsm_symbolic.reading.claimsfile.regions`), ``--region ID`` naming one of several.
``--domain NAME=LO:HI`` replaces the range of one parameter of the box (exact numbers).
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path


def register(sub):
    p = sub.add_parser("region", help="classify a two-parameter plane of the paper into proved boxes")
    p.add_argument("paper", metavar="PAPER.tex", help="a paper whose claims file has a [[regions]] table")
    p.add_argument("--claims", default=None, metavar="FILE.toml",
                   help="the paper's claims file (default: <stem>.claims.toml or claims.toml beside it)")
    p.add_argument("--region", default=None, metavar="ID", help="the region's id (default: the file's only one)")
    p.add_argument("--depth", type=int, default=None, help="bisection depth (default: the classifier's)")
    p.add_argument("--out", default="results/region_map.json", help="output JSON (default %(default)s)")
    p.add_argument("--domain", action="append", default=None, metavar="NAME=LO:HI",
                   help="the range of one parameter (repeatable; default: the paper's box)")
    p.set_defaults(func=run)
    return p


def _number(text, what):
    import sympy as sp

    from ..errors import DsmError

    try:
        return sp.Rational(text)
    except (TypeError, ValueError):
        raise DsmError(f"--domain {what}: {text!r} is not a number") from None


def _domain(box, specs):
    """The region's box with the ``--domain`` ranges applied (each parameter of the box only)."""
    from ..errors import DsmError
    from ..reading.claimsfile.regions import within_declaration

    by_name = {s.name: s for s in box}
    box = dict(box)
    for spec in specs or ():
        name, sep, rng = spec.partition("=")
        lo, sep2, hi = rng.partition(":")
        if not (sep and sep2):
            raise DsmError(f"--domain={spec!r} must be NAME=LO:HI")
        if name not in by_name:
            raise DsmError(f"--domain={spec!r}: {name!r} is not a parameter of the map "
                           f"({', '.join(sorted(by_name))})")
        lo_v, hi_v = _number(lo, spec), _number(hi, spec)
        if not lo_v < hi_v:
            raise DsmError(f"--domain={spec!r}: the range is empty (LO must be below HI)")
        within_declaration(by_name[name], (lo_v, hi_v), f"--domain={spec!r}")
        box[by_name[name]] = (lo_v, hi_v)
    return box


def paper_region(paper, claims=None, name=None):
    """The :class:`~dsm_symbolic.reading.claimsfile.regions.Region` ``name`` of ``paper``'s
    claims file (found as ``dsm check`` finds it), read in the compiled paper's notation."""
    from ..reading.claimsfile import schema
    from ..reading.claimsfile.build import compile_file
    from ..reading.claimsfile.paper import claims_path
    from ..reading.claimsfile.regions import region_named

    tex, path = claims_path(paper, claims)
    spec = schema.load(path)
    # the paper compiled (no Python it names is imported): its definitions and defined quantities
    _, ctx = compile_file(tex, path, external=spec.python_claims if spec.python else ())
    return region_named(spec, name, ctx.notation)


def run(args):
    from ..errors import DsmError
    from ..decision.prover.region import region_document

    if args.depth is not None and not 1 <= args.depth <= 30:
        raise DsmError(f"--depth={args.depth} must be between 1 and 30")
    region = paper_region(args.paper, args.claims, args.region)
    predicates, box = region.predicates, _domain(region.box, args.domain)
    show = not (args.quiet or args.json or os.environ.get("CI")) and sys.stderr.isatty()

    def report(name, j):
        if not args.quiet and not args.json:
            print(f"{name:12s} true {j.get('true_area', 0):.4f}  false {j.get('false_area', 0):.4f}  "
                  f"undecided {j.get('undecided_area', 0):.4f} (fractions of the box)")

    out = region_document(predicates, box, depth=args.depth, progress=True if show else None, report=report)
    text = json.dumps(out, indent=1, sort_keys=True, default=str)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(text + "\n")
    if args.json:
        print(text)
    return 0
