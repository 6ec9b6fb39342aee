"""The paper's claims (Sections III-IV) as Coq export items.

:func:`paper_items` is the single place that states them; until the claims registry exists,
``dsm coq`` exports exactly this list.  Every statement is written from the paper's displays in
SymPy with the canonical symbols of :mod:`dsm_symbolic.loops.symbols`.  The state-space matrices come from
the composed models (:mod:`dsm_symbolic.loops.models`) and the printed transfer functions and the
Re/Im displays from the paper through the LaTeX reader, so neither side of those lemmas is
typed in.

Conventions used below
----------------------
* A transfer function "from the state space" is checked as: the vector ``W`` (computed by SymPy
  as ``(sI - A)^{-1} B``) satisfies ``(sI - A) W = B`` row by row, and ``C W`` equals the paper's
  formula.  Since ``det(sI - A) != 0`` under the hypotheses, ``W`` is the unique solution, so
  the lemma pins down ``C (sI - A)^{-1} B``.  ``s`` is complex in the paper and real in Coq: a
  rational-function identity that holds for all real ``s`` off the poles holds over C.
* Real and imaginary parts: ``X + iY = N(i w) / D(i w)`` is stated as the two real identities
  ``X Dr - Y Di = Nr`` and ``X Di + Y Dr = Ni`` (``Nr + i Ni = N(i w)`` and ``Dr + i Di = D(i w)``,
  split by SymPy from the polynomials; that split is the one step Coq does not re-check).
* Substitutions the paper makes (``w = 1/tau``, ``w = sqrt(1 - 2 ft)``, ``h = -1``, ``g~ = -f~``)
  are hypotheses ``Eq(symbol, value)``; the proofs ``subst`` them, so Coq sees the substitution
  itself, and ``sqrt(e)^2 = e`` is used through ``pow2_sqrt`` only.
* A limit ``g~ -> -f~`` is checked as the value at ``g~ = -f~`` (the rational function is
  continuous there off its poles; continuity itself is not a Coq lemma here).
"""

from __future__ import annotations

import sympy as sp

from dsm_symbolic.outputs.coq.algebra import half_pow
from dsm_symbolic.outputs.coq.items import CoqCounterexample, CoqItem

from . import symbols as S

ft, gt, st = S.ftilde, S.gtilde, S.stilde
K, tau, s, w, wt = S.K, S.tau, S.s, S.omega, S.omegatilde
f, g, h, l, alpha = S.f, S.g, S.h, S.l, S.alpha

#: 2 ft^2 - 5 ft + 2 = (2 - ft)(1 - 2 ft), the denominator of the DSM amplitudes
D = 2 * ft ** 2 - 5 * ft + 2
#: the root sqrt(1 - 2 ft) (kept unevaluated)
ROOT = half_pow(1 - 2 * ft)


def _eq(a, b):
    return sp.Eq(a, b, evaluate=False)


def _abs(x):
    return sp.Abs(x, evaluate=False)


def _resolvent_statement(A, B, C, G, var=s):
    """``(sI - A) W = B`` row by row and ``C W = G`` with ``W = (sI - A)^{-1} B`` (SymPy)."""
    M = var * sp.eye(A.rows) - A
    W = M.LUsolve(B).applyfunc(sp.factor)
    # unevaluated products and sums: SymPy would otherwise cancel s * (.../s) itself and leave
    # Coq a trivial 0 = 0
    def dot(row, vec):
        terms = [sp.Mul(row[j], vec[j], evaluate=False) for j in range(len(vec)) if row[j] != 0]
        if not terms:
            return sp.Integer(0)
        return terms[0] if len(terms) == 1 else sp.Add(*terms, evaluate=False)

    rows = [_eq(dot(M.row(i), W), B[i]) for i in range(A.rows)]
    out = dot(C.row(0), W)
    return sp.And(*rows, _eq(out, G), evaluate=False), W


def _re_im_statement(X, Y, num, den, var, omega):
    """``X + iY = num(i omega)/den(i omega)`` as two real identities (see module doc)."""
    n = sp.expand(sp.sympify(num, strict=True).subs(var, sp.I * omega))
    d = sp.expand(den.subs(var, sp.I * omega))
    Nr, Ni = n.as_real_imag()
    Dr, Di = d.as_real_imag()
    return sp.And(_eq(X * Dr - Y * Di, Nr), _eq(X * Di + Y * Dr, Ni), evaluate=False)


def smc_items():
    """Section III: the static sliding manifold."""
    items = []
    # eq:SMC_SOL_partially_closed_loop -> eq:SMC_SOL_transfer_function
    # the composed loop (models.compose) and the paper's printed formula (the LaTeX reader):
    # neither side is typed in here
    loop = _ctx().static
    A, B, C = loop.A, loop.B, loop.C
    GS = _printed("eq:SMC_SOL_transfer_function")
    stmt, _ = _resolvent_statement(A, B, C, GS)
    items.append(CoqItem(
        id="eq:SMC_SOL_transfer_function", statement=stmt, kind="identity",
        hypotheses=[sp.Ne(s, 0), sp.Ne(tau * s + 1, 0)],
        note="G_S(s) = C (sI - A)^{-1} B for the partially closed loop eq:SMC_SOL_partially_closed_loop"))
    # Im and Re of G_S(i w) (the two displays after eq:HB_intersection)
    X = _printed("ssm:real").subs(S.omega, w)
    Y = [p for p in _ctx().paper.chain("ssm:imag").parts[1:] if p != 0][0].subs(S.omega, w)
    num, den = sp.fraction(sp.cancel(loop.transfer_function))
    pair = _re_im_statement(X, Y, num, den, s, w)
    for cid, part in (("ssm:imag", "Im"), ("ssm:real", "Re")):
        items.append(CoqItem(
            id=cid, kind="identity", statement=pair,
            note=f"{part} G_S(i w) as displayed; checked with its partner: X + iY = G_S(i w),"
                 " X = Re, Y = Im"))
    # eq:SMC_periodic_frequency: Im G_S(i w) = 0 exactly at w = 1/tau (w > 0)
    freq = sp.Equivalent(_eq(Y, 0), _eq(w * tau, 1))
    freq2 = sp.Equivalent(_eq(w ** 2 * tau ** 2 - 1, 0), _eq(w * tau, 1))
    items.append(CoqItem(
        id="eq:SMC_periodic_frequency", statement=freq, kind="inequality",
        reductions=[("clear_denominator", freq, freq2, [])], facts=[sp.StrictGreaterThan(w * tau, 0, evaluate=False)],
        note="for w > 0: Im G_S(i w) = 0 <-> w = 1/tau (written w tau = 1)"))
    # eq:SMC_transfer_function_real_wp: Re G_S(i/tau) = K tau/2
    items.append(CoqItem(
        id="eq:SMC_transfer_function_real_wp", statement=_eq(X, K * tau / 2), kind="identity",
        hypotheses=[_eq(w, 1 / tau)],
        note="Re G_S(i w_pS) = K tau/2 with w_pS = 1/tau"))
    # eq:SMC_Amp_sigma: the positive solution of the HB equation 1/N(sigma) = Re G_S(i w_pS)
    # (N(sigma) = 4/(pi sigma), sigma > 0) is the printed |-2 K tau/pi|
    items.append(_amplitude_item("eq:SMC_Amp_sigma", K * tau / 2, -2 * K * tau / sp.pi, [],
                                 "sigma_S = |-2 K tau/pi| is the positive solution of"
                                 " 1/N(sigma) = Re G_S(i w_pS) = K tau/2"))
    return items


def _amplitude_item(cid, re_g, printed, hyps, note):
    """``1/N(sigma) = re_g  <->  sigma = |printed|`` for ``sigma > 0``, ``printed < 0``."""
    sig = S.sigmahat
    hb = _eq(1 / (4 / (sp.pi * sig)), re_g)
    stmt = sp.Equivalent(hb, _eq(sig, _abs(printed)))
    no_abs = sp.Equivalent(hb, _eq(sig, -printed))
    cleared = sp.Equivalent(_eq(sp.pi * sig, sp.cancel(4 * re_g)), _eq(sig, -printed))
    return CoqItem(
        id=cid, statement=stmt, kind="inequality", hypotheses=hyps,
        reductions=[("abs", stmt, no_abs, [sp.StrictLessThan(printed, 0, evaluate=False)]),
                    ("scale", no_abs, cleared, [])],
        note=note)


def _dsm_matrices():
    loop = _ctx().dynamic
    return loop.A, loop.B


_CTX = []


def _ctx():
    """The shared context: composed models and the paper's LaTeX (read once)."""
    if not _CTX:
        from .context import PaperContext as Context

        _CTX.append(Context())
    return _CTX[0]


def _printed(label):
    """The right-hand side of a paper display, read by the LaTeX reader (a_2, a_1 substituted)."""
    from proofs.section4 import _sub_coefficients

    ctx = _ctx()
    return _sub_coefficients(ctx, ctx.paper.chain(label).parts[-1])


def dsm_items():
    """Section IV: the dynamic sliding manifold, Theorems 1 and 2."""
    items = []
    a2 = 2 * l * tau - f * l * tau ** 2
    a1 = l - 2 * f * l * tau
    cubic = l * tau ** 2 * s ** 3 + a2 * s ** 2 + a1 * s + g * h - f * l
    G_sigma = _printed("eq:DSM_SOL_transfer function")
    G_x = _printed("eq:DSM_SOL_transferfunction_x")
    A, B = _dsm_matrices()
    stmt, _ = _resolvent_statement(A, B, _ctx().dynamic.C, G_sigma)
    hyps = [sp.Ne(s, 0), sp.Ne(l, 0), sp.Ne(cubic, 0)]
    items.append(CoqItem(
        id="eq:DSM_SOL_transfer function", statement=stmt, kind="identity", hypotheses=hyps,
        note="G_D,sigma(s) = C (sI - A)^{-1} B for eq:DSM_SOL_partially_closed_loop, C = (h l 0 0)"))
    stmt, _ = _resolvent_statement(A, B, _ctx().dynamic.C_x, G_x)
    items.append(CoqItem(
        id="eq:DSM_SOL_transferfunction_x", statement=stmt, kind="identity", hypotheses=hyps,
        note="G_D,x(s) = C (sI - A)^{-1} B with the output x, C = (0 1 0 0)"))
    # scaling of the stability constraint (proof of Theorem 1)
    q = f - g * h / l
    items.append(CoqItem(
        id="thm1:scaling-invariance", kind="inequality", hypotheses=[sp.Ne(l, 0)],
        statement=sp.And(_eq(f * tau - g * tau * h / l, q * tau),
                         sp.Equivalent(q * tau < 0, q < 0), evaluate=False),
        note="f~ - g~ h/l = (f - g h/l) tau < 0 <-> f - g h/l < 0 (tau > 0)"))
    # eq:DSM_transfer_function_scaled_subs: s = s~/tau, f = f~/tau, g = g~/tau, h = -1, l = 1
    scaled_cubic = -st ** 3 + (ft - 2) * st ** 2 + (2 * ft - 1) * st + ft + gt
    scaled = -K * tau * (ft + gt - st) / (st * scaled_cubic)
    subs_hyps = [_eq(s, st / tau), _eq(f, ft / tau), _eq(g, gt / tau), _eq(h, -1), _eq(l, 1)]
    items.append(CoqItem(
        id="eq:DSM_transfer_function_scaled_subs", statement=_eq(G_sigma, scaled), kind="identity",
        hypotheses=subs_hyps + [sp.Ne(st, 0), sp.Ne(scaled_cubic, 0)],
        note="G_D,sigma in the scaled variables with h = -1, l = 1"))
    # eq:DSM_SOL_transfer_function_lim: the value at g~ = -f~
    quad = st ** 2 + (2 - ft) * st - 2 * ft + 1
    lim = -K * tau / (st * quad)
    items.append(CoqItem(
        id="eq:DSM_SOL_transfer_function_lim", statement=_eq(scaled, lim), kind="identity",
        hypotheses=[_eq(gt, -ft), sp.Ne(st, 0), sp.Ne(quad, 0)],
        note="the limit g~ -> -f~ of eq:DSM_transfer_function_scaled_subs (value at g~ = -f~)"))
    # eq:DSM_SOL_transfer_function_x: G_D,x scaled, h = -1, l = 1, at g~ = -f~
    lim_x = K * tau * (ft - st) / (st ** 2 * quad)
    items.append(CoqItem(
        id="eq:DSM_SOL_transfer_function_x", statement=_eq(G_x, lim_x), kind="identity",
        hypotheses=subs_hyps + [_eq(gt, -ft), sp.Ne(st, 0), sp.Ne(quad, 0)],
        note="G_D,x in the scaled variables with h = -1, l = 1, at g~ = -f~"))
    # Re and Im of the limit transfer function at s~ = i w~ (the displays in the proof of Thm 1)
    den_ri = (wt ** 2 + 2 * ft - 1) ** 2 + (2 * wt - ft * wt) ** 2
    X = K * tau * (2 - ft) / den_ri
    Y = -K * tau * (wt ** 2 + 2 * ft - 1) / (wt * den_ri)
    pair = _re_im_statement(X, Y, -K * tau, st * quad, st, wt)
    items.append(CoqItem(
        id="thm1:imag-limit", kind="identity", hypotheses=[ft < 0], statement=pair,
        note="Im of eq:DSM_SOL_transfer_function_lim at s~ = i w~ as displayed; checked with its"
             " partner: X + iY = G(i w~), X = Re, Y = Im"))
    # eq:DSM_periodic_frequency
    freq = sp.Equivalent(_eq(Y, 0), _eq(wt, ROOT))
    freq2 = sp.Equivalent(_eq(wt ** 2 + 2 * ft - 1, 0), _eq(wt, ROOT))
    items.append(CoqItem(
        id="eq:DSM_periodic_frequency", statement=freq, kind="inequality", hypotheses=[ft < 0],
        reductions=[("clear_denominator", freq, freq2, [])],
        note="for w~ > 0: Im G(i w~) = 0 <-> w~ = sqrt(1 - 2 f~)"))
    # thm1:real-limit: the general real part (with its partner) and its value at w~_pD
    wp = sp.Symbol("omegatilde_p", positive=True)
    items.append(CoqItem(
        id="thm1:real-limit", kind="identity", hypotheses=[ft < 0, _eq(wp, ROOT)],
        statement=sp.And(pair, _eq(X.xreplace({wt: wp}), K * tau / D), evaluate=False),
        note="Re of eq:DSM_SOL_transfer_function_lim at s~ = i w~ as displayed, and its value"
             " K tau/(2 f~^2 - 5 f~ + 2) at w~_pD = sqrt(1 - 2 f~)"))
    # eq:DSM_magnitude_sigma: the positive HB solution is the printed |-4 K tau/(pi D)|
    items.append(_amplitude_item("eq:DSM_magnitude_sigma", K * tau / D, -4 * K * tau / (sp.pi * D),
                                 [ft < 0],
                                 "lim sigma_D = |-4 K tau/(pi (2 f~^2 - 5 f~ + 2))| is the positive"
                                 " solution of 1/N(sigma) = K tau/(2 f~^2 - 5 f~ + 2), f~ < 0"))
    # Theorem 1
    lhs, rhs = 4 * K * tau / (sp.pi * D), 2 * K * tau / sp.pi
    t1 = lhs < rhs
    items.append(CoqItem(
        id="thm1:inequality", statement=t1, hypotheses=[ft < 0],
        reductions=[("clear_denominator", t1, 2 < D, []),
                    ("rearrange", 2 < D, 2 * ft ** 2 - 5 * ft > 0, [])],
        note="Theorem 1: 4 K tau/(pi (2 f~^2 - 5 f~ + 2)) < 2 K tau/pi <=> 2 f~^2 - 5 f~ > 0, for f~ < 0"))
    items.append(CoqItem(
        id="thm1:quadratic", statement=2 * ft ** 2 - 5 * ft > 0, hypotheses=[ft < 0],
        note="2 f~^2 - 5 f~ > 0 for all f~ < 0"))
    # eq:magnitude_uHB: sigma_D / |Re G| = 4/pi
    re_g = K * tau / D
    uhb = _eq((4 * K * tau / (sp.pi * D)) / _abs(re_g), 4 / sp.pi)
    items.append(CoqItem(
        id="eq:magnitude_uHB", statement=uhb, kind="identity", hypotheses=[ft < 0],
        reductions=[("abs", uhb, _eq((4 * K * tau / (sp.pi * D)) / re_g, 4 / sp.pi), [re_g > 0])],
        note="u_HB = sigma_D / |Re G_D,sigma(i w_p)| = 4/pi"))
    # eq:DSM_magnitude_x: |G_D,x(i w~_pD)|^2 and the magnitude with its two forms
    n = sp.expand((K * tau * (ft - st)).subs(st, sp.I * wt))
    d = sp.expand((st ** 2 * quad).subs(st, sp.I * wt))
    Nr, Ni = n.as_real_imag()
    Dr, Di = d.as_real_imag()
    mag_form = K * tau * (1 - ft) / ((2 - ft) * half_pow(1 - 2 * ft, 3))
    items.append(CoqItem(
        id="eq:DSM_magnitude_x:modulus", kind="identity", hypotheses=[ft < 0, _eq(wt, ROOT)],
        statement=_eq((Nr ** 2 + Ni ** 2) / (Dr ** 2 + Di ** 2), mag_form ** 2),
        note="|G_D,x(i w~_pD)|^2 = (K tau (1 - f~)/((2 - f~)(1 - 2 f~)^(3/2)))^2 at w~_pD = sqrt(1 - 2 f~)"))
    E = 4 * K * tau * (ft - 1) / (sp.pi * ROOT * D)
    paper_x = _eq(_abs(E), 4 / sp.pi * mag_form)
    items.append(CoqItem(
        id="eq:DSM_magnitude_x", statement=paper_x, kind="identity", hypotheses=[ft < 0],
        reductions=[("abs", paper_x, _eq(-E, 4 / sp.pi * mag_form), [E < 0])],
        note="|4 K tau (f~ - 1)/(pi (1 - 2 f~)^(1/2) (2 f~^2 - 5 f~ + 2))|"
             " = 4 K tau (1 - f~)/(pi (1 - 2 f~)^(3/2) (2 - f~)) for f~ < 0"))
    # Theorem 2
    items.append(CoqItem(
        id="thm2:sqrt-bound", statement=ROOT > 1, hypotheses=[ft < 0],
        note="(1 - 2 f~)^(1/2) > 1 for f~ < 0"))
    items.append(CoqItem(
        id="eqn:lars_inequality", statement=D > 2 * (1 - ft), hypotheses=[ft < 0],
        note="2 f~^2 - 5 f~ + 2 > 2 (1 - f~) for f~ < 0"))
    E2 = 2 * (ft - 1) / (ROOT * D)
    t2 = _abs(E2) < 1
    step1 = -E2 < 1
    step2 = 2 * (1 - ft) < ROOT * D
    items.append(CoqItem(
        id="thm2:inequality", statement=t2, hypotheses=[ft < 0],
        reductions=[("abs", t2, step1, [E2 < 0]),
                    ("clear_denominator", step1, step2, [ROOT * D > 0])],
        facts=[ROOT > 1, D > 2 * (1 - ft)],
        note="Theorem 2: |2 (f~ - 1)/((1 - 2 f~)^(1/2) (2 f~^2 - 5 f~ + 2))| < 1 for f~ < 0,"
             " from (1 - 2 f~)^(1/2) > 1 and eqn:lars_inequality"))
    # the same chain, then squared: the fact finally checked is a polynomial inequality in f~
    step3 = 4 * (1 - ft) ** 2 < (1 - 2 * ft) * D ** 2
    items.append(CoqItem(
        id="thm2:squared", statement=t2, hypotheses=[ft < 0],
        reductions=[("abs", t2, step1, [E2 < 0]),
                    ("clear_denominator", step1, step2, [ROOT * D > 0]),
                    ("square", step2, step3, [sp.LessThan(0, 2 - 2 * ft), sp.LessThan(0, ROOT * D)])],
        note="Theorem 2 reduced to the polynomial fact 4 (1 - f~)^2 < (1 - 2 f~)(2 f~^2 - 5 f~ + 2)^2"
             " for f~ < 0 (tight as f~ -> 0-): Rabs of a negative quantity, clearing the positive"
             " denominator, squaring both non-negative sides"))
    xd = _abs(4 * K * tau * (ft - 1) / (sp.pi * ROOT * D)) < 2 * K * tau / sp.pi
    red = _abs(E2) < 1
    xd1 = sp.Equivalent(xd, red)
    xd2 = sp.Equivalent(-(4 * K * tau * (ft - 1) / (sp.pi * ROOT * D)) < 2 * K * tau / sp.pi, -E2 < 1)
    items.append(CoqItem(
        id="thm2:reduction", statement=xd1, hypotheses=[ft < 0],
        reductions=[("abs", xd1, xd2, [4 * K * tau * (ft - 1) / (sp.pi * ROOT * D) < 0, E2 < 0])],
        note="lim x_D < x_S, i.e. |4 K tau (f~-1)/(pi (1-2f~)^(1/2) (2f~^2-5f~+2))| < 2 K tau/pi,"
             " is equivalent to |2 (f~-1)/((1-2f~)^(1/2) (2f~^2-5f~+2))| < 1"))
    # Routh-Hurwitz conditions
    items.extend(hurwitz_items())
    return items


def hurwitz_conditions(a3, a2, a1, a0):
    """A cubic ``a3 s^3 + a2 s^2 + a1 s + a0`` with ``a3 > 0`` is Hurwitz iff these hold."""
    return sp.And(a3 > 0, a2 > 0, a1 > 0, a0 > 0, a2 * a1 > a3 * a0, evaluate=False)


def hurwitz_items():
    items = []
    # dsm:routh-hurwitz: conditions of the scaled monic cubic <-> the stable region
    qt = sp.Symbol("qtilde", real=True)
    rh = hurwitz_conditions(sp.Integer(1), 2 - ft, 1 - 2 * ft, qt - ft)
    region = sp.And(ft < sp.Rational(1, 2), ft < qt, qt < 2 * (1 - ft) ** 2, evaluate=False)
    items.append(CoqItem(
        id="dsm:routh-hurwitz", statement=sp.Equivalent(rh, region), kind="inequality",
        note="Routh-Hurwitz of s~^3 + (2 - f~) s~^2 + (1 - 2 f~) s~ + q~ - f~ (q~ = g~ h/l):"
             " Hurwitz <-> f~ < 1/2 and f~ < q~ < 2 (1 - f~)^2"))
    # Remark 2: g~ = -alpha f~, 0 < alpha < 1, h = -1, l = 1 (scaled cubic)
    cond = hurwitz_conditions(sp.Integer(1), 2 - ft, 1 - 2 * ft, -(ft + gt))
    items.append(CoqItem(
        id="remark2:hurwitz-alpha", statement=cond, kind="inequality",
        hypotheses=[ft < 0, alpha > 0, alpha < 1, _eq(gt, -alpha * ft)],
        note="Remark 2: with h = -1, l = 1 and g~ = -alpha f~ (0 < alpha < 1) the scaled"
             " characteristic polynomial s~^3 + (2 - f~) s~^2 + (1 - 2 f~) s~ - (f~ + g~) is Hurwitz"))
    # unscaled, divided by l: tau^2 s^3 + tau (2 - f tau) s^2 + (1 - 2 f tau) s + (g h/l - f);
    # q stands for g h/l (only that quotient enters the polynomial)
    q = sp.Symbol("q_ghl", real=True)
    a3, a2, a1, a0 = tau ** 2, tau * (2 - f * tau), 1 - 2 * f * tau, q - f
    cond = hurwitz_conditions(a3, a2, a1, a0)
    divided = sp.And(a3 > 0, a2 > 0, a1 > 0, a0 > 0, (2 - f * tau) * (1 - 2 * f * tau) > tau * (q - f),
                     evaluate=False)
    items.append(CoqItem(
        id="dsm:hurwitz-ghl-nonpositive", statement=cond, kind="inequality",
        hypotheses=[f < 0, f - q < 0, q <= 0],
        reductions=[("divide", cond, divided, [])],
        note="tau^2 s^3 + tau (2 - f tau) s^2 + (1 - 2 f tau) s + (q - f), q = g h/l, is Hurwitz when"
             " f < 0, f - q < 0 (eq:DSM_stability_reduced) and q <= 0: the paper's condition plus"
             " g h/l <= 0; the last condition a2 a1 > a3 a0 is divided by tau > 0 first"))
    return items


def counterexamples():
    """Claims of the paper refuted at exact values."""
    a3 = l * tau ** 2
    a2 = 2 * l * tau - f * l * tau ** 2
    a1 = l - 2 * f * l * tau
    a0 = g * h - f * l
    hurwitz = sp.And(sp.Or(sp.And(a3 > 0, a2 > 0, a1 > 0, a0 > 0, evaluate=False),
                           sp.And(a3 < 0, a2 < 0, a1 < 0, a0 < 0, evaluate=False), evaluate=False),
                     a2 * a1 > a3 * a0, evaluate=False)
    premise = sp.And(f < 0, _eq(sp.sign(h), -sp.sign(l)), f - g * h / l < 0, evaluate=False)
    return [CoqCounterexample(
        id="dsm:hurwitz-sufficient", statement=sp.Implies(premise, hurwitz, evaluate=False),
        values={tau: 1, l: 1, h: -1, f: -1, g: -100},
        note="'f < 0, sign(h) = -sign(l) and f - g h/l < 0' do not make"
             " l tau^2 s^3 + a2 s^2 + a1 s + g h - f l Hurwitz: a2 a1 = 9 < a3 a0 = 101")]


def stability_bound_counterexample():
    """Proof of Theorem 1: "Condition |g~| < |f~| must hold to satisfy the stability constraint".

    Read as a necessary condition (stability, f~ + g~ < 0 with h = -1, l = 1, implies
    |g~| < |f~|) it is false: f~ = -1, g~ = -2.  (As a sufficient condition it holds: for
    f~ < 0, |g~| < |f~| gives g~ < -f~.)"""
    stable = sp.And(ft < 0, ft + gt < 0, evaluate=False)
    return CoqCounterexample(
        id="thm1:g-bound",
        statement=sp.Implies(stable, _abs(gt) < _abs(ft), evaluate=False),
        values={ft: -1, gt: -2},
        note="'|g~| < |f~| must hold to satisfy the stability constraint', read as necessary:"
             " f~ = -1, g~ = -2 satisfies (16) (f~ + g~ < 0) with |g~| > |f~|")


def paper_items():
    """Every exported claim of Sections III-IV, then the counterexamples (one list)."""
    return smc_items() + dsm_items() + counterexamples() + [stability_bound_counterexample()]
