"""Shared pieces of the Coq writers: the ``nra`` timeout, the audit note, exportability checks,
the assumption hypotheses of a symbol, the head of a quantified lemma, fresh names and
relation-diffing helpers."""

from __future__ import annotations

import sympy as sp
from sympy.core.relational import Relational

from .printer import NotExportable, exportable

#: seconds given to one ``nra`` call before the next method is tried
NRA_TIMEOUT = 20
#: the axioms are audited once for the whole export (DsmAudit.v, see runner.check)
AUDIT_NOTE = "(* Axioms: checked by DsmAudit.v (Print Assumptions of every claim at once). *)\n"


def quantified(statement, hypotheses, variables=None):
    """``(order, names, printer, goal)`` of a lemma ``forall vars, hyps -> statement``: the
    variables (``variables``, else the free symbols by name), their Coq names, a printer for
    them and the goal text, with each symbol's assumptions (:func:`_assumption_hyps`) first."""
    from .printer import CoqPrinter, coq_names

    syms = set(statement.free_symbols)
    for h in hypotheses:
        syms |= h.free_symbols
    order = list(variables) if variables is not None else sorted(syms, key=lambda s: s.name)
    names = coq_names(order)
    P = CoqPrinter(names)
    hyps = [h for v in order for h in _assumption_hyps(v)] + [h for h in hypotheses if h is not sp.true]
    binders = f"forall {' '.join(names[v] for v in order)} : R, " if order else ""
    goal = binders + "".join(f"({P.boolean(h)}) -> " for h in hyps) + f"({P.boolean(statement)})"
    return order, names, P, hyps, goal


def _flatten_and(b):
    if isinstance(b, sp.And):
        out = []
        for a in b.args:
            out.extend(_flatten_and(a))
        return out
    return [b]


def _relations_in(b):
    if isinstance(b, Relational):
        return [b]
    out = []
    for a in getattr(b, "args", ()):
        if isinstance(a, sp.logic.boolalg.Boolean):
            out.extend(_relations_in(a))
    return out


def _check_exportable(what, b):
    ok, why = exportable(b)
    if not ok:
        raise NotExportable(f"{what}: {why}")


def _assumption_hyps(sym):
    """Hypotheses implied by a symbol's SymPy assumptions (unevaluated relations)."""
    out = []
    if sym.is_positive:
        out.append(sp.StrictLessThan(0, sym, evaluate=False))
    elif sym.is_negative:
        out.append(sp.StrictLessThan(sym, 0, evaluate=False))
    elif sym.is_nonnegative:
        out.append(sp.LessThan(0, sym, evaluate=False))
    elif sym.is_nonpositive:
        out.append(sp.LessThan(sym, 0, evaluate=False))
    elif sym.is_nonzero and sym.is_real:
        out.append(sp.Unequality(sym, 0, evaluate=False))
    return out


class _Names:
    """Fresh Coq hypothesis names inside one proof."""

    def __init__(self):
        self.n = {}

    def __call__(self, prefix):
        self.n[prefix] = self.n.get(prefix, 0) + 1
        return f"{prefix}{self.n[prefix]}"


def _seq(fragments):
    """Tactic fragments joined by ``;`` (each produces one goal) and parenthesised."""
    return "(" + "; ".join(fragments) + ")"


def ctx_has_inequalities(ctx):
    return any(not isinstance(r, (sp.Equality, sp.Unequality)) for r, _ in ctx)


def _diff(frm, to):
    """Pairs of relations that differ between two statements of the same logical shape."""
    if isinstance(frm, Relational) and isinstance(to, Relational):
        return [] if frm == to else [(frm, to)]
    if type(frm) is not type(to) or len(frm.args) != len(to.args):
        return None
    fa, ta = list(frm.args), list(to.args)
    if isinstance(frm, (sp.And, sp.Or, sp.Equivalent)):
        # commutative: SymPy sorts the arguments, so pair the unchanged ones first
        fa2 = [x for x in fa if x not in ta]
        ta2 = [y for y in ta if y not in fa]
        if len(fa2) != len(ta2):
            return None
        fa, ta = fa2, ta2
    out = []
    for x, y in zip(fa, ta):
        sub = _diff(x, y)
        if sub is None:
            return None
        out.extend(sub)
    return out
