"""The describing function over its whole domain: where each kind's formula holds, and what
``N1`` is elsewhere.

``N1(a, w)`` is the first Fourier coefficient of ``n1(a sin theta)`` divided by ``a``, for the
input ``e = a sin theta`` with the amplitude ``a >= 0``.  The formula of each family module is
derived for the amplitudes where the input crosses every switching level of ``n1``; below the
threshold ``a0`` (the largest level) the output is something else:

=================  =======  ===========================================================
kind               ``a0``   ``N1`` where the formula does not hold
=================  =======  ===========================================================
relay, power_relay ``0``    ``a = 0``: undefined (``4/(pi a)``, ``kappa a^(rho-1)``,
twisting,                   ``rho < 1``, are unbounded as ``a -> 0``; the element has
super_twisting              infinite gain at the origin); super-twisting also needs
                            ``w > 0`` (its integral term has the gain ``4/(pi a w)``)
dead_zone_relay    delta    ``0 <= a <= delta``: ``N1 = 0``.  For ``a < delta`` the input
                            never leaves the dead zone ``|e| <= delta`` and the output is
                            ``0``; at ``a = delta`` it touches the zone's edge only at
                            ``theta = pi/2, 3 pi/2`` (``n1 = 0`` there, ``|e| <= delta``):
                            the output is ``0`` again, and the formula
                            ``4/(pi a) sqrt(1 - delta^2/a^2)`` tends to ``0`` (continuous)
saturation         d        ``0 <= a <= d``: ``N1 = 1/d``, the slope of the linear zone.
                            The input stays in ``|e| <= d`` where ``n1 = e/d``, so the
                            output is ``(a/d) sin theta``, whose fundamental divided by
                            ``a`` is ``1/d``; the formula ``(2/(pi d))(asin(d/a) +
                            (d/a) sqrt(1 - d^2/a^2))`` equals ``1/d`` at ``a = d``
relay_hysteresis   b        ``a < b``: undefined.  The input never reaches ``+-b``, the
                            output keeps its initial value ``+1`` or ``-1`` for ever: a
                            constant, not an oscillation of the loop (python-control
                            returns ``nan``).  At ``a = b`` the input reaches ``+b`` at
                            ``theta = pi/2`` and ``-b`` at ``3 pi/2`` and ``n1`` switches
                            there (``e >= b``, the definition): the formula holds,
                            ``N1(b) = -4 i/(pi b)``
=================  =======  ===========================================================

A negative (or non-real) amplitude is not an amplitude: an error.  Errors are one line
(:class:`~dsm_symbolic.errors.DomainError`, a ``ModelError``).

For a numeric amplitude the region is decided exactly (SymPy relations on exact numbers; a
binary float is compared by its exact value); for a symbolic amplitude whose region the
assumptions do not settle, :func:`over_domain` returns a ``Piecewise`` (without an
``otherwise`` branch where ``N1`` is undefined: SymPy evaluates it to ``nan`` there).
"""

from __future__ import annotations

import math
from fractions import Fraction

import sympy as sp

from ...errors import DomainError

FORMULA, ZERO, LINEAR, UNDEFINED = "formula", "zero", "linear", "undefined"


def threshold(nl):
    """``a0`` of the module docstring (exact): the kind's largest switching level, or ``0``."""
    fam = nl.family
    if fam.threshold_of is not None:
        return fam.threshold_of(nl)
    key = fam.threshold_key
    return sp.Integer(0) if key is None else getattr(nl, key)


def as_number(x, what):
    """A SymPy object for ``x``: Python and NumPy numbers converted exactly (an ``int`` to an
    ``Integer``, a ``float`` to a ``Float`` holding its binary value, a ``Fraction`` to a
    ``Rational``); SymPy expressions unchanged; nothing is parsed from text."""
    if isinstance(x, sp.Basic):
        return x
    if isinstance(x, bool) or isinstance(x, str):
        raise DomainError(f"{what} {x!r} is not a number")
    if isinstance(x, int):
        return sp.Integer(x)
    if isinstance(x, Fraction):
        return sp.Rational(x.numerator, x.denominator)
    try:
        import numpy as np

        if isinstance(x, np.integer):
            return sp.Integer(int(x))
        if isinstance(x, np.floating):
            x = float(x)
    except ImportError:  # pragma: no cover - numpy is a dependency
        pass
    if isinstance(x, float):
        if not math.isfinite(x):
            raise DomainError(f"{what} {x!r} is not a finite number")
        return sp.Float(x)
    raise DomainError(f"{what} {x!r} is not a number")


def _compare(x, y, what):
    """``-1, 0, +1`` as ``x <, =, > y``, or ``None`` if the assumptions do not settle it.

    Floats are compared by their exact binary values (SymPy alone would round the other side
    to the float's precision, and call ``Float(0.1)`` equal to ``1/10``)."""
    x, y = _exact(x), _exact(y)
    try:
        gt, lt = sp.Gt(x, y), sp.Lt(x, y)
    except TypeError:
        raise DomainError(f"{what} {x} is not real") from None
    if gt is sp.true:
        return 1
    if lt is sp.true:
        return -1
    if gt is sp.false and lt is sp.false:
        return 0
    return None


def _exact(x):
    floats = x.atoms(sp.Float) if isinstance(x, sp.Basic) else ()
    return x.xreplace({f: sp.Rational(f) for f in floats}) if floats else x


def region(nl, a, w=None):
    """Where ``a`` (and ``w``) lie for ``nl``: :data:`FORMULA`, :data:`ZERO`, :data:`LINEAR`,
    or ``None`` when the assumptions leave it open.  Raises :class:`DomainError` (one line)
    for a negative amplitude, a non-positive frequency and where ``N1`` is undefined."""
    fam, kind = nl.family, nl.kind
    if _compare(a, 0, "amplitude a =") == -1:
        raise DomainError(f"describing function of {kind}: amplitude a = {a} is negative "
                          "(an amplitude is >= 0)")
    if fam.depends_on_frequency and w is not None and _compare(w, 0, "frequency omega =") in (-1, 0):
        raise DomainError(f"describing function of {kind}: frequency omega = {w} must be "
                          "positive (the integral term's gain 4/(pi a omega) is unbounded)")
    a0 = threshold(nl)
    c = _compare(a, a0, "amplitude a =")
    if c is None:
        return None
    if c > 0 or (c == 0 and fam.threshold_closed):
        return FORMULA
    if fam.below == UNDEFINED:
        if fam.threshold_key is None and fam.threshold_of is None:
            raise DomainError(f"describing function of {kind} undefined at a = 0 "
                              f"({fam.zero_reason})")
        name = _name(nl)
        raise DomainError(f"describing function of {kind} undefined below a = {name} = {a0} "
                          f"(got a = {a}): the input never reaches +-{name}, the output stays "
                          "constant")
    return fam.below


def _name(nl):
    if nl.family.threshold_name:
        return nl.family.threshold_name
    return {"hysteresis": "b", "limit": "d", "dead_zone": "delta"}.get(nl.family.threshold_key, "a0")


def below_value(nl):
    """``N1`` below the threshold: ``0`` or the linear gain (module docstring)."""
    fam = nl.family
    return sp.Integer(0) if fam.below == ZERO else fam.linear_gain(nl)


def formula_condition(nl, a):
    """The relation on ``a`` under which the family's formula holds (``a > a0`` or ``a >= a0``)."""
    a0 = threshold(nl)
    return sp.Ge(a, a0) if nl.family.threshold_closed else sp.Gt(a, a0)


def over_domain(nl, a, w, formula):
    """``N1(a, w)`` over the whole domain: the branch of :func:`region`, or a ``Piecewise``
    for a symbolic amplitude the assumptions leave open.  ``formula(a, w)`` is the family's."""
    reg = region(nl, a, w)
    if reg == FORMULA:
        return formula(a, w)
    if reg is not None:
        return below_value(nl)
    if nl.family.below == UNDEFINED:
        return sp.Piecewise((formula(a, w), formula_condition(nl, a)))
    return sp.Piecewise((below_value(nl), sp.Le(a, threshold(nl))), (formula(a, w), True))


def oscillates(nl, a):
    """Whether the amplitude ``a`` (a number) lies where the formula holds: a harmonic-balance
    solution elsewhere (``N1 = 0``, the linear gain, undefined) is not one of ``nl``."""
    try:
        return region(nl, as_number(a, "amplitude")) == FORMULA
    except DomainError:
        return False


def describe(nl):
    """The domain in words, for the report: ``"a > 1/10; N1 = 0 for 0 <= a <= 1/10"``."""
    fam, a0 = nl.family, threshold(nl)
    freq = ", omega > 0" if fam.depends_on_frequency else ""
    if fam.threshold_key is None and fam.threshold_of is None:
        return f"a > 0{freq} (undefined at a = 0)"
    if fam.below == UNDEFINED:
        return f"a >= {a0} (undefined for a < {a0}: the output does not switch)"
    what = "0" if fam.below == ZERO else f"{below_value(nl)} (the linear gain)"
    if fam.threshold_closed:
        return f"a >= {a0}; N1 = {what} for 0 <= a < {a0}"
    return f"a > {a0}; N1 = {what} for 0 <= a <= {a0}"
