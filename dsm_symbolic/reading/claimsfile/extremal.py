"""The printed value of a minimum or a maximum over one variable: its attainment and its true value.

``min f = p`` over ``x`` says two things: ``f >= p`` on the domain (the bound, decided by the
caller) and some point of the domain attains ``p``.  This module decides the second half, and
the claim whole where the true extremum is shown.  A point where ``f = p`` in closed form, real
and inside the domain, makes the claim VERIFIED once the bound holds; otherwise the true
extremum is derived where it can be shown: the stationary points of ``f`` (the roots of the
numerator of ``f'``, exact), kept only when certified real and inside the domain for every
value of the parameters the assumptions allow, and a proof that one of them is the global
extremum (``f - f(x0)`` a product of real squares and factors of one sign, or
``f - f(x0) >= 0`` proved by the prover).  The printed value is then compared with the true one
as a function of the parameters: equal identically, VERIFIED; a certified point of the
parameters where they differ (or a strict gap everywhere), REFUTED, naming the true value and
its argument.  Shown by squares, this needs no bound and runs before it.  A bound that no point
attains (``f > p`` on the whole domain, as ``1/x > 0`` on ``x > 0``) is REFUTED too: the kind's
``min`` and ``max`` are attained values, not an infimum or a supremum.  Anything else stays
UNDECIDED with the reason.
"""

from __future__ import annotations

import sympy as sp

from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED, Outcome

MAX_POINTS = 8


def domain_at(x, r, A):
    """The conditions ``x = r`` must meet: the assumptions at ``r`` and the declaration of ``x``
    (``r > 0`` for a positive ``x``)."""
    decl = [c for c in (sp.Gt(r, 0) if x.is_positive else None, sp.Lt(r, 0) if x.is_negative else None,
                        sp.Ge(r, 0) if x.is_nonnegative else None, sp.Le(r, 0) if x.is_nonpositive else None)
            if c is not None]
    return [a.xreplace({x: r}) for a in A] + decl


def parameters(x, A):
    """The assumptions not about ``x``: hypotheses on the parameters."""
    return [a for a in A if x not in a.free_symbols]


def real(e, params):
    """True if ``e`` is real for every value of the parameters the assumptions allow: real
    symbols, real numbers and functions of them SymPy knows real (``\\Gamma(5/4)``), sums,
    products, integer powers, and roots whose base is shown ``>= 0`` (by its sign, or by the
    prover under ``params``).  False means only "not shown"."""
    from ...decision.exact.decide import holds

    if not isinstance(e, sp.Expr) or e.has(sp.I, sp.zoo, sp.nan, sp.oo):
        return False
    if any(s.is_real is not True for s in e.free_symbols):
        return False
    for fn in e.atoms(sp.Function):
        if fn.is_real is not True:
            return False
    for pw in e.atoms(sp.Pow):
        if not pw.exp.is_Rational:
            return False
        if pw.exp.is_Integer or pw.base.is_nonnegative:
            continue
        if holds(pw.base >= 0, params).verdict is not VERIFIED:
            return False
    return True


def inside(x, r, A):
    """Is ``x = r`` a real point of the domain for every allowed value of the parameters?"""
    from ...decision.exact.decide import holds

    params = parameters(x, A)
    if not real(r, params):
        return False
    dom = domain_at(x, r, A)
    if any(d is sp.false for d in dom):
        return False
    dom = [d for d in dom if d is not sp.true]
    return not dom or holds(sp.And(*dom), params).verdict is VERIFIED


def stationary_points(f, x):
    """The real closed-form roots of the numerator of ``f'`` (at most :data:`MAX_POINTS`)."""
    num = sp.fraction(sp.together(sp.diff(f, x)))[0]
    try:
        poly = sp.Poly(num, x)
        found = list(sp.roots(poly)) if poly.degree() > 0 else None
    except (sp.PolynomialError, NotImplementedError, ValueError, TypeError):
        found = None
    if found is None:
        try:
            found = sp.solve(sp.Eq(num, 0), x)
        except (NotImplementedError, ValueError, TypeError):
            return []
    return [r for r in found if not r.has(sp.I) and r.is_real is not False][:MAX_POINTS]


def _indeterminate_roots(e, x):
    """``e`` with each positive base under a root (a positive symbol other than ``x``, ``\\pi``,
    a positive constant other than a rational number, whose every occurrence, in exponents
    too, would be replaced) written ``y^d`` for a new positive ``y`` (``d`` the roots' common
    order), and the map back ``y -> base^(1/d)``.  An identity there holds at the true values."""
    orders = {}
    for pw in e.atoms(sp.Pow):
        b = pw.base
        if pw.exp.is_Rational and not pw.exp.is_Integer and x not in b.free_symbols \
                and (b.is_Symbol or (b.is_number and not b.is_Rational)) and b.is_positive:
            orders[b] = sp.ilcm(orders.get(b, 1), pw.exp.q)
    ys = {b: sp.Dummy(f"r{k}", positive=True) for k, b in enumerate(orders)}
    return e.xreplace({b: ys[b] ** d for b, d in orders.items()}), \
        {y: b ** sp.Rational(1, orders[b]) for b, y in ys.items()}


def nonnegative_by_squares(g, x, A):
    """Is ``g >= 0`` wherever defined on the domain, shown exactly: ``g`` factored (roots of
    the parameters as indeterminates) is a constant times real squares times factors whose
    product is shown ``>= 0`` (by its sign, or by the prover under ``A``)?"""
    from ...decision.exact.decide import holds

    params = parameters(x, A)
    h, back = _indeterminate_roots(g, x)
    num, den = sp.fraction(sp.together(h))
    try:
        (cn, fn), (cd, fd) = sp.factor_list(num), sp.factor_list(den)
    except (sp.PolynomialError, NotImplementedError, ValueError, TypeError):
        return False
    rest = [cn / cd]
    for q, e in fn + fd:
        if e % 2:
            rest.append(q ** e)
        elif not real(q, params):
            return False
    odd = sp.Mul(*rest)
    if odd.is_nonnegative:
        return True
    odd = odd.xreplace(back)
    return real(odd, params) and holds(odd >= 0, A).verdict is VERIFIED


def nonnegative_through_radical(g, x, A):
    """Is ``g >= 0`` on the domain shown by squares in its one radical ``r = sqrt(a x^k + b)``
    (``k`` 1 or 2, ``a != 0`` and ``b`` free of ``x``)?  Where ``g`` holds ``x`` only through ``r`` and
    ``x^k = (r^2 - b)/a``, ``g(x) = G(r)`` at the real ``r >= 0`` of each point, so ``G >= 0``
    wherever defined for every ``r >= 0`` (:func:`nonnegative_by_squares`) gives ``g >= 0``:
    ``2/h - 4 sqrt(x^2 - h^2)/x^2`` is ``2 (r - h)^2/(h (r^2 + h^2))``."""
    rads = [pw for pw in g.atoms(sp.Pow) if pw.exp == sp.Rational(1, 2) and pw.base.has(x)]
    if len(rads) != 1 or any(pw.base.has(x) and pw.exp.is_Integer is False and pw != rads[0]
                             for pw in g.atoms(sp.Pow)):
        return False
    q = sp.Poly(rads[0].base, x) if rads[0].base.is_polynomial(x) else None
    if q is None or q.degree() not in (1, 2) or any(m[0] not in (0, q.degree()) for m in q.monoms()):
        return False
    k, a, b = q.degree(), q.coeff_monomial(x ** q.degree()), q.coeff_monomial(1)
    r = sp.Dummy("r", nonnegative=True)
    num, den = sp.fraction(sp.together(g.xreplace({rads[0]: r})))
    parts = []
    for e in (num, den):
        try:
            poly = sp.Poly(e, x)
        except sp.PolynomialError:  # x inside a function
            return False
        if any(m[0] % k for m in poly.monoms()):
            return False
        parts.append(sum(c * ((r ** 2 - b) / a) ** (m[0] // k) for m, c in poly.terms()))
    G = sp.cancel(parts[0] / parts[1])
    return not G.has(x) and nonnegative_by_squares(G, r, parameters(x, A))


def global_extremum(f, x, A, sgn, prover=True):
    """``(m, x0, how, certificate)``: the minimum (``sgn = 1``) or maximum of ``f`` over ``x``,
    ``m = f(x0)`` at a stationary point ``x0`` certified inside the domain, with
    ``sgn (f - m) >= 0`` shown on the whole domain (by squares; by the prover too when
    ``prover``); or None."""
    from ...decision.exact.decide import holds

    for r in stationary_points(f, x):
        if not inside(x, r, A):
            continue
        m = f.xreplace({x: r})
        if m.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
            continue
        if nonnegative_by_squares(sgn * (f - m), x, A):
            return m, r, "exact: f - f(x0) factors into real squares", None
        if nonnegative_through_radical(sgn * (f - m), x, A):
            return m, r, "exact: f - f(x0) in its radical r factors into real squares", None
        bound = holds(sgn * (f - m) >= 0, A) if prover else None
        if bound is not None and bound.verdict is VERIFIED:
            return m, r, bound.method, bound.certificate
    return None


class Spelling:
    """How the paper writes what a decision names: ``printed``, the claim's value as printed
    (in the paper's symbols), and ``constants``, the paper's named positive constants
    (``{\\gamma: 2\\Gamma(5/4)/(\\sqrt\\pi\\Gamma(7/4))}``)."""

    POWERS = (1, -1, sp.Rational(1, 2), -sp.Rational(1, 2), 2, -2)

    def __init__(self, printed=None, constants=None):
        self.printed = printed
        self.constants = {k: v for k, v in (constants or {}).items() if v.is_positive}

    def value(self, m, p):
        """The true value ``m`` as it is best read: ``k`` times the printed form when ``m = k p``
        with ``k`` a rational number, else ``m`` simplified, in the paper's constants."""
        from .mathtext import lowest_with_radicals

        try:
            k = lowest_with_radicals(sp.powsimp(m / p)) if p != 0 else None
        except (ValueError, TypeError, ZeroDivisionError):
            k = None
        if k is not None and k.is_Rational and k != 0 and self.printed is not None:
            return k * self.printed
        return self.plain(m)

    def plain(self, m):
        """``m`` simplified, in the paper's constants."""
        return min((self.point(c) for c in (sp.simplify(m), sp.factor(m), m)), key=sp.count_ops)

    def point(self, e):
        """``e`` with a power of one of the paper's constants taken out, when what is left
        holds none of its numbers (``\\Gamma(5/4)``, ``\\pi``): ``2\\sqrt{W}/\\sqrt{\\pi\\gamma}``.  Only
        for ``e`` of positive symbols and roots of positive bases, where splitting and joining
        powers is an identity."""
        if not all(s.is_positive for s in e.free_symbols) or any(
                pw.base.is_positive is not True for pw in e.atoms(sp.Pow) if not pw.exp.is_Integer):
            return e
        for k, v in self.constants.items():
            atoms = v.atoms(sp.Function) or v.atoms(sp.NumberSymbol)
            for n in self.POWERS:
                q = sp.expand_power_base(sp.powsimp(sp.expand_power_base(e / v**n, force=True),
                                                    force=True), force=True)
                if not (q.atoms(sp.Function, sp.NumberSymbol) & atoms) and e.has(*atoms):
                    return q * k**n
        return e


def attained_value(f, p, x, A, find, bound, spelling=None):
    """The claim ``find = p`` (``min`` or ``max``) of ``f`` over ``x`` once ``bound`` (the
    VERIFIED outcome of ``f >= p``, or ``<=``) holds: VERIFIED when a point of the domain attains
    ``p``, REFUTED with the true value and its argument, or when no point attains ``p``;
    UNDECIDED otherwise.  ``spelling``: how the paper writes the values (:class:`Spelling`)."""
    sgn = 1 if find == "min" else -1
    for r in _solutions(f, p, x):
        if inside(x, r, A):
            return Outcome(VERIFIED, bound.method + "; attained (exact root)", p, f, tuple(A),
                           why=f"{find} {p} attained at {x} = {r}", certificate=bound.certificate)
    true = global_extremum(f, x, A, sgn)
    if true is not None:
        return _against_true(f, p, x, A, find, true, spelling or Spelling(p), bound)
    return _never_attained(f, p, x, A, find, bound)


def by_stationary_point(f, p, x, A, find, spelling=None):
    """The claim ``find = p`` decided before its bound when the true extremum is shown exactly
    (a stationary point in the domain, ``f - f(x0)`` real squares): VERIFIED or REFUTED, or None
    (not shown, or the comparison with ``p`` open: the bound decides then)."""
    true = global_extremum(f, x, A, 1 if find == "min" else -1, prover=False)
    if true is None:
        return None
    out = _against_true(f, p, x, A, find, true, spelling or Spelling(p))
    return None if out.verdict is UNDECIDED else out


def _solutions(f, p, x):
    try:
        return [r for r in sp.solve(sp.Eq(f, p), x) if r.is_real is not False][:MAX_POINTS]
    except (NotImplementedError, ValueError, TypeError):
        return []


def _against_true(f, p, x, A, find, true, spelling, bound=None):
    """The printed ``p`` against the true extremum ``m = f(r)``, shown global by ``how``
    (``bound``: the outcome of the bound, when it was decided first)."""
    from ...decision.exact.decide import holds

    m, r, how, cert = true
    method = bound.method + "; " if bound is not None else ""
    lead = f"{p} is a bound but not the {find}" if bound is not None else f"{p} is not the {find}"
    cert = cert or (bound.certificate if bound is not None else None)
    shown, at = spelling.value(m, p), spelling.point(r)
    where = f"attained at {x} = {at} (a stationary point in the domain; global: {how})"
    same = _compare(p, m, parameters(x, A))
    if same.verdict is VERIFIED:
        return Outcome(VERIFIED, f"{method}attained at the stationary point ({how})", p, f, tuple(A),
                       why=f"{find} {p} {where}", certificate=cert)
    extra = {"true_value": sp.sstr(shown), "argument": {x.name: sp.sstr(at)}}
    if same.verdict is REFUTED:
        return Outcome(REFUTED, f"{method}the true {find} differs ({how})", p, m, tuple(A),
                       counterexample=same.counterexample, corrected=m, certificate=cert, extra=extra,
                       why=f"{lead}: the {find} is {shown}, {where}; they differ {_where(same)}")
    gap = holds(sgn_gap(find, m, p) > 0, A)
    if gap.verdict is VERIFIED:
        return Outcome(REFUTED, f"{method}the true {find} differs ({how})", p, m, tuple(A),
                       corrected=m, certificate=cert, extra=extra,
                       why=f"{lead}: the {find} is {shown}, {where} "
                           f"(and {sgn_gap(find, m, p)} > 0 on the domain)")
    return Outcome(UNDECIDED, method + how, p, f, tuple(A), extra=extra,
                   why=f"the {find} is {shown}, {where}, and whether it differs "
                       f"from {p} was not decided: " + (same.why or gap.why or ""))


def sgn_gap(find, m, p):
    """How far the true extremum ``m`` is from the printed bound ``p``, positive when apart."""
    return m - p if find == "min" else p - m


def _compare(a, b, params):
    """``a == b`` decided as an identity of the parameters, a REFUTED one with a point where
    they differ whenever one is found (the point is checked by a second reading)."""
    from ...decision.exact.decide import equal, find_difference_point

    out = equal(a, b, params)
    if out.verdict is REFUTED and not out.counterexample:
        out.counterexample = find_difference_point(a, b, params)
    return out


def _where(refuted):
    """Where the REFUTED outcome of an identity shows its sides apart."""
    if refuted.counterexample:
        return "at " + ", ".join(f"{k} = {v}" for k, v in sorted(refuted.counterexample.items()))
    return f"({(refuted.why or refuted.method)[:80]})"


def _never_attained(f, p, x, A, find, bound):
    """REFUTED when ``f`` is strictly beyond ``p`` on the whole domain (no point attains it);
    else UNDECIDED: the bound holds, the value is not shown."""
    from ...decision.exact.decide import holds

    sgn = 1 if find == "min" else -1
    strict = holds(sgn * (f - p) > 0, A)
    if strict.verdict is VERIFIED:
        return Outcome(REFUTED, f"{bound.method}; never attained ({strict.method})", p, f, tuple(A),
                       certificate=strict.certificate,
                       why=f"{p} is a strict bound: {sp.sstr(f)[:50]} {'>' if sgn > 0 else '<'} {p} at "
                           f"every point of the domain, so no point attains it (a {find} is attained; "
                           f"{p} may be the {'infimum' if sgn > 0 else 'supremum'})")
    return Outcome(UNDECIDED, bound.method, p, f, tuple(A),
                   why=f"bound {p} holds but no point of the domain attaining it was found, and no "
                       f"stationary point in the domain was shown to be the global {find}")


def point_against_true(f, p, x, A, find, spelling=None):
    """The claim that ``x = p`` is an ``argmin`` (``argmax``) of ``f``, decided against the true
    extremum when it is shown exactly: REFUTED where ``f(p)`` differs from it at a certified
    point of the parameters (``p`` then misses the extremum there); None otherwise."""
    true = global_extremum(f, x, A, 1 if find == "argmin" else -1, prover=False)
    if true is None:
        return None
    m, r, how, _ = true
    at_p = f.xreplace({x: p})
    same = _compare(at_p, m, parameters(x, A))
    if same.verdict is not REFUTED:
        return None
    what, spelling = find[3:], spelling or Spelling()
    shown, at = spelling.plain(m), spelling.point(r)
    return Outcome(REFUTED, f"the true {what} differs ({how})", p, r, tuple(A),
                   counterexample=same.counterexample, corrected=r,
                   extra={"true_value": sp.sstr(shown), "argument": {x.name: sp.sstr(at)}},
                   why=f"{x} = {p} is not the {find}: the {what} is {shown}, attained at "
                       f"{x} = {at} (global: {how}), and f({p}) = {sp.sstr(at_p)[:60]} differs from it "
                       f"{_where(same)}")
