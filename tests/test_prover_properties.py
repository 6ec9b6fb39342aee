"""Property tests: random polynomial claims whose truth is known from how they were built.

Each claim is a product of known factors (linear factors with random rational roots, squared
factors, positive-definite quadratics, a nonzero constant), compared with 0 on a random domain.
The truth is computed independently of the prover, from the factors alone, in exact rationals;
both methods must find it, and agree with each other.
"""

from fractions import Fraction

import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import _examples as EX
from dsm_symbolic.decision.prover.core import prove

x, y = sp.symbols("x y", real=True)
OPS = {">": sp.StrictGreaterThan, ">=": sp.GreaterThan, "<": sp.StrictLessThan,
       "<=": sp.LessThan, "!=": sp.Unequality}
SETTINGS = settings(max_examples=EX.examples(60), deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])

small = st.fractions(min_value=-5, max_value=5, max_denominator=8)
positive = st.fractions(min_value=Fraction(1, 8), max_value=4, max_denominator=8)


def _q(f: Fraction):
    return sp.Rational(f.numerator, f.denominator)


def _holds(op, s):
    return {">": s > 0, ">=": s >= 0, "<": s < 0, "<=": s <= 0, "!=": s != 0}[op]


# ----------------------------------------------------------------------------- one variable


@st.composite
def univariate_claims(draw):
    roots = draw(st.lists(small, min_size=0, max_size=4))
    mults = [draw(st.sampled_from([1, 2])) for _ in roots]
    quad = draw(st.booleans())
    qa, qb = draw(small), draw(positive)
    c = draw(st.sampled_from([Fraction(-3), Fraction(-1, 2), Fraction(1), Fraction(5, 2)]))
    op = draw(st.sampled_from(sorted(OPS)))
    lo = draw(st.one_of(st.none(), small))
    hi = draw(st.one_of(st.none(), small))
    if lo is not None and hi is not None and lo >= hi:
        lo, hi = hi, lo + 1 if lo == hi else lo
    closed = draw(st.booleans())
    expand = draw(st.booleans())
    return roots, mults, (qa, qb) if quad else None, c, op, lo, hi, closed, expand


def _value_1d(roots, mults, quad, c, t):
    v = c
    for r, m in zip(roots, mults):
        v *= (t - r) ** m
    if quad:
        v *= (t - quad[0]) ** 2 + quad[1]
    return v


def _truth_1d(roots, mults, quad, c, op, lo, hi, closed):
    """Exact truth: the sign pattern is fixed between the (known) roots and domain ends."""
    def inside(t):
        ok = True
        if lo is not None:
            ok = ok and (t >= lo if closed else t > lo)
        if hi is not None:
            ok = ok and (t <= hi if closed else t < hi)
        return ok
    crit = sorted(set(roots) | {e for e in (lo, hi) if e is not None})
    pts = list(crit)
    if crit:
        pts += [crit[0] - 1, crit[-1] + 1] + [(a + b) / 2 for a, b in zip(crit, crit[1:])]
    else:
        pts = [Fraction(0)]
    return all(_holds(op, _value_1d(roots, mults, quad, c, t)) for t in pts if inside(t))


def _build_1d(roots, mults, quad, c, op, lo, hi, closed, expand):
    p = _q(c)
    for r, m in zip(roots, mults):
        p *= (x - _q(r)) ** m
    if quad:
        p *= (x - _q(quad[0])) ** 2 + _q(quad[1])
    if expand:
        p = sp.expand(p)
    stmt = OPS[op](p, 0, evaluate=False)
    dom = []
    if lo is not None:
        dom.append((sp.GreaterThan if closed else sp.StrictGreaterThan)(x, _q(lo)))
    if hi is not None:
        dom.append((sp.LessThan if closed else sp.StrictLessThan)(x, _q(hi)))
    return stmt, dom


@SETTINGS
@given(univariate_claims())
def test_univariate_claims_built_from_known_factors_get_their_known_truth(claim):
    roots, mults, quad, c, op, lo, hi, closed, expand = claim
    truth = _truth_1d(roots, mults, quad, c, op, lo, hi, closed)
    stmt, dom = _build_1d(*claim)
    res = prove(stmt, dom)
    expected = "VERIFIED" if truth else "REFUTED"
    verdicts = {k: m["verdict"] for k, m in res.methods.items()}
    assert verdicts == {"exact": expected, "interval": expected}, (stmt, dom, res.reason)
    assert res.verdict == expected
    if not truth:
        # a constant statement (no roots, no quadratic factor) is false at every x: its
        # counterexample need not name x, and then any x shows it
        assert "x" in res.counterexample or not stmt.free_symbols, res.counterexample
        t = Fraction(res.counterexample.get("x", "0"))
        assert not _holds(op, _value_1d(roots, mults, quad, c, t))


# ----------------------------------------------------------------------------- two variables


@st.composite
def bivariate_claims(draw):
    """Squared lines (may meet the box), lines that miss the closed box, a PD quadratic,
    and possibly one line that crosses the box (then the claim is false)."""
    x0, y0 = draw(small), draw(small)
    w, h = draw(positive), draw(positive)
    box = (x0, x0 + w, y0, y0 + h)

    def line():
        a, b = draw(small), draw(small)
        if a == 0 and b == 0:
            a = Fraction(1)
        return a, b, draw(small)

    squares = [line() for _ in range(draw(st.integers(0, 2)))]
    misses = []
    for _ in range(draw(st.integers(0, 2))):
        a, b, _c = line()
        # shift the line so that it misses the closed box by a margin
        vals = [a * u + b * v for u in box[:2] for v in box[2:]]
        side = draw(st.sampled_from([1, -1]))
        off = -(min(vals) if side > 0 else max(vals)) + side * draw(positive)
        misses.append((a, b, off))
    crossing = None
    if draw(st.booleans()):
        a, b, _c = line()
        u, v = box[0] + w / 2, box[2] + h / 2
        crossing = (a, b, -(a * u + b * v))
    quad = draw(st.booleans())
    qc = draw(positive)
    c = draw(st.sampled_from([Fraction(-2), Fraction(1), Fraction(3, 2)]))
    op = draw(st.sampled_from(sorted(OPS)))
    return box, squares, misses, crossing, (qc if quad else None), c, op


def _lin(l, u, v):
    return l[0] * u + l[1] * v + l[2]


def _truth_2d(box, squares, misses, crossing, quad, c, op):
    corners = [(u, v) for u in box[:2] for v in box[2:]]
    if crossing is not None:
        return False  # a line through the centre: both signs (and 0) on the open box
    s = 1 if c > 0 else -1
    for l in misses:
        s *= 1 if _lin(l, *corners[0]) > 0 else -1
    meets = any(min(_lin(l, *p) for p in corners) <= 0 <= max(_lin(l, *p) for p in corners)
                for l in squares)
    return _holds(op, s) and (not meets or _holds(op, 0))


def _build_2d(box, squares, misses, crossing, quad, c, op):
    p = _q(c)
    for a, b, d in squares:
        p *= (_q(a) * x + _q(b) * y + _q(d)) ** 2
    for a, b, d in misses + ([crossing] if crossing else []):
        p *= _q(a) * x + _q(b) * y + _q(d)
    if quad is not None:
        p *= (x - _q(box[0])) ** 2 + (y - _q(box[2])) ** 2 + _q(quad)
    stmt = OPS[op](p, 0, evaluate=False)
    dom = [x >= _q(box[0]), x <= _q(box[1]), y >= _q(box[2]), y <= _q(box[3])]
    return stmt, dom


@settings(max_examples=EX.examples(40), deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(bivariate_claims())
def test_bivariate_claims_built_from_known_factors_get_their_known_truth(claim):
    truth = _truth_2d(*claim)
    stmt, dom = _build_2d(*claim)
    res = prove(stmt, dom)
    expected = "VERIFIED" if truth else "REFUTED"
    verdicts = {k: m["verdict"] for k, m in res.methods.items()}
    assert verdicts == {"exact": expected, "interval": expected}, (stmt, dom, res.reason)
    assert res.verdict == expected
    if not truth:
        pt = {x: sp.Rational(res.counterexample["x"]), y: sp.Rational(res.counterexample["y"])}
        assert not bool(stmt.func(stmt.lhs.xreplace(pt), 0))
