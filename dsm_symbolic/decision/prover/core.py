"""``prove``: reduce, run the requested methods, re-check counterexamples, combine.

Soundness rules:

* VERIFIED only if every requested method verified (an identity, which enclosures cannot
  prove, may rest on the exact method alone; ``method`` then says so);
* REFUTED only with a counterexample that re-checks exactly in the *original* statement and
  assumptions (symbol declarations included); a counterexample that fails the re-check demotes
  its method to UNDECIDED;
* a method verifying what another refutes gives UNDECIDED, "methods disagree: ...";
* with the default methods, a method that is inconclusive (UNDECIDED: its box budget
  exhausted, its timeout reached, a form it does not take) while another verified does not
  block a VERIFIED: the independent decision procedures not yet run (Z3, then cvc5) are run
  until two methods verify (:func:`_confirm`); VERIFIED then needs those two and no method
  that refutes, and ``method`` names the one that was inconclusive.  Methods the caller names
  (``methods``, or ``dsm check --prover-methods``) must all verify, as before;
* with the default methods beyond two variables, Z3 and cvc5 run first and QEPCAD B after them
  (:func:`_run_methods`), and QEPCAD B only where its answer can change the verdict: its full
  limit where one of them verified and the other was inconclusive, a short budget where they
  decided (a quick disagreement still makes the verdict UNDECIDED), not at all where they
  disagree or were both inconclusive.
"""

from __future__ import annotations

import time

import sympy as sp

from ...errors import ProverError
from .witness import recheck
from .frontend import MAX_VARIABLES, build_problem
from .result import NOT_APPLICABLE, MethodResult, ProofResult
from .transcendental import has_transcendental, prove_transcendental
from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED


def _run_exact(problem, *, max_depth=None, deadline=None):
    from .exact import ExactMethod

    return ExactMethod(problem, deadline=deadline).run()


def _run_interval(problem, *, max_depth=None, deadline=None):
    from .interval import IntervalMethod

    return IntervalMethod(problem, max_depth=max_depth, deadline=deadline).run()


def _run_qepcad(problem, *, max_depth=None, deadline=None):
    from .qe import run_qepcad_method

    return run_qepcad_method(problem, deadline=deadline)


def _run_z3(problem, *, max_depth=None, deadline=None):
    from .qe import run_z3_method

    return run_z3_method(problem, deadline=deadline)


def _run_cvc5(problem, *, max_depth=None, deadline=None):
    from .qe import run_cvc5_method

    return run_cvc5_method(problem, deadline=deadline)


#: method name -> runner(problem, *, max_depth, deadline) -> MethodResult
METHODS = {"exact": _run_exact, "interval": _run_interval, "qepcad": _run_qepcad, "z3": _run_z3,
           "cvc5": _run_cvc5}
#: the methods limited to at most two variables after the reductions
TWO_VARIABLE_METHODS = ("exact", "interval")
#: the decision procedures in any number of variables that the project's own dependencies install
#: (Z3's nlsat and cvc5's cylindrical algebraic coverings: two code bases, both from PyPI)
PIP_QE_METHODS = ("z3", "cvc5")


def qe_methods() -> tuple:
    """The decision procedures run by default beyond two variables: QEPCAD B as well where it is
    on PATH (a third, independent procedure; looked up at each call, so hiding it from PATH
    takes it out), then Z3 and cvc5, which every installation has."""
    from .qepcad import qepcad_available

    return (("qepcad",) if qepcad_available() else ()) + PIP_QE_METHODS


def _summary(res: MethodResult) -> str:
    if res.reason.startswith(f"{res.name}: "):  # a reason that names its method already
        return res.reason
    return f"{res.name}: {res.reason}" if res.reason else f"{res.name}: {res.verdict}"


#: seconds each confirming decision procedure of :func:`_confirm` may take when the caller set no
#: timeout (it runs only where another method was inconclusive: a bounded extra cost)
CONFIRM_SECONDS = 30.0

#: methods set by :func:`set_default_methods` (``dsm proofs --prover-methods``), else None
_DEFAULT_OVERRIDE = None


def set_default_methods(methods) -> None:
    """Run ``methods`` wherever a caller names none (exact and interval are left out beyond two
    variables, where they do not apply); ``None`` restores :func:`default_methods`."""
    global _DEFAULT_OVERRIDE
    if methods is not None:
        methods = tuple(m.strip() for m in methods)
        bad = [m for m in methods if m not in METHODS]
        if bad or not methods:
            raise ProverError(f"prover methods {','.join(methods)!r}: unknown method {bad[0] if bad else ''!r}; "
                              f"choose from {', '.join(sorted(METHODS))}")
    _DEFAULT_OVERRIDE = methods


def default_methods(nvars: int) -> tuple:
    """The methods run when none are named: exact and interval in at most two variables (fast,
    and what the paper's claims use), Z3 nlsat and cvc5 beyond, with QEPCAD B where it is on
    PATH (:func:`qe_methods`)."""
    if _DEFAULT_OVERRIDE is not None:
        chosen = tuple(m for m in _DEFAULT_OVERRIDE if nvars <= MAX_VARIABLES or m not in TWO_VARIABLE_METHODS)
        if chosen:
            return chosen
    return TWO_VARIABLE_METHODS if nvars <= MAX_VARIABLES else qe_methods()


def _has_gamma_constant(problem) -> bool:
    return problem.original_statement.has(sp.gamma) or any(
        getattr(a, "has", lambda *_: False)(sp.gamma) for a in problem.original_assumptions)


def prove(statement, assumptions=(), *, methods=None, max_depth=None,
          timeout=None) -> ProofResult:
    """Decide ``for all points of D: statement`` where D is given by ``assumptions``.

    Parameters
    ----------
    statement : sympy Boolean
        Relations (<, <=, >, >=, Eq, Ne) joined by And, Or, Not, Implies, Equivalent, over real
        symbols; expressions are rational functions with rational powers (sqrt), Abs, Max, Min,
        and the constants pi and E.
    assumptions : iterable of sympy Booleans
        The domain D.  Symbol declarations (``positive=True`` ...) are added.  ``Eq(x, e)`` with a
        symbol ``x`` is substituted.
    methods : tuple of str, optional
        Any of ``"exact"``, ``"interval"`` (at most two variables after the reductions),
        ``"qepcad"``, ``"z3"``, ``"cvc5"`` (any number); every requested method must verify.  Default:
        :func:`default_methods` of the number of variables, where an inconclusive method does not
        block two others that verify (:func:`_confirm`).
    max_depth : int, optional
        Bisection depth per variable of the interval method.
    timeout : float, optional
        Seconds; a method still running then answers UNDECIDED.

    Returns
    -------
    ProofResult

    Raises
    ------
    ProverError
        Unsupported function or connective, more than two variables after the reductions for
        exact or interval, unknown method, a decision procedure that is not installed.
    """
    t0 = time.perf_counter()
    if methods is not None:
        methods = _checked_methods(methods)
    if has_transcendental(statement, assumptions):  # asin, tan, exp ...: reduced to algebraic leaves
        got = prove_transcendental(statement, assumptions, prove=prove, methods=methods, timeout=timeout)
        if got is not None:
            return got
    limited = methods is not None and any(m in TWO_VARIABLE_METHODS for m in methods)
    problem = build_problem(statement, assumptions, max_variables=MAX_VARIABLES if limited else None)
    chosen = methods is None and _DEFAULT_OVERRIDE is None  # named methods must all verify
    if methods is None:
        methods = _chosen_methods(problem)
    deadline = None if timeout is None else t0 + float(timeout)
    results = _run_methods(problem, methods, chosen, max_depth, deadline)
    full_points = _recheck_counterexamples(problem, results)
    confirmed = chosen and _confirm(problem, results, deadline)
    if confirmed:
        full_points = _recheck_counterexamples(problem, results, full_points)
    verdict, method, reason, counterexample = _combine(results, full_points, tolerate=confirmed)
    return ProofResult(
        verdict=verdict,
        method=method,
        methods={n: r.as_dict() for n, r in results.items()},
        certificate={n: r.certificate for n, r in results.items()},
        counterexample=counterexample,
        steps=list(problem.reductions),
        reason=reason,
        seconds=time.perf_counter() - t0,
        problem=problem,
        variables=[v.name for v in problem.variables],
    )


#: seconds QEPCAD B is given, by default, where Z3 and cvc5 have decided a statement: a third
#: opinion where it comes quickly (most of its runs take milliseconds), so that a disagreement
#: still shows; a slower run is stopped, inconclusive, and does not block the two
AGREED_QEPCAD_SECONDS = 2.0


def _qepcad_role(got) -> str:
    """What QEPCAD B can still change, given Z3's and cvc5's results ``got``: ``"decide"`` (one
    verified, the other was inconclusive: QEPCAD B verifying makes two), ``"check"`` (both
    verified, or one refuted with an exact counterexample and the other did not verify: it can
    only disagree, so it gets :data:`AGREED_QEPCAD_SECONDS`), or ``"none"``: they disagree
    (UNDECIDED whatever it says) or neither decided (a VERIFIED needs two methods, a REFUTED a
    point, which QEPCAD B does not give)."""
    v = sorted(str(got[m].verdict) for m in PIP_QE_METHODS)
    if v == sorted([str(VERIFIED), str(UNDECIDED)]):
        return "decide"
    if str(VERIFIED) in v and str(REFUTED) in v:
        return "none"
    if v == [str(VERIFIED)] * 2 or str(REFUTED) in v:
        return "check"
    return "none"


def _run_methods(problem, methods, chosen, max_depth, deadline) -> dict:
    """Each method's result on ``problem``, keyed in the order of ``methods``.

    With the default methods (``chosen``), Z3 and cvc5 run before QEPCAD B, which is run only
    where its answer can change the verdict, and for as long as :func:`_qepcad_role` says;
    every method named by a caller runs to its full time limit."""
    if not chosen or "qepcad" not in methods or any(m not in methods for m in PIP_QE_METHODS):
        return {m: METHODS[m](problem, max_depth=max_depth, deadline=deadline) for m in methods}
    got = {m: METHODS[m](problem, max_depth=max_depth, deadline=deadline) for m in methods if m != "qepcad"}
    role = _qepcad_role(got)
    if role == "check":
        end = time.perf_counter() + AGREED_QEPCAD_SECONDS
        q = METHODS["qepcad"](problem, max_depth=max_depth, deadline=end if deadline is None else min(deadline, end))
        if q.verdict == UNDECIDED:
            q.reason = f"given {AGREED_QEPCAD_SECONDS:g} s once z3 and cvc5 had decided: " + q.reason
        got["qepcad"] = q
    elif role == "decide":
        got["qepcad"] = METHODS["qepcad"](problem, max_depth=max_depth, deadline=deadline)
    return {m: got[m] for m in methods if m in got}


def _checked_methods(methods) -> tuple:
    """``methods`` as a tuple, each a known method (at least one)."""
    methods = tuple(methods)
    if not methods:
        raise ProverError("methods=() must name at least one method")
    for m in methods:
        if m not in METHODS:
            raise ProverError(f"unknown method {m!r}; choose from {', '.join(sorted(METHODS))}")
    return methods


def _chosen_methods(problem) -> tuple:
    """The methods run on ``problem`` when the caller names none."""
    methods = default_methods(len(problem.variables))
    if methods == TWO_VARIABLE_METHODS and _has_gamma_constant(problem):
        # the exact method eliminates pi but not Gamma values (2 Gamma(5/4)/(sqrt(pi)
        # Gamma(7/4)) of the power relays): the decision procedures treat every named
        # constant as a variable inside its rational enclosure (.qe), in any dimension
        methods = qe_methods()
    return methods


def _confirm(problem, results, deadline) -> bool:
    """Some method verified, none refuted, and another was inconclusive: run the independent
    decision procedures not yet run (:data:`PIP_QE_METHODS`) until two methods verify or one
    refutes (each within :data:`CONFIRM_SECONDS` unless the caller set a timeout).  True if the
    combination may tolerate the inconclusive method: two methods verify (perhaps already: Z3 and
    cvc5 where QEPCAD B timed out), or one that ran refutes (a disagreement, UNDECIDED)."""
    verdicts = [r.verdict for r in results.values()]
    if REFUTED in verdicts or VERIFIED not in verdicts or UNDECIDED not in verdicts:
        return False
    enough = verdicts.count(VERIFIED) >= 2
    for m in PIP_QE_METHODS:
        if enough:
            break
        if m in results:
            continue
        end = deadline if deadline is not None else time.perf_counter() + CONFIRM_SECONDS
        try:
            results[m] = METHODS[m](problem, deadline=end)
        except ProverError as exc:  # not installed, or a form it does not take
            results[m] = MethodResult(m, UNDECIDED, reason=str(exc).splitlines()[0])
        got = [r.verdict for r in results.values()]
        if REFUTED in got:
            return True
        enough = got.count(VERIFIED) >= 2
    return enough


def _recheck_counterexamples(problem, results, done=None) -> dict:
    """Each refuting method's point re-checked exactly in the original statement: ``{method:
    full point}`` of those that re-check; a method whose point fails is demoted to UNDECIDED.
    ``done``: the points of methods already re-checked (kept, not re-checked again)."""
    full_points = dict(done or {})
    for name, r in results.items():
        if name in full_points:
            continue
        if r.verdict == REFUTED and r.point is None and r.certificate.get("counterexample_exists"):
            continue  # a decision without a point (QEPCAD): it needs another method's witness
        if r.verdict == REFUTED:
            ok, why, full = recheck(problem, problem.witness_point(r.point or {}))
            if ok:
                full_points[name] = full
            else:
                r.verdict = UNDECIDED
                r.reason = f"counterexample {_fmt(full)} failed the exact re-check: {why}"
    return full_points


def _combine(results, full_points, tolerate=False):
    """The combined ``(verdict, method, reason, counterexample)`` of the methods' results.
    ``tolerate``: an inconclusive method does not block two that verified (:func:`_confirm`)."""
    verdicts = {n: r.verdict for n, r in results.items()}
    if tolerate and REFUTED not in verdicts.values() and list(verdicts.values()).count(VERIFIED) >= 2:
        ver = [n for n, v in verdicts.items() if v == VERIFIED]
        left = [n for n, v in verdicts.items() if v != VERIFIED]
        return (VERIFIED, "+".join(ver) + f" ({', '.join(left)} inconclusive)",
                "; ".join(_summary(results[n]) for n in ver)
                + "; two independent methods verified it and none refuted it ("
                + "; ".join(_summary(results[n]) for n in left) + ")", None)
    counterexample = None
    if VERIFIED in verdicts.values() and REFUTED in verdicts.values():
        verdict = UNDECIDED
        parts = []
        for n, r in results.items():
            extra = f" at {_fmt(full_points[n])}" if n in full_points else ""
            parts.append(f"{n}={r.verdict}{extra}")
        reason = "methods disagree: " + ", ".join(parts)
        method = "+".join(results)
    elif REFUTED in verdicts.values() and not full_points:
        verdict = UNDECIDED
        method = "+".join(results)
        reason = ("a counterexample exists, but no method found a rational one that re-checks: "
                  + "; ".join(_summary(r) for r in results.values()))
    elif full_points:
        verdict = REFUTED
        first = next(n for n in results if n in full_points)
        counterexample = {s.name: str(v) for s, v in sorted(full_points[first].items(), key=lambda kv: kv[0].name)}
        method = "+".join(n for n, r in results.items() if r.verdict == REFUTED)
        reason = (f"counterexample {_fmt(full_points[first])} (re-checked exactly)" if full_points[first] else
                  "false at every point of the domain: the statement is False under the declarations "
                  "of its symbols, with no variable left to choose (re-checked exactly)")
    elif all(v in (VERIFIED, NOT_APPLICABLE) for v in verdicts.values()) and VERIFIED in verdicts.values():
        verdict = VERIFIED
        ver = [n for n, v in verdicts.items() if v == VERIFIED]
        na = [n for n, v in verdicts.items() if v == NOT_APPLICABLE]
        method = "+".join(ver) + (f" ({', '.join(na)} not applicable: identity)" if na else "")
        reason = "; ".join(_summary(results[n]) for n in ver)
    else:
        verdict = UNDECIDED
        method = "+".join(results)
        reason = "; ".join(_summary(r) for r in results.values() if r.verdict != VERIFIED) or "undecided"
        agreed = [n for n, v in verdicts.items() if v == VERIFIED]
        if agreed:
            reason += (f"; {' and '.join(agreed)} VERIFIED it, and a VERIFIED needs every method "
                       "run to agree")
    return verdict, method, reason, counterexample


def prove_exists(statement, assumptions=(), **kw) -> ProofResult:
    """Decide ``there is a point of D where statement holds`` (D given by ``assumptions``).

    It is the negation of ``for all points of D: not statement``: that universal statement
    REFUTED (a point re-checked exactly to satisfy the assumptions and make ``not statement``
    false, so ``statement`` defined and true there) gives VERIFIED with the point as
    ``witness``; VERIFIED gives REFUTED (no such point); UNDECIDED stays.  Keywords as
    :func:`prove`.
    """
    res = prove(sp.Not(statement), assumptions, **kw)
    flipped = {VERIFIED: REFUTED, REFUTED: VERIFIED}.get(res.verdict, UNDECIDED)
    witness = res.counterexample
    if flipped == VERIFIED:
        reason = f"witness {', '.join(f'{k}={v}' for k, v in witness.items())} (re-checked exactly)"
    elif flipped == REFUTED:
        reason = "no point of the domain satisfies the statement: " + res.reason
    else:
        reason = res.reason
    out = ProofResult(verdict=flipped, method=res.method, methods=res.methods, certificate=res.certificate,
                      counterexample=None, steps=res.steps, reason=reason, seconds=res.seconds,
                      problem=res.problem, variables=res.variables)
    out.__dict__["witness"] = witness
    return out


def _fmt(point) -> str:
    return ", ".join(f"{k}={v}" for k, v in sorted(point.items(), key=lambda kv: kv[0].name))
