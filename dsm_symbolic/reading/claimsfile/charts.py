"""Statements decided in the paper's scaled variables, and the limits they print.

A paper that defines ``\\tilde f := f\\tau`` and writes its inequalities in ``\\tilde f`` means
them in ``\\tilde f``; expanded into ``f`` and ``\\tau`` they hold one more variable, and the
prover may spend its budget on a boundary curve (``f\\tau = 0``) that in ``\\tilde f`` is one
point.  The change of variables here decides them in the paper's coordinates instead.

The chart
---------
A definition ``k := c x y_1^{e_1} ... y_m^{e_m}`` (``c`` a nonzero rational, ``x`` a real symbol
to the first power that the printed statement does not use, each ``y_j`` declared with a sign,
so nonzero) is inverted as ``x = k / (c y_1^{e_1} ... y_m^{e_m})``.  With ``k`` a new real variable,
the map ``(x, y) -> (k, y)`` is a bijection between the original domain and the chart's domain
(``y`` keeps its declaration, ``x``'s declaration is carried over as a condition on
``k / (c y...)``), and every formula ``F(x, y)`` equals ``F(k/(c y...), y)`` on it.  Hence:

* VERIFIED in the chart (for every ``(k, y)`` of its domain) is VERIFIED in the original
  variables (every original point maps to a chart point where the formula is the same);
* a counterexample ``(k_0, y_0)`` in the chart gives ``x_0 = k_0 / (c y_0...)``, a point of the
  original domain; it is substituted into the original statement and its assumptions and
  re-checked exactly before it is reported;
* anything else (UNDECIDED, or a point that does not re-check) leaves the decision to the
  original variables.

Limits
------
``\\lim_{v \\to t} X`` (an unevaluated ``Limit`` from the reader) is evaluated before a statement
is decided: in the chart when ``v`` is a defined symbol (so ``\\tilde g \\to -\\tilde f`` varies
``\\tilde g`` with ``\\tilde f`` and ``\\tau`` fixed, as the paper means), as the value itself when
``X`` does not depend on ``v``, at the point by continuity when ``X`` is rational in ``v`` and its
cancelled denominator does not vanish there, else left to ``sympy.limit``.
"""

from __future__ import annotations

import sympy as sp

from ...verdicts.registry import REFUTED, VERIFIED, Outcome

_SIGNS = ("positive", "negative", "nonzero")


def _nonzero(sym):
    return any(getattr(sym, f"is_{k}") for k in _SIGNS)


def _declaration(sym, value):
    """``sym``'s declared sign as a condition on ``value`` (None without a sign)."""
    for flag, rel in (("positive", sp.Gt), ("negative", sp.Lt), ("nonnegative", sp.Ge),
                      ("nonpositive", sp.Le)):
        if getattr(sym, f"is_{flag}"):
            return rel(value, 0)
    if sym.is_nonzero:
        return sp.Ne(value, 0)
    return None


class Chart:
    """The inverse of the paper's monomial definitions used by a statement.

    Parameters
    ----------
    N : Notation
        The claims file's notation (its ``definitions``).
    printed : sympy object
        The statement as printed (before expansion): the defined symbols it uses pick the chart;
        an original symbol it uses is not eliminated.
    """

    def __init__(self, N, printed, extra=()):
        used = set()
        for e in (printed, *extra):
            used |= getattr(e, "free_symbols", set())
        self.coords = {}   # eliminated symbol x -> its value k/(c y...) in the chart
        self.back = {}     # chart variable k -> its definition in the original symbols
        self.conditions = []
        kept = set()       # the symbols the inverses divide by
        for k, value in N.definitions.items():
            if k not in used:
                continue
            value = N.expand(value)
            c, factors = value.as_coeff_mul()
            if not c.is_Rational or c == 0:
                continue
            powers = [f.as_base_exp() for f in factors]
            if any(not isinstance(b, sp.Symbol) or not e.is_Integer for b, e in powers):
                continue
            # only a real symbol is eliminated: the chart's variable is real (the Laplace
            # variable of \tilde s := s\tau ranges over C and is never replaced)
            firsts = [b for b, e in powers if e == 1 and b not in used and b not in self.coords
                      and b not in kept and b.is_real]
            if not firsts:
                continue
            x = firsts[0]
            rest = [(b, e) for b, e in powers if b is not x]
            # the inverses are applied at once: none may use a symbol another one eliminates
            if not all(_nonzero(b) and b not in self.coords for b, _ in rest):
                continue
            kept |= {b for b, _ in rest}
            kr = sp.Symbol(k.name, real=True)
            self.coords[x] = kr / (c * sp.Mul(*[b ** e for b, e in rest]))
            self.back[kr] = value
            cond = _declaration(x, self.coords[x])
            if cond is not None:
                self.conditions.append(cond)

    def __bool__(self):
        return bool(self.coords)

    def forward(self, e):
        """``e`` (in the original symbols) in the chart."""
        return e.xreplace(self.coords) if hasattr(e, "xreplace") else e

    def point_back(self, point):
        """A chart point (names -> exact values) as a point of the original symbols."""
        syms = {s.name: s for s in set(self.back) | set().union(*[v.free_symbols for v in self.back.values()])
                | set().union(*[v.free_symbols for v in self.coords.values()])}
        vals = {syms[n]: sp.Rational(v) for n, v in point.items() if n in syms}
        out = {s: v for s, v in vals.items() if s not in self.back}
        for x, expr in self.coords.items():
            if not expr.free_symbols <= set(vals):
                return None
            out[x] = expr.xreplace(vals)
        return out


def decide(N, statement, assumptions, printed, holds):
    """``statement`` (expanded) under ``assumptions`` (expanded), decided in the chart of the
    printed statement's defined symbols; an Outcome, or None (no chart, or left to the original
    variables).  ``holds(statement, assumptions)`` is the prover's decision."""
    from ...errors import ProverError

    chart = Chart(N, printed)
    if not chart:
        return None
    S = chart.forward(statement)
    A = tuple(chart.forward(a) for a in assumptions) + tuple(chart.conditions)
    try:
        out = holds(S, A)
    except ProverError:
        return None
    names = ", ".join(sorted(k.name for k in chart.back))
    if out.verdict is VERIFIED:
        out.method = f"{out.method}; in the paper's variable(s) {names}"[:200]
        out.why = (f"decided in {names} (a bijective change of variables): " + (out.why or "")).strip()
        return out
    if out.verdict is REFUTED and out.counterexample:
        pt = chart.point_back(out.counterexample)
        if pt is None:
            return None
        # the assumptions hold and the statement fails at the original point: decided exactly
        # (the prover on a constant statement), not by SymPy's numerical comparison
        check = sp.And(*[a.xreplace(pt) for a in assumptions], sp.Not(statement.xreplace(pt)))
        try:
            confirmed = check is sp.true or (check is not sp.false and holds(check, ()).verdict is VERIFIED)
        except ProverError:
            confirmed = False
        if confirmed:
            shown = {s.name: str(v) for s, v in sorted(pt.items(), key=lambda kv: kv[0].name)}
            return Outcome(REFUTED, f"{out.method}; counterexample found in {names}, mapped back",
                           out.paper, out.derived, tuple(assumptions), counterexample=shown,
                           why=f"counterexample {shown} (found in {names}, re-checked exactly)",
                           certificate=out.certificate)
    return None


def limits(N, e, where):
    """``e`` with every unevaluated ``Limit`` evaluated (see the module's "Limits")."""
    if not hasattr(e, "atoms") or not e.has(sp.Limit):
        return e
    from ...analysis.hb import derive as hb

    reps = {}
    for node in e.atoms(sp.Limit):
        X, v, t = node.args[0], node.args[1], node.args[2]
        X = limits(N, X, where)
        chart = Chart(N, v, extra=(X, t)) if v in N.definitions else None
        if chart and any(k.name == v.name for k in chart.back):
            Xc, tc = chart.forward(N.expand(X, where)), chart.forward(N.expand(t, where))
            vc = next(k for k in chart.back if k.name == v.name)
        elif v in N.definitions or N.expand(v, where) != v:
            continue  # a defined variable without a chart: left unevaluated (UNDECIDED)
        else:
            chart = None
            Xc, tc, vc = N.expand(X, where), N.expand(t, where), v
        if N.implicit_in(Xc):
            continue  # a root of an HB equation varies with the parameters: left unevaluated
        if vc not in getattr(Xc, "free_symbols", set()):
            val = Xc
        elif isinstance(Xc, sp.Expr) and Xc.is_rational_function(vc):
            val, _ = hb.limit_rational(Xc, vc, tc)
        else:
            val = sp.limit(Xc, vc, tc)
        if chart:
            val = val.xreplace(chart.back)
        reps[node] = val
    return e.xreplace(reps)


def conclusion_step(c, chain, where):
    """With ``conclusion = true``: the chain's last formula (after its last connective) as one
    more step, decided under the claim's assumptions, so that a chain of equivalences proves its
    first formula ("... <=> 2 f^2 - 5 f > 0, which holds for all f < 0")."""
    from ..latex.tables import CONNECTIVES
    from .schema import ClaimsFileError, expect

    if not c.get("conclusion", False):
        return []
    expect(c["conclusion"], (bool,), f"{where}.conclusion")
    rels = chain.relations
    last = max((k for k, r in enumerate(rels) if r in CONNECTIVES), default=None)
    if last is None:
        raise ClaimsFileError(f"{where}.conclusion: the chain has no connective (\\Leftrightarrow, "
                              "\\Rightarrow); each of its relations is a step already")
    formula = sp.And(*[chain.relation(j) for j in range(last + 1, len(rels))])
    return [("conclusion", formula, last + 1)]
