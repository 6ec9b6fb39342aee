"""Rigorous enclosures of real constants with python-flint ``arb`` balls."""

from __future__ import annotations

from fractions import Fraction

import sympy as sp


_FUNCTIONS = {sp.gamma: "gamma", sp.exp: "exp", sp.log: "log", sp.asin: "asin", sp.atan: "atan",
              sp.sin: "sin", sp.cos: "cos", sp.tan: "tan"}


def to_arb(e):
    """Evaluate a SymPy real constant as an arb ball (exact rationals stay exact)."""
    import flint

    if e.is_Rational:
        return flint.arb(flint.fmpq(int(e.p), int(e.q)))
    if e is sp.pi:
        return flint.arb.pi()
    if e is sp.E:
        return flint.arb(1).exp()
    if isinstance(e, sp.Add):
        acc = flint.arb(0)
        for a in e.args:
            acc += to_arb(a)
        return acc
    if isinstance(e, sp.Mul):
        acc = flint.arb(1)
        for a in e.args:
            acc *= to_arb(a)
        return acc
    if isinstance(e, sp.Pow):
        b = to_arb(e.base)
        if e.exp.is_Integer:
            return b ** int(e.exp)
        if e.exp == sp.Rational(1, 2):
            return b.sqrt()
        if e.exp.is_Rational:
            return b ** flint.arb(flint.fmpq(int(e.exp.p), int(e.exp.q)))
    if isinstance(e, sp.Abs):
        return abs(to_arb(e.args[0]))
    if isinstance(e, sp.CRootOf) and e.is_real:
        return _root_ball(e)
    own = getattr(e, "_arb_ball_", None)
    if own is not None:  # a number that encloses itself (:class:`~dsm_symbolic.decision.exact.certroot.CertifiedRoot`)
        return own(flint.ctx.prec)
    # functions arb evaluates rigorously (the ball contains the exact value); gamma for the
    # describing-function constants of power relays, 2 Gamma(5/4)/(sqrt(pi) Gamma(7/4))
    fn = _FUNCTIONS.get(type(e))
    if fn is not None and len(e.args) == 1:
        return getattr(to_arb(e.args[0]), fn)()
    raise ValueError(f"cannot enclose {e!r}")


def _root_ball(r):
    """A real algebraic number (``CRootOf``, rational coefficients) as a ball: SymPy refines its
    isolating interval exactly until it is narrower than ``dx`` and returns the midpoint, so the
    root lies within ``dx`` of it; the ball is the hull of ``mid -+ dx``."""
    import flint

    dx = sp.Rational(1, 2 ** (flint.ctx.prec + 8))
    mid = r.eval_rational(dx=dx, dy=dx)
    lo, hi = mid - dx, mid + dx
    return flint.arb(flint.fmpq(int(lo.p), int(lo.q))).union(flint.arb(flint.fmpq(int(hi.p), int(hi.q))))


def enclose(e, prec=128):
    """Rational lower and upper bounds ``(lo, hi)`` with ``lo <= e <= hi``."""
    import flint

    old = flint.ctx.prec
    flint.ctx.prec = prec
    try:
        b = to_arb(sp.sympify(e, strict=True))  # strict: never parses a string
        lo, hi = b.lower(), b.upper()
        return _arb_to_fraction(lo), _arb_to_fraction(hi)
    finally:
        flint.ctx.prec = old


def _arb_to_fraction(x):
    # An exact arb (radius 0) is a dyadic number m*2^e.
    m, e = x.mid().man_exp()
    m, e = int(m), int(e)
    return Fraction(m) * (Fraction(2) ** e)


def _to_acb(e):
    """A complex constant as an acb ball: rationals, ``I``, ``pi``, ``E``, sums, products and
    rational powers (the principal branch, as SymPy's ``Pow``); anything else a TypeError."""
    import flint

    if e.is_Rational:
        return flint.acb(flint.fmpq(int(e.p), int(e.q)))
    if e is sp.I:
        return flint.acb(0, 1)
    if e is sp.pi or e is sp.E:
        return flint.acb.pi() if e is sp.pi else flint.acb(1).exp()
    if isinstance(e, (sp.Add, sp.Mul)):
        acc = flint.acb(0 if isinstance(e, sp.Add) else 1)
        for a in e.args:
            acc = acc + _to_acb(a) if isinstance(e, sp.Add) else acc * _to_acb(a)
        return acc
    if isinstance(e, sp.Pow) and e.exp.is_Rational:
        b = _to_acb(e.base)
        return b ** int(e.exp) if e.exp.is_Integer else b ** flint.acb(flint.fmpq(int(e.exp.p), int(e.exp.q)))
    raise TypeError(f"no ball for {type(e).__name__}")


def certainly_nonreal(e, prec=128):
    """Is the constant ``e`` proved not real (its imaginary part's ball excludes 0)?  False
    where that is not shown (a ball that meets the real axis, or a term with no ball here)."""
    import flint

    old = flint.ctx.prec
    flint.ctx.prec = prec
    try:
        return not _to_acb(sp.sympify(e, strict=True)).imag.contains(0)
    except (TypeError, ValueError, ZeroDivisionError):
        return False
    finally:
        flint.ctx.prec = old
