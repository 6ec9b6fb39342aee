"""Single-valued static elements: linear dead zone, asymmetric saturation, a user's piecewise
polynomial.  Each is a tuple of pieces ``(lo, hi, p(x))`` and its describing function is the
exact Fourier integral of :mod:`.fourier` (``N`` real: a single-valued element has no phase).

* ``dead_zone``: ``n(e) = k (e - delta)`` for ``e > delta``, ``0`` for ``|e| <= delta``,
  ``k (e + delta)`` for ``e < -delta``.  :mod:`.fourier` gives, for ``a > delta``,
  ``N(a) = k (1 - (2/pi)(asin(delta/a) + (delta/a) sqrt(1 - delta^2/a^2)))``, i.e.
  ``k (1 - N_sat(a))`` with the unit saturation's ``N_sat`` (``n = k (e - sat_delta(e))``), and
  ``N(a) = 0`` for ``a <= delta`` (the output is zero).  ``k > 0``, ``delta > 0``.
* ``asymmetric_saturation``: ``n(e) = k e`` clipped to ``[lower, upper]``, ``lower < 0 <
  upper``, ``k > 0``.  For ``a <= min(upper, -lower)/k`` the input stays in the linear zone:
  ``N = k``.  Not odd when ``lower != -upper``: the output of ``e = a sin(w t)`` has the bias
  ``a0(a) != 0`` (:func:`.fourier.bias`, reported beside ``N``).  ``N(a) = b1/a`` is the first
  harmonic for a *zero-mean* input; the harmonic balance of :mod:`.balance_more` uses it as the
  textbook does and says in every solution that the bias is ignored (a loop that integrates
  the bias does not oscillate about zero; the dual-input describing function would be needed
  to balance both).
* ``static``: ``n(e) = f(e)`` given as ``\\begin{cases} ... \\end{cases}`` in the model file
  (:mod:`dsm_symbolic.reading.modelfile.nonlinearity`), polynomial pieces with rational breakpoints covering the
  real line, odd or not (a bias as above when not).  ``N`` is undefined at ``a = 0`` only (the
  input is zero: no oscillation); the closed form of the first interval ``0 < a <= r_1`` holds
  down to ``a -> 0``.

The unit element is the element itself (``M = 1``: the gains live in ``k`` and the pieces).
"""

from __future__ import annotations

import sympy as sp

from ...errors import ModelError
from . import fourier
from .family import Family, register

oo = sp.oo


def check_dead_zone(k, delta):
    """One-line :class:`ModelError` unless ``k > 0`` and ``delta > 0``."""
    if not (k.is_number and k > 0):
        raise ModelError(f"nonlinearity.slope: slope k={k} must be positive")
    if not (delta.is_number and delta > 0):
        raise ModelError(f"nonlinearity.dead_zone: dead_zone={delta} must be positive")


def check_saturation(k, lower, upper):
    """One-line :class:`ModelError` unless ``k > 0`` and ``lower < 0 < upper``."""
    if not (k.is_number and k > 0):
        raise ModelError(f"nonlinearity.slope: slope k={k} must be positive")
    if not (lower.is_number and lower < 0):
        raise ModelError(f"nonlinearity.lower: lower={lower} must be negative (lower < 0 < upper)")
    if not (upper.is_number and upper > 0):
        raise ModelError(f"nonlinearity.upper: upper={upper} must be positive (lower < 0 < upper)")


def dead_zone_pieces(k, delta):
    """Pieces of the linear dead zone of slope ``k`` and half-width ``delta``."""
    x = fourier.X
    return ((-oo, -delta, k * (x + delta)), (-delta, delta, sp.Integer(0)),
            (delta, oo, k * (x - delta)))


def saturation_pieces(k, lower, upper):
    """Pieces of ``clip(k e, lower, upper)``."""
    x = fourier.X
    return ((-oo, lower / k, lower), (lower / k, upper / k, k * x), (upper / k, oo, upper))


def _numbers(nl, *names):
    for name in names:
        v = getattr(nl, name)
        if not (isinstance(v, sp.Basic) and v.is_number):
            raise ModelError(f"nonlinearity.{name}: {nl.kind} needs a number, got {v} (its "
                             "describing function is derived at numbers: give the value)")


def pieces_of(nl):
    """The ``(lo, hi, p)`` pieces of a kind of this module (parameters checked)."""
    if nl.kind == "dead_zone":
        _numbers(nl, "slope", "dead_zone")
    elif nl.kind == "asymmetric_saturation":
        _numbers(nl, "slope", "lower", "upper")
    if nl.kind == "dead_zone":
        check_dead_zone(nl.slope, nl.dead_zone)
        return dead_zone_pieces(nl.slope, nl.dead_zone)
    if nl.kind == "asymmetric_saturation":
        check_saturation(nl.slope, nl.lower, nl.upper)
        return saturation_pieces(nl.slope, nl.lower, nl.upper)
    return nl.pieces


def _threshold(nl):
    pieces_of(nl)  # the parameters checked before any region is decided
    if nl.kind == "dead_zone":
        return nl.dead_zone
    if nl.kind == "asymmetric_saturation":
        return sp.Min(nl.upper, -nl.lower) / nl.slope
    return sp.Integer(0)


def _df(nl, a, w):
    # above the threshold only (below it the domain gives 0 or k): the intervals of the
    # closed form that end at or below the threshold are left out of a symbolic Piecewise
    return fourier.describing_function(pieces_of(nl), a, above=_threshold(nl))


def bias(nl, a):
    """``a0(a)``: the mean of the output for ``e = a sin(w t)`` (exact; zero if odd)."""
    return fourier.bias(pieces_of(nl), a)


def is_odd(nl):
    """Whether ``f(-x) = -f(x)`` on every piece (exactly): then the bias is zero."""
    x = fourier.X
    ps = pieces_of(nl)
    for lo, hi, p in ps:
        mirror = [q for l2, h2, q in ps if l2 <= -hi and -lo <= h2]
        if not mirror or sp.expand(p.subs(x, -x) + mirror[0]) != 0:
            return False
    return True


def _definition(nl, e):
    return sp.Piecewise(*[(p.subs(fourier.X, e), e <= hi) if hi is not oo else
                          (p.subs(fourier.X, e), True) for lo, hi, p in pieces_of(nl)])


def _family(kind, keys, latex, surfaces, **domain):
    return register(Family(
        kind=kind, keys=keys, has_amplitude=False, describing_function=_df,
        definition=_definition, latex=latex, depends_on_amplitude=True,
        depends_on_frequency=False, piecewise_linear=False, switching_surfaces=surfaces,
        **domain))


DEAD_ZONE = _family(
    "dead_zone", (("slope", "slope"), ("dead_zone", "dead_zone")),
    r"n(\sigma) = \begin{cases} k(\sigma - \delta) & \sigma > \delta \\ 0 & |\sigma| \le \delta"
    r" \\ k(\sigma + \delta) & \sigma < -\delta \end{cases}",
    "sigma = +-delta (continuous)",
    threshold_of=_threshold, threshold_name="delta", below="zero")

ASYMMETRIC_SATURATION = _family(
    "asymmetric_saturation", (("slope", "slope"), ("lower", "lower"), ("upper", "upper")),
    r"n(\sigma) = \min(\max(k\sigma, \ell), u),\ \ell < 0 < u",
    "sigma = lower/k, upper/k (continuous)",
    threshold_of=_threshold, threshold_name="min(upper, -lower)/k", below="linear",
    linear_gain=lambda nl: nl.slope)

STATIC = _family(
    "static", (("y", "pieces"),),
    r"n(\sigma) = f(\sigma) \text{ (the cases of the model file)}",
    "the breakpoints of the cases",
    zero_reason="the input is zero: no oscillation")
