"""Mutation testing: the oracle, which decides a mutant's truth independently of the checker."""

from __future__ import annotations

import random

import sympy as sp

from ..registry import VERIFIED

# --------------------------------------------------------------------------- the oracle


def _domain_of(sym):
    if sym.is_positive:
        return "pos"
    if sym.is_negative:
        return "neg"
    if sym.is_nonnegative:
        return "nonneg"
    if sym.is_nonpositive:
        return "nonpos"
    return "real"


def _sample_value(rng, kind):
    q = rng.choice((1, 1, 2, 3, 5, 7, 11, 13, 17))
    p = rng.randint(1, 60)
    v = sp.Rational(p, q)
    if kind in ("pos", "nonneg"):
        return v
    if kind in ("neg", "nonpos"):
        return -v
    return v if rng.random() < 0.5 else -v


def sample_points(symbols, assumptions, n, seed=0, tries=4000):
    """``n`` exact rational points satisfying the symbols' signs and the assumptions."""
    rng = random.Random(seed)
    syms = sorted(symbols, key=lambda s: s.name)
    pts = []
    for _ in range(tries):
        pt = {s: _sample_value(rng, _domain_of(s)) for s in syms}
        ok = True
        for a in assumptions:
            v = a.xreplace(pt) if hasattr(a, "xreplace") else a
            if v is not sp.true:
                ok = False
                break
        if ok:
            pts.append(pt)
            if len(pts) >= n:
                break
    return pts


def _value(e, pt):
    return e.xreplace(pt)


def _bad(v):
    if isinstance(v, sp.MatrixBase):
        return any(_bad(x) for x in v)
    return v.has(sp.zoo, sp.nan, sp.oo, -sp.oo) or (v.is_number and v.is_real is False)


def _real_at(e, pt):
    """Is every fractional power in ``e`` taken of a nonnegative base at ``pt``?

    A real statement with ``sqrt`` of a negative number is undefined there, even if ``|.|``
    around it would make a complex value real again (``|1/sqrt(2 f - 1)|`` for ``f < 0``).
    """
    items = e if isinstance(e, sp.MatrixBase) else [e]
    for item in items:
        for p in item.atoms(sp.Pow):
            if p.exp.is_Rational and not p.exp.is_Integer:
                b = p.base.xreplace(pt)
                if b.is_number and b.is_extended_negative:
                    return False
    return True


def _certainly_nonzero(d):
    """``True`` if the real constant ``d`` is certainly nonzero, ``False`` if certainly zero,
    ``None`` if not decided (exact for rationals; arb enclosures (256 bits) otherwise, then an
    exact minimal polynomial for algebraic numbers)."""
    from ...decision.exact.intervals import enclose

    d = sp.nsimplify(d, rational=False) if isinstance(d, sp.Float) else d
    if d.is_Rational:
        return d != 0
    try:
        lo, hi = enclose(d, prec=256)
    except (ValueError, TypeError):
        return None
    if lo > 0 or hi < 0:
        return True
    if not d.has(sp.pi):
        try:
            x = sp.Symbol("x")
            return sp.minimal_polynomial(d, x) != x
        except (NotImplementedError, ValueError):
            return None
    return False if hi - lo < sp.Rational(1, 10**60) else None


def oracle_equal(mutant_side, derived, assumptions, n_points=8, seed=1):
    """Truth of ``mutant_side == derived`` under the assumptions, by exact evaluation.

    Returns ``(truth, method)``: ``False`` with the point of a certain difference, ``True`` when
    both sides agree at ``n_points`` points (each to 256 bits at least, exactly when rational or
    algebraic), ``None`` when too few points are defined.
    """
    if isinstance(mutant_side, sp.MatrixBase) or isinstance(derived, sp.MatrixBase):
        P, D = sp.Matrix(mutant_side), sp.Matrix(derived)
        if P.shape != D.shape:
            return False, f"shapes {P.shape} and {D.shape}"
        syms = P.free_symbols | D.free_symbols
    else:
        syms = mutant_side.free_symbols | derived.free_symbols
    for a in assumptions:
        syms |= getattr(a, "free_symbols", set())
    pts = sample_points(syms, assumptions, n_points * 3, seed=seed)
    agree = defined = 0
    for pt in pts:
        if not (_real_at(mutant_side, pt) and _real_at(derived, pt)):
            continue
        va, vb = _value(mutant_side, pt), _value(derived, pt)
        if _bad(va) or _bad(vb):
            continue
        defined += 1
        if isinstance(va, sp.MatrixBase):
            diffs = [sp.expand(x - y) for x, y in zip(va, vb)]
        else:
            diffs = [va - vb]
        undecided = False
        for d in diffs:
            nz = _certainly_nonzero(sp.expand(d) if not d.is_Rational else d)
            if nz is True:
                return False, "differs at " + ", ".join(f"{k}={v}" for k, v in sorted(pt.items(), key=lambda kv: kv[0].name))
            if nz is None:
                undecided = True
        if not undecided:
            agree += 1
        if agree >= n_points:
            return True, f"agrees exactly at {agree} rational points"
    if pts and not defined:
        return None, UNDEFINED + f"the mutant is not real at any of {len(pts)} points of the domain"
    return (True, f"agrees at {agree} rational points") if agree >= 3 else (None, f"only {agree} points decided")


def _relation_at(rel, pt):
    """Truth of a relation at a point: ``True``/``False`` when certain, else ``None``
    (also ``None`` where a side is not real: see :func:`_real_at`)."""
    if not (_real_at(rel.lhs, pt) and _real_at(rel.rhs, pt)):
        return None
    d = (rel.lhs - rel.rhs).xreplace(pt)
    if _bad(d):
        return None
    d = sp.expand(d) if not d.is_Rational else d
    nz = _certainly_nonzero(d)
    if nz is None:
        return None
    if nz is False:
        sign = 0
    else:
        from ...decision.exact.intervals import enclose

        lo, hi = enclose(d, prec=256) if not d.is_Rational else (d, d)
        sign = 1 if lo > 0 else -1
    op = rel.rel_op
    return {"<": sign < 0, "<=": sign <= 0, ">": sign > 0, ">=": sign >= 0}[op]


#: prefix of the oracle's reason for a mutant that is not a real statement on the domain
UNDEFINED = "undefined: "
#: prefix of the oracle's reason when only the prover could establish truth
BY_PROVER = "true by the prover (no counterexample among exact points; no independent proof): "


def oracle_holds(rel, assumptions, n_points=300, seed=2):
    """Truth of the statement ``for all points of the domain: rel``.

    A certain counterexample among exact rational points (plus points next to the real roots of
    the relation's numerator) makes it false.  Otherwise, for one variable, SymPy's
    ``solve_univariate_inequality`` (independent of the project's prover) decides whether the
    domain lies in the solution set; where it cannot, the prover's VERIFIED is taken (the brief's
    "exact evaluation at rational points plus the prover"), marked :data:`BY_PROVER`.
    A relation that is not real at any sample point is undefined.
    """
    syms = sorted(rel.free_symbols, key=lambda s: s.name)
    if not syms:
        v = _relation_at(rel, {})
        return (v, f"constant relation, exactly {v}") if v is not None else (None, "constant, undecided")
    pts = sample_points(set(syms), assumptions, n_points, seed=seed)
    if len(syms) == 1:
        pts = _near_roots(rel, syms[0], assumptions) + pts
    defined = 0
    for pt in pts:
        v = _relation_at(rel, pt)
        if v is False:
            return False, "counterexample " + ", ".join(f"{k}={v}" for k, v in sorted(pt.items(), key=lambda kv: kv[0].name))
        if v is True:
            defined += 1
        elif not (_real_at(rel.lhs, pt) and _real_at(rel.rhs, pt)):
            continue
    if pts and not defined:
        return None, UNDEFINED + f"the relation is not real at any of {len(pts)} points of the domain"
    if len(syms) == 1:
        x = syms[0]
        dom = _interval_domain(x, assumptions)
        if dom is not None:
            try:
                sol = sp.solve_univariate_inequality(rel, x, relational=False, domain=dom)
            except Exception:  # noqa: BLE001 - SymPy's solver gives up in many ways
                sol = None
            if sol is not None:
                if dom.is_subset(sol):
                    return True, f"sympy.solve_univariate_inequality: {dom} is in the solution set {sol}"
                return False, f"sympy.solve_univariate_inequality: solution set {sol} misses part of {dom}"
    from ...decision.exact.decide import holds

    try:
        out = holds(rel, assumptions)
    except Exception as exc:  # noqa: BLE001
        return None, f"no counterexample; no decision ({type(exc).__name__})"
    if out.verdict is VERIFIED:
        return True, BY_PROVER + out.method
    if out.counterexample:
        pt = {x: sp.Rational(out.counterexample[x.name]) for x in syms if x.name in out.counterexample}
        if len(pt) == len(syms) and _relation_at(rel, pt) is False:
            return False, f"prover's counterexample re-checked exactly: {out.counterexample}"
    return None, f"no counterexample among {len(pts)} exact points; no decision"


def _interval_domain(x, assumptions):
    dom = sp.Interval(-sp.oo, sp.oo)
    if x.is_positive:
        dom = sp.Interval.open(0, sp.oo)
    elif x.is_negative:
        dom = sp.Interval.open(-sp.oo, 0)
    for a in assumptions:
        if not isinstance(a, sp.core.relational.Relational) or a.free_symbols - {x}:
            if isinstance(a, sp.core.relational.Relational) and not a.free_symbols & {x}:
                continue
            return None
        try:
            s = sp.solve_univariate_inequality(a, x, relational=False)
        except Exception:  # noqa: BLE001
            return None
        dom = dom.intersect(s)
    return dom


def _near_roots(rel, x, assumptions):
    """Rational points next to the real roots of the relation's numerator (sign changes)."""
    try:
        num = sp.fraction(sp.together(rel.lhs - rel.rhs))[0]
        if num.has(sp.Pow) and any(not p.exp.is_Integer for p in num.atoms(sp.Pow)):
            return []
        roots = [r for r in sp.Poly(num, x).real_roots()]
    except Exception:  # noqa: BLE001 - only a heuristic source of sample points
        return []
    pts = []
    for r in roots:
        from fractions import Fraction

        fr = Fraction(str(sp.N(r, 30))).limit_denominator(10**9)
        c = sp.Rational(fr.numerator, fr.denominator)
        for eps in (sp.Rational(1, 10**6), sp.Rational(1, 100), sp.Rational(1, 3)):
            for v in (c - eps, c + eps, c):
                pt = {x: v}
                if all(a.xreplace(pt) is sp.true for a in assumptions) and _domain_ok(x, v):
                    pts.append(pt)
    return pts


def _domain_ok(x, v):
    k = _domain_of(x)
    return {"pos": v > 0, "neg": v < 0, "nonneg": v >= 0, "nonpos": v <= 0, "real": True}[k]
