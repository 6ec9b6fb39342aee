"""The equations of a sliding-mode design as a paper prints them (kind ``model_equation``): the
sliding variable, the control law and a state's derivative of an ``[smc]`` model, against the loop
:func:`dsm_symbolic.loops.models.compose` builds from the model's plant, actuator, manifold and reaching
law (the one whose transfer functions and harmonic balance the other kinds derive).

The printed states are the model's by name (``x`` the plant's, ``z`` a dynamic manifold's, as
``dsm analyze`` names them); ``sliding`` names the declared symbol the paper writes for the sliding
variable inside the control law (``\\sigma_{\\mathrm{D}}`` in ``\\sign(\\sigma_{\\mathrm{D}})``).
"""

from __future__ import annotations

import sympy as sp

from ...errors import DsmError
from .compiled import Compiled, declared_symbol, explain, no_undefined
from .locate import side
from .schema import ClaimsFileError, show

#: quantity -> what it is
QUANTITIES = {"sliding_variable": "the sliding variable",
              "control_law": "the control law (reaching law solved for u, with the equivalent control)",
              "derivative": "the derivative of a state",
              "reaching_law": "the reaching law (the sliding variable's derivative in the ideal loop)",
              "equivalent_control": "the equivalent control (the control law without its switching term)",
              "equation": "an equation of the model's signals in the paper's names (signals)",
              "manifold": "the sliding manifold sigma = 0 as an equation of the states (signals)"}
#: quantities that stand alone (each decides the whole location in the paper's names)
ALONE = ("equation", "manifold")


def _quantities(c, where):
    q = c.get("quantity")
    qs = [q] if isinstance(q, str) else q
    if not isinstance(qs, list) or not qs or not all(isinstance(x, str) for x in qs):
        raise ClaimsFileError(f"{where}.quantity: expected a string or an array of strings")
    for x in qs:
        if x not in QUANTITIES:
            raise ClaimsFileError(f"{where}.quantity: {show(x)} is not one of {', '.join(QUANTITIES)}")
    for alone in ALONE:
        if alone in qs and len(qs) > 1:
            raise ClaimsFileError(f"{where}.quantity: {alone} stands alone (it decides every equation "
                                  "of the location)")
    if "derivative" in qs and "state" not in c:
        raise ClaimsFileError(f"{where}: quantity derivative needs state = the state's name")
    if "reaching_law" in qs and "sliding" not in c:
        raise ClaimsFileError(f"{where}: quantity reaching_law needs sliding = the declared symbol of "
                              "the sliding variable")
    return qs


def _reaching_law(pm, loop, c, loc, where):
    """``-K sign(sigma)`` of an ``[smc]`` model with a relay; the printed left side must be the
    derivative of the ``sliding`` symbol (``\\dot\\sigma``, the symbol ``sigmadot``)."""
    if pm.nonlinearity.kind != "relay" or pm.nonlinearity.amplitude != 1:
        raise ClaimsFileError(f"{where}.quantity: reaching_law is -K sign(sigma), the reaching law of a "
                              f"unit relay; model {pm.name} switches with {pm.nonlinearity.kind}"
                              + (f" of amplitude {pm.nonlinearity.amplitude}" if pm.nonlinearity.kind == "relay" else ""))
    lhs = loc.chains[0].parts[0] if len(loc.chains) == 1 else None
    if not (isinstance(lhs, sp.Symbol) and lhs.name == f"{c['sliding']}dot"):
        raise ClaimsFileError(f"{where}: the reaching law's left side must be the derivative of "
                              f"{c['sliding']} ({c['sliding']}dot), not {show(sp.sstr(lhs)[:40])}")
    return -loop.reaching_law.K * sp.sign(loop.sliding_variable)


def _derived(loop, q, c, where):
    """The composed loop's quantity ``q`` in its states (and sliding variable)."""
    if q == "sliding_variable":
        return loop.sigma
    if q == "control_law":
        return loop.control_law
    if q == "equivalent_control":
        return loop.equivalent_control
    names = [x.name for x in loop.states]
    if c["state"] not in names:
        raise ClaimsFileError(f"{where}.state: {show(c['state'])} is not a state of the model "
                              f"({', '.join(names)})")
    i = names.index(c["state"])
    if loop.B[i] != 0:
        raise ClaimsFileError(f"{where}.state: the derivative of {c['state']} holds the switching input")
    # row i of w' = A w + B n1 with B_i = 0
    return sp.expand((loop.A[i, :] * sp.Matrix(loop.states))[0])


def model_equation(c, ctx, loc, where, assume):
    """The printed right side against the composed loop's sliding variable or control law."""
    from ...decision.exact.decide import equal

    if c.get("quantity") in ALONE:
        from .signals import manifold_equation, signal_equation

        fn = signal_equation if c["quantity"] == "equation" else manifold_equation
        return fn(c, ctx, loc, where, assume)
    N = ctx.notation
    pm = ctx.models[c["model"]]
    qs = _quantities(c, where)
    try:
        loop = pm.model.composed()
    except DsmError as exc:
        raise ClaimsFileError(f"{where}.model: {str(exc).splitlines()[0]}") from None
    if len(qs) == 1:
        printed = [no_undefined(side(loc, c, where), where, N.functions)]
    elif len(loc.chains) != len(qs):
        raise ClaimsFileError(f"{where}.quantity: {len(qs)} quantities for the {len(loc.chains)} "
                              "equations of the location")
    else:
        printed = [no_undefined(ch.parts[-1], where, N.functions) for ch in loc.chains]
    sliding = declared_symbol(ctx, c["sliding"], f"{where}.sliding") if "sliding" in c else None
    what = " and ".join(QUANTITIES[q] for q in qs)
    derived = [_reaching_law(pm, loop, c, loc, where) if q == "reaching_law" else _derived(loop, q, c, where)
               for q in qs]

    def decide(ctx):
        # the printed states and sliding variable are the loop's symbols (by name: the loop's
        # states carry the model file's assumptions, the declared ones the paper's)
        names = {x.name: x for x in loop.states}
        ps = []
        for e in printed:
            p = N.expand(e, where)
            reps = {x: names[x.name] for x in p.free_symbols if x.name in names}
            if sliding is not None:
                reps[sliding] = loop.sliding_variable
            ps.append(p.xreplace(reps))
        # several equations: entrywise, as one column (the first differing entry named)
        p, d = (ps[0], derived[0]) if len(ps) == 1 else (sp.Matrix(ps), sp.Matrix(derived))
        return explain(equal(p, d, assume(ctx), why=f"{what} of model {pm.name}"),
                       f"not {what} of model {pm.name}")

    return Compiled(decide, f"{what} of {pm.name}")


LAW_KINDS = {"model_equation": model_equation}
