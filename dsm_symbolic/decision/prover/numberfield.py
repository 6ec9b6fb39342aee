"""Exact arithmetic in Q(alpha) for a real algebraic alpha, and Sturm sequences over it.

Used by the two-variable exact method on the fibres above an irrational critical value
``x = alpha``: ``alpha`` is the unique root of an irreducible ``m`` in a rational interval with a
sign change.  Elements are polynomials of degree < deg m; an element is 0 exactly when ``m``
divides it, and the sign of a non-zero element is found by enclosing ``alpha`` in ever smaller
intervals (exact bisection on the sign of ``m``) until a ball evaluation excludes 0, which must
happen since the element is not 0.

A fibre polynomial ``g(y)`` with coefficients in Q(alpha) is then decided with Sturm sequences:
the number of distinct real roots in ``(a, b]`` (a, b rational, not roots) is ``V(a) - V(b)``.
"""

from __future__ import annotations

from flint import arb, arb_poly, ctx, fmpq, fmpq_poly

from .numbers import ball_bounds
from .univariate import ExactFailure, sgn


class NumberField:
    def __init__(self, m, lo: fmpq, hi: fmpq):
        self.m = fmpq_poly(m)
        self.lo, self.hi = lo, hi
        self.s_lo = sgn(self.m(lo))
        if self.s_lo == 0 or self.s_lo == sgn(self.m(hi)):
            raise ExactFailure("algebraic number without an isolating interval")
        self.prec = 64

    def reduce(self, p: fmpq_poly) -> fmpq_poly:
        return p % self.m

    def _refine(self):
        mid = (self.lo + self.hi) / 2
        s = sgn(self.m(mid))
        if s == 0:
            raise ExactFailure("the minimal polynomial has a rational root")
        if s == self.s_lo:
            self.lo = mid
        else:
            self.hi = mid

    def ball(self) -> arb:
        return arb(self.lo).union(arb(self.hi))

    def sign(self, p: fmpq_poly) -> int:
        p = p % self.m
        if p.is_zero():
            return 0
        old = ctx.prec
        try:
            for _ in range(400):
                ctx.prec = self.prec
                v = arb_poly([arb(c) for c in p.coeffs()])(self.ball())
                if v > 0:
                    return 1
                if v < 0:
                    return -1
                self._refine()
                self.prec = min(self.prec + 16, 4096)
        finally:
            ctx.prec = old
        raise ExactFailure("could not decide the sign of an algebraic number")

    def abs_upper(self, p: fmpq_poly) -> fmpq:
        old = ctx.prec
        try:
            ctx.prec = self.prec
            v = arb_poly([arb(c) for c in (p % self.m).coeffs()])(self.ball())
        finally:
            ctx.prec = old
        lo, hi = ball_bounds(v)
        return max(abs(lo), abs(hi))

    def abs_lower(self, p: fmpq_poly) -> fmpq:
        s = self.sign(p)
        if s == 0:
            return fmpq(0)
        old = ctx.prec
        try:
            ctx.prec = self.prec
            v = arb_poly([arb(c) for c in (p % self.m).coeffs()])(self.ball())
        finally:
            ctx.prec = old
        lo, hi = ball_bounds(v)
        return lo if s > 0 else -hi

    def inv(self, p: fmpq_poly) -> fmpq_poly:
        g, s, _t = (p % self.m).xgcd(self.m)
        c = g.coeffs()[0]
        return (s * fmpq_poly([1 / c])) % self.m


# polynomials over Q(alpha): lists of fmpq_poly, lowest degree first --------------------------


def _strip(nf: NumberField, g):
    g = [nf.reduce(c) for c in g]
    while g and g[-1].is_zero():
        g.pop()
    return g


def _sub(nf, a, b):
    n = max(len(a), len(b))
    z = fmpq_poly([])
    return _strip(nf, [(a[i] if i < len(a) else z) - (b[i] if i < len(b) else z) for i in range(n)])


def _scale(nf, a, c):
    return [nf.reduce(x * c) for x in a]


def _rem(nf, a, b):
    a = list(a)
    inv_lc = nf.inv(b[-1])
    db = len(b) - 1
    while len(a) - 1 >= db and a:
        q = nf.reduce(a[-1] * inv_lc)
        shift = len(a) - 1 - db
        for i, c in enumerate(b):
            a[i + shift] = nf.reduce(a[i + shift] - q * c)
        a = _strip(nf, a)
    return a


def _deriv(nf, a):
    return _strip(nf, [a[i] * fmpq(i) for i in range(1, len(a))])


def evaluate(nf, a, r: fmpq) -> fmpq_poly:
    if not isinstance(r, fmpq):
        r = fmpq(r)
    acc = fmpq_poly([])
    for c in reversed(a):
        acc = acc * r + c
    return nf.reduce(acc)


def sturm_sequence(nf, g):
    seq = [g, _deriv(nf, g)]
    while seq[-1]:
        r = _rem(nf, seq[-2], seq[-1])
        if not r:
            break
        seq.append(_scale(nf, r, fmpq_poly([-1])))
    return [s for s in seq if s]


def _variations(signs):
    signs = [s for s in signs if s != 0]
    return sum(1 for a, b in zip(signs, signs[1:]) if a != b)


def variations_at(nf, seq, r: fmpq) -> int:
    return _variations([nf.sign(evaluate(nf, s, r)) for s in seq])


def count_roots(nf, seq, lo: fmpq, hi: fmpq) -> int:
    """Distinct real roots in (lo, hi] (lo, hi not roots)."""
    return variations_at(nf, seq, lo) - variations_at(nf, seq, hi)


def fiber_cells(nf: NumberField, polys):
    """Sign-invariant cells of the fibre: the real line in y, for polynomials over Q(alpha).

    ``polys`` is a list of coefficient lists.  Returns a list of ``(kind, data, signs)`` with
    kind ``"open"`` (data = rational sample) or ``"root"`` (data = isolating interval (lo, hi]).
    """
    gs = [_strip(nf, p) for p in polys]
    nonconst = [g for g in gs if len(g) >= 2]
    prod = [fmpq_poly([1])]
    for g in nonconst:
        out = [fmpq_poly([])] * (len(prod) + len(g) - 1)
        for i, a in enumerate(prod):
            for j, b in enumerate(g):
                out[i + j] = out[i + j] + a * b
        prod = _strip(nf, out)

    def signs_at(y: fmpq):
        return tuple(nf.sign(evaluate(nf, g, y)) if g else 0 for g in gs)

    if len(prod) < 2:
        return [("open", fmpq(0), signs_at(fmpq(0)))]
    seq = sturm_sequence(nf, prod)
    lc_low = nf.abs_lower(prod[-1])
    bound = fmpq(1) + max(nf.abs_upper(c) for c in prod[:-1]) / lc_low
    bound = fmpq(int(bound.p) // int(bound.q) + 1)
    intervals = []
    stack = [(-bound, bound, count_roots(nf, seq, -bound, bound))]
    while stack:
        lo, hi, n = stack.pop()
        if n == 0:
            continue
        if n == 1:
            intervals.append((lo, hi))
            continue
        width = hi - lo
        for j in (fmpq(1, 2), fmpq(3, 7), fmpq(4, 7), fmpq(2, 5), fmpq(3, 5)):
            mid = lo + width * j
            if nf.sign(evaluate(nf, prod, mid)) != 0:
                break
        else:
            raise ExactFailure("could not split a fibre interval")
        left = count_roots(nf, seq, lo, mid)
        stack.append((lo, mid, left))
        stack.append((mid, hi, n - left))
    intervals.sort()
    if not intervals:
        return [("open", fmpq(0), signs_at(fmpq(0)))]
    seqs = [sturm_sequence(nf, g) if len(g) >= 2 else None for g in gs]
    cells = []
    prev_hi = None
    for lo, hi in intervals:
        sample = lo if prev_hi is None else _between(prev_hi, lo)
        cells.append(("open", sample, signs_at(sample)))
        base = signs_at(lo)
        sig = tuple(0 if (sq is not None and count_roots(nf, sq, lo, hi) == 1) else s
                    for sq, s in zip(seqs, base))
        cells.append(("root", (lo, hi), sig))
        prev_hi = hi
    cells.append(("open", prev_hi, signs_at(prev_hi)))
    return cells


def _between(a: fmpq, b: fmpq) -> fmpq:
    return a if a == b else (a + b) / 2
