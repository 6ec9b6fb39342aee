"""Describing functions over their whole domain: at, just above and just below each kind's
threshold (exact amplitudes), against the Fourier integral written out here (mpmath
quadrature of the output, piece by piece) and python-control's ``describing_function`` on a
grid of amplitudes; and the harmonic balance reports no solution where ``N1`` is ``0``, the
linear gain or undefined."""

import mpmath
import numpy as np
import pytest
import sympy as sp

from dsm_symbolic.loops import symbols as S
from dsm_symbolic.errors import DomainError, DsmError, ModelError
from dsm_symbolic.analysis.describing.base import Nonlinearity
from dsm_symbolic.analysis.hb import balance as BAL
from dsm_symbolic.analysis.hb import core as HBC

R = sp.Rational
EPS = R(1, 10**6)


def quad_df(n_of_theta, a, breaks=()):
    """``(1/(pi a)) int_0^{2 pi} n1(a sin th) (sin th + i cos th) d th`` by mpmath."""
    with mpmath.workdps(30):
        pts = sorted({mpmath.mpf(0), 2 * mpmath.pi, *[mpmath.mpf(b) for b in breaks]})
        re = mpmath.quad(lambda th: n_of_theta(th) * mpmath.sin(th), pts)
        im = mpmath.quad(lambda th: n_of_theta(th) * mpmath.cos(th), pts)
        return complex((re + 1j * im) / (mpmath.pi * a))


def num(e):
    return complex(sp.N(e, 30))


def dead_zone_output(a, dz):
    # sign(e) outside |e| <= delta, 0 inside (e = a sin th)
    return lambda th: (mpmath.sign(mpmath.sin(th)) if abs(a * mpmath.sin(th)) > dz else 0)


def dead_zone_breaks(a, dz):
    if a <= dz:
        return [mpmath.pi]
    t0 = mpmath.asin(dz / a)
    return [t0, mpmath.pi - t0, mpmath.pi + t0, 2 * mpmath.pi - t0]


def saturation_output(a, d):
    return lambda th: max(-1, min(1, a * mpmath.sin(th) / d))


def hysteresis_output(a, b):
    # +1 once e = a sin th has risen through b (th0 = asin(b/a)), -1 once it fell through -b
    th0 = mpmath.asin(min(1, mpmath.mpf(b.p) / b.q / (mpmath.mpf(a.p) / a.q)))
    return (lambda th: 1 if th0 <= th < mpmath.pi + th0 else -1), [th0, mpmath.pi + th0]


# --------------------------------------------------------------------------- thresholds


@pytest.mark.parametrize("a", [R(1, 10), R(1, 2) - EPS, R(1, 2), R(0)])
def test_dead_zone_relay_is_zero_inside_and_at_the_dead_zone(a):
    # the bug report's case: delta = 1/2, a = 1/10 gave 62.38 i
    nl = Nonlinearity("dead_zone_relay", dead_zone=R(1, 2))
    assert nl.describing_function(a) == 0
    assert nl.describing_function(float(a)) == 0
    if a > 0:
        assert quad_df(dead_zone_output(a, R(1, 2)), a, [mpmath.pi]) == 0


@pytest.mark.parametrize("a", [R(1, 2) + EPS, R(51, 100), R(3, 4), R(5)])
def test_dead_zone_relay_above_the_dead_zone_is_its_fourier_integral(a):
    nl = Nonlinearity("dead_zone_relay", dead_zone=R(1, 2))
    got = num(nl.describing_function(a))
    want = quad_df(dead_zone_output(a, R(1, 2)), a, dead_zone_breaks(a, 0.5))
    assert got == pytest.approx(want, rel=1e-12, abs=1e-14)
    assert got.real > 0 and got.imag == 0


@pytest.mark.parametrize("a", [R(0), R(1, 10), R(1, 2) - EPS, R(1, 2)])
def test_saturation_is_the_linear_gain_up_to_the_limit(a):
    # the bug report's case: a < d gave 1 + 1.37 i; the unit element e/d has the slope 1/d
    d = R(1, 2)
    nl = Nonlinearity("saturation", limit=d)
    assert nl.describing_function(a) == 1 / d
    if a > 0:
        assert quad_df(saturation_output(a, d), a, [mpmath.pi]) == pytest.approx(2, rel=1e-12)


@pytest.mark.parametrize("a", [R(1, 2) + EPS, R(3, 5), R(4)])
def test_saturation_beyond_the_limit_is_its_fourier_integral_and_continuous(a):
    d = R(1, 2)
    nl = Nonlinearity("saturation", limit=d)
    got = num(nl.describing_function(a))
    t1 = mpmath.asin(mpmath.mpf(d) / a)
    want = quad_df(saturation_output(a, d), a, [t1, mpmath.pi - t1, mpmath.pi + t1, 2 * mpmath.pi - t1])
    assert got == pytest.approx(want, rel=1e-12)
    assert 0 < got.real < 2 and got.imag == 0
    if a == d + EPS:
        assert got.real == pytest.approx(2, rel=1e-6)  # continuous at a = d


@pytest.mark.parametrize("a", [R(0), R(1, 20), R(1, 10) - EPS])
def test_hysteresis_relay_is_undefined_below_b_with_a_one_line_error(a):
    nl = Nonlinearity("relay_hysteresis", hysteresis=R(1, 10))
    with pytest.raises(DomainError) as exc:
        nl.describing_function(a)
    msg = str(exc.value)
    assert "\n" not in msg and "undefined below a = b = 1/10" in msg and f"a = {a}" in msg
    assert isinstance(exc.value, ModelError) and isinstance(exc.value, DsmError)
    with pytest.raises(DomainError):
        nl.describing_function(float(a))


@pytest.mark.parametrize("a", [R(1, 10), R(1, 10) + EPS, R(1, 5), R(3)])
def test_hysteresis_relay_from_b_on_is_its_fourier_integral(a):
    nl = Nonlinearity("relay_hysteresis", hysteresis=R(1, 10))
    got = num(nl.describing_function(a))
    n, brk = hysteresis_output(a, R(1, 10))
    assert got == pytest.approx(quad_df(n, a, brk), rel=1e-12, abs=1e-14)
    if a == R(1, 10):
        # at a = b the output switches at pi/2 and 3 pi/2: a square wave lagging by pi/2
        assert sp.simplify(nl.describing_function(a) + 4 * sp.I / (sp.pi * a)) == 0


def test_a_float_amplitude_is_compared_by_its_exact_value():
    # 0.1 (binary) is a little above 1/10, 0.3 a little below 3/10
    assert Nonlinearity("dead_zone_relay", dead_zone=R(1, 10)).describing_function(0.1) != 0
    with pytest.raises(DomainError):
        Nonlinearity("relay_hysteresis", hysteresis=R(3, 10)).describing_function(0.3)
    assert Nonlinearity("saturation", limit=R(1, 2)).describing_function(0.5) == 2


@pytest.mark.parametrize("kind,params", [
    ("relay", {}), ("power_relay", {"exponent": R(1, 2)}), ("twisting", {"c1": 2, "c2": 1}),
    ("super_twisting", {"k1": R(3, 2), "k2": R(11, 10)}),
])
def test_the_relays_without_threshold_are_undefined_at_zero_and_defined_above(kind, params):
    nl = Nonlinearity(kind, **params)
    with pytest.raises(DomainError, match="undefined at a = 0"):
        nl.describing_function(0, 1)
    got = num(nl.describing_function(EPS, 1))
    assert abs(got) > 1e3 and got == got  # large, finite
    with pytest.raises(DomainError, match=r"amplitude a = -1/10 is negative"):
        nl.describing_function(R(-1, 10), 1)


def test_super_twisting_needs_a_positive_frequency():
    nl = Nonlinearity("super_twisting", k1=R(3, 2), k2=R(11, 10))
    for w in (0, -1, 0.0):
        with pytest.raises(DomainError, match="frequency omega = .* must be positive"):
            nl.describing_function(1, w)


@pytest.mark.parametrize("bad", [sp.I, "1/2", True, float("nan"), float("inf")])
def test_amplitudes_that_are_no_real_numbers_are_refused(bad):
    with pytest.raises(DomainError):
        Nonlinearity("dead_zone_relay", dead_zone=R(1, 2)).describing_function(bad)


# --------------------------------------------------------------------------- symbolic


def test_a_symbolic_amplitude_gets_the_piecewise_describing_function():
    a = sp.Symbol("a", positive=True)
    dz = Nonlinearity("dead_zone_relay", dead_zone=R(1, 2))
    N = dz.describing_function(a)
    assert isinstance(N, sp.Piecewise)
    for v in (R(1, 10), R(1, 2), R(3, 5), R(7)):
        assert sp.simplify(N.subs(a, v) - dz.describing_function(v)) == 0
    sat = Nonlinearity("saturation", limit=R(1, 2)).describing_function(a)
    assert sat.subs(a, R(1, 3)) == 2
    hy = Nonlinearity("relay_hysteresis", hysteresis=R(1, 10)).describing_function(a)
    assert hy.subs(a, R(1, 20)) is sp.nan  # undefined below b
    assert sp.simplify(hy.subs(a, R(1, 5)) - Nonlinearity(
        "relay_hysteresis", hysteresis=R(1, 10)).formula(R(1, 5))) == 0
    # the relay's domain a > 0 is implied by a positive symbol: no Piecewise
    assert not isinstance(Nonlinearity("relay").describing_function(a), sp.Piecewise)


def test_an_amplitude_known_to_exceed_the_threshold_gets_the_formula():
    t = sp.Symbol("t", positive=True)
    delta = sp.Symbol("delta", positive=True)
    nl = Nonlinearity("dead_zone_relay", dead_zone=delta)
    assert nl.describing_function(delta + t) == nl.formula(delta + t)
    assert nl.describing_function(delta / 2) == 0
    assert Nonlinearity("saturation", limit=delta).describing_function(delta) == 1 / delta


def test_the_domain_is_described_for_the_report():
    assert Nonlinearity("dead_zone_relay", dead_zone=R(1, 2)).domain() == "a > 1/2; N1 = 0 for 0 <= a <= 1/2"
    assert "2 (the linear gain)" in Nonlinearity("saturation", limit=R(1, 2)).domain()
    assert "undefined for a < 1/10" in Nonlinearity("relay_hysteresis", hysteresis=R(1, 10)).domain()
    assert "omega > 0" in Nonlinearity("super_twisting", k1=1, k2=1).domain()


# --------------------------------------------------------------------------- python-control

GRID = np.concatenate([np.linspace(0.0, 3.0, 61), [0.1, 0.5, 0.5 + 1e-9, 0.5 - 1e-9]])


def test_saturation_agrees_with_python_control_on_the_whole_grid():
    control = pytest.importorskip("control")
    d = 0.5
    # control's saturation has slope 1 and level d; the unit element here is e/d, level 1
    want = np.array([control.describing_function(control.saturation_nonlinearity(d), A)
                     for A in GRID]) / d
    got = Nonlinearity("saturation", limit=R(1, 2)).describing_function(GRID)
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-14)


def test_hysteresis_agrees_with_python_control_and_is_undefined_where_control_says_nan():
    control = pytest.importorskip("control")
    b = 0.5
    nl = Nonlinearity("relay_hysteresis", hysteresis=R(1, 2))
    for A in GRID:
        want = complex(control.describing_function(control.relay_hysteresis_nonlinearity(1, b), A))
        if np.isnan(want):
            assert A < b
            with pytest.raises(DomainError):
                nl.describing_function(A)
        else:
            assert A >= b
            assert complex(nl.describing_function(np.array([A]))[0]) == pytest.approx(
                want, rel=1e-12, abs=1e-14)


@pytest.mark.parametrize("kind,params,f", [
    ("dead_zone_relay", {"dead_zone": R(1, 2)}, lambda x: np.sign(x) * (np.abs(x) > 0.5)),
    ("relay", {}, np.sign),
])
def test_the_dead_zone_relay_agrees_with_control_for_a_python_function(kind, params, f):
    control = pytest.importorskip("control")
    grid = np.concatenate([GRID[1::6], GRID[-3:]])  # every sixth point and the thresholds
    want = np.ravel(control.describing_function(f, grid, num_points=20000))
    got = Nonlinearity(kind, **params).describing_function(grid)
    # control integrates by a rectangle rule on num_points samples (a jump costs 1/num_points)
    np.testing.assert_allclose(got, want, rtol=1e-3, atol=1e-3)
    if kind == "dead_zone_relay":
        quad = [quad_df(dead_zone_output(A, 0.5), A, dead_zone_breaks(A, 0.5)) for A in grid]
        np.testing.assert_allclose(got, quad, rtol=1e-10, atol=1e-12)


# --------------------------------------------------------------------------- harmonic balance


def _hb(k, nl, mu=R(1)):
    # P = k/(s (mu s + 1)^2): Im P(i w) = 0 at w = 1/mu, where G_eff = -P has Re = k mu/2
    s = S.s
    G = sp.cancel(-k / (s * (mu * s + 1) ** 2))
    return BAL.hb_solutions(G, G, nl)


@pytest.mark.parametrize("k", [R(1) - EPS, R(1), R(1) + EPS, R(3)])
def test_saturation_balances_only_beyond_the_linear_zone(k):
    # M Re G_eff = k/2 against d = 1/2: below or at d the loop stays linear (N1 = 1/d)
    d = R(1, 2)
    nl = Nonlinearity("saturation", limit=d)
    sols = _hb(k, nl)
    if k <= 1:
        assert sols == []
        return
    (h,) = sols
    assert h["amplitude"] > 0.5
    assert num(nl.describing_function(h["amplitude"])).real * float(k) / 2 == pytest.approx(1, rel=1e-9)


@pytest.mark.parametrize("k", [R(1, 2), R(2), R(10)])
def test_dead_zone_and_hysteresis_balances_lie_where_the_formula_holds(k):
    dz = Nonlinearity("dead_zone_relay", dead_zone=R(1, 2))
    for h in _hb(k, dz):
        assert h["amplitude"] > 0.5
        got = num(dz.describing_function(h["amplitude"]))
        assert got.real * float(k) / 2 == pytest.approx(1, rel=1e-9)
    hy = Nonlinearity("relay_hysteresis", hysteresis=R(1, 10))
    for h in _hb(k, hy):
        assert h["amplitude"] >= 0.1


def test_the_dead_zone_has_no_balance_when_the_loop_gain_is_too_small():
    # 4 R/pi >= 2 delta is needed (R = k/2): k = 1/2 gives 4 R/pi = 0.32 < 1
    assert _hb(R(1, 2), Nonlinearity("dead_zone_relay", dead_zone=R(1, 2))) == []
    assert len(_hb(R(10), Nonlinearity("dead_zone_relay", dead_zone=R(1, 2)))) == 2


def test_no_solution_outside_the_domain_survives_the_check():
    nl = Nonlinearity("dead_zone_relay", dead_zone=R(1, 2))
    fake = [{"amplitude": 0.25}, {"amplitude": 0.5}, {"amplitude": 0.75}]
    assert [e for e in fake if HBC._in_domain(nl, e)] == [{"amplitude": 0.75}]


@pytest.mark.parametrize("kind,params,lo", [
    ("dead_zone_relay", {"dead_zone": R(1, 2)}, 0.5), ("saturation", {"limit": R(1, 2)}, 0.5),
    ("relay_hysteresis", {"hysteresis": R(1, 10)}, 0.1),
])
def test_with_an_input_delay_every_balance_lies_where_the_formula_holds(kind, params, lo):
    nl = Nonlinearity(kind, **params)
    s = S.s
    for k in (R(1, 2), R(3)):
        G = sp.cancel(-k / (s * (s + 1)))
        sols = BAL.hb_solutions(G, G, nl, delay=R(1, 2))
        assert sols or k < 1  # the larger gain balances for every kind
        for h in sols:
            assert h["amplitude"] > lo or (kind == "relay_hysteresis" and h["amplitude"] >= lo)
            # the balance itself: M G_eff(i w) e^{-i w theta} N1(a) = 1 (M = 1)
            w = h["frequency"]
            L = complex(sp.N(G.subs(s, sp.I * w))) * np.exp(-0.5j * w)
            assert L * num(nl.describing_function(h["amplitude"])) == pytest.approx(1, rel=1e-8)
