"""``dsm latex PAPER``: the derived expressions of a paper's claims as LaTeX in its notation."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path


def register(sub):
    p = sub.add_parser("latex", help="every derived expression of a paper's claims as LaTeX in its notation",
                       description="Decide the claims of PAPER (its claims file beside it, or --claims) and "
                                   "write every derived expression as one labelled equation per claim, in "
                                   "the paper's notation (the claims file's latex spellings of its symbols). "
                                   "Without PAPER, --results FILE exports a JSON of dsm check or dsm proofs.")
    from ..outputs.paper import add_paper_arguments

    add_paper_arguments(p, required=False, decides=True)
    p.add_argument("--out", default="build/derived.tex", help="body file (default %(default)s)")
    p.add_argument("--standalone", default=None, metavar="FILE",
                   help="standalone document (default: <out>-standalone.tex beside --out)")
    p.add_argument("--results", default=None, metavar="FILE",
                   help="export this JSON of `dsm check --out` / `dsm proofs` instead of deciding the claims")
    p.add_argument("--check", action="store_true",
                   help="parse every exported expression back with the LaTeX reader and compare (exit 1 on a difference)")
    p.add_argument("--pdf", action="store_true", help="also compile the standalone file with pdflatex")
    p.set_defaults(func=run)
    return p


def _load(args):
    """``(entries, source, names, parse, title)`` of the export: the paper's claims decided now,
    or the JSON of ``--results``; ``names`` the paper's spellings (without PAPER, those of the
    paper the JSON names when its claims file is found, else the library's alone), ``parse``
    the reader of ``--check``."""
    from ..errors import DsmError
    from ..outputs.paper import resolve
    from ..outputs.progress import bar
    from ..outputs.source import entries_from_json, entries_from_results, read_results

    if not args.paper:
        if not args.results:
            raise DsmError("give the paper: dsm latex PAPER.tex [--claims FILE.toml] "
                           "(or --results FILE.json to export a saved run)")
        doc = read_results(args.results)
        return entries_from_json(doc), str(args.results), _named_paper_names(doc), None, "Derived expressions"
    paper = resolve(args, "latex")
    names = paper.latex_names()
    parse = None
    title = "Derived expressions"
    if not paper.via_client:
        notation = paper.compiled()[1].notation
        parse = lambda text: notation.expr(text, "round trip")  # noqa: E731 - the paper's reader
        title = paper.spec.title or f"Derived expressions of {paper.tex.name}"
    if args.results:
        entries = entries_from_json(read_results(args.results))
    else:
        entries = entries_from_results(paper.decide(progress=bar(args, label="deciding ")))
    return entries, str(paper.tex), names, parse, title


def _named_paper_names(doc):
    """The LaTeX spellings of the paper a run's JSON names, when it is a file with a claims
    file beside it (``None`` otherwise: the library's names alone)."""
    from ..outputs.paper import of_claims
    from ..outputs.source import paper_of_results
    from ..reading.claimsfile.build import find_claims_file
    from ..reading.claimsfile.paper import for_paper

    tex = paper_of_results(doc)
    if tex is None or not tex.is_file() or find_claims_file(tex) is None:
        return None
    return of_claims(for_paper(tex)).latex_names()


def run(args):
    from ..errors import DsmError
    from ..outputs import latex as L

    entries, source, names, parse, title = _load(args)
    out, standalone = L.write(entries, args.out, standalone_path=args.standalone, source=source, names=names,
                              title=title)
    exports = L.exported_expressions(entries, names)
    doc = {"out": str(out), "standalone": str(standalone), "source": source,
           "claims": len(entries), "displays": len(exports)}
    status = 0
    if args.check:
        try:
            trips = L.roundtrip(exports, parse)
        except ImportError as exc:
            raise DsmError(f"--check: {str(exc).splitlines()[0]}") from None
        bad = [t for t in trips if not t.ok]
        doc["roundtrip"] = {"checked": len(trips), "failed": [
            {"label": t.item.label, "latex": t.item.latex, "reason": t.reason} for t in bad]}
        for t in bad:
            sys.stderr.write(f"ROUNDTRIP {t.item.label}: {t.reason}\n")
        status = 1 if bad else 0
    if args.pdf:
        doc["pdf"] = _pdflatex(standalone)
        if doc["pdf"].get("error"):
            status = status or 1
    if args.json:
        print(json.dumps(doc, indent=2, sort_keys=True))
    elif not args.quiet:
        line = f"wrote {out} and {standalone}: {len(exports)} displays for {len(entries)} claims"
        if "roundtrip" in doc:
            line += f"; round trip {len(exports) - len(doc['roundtrip']['failed'])}/{len(exports)} equal"
        if args.pdf and doc["pdf"].get("pdf"):
            line += f"; {doc['pdf']['pdf']}"
        print(line)
    return status


def _pdflatex(tex_path):
    """Compile with pdflatex in the file's directory; ``{"pdf": path}`` or ``{"error": ...}``."""
    exe = shutil.which("pdflatex")
    if exe is None:
        return {"error": "pdflatex is not installed"}
    tex_path = Path(tex_path)
    proc = subprocess.run([exe, "-interaction=nonstopmode", "-halt-on-error", tex_path.name],
                          cwd=tex_path.parent or ".", capture_output=True, text=True, timeout=300)
    pdf = tex_path.with_suffix(".pdf")
    if proc.returncode != 0 or not pdf.exists():
        err = [ln for ln in proc.stdout.splitlines() if ln.startswith("!")]
        return {"error": (err[0] if err else f"pdflatex exited {proc.returncode}")}
    return {"pdf": str(pdf)}
