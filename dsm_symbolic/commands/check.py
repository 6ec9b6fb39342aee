"""``dsm check FILE.tex``: check a paper against its claims file (``--claims FILE.toml``, or
``<stem>.claims.toml`` / ``claims.toml`` beside the paper); without one, the first paper's claims
whose labels the LaTeX file holds."""

from __future__ import annotations

from pathlib import Path


def register(sub):
    p = sub.add_parser("check", help="check the claims whose labels a LaTeX file holds")
    p.add_argument("file", help="a .tex file (the full paper, or one holding some of its labels)")
    p.add_argument("--label", action="append", default=None, metavar="LABEL",
                   help="check only these labels (each must be in the file); with a claims file, these claim ids")
    p.add_argument("--claims", default=None, metavar="FILE.toml",
                   help="the paper's claims file (default: <stem>.claims.toml or claims.toml beside it)")
    p.add_argument("--out", default=None, help="also write the JSON here")
    p.add_argument("--report", default=None, metavar="FILE.html",
                   help="also write the HTML report (and its Markdown twin), with the setups that reproduce "
                        "each refuted simulated table cell (dsm explain) beside the table")
    p.add_argument("--workers", type=int, default=None, help="processes (default: min(2, cores))")
    p.set_defaults(func=run)
    return p


def run(args):
    if not getattr(args, "report", None):
        return _run(args)
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        if not args.out:
            args.out = str(Path(tmp) / "check.json")
        rc = _run(args)
        _report(args)
    return rc


def _report(args):
    """The report of the run just written to ``args.out`` (:mod:`dsm_symbolic.export.check_report`)."""
    import sys

    from ..client import default_client
    from ..export.check_report import table_layout, write_check_report
    from .explain import client_setups, paper_setups

    client = default_client()
    claims = Path(args.claims) if args.claims else _claims_beside(args.file)
    own = client.claims_file is not None and claims is not None and claims.resolve() == Path(client.claims_file).resolve()
    if claims is None or own:
        layout = client.table_layout() if client.table_layout else None
    else:
        from ..claimsfile import schema

        layout = table_layout(schema.load(claims))
    setups = paper_setups(args.file, claims) if claims is not None else client_setups()
    say = None if (args.quiet or args.json) else (lambda m: sys.stderr.write(m + "\n"))
    html, found = write_check_report(args.report, args.out, setups, source=str(args.file), layout=layout,
                                     progress=say)
    if say:
        say(f"wrote {html} ({len(found)} refuted simulated cell(s) searched)")


def _claims_beside(tex):
    from ..claimsfile import find_claims_file

    return find_claims_file(Path(tex))


def _run(args):
    from ..claimsfile import find_claims_file, run_check
    from ..client import default_client
    from ..errors import DsmError, LabelNotFound

    path = Path(args.file)
    if not path.exists():
        raise DsmError(f"{path}: no such file")
    claims = Path(args.claims) if args.claims else find_claims_file(path)
    client = default_client()
    own = client.claims_file
    if claims is not None and not (args.claims is None and own is not None
                                   and claims.resolve() == Path(own).resolve()):
        return run_check(path, claims, args)
    # the default client's paper: its registry holds its claims file's claims and the rest
    ctx = client.context([path])
    src = ctx.paper
    registry = client.registry()
    if args.label:
        for lab in args.label:
            src.display(lab)  # raises LabelNotFound naming file and label
        ids = [c.id for c in registry if c.label in set(args.label)]
    else:
        present = [c for c in registry if c.label and src.has(c.label)]
        if not present:
            raise LabelNotFound(f"{path}: none of the paper's labels is in the file")
        absent = sorted({c.label for c in registry if c.label and not src.has(c.label)})
        # claims without a label of their own are derived and run as well
        ids = [c.id for c in registry if not c.label or src.has(c.label)]
        if absent and not args.quiet and not args.json:
            print(f"{path}: {len(absent)} label(s) not in this file, their claims are not run: "
                  + ", ".join(absent))
    from .proofs import run_with_context

    ctx.allow_absent = not args.label
    return run_with_context(ctx, args, source=str(path), ids=ids, client=client)
