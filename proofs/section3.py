"""Section III, chattering analysis for the static sliding manifold (SSM)."""

import sympy as sp

from . import symbols as S
from dsm_symbolic.verdicts.registry import VERIFIED, Outcome, REFUTED
from dsm_symbolic.decision.exact.decide import equal
from dsm_symbolic.loops.models import integrator_plant, second_order_actuator
from dsm_symbolic.decision.exact.ratfunc import cancel

from . import REGISTRY as R

POS = (S.K > 0, S.tau > 0)


@R.claim("ssm:equivalent-control-vanishes", section="III", where="Sec. III, after eq. (6)",
         kind="prose",
         statement="the equivalent control vanishes for the integrator, so Sigma_S is the open loop "
                   "(plant + actuator) with input gain -K",
         expected=VERIFIED, reason="u_eq = 0 and (A_S, B_S) = (A_open, -K B_open) exactly")
def _(ctx):
    L = ctx.static
    if cancel(L.equivalent_control) != 0:
        return Outcome(REFUTED, "exact", None, L.equivalent_control,
                       why=f"u_eq = {L.equivalent_control} != 0")
    p, a = integrator_plant(), second_order_actuator()
    A_open = sp.diag(p.A, a.A)
    A_open[0:p.order, p.order:] = p.B * a.C
    B_open = sp.Matrix.vstack(sp.zeros(p.order, 1), a.B)
    out = equal(sp.Matrix.hstack(L.A, L.B), sp.Matrix.hstack(A_open, -S.K * B_open))
    out.why = "u_eq = 0; " + out.why
    return out


@R.claim("eq:SMC_SOL_partially_closed_loop", section="III", where="eq. (6)",
         label="eq:SMC_SOL_partially_closed_loop",
         statement="Sigma_S: (x, xi1, xi2)' = A_S w + B_S u_HB, sigma_S = C_S w",
         expected=VERIFIED, reason="composing plant, actuator, SSM and control law gives the printed matrices",
         depends_on=("eq:SMC_control_law", "eq:actuator_SOL"))
def _(ctx):
    A, B, C = ctx.paper.display("eq:SMC_SOL_partially_closed_loop").state_space()
    L = ctx.static
    return equal(sp.Matrix.vstack(sp.Matrix.hstack(A, B), sp.Matrix.hstack(C, sp.zeros(1, 1))),
                 sp.Matrix.vstack(sp.Matrix.hstack(L.A, L.B), sp.Matrix.hstack(L.C, sp.zeros(1, 1))))


# hb:convention is a claims-file claim (kind hb_equation, proofs/paper/claims.toml).
