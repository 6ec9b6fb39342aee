"""The ``hurwitz`` claim kind: Routh-Hurwitz stability of a polynomial of a model; and the
``sliding_dynamics`` kind: a printed first-order motion on ``sigma = 0`` against the model's.

A claim names a model and one of its polynomials (``polynomial``):

* ``loop``: the characteristic polynomial ``det(sI - A)`` of the model's linear part
  ``w' = A w + B n1(sigma)`` with its roots at ``s = 0`` set aside (the integrators the switching
  element closes); for an ``[smc]`` loop with an integrator plant this is the denominator of the
  transfer function divided by ``s``;
* ``sliding``: the motion on ``sigma = 0`` (``[smc]`` only,
  :func:`dsm_symbolic.analysis.stability.loop.sliding_dynamics_polynomial`; the polynomials
  and their Hurwitz conditions are :mod:`dsm_symbolic.analysis.stability.polynomials`);
* ``manifold``: the dynamic manifold's own filter ``z' = f z + g y`` (``[smc]`` with a dynamic
  manifold), whose characteristic polynomial is ``s - f``.

What the paper prints at the location is either the polynomial itself (no relation: it is
checked to be the model's up to a nonzero constant factor, so it has the same roots), or a
condition (a relation or a formula) that the claim says is equivalent to the polynomial being
Hurwitz (``condition = "iff"``, the default), sufficient for it (``"sufficient"``: printed
implies Hurwitz) or necessary (``"necessary"``: Hurwitz implies printed).  The Hurwitz
conditions are those of :func:`dsm_symbolic.analysis.stability.routh.hurwitz_conditions` (Lienard-Chipart), derived
from the model, never read from the paper; the statement is decided by the prover under the
claim's assumptions and the symbols' declarations.  ``\\sign(x)`` in a printed condition is
removed by an exact case split on the sign of each ``x`` (the prover knows no ``sign``).

``sliding_dynamics`` reads a printed ``y' = c y`` (``state = "y"``, a declared symbol): a scalar
linear motion ``y' = c y`` is the model's sliding motion iff ``c`` is the single root of the
sliding-dynamics polynomial (whatever coordinate ``y`` is), so ``c`` is decided equal to it.
"""

from __future__ import annotations

import itertools

import sympy as sp

from ...verdicts.registry import UNDECIDED, VERIFIED, Outcome
from ...errors import DsmError
from ...decision.exact.ratfunc import cancel
from .compiled import Compiled, explain, no_undefined
from .locate import side
from .schema import ClaimsFileError, show
from ...analysis.stability.polynomials import POLYNOMIALS, hurwitz_condition, model_polynomial

CONDITIONS = ("iff", "sufficient", "necessary")


def _hurwitz_condition(poly, s, where):
    """:func:`hurwitz_condition`, its error a claims-file error naming the claim."""
    try:
        return hurwitz_condition(poly, s)
    except DsmError as exc:
        raise ClaimsFileError(f"{where}: {str(exc).splitlines()[0]}") from None


def without_sign(statement):
    """``statement`` with every ``sign(x)`` removed by an exact case split.

    For each argument ``x`` of a ``sign``, one of ``x > 0`` (``sign = 1``), ``x = 0`` (``0``),
    ``x < 0`` (``-1``) holds; so ``S`` is equivalent to the conjunction over all combinations of
    ``case -> S[sign values of the case]``, a formula without ``sign``."""
    args = sorted({a.args[0] for a in statement.atoms(sp.sign)}, key=sp.default_sort_key)
    if not args:
        return statement
    if len(args) > 3:
        raise ClaimsFileError(f"more than three \\sign(...) in {show(statement)}")
    cases = []
    for signs in itertools.product((1, 0, -1), repeat=len(args)):
        case, rep = [], {}
        for x, sg in zip(args, signs):
            case.append(sp.Gt(x, 0) if sg == 1 else sp.Lt(x, 0) if sg == -1 else sp.Eq(x, 0))
            rep[sp.sign(x)] = sp.Integer(sg)
        body = statement.xreplace(rep)
        if body is sp.true:
            continue
        cases.append(sp.Implies(sp.And(*case), body))
    return sp.And(*cases)


def hurwitz(c, ctx, loc, where, assume):
    """Compile a ``hurwitz`` claim (see the module docstring)."""
    N = ctx.notation
    pm = ctx.models[c["model"]]
    which = c.get("polynomial", "loop")
    if which not in POLYNOMIALS:
        raise ClaimsFileError(f"{where}.polynomial: {show(which)} is not one of {', '.join(POLYNOMIALS)}")
    mode = c.get("condition", "iff")
    if mode not in CONDITIONS:
        raise ClaimsFileError(f"{where}.condition: {show(mode)} is not one of {', '.join(CONDITIONS)}")
    s = N.laplace
    if len(loc.chains) != 1 and any(not ch.relations for ch in loc.chains):
        raise ClaimsFileError(f"{where}: the location holds {len(loc.chains)} equations; pick one with "
                              "at.row or at.equation")
    printed_poly = None
    if not loc.chains[0].relations:
        if "condition" in c:
            raise ClaimsFileError(f"{where}.condition: the location prints a polynomial, not a condition")
        printed_poly = no_undefined(side(loc, c, where), where, N.functions)
        e = N.expand(printed_poly, where)
        if not (isinstance(e, sp.Expr) and e.has(s) and e.is_polynomial(s)):
            raise ClaimsFileError(f"{where}: the printed {show(printed_poly)} is not a polynomial in {s}")
        printed = None
    else:
        printed = sp.And(*[ch.statement() for ch in loc.chains])
        no_undefined(printed, where, N.functions)
    if which != "loop" and pm.model.form != "smc":
        raise ClaimsFileError(f"{where}.polynomial: {which!r} needs an [smc] model, {pm.name} is a [loop]")
    claim = _HurwitzClaim(N, pm, which, mode, s, where, assume, printed_poly, printed)
    decide = claim.decide_polynomial if printed_poly is not None else claim.decide_condition
    what = "the printed polynomial" if printed_poly is not None else f"printed condition ({mode})"
    return Compiled(decide, f"Hurwitz, {claim.name} of {pm.name}: {what}", claim.derived)


class _HurwitzClaim:
    """A checked ``hurwitz`` claim: the model's polynomial (derived once) against the printed
    polynomial or condition."""

    def __init__(self, N, pm, which, mode, s, where, assume, printed_poly, printed):
        self.N, self.pm, self.which, self.mode, self.s = N, pm, which, mode, s
        self.where, self.assume = where, assume
        self.printed_poly, self.printed = printed_poly, printed
        self.name = {"loop": "characteristic polynomial", "sliding": "sliding-dynamics polynomial",
                     "manifold": "manifold polynomial"}[which]

    def derived(self):
        pm, which, s = self.pm, self.which, self.s
        try:
            return pm.memo(("hurwitz", which), lambda: model_polynomial(pm, which, s))
        except DsmError as exc:
            raise ClaimsFileError(f"{self.where}: {str(exc).splitlines()[0]}") from None

    def decide_polynomial(self, ctx_):
        from ...decision.exact.decide import equal, holds

        N, pm, s, name = self.N, self.pm, self.s, self.name
        A = self.assume(ctx_)
        p = sp.expand(N.expand(self.printed_poly, self.where))
        d = self.derived()
        # same roots iff proportional: p = (lc_p/lc_d) d with lc_p != 0 on the domain
        lc_p, lc_d = sp.Poly(p, s).LC(), sp.Poly(d, s).LC()
        scaled = sp.expand(cancel(d * lc_p / lc_d))
        out = explain(equal(p, scaled, A, why=f"the printed polynomial is the {name} of model {pm.name} "
                                               "(times its printed leading coefficient)"),
                      f"not the {name} of model {pm.name}")
        if out.verdict is VERIFIED and lc_p.is_nonzero is not True:
            nz = holds(sp.Ne(lc_p, 0), A)
            if nz.verdict is not VERIFIED:
                return Outcome(UNDECIDED if nz.verdict is UNDECIDED else nz.verdict, nz.method, p, scaled,
                               tuple(A), counterexample=nz.counterexample,
                               why=f"the printed leading coefficient {sp.sstr(lc_p)} may vanish: {nz.why}")
        if out.differing_term is not None:
            out.why = (f"the printed polynomial differs from the {name} of model {pm.name}; "
                       f"printed minus derived = {sp.sstr(out.differing_term)[:80]}")
        return out

    def decide_condition(self, ctx_):
        from ...decision.exact.decide import holds
        from ...errors import ProverError

        N, pm, s, name, mode = self.N, self.pm, self.s, self.name, self.mode
        A = self.assume(ctx_)
        d = self.derived()
        conds, H = _hurwitz_condition(d, s, self.where)
        P = N.expand(self.printed, self.where)
        stmt = {"iff": lambda: sp.Equivalent(H, P), "sufficient": lambda: sp.Implies(P, H),
                "necessary": lambda: sp.Implies(H, P)}[mode]()
        extra = {"polynomial": str(d), "hurwitz_conditions": [str(x) for x in conds]}
        if mode == "iff" and len(conds) == 1 and isinstance(P, sp.core.relational.Relational) \
                and type(P) is type(conds[0]) and sp.cancel((P.lhs - P.rhs) - (conds[0].lhs - conds[0].rhs)) == 0:
            # the printed relation compares the same difference with 0 as the Hurwitz condition
            return Outcome(VERIFIED, "exact: the printed relation is the Hurwitz condition", P, conds[0],
                           tuple(A), why=f"the {name} {sp.sstr(d)} of model {pm.name} is Hurwitz iff "
                                         f"{sp.sstr(conds[0])}, as printed", extra=extra)
        try:
            out = holds(without_sign(stmt), A)
        except ProverError as exc:
            return Outcome(UNDECIDED, "prover", None, stmt, tuple(A), why=str(exc).splitlines()[0], extra=extra)
        out.derived = stmt
        out.extra.update(extra)
        rel = {"iff": "equivalent to", "sufficient": "sufficient for", "necessary": "necessary for"}[mode]
        if out.verdict is VERIFIED:
            out.why = f"the printed condition is {rel} the Routh-Hurwitz conditions of the {name} of {pm.name}"
        elif out.counterexample:
            out.why = (f"the printed condition is not {rel} the Routh-Hurwitz conditions of the {name} "
                       f"{sp.sstr(d)[:60]} of {pm.name}: counterexample {out.counterexample}")
        return out


def sliding_dynamics(c, ctx, loc, where, assume):
    """Compile a ``sliding_dynamics`` claim (see the module docstring)."""
    from ...decision.exact.decide import equal

    N = ctx.notation
    pm = ctx.models[c["model"]]
    if pm.model.form != "smc":
        raise ClaimsFileError(f"{where}.model: {pm.name} is a [loop]: sliding dynamics need an [smc] model")
    y = N.symbols.get(c["state"])
    if y is None:
        raise ClaimsFileError(f"{where}.state: {show(c['state'])} is not declared in [symbols]")
    rhs = no_undefined(side(loc, c, where), where, N.functions)
    coeff = sp.cancel(N.expand(rhs, where) / y)
    if coeff.has(y) or not rhs.has(y):
        raise ClaimsFileError(f"{where}: the printed {show(rhs)} is not c {y} with c free of {y}")
    s = N.laplace

    def derived():
        try:
            return pm.memo(("hurwitz", "sliding"), lambda: model_polynomial(pm, "sliding", s))
        except DsmError as exc:
            raise ClaimsFileError(f"{where}: {str(exc).splitlines()[0]}") from None

    def decide(ctx_):
        P = sp.Poly(derived(), s)
        if P.degree() != 1:
            return Outcome(UNDECIDED, "order of the sliding motion", why=f"the sliding motion of {pm.name} has "
                           f"order {P.degree()}: a printed y' = c y describes only a first-order one")
        a1, a0 = P.all_coeffs()
        pole = sp.expand(sp.cancel(-a0 / a1))
        out = explain(equal(sp.expand(N.expand(rhs, where)), sp.expand(pole * y), assume(ctx_),
                            why=f"the printed coefficient is the pole {sp.sstr(pole)} of the sliding motion "
                                f"of {pm.name}"), f"not the sliding motion of {pm.name}")
        out.extra["pole"] = str(pole)
        return out

    return Compiled(decide, f"sliding dynamics of {pm.name} in {y}", derived)
