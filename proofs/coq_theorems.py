"""Theorems 1 and 2 of the first paper as Coq theorems composed from their steps.

Both are stated within harmonic balance, in the limit g~ -> -f~ (h = -1, l = 1), for all
K, tau > 0 and f~ < 0 (the paper's assumptions):

* Theorem 1 (``lemma:mag_sigma``): if w~ > 0 and a_D > 0 balance the DSM loop
  (Im G_D(i w~) = 0, 1/N(a_D) = Re G_D(i w~)) and w > 0, a_S > 0 balance the SSM loop, then
  a_D < a_S.
* Theorem 2 (``theorem:magnitude_x``): with the same balance, the amplitude of x,
  x_D = (4/pi) |G_D,x(i w~)| (written through its square: x_D^2 = (4/pi)^2 |G_D,x(i w~)|^2,
  x_D > 0), is below x_S = a_S (the SSM's x is its sigma, eq. (23)).

Re, Im and |.|^2 are the derived frequency responses (``ctx.G_S_iw``, ``ctx.G_D_lim_iw``, the
split of ``ctx.G_Dx_lim``); N is the describing function derived from its Fourier integral
(``ctx.N_relay``).  The steps are the chain transfer function -> Re/Im -> frequency -> amplitude
-> inequality (:func:`dsm_symbolic.outputs.coq.hbchain.hb_steps` and one inequality step), each its own
lemma in the theorem's file.
"""

from __future__ import annotations

import sympy as sp

from proofs import symbols as S
from dsm_symbolic.outputs.coq.hbchain import hb_steps
from dsm_symbolic.outputs.coq.items import CoqItem
from dsm_symbolic.outputs.coq.theorems import CoqTheorem

aD = sp.Symbol("sigmahat_D", positive=True)
aS = sp.Symbol("sigmahat_S", positive=True)
xD = sp.Symbol("xhat_D", positive=True)
#: |G_D,x(i w~)|^2, named so that the theorem states x_D^2 = (4/pi)^2 M
M = sp.Symbol("M_x", positive=True)


def _eq(a, b):
    return sp.Eq(a, b, evaluate=False)


def _lt(a, b):
    return sp.StrictLessThan(a, b, evaluate=False)


def _sign_polynomial(diff):
    """A polynomial with the sign of ``diff`` (a rational function): numerator times the
    odd-power factors of the denominator, without the factors positive by their symbols'
    assumptions (``n/d > 0  <->  n d > 0``; even powers are positive off the poles)."""
    n, d = sp.fraction(sp.cancel(sp.together(diff)))
    c, fs = sp.factor_list(n)
    cd, fd = sp.factor_list(d)
    keep = [b ** e for b, e in fs if not (b.is_positive or b is sp.pi)]
    keep += [b for b, e in fd if e % 2 and not (b.is_positive or b is sp.pi)]
    sign = 1 if c * cd > 0 else -1
    return sp.expand(sign * sp.Mul(*keep))


def _less_step(cid, a, b, hyps):
    """``a < b`` reduced to ``0 < P``, P the numerator of ``b - a`` without its positive
    factors (cleared by a positive multiplier the step lemma computes)."""
    P = _sign_polynomial(b - a)
    st = _lt(a, b)
    return CoqItem(id=cid, statement=st, hypotheses=hyps, kind="inequality",
                   reductions=[("clear_denominator", st, _lt(0, P), [])],
                   note="the inequality between the two amplitudes, cleared to a polynomial")


def _loops(ctx):
    ft = S.ftilde
    hyps = [_lt(ft, 0)]
    XS, YS = ctx.G_S_iw
    XD, YD = ctx.G_D_lim_iw
    inv = lambda a: sp.cancel(1 / ctx.N_relay.subs(S.sigmahat, a))
    sS, vS = hb_steps("ssm", XS, YS, S.omega, ctx.omega_pS[0], aS, inv(aS))
    sD, vD = hb_steps("dsm", XD, YD, S.omegatilde, ctx.omega_pD[0], aD, inv(aD), hyps=hyps)
    balance = [_eq(YD, 0), _eq(inv(aD), XD), _eq(YS, 0), _eq(inv(aS), XS)]
    return hyps, balance, sD + sS, vD, vS, inv


def theorem1(ctx):
    hyps, balance, steps, vD, vS, _ = _loops(ctx)
    steps = steps + [("inequality", _less_step("thm1:limit-inequality", vD["a_p"], vS["a_p"], hyps), None)]
    return CoqTheorem(
        id="lemma:mag_sigma", statement=_lt(aD, aS), hypotheses=hyps + balance, steps=steps,
        uses=("eq:DSM_periodic_frequency", "thm1:real-limit", "eq:DSM_magnitude_sigma",
              "eq:SMC_periodic_frequency", "eq:SMC_transfer_function_real_wp", "eq:SMC_Amp_sigma",
              "thm1:inequality"),
        note="Theorem 1 within HB, in the limit g~ -> -f~ (h = -1, l = 1): for all K, tau > 0 and"
             " f~ < 0, amplitudes a_D, a_S > 0 balancing the DSM and SSM loops satisfy a_D < a_S")


def theorem2(ctx):
    hyps, balance, steps, vD, vS, _ = _loops(ctx)
    wt = S.omegatilde
    num, den = sp.fraction(sp.cancel(ctx.G_Dx_lim[0]))
    n = sp.expand(num.subs(S.stilde, sp.I * wt))
    d = sp.expand(den.subs(S.stilde, sp.I * wt))
    Nr, Ni = n.as_real_imag()
    Dr, Di = d.as_real_imag()
    mod2 = (Nr ** 2 + Ni ** 2) / (Dr ** 2 + Di ** 2)      # |G_D,x(i w~)|^2
    u2 = (4 / sp.pi) ** 2                                 # u_HB = 4/pi (eq. (24)), squared
    wp = ctx.omega_pD[0]
    m2p = sp.factor(sp.cancel(mod2.subs(wt, wp)))
    # unevaluated products: the theorem's last step substitutes M and compares the same terms
    x_sq = _eq(xD ** 2, sp.Mul(u2, M, evaluate=False))
    mod_step = CoqItem(id="thm2:modulus", statement=_eq(M, m2p), kind="identity",
                       hypotheses=hyps + [_eq(M, mod2), _eq(wt, wp)],
                       note="|G_D,x(i w~)|^2 at w~ = w~_pD")
    lhs = sp.Mul(u2, m2p, evaluate=False)
    target = sp.Pow(vS["a_p"], 2, evaluate=False)
    sq = _lt(lhs, target)
    sq_step = CoqItem(id="thm2:limit-squared", statement=sq, hypotheses=hyps, kind="inequality",
                      reductions=[("clear_denominator", sq, _lt(0, _sign_polynomial(vS["a_p"] ** 2 - u2 * m2p)), [])],
                      note="x_D^2 < x_S^2 at the HB frequency, cleared to a polynomial in f~")
    dsm_freq = [st for st in steps if st[0] == "dsm_freq"]
    ssm = [st for st in steps if st[0].startswith("ssm_")]
    return CoqTheorem(
        id="theorem:magnitude_x", statement=_lt(xD, aS),
        hypotheses=hyps + [balance[0], balance[2], balance[3], _eq(M, mod2), x_sq],
        steps=dsm_freq + ssm + [("dsm_modulus", mod_step, None), ("squared", sq_step, None)],
        final="square",
        uses=("eq:DSM_periodic_frequency", "eq:DSM_magnitude_x", "eq:magnitude_uHB",
              "eq:SMC_magnitude_x", "eq:SMC_Amp_sigma", "thm2:inequality"),
        note="Theorem 2 within HB, in the limit g~ -> -f~ (h = -1, l = 1): for all K, tau > 0 and"
             " f~ < 0, the x amplitude x_D > 0 with x_D^2 = (4/pi)^2 |G_D,x(i w~)|^2 at the"
             " balancing w~ is below x_S = a_S (the SSM's x is its sigma, eq. (23))")


def _and(*xs):
    return sp.And(*xs, evaluate=False)


THEOREM_IDS = ("lemma:mag_sigma", "theorem:magnitude_x")


def theorem_items(ctx):
    return [theorem1(ctx), theorem2(ctx)]
