"""Saturation: ``n1(e) = e/d`` for ``|e| <= d``, ``sign(e)`` beyond.

Piecewise linear in the state (the zone ``|sigma| < d`` is a linear feedback, the rest a
constant input); the exact orbit is :func:`dsm_symbolic.analysis.orbits.pwl.saturation_cycle`.
"""

from __future__ import annotations

import sympy as sp

from ..hb import derive as hb
from .family import Family, register


def _saturation_df(nl, a, w):
    # hb.saturation_describing_function with slope 1/d and level 1 (quarter-wave symmetry,
    # split at theta1 = asin(d/a)): N1 = (2/(pi d)) (asin(d/a) + (d/a) sqrt(1 - d^2/a^2)), a > d
    return hb.saturation_describing_function(a, 1 / nl.limit, nl.limit)


def _linear_gain(nl):
    # for a <= d the input stays in the linear zone, n1(a sin th) = (a/d) sin th: N1 = 1/d
    return 1 / nl.limit


def _saturation_def(nl, e):
    d = nl.limit
    return sp.Piecewise((e / d, sp.Abs(e) <= d), (sp.sign(e), True))


SATURATION = register(Family(
    kind="saturation", keys=(("limit", "limit"),), has_amplitude=True,
    describing_function=_saturation_df, definition=_saturation_def,
    latex=(r"n(\sigma) = \begin{cases} M \sigma/d & |\sigma| \le d \\ "
           r"M \operatorname{sign}\sigma & |\sigma| > d \end{cases}"),
    depends_on_amplitude=True, depends_on_frequency=False, piecewise_linear=True,
    switching_surfaces="sigma = +-d (continuous vector field)",
    threshold_key="limit", below="linear", linear_gain=_linear_gain))
