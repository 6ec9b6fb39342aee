"""Boxes of the interval method and the exact helpers they rest on.

The exact monotone map ``t -> x`` of one variable (:class:`VarMap`), a box of ``t`` intervals
(:class:`_Box`), the normal form of an expression at infinity, the exact Horner enclosure of a
polynomial on exact intervals, and two small expression tests.
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp
from flint import fmpq

from .exprs import is_named_constant
from .numbers import Bound, Undefined, constant_sign, to_fmpq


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
