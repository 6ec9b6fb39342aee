"""The decision procedures in any number of variables as prover methods, and the region.

``z3`` (nlsat), ``cvc5`` (cylindrical algebraic coverings) and, where it is installed, ``qepcad``
(cylindrical algebraic decomposition, QEPCAD B) each decide the polynomial form
(:mod:`~dsm_symbolic.decision.prover.polyform`) of the reduced problem.  Named constants
(pi, E, Gamma values) are variables inside rational enclosures; each method starts with the
coarsest enclosure of :data:`~dsm_symbolic.decision.prover.polyform.ENCLOSURE_DIGITS` and tightens it
while its answer depends on where the constant lies:

* QEPCAD: ``for all c in the enclosure, all v: ...`` TRUE is VERIFIED; otherwise ``for all c in
  the enclosure there is a counterexample`` TRUE is REFUTED (a counterexample exists for the
  constants themselves; QEPCAD gives no point, so the combined verdict takes a re-checked point
  from another method); neither: tighten, and at the finest enclosure UNDECIDED;
* Z3 and cvc5: ``unsat`` is VERIFIED; a model is re-checked exactly in the ORIGINAL statement (constants
  evaluated by arb); a model that fails the re-check with constants in the problem means the
  answer depends on the enclosure: tighten, then UNDECIDED.
"""

from __future__ import annotations

import time

import sympy as sp

from . import logic as L
from .numbers import qstr
from .polyform import ENCLOSURE_DIGITS, polynomial_form
from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED
from .result import MethodResult

#: seconds per method when the caller sets no deadline
DEFAULT_TIMEOUT = 60.0


def polyform_of(problem, digits):
    """The polynomial form of ``problem`` at an enclosure width, computed once per problem."""
    cache = problem.__dict__.setdefault("_polyforms", {})
    pf = cache.get(digits)
    if pf is None:
        pf = polynomial_form(problem, digits)
        cache[digits] = pf
    return pf


def system_text(pf) -> dict:
    """The polynomial system as text (for the certificate)."""
    def ls(leaf):
        return f"{pf.poly_str(leaf[1])} {pf.ops[leaf[1]]} 0"

    return {"variables": list(pf.names), "kinds": dict(pf.kinds),
            "graphs": L.to_str(pf.graphs, ls), "domain": L.to_str(pf.domain, ls),
            "statement": L.to_str(pf.statement, ls),
            "enclosures": {n: [qstr(lo), qstr(hi)] for n, (lo, hi) in pf.enclosures.items()}}


def _remaining(deadline, t0):
    end = deadline if deadline is not None else t0 + DEFAULT_TIMEOUT
    return max(0.01, end - time.perf_counter())


def _levels(problem):
    pf0 = polyform_of(problem, ENCLOSURE_DIGITS[0])
    return ENCLOSURE_DIGITS if pf0.enclosures else ENCLOSURE_DIGITS[:1]


def _enclosure_text(pf) -> str:
    return ", ".join(f"{pf.origin[n]} in [{qstr(lo)}, {qstr(hi)}]" for n, (lo, hi) in pf.enclosures.items())


def run_z3_method(problem, deadline=None) -> MethodResult:
    """Z3 nlsat on the polynomial form; see the module docstring."""
    from . import z3nlsat

    z3nlsat.load_z3()
    return _run_nra_method("z3", z3nlsat.decide, problem, deadline)


def run_cvc5_method(problem, deadline=None) -> MethodResult:
    """cvc5 (cylindrical algebraic coverings) on the polynomial form; see the module docstring."""
    from . import cvc5nra

    cvc5nra.load_cvc5()
    return _run_nra_method("cvc5", cvc5nra.decide, problem, deadline)


def _run_nra_method(name, decide, problem, deadline) -> MethodResult:
    """A satisfiability solver (``decide(pf, timeout)`` of :mod:`.nra`) as a prover method."""
    from .witness import recheck

    t0 = time.perf_counter()
    tried = []
    reason = ""
    levels = _levels(problem)
    for k, digits in enumerate(levels):
        pf = polyform_of(problem, digits)
        r = decide(pf, timeout=_remaining(deadline, t0))
        cert = {"answer": {"VERIFIED": "unsat"}.get(r["verdict"], r["verdict"].lower()),
                "queries": r["queries"], "reductions": pf.steps, "system": system_text(pf)}
        tried.append(digits)
        if r["verdict"] == "VERIFIED":
            cert["answer"] = "unsat"
            return MethodResult(name, VERIFIED, cert, time.perf_counter() - t0,
                                reason="unsat: no point of the domain falsifies the statement"
                                + (f" ({_enclosure_text(pf)})" if pf.enclosures else ""))
        if r["verdict"] == "UNKNOWN":
            return MethodResult(name, UNDECIDED, cert, time.perf_counter() - t0,
                                reason=r.get("reason", f"{name} answered unknown (time-out)"))
        model = r["model"]
        cert["model"] = {n: qstr(v) for n, v in sorted(model["values"].items())}
        cert["model_exact"] = model["exact"]
        values = {pf.origin[n]: sp.Rational(v.numerator, v.denominator)
                  for n, v in model["values"].items() if pf.kinds[n] == "variable"}
        if r["verdict"] == "UNDEFINED":
            return MethodResult(name, UNDECIDED, cert, time.perf_counter() - t0,
                                reason="the statement is undefined on the domain at "
                                + ", ".join(f"{s}={v}" for s, v in values.items()))
        cert["answer"] = "sat"
        ok, why, full = recheck(problem, problem.witness_point(values))
        if ok:
            return MethodResult(name, REFUTED, cert, time.perf_counter() - t0, point=values,
                                reason="sat: model " + ", ".join(f"{s}={v}" for s, v in values.items()))
        reason = f"the model {', '.join(f'{s}={v}' for s, v in values.items())} failed the exact re-check: {why}"
        if not pf.enclosures:
            break
        if k + 1 < len(levels):
            continue
        reason = (f"the answer depends on where the constants lie in their enclosures "
                  f"({_enclosure_text(pf)}): {reason}")
    return MethodResult(name, UNDECIDED, cert, time.perf_counter() - t0, reason=reason)


def run_qepcad_method(problem, deadline=None) -> MethodResult:
    """QEPCAD B on the polynomial form; see the module docstring."""
    from . import qepcad

    t0 = time.perf_counter()
    qepcad.qepcad_path()
    levels = _levels(problem)
    for k, digits in enumerate(levels):
        pf = polyform_of(problem, digits)
        r = qepcad.decide(pf, timeout=_remaining(deadline, t0))
        cert = {"sentences": r["sentences"], "reductions": pf.steps, "system": system_text(pf),
                "formula": r["sentences"][0]["output"] if r["sentences"] else "TRUE"}
        v = r["verdict"]
        if v == "VERIFIED":
            return MethodResult("qepcad", VERIFIED, cert, time.perf_counter() - t0,
                                reason="the universal sentence is TRUE"
                                + (f" ({_enclosure_text(pf)})" if pf.enclosures else ""))
        if v == "REFUTED":
            cert["counterexample_exists"] = True
            return MethodResult("qepcad", REFUTED, cert, time.perf_counter() - t0,
                                reason="the universal sentence is FALSE"
                                + (" for every value of the constants in their enclosures" if pf.enclosures else ""))
        if v == "UNDEFINED":
            return MethodResult("qepcad", UNDECIDED, cert, time.perf_counter() - t0,
                                reason="the statement is undefined somewhere on the domain")
        if v == "UNKNOWN":
            return MethodResult("qepcad", UNDECIDED, cert, time.perf_counter() - t0,
                                reason=r.get("reason", "qepcad failed"))
        if k + 1 == len(levels):
            return MethodResult("qepcad", UNDECIDED, cert, time.perf_counter() - t0,
                                reason="the answer depends on where the constants lie in their "
                                       f"enclosures ({_enclosure_text(pf)})")
    raise AssertionError("unreachable")  # pragma: no cover


def region(problem, parameters, timeout=None) -> dict:
    """The exact quantifier-free region, in ``parameters`` (symbols), where the statement holds
    for all values of the other variables (QEPCAD B).

    Returns
    -------
    dict
        ``{"status", "parameters", "formula" (QEPCAD's text in the original names), "sympy"
        (str or None), "assumed", "input", "reductions"}``.
    """
    from ...errors import ProverError
    from . import qepcad

    pf = polyform_of(problem, ENCLOSURE_DIGITS[0])
    by_origin = {pf.origin[n]: n for n in pf.names}
    free = []
    for p in parameters:
        if p not in by_origin:
            known = ", ".join(str(pf.origin[n]) for n in pf.names if pf.kinds[n] == "variable")
            raise ProverError(f"--region parameter {p} is not a variable of the reduced statement "
                              f"(variables: {known or 'none'})")
        free.append(by_origin[p])
    status, text, parsed, qin = qepcad.region(pf, free, timeout=DEFAULT_TIMEOUT if timeout is None else timeout)
    out = {"status": status, "parameters": [str(p) for p in parameters], "input": qin,
           "reductions": pf.steps, "system": system_text(pf)}
    if status != "ok":
        out["formula"] = None
        out["reason"] = f"qepcad: {status}: {text}"
        return out
    out["qepcad_formula"] = text
    out["formula"] = str(parsed) if parsed is not None else text
    return out

