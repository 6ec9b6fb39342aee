"""Section III, chattering analysis for the static sliding manifold (SSM)."""

import sympy as sp

from dsm_symbolic import hb
from . import symbols as S
from dsm_symbolic.claims import ERRATUM, VERIFIED, Outcome, REFUTED
from dsm_symbolic.decide import equal, holds
from dsm_symbolic.models import integrator_plant, second_order_actuator
from dsm_symbolic.ratfunc import cancel

from . import REGISTRY as R
from ._latex import latex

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


@R.claim("hb:convention", section="III", where="eq. (9), the loop of Fig. 1", kind="derived",
         statement="for w' = A w + B sign(sigma), sigma = C w (B holds -K), the HB equation is "
                   "G(i w_p) = 1/N(a), and it has a positive amplitude a = 2 K tau/pi for the SSM",
         expected=VERIFIED,
         reason="sigma = G(iw) N(a) sigma; at w_p Re G_S = K tau/2 > 0, so a = 4 Re G/pi > 0")
def _(ctx):
    re_wp = cancel(ctx.G_S_iw[0].subs(S.omega, ctx.omega_pS[0]))
    a_pos = hb.hb_amplitude(re_wp, "positive", ctx.N_relay)
    a_neg = hb.hb_amplitude(re_wp, "negative", ctx.N_relay)
    out = holds(sp.And(a_pos > 0, a_neg < 0), POS)
    out.derived = sp.Eq(S.sigmahat, a_pos)
    out.extra = {"amplitude_positive_convention": str(a_pos),
                 "amplitude_negative_convention": str(a_neg)}
    out.why = (f"positive convention G = 1/N gives a = {a_pos} > 0; the paper's -1/N = G gives "
               f"a = {a_neg} < 0 (for all K, tau > 0)")
    return out


@R.claim("eq:HB_intersection", section="III", where="eq. (9)", label="eq:HB_intersection",
         statement="HB equation -1/N(sigma_hat) = G_S(i w_p)",
         expected=ERRATUM,
         reason="with the -K inside G_S this sign convention has no positive amplitude "
                "(sigma_hat = -2 K tau/pi); the loop's HB equation is G_S(i w_p) = 1/N(sigma_hat)",
         depends_on=("eq:SMC_SOL_transfer_function", "eq:DF_sign"))
def _(ctx):
    ch = ctx.paper.chain("eq:HB_intersection")
    re_wp = cancel(ctx.G_S_iw[0].subs(S.omega, ctx.omega_pS[0]))
    printed = _convention(ch.parts[0])
    a = hb.hb_amplitude(re_wp, printed, ctx.N_relay)
    out = holds(a > 0, POS)
    out.paper = sp.Eq(ch.parts[0], ch.parts[-1])
    # a real (not positive) symbol: the point is that the solution is negative
    out.derived = sp.Eq(sp.Symbol("sigmahat_HB", real=True), a)
    if out.verdict is not REFUTED:
        return out
    fix = latex(HB_CORRECTION)
    fixed = _convention(fix.lhs)
    a_fix = hb.hb_amplitude(re_wp, fixed, ctx.N_relay)
    fix_ok = holds(a_fix > 0, POS)
    out.why = (f"printed convention ({printed}) gives sigma_hat = {a} <= 0 at {out.counterexample}: "
               "no positive amplitude")
    if fix_ok.verdict is VERIFIED:
        out.verdict = ERRATUM
        out.corrected = fix
        out.why += (f"; the documented correction ({fixed} convention, the loop w' = A w + B sign(sigma)) "
                    f"gives sigma_hat = {a_fix} > 0 for all K, tau > 0; the |.| in eq:SMC_Amp_sigma hides the sign")
    return out


#: documented correction: the HB equation of the loop w' = A w + B sign(sigma), sigma = C w
HB_CORRECTION = r"\frac{1}{N(\hat{\sigma})} = G_{\mathrm{S}}(\imag \omega_{\mathrm{p}})"


def _convention(lhs):
    """The printed left side is c / N(sigma_hat): c = -1 is the negative-feedback form."""
    Ns = [a for a in lhs.atoms(sp.Function) if a.func.__name__ == "N"]
    if not Ns:
        raise ValueError(f"left side {lhs} has no N(...)")
    c = cancel(lhs * Ns[0])
    if c == -1:
        return "negative"
    if c == 1:
        return "positive"
    raise ValueError(f"left side {lhs} is not +-1/N")
