"""Section IV, the dynamic sliding manifold (DSM): stability, HB analysis, Theorems 1 and 2."""

import sympy as sp

from dsm_symbolic import hb
from . import symbols as S
from dsm_symbolic.claims import ERRATUM, REFUTED, UNDECIDED, VERIFIED, Outcome
from dsm_symbolic.decide import equal, holds
from dsm_symbolic.ratfunc import cancel, factor
from dsm_symbolic.routh import hurwitz_conditions


from . import REGISTRY as R

ft, gt, al = S.ftilde, S.gtilde, S.alpha
POS = (S.K > 0, S.tau > 0)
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


@R.claim("eq:DSM", section="IV", where="eq. (13)", label="eq:DSM", kind="definition",
         statement="DSM: z' = f z + g x, sigma_D = h z + l x",
         expected=VERIFIED, reason="the dynamic-manifold model reproduces both rows")
def _(ctx):
    L = ctx.dynamic
    rows = _rows(ctx, "eq:DSM")
    derived_zdot = (L.A[0, :] * sp.Matrix(L.states))[0]  # z-row of the composed loop
    outs = [equal(rows[0].parts[-1], derived_zdot), equal(rows[1].parts[-1], L.sigma)]
    bad = [o for o in outs if o.verdict is not VERIFIED]
    out = bad[0] if bad else outs[0]
    out.paper = sp.Matrix([r.parts[-1] for r in rows[:2]])
    out.derived = sp.Matrix([derived_zdot, L.sigma])
    return out


@R.claim("eq:SM_dynamic", section="IV", where="eq. (13b)", label="eq:SM_dynamic", kind="definition",
         statement="sigma_D = h z + l x", expected=VERIFIED,
         reason="the dynamic manifold's sliding variable")
def _(ctx):
    return equal(_rhs(ctx, "eq:SM_dynamic"), ctx.dynamic.sigma)


@R.claim("eq:DSM_control_law", section="IV", where="eq. (14)", label="eq:DSM_control_law",
         statement="u = -l^{-1}(K sign(sigma_D) + h f z + h g x), including the equivalent control",
         expected=VERIFIED,
         reason="solving sigma_D' = h(f z + g x) + l u = -K sign(sigma_D) for u (l != 0)",
         depends_on=("eq:DSM", "eq:reaching_law"))
def _(ctx):
    paper = _rhs(ctx, "eq:DSM_control_law")
    sigma = sp.Symbol("sigma")
    paper = paper.xreplace({s: sigma for s in paper.free_symbols if s.name.startswith("sigma")})
    return equal(paper, ctx.dynamic.control_law, (sp.Ne(S.l, 0),))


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


@R.claim("thm1:scaling-invariance", section="IV-B", where="proof of Thm 1, first display",
         label="thm1:scaling-invariance",
         statement="f~ - g~ l^{-1} h = (f - g h l^{-1}) tau < 0  <=>  f - g l^{-1} h < 0",
         expected=VERIFIED, reason="the identity holds with f~ = f tau, g~ = g tau; tau > 0 keeps the sign",
         depends_on=("eq:DSM_stability_reduced",))
def _(ctx):
    ch = _chain(ctx, "thm1:scaling-invariance")
    unscale = {ft: S.f * S.tau, gt: S.g * S.tau}
    first = equal(ch.parts[0].xreplace(unscale), ch.parts[1], (sp.Ne(S.l, 0),))
    if first.verdict is not VERIFIED:
        first.verdict = ERRATUM
        first.corrected = (S.f - S.g * S.h / S.l) * S.tau
        return first
    # (y tau < 0) <=> (y < 0) for tau > 0, with y = f - g h/l ranging over all reals.
    y = sp.Symbol("y", real=True)
    eqv = holds(sp.Equivalent(y * S.tau < 0, y < 0), (S.tau > 0,))
    # and the Hurwitz part of the stability constraints: the cubic's conditions in scaled
    # variables are those in the unscaled ones (s = s~/tau maps the left half plane to itself).
    eqv.paper = sp.Equivalent(ch.parts[1] < 0, ch.parts[-2] < 0) if len(ch.parts) >= 4 else None
    eqv.derived = sp.Equivalent(y * S.tau < 0, y < 0)
    eqv.why = "identity f~ - g~ h/l = (f - g h/l) tau (exact), then (y tau < 0 <=> y < 0) for tau > 0"
    return eqv


@R.claim("eq:DSM_transfer_function_scaled_subs", section="IV-B", where="eq. (19)",
         label="eq:DSM_transfer_function_scaled_subs",
         statement="G_D,sigma(s~) with h = -1, l = 1 in scaled variables",
         expected=VERIFIED, reason="substitute s = s~/tau, f = f~/tau, g = g~/tau, h = -1, l = 1 in eq. (18)",
         depends_on=("eq:DSM_SOL_transfer function",))
def _(ctx):
    return equal(_rhs(ctx, "eq:DSM_transfer_function_scaled_subs"), ctx.G_D_scaled)


def _rhs_relation(ctx, label):
    """The printed relation of a one-relation display as a SymPy Relational."""
    ch = _chain(ctx, label)
    ops = {"<": sp.Lt, ">": sp.Gt, "\\le": sp.Le, "\\ge": sp.Ge, "<=": sp.Le, ">=": sp.Ge, "=": sp.Eq}
    if len(ch.relations) != 1 or ch.relations[0] not in ops:
        raise ValueError(f"{label}: expected one relation, got {ch.relations}")
    return ops[ch.relations[0]](ch.parts[0], ch.parts[1])


@R.claim("thm1:limit-unreachable", section="IV-B", where="proof of Thm 1, after eq. (20)", kind="prose",
         statement="g~ = -f~ violates (16), yet every g~ = -f~ - eps (0 < eps < 1) meets (16) and "
                   "the Hurwitz conditions, so the limit is approached from inside the stable set",
         expected=VERIFIED, reason="(16) is f~ + g~ < 0: equality at g~ = -f~; Routh-Hurwitz holds near it",
         depends_on=("dsm:routh-hurwitz", "eq:DSM_stability_reduced"))
def _(ctx):
    eps = sp.Symbol("epsilon", positive=True)
    scaled, conds = _scaled_cubic_conditions(ctx)
    g_eps = -ft - eps
    conds_e = [c.xreplace({qt: -g_eps}) for c in conds]
    at_limit = holds(sp.Not(ft + (-ft) < 0), FNEG)
    near = holds(sp.And(ft + g_eps < 0, *conds_e), FNEG + (eps < 1,))
    if at_limit.verdict is not VERIFIED:
        return at_limit
    near.derived = sp.And(ft + g_eps < 0, *conds_e)
    near.why = "at g~ = -f~ (16) reads 0 < 0 (false); for g~ = -f~ - eps it and Routh-Hurwitz hold"
    return near


@R.claim("thm1:imag-limit", section="IV-B", where="proof of Thm 1, display before eq. (21)",
         label="thm1:imag-limit",
         statement="lim Im G_D,sigma(i w~) = -K tau (w~^2 + 2f~ - 1) / (w~ ((w~^2 + 2f~ - 1)^2 + (2w~ - f~ w~)^2))",
         expected=VERIFIED, reason="imaginary part of eq. (20) at s~ = i w~",
         depends_on=("eq:DSM_SOL_transfer_function_lim",))
def _(ctx):
    ch = _chain(ctx, "thm1:imag-limit")
    cands = [p for p in ch.parts if p != 0 and not p.has(sp.Function) and p.has(S.omegatilde)]
    if not cands:
        raise ValueError("thm1:imag-limit: no printed expression in w~")
    return equal(cands[0], ctx.G_D_lim_iw[1])


@R.claim("eq:DSM_periodic_frequency", section="IV-B", where="eq. (21)", label="eq:DSM_periodic_frequency",
         statement="the only positive root of lim Im G_D,sigma(i w~) = 0 is w~_p,D = sqrt(1 - 2 f~)",
         expected=VERIFIED, reason="the numerator K tau (w~^2 + 2f~ - 1) has one positive root for f~ < 1/2",
         depends_on=("thm1:imag-limit",))
def _(ctx):
    roots = ctx.omega_pD
    paper = _rhs(ctx, "eq:DSM_periodic_frequency")
    if len(roots) != 1:
        return Outcome(REFUTED, "exact roots", paper, roots, why=f"positive roots {roots}")
    out = equal(paper, roots[0], FNEG)
    out.why = f"positive roots of the Im numerator: {roots} (real for f~ < 1/2)"
    return out


@R.claim("thm1:real-limit", section="IV-B", where="proof of Thm 1, display after eq. (21)",
         label="thm1:real-limit",
         statement="lim Re G_D,sigma(i w~_p,D) = K tau (2 - f~)/((w~^2 + 2f~ - 1)^2 + (2w~ - f~ w~)^2) "
                   "= K tau/(2 f~^2 - 5 f~ + 2)",
         expected=VERIFIED, reason="real part of eq. (20); at w~^2 = 1 - 2f~ the first square vanishes",
         depends_on=("eq:DSM_SOL_transfer_function_lim", "eq:DSM_periodic_frequency"))
def _(ctx):
    ch = _chain(ctx, "thm1:real-limit")
    forms = [p for p in ch.parts[1:] if not p.has(sp.Function)]
    re = ctx.G_D_lim_iw[0]
    wp = ctx.omega_pD[0]
    general = equal(forms[0], re)
    if general.verdict is not VERIFIED:
        general.why = "first printed form: " + general.why
        return general
    at = cancel(re.subs(S.omegatilde, wp))
    final = equal(forms[-1], at, FNEG)
    final.why = "both printed forms equal the derived real part (general w~, and at w~_p,D)"
    final.extra["re_at_wp"] = str(factor(at))
    return final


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


@R.claim("thm1:inequality", section="IV-B", where="proof of Thm 1, final chain", label="thm1:inequality",
         kind="inequality",
         statement="lim sigma_hat_D < sigma_hat_S <=> 4 K tau/(pi(2f~^2-5f~+2)) < 2 K tau/pi <=> 2f~^2 - 5f~ > 0, "
                   "fulfilled for all f~ < 0",
         expected=VERIFIED,
         reason="each side is the derived amplitude; the equivalences hold where 2f~^2-5f~+2 > 0, "
                "in particular for f~ < 0, and f~(2f~ - 5) > 0 there",
         depends_on=("eq:DSM_magnitude_sigma", "eq:SMC_Amp_sigma"))
def _(ctx):
    rows = _rows(ctx, "thm1:inequality")
    sD, sS = _sigma_D_lim(ctx), _sigma_S(ctx)
    steps = []
    # step 1: the printed middle row's sides are the derived amplitudes
    mid = rows[1]
    left = equal(mid.parts[0], sD, POS + FNEG)
    right = equal(mid.parts[1], sS, POS)
    steps += [("middle row, left side = lim sigma_hat_D", left), ("middle row, right side = sigma_hat_S", right)]
    rel_mid = sp.Lt(mid.parts[0], mid.parts[1])
    rel_last = _relation(rows[2])
    steps.append(("row 2 <=> row 3 on f~ < 0", holds(sp.Equivalent(rel_mid, rel_last), POS + FNEG)))
    steps.append(("row 3 for all f~ < 0", holds(rel_last, FNEG)))
    bad = [(n, o) for n, o in steps if o.verdict is not VERIFIED]
    out = steps[-1][1] if not bad else bad[0][1]
    if bad:
        out.why = f"step '{bad[0][0]}' is {out.verdict}: " + (out.why or "")
    else:
        out.why = "; ".join(n for n, _ in steps) + ": all VERIFIED"
    # the equivalence is not unconditional: it fails where 2f~^2-5f~+2 < 0
    uncond = holds(sp.Equivalent(rel_mid, rel_last), POS)
    out.extra["equivalence_without_f_negative"] = str(uncond.verdict)
    if uncond.counterexample:
        out.extra["equivalence_counterexample"] = uncond.counterexample
    out.extra["steps"] = {n: str(o.verdict) for n, o in steps}
    out.derived = sp.Lt(sD, sS)
    return out


def _relation(ch):
    ops = {"<": sp.Lt, ">": sp.Gt, "\\le": sp.Le, "\\ge": sp.Ge, "<=": sp.Le, ">=": sp.Ge}
    rel = [r for r in ch.relations if r in ops]
    if len(rel) != 1:
        raise ValueError(f"expected one inequality in row, got {ch.relations}")
    i = ch.relations.index(rel[0])
    return ops[rel[0]](ch.parts[i], ch.parts[i + 1])


@R.claim("lemma:mag_sigma", section="IV-B", where="Theorem 1", kind="theorem",
         statement="a DSM can be chosen such that the (HB) chattering amplitude of sigma is smaller than with the SSM",
         expected=VERIFIED,
         reason="the limit inequality holds for all f~ < 0, the limit is approached inside the stable set, "
                "and an exact finite-g witness exists",
         depends_on=("eq:DSM_magnitude_sigma", "eq:SMC_Amp_sigma", "thm1:inequality",
                     "thm1:limit-unreachable", "eq:DSM_periodic_frequency", "thm1:scaling-invariance"))
def _(ctx):
    # The limit g~ = -f~ itself is not admissible, so the theorem needs a finite g~: decide
    # sigma_hat_D(f~, alpha) < sigma_hat_S exactly at the example's f~ = -4 (tau = 0.1), alpha = 49/50.
    return _finite_witness(ctx, sp.Integer(-4), sp.Rational(49, 50), which="sigma")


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


def _finite_witness(ctx, f0, a0, which):
    from dsm_symbolic.intervals import enclose

    s_ratio, x_ratio, Wp = _finite_alpha_at(ctx, f0, a0)
    val = s_ratio if which == "sigma" else x_ratio
    lo, hi = enclose(val)
    stable = _hurwitz_at(ctx, f0, a0)
    verdict = VERIFIED if (hi < 1 and stable) else REFUTED if lo > 1 else UNDECIDED
    return Outcome(verdict, "exact algebraic value enclosed by arb balls (128 bits)", None,
                   sp.Lt(sp.Symbol(f"{which}_ratio"), 1), (ft < 0, al > 0, al < 1),
                   why=f"at f~ = {f0}, alpha = {a0} (g~ = -alpha f~): W+ = {sp.N(Wp, 12)}, "
                       f"{which}_hat_D/{which}_hat_S in [{float(lo):.6f}, {float(hi):.6f}], loop Hurwitz: {stable}",
                   certificate={"point": {"ftilde": str(f0), "alpha": str(a0)}, "W+": str(Wp),
                                "ratio": str(val), "ratio_enclosure": [str(lo), str(hi)], "hurwitz": stable})


def _hurwitz_at(ctx, f0, a0):
    from dsm_symbolic.routh import is_hurwitz_exact

    scaled, _ = _scaled_cubic_conditions(ctx)
    cub = scaled.subs({ft: f0, qt: a0 * f0})  # q~ = g~ h/l = -g~ = alpha f~
    return is_hurwitz_exact(sp.expand(cub), S.stilde)


@R.claim("remark1:unscaled-limit", section="IV-B", where="Remark 1", kind="prose",
         statement="g~ -> -f~ is the limit g -> -f, and f~ < 0 iff f < 0 (tau > 0)",
         expected=VERIFIED, reason="g~ + f~ = tau (g + f) and f~ = f tau with tau > 0")
def _(ctx):
    ident = equal((gt + ft).xreplace({gt: S.g * S.tau, ft: S.f * S.tau}), S.tau * (S.g + S.f))
    if ident.verdict is not VERIFIED:
        return ident
    out = holds(sp.Equivalent(S.f * S.tau < 0, S.f < 0), (S.tau > 0,))
    out.why = "g~ + f~ = tau (g + f) (exact), so |g~ + f~| -> 0 iff |g + f| -> 0; f tau < 0 <=> f < 0"
    return out


# ------------------------------------------------------------------ Remark 2: finite alpha


@R.claim("remark2:hb-polynomial", section="IV-B", where="Remark 2", kind="derived",
         statement="with g~ = -alpha f~, h = -1, l = 1 the HB frequency solves a quadratic P(W) = 0 in "
                   "W = w~^2 with exactly one positive root for f~ < 0, 0 < alpha < 1",
         expected=VERIFIED, reason="P is monic in W and P(0) = -(1 - alpha)^2 f~^2 < 0",
         depends_on=("eq:DSM_transfer_function_scaled_subs",))
def _(ctx):
    d = ctx.finite_alpha
    P = sp.Poly(d["P"], d["W"])
    lead, const = P.LC(), P.eval(0)
    out = holds(sp.And(sp.Gt(lead, 0), sp.Lt(const, 0)), (ft < 0, al > 0, al < 1))
    out.derived = sp.Eq(d["P"], 0)
    out.extra = {"P(W)": str(d["P"]), "positive_root": str(d["roots"][0])}
    out.why = f"P(W) = {d['P']}: monic, P(0) = {factor(const)} < 0, so one root of each sign"
    return out


def boundary_curves(ctx):
    """Exact boundary curves of Remark 2's regions, as polynomials in (f~, alpha).

    On the boundary sigma_hat_D = sigma_hat_S, i.e. 2 Re G(i w~)/(K tau) = 1 at W = w~^2 with
    P(W) = 0; Re G depends on W only, so eliminating W with a resultant gives a polynomial
    B_sigma(f~, alpha) vanishing on the boundary.  The same with |G_x|^2 (4/pi)^2 = (2 K tau/pi)^2.
    """
    d = ctx.finite_alpha
    W = d["W"]
    re_W = cancel(d["re"].subs(S.omegatilde, sp.sqrt(W)) / (S.K * S.tau))
    m2_W = cancel(d["mag2_x"].subs(S.omegatilde, sp.sqrt(W)) / (S.K * S.tau) ** 2)
    n1, d1 = sp.fraction(cancel(2 * re_W - 1))
    n2, d2 = sp.fraction(cancel(4 * m2_W - 1))
    Bs = factor(sp.resultant(d["P"], n1, W))
    Bx = factor(sp.resultant(d["P"], n2, W))
    return Bs, Bx


@R.claim("remark2:alpha", section="IV-B", where="Remark 2", kind="prose",
         statement="with g~ = -alpha f~, 0 < alpha < 1 (no limit), (f~, alpha) can be chosen such that both "
                   "sigma_hat_D < sigma_hat_S and x_hat_D < x_hat_S, with the loop Hurwitz",
         expected=VERIFIED,
         reason="exact witness f~ = -4, alpha = 49/50 (the example at tau = 0.1); region map in results/",
         depends_on=("remark2:hb-polynomial",))
def _(ctx):
    s_out = _finite_witness(ctx, sp.Integer(-4), sp.Rational(49, 50), which="sigma")
    x_out = _finite_witness(ctx, sp.Integer(-4), sp.Rational(49, 50), which="x")
    out = s_out if s_out.verdict is not VERIFIED else x_out
    if out.verdict is VERIFIED:
        out.why = "sigma: " + s_out.why + " | x: " + x_out.why
    try:
        Bs, Bx = boundary_curves(ctx)
        out.extra["boundary_sigma"] = str(Bs)
        out.extra["boundary_x"] = str(Bx)
    except Exception as exc:  # noqa: BLE001 - the boundary is extra information
        out.extra["boundary_error"] = str(exc)
    return out


@R.claim("thm2:sigma-vs-x", section="IV-B", where="prose before Thm 2", kind="prose",
         statement="sigma_hat_D < sigma_hat_S does not ensure x_hat_D < x_hat_S (family g~ = -alpha f~)",
         expected=VERIFIED,
         reason="exact witness f~ = -50, alpha = 1/2: sigma ratio < 1 while x ratio > 1",
         depends_on=("remark2:hb-polynomial",))
def _(ctx):
    s_out = _finite_witness(ctx, sp.Integer(-50), sp.Rational(1, 2), which="sigma")
    x_out = _finite_witness(ctx, sp.Integer(-50), sp.Rational(1, 2), which="x")
    if s_out.verdict is VERIFIED and x_out.verdict is REFUTED:
        return Outcome(VERIFIED, s_out.method, None, sp.And(sp.Lt(sp.Symbol("sigma_ratio"), 1),
                                                            sp.Gt(sp.Symbol("x_ratio"), 1)),
                       s_out.assumptions, why="sigma: " + s_out.why + " | x: " + x_out.why,
                       certificate={"sigma": s_out.certificate, "x": x_out.certificate})
    return Outcome(UNDECIDED, "witness search", why="witness did not separate: "
                   f"sigma {s_out.verdict}, x {x_out.verdict}")


# ------------------------------------------------------------------ Theorem 2


@R.claim("eq:SMC_magnitude_x", section="IV-B", where="eq. (23)", label="eq:SMC_magnitude_x",
         statement="x_hat_S = sigma_hat_S = 2 K tau / pi",
         expected=VERIFIED, reason="sigma_S = x, so G_x = G_S and the amplitudes coincide",
         depends_on=("eq:SMC_Amp_sigma",))
def _(ctx):
    ch = _chain(ctx, "eq:SMC_magnitude_x")
    L = ctx.static
    same = equal(L.transfer_function_x, L.transfer_function)
    if same.verdict is not VERIFIED:
        return same
    out = equal(ch.parts[-1], _sigma_S(ctx), POS)
    out.why = "G_x,S = G_S exactly; " + out.why
    return out


@R.claim("eq:magnitude_uHB", section="IV-B", where="eq. (24)", label="eq:magnitude_uHB",
         statement="u_hat_HB = sigma_hat_D / |G(i w_p)| = sigma_hat_D / |Re G(i w_p)| = 4/pi",
         expected=VERIFIED, reason="Im G = 0 at w_p and sigma_hat = 4 Re G/pi with Re G > 0",
         depends_on=("eq:DSM_magnitude_sigma",))
def _(ctx):
    re_wp = cancel(ctx.G_D_lim_iw[0].subs(S.omegatilde, ctx.omega_pD[0]))
    im_wp = cancel(ctx.G_D_lim_iw[1].subs(S.omegatilde, ctx.omega_pD[0]))
    if im_wp != 0:
        return Outcome(REFUTED, "exact", None, im_wp, why=f"Im G(i w_p) = {im_wp} != 0")
    u = cancel(_sigma_D_lim(ctx) / re_wp)  # |G| = |Re G| = Re G > 0 here
    return equal(_rhs(ctx, "eq:magnitude_uHB"), u, POS + FNEG)


def _x_D_lim(ctx):
    return ctx.memo('_x_D_lim', lambda: _x_D_lim_uncached(ctx))


def _x_D_lim_uncached(ctx):
    m2 = hb.magnitude_squared(ctx.G_Dx_lim[0], S.stilde, S.omegatilde)
    m2_wp = factor(m2.subs(S.omegatilde, ctx.omega_pD[0]))
    re_wp = cancel(ctx.G_D_lim_iw[0].subs(S.omegatilde, ctx.omega_pD[0]))
    u = cancel(_sigma_D_lim(ctx) / re_wp)
    return u * sp.sqrt(m2_wp), m2_wp


@R.claim("eq:DSM_magnitude_x", section="IV-B", where="eq. (27)", label="eq:DSM_magnitude_x",
         statement="lim x_hat_D = |4 K tau (f~ - 1) / (pi (1 - 2f~)^{1/2} (2f~^2 - 5f~ + 2))|",
         expected=VERIFIED, reason="|G_D,x(i w~_p,D)| u_hat_HB with |G_x|^2 rational in f~ at w~_p",
         depends_on=("eq:DSM_SOL_transfer_function_x", "eq:magnitude_uHB", "eq:DSM_periodic_frequency"))
def _(ctx):
    xD, m2 = _x_D_lim(ctx)
    out = equal(_rhs(ctx, "eq:DSM_magnitude_x"), xD, POS + FNEG)
    out.extra["abs_G_x_squared_at_wp"] = str(m2)
    return out


# (1 - 2 f~)^{1/2} > 1 stays here: in the claims file the paper's definition f~ := f tau is in
# force, and the prover's interval method exhausts its budget on it in (f, tau) before the
# chain's scaled fallback decides it (about 10 s instead of milliseconds here, in f~ alone).
@R.claim("thm2:sqrt-bound", section="IV-B", where="proof of Thm 2, before eq. (29)", label="thm2:sqrt-bound",
         kind="inequality", statement="(1 - 2 f~)^{1/2} > 1 for f~ < 0",
         expected=VERIFIED, reason="1 - 2 f~ > 1 for f~ < 0")
def _(ctx):
    return holds(_rhs_relation(ctx, "thm2:sqrt-bound"), FNEG)


@R.claim("thm2:inequality", section="IV-B", where="proof of Thm 2, gather (28)", label="thm2:inequality",
         kind="inequality",
         statement="lim x_hat_D < x_hat_S <=> |2(f~ - 1)/((1 - 2f~)^{1/2}(2f~^2 - 5f~ + 2))| < 1, true for all f~ < 0",
         expected=VERIFIED,
         reason="the ratio is the product of 2(1-f~)/(2f~^2-5f~+2) < 1 and (1-2f~)^{-1/2} < 1; tight as f~ -> 0-",
         depends_on=("eq:DSM_magnitude_x", "eq:SMC_magnitude_x", "eqn:lars_inequality", "thm2:sqrt-bound"))
def _(ctx):
    rows = _rows(ctx, "thm2:inequality")
    final = _relation(rows[-1])
    xD, _ = _x_D_lim(ctx)
    xS = _sigma_S(ctx)
    eqv = holds(sp.Equivalent(sp.Lt(xD, xS), final), POS + FNEG)
    if eqv.verdict is not VERIFIED:
        eqv.why = "x_hat_D < x_hat_S is not equivalent to the printed inequality: " + eqv.why
        return eqv
    out = holds(final, FNEG)
    # the two supporting facts imply the final inequality (the proof's argument)
    sq = sp.sqrt(1 - 2 * ft)
    Pf = 2 * ft**2 - 5 * ft + 2
    step = holds(sp.Implies(sp.And(sq > 1, Pf > 2 * (1 - ft)), final), FNEG)
    out.extra = {"equivalence": str(eqv.verdict), "supporting_facts_imply_final": str(step.verdict)}
    out.why = ("x_hat_D < x_hat_S <=> printed inequality (VERIFIED on f~ < 0); printed inequality for all "
               f"f~ < 0: {out.verdict}; supporting facts imply it: {step.verdict}")
    if step.verdict is not VERIFIED and out.verdict is VERIFIED:
        out.verdict = step.verdict
    return out


@R.claim("theorem:magnitude_x", section="IV-B", where="Theorem 2", kind="theorem",
         statement="a DSM can be chosen such that the (HB) chattering amplitude of x is smaller than with the SSM",
         expected=VERIFIED,
         reason="the limit inequality holds for all f~ < 0 and an exact finite-g witness exists",
         depends_on=("thm2:inequality", "eq:DSM_magnitude_x", "eq:SMC_magnitude_x", "thm1:limit-unreachable",
                     "eqn:lars_inequality", "thm2:sqrt-bound"))
def _(ctx):
    return _finite_witness(ctx, sp.Integer(-4), sp.Rational(49, 50), which="x")
