"""Elements with memory: backlash and the three-level relay with hysteresis.

Both outputs depend on the input's past, so the describing function is complex (the output
lags).  Each is derived from the Fourier integrals of the steady output for ``e = a sin(t)``,
piece by piece in closed form (:func:`dsm_symbolic.analysis.hb.derive._fundamental`, ``N = (b1 + i a1)/a``).

Backlash (``kind = "backlash"``, total width ``b > 0``, slope ``k > 0``; the convention of
python-control's ``friction_backlash_nonlinearity(b)``, whose output is ``c`` with ``c`` the
centre of a gap of total width ``b``: ``c`` stays while ``|e - c| <= b/2``, else
``c = e -+ b/2``; here ``n = k c``).  For ``a <= b/2`` the centre never moves: the output is a
constant and ``N = 0``.  For ``a > b/2``, with ``beta = asin(1 - b/a)`` in ``(-pi/2, pi/2)``,
the steady output over the period ``[pi/2, 5 pi/2]`` is::

    k (a - b/2)          on [pi/2, pi - beta]        (top: the gap is being crossed)
    k (a sin t + b/2)    on [pi - beta, 3 pi/2]      (driven downwards)
    k (-a + b/2)         on [3 pi/2, 2 pi - beta]    (bottom)
    k (a sin t - b/2)    on [2 pi - beta, 5 pi/2]    (driven upwards)

and the four integrals give (with ``r = b/a``)::

    Re N = (k/2) (1 + (2/pi) (beta + (1 - r) sqrt(r (2 - r)))),    Im N = -(k/pi) r (2 - r),

python-control's ``(1 + f(1 - b/A))/2`` and ``-(2 b/A - (b/A)^2)/pi`` for ``k = 1``
(``sqrt(1 - (1 - r)^2) = sqrt(r (2 - r))``).

Three-level relay (``kind = "three_level_relay"``, output ``0, +-M``): the output switches to
``+M`` when ``e`` rises through ``delta + h``, to ``0`` when it falls back through
``delta - h``, to ``-M`` when it falls through ``-(delta + h)`` and to ``0`` when it rises back
through ``-(delta - h)`` (``0 < h < delta``; ``h = 0`` is ``dead_zone_relay``).  For
``a < delta + h`` the output ends at ``0`` whatever it started from (an output ``+M`` is
switched off when ``e`` falls below ``delta - h > -a``) and stays there: ``N = 0``.  At
``a = delta + h`` the input reaches the level at ``theta = pi/2`` and switches (``e >= delta
+ h``, as ``relay_hysteresis`` switches at ``e >= b``): the formula holds there (it is not
continuous: ``N1(delta + h) = (2/(pi a)) sqrt(1 - q2^2) - i 4 h/(pi a^2)``).  For
``a >= delta + h``, with
``q1 = (delta + h)/a``, ``q2 = (delta - h)/a``, the unit output is ``+1`` on
``[asin q1, pi - asin q2]``, ``-1`` on ``[pi + asin q1, 2 pi - asin q2]``, ``0`` elsewhere, so::

    b1 = (2/pi) (sqrt(1 - q1^2) + sqrt(1 - q2^2)),    a1 = (2/pi) (q2 - q1) = -4 h/(pi a),
    N1 = (2/(pi a)) (sqrt(1 - q1^2) + sqrt(1 - q2^2)) - i 4 h/(pi a^2).
"""

from __future__ import annotations

import sympy as sp

from ..hb import derive as hb
from ...errors import ModelError
from .family import Family, register

_THETA = sp.Symbol("theta", real=True)


def check_backlash(b, k):
    """One-line :class:`ModelError` unless ``b > 0`` and ``k > 0``."""
    # numbers, or symbols declared positive (a claims file's printed parameters)
    if b.is_positive is not True:
        raise ModelError(f"nonlinearity.width: backlash width b={b} must be positive")
    if k.is_positive is not True:
        raise ModelError(f"nonlinearity.slope: backlash slope k={k} must be positive")


def check_three_level(delta, h):
    """One-line :class:`ModelError` unless ``0 < h < delta`` (numbers, or symbols whose
    assumptions give it)."""
    if delta.is_positive is not True:
        raise ModelError(f"nonlinearity.dead_zone: dead_zone={delta} must be positive")
    if h.is_positive is not True:
        raise ModelError(f"nonlinearity.hysteresis: hysteresis={h} must be positive "
                         "(h = 0 is kind dead_zone_relay)")
    if (delta - h).is_positive is not True:
        raise ModelError(f"nonlinearity.hysteresis: hysteresis={h} must be below "
                         f"dead_zone={delta} (0 < h < delta: the switch-off level delta - h > 0)")


def backlash_formula(a, b, k):
    """``N(a)`` of the backlash of total width ``b`` and slope ``k`` for ``a > b/2`` (module
    docstring), from the four Fourier integrals of the steady output."""
    t = _THETA
    beta = sp.asin(1 - b / a)
    pieces = [(sp.pi / 2, sp.pi - beta, k * (a - b / 2)),
              (sp.pi - beta, 3 * sp.pi / 2, k * (a * sp.sin(t) + b / 2)),
              (3 * sp.pi / 2, 2 * sp.pi - beta, k * (-a + b / 2)),
              (2 * sp.pi - beta, 5 * sp.pi / 2, k * (a * sp.sin(t) - b / 2))]
    a1, b1 = hb._fundamental(pieces, t)
    return sp.simplify(sp.expand(b1 / a)) + sp.I * sp.simplify(sp.expand(a1 / a))


def three_level_formula(a, delta, h):
    """``N1(a)`` of the unit three-level relay for ``a >= delta + h`` (module docstring)."""
    t1, t2 = sp.asin((delta + h) / a), sp.asin((delta - h) / a)
    pieces = [(0, t1, 0), (t1, sp.pi - t2, 1), (sp.pi - t2, sp.pi + t1, 0),
              (sp.pi + t1, 2 * sp.pi - t2, -1), (2 * sp.pi - t2, 2 * sp.pi, 0)]
    a1, b1 = hb._fundamental(pieces, _THETA)
    return sp.simplify(b1 / a) + sp.I * sp.simplify(a1 / a)


def _backlash_df(nl, a, w):
    check_backlash(nl.width, nl.slope)
    return backlash_formula(a, nl.width, nl.slope)


def _three_level_df(nl, a, w):
    check_three_level(nl.dead_zone, nl.hysteresis)
    return three_level_formula(a, nl.dead_zone, nl.hysteresis)


def _backlash_def(nl, e):
    # n = k c with the centre c of the gap: c = e - b/2 once e - c > b/2, e + b/2 once < -b/2
    c = sp.Symbol("c_prev", real=True)
    b = nl.width
    return nl.slope * sp.Piecewise((e - b / 2, e - c > b / 2), (e + b / 2, e - c < -b / 2), (c, True))


def _three_level_def(nl, e):
    # memory: +1 from e >= delta + h until e < delta - h, symmetrically below
    d, h, prev = nl.dead_zone, nl.hysteresis, sp.Symbol("n_prev")
    return sp.Piecewise((1, e >= d + h), (-1, e <= -(d + h)), (0, sp.Abs(e) < d - h), (prev, True))


def _checked(_, value):
    # the threshold, after the parameters' check (a bad parameter is never a region)
    return value


BACKLASH = register(Family(
    kind="backlash", keys=(("width", "width"), ("slope", "slope")), has_amplitude=False,
    describing_function=_backlash_df, definition=_backlash_def,
    latex=(r"n(\sigma) = k c,\ c \text{ the centre of a gap of width } b:\ c = \sigma \mp b/2 "
           r"\text{ once } |\sigma - c| > b/2"),
    depends_on_amplitude=True, depends_on_frequency=False, piecewise_linear=False,
    switching_surfaces="sigma - c = +-b/2 (the gap's ends)",
    threshold_of=lambda nl: _checked(check_backlash(nl.width, nl.slope), nl.width / 2),
    threshold_name="b/2", below="zero"))

THREE_LEVEL_RELAY = register(Family(
    kind="three_level_relay", keys=(("dead_zone", "dead_zone"), ("hysteresis", "hysteresis")),
    has_amplitude=True, describing_function=_three_level_df, definition=_three_level_def,
    latex=(r"n(\sigma) \in \{0, \pm M\}:\ \pm M \text{ once } \pm\sigma \ge \delta + h,\ 0 "
           r"\text{ once } \pm\sigma < \delta - h"),
    depends_on_amplitude=True, depends_on_frequency=False, piecewise_linear=True,
    switching_surfaces="sigma = +-(delta + h) (on), +-(delta - h) (off)",
    threshold_of=lambda nl: _checked(check_three_level(nl.dead_zone, nl.hysteresis),
                                     nl.dead_zone + nl.hysteresis),
    threshold_name="delta + h",
    threshold_closed=True, below="zero"))
