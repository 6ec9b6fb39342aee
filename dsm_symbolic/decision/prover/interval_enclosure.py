"""Enclosures of the interval method: the factors of a problem on a box.

A mixin of :class:`~dsm_symbolic.decision.prover.interval.IntervalMethod`: compiled ``arb`` evaluators
of the factors (Horner form for polynomials), the balls of a box's variables, the sign sets of
the factors on a box (a ball first, then exact arithmetic where an exact zero sits on an edge),
and exact Taylor / naive interval bounds of a polynomial.
"""

from __future__ import annotations

import itertools
from fractions import Fraction

from flint import ctx, fmpq

from ...errors import ProverError
from .arbeval import compile_expr, compile_poly_dict
from .facts import Facts
from .interval_boxes import _frac, _horner_bound, _normalize_at_infinity
from .numbers import Bound, Undefined, ball, ball_bounds, to_fmpq


class _Enclosures:
    """Ball and exact enclosures of the factors on a box (mixin of ``IntervalMethod``)."""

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
