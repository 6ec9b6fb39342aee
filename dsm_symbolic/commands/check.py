"""``dsm check FILE.tex``: check a paper against its claims file (``--claims FILE.toml``, or
``<stem>.claims.toml`` / ``claims.toml`` beside the paper); without one, a one-line error saying
how to draft one.  Every claim is read from FILE (the JSON's ``source_file``), never from another copy of
the paper; a claim FILE does not hold is UNDECIDED, not located."""

from __future__ import annotations

import argparse
from pathlib import Path

from ._output import IdList


def register(sub):
    p = sub.add_parser("check", help="check the claims whose labels a LaTeX file holds")
    p.add_argument("file", help="a .tex file (the full paper, or one holding some of its labels)")
    p.add_argument("--label", action=IdList, default=None, metavar="LABEL[,LABEL...]",
                   help="check only these labels (each must be in the file); with a claims file, these claim "
                        "ids; a comma-separated list, or the option repeated")
    p.add_argument("--claims", default=None, metavar="FILE.toml",
                   help="the paper's claims file (default: <stem>.claims.toml or claims.toml beside it)")
    p.add_argument("--out", default=None, help="also write the JSON here")
    p.add_argument("--init", action="store_true",
                   help="draft the claims file first (dsm init), beside the paper unless --claims names it, "
                        "then check the paper against the draft (an existing file is kept: give --force)")
    p.add_argument("--allow-python", action="store_true",
                   help="run the Python code the claims file names ([paper] python); without it only "
                        "code shipped with dsm-symbolic runs, and the file's Python claims are NOT-CHECKABLE")
    p.add_argument("--force", action="store_true",
                   help="with --init, overwrite an existing claims file")
    p.add_argument("--report", default=None, metavar="FILE.html",
                   help="also write the HTML report (and its Markdown twin), with the setups that reproduce "
                        "each refuted simulated table cell (dsm explain) beside the table")
    p.add_argument("--report-no-figures", action="store_true",
                   help="a claims-file paper's report without the figures of dsm figures (drawing them "
                        "takes seconds); its recomputed tables stay")
    p.add_argument("--report-points", type=int, default=25, metavar="N",
                   help="points of each sweep in the report's figures (default %(default)s, as dsm figures)")
    p.add_argument("--workers", type=int, default=None, help="processes (default: min(2, cores))")
    p.add_argument("--no-timings", action="store_true",
                   help="omit timings from the JSON and the table (the output is then the same bytes "
                        "on every run)")
    from .proofs import add_budget

    add_budget(p)
    p.set_defaults(func=run)
    return p


def run(args):
    if not getattr(args, "report", None):
        return _run(args)
    points = getattr(args, "report_points", 25)
    if points < 2:
        from ..errors import DsmError

        raise DsmError(f"--report-points {points}: a sweep needs at least 2 points")
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        if not args.out:
            args.out = str(Path(tmp) / "check.json")
        rc = _run(args)
        _report(args)
    return rc


def _report(args):
    """The report of the run just written to ``args.out`` (:mod:`dsm_symbolic.outputs.check_report`)."""
    import sys

    from ..reading.claimsfile.paper import for_paper
    from ..outputs.check_report import table_layout, write_check_report
    from ..outputs.paper import of_claims
    from .explain import paper_search, unsearched_note

    pc = for_paper(args.file, args.claims, allow_python=getattr(args, "allow_python", False))
    whole = of_claims(pc)
    paper = None
    if pc.own:
        layout = pc.client.table_layout() if pc.client.table_layout else None
    else:
        layout = table_layout(pc.spec)
        if pc.client is None:  # a claims-file paper: its figures and recomputed tables too
            paper = whole
    setups, left = paper_search(pc)
    say = None if (args.quiet or args.json) else (lambda m: sys.stderr.write(m + "\n"))
    figures = not getattr(args, "report_no_figures", False)
    html, found = write_check_report(args.report, args.out, setups, source=str(args.file), layout=layout,
                                     progress=say, paper=paper, figures=figures,
                                     points=getattr(args, "report_points", 25), names=whole.latex_names())
    if say:
        say(f"wrote {html} ({len(found)} refuted simulated cell(s) searched"
            f"{unsearched_note(left, _refuted(args.out))})")



def _refuted(results_json):
    """The ids of the REFUTED claims of a run's JSON."""
    import json

    return {c["id"] for c in json.loads(Path(results_json).read_text())["claims"] if c.get("verdict") == "REFUTED"}


def _run(args):
    from ..reading.claimsfile.build import run_check
    from ..reading.claimsfile.paper import for_paper
    from ..errors import DsmError

    path = Path(args.file)
    if not path.is_file():
        raise DsmError(f"{path}: no such file")
    if getattr(args, "init", False):
        from ..reading.draft import write_draft

        args.claims = str(write_draft(path, args.claims, force=getattr(args, "force", False), quiet=args.quiet or args.json)[0])
    pc = for_paper(path, args.claims, allow_python=getattr(args, "allow_python", False))
    if pc.client is None:
        return run_check(path, pc.claims, args, refused_python=pc.spec if pc.refused_python else None)
    return _run_client(path, None if pc.own else pc.claims, args, pc.client)


def _run_client(path, claims, args, client):
    """The client's claims, every one read from ``path`` (its claims file's claims too, from
    ``claims`` or the client's own claims file); a claim ``path`` does not hold is UNDECIDED
    (not located), with the reason."""
    from ..errors import LabelNotFound
    from .proofs import run_with_context

    if client.claims_file is not None:
        ctx = client.context([path], claims=claims)
        registry = client.registry(paper=path, claims=claims)
    else:
        ctx, registry = client.context([path]), client.registry()
    src = ctx.paper
    if args.label:
        ids = _selected(args.label, registry, src)
    else:
        if not any(c.label and src.has(c.label) for c in registry):
            raise LabelNotFound(f"{path}: none of the paper's labels is in the file")
        ids = None
    registry = _absent_not_located(registry, src, path)
    ctx.allow_absent = True
    return run_with_context(lambda: ctx, args, source=str(path), ids=ids, client=client, registry=registry,
                            paper=path)


def _selected(labels, registry, src):
    """The ids of the claims ``--label`` names: a claim id, or a label of the file (every claim
    with that label)."""
    from ..errors import DsmError

    ids = []
    for lab in labels:
        if lab in registry and (registry[lab].label is None or registry[lab].label != lab):
            ids.append(lab)  # a claim without a label of its own (a table cell, a theorem)
            continue
        src.display(lab)  # raises LabelNotFound naming file and label
        found = [c.id for c in registry if c.label == lab]
        if not found:
            raise DsmError(f"label {lab!r}: no claim of the paper is read from it")
        ids += [i for i in found if i not in ids]
    return ids


def _absent_not_located(registry, src, path):
    """``registry`` with every claim whose label the file does not hold UNDECIDED, not located
    (never decided from another file)."""
    import dataclasses

    from ..verdicts.registry import Registry, not_located

    out = Registry()
    for c in registry:
        if c.label and not src.has(c.label):
            why = not_located(f"label {c.label!r} is not in {path}")
            c = dataclasses.replace(c, decide=lambda _ctx, o=why: o)
        out.add(c)
    return out
