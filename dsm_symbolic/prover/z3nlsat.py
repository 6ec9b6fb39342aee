"""Z3's nlsat on the polynomial form: a decision procedure for nonlinear real arithmetic.

The universal statement ``for all v: G /\\ Dom ==> DefSt /\\ St`` is valid iff
``G /\\ Dom /\\ ~(DefSt /\\ St)`` is unsatisfiable.  Two queries tell a false statement from an
undefined one: ``G /\\ Dom /\\ DefSt /\\ ~St`` (a model is a counterexample) and
``G /\\ Dom /\\ ~DefSt`` (the statement is undefined somewhere on the domain).  Every term is built
from exact rationals (``RealVal("p/q")``), never from floats; the solver is the ``qfnra-nlsat``
tactic (complete for quantifier-free nonlinear real arithmetic).  Models are read exactly:
rationals as they are, algebraic numbers by a rational in their isolating interval, which the
caller re-checks in the original statement.
"""

from __future__ import annotations

import time
from fractions import Fraction

from ..errors import ProverError
from . import logic as L

INSTALL = "pip install 'z3-solver>=4.12'"


def load_z3():
    """The ``z3`` module, or a one-line :class:`ProverError` saying how to install it."""
    try:
        import z3
    except ImportError:
        raise ProverError(f"the decision procedure z3 (nlsat) needs the Python package z3-solver; "
                          f"install it with {INSTALL}") from None
    return z3


class Z3Encoder:
    """Exact Z3 terms for a :class:`~dsm_symbolic.prover.polyform.PolyForm`."""

    def __init__(self, pf, z3):
        self.pf = pf
        self.z3 = z3
        self.vars = [z3.Real(n) for n in pf.names]
        self._polys: dict = {}

    def poly(self, i):
        got = self._polys.get(i)
        if got is None:
            z3 = self.z3
            terms = []
            for exps, c in self.pf.polys[i].to_dict().items():
                t = z3.RealVal(f"{int(c.p)}/{int(c.q)}")
                for j, k in enumerate(exps):
                    k = int(k)
                    if k:
                        t = t * (self.vars[j] ** k if k > 1 else self.vars[j])
                terms.append(t)
            got = z3.Sum(terms) if len(terms) > 1 else terms[0]
            self._polys[i] = got
        return got

    def leaf(self, i):
        p = self.poly(i)
        op = self.pf.ops[i]
        return {"<": p < 0, "<=": p <= 0, ">": p > 0, ">=": p >= 0, "==": p == 0, "!=": p != 0}[op]

    def formula(self, f):
        z3 = self.z3
        tag = f[0]
        if tag == "T":
            return z3.BoolVal(True)
        if tag == "F":
            return z3.BoolVal(False)
        if tag == "and":
            return z3.And(*[self.formula(p) for p in f[1]])
        if tag == "or":
            return z3.Or(*[self.formula(p) for p in f[1]])
        if tag == "not":
            return z3.Not(self.formula(f[1]))
        return self.leaf(f[1])


def _value(z3, v) -> Fraction:
    """A rational value of a model entry: exact for rationals, else a rational inside the
    isolating interval of the algebraic number (precision 30 decimals)."""
    if z3.is_rational_value(v):
        return Fraction(int(v.numerator_as_long()), int(v.denominator_as_long()))
    if z3.is_algebraic_value(v):
        a = v.approx(30)
        return Fraction(int(a.numerator_as_long()), int(a.denominator_as_long()))
    raise ProverError(f"internal: z3 model value {v} is not a number")


def _candidates(v: Fraction) -> list:
    """Simple rationals to try for a variable whose model value is ``v`` (irrational, or the
    first choice failed): nearby integers, a nearby simple fraction, small numbers."""
    import math

    from .numbers import simplest_between

    out = [Fraction(round(v)), Fraction(math.floor(v)), Fraction(math.ceil(v)),
           simplest_between(v - Fraction(1, 8), v + Fraction(1, 8)), Fraction(0), Fraction(1), Fraction(-1)]
    return list(dict.fromkeys(out))[:6]


#: solver calls allowed in the search for a model with rational values of the variables
RATIONAL_BUDGET = 40


def _rational_model(z3, solver, enc, pf, m, deadline):
    """A model whose original variables are all rational, searched depth first: each variable
    fixed to its model value when that is rational, else to simple rationals near it (an
    irrational value on a thin set: (0, 0, -sqrt(3)) on x^2 + y^2 + z^2 = 3 gives (1, 1, 1)).
    Returns the model, or None within :data:`RATIONAL_BUDGET` solver calls."""
    names = [n for n in pf.names if pf.kinds[n] == "variable"]
    calls = [0]

    def value(model, n):
        return model.eval(enc.vars[pf.names.index(n)], model_completion=True)

    def dfs(k, model):
        if k == len(names):
            return model
        n = names[k]
        v = value(model, n)
        tries = [_value(z3, v)] if z3.is_rational_value(v) else []
        tries += [c for c in _candidates(_value(z3, v)) if c not in tries]
        for q in tries:
            if calls[0] >= RATIONAL_BUDGET or time.perf_counter() > deadline:
                return None
            calls[0] += 1
            solver.push()
            solver.add(enc.vars[pf.names.index(n)] == z3.RealVal(f"{q.numerator}/{q.denominator}"))
            if solver.check() == z3.sat:
                got = dfs(k + 1, solver.model())
                if got is not None:
                    return got
            solver.pop()
        return None

    return dfs(0, m)


def check(pf, formula, timeout=None, rational=False):
    """``("sat", model)``, ``("unsat", None)`` or ``("unknown", reason)`` for ``formula`` (a
    polyform formula) together with the graphs and enclosures of ``pf``; with ``rational``, a
    model with irrational values of the variables is replaced by a rational one where a short
    search finds it."""
    z3 = load_z3()
    enc = Z3Encoder(pf, z3)
    solver = z3.Then("simplify", "qfnra-nlsat").solver()
    t0 = time.perf_counter()
    if timeout is not None:
        solver.set("timeout", max(1, int(1000 * timeout)))
    solver.add(enc.formula(L.AND(pf.graphs, pf.enclosure_formula(), formula)))
    r = solver.check()
    if r == z3.sat:
        m = solver.model()
        if rational and any(not z3.is_rational_value(m.eval(v, model_completion=True))
                            for n, v in zip(pf.names, enc.vars) if pf.kinds[n] == "variable"):
            deadline = t0 + (timeout if timeout is not None else 60.0)
            m = _rational_model(z3, solver, enc, pf, m, deadline) or m
        model = {}
        exact = True
        for name, v in zip(pf.names, enc.vars):
            val = m.eval(v, model_completion=True)
            if not z3.is_rational_value(val):
                exact = False
            model[name] = _value(z3, val)
        return "sat", {"values": model, "exact": exact, "sexpr": str(m)}
    if r == z3.unsat:
        return "unsat", None
    return "unknown", solver.reason_unknown()


def decide(pf, timeout=None):
    """Decide the universal statement of ``pf``.

    Returns
    -------
    dict
        ``{"verdict": "VERIFIED"|"REFUTED"|"UNDEFINED"|"UNKNOWN", "model": {...}|None,
        "queries": [...], "seconds": s}``; ``REFUTED`` carries a model of
        ``G /\\ Dom /\\ DefSt /\\ ~St``.
    """
    t0 = time.perf_counter()
    queries = []
    if pf.vacuous:
        return {"verdict": "VERIFIED", "model": None, "queries": ["domain empty"], "seconds": 0.0}

    def left():
        return None if timeout is None else max(0.001, timeout - (time.perf_counter() - t0))

    if pf.defined != L.TRUE:
        # defined and true everywhere in one query: unsat iff both queries below are
        r, _ = check(pf, L.AND(pf.domain, L.NOT(L.AND(pf.defined, pf.statement))), left())
        queries.append({"query": "domain /\\ ~(defined /\\ statement)", "answer": r})
        if r == "unsat":
            return {"verdict": "VERIFIED", "model": None, "queries": queries,
                    "seconds": time.perf_counter() - t0}
    r, m = check(pf, L.AND(pf.domain, pf.defined, L.NOT(pf.statement)), left(), rational=True)
    queries.append({"query": "domain /\\ defined /\\ ~statement", "answer": r})
    if r == "sat":
        return {"verdict": "REFUTED", "model": m, "queries": queries, "seconds": time.perf_counter() - t0}
    if r == "unknown":
        return {"verdict": "UNKNOWN", "model": None, "queries": queries, "reason": f"z3: {m}",
                "seconds": time.perf_counter() - t0}
    if pf.defined != L.TRUE:
        r2, m2 = check(pf, L.AND(pf.domain, L.NOT(pf.defined)), left())
        queries.append({"query": "domain /\\ ~defined", "answer": r2})
        if r2 == "sat":
            return {"verdict": "UNDEFINED", "model": m2, "queries": queries, "seconds": time.perf_counter() - t0}
        if r2 == "unknown":
            return {"verdict": "UNKNOWN", "model": None, "queries": queries, "reason": f"z3: {m2}",
                    "seconds": time.perf_counter() - t0}
    return {"verdict": "VERIFIED", "model": None, "queries": queries, "seconds": time.perf_counter() - t0}


def witness(pf, formula, timeout=None):
    """A model of ``G /\\ formula`` (an existential witness), or None; ``("unknown", why)``."""
    return check(pf, formula, timeout)
