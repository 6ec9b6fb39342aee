"""The HB frequency equation of a model as a polynomial (kind ``hb_polynomial``): its degree and
the number of its positive roots.

Papers say "the frequency solves a quadratic in ``W = \\omega^2`` with exactly one positive
root" without printing the polynomial.  The claim names the model, ``degree`` and
``positive_roots`` (default 1), and ``variable = "square"`` (in ``W = w^2``, the numerator even
in ``w``) or ``"frequency"`` (in ``w``, the default); the location's math (a prose ``latex``,
e.g. ``a < 0 \\land 0 < b < 1``) states where it holds and is taken, with the
claim's ``assume``, as the assumptions.

The polynomial is the numerator of the model's frequency equation
(:func:`dsm_symbolic.reading.claimsfile.loops.frequency_equation`, the amplitude eliminated)
without its factors free of ``w`` and its powers of ``w`` (zero is no frequency).  A scaled
frequency (``\\tilde\\omega = \\omega\\tau``, ``\\tau > 0``) has the same degree and the same
number of positive roots, so the claim holds in either.  The degree counts when the leading
coefficient cannot vanish under the assumptions (prover), else UNDECIDED; the positive roots are
counted exactly (:func:`dsm_symbolic.decision.exact.rootsigns.count_positive_roots`: Descartes'
rule with the coefficients' signs, closed-form roots), UNDECIDED when the assumptions do not
settle the count.  Another degree, or another count, is REFUTED.
"""

from __future__ import annotations

import sympy as sp

from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED, Outcome
from .compiled import Compiled, no_undefined
from .schema import ClaimsFileError, expect

VARIABLES = ("frequency", "square")


def _polynomial(pm, w, square, where):
    """The frequency equation's polynomial in ``w`` (or in ``W = w^2``) and its variable."""
    from . import loops as L

    num, _ = sp.fraction(sp.together(L.frequency_equation(pm, w)))
    _, factors = sp.factor_list(sp.expand(num), w)
    P = sp.Mul(*[f ** m for f, m in factors if f.has(w) and f != w])
    if P == 1:
        raise ClaimsFileError(f"{where}: the frequency equation of model {pm.name} has no factor in the frequency")
    if not square:
        return sp.expand(P), w
    Q = sp.Poly(P, w)
    if any(k % 2 for (k,) in Q.monoms()):
        raise ClaimsFileError(f"{where}.variable: the frequency equation of model {pm.name} is not even in "
                              "the frequency, so it is no polynomial in its square")
    W = sp.Dummy("W", positive=True)
    return sp.expand(sum(c * W ** (k // 2) for (k,), c in Q.terms())), W


def hb_polynomial(c, ctx, loc, where, assume):
    """Compile an ``hb_polynomial`` claim (see the module docstring)."""
    from ...decision.exact.decide import holds
    from ...decision.exact.rootsigns import count_positive_roots
    from ...errors import ProverError

    N = ctx.notation
    pm = ctx.models[c["model"]]
    degree, count = c["degree"], c.get("positive_roots", 1)
    for key, v in (("degree", degree), ("positive_roots", count)):
        expect(v, (int,), f"{where}.{key}")
        if isinstance(v, bool) or v < 0:
            raise ClaimsFileError(f"{where}.{key}: {v} is not a count")
    var = c.get("variable", "frequency")
    if var not in VARIABLES:
        raise ClaimsFileError(f"{where}.variable: {var!r} is not one of {', '.join(VARIABLES)}")
    stated = [no_undefined(ch.statement(), where, N.functions) for ch in loc.chains if ch.relations]
    w = sp.Symbol("omega_hbpoly", positive=True)

    def decide(ctx_):
        A = tuple(assume(ctx_)) + tuple(N.expand(s, where) for s in stated)
        P, x = _polynomial(pm, w, var == "square", where)
        Q = sp.Poly(P, x)
        name = "W = w^2" if var == "square" else "w"
        got = {"polynomial": str(P).replace(str(x), "W" if var == "square" else "w"), "degree": Q.degree()}
        # the derived side is the polynomial equation (no printed side: a count is no formula)
        poly = sp.Eq(P.xreplace({x: sp.Symbol("W" if var == "square" else "omega")}), 0, evaluate=False)
        if Q.degree() != degree:
            return Outcome(REFUTED, "exact: the degree of the frequency equation", None, poly, A,
                           why=f"the frequency equation of model {pm.name} is of "
                           f"degree {Q.degree()} in {name}, not {degree}", extra=got)
        try:
            lc = holds(sp.Ne(Q.LC(), 0), A)
            n = count_positive_roots(P, x, A) if lc.verdict is VERIFIED else None
        except (ProverError, ValueError) as exc:
            return Outcome(UNDECIDED, "positive-root count", why=str(exc).splitlines()[0], extra=got)
        if n is None:
            return Outcome(UNDECIDED, lc.method, why=f"the leading coefficient {sp.sstr(Q.LC())} may vanish "
                           "under the assumptions", extra=got)
        got["positive_roots"] = n
        verdict = VERIFIED if n == count else REFUTED
        return Outcome(verdict, "exact: degree and Descartes' rule / closed-form roots", None, poly, A, why=f"the frequency equation of model {pm.name} is of degree "
                       f"{degree} in {name} with {n} positive root(s) under the assumptions", extra=got)

    return Compiled(decide, f"HB frequency polynomial of {pm.name}: degree {degree} in "
                            f"{'w^2' if var == 'square' else 'w'}, {count} positive root(s)")
