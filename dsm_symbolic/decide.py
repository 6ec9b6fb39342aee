"""Decision procedures that turn a (paper, derived) pair or a statement into an Outcome.

Every route here is exact or rigorous:

* rational identities: ``cancel(paper - derived) == 0`` (a canonical form of rational
  functions, so this is a decision, not a heuristic); a nonzero difference is refuted at an exact
  rational point where both sides are defined and differ;
* expressions with radicals or absolute values and statements (inequalities, implications):
  the prover (:mod:`dsm_symbolic.prover`, two independent methods that must agree);
* printed decimals: rigorous interval enclosures (python-flint ``arb``) of the formula decide
  whether the printed digits are the correctly rounded value.
"""

from __future__ import annotations

import itertools
from fractions import Fraction

import sympy as sp

from .claims import ERRATUM, REFUTED, UNDECIDED, VERIFIED, Outcome


def _has_radicals(e):
    return bool(e.atoms(sp.Abs)) or any(
        isinstance(p, sp.Pow) and not p.exp.is_Integer for p in e.atoms(sp.Pow)) or e.has(sp.sign)


def _domain_ok(point, assumptions):
    for a in assumptions:
        v = a.subs(point)
        if v is not sp.true:
            return False
    for sym, val in point.items():
        if sym.is_positive and not val > 0:
            return False
        if sym.is_negative and not val < 0:
            return False
        if sym.is_nonzero and val == 0:
            return False
    return True


_CANDIDATES = [sp.Rational(p, q) for q in (1, 2, 3, 7) for p in (1, -1, 2, -2, 3, -3, 5, -5, 11, -13)]


def find_difference_point(a, b, assumptions=(), symbols=None, tries=4000):
    """An exact rational point (satisfying the assumptions) where ``a != b``, both defined.

    Deterministic search over small rationals; exact evaluation, so a returned point is a proof
    that ``a`` and ``b`` differ.  Returns ``None`` if none was found.
    """
    syms = sorted(symbols or (a.free_symbols | b.free_symbols), key=lambda s: s.name)
    n = 0
    for combo in itertools.product(_CANDIDATES, repeat=len(syms)):
        n += 1
        if n > tries:
            break
        point = dict(zip(syms, combo))
        if not _domain_ok(point, assumptions):
            continue
        va, vb = a.subs(point), b.subs(point)
        if va.has(sp.zoo, sp.nan, sp.oo, -sp.oo) or vb.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
            continue
        d = sp.nsimplify(sp.radsimp(va - vb)) if _has_radicals(va - vb) else sp.cancel(va - vb)
        if d.is_zero is False:
            return {s.name: str(v) for s, v in point.items()}
    return None


def equal(paper, derived, assumptions=(), *, on_mismatch=REFUTED, corrected=None, why=""):
    """Decide ``paper == derived`` (identically, under the assumptions).

    Rational functions: canonical ``cancel``.  Otherwise the prover decides ``Eq``.
    A mismatch gives ``on_mismatch`` (REFUTED for a claim, ERRATUM for a printed formula whose
    correct form is the derived one) with the differing term and an exact point where they differ.
    """
    if isinstance(paper, sp.MatrixBase) or isinstance(derived, sp.MatrixBase):
        return _equal_matrix(sp.Matrix(paper), sp.Matrix(derived), assumptions,
                             on_mismatch=on_mismatch, why=why)
    diff = sp.cancel(sp.together(paper - derived))
    if not _has_radicals(diff):
        if diff == 0:
            return Outcome(VERIFIED, "exact: cancel(paper - derived) = 0", paper, derived,
                           tuple(assumptions), why=why or "identical rational functions")
        point = find_difference_point(paper, derived, assumptions)
        return Outcome(on_mismatch, "exact: cancel(paper - derived) != 0", paper, derived,
                       tuple(assumptions), counterexample=point, differing_term=sp.factor(diff),
                       corrected=derived if on_mismatch is ERRATUM and corrected is None else corrected,
                       why=why or "the printed expression differs from the derived one")
    res = prove(sp.Eq(paper, derived), assumptions)
    if res.verdict is VERIFIED:
        res.paper, res.derived = paper, derived
        res.why = why or res.why
        return res
    if res.verdict is REFUTED:
        res.verdict = on_mismatch
        res.paper, res.derived = paper, derived
        res.differing_term = sp.factor(diff)
        if on_mismatch is ERRATUM:
            res.corrected = derived if corrected is None else corrected
        return res
    res.paper, res.derived = paper, derived
    return res


def _equal_matrix(paper, derived, assumptions, *, on_mismatch, why):
    if paper.shape != derived.shape:
        return Outcome(on_mismatch, "exact: shapes differ", paper, derived, tuple(assumptions),
                       corrected=derived if on_mismatch is ERRATUM else None,
                       why=f"printed shape {paper.shape}, derived shape {derived.shape}")
    for idx in range(len(paper)):
        out = equal(paper[idx], derived[idx], assumptions, on_mismatch=on_mismatch)
        if out.verdict is not VERIFIED:
            i, j = divmod(idx, paper.cols)
            out.paper, out.derived = paper, derived
            out.why = f"entry ({i + 1}, {j + 1}) differs: " + (out.why or "")
            if on_mismatch is ERRATUM:
                out.corrected = derived
            return out
    return Outcome(VERIFIED, "exact: entrywise cancel(paper - derived) = 0", paper, derived,
                   tuple(assumptions), why=why or f"all {len(paper)} entries identical")


def prove(statement, assumptions=(), **kw):
    """Run the prover and wrap its result in an Outcome (certificate kept)."""
    from .prover import prove as _prove

    r = _prove(statement, assumptions=tuple(assumptions), **kw)
    return Outcome(r.verdict, f"prover: {r.method}", None, statement, tuple(assumptions),
                   counterexample=r.counterexample, certificate=r.to_json(),
                   why=getattr(r, "reason", "") or "")


def holds(statement, assumptions=(), *, false_verdict=REFUTED, **kw):
    """Decide a quantified statement (for all points of the domain)."""
    out = prove(statement, assumptions, **kw)
    if out.verdict is REFUTED:
        out.verdict = false_verdict
    return out


# ------------------------------------------------------------------ printed decimals


def decimal_places(text):
    t = text.strip()
    return len(t.split(".")[1]) if "." in t else 0


def rounds_to(expr, printed: str, *, prec=128):
    """Is the exact value ``expr`` (a real constant) printed correctly as ``printed``?

    The printed number with ``d`` decimals stands for the interval ``printed +- 5 10^{-d-1}``.
    ``expr`` is enclosed in an arb ball; VERIFIED if the ball lies inside, REFUTED if it lies
    outside, UNDECIDED if it straddles an end (never at the precision used here).
    """
    from .intervals import enclose

    d = decimal_places(printed)
    p = Fraction(printed)
    half = Fraction(5, 10 ** (d + 1))
    lo, hi = enclose(expr, prec=prec)
    v_lo, v_hi = p - half, p + half
    cert = {"printed": printed, "decimals": d, "enclosure": [str(lo), str(hi)],
            "accepted_interval": [str(v_lo), str(v_hi)]}
    if lo >= v_lo and hi <= v_hi:
        return VERIFIED, cert
    if hi < v_lo or lo > v_hi:
        return REFUTED, cert
    return UNDECIDED, cert
