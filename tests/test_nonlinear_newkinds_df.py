"""Describing functions of backlash, the three-level relay, the linear dead zone, asymmetric
saturation and static piecewise-polynomial elements: over their whole domain (at, below and
above each threshold), against mpmath quadrature of the Fourier integrals of an output
written out here independently (the hysteretic outputs by their switching rules, not by the
switching angles of the derivation), and against python-control's ``describing_function`` on
a fine grid of amplitudes."""

import control as ct
import mpmath
import numpy as np
import pytest
import sympy as sp

from dsm_symbolic.errors import DomainError, ModelError
from dsm_symbolic.analysis.describing.base import Nonlinearity
from dsm_symbolic.analysis.describing import fourier
from dsm_symbolic.analysis.describing.piecewise_kinds import pieces_of

R = sp.Rational
X = fourier.X
oo = sp.oo


def quad_df(out, a, levels=(), n=16):
    """``(1/(pi a)) int n(a sin th) (sin th + i cos th)`` over ``[-pi/2, 3 pi/2]`` (mpmath).

    The outputs have kinks and jumps where ``a sin th`` crosses a level ``c`` (a breakpoint
    or a switching level): the interval is split there (``th = asin(c/a)`` rising,
    ``pi - asin(c/a)`` falling) and into ``n`` more pieces."""
    with mpmath.workdps(25):
        a = mpmath.mpf(a)
        pts = {-mpmath.pi / 2 + 2 * mpmath.pi * i / n for i in range(n + 1)}
        for c in levels:
            c = mpmath.mpf(c)
            if abs(c) < a:
                pts |= {mpmath.asin(c / a), mpmath.pi - mpmath.asin(c / a)}
        pts = sorted(pts)
        re = mpmath.quad(lambda th: out(th) * mpmath.sin(th), pts)
        im = mpmath.quad(lambda th: out(th) * mpmath.cos(th), pts)
        return complex((re + 1j * im) / (mpmath.pi * a))


def levels_of(pieces):
    return [float(c) for lo, hi, _ in pieces for c in (lo, hi) if c.is_finite]


def backlash_output(a, b, k):
    """Steady output of the play operator for ``e = a sin th`` (``a > b/2``): rising on
    ``[-pi/2, pi/2]`` from the centre ``-a + b/2``, falling on ``[pi/2, 3 pi/2]`` from
    ``a - b/2``."""
    def out(th):
        e = a * mpmath.sin(th)
        if th <= mpmath.pi / 2:
            return k * max(e - b / 2, -a + b / 2)
        return k * min(e + b / 2, a - b / 2)
    return out


def three_level_output(a, d, h):
    def out(th):
        e = a * mpmath.sin(th)
        if th <= mpmath.pi / 2:  # rising from -a: -1 until e > -(d - h), +1 from d + h
            return -1 if e < -(d - h) else (0 if e < d + h else 1)
        return 1 if e > d - h else (0 if e > -(d + h) else -1)
    return out


def static_output(pieces, a):
    fs = [(float(lo), float(hi), sp.lambdify(X, p, "mpmath")) for lo, hi, p in pieces]

    def out(th):
        x = a * mpmath.sin(th)
        for lo, hi, f in fs:
            if lo <= x <= hi:
                return f(x)
    return out


def pcdf(F, a, **kw):
    """python-control's describing function at one amplitude, as a complex."""
    return complex(np.asarray(ct.describing_function(F, a, **kw)).ravel()[0])


def num(e):
    return complex(sp.N(e, 30))


AMPS = [0.05, 0.1001, 0.13, 0.3, 0.55, 1.0, 1.7, 3.0, 10.0]


# --------------------------------------------------------------------------- backlash


@pytest.mark.parametrize("b,k", [(R(1, 5), R(1)), (R(1), R(5, 2))])
def test_backlash_against_quadrature_and_python_control(b, k):
    nl = Nonlinearity("backlash", width=b, slope=k)
    for a in AMPS:
        got = num(nl.describing_function(a))
        if a <= b / 2:
            assert got == 0
            continue
        # kinks where the centre starts moving: e = -a + b and e = a - b
        ref = quad_df(backlash_output(mpmath.mpf(a), mpmath.mpf(b), mpmath.mpf(k)), a,
                      levels=(float(b) - a, a - float(b)))
        assert abs(got - ref) < 1e-9 * max(1, abs(ref))
        pc = pcdf(ct.friction_backlash_nonlinearity(float(b)), a)
        assert abs(got - float(k) * pc) < 1e-12
        F = ct.friction_backlash_nonlinearity(float(b))  # python-control's own quadrature
        pq = pcdf(F, a, num_points=20000, try_method=False)
        assert abs(got - float(k) * pq) < 2e-3 * float(k)


def test_backlash_threshold_and_python_control_grid():
    nl = Nonlinearity("backlash", width=R(1), slope=R(1))
    assert nl.describing_function(R(1, 2)) == 0 and nl.describing_function(0) == 0
    assert nl.describing_function(R(1, 3)) == 0
    assert abs(num(nl.describing_function(R(1, 2) + R(1, 10**8)))) < 1e-3  # continuous
    grid = np.linspace(0.5001, 20, 400)
    ours = nl.describing_function(grid)
    pc = ct.describing_function(ct.friction_backlash_nonlinearity(1.0), grid)
    assert np.max(np.abs(ours - pc)) < 1e-12
    phase = np.angle(ours)
    assert np.all(np.diff(phase) > 0)  # the phase rises in a (balance_more relies on it)
    with pytest.raises(DomainError, match="negative"):
        nl.describing_function(-1)


@pytest.mark.parametrize("b,k,match", [(R(-1), R(1), "width b=-1 must be positive"),
                                       (R(0), R(1), "width b=0"),
                                       (R(1), R(0), "slope k=0 must be positive"),
                                       (R(1), R(-2), "slope k=-2")])
def test_backlash_bad_parameters(b, k, match):
    for a in (2, R(1, 100)):
        with pytest.raises(ModelError, match=match):
            Nonlinearity("backlash", width=b, slope=k).describing_function(a)


# --------------------------------------------------------------------------- three-level relay


class ThreeLevel(ct.DescribingFunctionNonlinearity):
    """A stateful three-level relay for python-control's quadrature."""

    def __init__(self, d, h):
        super().__init__()
        self.d, self.h, self.y = d, h, 0.0

    def __call__(self, x):
        if x >= self.d + self.h:
            self.y = 1.0
        elif x <= -(self.d + self.h):
            self.y = -1.0
        elif abs(x) < self.d - self.h:
            self.y = 0.0
        return self.y

    def _isstatic(self):
        return False


@pytest.mark.parametrize("d,h", [(R(1, 10), R(1, 20)), (R(1, 2), R(1, 10))])
def test_three_level_against_quadrature_and_python_control(d, h):
    nl = Nonlinearity("three_level_relay", R(1), dead_zone=d, hysteresis=h)
    for a in AMPS:
        got = num(nl.describing_function(a))
        if a < d + h:
            assert got == 0
            continue
        lv = [float(s * (d + t * h)) for s in (1, -1) for t in (1, -1)]
        ref = quad_df(three_level_output(mpmath.mpf(a), mpmath.mpf(d), mpmath.mpf(h)), a, lv)
        assert abs(got - ref) < 1e-10 * max(1, abs(ref))
        pq = pcdf(ThreeLevel(float(d), float(h)), a, num_points=40000, try_method=False)
        assert abs(got - pq) < 2e-3 * max(1, abs(got))


def test_three_level_threshold_and_limits():
    d, h = R(1, 2), R(1, 10)
    nl = Nonlinearity("three_level_relay", R(3), dead_zone=d, hysteresis=h)
    assert nl.describing_function(d + h - R(1, 10**9)) == 0
    at = num(nl.describing_function(d + h))  # switches at e = delta + h: the formula holds
    q2 = float((d - h) / (d + h))
    a = float(d + h)
    assert abs(at - (2 / (np.pi * a) * np.sqrt(1 - q2**2) - 4j * float(h) / (np.pi * a**2))) < 1e-12
    assert "a >= 3/5" in nl.domain()
    # h -> 0 tends to the dead-zone relay
    dz = Nonlinearity("dead_zone_relay", R(1), dead_zone=d)
    tiny = Nonlinearity("three_level_relay", R(1), dead_zone=d, hysteresis=R(1, 10**9))
    assert abs(num(tiny.describing_function(2)) - num(dz.describing_function(2))) < 1e-8


@pytest.mark.parametrize("d,h,match", [(R(1, 2), R(0), "h = 0 is kind dead_zone_relay"),
                                       (R(1, 2), R(1, 2), "must be below dead_zone"),
                                       (R(1, 2), R(-1), "hysteresis=-1 must be positive")])
def test_three_level_bad_parameters(d, h, match):
    for a in (2, R(1, 100)):  # above and below the (meaningless) threshold: never a value
        with pytest.raises(ModelError, match=match):
            Nonlinearity("three_level_relay", R(1), dead_zone=d, hysteresis=h).describing_function(a)


# --------------------------------------------------------------------------- single-valued


def dead_zone_fn(k, d):
    return lambda x: k * (x - d * np.sign(x)) if abs(x) > d else 0.0


def clip_fn(k, lo, up):
    return lambda x: min(max(k * x, lo), up)


@pytest.mark.parametrize("k,d", [(R(1), R(1, 10)), (R(5, 2), R(1, 2))])
def test_dead_zone_against_quadrature_and_python_control(k, d):
    nl = Nonlinearity("dead_zone", slope=k, dead_zone=d)
    sat = Nonlinearity("saturation", R(1), limit=d)
    for a in AMPS:
        got = num(nl.describing_function(a))
        if a <= d:
            assert got == 0
            continue
        assert got.imag == 0
        ref = quad_df(static_output(pieces_of(nl), a), a, levels_of(pieces_of(nl)))
        assert abs(got - ref) < 1e-10
        pq = pcdf(dead_zone_fn(float(k), float(d)), a, num_points=20000)
        assert abs(got - pq) < 1e-4 * float(k)
        # k (e - clip(e, -d, d)): N = k (1 - d N1_sat(a)), N1_sat of the unit saturation
        assert abs(got - float(k) * (1 - float(d) * num(sat.describing_function(a)))) < 1e-12
    assert nl.describing_function(0) == 0 and nl.describing_function(d) == 0


@pytest.mark.parametrize("k,lo,up", [(R(1), R(-1), R(1, 2)), (R(2), R(-3), R(1)), (R(1), R(-1), R(1))])
def test_asymmetric_saturation_against_quadrature_and_python_control(k, lo, up):
    nl = Nonlinearity("asymmetric_saturation", slope=k, lower=lo, upper=up)
    a0 = min(up, -lo) / k
    for a in AMPS:
        got = num(nl.describing_function(a))
        if a <= a0:
            assert got == float(k)
            continue
        ps = ((-oo, lo / k, lo), (lo / k, up / k, k * X), (up / k, oo, up))
        ref = quad_df(static_output(ps, a), a, levels_of(ps))
        assert abs(got - ref) < 1e-10
        # python-control's quadrature of the clipped function (its closed form returns 1 for
        # every A <= ub, which is not the describing function once A > -lb: not compared)
        pq = pcdf(clip_fn(float(k), float(lo), float(up)), a, num_points=20000)
        assert abs(got - pq) < 1e-4 * float(k)
    if lo == -up:  # symmetric: the saturation kind (level M = up, limit d = up/k)
        sat = Nonlinearity("saturation", up, limit=up / k)
        for a in (R(1, 10), R(3), R(10)):
            assert abs(num(nl.describing_function(a)) - float(up) * num(sat.describing_function(a))) < 1e-12
        grid = np.linspace(0.01, 10, 300)
        pc = ct.describing_function(ct.saturation_nonlinearity(float(up)), grid)
        assert np.max(np.abs(nl.describing_function(grid) - pc)) < 1e-12


def test_asymmetric_saturation_bias_and_bad_parameters():
    from dsm_symbolic.analysis.describing import piecewise_kinds as P

    nl = Nonlinearity("asymmetric_saturation", slope=R(1), lower=R(-1), upper=R(1, 2))
    assert not P.is_odd(nl)
    a = R(3, 2)
    t1, t2 = mpmath.asin(mpmath.mpf(1) / 3), mpmath.asin(mpmath.mpf(2) / 3)  # the kinks
    pts = [0, t1, mpmath.pi - t1, mpmath.pi + t2, 2 * mpmath.pi - t2, 2 * mpmath.pi]
    ref = mpmath.quad(lambda th: min(max(1.5 * mpmath.sin(th), -1), 0.5), pts)
    assert abs(float(sp.N(P.bias(nl, a))) - float(ref / (2 * mpmath.pi))) < 1e-12
    assert P.is_odd(Nonlinearity("asymmetric_saturation", slope=R(1), lower=R(-1), upper=R(1)))
    for lo, up, k, match in [(R(1), R(2), R(1), "lower=1 must be negative"),
                             (R(-1), R(0), R(1), "upper=0 must be positive"),
                             (R(-1), R(1), R(0), "slope k=0")]:
        with pytest.raises(ModelError, match=match):
            Nonlinearity("asymmetric_saturation", slope=k, lower=lo, upper=up).describing_function(1)


STATICS = [
    # a softened saturation (odd, continuous)
    ((-oo, R(-1), R(-1)), (R(-1), R(1), (3 * X - X**3) / 2), (R(1), oo, R(1))),
    # not odd, discontinuous, a quadratic piece and an offset
    ((-oo, R(-1, 2), R(-2)), (R(-1, 2), R(0), X**2 + X), (R(0), R(2), R(1, 3) + 2 * X),
     (R(2), oo, X - 1)),
    # one polynomial on the whole line
    ((-oo, oo, X**3 - X),),
]


@pytest.mark.parametrize("pieces", STATICS)
def test_static_against_quadrature_and_python_control(pieces):
    nl = Nonlinearity("static", pieces=pieces)
    fs = [(float(lo), float(hi), sp.lambdify(X, p)) for lo, hi, p in pieces]

    def F(x):
        for lo, hi, f in fs:
            if lo <= x <= hi:
                return float(f(x))
    for a in AMPS:
        got = num(nl.describing_function(a))
        assert got.imag == 0
        ref = quad_df(static_output(pieces, a), a, levels_of(pieces))
        assert abs(got - ref) < 1e-9 * max(1, abs(ref))
        pq = pcdf(F, a, num_points=20000, zero_check=False)
        assert abs(got - pq) < 2e-4 * max(1, abs(got))
    with pytest.raises(DomainError, match="undefined at a = 0 .the input is zero"):
        nl.describing_function(0)


def test_static_forms_are_continuous_across_breakpoints():
    nl = Nonlinearity("static", pieces=STATICS[1])
    # continuous, with a square-root onset where f jumps: steps of 1e-24 move it by ~1e-12
    for r in fourier.thresholds(STATICS[1]):
        lo, hi = num(nl.describing_function(r - R(1, 10**24))), num(nl.describing_function(r + R(1, 10**24)))
        assert abs(lo - hi) < 1e-10


def test_static_elements_equal_to_existing_kinds_have_their_describing_functions():
    a = sp.Symbol("a", positive=True)
    sign = Nonlinearity("static", pieces=((-oo, R(0), R(-1)), (R(0), oo, R(1))))
    for v in (R(1, 10), R(3), R(50)):
        assert sp.simplify(sign.describing_function(v) - 4 / (sp.pi * v)) == 0
    d = R(1, 4)
    dzr = Nonlinearity("static", pieces=((-oo, -d, R(-1)), (-d, d, R(0)), (d, oo, R(1))))
    ref = Nonlinearity("dead_zone_relay", R(1), dead_zone=d)
    for v in (R(1, 5), d, R(1, 2), R(7)):
        assert sp.simplify(dzr.describing_function(v) - ref.describing_function(v)) == 0
    lin = Nonlinearity("dead_zone", slope=R(3), dead_zone=d)
    as_static = Nonlinearity("static", pieces=pieces_of(lin))
    assert sp.simplify(lin.formula(a) - as_static.formula(a).args[-1][0]) == 0
