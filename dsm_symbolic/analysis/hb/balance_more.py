"""Harmonic balance for the kinds of :mod:`.piecewise_kinds` and :mod:`.hysteretic`.

The balance is ``L(i w) N1(a) = 1`` with ``L = M G_eff`` (:mod:`.balance`).  Each solution
reported is *verified*: the residual ``|L(i w) N1(a) - 1|`` at the reported ``(w, a)``,
evaluated at 30 digits with the exact describing function, is below ``1e-12``; the search may
miss a solution (it is said in each solution's ``method``) but reports none that is not one.

* Single-valued kinds (``dead_zone``, ``asymmetric_saturation``, ``static``): ``N1`` is real,
  so ``Im L(i w) = 0`` (a polynomial in ``w`` with rational coefficients: exact roots, as for
  the relay); at each root ``R = Re L``, the amplitudes solve ``N1(a) = 1/R`` on ``a > a0``.
  ``N1`` is continuous in ``a`` (the closed form of :mod:`.fourier` on each interval between
  breakpoints, continuous across them).  The dead zone's ``N1`` rises from ``0`` to ``k`` and
  the saturation's falls from ``k`` to ``0`` (each a sum of clipped ramps, whose describing
  functions are monotone), so each has at most one root, found by bisection on a bracket that
  is doubled until it holds the root; a ``static`` element's ``N1`` is not monotone in general:
  its roots are the sign changes of ``N1(a) - 1/R`` on a geometric grid of amplitudes from
  ``r_1/1000`` to ``1000 max(r)`` (``r`` the breakpoints), each refined by bisection: roots
  without a sign change between grid points (tangencies, close pairs) may be missed.
* Backlash, ``N1 = k n(b/a)`` with ``Re N1 > 0 > Im N1``: a solution needs ``Re L > 0`` and
  ``Im L > 0`` (``1/L`` in the fourth quadrant).  The phase of ``N1`` rises monotonically in
  ``a`` from ``-pi/2`` (at ``a = b/2``) to ``0`` (``a -> oo``; checked on a fine grid in the
  tests), so for each ``w`` one ``a(w)`` has ``arg N1(a) = -arg L(i w)`` (bisection); the
  frequencies are the sign changes of ``|L(i w)| |N1(a(w))| - 1`` on a logarithmic grid of
  ``w``, refined by bisection.
* Three-level relay: ``Im N1 = -4 h/(pi a^2)`` gives ``a(w)^2 = 4 h |L|^2/(pi Im L)`` (needs
  ``Im L > 0``), and the frequencies are the sign changes of ``Re N1(a(w)) - Re L/|L|^2`` on a
  logarithmic grid with ``a(w) >= delta + h``, refined by bisection.

Stability by Loeb's general test (:func:`.hbcore.loeb`).  For an element that is not odd
(an asymmetric saturation, a ``static`` element with ``f(-x) != -f(x)``) the output has a
bias ``a0(a)`` that the single-input describing function ignores; every solution says so in
its ``note`` with the bias at its amplitude.
"""

from __future__ import annotations

import mpmath
import sympy as sp

from ..describing import fourier
from .core import _DPS, _entry, _frequency, _mp_ratfun, _positive_real_roots

NEW_KINDS = ("backlash", "three_level_relay", "dead_zone", "asymmetric_saturation", "static")
_TOL = mpmath.mpf(10) ** -12
_GRID = 1200
_A = sp.Symbol("a", positive=True)


def hb_more(Geff_v, Gx_v, nl):
    """Harmonic-balance solutions (dicts as :func:`.balance.hb_solutions`) of a new kind."""
    fr = _frequency(Geff_v, Gx_v)
    with mpmath.workdps(_DPS):
        if nl.kind in ("backlash", "three_level_relay"):
            sols = _hysteretic(fr, nl)
        else:
            sols = _single_valued(fr, nl)
    sols.sort(key=lambda e: (e["frequency"], e["amplitude"]))
    return sols


# --------------------------------------------------------------------------- N1 at numbers


def _n1_function(nl, fast=False):
    """``a -> N1(a)`` (complex) from the exact formula, for ``a`` above ``a0``: mpmath at the
    working precision, or (``fast``) doubles, for the scans only."""
    mod = "math" if fast else "mpmath"
    wrap = (lambda v: complex(v)) if fast else mpmath.mpc
    cut = (lambda v: float(v)) if fast else mpmath.mpf
    if nl.kind in ("backlash", "three_level_relay"):
        f = sp.lambdify(_A, nl.formula(_A), mod)
        return lambda a: wrap(f(cut(a)))
    from ..describing.piecewise_kinds import pieces_of

    forms = fourier._forms(tuple(pieces_of(nl)))
    fs = [(None if hi is sp.oo else mpmath.mpf(sp.N(hi, _DPS + 5)), sp.lambdify(fourier.AMP, N, mod))
          for lo, hi, N, _ in forms]

    def n1(a):
        for hi, f in fs:
            if hi is None or a <= hi:
                return wrap(f(cut(a)))
        raise AssertionError(a)  # pragma: no cover - the last interval is unbounded
    return n1


def _threshold(nl):
    from ..describing.domain import threshold

    return mpmath.mpf(sp.N(threshold(nl), _DPS + 5))


def _bisect(g, lo, hi, steps=200):
    """A root of the continuous ``g`` with ``g(lo) g(hi) < 0`` (to ~``dps`` digits)."""
    glo = g(lo)
    for _ in range(steps):
        mid = (lo + hi) / 2
        gm = g(mid)
        if gm == 0:
            return mid
        if (gm > 0) == (glo > 0):
            lo, glo = mid, gm
        else:
            hi = mid
        if hi - lo <= mpmath.mpf(10) ** -(mpmath.mp.dps - 2) * abs(hi):
            break
    return (lo + hi) / 2


def _loop_response(fr, nl):
    """``w -> M G(i w)`` in mpmath at the module's precision."""
    re_f, im_f = _mp_ratfun(fr.re), _mp_ratfun(fr.im)
    Mf = mpmath.mpf(sp.N(nl.amplitude, _DPS + 5))
    return lambda w: Mf * mpmath.mpc(re_f(w), im_f(w))


def _verified(L, n1, w, a):
    return abs(L(w) * n1(a) - 1) < _TOL


# --------------------------------------------------------------------------- single-valued


def _single_valued(fr, nl):
    from ..describing.piecewise_kinds import bias, is_odd

    L = _loop_response(fr, nl)

    n1 = _n1_function(nl)
    a0 = _threshold(nl)
    odd = is_odd(nl)
    num_im = sp.fraction(sp.cancel(fr.im))[0]
    sols = []
    for r in _positive_real_roots(num_im):
        w = mpmath.mpf(sp.N(r, _DPS + 5))
        R = mpmath.re(L(w))
        if R == 0:
            continue
        target = 1 / R
        amps, how = _amplitudes(nl, n1, a0, target)
        for a in amps:
            if not _verified(L, n1, w, a):
                continue
            extra = {"method": f"Im L(i w) = 0 (exact roots); N1(a) = 1/Re L: {how}"}
            if not odd:
                extra["note"] = _bias_note(nl, bias, a)
            e = _entry(fr, nl, nl.amplitude, r, sp.Float(a, _DPS), extra["method"], extra)
            e["amplitude_exact"] = None
            sols.append(e)
    return sols


def _amplitudes(nl, n1, a0, target):
    def g(a):
        return mpmath.re(n1(a)) - target

    if nl.kind in ("dead_zone", "asymmetric_saturation"):
        k = mpmath.mpf(sp.N(nl.slope, _DPS + 5))
        how = "N1 monotone between 0 and k: at most one root, bisection"
        if not 0 < target < k:
            return [], how
        lo, hi = a0, 2 * a0
        for _ in range(400):
            if (g(hi) > 0) != (g(lo) > 0):
                return [_bisect(g, lo, hi)], how
            lo, hi = hi, 2 * hi
        return [], how  # pragma: no cover - the bracket holds the root within 2^400 a0
    radii = [mpmath.mpf(sp.N(v, _DPS + 5)) for v in fourier.thresholds(nl.pieces)] or [mpmath.mpf(1)]
    lo, hi = radii[0] / 1000, radii[-1] * 1000
    how = (f"sign changes on a geometric grid of {_GRID} amplitudes in [{mpmath.nstr(lo, 3)}, "
           f"{mpmath.nstr(hi, 3)}] (roots without a sign change between grid points may be missed)")
    grid = sorted(set([lo * (hi / lo) ** (mpmath.mpf(i) / _GRID) for i in range(_GRID + 1)] + radii))
    vals = [g(a) for a in grid]
    out = []
    for (x0, v0), (x1, v1) in zip(zip(grid, vals), zip(grid[1:], vals[1:])):
        if v0 == 0:
            out.append(x0)
        elif (v0 > 0) != (v1 > 0) and v1 != 0:
            out.append(_bisect(g, x0, x1))
    return out, how


def _bias_note(nl, bias, a):
    b = sp.N(bias(nl, sp.Rational(str(mpmath.nstr(a, 25)))), 10)
    return (f"the element is not odd: its output has the bias a0(a) = {b} at this amplitude, "
            "which the describing function ignores (a balance about a shifted centre would need "
            "the dual-input describing function)")


# --------------------------------------------------------------------------- hysteretic


def _hysteretic(fr, nl):
    L = _loop_response(fr, nl)

    a0 = _threshold(nl)
    n1, n1_fast = _n1_function(nl), _n1_function(nl, fast=True)

    def condition(n1):
        amp = _backlash_amplitude(n1, a0) if nl.kind == "backlash" else _three_level_amplitude(nl, a0)

        def g(w):
            z = L(w)
            a = amp(z)
            if a is None:
                return None
            if nl.kind == "backlash":
                return abs(z) * abs(n1(a)) - 1
            return mpmath.re(n1(a)) - mpmath.re(z) / abs(z) ** 2
        return amp, g

    lo, hi = mpmath.mpf(10) ** -4, mpmath.mpf(10) ** 4
    with mpmath.workdps(15):  # the scan in doubles; each root is then polished at 30 digits
        amp_fast, g_fast = condition(n1_fast)
        grid = [lo * (hi / lo) ** (mpmath.mpf(i) / _GRID) for i in range(_GRID + 1)]
        vals = [g_fast(w) for w in grid]
        roots = []
        for (w0, v0), (w1, v1) in zip(zip(grid, vals), zip(grid[1:], vals[1:])):
            if v0 is None or v1 is None or (v0 > 0) == (v1 > 0):
                continue
            w = _bisect(lambda x, v1=v1: _or(g_fast(x), v1), w0, w1)
            roots.append((w, amp_fast(L(w))))
    how = ("phase condition solved for a(w), then sign changes of the modulus condition on a "
           f"logarithmic grid of {_GRID} frequencies in [1e-4, 1e4] (roots without a sign change "
           "between grid points, or outside the range, may be missed)")
    sols = []
    for w, a in roots:
        if a is None:
            continue
        w, a = _polish(L, n1, mpmath.mpf(w), mpmath.mpf(a))
        if a is None or not _verified(L, n1, w, a):
            continue  # a pole of L, or the edge of the region where a(w) exists
        e = _entry(fr, nl, nl.amplitude, sp.Float(w, _DPS), sp.Float(a, _DPS), how, {"method": how})
        e["frequency_exact"] = e["amplitude_exact"] = None
        sols.append(e)
    return sols


def _polish(L, n1, w, a):
    """Newton on ``L(i w) N1(a) = 1`` (real and imaginary parts) from a double-precision root;
    the start itself if Newton fails or leaves ``w, a > 0`` (the caller verifies either)."""
    def F(w, a):
        r = L(w) * n1(a) - 1
        return [mpmath.re(r), mpmath.im(r)]
    try:
        w2, a2 = mpmath.findroot(F, (w, a))
    except (ValueError, ZeroDivisionError):
        return w, a
    return (w2, a2) if w2 > 0 and a2 > 0 and abs(w2 - w) < abs(w) * 1e-6 else (w, a)


def _or(v, default):
    # outside the region where a(w) exists the sign of the far end (the bracket stays inside)
    return default if v is None else v


def _backlash_amplitude(n1, a0):
    """``z = L(i w) -> a`` with ``arg N1(a) = -arg z`` (phase rising in ``a``), or ``None``."""
    def amp(z):
        if not (mpmath.re(z) > 0 and mpmath.im(z) > 0):
            return None
        target = -mpmath.arg(z)  # in (-pi/2, 0)

        def phase(a):
            # -pi/2 is the limit at a0 = b/2, where N1 itself tends to 0
            return -mpmath.pi / 2 if a <= a0 else mpmath.arg(n1(a))

        lo, hi = a0, 2 * a0
        while phase(hi) < target:
            lo, hi = hi, 2 * hi
            if hi > a0 * mpmath.mpf(10) ** 30:
                return None
        return _bisect(lambda a: phase(a) - target, lo, hi)
    return amp


def _three_level_amplitude(nl, a0):
    h = mpmath.mpf(sp.N(nl.hysteresis, _DPS + 5))

    def amp(z):
        if not mpmath.im(z) > 0:
            return None
        a = mpmath.sqrt(4 * h * abs(z) ** 2 / (mpmath.pi * mpmath.im(z)))
        return a if a >= a0 else None
    return amp
