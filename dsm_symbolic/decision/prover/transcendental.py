"""Statements with ``asin``, ``acos``, ``atan``, ``tan``, ``sin``, ``cos``, ``exp``, ``log``:
reduced to algebraic statements the prover's methods decide, and refuted only at certified
points.

The reductions, each recorded as a :class:`~.problem.Reduction`:

1. ``eliminate-linear``: an equality assumption ``a v + b = 0`` linear in a symbol ``v`` that no
   function's argument holds, with ``b`` a nonzero number (so ``a != 0`` wherever it holds), is
   solved, ``v = -b/a`` substituted everywhere (``v``'s declaration becomes an assumption on
   ``-b/a``);
2. ``relax``: a relation of the statement with no transcendental function is decided under the
   assumptions that hold none (dropping assumptions only enlarges the domain);
3. ``change-of-variable``: where the relation's functions share one argument ``u``, linear in a
   variable ``w`` with a coefficient of fixed sign, ``w`` is replaced by ``u`` (a bijection);
   the relation must then depend on ``u`` alone, over an interval that holds every value ``u``
   takes on the domain (its one-variable bounds and the exact bounds of ``u`` from the
   variables' bounds; the other assumptions are dropped);
4. the one-variable rules of :class:`~.transcendental_sign.SignProver` (inverse function,
   factors, monotonicity), down to algebraic leaves.

Independent confirmation: every leaf is a statement decided by the prover itself, so VERIFIED
there needs its two independent methods (exact and interval, or the decision procedures).  The
reductions above are shared by both, as the frontend's reductions are; no second method proves
the transcendental statement itself.  As a spot check the original statement is evaluated at up
to :data:`MAX_POINTS` rational points of the domain in arb balls: a point where every assumption
is certified true and the statement certified false is a counterexample (REFUTED, whatever the
reductions say: a VERIFIED meeting one is UNDECIDED, "methods disagree"); sampling never
proves anything.
"""

from __future__ import annotations

import itertools
import time
from types import SimpleNamespace

import sympy as sp

from ...errors import ProverError
from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED
from .exprs import RELATIONS, rationalize_floats
from .facts import Facts
from .frontend import _flatten_assumptions, _split_bounds, _symbol_assumptions
from .problem import Reduction
from .result import ProofResult
from .transcendental_sign import (
    Interval,
    SignProver,
    constant_sign,
    domain_conditions,
    less_equal,
    transcendental_atoms,
)

#: rational points of the spot check, at most
MAX_POINTS = 160
#: algebraic leaves one statement may ask the prover for, at most (the rules branch)
MAX_LEAVES = 80
METHOD = "transcendental"


def has_transcendental(statement, assumptions=()) -> bool:
    """Does the statement or an assumption hold one of the functions this method takes?"""
    parts = [statement] + list(assumptions if not isinstance(assumptions, sp.Basic) else (assumptions,))
    return any(isinstance(p, sp.Basic) and transcendental_atoms(p) for p in parts)


def _relations_of(b):
    """The relations of a conjunction (``Not`` of a relation as its negation: proved where
    defined, refuted where the relation is certified true), or None for another connective."""
    if type(b) in RELATIONS:
        return [b]
    if isinstance(b, sp.Not) and type(b.args[0]) in RELATIONS:
        return [b.args[0].negated]
    if isinstance(b, sp.And):
        out = []
        for a in b.args:
            got = _relations_of(a)
            if got is None:
                return None
            out += got
        return out
    return None


def prove_transcendental(statement, assumptions=(), *, prove, methods=None, timeout=None):
    """Decide ``for all points of D: statement`` (as :func:`.core.prove`) for a conjunction of
    relations under a conjunction of relations; ``prove`` decides the algebraic leaves.  None
    where the form is not one this method takes (another connective, a function outside
    :data:`~.transcendental_sign.FUNCTIONS` or one with an argument that is not real)."""
    t0 = time.perf_counter()
    if isinstance(assumptions, sp.Basic):
        assumptions = (assumptions,)
    original = (statement, tuple(assumptions))
    statement = rationalize_floats(statement)
    hyps = [rationalize_floats(h) for h in _flatten_assumptions(list(assumptions))]
    rels = _relations_of(statement)
    if rels is None or any(_relations_of(h) is None for h in hyps) or not _supported(statement, hyps):
        return None
    symbols = set(statement.free_symbols).union(*[h.free_symbols for h in hyps])
    try:
        hyps = _symbol_assumptions(symbols) + hyps
    except ProverError:
        return None
    deadline = None if timeout is None else t0 + float(timeout)
    run = _Run(prove, methods, deadline)
    original_hyps, original_rels = list(hyps), rels
    hyps, eliminated, solved = _eliminate(hyps, run.steps)
    rels = [r.xreplace(eliminated) for r in rels]
    domain = [(g.xreplace(eliminated), op) for r in original_rels for g, op in domain_conditions(r.lhs - r.rhs)]
    point = _counterexample(original_rels, original_hyps, solved, rels + hyps, eliminated)
    proved, why = run.all_hold(rels, domain, hyps)
    return _result(original, run, proved, why, point, eliminated, time.perf_counter() - t0)


def _supported(statement, hyps) -> bool:
    for b in [statement] + hyps:
        for r in _relations_of(b):
            for e in (r.lhs, r.rhs):
                for f in e.atoms(sp.Function):
                    if not isinstance(f, (sp.Abs, sp.Max, sp.Min)) and f not in transcendental_atoms(e):
                        return False
                if e.has(sp.I, sp.zoo, sp.nan, sp.oo):
                    return False
    return True


class _Run:
    """The leaves decided by the prover, the reduction steps, the deadline."""

    def __init__(self, prove, methods, deadline):
        self.prove, self.methods, self.deadline = prove, methods, deadline
        self.steps: list[Reduction] = []
        self.leaves: list[dict] = []
        self.notes: list[str] = []
        self.calls = 0

    def decide(self, relation, hyps) -> bool:
        self.calls += 1
        if self.calls > MAX_LEAVES:
            if self.calls == MAX_LEAVES + 1:
                self.notes.append(f"stopped after {MAX_LEAVES} algebraic leaves")
            return False
        left = None if self.deadline is None else max(0.05, self.deadline - time.perf_counter())
        try:
            res = self.prove(relation, tuple(hyps), methods=self.methods, timeout=left)
        except ProverError as exc:
            self.notes.append(f"{relation}: {str(exc).splitlines()[0]}")
            return False
        if res.verdict == VERIFIED:
            self.leaves.append({"statement": str(relation), "assumptions": [str(h) for h in hyps],
                                "method": res.method})
        return res.verdict == VERIFIED

    def all_hold(self, rels, domain, hyps):
        """(True, "") if every relation and every domain condition is proved, else (False, why)."""
        for g, op in domain:
            rel = _as_relation(g, op)
            if not self.relation_holds(rel, hyps):
                return False, f"not shown defined on the domain: {rel}"
        for r in rels:
            if not self.relation_holds(r, hyps):
                return False, f"no reduction proved {r}"
        return True, ""

    def relation_holds(self, rel, hyps) -> bool:
        if rel is sp.true:
            return True
        if type(rel) not in RELATIONS:
            return False
        op = RELATIONS[type(rel)]
        if op == "==":
            return False
        f = rel.lhs - rel.rhs
        plain = [h for h in hyps if not transcendental_atoms(h)]
        if not transcendental_atoms(f):
            if len(plain) < len(hyps):
                self.steps.append(Reduction("relax", sp.And(*hyps), sp.And(*plain)))
            return self.decide(rel, plain)
        reduced = _one_variable(f, hyps, self.steps)
        if reduced is None:
            self.notes.append(f"{rel}: its functions have no common argument linear in a variable, "
                              "or it depends on more than that argument")
            return False
        g, x, interval = reduced
        sp_ = SignProver(x, interval, self.decide, self.deadline)
        ok = sp_.defined(g, 0) and sp_.holds(g, op)
        self.notes.extend(sp_.steps)
        return ok


def _as_relation(g, op):
    return {">": sp.StrictGreaterThan, ">=": sp.GreaterThan, "!=": sp.Unequality}[op](g, 0, evaluate=False)


def _eliminate(hyps, steps):
    """Step 1: the equalities linear in a symbol outside every function, solved and substituted:
    ``(assumptions left, {symbol: value}, the original equalities solved)``."""
    subs: dict = {}
    pairs = [(h, h) for h in hyps]  # (as given, as substituted so far)
    solved = []
    changed = True
    while changed:
        changed = False
        for given, h in pairs:
            got = _linear_solution(h) if isinstance(h, sp.Equality) else None
            if got is None:
                continue
            v, value, a = got
            rep = {v: value}
            # where the equality is defined, as an assumption (T/x = 1 holds only where x != 0)
            kept = [(given, _as_relation(g, op)) for g, op in domain_conditions(h.lhs - h.rhs)]
            pairs = [(g, x.xreplace(rep)) for g, x in pairs + kept if g is not given or x is not h]
            pairs = [(g, x) for g, x in pairs if x is not sp.true]
            subs = {k: e.xreplace(rep) for k, e in subs.items()}
            subs[v] = value
            solved.append(given)
            steps.append(Reduction("eliminate-linear", h, sp.Eq(v, value), (sp.Ne(a, 0),)))
            changed = True
            break
    return [x for _g, x in pairs], subs, solved


def _linear_solution(h):
    """``(v, -b/a, a)`` for ``h: a v + b = 0`` with ``b`` a nonzero number, else None."""
    e = sp.expand(h.lhs - h.rhs)
    inside = set().union(*[f.free_symbols for f in transcendental_atoms(e)]) if transcendental_atoms(e) else set()
    for v in sorted(e.free_symbols - inside, key=lambda s: s.name):
        a = sp.expand(e.diff(v))
        if a == 0 or v in a.free_symbols:
            continue
        b = sp.expand(e - a * v)
        if v in b.free_symbols or not (b.is_Rational and b != 0):
            continue
        return v, -b / a, a
    return None


def _one_variable(f, hyps, steps):
    """Step 3: ``(g, x, interval)``: ``f`` as ``g(x)`` of one variable over an interval holding
    every value of ``x`` on the domain, or None."""
    args = {a.args[0] for a in transcendental_atoms(f)}
    if len(args) != 1:
        return None
    (u,) = args
    bounds, nonzero, _rels, _other = _split_bounds([h for h in hyps if not transcendental_atoms(h)])
    facts = Facts(bounds, nonzero)
    if u.is_Symbol:
        x, g, u_hyps = u, f, hyps
    else:
        changed = _change_variable(u, f, hyps, facts)
        if changed is None:
            return None
        x, g, u_hyps, step = changed
        steps.append(step)
    if g.free_symbols - {x}:
        return None
    interval = _interval(x, [h for h in u_hyps if h.free_symbols <= {x}], facts.of(u))
    if interval is None:
        return None
    return g, x, interval


def _change_variable(u, f, hyps, facts):
    """``(x, f(x), hypotheses in x, step)`` with ``w`` replaced by ``(x - d)/c`` where
    ``u = c w + d`` and the sign of ``c`` is fixed by the bounds, or None."""
    x = sp.Dummy("u", real=True)
    for w in sorted(u.free_symbols, key=lambda s: s.name):
        c = sp.cancel(u.diff(w))
        if w in c.free_symbols:
            continue
        s = constant_sign(c) if c.is_number else facts.sign(c)
        if not s:
            continue
        d = sp.expand(u - c * w)
        rep = {w: (x - d) / c}
        g = f.xreplace(rep)
        if g.free_symbols - {x}:
            g = sp.cancel(sp.together(g))
        if g.free_symbols - {x}:
            continue
        return x, g, [h.xreplace(rep) for h in hyps], Reduction(
            "change-of-variable", sp.Eq(x, u), f, (sp.Ne(c, 0),))
    return None


def _interval(x, rels, bound) -> Interval | None:
    """The interval of ``x`` from its linear bounds among ``rels`` and the exact ``bound``."""
    lo, hi, lo_open, hi_open = _end(bound.lo, True), _end(bound.hi, False), bound.lo_open, bound.hi_open
    for r in rels:
        got = _linear_bound(x, r)
        if got is None:
            continue
        side, c, is_open = got
        if side == "ne":  # x != c at a closed end opens it
            lo_open, hi_open = lo_open or c == lo, hi_open or c == hi
            continue
        if side == "lo" and (less_equal(lo, c, strict=True) or (c == lo and is_open)):
            lo, lo_open = c, is_open
        if side == "hi" and (less_equal(c, hi, strict=True) or (c == hi and is_open)):
            hi, hi_open = c, is_open
    if not less_equal(lo, hi, strict=True):
        return None
    return Interval(lo, hi, lo_open or lo == -sp.oo, hi_open or hi == sp.oo)


def _end(v, low):
    if v in (float("inf"), float("-inf")):
        return -sp.oo if low else sp.oo
    return sp.Rational(v.numerator, v.denominator)


def _linear_bound(x, r):
    """``("lo" | "hi" | "ne", c, open)`` for ``x op c`` (any constant ``c``, pi included), else
    None."""
    if type(r) not in RELATIONS or RELATIONS[type(r)] == "==":
        return None
    e = sp.expand(r.lhs - r.rhs)
    a = e.diff(x)
    if not a.is_number or a == 0 or transcendental_atoms(e) or not (e - a * x).is_number:
        return None
    s = constant_sign(a)
    if not s:
        return None
    c = -(e - a * x) / a
    op = RELATIONS[type(r)]
    if op == "!=":
        return "ne", c, True
    if s < 0:
        op = {"<": ">", "<=": ">=", ">": "<", ">=": "<="}[op]
    return ("hi" if op in ("<", "<=") else "lo"), c, op in ("<", ">")


# ----------------------------------------------------------------------------- certified points


def _truth(rel, point):
    """True / False where the relation's truth at ``point`` is certified, None otherwise."""
    d = (rel.lhs - rel.rhs).xreplace(point)
    s = constant_sign(d)
    if s is None:
        return None
    return s in {"<": (-1,), "<=": (-1, 0), ">": (1,), ">=": (0, 1), "==": (0,), "!=": (-1, 1)}[RELATIONS[type(rel)]]


def _counterexample(rels, hyps, solved, reduced, eliminated):
    """A rational point where every assumption ``hyps`` (as given) is certified true and a
    relation ``rels`` certified false, or None.  The points range over the variables left in
    ``reduced``; each eliminated symbol takes its value from its formula (finite there), so the
    equalities ``solved`` hold wherever their domain conditions are certified."""
    names = sorted(set().union(*[r.free_symbols for r in reduced]), key=lambda s: s.name)
    if not names:
        return None
    per = max(3, int(MAX_POINTS ** (1.0 / len(names))))
    grids = []
    for v in names:
        own = [h for h in reduced if h.free_symbols == {v} and not transcendental_atoms(h)]
        interval = _interval(v, own, Facts({}, frozenset()).of(v))
        grids.append(_grid(interval, per) if interval is not None else [])
    checks = [_as_relation(g, op) for h in solved for g, op in domain_conditions(h.lhs - h.rhs)]
    given = [h for h in hyps if not any(h is e for e in solved)] + checks
    for values in itertools.islice(itertools.product(*grids), MAX_POINTS):
        point = dict(zip(names, values))
        full = {**point, **{k: e.xreplace(point) for k, e in eliminated.items()}}
        if any(constant_sign(e) is None for k, e in full.items() if k in eliminated):
            continue
        if all(_truth(h, full) is True for h in given) and any(_truth(r, full) is False for r in rels):
            return point
    return None


def _grid(interval: Interval, n):
    """About ``n`` rational values in ``interval``: its closed ends, evenly spaced points, and
    points approaching each end (where the counterexamples of a tight bound are)."""
    lo, hi = (_rational_near(e) for e in (interval.lo, interval.hi))
    ends = ([lo] if not interval.lo_open else []) + ([hi] if not interval.hi_open else [])
    k = max(1, (n - len(ends)) // 3)
    if lo is not None and hi is not None:
        w = hi - lo
        inner = [lo + w * sp.Rational(j, k + 1) for j in range(1, k + 1)]
        near = [p for j in range(1, k + 1) for p in (lo + w / 2 ** (j + 1), hi - w / 2 ** (j + 1))]
    else:
        steps = [sp.Rational(2) ** (j - k // 2) for j in range(2 * k)]
        if lo is not None:
            inner, near = [lo + s for s in steps], []
        elif hi is not None:
            inner, near = [hi - s for s in steps], []
        else:
            inner, near = [sp.S.Zero], [p for s in steps for p in (s, -s)]
    return list(dict.fromkeys(ends + inner + near))


def _rational_near(e):
    """A rational at (or within 10^-8 of) a finite end; None for an infinite one."""
    from ..exact.intervals import enclose

    if e in (sp.oo, -sp.oo):
        return None
    if e.is_Rational:
        return e
    lo, _hi = enclose(e, prec=64)
    return sp.Rational(lo.numerator, lo.denominator).limit_denominator(10 ** 4)


# ----------------------------------------------------------------------------- the result


def _result(original, run, proved, why, point, eliminated, seconds):
    statement, assumptions = original
    rule = ("every leaf an algebraic statement VERIFIED by the prover's own methods; the reductions "
            "(elimination, change of variable, inverse function, shift by k pi, factors, mean value "
            "theorem, halving) are not confirmed by a second method")
    counterexample = None
    if point is not None:
        shown = ", ".join(f"{k}={v}" for k, v in point.items())
        extra = "".join(f", {k} = {e} there" for k, e in eliminated.items())
        if proved:
            verdict = UNDECIDED
            reason = (f"methods disagree: {METHOD}=VERIFIED, certified point {shown} (arb) makes the "
                      f"statement false{extra}")
        else:
            verdict = REFUTED
            counterexample = {k.name: str(v) for k, v in point.items()}
            reason = (f"counterexample {shown}{extra}: every assumption certified true and the "
                      "statement certified false in arb balls")
    elif proved:
        verdict = VERIFIED
        reason = "; ".join(dict.fromkeys(run.notes)) + f"; {rule}; no certified counterexample at the sampled points"
    else:
        verdict = UNDECIDED
        tail = "; ".join(run.notes[-3:])
        reason = f"{METHOD}: {why}" + (f" ({tail})" if tail else "")
    leaves = sorted({leaf["method"] for leaf in run.leaves})
    method = METHOD + (f" (leaves: {', '.join(leaves)})" if leaves and verdict == VERIFIED else "")
    return ProofResult(
        verdict=verdict, method=method,
        methods={METHOD: {"verdict": str(verdict), "certificate": {"leaves": run.leaves}, "reason": reason,
                          "seconds": round(seconds, 6)}},
        certificate={METHOD: {"leaves": run.leaves, "steps": run.notes}},
        counterexample=counterexample, steps=list(run.steps), reason=reason, seconds=seconds,
        problem=SimpleNamespace(original_statement=statement, original_assumptions=tuple(assumptions)),
        variables=sorted({s.name for s in statement.free_symbols}))
