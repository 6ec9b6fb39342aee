"""A printed frequency equation that holds an arc tangent: one branch of the loop's.

A delay's frequency equation ``E(w) = 0`` is transcendental (``k cos(w theta) - T w k sin(w
theta) = 0`` for ``k e^{-theta s}/(s (T s + 1))``), and a paper often prints one branch of it as a
phase condition, ``theta w + arctan(T w) = pi/2`` (the first crossing of the negative real
axis).  There no parameter is linear in the printed equation (``T`` is inside the arc tangent),
so the comparison of :func:`.loopkinds._frequency_equation_claim` (both solved for a parameter)
does not apply as printed.  Since ``arctan`` is a bijection of the line onto ``(-pi/2, pi/2)``,

    c arctan(u) + R = 0      iff      u = tan(g)  and  -pi/2 < g < pi/2,      g = -R/c,

(``c`` a nonzero number, ``R`` free of arc tangents), so the printed equation is the equation
``u = tan(g)`` on the *region* ``-pi/2 < g < pi/2``.  Then, with ``q`` a parameter that both
``u - tan(g)`` and ``E`` hold linearly, ``q = q_p`` and ``q = q_d``:

* VERIFIED when ``q_p = q_d`` identically (in the exponentials) and every balance condition of
  the kind (``Re G_sw > 0``, at ``q = q_d``) is shown to hold on the region: each factor of its
  left side positive by the declarations or a sine or cosine whose argument the region confines
  to an interval where it has one sign (the argument affine in ``g`` with number coefficients).
  The printed roots are then exactly the HB frequencies in the region (``0 < theta w < pi``: the
  first crossing); those outside it, the later crossings, are not its roots, as the paper says;
* REFUTED at a certified point of rational values where the printed equation holds (the region
  and ``q = q_p`` in ``q``'s declared domain, and the claim's assumptions) but ``E`` does not, or
  a balance condition fails: that ``w`` is a root of the printed equation of the loop with
  ``q = q_p`` and no HB frequency of it (``theta w + arctan(T w) = pi``: ``T w = -tan(theta
  w)``, never ``cot(theta w)``; ``= 3 pi/2``: ``T w = cot(theta w)`` in a third quadrant, where the
  relay does not balance);
* otherwise UNDECIDED, naming the region.
"""

from __future__ import annotations

import itertools

import sympy as sp

from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED, Outcome
from ...decision.exact.ratfunc import numer_denom

_VALUES = tuple(sp.Rational(n, d) for n, d in ((1, 1), (1, 2), (2, 1), (3, 2), (3, 1), (1, 4), (5, 2), (4, 1), (3, 4)))


def invert_arctan(P):
    """``(u, g)`` when ``P = c arctan(u) + R`` with one arc tangent, ``c`` a nonzero number and
    ``R`` free of arc tangents (``P = 0`` iff ``u = tan(g)``, ``-pi/2 < g < pi/2``), else None."""
    atans = P.atoms(sp.atan)
    if len(atans) != 1:
        return None
    t = next(iter(atans))
    z = sp.Dummy("z")
    Pz = sp.expand(P.xreplace({t: z}))
    c = sp.diff(Pz, z)
    R = Pz.xreplace({z: 0})
    if not c.is_number or c.is_zero is not False or R.has(sp.atan) or sp.diff(c, z) != 0:
        return None
    return t.args[0], -R / c


def region(g):
    """The region of the inverted equation: ``-pi/2 < g < pi/2`` as two relations."""
    return (sp.StrictLessThan(-sp.pi / 2, g, evaluate=False), sp.StrictLessThan(g, sp.pi / 2, evaluate=False))


def _trig_sign(f, g, w):
    """+1 or -1 when the sine or cosine ``f`` has one sign on the region of ``g``; 0 otherwise.
    Its argument must be ``alpha g + beta`` (numbers): then it lies in an open interval whose
    ends are rational multiples of ``pi``, and the sine has the sign ``(-1)^k`` on ``(k pi,
    (k+1) pi)``."""
    if not isinstance(f, (sp.sin, sp.cos)) or not g.has(w):
        return 0
    arg = f.args[0] + (sp.pi / 2 if isinstance(f, sp.cos) else 0)  # cos(x) = sin(x + pi/2)
    alpha = sp.cancel(sp.diff(arg, w) / sp.diff(g, w))
    beta = sp.expand(arg - alpha * g)
    if not (alpha.is_number and beta.is_number and alpha != 0):
        return 0
    ends = [sp.expand((alpha * e + beta) / sp.pi) for e in (-sp.pi / 2, sp.pi / 2)]  # exact, never rounded
    if not all(e.is_Rational for e in ends):
        return 0
    ends.sort()
    k = sp.floor(ends[0])
    return (1 if k % 2 == 0 else -1) if ends[1] <= k + 1 else 0


def positive_on_region(cond, g, w):
    """Is the balance condition ``lhs > 0`` (or ``>= 0``) shown to hold on the region of ``g``?
    Each factor of ``lhs`` (a power of it, numerator or denominator) nonzero: an even power
    then positive; an odd one of a sign the declarations give, or a sine or cosine of one sign
    there (:func:`_trig_sign`); the product of the signs positive."""
    if not isinstance(cond, (sp.StrictGreaterThan, sp.GreaterThan)) or cond.rhs != 0:
        return False
    num, den = sp.fraction(sp.together(cond.lhs))
    sign = 1
    for f, k in (x.as_base_exp() for x in sp.Mul.make_args(num) + sp.Mul.make_args(den)):
        if not k.is_Integer:
            return False
        s = 1 if f.is_positive else -1 if f.is_negative else _trig_sign(f, g, w)
        if s == 0 and not (k % 2 == 0 and f.is_real and f.is_zero is False):
            return False
        sign *= s if k % 2 else 1
    return sign > 0


def _ball_sign(e):
    """+1, -1 or 0 (not certain) of a real constant; ``tan`` and ``cot`` as quotients of the
    entire ``sin`` and ``cos`` (a ball of a denominator holding 0 gives no sign)."""
    from ...decision.exact.points import real_ball

    e = e.replace(sp.tan, lambda x: sp.sin(x) / sp.cos(x)).replace(sp.cot, lambda x: sp.cos(x) / sp.sin(x))
    b = real_ball(e)
    return 0 if b is None else 1 if b > 0 else -1 if b < 0 else 0


def _refuting_point(qp, extra, g, derived, par, A, w, balance):
    """``(point, q, reason)``: a point of rational values (``w`` among them) where the printed
    equation holds with ``par = q = qp`` (region, ``extra``: ``par``'s declared sign, and ``A``
    certified) and either the derived frequency equation is certified nonzero or a balance
    condition (``balance``, before elimination) certified false; ``None`` when none of the few
    tried is."""
    from .compiled import brief

    syms = sorted((qp.free_symbols | g.free_symbols | derived.free_symbols) - {par}, key=lambda x: x.name)
    if len(syms) > 4:
        return None
    choices = [_VALUES if x.is_positive else _VALUES + tuple(-v for v in _VALUES) for x in syms]
    rels = [r for r in tuple(A) + tuple(extra) + region(g) if isinstance(r, sp.core.relational.Relational)]
    for vals in itertools.product(*choices):
        point = dict(zip(syms, vals))
        if not all(_ball_sign((r.lhs - r.rhs).xreplace(point)) in _OK[type(r)] for r in rels):
            continue
        q = qp.xreplace(point)
        at = {**point, par: q}
        if _ball_sign(derived.xreplace(at)) != 0:
            return point, q, f"the loop's frequency equation {brief(derived, 70)} = 0 does not"
        for cond in balance:
            if _ball_sign((cond.lhs - cond.rhs).xreplace(at)) in _FAILS.get(type(cond), ()):
                return point, q, f"the loop does not balance there ({brief(cond, 80)} fails)"
    return None


_FAILS = {sp.StrictGreaterThan: (-1,), sp.GreaterThan: (-1,), sp.StrictLessThan: (1,), sp.LessThan: (1,)}


_OK = {sp.StrictGreaterThan: (1,), sp.GreaterThan: (1,), sp.StrictLessThan: (-1,), sp.LessThan: (-1,)}


def decide_inverted(P, derived, pm, wsym, A, where):
    """The claim's outcome for the printed ``P = 0`` with one arc tangent (module docstring), or
    ``None`` when ``P`` is not of that form or no parameter is linear in both."""
    from ...decision.exact.decide import equal
    from . import loops as L
    from .hbvariety import conditions_at, linear_parameters

    inv = invert_arctan(sp.expand(P))
    if inv is None:  # several arc tangents: the loop's phase (below)
        return decide_phase_sum(sp.expand(P), derived, pm, wsym, A)
    u, g = inv
    printed = sp.expand(numer_denom(sp.together(u - sp.tan(g)))[0])
    mine = {par: (val, extra) for par, val, extra in linear_parameters(printed, wsym)}
    for par, qd, _ in linear_parameters(derived, wsym):
        if par not in mine:
            continue
        qp, extra = mine[par]
        shown = f"-pi/2 < {sp.sstr(g)[:50]} < pi/2"
        same = equal(qp, qd, tuple(A) + region(g), why=f"solved for {par}")
        conds = conditions_at(pm, wsym, par, qd)
        if same.verdict is VERIFIED and conds is not None and all(positive_on_region(c, g, wsym) for c in conds):
            return Outcome(VERIFIED, same.method + "; balance conditions signed on the arc tangent's range",
                           qp, qd, tuple(A) + region(g), why=(
                f"arctan inverted on its range ({shown}): the printed and the derived frequency equations "
                f"give the same {par} there, and every balance condition holds there: the printed roots "
                "are the HB frequencies of that branch"))
        found = _refuting_point(qp, extra, g, derived, par, A, wsym, L.balance_conditions(pm, wsym))
        if found is not None:
            point, q, fails = found
            at = ", ".join(f"{x} = {v}" for x, v in point.items())
            return Outcome(REFUTED, "arb balls at a rational point", qp, qd, tuple(A) + region(g),
                           counterexample={x.name: str(v) for x, v in point.items()}, why=(
                f"at {at} and {par} = {sp.sstr(q)[:40]} the printed equation holds ({shown}) but "
                f"{fails}: a root of the printed equation that is no HB frequency"))
        return Outcome(UNDECIDED, "arctan inverted on its range", qp, qd, tuple(A) + region(g), why=(
            f"on the arc tangent's range ({shown}) the printed {par} = {sp.sstr(qp)[:50]} is not shown "
            f"equal to the derived {sp.sstr(qd)[:50]} with every balance condition holding, and no "
            "point refutes it"))
    return None


# ------------------------------------------------------- a sum of arc tangents: the loop's phase
#
# A phase condition with two lags or more, ``theta w + arctan(T1 w) + arctan(T2 w) = pi/2``,
# holds several arc tangents: the single inversion above does not apply, and the tangent of the
# sum (``(a + b)/(1 - a b)``) changes branch where ``a b = 1``.  The loop's phase avoids both:
# ``arg(beta + i alpha w) = arctan(alpha w/beta)`` exactly for ``beta > 0`` (the point lies in the
# right half plane), ``+ pi`` for ``beta < 0``, so a loop whose factors are linear in ``s`` with
# signed constant terms has the argument ``Phi(w)`` of ``G_sw(i w)`` (mod ``2 pi``) as a finite sum.
# A relay (``N(a) = 4M/(pi a)``, real, positive, onto ``(0, oo)``) balances at ``w > 0`` iff
# ``G_sw(i w) > 0``, that is iff ``Phi(w)`` is a multiple of ``2 pi``.

_RELAYS = ("relay",)  # kinds whose describing function is 4M/(pi a): every G_sw(i w) > 0 balances
_GRID = tuple(sp.Rational(n, d) for n, d in ((1, 64), (1, 32), (1, 16), (1, 8), (1, 4), (1, 2), (1, 1),
                                             (2, 1), (4, 1), (8, 1), (16, 1), (32, 1), (64, 1)))


def _factor_phase(f, s, w):
    """An argument of the factor ``f`` at ``s = i w`` (``w > 0``) from the declarations, or None:
    ``0`` or ``pi`` for a signed constant, ``arctan(alpha w/beta)`` (``+ pi`` for ``beta < 0``) for
    ``alpha s + beta`` with ``beta`` signed, ``pi/2`` or ``-pi/2`` for ``alpha s``."""
    if not f.has(s):
        return 0 if f.is_positive else sp.pi if f.is_negative else None
    poly = sp.Poly(f, s)
    if poly.degree() != 1:
        return None
    alpha, beta = poly.all_coeffs()
    if not alpha.is_real or alpha.is_zero is not False:
        return None
    if beta.is_zero:
        return sp.pi / 2 if alpha.is_positive else -sp.pi / 2 if alpha.is_negative else None
    base = sp.atan(sp.cancel(alpha * w / beta))
    return base if beta.is_positive else base + sp.pi if beta.is_negative else None


def loop_phase(pm, w):
    """``Phi(w)``: an argument of ``G_sw(i w)`` for every ``w > 0`` (mod ``2 pi``), the delay's
    ``-theta w`` and the sum of the factors' (:func:`_factor_phase`); None when a factor of the
    rational part is of degree two or more in ``s`` or its sign is not declared."""
    from . import loops as L

    s = L._laplace(pm)
    num, den = sp.fraction(sp.factor(sp.together(L.transfer_function(pm))))
    phase = -w * pm.delay if pm.delay is not None else sp.Integer(0)
    for part, sign in ((num, 1), (den, -1)):
        coeff, factors = sp.factor_list(part)
        for f, k in [(coeff, 1)] + factors:
            arg = _factor_phase(f, s, w)
            if arg is None:
                return None
            phase += sign * k * arg
    return sp.expand(phase)


def phase_multiple(P, phase):
    """``(c, m)`` with ``P = c (phase - 2 pi m)`` identically, ``c`` a nonzero number and ``m`` a
    rational number, or None."""
    atans = sorted(phase.atoms(sp.atan), key=sp.default_sort_key)
    if not atans:
        return None
    z = sp.Dummy("z")
    P = sp.expand(P)
    c = sp.diff(P.xreplace({atans[0]: z}), z) / sp.diff(phase.xreplace({atans[0]: z}), z)
    if not c.is_number or c.is_zero is not False:
        return None
    D = sp.expand(P - c * phase)
    m = sp.expand(-D / (2 * sp.pi * c)) if D.is_number else None
    return (c, m) if m is not None and m.is_Rational else None


def _interval_ball(e, w, ball):
    """An arb ball holding ``e`` for every ``w`` in ``ball`` (``e`` built from rationals, ``pi``,
    ``w``, sums, products, integer powers, sin, cos, arctan), or None."""
    import flint

    if e == w:
        return ball
    if e.is_Rational or e is sp.pi:
        from ...decision.exact.intervals import to_arb
        return to_arb(e)
    parts = [_interval_ball(a, w, ball) for a in e.args]
    if any(p is None for p in parts):
        return None
    if isinstance(e, sp.Add):
        return sum(parts[1:], parts[0])
    if isinstance(e, sp.Mul):
        acc = parts[0]
        for p in parts[1:]:
            acc *= p
        return acc
    if isinstance(e, sp.Pow) and e.exp.is_Integer and (e.exp > 0 or not parts[0].contains(0)):
        return parts[0] ** int(e.exp)
    fn = {sp.sin: "sin", sp.cos: "cos", sp.atan: "atan"}.get(type(e))
    return getattr(parts[0], fn)() if fn and isinstance(parts[0], flint.arb) else None


def _polynomial_parts(P, w):
    """Is ``P`` a polynomial in ``w`` with arc tangents of polynomials in ``w`` (so continuous in
    ``w``, the intermediate value theorem applies)?"""
    def poly(e):
        try:
            sp.Poly(e, w)
        except sp.PolynomialError:
            return False
        return True

    atans = P.atoms(sp.atan)
    return all(poly(t.args[0]) for t in atans) and poly(P.xreplace({t: 0 for t in atans}))


def _bracket(Pp, w):
    """``(a, b)``, rationals at which ``Pp`` (of ``w`` only) has certified opposite signs, narrowed
    by bisection; None when the grid shows no change of sign."""
    signs = [(x, _ball_sign(Pp.xreplace({w: x}))) for x in _GRID]
    for (a, sa), (b, sb) in zip(signs, signs[1:]):
        if sa * sb < 0:
            for _ in range(48):
                mid = (a + b) / 2
                sm = _ball_sign(Pp.xreplace({w: mid}))
                if sm == 0:
                    break
                a, b = (mid, b) if sm == sa else (a, mid)
            return a, b
    return None


def _printed_root(P, derived, w, A, loop_checked):
    """``(point, a, b)``: rational parameters (declared signs and ``A`` certified) at which the
    printed ``P`` has a root in ``[a, b]`` (a change of sign), and, unless ``loop_checked`` (each
    root is then known to be no HB frequency), the loop's frequency equation is certified nonzero
    on all of ``[a, b]``; None when none of the points tried gives one."""
    import flint

    from ...decision.exact.intervals import to_arb
    from ...decision.exact.points import certified_in_domain, rational_points

    if not _polynomial_parts(P, w):
        return None
    syms = sorted((P.free_symbols | derived.free_symbols) - {w}, key=lambda x: x.name)
    rels = [r for r in A if isinstance(r, sp.core.relational.Relational)]
    old, flint.ctx.prec = flint.ctx.prec, 128
    try:
        for point in rational_points(syms, 48, magnitudes=_VALUES):
            if not certified_in_domain(point, [r for r in rels if not r.has(w)]):
                continue
            found = _bracket(P.xreplace(point), w)
            if found is None:
                continue
            ball = to_arb(found[0]).union(to_arb(found[1]))
            if not all(_holds_on(r.xreplace(point), w, ball) for r in rels if r.has(w)):
                continue
            e = None if loop_checked else _interval_ball(derived.xreplace(point), w, ball)
            if loop_checked or (e is not None and not e.contains(0)):
                return point, found[0], found[1]
    finally:
        flint.ctx.prec = old
    return None


def _holds_on(rel, w, ball):
    """Is the inequality ``rel`` (in ``w``) certified at every ``w`` of the arb ``ball``?"""
    sign = _OK.get(type(rel))
    b = _interval_ball(rel.lhs - rel.rhs, w, ball) if sign else None
    return b is not None and bool(b > 0 if sign == (1,) else b < 0)


def decide_phase_sum(P, derived, pm, w, A):
    """The outcome for a printed ``P = 0`` with two arc tangents or more (the comment above), or
    None when ``P`` holds fewer.  VERIFIED when ``P = c (Phi - 2 pi m)`` identically with ``m`` an
    integer and the loop a relay: its roots are exactly the HB frequencies on which ``Phi = 2 pi
    m``; REFUTED at a root of ``P`` (a certified change of sign at rational parameters) that is no
    HB frequency (``Phi = 2 pi m``, ``m`` no integer, there; or the loop's equation certified
    nonzero on an interval around it); otherwise UNDECIDED saying what was tried."""
    if len(P.atoms(sp.atan)) < 2:
        return None
    nl = pm.nonlinearity
    relay = nl.kind in _RELAYS and w.is_positive and getattr(nl.amplitude, "is_positive", False)
    phase = loop_phase(pm, w) if relay else None
    match = phase_multiple(P, phase) if phase is not None else None
    if match is not None and match[1].is_integer:
        return Outcome(VERIFIED, "the loop's phase, factor by factor", P, phase, tuple(A), why=(
            f"the printed side is {sp.sstr(match[0])} (arg G_sw(i {w}) - {sp.sstr(2 * match[1] * sp.pi)}) "
            f"identically, arg G_sw(i {w}) = {sp.sstr(phase)[:90]} (each factor beta + i alpha {w} "
            "with beta > 0 contributes arctan(alpha w/beta), the delay -theta w): its roots are "
            f"exactly the frequencies where G_sw(i {w}) > 0 on that branch, the relay's HB frequencies"))
    found = _printed_root(P, derived, w, A, match is not None)
    if found is not None:
        point, a, b = found
        at = ", ".join(f"{x} = {v}" for x, v in point.items())
        why = (f"the loop's phase there is {sp.sstr(2 * match[1] * sp.pi)}, no multiple of 2 pi: G_sw(i {w}) "
               "is not positive and the relay does not balance" if match is not None else
               "the loop's frequency equation is certified nonzero on that interval")
        return Outcome(REFUTED, "arb balls on a certified root interval", P, phase or derived, tuple(A),
                       counterexample={x.name: str(v) for x, v in point.items()}, why=(
            f"at {at} the printed equation has a root {w} = {float((a + b) / 2):.8g} (a change of sign on an "
            f"interval of width {float(b - a):.1g}), and "
            f"{why}: a root of the printed equation that is no HB frequency"))
    tried = ("the loop's phase has no sum of arc tangents to compare (a factor of degree two or more "
             "in s, an unsigned constant term, or no relay)" if phase is None else
             f"the printed side is no constant multiple of the loop's phase {sp.sstr(phase)[:80]} "
             "minus a constant")
    return Outcome(UNDECIDED, "phase condition with several arc tangents", P, phase or derived, tuple(A), why=(
        f"a sum of arc tangents: {tried}, and no root of the printed equation was found at rational "
        "parameters where the loop's frequency equation is certified nonzero; write the condition "
        "with the loop's phase term by term (one arctan per first-order lag, the delay's theta w, "
        "pi/2 per integrator), or give the frequency as a number"))
