"""Section III, chattering analysis for the static sliding manifold (SSM)."""

import sympy as sp

from dsm_symbolic.analysis.hb import derive as hb
from . import symbols as S
from dsm_symbolic.verdicts.registry import VERIFIED
from dsm_symbolic.decision.exact.decide import holds
from dsm_symbolic.decision.exact.ratfunc import cancel

from . import REGISTRY as R

POS = (S.K > 0, S.tau > 0)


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


