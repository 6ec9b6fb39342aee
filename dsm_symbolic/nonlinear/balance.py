"""Harmonic balance of a model file's loop for every kind of nonlinearity, with Loeb's test.

The loop is ``w' = A w + B_eff n1(sigma)`` with ``L(s) = M G_eff(s)`` (``M`` the output level,
``1`` for the second-order algorithms); ``sigma = a sin(w t)`` balances when

    L(i w) N1(a, w) = 1                                                        (HB)

(:mod:`dsm_symbolic.modelfile` for the sign convention).  How (HB) is solved depends on ``N1``:

* ``N1`` real (relay, saturation, dead zone, power relay): ``Im L(i w) = 0``, a polynomial in
  ``w`` with rational coefficients whose positive roots are exact (radicals or isolated
  ``CRootOf``), then the amplitude from ``N1(a) = 1/L(i w)`` (closed forms but for saturation);
* relay with hysteresis: ``Im L(i w) = pi b/4``, a polynomial with coefficients in Q(pi) whose
  real roots are enclosed in arb balls (:func:`.arbroots.real_roots_poly`), then polished at
  40 digits;
* twisting, ``N1 = 4 (c1 + i c2)/(pi a)``: the phase condition ``c1 Im L + c2 Re L = 0`` has
  rational coefficients (exact roots), ``a = 4 c1 |L|^2 / (pi Re L)``;
* super-twisting, ``N1 = alpha a^{-1/2} - i beta/(a w)``: closed form through
  ``kappa/(s (mu s + 1)^2)`` (:func:`sta_closed_form`); otherwise ``alpha^2 w Im L |L|^2 =
  beta (Re L)^2``, a polynomial with coefficients in Q(alpha^2, beta) whose real roots are
  enclosed rigorously in arb balls (:func:`dsm_symbolic.nonlinear.arbroots.real_roots`);
* an input delay multiplies ``L`` by ``e^{-i w theta}`` (:mod:`.delay`).

Loeb's criterion for ``N1(a, w)`` (Gelb and Vander Velde, *Multiple-input describing
functions*, 1968, Ch. 2): with ``H(a, w) = L(i w) - 1/N1(a, w) = U + i V`` the balance is
stable iff ``U_a V_w - U_w V_a > 0`` at the solution.  For the ideal relay (``1/N1 = pi a/4``)
this is ``d Im L/dw < 0``, the classical test.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp

from .. import symbols as S
from ..errors import ModelError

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
    from .. import hb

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


def _hb_classic(Geff_v, Gx_v, nl):
    """Harmonic-balance solutions of ``w' = A w + B n(sigma)`` with the nonlinearity ``nl``.

    Derivation (positive convention, module docstring): ``sigma = a sin(w t)`` gives
    ``sigma = M G_eff(i w) N1(a) sigma``, so ``M G_eff(i w) = 1/N1(a)``.

    * relay, ``N1 = 4/(pi a)`` real: ``Im G_eff(i w) = 0`` and ``a = 4 M Re G_eff(i w)/pi > 0``;
    * saturation, ``N1`` real and decreasing from ``1/d`` (at ``a = d``) to ``0``: the same
      frequencies, and ``N1(a) = 1/(M Re G_eff)`` has one root ``a > d`` iff ``M Re G_eff > d``
      (bracketed by ``[d, 4 M Re G_eff/pi]`` since ``N1(a) <= 4/(pi a)``);
    * relay with hysteresis, ``1/N1(a) = (pi/4)(sqrt(a^2 - b^2) + i b)``: the imaginary part
      gives ``Im G_eff(i w) = pi b/(4 M)``, the real part ``a = sqrt((4 M Re G_eff/pi)^2 + b^2)``
      with ``Re G_eff > 0``.

    The output amplitude of ``x`` is ``a |G_x(i w)| / |G_eff(i w)|`` (the same fundamental drives
    both).  Returns a list of dicts sorted by frequency.
    """
    import mpmath

    fr = _frequency(Geff_v, Gx_v)
    M = nl.amplitude
    dim = _d_dw(fr.im)
    sols = []
    if nl.kind in ("relay", "saturation"):
        num_im = sp.fraction(sp.cancel(fr.im))[0]
        for r in _positive_real_roots(num_im):
            reG = _eval(fr.re, r)
            reG_n = _num(reG)
            d_im = _num(_eval(dim, r))
            m2x = _eval(fr.mag2_x, r)
            entry = {"frequency": _num(r), "frequency_exact": _exact_str(r),
                     "re_G": reG_n, "d_im_G_dw": d_im, "stable": bool(d_im < 0),
                     "criterion": LOEB}
            if nl.kind == "relay":
                if not reG_n > 0:
                    continue
                a = sp.radsimp(4 * M * reG / sp.pi) if not r.has(sp.CRootOf) else 4 * M * reG / sp.pi
                ax = 4 * M * sp.sqrt(m2x) / sp.pi
                entry.update(amplitude=_num(a), amplitude_exact=_exact_str(a),
                             amplitude_x=_num(ax), amplitude_x_exact=_exact_str(sp.radsimp(ax)
                                                                               if not r.has(sp.CRootOf) else ax))
            else:
                d = nl.limit
                if not _num(M * reG) > _num(d):
                    continue
                with mpmath.workdps(_DPS):
                    target = 1 / (mpmath.mpf(_num(M * reG, _DPS + 5)))
                    dd = mpmath.mpf(sp.N(d, _DPS + 5))

                    def N1(a):
                        q = dd / a
                        return (2 / (mpmath.pi * dd)) * (mpmath.asin(q) + q * mpmath.sqrt(1 - q * q))

                    hi = max(dd * (1 + mpmath.mpf(10) ** -20), 4 * mpmath.mpf(_num(M * reG, _DPS + 5)) / mpmath.pi)
                    a = mpmath.findroot(lambda a: N1(a) - target, (dd, hi), solver="anderson")
                    ax = a * mpmath.sqrt(mpmath.mpf(_num(m2x, _DPS + 5)) / mpmath.mpf(_num(_eval(fr.mag2, r), _DPS + 5)))
                entry.update(amplitude=float(a), amplitude_exact=None, amplitude_x=float(ax),
                             amplitude_x_exact=None)
            entry["period"] = 2 * math.pi / entry["frequency"]
            sols.append(entry)
        return sols
    # relay with hysteresis: Im G_eff(i w) = pi b/(4 M)
    b = nl.hysteresis
    num_im, den_im = sp.fraction(sp.cancel(fr.im))
    with mpmath.workdps(_DPS + 10):
        # num_im - (pi b/(4 M)) den_im has coefficients in Q(pi): their real roots are enclosed
        # in ball arithmetic (arbroots.real_roots_poly) after the exact common factor of
        # num_im and den_im (where Im G_eff is not defined) is divided out
        roots = _hysteresis_roots(num_im, den_im, b / (4 * M))
        im_f = _mp_ratfun(fr.im - sp.pi * b / (4 * M))
        re_f = _mp_ratfun(fr.re)
        dim_f = _mp_ratfun(dim)
        m2x_f = _mp_ratfun(fr.mag2_x)
        m2_f = _mp_ratfun(fr.mag2)
        seen = []
        for r in roots:
            if not r > 0:
                continue
            w = mpmath.findroot(im_f, r)
            if any(abs(w - v) <= mpmath.mpf(10) ** -(_DPS // 2) * w for v in seen):
                continue
            seen.append(w)
            reG = re_f(w)
            if not reG > 0:
                continue
            a = mpmath.sqrt((4 * mpmath.mpf(sp.N(M, _DPS)) * reG / mpmath.pi) ** 2
                            + mpmath.mpf(sp.N(b, _DPS)) ** 2)
            ax = a * mpmath.sqrt(m2x_f(w) / m2_f(w))
            d_im = dim_f(w)
            sols.append({"frequency": float(w), "frequency_exact": None, "re_G": float(reG),
                         "d_im_G_dw": float(d_im), "stable": bool(d_im < 0), "criterion": LOEB,
                         "amplitude": float(a), "amplitude_exact": None, "amplitude_x": float(ax),
                         "amplitude_x_exact": None, "period": float(2 * mpmath.pi / w)})
    sols.sort(key=lambda e: e["frequency"])
    return sols



def _hysteresis_roots(num_im, den_im, c):
    """Real roots (as mpmath numbers, enclosure midpoints) of ``num_im - pi c den_im``."""
    import flint
    import mpmath

    from .arbroots import PREC, arb_q, real_roots_poly

    n, d = sp.Poly(num_im, _W), sp.Poly(den_im, _W)
    g = sp.gcd(n, d)
    if g.degree() > 0:
        n, d = sp.quo(n, g), sp.quo(d, g)
    nc, dc = n.all_coeffs()[::-1], d.all_coeffs()[::-1]
    k = max(len(nc), len(dc))
    nc += [sp.Integer(0)] * (k - len(nc))
    dc += [sp.Integer(0)] * (k - len(dc))
    old = flint.ctx.prec
    flint.ctx.prec = PREC
    try:
        cp = arb_q(sp.Rational(c)) * flint.arb.pi()
        coeffs = [arb_q(sp.Rational(x)) - cp * arb_q(sp.Rational(y)) for x, y in zip(nc, dc)]
        brackets = real_roots_poly(coeffs, "hysteresis HB polynomial")
        return [mpmath.mpf(((lo + hi) / 2).mid().str(_DPS + 10, radius=False)) for lo, hi in brackets]
    finally:
        flint.ctx.prec = old


# --------------------------------------------------------------------------- every kind

_A = sp.Symbol("a", positive=True)


def hb_solutions(Geff_v, Gx_v, nl, delay=None):
    """Harmonic-balance solutions of the loop ``M G_eff`` with the nonlinearity ``nl``.

    ``Geff_v``, ``Gx_v``: ``G_eff(s)`` and the plant output's ``G_x(s)`` at the values (exact
    rational functions of ``s``); ``delay``: the input delay ``theta`` (exact) or ``None``.
    Returns a list of dicts (``frequency``, ``amplitude``, their exact forms or ``None``,
    ``amplitude_x``, ``stable`` by Loeb's test, ...) sorted by frequency.
    """
    if delay:
        from .delay import hb_delay_solutions

        sols = hb_delay_solutions(Geff_v, Gx_v, nl, delay)
    elif nl.kind in ("relay", "saturation", "relay_hysteresis"):
        sols = _hb_classic(Geff_v, Gx_v, nl)
    elif nl.kind in ("dead_zone_relay", "power_relay"):
        sols = _hb_real(Geff_v, Gx_v, nl)
    elif nl.kind == "twisting":
        sols = _hb_twisting(Geff_v, Gx_v, nl)
    elif nl.kind == "super_twisting":
        sols = _hb_super_twisting(Geff_v, Gx_v, nl)
    elif nl.kind in ("backlash", "three_level_relay", "dead_zone", "asymmetric_saturation",
                     "static"):
        from .balance_more import hb_more

        sols = hb_more(Geff_v, Gx_v, nl)
    else:
        raise ModelError(f"nonlinearity.kind={nl.kind!r}: no harmonic balance for this kind")
    return [e for e in sols if _in_domain(nl, e)]


def _in_domain(nl, e):
    """A solution's amplitude lies where the formula of ``N1`` holds (:mod:`.domain`): below
    the threshold ``N1`` is ``0`` (dead zone: no balance with a finite ``L``), the linear gain
    (saturation: a linear loop, whose balance ``M L(i w) = d`` holds for every ``a <= d`` and
    is no isolated solution) or undefined (hysteresis: no switching).  The solvers keep to
    ``a > a0`` by construction (the hysteresis solver needs ``Re L > 0``, so ``a > b``); this
    is the check, on the reported double compared by its exact binary value."""
    from .domain import oscillates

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


def _hb_real(Geff_v, Gx_v, nl):
    """Dead-zone relay and power relay: ``Im L(i w) = 0``, amplitude in closed form.

    Dead zone: ``N1(a) = 4/(pi a) sqrt(1 - delta^2/a^2) = 1/R`` (``R = Re L > 0``); with
    ``c = (4 R/pi)^2``, ``u = 1/a^2``: ``delta^2 c u^2 - c u + 1 = 0``, so
    ``u = (1 +- sqrt(1 - 4 delta^2/c)) / (2 delta^2)``: two amplitudes when ``4R/pi > 2 delta``
    (the larger one is the stable one where ``d Im L/dw < 0``), none below.
    Power relay: ``kappa a^(rho-1) = 1/R`` gives ``a = (kappa R)^(1/(1-rho))``.  The frequency
    equation and the power relay's amplitude are those of :mod:`.hbforms`.
    """
    from . import hbforms

    fr = _frequency(Geff_v, Gx_v)
    M = nl.amplitude
    sols = []
    num_im = sp.fraction(sp.cancel(hbforms.frequency_equation(nl, fr.re, fr.im, fr.mag2, _W)))[0]
    for r in _positive_real_roots(num_im):
        R = M * _eval(fr.re, r)
        if not _num(R) > 0:
            continue
        if nl.kind == "dead_zone_relay":
            dz = nl.dead_zone
            c = (4 * R / sp.pi) ** 2
            disc = 1 - 4 * dz**2 / c
            if not _num(disc) >= 0:
                continue
            for sgn in (1, -1):
                u = (1 + sgn * sp.sqrt(disc)) / (2 * dz**2)
                a = 1 / sp.sqrt(u)
                sols.append(_entry(fr, nl, M, r, a, "Im L(i w) = 0; 4/(pi a) sqrt(1 - delta^2/a^2) "
                                   "= 1/Re L (quadratic in 1/a^2)"))
                if disc == 0:
                    break
        else:
            a = hbforms.amplitude(nl, R / M, None, None, r)
            sols.append(_entry(fr, nl, M, r, a, "Im L(i w) = 0; kappa(rho) a^(rho-1) = 1/Re L"))
    sols.sort(key=lambda e: (e["frequency"], e["amplitude"]))
    return sols


def _hb_twisting(Geff_v, Gx_v, nl):
    """Twisting: ``1/L(i w) = N1 = 4 (c1 + i c2)/(pi a)``.

    With ``L = X + i Y``, ``1/L = (X - i Y)/|L|^2``: the phases agree iff ``c1 Y + c2 X = 0``
    with ``X > 0`` (a polynomial in ``w`` with rational coefficients: exact roots), and the
    moduli give ``a = 4 c1 |L|^2 / (pi X)``.  Closed form through ``kappa/(s^2 (mu s + 1)^2)``
    (:func:`twisting_closed_form`).  Phase condition and amplitude are those of :mod:`.hbforms`.
    """
    from . import hbforms

    fr = _frequency(Geff_v, Gx_v)
    c1, c2 = nl.c1, nl.c2
    cf = _pattern(Geff_v, 2)
    num = sp.fraction(sp.cancel(hbforms.frequency_equation(nl, fr.re, fr.im, fr.mag2, _W)))[0]
    sols = []
    for r in _positive_real_roots(num):
        X = _eval(fr.re, r)
        if not _num(X) > 0:
            continue
        a = hbforms.amplitude(nl, X, None, _eval(fr.mag2, r), r)
        a = sp.radsimp(a) if not r.has(sp.CRootOf) else a
        extra = {}
        if cf is not None:
            extra = twisting_closed_form(c1, c2, *cf)
        sols.append(_entry(fr, nl, 1, r, a, "phase: c1 Im L + c2 Re L = 0 (exact roots); "
                           "modulus: a = 4 c1 |L|^2/(pi Re L)", extra))
    return sols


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
    from .power import power_gain

    al = _kap * _k1 * power_gain(sp.Rational(1, 2))
    be = 4 * _kap * _k2 / sp.pi
    w = al / (_mu * sp.sqrt(al**2 + 4 * be))
    a = _mu**2 * (al**2 + 4 * be) ** 2 / (4 * al**2)
    sub = {_k1: k1, _k2: k2, _kap: kappa, _mu: mu}
    return w.subs(sub), a.subs(sub), {
        "closed_form": f"P = kappa/(s (mu s + 1)^2), kappa = {kappa}, mu = {mu}",
        "frequency_formula": str(w), "amplitude_formula": str(a)}


def _hb_super_twisting(Geff_v, Gx_v, nl, closed_form=True):
    """Super-twisting: ``1/L(i w) = N1 = alpha a^{-1/2} - i beta/(a w)``.

    With ``L = X + i Y`` and ``m = |L|^2``: ``alpha a^{-1/2} = X/m`` (``X > 0``) and
    ``beta/(a w) = Y/m`` (``Y > 0``), so ``a = beta m/(w Y)`` and ``alpha^2 w Y m = beta X^2``.
    Closed form through ``kappa/(s (mu s + 1)^2)`` (:func:`sta_closed_form`); otherwise the
    polynomial numerator of ``alpha^2 w Y m - beta X^2`` (coefficients in Q(alpha^2, beta),
    transcendental) has its real roots enclosed in arb balls (:mod:`.arbroots`).
    """
    fr = _frequency(Geff_v, Gx_v)
    k1, k2 = nl.k1, nl.k2
    cf = _pattern(Geff_v, 1) if closed_form else None
    if cf is not None:
        w, a, extra = sta_closed_form(k1, k2, *cf)
        return [_entry(fr, nl, 1, w, a, "closed form (P = kappa/(s (mu s + 1)^2))", extra)]
    import flint

    from .arbroots import PREC, arb_q, real_roots_poly

    X, Y, m = fr.re, fr.im, fr.mag2
    P1 = sp.fraction(sp.cancel(_W * Y * m))  # alpha^2 P1 - beta P2 over a common denominator
    P2 = sp.fraction(sp.cancel(X**2))
    q1 = sp.Poly(sp.expand(P1[0] * P2[1]), _W)
    q2 = sp.Poly(sp.expand(P2[0] * P1[1]), _W)
    # the common factor (exact gcd over Q) vanishes whatever alpha, beta: its roots are
    # candidates checked exactly; the cofactor alpha^2 q1/g - beta q2/g is squarefree in general
    g = sp.gcd(q1, q2)
    common = _positive_real_roots(g.as_expr()) if g.degree() > 0 else []
    p1 = sp.quo(q1, g).all_coeffs()[::-1]
    p2 = sp.quo(q2, g).all_coeffs()[::-1]
    old = flint.ctx.prec
    flint.ctx.prec = PREC
    try:
        # alpha = k1 2 Gamma(5/4)/(sqrt(pi) Gamma(7/4)), beta = 4 k2/pi, in balls
        g = 2 * (flint.arb(5) / 4).gamma() / (flint.arb.pi().sqrt() * (flint.arb(7) / 4).gamma())
        al2 = (arb_q(k1) * g) ** 2
        be = 4 * arb_q(k2) / flint.arb.pi()
        n = max(len(p1), len(p2))
        p1 += [sp.Integer(0)] * (n - len(p1))
        p2 += [sp.Integer(0)] * (n - len(p2))
        coeffs = [al2 * arb_q(sp.Rational(c1)) - be * arb_q(sp.Rational(c2)) for c1, c2 in zip(p1, p2)]
        brackets = real_roots_poly(coeffs, "super-twisting HB polynomial")
    finally:
        flint.ctx.prec = old
    sols = []
    cands = [(sp.Float(((lo + hi) / 2).mid().str(_DPS, radius=False), _DPS), (lo, hi))
             for lo, hi in brackets] + [(r, None) for r in common]
    for wv, enc in cands:
        if not wv > 0:
            continue
        Xv, Yv, mv = (sp.N(F.subs(_W, wv), _DPS) for F in (X, Y, m))
        if not (Xv > 0 and Yv > 0):
            continue
        a = sp.N(4 * k2 / sp.pi * mv / (wv * Yv), _DPS)
        e = _entry(fr, nl, 1, wv, a, "alpha^2 w Im L |L|^2 = beta (Re L)^2: real roots enclosed "
                   "in arb balls")
        e.update(amplitude_exact=None)
        if enc is not None:
            e.update(frequency_exact=None, frequency_enclosure=[
                enc[0].mid().str(20, radius=False), enc[1].mid().str(20, radius=False)])
        sols.append(e)
    sols.sort(key=lambda e: e["frequency"])
    return sols
