"""The harmonic-balance equation of every kind, symbolic in the loop's frequency response.

The loop is ``sigma = G(i w) n1`` with the unit element ``n1 = n/M`` (:mod:`.balance`); write
``G(i w) = X + i Y`` and ``m = X^2 + Y^2``.  With ``sigma = a sin(w t)`` the balance is

    M G(i w) N1(a, w) = 1,      i.e.      N1(a, w) = (X - i Y) / (M m).                 (HB)

For each kind this module gives, as SymPy expressions in ``X``, ``Y``, ``m`` and ``w`` (any
symbols or expressions, so the parameters may stay symbolic):

* :func:`frequency_equation`: ``E`` with the HB frequencies among the zeros of ``E`` (``a``
  eliminated from the real and imaginary parts of (HB));
* :func:`balance_conditions`: the relations (``expr > 0`` or ``expr >= 0``) under which a zero
  of ``E`` has a positive amplitude;
* :func:`amplitude`: the HB amplitude at a zero of ``E``, or ``None`` without a single closed
  form;
* :func:`amplitude_branches`: the closed-form amplitudes of a kind that balances at two
  (``largest`` and ``smallest``), or ``None``;
* :func:`closed_form`: frequency and amplitude through ``kappa/(s^r (mu s + 1)^2)`` from
  :func:`.hbcore.sta_closed_form` and :func:`.hbcore.twisting_closed_form`.

Derivations (one per kind; ``N1`` from its family module):

* relay, ``N1 = 4/(pi a)`` real: ``Y = 0``; ``4/(pi a) = X/(M m) = 1/(M X)`` on ``Y = 0``, so
  ``a = 4 M X/pi`` with ``X > 0``;
* saturation, ``N1`` real, falling from ``1/d`` at ``a = d``: ``Y = 0``; a root ``a > d`` of
  ``N1(a) = 1/(M X)`` iff ``M X > d``; no closed form;
* relay with hysteresis, ``1/N1 = (pi/4)(sqrt(a^2 - b^2) + i b)``: (HB) is
  ``M (X + i Y) = (pi/4)(sqrt(a^2 - b^2) + i b)``, so ``E = Y - pi b/(4 M)``,
  ``a = sqrt((4 M X/pi)^2 + b^2)`` with ``X >= 0``;
* dead-zone relay, ``N1 = 4/(pi a) sqrt(1 - delta^2/a^2)`` real: ``Y = 0``;
  ``N1(a) = 1/(M X)`` with ``r = 4 M X/pi`` (the ideal relay's amplitude) is, squared (both
  sides positive), ``r^2 (a^2 - delta^2) = a^4``: the quadratic ``u^2 - r^2 u + r^2 delta^2 = 0``
  in ``u = a^2`` (:func:`amplitude_branches`), real roots iff ``r >= 2 delta``, two amplitudes;
* power relay, ``N1 = kappa(rho) a^(rho - 1)`` real: ``Y = 0``, ``a = (kappa M X)^(1/(1-rho))``,
  ``X > 0``;
* twisting, ``N1 = 4 (c1 + i c2)/(pi a)`` (``M = 1``): equal phases ``c2/c1 = -Y/X`` give
  ``E = c1 Y + c2 X`` with ``X > 0``, equal moduli ``a = 4 c1 m/(pi X)``;
* super-twisting, ``N1 = alpha a^{-1/2} - i beta/(a w)`` with ``alpha = kappa(1/2) k1`` and
  ``beta = 4 k2/pi`` (``M = 1``): the real part ``alpha a^{-1/2} = X/m`` and the imaginary part
  ``beta/(a w) = Y/m`` need ``X > 0``, ``Y > 0``; the second gives ``a = beta m/(w Y)``, and
  inserted in the square of the first, ``alpha^2 w Y/(beta m) = X^2/m^2``:
  ``E = alpha^2 w Y m - beta X^2``.  Frequency and amplitude are solved jointly.
"""

from __future__ import annotations

import sympy as sp

from ..describing.power import power_gain


def _sta_constants(nl):
    return nl.k1 * power_gain(sp.Rational(1, 2)), 4 * nl.k2 / sp.pi


def frequency_equation(nl, X, Y, m, w):
    """``E``: the HB frequencies are among the positive zeros of ``E`` (module docstring)."""
    kind = nl.kind
    if kind in ("relay", "saturation", "dead_zone_relay", "power_relay"):
        return Y
    if kind == "relay_hysteresis":
        return Y - sp.pi * nl.hysteresis / (4 * nl.amplitude)
    if kind == "twisting":
        return nl.c1 * Y + nl.c2 * X
    if kind == "super_twisting":
        alpha, beta = _sta_constants(nl)
        return alpha**2 * w * Y * m - beta * X**2
    raise KeyError(kind)


def balance_conditions(nl, X, Y, m, w):
    """Relations (``StrictGreaterThan``/``GreaterThan`` against 0) under which a zero of the
    frequency equation has a positive amplitude (module docstring)."""
    kind, gt, ge = nl.kind, sp.StrictGreaterThan, sp.GreaterThan
    if kind in ("relay", "power_relay", "twisting"):
        return [gt(X, 0, evaluate=False)]
    if kind == "relay_hysteresis":
        return [ge(X, 0, evaluate=False)]
    if kind == "saturation":
        return [gt(nl.amplitude * X - nl.limit, 0, evaluate=False)]
    if kind == "dead_zone_relay":
        return [gt(X, 0, evaluate=False),
                ge(4 * nl.amplitude * X / sp.pi - 2 * nl.dead_zone, 0, evaluate=False)]
    if kind == "super_twisting":
        return [gt(X, 0, evaluate=False), gt(Y, 0, evaluate=False)]
    raise KeyError(kind)


def amplitude(nl, X, Y, m, w):
    """The HB amplitude of ``sigma`` at a zero of the frequency equation, or ``None`` when the
    kind has no single closed-form amplitude (saturation, dead zone)."""
    kind, M = nl.kind, nl.amplitude
    if kind == "relay":
        return 4 * M * X / sp.pi
    if kind == "relay_hysteresis":
        return sp.sqrt((4 * M * X / sp.pi) ** 2 + nl.hysteresis**2)
    if kind == "power_relay":
        return (power_gain(nl.exponent) * M * X) ** (1 / (1 - nl.exponent))
    if kind == "twisting":
        return 4 * nl.c1 * m / (sp.pi * X)
    if kind == "super_twisting":
        _, beta = _sta_constants(nl)
        return beta * m / (w * Y)
    if kind in ("saturation", "dead_zone_relay"):
        return None
    raise KeyError(kind)


#: the names of the two amplitudes of a kind whose balance is a quadratic in ``a^2``
AMPLITUDE_BRANCHES = ("largest", "smallest")


def square_roots_of_quadratic(p, q):
    """``{"largest": sqrt(u+), "smallest": sqrt(u-)}``: the roots ``a = sqrt(u)`` of the balance
    ``u^2 - p u + q = 0`` in ``u = a^2`` with sign-definite parts ``p > 0``, ``q > 0``.

    Derivation: ``u+- = (p/2)(1 +- sqrt(1 - 4 q/p^2))``, real iff ``p^2 >= 4 q``; then
    ``0 < u- <= u+`` (``u+ u- = q > 0`` and ``u+ + u- = p > 0``), so both square roots are
    positive amplitudes, equal where ``p^2 = 4 q``.  The radicand is written as printed in
    papers (``1 - 4 q/p^2``), so a printed root compares as its own spelling."""
    root = sp.sqrt(1 - 4 * q / p**2)
    return {"largest": sp.sqrt(p / 2 * (1 + root)), "smallest": sp.sqrt(p / 2 * (1 - root))}


def amplitude_branches(nl, X, Y, m, w):
    """The HB amplitudes of ``sigma`` at a zero of the frequency equation of a kind that
    balances at two amplitudes, ``{branch: amplitude}`` over :data:`AMPLITUDE_BRANCHES`, or
    ``None`` for every other kind.  They are real where the balance conditions hold
    (:func:`balance_conditions`: for the dead-zone relay ``4 M X/pi >= 2 delta``).

    The dead-zone relay (module docstring): ``u^2 - r^2 u + r^2 delta^2 = 0``, ``r = 4 M X/pi``,
    :func:`square_roots_of_quadratic` with ``p = r^2``, ``q = r^2 delta^2``: ``a+-^2 =
    (r^2/2)(1 +- sqrt(1 - 4 delta^2/r^2))``.  Both exceed ``delta`` (where the formula of ``N1``
    holds): ``a-^2/delta^2 = 2/(1 + sqrt(1 - t^2))`` with ``t = 2 delta/r`` in ``(0, 1]``.  The
    largest is where ``N1`` falls with ``a`` (``a+^2 >= 2 delta^2``, ``N1``'s maximum), the
    stable balance by Loeb's criterion; the smallest is where it rises, the unstable one."""
    if nl.kind != "dead_zone_relay":
        return None
    r = 4 * nl.amplitude * X / sp.pi
    return square_roots_of_quadratic(r**2, r**2 * nl.dead_zone**2)


def amplitude_existence(nl, X, Y, m, w):
    """``(lhs, rhs)`` of the condition ``lhs >= rhs`` under which the two amplitudes of
    :func:`amplitude_branches` are real (one of :func:`balance_conditions`, in the form papers
    print it), or ``None``: for the dead-zone relay the ideal relay's amplitude ``4 M X/pi`` at
    least ``2 delta``."""
    if nl.kind != "dead_zone_relay":
        return None
    return 4 * nl.amplitude * X / sp.pi, 2 * nl.dead_zone


def closed_form(nl, G, s):
    """``(w0, a)`` in closed form when the loop has the pattern of :mod:`.balance`'s closed
    forms (``G = -kappa/(s (mu s + 1)^2)`` for super-twisting, ``G = -kappa/(s^2 (mu s + 1)^2)``
    for twisting; ``G`` the switch-form transfer function, symbolic or at values), else ``None``.
    """
    from . import core as B

    if nl.kind not in ("super_twisting", "twisting"):
        return None
    r = 1 if nl.kind == "super_twisting" else 2
    try:
        cf = B._pattern(sp.cancel(G.xreplace({s: B.S.s})), r)
    except TypeError:  # a sign the parameters' assumptions do not settle
        return None
    if cf is None:
        return None
    if nl.kind == "super_twisting":
        w0, a, _ = B.sta_closed_form(nl.k1, nl.k2, *cf)
        return w0, a
    return B.twisting_closed_form_exprs(nl.c1, nl.c2, *cf)
