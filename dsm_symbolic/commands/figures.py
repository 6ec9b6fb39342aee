"""``dsm figures``: the paper's figures from the derivations and the numeric layer (make figures)."""

from __future__ import annotations

import json


def register(sub):
    p = sub.add_parser("figures", help="the paper's figures as PNG and SVG (make figures)")
    p.add_argument("--out", default="build/figures", help="output directory (default %(default)s)")
    p.add_argument("--only", action="append", default=None, metavar="ID",
                   help="make only this figure id (repeatable; an unknown id is an error naming the known ones)")
    p.add_argument("--format", action="append", default=None, choices=("png", "svg", "pdf"),
                   help="file formats (repeatable; default png and svg)")
    p.set_defaults(func=run)
    return p


def run(args):
    from ..export.figures import write_all
    from ..export.progress import bar

    formats = tuple(args.format) if args.format else ("png", "svg")
    if "png" not in formats:
        formats = ("png",) + formats  # the report embeds the PNGs
    manifest = write_all(args.out, only=args.only, formats=formats, progress=bar(args, label="figures "))
    if args.json:
        print(json.dumps(manifest, indent=2, sort_keys=True, default=str))
    elif not args.quiet:
        for f in manifest:
            files = ", ".join(f[k] for k in formats if f.get(k))
            print(f"{f['id']}: {files}")
    return 0
