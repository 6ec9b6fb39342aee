"""The interval method: rigorous branch and bound over a compactified domain.

Each variable's range (from its one-variable bounds) is mapped onto a bounded ``t`` interval by
an exact monotone rational map: ``x = lo + (hi - lo) t`` (bounded), ``x = lo + t/(1 - t)``
(``[lo, oo)``), ``x = hi - t/(1 - t)`` (``(-oo, hi]``), ``x = t/(1 - |t|)`` (the line);
``t`` boxes are bisected.  On a box every factor of the reduced problem is enclosed in an
``arb`` ball (Horner form for polynomials); a factor whose ball excludes 0 has one sign there.
The statement is evaluated for every combination of the factors' possible signs (so ``x > 0 or
x <= 0`` is decided even where ``x`` changes sign): a box is proved when every combination that
lies in the domain satisfies the statement, and refuted when every combination is in the domain
and violates it (then an exact rational point of the box is checked in exact arithmetic).

Ends are closed by exact local arguments, never by shrinking boxes forever:

* at infinity (``t -> 1``) the variable is replaced by ``x = sigma/w`` and every factor by
  ``w^a f``, the positive power of ``w`` that keeps it bounded (``a`` = the degree at infinity;
  for polynomials this is the reversed polynomial); the box ``w in [0, w0]`` is then an
  ordinary box;
* at a finite end ``x0`` (a bound of the domain, a point at infinity ``w = 0``, or, in one
  variable, a rational point where a factor vanishes exactly) a factor ``f`` with
  ``f(x0) = ... = f^(m-1)(x0) = 0`` exactly (identically along the edge in two variables) and
  ``f^(m)`` of one sign ``s`` on the whole box has, by Taylor's theorem with the Lagrange
  remainder, the sign ``s * side^m`` on the box minus the end (``side`` = +1 to the right of
  ``x0``).  This closes, e.g., Theorem 2's end ``f~ -> 0^-`` where both sides meet.

Points that the boxes leave open (closed ends, split points) are checked exactly.
"""

from __future__ import annotations

import collections
import itertools
import time
from fractions import Fraction

import sympy as sp
from flint import arb, ctx, fmpq, fmpq_poly

from ..errors import ProverError
from . import logic as L
from .arbeval import compile_expr, compile_poly_dict
from .exprs import exact_value, is_named_constant
from .frontend import Facts
from .numbers import (Bound, Undefined, ball, ball_bounds, constant_sign, estr, qstr,
                      simplest_between, to_fmpq)
from .result import NOT_APPLICABLE, REFUTED, UNDECIDED, VERIFIED, MethodResult

COMBO_CAP = 729
_GROUP = {"true": "T", "out": "T", "false": "F", "undefined": "N"}
MAX_ORDER = 8


def _frac(q):
    return Fraction(int(q.p), int(q.q))


class VarMap:
    """The exact monotone map t -> x of one variable."""

    def __init__(self, bound):
        self.lo_inf = isinstance(bound.lo, float)
        self.hi_inf = isinstance(bound.hi, float)
        self.lo = None if self.lo_inf else to_fmpq(bound.lo)
        self.hi = None if self.hi_inf else to_fmpq(bound.hi)
        self.lo_closed = not bound.lo_open
        self.hi_closed = not bound.hi_open
        if not self.lo_inf and not self.hi_inf:
            self.kind = "finite"
        elif not self.lo_inf:
            self.kind = "up"
        elif not self.hi_inf:
            self.kind = "down"
        else:
            self.kind = "both"
        self.t_min = fmpq(-1) if self.kind == "both" else fmpq(0)
        self.t_max = fmpq(1)
        self.increasing = self.kind != "down"

    def x(self, t: fmpq):
        """x(t), or None at an infinite end."""
        k = self.kind
        if k == "finite":
            return self.lo + (self.hi - self.lo) * t
        if k == "up":
            return None if t == 1 else self.lo + t / (1 - t)
        if k == "down":
            return None if t == 1 else self.hi - t / (1 - t)
        if t == 1 or t == -1:
            return None
        return t / (1 - t) if t >= 0 else t / (1 + t)

    def t(self, x: fmpq) -> fmpq:
        k = self.kind
        if k == "finite":
            return (x - self.lo) / (self.hi - self.lo)
        if k == "up":
            d = x - self.lo
            return d / (1 + d)
        if k == "down":
            d = self.hi - x
            return d / (1 + d)
        return x / (1 + x) if x >= 0 else x / (1 - x)

    def end(self, t: fmpq):
        """``("inf", sigma)``, ``("point", x0, closed)`` or None for an interior t."""
        if t == self.t_max:
            if self.kind == "finite":
                return ("point", self.hi, self.hi_closed)
            if self.kind in ("up", "both"):
                return ("inf", 1)
            return ("inf", -1)
        if t == self.t_min:
            if self.kind == "finite" or self.kind == "up":
                return ("point", self.lo, self.lo_closed)
            if self.kind == "down":
                return ("point", self.hi, self.hi_closed)
            return ("inf", -1)
        return None


class _Box:
    __slots__ = ("t", "depth", "marks", "known")

    def __init__(self, t, depth, marks=None, known=None):
        self.t = t          # tuple of (t_lo, t_hi)
        self.depth = depth  # tuple of per-variable bisection depths
        self.marks = marks or {}  # (var, 0|1) -> x0: an exact split point at that side
        #: signs proved on an enclosing box (they hold on this one): factor key -> sign set,
        #: ("c", id) -> sign of a conjugate factor
        self.known = known or {}


def _normalize_at_infinity(e, inf):
    """``(exps, g)`` with ``e = prod w_v^exps[v] * g`` for ``v = sigma_v / w_v`` (w_v > 0)."""
    if e.is_Symbol:
        if e in inf:
            sigma, w = inf[e]
            return {e: sp.Integer(-1)}, sp.Integer(sigma)
        return {}, e
    if e.is_Number or is_named_constant(e):
        return {}, e
    if e.is_Mul:
        exps, g = {}, sp.Integer(1)
        for a in e.args:
            ea, ga = _normalize_at_infinity(a, inf)
            for v, k in ea.items():
                exps[v] = exps.get(v, 0) + k
            g = g * ga
        return exps, g
    if e.is_Add or isinstance(e, (sp.Max, sp.Min)):
        parts = [_normalize_at_infinity(a, inf) for a in e.args]
        vs = set().union(*[p[0].keys() for p in parts])
        low = {v: min(p[0].get(v, 0) for p in parts) for v in vs}
        terms = []
        for ea, ga in parts:
            t = ga
            for v in vs:
                d = ea.get(v, 0) - low[v]
                if d:
                    t = t * inf[v][1] ** d
            terms.append(t)
        low = {v: k for v, k in low.items() if k}
        if e.is_Add:
            return low, sp.Add(*terms)
        return low, e.func(*terms)
    if e.is_Pow:
        b, x = e.args
        eb, gb = _normalize_at_infinity(b, inf)
        return {v: k * x for v, k in eb.items()}, gb ** x
    if isinstance(e, sp.Abs):
        ea, ga = _normalize_at_infinity(e.args[0], inf)
        return ea, sp.Abs(ga)
    raise Undefined(f"cannot normalise {e} at infinity")


def _horner_bound(terms: dict, xs) -> Bound:
    """Exact interval enclosure of a polynomial {exponents: Fraction} on Bounds ``xs``."""
    n = len(xs)
    if n == 0:
        return Bound.point(sum(terms.values(), Fraction(0)))
    k = n - 1
    groups: dict = {}
    for e, c in terms.items():
        groups.setdefault(e[k], {})[e[:k]] = c
    top = max(groups)
    acc = _horner_bound(groups[top], xs[:k])
    for dgr in range(top - 1, -1, -1):
        acc = acc * xs[k]
        if dgr in groups:
            acc = acc + _horner_bound(groups[dgr], xs[:k])
    return acc


def _innermost(e):
    for node in sp.preorder_traversal(e):
        if isinstance(node, (sp.Abs, sp.Max, sp.Min)):
            if not any(isinstance(a, (sp.Abs, sp.Max, sp.Min))
                       for arg in node.args for a in sp.preorder_traversal(arg)):
                return node
    return None


def _identically_zero(e) -> bool:
    if e == 0:
        return True
    if not e.free_symbols:
        try:
            return constant_sign(e) == 0
        except Undefined:
            return False
    num = sp.expand(sp.numer(sp.together(e)))
    return num == 0


class IntervalMethod:
    name = "interval"

    def __init__(self, problem, *, max_depth=None, max_boxes=None, deadline=None, closing=True):
        self.p = problem
        self.nv = len(problem.variables)
        self.max_depth = max_depth if max_depth is not None else (80 if self.nv <= 1 else 40)
        self.max_boxes = max_boxes if max_boxes is not None else (10000 if self.nv <= 1 else 20000)
        self.deadline = deadline
        self.closing = closing
        self.maps = [VarMap(problem.bounds[v]) for v in problem.variables]
        self._ev_cache: dict = {}
        self._close_cache: dict = {}
        self.closings: dict = {}
        self.point_checks: list = []
        self.splits: list = []
        self.stats = {"boxes": 0, "proved": 0, "max_depth": 0, "smallest_width": None}
        dom_atoms = {leaf[1] for leaf in L.leaves(L.AND(problem.hypotheses, problem.bound_formula))
                     if leaf[0] == "atom"}
        st_atoms = {leaf[1] for leaf in L.leaves(problem.statement) if leaf[0] == "atom"}
        self.dom_atoms = sorted(dom_atoms)
        self.st_atoms = sorted(st_atoms)
        self.rel_factors = sorted({fid for a in dom_atoms | st_atoms for fid, _, _ in problem.atoms[a].factors})
        ring = problem.ring
        self.vpos = [ring.index[v] for v in problem.variables]
        from flint import fmpq_mpoly_ctx
        names = tuple(v.name for v in problem.variables) or ("_",)
        self.vctx = fmpq_mpoly_ctx.get(names, "lex")
        self.vpolys = {}
        for fid in self.rel_factors:
            f = problem.factors[fid]
            if f.polynomial and self.nv:
                d = {tuple(int(exps[i]) for i in self.vpos): c for exps, c in f.poly.to_dict().items()}
                self.vpolys[fid] = self.vctx.from_dict(d)
        self.wsyms = [sp.Dummy(f"w_{v.name}", positive=True) for v in problem.variables]
        self.all_poly = all(fid in self.vpolys for fid in self.rel_factors)
        #: factor key -> expression (problem factors by fid; factors met when resolving |.|)
        self.fexpr = {fid: problem.factors[fid].expr for fid in self.rel_factors}
        self.poly_keys = {str(q): fid for fid, q in self.vpolys.items()}
        self.piecewise = {fid for fid in self.rel_factors
                          if fid not in self.vpolys and self.fexpr[fid].has(sp.Abs, sp.Max, sp.Min)}
        self._resolve_cache: dict = {}
        self._pw_steps: dict = {}
        self._conj_cache: dict = {}
        self._poly_eval_cache: dict = {}
        self._clamped_cache: dict = {}
        self._inherited, self._learned = {}, {}
        self._zero_tries = 0
        self._cond_cache: dict = {}

    # -- evaluation -----------------------------------------------------------------------------
    def _evaluator(self, fid, cfg):
        key = (fid, cfg, ctx.prec)
        got = self._ev_cache.get(key)
        if got is not None:
            return got
        got = self._make_evaluator(fid, cfg)
        self._ev_cache[key] = got
        return got

    def _poly_for(self, fid, cfg):
        """The factor's polynomial, reversed in the variables at infinity (w = sigma/x)."""
        poly = self.vpolys[fid]
        if not any(cfg):
            return poly
        d = poly.to_dict()
        degs = [max(int(e[i]) for e in d) for i in range(self.nv)]
        out = {}
        for e, c in d.items():
            ne = list(int(k) for k in e)
            for i, s in enumerate(cfg):
                if s:
                    ne[i] = degs[i] - int(e[i])
                    if s < 0 and int(e[i]) % 2:
                        c = -c
            out[tuple(ne)] = c
        return self.vctx.from_dict(out)

    def _expr_for(self, fid, cfg):
        """The factor as an expression, normalised at infinity, in (x or w) per variable."""
        e = self.fexpr[fid]
        if not any(cfg):
            return e, list(self.p.variables)
        inf = {v: (s, self.wsyms[i]) for i, (v, s) in enumerate(zip(self.p.variables, cfg)) if s}
        _exps, g = _normalize_at_infinity(e, inf)
        args = [self.wsyms[i] if s else v for i, (v, s) in enumerate(zip(self.p.variables, cfg))]
        return g, args

    def _make_evaluator(self, fid, cfg):
        if fid in self.vpolys:
            poly = self._poly_for(fid, cfg)
            return compile_poly_dict({tuple(int(k) for k in e): c for e, c in poly.to_dict().items()}, self.nv)
        if not any(cfg) and isinstance(fid, int):
            return self._gen_horner(self.p.factors[fid].poly)
        try:
            g, args = self._expr_for(fid, cfg)
            clamp = set(self.p.clamp) | set(self.wsyms)
            return compile_expr(g, args, frozenset(clamp))
        except (Undefined, ProverError):
            return None  # e.g. sqrt(x) at x -> -oo: not real there

    def _gen_horner(self, poly):
        """A polynomial over the generators in Horner form, with each non-variable generator
        (a root, |.|, pi) evaluated from its own expression."""
        ring = self.p.ring
        used = sorted(ring.used(poly))
        vindex = {g: i for i, g in enumerate(self.vpos)}
        clamp = frozenset(self.p.clamp)
        getters = []
        for g in used:
            if g in vindex:
                k = vindex[g]
                getters.append(lambda v, k=k: v[k])
            else:
                getters.append(compile_expr(ring.gens[g], list(self.p.variables), clamp))
        terms = {tuple(int(e[g]) for g in used): c for e, c in poly.to_dict().items()}
        h = compile_poly_dict(terms, len(used))

        def f_gen(v):
            return h([get(v) for get in getters])
        return f_gen

    def _box_balls(self, box):
        """Per variable: configuration (0 finite, +-1 at infinity), ball, x range, the special
        ends the box touches, and the exact range (a Bound, open at excluded ends)."""
        cfg, balls, xr, specials, exact = [], [], [], [], []
        for i, (tl, th) in enumerate(box.t):
            m = self.maps[i]
            el, eh = m.end(tl), m.end(th)
            if el and el[0] == "inf" and eh and eh[0] == "inf":
                return None
            if (el and el[0] == "inf") or (eh and eh[0] == "inf"):
                sigma = el[1] if el and el[0] == "inf" else eh[1]
                xf = m.x(th) if el and el[0] == "inf" else m.x(tl)
                if xf * sigma <= 0:
                    return None
                w0 = 1 / abs(xf)
                cfg.append(sigma)
                balls.append(ball(0, w0))
                xr.append((xf, None) if sigma > 0 else (None, xf))
                specials.append((i, "inf", fmpq(0), 1, False))
                exact.append(Bound(Fraction(0), _frac(w0), True, False))
                continue
            xa, xb = m.x(tl), m.x(th)
            lo, hi = (xa, xb) if m.increasing else (xb, xa)
            cfg.append(0)
            balls.append(ball(lo, hi))
            xr.append((lo, hi))
            opens = [False, False]  # at lo, at hi (in x)
            for side_t, e in ((0, el), (1, eh)):
                # which side of the special the box lies on, in x
                box_right = (side_t == 0) == m.increasing
                side = 1 if box_right else -1
                if e and e[0] == "point":
                    specials.append((i, "point", e[1], side, e[2]))
                    opens[0 if box_right else 1] = not e[2]
                elif (i, side_t) in box.marks:
                    specials.append((i, "point", box.marks[(i, side_t)], side, True))
                    opens[0 if box_right else 1] = True
            exact.append(Bound(_frac(lo), _frac(hi), opens[0], opens[1]))
        return tuple(cfg), balls, xr, specials, exact

    def _zero_at_corner(self, key, cfg, exact):
        q = self._poly_for(key, cfg)
        ends = [(to_fmpq(b.lo), to_fmpq(b.hi)) for b in exact]
        for corner in itertools.product(*ends):
            if q(*corner) == 0:
                return True
        return False

    def _exact_set(self, key, cfg, exact):
        """Sign set of a polynomial factor from exact interval arithmetic (Horner form), which
        keeps exact zeros and open ends: ``x - 1/3`` on ``(1/3, 1/2]`` is positive."""
        poly = self._poly_for(key, cfg)
        d = {tuple(int(k) for k in e): _frac(c) for e, c in poly.to_dict().items()}
        out = self._bound_signs(_horner_bound(d, exact))
        if len(out) > 1 and self.nv == 2:
            # the other Horner order: x (a + b y) + c y^2 is decided where y (c y + d x) + a x is not
            sw = {(e[1], e[0]): c for e, c in d.items()}
            other = self._bound_signs(_horner_bound(sw, exact[::-1]))
            out = tuple(v for v in out if v in other) or out
        return out

    def _exact_expr_set(self, key, cfg, exact):
        """Sign set of a non-polynomial factor from exact interval arithmetic with open ends
        (at an end of the domain, e.g. a corner at infinity, the ball cannot see that the
        end itself is excluded)."""
        try:
            g, args = self._expr_for(key, cfg)
        except (Undefined, ProverError):
            return None
        b = Facts(dict(zip(args, exact)), frozenset()).of(g)
        if not b.defined:
            return None
        out = self._bound_signs(b)
        return out if len(out) < 3 else None

    @staticmethod
    def _bound_signs(b):
        if b.lo > 0 or (b.lo == 0 and b.lo_open):
            return (1,)
        if b.hi < 0 or (b.hi == 0 and b.hi_open):
            return (-1,)
        if b.lo == 0 and b.hi == 0:
            return (0,)
        if b.lo >= 0:
            return (0, 1)
        if b.hi <= 0:
            return (-1, 0)
        return (-1, 0, 1)

    def _sign_set(self, fid, cfg, balls, xr=None):
        ev = self._evaluator(fid, cfg)
        if ev is None:
            return (-1, 0, 1, None)
        try:
            b = ev(balls)
        except (ZeroDivisionError, ValueError):
            return (-1, 0, 1, None)
        if b.is_finite():
            if b > 0:
                return (1,)
            if b < 0:
                return (-1,)
            if b.is_zero():
                return (0,)
        if xr is not None and not any(cfg):
            if fid in self.vpolys:
                cb = self._centered(self.vpolys[fid], xr)
                if cb > 0:
                    return (1,)
                if cb < 0:
                    return (-1,)
            elif isinstance(fid, int):
                s = self._conjugate_sign(fid, balls, xr)
                if s is not None:
                    return (s,)
        if not b.is_finite() and not any(cfg) and isinstance(fid, int) and self._undefined_on(fid, balls):
            return (None,)
        return (-1, 0, 1) if b.is_finite() else (-1, 0, 1, None)

    def _undefined_on(self, fid, balls) -> bool:
        """Is the factor undefined at every point of the box (a radicand negative on all of it)?"""
        evs = self._poly_eval_cache.get(("radicands", fid))
        if evs is None:
            ring = self.p.ring
            evs = []
            for g in ring.used(self.p.factors[fid].poly):
                gen = ring.gens[g]
                if gen.is_Pow and not gen.exp.is_Integer:
                    try:
                        evs.append(compile_expr(gen.base, list(self.p.variables)))
                    except ProverError:
                        pass
            self._poly_eval_cache[("radicands", fid)] = evs
        for ev in evs:
            r = ev(balls)
            if r.is_finite() and r < 0:
                return True
        return False

    def _centered(self, poly, xr):
        """The Taylor-form enclosure of a polynomial in the variables on a finite box, as a ball."""
        lo, hi = self._taylor_exact(poly, xr)
        return ball(lo, hi)

    def _taylor_exact(self, poly, xr):
        """Rational bounds of a polynomial on a finite box from the exact Taylor shift to the box
        centre c: ``p(c + h) = sum a_k h^k`` and ``|p(c + h) - p(c)| <= sum_{k != 0} |a_k| r^k``
        (r the half widths).  The enclosure is p(c) plus terms of the order of the radius, so
        large terms that cancel in p do not inflate it (the Horner form does)."""
        gens = self.vctx.gens()
        cs = [(lo + hi) / 2 for lo, hi in xr]
        rs = [(hi - lo) / 2 for lo, hi in xr]
        # q(u) = p(c + r u): its coefficients are a_k r^k, so the l1 norm of q minus |q(0)|
        q = poly.compose(*[g * r + c for g, r, c in zip(gens, rs, cs)])
        coeffs = q.coeffs()
        if not coeffs:
            return fmpq(0), fmpq(0)
        last = q.monomial(len(coeffs) - 1)
        a0 = coeffs[-1] if not any(last) else fmpq(0)
        spread = sum((abs(c) for c in coeffs), fmpq(0)) - abs(a0)
        return a0 - spread, a0 + spread

    def _naive_bounds(self, poly, xr):
        ev = self._poly_eval_cache.get(("h", id(poly)))
        if ev is None:
            ev = (poly, compile_poly_dict({tuple(int(k) for k in e): c for e, c in poly.to_dict().items()}, self.nv))
            self._poly_eval_cache[("h", id(poly))] = ev
        b = ev[1]([ball(lo, hi) for lo, hi in xr])
        if not b.is_finite():
            return fmpq(-1), fmpq(1)
        return ball_bounds(b)

    def _conjugate_plan(self, fid):
        """For a factor ``A + B sqrt(R)`` (A, B, R polynomials in the variables): A, B, R and
        the irreducible factors of ``C = A^2 - B^2 R``, as polynomials in the variables.

        Where ``A`` and ``B sqrt(R)`` have opposite signs the sum cancels and its enclosure is
        poor; there ``A + B sqrt(R) = C / (A - B sqrt(R))`` with a denominator of the sign of A,
        so the sign is ``sign(C) sign(A)``, and C is a polynomial."""
        plan = self._conj_cache.get(fid)
        if plan is not None:
            return plan
        plan = False
        ring = self.p.ring
        poly = self.p.factors[fid].poly
        used = ring.used(poly)
        rads = [g for g in used if g not in set(self.vpos)]
        if len(rads) == 1:
            g = rads[0]
            gen = ring.gens[g]
            if gen.is_Pow and gen.exp == sp.Rational(1, 2):
                try:
                    rn, rd = ring.to_ratfunc(gen.base)
                except Exception:  # noqa: BLE001 - radicand outside the ring
                    rn = None
                if rn is not None and rd.is_constant() and ring.used(rn) <= frozenset(self.vpos):
                    R = rn * (1 / next(iter(rd.to_dict().values())))
                    parts: dict = {}
                    for e, c in poly.to_dict().items():
                        k = int(e[g])
                        rest = tuple(0 if i == g else int(x) for i, x in enumerate(e))
                        parts.setdefault(k, {})[rest] = c
                    zero = ring.ctx.from_dict({})
                    A, B = zero, zero
                    for k, terms in parts.items():
                        q = ring.ctx.from_dict(terms) * R ** (k // 2)
                        if k % 2 == 0:
                            A = A + q
                        else:
                            B = B + q
                    if not B.is_zero() and not A.is_zero():
                        C = A * A - B * B * R
                        cc, cfs = C.factor() if not C.is_zero() else (0, [])
                        v = self._project
                        plan = (v(A), v(B), v(R), (1 if cc > 0 else -1 if cc < 0 else 0),
                                [(v(f), int(m)) for f, m in cfs])
        self._conj_cache[fid] = plan
        return plan

    def _radicand_clamped(self, fid):
        got = self._clamped_cache.get(fid)
        if got is None:
            ring = self.p.ring
            got = any(ring.gens[g].is_Pow and ring.gens[g].base in self.p.clamp
                      for g in ring.used(self.p.factors[fid].poly))
            self._clamped_cache[fid] = got
        return got

    def _project(self, poly):
        """A ring polynomial that uses only the variables, in the variables' context."""
        d = {tuple(int(e[i]) for i in self.vpos): c for e, c in poly.to_dict().items()}
        return self.vctx.from_dict(d)

    def _conjugate_sign(self, fid, balls, xr):
        """Sign of ``A + B sqrt(R)`` on a finite box from Taylor bounds of A, B, R and the
        factors of C, combined with end-point (not ball) arithmetic."""
        plan = self._conjugate_plan(fid)
        if not plan:
            return None
        pa, pb, pr, cconst, cfactors = plan
        a_lo, a_hi = self._taylor_exact(pa, xr)
        b_lo, b_hi = self._taylor_exact(pb, xr)
        sa = None
        for _once in (0,):
            r_lo, r_hi = self._taylor_exact(pr, xr)
            if r_lo < 0:
                if not self._radicand_clamped(fid):
                    return None
                r_lo = fmpq(0)
            s_lo = ball_bounds(arb(r_lo).sqrt())[0] if r_lo > 0 else fmpq(0)
            s_hi = ball_bounds(arb(r_hi).sqrt())[1]
            if s_lo < 0:
                s_lo = fmpq(0)
            prods = (b_lo * s_lo, b_lo * s_hi, b_hi * s_lo, b_hi * s_hi)
            bs_lo, bs_hi = min(prods), max(prods)
            if a_lo + bs_lo > 0:
                return 1
            if a_hi + bs_hi < 0:
                return -1
            if a_lo > 0 and bs_hi < 0:
                sa = 1
                break
            if a_hi < 0 and bs_lo > 0:
                sa = -1
                break
        if sa is None:
            return None
        s = cconst
        for f, m in cfactors:
            key = ("c", id(f))
            sg = self._inherited.get(key)
            if sg is None:
                lo, hi = self._naive_bounds(f, xr)
                if lo <= 0 <= hi:
                    lo, hi = self._taylor_exact(f, xr)
                if lo <= 0 <= hi:
                    return None
                sg = 1 if lo > 0 else -1
                self._learned[key] = sg
            if sg < 0 and m % 2:
                s = -s
        if s == 0:
            return None
        return s * sa

    def _close(self, fid, cfg, balls, special):
        """Sign of the factor on the box minus the special end, by the first non-zero
        derivative at the end (exact), or None."""
        i, kind, u0, side, _closed = special
        key = (fid, cfg, i, str(u0), ctx.prec)
        chain = self._close_cache.get(key)
        if chain is None:
            chain = self._derivative_chain(fid, cfg, i, u0, balls)
            if chain is None or chain[0] != "abs":
                self._close_cache[key] = chain if chain is not None else False
        if chain is False or chain is None:
            return None
        tag, m, ev, label = chain
        try:
            b = ev(balls)
        except (ZeroDivisionError, ValueError):
            return None
        if not b.is_finite() or b.contains(0):
            return None
        s = 1 if b > 0 else -1
        sign = s * (side ** m)
        vname = self.p.variables[i].name
        where = "oo" if kind == "inf" and cfg[i] > 0 else "-oo" if kind == "inf" else qstr(u0)
        self.closings.setdefault((label, vname, where, side), {
            "factor": label, "variable": vname, "at": where,
            "side": "right" if side > 0 else "left", "order": m,
            "derivative_sign": s, "sign": sign,
            "argument": "first non-vanishing derivative (Taylor, Lagrange remainder)"})
        return sign

    def _derivative_chain(self, fid, cfg, i, u0, balls):
        if fid in self.vpolys:
            poly = self._poly_for(fid, cfg)
            name = self.vctx.names()[i]
            for m in range(MAX_ORDER + 1):
                if not poly.subs({name: u0}).is_zero():
                    if m == 0:
                        return None
                    ev = compile_poly_dict({tuple(int(k) for k in e): c for e, c in poly.to_dict().items()}, self.nv)
                    return ("poly", m, ev, estr(self.fexpr[fid]))
                poly = poly.derivative(name)
            return None
        try:
            g, args = self._expr_for(fid, cfg)
        except Undefined:
            return None
        # |q| -> +-q where q has one sign on the box (then the expression is smooth there)
        tag = "expr"
        for a in sorted(g.atoms(sp.Abs), key=sp.count_ops):
            try:
                qb = compile_expr(a.args[0], args, frozenset(self.p.clamp) | frozenset(self.wsyms))(balls)
            except Exception:  # noqa: BLE001 - not evaluable: no local argument
                return None
            if not qb.is_finite() or qb.contains(0):
                return None
            g = g.xreplace({a: a.args[0] if qb > 0 else -a.args[0]})
            tag = "abs"
        if g.has(sp.Max, sp.Min, sp.Abs):
            return None
        u = args[i]
        others = [a for k, a in enumerate(args) if k != i]
        h = g
        for m in range(MAX_ORDER + 1):
            at = h.xreplace({u: sp.Rational(int(u0.p), int(u0.q))}) if others else h.subs(u, sp.Rational(int(u0.p), int(u0.q)))
            try:
                zero = _identically_zero(at)
            except Exception:  # noqa: BLE001 - cannot confirm an exact zero
                return None
            if not zero:
                if m == 0:
                    return None
                try:
                    ev = compile_expr(h, args, frozenset(self.p.clamp) | frozenset(self.wsyms))
                except Exception:  # noqa: BLE001
                    return None
                return (tag, m, ev, estr(self.fexpr[fid]))
            h = sp.diff(h, u)
        return None

    def _base_set(self, key, cfg, balls, specials, exact, xr):
        s = self._sign_set(key, cfg, balls, xr)
        if len(s) > 1 and key in self.vpolys and None not in s \
                and self._zero_at_corner(key, cfg, exact):
            s = self._exact_set(key, cfg, exact)
        elif len(s) > 1 and key not in self.vpolys and specials:
            s = self._exact_expr_set(key, cfg, exact) or s
        if len(s) > 1 and specials and self.closing:
            for sp_ in specials:
                r = self._close(key, cfg, balls, sp_)
                if r is not None:
                    return (r,) if (self.nv == 1 or not sp_[4]) else (r, 0)
        return s

    def _cond_sign(self, c, cfg, balls, exact):
        """Weak sign (>= 0: +1, <= 0: -1) of an expression on the box, or None: a ball first,
        then exact interval arithmetic (which keeps exact zeros at the edges)."""
        key = (c, cfg, ctx.prec)
        ev = self._cond_cache.get(key)
        if ev is None:
            try:
                if any(cfg):
                    inf = {v: (sg, self.wsyms[i]) for i, (v, sg) in enumerate(zip(self.p.variables, cfg)) if sg}
                    _e, g = _normalize_at_infinity(c, inf)
                else:
                    g = c
                args = [self.wsyms[i] if sg else v for i, (v, sg) in enumerate(zip(self.p.variables, cfg))]
                ev = compile_expr(g, args, frozenset(self.p.clamp) | frozenset(self.wsyms))
            except Exception:  # noqa: BLE001 - not evaluable here
                ev = False
            self._cond_cache[key] = ev
        if ev is not False:
            b = ev(balls)
            if b.is_finite():
                if b >= 0:
                    return 1
                if b <= 0:
                    return -1
        if not any(cfg):
            bd = Facts(dict(zip(self.p.variables, exact)), frozenset()).of(c)
            if bd.defined:
                if bd.lo >= 0:
                    return 1
                if bd.hi <= 0:
                    return -1
        return None

    def _resolve(self, fid, cfg, balls, exact):
        """On a box where every |u| (Max, Min) has a fixed branch, the factor as a product of
        (shared) factors: ``(const, ((key, multiplicity), ...))``; else None."""
        e = self.fexpr[fid]
        branch = []
        while True:
            step = self._pw_steps.get(e)
            if step is None:
                step = self._pw_step(e)
                self._pw_steps[e] = step
            if step is False:
                break
            c, e_pos, e_neg = step
            sg = self._cond_sign(c, cfg, balls, exact)
            if sg is None:
                return None
            branch.append(sg)
            e = e_pos if sg > 0 else e_neg
        key = (fid, tuple(branch))
        got = self._resolve_cache.get(key)
        if got is None:
            got = self._decompose(e)
            self._resolve_cache[key] = got
        return got

    @staticmethod
    def _pw_step(e):
        """(condition, expression where it is >= 0, expression where it is <= 0) for the
        innermost Abs/Max/Min of e, or False."""
        pw = _innermost(e)
        if pw is None:
            return False
        if isinstance(pw, sp.Abs):
            c = pw.args[0]
            return c, e.xreplace({pw: c}), e.xreplace({pw: -c})
        a = pw.args[0]
        b = pw.func(*pw.args[1:]) if len(pw.args) > 2 else pw.args[1]
        hi, lo = e.xreplace({pw: a}), e.xreplace({pw: b})
        return (a - b, hi, lo) if isinstance(pw, sp.Max) else (a - b, lo, hi)

    def _decompose(self, e):
        ring = self.p.ring
        try:
            n, d = ring.to_ratfunc(e)
        except Exception:  # noqa: BLE001 - a piece outside the ring: keep it whole
            k = ("expr", estr(e))
            self.fexpr.setdefault(k, e)
            return (1, ((k, 1),))
        if n.is_zero():
            return (0, ())
        const = 1
        comps = []
        for poly, sign_mult in ((n, 1), (d, -1)):
            c, fs = poly.factor()
            if c < 0:
                const = -const
            for f, m in fs:
                used = ring.used(f)
                if used <= frozenset(self.vpos):
                    dd = {tuple(int(ex[i]) for i in self.vpos): cf for ex, cf in f.to_dict().items()}
                    q = self.vctx.from_dict(dd)
                    lead = q.leading_coefficient()
                    if lead < 0:
                        q = -q
                        if int(m) % 2:
                            const = -const
                    k = self.poly_keys.get(str(q))
                    if k is None:
                        k = ("poly", str(q))
                        self.vpolys[k] = q
                        self.poly_keys[str(q)] = k
                        self.fexpr[k] = ring.to_sympy(f)
                else:
                    fe = ring.to_sympy(f)
                    k = ("expr", estr(fe))
                    self.fexpr.setdefault(k, fe)
                comps.append((k, sign_mult * int(m)))
        return (const, tuple(comps))

    def _classify(self, box):
        """('T' | 'F' | 'U', has_false_combination, data)."""
        sets_data = self._box_sets(box)
        if sets_data is None:
            return "U", False, None
        sets, derived, data = sets_data
        return self._combos(sets, derived) + (data,)

    def _box_sets(self, box):
        """Sign sets of the factors on a box: ``(sets, derived, data)`` or None."""
        got = self._box_balls(box)
        if got is None:
            return None
        cfg, balls, xr, specials, exact = got
        sets, derived = {}, {}
        inh = box.known
        self._inherited, self._learned = inh, {}

        def base(k):
            got_k = inh.get(k)
            if got_k is not None:
                return got_k
            return self._base_set(k, cfg, balls, specials, exact, xr)

        for fid in self.rel_factors:
            if fid in self.piecewise:
                res = self._resolve(fid, cfg, balls, exact)
                if res is not None:
                    derived[fid] = res
                    for k, _m in res[1]:
                        if k not in sets:
                            sets[k] = base(k)
                    continue
            if fid not in sets:
                sets[fid] = base(fid)
        known = dict(inh)
        known.update(self._learned)
        for k, v in sets.items():
            if len(v) == 1 and v[0] is not None:
                known[k] = v
        self._inherited, self._learned = {}, {}
        return sets, derived, (cfg, balls, xr, specials, sets, known)

    def _statuses(self, sets, derived, groups_of=None):
        """The statuses ('true', 'out', 'false', 'undefined') met over the sign combinations;
        stops as soon as two groups (true/out, false, undefined) have been met."""
        p = self.p
        unc = [k for k, v in sets.items() if len(v) > 1]
        n = 1
        for k in unc:
            n *= len(sets[k])
            if n > COMBO_CAP:
                return None
        fixed = {k: v[0] for k, v in sets.items() if len(v) == 1}
        seen = set()
        groups = set()
        for combo in itertools.product(*[sets[k] for k in unc]):
            vals = dict(fixed)
            vals.update(zip(unc, combo))
            if derived:
                for fid, (const, comps) in derived.items():
                    sg = const
                    for k, m in comps:
                        v = vals[k]
                        if v is None or (v == 0 and m < 0):
                            sg = None
                            break
                        if v == 0:
                            sg = 0
                        elif v < 0 and m % 2:
                            sg = -sg
                    vals[fid] = sg
            status = p.judge(vals.__getitem__)
            seen.add(status)
            g = (groups_of or _GROUP)[status]
            if g is not None:
                groups.add(g)
                if len(groups) > 1:
                    break
        return seen

    def _combos(self, sets, derived):
        seen = self._statuses(sets, derived)
        if seen is None:
            return "U", True
        has_false = "false" in seen
        if seen <= {"true", "out"}:
            return "T", False
        if seen == {"false"}:
            return "F", True
        if seen == {"undefined"}:
            return "N", False
        return "U", has_false

    # -- exact point checks ---------------------------------------------------------------------
    def check_point(self, values):
        """Exact status of the reduced problem at a rational point (var index -> fmpq)."""
        p = self.p
        spoint = {v: sp.Rational(int(values[i].p), int(values[i].q)) for i, v in enumerate(p.variables)}
        vals = [values[i] for i in range(self.nv)]
        cache = {}

        def fsign(fid):
            if fid in cache:
                return cache[fid]
            if fid in self.vpolys:
                v = self.vpolys[fid](*vals) if self.nv else None
                r = (v > 0) - (v < 0)
            else:
                try:
                    r = constant_sign(exact_value(p.factors[fid].expr, spoint))
                except Undefined:
                    r = None
            cache[fid] = r
            return r

        return p.judge(fsign), spoint

    def _interior_point(self, xr):
        vals = []
        for lo, hi in xr:
            lo_ = -float("inf") if lo is None else _frac(lo)
            hi_ = float("inf") if hi is None else _frac(hi)
            if lo is not None and hi is not None and lo == hi:
                vals.append(lo)
            else:
                vals.append(to_fmpq(simplest_between(lo_, hi_)))
        return vals

    def _try_counterexample(self, vals):
        status, spoint = self.check_point(vals)
        self.point_checks.append({"point": {k.name: str(v) for k, v in spoint.items()}, "status": status})
        if status == "false":
            return spoint
        return None

    # -- the search -----------------------------------------------------------------------------
    def run(self) -> MethodResult:
        t0 = time.perf_counter()
        old = ctx.prec
        try:
            ctx.prec = 64
            res = self._run()
        finally:
            ctx.prec = old
        res.seconds = time.perf_counter() - t0
        return res

    def _certificate(self, undecided):
        st = self.stats
        cert = {
            "boxes": st["boxes"], "proved_boxes": st["proved"], "max_depth": st["max_depth"],
            "smallest_box_width_t": None if st["smallest_width"] is None else qstr(st["smallest_width"]),
            "compactification": {v.name: m.kind for v, m in zip(self.p.variables, self.maps)},
            "ends_closed": sorted(self.closings.values(), key=lambda d: (d["variable"], d["at"], d["factor"])),
            "point_checks": self.point_checks[:20],
            "split_points": self.splits[:20],
            "precision_bits": st.get("precision_bits", 64),
        }
        if undecided:
            cert["undecided_boxes"] = [[[qstr(a), qstr(b)] for a, b in bx.t] for bx in undecided[:10]]
        return cert

    def _run(self) -> MethodResult:
        p = self.p
        if p.vacuous:
            return MethodResult(self.name, VERIFIED, {"domain": "empty"}, reason="the domain is empty")
        if p.is_identity:
            # equalities on a set with interior cannot be proved by enclosures; they can be refuted
            self.max_boxes = min(self.max_boxes, 200)
            res = self._search()
            if res.verdict is REFUTED:
                return res
            res.verdict = NOT_APPLICABLE
            res.reason = "identity: decided by the exact method alone"
            return res
        return self._search()

    def _search(self) -> MethodResult:
        nv = self.nv
        if nv == 0:
            status, _ = self.check_point([])
            ok = {"true": VERIFIED, "out": VERIFIED}.get(status)
            if status == "false":
                return MethodResult(self.name, REFUTED, {"points": 1}, point={}, reason="the constant statement is false")
            if ok:
                return MethodResult(self.name, VERIFIED, {"points": 1}, reason="constant statement")
            return MethodResult(self.name, UNDECIDED, {"points": 1}, reason="the statement is undefined")
        # closed finite ends of the domain are points: check them exactly (one variable)
        if nv == 1:
            m = self.maps[0]
            for t in (m.t_min, m.t_max):
                e = m.end(t)
                if e and e[0] == "point" and e[2]:
                    cx = self._try_counterexample([e[1]])
                    if cx is not None:
                        return MethodResult(self.name, REFUTED, self._certificate([]), point=cx,
                                            reason="false at the closed end")
                    if self.point_checks[-1]["status"] == "undefined":
                        return MethodResult(self.name, UNDECIDED, self._certificate([]),
                                            reason=f"the statement is undefined at the closed end {qstr(e[1])}")
        if any(b.is_empty() for b in self.p.bounds.values()):
            return MethodResult(self.name, VERIFIED, {"domain": "empty"}, reason="the domain is empty")
        root = _Box(tuple((m.t_min, m.t_max) for m in self.maps), (0,) * nv)
        # breadth first: large boxes (where a counterexample region is proved false quickly)
        # before deep ones along a boundary
        stack = collections.deque([root])
        undecided = []
        st = self.stats
        while stack:
            if st["boxes"] >= self.max_boxes or (self.deadline and time.perf_counter() > self.deadline):
                undecided.extend(stack)
                reason = "box budget exhausted" if st["boxes"] >= self.max_boxes else "timeout"
                return MethodResult(self.name, UNDECIDED, self._certificate(undecided),
                                    reason=f"interval: {reason} with {len(undecided)} boxes open")
            box = stack.popleft()
            st["boxes"] += 1
            d = max(box.depth)
            st["max_depth"] = max(st["max_depth"], d)
            w = max(th - tl for tl, th in box.t)
            if st["smallest_width"] is None or w < st["smallest_width"]:
                st["smallest_width"] = w
            prec = 64 if d < 48 else min(64 * (1 + d // 48), 1024)
            if ctx.prec != prec:
                ctx.prec = prec
                st["precision_bits"] = max(st.get("precision_bits", 64), prec)
            verdict, has_false, data = self._classify(box)
            if verdict == "T":
                st["proved"] += 1
                continue
            if verdict == "N":
                desc = ", ".join(f"{v.name} in [{qstr(a) if a is not None else '-oo'}, {qstr(b) if b is not None else 'oo'}]"
                                 for v, (a, b) in zip(self.p.variables, data[2]))
                return MethodResult(self.name, UNDECIDED, self._certificate([box]),
                                    reason=f"the statement is undefined on a box of the domain ({desc})")
            if verdict == "F" or (has_false and data is not None and (self.all_poly or d % 8 == 0)):
                cx = self._try_counterexample(self._interior_point(data[2]))
                if cx is None and nv == 2 and verdict != "F" and self._zero_tries < 400:
                    for pt in self._zero_set_points(data):
                        self._zero_tries += 1
                        cx = self._try_counterexample(pt)
                        if cx is not None:
                            break
                if cx is not None:
                    return MethodResult(self.name, REFUTED, self._certificate([]), point=cx,
                                        reason="false on a box; exact check at "
                                               + ", ".join(f"{k}={v}" for k, v in cx.items()))
            # split at an exact rational zero of a factor (one variable)
            if nv == 1 and data is not None and min(box.depth) >= 6:
                child = self._split_at_zero(box, data)
                if child is not None:
                    if isinstance(child, dict):
                        return MethodResult(self.name, REFUTED, self._certificate([]), point=child,
                                            reason="false at a rational zero of a factor")
                    stack.extend(reversed(child))
                    continue
            i = max(range(nv), key=lambda k: (box.t[k][1] - box.t[k][0]) / (self.maps[k].t_max - self.maps[k].t_min))
            if box.depth[i] >= self.max_depth:
                undecided.append(box)
                continue
            tl, th = box.t[i]
            mid = (tl + th) / 2
            dep = list(box.depth)
            dep[i] += 1
            t1 = list(box.t)
            t2 = list(box.t)
            t1[i] = (tl, mid)
            t2[i] = (mid, th)
            m1 = {k: v for k, v in box.marks.items() if k != (i, 1)}
            m2 = {k: v for k, v in box.marks.items() if k != (i, 0)}
            if nv == 1:
                # a factor vanishing exactly at the bisection point: check the point, and let
                # both halves close their end there
                xm = self.maps[0].x(mid)
                cands = ([k for k, st in data[4].items() if 0 in st] if data is not None
                         else list(self.rel_factors))
                if xm is not None and any(self._vanishes_at(k, xm) for k in cands):
                    status, spoint = self.check_point([xm])
                    self.point_checks.append({"point": {k.name: str(v) for k, v in spoint.items()},
                                              "status": status})
                    if status == "false":
                        return MethodResult(self.name, REFUTED, self._certificate([]), point=spoint,
                                            reason="false at a rational zero of a factor")
                    if status != "undefined":
                        m1 = {**m1, (0, 1): xm}
                        m2 = {**m2, (0, 0): xm}
            known = data[5] if data is not None else box.known
            stack.append(_Box(tuple(t1), tuple(dep), m1, known))
            stack.append(_Box(tuple(t2), tuple(dep), m2, known))
        if undecided:
            bx = undecided[0]
            desc = ", ".join(f"{v.name} in t[{qstr(a)}, {qstr(b)}]" for v, (a, b) in zip(self.p.variables, bx.t))
            return MethodResult(self.name, UNDECIDED, self._certificate(undecided),
                                reason=f"interval: {len(undecided)} boxes undecided at depth {self.max_depth}, e.g. {desc}")
        return MethodResult(self.name, VERIFIED, self._certificate([]),
                            reason=f"{st['proved']} boxes proved")

    def _zero_set_points(self, data):
        """Rational points of the box on the zero sets of its polynomial factors: fix one
        variable at the simplest rational of its range and take the rational roots in the
        other (lines and conics through rational points are found this way)."""
        cfg, balls, xr, specials, sets, _known = data
        if any(cfg):
            return []
        names = self.vctx.names()
        out = []
        for key, st in sets.items():
            if 0 not in st or key not in self.vpolys:
                continue
            q = self.vpolys[key]
            for i in (0, 1):
                j = 1 - i
                lo, hi = xr[i]
                mids = [lo] if lo == hi else [to_fmpq(simplest_between(_frac(lo), _frac(hi))), lo, hi]
                for x0 in mids:
                    out.extend(self._rational_roots_on(q, names, i, j, x0, xr))
            if len(out) >= 6:
                break
        return out

    def _rational_roots_on(self, q, names, i, j, x0, xr):
        """Points (x_i = x0, x_j = r) of the box with r a rational root of q(x0, .)."""
        g = q.subs({names[i]: x0})
        d = g.to_dict()
        if not d:
            return []
        top = int(max(e[j] for e in d))
        cs = [fmpq(0)] * (top + 1)
        for e, c in d.items():
            cs[int(e[j])] += c
        gp = fmpq_poly(cs)
        if gp.degree() < 1:
            return []
        out = []
        for f, _m in gp.factor()[1]:
            if f.degree() == 1:
                a0, a1 = f.coeffs()
                r = -a0 / a1
                if xr[j][0] <= r <= xr[j][1]:
                    pt = [None, None]
                    pt[i], pt[j] = x0, r
                    out.append(pt)
        return out

    def _vanishes_at(self, key, x0) -> bool:
        """Does the factor vanish exactly at the rational point x0 (one variable)?"""
        if key in self.vpolys:
            return self.vpolys[key](x0) == 0
        ev = self._evaluator(key, (0,))
        if ev is not None:
            b = ev([arb(x0)])
            if b.is_finite() and not b.contains(0):
                return False
        try:
            return constant_sign(exact_value(self.fexpr[key],
                                             {self.p.variables[0]: sp.Rational(int(x0.p), int(x0.q))})) == 0
        except Undefined:
            return False

    def _split_at_zero(self, box, data):
        cfg, balls, xr, specials, sets, _known = data
        if cfg[0]:
            return None
        lo, hi = xr[0]
        if not lo < hi:
            return None
        x0 = to_fmpq(simplest_between(_frac(lo), _frac(hi)))
        if int(x0.q).bit_length() > 64 or int(x0.p).bit_length() > 96:
            return None  # not a plausible exact zero of the statement's data
        candidates = [fid for fid, s in sets.items() if 0 in s]
        if not candidates:
            return None
        if not any(self._vanishes_at(fid, x0) for fid in candidates):
            return None
        status, spoint = self.check_point([x0])
        self.point_checks.append({"point": {k.name: str(v) for k, v in spoint.items()}, "status": status})
        self.splits.append(qstr(x0))
        if status == "false":
            return spoint
        if status == "undefined":
            return None
        m = self.maps[0]
        t0 = m.t(x0)
        tl, th = box.t[0]
        if not tl < t0 < th:
            return None
        # mark the split point on the side of each child that touches it
        left = _Box(((tl, t0),), (box.depth[0] + 1,), {**{k: v for k, v in box.marks.items() if k != (0, 1)}, (0, 1): x0})
        right = _Box(((t0, th),), (box.depth[0] + 1,), {**{k: v for k, v in box.marks.items() if k != (0, 0)}, (0, 0): x0})
        return [right, left]


__all__ = ["IntervalMethod"]
