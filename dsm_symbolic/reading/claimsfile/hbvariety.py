"""An HB claim whose frequency is a symbol: the frequency variety and the branch of the solution.

A claim names the HB frequency by a declared symbol ``w`` (``frequency = '\\Omega'`` of an
amplitude claim, ``variable`` of a frequency equation) when the loop's frequency equation
``E(w) = 0`` has no closed-form root (an input delay).  It is decided on the *variety* ``E = 0``:
a parameter ``q`` that the numerator of ``E`` holds linearly is eliminated, ``q = q(w, ...)``
(:func:`linear_parameters`).

A point of the variety is an HB solution only on the *branch* where the balance exists in the
loop's convention: ``q(w, ...)`` in ``q``'s declared domain, and every balance condition of the
kind holding there (:func:`dsm_symbolic.analysis.hb.forms.balance_conditions`: for the relay
``Re G_sw(i w) > 0``, the response negative real in the feedback form, where the derived
amplitude is positive).  Elsewhere ``E = 0`` holds with no harmonic balance: with ``w theta`` in
the third quadrant ``G_sw(i w)`` is a negative real number and the derived amplitude negative, so
a printed amplitude ``4M|G(i w)|/pi`` differs from it there without being wrong.  Hence
(:func:`equal_on_branch`):

* the identity is decided on the variety first (``q`` in its declared domain): VERIFIED there
  holds on the branch; a counterexample refutes only if it satisfies the balance conditions
  (certified in arb balls), else the identity is decided again with the conditions as
  assumptions, so that a counterexample is a point of the branch; the eliminated parameter, the
  balance condition and both sides are reported at it;
* where no such point is found, a printed side that is >= 0 by construction and has the derived
  side's square (exactly, in the exponentials) is VERIFIED when the derived side is >= 0 on the
  branch: ``p^2 = d^2``, ``p >= 0``, ``d >= 0`` give ``p = d``.  The derived side is >= 0 there when
  it is so by construction or is a nonnegative multiple (by construction) of the left side of a
  balance condition, before the parameter is eliminated (:func:`nonnegative_on_branch`);
* otherwise UNDECIDED, naming the branch.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED, Outcome
from ...decision.exact.ratfunc import numer_denom
from . import loops as L


@dataclass
class Branch:
    """The variety's eliminated parameter ``par = value`` (``None`` when nothing is eliminated),
    its declared sign at ``value`` (``extra``) and the balance conditions there (``conditions``;
    ``None`` when one fails identically: no HB solution, the branch is empty)."""

    par: object
    value: object
    extra: tuple
    conditions: tuple

    def at(self, e):
        """``e`` on the variety (``par`` replaced by its value)."""
        return e if self.par is None else e.xreplace({self.par: self.value})

    def describe(self):
        from .compiled import brief

        if self.conditions is None:
            return "a balance condition fails identically: no HB solution"
        shown = [brief(c, 70) for c in self.conditions]
        head = f"{self.par} = {brief(self.value, 60)}" if self.par is not None else ""
        return "; ".join(x for x in [head] + shown if x) or "no condition"


def _essential(num, wsym):
    """``num`` without its factors that hold no ``wsym`` and are nonzero by the declarations
    (a gain ``K > 0`` multiplying the frequency equation): solving ``num = 0`` for a parameter
    must not pick such a factor (``K = 0`` is no loop)."""
    c, factors = sp.factor_list(num)
    keep = [f**k for f, k in factors if f.has(wsym) or f.is_nonzero is not True]
    return sp.expand(sp.Mul(*keep)) if keep else c  # c: factor_list's SymPy number


def linear_parameters(num, wsym):
    """``(par, value, extra)`` for each parameter the frequency equation ``num = 0`` holds
    linearly (by name): ``num = c1 par + c0``, ``value = -c0/c1``; a parameter inside a function
    (the delay in ``cos(w theta)``) is not linear, and a value that contradicts the parameter's
    declared sign identically is skipped.  ``extra``: that sign at ``value``."""
    num = _essential(sp.expand(num), wsym)
    inside = set()
    for f in num.atoms(sp.Function):
        inside |= f.free_symbols
    for par in sorted(num.free_symbols - {wsym} - inside, key=lambda x: x.name):
        P = sp.Poly(num, par)
        if P.degree() != 1:
            continue
        c1, c0 = P.all_coeffs()
        val = sp.cancel(-c0 / c1)
        extra = (val > 0,) if par.is_positive else (val < 0,) if par.is_negative else ()
        if any(x is sp.false for x in extra) or (par.is_nonzero and val == 0):
            continue
        yield par, val, tuple(x for x in extra if x is not sp.true)


def _simplified(e):
    """``e`` in lowest terms when it holds no radical (the trigonometric functions of a delay
    as independent generators: an identity, so the condition's set is the same where ``e`` is
    defined), else as it is."""
    if any(not p.exp.is_Integer for p in e.atoms(sp.Pow)) or e.atoms(sp.Abs):
        return e
    return sp.cancel(e)


def conditions_at(pm, w, par=None, value=None):
    """The balance conditions of model ``pm`` at the frequency ``w`` (a symbol or an
    expression), with ``par = value`` when given: a tuple of relations, each left side in lowest
    terms, those that hold identically dropped; ``None`` when one fails identically (no HB
    solution there)."""
    out = []
    for cond in L.balance_conditions(pm, w):
        lhs = cond.lhs if par is None else cond.lhs.xreplace({par: value})
        rel = type(cond)(_simplified(lhs), cond.rhs)
        if rel is sp.false:
            return None
        if rel is not sp.true:
            out.append(rel)
    return tuple(out)


def on_variety(pm, wsym, where):
    """The :class:`Branch` of model ``pm``'s frequency equation at the symbol ``wsym``: the
    first parameter it holds linearly eliminated, the balance conditions there.
    :class:`.loops.NoClosedForm` when no parameter is linear, or no branch exists."""
    num = numer_denom(L.frequency_equation(pm, wsym))[0]
    for par, val, extra in linear_parameters(num, wsym):
        conds = conditions_at(pm, wsym, par, val)
        if conds is None:
            raise L.NoClosedForm(f"{where}: on the frequency equation with {par} = {sp.sstr(val)[:60]} "
                                 f"no balance condition of model {pm.name} holds: no HB solution")
        return Branch(par, val, extra, conds)
    raise L.NoClosedForm(f"{where}: the frequency equation holds no parameter linearly; give the "
                         "frequency as an expression")


def nonnegative_on_branch(d, pm, w):
    """Is ``d`` (a function of ``w`` and the parameters, before elimination) >= 0 wherever the
    balance conditions of ``pm`` at ``w`` hold?  By construction, or as a nonnegative multiple
    (by construction) of a condition's left side.  False means "not shown"."""
    from ...decision.exact.decide import nonnegative_by_construction as nonneg

    if nonneg(d):
        return True
    for cond in L.balance_conditions(pm, w):
        if cond.rhs == 0 and cond.lhs != 0 and nonneg(sp.cancel(d / cond.lhs)):
            return True
    return False


def _ball(e, point):
    from ...decision.exact.points import real_ball

    if not isinstance(e, sp.Basic):  # (a SymPy expression of the decision; never text)
        return None
    return real_ball(e.xreplace(point))


def _certified(rel, point):
    ops = {sp.StrictGreaterThan: lambda x: x > 0, sp.GreaterThan: lambda x: x >= 0,
           sp.StrictLessThan: lambda x: x < 0, sp.LessThan: lambda x: x <= 0}
    test = ops.get(type(rel))
    if test is None:
        return rel.xreplace(point) is sp.true
    b = _ball(rel.lhs - rel.rhs, point)
    if b is None:  # a function arb does not take (gamma): SymPy's evaluation, as the point's search
        return rel.xreplace(point) is sp.true
    return bool(test(b))


def _shown(e, point):
    """The value at ``point`` for a reader (6 digits): from a ball, else (a function arb does not
    take, such as gamma) SymPy's evaluation; a message only, no verdict rests on it."""
    b = _ball(e, point)
    if b is not None:
        return f"{float(b.mid()):.6g}"
    if not isinstance(e, sp.Basic):
        return "?"
    v = e.xreplace(point)
    return f"{float(sp.N(v, 15)):.6g}" if getattr(v, "is_number", False) and v.is_real else "?"


def _symbols_of(point, exprs):
    """``point`` (name -> rational string) as a substitution of every symbol of ``exprs`` of
    that name (a side's symbol and the model's may differ in their assumptions only)."""
    out = {}
    for e in exprs:
        for x in getattr(e, "free_symbols", ()):
            if x.name in point:
                out[x] = sp.Rational(point[x.name])
    return out


def certify_point(out, branch, A, p, d):
    """A REFUTED ``out`` whose counterexample is certified (arb) to satisfy ``A`` and the branch,
    its why extended with the eliminated parameter, the balance conditions and both sides there;
    UNDECIDED when the point is not certified to lie on the branch."""
    from .compiled import brief

    point = _symbols_of(out.counterexample or {}, (p, d, branch.value) + tuple(A) + branch.conditions)
    rels = [a for a in tuple(A) + branch.conditions if isinstance(a, sp.core.relational.Relational)]
    if not out.counterexample and not branch.conditions and branch.par is None:
        return out  # refuted as before: no condition narrows the claim's domain
    if not out.counterexample or not all(_certified(a, point) for a in rels):
        return Outcome(UNDECIDED, out.method, p, d, tuple(A) + branch.conditions, why=(
            "the sides differ, but no point certified to lie on the branch of the HB solution "
            f"({branch.describe()}) was found"))
    parts = []
    if branch.par is not None:
        parts.append(f"{branch.par} = {_shown(branch.value, point)} there from the frequency equation")
    parts += [f"{brief(c.lhs, 50)} = {_shown(c.lhs, point)} (balance condition holds)"
              for c in branch.conditions]
    parts.append(f"derived {_shown(d, point)}, printed {_shown(p, point)}")
    out.why += "; at a point of the HB branch: " + ", ".join(parts)
    return out


def equal_on_branch(p, d, A, branch, why, d_nonneg, refuted=lambda out: out):
    """Decide ``p == d`` on the branch (module docstring): ``A`` the claim's assumptions on the
    variety, ``d_nonneg`` whether ``d`` is shown >= 0 wherever the branch holds; ``refuted``
    gives a refutation its one line before the point of the branch is added to it.

    The identity is decided first on the whole variety (``q`` in its declared domain): a
    VERIFIED there holds on the branch, and a counterexample that happens to satisfy the balance
    conditions refutes; only otherwise is it decided again with the conditions as assumptions."""
    from ...decision.exact.decide import nonnegative_by_construction, equal
    from ...decision.exact.exponentials import zero_in_exponentials

    A = tuple(A) + branch.extra
    out = equal(p, d, A, why=why)
    if branch.conditions is None and out.verdict is not VERIFIED:
        return Outcome(UNDECIDED, out.method, p, d, A, why=(
            f"not identical, and there is no point to refute it at: {branch.describe()}"))
    if out.verdict is REFUTED and out.counterexample and branch.conditions:
        point = _symbols_of(out.counterexample, (p, d) + A + branch.conditions)
        if not all(_certified(c, point) for c in branch.conditions):
            out = equal(p, d, A + branch.conditions, why=why)
    if out.verdict is REFUTED:
        return certify_point(refuted(out), branch, A, p, d)
    if out.verdict is VERIFIED:
        return out
    if d_nonneg and nonnegative_by_construction(p) and zero_in_exponentials(p**2 - d**2):
        return Outcome(VERIFIED, "exact: printed^2 - derived^2 = 0 in the exponentials; printed >= 0 by "
                       "construction, derived >= 0 on the HB branch", p, d, A + branch.conditions,
                       why=f"{why}: equal squares, both sides >= 0 where the HB solution exists "
                           f"({branch.describe()})")
    out.why = (f"on the HB branch ({branch.describe()}) no point where the sides differ was found, "
               "and their equality there is not shown: " + (out.why or ""))
    return out
