"""The relay family: ideal relay, relay with hysteresis, relay with dead zone.

All three are piecewise constant in ``e``, so the loop is linear between switches and its
periodic orbit is exact (:mod:`dsm_symbolic.analysis.orbits.switching`).  Their describing functions
are the first Fourier coefficients of the output for ``e = a sin(theta)``, integrated piece by
piece in closed form (:func:`dsm_symbolic.analysis.hb.derive._fundamental`).
"""

from __future__ import annotations

import sympy as sp

from ..hb import derive as hb
from .family import Family, register


def _relay_df(nl, a, w):
    # hb.relay_describing_function: the zeros of sin on [0, 2 pi] split the integral; 4/(pi a)
    return hb.relay_describing_function(a)


def _hysteresis_df(nl, a, w):
    # hb.hysteresis_relay_describing_function: +1 on (theta0, pi + theta0), theta0 = asin(b/a):
    # N1 = 4/(pi a) (sqrt(1 - b^2/a^2) - i b/a), phase -asin(b/a) (the output lags)
    return hb.hysteresis_relay_describing_function(a, sp.Integer(1), nl.hysteresis)


def dead_zone_describing_function(a, delta):
    """``N1(a)`` of ``n1 = sign(e)`` for ``|e| > delta``, ``0`` inside, for ``a > delta``.

    Derivation.  With ``e = a sin(theta)`` and ``theta0 = asin(delta/a)`` the output is ``+1``
    on ``(theta0, pi - theta0)``, ``-1`` on ``(pi + theta0, 2 pi - theta0)`` and ``0`` elsewhere.
    It is odd and half-wave symmetric, so ``a1 = 0`` and

        b1 = (1/pi) [int_{theta0}^{pi-theta0} sin - int_{pi+theta0}^{2pi-theta0} sin]
           = (4/pi) cos(theta0) = (4/pi) sqrt(1 - delta^2/a^2),

    ``N1 = b1/a = 4/(pi a) sqrt(1 - delta^2/a^2)`` (each piece integrated by
    :func:`dsm_symbolic.analysis.hb.derive._fundamental`, antiderivatives checked).  This is the formula for
    ``a > delta`` only (for ``a < delta``, ``asin(delta/a)`` is not real and the expression is
    imaginary); for ``a <= delta`` the output is zero and ``N1 = 0``, which
    :meth:`~dsm_symbolic.analysis.describing.base.Nonlinearity.describing_function` returns there
    (:mod:`dsm_symbolic.analysis.describing.domain`).
    """
    theta = sp.Symbol("theta", real=True)
    th0 = sp.asin(delta / a)
    pieces = [(0, th0, 0), (th0, sp.pi - th0, 1), (sp.pi - th0, sp.pi + th0, 0),
              (sp.pi + th0, 2 * sp.pi - th0, -1), (2 * sp.pi - th0, 2 * sp.pi, 0)]
    a1, b1 = hb._fundamental(pieces, theta)
    return sp.simplify((b1 + sp.I * a1) / a)


def _dead_zone_df(nl, a, w):
    return dead_zone_describing_function(a, nl.dead_zone)


def _sign(nl, e):
    return sp.sign(e)


def _hysteresis_def(nl, e):
    # the branch depends on the past: +1 once e rose through b, -1 once it fell through -b
    b = nl.hysteresis
    return sp.Piecewise((1, e >= b), (-1, e <= -b), (sp.Symbol("n_prev"), True))


def _dead_zone_def(nl, e):
    return sp.Piecewise((0, sp.Abs(e) <= nl.dead_zone), (sp.sign(e), True))


RELAY = register(Family(
    kind="relay", keys=(), has_amplitude=True, describing_function=_relay_df, definition=_sign,
    latex=r"n(\sigma) = M \operatorname{sign}\sigma",
    depends_on_amplitude=True, depends_on_frequency=False, piecewise_linear=True,
    switching_surfaces="sigma = 0"))

RELAY_HYSTERESIS = register(Family(
    kind="relay_hysteresis", keys=(("hysteresis", "hysteresis"),), has_amplitude=True,
    describing_function=_hysteresis_df, definition=_hysteresis_def,
    latex=(r"n(\sigma) = M \text{ after } \sigma \uparrow b,\; -M \text{ after } "
           r"\sigma \downarrow -b"),
    depends_on_amplitude=True, depends_on_frequency=False, piecewise_linear=True,
    switching_surfaces="sigma = b (rising), sigma = -b (falling)",
    threshold_key="hysteresis", threshold_closed=True, below="undefined"))

DEAD_ZONE_RELAY = register(Family(
    kind="dead_zone_relay", keys=(("dead_zone", "dead_zone"),), has_amplitude=True,
    describing_function=_dead_zone_df, definition=_dead_zone_def,
    latex=(r"n(\sigma) = \begin{cases} M \operatorname{sign}\sigma & |\sigma| > \delta \\ "
           r"0 & |\sigma| \le \delta \end{cases}"),
    depends_on_amplitude=True, depends_on_frequency=False, piecewise_linear=True,
    switching_surfaces="sigma = +-delta", threshold_key="dead_zone", below="zero"))
