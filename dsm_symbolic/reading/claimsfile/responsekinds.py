"""A model's frequency response as a paper prints it: the real part, imaginary part or modulus
of ``G(i w)`` (kind ``frequency_response``), and the scaled frequency variables a paper may print
its frequencies in (``scale``, also read by ``hb_frequency``).

A paper that scales its Laplace variable (``\\tilde s := s\\tau``) writes its frequencies in the
scaled variable too: ``\\tilde\\omega = \\omega\\tau``, ``G(i\\tilde\\omega)`` meaning the loop's
``G`` at ``s = i\\tilde\\omega/\\tau``.  ``scale = '\\tau'`` says so: the printed frequency is the
loop's frequency times the scale.
"""

from __future__ import annotations

import sympy as sp

from ...verdicts.registry import VERIFIED, Outcome
from . import loops as L
from .compiled import Compiled, explain, no_undefined
from .schema import ClaimsFileError, show

#: the parts of ``G(i w)`` a printed head may take, by the reader's SymPy class
PARTS = {sp.re: "Re", sp.im: "Im", sp.Abs: "|.|"}


def frequency_scale(c, ctx, where):
    """The factor between the printed frequency and the loop's (``scale``, default 1): a
    positive expression of the parameters, free of the Laplace variable (``'\\tau'``, or
    ``'\\tilde{s}/s'`` through the paper's definition of ``\\tilde s``)."""
    if "scale" not in c:
        return sp.Integer(1)
    N = ctx.notation
    k = sp.cancel(N.expand(N.expr(c["scale"], f"{where}.scale"), f"{where}.scale"))
    if not isinstance(k, sp.Expr) or k.has(N.laplace) or k.has(sp.I):
        raise ClaimsFileError(f"{where}.scale: {show(c['scale'])} is not a factor of the parameters "
                              "(free of s and i)")
    if k.is_positive is not True:
        raise ClaimsFileError(f"{where}.scale: {show(c['scale'])} = {show(k)} is not positive by the "
                              "declarations of its symbols")
    return k


def _head(e):
    """``(part, v)`` when ``e`` is ``Re{G(i v)}``, ``Im{G(i v)}`` or ``|G(i v)|`` of a function
    ``G`` at ``i v`` with ``v`` a symbol, else None."""
    undef = sp.core.function.AppliedUndef
    if type(e) not in PARTS or not isinstance(e.args[0], undef) or len(e.args[0].args) != 1:
        return None
    v = sp.cancel(e.args[0].args[0] / sp.I)
    return (PARTS[type(e)], v) if isinstance(v, sp.Symbol) else None


def _part(pm, inp, out, part, w):
    """``Re``, ``Im`` or ``|.|`` of the model's whole ``G(i w)`` from ``inp`` to ``out``: the
    exact frequency response of :func:`dsm_symbolic.analysis.hb.derive.frequency_response`, times the input
    delay's ``e^{-i w theta}`` when the model has one (:func:`.loops.response`, derived once per
    model)."""
    if part == "|.|":  # |P(i w)| = |G_sw(i w)|: the model's |G|^2 (hb.magnitude_squared, once)
        return sp.sqrt(L._magnitude2(pm, out)).xreplace({L._W: w})
    re, im = L.response(pm, inp, out, w)
    return re if part == "Re" else im


def frequency_response(c, ctx, loc, where, assume):
    """The printed ``Re{G(i v)} = F_2 = F_3 ...`` (or ``Im``, or ``|G(i v)|``): each form ``F_k``
    against the model's part of ``G(i w)`` at ``w = v/scale``.

    A form that holds the printed frequency ``v`` is an identity in ``v`` (``v`` a free positive
    variable, whatever a claim ``define``s it as); a form without it (``0`` after setting the
    imaginary part to zero, the value ``K\\tau/2`` after inserting the HB frequency) is the part at
    the value ``v`` stands for (a ``define``d HB frequency), or, if ``v`` stands for nothing, an
    identity in ``v`` too (so a constant printed for a part that is not constant is refuted).
    """
    from ...decision.exact.decide import equal

    N = ctx.notation
    pm = ctx.models[c["model"]]
    inp, out = c.get("input", "switch"), c.get("output", "sigma")
    if inp not in L.INPUTS or out not in L.OUTPUTS:
        raise ClaimsFileError(f"{where}: input must be one of {', '.join(L.INPUTS)} and output one of "
                              f"{', '.join(L.OUTPUTS)}, got {show(inp)}, {show(out)}")
    L.check_output(pm, out, f"{where}.output")
    k = frequency_scale(c, ctx, where)
    if len(loc.chains) != 1:
        raise ClaimsFileError(f"{where}: the location holds {len(loc.chains)} equations; pick one with "
                              "at.row or at.equation")
    ch = loc.chains[0]
    heads = [(j, _head(p)) for j, p in enumerate(ch.parts) if _head(p) is not None]
    if len(heads) != 1:
        raise ClaimsFileError(f"{where}: expected one \\Re{{G(i\\omega)}}, \\Im{{G(i\\omega)}} or |G(i\\omega)| "
                              f"in the location, found {len(heads)}")
    if any(r != "=" for r in ch.relations):
        raise ClaimsFileError(f"{where}: a frequency response is a chain of equations, got "
                              f"{', '.join(ch.relations)}")
    j0, (part, v) = heads[0]
    forms = [(j, no_undefined(p, where, N.functions)) for j, p in enumerate(ch.parts) if j != j0]
    if not forms:
        raise ClaimsFileError(f"{where}: no printed form of {part} G(i{v})")
    free = sp.Dummy(v.name, positive=True)

    def decide(ctx):
        A = assume(ctx)
        n = len(forms)
        last, decided = None, []
        for m, (j, F) in enumerate(forms, 1):
            if F.has(v):
                # an identity in the printed frequency: v replaced by a free variable before the
                # definitions apply (a defined v would otherwise be substituted by its value)
                p = N.expand(F.xreplace({v: free}), where)
                d = _part(pm, inp, out, part, free / k)
                how = f"as a function of {v.name}"
            else:
                p = N.expand(F, where)
                d = _part(pm, inp, out, part, N.expand(v, where) / k)
                how = f"at {v.name} = {sp.sstr(N.expand(v, where))[:40]}"
            last = explain(equal(p, d, A, why=f"{part} of model {pm.name}'s G(i w) ({inp} -> {out}) {how}"),
                           f"form {m} of {n} is not {part} G(i {v.name}) of {pm.name} {how}")
            if last.verdict is not VERIFIED:
                if "form" not in (last.why or ""):
                    last.why = f"form {m} of {n} ({how}): " + (last.why or "")
                last.extra = dict(last.extra or {}, form=m, forms=n)
                return last
            decided.append((p, d))
        # every form as decided (printed, derived): the Coq export states them all, not the last
        cert = dict(last.certificate or {}, forms=decided) if n > 1 else last.certificate
        return Outcome(VERIFIED, last.method, last.paper, last.derived, tuple(A), certificate=cert,
                       why=f"all {n} printed forms are {part} of model {pm.name}'s G(i w) ({inp} -> {out})")

    return Compiled(decide, f"{part} G(i {v.name}) of {pm.name} ({inp} -> {out})")


RESPONSE_KINDS = {"frequency_response": frequency_response}
