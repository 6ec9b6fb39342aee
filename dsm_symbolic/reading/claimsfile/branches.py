"""The branch a paper names for a quantity defined as a root: "the only positive root", "the
smallest positive root", "the first crossing" (``branch = "only" | "smallest" | "first"`` in a
``derive`` entry or a table column of quantity ``hb_frequency`` or ``hb_amplitude``).

At the claim's values (its ``values``, a witness, a table row, else the entry's own
``values``) the model's HB frequency equation has numbers for coefficients, and its positive
roots are found with a certificate:

* without a delay, a rational function of ``w``: every positive root, in radicals, as an exact
  algebraic number or as a certified root of a polynomial with ``pi`` in its coefficients
  (:func:`dsm_symbolic.analysis.hb.derive.positive_roots`, :class:`~dsm_symbolic.decision.exact.certroot.CertifiedRoot`);
* with an input delay ``e^{-theta s}``, the transcendental ``Im L(i w) = c`` as an entire
  function (:func:`dsm_symbolic.analysis.hb.delay.delay_roots`: no root on ``(0, eps]`` by
  Cauchy's estimate, every root on ``[eps, w_hi]`` isolated by ball arithmetic), each root a
  :class:`~dsm_symbolic.decision.exact.certroot.CertifiedZero` (its isolating interval, narrowed on demand).

Of a kind that balances at two amplitudes (the dead-zone relay), ``largest`` and ``smallest``
name the amplitude (:func:`dsm_symbolic.analysis.hb.forms.amplitude_branches`, its closed form at
the values) at the one frequency that balances there (:func:`balancing_frequency`: the
existence condition of the amplitudes is a balance condition, so where it fails no frequency
balances and the claim is UNDECIDED); ``only`` and ``first`` there name no amplitude (UNDECIDED,
asking for one of the two).

Branches of a frequency, on the ascending positive roots: ``only``: there is exactly one (with a delay there
are roots on every turn of ``e^{-i w theta}``, so never), else the claim is UNDECIDED with the
count and the roots; ``smallest``: the first root; ``first``: the first root at which every
balance condition holds (``Re G_sw > 0`` for the relay: the first crossing of the critical
locus).  An ``only`` or ``smallest`` root that does not balance is no HB frequency (UNDECIDED,
naming the condition); a condition whose sign the enclosures do not settle leaves the claim
UNDECIDED.
"""

from __future__ import annotations

import sympy as sp

BRANCHES = ("only", "smallest", "first", "largest")
#: what a refusal of ``largest`` for a frequency adds
AMPLITUDE_ONLY = " (largest names one of two HB amplitudes: quantity hb_amplitude)"


def frequency_branches(quantity):
    """The branches a quantity takes: ``largest`` only for an amplitude."""
    return BRANCHES if quantity == "hb_amplitude" else BRANCHES[:3]


def _n(r):
    return f"{float(sp.N(r, 15)):.10g}"


def _sign(e):
    """+1, -1 or 0 (not settled) of a real constant, by arb enclosures."""
    from ...decision.exact.intervals import to_arb

    import flint

    for prec in (128, 512):
        try:
            with flint.ctx.workprec(prec):
                b = to_arb(e)
        except (ValueError, ArithmeticError, TypeError):
            return 0
        if b > 0:
            return 1
        if b < 0:
            return -1
    return 0


def _holds(cond):
    """True, False or None: a balance condition ``e > 0`` / ``e >= 0`` at a number."""
    from ...verdicts.registry import REFUTED, VERIFIED
    from ...decision.exact.decide import holds

    if isinstance(cond, (sp.StrictGreaterThan, sp.GreaterThan, sp.StrictLessThan, sp.LessThan)):
        d = cond.lhs - cond.rhs if isinstance(cond, (sp.StrictGreaterThan, sp.GreaterThan)) else cond.rhs - cond.lhs
        s = _sign(d)
        if s:
            return s > 0
    verdict = holds(cond, ()).verdict
    return True if verdict is VERIFIED else False if verdict is REFUTED else None


def select(roots, conds, w, branch, what):
    """The root of the branch among the ascending ``roots`` (module docstring)."""
    from .loops import NoClosedForm

    if not roots:
        raise NoClosedForm(f"{what}: no positive root")
    if branch == "only" and len(roots) != 1:
        raise NoClosedForm(f"{what}: 'the only positive root' does not hold: {len(roots)} positive "
                           f"roots ({', '.join(_n(r) for r in roots[:6])}); name the branch "
                           "(smallest, first)")
    for k, r in enumerate(roots):
        fails = []
        for cd in conds:
            ok = _holds(cd.xreplace({w: r}))
            if ok is None:
                raise NoClosedForm(f"{what}: the balance condition "
                                   f"{sp.sstr(cd.xreplace({w: sp.Symbol('w')}))[:60]} at the root "
                                   f"{_n(r)} is not settled")
            if not ok:
                fails.append(cd)
        if not fails:
            return r
        if branch != "first":
            shown = sp.sstr(fails[0].xreplace({w: sp.Symbol("w")}))[:60]
            raise NoClosedForm(f"{what}: the {branch} positive root {_n(r)} does not balance "
                               f"({shown} fails): no HB frequency (branch first "
                               "takes the first root that balances)")
    raise NoClosedForm(f"{what}: none of the {len(roots)} positive roots balances")


def _nonlinearity_at(pm, point):
    import dataclasses

    nl = pm.nonlinearity
    return dataclasses.replace(nl, **{f.name: getattr(nl, f.name).xreplace(point)
                                      for f in dataclasses.fields(nl)
                                      if isinstance(getattr(nl, f.name), sp.Expr)})


def _delay_roots(pm, point, G, nl, w, what):
    """Ascending :class:`CertifiedZero` roots of the delayed frequency equation on ``(0, w_hi]``."""
    from ...decision.exact.certroot import CertifiedZero
    from ...decision.exact.intervals import _arb_to_fraction
    from ...analysis.hb.delay import delay_equation, delay_roots
    from .loops import NoClosedForm

    theta = pm.delay.xreplace(point)
    if not (theta.is_Rational and theta > 0):
        raise NoClosedForm(f"{what}: the delay {theta} at the values is not a positive number")
    if nl.kind not in ("relay", "relay_hysteresis", "dead_zone_relay", "saturation", "power_relay"):
        raise NoClosedForm(f"{what}: no delayed HB equation for the kind {nl.kind}")
    M = sp.Rational(nl.amplitude)
    c_pi = sp.Rational(nl.hysteresis) / 4 if nl.kind == "relay_hysteresis" else sp.Integer(0)
    brackets, _, _ = delay_roots(G, M, theta, c_pi)
    Ip, Rp, Qp = delay_equation(G, M, c_pi)
    from ...analysis.hb.core import _W

    F = (M * (Ip.as_expr() * sp.cos(_W * theta) - Rp.as_expr() * sp.sin(_W * theta))
         - c_pi * sp.pi * Qp.as_expr()).xreplace({_W: w})
    return [CertifiedZero(F, w, sp.Rational(_arb_to_fraction(lo.lower())), sp.Rational(_arb_to_fraction(hi.upper())))
            for lo, hi in brackets]


def frequency_at(pm, point, branch):
    """The HB frequency of ``branch`` of the model at the exact values ``point``, a number."""
    return pm.memo(("branch", branch, tuple(sorted((k.name, str(v)) for k, v in point.items()))),
                   lambda: _frequency_at(pm, point, branch))


def _frequency_at(pm, point, branch):
    from . import loops as L

    what = f"model {pm.name} at the values"
    if branch == "largest":
        raise L.NoClosedForm(f"{what}: branch largest names the larger of two HB amplitudes, not a "
                             "frequency (only, smallest, first)")
    roots, conds, w = _roots_and_conditions(pm, point, branch, what)
    return select(roots, conds, w, branch, what)


def _roots_and_conditions(pm, point, branch, what):
    """``(roots, conds, w)``: the ascending positive roots of the frequency equation at
    ``point`` and the balance conditions in ``w``."""
    from ...analysis.hb import derive as hb
    from ...analysis.hb import forms as hbforms
    from ...decision.exact.ratfunc import cancel
    from . import loops as L

    if branch == "only" and pm.delay is not None:
        raise L.NoClosedForm(f"{what}: 'the only positive root' of a delayed HB equation: it has "
                             "roots on every turn of e^{-i w theta}, name the branch (first, smallest)")
    s, w = L._laplace(pm), sp.Dummy("w", positive=True)
    nl = _nonlinearity_at(pm, point)
    G = sp.cancel(L.tf_at(pm, point))
    if G.free_symbols - {s}:
        raise L.NoClosedForm(f"{what}: the loop still holds "
                             f"{', '.join(sorted(x.name for x in G.free_symbols - {s}))} (give it a value)")
    X, Y = hb.frequency_response(G, s, w)
    m = cancel(X**2 + Y**2)
    if pm.delay is not None:
        from ...decision.exact.exponentials import delayed

        Xd, Yd = delayed(X, Y, w * pm.delay.xreplace(point))
        roots = _delay_roots(pm, point, G, nl, w, what)
    else:
        Xd, Yd = X, Y
        try:
            roots, _ = hb.positive_roots(hbforms.frequency_equation(nl, X, Y, m, w), w, numeric=True)
        except (KeyError, ValueError) as exc:
            raise L.NoClosedForm(f"{what}: {str(exc).splitlines()[0]}") from None
        roots = sorted(roots, key=lambda r: sp.N(r, 30))
    try:
        conds = hbforms.balance_conditions(nl, Xd, Yd, m, w)
    except KeyError:
        raise L.NoClosedForm(f"{what}: no HB equation for the kind {nl.kind}") from None
    return roots, conds, w


def balancing_frequency(pm, point):
    """The one positive root of the frequency equation at ``point`` at which every balance
    condition holds (the frequency of a kind whose ``branch`` names an amplitude), or
    :class:`.loops.NoClosedForm` naming how many balance."""
    from . import loops as L

    def derive():
        what = f"model {pm.name} at the values"
        roots, conds, w = _roots_and_conditions(pm, point, None, what)
        keep = []
        for r in roots:
            held = [_holds(cd.xreplace({w: r})) for cd in conds]
            if None in held:
                raise L.NoClosedForm(f"{what}: a balance condition at the root {_n(r)} is not settled")
            if all(held):
                keep.append(r)
        if len(keep) != 1:
            raise L.NoClosedForm(f"{what}: {len(keep)} of the {len(roots)} positive roots of the "
                                 "frequency equation balance (the HB amplitudes exist at one only)")
        return keep[0]

    return pm.memo(("balancing", tuple(sorted((k.name, str(v)) for k, v in point.items()))), derive)


def amplitude_at(pm, point, branch, output="sigma"):
    """The HB amplitude of ``output`` at the frequency of ``branch``, at the values ``point``."""
    from ...analysis.hb import forms as hbforms
    from . import loops as L

    if L.amplitude_branches(pm, L._W) is not None:  # the branch names one of two amplitudes
        w0 = balancing_frequency(pm, point)
        a = L.amplitude(pm, L._W, "sigma", branch)
    else:
        if branch == "largest":
            raise L.NoClosedForm(f"model {pm.name}: branch largest names the larger of two HB "
                                 f"amplitudes; the {pm.nonlinearity.kind} balances at one")
        w0 = frequency_at(pm, point, branch)
        a = L._forms(pm, hbforms.amplitude, L._W)
    if a is None:  # the root of the amplitude equation at w0, certified (:mod:`.hbamplitude`)
        from .hbamplitude import certified_amplitude

        at = {**point, L._W: w0}
        a = certified_amplitude(_nonlinearity_at(pm, point), L._response(pm, L._W)[0].xreplace(at),
                                L._magnitude2(pm).xreplace(at), f"model {pm.name} at the values")
    if output != "sigma":
        m2 = L._magnitude2(pm)
        a = sp.sqrt(a**2 / m2) if output == "switch" else sp.sqrt(a**2 * L._magnitude2(pm, "x") / m2)
    return a.xreplace(point).xreplace({L._W: w0})
