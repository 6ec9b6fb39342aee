"""Harmonic balance with an input delay ``e^{-theta s}``: a transcendental equation, roots enclosed.

With the delay the loop's frequency response is ``L(i w) = M G_eff(i w) e^{-i w theta}`` and
(HB) ``L(i w) N1(a) = 1`` for the kinds whose ``N1`` depends on ``a`` only:

* ``N1`` real (relay, saturation, dead zone, power relay): ``Im L(i w) = 0`` with
  ``Re L > 0``, then the amplitude as without delay (:mod:`.balance`);
* relay with hysteresis, ``1/N1 = (pi/4)(sqrt(a^2 - b^2) + i b)``: ``Im L(i w) = pi b/4`` and
  ``a = sqrt((4 Re L/pi)^2 + b^2)``.

The equation as an entire function.  With ``G_eff = N/D`` (cancelled) write
``N(i w) conj(D(i w)) = R(w) + i I(w)`` and ``|D(i w)|^2 = Q(w)`` (polynomials with rational
coefficients).  Then ``L = M (R + i I)(cos w theta - i sin w theta)/Q``, so

    Re L = M (R cos + I sin)/Q,     Im L = M (I cos - R sin)/Q,

and off the imaginary-axis poles (``Q > 0``) ``Im L = c`` iff

    F(w) := M (I cos w theta - R sin w theta) - c Q = 0.                               (F)

``F`` vanishes wherever ``N(i w) conj D(i w) = 0`` (``G = 0`` or a pole on the axis, never a
balance): the exact common factor ``g = gcd(R, I)`` (with ``Q`` too when ``c != 0``) is divided
out, ``F^ = F/g`` (still entire).  Its zero at ``w = 0`` has an exact multiplicity ``m``: the
Taylor coefficients ``a_k`` of ``F^`` are rationals plus rationals times ``pi`` (``cos``,
``sin`` of ``w theta`` with ``theta`` rational), computed exactly; ``m`` is the first ``k`` with
``a_k != 0``.  The search runs on ``h(w) = F^(w)/w^m``:

* ``(0, eps]`` holds no root: by Cauchy's estimate on the circle ``|z| = r``,
  ``|a_k| <= B(r)/r^k`` with ``B(r) = M (sum |I^_j| r^j + sum |R^_j| r^j) cosh(theta r) +
  |c| sum |Q^_j| r^j`` (``|cos z|, |sin z| <= cosh |z|``), so for ``0 < w <= eps = t r``

      |h(w) - a_m| <= sum_{k>m} |a_k| w^{k-m} <= (B(r)/r^m) t/(1 - t) < |a_m|

  once ``t/(1 - t) < |a_m| r^m/B(r)`` (checked in ball arithmetic; several ``r`` are tried and
  the largest ``eps`` kept; reported as ``root_free_below``).  So the search reaches down to ``w theta`` as small as the loop
  needs (no fixed lower bound such as ``w theta >= 10^-3``: the slow balance of a loop with a
  small delay sits at ``w theta`` of the order of ``theta`` times the delay-free crossing);
* ``[eps, w_hi]``: interval bisection (:func:`.arbroots.real_roots_function`, split
  geometrically, so that twenty decades cost no more than a few dozen levels): a piece whose
  enclosure of ``h`` excludes 0 has no root; one where ``h'`` excludes 0 and ``h`` changes sign
  (certified) has exactly one.

The search bound is ``w_hi = 4 pi/theta + 2 rho`` with ``rho`` the largest modulus of a pole or
zero of ``G_eff``: past the plant's corner frequencies every turn of ``e^{-i w theta}`` adds a
pair of roots of (F), one of them with ``Re L > 0``; the bound takes the first two turns (the
fast branches nearest the slow ones).  Beyond it lie infinitely many more; ``searched`` reports
``(0, w_hi]`` with every solution.

Stability.  Loeb's test (:func:`.hbcore.loeb`) is not a criterion here: on the fast branches
of a delayed relay loop it says stable where the exact orbit is unstable (the relay with delay
on ``K e^{-theta s}/(T s + 1)``: every branch has ``d arg L/dw < 0``, only the slowest orbit is
stable).  Each solution carries ``stable = None`` with that reason; ``dsm analyze`` decides the
ideal relay's branches by the Poincare multipliers of the exact orbits
(:mod:`dsm_symbolic.analysis.orbits.delay_orbit`) and says so in ``criterion``.  ``loeb`` keeps Loeb's
number for reference.
"""

from __future__ import annotations

import math

import flint
import sympy as sp

from ...errors import ModelError, NumericError
from ...decision.exact.arbroots import PREC, arb_q, real_roots_function
from .core import _DPS, _W, _frequency, _num, loeb

#: the stability label of a harmonic-balance solution with a delay before an orbit decides it
DELAY_UNDECIDED = ("undecided: with an input delay Loeb's test is not a criterion (it calls the "
                   "fast branches stable, their exact orbits are unstable); the ideal relay's "
                   "exact orbits decide by their Poincare multipliers")


def _split_iw(coeffs):
    """``p(i w) = re(w) + i im(w)`` for ``p`` with ascending rational coefficients."""
    re = sp.Poly(sum((c * (1, 0, -1, 0)[k % 4]) * _W**k for k, c in enumerate(coeffs)), _W)
    im = sp.Poly(sum((c * (0, 1, 0, -1)[k % 4]) * _W**k for k, c in enumerate(coeffs)), _W)
    return re, im


def delay_equation(Geff_v, M, c_over_pi):
    """``(Ip, Rp, Qp)``: the polynomials of ``F^ = M (Ip cos - Rp sin) - c Qp`` with
    ``c = c_over_pi pi`` (module docstring, (F) divided by the common factor)."""
    from ...loops import symbols as S

    num, den = sp.fraction(sp.cancel(Geff_v))
    Nr, Ni = _split_iw(sp.Poly(num, S.s).all_coeffs()[::-1])
    Dr, Di = _split_iw(sp.Poly(den, S.s).all_coeffs()[::-1])
    R, I = Nr * Dr + Ni * Di, Ni * Dr - Nr * Di
    Q = Dr * Dr + Di * Di
    g = sp.gcd(R, I)
    if c_over_pi == 0:  # Q does not enter F
        return sp.quo(I, g), sp.quo(R, g), sp.Poly(0, _W)
    g = sp.gcd(g, Q)
    return sp.quo(I, g), sp.quo(R, g), sp.quo(Q, g)


def _taylor(Ip, Rp, Qp, M, theta, c_over_pi, k):
    """``(A_k, B_k)``, rationals, with the ``k``-th Taylor coefficient of ``F^`` at 0 equal to
    ``A_k + B_k pi``: ``cos(w theta) = sum (-1)^i (theta w)^{2i}/(2i)!``, ``sin`` likewise."""
    def co(p, j):
        return p.coeff_monomial(_W**j) if 0 <= j <= p.degree() else 0

    def cos_k(i):
        return 0 if i % 2 else (-1) ** (i // 2) * theta**i / sp.factorial(i)

    def sin_k(i):
        return 0 if i % 2 == 0 else (-1) ** (i // 2) * theta**i / sp.factorial(i)

    A = M * sum(co(Ip, j) * cos_k(k - j) - co(Rp, j) * sin_k(k - j) for j in range(k + 1))
    return sp.Rational(A), sp.Rational(-c_over_pi * co(Qp, k))


def _arb_coeffs(p):
    return [arb_q(sp.Rational(c)) for c in p.all_coeffs()[::-1]]


def _origin(Ip, Rp, Qp, M, theta, c_over_pi):
    """``(m, eps)``: the multiplicity of the zero of ``F^`` at 0 and an ``eps > 0`` (exact
    rational) with no root of ``F^`` on ``(0, eps]`` (module docstring, Cauchy's estimate)."""
    top = max(Ip.degree(), Rp.degree(), Qp.degree()) + 64
    for m in range(top):
        A, Bp = _taylor(Ip, Rp, Qp, M, theta, c_over_pi, m)
        if A != 0 or Bp != 0:
            break
    else:
        raise NumericError(f"delay HB equation: no nonzero Taylor coefficient at w = 0 up to order {top}")
    pi = flint.arb.pi()
    am = abs(arb_q(A) + arb_q(Bp) * pi)
    th, Ma, c = arb_q(theta), abs(arb_q(M)), abs(arb_q(c_over_pi) * pi)
    absc = [[abs(x) for x in _arb_coeffs(p)] for p in (Ip, Rp, Qp)]
    best = None
    for e in range(-80, 81, 4):
        r = flint.arb(2) ** e / th
        pw = lambda cs: sum((cj * r**j for j, cj in enumerate(cs)), flint.arb(0))  # noqa: E731
        B = Ma * (pw(absc[0]) + pw(absc[1])) * (th * r).cosh() + c * pw(absc[2])
        q = am * r**m / B
        t = min(flint.arb(1) / 2, q / 4)
        eps = sp.Rational(str(float((t * r).lower()) * (1 - 1e-6)))
        if not eps > 0:
            continue
        tt = arb_q(eps) / r
        if tt / (1 - tt) < q and (best is None or eps > best):  # certified in balls
            best = eps
    if best is None:
        raise NumericError("delay HB equation: cannot certify a root-free neighbourhood of w = 0")
    return m, best


def _search_bound(Geff_v, theta):
    """``w_hi = 4 pi/theta + 2 rho`` (module docstring), as an exact rational above it."""
    import numpy as np

    from ...loops import symbols as S

    num, den = sp.fraction(sp.cancel(Geff_v))
    rho = 0.0
    for p in (num, den):
        cs = [float(c) for c in sp.Poly(p, S.s).all_coeffs()]
        if len(cs) > 1:
            rho = max(rho, float(np.max(np.abs(np.roots(cs)))))
    return sp.Rational(str(float(4 * math.pi / float(theta) + 2 * rho))) * sp.Rational(1000001, 1000000)


def delay_roots(Geff_v, M, theta, c_over_pi=0):
    """Enclosures ``[(lo, hi)]`` (arb) of every root of ``Im L(i w) = c`` on ``(0, w_hi]``, the
    searched range ``(0, w_hi]`` and ``eps``: ``(0, eps]`` is root-free by Cauchy's estimate,
    ``[eps, w_hi]`` is bisected (module docstring)."""
    Ip, Rp, Qp = delay_equation(Geff_v, M, c_over_pi)
    theta, M = sp.Rational(theta), sp.Rational(M)
    old = flint.ctx.prec
    flint.ctx.prec = PREC
    try:
        m, eps = _origin(Ip, Rp, Qp, M, theta, c_over_pi)
        w_hi = _search_bound(Geff_v, theta)
        I0, R0, Q0 = (_arb_coeffs(p) for p in (Ip, Rp, Qp))
        I1, R1, Q1 = (_arb_coeffs(p.diff(_W)) for p in (Ip, Rp, Qp))
        th, Ma = arb_q(theta), arb_q(M)
        c = arb_q(c_over_pi) * flint.arb.pi()

        def ev(cs, w):
            acc = flint.arb(0)
            for x in reversed(cs):
                acc = acc * w + x
            return acc

        def F(w):
            cs, sn = (w * th).cos(), (w * th).sin()
            return Ma * (ev(I0, w) * cs - ev(R0, w) * sn) - c * ev(Q0, w), cs, sn

        def h(w):
            return F(w)[0] / w**m

        def dh(w):
            f, cs, sn = F(w)
            df = Ma * ((ev(I1, w) - th * ev(R0, w)) * cs - (ev(R1, w) + th * ev(I0, w)) * sn) - c * ev(Q1, w)
            return df / w**m - m * f / w ** (m + 1)

        brackets = real_roots_function(h, dh, arb_q(eps), arb_q(w_hi), what="delay HB equation",
                                       max_depth=160, geometric=True)
    finally:
        flint.ctx.prec = old
    return brackets, (0.0, float(w_hi)), float(eps)


def _outward(lo, hi):
    """20-digit strings of ``[lo, hi]`` (``0 < lo``), widened by ``10^-19`` relative first, so
    that rounding to 20 digits (at most ``5 10^-20`` relative) keeps the enclosure."""
    with flint.ctx.workprec(PREC):
        f = flint.arb(1) / 10**19
        return [(lo.lower() * (1 - f)).mid().str(20, radius=False),
                (hi.upper() * (1 + f)).mid().str(20, radius=False)]


def hb_delay_solutions(Geff_v, Gx_v, nl, delay):
    """Harmonic-balance solutions with the input delay ``theta = delay`` (module docstring)."""
    from ..describing.power import power_gain

    if nl.kind not in ("relay", "relay_hysteresis", "dead_zone_relay", "saturation", "power_relay"):
        raise ModelError(f"loop.delay: no harmonic balance with a delay for kind {nl.kind}")
    if not sp.Rational(delay) > 0:
        raise ModelError(f"loop.delay: delay={delay} must be positive")
    M = nl.amplitude
    c_over_pi = sp.Rational(nl.hysteresis) / 4 if nl.kind == "relay_hysteresis" else sp.Integer(0)
    brackets, searched, eps = delay_roots(Geff_v, M, delay, c_over_pi)
    fr = _frequency(Geff_v, Gx_v)
    cos, sin = sp.cos(_W * delay), sp.sin(_W * delay)
    L_re = M * (fr.re * cos + fr.im * sin)
    L_im = M * (fr.im * cos - fr.re * sin)
    sols = []
    for branch, (lo, hi) in enumerate(brackets):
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
                         "frequency_enclosure": _outward(lo, hi),
                         "amplitude": _num(av), "amplitude_exact": None,
                         "amplitude_x": _num(av * ratio), "amplitude_x_exact": None,
                         "re_G": _num(R / M), "d_im_G_dw": _num(sp.diff(L_im / M, _W).subs(_W, wv)),
                         "loeb": D, "stable": None, "criterion": DELAY_UNDECIDED,
                         "delay_turns": wn * float(delay) / (2 * math.pi),
                         "period": 2 * math.pi / wn, "searched": list(searched),
                         "root_free_below": eps,
                         "method": "Im(M G_eff(i w) e^{-i w theta}) = c as an entire function: "
                                   "zero at w = 0 bounded away by Cauchy's estimate, roots "
                                   "enclosed by ball arithmetic (sign change, derivative "
                                   "excludes 0)"})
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
