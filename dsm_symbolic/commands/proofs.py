"""The runner and the terminal table of ``dsm check`` (``make proofs``): decide a paper's
registry, print the table or the JSON, attach the kernel results of ``dsm coq``, compare every
verdict with its expectation.

There is no ``dsm proofs`` command: ``make proofs`` is ``dsm check proofs/paper/paper.tex``, the
first paper found by the rules of every paper, so one command decides every paper."""

from __future__ import annotations

import os
import sys
from pathlib import Path

from ..verdicts.budget import add_claim_timeout, seconds_of


def add_budget(p):
    """The options of a run: ``--claim-timeout``, the time budget of one claim
    (:mod:`dsm_symbolic.verdicts.budget`); ``--progress``, a line per claim decided on standard
    error (:mod:`..outputs.progress`); ``--prover-methods``, the prover's default methods."""
    p.add_argument("--progress", action="store_true",
                   help="print a line per claim decided (its id and time) on standard error, even "
                        "when it is not a terminal (on a terminal a one-line counter is shown anyway)")
    add_claim_timeout(p)
    p.add_argument("--prover-methods", default=None, metavar="M,M",
                   help="the prover's methods for every claim that does not name its own, e.g. "
                        "'exact,interval,z3,cvc5' (default: exact,interval in <= 2 variables, "
                        "z3,cvc5 beyond, and qepcad where it is on PATH)")


def run_with_context(ctx, args, *, source, ids=None, client=None, registry=None, paper=None):
    """Decide ``registry`` (default: ``client``'s) in ``ctx`` and print the table / JSON; ``ctx``
    is a context or a callable making one (then run in parallel).  ``paper``: the LaTeX file
    checked, whose ``dsm coq`` results give the kernel column (:func:`kernel_results`)."""
    from ..verdicts import registry as C

    if getattr(args, "prover_methods", None):
        from ..decision.prover import core

        core.set_default_methods(args.prover_methods.split(","))

    if registry is None:
        registry = client.registry()
    only = getattr(args, "only", None)
    if only:
        unknown = [i for i in only if i not in registry]
        if unknown:
            from ..errors import DsmError
            raise DsmError(f"unknown claim id {unknown[0]!r}")
        ids = only
    workers = getattr(args, "workers", None) or min(2, os.cpu_count() or 1)
    budget = seconds_of(args)
    if callable(ctx):
        from ..verdicts.parallel import run_parallel

        results = run_parallel(registry, ctx, ids=ids, workers=workers, progress=_progress(args),
                               budget=budget)
    else:
        results = C.run(registry, ctx, ids=ids, progress=_progress(args), budget=budget)
    attach_kernel(results, kernel_results(paper))
    doc = C.to_json(results, timings=not getattr(args, "no_timings", False))
    out = getattr(args, "out", None)
    if out:
        Path(out).parent.mkdir(parents=True, exist_ok=True)
        Path(out).write_text(doc + "\n")
    if args.json:
        print(doc)
    elif not args.quiet:
        print(render_table(results, source=source, timings=not getattr(args, "no_timings", False)))
    mism = [r for r in results if not r.ok]
    if mism and not args.json:
        for r in mism:
            sys.stderr.write(f"MISMATCH {r.claim.id}: computed {r.verdict}, expected {r.claim.expected}"
                             f" ({mismatch_reason(r)})\n")
    return 0 if not mism else 1


def mismatch_reason(r):
    """Why a claim's verdict is what it is: the dependency rule's note first (a claim decided
    VERIFIED or REFUTED and then set UNDECIDED by the claims it rests on says so, and what its
    own decision showed), else the decision's reason."""
    why = r.outcome.why or ""
    if r.note:
        own = r.outcome.verdict
        return f"{r.note}; decided on its own: {own}" + (f", {why}" if why else "")
    return why


COQ_RESULTS = Path("build/coq/results.json")


def kernel_results(paper=None):
    """The ``results.json`` of ``dsm coq`` for ``paper``: the first of ``build/coq/<name>/``
    (:func:`~dsm_symbolic.outputs.coq.paper.default_out`) and ``build/coq/`` that records this paper,
    else None.  Without ``paper``: ``build/coq/results.json``."""
    import json

    if paper is None:
        return COQ_RESULTS
    from ..outputs.coq.paper import default_out

    want = str(Path(paper).resolve())
    for cand in (default_out(paper) / "results.json", COQ_RESULTS):
        try:
            if json.loads(cand.read_text()).get("paper") == want:
                return cand
        except (OSError, ValueError, AttributeError):
            continue
    return None


def attach_kernel(results, path=COQ_RESULTS):
    """Record, per claim, whether Coq's kernel checked it (from the last ``make coq``).

    ``make coq`` runs coqc (tens of seconds), so ``make proofs`` reads its results rather than
    re-running it; a claim's entry says which file and lemma, and whether coqc accepted it.  A
    kernel result counts only for a claim whose computed verdict is VERIFIED or REFUTED (a
    counterexample lemma); others say why they have none.  It counts only for the statement
    coqc checked: a claim whose decision's digest (:mod:`dsm_symbolic.outputs.coq.digest`) differs from
    the one ``make coq`` recorded is ``stale``.
    """
    import json

    data, recorded = {}, {}
    if path is not None and path.exists():
        try:
            doc = json.loads(path.read_text())
            data, recorded = doc.get("items", {}), doc.get("digests", {})
        except (OSError, ValueError, AttributeError):
            data, recorded = {}, {}
    for r in results:
        r.kernel = kernel_entry(r.claim.id, data)
        if r.kernel.get("kernel") != "coq":
            continue
        from ..outputs.coq.digest import claim_digest  # the Coq package loads only where coqc checked a claim

        if recorded.get(r.claim.id) != claim_digest(r):
            # coqc checked the statement of another decision (the paper, the derivation or the
            # verdict changed since): its result is not this claim's
            r.kernel = {"kernel": "coq", "accepted": False, "stale": True,
                        "file": r.kernel.get("file"), "lemma": r.kernel.get("lemma"),
                        "reason": "stale: the claim's printed form, derived form or verdict changed"
                                  " since dsm coq checked it; run dsm coq again"}


def kernel_entry(cid, data):
    """The kernel record of one claim from ``results.json``'s items.

    A claim exported in parts (``<id>#corrected`` and ``<id>#printed`` for an ERRATUM) is
    accepted only if every part is; a claim with no lemma carries the reason ``make coq``
    recorded for it."""
    if not data:
        return {"kernel": None, "reason": "dsm coq has not been run on this paper"}
    parts = {k: v for k, v in data.items() if k == cid or k.startswith(cid + "#")}
    if not parts:
        return {"kernel": None, "reason": "no Coq lemma for this claim (not in the export)"}
    if all(not v.get("exportable", True) for v in parts.values()):
        return {"kernel": None, "reason": "; ".join(v.get("reason", "") for v in parts.values())}
    first = parts.get(cid) or next(iter(parts.values()))
    out = {"kernel": "coq", "accepted": all(bool(v.get("accepted")) for v in parts.values()),
           "file": first.get("file"), "lemma": first.get("lemma"),
           "coq_version": first.get("coq_version")}
    if not out["accepted"] and all(v.get("accepted") or v.get("unproved") for v in parts.values()):
        out["unproved"] = True  # the statements accepted, a proof not closed by the tactics
    if len(parts) > 1 or cid not in parts:
        out["parts"] = {k: {"accepted": bool(v.get("accepted")), "file": v.get("file"),
                            "lemma": v.get("lemma")} for k, v in sorted(parts.items())}
    if first.get("print_assumptions"):
        out["print_assumptions"] = first["print_assumptions"]
    return out


def _progress(args):
    from ..outputs.progress import claims

    return claims(args)


def render_table(results, *, source="", timings=True):
    from ..verdicts.registry import totals

    rows = [("id", "where", "verdict", "coq", "method", "s" if timings else "")]
    for r in results:
        mark = "" if r.ok else "  <-- expected " + str(r.claim.expected)
        k = r.kernel or {}
        coq = ("-" if k.get("kernel") != "coq" else "stale" if k.get("stale")
               else "accepted" if k.get("accepted") else "not proved" if k.get("unproved") else "REJECTED")
        rows.append((r.claim.id, r.claim.where, str(r.verdict) + mark, coq,
                     _short(r.outcome.method, 38), f"{r.seconds:.3f}" if timings else ""))
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    widths[1] = min(widths[1], 34)
    lines = []
    for k, row in enumerate(rows):
        cells = [row[0].ljust(widths[0]), _short(row[1], widths[1]).ljust(widths[1]),
                 row[2].ljust(max(widths[2], 13)), row[3].ljust(widths[3]), row[4].ljust(widths[4]),
                 row[5].rjust(6)]
        lines.append("  ".join(cells).rstrip())
        if k == 0:
            lines.append("-" * len(lines[0]))
    t = totals(results)
    summary = ", ".join(f"{t[v]} {v}" for v in ("VERIFIED", "REFUTED", "ERRATUM", "UNDECIDED", "NOT-CHECKABLE") if t[v])
    lines.append("")
    lines.append(f"{t['claims']} claims from {source}: {summary}; {t['as_expected']}/{t['claims']} as expected")
    if t["mismatches"]:
        lines.append("differ from expectation: " + ", ".join(t["mismatches"]))
    kern = [r.kernel for r in results if r.kernel and r.kernel.get("kernel") == "coq"]
    if kern:
        stale = sum(1 for k in kern if k.get("stale"))
        lines.append(f"Coq kernel (dsm coq): {sum(1 for k in kern if k.get('accepted'))} of"
                     f" {len(results)} claims have a lemma accepted by coqc"
                     + (f"; {stale} stale (decided otherwise since: run dsm coq again)" if stale else ""))
    return "\n".join(lines)


def _short(s, n):
    s = s or ""
    return s if len(s) <= n else s[: n - 1] + "…"
