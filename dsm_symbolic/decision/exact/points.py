"""An exact point where two real expressions with radicals differ, certified by arb balls.

Deciding ``a = b`` for sides with radicals symbolically (squaring, eliminating the radicals,
cancelling) can take minutes when the sides are not equal: the greatest common divisors of
the large polynomials the squares give are the slow step.  A false identity almost always
differs at the first rational point tried, and one point settles it, so
:func:`certified_difference_point` looks for one first, with few points (a true identity then
costs a few evaluations before its proof).

A point is a witness only when all of this holds, each step exact or rigorous:

* it is an exact rational point in the domain: each value has its symbol's declared sign
  (and integrality), and every assumption holds there, exactly or by a ball;
* each side, with the point substituted exactly, is evaluated by :func:`real_ball`, which
  accepts only a real constant that is defined there: no imaginary unit but inside a modulus
  ``|u + i v|`` (an acb ball, principal branches), a nonzero ball under
  every negative power, a ball ``> 0`` under every non-integer power (or an exact 0 under a
  positive one), a ball ``> 0`` under every ``log``, and only functions arb encloses;
* the two balls are disjoint (python-flint ``arb`` balls contain the exact values, so the
  values differ);
* the point is checked again, the same way, on the sides as the caller first had them
  (``recheck``), before it is returned.

Anything else is "no point", never a verdict.
"""

from __future__ import annotations

import random

import sympy as sp

from .intervals import _to_acb, to_arb

#: functions whose arb value is the real function's on the whole real line
_ENTIRE = {sp.exp: "exp", sp.sin: "sin", sp.cos: "cos", sp.atan: "atan"}


_FACTS = ("positive", "negative", "nonzero", "nonnegative", "nonpositive", "zero", "integer",
          "even", "odd")


def _fits(point):
    """Has every value each sign and integrality its symbol declares?"""
    return not any(getattr(sym, "is_" + f) is True and getattr(val, "is_" + f) is not True
                   for sym, val in point.items() for f in _FACTS)


def domain_ok(point, assumptions):
    """Does the exact ``point`` (symbol -> rational) satisfy the assumptions (each ``True``
    once substituted) and every symbol's declared sign and integrality?"""
    return all(a.subs(point) is sp.true for a in assumptions) and _fits(point)


def _certainly_holds(relation, point):
    """Is the assumption ``relation`` certainly true at the exact ``point``?  An inequality
    ``l > r`` (``>=``, ``<``, ``<=``) is decided on the exact difference ``l - r`` when it is
    rational, else on its ball (:func:`real_ball`, certified); any other relation by SymPy's
    substitution (``True`` or not)."""
    ops = {sp.StrictGreaterThan: lambda x: x > 0, sp.GreaterThan: lambda x: x >= 0,
           sp.StrictLessThan: lambda x: x < 0, sp.LessThan: lambda x: x <= 0}
    test = ops.get(type(relation))
    if test is None:
        return relation.subs(point) is sp.true
    diff = (relation.lhs - relation.rhs).xreplace(point)
    if diff.is_Rational:
        return bool(test(diff))
    ball = real_ball(diff)
    return ball is not None and bool(test(ball))


def certified_in_domain(point, assumptions):
    """:func:`domain_ok`, each assumption certified by :func:`_certainly_holds` (an arb ball
    where SymPy's substitution asks its assumptions system, which takes a tenth of a second on
    a relation with radicals or ``pi``)."""
    return _fits(point) and all(_certainly_holds(a, point) for a in assumptions)


def rational_points(syms, tries, seed=20261212, magnitudes=None):
    """``tries`` points ``{symbol: rational}`` of a fixed pseudo-random sequence (seeded, so
    runs repeat): small rationals, distinct per variable so that swapped variables are told
    apart, of the declared sign (a symbol of unknown sign gets either); ``magnitudes``: the
    absolute values to draw from instead."""
    rng = random.Random(seed)
    for _ in range(tries):
        point = {}
        for sym in syms:
            v = (rng.choice(magnitudes) if magnitudes else
                 sp.Rational(rng.randint(1, 60), rng.choice((1, 2, 3, 5, 7, 11, 13))))
            if sym.is_negative or (not sym.is_positive and rng.random() < 0.5):
                v = -v
            point[sym] = v
        yield point


def real_ball(e, prec=128):
    """An arb ball holding the real constant ``e``, or None if ``e`` is not shown to be a real
    number defined as written (see the module's list); never a ball for a complex value."""
    import flint

    old = flint.ctx.prec
    flint.ctx.prec = prec
    try:
        b = None if e.has(sp.zoo, sp.nan, sp.oo) else _ball(e)
    except (ValueError, TypeError, ZeroDivisionError):
        b = None
    finally:
        flint.ctx.prec = old
    return b if b is not None and b.is_finite() else None


def _ball(e):
    if e.is_Rational or e is sp.pi or e is sp.E:
        return to_arb(e)  # a rational exactly, the constants as balls
    if isinstance(e, (sp.Add, sp.Mul)):
        parts = [_ball(a) for a in e.args]
        if any(p is None for p in parts):
            return None
        acc = parts[0]
        for p in parts[1:]:
            acc = acc + p if isinstance(e, sp.Add) else acc * p
        return acc
    if isinstance(e, sp.Abs):
        if e.args[0].has(sp.I):  # the modulus of a complex constant, principal branches
            return abs(_to_acb(e.args[0]))
        b = _ball(e.args[0])
        return None if b is None else abs(b)
    if isinstance(e, sp.Pow):
        return _power(e)
    fn = _ENTIRE.get(type(e)) or ("log" if isinstance(e, sp.log) and len(e.args) == 1 else None)
    if fn is not None and len(e.args) == 1:
        b = _ball(e.args[0])
        if b is None or (fn == "log" and not b > 0):
            return None
        return getattr(b, fn)()
    return None


def _power(e):
    import flint

    b = _ball(e.base)
    if b is None or not e.exp.is_Rational:
        return None
    if e.exp.is_Integer:
        if e.exp < 0 and b.contains(0):
            return None  # a denominator not shown nonzero
        return b ** int(e.exp)
    if e.base == 0:
        return flint.arb(0) if e.exp > 0 else None
    if not b > 0:
        return None  # a root of a number not shown positive: complex, or odd roots of negatives
    return b ** flint.arb(flint.fmpq(int(e.exp.p), int(e.exp.q)))


def _differ_at(a, b, point):
    va, vb = real_ball(a.xreplace(point)), real_ball(b.xreplace(point))
    if va is None or vb is None:
        return False
    if not va.overlaps(vb):
        return True
    va, vb = real_ball(a.xreplace(point), 512), real_ball(b.xreplace(point), 512)
    return va is not None and vb is not None and not va.overlaps(vb)


def certified_difference_point(a, b, assumptions=(), *, evaluations=8, tries=64, recheck=None):
    """``{name: rational string}``: an exact point of the domain where the real values of
    ``a`` and ``b`` are both defined and differ (certified, see the module), or None.

    At most ``evaluations`` points of the domain are evaluated, among the first ``tries`` drawn
    (a point outside the assumptions costs a substitution only).  ``recheck``: the sides
    ``(a0, b0)`` as the caller first had them, before any rewriting; the point must show them
    different too."""
    syms = set(a.free_symbols | b.free_symbols)
    for x in assumptions:
        syms |= getattr(x, "free_symbols", set())
    syms = sorted(syms, key=lambda s: s.name)
    if not syms:
        return None
    done = 0
    for point in rational_points(syms, tries):
        if done >= evaluations:
            break
        if not certified_in_domain(point, assumptions):
            continue
        done += 1
        if _differ_at(a, b, point) and (recheck is None or _differ_at(*recheck, point)):
            return {s.name: str(v) for s, v in point.items()}
    return None
