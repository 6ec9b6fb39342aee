"""``dsm coq PAPER.tex``: export a paper's decided claims to Coq and check them with coqc.

The paper's claims file is found as ``dsm check`` finds it (``--claims FILE``, else
``<stem>.claims.toml`` or ``claims.toml`` beside the paper); its claims are decided as ``dsm
check`` decides them and every decision becomes Coq lemmas (:mod:`dsm_symbolic.outputs.coq.paper`): a
VERIFIED claim its statement, a REFUTED one its counterexample, an ERRATUM its corrected and its
printed part.  A paper whose claims are a client's (:mod:`dsm_symbolic.verdicts.client`: the first
paper's Python claims) gets the client's items.

Writes one ``.v`` file per claim into ``--out`` (default ``build/coq/<name>``, see
:func:`dsm_symbolic.outputs.coq.paper.default_out`), runs coqc on each, and prints one line per claim:
``ACCEPTED``/``REJECTED``/``NO LEMMA``, the file, the seconds and the method that closed each leaf.  ``results.json`` next
to the files holds the same per id (``{"kernel": "coq", "accepted": bool, "file", "lemma", ...}``),
the paper and claims file it is about, the digest of every decision exported
(:mod:`dsm_symbolic.outputs.coq.digest`) and the kernel coverage; ``dsm check PAPER`` reads it for its
``coq`` column.

``NOT PROVED``: coqc accepted the lemma's statement but the tactics did not close its proof, which
is no evidence against the claim (it has no kernel confirmation, and counts for no coverage).

Exit codes: 0 every exported claim accepted or not proved, 1 some rejected (a statement coqc
refuses, an unexpected axiom: a defect of the export), 2 bad input or no coqc.
"""

from __future__ import annotations

from pathlib import Path

HELP = "export a paper's decided claims to Coq and check them with coqc"


def register(subparsers):
    p = subparsers.add_parser("coq", help=HELP, description=HELP)
    p.add_argument("paper", nargs="?", default=None, metavar="PAPER.tex", help="the paper (LaTeX)")
    p.add_argument("--claims", default=None, metavar="FILE.toml",
                   help="the paper's claims file (default: <stem>.claims.toml or claims.toml beside it)")
    p.add_argument("--allow-python", action="store_true",
                   help="run the Python code the claims file names (as dsm check --allow-python)")
    p.add_argument("--out", default=None,
                   help="output directory (default: build/coq/<name>, name the paper's stem, or its"
                        " directory's name for a paper.tex)")
    from ..verdicts.budget import add_claim_timeout
    from ._output import IdList

    add_claim_timeout(p)
    p.add_argument("--timeout", type=float, default=60.0,
                   help="seconds allowed for one file (default: 60)")
    p.add_argument("--jobs", type=int, default=None, help="coqc processes in parallel (default: CPUs)")
    p.add_argument("--only", action=IdList, default=[], metavar="ID[,ID...]",
                   help="export only these claim ids (a comma-separated list, or the option repeated)")
    p.add_argument("--export-only", action="store_true", help="write the files, do not run coqc")
    p.set_defaults(func=run)
    return p


def _own_papers(client):
    """The client's own paper: its ``source`` as named from here, or beside its claims file."""
    if not client.source:
        return set()
    out = {Path(client.source).resolve()}
    if client.claims_file is not None:
        out.add(Path(client.claims_file).resolve().parent / Path(client.source).name)
    return out


class _Source:
    """Where a paper's items come from: the client's (its Python claims) or the generic export."""

    def __init__(self, paper, claims, allow_python=False, budget=None):
        from ..reading.claimsfile.paper import for_paper
        from ..errors import DsmError

        self.budget = budget
        pc = for_paper(paper, claims, allow_python=allow_python)
        self.paper, self.claims = pc.tex, pc.claims
        self.external = tuple(pc.spec.python_claims) if pc.refused_python else ()
        self.client = pc.client
        self.decided, self.digests = {}, {}
        if self.client is None:
            return
        if not pc.own or self.paper.resolve() not in _own_papers(self.client):
            raise DsmError(f"{paper}: its claims rest on client {self.client.name!r}'s Python claims,"
                           f" whose Coq items are made for {self.client.source} only")

    @property
    def part(self):
        return self.client.coq_part if self.client is not None else "#"

    def items(self, only):
        if self.client is not None:
            items = self.client.need("coq_items")(ids=only or None)
            get = getattr(self.client, "coq_digests", None)
            self.digests = get() if get is not None else {}
            return items
        return self._generic(only)

    def _generic(self, only):
        from ..verdicts import registry as C
        from ..reading.claimsfile.build import compile_file
        from ..outputs.coq.digest import digests
        from ..outputs.coq.paper import claim_items
        from ..errors import DsmError

        # a claims file's Python claims that may not run are left out (no lemma), as dsm check
        # leaves them NOT-CHECKABLE
        reg, ctx = compile_file(self.paper, self.claims, external=self.external)
        unknown = [o for o in only if o.split(self.part)[0] not in reg]
        if unknown:
            raise DsmError(f"unknown claim id {unknown[0]!r}")
        ids = sorted({o.split(self.part)[0] for o in only}) if only else None
        results = C.run(reg, ctx, ids=ids, budget=self.budget)
        self.digests = digests(results)
        items, self.decided = claim_items(results)
        return items

    def coverage(self, results):
        if self.client is not None:
            return self.client.coq_coverage(results) if self.client.coq_coverage else None
        from ..outputs.coq.paper import coverage

        return coverage(self.decided, results)


def _items(source, only):
    from ..errors import ModelError

    part = source.part
    items = source.items(only)
    if only:
        known = {i.id for i in items} | {i.id.split(part)[0] for i in items}
        missing = [o for o in only if o not in known]
        if missing:
            raise ModelError(f"unknown claim id {missing[0]!r}")
        items = [i for i in items if i.id in only or i.id.split(part)[0] in only]
    return items


def _record(path, source, cov):
    """Write beside coqc's results what they are about: the paper, its claims file, the digest of
    every decision exported (so that a later ``dsm check`` shows a kernel result only for the
    statement coqc checked) and the coverage."""
    import json

    doc = json.loads(path.read_text()) if path.exists() else {"kernel": "coq", "items": {}}
    doc["paper"] = str(source.paper.resolve())
    doc["claims"] = str(Path(source.claims).resolve()) if source.claims else None
    doc["digests"] = dict(sorted(source.digests.items()))
    if cov is not None:
        doc["coverage"] = {k: (sorted(v) if isinstance(v, list) else dict(sorted(v.items())))
                           for k, v in cov.items()}
    path.write_text(json.dumps(doc, indent=2, sort_keys=True) + "\n")


def coverage_line(c):
    """One line of kernel coverage from a coverage dict."""
    n_v, a_v = len(c["verified"]), len(c["verified_accepted"])
    n_r, a_r = len(c["refuted"]), len(c["refuted_accepted"])
    return (f"kernel coverage: {a_v}/{n_v} VERIFIED claims not decided by orbit or simulation"
            f" ({100 * a_v / max(n_v, 1):.1f} %), {a_r}/{n_r} REFUTED/ERRATUM claims with their"
            " counterexample or correction")


def _check_paper(args):
    from ..errors import DsmError

    if not args.paper:
        raise DsmError("name the paper, e.g. dsm coq PAPER.tex [--claims FILE] [--out DIR]")
    if args.claims and not Path(args.claims).is_file():
        raise DsmError(f"--claims {args.claims}: no such file")


def run(args) -> int:
    import time

    from ..outputs.coq.runner import check, export, require_coqc
    from ..errors import ModelError

    if args.timeout <= 0:
        raise ModelError(f"timeout={args.timeout!r} must be positive")
    if args.jobs is not None and args.jobs < 1:
        raise ModelError(f"jobs={args.jobs!r} must be at least 1")
    _check_paper(args)
    from ..verdicts.budget import seconds_of

    budget = seconds_of(args)
    if not args.export_only:
        require_coqc()
    from ..outputs.coq.paper import default_out

    source = _Source(args.paper, args.claims, allow_python=args.allow_python, budget=budget)
    out = Path(args.out) if args.out else default_out(source.paper)
    t0 = time.perf_counter()
    items = _items(source, args.only)
    paths = export(items, out)
    t_export = time.perf_counter() - t0
    if args.export_only:
        _record(out / "export.json", source, None)
        if not args.quiet:
            n = len(items)
            print(f"wrote {len(paths)} files for {n} items to {out} in {t_export:.1f} s")
        return 0
    t1 = time.perf_counter()
    results = check(out, timeout=args.timeout, jobs=args.jobs)
    t_check = time.perf_counter() - t1
    cov = source.coverage(results) if not args.only else None
    _record(out / "results.json", source, cov)
    _print(args, results, cov, t_export, t_check)
    return 1 if any(r["exportable"] and not r["accepted"] and not r.get("unproved")
                    for r in results.values()) else 0


def _print(args, results, cov, t_export, t_check):
    import json

    from ..outputs.coq.runner import coq_version

    if args.json:
        print(json.dumps({"kernel": "coq", "coq_version": coq_version(), "export_seconds":
                          round(t_export, 3), "check_seconds": round(t_check, 3),
                          "items": results, **({"coverage": cov} if cov else {})},
                         indent=2, sort_keys=True))
        return
    if args.quiet:
        return
    for i, r in results.items():
        print(_line(i, r))
    n_exp = sum(1 for r in results.values() if r["exportable"])
    n_ok = sum(1 for r in results.values() if r["accepted"])
    n_open = sum(1 for r in results.values() if r["exportable"] and not r["accepted"] and r.get("unproved"))
    print(f"{n_ok}/{n_exp} exported claims accepted by coqc {coq_version()}"
          + (f", {n_open} not proved by the tactics" if n_open else "")
          + f" (export {t_export:.1f} s, check {t_check:.1f} s)")
    if cov is not None:
        print(coverage_line(cov))


def _line(i, r):
    if not r["exportable"]:
        return f"NO LEMMA  {i}: {r['reason']}"
    status = "ACCEPTED" if r["accepted"] else "NOT PROVED" if r.get("unproved") else "REJECTED"
    line = f"{status:8}  {i}  {Path(r['file']).name}  {r['seconds']:.1f} s"
    if not r["accepted"]:
        return line + f"  {r['log']}"
    methods = sorted(set(r["methods"].values()))
    if methods:
        line += "  [" + ", ".join(methods) + "]"
    if r["certificates"]:
        line += "  certificate: " + ", ".join(r["certificates"])
    return line
