"""Mutation testing of the checker: is every false variant of a printed claim refuted?

Each *target* is one claim of the paper whose decision compares a printed side with a derived
side: an identity ``printed == derived`` decided by :func:`dsm_symbolic.decide.equal`, or a
printed inequality decided by :func:`dsm_symbolic.decide.holds`.  The printed side is the
expression the claim itself parsed from the paper's LaTeX display (``Outcome.paper``, or the
printed relation), and the derived side comes from the composed models through
:class:`dsm_symbolic.context.Context`, exactly as in ``make proofs``.

A *mutant* is the printed side with one local change of its expression tree (the operators of
:data:`OPERATORS`): a sign flip of a term or of a power's base, a changed coefficient, a
changed exponent, a dropped term, a swapped pair of variables, a dropped absolute value, a
swapped or weakened inequality.  Some mutants are equivalent to the original (the negated base
of an even power, ``<`` weakened to ``<=`` where equality never holds): those are true and must
be accepted.  Each mutant is then decided twice:

* the **oracle** decides its truth independently of the checker: exact evaluation at rational
  points inside the assumptions (a difference is certain: exact rationals, or a rigorous arb
  enclosure that excludes zero); a mutant that agrees at every point is true (an equivalent
  mutant).  For inequalities the oracle looks for a counterexample among exact rational points
  and otherwise asks SymPy's univariate inequality solver (independent of the project's
  prover) whether the domain lies in the solution set;
* the **checker** is the claim's own decision code (``decide.equal`` / ``decide.holds`` with the
  claim's derived side and assumptions) applied to the mutated printed side.

A false mutant is *killed* when the checker returns REFUTED or ERRATUM; a *false VERIFIED* (the
checker accepting a false mutant) is the failure this measures.  A true mutant must be
VERIFIED.  ``dsm mutants`` prints the kill rate and the survivors.
"""

from __future__ import annotations

import itertools
import random
import time
from dataclasses import dataclass, field

import sympy as sp

from .claims import ERRATUM, REFUTED, UNDECIDED, VERIFIED

# --------------------------------------------------------------------------- targets


@dataclass
class Target:
    """One printed side and everything its claim's decision uses.

    Attributes
    ----------
    claim_id, label : str
        The claim and the display its printed side was read from.
    kind : str
        ``"equal"`` (``printed == derived``) or ``"holds"`` (a printed relation).
    printed : sympy object
        The printed side as the claim parsed it (expression, matrix or relation).
    derived : sympy object or None
        The derived side (``None`` for ``"holds"``).
    assumptions : tuple
        The SymPy relations the claim decides under.
    original : str
        The claim's verdict for the unmutated printed side.
    """

    claim_id: str
    label: str | None
    kind: str
    printed: object
    derived: object
    assumptions: tuple
    original: str = ""


def _is_plain(e):
    """An expression or matrix without undefined functions (what the mutation operators take)."""
    if isinstance(e, sp.MatrixBase):
        return all(_is_plain(x) for x in e)
    if not isinstance(e, sp.Expr):
        return False
    return not e.atoms(sp.core.function.AppliedUndef) and not e.has(sp.Integral, sp.Limit)


def targets_from_results(results, ctx=None):
    """Targets from the results of :func:`dsm_symbolic.claims.run`.

    A claim is a target when it behaves as specified (its verdict is its expected verdict) and
    its outcome carries a printed and a derived side that ``decide.equal`` compares, or (kind
    ``inequality``) a relation printed in its display that ``decide.holds`` decides.
    Re-deciding the unmutated side must reproduce the claim's verdict, so the target is the
    claim's own decision and nothing else.  With ``ctx`` a relation counts as printed only if
    it is one of the relations of the display's rows (a derived statement is no target).
    """
    from .decide import equal, holds

    out = []
    for r in results:
        o = r.outcome
        c = r.claim
        if not r.ok:
            continue
        if o.paper is not None and o.derived is not None and _is_plain(o.paper) and _is_plain(o.derived):
            again = equal(o.paper, o.derived, o.assumptions)
            if _norm(again.verdict) != _norm(o.verdict):
                continue
            out.append(Target(c.id, c.label, "equal", o.paper, o.derived, tuple(o.assumptions),
                              str(o.verdict)))
        elif (c.kind == "inequality" and o.paper is None and isinstance(o.derived, sp.core.relational.Relational)
              and not isinstance(o.derived, (sp.Eq, sp.Ne)) and _is_plain(o.derived.lhs)
              and _is_plain(o.derived.rhs) and c.label):
            if ctx is not None and not _printed(ctx, c.label, o.derived):
                continue
            again = holds(o.derived, o.assumptions)
            if again.verdict is not o.verdict:
                continue
            out.append(Target(c.id, c.label, "holds", o.derived, None, tuple(o.assumptions),
                              str(o.verdict)))
    return out


_OPS = {"<": sp.Lt, ">": sp.Gt, "\\le": sp.Le, "\\ge": sp.Ge}


def _printed(ctx, label, rel):
    """Is ``rel`` one of the order relations printed in the display ``label``?"""
    from .context import canon as _canon

    def canon(e):
        return _canon(e, getattr(ctx.paper, "notation", None))

    try:
        disp = ctx.paper.display(label)
        chains = list(disp.row_chains()) + list(disp.chains())
    except Exception:  # noqa: BLE001 - a display we cannot read holds no printed relation
        return False
    want = canon(rel)
    for ch in chains:
        for k, op in enumerate(ch.relations):
            if op in _OPS and k + 1 < len(ch.parts):
                try:
                    cand = _OPS[op](canon(ch.parts[k]), canon(ch.parts[k + 1]))
                except TypeError:
                    continue
                if cand == want:
                    return True
    return False


def _norm(v):
    return "false" if v in (REFUTED, ERRATUM) else str(v)


def paper_targets(ctx=None, client=None, *, results=None):
    """The targets of a paper's claims (decides the claims with a label once).

    ``results`` (of :func:`dsm_symbolic.claims.run` on the whole registry, with ``ctx``) are
    used instead of deciding the claims again.
    The claims and the context are the client's (default: :func:`dsm_symbolic.client.default_client`)."""
    from . import claims as C
    from .client import default_client

    client = client or default_client()
    ctx = ctx or client.context()
    registry = client.registry()
    wanted = [c.id for c in registry if c.label and c.kind in ("equation", "definition", "inequality")]
    ids, todo = set(), list(wanted)
    while todo:  # the claims they rest on, so the dependency rule sees every verdict
        i = todo.pop()
        if i in ids or i not in registry:
            continue
        ids.add(i)
        todo.extend(registry[i].depends_on)
    if results is None:
        results = C.run(registry, ctx, ids=[c.id for c in registry if c.id in ids])
    return targets_from_results([r for r in results if r.claim.id in set(wanted)], ctx)


# --------------------------------------------------------------------------- mutation operators


@dataclass
class Mutant:
    """One mutant: the target, the mutated printed side and what changed."""

    target: Target
    printed: object
    operator: str
    description: str
    truth: bool | None = None
    truth_method: str = ""
    verdict: str = ""
    checker_method: str = ""
    seconds: float = 0.0
    extra: dict = field(default_factory=dict)

    @property
    def id(self):
        return f"{self.target.claim_id}#{self.operator}:{self.description}"


def _positions(e, path=()):
    """Every subexpression with its path of argument indices (preorder)."""
    yield path, e
    if isinstance(e, (sp.Add, sp.Mul, sp.Pow, sp.Abs)) or (isinstance(e, sp.Function) and e.args):
        for i, a in enumerate(e.args):
            yield from _positions(a, path + (i,))


def _replace(e, path, new):
    if not path:
        return new
    args = list(e.args)
    args[path[0]] = _replace(args[path[0]], path[1:], new)
    return e.func(*args)


def _short(e, n=60):
    t = str(e)
    return t if len(t) <= n else t[: n - 3] + "..."


def expression_mutants(e):
    """``(operator, description, mutated)`` for every local change of the expression ``e``.

    Operators (each at every applicable node):

    * ``sign``: negate one term of a sum; negate the base of a power (equivalent when the
      exponent is even); negate the whole side;
    * ``coefficient``: a number ``c`` (not an exponent) becomes ``c + 1``, ``2 c``;
      the whole side is doubled;
    * ``exponent``: ``b^e`` becomes ``b^(e+1)``, ``b^(e-1)`` (never ``b^0``);
    * ``drop``: one term of a sum removed;
    * ``swap``: two free symbols exchanged;
    * ``abs``: an absolute value dropped (negating its argument is no mutant: SymPy
      writes ``|-a|`` as ``|a|``).
    """
    seen = {e}
    out = []

    def add(op, desc, m):
        if m in seen or m.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
            return
        seen.add(m)
        out.append((op, desc, m))

    pos = list(_positions(e))
    exponent_paths = {p + (1,) for p, x in pos if isinstance(x, sp.Pow)}
    add("sign", "negate the whole side", -e)
    add("coefficient", "double the whole side", 2 * e)
    for path, x in pos:
        if isinstance(x, sp.Add):
            for i, a in enumerate(x.args):
                add("sign", f"term {_short(a, 30)} -> {_short(-a, 30)}",
                    _replace(e, path, sp.Add(*[(-b if j == i else b) for j, b in enumerate(x.args)])))
                if len(x.args) >= 2:
                    add("drop", f"drop term {_short(a, 40)}",
                        _replace(e, path, sp.Add(*[b for j, b in enumerate(x.args) if j != i])))
        if isinstance(x, sp.Pow):
            b, ex = x.args
            if not (b.is_Number or b is sp.pi):
                add("sign", f"base of {_short(x, 30)} negated", _replace(e, path, sp.Pow(-b, ex)))
            if ex.is_Rational:
                for new in (ex + 1, ex - 1):
                    if new != 0:
                        add("exponent", f"{_short(x, 30)}: exponent {ex} -> {new}",
                            _replace(e, path, sp.Pow(b, new)))
        if isinstance(x, sp.Abs):
            a = x.args[0]
            add("abs", f"drop |.| of {_short(x, 30)}", _replace(e, path, a))
        if isinstance(x, sp.Rational) and path not in exponent_paths and x not in (0, -1):
            for new in (x + 1, 2 * x):
                add("coefficient", f"{x} -> {new}", _replace(e, path, new))
    syms = sorted(e.free_symbols, key=lambda s: s.name)
    for a, b in itertools.combinations(syms, 2):
        add("swap", f"{a} <-> {b}", e.xreplace({a: b, b: a}))
    return out


_RELFLIP = {sp.StrictLessThan: sp.StrictGreaterThan, sp.StrictGreaterThan: sp.StrictLessThan,
            sp.LessThan: sp.GreaterThan, sp.GreaterThan: sp.LessThan}
_WEAK = {sp.StrictLessThan: sp.LessThan, sp.StrictGreaterThan: sp.GreaterThan,
         sp.LessThan: sp.StrictLessThan, sp.GreaterThan: sp.StrictGreaterThan}


def relation_mutants(rel):
    """Mutants of a printed relation ``lhs op rhs``: the direction swapped, strictness changed,
    and every expression mutant of either side."""
    out = []
    seen = {rel}

    def add(op, desc, m):
        if m in (sp.true, sp.false) or m in seen:
            return
        seen.add(m)
        out.append((op, desc, m))

    f = type(rel)
    for new in (_RELFLIP[f], _WEAK[f]):
        add("relation", f"{rel.rel_op} -> {new.rel_op}", new(rel.lhs, rel.rhs, evaluate=False))
    for side, expr in (("lhs", rel.lhs), ("rhs", rel.rhs)):
        for op, desc, m in expression_mutants(expr):
            new = f(m, rel.rhs, evaluate=False) if side == "lhs" else f(rel.lhs, m, evaluate=False)
            add(op, f"{side}: {desc}", new)
    return out


def mutants_of(target, max_per_target=None):
    """All mutants of one target (deterministic order)."""
    if target.kind == "holds":
        raw = relation_mutants(target.printed)
    elif isinstance(target.printed, sp.MatrixBase):
        raw = []
        P = sp.Matrix(target.printed)
        for idx in range(len(P)):
            i, j = divmod(idx, P.cols)
            for op, desc, m in expression_mutants(P[idx]):
                Q = P.copy()
                Q[idx] = m
                raw.append((op, f"entry ({i + 1},{j + 1}): {desc}", Q))
        if P.rows >= 2:
            for i in range(P.rows - 1):
                Q = P.copy()
                Q.row_swap(i, i + 1)
                if Q != P:
                    raw.append(("swap", f"rows {i + 1} <-> {i + 2}", Q))
    else:
        raw = expression_mutants(target.printed)
    muts = [Mutant(target, m, op, desc) for op, desc, m in raw]
    if max_per_target is not None and len(muts) > max_per_target:
        rng = random.Random(target.claim_id)
        muts = sorted(rng.sample(muts, max_per_target), key=lambda mu: muts.index(mu))
    return muts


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
    from .intervals import enclose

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
        from .intervals import enclose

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
    from .decide import holds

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


# --------------------------------------------------------------------------- the checker


def check(mutant):
    """Decide the mutant with the claim's decision code; fills ``verdict`` and the timing."""
    from .decide import equal, holds

    t = mutant.target
    t0 = time.perf_counter()
    try:
        if t.kind == "equal":
            out = equal(mutant.printed, t.derived, t.assumptions)
        else:
            out = holds(mutant.printed, t.assumptions)
        mutant.verdict = str(out.verdict)
        mutant.checker_method = out.method
    except Exception as exc:  # noqa: BLE001 - an error is a survivor, loudly
        mutant.verdict = str(UNDECIDED)
        mutant.checker_method = f"error: {type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}"
    mutant.seconds = time.perf_counter() - t0
    return mutant


def decide_truth(mutant):
    t = mutant.target
    if t.kind == "equal":
        mutant.truth, mutant.truth_method = oracle_equal(mutant.printed, t.derived, t.assumptions)
    else:
        mutant.truth, mutant.truth_method = oracle_holds(mutant.printed, t.assumptions)
    return mutant


def classify(m):
    """``killed`` / ``false-verified`` / ``survived`` (false mutants), ``accepted`` /
    ``rejected`` (true mutants), ``undefined`` (not a real statement on the domain: must not be
    VERIFIED), ``unknown`` (the oracle could not decide)."""
    if m.truth is None:
        if m.truth_method.startswith(UNDEFINED):
            return "false-verified" if m.verdict == str(VERIFIED) else "undefined"
        return "unknown"
    if m.truth is False:
        if m.verdict in (str(REFUTED), str(ERRATUM)):
            return "killed"
        if m.verdict == str(VERIFIED):
            return "false-verified"
        return "survived"
    return "accepted" if m.verdict == str(VERIFIED) else "rejected"


def run(targets, *, sample=None, seed=0, max_per_target=None, progress=None):
    """Generate, decide and check the mutants of ``targets``; returns the report dict."""
    muts = [m for t in targets for m in mutants_of(t, max_per_target)]
    total = len(muts)
    if sample is not None and sample < len(muts):
        rng = random.Random(seed)
        muts = rng.sample(muts, sample)
    t0 = time.perf_counter()
    for i, m in enumerate(muts):
        decide_truth(m)
        check(m)
        if progress:
            progress(i + 1, len(muts), m)
    seconds = time.perf_counter() - t0
    return report(muts, total=total, seconds=seconds, targets=targets)


def report(muts, *, total, seconds, targets):
    cls = [classify(m) for m in muts]
    count = {k: cls.count(k) for k in ("killed", "false-verified", "survived", "accepted", "rejected",
                                       "undefined", "unknown")}
    count["true-by-prover"] = sum(1 for m in muts if m.truth and m.truth_method.startswith(BY_PROVER))
    false_n = count["killed"] + count["false-verified"] + count["survived"]
    true_n = count["accepted"] + count["rejected"]
    kill_rate = count["killed"] / false_n if false_n else 1.0
    rows = []
    for m, c in zip(muts, cls):
        rows.append({"id": m.id, "claim": m.target.claim_id, "label": m.target.label,
                     "operator": m.operator, "change": m.description, "class": c,
                     "truth": m.truth, "truth_method": m.truth_method, "verdict": m.verdict,
                     "checker_method": m.checker_method, "mutant": str(m.printed),
                     "seconds": round(m.seconds, 4)})
    return {
        "targets": [{"claim": t.claim_id, "label": t.label, "kind": t.kind, "printed": str(t.printed),
                     "verdict": t.original} for t in targets],
        "generated": total, "checked": len(muts), "false_mutants": false_n, "true_mutants": true_n,
        "counts": count, "kill_rate": kill_rate,
        "true_accepted_rate": count["accepted"] / true_n if true_n else 1.0,
        "survivors": [r for r in rows if r["class"] in ("survived", "false-verified", "rejected", "unknown")],
        "mutants": rows, "seconds": round(seconds, 2),
        "ok": (count["false-verified"] == 0 and count["survived"] == 0 and count["rejected"] == 0
               and count["unknown"] == 0),
    }


def render(rep):
    c = rep["counts"]
    lines = [f"{rep['checked']} mutants of {len(rep['targets'])} printed claims "
             f"(of {rep['generated']} generated), {rep['seconds']} s",
             f"  false mutants: {rep['false_mutants']}: killed {c['killed']}, survived {c['survived']}, "
             f"false VERIFIED {c['false-verified']}",
             f"  true (equivalent) mutants: {rep['true_mutants']}: accepted {c['accepted']}, "
             f"rejected {c['rejected']}",
             f"  not real on the domain (undefined; none VERIFIED): {c['undefined']}",
             f"  undecided by the oracle: {c['unknown']}",
             f"  true mutants whose truth only the prover established: {c['true-by-prover']}",
             f"  kill rate {100 * rep['kill_rate']:.1f}%"]
    if rep["survivors"]:
        lines.append("survivors:")
        for r in rep["survivors"]:
            lines.append(f"  [{r['class']}] {r['claim']}: {r['operator']}: {r['change']} -> "
                         f"{r['verdict']} ({r['truth_method']}; {r['checker_method']})")
    else:
        lines.append("survivors: none")
    return "\n".join(lines)
