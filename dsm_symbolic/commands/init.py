"""``dsm init PAPER.tex [--out FILE]``: write a claims-file draft for a paper (beside it,
``<stem>.claims.draft.toml``, unless ``--out`` says where); ``--check`` then checks the paper
against the draft, as ``dsm check PAPER.tex --init`` does."""

from __future__ import annotations


def register(sub):
    p = sub.add_parser("init", help="draft a claims file from a paper's LaTeX")
    p.add_argument("file", help="the paper's .tex file")
    p.add_argument("--out", default=None, metavar="FILE.toml",
                   help="where to write the draft (default: <stem>.claims.draft.toml beside the paper)")
    p.add_argument("--force", action="store_true", help="overwrite an existing draft")
    p.add_argument("--check", action="store_true", help="then check the paper against the draft")
    p.set_defaults(func=run)
    return p


def run(args):
    from ..reading.draft import write_draft

    out, d = write_draft(args.file, args.out, force=args.force, quiet=args.quiet or args.json)
    if args.json and not args.check:
        import json

        print(json.dumps({"draft": str(out), "symbols": sorted(d.symbols), "models": [m.name for m in d.models],
                          "claims": [{"id": c.id, "kind": c.kind, "line": c.line, "why": c.why} for c in d.claims],
                          "not_placed": [{"line": n, "math": str(t), "why": w} for n, t, w in d.notes],
                          "model_sources": {m.name: list(m.sources) for m in d.models},
                          "not_checked": [{"id": c.id, "kind": c.kind, "line": c.line, "why": c.why}
                                          for c in d.unchecked]},
                         indent=1, sort_keys=True))
    if not args.check:
        return 0
    if not d.claims and d.unchecked:
        from ..errors import DsmError

        raise DsmError(f"{out}: no claim to check: the {len(d.unchecked)} drafted are on the equations the models "
                       "were read from (see its 'Not checked' entries)")
    from .check import run as check_run

    args.claims, args.init, args.out = str(out), False, None
    for k, v in (("label", None), ("report", None), ("workers", None), ("no_timings", False),
                 ("claim_timeout", None)):
        if not hasattr(args, k):
            setattr(args, k, v)
    return check_run(args)
