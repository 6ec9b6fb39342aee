"""``dsm region``: Remark 2 at finite alpha, the rigorous region map of the (f~, alpha) plane."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path


def register(sub):
    p = sub.add_parser("region", help="classify the (f~, alpha) plane of Remark 2 into proved boxes")
    p.add_argument("--depth", type=int, default=None, help="bisection depth (default: the classifier's)")
    p.add_argument("--out", default="results/region_map.json", help="output JSON (default %(default)s)")
    p.add_argument("--f-min", default="-50", help="left end of f~ (default %(default)s)")
    p.set_defaults(func=run)
    return p


def run(args):
    import sympy as sp

    from ..errors import DsmError

    try:
        fmin = sp.Rational(args.f_min)
    except (TypeError, ValueError):
        raise DsmError(f"--f-min={args.f_min!r} is not a number") from None
    if not fmin < 0:
        raise DsmError(f"--f-min={args.f_min!r} must be negative")
    if args.depth is not None and not 1 <= args.depth <= 30:
        raise DsmError(f"--depth={args.depth} must be between 1 and 30")
    show = not (args.quiet or args.json or os.environ.get("CI")) and sys.stderr.isatty()

    def report(name, j):
        if not args.quiet and not args.json:
            print(f"{name:12s} true {j.get('true_area', 0):.4f}  false {j.get('false_area', 0):.4f}  "
                  f"undecided {j.get('undecided_area', 0):.4f} (fractions of the box)")

    from ..remark2 import region_document

    out = region_document(fmin, args.depth, progress=True if show else None, report=report)
    text = json.dumps(out, indent=1, sort_keys=True, default=str)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(text + "\n")
    if args.json:
        print(text)
    return 0
