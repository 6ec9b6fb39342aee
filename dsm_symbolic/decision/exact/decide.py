"""Decision procedures that turn a (paper, derived) pair or a statement into an Outcome.

Every route here is exact or rigorous:

* rational identities: ``cancel(paper - derived) == 0`` (a canonical form of rational
  functions, so this is a decision, not a heuristic); a nonzero difference is refuted at an exact
  rational point where both sides are defined and differ;
* expressions with radicals or absolute values: zero with every radical taken as a new symbol,
  else equal squares with the radicals eliminated and equal signs, else SymPy's ``cancel``
  (radicals as generators), else the prover;
* statements (inequalities, implications): the prover (:mod:`dsm_symbolic.decision.prover`, two
  independent methods that must agree);
* printed decimals: rigorous interval enclosures (python-flint ``arb``) of the formula decide
  whether the printed digits are the correctly rounded value.
"""

from __future__ import annotations

import sympy as sp

from ...verdicts.registry import ERRATUM, REFUTED, UNDECIDED, VERIFIED, Outcome
from .exponentials import has_transcendental
from .points import certified_in_domain, certified_difference_point, rational_points
from .radicals import equal_modulo_radicals
from .ratfunc import cancel, factor, numer_denom


def _has_radicals(e):
    return bool(e.atoms(sp.Abs)) or any(
        isinstance(p, sp.Pow) and not p.exp.is_Integer for p in e.atoms(sp.Pow)) or e.has(sp.sign)


def find_difference_point(a, b, assumptions=(), symbols=None, tries=400):
    """An exact rational point (satisfying the assumptions) where ``a != b``, both defined.

    Points are drawn from a fixed pseudo-random sequence (seeded, so runs repeat) of small
    rationals, distinct per variable so that swapped variables are told apart; positive and
    negative symbols get values of their sign.  Exact evaluation, so a returned point proves
    that ``a`` and ``b`` differ.  Returns ``None`` if none was found.
    """
    syms = sorted(symbols or (a.free_symbols | b.free_symbols), key=lambda s: s.name)
    for point in rational_points(syms, tries):
        # each assumption certified at the point (exactly, or an arb ball): SymPy's ``subs`` of
        # a relation asks its assumptions system, seconds per point on a delay's conditions
        if not certified_in_domain(point, assumptions):
            continue
        va, vb = a.xreplace(point), b.xreplace(point)
        if va.has(sp.zoo, sp.nan, sp.oo, -sp.oo) or vb.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
            continue
        if _differs(va - vb):
            return {s.name: str(v) for s, v in point.items()}
    return None


def _differs(d):
    """Is the real constant ``d`` certainly nonzero?  Rationals exactly; radicals by an arb
    enclosure that excludes 0 (rigorous); anything else is not claimed."""
    d = cancel(d) if not _has_radicals(d) else d
    if d.is_Rational:
        return d != 0
    if d.is_number and d.has(sp.I):
        # a complex constant (a frequency response at a point): nonzero iff its real or its
        # imaginary part is, each decided as a real constant
        re_, im_ = (sp.expand(p) for p in d.as_real_imag())
        if not (re_.has(sp.I) or im_.has(sp.I)):
            return _differs(re_) or _differs(im_)
        return False
    try:
        from .intervals import enclose

        lo, hi = enclose(d)
    except (ValueError, TypeError):
        return False
    return lo > 0 or hi < 0


def equal(paper, derived, assumptions=(), *, correction=None, why=""):
    """Decide ``paper == derived`` (identically, under the assumptions).

    Rational functions: canonical ``cancel``.  Otherwise the prover decides ``Eq``.

    A mismatch is REFUTED, with the differing term and an exact point where the two differ --
    unless the claim documents a ``correction`` (parsed from LaTeX written in ``proofs/``) and
    that correction is itself VERIFIED equal to the derived expression: then the printed text is
    a documented ERRATUM whose corrected form has been checked.  A mutated paper therefore gives
    REFUTED, and an erratum is never taken on trust.
    """
    if isinstance(paper, sp.MatrixBase) or isinstance(derived, sp.MatrixBase):
        return _equal_matrix(sp.Matrix(paper), sp.Matrix(derived), assumptions, why=why)
    from ...errors import ProverError

    try:
        out = _equal_core(paper, derived, assumptions, why)
    except ProverError:  # the prover takes no sign(x): the cases of x's sign may settle it
        out = _equal_by_sign_cases(paper, derived, assumptions, why)
        if out is None:
            raise
    if out.verdict is UNDECIDED:
        out = _equal_by_sign_cases(paper, derived, assumptions, why) or out
    if out.verdict is not REFUTED:
        return out
    out.corrected = derived
    if correction is not None:
        fix = _equal_core(correction, derived, assumptions, "")
        if fix.verdict is VERIFIED:
            out.verdict = ERRATUM
            out.corrected = correction
            out.why = (why or "the printed expression differs from the derived one") + \
                "; the documented correction equals the derived expression (" + fix.method + ")"
    return out


def _equal_by_sign_cases(paper, derived, assumptions, why):
    """``|x|`` and ``sign(x)`` of one real symbol of unknown sign, decided case by case: ``x = t``
    and ``x = -t`` with ``t > 0``, and ``x = 0`` (``|\\sigma|^{1/2}\\sign(\\sigma)|\\sigma|^{1/2} =
    \\sigma``).  VERIFIED when every case is; REFUTED only with a point of some case where the
    sides differ, mapped back to ``x``; None otherwise (the caller keeps its verdict)."""
    both = sp.Add(paper, derived) if not isinstance(paper, sp.MatrixBase) else None
    if both is None:
        return None
    from ...errors import ProverError

    xs = sorted({f.args[0] for f in both.atoms(sp.Abs, sp.sign)
                 if isinstance(f.args[0], sp.Symbol) and f.args[0].is_real
                 and f.args[0].is_positive is None and f.args[0].is_negative is None}, key=str)
    if len(xs) != 1:
        return None
    x = xs[0]
    t = sp.Symbol(f"{x.name}_case", positive=True)
    outs = []
    for value, back in ((t, 1), (-t, -1), (sp.Integer(0), 0)):
        a, b = paper.xreplace({x: value}), derived.xreplace({x: value})
        A = tuple(c.xreplace({x: value}) if isinstance(c, sp.Basic) else c for c in assumptions)
        if any(c is sp.false for c in A):
            outs.append(VERIFIED)  # no point of the domain in this case
            continue
        try:
            r = _equal_core(a, b, tuple(c for c in A if c is not sp.true), why)
        except ProverError:
            return None
        if r.verdict is REFUTED:
            if not r.counterexample:
                return None
            point = dict(r.counterexample)
            tv = point.pop(t.name, None)
            if back and tv is None:
                return None
            point[x.name] = "0" if not back else (tv if back > 0 else str(-sp.Rational(tv)))
            return Outcome(REFUTED, "exact, by the sign of " + x.name, paper, derived, tuple(assumptions),
                           counterexample=point, differing_term=r.differing_term,
                           why=why or "the printed expression differs from the derived one")
        outs.append(r.verdict)
    if all(v is VERIFIED for v in outs):
        return Outcome(VERIFIED, f"exact, case by case: {x.name} > 0, < 0, = 0", paper, derived,
                       tuple(assumptions),
                       why=why or "equal in each case")
    return None


def _min_max_as_abs(e):
    """``Max(a, b) = (a + b + |a - b|)/2`` and ``Min(a, b) = (a + b - |a - b|)/2`` (nested for
    more arguments): ``cancel`` takes a Min or Max for an unrelated variable, so that
    ``Max(a, b) + Min(a, b) = a + b`` would look false."""
    if not isinstance(e, sp.Basic) or not e.has(sp.Min, sp.Max):
        return e

    def pair(cls, args):
        a = args[0]
        for b in args[1:]:
            a = (a + b + (1 if cls is sp.Max else -1) * sp.Abs(a - b)) / 2
        return a

    return e.replace(lambda x: isinstance(x, (sp.Min, sp.Max)), lambda x: pair(type(x), x.args))


def _opaque(e):
    """Does ``e`` hold a function that ``cancel`` treats as an unrelated variable (``|x|``,
    ``sign(x)``, an undefined function)?  A nonzero ``cancel`` then proves nothing by itself."""
    return bool(e.atoms(sp.Function))


def _real_on_domain(e, assumptions):
    """True if ``e`` (free of ``I``) is real wherever it is defined on the domain: real symbols,
    numbers, ``pi``, sums, products, integer powers, ``|.|`` and powers with a rational
    exponent of bases the prover shows ``>= 0`` under the assumptions.  False means only "not shown"."""
    if e.is_Number or e is sp.pi or e is sp.E:
        return e.is_real is True
    if e.is_Symbol:
        return e.is_real is True
    if isinstance(e, (sp.Add, sp.Mul)) or isinstance(e, sp.Abs):
        return all(_real_on_domain(a, assumptions) for a in e.args)
    if isinstance(e, sp.Pow):
        if not _real_on_domain(e.base, assumptions) or not e.exp.is_Rational:
            return False
        if e.exp.is_Integer:
            return True
        # a principal root of a negative number is complex, odd roots too ((-8)^(1/3))
        from ...errors import ProverError
        try:
            return prove(e.base >= 0, assumptions).verdict is VERIFIED
        except ProverError:
            return False
    return False


def _complex_moduli(e, assumptions):
    """``e`` with every ``|u + i v|`` written ``sqrt(u^2 + v^2)``, where ``u`` and ``v`` (free of
    ``I``) are shown real on the domain (:func:`_real_on_domain`); any other ``|.|`` of a complex
    expression is left as it is.  ``|z|^2 = z^2`` holds for real ``z`` only, so the decisions
    after this one may then treat every ``|.|`` as the modulus of a real expression."""
    if not isinstance(e, sp.Basic) or not any(a.args[0].has(sp.I) for a in e.atoms(sp.Abs)):
        return e
    j = sp.Dummy("j")
    reps = {}
    for ab in e.atoms(sp.Abs):
        z = _complex_moduli(ab.args[0], assumptions).xreplace({sp.I: j})
        if not z.has(j):
            continue
        try:
            poly = sp.Poly(sp.expand(z), j)
        except sp.PolynomialError:
            continue
        parts = [sp.Integer(0), sp.Integer(0)]
        for (k,), c in poly.terms():
            parts[k % 2] += (-1) ** (k // 2) * c   # j^k = (-1)^(k//2) j^(k%2)
        if any(p.has(j) or not _real_on_domain(p, assumptions) for p in parts):
            continue
        reps[ab] = sp.sqrt(sp.expand(parts[0] ** 2 + parts[1] ** 2))
    return e.xreplace(reps)


def _equal_core(paper, derived, assumptions, why):
    original = (paper, derived)
    paper, derived = _min_max_as_abs(paper), _min_max_as_abs(derived)
    paper, derived = _complex_moduli(paper, assumptions), _complex_moduli(derived, assumptions)
    raw = paper - derived
    if isinstance(raw, sp.Basic) and raw.has(sp.Limit, sp.Derivative, sp.Integral):
        # an operation left unevaluated (a limit of an implicitly defined quantity): ``cancel``
        # would take it for one more variable and refute a true identity
        return Outcome(UNDECIDED, "unevaluated operation", paper, derived, tuple(assumptions),
                       why="the expression holds a limit, derivative or integral that was not "
                           "evaluated")
    if has_transcendental(raw):
        return _equal_in_exponentials(paper, derived, assumptions, why)
    squared_tried = False
    if _has_radicals(raw) and not raw.has(sp.sign):
        # SymPy's cancel of an expression with radicals is the slow step of such an identity
        # (a tenth of a second): first the cheap decisions that do not need it
        if _zero_with_opaque_radicals(raw):
            return Outcome(VERIFIED, "exact: cancel(paper - derived) = 0", paper, derived,
                           tuple(assumptions), why=why or "identical expressions")
        # a false identity differs at almost any point, and one certified point settles it,
        # where squaring the sides may take minutes (:mod:`.points`)
        point = certified_difference_point(paper, derived, assumptions, recheck=original)
        if point is not None:
            return Outcome(REFUTED, "exact: differ at a rational point (radicals enclosed by arb)",
                           paper, derived, tuple(assumptions), counterexample=point,
                           differing_term=raw,
                           why=why or "the printed expression differs from the derived one")
        if equal_modulo_radicals(paper, derived):
            return Outcome(VERIFIED, "exact: paper - derived = 0 modulo y^2 = radicand", paper, derived,
                           tuple(assumptions), why=why or "equal with each square root's square its radicand")
        squared = _equal_by_squares(paper, derived, assumptions, why)
        if squared is not None:
            return squared
        squared_tried = True
    diff = cancel(raw)
    if not _has_radicals(diff):
        if diff == 0:
            return Outcome(VERIFIED, "exact: cancel(paper - derived) = 0", paper, derived,
                           tuple(assumptions), why=why or "identical rational functions")
        point = find_difference_point(paper, derived, assumptions)
        if point is None and _opaque(diff):
            return Outcome(UNDECIDED, "cancel(paper - derived) != 0, no differing point", paper,
                           derived, tuple(assumptions),
                           why="the sides differ as rational functions of " + ", ".join(
                               sorted(sp.sstr(f) for f in diff.atoms(sp.Function))[:3])
                           + ", but no point where they differ was found (those functions are "
                           "related, so a different form proves nothing)")
        return Outcome(REFUTED, "exact: cancel(paper - derived) != 0", paper, derived,
                       tuple(assumptions), counterexample=point, differing_term=factor(diff),
                       why=why or "the printed expression differs from the derived one")
    if diff.has(sp.sign):
        opaque = _equal_with_opaque_sign(paper, derived, diff, assumptions, why)
        if opaque is not None:
            return opaque
    squared = None if squared_tried else _equal_by_squares(paper, derived, assumptions, why)
    if squared is not None:
        return squared
    res = prove(sp.Eq(paper, derived), assumptions)
    res.paper, res.derived = paper, derived
    if res.verdict is VERIFIED:
        res.why = why or res.why
    elif res.verdict is REFUTED:
        res.differing_term = factor(diff)
    return res


def _equal_in_exponentials(paper, derived, assumptions, why):
    """Sides with exponentials or trigonometric functions of the parameters (a delay's
    ``e^{-theta s}``, ``cos(w theta)``): VERIFIED if the difference is zero as a rational function
    of the exponentials (:func:`dsm_symbolic.decision.exact.exponentials.zero_in_exponentials`, exact); REFUTED
    only at an exact rational point where the two sides differ (the functions enclosed by arb),
    else UNDECIDED.  ``cancel`` alone would take ``cos(2u)`` and ``cos(u)`` for unrelated."""
    from .exponentials import zero_in_exponentials

    if zero_in_exponentials(paper - derived):
        return Outcome(VERIFIED, "exact: paper - derived = 0 in the exponentials e^(i u)", paper, derived,
                       tuple(assumptions), why=why or "identical expressions in the exponentials")
    point = find_difference_point(paper, derived, assumptions)
    if point is None:
        return Outcome(UNDECIDED, "exponentials: not identical, no point found", paper, derived,
                       tuple(assumptions), why="the difference is not zero as a rational function of the "
                       "exponentials, and no exact point where the sides differ was found")
    return Outcome(REFUTED, "exact: differ at a rational point (functions enclosed by arb)", paper, derived,
                   tuple(assumptions), counterexample=point, differing_term=paper - derived,
                   why=why or "the printed expression differs from the derived one")


def _zero_with_opaque_radicals(e):
    """True if ``e`` is identically 0 with every ``|.|`` and every radical (a power with a
    non-integer exponent) taken as a new symbol: a rational function of independent symbols
    that vanishes identically vanishes at any values of them, these included.  False means
    only "not shown" (relations such as ``sqrt(x)^2 = x`` are not used)."""
    from .ratfunc import is_zero

    reps = {a: sp.Dummy("r") for a in e.atoms(sp.Abs)}
    reps.update({p: sp.Dummy("r") for p in e.atoms(sp.Pow) if not p.exp.is_Integer})
    return is_zero(e.xreplace(reps)) is True


def _equal_with_opaque_sign(paper, derived, diff, assumptions, why):
    """Identities with ``sign(.)``: each ``sign(e)`` becomes a new symbol (a function of ``e``
    alone, so equal arguments give equal values).  If the difference cancels to 0 the sides are
    identical; otherwise an exact point where they differ (``sign`` evaluated exactly) refutes.
    Returns None if neither is shown (no point found, or radicals remain)."""
    reps = {a: sp.Dummy("sgn") for a in diff.atoms(sp.sign)}
    d = cancel(diff.xreplace(reps))
    if _has_radicals(d):
        return None
    if d == 0:
        return Outcome(VERIFIED, "exact: cancel(paper - derived) = 0 with sign(.) kept as a function",
                       paper, derived, tuple(assumptions), why=why or "identical expressions")
    point = find_difference_point(paper, derived, assumptions)
    if point is None:
        return None
    return Outcome(REFUTED, "exact: differ at a rational point (sign evaluated exactly)", paper, derived,
                   tuple(assumptions), counterexample=point, differing_term=factor(diff),
                   why=why or "the printed expression differs from the derived one")


def nonnegative_by_construction(e):
    """True if ``e`` is a product of factors each >= 0 wherever defined: positive numbers and
    symbols, ``pi``, ``|.|``, principal square roots, even integer powers, and their powers.
    A structural rule, so it is sound; it answers False when it cannot tell."""
    if e.is_Number:
        return bool(e >= 0)
    if e is sp.pi or e is sp.E:
        return True
    if e.is_Symbol:
        return bool(e.is_nonnegative)
    if isinstance(e, sp.Abs):
        return True
    if isinstance(e, sp.Pow):
        if e.exp.is_Rational and e.exp.q == 2:
            return True  # r^(k/2), k odd: a power of the principal root, >= 0 where real
        if e.exp.is_Integer and e.exp % 2 == 0:
            return True
        if e.exp.is_Integer:
            return nonnegative_by_construction(e.base)
        return False
    if isinstance(e, sp.Mul):
        return all(nonnegative_by_construction(f) for f in e.args)
    return False


def _equal_by_squares(a, b, assumptions, why):
    """``a == b`` via ``a^2 == b^2`` and equal signs.

    Reduction (each step exact and sound):

    1. every ``|e|`` and every square root ``r^(k/2)`` in ``a`` or ``b`` is replaced by a new
       symbol: ``|e| -> y`` with ``y^2 = e^2``, ``r^(k/2) -> y^k`` with ``y^2 = r``;
    2. the numerator of ``a^2 - b^2`` is reduced with ``y^2 -> radicand`` for each ``y``; if it
       cancels to 0, then ``a^2 = b^2`` wherever both are defined (the relations hold there);
    3. if moreover ``a, b >= 0`` (or both ``<= 0``) on the domain (the prover), ``a = b`` there.

    Returns None when the reduction does not decide (the caller falls back to the prover).
    """
    rel = {}  # atom -> (y, radicand)
    reps = {}
    for e in (a, b):
        for ab in e.atoms(sp.Abs):
            if ab not in reps:
                y = sp.Dummy("y")
                rel[y] = ab.args[0] ** 2
                reps[ab] = y
    bases = {}
    for e in (a, b):
        for p in e.atoms(sp.Pow):
            if p.exp.is_Rational and p.exp.q == 2 and p not in reps:
                if p.base not in bases:
                    y = sp.Dummy("y")
                    rel[y] = p.base
                    bases[p.base] = y
                reps[p] = bases[p.base] ** int(p.exp * 2)
    if not reps:
        return None
    # radicands may themselves hold radicals: give up on nesting
    if any(r.atoms(sp.Abs) or any(q.exp.is_Rational and not q.exp.is_Integer for q in r.atoms(sp.Pow))
           for r in rel.values()):
        return None
    a_y, b_y = a.xreplace(reps), b.xreplace(reps)
    if a_y.atoms(sp.Abs) or b_y.atoms(sp.Abs):
        return None
    num, _ = numer_denom(a_y**2 - b_y**2)
    for y, r in rel.items():
        if not num.has(y):
            continue
        P = sp.Poly(num, y)
        num = sp.expand(sum(c * r ** (k // 2) * y ** (k % 2) for (k,), c in P.terms()))
    if cancel(num) != 0:
        return None
    by_construction = [nonnegative_by_construction(e) for e in (a, b)]
    if all(by_construction):
        return Outcome(VERIFIED, "exact: a^2 - b^2 = 0 modulo y^2 = radicand; both sides products of "
                       "nonnegative factors", a, b, tuple(assumptions),
                       why=why or "equal squares (exact, radicals eliminated) and both sides >= 0 by construction")
    # a side that is >= 0 by construction needs no proof, and then only ">= 0" can hold for both
    # (both <= 0 would make that side 0, a case the ">= 0" branch covers as well)
    for sgn in ((1,) if any(by_construction) else (1, -1)):
        res = prove(sp.And(*[sgn * e >= 0 for e, known in zip((a, b), by_construction) if not known]),
                    assumptions)
        if res.verdict is VERIFIED:
            return Outcome(VERIFIED, "exact: a^2 - b^2 = 0 modulo y^2 = radicand; signs by "
                           + res.method.replace("prover: ", "prover "),
                           a, b, tuple(assumptions), certificate=res.certificate,
                           why=why or f"equal squares (exact, radicals eliminated) and both sides "
                                      f"{'>=' if sgn > 0 else '<='} 0 on the domain")
    return None


def _equal_matrix(paper, derived, assumptions, *, why):
    if paper.shape != derived.shape:
        return Outcome(REFUTED, "exact: shapes differ", paper, derived, tuple(assumptions),
                       corrected=derived, why=f"printed shape {paper.shape}, derived shape {derived.shape}")
    for idx in range(len(paper)):
        out = equal(paper[idx], derived[idx], assumptions)
        if out.verdict is not VERIFIED:
            i, j = divmod(idx, paper.cols)
            out.paper, out.derived = paper, derived
            out.why = f"entry ({i + 1}, {j + 1}) differs: " + (out.why or "")
            out.corrected = derived
            return out
    return Outcome(VERIFIED, "exact: entrywise cancel(paper - derived) = 0", paper, derived,
                   tuple(assumptions), why=why or f"all {len(paper)} entries identical")


def prove(statement, assumptions=(), **kw):
    """Run the prover and wrap its result in an Outcome (certificate kept); a statement of
    constants holding certified numbers by their enclosures instead (:mod:`.constants`)."""
    from ..prover.core import prove as _prove
    from . import constants

    if constants.applies(statement, assumptions):
        return constants.decide(statement, assumptions)

    r = _prove(statement, assumptions=tuple(assumptions), **kw)
    out = Outcome(r.verdict, f"prover: {r.method}", None, statement, tuple(assumptions),
                  counterexample=r.counterexample, certificate=r.to_json(),
                  why=getattr(r, "reason", "") or "")
    if out.verdict is VERIFIED and assumptions and _no_point(assumptions, kw):
        out.verdict = UNDECIDED
        out.why = ("the assumptions and the declarations of the symbols leave no point: the "
                   "statement holds only vacuously [" + out.why + "]")
    return out


def _no_point(assumptions, kw):
    """Is the domain the assumptions (and the symbols' declarations) describe empty, proved?
    (A statement is then VERIFIED vacuously, which says nothing about the paper.)  ``False``
    where a point is found or the question stays open."""
    from ...errors import ProverError
    from ..prover.core import prove_exists

    try:
        res = prove_exists(sp.And(*assumptions), (), **{k: v for k, v in kw.items() if k == "timeout"})
    except (ProverError, ValueError, TypeError):
        return False
    return res.verdict is REFUTED


def holds(statement, assumptions=(), *, false_verdict=REFUTED, **kw):
    """Decide a quantified statement (for all points of the domain)."""
    out = prove(statement, assumptions, **kw)
    if out.verdict is REFUTED:
        out.verdict = false_verdict
    return out


# ------------------------------------------------------------------ printed decimals


def decimal_places(text):
    """Decimals of a printed number's resolution (``6.31e-4``: 6; see :mod:`.latex.printed`)."""
    from ...reading.latex.printed import decimal_places as places

    return places(text)


def rounds_to(expr, printed: str, *, prec=128):
    """Is the exact value ``expr`` (a real constant) printed correctly as ``printed``?

    The printed number with ``d`` decimals stands for the interval ``printed +- 5 10^{-d-1}``.
    ``expr`` is enclosed in an arb ball; VERIFIED if the ball lies inside, REFUTED if it lies
    outside, UNDECIDED if it straddles an end (never at the precision used here).
    """
    from .intervals import enclose

    from ...reading.latex.printed import accepted

    d = decimal_places(printed)
    p, half = accepted(printed)
    lo, hi = enclose(expr, prec=prec)
    v_lo, v_hi = p - half, p + half
    cert = {"printed": printed, "decimals": d, "enclosure": [str(lo), str(hi)],
            "accepted_interval": [str(v_lo), str(v_hi)]}
    if lo >= v_lo and hi <= v_hi:
        return VERIFIED, cert
    if hi < v_lo or lo > v_hi:
        return REFUTED, cert
    return UNDECIDED, cert
