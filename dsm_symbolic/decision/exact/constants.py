"""Relations between real constants that hold certified numbers, decided by their enclosures.

At a paper's example values a quantity defined as a root of an HB equation is a certified
number (:class:`~dsm_symbolic.decision.exact.certroot.CertifiedRoot`, ``CertifiedZero``): known
by arb balls as narrow as asked for, not a polynomial in the prover's variables.  A statement
with no free symbols that holds one (``Omega_h < Omega_0`` at the values, the two ends of a
``between``) is decided here, before the prover:

* each relation ``a R b`` by the sign of ``d = a - b``: ``d`` enclosed by arb at 128 bits, then
  at twice the precision up to 4096 bits; an enclosure that excludes 0 settles the sign;
* ``d = 0`` exactly when SymPy's canonical form of the sum is 0 (the same number on both
  sides), or when ``a`` and ``b`` are certified roots of polynomials with coefficients in
  ``Q[pi]`` that are the same root (:func:`same_root`);
* otherwise (the enclosures of ``a`` and ``b`` overlap at every precision tried, no equality
  shown) the statement is UNDECIDED, naming the two values.

The connectives (and, or, not, implies) combine the relations' truth values; an assumption
that is a relation of constants is decided the same way (one that fails leaves the statement
vacuous: UNDECIDED).
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp

PRECISIONS = (128, 256, 512, 1024, 2048, 4096)
_REL = {sp.StrictLessThan: lambda s: s < 0, sp.LessThan: lambda s: s <= 0,
        sp.StrictGreaterThan: lambda s: s > 0, sp.GreaterThan: lambda s: s >= 0,
        sp.Equality: lambda s: s == 0, sp.Unequality: lambda s: s != 0}


def certified_numbers(e):
    """The certified numbers (``CertifiedRoot``, ``CertifiedZero``) ``e`` holds."""
    from .certroot import _Certified

    if not isinstance(e, sp.Basic):
        return set()
    return {x for x in sp.preorder_traversal(e) if isinstance(x, _Certified)}


def applies(statement, assumptions=()):
    """Is this a statement for :func:`decide` (no free symbols, a certified number in it)?"""
    parts = [statement, *assumptions]
    if any(not isinstance(p, sp.Basic) or p.free_symbols for p in parts):
        return False
    return any(certified_numbers(p) for p in parts)


def certified_decimal(e, digits=6):
    """``e`` (a real constant) rounded to ``digits`` significant digits, as a string, where both
    ends of an arb enclosure round to it (so ``e`` does); fewer digits where they do not, and
    the enclosure ``[lo, hi]`` where not even one agrees."""
    from .intervals import enclose

    lo, hi = (Fraction(x) for x in enclose(e, prec=128))
    for n in range(digits, 0, -1):
        a, b = _rounded(lo, n), _rounded(hi, n)
        if a is not None and a == b:
            return a
    return f"[{float(lo):.{digits}g}, {float(hi):.{digits}g}]"


def _rounded(q, n):
    """``q`` (a Fraction) rounded to ``n`` significant digits, exactly, as a decimal string."""
    import math

    if q == 0:
        return "0"
    e = math.floor(math.log10(abs(float(q))))
    while abs(q) >= Fraction(10) ** (e + 1):  # the float's logarithm corrected exactly
        e += 1
    while abs(q) < Fraction(10) ** e:
        e -= 1
    places = n - 1 - e
    k = round(q * Fraction(10) ** places)
    if len(str(abs(k))) > n:  # 9.99... rounded up to 10.0: the exponent is one more
        places -= 1
        k = round(q * Fraction(10) ** places)
    if places <= 0:
        return str(k * 10 ** (-places))
    sign, digits = ("-" if k < 0 else ""), str(abs(k)).rjust(places + 1, "0")
    return f"{sign}{digits[:-places]}.{digits[-places:]}"


def sign_of(d):
    """``(sign, how)`` of the real constant ``d``: +1, -1, 0 (exactly zero) or None (open)."""
    import flint

    from .intervals import to_arb

    if d == 0:
        return 0, "the same number on both sides"
    zero = _zero_difference(d)
    if zero:
        return 0, zero
    for prec in PRECISIONS:
        try:
            with flint.ctx.workprec(prec):
                b = to_arb(d)
        except (ValueError, ArithmeticError, TypeError):
            return None, f"no enclosure of {sp.sstr(d)[:60]}"
        if b > 0:
            return 1, f"arb enclosure at {prec} bits"
        if b < 0:
            return -1, f"arb enclosure at {prec} bits"
    return None, f"the two values agree to {PRECISIONS[-1]} bits, equality not shown"


def _zero_difference(d):
    """A reason when ``d`` is ``a - b`` for two certified roots that are one root, else ''."""
    from .certroot import CertifiedRoot

    if not isinstance(d, sp.Add) or len(d.args) != 2:
        return ""
    a, b = d.args
    if isinstance(b, CertifiedRoot) and isinstance(-a, CertifiedRoot):
        a, b = b, a
    if not (isinstance(a, CertifiedRoot) and isinstance(-b, CertifiedRoot)):
        return ""
    return "the same root of a common factor of the two polynomials" if same_root(a, -b) else ""


def same_root(a, b):
    """Are the certified roots ``a`` and ``b`` one number, shown exactly?  Their polynomials
    ``p``, ``q`` (coefficients polynomials in ``pi`` over Q; ``pi`` transcendental, so identities
    in a symbol ``t`` for ``pi`` hold at ``pi`` and conversely) have ``g = gcd(p, q)``; a common
    root is a root of ``g``.  ``a`` is a root of ``g`` or of ``p/g`` (coprime, ``p`` squarefree):
    the factor whose enclosure at ``a``'s ball keeps 0 while the other's excludes it; then the
    real root of ``g`` whose ball alone meets ``a``'s (the roots of ``g`` are distinct).  True
    when ``a`` and ``b`` are the same root of ``g``; False when not shown."""
    t, x = sp.Dummy("t"), sp.Dummy("x", real=True)
    polys = []
    for r in (a, b):
        e = r.poly.xreplace({r.var: x, sp.pi: t})
        if e.free_symbols - {x, t} or e.atoms(sp.NumberSymbol, sp.Function):
            return False
        polys.append(sp.Poly(e, x, t, domain="QQ"))
    g = sp.gcd(*polys)
    if g.degree(x) < 1:
        return False
    roots = _roots_of_g(g, x, t)
    ka = _which_root(a, g, polys[0], roots, x, t)
    kb = _which_root(b, g, polys[1], roots, x, t)
    return ka is not None and ka == kb


def _roots_of_g(g, x, t):
    from .certroot import real_roots

    return real_roots(g.as_expr().xreplace({t: sp.pi}), x)


def _which_root(r, g, p, roots, x, t):
    """The index in ``roots`` (the real roots of ``g``) of the root ``r`` of ``p``, or None
    (``r`` a root of ``p/g``, or not settled)."""
    from .intervals import to_arb

    import flint

    h = sp.div(p, g)[0]
    gx, hx = (f.as_expr().xreplace({t: sp.pi}) for f in (g, h))
    for prec in PRECISIONS:
        ball = r.ball(prec)
        with flint.ctx.workprec(prec + 64):
            in_g = 0 in _at(gx, x, ball, to_arb)
            in_h = h.degree(x) >= 1 and 0 in _at(hx, x, ball, to_arb)
            if in_g and not in_h:
                meets = [k for k, s in enumerate(roots) if s.ball(prec).overlaps(ball)]
                if len(meets) == 1:
                    return meets[0]
            elif in_h and not in_g:
                return None
    return None


def _at(f, x, ball, to_arb):
    """``f`` (a polynomial in ``x`` with constant coefficients) enclosed on ``ball``."""
    import flint

    cs = [to_arb(c) for c in reversed(sp.Poly(f, x).all_coeffs())]
    return flint.arb_poly(cs)(ball)


def truth(b):
    """``(True | False | None, reasons)`` of a Boolean combination of relations of constants."""
    if b is sp.true or b is True:
        return True, []
    if b is sp.false or b is False:
        return False, []
    if type(b) in _REL:
        s, how = sign_of(b.lhs - b.rhs)
        return (None if s is None else _REL[type(b)](s)), [(b, s, how)]
    if isinstance(b, (sp.And, sp.Or, sp.Not, sp.Implies)):
        got = [truth(a) for a in b.args]
        vals, why = [v for v, _ in got], [w for _, ws in got for w in ws]
        if isinstance(b, sp.Not):
            return (None if vals[0] is None else not vals[0]), why
        if isinstance(b, sp.Implies):
            vals = [None if vals[0] is None else not vals[0], vals[1]]
        if isinstance(b, sp.And):
            return (False if False in vals else None if None in vals else True), why
        return (True if True in vals else None if None in vals else False), why
    return None, [(b, None, f"{type(b).__name__} is not a relation")]


def decide(statement, assumptions=()):
    """The Outcome of a statement of constants holding certified numbers (module docstring)."""
    from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED, Outcome

    cond, why_a = truth(sp.And(*assumptions)) if assumptions else (True, [])
    val, why = truth(statement)
    shown = "; ".join(_reason(r, s, how) for r, s, how in why)
    cert = {"relations": [{"relation": sp.sstr(r)[:200], "sign": s, "how": how} for r, s, how in why + why_a]}
    method = "arb enclosures of certified numbers"
    if cond is not True:
        return Outcome(UNDECIDED, method, None, statement, tuple(assumptions), certificate=cert,
                       why="the assumptions at these values are " + ("false: the statement holds only vacuously"
                                                                     if cond is False else "not settled"))
    verdict = VERIFIED if val is True else REFUTED if val is False else UNDECIDED
    return Outcome(verdict, method, None, statement, tuple(assumptions), certificate=cert, why=shown)


def _reason(rel, s, how):
    """``0.37513 < 0.47804 (arb enclosure at 128 bits)``: the relation as it is."""
    if not hasattr(rel, "lhs"):
        return f"{sp.sstr(rel)[:60]} ({how})"
    a, b = (certified_decimal(x) if x.is_number and not x.is_Rational else sp.sstr(x)[:40]
            for x in (rel.lhs, rel.rhs))
    op = {1: ">", -1: "<", 0: "=", None: "vs"}[s]
    return f"{a} {op} {b} ({how})"
