"""The building blocks of harmonic balance shared by every solver of :mod:`dsm_symbolic.analysis.describing`.

The sign convention, the frequency response of the loop as exact rational functions of ``w``,
its exact positive roots, high-precision evaluation, one HB solution as a dict with Loeb's
test (:func:`loeb`, :func:`_entry`), and the closed forms of super-twisting and twisting
through ``kappa/(s^r (mu s + 1)^2)``.  :mod:`.balance` (the classic kinds), :mod:`.delay` (an
input delay) and :mod:`.balance_more` (the kinds without a symbolic HB equation) build on this
module; it imports none of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp

from ...loops import symbols as S
from ...errors import ModelError

#: sign convention, printed with every analysis
CONVENTION = {
    "smc": "w' = A w + B n1(sigma), sigma = C w, with -K inside B (the partially closed "
           "loop); n1 = n/M; HB equation M G(i w) = 1/N1(a)",
    "loop": "the file gives P with the loop closed u = -n(y) (negative feedback); as "
            "w' = A w + B_eff n1(sigma) with B_eff = -B, n1 = n/M: G_eff = -P, HB equation "
            "M G_eff(i w) = 1/N1(a), i.e. P(i w) = -1/N(a)",
}
LOEB = ("Loeb: stable iff d Im G_eff(i w)/dw < 0 at the solution (d(1/N1)/da is real and positive "
        "for all three nonlinearities)")
LOEB_GENERAL = ("Loeb: H = M G_eff(i w) - 1/N1(a, w) = U + i V; stable iff U_a V_w - U_w V_a > 0 at "
                "the solution")

_W = sp.Symbol("omega", positive=True)
_DPS = 30  # decimal digits of the high-precision evaluations


def _ratfun_at_values(expr, values, where):
    v = sp.cancel(sp.together(expr.xreplace(values)))
    if v.free_symbols - {S.s}:
        missing = sorted(x.name for x in v.free_symbols - {S.s})
        raise ModelError(f"{where}: parameter without a value: {', '.join(missing)}")
    return v


def _num(e, dps=_DPS):
    """A real number from an exact expression (mpmath at ``dps`` digits, then float)."""
    return float(sp.N(e, dps))


def _exact_str(e):
    """String of an exact value if it is a closed form (no RootOf), else None."""
    if e is None or e.has(sp.CRootOf) or e.has(sp.RootOf):
        return None
    return str(e)


def _positive_real_roots(poly_expr, w=_W):
    """Exact positive real roots of a polynomial in ``w`` with rational coefficients.

    Each irreducible factor over Q is solved in radicals when it has degree <= 2 in ``w`` or
    ``w^2`` (a biquadratic), otherwise its real roots are isolated exactly (``CRootOf``).
    """
    P = sp.Poly(poly_expr, w)
    if P.is_zero:
        return []
    out = []
    _, factors = sp.factor_list(P.as_expr(), w)
    for fac, _mult in factors:
        F = sp.Poly(fac, w)
        if F.degree() < 1 or F.as_expr() == w:
            continue
        even = all(k % 2 == 0 for (k,) in F.monoms())
        if F.degree() <= 2 or (even and F.degree() <= 4):
            rs = [r for r in sp.roots(F, w) if r.is_real]
        else:
            rs = F.real_roots()
        for r in rs:
            if _num(r) > 0:
                out.append(r)
    out.sort(key=_num)
    return out


@dataclass
class _Frequency:
    re: sp.Expr      # Re G_eff(i w) (rational in w)
    im: sp.Expr      # Im G_eff(i w)
    mag2_x: sp.Expr  # |G_x,eff(i w)|^2
    mag2: sp.Expr    # |G_eff(i w)|^2


def _frequency(Geff_v, Gx_v):
    from . import derive as hb

    re, im = hb.frequency_response(Geff_v, S.s, _W)
    return _Frequency(re, im, hb.magnitude_squared(Gx_v, S.s, _W), hb.magnitude_squared(Geff_v, S.s, _W))


def _eval(expr, w0):
    """Exact value of a rational function of w at a root (radicals simplified when possible)."""
    v = expr.subs(_W, w0)
    if w0.has(sp.CRootOf):
        return v
    return sp.radsimp(sp.cancel(v)) if v.has(sp.Pow) else sp.cancel(v)


def _d_dw(expr, w=_W, reduce=True):
    """``d expr/dw``, exact.  A rational function ``p/q`` of ``w`` is differentiated as
    ``(p' q - p q')/q^2`` on its polynomials (``sp.diff`` of the quotient spends most of its
    time in assumption queries on the sum it builds); anything else (``cos``, ``sin`` of a
    delay) by ``sp.diff``.  ``reduce=False`` leaves the quotient uncancelled (to be evaluated
    at a number only)."""
    num, den = sp.fraction(expr)
    try:
        P, Q = sp.Poly(num, w), sp.Poly(den, w)
    except sp.PolynomialError:
        return sp.diff(expr, w)
    d = (P.diff(w) * Q - P * Q.diff(w)).as_expr() / (Q**2).as_expr()
    return sp.cancel(d) if reduce else d


def _mp_ratfun(expr, w=_W, reduced=False):
    """A rational function of ``w`` (coefficients exact: rationals and pi) as an mpmath function:
    numerator and denominator coefficients evaluated once, then Horner (no code generation).
    ``reduced``: ``expr`` is already a quotient of polynomials (as ``cancel`` returns it)."""
    import mpmath

    num, den = sp.fraction(expr if reduced else sp.cancel(sp.together(expr)))
    cn = [mpmath.mpf(sp.N(c, mpmath.mp.dps + 10)) for c in sp.Poly(num, w).all_coeffs()]
    cd = [mpmath.mpf(sp.N(c, mpmath.mp.dps + 10)) for c in sp.Poly(den, w).all_coeffs()]
    return lambda x: mpmath.polyval(cn, x) / mpmath.polyval(cd, x)


_A = sp.Symbol("a", positive=True)


def _in_domain(nl, e):
    """A solution's amplitude lies where the formula of ``N1`` holds (:mod:`.domain`): below
    the threshold ``N1`` is ``0`` (dead zone: no balance with a finite ``L``), the linear gain
    (saturation: a linear loop, whose balance ``M L(i w) = d`` holds for every ``a <= d`` and
    is no isolated solution) or undefined (hysteresis: no switching).  The solvers keep to
    ``a > a0`` by construction (the hysteresis solver needs ``Re L > 0``, so ``a > b``); this
    is the check, on the reported double compared by its exact binary value."""
    from ..describing.domain import oscillates

    return oscillates(nl, e["amplitude"])


def loeb(nl, L_re, L_im, a, w):
    """``U_a V_w - U_w V_a`` of ``H = L(i w) - 1/N1(a, w)`` at ``(a, w)`` (module docstring).

    ``L_re``, ``L_im``: ``Re``, ``Im`` of ``L(i w)`` as functions of the symbol ``omega``
    (rational, or with ``cos``/``sin`` for a delay); derivatives are exact, the value is
    evaluated at 30 digits.
    """
    # the formula of N1 (a solution lies where it holds: hb_solutions keeps no other)
    inv = 1 / nl.formula(_A, _W)
    sub = {_A: a, _W: w}
    # derivatives exact, then evaluated (Re and Im commute with d/da and d/dw for real a, w)
    ia, iw = (complex(sp.N(sp.diff(inv, x).subs(sub), _DPS)) for x in (_A, _W))
    Lrw = float(sp.N(_d_dw(L_re, reduce=False).subs(sub), _DPS))
    Liw = float(sp.N(_d_dw(L_im, reduce=False).subs(sub), _DPS))
    Ua, Va = -ia.real, -ia.imag
    Uw, Vw = Lrw - iw.real, Liw - iw.imag
    return float(Ua * Vw - Uw * Va)


#: digits of the root at which :func:`_entry` evaluates the rational functions of ``w``
_ENTRY_DPS = _DPS + 20


def _entry(fr, nl, M, w, a, method, extra=None):
    """One solution: numbers, exact forms (when closed), output amplitude, Loeb's test.

    The exact forms are those of ``w`` and ``a`` as solved.  The numbers (doubles) are the
    rational functions of ``w`` (``Re L``, ``d Im L/dw``, ``|G_x|^2/|G|^2``) and Loeb's
    derivatives evaluated at ``w`` and ``a`` to :data:`_ENTRY_DPS` digits (:func:`_mp_ratfun`,
    Horner on exactly computed coefficients), not simplified exactly at the root first: a root
    such as the super-twisting closed form holds radicals of Gamma values, whose exact
    ``cancel``/``radsimp`` inside a rational function costs seconds and changes no digit of a
    double (the evaluation error is below 1e-40 relative).
    """
    import mpmath

    reL, imL = M * fr.re, M * fr.im
    wn, an = _num(w), _num(a)
    with mpmath.workdps(_ENTRY_DPS):
        wm = mpmath.mpf(sp.N(w, _ENTRY_DPS))
        am = mpmath.mpf(sp.N(a, _ENTRY_DPS))
        ax = am * mpmath.sqrt(_mp_ratfun(fr.mag2_x, reduced=True)(wm) / _mp_ratfun(fr.mag2, reduced=True)(wm))
        re_g = _mp_ratfun(fr.re, reduced=True)(wm)
        dim = _mp_ratfun(_d_dw(fr.im, reduce=False), reduced=True)(wm)
        D = loeb(nl, reL, imL, sp.Float(am, _ENTRY_DPS), sp.Float(wm, _ENTRY_DPS))
    e = {"frequency": wn, "frequency_exact": _exact_str(w), "amplitude": an,
         "amplitude_exact": _exact_str(a), "amplitude_x": float(ax), "amplitude_x_exact": None,
         "re_G": float(re_g), "d_im_G_dw": float(dim),
         "loeb": D, "stable": bool(D > 0), "criterion": LOEB_GENERAL, "period": 2 * math.pi / wn,
         "method": method}
    e.update(extra or {})
    return e


def _pattern(Geff_v, r):
    """``(kappa, mu)`` if ``P = -G_eff = kappa / (s^r (mu s + 1)^2)`` with ``kappa, mu > 0``."""
    num, den = sp.fraction(sp.cancel(Geff_v))
    if num.has(S.s):
        return None
    D = sp.Poly(den, S.s)
    c = D.all_coeffs()[::-1]  # c[k]: coefficient of s^k
    if D.degree() != r + 2 or any(x != 0 for x in c[:r]):
        return None
    d0, d1, d2 = c[r], c[r + 1], c[r + 2]
    if d0 == 0:
        return None
    mu = d1 / (2 * d0)
    kappa = -num / d0
    if not (mu > 0 and kappa > 0) or sp.cancel(d2 - d0 * mu**2) != 0:
        return None
    return kappa, mu


_k1, _k2, _c1, _c2, _mu, _kap = sp.symbols("k1 k2 c1 c2 mu kappa", positive=True)


def twisting_closed_form_exprs(c1, c2, kappa, mu):
    """``(w, a)`` of :func:`twisting_closed_form` as SymPy expressions of its arguments."""
    w = (sp.sqrt(c1**2 + c2**2) - c1) / (c2 * mu)
    return w, 4 * kappa * sp.sqrt(c1**2 + c2**2) / (sp.pi * w**2 * (1 + mu**2 * w**2))


def twisting_closed_form(c1, c2, kappa, mu):
    """HB of twisting through ``P = kappa/(s^2 (mu s + 1)^2)`` in closed form.

    Derivation.  ``N1 = -1/P(i w) = w^2 (1 + i mu w)^2 / kappa
    = w^2 (1 - mu^2 w^2 + 2 i mu w)/kappa`` must equal ``4 (c1 + i c2)/(pi a)``.  Phases:
    ``c2/c1 = 2 mu w/(1 - mu^2 w^2)``, i.e. ``c2 mu^2 w^2 + 2 c1 mu w - c2 = 0``, whose positive
    root is ``w = (sqrt(c1^2 + c2^2) - c1)/(c2 mu)`` (and ``mu w < 1``).  Moduli:
    ``4 sqrt(c1^2 + c2^2)/(pi a) = w^2 (1 + mu^2 w^2)/kappa``, so
    ``a = 4 kappa sqrt(c1^2 + c2^2) / (pi w^2 (1 + mu^2 w^2))``.
    """
    w, a = twisting_closed_form_exprs(_c1, _c2, _kap, _mu)
    sub = {_c1: c1, _c2: c2, _kap: kappa, _mu: mu}
    return {"closed_form": f"P = kappa/(s^2 (mu s + 1)^2), kappa = {kappa}, mu = {mu}",
            "frequency_formula": str(w),
            "amplitude_formula": "4*kappa*sqrt(c1**2 + c2**2)/(pi*w**2*(1 + mu**2*w**2))",
            "frequency_closed_form": str(sp.radsimp(w.subs(sub))),
            "amplitude_closed_form": str(sp.nsimplify(sp.radsimp(a.subs(sub)))),
            "frequency_closed_form_value": _num(w.subs(sub)),
            "amplitude_closed_form_value": _num(a.subs(sub))}


def sta_closed_form(k1, k2, kappa, mu):
    """HB of super-twisting through ``P = kappa/(s (mu s + 1)^2)`` in closed form.

    Derivation.  With ``alpha = kappa k1 kappa(1/2)`` (:func:`.power.power_gain`) and
    ``beta = 4 kappa k2/pi``, ``kappa N1 = alpha a^{-1/2} - i beta/(a w)`` must equal
    ``-kappa/P(i w) = -i w (1 + i mu w)^2 = 2 mu w^2 - i w (1 - mu^2 w^2)``.  Imaginary parts:
    ``a = beta / (w^2 (1 - mu^2 w^2))``; real parts: ``alpha a^{-1/2} = 2 mu w^2``.  Squaring
    and inserting ``a``: ``alpha^2 (1 - mu^2 w^2) = 4 beta mu^2 w^2``, so

        w = alpha / (mu sqrt(alpha^2 + 4 beta)),    a = mu^2 (alpha^2 + 4 beta)^2 / (4 alpha^2)

    (``1 - mu^2 w^2 = 4 beta/(alpha^2 + 4 beta) > 0``: both sides positive, no spurious root).
    """
    from ..describing.power import power_gain

    al = _kap * _k1 * power_gain(sp.Rational(1, 2))
    be = 4 * _kap * _k2 / sp.pi
    w = al / (_mu * sp.sqrt(al**2 + 4 * be))
    a = _mu**2 * (al**2 + 4 * be) ** 2 / (4 * al**2)
    sub = {_k1: k1, _k2: k2, _kap: kappa, _mu: mu}
    return w.subs(sub), a.subs(sub), {
        "closed_form": f"P = kappa/(s (mu s + 1)^2), kappa = {kappa}, mu = {mu}",
        "frequency_formula": str(w), "amplitude_formula": str(a)}
