"""An HB amplitude of a kind that balances at two amplitudes (the dead-zone relay,
:func:`dsm_symbolic.analysis.hb.forms.amplitude_branches`): which of the two a claim means.

``branch = "largest" | "smallest"`` on an ``hb_amplitude`` claim (as on a ``derive`` entry or a
table column) names one; the claim is decided against that branch alone, where the HB
amplitudes exist: the balance conditions (for the dead-zone relay ``4 M X/pi >= 2 delta``, the
ideal relay's amplitude at least twice the dead zone) are the assumptions of the decision, a
counterexample refutes only where they hold (:func:`.hbvariety.equal_on_branch`), and the
reason names them.

A claim that names no branch is compared with each: VERIFIED when the printed amplitude is one
of them (its reason names which, and that the claim names none); REFUTED only at a point where
it is certified to differ from both (a printed side that is one branch on part of the domain and
the other elsewhere is refuted against each, at different points, and is no counterexample);
otherwise UNDECIDED with what each comparison gave.
"""

from __future__ import annotations

from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED, Outcome
from .schema import ClaimsFileError, expect, show


def amplitude_branch(c, where):
    """The claim's ``branch`` (one of the two amplitudes) or ``None``; a one-line error else."""
    from ...analysis.hb.forms import AMPLITUDE_BRANCHES

    if "branch" not in c:
        return None
    b = expect(c["branch"], (str,), f"{where}.branch")
    if b not in AMPLITUDE_BRANCHES:
        raise ClaimsFileError(f"{where}.branch: {show(b)} is not one of {', '.join(AMPLITUDE_BRANCHES)} "
                              "(the two HB amplitudes of a kind that balances at two)")
    return b




def _named(out, what):
    out.why = f"{what}: {out.why or ''}"
    return out


def decide_amplitude(pm, w0, branch, decide_one):
    """An amplitude claim at the HB frequency ``w0``: ``decide_one(branch)`` for a kind with
    one amplitude, :func:`decide_branches` for a kind with two."""
    from . import loops as L
    from .hbvariety import conditions_at

    if L.amplitude_branches(pm, w0) is None:
        return decide_one(branch)
    return decide_branches(decide_one, branch, conditions_at(pm, w0), pm, L.existence_text(pm, w0))


def decide_branches(decide_one, branch, conds, pm, exists):
    """The outcome of an amplitude claim on a two-amplitude kind (module docstring);
    ``decide_one(b)`` decides the claim against branch ``b``, ``conds`` the balance conditions
    at the frequency (``None``: one fails identically), ``exists`` the existence condition as
    the reason prints it."""
    from ...analysis.hb.forms import AMPLITUDE_BRANCHES

    if conds is None:
        return Outcome(UNDECIDED, "balance conditions", why=(
            f"a balance condition of model {pm.name} fails at the HB frequency: the HB amplitudes "
            "do not exist there"))
    where = f"where the HB amplitudes exist ({exists})"
    if branch is not None:
        out = _named(decide_one(branch), f"the {branch} of the two HB amplitudes of model {pm.name}, {where}")
        out.extra = {**(out.extra or {}), "branch": branch}
        out.assumptions = tuple(out.assumptions or ()) + tuple(conds)
        return out
    outs = {b: decide_one(b) for b in AMPLITUDE_BRANCHES}
    for b, out in outs.items():
        if out.verdict is VERIFIED:
            out.extra = {**(out.extra or {}), "branch": b}
            out.assumptions = tuple(out.assumptions or ()) + tuple(conds)
            return _named(out, f"the {b} of the two HB amplitudes of model {pm.name} (the claim names "
                               f"no branch; branch = \"{b}\" says which), {where}")
    big, small = (outs[b] for b in AMPLITUDE_BRANCHES)
    for one, other in ((big, small), (small, big)):
        if one.verdict is REFUTED and _differs_at(one.paper, other.derived, one.counterexample):
            return _named(one, f"neither of the two HB amplitudes of model {pm.name}, {where} (at the "
                               "counterexample the printed side differs from both)")
    shown = "; ".join(f"{b}: {o.verdict.value}, {(o.why or '')[:160]}" for b, o in outs.items())
    return Outcome(UNDECIDED, big.method, big.paper, big.derived, big.assumptions, why=(
        f"model {pm.name} balances at two HB amplitudes and the claim names no branch (branch = "
        f"\"largest\" or \"smallest\"); neither is shown to be the printed one, nor both to differ "
        f"from it at one point ({shown})"[:600]))


def _differs_at(p, d, point):
    """Is ``p - d`` certified nonzero (arb) at the counterexample ``point`` (name -> rational)?"""
    import sympy as sp

    from ...decision.exact.points import real_ball

    if not point or not isinstance(p, sp.Basic) or not isinstance(d, sp.Basic):
        return False
    sub = {x: sp.Rational(point[x.name]) for x in (p - d).free_symbols if x.name in point}
    e = (p - d).xreplace(sub)
    if e.free_symbols:
        return False
    try:
        b = real_ball(e)
    except (ValueError, ArithmeticError, TypeError):
        return False
    return b is not None and (b > 0 or b < 0)


def defined_branch(derived, decide, ctx, branch):
    """What the claim's ``define`` names: the branch it names, or (naming none) the branch the
    claim verifies the printed amplitude to be; unverified, no value (saying so)."""
    from . import loops as L

    seen = {}

    def named():
        try:
            return derived()
        except L.NoClosedForm as exc:
            if branch is not None:
                raise
            if "out" not in seen:
                seen["out"] = decide(ctx)
            b = (seen["out"].extra or {}).get("branch")
            if seen["out"].verdict is not VERIFIED or b is None:
                raise L.NoClosedForm(f"{str(exc).splitlines()[0]}; the claim's printed amplitude is not "
                                     "verified to be one of them, so its define has no value") from None
            return derived(b)

    return named


def without_positive_radicals(d, A):
    """``d`` with each factor ``g^(k/2)`` (``k`` odd) whose radicand ``g > 0`` is proved under
    ``A`` divided out: a positive factor, so the sign of ``d`` is that of what is left (the
    derivative of a closed-form amplitude is a polynomial over such radicals), and the
    radicals, whose radicands vanish at the edge of where the amplitudes exist, never reach
    the interval method.  Each removed factor is named in the returned list."""
    import sympy as sp

    from ...decision.exact.decide import holds

    kept, gone = [], []
    for f in sp.Mul.make_args(d):
        base, exp = f.as_base_exp()
        if exp.is_Rational and exp.q == 2 and (_positive_by_construction(base) or holds(
                _positive(base), tuple(A)).verdict is VERIFIED):
            gone.append(f)
        else:
            kept.append(f)
    return sp.Mul(*kept), gone


def _positive_by_construction(e):
    """A sum of terms each ``>= 0`` wherever real by their form, one a positive number
    (``sqrt(4 - x^2) + 2``): ``> 0`` wherever real (a structural rule, False when not seen)."""
    from ...decision.exact.decide import nonnegative_by_construction as nonneg

    terms = e.args if e.is_Add else (e,)
    return all(nonneg(t) for t in terms) and any(t.is_Number and t > 0 for t in terms)


def _positive(g):
    """``g > 0`` as a relation the prover takes best: ``c - sqrt(h) > 0`` (``c`` a positive
    number) as ``h < c^2``, the same points where ``sqrt(h)`` is real (both sides >= 0)."""
    import sympy as sp

    if g.is_Add and len(g.args) == 2:
        c, r = sorted(g.args, key=lambda t: not t.is_Number)
        root = -r
        if c.is_Number and c > 0 and isinstance(root, sp.Pow) and root.exp == sp.Rational(1, 2):
            return sp.StrictLessThan(root.base, c**2, evaluate=False)
    return sp.StrictGreaterThan(g, 0, evaluate=False)


def divided_out(gone):
    """What a reason says of the factors :func:`without_positive_radicals` divided out."""
    return f" (its {len(gone)} radical factors, > 0 where the HB amplitudes exist, divided out)" if gone else ""
