"""The ``monotone`` kind: "the amplitude increases with tau", "... is lower for larger tau".

```toml
[[claims]]
id = "grows"
kind = "monotone"
at = { sentence = "The amplitude increases with", latex = '\\hat{\\sigma}' }   # the quantity, as printed
over = "tau"                        # the variable it changes with
direction = "increasing"            # or "decreasing", or "independent" ("does not depend on")
derive = { sigmahat = { model = "smc", quantity = "hb_amplitude" } }
values = { K = "1" }                # optional: the other parameters fixed at exact values
between = ["1/100", "1/10"]         # optional: only the comparison of these two points
```

Decided from the quantity ``q(x)`` (the printed expression with the claim's ``derive`` and the
file's definitions substituted, then ``values``):

* over the domain (the variable's declaration and the claim's assumptions): ``dq/dx > 0``
  (increasing) or ``< 0`` (decreasing) for every point, by the prover.  A positive derivative on
  an interval makes ``q`` strictly increasing there; a counterexample is a point where the
  derivative has the wrong sign (or vanishes), so ``q`` is not strictly monotone near it in the
  stated direction (REFUTED with that point; the derivative is exact and its sign re-checked at
  the point by the prover);
* ``direction = "independent"`` ("the frequency does not depend on M"): ``q(x) = q(x')`` for
  every two points ``x, x'`` of the domain, decided as an identity in ``x`` and a fresh ``x'``
  with the same declaration and assumptions; a counterexample is a pair of points where the two
  values differ (exact);
* with ``between = [a, b]`` (``a < b``, both in the domain): ``q(b) > q(a)`` (increasing) or
  ``q(b) < q(a)``, decided exactly at the two points; a derived quantity is derived at each
  (the claim's ``values`` with ``x`` at the end: a certified root there, never the entry's
  example point twice), and the reason gives both values; the assumptions free of ``x`` are
  hypotheses, not part of the comparison.

A quantity derived at values (a ``branch`` or ``values`` entry) is a number: without
``between`` a claim over a variable it fixes is UNDECIDED, as is a quantity that holds a symbol
standing for a root of an HB equation (it changes with the parameters, a free symbol would not).
"""

from __future__ import annotations

import re

import sympy as sp

from .schema import ClaimsFileError, expect, show

DIRECTIONS = ("increasing", "decreasing", "independent")


def monotone(c, ctx, loc, where, assume):
    from ...decision.exact import ratfunc
    from ...decision.exact.decide import holds
    from ..modelfile.grammar import exact_number
    from .compiled import Compiled, brief, declared_symbol, no_undefined, undecided_on_no_closed_form
    from .equated import unless_held
    from .quantities import compile_derive

    N = ctx.notation
    if len(loc.chains) != 1 or loc.chains[0].relations:
        raise ClaimsFileError(f"{where}: the location {show(loc.latex[:60])} is not one quantity; point "
                              "it at the quantity that changes (latex = ...)")
    printed = no_undefined(loc.chains[0].parts[0], where, N.functions)
    x = declared_symbol(ctx, c["over"], f"{where}.over")
    direction = c.get("direction", "increasing")
    if direction not in DIRECTIONS:
        raise ClaimsFileError(f"{where}.direction: {show(direction)} is not increasing, decreasing or "
                              "independent")
    vals = {}
    values = c.get("values") or {}
    expect(values, (dict,), f"{where}.values")
    for name, v in values.items():
        sym = declared_symbol(ctx, name, f"{where}.values")
        if sym == x:
            raise ClaimsFileError(f"{where}.values: {name} is the variable over which it changes")
        vals[sym] = exact_number(v, f"{where}.values.{name}")
    pair = None
    if "between" in c:
        b = c["between"]
        expect(b, (list,), f"{where}.between")
        if len(b) != 2:
            raise ClaimsFileError(f"{where}.between: two values [a, b], got {len(b)}")
        pair = [exact_number(v, f"{where}.between[{k}]") for k, v in enumerate(b)]
        if not pair[0] < pair[1]:
            raise ClaimsFileError(f"{where}.between: {pair[0]} is not below {pair[1]}")
    if pair is not None and direction == "independent":
        raise ClaimsFileError(f"{where}.between: not with direction = 'independent' (it compares every "
                              "two points)")
    local = compile_derive(c, ctx, where)
    sign = 1 if direction == "increasing" else -1
    from .implicit import monotone_root, root_entry
    from .loops import NoClosedForm
    from .twobranch import divided_out, without_positive_radicals

    def decide(ctx):
        A = tuple(a.xreplace(vals) for a in assume(ctx))
        if pair is not None:
            return _between(N, local, printed, x, pair, vals, A, sign, where, loc.latex)
        held = local.fixed_in(printed)
        if x in held:
            raise NoClosedForm(f"the derived quantity is a number at {x} = {held[x]} (its entry's "
                               f"values), not a function of {x}: give between = [a, b] to compare two values")
        try:
            q = N.expand(local(printed), where).xreplace(vals)
        except NoClosedForm as exc:
            # the HB frequency itself, a zero of a polynomial: by the implicit function theorem
            pm = root_entry(c, ctx, printed)
            if pm is None or direction == "independent" or vals:
                raise
            return monotone_root(pm, x, sign, A, str(exc).splitlines()[0])
        no_implicit(N, q, x)
        undefined_quantity(printed, q, x, loc.latex)
        # where two amplitudes exist, the interior: continuous on the closure, a derivative of
        # one sign inside makes it monotone there too (the mean value theorem)
        inside = tuple(r.xreplace(vals) for r in local.conditions(printed, strict=True))
        A += inside
        if direction == "independent":
            return unless_held(ctx, q, x, _independent(q, x, A), "VERIFIED")
        d = ratfunc.factor(ratfunc.diff(q, x))  # exact; in the field when q is rational
        whole, (d, gone) = d, without_positive_radicals(d, A) if inside else (d, [])
        # unevaluated: a sign SymPy settles from the declarations still reaches the prover with
        # every parameter, so that a counterexample is a point of all of them, re-checked exactly
        rel = (sp.StrictGreaterThan if sign > 0 else sp.StrictLessThan)(d, 0, evaluate=False)
        out = holds(rel, A)
        # the relation as decided, even where SymPy's assumptions would reduce it to True
        out.derived = rel
        out.why = f"d/d{x} = {brief(whole, 120)}{divided_out(gone)}: " + (out.why or "")
        return unless_held(ctx, q, x, out)

    return Compiled(undecided_on_no_closed_form(decide), f"{direction} in {x.name}: {loc.latex[:100]}")


def _between(N, local, printed, x, pair, vals, A, sign, where, text):
    """``q(b) > q(a)`` (``sign`` 1) or ``q(b) < q(a)``: the quantity at each end, a derived
    quantity derived there (at the claim's values with ``x`` at the end), decided exactly."""
    from ...decision.exact.constants import certified_decimal
    from ...decision.exact.decide import holds
    from .compiled import brief

    ends = []
    for p in pair:
        at = {**vals, x: p}
        ends.append(N.expand(local(printed, point=at, closed_first=True), where).xreplace(at))
        no_implicit(N, ends[-1], x)
        undefined_quantity(printed, ends[-1], x, text)
    lo, hi = ends
    # unevaluated: a relation of two numbers is what the Coq export re-checks
    rel = (sp.StrictGreaterThan if sign > 0 else sp.StrictLessThan)(hi, lo, evaluate=False)
    # the assumptions in x: both ends in the domain (part of the claim); the others hypotheses,
    # at the values of a quantity derived at values (false there: the claim is vacuous)
    fixed = {**local.fixed_in(printed), **vals}
    dom = [a.xreplace({**fixed, x: p}) for a in A if x in a.free_symbols for p in pair]
    hyp = [a.xreplace(fixed) for a in A if x not in a.free_symbols]
    out = holds(sp.And(rel, *dom) if dom else rel, hyp)
    out.derived = rel

    def shown(v):
        return certified_decimal(v) if v.is_number and not v.free_symbols else brief(v, 50)

    out.why = f"{x} = {pair[0]}: {shown(lo)}, {x} = {pair[1]}: {shown(hi)}; " + (out.why or "")
    return out


def no_implicit(N, q, x):
    """Refuse (UNDECIDED) a quantity that still holds a symbol standing for a root of an HB
    equation (:meth:`.mathtext.Notation.implicit_in`) other than ``x``: the root changes with the
    parameters, so as a free symbol it would be held fixed while ``x`` varies (a derivative of 0,
    "does not depend on", one value at two ends)."""
    from .loops import NoClosedForm

    held = sorted((k for k in N.implicit if k != x and k in getattr(q, "free_symbols", ())), key=str)
    if held:
        raise NoClosedForm(f"the quantity holds {held[0]}, {N.implicit[held[0]]}: it changes with the "
                           f"parameters, not a symbol free of {x} (give it with derive, at values)")


_OPERATION = re.compile(r"\\(?:d|t)?frac|\\cdot|\\times|\\sqrt|[-+*/()]|\\left")


def undefined_quantity(printed, q, x, text):
    """Refuse (UNDECIDED) a printed quantity that is a declared symbol other than ``x`` which
    nothing defines (``q``, the quantity as derived, is that symbol still): read so, it is a free
    parameter, which depends on nothing, and "decreases with h" would be refuted (``d/dh = 0``)
    or "does not depend on h" verified for want of a definition, not by the paper.  (A printed
    expression that reduces to a parameter, ``\frac{K\tau}{K}`` in ``text``, is decided.)"""
    from .loops import NoClosedForm

    if isinstance(printed, sp.Symbol) and printed != x and q == printed and not _OPERATION.search(text):
        raise NoClosedForm(f"the quantity is the declared symbol {q} itself, which nothing defines: as a "
                           f"free parameter it does not change with {x}; give it with derive (or define it "
                           f"by an earlier claim)")


def _independent(q, x, A):
    """``q`` takes one value over the domain of ``x``: ``q(x) = q(x')`` identically."""
    from ...verdicts.registry import VERIFIED, Outcome
    from ...decision.exact.decide import equal

    if x not in q.free_symbols:
        return Outcome(VERIFIED, "exact: no occurrence", q, q, A,
                       why=f"{sp.sstr(q)[:80]} holds no {x} once the definitions are substituted")
    x2 = sp.Dummy(f"{x.name}_2", **x.assumptions0)
    other = q.xreplace({x: x2})
    out = equal(q, other, tuple(A) + tuple(a.xreplace({x: x2}) for a in A),
                why=f"{sp.sstr(q)[:60]} changes with {x}")
    if out.counterexample:
        out.counterexample = {(x.name + "'" if k == x2.name else k): v for k, v in out.counterexample.items()}
    out.why = f"q = {sp.sstr(q)[:70]} at {x} and at another {x}': " + (out.why or "")
    return out
