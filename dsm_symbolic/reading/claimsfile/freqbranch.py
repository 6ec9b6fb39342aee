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
    if inv is None:
        return None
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
