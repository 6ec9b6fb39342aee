"""Exact interval bounds of the variables and of expressions built from them, which fix the
signs the reductions of :mod:`~dsm_symbolic.decision.prover.frontend` rely on."""

from __future__ import annotations

from fractions import Fraction

import sympy as sp

from .exprs import GenRing
from .numbers import E_BOUND, PI_BOUND, Bound, to_fraction


class Facts:
    """Exact bounds of the variables and of expressions built from them."""

    def __init__(self, bounds: dict, nonzero: frozenset):
        self.bounds = bounds
        self.nonzero = nonzero
        self._memo: dict = {}

    def of(self, e) -> Bound:
        got = self._memo.get(e)
        if got is None:
            got = self._of(e)
            self._memo[e] = got
        return got

    def _of(self, e) -> Bound:
        if e.is_Rational:
            return Bound.point(to_fraction(e))
        if e.is_Symbol:
            return self.bounds.get(e, Bound())
        if e is sp.pi:
            return PI_BOUND
        if e is sp.E:
            return E_BOUND
        if isinstance(e, sp.gamma) and e.args[0].is_Rational:
            from flint import arb, fmpq

            from .numbers import ball_bounds

            lo, hi = ball_bounds(arb(fmpq(int(e.args[0].p), int(e.args[0].q))).gamma())
            return Bound(to_fraction(lo), to_fraction(hi), False, False)
        if e.is_Add:
            b = self.of(e.args[0])
            for a in e.args[1:]:
                b = b + self.of(a)
            return b
        if e.is_Mul:
            b = self.of(e.args[0])
            for a in e.args[1:]:
                b = b * self.of(a)
            return b
        if e.is_Pow:
            base, x = e.args
            bb = self.of(base)
            if x.is_Integer:
                n = int(x)
                out = bb.pow(n)
                if n % 2 == 0 and n > 0 and base in self.nonzero and out.lo == 0:
                    out = Bound(out.lo, out.hi, True, out.hi_open, out.defined)
                return out
            if x.is_Rational:
                return bb.root(int(x.q)).pow(int(x.p))
            return Bound.unknown()
        if isinstance(e, sp.Abs):
            return self.of(e.args[0]).abs()
        if isinstance(e, (sp.Max, sp.Min)):
            bs = [self.of(a) for a in e.args]
            out = bs[0]
            for b in bs[1:]:
                out = _bmax(out, b) if isinstance(e, sp.Max) else -_bmax(-out, -b)
            return out
        return Bound.unknown()

    def sign(self, e):
        return self.of(e).sign()

    def poly_bound(self, ring: GenRing, poly) -> Bound:
        """Bound of a polynomial over the generators, term by term."""
        gb = {}
        total = Bound.point(0)
        for exps, c in poly.to_dict().items():
            term = Bound.point(Fraction(int(c.p), int(c.q)))
            for i, k in enumerate(exps):
                k = int(k)
                if k:
                    if i not in gb:
                        gb[i] = self.of(ring.gens[i])
                    p = gb[i].pow(k)
                    if k % 2 == 0 and ring.gens[i] in self.nonzero and p.lo == 0:
                        p = Bound(p.lo, p.hi, True, p.hi_open, p.defined)
                    term = term * p
            total = total + term
        return total


def _bmax(a: Bound, b: Bound) -> Bound:
    if a.lo > b.lo or (a.lo == b.lo and not a.lo_open):
        lo, lo_open = a.lo, a.lo_open
    else:
        lo, lo_open = b.lo, b.lo_open
    if a.hi > b.hi or (a.hi == b.hi and not a.hi_open):
        hi, hi_open = a.hi, a.hi_open
    else:
        hi, hi_open = b.hi, b.hi_open
    return Bound(lo, hi, lo_open, hi_open, a.defined and b.defined)
