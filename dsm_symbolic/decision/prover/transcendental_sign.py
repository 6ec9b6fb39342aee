"""Signs of one-variable expressions with transcendental functions on an interval, for
:mod:`.transcendental`.

:class:`SignProver` proves ``f op 0`` for every ``x`` of an interval ``I`` by four rules, each a
one-line fact of calculus, down to algebraic leaves that the prover's own methods decide (so
every leaf is a VERIFIED of two independent methods):

* ``algebraic``: ``f`` holds no transcendental function: a leaf, ``f op 0`` under ``x in I``;
* ``inverse``: every transcendental function of ``f`` is one ``F(x)`` (``tan x``), ``I`` lies in
  a branch where ``F`` is monotone with inverse ``G`` (``(-pi/2, pi/2)`` for ``tan``), and
  ``f(G(t))`` is algebraic in ``t = F(x)``: a leaf over ``t in F(I)`` (an enclosure of the image
  with rational ends, never smaller than it);
* ``factors``: ``f = c prod f_i^(n_i)``; every factor but one has a proved strict sign: the
  remaining one decides;
* ``monotone``: ``f`` is defined on ``I`` (its domain conditions proved), its value ``L`` at an
  end ``a`` of ``I`` is a real constant of known sign, and ``f'`` has a proved sign on the
  interior: ``f - L`` has the sign of ``f' (x - a)`` by the mean value theorem.

Anything else is not proved (never disproved: a rule that does not apply proves nothing).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import sympy as sp

FUNCTIONS = (sp.asin, sp.acos, sp.atan, sp.tan, sp.sin, sp.cos, sp.exp, sp.log)

#: how deep the rules may nest (a factor of a derivative of a factor ...)
MAX_DEPTH = 5
#: how often an interval may be halved, nested
MAX_SPLITS = 2

_REL = {">": sp.StrictGreaterThan, ">=": sp.GreaterThan, "<": sp.StrictLessThan, "<=": sp.LessThan}
_NEG = {">": "<", ">=": "<=", "<": ">", "<=": ">="}

#: F -> (inverse G, branch lo, branch hi, lo open, hi open, increasing)
_INVERSES = {
    sp.tan: (sp.atan, -sp.pi / 2, sp.pi / 2, True, True, True),
    sp.sin: (sp.asin, -sp.pi / 2, sp.pi / 2, False, False, True),
    sp.cos: (sp.acos, sp.S.Zero, sp.pi, False, False, False),
    sp.exp: (sp.log, -sp.oo, sp.oo, True, True, True),
    sp.log: (sp.exp, sp.S.Zero, sp.oo, True, True, True),
    sp.atan: (sp.tan, -sp.oo, sp.oo, True, True, True),
    sp.asin: (sp.sin, -sp.S.One, sp.S.One, False, False, True),
    sp.acos: (sp.cos, -sp.S.One, sp.S.One, False, False, False),
}


def transcendental_atoms(e) -> set:
    """The applications of :data:`FUNCTIONS` in ``e``."""
    return {a for a in e.atoms(sp.Function) if isinstance(a, FUNCTIONS)}


@dataclass(frozen=True)
class Interval:
    """``lo < x < hi`` (or ``<=`` at a closed end); ends are SymPy constants or ``-oo``/``oo``."""

    lo: sp.Expr
    hi: sp.Expr
    lo_open: bool = True
    hi_open: bool = True

    def relations(self, x) -> list:
        out = []
        if self.lo != -sp.oo:
            out.append((sp.StrictGreaterThan if self.lo_open else sp.GreaterThan)(x, self.lo, evaluate=False))
        if self.hi != sp.oo:
            out.append((sp.StrictLessThan if self.hi_open else sp.LessThan)(x, self.hi, evaluate=False))
        return out

    def middle(self):
        """A point inside: the midpoint, an end +- 1 on a half-line, 0 on the line."""
        if self.lo == -sp.oo and self.hi == sp.oo:
            return sp.S.Zero
        if self.hi == sp.oo:
            return self.lo + 1
        if self.lo == -sp.oo:
            return self.hi - 1
        return (self.lo + self.hi) / 2

    def interior(self) -> "Interval":
        return Interval(self.lo, self.hi, True, True)

    def __str__(self):
        return f"{'(' if self.lo_open else '['}{self.lo}, {self.hi}{')' if self.hi_open else ']'}"


def constant_sign(c):
    """The sign (-1, 0, 1) of a real constant with transcendental functions, certified by arb
    balls at rising precision (0 only where SymPy evaluates it to 0); None if not shown or not a
    finite real number."""
    import flint

    from ..exact.intervals import to_arb

    c = sp.sympify(c, strict=True)
    if c.has(sp.zoo, sp.nan, sp.oo, -sp.oo, sp.I):
        return None
    if c.is_Rational:
        return int(c.p > 0) - int(c.p < 0)
    c = c.xreplace({a: sp.pi / 2 - sp.asin(a.args[0]) for a in c.atoms(sp.acos)})
    old = flint.ctx.prec
    try:
        for prec in (64, 256, 1024):
            flint.ctx.prec = prec
            try:
                b = to_arb(c)
            except (ValueError, TypeError, ZeroDivisionError):
                return None
            if not b.is_finite():
                return None
            if b > 0:
                return 1
            if b < 0:
                return -1
    finally:
        flint.ctx.prec = old
    return None


def less_equal(p, q, strict=False):
    """Is ``p <= q`` (``p < q``) proved, for constants or infinities?"""
    if p == -sp.oo or q == sp.oo:
        return not (strict and p == q)
    if p == sp.oo or q == -sp.oo:
        return False
    s = sp.S.Zero if p == q else constant_sign(q - p)
    return s is not None and (s > 0 or (s == 0 and not strict))


def domain_conditions(e, smooth=False) -> list:
    """``(g, op)`` pairs, ``g op 0`` where ``e`` is defined (``op`` may be ``!=``); ``smooth``:
    where it is differentiable as well (radicands > 0, ``asin``/``acos`` arguments inside
    ``(-1, 1)``)."""
    out = []
    for p in e.atoms(sp.Pow):
        b, k = p.args
        if k.is_Rational and not k.is_Integer:
            out.append((b, ">" if k < 0 or smooth else ">="))
        elif k.is_negative:
            out.append((b, "!="))
    for a in e.atoms(sp.asin, sp.acos):
        op = ">" if smooth else ">="
        out += [(1 - a.args[0], op), (a.args[0] + 1, op)]
    for a in e.atoms(sp.log):
        out.append((a.args[0], ">"))
    for a in e.atoms(sp.tan):
        out.append((sp.cos(a.args[0]), "!="))
    return [(g, op) for g, op in out if not (g.is_number and g.is_zero is False and op == "!=")]


class SignProver:
    """Proves ``f op 0`` on ``interval`` of ``x``; ``decide(relation, hypotheses)`` decides an
    algebraic leaf (True only for a VERIFIED).  ``steps`` records each rule that applied."""

    def __init__(self, x, interval: Interval, decide, deadline=None, steps=None, memo=None, splits=0):
        self.x, self.interval, self.decide, self.deadline = x, interval, decide, deadline
        self.steps = [] if steps is None else steps
        self.memo = {} if memo is None else memo
        self.splits = splits

    def _child(self, interval, splits=None):
        return SignProver(self.x, interval, self.decide, self.deadline, self.steps, self.memo,
                          self.splits if splits is None else splits)

    def holds(self, f, op, depth=0) -> bool:
        """Is ``f op 0`` proved on the interval?  On success the lines of its proof (those of
        the sub-goals it used, then its own) are added to ``steps``; a rule that failed adds
        none."""
        key = (f, op, self.interval)
        if key not in self.memo:
            self.memo[key] = (False, ())  # a goal that recurs into itself is not proved by itself
            mark = len(self.steps)
            ok = self._holds(f, op, depth)
            lines = tuple(self.steps[mark:])
            del self.steps[mark:]
            self.memo[key] = (ok, lines)
        ok, lines = self.memo[key]
        if ok:
            self.steps.extend(line for line in lines if line not in self.steps)
        return ok

    def _holds(self, f, op, depth) -> bool:
        if depth > MAX_DEPTH or (self.deadline is not None and time.perf_counter() > self.deadline):
            return False
        if op == "!=":
            return self._first((self.holds, f, ">", depth), (self.holds, f, "<", depth))
        if f.is_number:
            s = constant_sign(f)
            return s is not None and s in {">": (1,), ">=": (0, 1), "<": (-1,), "<=": (-1, 0)}[op]
        if not transcendental_atoms(f):
            return self._leaf(f, op, self.x, self.interval, "algebraic")
        if self._fails_inside(f, op):
            return False
        return self._first((self._by_inverse, f, op), (self._by_shift, f, op, depth),
                           (self._by_factors, f, op, depth), (self._by_monotonicity, f, op, depth),
                           (self._by_splitting, f, op, depth))

    def _by_shift(self, f, op, depth) -> bool:
        """``x = y + k pi`` for the integer ``k`` nearest the interval's midpoint over ``pi``,
        where every function of ``f`` is a ``sin``, ``cos`` or ``tan`` of ``x`` (SymPy's
        ``tan(y + pi) = tan(y)``, ``sin(y + pi) = -sin(y)``): the same goal on the shifted
        interval, a bijection."""
        I = self.interval
        atoms = transcendental_atoms(f)
        if (I.lo in (sp.oo, -sp.oo) or I.hi in (sp.oo, -sp.oo)
                or any(not isinstance(a, (sp.sin, sp.cos, sp.tan)) or a.args[0] != self.x for a in atoms)):
            return False
        k = _nearest_multiple_of_pi((I.lo + I.hi) / 2)
        if not k:
            return False
        y = sp.Dummy(f"y{len(self.memo)}", real=True)  # a name per shift, for the proof's lines
        g = f.xreplace({self.x: y + k * sp.pi})
        if any(a.args[0] != y for a in transcendental_atoms(g)):
            return False
        shifted = Interval(I.lo - k * sp.pi, I.hi - k * sp.pi, I.lo_open, I.hi_open)
        child = SignProver(y, shifted, self.decide, self.deadline, self.steps, self.memo, self.splits)
        if child.holds(g, op, depth + 1):
            self.steps.append(f"shift: {self.x} = {y} + {k} pi, {f} = {g}, on {shifted}")
            return True
        return False

    def _by_splitting(self, f, op, depth) -> bool:
        """``I = (a, m] u [m, b)`` at the midpoint (0 on the whole line, an end +- 1 on a
        half-line), each half proved on its own (at most :data:`MAX_SPLITS` times nested)."""
        I = self.interval
        if self.splits >= MAX_SPLITS:
            return False
        m = I.middle()
        halves = (Interval(I.lo, m, I.lo_open, False), Interval(m, I.hi, False, I.hi_open))
        if all(self._child(h, self.splits + 1).holds(f, op, depth + 1) for h in halves):
            self.steps.append(f"split: {f} {op} 0 on {halves[0]} and on {halves[1]}")
            return True
        return False

    def _fails_inside(self, f, op) -> bool:
        """Is ``f op 0`` certified false at a point inside the interval (its midpoint, an end
        +- 1 on a half-line, 0 on the line)?  Then no rule is tried (a goal that is false)."""
        s = constant_sign(f.xreplace({self.x: self.interval.middle()}))
        return s is not None and s not in {">": (1,), ">=": (0, 1), "<": (-1,), "<=": (-1, 0)}[op]

    def _first(self, *attempts) -> bool:
        """The first attempt ``(rule, *args)`` that proves its goal; the lines of those that
        failed are taken back."""
        for rule, *args in attempts:
            mark = len(self.steps)
            if rule(*args):
                return True
            del self.steps[mark:]
        return False

    def _leaf(self, g, op, var, interval, rule) -> bool:
        rel = _REL[op](g, 0, evaluate=False)
        ok = self.decide(rel, interval.relations(var))
        if ok:
            self.steps.append(f"{rule}: {rel} on {var} in {interval}")
        return ok

    def defined(self, f, depth, smooth=False) -> bool:
        """Every domain condition of ``f`` proved on the interval (``smooth``: those of its
        derivative's existence too)."""
        return all(self.holds(g, op, depth + 1) for g, op in domain_conditions(f, smooth))

    def _by_inverse(self, f, op) -> bool:
        atoms = transcendental_atoms(f)
        funcs = {type(a) for a in atoms}
        if len(funcs) != 1 or any(a.args[0] != self.x for a in atoms):
            return False
        F = funcs.pop()
        G, blo, bhi, blo_open, bhi_open, increasing = _INVERSES[F]
        I = self.interval
        if not (less_equal(blo, I.lo, strict=blo_open and not I.lo_open)
                and less_equal(I.hi, bhi, strict=bhi_open and not I.hi_open)):
            return False
        t = sp.Dummy("t", real=True)
        g = f.xreplace({F(self.x): t}).xreplace({self.x: G(t)})
        if transcendental_atoms(g) or g.free_symbols - {t}:
            return False
        image = _image(F, I, increasing)
        return image is not None and self._leaf(g, op, t, image, f"inverse {F.__name__}({self.x}) = t")

    def _by_factors(self, f, op, depth) -> bool:
        num, den = sp.fraction(sp.together(f))
        parts = [(m, 1) for m in sp.Mul.make_args(num)] + [(m, -1) for m in sp.Mul.make_args(den)]
        parts = [_base_power(m, s) for m, s in parts]
        if sum(1 for b, _ in parts if not b.is_number) < 2:
            return False
        sign, unknown = 1, []
        for b, k in parts:
            s = constant_sign(b) if b.is_number else self._strict_sign(b, depth)
            if s is None or s == 0:
                if k % 2 == 0 or k < 0:
                    return False
                unknown.append(b)
            elif s < 0 and k % 2:
                sign = -sign
        if len(unknown) > 1:
            return False
        if not unknown:
            ok = {">": sign > 0, ">=": sign > 0, "<": sign < 0, "<=": sign < 0}[op]
            if ok:
                self.steps.append(f"factors: every factor of {f} has a proved sign, the product's {sign:+d}")
            return ok
        ok = self.holds(unknown[0], op if sign > 0 else _NEG[op], depth + 1)
        if ok:
            self.steps.append(f"factors: the sign of {f} is {'' if sign > 0 else 'minus '}that of {unknown[0]}")
        return ok

    def _strict_sign(self, b, depth):
        if self.holds(b, ">", depth + 1):
            return 1
        if self.holds(b, "<", depth + 1):
            return -1
        return None

    def _by_monotonicity(self, f, op, depth) -> bool:
        """The mean value theorem on ``[a, x]`` for an end ``a``: ``f`` differentiable inside
        (its smooth domain conditions proved there), continuous at each closed end (a finite
        real value there)."""
        I = self.interval
        inner = self._child(I.interior())
        closed = [e for e, is_closed in ((I.lo, not I.lo_open), (I.hi, not I.hi_open)) if is_closed]
        if (f.has(sp.Abs, sp.Max, sp.Min) or any(constant_sign(f.xreplace({self.x: e})) is None for e in closed)
                or not inner.defined(f, depth, smooth=True)):
            return False
        positive = op in (">", ">=")
        df = sp.diff(f, self.x)
        for end, closed, rising in ((I.lo, not I.lo_open, positive), (I.hi, not I.hi_open, not positive)):
            if end in (sp.oo, -sp.oo):
                continue
            value = f.xreplace({self.x: end})
            s = constant_sign(value)
            if s is None or (s < 0 if positive else s > 0):
                continue
            strict = op in (">", "<") and s == 0
            if strict and closed:
                continue
            dop = (">" if rising else "<") if strict else (">=" if rising else "<=")
            if inner.holds(df, dop, depth + 1):
                self.steps.append(f"monotone: {f} = {value} at {self.x} = {end} and its derivative "
                                  f"{df} {dop} 0 on {I.interior()}")
                return True
        return False


def _nearest_multiple_of_pi(c):
    """The integer nearest ``c/pi`` (0 where the enclosure does not tell)."""
    from ..exact.intervals import enclose

    try:
        lo, hi = enclose(c / sp.pi, prec=64)
    except (ValueError, TypeError):
        return 0
    k_lo, k_hi = round(lo), round(hi)
    return int(k_lo) if k_lo == k_hi else 0


def _base_power(m, s):
    b, k = m.as_base_exp()
    if k.is_Integer and not b.is_number:
        return b, int(k) * s
    return m, s


def _image(F, I: Interval, increasing) -> Interval | None:
    """An interval with rational (or infinite) ends holding ``F(I)``."""
    lo = _end_image(F, I.lo, low=increasing)
    hi = _end_image(F, I.hi, low=not increasing)
    if lo is None or hi is None:
        return None
    (a, a_open), (b, b_open) = (lo, hi) if increasing else (hi, lo)
    if increasing:
        return Interval(a, b, a_open and I.lo_open, b_open and I.hi_open)
    return Interval(a, b, a_open and I.hi_open, b_open and I.lo_open)


def _end_image(F, end, low):
    """``(bound, open)``: a lower (``low``) or upper bound of ``F`` at an end of the interval;
    an infinite end or an infinite value gives ``-oo``/``oo``."""
    from ..exact.intervals import enclose

    if end in (sp.oo, -sp.oo):
        limit = F(end)
        if limit.is_number and limit.is_finite:
            end_value = limit
        else:
            return (-sp.oo if low else sp.oo), True
    else:
        end_value = F(end)
    if end_value.has(sp.zoo, sp.oo, -sp.oo, sp.nan):
        return (-sp.oo if low else sp.oo), True
    if end_value.is_Rational or not end_value.atoms(sp.Function):
        return end_value, True  # exact: rationals, pi, radicals (the prover takes them)
    try:
        lo, hi = enclose(end_value.xreplace({a: sp.pi / 2 - sp.asin(a.args[0]) for a in end_value.atoms(sp.acos)}))
    except (ValueError, TypeError):
        return None
    return (sp.Rational(lo.numerator, lo.denominator) if low else sp.Rational(hi.numerator, hi.denominator)), False
