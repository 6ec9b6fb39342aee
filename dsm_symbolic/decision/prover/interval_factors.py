"""Factor signs of the interval method beyond a plain enclosure.

A mixin of :class:`~dsm_symbolic.decision.prover.interval.IntervalMethod`: the conjugate form of a
factor ``A + B sqrt(R)`` (sign of ``A^2 - B^2 R`` times sign of ``A``), the closing of an end by
the first non-vanishing derivative (Taylor, Lagrange remainder), and the resolution of ``|.|``,
``max`` and ``min`` into shared sub-factors whose signs decide them.
"""

from __future__ import annotations

import sympy as sp
from flint import arb, ctx, fmpq

from .arbeval import compile_expr, compile_poly_dict
from .facts import Facts
from .interval_boxes import _identically_zero, _innermost, _normalize_at_infinity
from .numbers import Undefined, ball_bounds, estr, qstr

MAX_ORDER = 8


class _FactorSigns:
    """Conjugates, end closings and ``|.|``/max/min resolution (mixin of ``IntervalMethod``)."""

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
