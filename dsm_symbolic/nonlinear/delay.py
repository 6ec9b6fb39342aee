"""Harmonic balance with an input delay ``e^{-theta s}``: a transcendental equation, roots enclosed.

With the delay the loop's frequency response is ``L(i w) = M G_eff(i w) e^{-i w theta}`` and
(HB) ``L(i w) N1(a) = 1`` for the kinds whose ``N1`` depends on ``a`` only:

* ``N1`` real (relay, saturation, dead zone, power relay): ``Im L(i w) = 0`` with
  ``Re L > 0``, then the amplitude as without delay (:mod:`.balance`);
* relay with hysteresis, ``1/N1 = (pi/4)(sqrt(a^2 - b^2) + i b)``: ``Im L(i w) = pi b/4`` and
  ``a = sqrt((4 Re L/pi)^2 + b^2)``.

``Im L(i w) - c`` is not a polynomial: it has infinitely many roots (one per turn of the
delay's phase).  Its roots on ``[w_lo, w_hi] = [10^-3/theta, 4 pi/theta]`` (the first two
turns of ``w theta``) are enclosed rigorously by ball arithmetic
(:func:`.arbroots.real_roots_function`: interval evaluations of the function and of its
derivative ``Im (M (i G'(i w) - i theta G(i w)) e^{-i w theta})``); the searched range is
reported with every result.
"""

from __future__ import annotations

import math

import flint
import sympy as sp

from .. import symbols as S
from ..errors import ModelError
from .arbroots import PREC, arb_q, real_roots_function
from .balance import _DPS, _W, LOEB_GENERAL, _frequency, _num, loeb


def _acb_poly(expr):
    """Coefficients of a polynomial in ``s`` (exact rationals) as acb, lowest degree first."""
    return [flint.acb(arb_q(sp.Rational(c))) for c in sp.Poly(expr, S.s).all_coeffs()[::-1]]


def _horner(coeffs, z):
    acc = flint.acb(0)
    for c in reversed(coeffs):
        acc = acc * z + c
    return acc


def hb_delay_solutions(Geff_v, Gx_v, nl, delay):
    """Harmonic-balance solutions with the input delay ``theta = delay`` (module docstring)."""
    from .power import power_gain

    if nl.kind not in ("relay", "relay_hysteresis", "dead_zone_relay", "saturation", "power_relay"):
        raise ModelError(f"loop.delay: no harmonic balance with a delay for kind {nl.kind}")
    M = nl.amplitude
    num, den = sp.fraction(sp.cancel(Geff_v))
    dnum = sp.diff(num, S.s)
    dden = sp.diff(den, S.s)
    old = flint.ctx.prec
    flint.ctx.prec = PREC
    try:
        pn, pd, pdn, pdd = (_acb_poly(e) for e in (num, den, dnum, dden))
        th = arb_q(sp.Rational(delay))
        Ma = arb_q(sp.Rational(M))
        ct = arb_q(nl.hysteresis) * flint.arb.pi() / 4 if nl.kind == "relay_hysteresis" else flint.arb(0)

        def parts(w):
            z = flint.acb(0, w)
            N, D = _horner(pn, z), _horner(pd, z)
            G = N / D
            e = (-(flint.acb(0, w * th))).exp()
            return z, N, D, G, e

        def f(w):
            _, _, _, G, e = parts(w)
            return (Ma * G * e).imag - ct

        def df(w):
            z, N, D, G, e = parts(w)
            dG = (_horner(pdn, z) * D - N * _horner(pdd, z)) / (D * D)
            return (Ma * (flint.acb(0, 1) * dG - flint.acb(0, th) * G) * e).imag

        w_lo = arb_q(sp.Rational(1, 1000) / sp.Rational(delay))
        w_hi = 4 * flint.arb.pi() / th
        brackets = real_roots_function(f, df, w_lo, w_hi, what="delay HB equation")
    finally:
        flint.ctx.prec = old
    fr = _frequency(Geff_v, Gx_v)
    cos, sin = sp.cos(_W * delay), sp.sin(_W * delay)
    L_re = M * (fr.re * cos + fr.im * sin)
    L_im = M * (fr.im * cos - fr.re * sin)
    searched = [float(w_lo.mid()), float(w_hi.mid())]
    sols = []
    for lo, hi in brackets:
        wv = sp.Float(((lo + hi) / 2).mid().str(_DPS, radius=False), _DPS)
        R = sp.N(L_re.subs(_W, wv), _DPS)
        if not R > 0:
            continue
        a = _amplitude(nl, R, power_gain)
        if a is None:
            continue
        for av in a:
            ratio = sp.sqrt(sp.N((fr.mag2_x / fr.mag2).subs(_W, wv), _DPS))
            D = loeb(nl, L_re, L_im, av, wv)
            wn = _num(wv)
            sols.append({"frequency": wn, "frequency_exact": None,
                         "frequency_enclosure": [lo.mid().str(20, radius=False),
                                                 hi.mid().str(20, radius=False)],
                         "amplitude": _num(av), "amplitude_exact": None,
                         "amplitude_x": _num(av * ratio), "amplitude_x_exact": None,
                         "re_G": _num(R / M), "d_im_G_dw": _num(sp.diff(L_im / M, _W).subs(_W, wv)),
                         "loeb": D, "stable": bool(D > 0), "criterion": LOEB_GENERAL,
                         "period": 2 * math.pi / wn, "searched": searched,
                         "method": "Im(M G_eff(i w) e^{-i w theta}) = c: roots enclosed by ball "
                                   "arithmetic (sign change, derivative excludes 0)"})
    sols.sort(key=lambda e: (e["frequency"], e["amplitude"]))
    return sols


def _amplitude(nl, R, power_gain):
    """Amplitudes ``a`` with ``N1(a) = 1/R`` (real part of the balance), as in :mod:`.balance`."""
    if nl.kind == "relay":
        return [4 * R / sp.pi]
    if nl.kind == "relay_hysteresis":
        return [sp.sqrt((4 * R / sp.pi) ** 2 + nl.hysteresis**2)]
    if nl.kind == "power_relay":
        return [(power_gain(nl.exponent) * R) ** (1 / (1 - nl.exponent))]
    if nl.kind == "dead_zone_relay":
        dz = nl.dead_zone
        disc = 1 - 4 * dz**2 / (4 * R / sp.pi) ** 2
        if not disc >= 0:
            return None
        return [1 / sp.sqrt((1 + sg * sp.sqrt(disc)) / (2 * dz**2)) for sg in (1, -1)]
    # saturation: N1(a) = (2/(pi d))(asin(d/a) + (d/a) sqrt(1 - d^2/a^2)) = 1/R, a > d, needs R > d
    import mpmath

    d = nl.limit
    if not R > d:
        return None
    with mpmath.workdps(_DPS):
        dd, Rm = mpmath.mpf(sp.N(d, _DPS)), mpmath.mpf(sp.N(R, _DPS))

        def g(a):
            q = dd / a
            return (2 / (mpmath.pi * dd)) * (mpmath.asin(q) + q * mpmath.sqrt(1 - q * q)) - 1 / Rm

        a = mpmath.findroot(g, (dd * (1 + mpmath.mpf(10) ** -20), 4 * Rm / mpmath.pi), solver="anderson")
    return [sp.Float(mpmath.nstr(a, _DPS), _DPS)]
