"""Brent's root finder, step for step as SciPy's ``scipy.optimize.brentq``, without SciPy.

Importing ``scipy.optimize`` costs more than half a second (more than importing SymPy), and the
relay orbits with hysteresis need of it only this bracketing root finder.  :func:`brentq` is
SciPy's C routine (``brentq.c``: inverse quadratic interpolation, secant steps and bisection,
the tolerance ``2 delta`` with ``delta = (xtol + rtol |x|)/2``) and its Python wrapper (the
argument checks, a NaN value is an error, no convergence is an error) in the same floating-point
operations, in the same order, so that it returns the same root to the last bit; a test compares
the two on many functions and brackets.
"""

from __future__ import annotations

import math

#: SciPy's defaults and its least relative tolerance (4 machine epsilons)
XTOL = 2e-12
RTOL_MIN = 4 * 2.220446049250313e-16
MAXITER = 100


def _value(f, x):
    v = float(f(x))
    if math.isnan(v):
        raise ValueError(f"The function value at x={x} is NaN; solver cannot continue.")
    return v


def brentq(f, a, b, xtol=XTOL, rtol=RTOL_MIN, maxiter=MAXITER):
    """A root of ``f`` in ``[a, b]`` (``f(a)``, ``f(b)`` of different signs), as
    ``scipy.optimize.brentq(f, a, b, xtol=xtol, rtol=rtol, maxiter=maxiter)`` returns it."""
    if xtol <= 0:
        raise ValueError(f"xtol too small ({xtol:g} <= 0)")
    if rtol < RTOL_MIN:
        raise ValueError(f"rtol too small ({rtol:g} < {RTOL_MIN:g})")
    xpre, xcur = float(a), float(b)
    xblk = fblk = spre = scur = 0.0
    fpre, fcur = _value(f, xpre), _value(f, xcur)
    if fpre == 0:
        return xpre
    if fcur == 0:
        return xcur
    if math.copysign(1.0, fpre) == math.copysign(1.0, fcur):
        raise ValueError("f(a) and f(b) must have different signs")
    for _ in range(maxiter):
        if fpre != 0 and fcur != 0 and math.copysign(1.0, fpre) != math.copysign(1.0, fcur):
            xblk, fblk = xpre, fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + rtol * abs(xcur)) / 2
        sbis = (xblk - xcur) / 2
        if fcur == 0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:  # interpolate
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:  # extrapolate
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2 * abs(stry) < min(abs(spre), 3 * abs(sbis) - delta):  # good short step
                spre, scur = scur, stry
            else:  # bisect
                spre = scur = sbis
        else:  # bisect
            spre = scur = sbis
        xpre, fpre = xcur, fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0 else -delta
        fcur = _value(f, xcur)
    raise RuntimeError(f"Failed to converge after {maxiter} iterations.")
