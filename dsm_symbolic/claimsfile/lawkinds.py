"""The equations of a sliding-mode design as a paper prints them (kind ``model_equation``): the
sliding variable and the control law of an ``[smc]`` model, against the loop
:func:`dsm_symbolic.models.compose` builds from the model's plant, actuator, manifold and reaching
law (the one whose transfer functions and harmonic balance the other kinds derive).

The printed states are the model's by name (``x`` the plant's, ``z`` a dynamic manifold's, as
``dsm analyze`` names them); ``sliding`` names the declared symbol the paper writes for the sliding
variable inside the control law (``\\sigma_{\\mathrm{D}}`` in ``\\sign(\\sigma_{\\mathrm{D}})``).
"""

from __future__ import annotations

import sympy as sp

from ..errors import DsmError
from .kinds import Compiled, _no_undefined, _symbol, explain
from .locate import side
from .schema import ClaimsFileError, show

#: quantity -> (attribute of the composed loop, what it is)
QUANTITIES = {"sliding_variable": ("sigma", "the sliding variable"),
              "control_law": ("control_law", "the control law (reaching law solved for u, with the "
                                             "equivalent control)")}


def model_equation(c, ctx, loc, where, assume):
    """The printed right side against the composed loop's sliding variable or control law."""
    from ..decide import equal

    N = ctx.notation
    pm = ctx.models[c["model"]]
    q = c.get("quantity", "")
    if q not in QUANTITIES:
        raise ClaimsFileError(f"{where}.quantity: {show(q)} is not one of {', '.join(QUANTITIES)}")
    try:
        loop = pm.model.composed()
    except DsmError as exc:
        raise ClaimsFileError(f"{where}.model: {str(exc).splitlines()[0]}") from None
    printed = _no_undefined(side(loc, c, where), where, N.functions)
    sliding = _symbol(ctx, c["sliding"], f"{where}.sliding") if "sliding" in c else None
    attr, what = QUANTITIES[q]
    derived = getattr(loop, attr)

    def decide(ctx):
        # the printed states and sliding variable are the loop's symbols (by name: the loop's
        # states carry the model file's assumptions, the declared ones the paper's)
        p = N.expand(printed, where)
        names = {x.name: x for x in loop.states}
        reps = {x: names[x.name] for x in p.free_symbols if x.name in names}
        if sliding is not None:
            reps[sliding] = loop.sliding_variable
        p = p.xreplace(reps)
        return explain(equal(p, derived, assume(ctx), why=f"{what} of model {pm.name}"),
                       f"not {what} of model {pm.name}")

    return Compiled(decide, f"{what} of {pm.name}")


LAW_KINDS = {"model_equation": model_equation}
