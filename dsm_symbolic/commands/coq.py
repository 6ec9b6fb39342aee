"""``dsm coq``: export the verified identities and inequalities to Coq and check them with coqc.

Writes one ``.v`` file per claim into ``--out`` (default ``build/coq``), runs coqc on each, and
prints one line per claim: ``ACCEPTED``/``REJECTED``/``NOT EXPORTABLE``, the file, the seconds
and the method that closed each leaf.  ``results.json`` next to the files holds the same, per id:
``{"kernel": "coq", "accepted": bool, "file", "lemma", ...}``.

Exit codes: 0 every exported claim accepted, 1 some rejected, 2 bad input or no coqc.
"""

from __future__ import annotations

HELP = "export verified claims to Coq and check them with coqc"


def register(subparsers):
    p = subparsers.add_parser("coq", help=HELP, description=HELP)
    p.add_argument("--out", default="build/coq", help="output directory (default: build/coq)")
    p.add_argument("--timeout", type=float, default=60.0,
                   help="seconds allowed for one file (default: 60)")
    p.add_argument("--jobs", type=int, default=None, help="coqc processes in parallel (default: CPUs)")
    p.add_argument("--only", action="append", default=[], metavar="ID",
                   help="export only this claim id (repeatable)")
    p.add_argument("--export-only", action="store_true", help="write the files, do not run coqc")
    p.set_defaults(func=run)
    return p


def _source():
    """``(coq_items, PART, coverage)`` of the default client: ``coq_items(ids=None)`` the
    paper's export items, ``PART`` the separator of a claim id and its parts, ``coverage`` (or
    None) the kernel coverage of a check's results (the first paper's: proofs/coq_items.py)."""
    from ..client import default_client

    client = default_client()
    return client.need("coq_items"), client.coq_part, client.coq_coverage


def _items(only):
    from ..errors import ModelError

    coq_items, part, _ = _source()
    items = coq_items(ids=only or None)
    if only:
        known = {i.id for i in items} | {i.id.split(part)[0] for i in items}
        missing = [o for o in only if o not in known]
        if missing:
            raise ModelError(f"unknown claim id {missing[0]!r}")
        items = [i for i in items if i.id in only or i.id.split(part)[0] in only]
    return items


def _record_digests(path):
    """Write the digests of the decisions just exported beside coqc's results, so that a later
    ``dsm proofs`` shows a kernel result only for the statement coqc checked."""
    import json

    from ..client import default_client

    get = getattr(default_client(), "coq_digests", None)
    if get is None or not path.exists():
        return
    doc = json.loads(path.read_text())
    doc["digests"] = dict(sorted(get().items()))
    path.write_text(json.dumps(doc, indent=2, sort_keys=True) + "\n")


def _coverage_line(results):
    """One line of kernel coverage, or None (no coverage function, or a partial export)."""
    _, _, coverage = _source()
    if coverage is None:
        return None, None
    c = coverage(results)
    n_v, a_v = len(c["verified"]), len(c["verified_accepted"])
    n_r, a_r = len(c["refuted"]), len(c["refuted_accepted"])
    line = (f"kernel coverage: {a_v}/{n_v} VERIFIED claims not decided by orbit or simulation"
            f" ({100 * a_v / max(n_v, 1):.1f} %), {a_r}/{n_r} REFUTED/ERRATUM claims with their"
            " counterexample or correction")
    return line, c


def run(args) -> int:
    import json
    import time
    from pathlib import Path

    from ..coq import check, coq_version, export, require_coqc
    from ..errors import ModelError

    if args.timeout <= 0:
        raise ModelError(f"timeout={args.timeout!r} must be positive")
    if args.jobs is not None and args.jobs < 1:
        raise ModelError(f"jobs={args.jobs!r} must be at least 1")
    items = _items(args.only)
    if not args.export_only:
        require_coqc()
    t0 = time.perf_counter()
    paths = export(items, args.out)
    t_export = time.perf_counter() - t0
    if args.export_only:
        if not args.quiet:
            print(f"wrote {len(paths)} files to {args.out} in {t_export:.1f} s")
        return 0
    t1 = time.perf_counter()
    results = check(args.out, timeout=args.timeout, jobs=args.jobs)
    t_check = time.perf_counter() - t1
    rejected = [i for i, r in results.items() if r["exportable"] and not r["accepted"]]
    _record_digests(Path(args.out) / "results.json")
    cov_line, cov = _coverage_line(results) if not args.only else (None, None)
    if cov is not None:
        path = Path(args.out) / "results.json"
        doc = json.loads(path.read_text())
        doc["coverage"] = {k: (sorted(v) if isinstance(v, list) else dict(sorted(v.items())))
                           for k, v in cov.items()}
        path.write_text(json.dumps(doc, indent=2, sort_keys=True) + "\n")
    if args.json:
        print(json.dumps({"kernel": "coq", "coq_version": coq_version(), "export_seconds":
                          round(t_export, 3), "check_seconds": round(t_check, 3),
                          "items": results}, indent=2, sort_keys=True))
    elif not args.quiet:
        for i, r in results.items():
            if not r["exportable"]:
                print(f"NO LEMMA  {i}: {r['reason']}")
                continue
            status = "ACCEPTED" if r["accepted"] else "REJECTED"
            f = Path(r["file"]).name
            line = f"{status:8}  {i}  {f}  {r['seconds']:.1f} s"
            if r["accepted"]:
                methods = sorted(set(r["methods"].values()))
                if methods:
                    line += "  [" + ", ".join(methods) + "]"
                if r["certificates"]:
                    line += "  certificate: " + ", ".join(r["certificates"])
            else:
                line += f"  {r['log']}"
            print(line)
        n_exp = sum(1 for r in results.values() if r["exportable"])
        n_ok = sum(1 for r in results.values() if r["accepted"])
        print(f"{n_ok}/{n_exp} exported claims accepted by coqc {coq_version()}"
              f" (export {t_export:.1f} s, check {t_check:.1f} s)")
        if cov_line:
            print(cov_line)
    return 1 if rejected else 0
