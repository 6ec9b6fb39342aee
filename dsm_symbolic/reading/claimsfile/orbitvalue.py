"""Orbit values stated in prose (kind ``orbit_value``): "the simulated chattering amplitude is
0.012", outside every table, against the periodic orbit of a model at the claim's values.

The value is the one a table cell of quantity ``orbit_amplitude`` or ``orbit_frequency`` would
take (:func:`.tables.orbit_enclosure`: the exact event-driven orbit of a piecewise-linear loop,
switching conditions with matrix exponentials, relative bound 1e-9; a shooting orbit with its
error estimate).  The printed number stands for its digits (printed +- half a unit of the last
one).  VERIFIED when the whole enclosure ``[v - err, v + err]`` rounds to them; REFUTED only
when the discrepancy is well above the numeric layer's error bound, i.e. when the enclosure
widened :data:`MARGIN` times still misses the printed interval; UNDECIDED otherwise (a value so
close to the printed digits that the bound of a floating-point orbit does not settle it).
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp

from ...verdicts.registry import REFUTED, UNDECIDED, Outcome
from . import loops as L
from .compiled import Compiled
from .locate import side
from .schema import ClaimsFileError, show

QUANTITIES = ("orbit_amplitude", "orbit_frequency")
#: how many error bounds the discrepancy must exceed for a REFUTED
MARGIN = 10


def orbit_value(c, ctx, loc, where, assume):
    """The printed number against the model's periodic orbit at ``values``."""
    from .valuekind import printed_decimal
    from .tables import enclosure_verdict, orbit_enclosure

    printed = side(loc, c, where)
    if not (isinstance(printed, sp.Rational) or (printed.is_number and printed.is_Rational)):
        raise ClaimsFileError(f"{where}: the printed side {show(printed)} is not a number")
    digits = printed_decimal(loc.latex, printed, where, last=c.get("side", "rhs") != "lhs")
    q = c["quantity"]
    if q not in QUANTITIES:
        raise ClaimsFileError(f"{where}.quantity: {show(q)} is not one of {', '.join(QUANTITIES)}")
    output = c.get("output", "sigma")
    pm = ctx.model_at(c["model"], c.get("values", {}), where)
    L.check_output(pm, output, f"{where}.output")

    def decide(ctx):
        got = orbit_enclosure(pm, q, output)
        if isinstance(got, Outcome):
            return got
        v, err, method, extra = got
        verdict, cert = enclosure_verdict(v - err, v + err, digits)
        why = f"orbit value {float(v):.8g} +- {float(err):.2g}, printed {digits}"
        if verdict is REFUTED:
            wide, _ = enclosure_verdict(v - MARGIN * err, v + MARGIN * err, digits)
            if wide is not REFUTED:
                verdict = UNDECIDED
                why += f": the discrepancy is within {MARGIN} times the error bound"
        return Outcome(verdict, f"{method} vs printed digits", sp.Rational(Fraction(digits)),
                       sp.Float(float(v), 15), certificate=dict(cert, error_bound=str(float(err))),
                       why=why, extra=extra)

    return Compiled(decide, f"printed {digits} is the {q.replace('_', ' ')} of {output} of model {pm.name}")


ORBIT_KINDS = {"orbit_value": orbit_value}
