"""Satisfiability queries of nonlinear real arithmetic on the polynomial form, for any solver.

The universal statement ``for all v: G /\\ Dom ==> DefSt /\\ St`` is valid iff
``G /\\ Dom /\\ ~(DefSt /\\ St)`` is unsatisfiable.  Two queries tell a false statement from an
undefined one: ``G /\\ Dom /\\ DefSt /\\ ~St`` (a model is a counterexample) and
``G /\\ Dom /\\ ~DefSt`` (the statement is undefined somewhere on the domain).  When the statement
has definedness conditions, one query ``G /\\ Dom /\\ ~(DefSt /\\ St)`` is asked first: unsat iff
both are.

This module holds that logic once; a solver enters through a *session* (:class:`Session`): the
formula asserted in one solver instance, exact rational terms only, and models read exactly
(rationals as they are; an algebraic number as a rational inside its isolating interval, which the
caller re-checks in the original statement).  :mod:`.z3nlsat` (Z3's nlsat) and :mod:`.cvc5nra`
(cvc5's cylindrical algebraic coverings) provide the two sessions; they share no code of their
own, so the two methods stay independent where it matters: in the solver.
"""

from __future__ import annotations

import math
import os
import time
from fractions import Fraction

from . import logic as L


class Session:
    """One solver instance with a formula asserted.  The contract the solvers implement:

    * ``check()`` -> ``"sat"``, ``"unsat"`` or ``"unknown"``;
    * ``value(name)`` -> ``(Fraction, exact)`` of the current model (``exact`` False for an
      algebraic number, then a rational inside its isolating interval);
    * ``push()``, ``pop()``, ``fix(name, q)`` (assert ``name = q``, ``q`` a Fraction);
    * ``reason_unknown()`` and ``model_text()`` for the certificate.
    """

    def check(self) -> str:  # pragma: no cover - interface
        raise NotImplementedError


def _candidates(v: Fraction) -> list:
    """Simple rationals to try for a variable whose model value is ``v`` (irrational, or the
    first choice failed): nearby integers, a nearby simple fraction, small numbers."""
    from .numbers import simplest_between

    out = [Fraction(round(v)), Fraction(math.floor(v)), Fraction(math.ceil(v)),
           simplest_between(v - Fraction(1, 8), v + Fraction(1, 8)), Fraction(0), Fraction(1), Fraction(-1)]
    return list(dict.fromkeys(out))[:6]


#: solver calls allowed in the search for a model with rational values of the variables
RATIONAL_BUDGET = 40


def _snapshot(session, names) -> dict:
    return {n: session.value(n) for n in names}


def _rational_model(session, pf, deadline):
    """A model whose original variables are all rational, searched depth first: each variable
    fixed to its model value when that is rational, else to simple rationals near it (an
    irrational value on a thin set: (0, 0, -sqrt(3)) on x^2 + y^2 + z^2 = 3 gives (1, 1, 1)).
    Returns the snapshot of that model, or None within :data:`RATIONAL_BUDGET` solver calls."""
    names = [n for n in pf.names if pf.kinds[n] == "variable"]
    calls = [0]

    def dfs(k):
        if k == len(names):
            return _snapshot(session, pf.names)
        n = names[k]
        v, exact = session.value(n)
        tries = [v] if exact else []
        tries += [c for c in _candidates(v) if c not in tries]
        for q in tries:
            if calls[0] >= RATIONAL_BUDGET or time.perf_counter() > deadline:
                return None
            calls[0] += 1
            session.push()
            session.fix(n, q)
            if session.check() == "sat":
                got = dfs(k + 1)
                if got is not None:
                    return got
            session.pop()
        return None

    return dfs(0)


#: a query's hard limit: this many times its own time limit (the solver's) plus a margin, or
#: :data:`DEFAULT_HARD` seconds without one; past it the process solving it is stopped
HARD_FACTOR, HARD_MARGIN, DEFAULT_HARD = 2.0, 5.0, 120.0


_WARM: set = set()  # (process id, session class) whose solver has started in that process


def _warm(open_session) -> None:
    """The solver's start-up (``open_session.warm_up``) paid once per process, before the first
    child of :func:`check` is forked: each child would otherwise start the solver afresh."""
    key = (os.getpid(), open_session)
    if key not in _WARM:
        _WARM.add(key)
        warm = getattr(open_session, "warm_up", None)
        if warm is not None:
            warm()


def check(open_session, pf, formula, timeout=None, rational=False):
    """``("sat", model)``, ``("unsat", None)`` or ``("unknown", reason)`` for ``formula`` (a
    polyform formula) together with the graphs and enclosures of ``pf``.

    ``open_session(pf, formula, timeout)`` returns a :class:`Session` with the formula asserted.
    With ``rational``, a model with irrational values of the variables is replaced by a rational
    one where a short search finds it.  ``model`` is ``{"values": {name: Fraction}, "exact":
    bool, "sexpr": str}``.  The query runs in a child process stopped at a hard limit
    (:mod:`.isolated`): a solver that overruns its own limit gives ``unknown``.
    """
    from .isolated import HardLimit, call

    limit = DEFAULT_HARD if timeout is None else HARD_FACTOR * timeout + HARD_MARGIN
    _warm(open_session)
    try:
        return call(lambda: _check(open_session, pf, formula, timeout, rational), limit)
    except HardLimit as exc:
        return "unknown", str(exc)


def _check(open_session, pf, formula, timeout, rational):
    t0 = time.perf_counter()
    session = open_session(pf, L.AND(pf.graphs, pf.enclosure_formula(), formula), timeout)
    r = session.check()
    if r == "sat":
        snap = _snapshot(session, pf.names)
        text = session.model_text()
        if rational and any(not snap[n][1] for n in pf.names if pf.kinds[n] == "variable"):
            deadline = t0 + (timeout if timeout is not None else 60.0)
            better = _rational_model(session, pf, deadline)
            if better is not None:
                snap, text = better, session.model_text()
        return "sat", {"values": {n: v for n, (v, _) in snap.items()},
                       "exact": all(e for _, e in snap.values()), "sexpr": text}
    if r == "unsat":
        return "unsat", None
    return "unknown", session.reason_unknown()


def decide(open_session, pf, timeout=None, solver="z3"):
    """Decide the universal statement of ``pf`` with the solver behind ``open_session``.

    The queries of one decision run in one child process (:mod:`.isolated`), stopped at the
    hard limit of :func:`check` for the whole ``timeout``: a fork per decision rather than per
    query (a statement with definedness conditions asks two or three).

    Returns
    -------
    dict
        ``{"verdict": "VERIFIED"|"REFUTED"|"UNDEFINED"|"UNKNOWN", "model": {...}|None,
        "queries": [...], "seconds": s}``; ``REFUTED`` carries a model of
        ``G /\\ Dom /\\ DefSt /\\ ~St``.
    """
    from .isolated import HardLimit, call

    if pf.vacuous:
        return {"verdict": "VERIFIED", "model": None, "queries": ["domain empty"], "seconds": 0.0}
    t0 = time.perf_counter()
    limit = DEFAULT_HARD if timeout is None else HARD_FACTOR * timeout + HARD_MARGIN
    _warm(open_session)
    try:
        return call(lambda: _decide(open_session, pf, timeout, solver), limit)
    except HardLimit as exc:
        return {"verdict": "UNKNOWN", "model": None, "queries": [{"query": "the decision", "answer": "unknown"}],
                "seconds": time.perf_counter() - t0, "reason": f"{solver}: {exc}"}


def _decide(open_session, pf, timeout, solver):
    """:func:`decide` in this process: each query by :func:`_check`."""
    t0 = time.perf_counter()
    queries = []

    def left():
        return None if timeout is None else max(0.001, timeout - (time.perf_counter() - t0))

    def out(verdict, model=None, **extra):
        return {"verdict": verdict, "model": model, "queries": queries,
                "seconds": time.perf_counter() - t0, **extra}

    if pf.defined != L.TRUE:
        # defined and true everywhere in one query: unsat iff both queries below are
        r, _ = _check(open_session, pf, L.AND(pf.domain, L.NOT(L.AND(pf.defined, pf.statement))), left(), False)
        queries.append({"query": "domain /\\ ~(defined /\\ statement)", "answer": r})
        if r == "unsat":
            return out("VERIFIED")
    r, m = _check(open_session, pf, L.AND(pf.domain, pf.defined, L.NOT(pf.statement)), left(), True)
    queries.append({"query": "domain /\\ defined /\\ ~statement", "answer": r})
    if r == "sat":
        return out("REFUTED", m)
    if r == "unknown":
        return out("UNKNOWN", reason=f"{solver}: {m}")
    if pf.defined != L.TRUE:
        r2, m2 = _check(open_session, pf, L.AND(pf.domain, L.NOT(pf.defined)), left(), False)
        queries.append({"query": "domain /\\ ~defined", "answer": r2})
        if r2 == "sat":
            return out("UNDEFINED", m2)
        if r2 == "unknown":
            return out("UNKNOWN", reason=f"{solver}: {m2}")
    return out("VERIFIED")
