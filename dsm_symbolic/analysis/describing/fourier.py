"""Exact first harmonic and bias of a single-valued, piecewise-polynomial nonlinearity.

The element is ``f(x) = p_j(x)`` on ``lo_j < x < hi_j`` (pieces covering the real line,
breakpoints rational, each ``p_j`` a polynomial with rational coefficients).  This module gives
its describing function ``N(a) = b1/a`` and its bias ``a0`` for the input ``x = a sin(theta)``
as closed forms, one per interval of amplitudes between consecutive ``|breakpoints|``.

Derivation.  With ``x = a sin(theta)``, ``a > 0``::

    a1 = (1/pi) int_0^{2pi} f(a sin t) cos t dt = (1/(pi a)) [F(a sin t)]_0^{2pi} = 0

(``F`` an antiderivative of ``f``: a single-valued element has no phase shift), and since
``t -> pi - t`` maps ``[pi/2, 3pi/2]`` onto ``[-pi/2, pi/2]`` leaving ``sin t`` unchanged::

    b1 = (1/pi) int_0^{2pi} f(a sin t) sin t dt = (2/pi) int_{-pi/2}^{pi/2} f(a sin t) sin t dt,
    a0 = (1/(2pi)) int_0^{2pi} f(a sin t) dt    = (1/pi) int_{-pi/2}^{pi/2} f(a sin t) dt.

On ``[-pi/2, pi/2]`` the input rises monotonically, and the piece ``p_j`` acts on
``t in (asin(max(lo_j, -a)/a), asin(min(hi_j, a)/a))``.  Writing ``p_j(x) = sum_n c_n x^n``,
the integrands are ``sum_n c_n a^n sin^{n+1} t`` and ``sum_n c_n a^n sin^n t``, integrated by
the antiderivatives ``S_m(t)`` of ``sin^m t`` (SymPy's, each checked by differentiation), and
evaluated at ``t = asin(u)`` where ``sin t = u``, ``cos t = sqrt(1 - u^2)``.  For
``r_i < a <= r_{i+1}`` (``r`` the sorted distinct ``|breakpoints|`` with ``0``) the same
breakpoints lie inside ``(-a, a)``, so each interval has one closed form; the result is a
``Piecewise`` in ``a``.  Nothing here is numeric: the forms are exact.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

_T = sp.Symbol("theta", real=True)
_U = sp.Symbol("u", real=True)
_X = sp.Symbol("x", real=True)


@lru_cache(maxsize=64)
def _sin_power_antiderivative(m):
    """``S_m(u)``: an antiderivative of ``sin^m t`` at ``t = asin(u)`` (``|u| <= 1``)."""
    F = sp.integrate(sp.sin(_T) ** m, _T)
    if sp.simplify(sp.diff(F, _T) - sp.sin(_T) ** m) != 0:
        raise ValueError(f"{F} is not an antiderivative of sin^{m}")
    v = F.subs(_T, sp.asin(_U))
    return sp.expand(v)


def _at(m, u):
    """``S_m`` at ``u`` (``u = -1`` and ``1`` give ``t = -pi/2``, ``pi/2``)."""
    return _sin_power_antiderivative(m).subs(_U, u)


def _integrals(poly, lo, hi, a):
    """``(int p(a sin t) sin t dt, int p(a sin t) dt)`` over ``t in (asin(lo/a), asin(hi/a))``."""
    P = sp.Poly(poly, _X)
    s1 = s0 = sp.Integer(0)
    ul, uh = lo / a, hi / a
    for (n,), c in P.terms():
        s1 += c * a**n * (_at(n + 1, uh) - _at(n + 1, ul))
        s0 += c * a**n * (_at(n, uh) - _at(n, ul))
    return s1, s0


def _radii(pieces):
    """The sorted distinct ``|breakpoints|`` with ``0``."""
    r = {sp.Integer(0)}
    for lo, hi, _ in pieces:
        for c in (lo, hi):
            if c.is_finite:
                r.add(abs(c))
    return sorted(r)


def _coefficients_between(pieces, a, inner):
    """``(b1, a0)`` for an amplitude ``a`` whose inside breakpoints are those with
    ``|c| <= inner`` (``inner``: the radius below ``a``)."""
    b1 = a0 = sp.Integer(0)
    for lo, hi, p in pieces:
        lo_in = lo.is_finite and abs(lo) <= inner
        hi_in = hi.is_finite and abs(hi) <= inner
        lo_eff = lo if lo_in else (-a if lo < 0 or lo.is_infinite else None)
        hi_eff = hi if hi_in else (a if hi > 0 or hi.is_infinite else None)
        if lo_eff is None or hi_eff is None:
            continue  # the piece lies wholly outside [-a, a]
        s1, s0 = _integrals(p, lo_eff, hi_eff, a)
        b1 += 2 * s1 / sp.pi
        a0 += s0 / sp.pi
    return b1, a0


def _simplify(e):
    e = sp.expand(e)
    try:
        return sp.simplify(e)
    except (TypeError, ValueError):  # pragma: no cover - simplify's rare failures
        return e


@lru_cache(maxsize=128)
def _forms(pieces):
    """``[(r_i, r_{i+1}, N, a0)]`` with ``a`` the symbol :data:`AMP` (closed forms)."""
    r = _radii(pieces) + [sp.oo]
    out = []
    for i in range(len(r) - 1):
        b1, a0 = _coefficients_between(pieces, AMP, r[i])
        out.append((r[i], r[i + 1], _simplify(b1 / AMP), _simplify(a0)))
    return out


#: the amplitude symbol of the forms (positive)
AMP = sp.Symbol("a", positive=True)


def describing_function(pieces, a, above=0):
    """``N(a) = b1/a`` of the element ``pieces`` (module docstring), exact.

    Parameters
    ----------
    pieces : tuple of (lo, hi, p)
        Consecutive intervals ``(lo, hi)`` covering the real line (``-oo``/``oo`` at the ends)
        and polynomials ``p`` in :data:`dsm_symbolic.analysis.describing.fourier._X`.
    a : sympy expression
        The amplitude: a positive number (the closed form of its interval) or a symbol
        (a ``Piecewise`` over the intervals).
    above : sympy number
        For a symbolic ``a``: leave out the intervals that end at or below ``above`` (where a
        caller's domain gives ``N`` otherwise).
    """
    return _select(pieces, a, 2, above)


def bias(pieces, a):
    """``a0(a)``, the mean of ``f(a sin t)`` (zero for an odd element), exact."""
    return _select(pieces, a, 3)


def _exact(v):
    return v if isinstance(v, sp.Basic) else sp.Integer(v)


def _select(pieces, a, col, above=0):
    forms = _forms(tuple(tuple(_exact(v) for v in piece) for piece in pieces))
    a = _exact(a)
    if a.is_number:
        for lo, hi, *rest in forms:
            if a <= hi:
                return rest[col - 2].subs(AMP, a)
        raise ValueError(a)  # pragma: no cover - the last interval is unbounded
    args = []
    for lo, hi, *rest in forms:
        if hi is not sp.oo and hi <= above:
            continue
        e = rest[col - 2].subs(AMP, a)
        args.append((e, True if hi is sp.oo else sp.Le(a, hi)))
    if len(args) == 1:
        return args[0][0]
    return sp.Piecewise(*args)


def evaluate(f_pieces, x):
    """``f(x)`` at a real number (exact), the first piece containing ``x``."""
    for lo, hi, p in f_pieces:
        if lo <= x <= hi:
            return p.subs(_X, x)
    raise ValueError(x)  # pragma: no cover - the pieces cover the real line


def thresholds(pieces):
    """The finite ``|breakpoints|`` (where the closed form changes), sorted."""
    return [r for r in _radii(pieces) if r != 0]


X = _X
