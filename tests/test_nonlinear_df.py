"""Describing functions of every kind against routes that do not use the library.

Each ``N1(a, w)`` is compared with the Fourier integral ``(1/(pi a)) int_0^{2 pi} n1(a sin th)
(sin th + i cos th) d th`` computed by mpmath quadrature (the output written out here, piece
by piece), at random amplitudes, and with python-control's ``describing_function`` where the
two libraries describe the same element.
"""

import random

import mpmath
import numpy as np
import pytest
import sympy as sp

from dsm_symbolic.analysis.describing.base import Nonlinearity, kinds

R = sp.Rational


def quad_df(n_of_theta, a, breaks=()):
    """The first harmonic of ``n1`` over one period, divided by the input amplitude."""
    pts = sorted({0.0, 2 * float(mpmath.pi), *[float(b) for b in breaks]})
    re = mpmath.quad(lambda th: n_of_theta(th) * mpmath.sin(th), pts)
    im = mpmath.quad(lambda th: n_of_theta(th) * mpmath.cos(th), pts)
    return complex((re + 1j * im) / (mpmath.pi * a))


def value(nl, a, w=None):
    e = nl.describing_function(sp.Float(a, 30), None if w is None else sp.Float(w, 30))
    return complex(sp.N(e, 30))


def amplitudes(seed, lo, hi, k=4):
    rng = random.Random(seed)
    return [lo + (hi - lo) * rng.random() for _ in range(k)]


def sgn(x):
    return (x > 0) - (x < 0)


def test_every_kind_is_registered_with_its_latex_and_solver_needs():
    ks = kinds()
    assert set(ks) == {"relay", "relay_hysteresis", "saturation", "dead_zone_relay",
                       "power_relay", "super_twisting", "twisting", "backlash",
                       "three_level_relay", "dead_zone", "asymmetric_saturation", "static"}
    assert ks["super_twisting"].depends_on_frequency and not ks["twisting"].depends_on_frequency
    assert not ks["super_twisting"].piecewise_linear and ks["twisting"].piecewise_linear
    assert all(f.latex.startswith("n(") for f in ks.values())


@pytest.mark.parametrize("a", amplitudes(1, 0.05, 5.0))
def test_relay_df_matches_its_fourier_integral(a):
    got = value(Nonlinearity("relay"), a)
    want = quad_df(lambda th: sgn(mpmath.sin(th)), a, [mpmath.pi])
    assert got == pytest.approx(want, rel=1e-12)


@pytest.mark.parametrize("a", amplitudes(2, 0.11, 3.0))
def test_hysteresis_df_matches_its_fourier_integral_and_its_phase_lags(a):
    b = 0.1
    nl = Nonlinearity("relay_hysteresis", hysteresis=R(1, 10))
    th0 = mpmath.asin(b / a)
    # +1 after sigma rises through b (theta0), -1 after it falls through -b (pi + theta0)
    n = lambda th: 1 if th0 < th < mpmath.pi + th0 else -1  # noqa: E731
    got = value(nl, a)
    assert got == pytest.approx(quad_df(n, a, [th0, mpmath.pi + th0]), rel=1e-12)
    assert got.imag < 0


@pytest.mark.parametrize("a", amplitudes(3, 0.51, 4.0))
def test_saturation_df_matches_its_fourier_integral(a):
    d = 0.5
    n = lambda th: max(-1, min(1, a * mpmath.sin(th) / d))  # noqa: E731
    th1 = mpmath.asin(d / a)
    brk = [th1, mpmath.pi - th1, mpmath.pi + th1, 2 * mpmath.pi - th1]
    got = value(Nonlinearity("saturation", limit=R(1, 2)), a)
    assert got == pytest.approx(quad_df(n, a, brk), rel=1e-12)


@pytest.mark.parametrize("a", amplitudes(4, 0.0011, 0.02))
def test_dead_zone_df_matches_its_fourier_integral(a):
    dz = 0.001
    n = lambda th: sgn(mpmath.sin(th)) if abs(a * mpmath.sin(th)) > dz else 0  # noqa: E731
    t0 = mpmath.asin(dz / a)
    brk = [t0, mpmath.pi - t0, mpmath.pi + t0, 2 * mpmath.pi - t0]
    got = value(Nonlinearity("dead_zone_relay", dead_zone=R(1, 1000)), a)
    assert got == pytest.approx(quad_df(n, a, brk), rel=1e-12)


@pytest.mark.parametrize("rho", [R(1, 2), R(1, 3), R(7, 10)])
def test_power_relay_df_matches_its_fourier_integral(rho):
    for a in amplitudes(5, 0.01, 3.0, k=3):
        r = float(rho)
        n = lambda th: sgn(mpmath.sin(th)) * abs(a * mpmath.sin(th)) ** r  # noqa: E731
        got = value(Nonlinearity("power_relay", exponent=rho), a)
        assert got == pytest.approx(quad_df(n, a, [mpmath.pi / 2, mpmath.pi, 3 * mpmath.pi / 2]),
                                    rel=1e-10)


def test_power_relay_constant_at_one_half_is_the_known_1_1128():
    from dsm_symbolic.analysis.describing.power import power_gain

    assert float(power_gain(R(1, 2))) == pytest.approx(1.11284, abs=1e-5)


@pytest.mark.parametrize("a,w", list(zip(amplitudes(6, 1e-4, 0.1), amplitudes(7, 1.0, 300.0))))
def test_super_twisting_df_matches_its_fourier_integral_at_each_frequency(a, w):
    k1, k2 = 1.5, 1.1
    pi = mpmath.pi

    def n(th):
        # sigma = a sin(th), th = w t: the integral of sign(sigma) dt is th/w on (0, pi) and
        # (2 pi - th)/w on (pi, 2 pi); its mean over the period, pi/(2 w), is removed
        tri = th if th <= pi else 2 * pi - th
        z = k2 * (tri - pi / 2) / w
        s = mpmath.sin(th)
        return k1 * sgn(s) * mpmath.sqrt(abs(a * s)) + z

    nl = Nonlinearity("super_twisting", k1=R(3, 2), k2=R(11, 10))
    got = value(nl, a, w)
    assert got == pytest.approx(quad_df(n, a, [pi / 2, pi, 3 * pi / 2]), rel=1e-10)


@pytest.mark.parametrize("a", amplitudes(8, 1e-3, 1.0))
def test_twisting_df_matches_its_fourier_integral(a):
    n = lambda th: 2 * sgn(mpmath.sin(th)) + 1 * sgn(mpmath.cos(th))  # noqa: E731
    got = value(Nonlinearity("twisting", c1=2, c2=1), a)
    brk = [mpmath.pi / 2, mpmath.pi, 3 * mpmath.pi / 2]
    assert got == pytest.approx(quad_df(n, a, brk), rel=1e-12)
    assert got.imag > 0  # sign(sigma') leads


# --------------------------------------------------------------------------- python-control


@pytest.mark.parametrize("a", amplitudes(9, 0.6, 5.0))
def test_saturation_df_agrees_with_python_control(a):
    control = pytest.importorskip("control")
    # control's saturation has slope 1 and level d; the unit element here is e/d, level 1
    d = 0.5
    want = complex(control.describing_function(control.saturation_nonlinearity(d), a)) / d
    assert value(Nonlinearity("saturation", limit=R(1, 2)), a) == pytest.approx(want, rel=1e-9)


@pytest.mark.parametrize("a", amplitudes(10, 0.2, 5.0))
def test_hysteresis_df_agrees_with_python_control(a):
    control = pytest.importorskip("control")
    want = complex(control.describing_function(control.relay_hysteresis_nonlinearity(1, 0.1), a))
    got = value(Nonlinearity("relay_hysteresis", hysteresis=R(1, 10)), a)
    assert got == pytest.approx(want, rel=1e-9)


@pytest.mark.parametrize("kind,params,f", [
    ("relay", {}, lambda x: np.sign(x)),
    ("dead_zone_relay", {"dead_zone": R(1, 10)}, lambda x: np.sign(x) * (np.abs(x) > 0.1)),
    ("power_relay", {"exponent": R(1, 2)}, lambda x: np.sign(x) * np.abs(x) ** 0.5),
])
def test_static_dfs_agree_with_python_controls_numerical_describing_function(kind, params, f):
    control = pytest.importorskip("control")
    for a in amplitudes(11, 0.3, 3.0, k=3):
        want = complex(np.ravel(control.describing_function(f, a, num_points=4000))[0])
        got = value(Nonlinearity(kind, **params), a)
        assert got == pytest.approx(want, rel=2e-3)  # control's fixed-point quadrature
