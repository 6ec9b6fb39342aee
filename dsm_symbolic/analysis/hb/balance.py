"""Harmonic balance of a model file's loop for every kind of nonlinearity, with Loeb's test.

The loop is ``w' = A w + B_eff n1(sigma)`` with ``L(s) = M G_eff(s)`` (``M`` the output level,
``1`` for the second-order algorithms); ``sigma = a sin(w t)`` balances when

    L(i w) N1(a, w) = 1                                                        (HB)

(:mod:`dsm_symbolic.reading.modelfile.read` for the sign convention).  How (HB) is solved depends on ``N1``:

* ``N1`` real (relay, saturation, dead zone, power relay): ``Im L(i w) = 0``, a polynomial in
  ``w`` with rational coefficients whose positive roots are exact (radicals or isolated
  ``CRootOf``), then the amplitude from ``N1(a) = 1/L(i w)`` (closed forms but for saturation);
* relay with hysteresis: ``Im L(i w) = pi b/4``, a polynomial with coefficients in Q(pi) whose
  real roots are enclosed in arb balls (:func:`.arbroots.real_roots_poly`), then polished at
  40 digits;
* twisting, ``N1 = 4 (c1 + i c2)/(pi a)``: the phase condition ``c1 Im L + c2 Re L = 0`` has
  rational coefficients (exact roots), ``a = 4 c1 |L|^2 / (pi Re L)``;
* super-twisting, ``N1 = alpha a^{-1/2} - i beta/(a w)``: closed form through
  ``kappa/(s (mu s + 1)^2)`` (:func:`.hbcore.sta_closed_form`); otherwise ``alpha^2 w Im L |L|^2 =
  beta (Re L)^2``, a polynomial with coefficients in Q(alpha^2, beta) whose real roots are
  enclosed rigorously in arb balls (:func:`dsm_symbolic.decision.exact.arbroots.real_roots`);
* an input delay multiplies ``L`` by ``e^{-i w theta}`` (:mod:`.delay`).

Loeb's criterion for ``N1(a, w)`` (Gelb and Vander Velde, *Multiple-input describing
functions*, 1968, Ch. 2): with ``H(a, w) = L(i w) - 1/N1(a, w) = U + i V`` the balance is
stable iff ``U_a V_w - U_w V_a > 0`` at the solution.  For the ideal relay (``1/N1 = pi a/4``)
this is ``d Im L/dw < 0``, the classical test.
"""

from __future__ import annotations

import math

import sympy as sp

from ...errors import ModelError
from .core import (LOEB, _DPS, _W, _d_dw, _entry, _eval, _exact_str, _frequency, _in_domain, _mp_ratfun,
                   _num, _pattern, _positive_real_roots, sta_closed_form, twisting_closed_form)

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
    fr = _frequency(Geff_v, Gx_v)
    dim = _d_dw(fr.im)
    if nl.kind in ("relay", "saturation"):
        return _hb_relay_saturation(fr, dim, nl)
    return _hb_hysteresis(fr, dim, nl)


def _hb_relay_saturation(fr, dim, nl):
    """The relay's and the saturation's solutions (``N1`` real): ``Im G_eff(i w) = 0``."""
    M = nl.amplitude
    sols = []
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
            a, ax = _saturation_amplitudes(fr, r, reG, m2x, M, d)
            entry.update(amplitude=float(a), amplitude_exact=None, amplitude_x=float(ax),
                         amplitude_x_exact=None)
        entry["period"] = 2 * math.pi / entry["frequency"]
        sols.append(entry)
    return sols


def _saturation_amplitudes(fr, r, reG, m2x, M, d):
    """The root ``a > d`` of ``N1(a) = 1/(M Re G_eff)`` at the frequency ``r`` and the output
    amplitude, at ``_DPS`` digits."""
    import mpmath

    with mpmath.workdps(_DPS):
        target = 1 / (mpmath.mpf(_num(M * reG, _DPS + 5)))
        dd = mpmath.mpf(sp.N(d, _DPS + 5))

        def N1(a):
            q = dd / a
            return (2 / (mpmath.pi * dd)) * (mpmath.asin(q) + q * mpmath.sqrt(1 - q * q))

        hi = max(dd * (1 + mpmath.mpf(10) ** -20), 4 * mpmath.mpf(_num(M * reG, _DPS + 5)) / mpmath.pi)
        a = mpmath.findroot(lambda a: N1(a) - target, (dd, hi), solver="anderson")
        ax = a * mpmath.sqrt(mpmath.mpf(_num(m2x, _DPS + 5)) / mpmath.mpf(_num(_eval(fr.mag2, r), _DPS + 5)))
    return a, ax


def _hb_hysteresis(fr, dim, nl):
    """The relay with hysteresis' solutions: ``Im G_eff(i w) = pi b/(4 M)``."""
    import mpmath

    M = nl.amplitude
    sols = []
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

    from ...decision.exact.arbroots import PREC, arb_q, real_roots_poly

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


def _hb_real(Geff_v, Gx_v, nl):
    """Dead-zone relay and power relay: ``Im L(i w) = 0``, amplitude in closed form.

    Dead zone: ``N1(a) = 4/(pi a) sqrt(1 - delta^2/a^2) = 1/R`` (``R = Re L > 0``); with
    ``c = (4 R/pi)^2``, ``u = 1/a^2``: ``delta^2 c u^2 - c u + 1 = 0``, so
    ``u = (1 +- sqrt(1 - 4 delta^2/c)) / (2 delta^2)``: two amplitudes when ``4R/pi > 2 delta``
    (the larger one is the stable one where ``d Im L/dw < 0``), none below.
    Power relay: ``kappa a^(rho-1) = 1/R`` gives ``a = (kappa R)^(1/(1-rho))``.  The frequency
    equation and the power relay's amplitude are those of :mod:`.hbforms`.
    """
    from . import forms as hbforms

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
    from . import forms as hbforms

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


def _hb_super_twisting(Geff_v, Gx_v, nl, closed_form=True):
    """Super-twisting: ``1/L(i w) = N1 = alpha a^{-1/2} - i beta/(a w)``.

    With ``L = X + i Y`` and ``m = |L|^2``: ``alpha a^{-1/2} = X/m`` (``X > 0``) and
    ``beta/(a w) = Y/m`` (``Y > 0``), so ``a = beta m/(w Y)`` and ``alpha^2 w Y m = beta X^2``.
    Closed form through ``kappa/(s (mu s + 1)^2)`` (:func:`.hbcore.sta_closed_form`); otherwise the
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

    from ...decision.exact.arbroots import PREC, arb_q, real_roots_poly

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
