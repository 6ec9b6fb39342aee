"""The HB amplitude where it has no closed form, as a certified number: the root of the
amplitude equation ``N1(a) = X/(M m)`` at a point.

A nonlinearity whose describing function ``N1(a)`` is real and independent of the frequency
(saturation, the boundary layer ``N1 = (2/(pi d))(asin(d/a) + (d/a) sqrt(1 - d^2/a^2))``,
``a > d``) balances on ``Y = 0`` (:mod:`dsm_symbolic.analysis.hb.forms`); the real part of the
HB equation ``N1(a) = (X - i Y)/(M m)`` is then the transcendental

    F(a) = N1(a) - X/(M m) = 0,        a > a0,                                    (A)

``a0`` the kind's threshold (:func:`dsm_symbolic.analysis.describing.domain.threshold`, below which
``N1`` is not the family's formula).  At a point (every parameter a number, the frequency
``w0`` a number: radicals, an algebraic number, a certified root) the amplitude is found with a
certificate, for every kind of that description, not for one:

* uniqueness: ``dN1/da`` (exact, simplified) has one strict sign on the whole domain
  ``a > a0``, proved by the prover (:func:`dsm_symbolic.decision.exact.decide.holds`); then
  ``F`` is strictly monotone there and has at most one root.  A describing function that is
  not shown monotone leaves the amplitude undecided (the dead-zone relay's rises and falls:
  its two amplitudes are closed forms, :func:`dsm_symbolic.analysis.hb.forms.amplitude_branches`,
  and do not come here);
* existence: a certified sign change of ``F`` (arb balls, :func:`.intervals.to_arb`) at two
  rational points ``a0 < lo < hi`` of the domain, searched geometrically towards ``a0`` and
  towards infinity;
* the number: a :class:`~dsm_symbolic.decision.exact.certroot.CertifiedZero` of ``F`` on
  ``[lo, hi]``, narrowed on demand by bisection on certified signs, so that it compares, rounds
  and prints like any certified root.

Anything not certified raises :class:`.loops.NoClosedForm` (the claim is UNDECIDED), never a
guess.  A quantity so derived is a number at the point; how it changes with a parameter is
decided from its values at two points (the ``monotone`` kind's ``between``), never from its
symbols.
"""

from __future__ import annotations

import sympy as sp

from ...decision.exact.certroot import CertifiedZero
from ...errors import DsmError

_A = sp.Dummy("a", positive=True)

_PROVED: dict = {}  # the sign of dN1/da on the domain, per describing function at numbers


class _Slot(sp.Expr):
    """The variable of ``F`` as an opaque number whose ball is set before each evaluation: ``F``
    is built once, and no rational of a hundred digits is put into SymPy (its automatic
    evaluation of ``sqrt(10000 a^2 - 1)`` would factor the radicand at every bisection step);
    :func:`.intervals.to_arb` reads the ball through its ``_arb_ball_`` protocol.  One process
    evaluates one ``F`` at a time."""

    is_number = True
    is_real = True
    is_extended_real = True
    is_positive = True
    is_commutative = True
    is_finite = True

    def _arb_ball_(self, prec):
        return self.value


class AmplitudeZero(CertifiedZero):
    """The root of (A) on ``[lo, hi]``: a :class:`~dsm_symbolic.decision.exact.certroot.CertifiedZero`
    whose signs at rationals are enclosed through a :class:`_Slot` (:func:`signer`)."""

    def _sign(self, x, prec):
        return signer(self.args[0], self.args[1])(x, prec)


_SIGNERS: dict = {}


def signer(F, a):
    """``sign(x, prec)``: +1, -1 or 0 (not certain at ``prec`` nor twice it) of ``F`` at the
    rational ``x``, by arb balls, exact in ``x`` (its ball has radius 0); one per ``F``."""
    if (F, a) in _SIGNERS:
        return _SIGNERS[(F, a)]
    import flint

    from ...decision.exact.intervals import to_arb

    slot = _Slot(sp.Dummy())  # its own: SymPy's cache would hand an equal slot's expressions back
    e = F.xreplace({a: slot})

    def sign(x, prec=128):
        x = sp.Rational(x)
        for p in (prec, 2 * prec):
            with flint.ctx.workprec(p):
                slot.value = flint.arb(flint.fmpq(int(x.p), int(x.q)))
                try:
                    b = to_arb(e)
                except (ValueError, ArithmeticError, TypeError):
                    return 0
            if b > 0 or b < 0:
                return 1 if b > 0 else -1
        return 0

    return _SIGNERS.setdefault((F, a), sign)


def amplitude_equation(nl, X, m):
    """``(N, dN, F, a, a0, closed)``: ``N1(a)``, ``dN1/da`` and (A) of the module docstring in the
    variable ``a``, for ``nl`` with numbers for its parameters; ``closed``: the formula holds at
    ``a = a0`` too.  Raises
    :class:`.loops.NoClosedForm` for a kind it does not describe (a complex or
    frequency-dependent ``N1``)."""
    from ...analysis.describing.domain import as_number, threshold
    from .loops import NoClosedForm

    fam = nl.family
    if fam.depends_on_frequency or not fam.depends_on_amplitude:
        raise NoClosedForm(f"no closed-form HB amplitude for the nonlinearity kind {nl.kind!r} "
                           "(its describing function depends on the frequency)")
    N, dN = _formula(nl)
    if N.has(sp.I):
        raise NoClosedForm(f"no closed-form HB amplitude for the nonlinearity kind {nl.kind!r} "
                           "(its describing function is complex)")
    a0 = as_number(threshold(nl), f"the threshold of {nl.kind}")  # a SymPy number, never text
    if not (a0.is_Rational and a0 >= 0) or N.free_symbols - {_A}:
        raise NoClosedForm(f"no HB amplitude for the kind {nl.kind!r}: its parameters are not all "
                           "numbers at the point")
    return N, dN, N - X / (nl.amplitude * m), _A, a0, fam.threshold_closed


def _formula(nl):
    """``(N1(a), dN1/da)`` of ``nl`` at its numbers: the family's formula and its derivative
    (simplified: an equal expression, asin's derivative cancels) derived once per kind at
    positive symbols for its (positive) parameters, the numbers put in after (a Fourier integral
    and a simplification per point would cost more than the root); directly otherwise."""
    import dataclasses

    vals = {f.name: getattr(nl, f.name) for f in dataclasses.fields(nl)
            if isinstance(getattr(nl, f.name), sp.Expr)}
    key = (nl.kind, tuple(sorted(vals)))
    if key not in _GENERIC:
        syms = {k: sp.Dummy(k, positive=True) for k in vals}
        try:
            N = dataclasses.replace(nl, **syms).formula(_A)
            _GENERIC[key] = (syms, N, sp.simplify(sp.diff(N, _A)))
        except (DsmError, ValueError, TypeError):  # a kind that takes numbers only
            _GENERIC[key] = None
    if _GENERIC[key] is None or not all(v.is_Rational and v > 0 for v in vals.values()):
        N = nl.formula(_A)
        return N, sp.simplify(sp.diff(N, _A))
    syms, N, dN = _GENERIC[key]
    at = {syms[k]: v for k, v in vals.items()}
    return N.xreplace(at), dN.xreplace(at)


_GENERIC: dict = {}


def monotone_sign(d, a, a0, closed):
    """+1 or -1: the sign of the derivative ``d`` on ``a > a0`` (``a >= a0`` when ``closed``),
    proved; 0 when the prover shows neither (remembered per ``d``)."""
    from ...decision.exact.decide import holds
    from ...verdicts.registry import VERIFIED

    key = (d, a0, closed)
    if key not in _PROVED:
        dom = (sp.GreaterThan if closed else sp.StrictGreaterThan)(a, a0)
        _PROVED[key] = 0
        for s, rel in ((-1, sp.StrictLessThan), (1, sp.StrictGreaterThan)):
            if holds(rel(d, 0, evaluate=False), (dom,)).verdict is VERIFIED:
                _PROVED[key] = s
                break
    return _PROVED[key]


def bracket(F, a, a0, what):
    """Rationals ``a0 < lo < hi`` with certified opposite signs of ``F`` (a sign change of the
    monotone ``F`` on the domain), or :class:`.loops.NoClosedForm`."""
    from .loops import NoClosedForm

    sign = signer(F, a)
    unit = a0 if a0 > 0 else sp.Integer(1)
    lows = [a0 + unit / 2**k for k in range(0, 64, 3)]  # towards a0 (towards 0 without one)
    highs = [unit * 2**k for k in range(1, 64, 3)]
    signs = {}
    for lo in lows:
        s_lo = sign(lo)
        if s_lo == 0:
            continue
        for hi in highs:
            if hi > lo and hi not in signs:
                signs[hi] = sign(hi)
            if hi > lo and signs[hi] == -s_lo:
                return lo, hi
    raise NoClosedForm(f"{what}: the amplitude equation N1(a) = X/(M m) has no certified root on "
                       f"a > {a0} (no sign change found)")


def certified_amplitude(nl, X, m, what):
    """The HB amplitude of ``sigma`` at the point (module docstring): the one root of (A) on the
    domain as a :class:`~dsm_symbolic.decision.exact.certroot.CertifiedZero`.  ``nl`` has numbers
    for its parameters; ``X`` and ``m`` are ``Re G_sw(i w0)`` and ``|G_sw(i w0)|^2``, numbers."""
    from .loops import NoClosedForm

    N, dN, F, a, a0, closed = amplitude_equation(nl, X, m)
    if not monotone_sign(dN, a, a0, closed):
        raise NoClosedForm(f"{what}: the describing function of {nl.kind!r} is not shown monotone "
                           f"on a > {a0} (the amplitude equation may have several roots)")
    fam = nl.family
    if fam.below == "linear" and not signer(fam.linear_gain(nl) - (N - F), a)(1):
        # at and below a0, N1 is the linear gain: equal to X/(M m) it balances every a <= a0
        raise NoClosedForm(f"{what}: the linear gain of {nl.kind!r} is not shown to differ from "
                           "X/(M m) (every amplitude below the threshold would balance)")
    lo, hi = bracket(F, a, a0, what)
    return AmplitudeZero(F, a, lo, hi)
