"""Exact numbers for the prover: rationals, simplest rationals, exact bounds, signs of constants.

Everything here is exact.  Balls (python-flint ``arb``) appear only as a first, rigorous filter
when deciding the sign of a constant; a ball that cannot exclude zero falls back to an exact zero
test.
"""

from __future__ import annotations

import math
from fractions import Fraction

import sympy as sp
from flint import arb, ctx, fmpq

INF = math.inf


# ----------------------------------------------------------------------------- conversions


def to_fraction(value) -> Fraction:
    """A Python/SymPy/flint rational as a :class:`fractions.Fraction` (exact)."""
    if isinstance(value, Fraction):
        return value
    if isinstance(value, int):
        return Fraction(value)
    if isinstance(value, fmpq):
        return Fraction(int(value.p), int(value.q))
    if isinstance(value, sp.Rational):
        return Fraction(int(value.p), int(value.q))
    if isinstance(value, str):
        return Fraction(sp.Rational(value).p, sp.Rational(value).q)
    raise TypeError(f"value={value!r} is not an exact rational")


def to_fmpq(value) -> fmpq:
    """Any exact rational as ``fmpq``."""
    if isinstance(value, fmpq):
        return value
    f = to_fraction(value)
    return fmpq(f.numerator, f.denominator)


def to_rational(value) -> sp.Rational:
    """Any exact rational as a SymPy ``Rational``."""
    f = to_fraction(value)
    return sp.Rational(f.numerator, f.denominator)


def estr(e) -> str:
    """A SymPy expression as text, without the (slow) canonical ordering of terms."""
    return sp.sstr(e, order="none")


def qstr(value) -> str:
    """An exact rational as a string ``p/q`` (``p`` for integers); infinities as ``oo``/``-oo``."""
    if isinstance(value, float) and math.isinf(value):
        return "oo" if value > 0 else "-oo"
    f = to_fraction(value)
    return str(f.numerator) if f.denominator == 1 else f"{f.numerator}/{f.denominator}"


def arf_to_fmpq(x) -> fmpq:
    """The exact value of a finite ``arf``/midpoint as ``fmpq``."""
    man, exp = x.man_exp()
    man, exp = int(man), int(exp)
    if exp >= 0:
        return fmpq(man * (1 << exp))
    return fmpq(man, 1 << (-exp))


def ball_bounds(b: arb) -> tuple[fmpq, fmpq]:
    """Rational lower and upper bounds of a finite ball (exact: mid -/+ rad)."""
    m = arf_to_fmpq(b.mid())
    r = arf_to_fmpq(b.rad())
    return m - r, m + r


def ball(lo, hi=None) -> arb:
    """A ball containing the rational interval ``[lo, hi]`` (rigorous, at the current precision)."""
    lo = to_fmpq(lo)
    if hi is None:
        return arb(lo)
    hi = to_fmpq(hi)
    if lo == hi:
        return arb(lo)
    return arb(lo).union(arb(hi))


# ----------------------------------------------------------------------------- simplest rationals


def _simplest_pos(an: int, ad: int, bn: int | None, bd: int):
    """Simplest p/q in the open interval (an/ad, bn/bd), 0 <= an/ad; bn None means +oo."""
    fl = an // ad
    if bn is None or (fl + 1) * bd < bn:
        return fl + 1, 1
    # fl <= a < b <= fl + 1; write x = fl + 1/y
    rn, rd = bn - fl * bd, bd          # b - fl = rn/rd  (> 0)
    if an == fl * ad:                  # a = fl: y > rd/rn
        y = rd // rn + 1
        return fl * y + 1, y
    sn, sd = an - fl * ad, ad          # a - fl = sn/sd  (> 0)
    p, q = _simplest_pos(rd, rn, sd, sn)   # 1/(b - fl) < y < 1/(a - fl)
    return fl * p + q, p


def simplest_between(a, b) -> Fraction:
    """The rational with the smallest denominator (then smallest size) in the open interval (a, b).

    ``a`` may be ``-inf`` and ``b`` may be ``inf``.  Stern-Brocot descent via continued fractions
    in integer arithmetic.
    """
    a_inf = isinstance(a, float) and math.isinf(a)
    b_inf = isinstance(b, float) and math.isinf(b)
    if not a_inf:
        a = to_fraction(a)
    if not b_inf:
        b = to_fraction(b)
    if not a_inf and not b_inf and not a < b:
        raise ValueError(f"empty interval ({a}, {b})")
    if (a_inf or a < 0) and (b_inf or b > 0):
        return Fraction(0)
    if not b_inf and b <= 0:
        return -simplest_between(-b, INF if a_inf else -a)
    p, q = _simplest_pos(a.numerator, a.denominator,
                         None if b_inf else b.numerator, 1 if b_inf else b.denominator)
    return Fraction(p, q)


def simplest_in_closed(a, b) -> Fraction:
    """Simplest rational in the closed interval [a, b] (a <= b finite)."""
    a, b = to_fraction(a), to_fraction(b)
    if a == b:
        return a
    cands = [simplest_between(a, b), a, b]
    return min(cands, key=lambda q: (q.denominator, abs(q.numerator)))


# ----------------------------------------------------------------------------- exact bounds


class Bound:
    """An exact real interval with open/closed ends; ``lo``/``hi`` are Fractions or +-inf.

    ``defined=False`` marks an expression that may be undefined somewhere on the domain (then no
    sign can be claimed).  Used for the sign facts behind the sign-definite reductions.
    """

    __slots__ = ("lo", "hi", "lo_open", "hi_open", "defined")

    def __init__(self, lo=-INF, hi=INF, lo_open=True, hi_open=True, defined=True):
        self.lo, self.hi = lo, hi
        self.lo_open = lo_open or (isinstance(lo, float))
        self.hi_open = hi_open or (isinstance(hi, float))
        self.defined = defined

    def __repr__(self):
        return (f"Bound({'(' if self.lo_open else '['}{qstr(self.lo)}, {qstr(self.hi)}"
                f"{')' if self.hi_open else ']'}{'' if self.defined else ', undefined?'})")

    @staticmethod
    def point(v):
        v = to_fraction(v)
        return Bound(v, v, False, False)

    @staticmethod
    def unknown():
        return Bound(defined=False)

    def sign(self):
        """+1, -1 when the sign is fixed (and the value defined), else None."""
        if not self.defined:
            return None
        if self.lo > 0 or (self.lo == 0 and self.lo_open):
            return 1
        if self.hi < 0 or (self.hi == 0 and self.hi_open):
            return -1
        return None

    def nonnegative(self):
        return self.defined and self.lo >= 0

    def contains_zero(self):
        return not (self.lo > 0 or (self.lo == 0 and self.lo_open)
                    or self.hi < 0 or (self.hi == 0 and self.hi_open))

    def intersect(self, other: "Bound") -> "Bound":
        if other.lo > self.lo or (other.lo == self.lo and other.lo_open):
            lo, lo_open = other.lo, other.lo_open
        else:
            lo, lo_open = self.lo, self.lo_open
        if other.hi < self.hi or (other.hi == self.hi and other.hi_open):
            hi, hi_open = other.hi, other.hi_open
        else:
            hi, hi_open = self.hi, self.hi_open
        return Bound(lo, hi, lo_open, hi_open, self.defined and other.defined)

    def is_empty(self):
        return self.lo > self.hi or (self.lo == self.hi and (self.lo_open or self.hi_open))

    # arithmetic ------------------------------------------------------------------------------
    def __neg__(self):
        return Bound(-self.hi, -self.lo, self.hi_open, self.lo_open, self.defined)

    def __add__(self, o: "Bound"):
        return Bound(self.lo + o.lo, self.hi + o.hi, self.lo_open or o.lo_open,
                     self.hi_open or o.hi_open, self.defined and o.defined)

    def __sub__(self, o):
        return self + (-o)

    def __mul__(self, o: "Bound"):
        cands = []
        for x, xo, xside in ((self.lo, self.lo_open, 1), (self.hi, self.hi_open, -1)):
            for y, yo, yside in ((o.lo, o.lo_open, 1), (o.hi, o.hi_open, -1)):
                cands.extend(_corner_products(x, xo, xside, y, yo, yside))
        lo = min(c[0] for c in cands)
        hi = max(c[0] for c in cands)
        lo_open = all(c[1] for c in cands if c[0] == lo)
        hi_open = all(c[1] for c in cands if c[0] == hi)
        return Bound(lo, hi, lo_open, hi_open, self.defined and o.defined)

    def inverse(self):
        s = self.sign()
        if s is None:
            return Bound.unknown()
        if s > 0:
            lo = Fraction(0) if isinstance(self.hi, float) else 1 / self.hi
            lo_open = isinstance(self.hi, float) or self.hi_open
            hi = INF if self.lo == 0 else 1 / self.lo
            return Bound(lo, hi, lo_open, self.lo_open, self.defined)
        return -((-self).inverse())

    def abs(self):
        if self.lo >= 0:
            return self
        if self.hi <= 0:
            return -self
        top, top_open = (self.hi, self.hi_open) if self.hi >= -self.lo else (-self.lo, self.lo_open)
        if self.hi == -self.lo:
            top_open = self.hi_open and self.lo_open
        return Bound(Fraction(0), top, False, top_open, self.defined)

    def pow(self, n: int):
        if n == 0:
            return Bound.point(1)
        if n < 0:
            return self.pow(-n).inverse()
        if n % 2 == 1:
            return Bound(_powe(self.lo, n), _powe(self.hi, n), self.lo_open, self.hi_open,
                         self.defined)
        a = self.abs()
        return Bound(_powe(a.lo, n), _powe(a.hi, n), a.lo_open, a.hi_open, self.defined)

    def root(self, q: int):
        """Principal q-th root; defined only where the radicand is >= 0."""
        if not self.defined or self.lo < 0:
            return Bound.unknown()
        lo = _root_floor(self.lo, q)
        hi = INF if isinstance(self.hi, float) else _root_ceil(self.hi, q)
        # the rounded-down root is conservative, so the end is closed unless it is exactly 0
        lo_open = self.lo_open if self.lo == 0 else False
        return Bound(lo, hi, lo_open, False, True)


def _corner_products(x, xo, xside, y, yo, yside):
    """Limit values of x*y at a corner of two intervals, with 'open' flags.

    ``side`` is +1 for a lower end (values approach from above) and -1 for an upper end.
    A 0 * inf corner contributes both 0 and the infinite limit.
    """
    xinf, yinf = isinstance(x, float), isinstance(y, float)
    if (x == 0 and yinf) or (y == 0 and xinf):
        zero_open = (xo if x == 0 else yo)
        if x == 0:
            s = xside * (1 if y > 0 else -1)
        else:
            s = yside * (1 if x > 0 else -1)
        return [(Fraction(0), zero_open), (INF if s > 0 else -INF, True)]
    if x == 0 and not xo:
        return [(Fraction(0), False)]
    if y == 0 and not yo:
        return [(Fraction(0), False)]
    return [(x * y, xo or yo)]


def _powe(x, n):
    if isinstance(x, float):
        return INF if (x > 0 or n % 2 == 0) else -INF
    return x ** n


#: largest root index computed to ``bits`` bits; a larger one gets the crude bounds 1 and x
MAX_ROOT_INDEX = 1000


def _root_floor(x: Fraction, q: int, bits: int = 40) -> Fraction:
    """A rational <= x^(1/q) (exact when x is a perfect power)."""
    if x == 0:
        return Fraction(0)
    if q > MAX_ROOT_INDEX:  # x^(1/q) lies between x and 1
        return min(x, Fraction(1))
    scale = 1 << bits
    num = x.numerator * scale ** q // x.denominator
    r = _iroot(num, q)
    return Fraction(r, scale)


def _root_ceil(x: Fraction, q: int, bits: int = 40) -> Fraction:
    if x == 0:
        return Fraction(0)
    if q > MAX_ROOT_INDEX:
        return max(x, Fraction(1))
    lo = _root_floor(x, q, bits)
    if lo ** q == x:
        return lo
    return lo + Fraction(1, 1 << bits)


def _iroot(n: int, q: int) -> int:
    """floor(n^(1/q)) for n >= 0, by Newton's method from above (a number of steps logarithmic
    in n: a start near the root no longer walks to it one unit at a time)."""
    if n < 2:
        return n
    if q == 1:
        return n
    if q == 2:
        return math.isqrt(n)
    r = 1 << -(-n.bit_length() // q)  # 2^ceil(bits/q) > n^(1/q)
    while True:
        s = ((q - 1) * r + n // r ** (q - 1)) // q
        if s >= r:
            return r
        r = s


PI_BOUND = Bound(Fraction(314159, 100000), Fraction(314160, 100000), False, False)
E_BOUND = Bound(Fraction(271828, 100000), Fraction(271829, 100000), False, False)


# ----------------------------------------------------------------------------- constant signs


class Undefined(Exception):
    """An expression has no real value at the point (division by zero, root of a negative)."""


def constant_sign(value: sp.Expr):
    """The exact sign (-1, 0, 1) of a real SymPy constant, or None if it cannot be decided.

    Rationals are decided directly.  Other constants are enclosed in balls at rising precision
    (rigorous); a ball that never excludes 0 is tested for being exactly 0 (a rational function of
    pi/E that cancels, or an algebraic number whose minimal polynomial is x).
    """
    if value.is_Rational:
        return (value.p > 0) - (value.p < 0)
    if value.has(sp.zoo, sp.nan, sp.oo, -sp.oo, sp.I):
        raise Undefined(f"{value} is not a real number")
    from .arbeval import compile_expr

    old = ctx.prec
    try:
        for prec in (64, 256, 1024, 4096):
            ctx.prec = prec
            b = compile_expr(value, ())(())
            if b.is_finite():
                if b > 0:
                    return 1
                if b < 0:
                    return -1
    finally:
        ctx.prec = old
    return 0 if _is_exact_zero(value) else None


def _is_exact_zero(value: sp.Expr) -> bool:
    X = sp.Dummy("X")
    consts = [c for c in (sp.pi, sp.E) if value.has(c)]
    consts += sorted((g for g in value.atoms(sp.gamma) if g.args[0].is_Rational), key=sp.default_sort_key)
    if consts:
        reps = {c: sp.Dummy(f"c{i}", positive=True) for i, c in enumerate(consts)}
        v = sp.together(value.xreplace(reps))
        num = sp.expand(sp.numer(v))
        if num == 0:
            return True
        # a polynomial in transcendental constants is 0 iff each coefficient is 0
        try:
            coeffs = sp.Poly(num, *reps.values()).coeffs()
        except sp.PolynomialError:
            return False
        return all(_is_exact_zero(c) for c in coeffs)
    try:
        mp = sp.minimal_polynomial(value, X)
    except Exception:  # NotAlgebraic, or too hard: cannot confirm
        return False
    return sp.expand(mp - X) == 0
