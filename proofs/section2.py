"""Section II, Problem Statement: plant, reaching law, actuator.

Definitions count: a definition is VERIFIED when the model the library builds from it
reproduces the printed display.
"""

import sympy as sp

from . import symbols as S
from dsm_symbolic.verdicts.registry import VERIFIED
from dsm_symbolic.decision.exact.decide import equal
from dsm_symbolic.loops.models import ReachingLaw, integrator_plant, second_order_actuator
from dsm_symbolic.decision.exact.ratfunc import factor

from . import REGISTRY as R


def _rhs(ctx, label):
    return ctx.paper.chain(label).parts[-1]


@R.claim("eq:system", section="II", where="eq. (1)", label="eq:system", kind="definition",
         statement="the plant is the integrator x' = u",
         expected=VERIFIED, reason="the integrator model's right-hand side is u")
def _(ctx):
    p = integrator_plant()
    derived = (p.A * sp.Matrix([S.x]) + p.B * sp.Symbol("u", real=True))[0]
    return equal(_rhs(ctx, "eq:system"), derived)


@R.claim("eq:reaching_law", section="II", where="eq. (2)", label="eq:reaching_law", kind="definition",
         statement="reaching law sigma' = -K sign(sigma), K > 0",
         expected=VERIFIED, reason="the reaching-law model is -K sign(sigma)")
def _(ctx):
    sigma = sp.Symbol("sigma", real=True)
    derived = -ReachingLaw().K * sp.sign(sigma)
    paper = _rhs(ctx, "eq:reaching_law")
    paper = paper.xreplace({s: sigma for s in paper.free_symbols if s.name.startswith("sigma")})
    return equal(paper, derived)


@R.claim("eq:actuator_SOL", section="II", where="eq. (3)", label="eq:actuator_SOL", kind="definition",
         statement="second-order actuator xi' = A_a xi + B_a u_a with time constant tau",
         expected=VERIFIED,
         reason="the actuator model reproduces the printed matrices; its transfer function is 1/(tau s+1)^2")
def _(ctx):
    act = second_order_actuator()
    ua = sp.Symbol("u_a", real=True)
    derived = act.A * sp.Matrix(act.states) + act.B * ua
    paper = sp.Matrix(_rhs(ctx, "eq:actuator_SOL"))
    paper = paper.xreplace({s: ua for s in paper.free_symbols if s.name.startswith("u_")})
    out = equal(paper, derived)
    tf = factor(act.transfer_function())
    out.extra["transfer_function"] = str(tf)
    if out.verdict is VERIFIED:
        out.why = f"row by row identical; actuator transfer function {tf}"
    return out
