"""``dsm latex``: the derived expressions as LaTeX in the paper's notation (make latex)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path


def register(sub):
    p = sub.add_parser("latex", help="every derived expression as LaTeX in the paper's notation (make latex)")
    p.add_argument("--out", default="build/derived.tex", help="body file (default %(default)s)")
    p.add_argument("--standalone", default=None, metavar="FILE",
                   help="standalone document (default: <out>-standalone.tex beside --out)")
    from ..export.options import add_source_arguments

    add_source_arguments(p)
    p.add_argument("--check", action="store_true",
                   help="parse every exported expression back with the LaTeX reader and compare (exit 1 on a difference)")
    p.add_argument("--pdf", action="store_true", help="also compile the standalone file with pdflatex")
    p.set_defaults(func=run)
    return p


def run(args):
    from ..errors import DsmError
    from ..export import latex as L
    from ..export.source import load_for_command

    loaded = load_for_command(args, what="latex")
    out, standalone = L.write(loaded.entries, args.out, standalone_path=args.standalone, source=loaded.source)
    exports = L.exported_expressions(loaded.entries)
    doc = {"out": str(out), "standalone": str(standalone), "source": loaded.source,
           "claims": len(loaded.entries), "displays": len(exports)}
    status = 0
    if args.check:
        try:
            trips = L.roundtrip(exports)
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
        line = f"wrote {out} and {standalone}: {len(exports)} displays for {len(loaded.entries)} claims"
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
