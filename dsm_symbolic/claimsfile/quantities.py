"""A claim's own names for derived quantities: ``derive = { xhat = { model = "m", quantity =
"hb_amplitude", output = "x" } }``.

A theorem compares quantities the paper derived elsewhere (``\\hat x_D < \\hat x_S``).  ``define`` on
the claim that derives one names it for the whole file; ``derive`` names it for one claim only,
straight from a model, so that the claim does not rest on how (or whether) another claim of the
file states it.  Within the claim, the declared symbol stands for the quantity; everywhere else it
stays a symbol.

Quantities (of the model's loop, in its parameters, exact):

* ``hb_frequency``: the unique closed-form positive HB frequency (:func:`.loops.frequencies`);
* ``hb_amplitude``: the HB amplitude of ``output`` (``sigma`` default, or ``x``) at that
  frequency (:func:`.loops.amplitude`).

A loop with no or several closed-form frequencies raises :class:`.loops.NoClosedForm` when the
claim is decided (the claim is UNDECIDED).
"""

from __future__ import annotations

import sympy as sp

from .schema import ClaimsFileError, expect, show

QUANTITIES = ("hb_frequency", "hb_amplitude")
KEYS = {"model", "quantity", "output"}


def compile_derive(c, ctx, where):
    """``substitute(e)``: ``e`` with the claim's derived quantities in place of their symbols."""
    spec = c.get("derive")
    if spec is None:
        return lambda e: e
    expect(spec, (dict,), f"{where}.derive")
    thunks = {}
    for name, q in spec.items():
        w = f"{where}.derive.{name}"
        sym = ctx.notation.symbols.get(name)
        if sym is None:
            raise ClaimsFileError(f"{w}: {show(name)} is not declared in [symbols]")
        expect(q, (dict,), w)
        extra = sorted(set(q) - KEYS)
        if extra:
            raise ClaimsFileError(f"{w}: unknown key {show(extra[0])} (keys: {', '.join(sorted(KEYS))})")
        for k in ("model", "quantity"):
            if k not in q:
                raise ClaimsFileError(f"{w}: missing key {k}")
            expect(q[k], (str,), f"{w}.{k}")
        if q["model"] not in ctx.models:
            raise ClaimsFileError(f"{w}.model: no model named {show(q['model'])} (models: "
                                  f"{', '.join(sorted(ctx.models)) or 'none'})")
        if q["quantity"] not in QUANTITIES:
            raise ClaimsFileError(f"{w}.quantity: {show(q['quantity'])} is not one of {', '.join(QUANTITIES)}")
        output = q.get("output", "sigma")
        expect(output, (str,), f"{w}.output")
        from . import loops as L

        if output not in L.OUTPUTS:
            raise ClaimsFileError(f"{w}.output: {show(output)} is not one of {', '.join(L.OUTPUTS)}")
        thunks[sym] = _thunk(ctx.models[q["model"]], q["quantity"], output)
    values = {}

    def substitute(e):
        if not hasattr(e, "free_symbols"):
            return e
        need = e.free_symbols & set(thunks)
        for sym in need - set(values):
            values[sym] = thunks[sym]()
        return e.xreplace({s: values[s] for s in need}) if need else e

    return substitute


def _thunk(pm, quantity, output):
    from . import loops as L

    def frequency():
        w = sp.Dummy("w", positive=True)
        roots = L.frequencies(pm, w)
        if len(roots) != 1:
            raise L.NoClosedForm(f"model {pm.name} has {len(roots)} closed-form HB frequencies")
        return roots[0]

    if quantity == "hb_frequency":
        return lambda: pm.memo(("derive", quantity), frequency)
    return lambda: pm.memo(("derive", quantity, output), lambda: L.amplitude(pm, frequency(), output))
