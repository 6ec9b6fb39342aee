"""The twisting algorithm: ``n1 = c1 sign(sigma) + c2 sign(sigma')`` (``u = -n1``).

It switches on ``sigma`` and on ``sigma'``, so ``sigma'`` must be a continuous function of the
state: the linear part needs relative degree >= 2 (``C B = 0``, ``sigma' = C A w``).  Between
switches the input is one of ``+-c1 +- c2``: the loop is piecewise linear and its orbit exact
(:mod:`dsm_symbolic.analysis.orbits.switching`).
"""

from __future__ import annotations

import sympy as sp

from .family import Family, register


def twisting_describing_function(a, c1, c2):
    """``N1(a) = 4 (c1 + i c2) / (pi a)``.

    Derivation.  With ``sigma = a sin(w t)``, ``sign(sigma)`` has the fundamental
    ``(4/pi) sin(w t)`` (gain ``4/(pi a)`` relative to ``sigma``, phase 0) and
    ``sign(sigma') = sign(cos(w t))`` the fundamental ``(4/pi) cos(w t) = (4/pi) sin(w t + pi/2)``
    (gain ``4/(pi a)``, phase ``+pi/2``: the factor ``i``).  The sum is
    ``N1 = (4/(pi a)) (c1 + i c2)``: independent of the frequency, with the constant phase
    ``atan(c2/c1)`` (a lead), so ``-1/N1`` is a ray from the origin at the angle
    ``-pi + atan(c2/c1)``.
    """
    return 4 * (c1 + sp.I * c2) / (sp.pi * a)


def _twisting_df(nl, a, w):
    return twisting_describing_function(a, nl.c1, nl.c2)


def _twisting_def(nl, e):
    t = sp.Symbol("t", real=True)
    sig = sp.Function("sigma")(t)
    return nl.c1 * sp.sign(sig) + nl.c2 * sp.sign(sp.Derivative(sig, t))


TWISTING = register(Family(
    kind="twisting", keys=(("c1", "c1"), ("c2", "c2")), has_amplitude=False,
    describing_function=_twisting_df, definition=_twisting_def,
    latex=r"n(\sigma) = c_1 \operatorname{sign}\sigma + c_2 \operatorname{sign}\dot\sigma",
    depends_on_amplitude=True, depends_on_frequency=False, piecewise_linear=True,
    switching_surfaces="sigma = 0 and sigma' = C A w = 0",
    requires="relative degree >= 2"))
