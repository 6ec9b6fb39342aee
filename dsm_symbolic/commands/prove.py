"""``dsm prove STATEMENT [--assume CONDITION]... [--region PARAMS]``: decide a statement.

STATEMENT and each CONDITION are LaTeX math (``2\\tilde{f}^2 - 5\\tilde{f} > 0``,
``\\tilde{f} < 0``), read by :mod:`dsm_symbolic.reading.latex`.  By default the exact and interval
methods decide statements in at most two variables (after the reductions), QEPCAD B and Z3 nlsat
those in more; ``--method`` names the methods (repeatable; all must agree).  ``--region a,b``
prints the exact quantifier-free region in the parameters ``a, b`` where the statement holds for
all values of the other variables (QEPCAD B).  Exit codes: 0 VERIFIED, 1 REFUTED, 3 UNDECIDED
(with ``--region``: 0 when a region was computed, 3 otherwise), 2 bad input (one line on stderr,
no traceback).
"""

from __future__ import annotations

EXIT = {"VERIFIED": 0, "REFUTED": 1, "UNDECIDED": 3}


def register(sub):
    p = sub.add_parser(
        "prove",
        help="decide a statement for all points of a domain (exact and interval methods)",
        description="Decide 'for all points satisfying the assumptions: STATEMENT'. "
                    "Exit 0 VERIFIED, 1 REFUTED, 3 UNDECIDED, 2 bad input.")
    p.add_argument("statement", metavar="STATEMENT", help=r"LaTeX math, e.g. '2\tilde{f}^2 - 5\tilde{f} > 0'")
    p.add_argument("--assume", action="append", default=[], metavar="CONDITION",
                   help=r"LaTeX condition on the domain, e.g. '\tilde{f} < 0' (repeatable)")
    p.add_argument("--method", action="append", choices=("exact", "interval", "qepcad", "z3", "cvc5"),
                   default=None,
                   help="run this method (repeatable; all must agree; default: exact and interval "
                        "in at most two variables, z3 and cvc5 beyond, and qepcad where it is on PATH)")
    p.add_argument("--region", default=None, metavar="PARAMS",
                   help=r"comma-separated LaTeX parameters, e.g. '\mu,M': print the exact region in "
                        "them where the statement holds for all values of the other variables (QEPCAD B)")
    p.add_argument("--exists", action="store_true",
                   help="decide 'some point satisfying the assumptions satisfies STATEMENT' (a witness "
                        "is printed, re-checked exactly) instead of 'every point does'")
    p.add_argument("--max-depth", type=int, default=None, metavar="N",
                   help="bisection depth per variable of the interval method")
    p.add_argument("--timeout", type=float, default=None, metavar="SECONDS",
                   help="give up (UNDECIDED) after this many seconds")
    p.set_defaults(func=run)
    return p


def _read(text, what):
    import sympy as sp

    from ..errors import DsmError, ProverError

    try:
        from ..reading.latex.convert import parse_math
    except ImportError as exc:  # pragma: no cover - the reader ships with the package
        raise DsmError(f"the LaTeX reader is not available ({exc})") from None
    value = parse_math(text, source=what)
    if not isinstance(value, sp.logic.boolalg.Boolean):
        raise ProverError(f"{what} {text!r} is an expression, not a relation or statement")
    return value


def _summary(res) -> list[str]:
    lines = []
    for name, m in res.methods.items():
        cert = m.get("certificate") or {}
        bits = [f"{m['verdict']}", f"{1e3 * m['seconds']:.1f} ms"]
        if name == "exact" and "cells" in cert:
            bits.append(f"{len(cert.get('roots', []))} real roots isolated, {len(cert['cells'])} cells")
        elif name == "exact" and "x_cells" in cert:
            n = sum(len(c.get("fiber", [])) for c in cert["x_cells"])
            bits.append(f"cylindrical decomposition over {cert['order'][0]}: "
                        f"{len(cert['x_cells'])} cells, {n} fibre cells")
        if name in ("z3", "cvc5") and "answer" in cert:
            bits.append(f"{'nlsat' if name == 'z3' else 'coverings'}: {cert['answer']}" + (
                " model " + ", ".join(f"{k}={v}" for k, v in cert["model"].items()) if cert.get("model") else ""))
        if name == "qepcad" and "formula" in cert:
            bits.append(f"CAD: {len(cert.get('sentences', []))} sentence(s), first {cert['formula']}")
        if name == "interval" and "boxes" in cert:
            bits.append(f"{cert['boxes']} boxes, depth {cert['max_depth']}, "
                        f"smallest width {cert['smallest_box_width_t']} (compactified)")
            for e in cert.get("ends_closed", []):
                bits.append(f"end {e['variable']} -> {e['at']} ({e['side']}) closed by derivative "
                            f"order {e['order']}")
        if m.get("reason"):
            bits.append(m["reason"])
        lines.append(f"  {name}: " + "; ".join(bits))
    return lines


def _run_region(args, statement, assumptions) -> int:
    import json

    import sympy as sp

    from ..errors import ProverError
    from ..reading.latex.convert import parse_math
    from ..decision.prover.frontend import build_problem
    from ..decision.prover.qe import region

    params = []
    for part in args.region.split(","):
        v = parse_math(part.strip(), source="--region") if part.strip() else None
        if not isinstance(v, sp.Symbol):
            raise ProverError(f"--region {args.region!r}: {part.strip()!r} is not a variable name")
        params.append(v)
    problem = build_problem(statement, assumptions, max_variables=None)
    out = region(problem, params, timeout=args.timeout)
    if args.json:
        print(json.dumps(out, indent=1, sort_keys=True, default=str))
    elif not args.quiet:
        names = ", ".join(out["parameters"])
        if out["formula"] is None:
            print(f"UNDECIDED: no region in {names}: {out['reason']}")
        else:
            print(f"REGION in {names} where {problem.original_statement} holds:")
            print(f"  {out['formula']}")
            print(f"  qepcad: {out['qepcad_formula']}")
            for r in out["reductions"]:
                print(f"  reduction ({r['kind']}): {r['from']} -> {r['to']}"
                      + (f"  [{'; '.join(r['side_conditions'])}]" if r["side_conditions"] else ""))
    return 0 if out["formula"] is not None else 3


def run(args) -> int:
    import json

    from ..decision.prover.core import prove
    from ..decision.prover.core import prove_exists

    statement = _read(args.statement, "STATEMENT")
    assumptions = [_read(a, "--assume") for a in args.assume]
    if args.region is not None:
        return _run_region(args, statement, assumptions)
    methods = tuple(dict.fromkeys(args.method)) if args.method else None
    decide = prove_exists if args.exists else prove
    res = decide(statement, assumptions, methods=methods, max_depth=args.max_depth, timeout=args.timeout)
    verdict = str(res.verdict)
    witness = res.__dict__.get("witness") if args.exists else None
    if args.json:
        doc = res.to_json()
        if args.exists:
            doc["quantifier"] = "exists"
            doc["witness"] = witness
        print(json.dumps(doc, indent=1, sort_keys=True, default=str))
    elif not args.quiet:
        dom = f"  {'for some' if args.exists else 'for all'} {', '.join(res.variables) or 'points'}" + (
            f" with {' and '.join(res.assumptions)}" if res.assumptions else "")
        print(f"{verdict}: {statement if args.exists else res.statement}")
        print(dom)
        print(f"  method: {res.method} ({1e3 * res.seconds:.1f} ms)")
        if witness:
            print("  witness: " + ", ".join(f"{k} = {v}" for k, v in witness.items()))
        if res.counterexample:
            print("  counterexample: " + ", ".join(f"{k} = {v}" for k, v in res.counterexample.items()))
        if res.reason and verdict != "VERIFIED":
            print(f"  reason: {res.reason}")
        for r in res.reductions:
            print(f"  reduction ({r['kind']}): {r['from']}  ->  {r['to']}")
        qe = next((m["certificate"] for n, m in res.methods.items() if n in ("z3", "cvc5", "qepcad")
                   and m.get("certificate", {}).get("reductions")), None)
        for r in (qe or {}).get("reductions", []):
            side = f"  [{'; '.join(r['side_conditions'])}]" if r["side_conditions"] else ""
            print(f"  polynomial form ({r['kind']}): {r['from']}  ->  {r['to']}{side}")
        if args.exists:
            print("  the methods decided the negation for all points:")
        for line in _summary(res):
            print(line)
    return EXIT.get(verdict, 3)
