"""Power-law elements: ``|e|^rho sign(e)`` and the super-twisting algorithm.

Neither is piecewise linear (``|sigma|^rho`` is not even Lipschitz at ``sigma = 0``), so their
periodic orbits come from shooting with an integrator (:mod:`dsm_symbolic.analysis.orbits.shooting`).
"""

from __future__ import annotations

import sympy as sp

from .family import Family, register

# Wallis' integral.  With x = sin^2(theta), d theta = dx / (2 sqrt(x (1 - x))):
#
#     int_0^{pi/2} sin^p(theta) d theta = (1/2) int_0^1 x^{(p-1)/2} (1 - x)^{-1/2} dx
#                                       = (1/2) B((p+1)/2, 1/2)
#                                       = (sqrt(pi)/2) Gamma((p+1)/2) / Gamma(p/2 + 1).


def power_gain(rho):
    """``kappa(rho) = 2 Gamma(rho/2 + 1) / (sqrt(pi) Gamma(rho/2 + 3/2))``, so that
    ``N1(a) = kappa(rho) a^(rho - 1)`` for ``n1 = |e|^rho sign(e)``.

    Derivation.  ``n1(a sin theta) = a^rho |sin theta|^rho sign(sin theta)`` is odd and
    half-wave symmetric, so ``a1 = 0`` and, by quarter-wave symmetry,

        b1 = (4/pi) a^rho int_0^{pi/2} sin^{rho+1}(theta) d theta
           = (4/pi) a^rho (sqrt(pi)/2) Gamma(rho/2 + 1) / Gamma(rho/2 + 3/2)   (Wallis, p = rho+1),

    ``N1 = b1/a``.  At ``rho = 1`` it is ``1`` (the identity), at ``rho -> 0`` it tends to
    ``4/(pi a)`` (the relay); at ``rho = 1/2``: ``2 Gamma(5/4)/(sqrt(pi) Gamma(7/4)) = 1.1128...``.
    """
    return 2 * sp.gamma(rho / 2 + 1) / (sp.sqrt(sp.pi) * sp.gamma(rho / 2 + sp.Rational(3, 2)))


def _power_df(nl, a, w):
    return power_gain(nl.exponent) * a ** (nl.exponent - 1)


def super_twisting_describing_function(a, w, k1, k2):
    """``N1(a, w)`` of ``n1 = k1 |e|^{1/2} sign(e) + k2 int sign(e) dt`` (``u = -n1``).

    Derivation.  The proportional part is :func:`power_gain` at ``rho = 1/2``:
    ``k1 kappa(1/2) a^{-1/2}``.  For the integral part with ``e = a sin(w t)``,
    ``sign(e)`` has the fundamental ``(4/pi) sin(w t)`` (the relay), and the zero-mean
    integral of ``sign(e)`` (a triangle wave; the symmetric orbit has ``v(t + T) = -v(t)``)
    has the fundamental ``-(4/(pi w)) cos(w t) = (4/(pi w)) sin(w t - pi/2)``: relative to
    ``a sin(w t)`` that is the gain ``4/(pi a w)`` with the phase ``-pi/2``, the complex
    factor ``-i 4/(pi a w) = 4/(pi a i w)``.  Hence

        N1(a, w) = 2 Gamma(5/4) / (sqrt(pi) Gamma(7/4)) k1 a^{-1/2} - i 4 k2 / (pi a w),

    ``1.1128 k1 / sqrt(a) - i 1.2732 k2 / (a w)``: it depends on the frequency, and the
    ``-1/N`` locus is a family of curves indexed by ``w``.
    """
    return k1 * power_gain(sp.Rational(1, 2)) / sp.sqrt(a) - sp.I * 4 * k2 / (sp.pi * a * w)


def _sta_df(nl, a, w):
    return super_twisting_describing_function(a, w, nl.k1, nl.k2)


def _power_def(nl, e):
    return sp.Abs(e) ** nl.exponent * sp.sign(e)


def _sta_def(nl, e):
    t = sp.Symbol("t", real=True)
    sig = sp.Function("sigma")(t)
    return nl.k1 * sp.sqrt(sp.Abs(sig)) * sp.sign(sig) + nl.k2 * sp.Integral(sp.sign(sig), t)


POWER_RELAY = register(Family(
    kind="power_relay", keys=(("exponent", "exponent"),), has_amplitude=True,
    describing_function=_power_df, definition=_power_def,
    latex=r"n(\sigma) = M |\sigma|^{\rho} \operatorname{sign}\sigma",
    depends_on_amplitude=True, depends_on_frequency=False, piecewise_linear=False,
    switching_surfaces="sigma = 0 (continuous, not Lipschitz)"))

SUPER_TWISTING = register(Family(
    kind="super_twisting", keys=(("k1", "k1"), ("k2", "k2")), has_amplitude=False,
    describing_function=_sta_df, definition=_sta_def,
    latex=(r"n(\sigma) = k_1 |\sigma|^{1/2} \operatorname{sign}\sigma + v,\quad "
           r"\dot v = k_2 \operatorname{sign}\sigma"),
    depends_on_amplitude=True, depends_on_frequency=True, piecewise_linear=False,
    switching_surfaces="sigma = 0 (v' switches; continuous output)"))
