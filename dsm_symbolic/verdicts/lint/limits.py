"""Steps with limits: a limit evaluated at its value (a rational function continuous at the
point, :func:`.results.limit_value`) or taken from a limit the paper stated before
(:func:`.results.limit_key`), then the step decided there.  Such a step is only ever VERIFIED:
the limit is taken by substitution, for generic values of the other names."""

from __future__ import annotations

import sympy as sp

from . import judge as J
from . import results as RS

LIMIT_PROBLEM = "a limit (lint does not evaluate limits)"


def limit_relation(a_raw, b_raw, ch, k, la, lb, lctx, build, subs):
    """A step with a limit: evaluated in the printed names (the limit variable may be a defined
    name), then with the definitions substituted (``subs``: None when there are none); an
    inequality (``build``: relation -> SymPy class) decided at the limit values."""
    rel = ch.relations[k]

    def decide(x, y):
        if rel == "=":
            return J.equality(x, y, x, y, la, lb, lctx)
        if rel not in build:
            return J.nc("an inequality of limits")
        # at the limit values: an inequality lint only verifies (limit_step never refutes)
        return J.statement(build[rel](x, y, evaluate=False), (x, y), la + " ; " + lb,
                           dict(lctx, facts=facts_on(lctx["all_facts"], (x, y))))

    signs = J.signed_names(None, lctx)
    v = RS.limit_step(a_raw, b_raw, ch, k, decide, lctx["stated"], lambda e: e, signs)
    if v.verdict != J.VERIFIED and subs is not None:
        w = RS.limit_step(subs(a_raw), subs(b_raw), ch, k, decide, lctx["stated"], subs, signs)
        v = w if w.verdict == J.VERIFIED else v
    return v


def facts_on(by_name, exprs):
    """The paper's sign facts on the names of ``exprs`` (after a result brought new names in)."""
    names = set().union(*[e.free_symbols for e in exprs if isinstance(e, sp.Basic)])
    return list(dict.fromkeys(f for n in sorted(names, key=lambda s: s.name) for f in by_name.get(n, ())))


def limit_parts(ch, a, b, ctx):
    """``([parts a..b with each limit at its value], [results used])``, or None where a limit
    is not known: ``lim_P X`` with ``lim_P X = e`` stated before (:func:`.results.limit_key`),
    or a rational function continuous at the point (:func:`.results.limit_value`)."""
    signs = J.signed_names(None, ctx)
    out, used = [], []
    for j in range(a, b + 1):
        part, lims = ch.parts[j], ch.part_limits.get(j, ())
        if lims:
            got = RS.stated_limit(part, lims, ctx["stated"])
            if got is not None:
                part, note = got
                used.append(note)
            else:
                part = RS.limit_value(part, lims, signs)
                if part is None:
                    return None
        out.append(part)
    out, more = RS.substituted(out, ctx["stated"], lambda e: e)
    return out, used + more
