"""Section IV, the dynamic sliding manifold (DSM): stability, HB analysis, Theorems 1 and 2."""

import sympy as sp

from dsm_symbolic.analysis.hb import derive as hb
from . import symbols as S
from dsm_symbolic.verdicts.registry import VERIFIED
from dsm_symbolic.decision.exact.decide import equal
from dsm_symbolic.decision.exact.ratfunc import cancel, factor
from dsm_symbolic.analysis.stability.routh import hurwitz_conditions

from . import REGISTRY as R

ft, gt, al = S.ftilde, S.gtilde, S.alpha
FNEG = (ft < 0,)
#: q~ = g~ h / l: the one combination of (g, h, l) the scaled cubic depends on
qt = sp.Symbol("qtilde", real=True)


def _chain(ctx, label):
    return ctx.paper.chain(label)


def _rhs(ctx, label):
    return _chain(ctx, label).parts[-1]


def _rows(ctx, label):
    """Chains of each row of a multi-row display."""
    return ctx.paper.display(label).row_chains()


def _coefficients(ctx):
    """a_2 and a_1 as printed in the prose after eq:DSM_SOL_transfer function."""
    subs = {}
    for ch in _rows(ctx, "dsm:coefficients"):
        lhs, rhs = ch.parts[0], ch.parts[-1]
        if isinstance(lhs, sp.Symbol):
            subs[lhs] = rhs
    return subs


def _sub_coefficients(ctx, expr):
    subs = _coefficients(ctx)
    by_name = {s.name: v for s, v in subs.items()}
    rep = {s: by_name[s.name] for s in expr.free_symbols if s.name in by_name}
    return expr.xreplace(rep)


# ------------------------------------------------------------------ the manifold


# ------------------------------------------------------------------ the loop and its transfer functions


@R.claim("eq:DSM_SOL_partially_closed_loop", section="IV-B", where="eq. (17)",
         label="eq:DSM_SOL_partially_closed_loop",
         statement="Sigma_D: (z, x, xi1, xi2)' = A_D w + B_D u_HB, sigma_D = C_D w",
         expected=VERIFIED, reason="composing plant, actuator, DSM and eq. (14) gives the printed matrices",
         depends_on=("eq:DSM_control_law", "eq:actuator_SOL"))
def _(ctx):
    A, B, C = ctx.paper.display("eq:DSM_SOL_partially_closed_loop").state_space()
    L = ctx.dynamic
    return equal(sp.Matrix.vstack(sp.Matrix.hstack(A, B), sp.Matrix.hstack(C, sp.zeros(1, 1))),
                 sp.Matrix.vstack(sp.Matrix.hstack(L.A, L.B), sp.Matrix.hstack(L.C, sp.zeros(1, 1))),
                 (sp.Ne(S.l, 0),))


def _cubic(ctx):
    """The cubic factor of the denominator of G_D,sigma (the denominator is s * cubic)."""
    return ctx.memo("cubic", lambda: _cubic_uncached(ctx))


def _cubic_uncached(ctx):
    num, den = sp.fraction(factor(ctx.G_D))
    den = sp.expand(den)
    q, r = sp.div(den, S.s, S.s)
    if r != 0:
        raise ValueError("denominator has no factor s")
    lc = sp.Poly(q, S.s).LC()
    # normalise to the printed leading coefficient l tau^2
    return sp.expand(q * S.l * S.tau**2 / lc)


def _scaled_cubic_conditions(ctx):
    return ctx.memo("scaled_cubic", lambda: _scaled_cubic_conditions_uncached(ctx))


def _scaled_cubic_conditions_uncached(ctx):
    """Hurwitz conditions of the cubic in s~ = s tau, divided by l tau^2, in (f~, q~).

    Reductions (each exact): multiplying a polynomial by the nonzero constant 1/(l tau^2) keeps
    its roots; s = s~/tau with tau > 0 maps the open left half plane onto itself; the scaled
    cubic depends on (g, h, l) only through q~ = g~ h / l.
    """
    cub = _cubic(ctx)
    scaled = sp.expand(cancel(cub.subs(S.s, S.stilde / S.tau) / (S.l * S.tau**2) * S.tau**3))
    scaled = sp.expand(scaled.subs({S.f: ft / S.tau, S.g: qt * S.l / (S.h * S.tau)}))
    if scaled.free_symbols - {S.stilde, ft, qt}:
        raise ValueError(f"scaled cubic still depends on {scaled.free_symbols - {S.stilde, ft, qt}}")
    return scaled, hurwitz_conditions(scaled, S.stilde)


# ------------------------------------------------------------------ Theorem 1


# thm1:limit-unreachable is a claims-file claim (kind hurwitz on the model dsm_near).


def _sigma_D_lim(ctx):
    return ctx.memo('_sigma_D_lim', lambda: _sigma_D_lim_uncached(ctx))


def _sigma_D_lim_uncached(ctx):
    re_wp = cancel(ctx.G_D_lim_iw[0].subs(S.omegatilde, ctx.omega_pD[0]))
    return hb.hb_amplitude(re_wp, "positive", ctx.N_relay)


def _sigma_S(ctx):
    return ctx.memo('_sigma_S', lambda: _sigma_S_uncached(ctx))


def _sigma_S_uncached(ctx):
    re_wp = cancel(ctx.G_S_iw[0].subs(S.omega, ctx.omega_pS[0]))
    return hb.hb_amplitude(re_wp, "positive", ctx.N_relay)


def _finite_alpha_at(ctx, f0, a0):
    """Exact sigma and x ratios (D over S) at a rational point (f~, alpha) = (f0, a0).

    The point is substituted first: P(W) then has rational coefficients, its positive root is
    W+ = (-p1 + sqrt(p1^2 - 4 p0))/2 (P monic), and Re G, |G_x|^2 are rational functions of W
    evaluated at that algebraic number.  K tau cancels from both ratios.
    """
    d = ctx.finite_alpha
    W = d["W"]
    pt = {S.ftilde: f0, al: a0}
    P = sp.Poly(d["P"].subs(pt), W)
    if P.degree() != 2 or P.LC() != 1:
        raise ValueError(f"P(W) at {pt} is not a monic quadratic: {P}")
    _, p1, p0 = P.all_coeffs()
    Wp = (-p1 + sp.sqrt(p1**2 - 4 * p0)) / 2
    polys = ctx.memo("finite_alpha_W", lambda: _ratio_polys(d))
    for p_ in polys:
        if p_.free_symbols - {W, S.ftilde, al}:
            raise ValueError("K tau does not cancel from the amplitude ratios")
    # numerator and denominator as polynomials in W with rational coefficients at the point
    nre, dre, nm2, dm2 = (sp.Poly(p_, W, S.ftilde, al) for p_ in polys)
    at = [sp.Poly(q.as_expr().subs(pt), W) for q in (nre, dre, nm2, dm2)]
    vals = [q.as_expr().subs(W, Wp) for q in at]
    sigma_ratio = 2 * vals[0] / vals[1]           # (4 Re G/pi) / (2 K tau/pi)
    x_ratio = 2 * sp.sqrt(vals[2] / vals[3])      # (4 |G_x|/pi) / (2 K tau/pi)
    return sigma_ratio, x_ratio, Wp


def _ratio_polys(d):
    """Re G/(K tau) and |G_x|^2/(K tau)^2 at w~^2 = W, as (numerator, denominator) polynomials."""
    W = d["W"]
    n1, d1 = (_even_in_w(e, W) for e in sp.fraction(cancel(d["re"])))
    n2, d2 = (_even_in_w(e, W) for e in sp.fraction(cancel(d["mag2_x"])))
    # K tau (resp. (K tau)^2) divides out exactly; cancel checks it
    n1, d1 = sp.fraction(cancel(n1 / (d1 * S.K * S.tau)))
    n2, d2 = sp.fraction(cancel(n2 / (d2 * (S.K * S.tau) ** 2)))
    return sp.expand(n1), sp.expand(d1), sp.expand(n2), sp.expand(d2)


def _even_in_w(poly_expr, W):
    """A polynomial in w~ with even powers only, rewritten in W = w~^2 (exponent k -> k/2)."""
    P = sp.Poly(poly_expr, S.omegatilde)
    if any(k % 2 for (k,) in P.monoms()):
        raise ValueError("expected a polynomial even in w~")
    return sp.Add(*[c * W ** (k // 2) for (k,), c in P.terms()])


# remark1:unscaled-limit is a claims-file claim (kind statement).


# ------------------------------------------------------------------ Remark 2: finite alpha


# remark2:hb-polynomial is a claims-file claim (kind hb_polynomial on the model dsm_alpha).


# ------------------------------------------------------------------ Theorem 2


def _x_D_lim(ctx):
    return ctx.memo('_x_D_lim', lambda: _x_D_lim_uncached(ctx))


def _x_D_lim_uncached(ctx):
    m2 = hb.magnitude_squared(ctx.G_Dx_lim[0], S.stilde, S.omegatilde)
    m2_wp = factor(m2.subs(S.omegatilde, ctx.omega_pD[0]))
    re_wp = cancel(ctx.G_D_lim_iw[0].subs(S.omegatilde, ctx.omega_pD[0]))
    u = cancel(_sigma_D_lim(ctx) / re_wp)
    return u * sp.sqrt(m2_wp), m2_wp


