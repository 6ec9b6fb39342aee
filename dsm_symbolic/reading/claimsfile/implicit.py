r"""Monotonicity of an HB frequency without a closed form, by the implicit function theorem.

The frequency is a positive zero ``w`` of the loop's frequency equation ``F(w, p) = 0`` (its
numerator) at which the balance conditions hold.  Where ``F_w != 0`` the zero is a smooth
function of a parameter ``x`` with ``dw/dx = -F_x/F_w``, so "``w`` decreases with ``x``" holds
on every branch if ``F_x F_w > 0`` at every such zero (increasing: ``< 0``), a polynomial
statement the prover decides under ``F = 0``, ``w > 0``, the balance conditions and the claim's
assumptions.  VERIFIED when it is proved; REFUTED only at a counterexample that lies exactly on
the zero set (``F = 0`` at its rational point, the balance conditions true: an HB frequency
where ``dw/dx`` has the wrong sign); otherwise UNDECIDED (``between = [a, b]`` compares two
values instead).
"""

from __future__ import annotations

import sympy as sp

from ...verdicts.registry import UNDECIDED, VERIFIED, Outcome


def root_entry(c, ctx, printed):
    """The model of the claim's one ``derive`` entry that is an HB frequency, when the printed
    quantity is that entry's symbol alone (the frequency itself), else None."""
    spec = c.get("derive") or {}
    if len(spec) != 1:
        return None
    (name, q), = spec.items()
    sym = ctx.notation.symbols.get(name)
    if not isinstance(q, dict) or q.get("quantity") != "hb_frequency" or "branch" in q or "values" in q:
        return None
    if printed != sym or q.get("model") not in ctx.models:
        return None
    return ctx.models[q["model"]]


def monotone_root(pm, x, sign, A, why_closed):
    """The outcome of "the HB frequency of model ``pm`` increases (``sign`` 1) or decreases in
    ``x``" by the implicit function theorem (module docstring)."""
    from ...decision.exact.decide import holds
    from ...decision.exact.ratfunc import numer_denom
    from . import loops as L

    w = sp.Dummy("w", positive=True)
    F = sp.expand(numer_denom(L.frequency_equation(pm, w))[0])
    if x not in F.free_symbols:
        return Outcome(UNDECIDED, "implicit function", why=f"the frequency equation of model {pm.name} holds no "
                       f"{x}: its zeros do not change with {x} ({why_closed})")
    Fx, Fw = sp.expand(sp.diff(F, x)), sp.expand(sp.diff(F, w))
    prod = sp.expand(Fx * Fw)
    rel = (sp.StrictLessThan if sign > 0 else sp.StrictGreaterThan)(prod, 0, evaluate=False)
    conds = [sp.Eq(F, 0), w > 0] + [c for c in L.balance_conditions(pm, w)] + list(A)
    out = holds(rel, conds)
    what = "increases" if sign > 0 else "decreases"
    if out.verdict is VERIFIED:
        return Outcome(VERIFIED, f"implicit function theorem; {out.method}", None, rel, tuple(A), why=(
            f"at every zero w > 0 of the frequency equation F = {sp.sstr(F)[:80]} = 0 where the loop balances, "
            f"F_{x} F_w {'<' if sign > 0 else '>'} 0, so dw/d{x} = -F_{x}/F_w has the sign of "
            f"'{what}' on every branch ({why_closed})"))
    if out.verdict.value == "REFUTED" and out.counterexample and \
            _on_zeros(out.counterexample, [(w, F, L.balance_conditions(pm, w))]):
        # an HB frequency (F = 0 exactly, balancing) where dw/dx has the wrong sign
        out.method = f"implicit function theorem; {out.method}"
        out.why = (f"at the HB frequency w = {out.counterexample.get(w.name)} (a balancing zero of F = "
                   f"{sp.sstr(F)[:60]} = 0, exactly) dw/d{x} = -F_{x}/F_w has the wrong sign: " + (out.why or ""))
        return out
    return Outcome(UNDECIDED, "implicit function", None, rel, tuple(A), why=(
        f"no closed form ({why_closed}), and the sign of dw/d{x} = -F_{x}/F_w at the zeros of the frequency "
        f"equation is not shown ({out.verdict}: {(out.why or '')[:120]}); give between = [a, b] to compare two values"))


def frequency_roots(c, ctx):
    """``{symbol: model}`` of the claim's ``derive`` entries that are HB frequencies of a model
    (no ``branch`` or ``values``): each may stand for every balancing zero of its equation."""
    out = {}
    for name, q in (c.get("derive") or {}).items():
        sym = ctx.notation.symbols.get(name)
        if isinstance(q, dict) and q.get("quantity") == "hb_frequency" and "branch" not in q \
                and "values" not in q and q.get("model") in ctx.models and sym is not None:
            out[sym] = ctx.models[q["model"]]
    return out


def forall_at_roots(S_of, roots, A, why_closed):
    """A ``forall`` statement on HB frequencies without a closed form: each frequency symbol of
    ``roots`` is a variable ``w`` ranging over the positive zeros of its model's frequency
    equation where the loop balances (``F(w) = 0``, ``w > 0``, the balance conditions), and
    the statement ``S_of(substitution)`` is decided under them.  VERIFIED holds at every HB
    frequency; a counterexample is kept only where it lies on the zeros (``F = 0`` exactly, the
    balance conditions true), else UNDECIDED."""
    from ...decision.exact.decide import holds
    from ...decision.exact.ratfunc import numer_denom
    from . import loops as L

    subs, conds, eqs = {}, [], []
    for k, (sym, pm) in enumerate(roots.items()):
        w = sp.Dummy(f"{sym.name}", positive=True)
        F = sp.expand(numer_denom(L.frequency_equation(pm, w))[0])
        subs[sym] = w
        eqs.append((w, F, L.balance_conditions(pm, w)))
        conds += [sp.Eq(F, 0), w > 0, *L.balance_conditions(pm, w)]
    S = S_of(subs)
    out = holds(S, tuple(A) + tuple(conds))
    names = ", ".join(s.name for s in roots)
    if out.verdict is VERIFIED:
        out.method = f"at every HB frequency; {out.method}"
        out.why = (f"{names} ranging over every positive zero of the frequency equation where the loop "
                   f"balances ({why_closed}): " + (out.why or ""))
        return out
    if out.verdict is not UNDECIDED and out.counterexample and _on_zeros(out.counterexample, eqs):
        return out
    return Outcome(UNDECIDED, "HB frequency without a closed form", None, S, tuple(A), why=(
        f"{names} without a closed form ({why_closed}); over the zeros of the frequency equation the "
        f"statement is not shown ({out.verdict.value}: {(out.why or '')[:120]})"))


def _on_zeros(point, eqs):
    """Does the exact ``point`` (names to rational strings) put each frequency on a balancing zero?"""
    try:
        at = {}
        for w, F, _b in eqs:
            for f in F.free_symbols | {w}:
                if f.name not in point:
                    return False
                at[f] = sp.Rational(point[f.name])
        return all(F.xreplace(at) == 0 and all(bool(b.xreplace(at)) for b in bal) for w, F, bal in eqs)
    except (TypeError, ValueError):
        return False
