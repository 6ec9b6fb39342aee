"""Rigorous real-root enclosures in ball arithmetic (python-flint's arb/acb).

Two tools for harmonic-balance equations whose coefficients are transcendental (Gamma values,
``pi``) or that are transcendental themselves (an input delay):

* :func:`real_roots_poly`: every real root of a polynomial with arb coefficients.  acb's root
  finder returns one isolating ball per root (it raises if it cannot isolate them); a ball whose
  imaginary part excludes 0 holds a non-real root; for a ball whose imaginary part contains 0,
  its real segment ``[m - r, m + r]`` lies inside the ball, so a certified sign change of the
  (real) polynomial at the two ends proves the ball's only root real and in that segment.  A
  ball that is neither is an error, never a guess.
* :func:`real_roots_function`: every root of a real function on ``[lo, hi]`` from interval
  evaluations of ``f`` and ``f'``: a subinterval where ``f``'s enclosure excludes 0 has no
  root; one where ``f'``'s excludes 0 and ``f`` changes sign (certified) at the ends has
  exactly one; otherwise it is bisected (up to a depth, then an error).
"""

from __future__ import annotations

import flint

from ...errors import NumericError

PREC = 256  # bits


def arb_q(q):
    """An exact rational (SymPy or Fraction) as an arb."""
    from fractions import Fraction

    f = Fraction(int(q.p), int(q.q)) if hasattr(q, "p") else Fraction(q)
    return flint.arb(flint.fmpq(f.numerator, f.denominator))


def _certain_sign(x):
    if x > 0:
        return 1
    if x < 0:
        return -1
    return 0


def real_roots_poly(coeffs, what="polynomial"):
    """Enclosures ``[(lo, hi)]`` (arb endpoints) of the real roots of ``sum coeffs[k] x^k``.

    ``coeffs``: arb coefficients, lowest degree first; the leading one must exclude 0.
    """
    old = flint.ctx.prec
    flint.ctx.prec = PREC
    try:
        while coeffs and coeffs[-1] == 0:
            coeffs = coeffs[:-1]
        if len(coeffs) < 2:
            return []
        if 0 in coeffs[-1]:
            raise NumericError(f"{what}: the leading coefficient {coeffs[-1]} may vanish")
        p = flint.arb_poly(coeffs)
        try:
            balls = flint.acb_poly(coeffs).roots()
        except (ValueError, ArithmeticError) as exc:
            raise NumericError(f"{what}: roots not isolated ({exc})") from None
        out = []
        for r in balls:
            if 0 not in r.imag:
                continue
            m, rad = r.real.mid(), r.real.rad()
            lo, hi = m - rad, m + rad
            s_lo, s_hi = _certain_sign(p(lo)), _certain_sign(p(hi))
            if s_lo * s_hi != -1:
                raise NumericError(f"{what}: cannot decide whether the root near {m.str(10)} is real")
            out.append(_narrow(p, lo, hi, s_lo, 1e-30))
        out.sort(key=lambda iv: float(iv[0].mid()))
        return out
    finally:
        flint.ctx.prec = old


def real_roots_function(f, df, lo, hi, what="equation", max_depth=60, tol=1e-25, geometric=False):
    """Enclosures ``[(lo, hi)]`` of every root of ``f`` on ``[lo, hi]`` (module docstring).

    ``f``, ``df``: arb-ball functions (an arb interval in, an enclosure of the image out).
    Each returned bracket has a certified sign change and a derivative excluding 0, so it holds
    exactly one (simple) root; it is narrowed by bisection to a relative width ``tol``.
    ``geometric`` (``0 < lo``): a piece ``[a, b]`` with ``b > 4 a`` is split at ``sqrt(a b)``
    rather than at its midpoint, so that a range of many decades is halved in ``log`` first.
    """
    old = flint.ctx.prec
    flint.ctx.prec = PREC
    try:
        out = []
        stack = [(flint.arb(lo), flint.arb(hi), 0)]
        while stack:
            a, b, depth = stack.pop()
            iv = _hull(a, b)
            if 0 not in f(iv):
                continue
            fa, fb = _certain_sign(f(a)), _certain_sign(f(b))
            if 0 not in df(iv) and fa * fb == -1:
                out.append(_narrow(f, a, b, fa, tol))
                continue
            if depth >= max_depth:
                raise NumericError(f"{what}: cannot isolate the roots near {float(a.mid()):.6g} "
                                   "(double root or tangency?)")
            m = (a * b).sqrt() if geometric and b > 4 * a else (a + b) / 2
            m = flint.arb(m.mid())  # an exact point strictly inside (a, b)
            stack.append((m, b, depth + 1))
            stack.append((a, m, depth + 1))
        out.sort(key=lambda iv: float(iv[0].mid()))
        return out
    finally:
        flint.ctx.prec = old


def _hull(a, b):
    """A ball containing ``[a, b]`` (``a <= b``, both arb): midpoint and radius rounded
    outwards (the radius is an upper bound of half the width plus the endpoints' own radii)."""
    m = ((a + b) / 2).mid()
    r = max(abs(float((b - m).mid())), abs(float((m - a).mid()))) * (1 + 1e-12) \
        + float(a.rad()) + float(b.rad()) + 1e-300
    iv = flint.arb(m, r)
    if not (a in iv and b in iv):
        raise NumericError("interval hull failed")
    return iv


def _narrow(f, a, b, fa, tol):
    for _ in range(200):
        if (b - a) < tol * abs(b):
            break
        m = (a + b) / 2
        fm = _certain_sign(f(m))
        if fm == 0:
            break
        if fm == fa:
            a = m
        else:
            b = m
    return a, b
