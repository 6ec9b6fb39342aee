"""Harmonic balance of the new kinds: closed forms against the exact solvers, and both against
the complex HB equation written out here and solved by mpmath (not the library's route)."""

from pathlib import Path

import mpmath
import pytest
import sympy as sp

from dsm_symbolic import modelfile as MF
from dsm_symbolic import symbols as S
from dsm_symbolic.nonlinear import Nonlinearity
from dsm_symbolic.nonlinear import balance as BAL

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
R = sp.Rational
s = S.s
KAPPA_HALF = 2 * mpmath.gamma(mpmath.mpf(5) / 4) / (mpmath.sqrt(mpmath.pi) * mpmath.gamma(mpmath.mpf(7) / 4))


def solve_hb(P, N, a0, w0):
    """``P(i w) N(a, w) = -1`` by mpmath's Newton in (a, w): the negative-feedback HB."""
    def eqs(a, w):
        r = P(1j * w) * N(a, w) + 1
        return [mpmath.re(r), mpmath.im(r)]

    with mpmath.workdps(30):
        a, w = mpmath.findroot(eqs, (mpmath.mpf(a0), mpmath.mpf(w0)))
    return float(a), float(w)


def sta_N(k1, k2):
    return lambda a, w: k1 * KAPPA_HALF / mpmath.sqrt(a) - 1j * 4 * k2 / (mpmath.pi * a * w)


def tw_N(c1, c2):
    return lambda a, w: 4 * (c1 + 1j * c2) / (mpmath.pi * a)


def hb_of(P_expr, nl, **kw):
    Geff = sp.cancel(-P_expr)
    return BAL.hb_solutions(Geff, Geff, nl, **kw)


def test_super_twisting_closed_form_equals_the_numbers_of_the_complex_equation():
    mu = R(1, 100)
    nl = Nonlinearity("super_twisting", k1=R(3, 2), k2=R(11, 10))
    (h,) = hb_of(1 / (s * (mu * s + 1) ** 2), nl)
    a, w = solve_hb(lambda z: 1 / (z * (0.01 * z + 1) ** 2), sta_N(1.5, 1.1), 6e-4, 57)
    assert h["frequency"] == pytest.approx(w, rel=1e-12)
    assert h["amplitude"] == pytest.approx(a, rel=1e-12)
    assert "gamma" in h["frequency_exact"] and h["closed_form"].startswith("P = kappa/(s (mu s")
    assert h["stable"] is True


def test_super_twisting_closed_form_agrees_with_the_ball_arithmetic_solver():
    mu = R(1, 100)
    nl = Nonlinearity("super_twisting", k1=R(3, 2), k2=R(11, 10))
    G = sp.cancel(-1 / (s * (mu * s + 1) ** 2))
    (closed,) = BAL._hb_super_twisting(G, G, nl)
    (balls,) = BAL._hb_super_twisting(G, G, nl, closed_form=False)
    assert balls["frequency_exact"] is None and closed["frequency_exact"] is not None
    assert balls["frequency"] == pytest.approx(closed["frequency"], rel=1e-13)
    assert balls["amplitude"] == pytest.approx(closed["amplitude"], rel=1e-12)
    lo, hi = (float(x) for x in balls["frequency_enclosure"])
    assert lo <= float(sp.N(sp.sympify(closed["frequency_exact"]), 30)) <= hi


def test_super_twisting_through_a_third_order_actuator_has_no_closed_form_but_balances():
    # P = 1/(s (0.01 s + 1)^2 (0.005 s + 1)): not of the closed-form shape
    P = 1 / (s * (R(1, 100) * s + 1) ** 2 * (R(1, 200) * s + 1))
    nl = Nonlinearity("super_twisting", k1=2, k2=1)
    (h,) = hb_of(P, nl)
    assert "closed_form" not in h
    a, w = solve_hb(lambda z: 1 / (z * (0.01 * z + 1) ** 2 * (0.005 * z + 1)), sta_N(2, 1),
                    h["amplitude"] * 1.1, h["frequency"] * 0.95)
    assert h["frequency"] == pytest.approx(w, rel=1e-12)
    assert h["amplitude"] == pytest.approx(a, rel=1e-11)


def test_twisting_closed_form_equals_the_exact_roots_and_the_complex_equation():
    mu = R(1, 100)
    nl = Nonlinearity("twisting", c1=2, c2=1)
    (h,) = hb_of(1 / (s**2 * (mu * s + 1) ** 2), nl)
    assert sp.sympify(h["frequency_exact"]) == -200 + 100 * sp.sqrt(5)
    assert h["frequency_closed_form_value"] == pytest.approx(h["frequency"], rel=1e-15)
    assert h["amplitude_closed_form_value"] == pytest.approx(h["amplitude"], rel=1e-14)
    a, w = solve_hb(lambda z: 1 / (z**2 * (0.01 * z + 1) ** 2), tw_N(2, 1), 5e-3, 23)
    assert h["frequency"] == pytest.approx(w, rel=1e-12)
    assert h["amplitude"] == pytest.approx(a, rel=1e-12)


def test_twisting_on_a_general_loop_solves_the_phase_condition_exactly():
    P = 3 / (s**2 * (s + 2) * (s + 5))
    nl = Nonlinearity("twisting", c1=3, c2=1)
    sols = hb_of(P, nl)
    assert sols and all("closed_form" not in h for h in sols)
    h = sols[0]
    a, w = solve_hb(lambda z: 3 / (z**2 * (z + 2) * (z + 5)), tw_N(3, 1), h["amplitude"] * 0.9,
                    h["frequency"] * 1.05)
    assert (h["frequency"], h["amplitude"]) == pytest.approx((w, a), rel=1e-12)


def test_dead_zone_relay_has_two_balances_and_loeb_keeps_the_larger():
    mu = R(1, 100)
    nl = Nonlinearity("dead_zone_relay", dead_zone=R(1, 1000))
    small, large = sorted(hb_of(1 / (s * (mu * s + 1) ** 2), nl), key=lambda h: h["amplitude"])
    dz = 0.001
    for h in (small, large):  # 4/(pi a) sqrt(1 - dz^2/a^2) = 1/|P(i w)| at w = 1/mu = 100
        a = h["amplitude"]
        absP = 1 / (100 * (1 + 1.0))  # |P(i/mu)| = 1/(w (1 + mu^2 w^2)) = 1/200
        assert 4 / (float(mpmath.pi) * a) * (1 - (dz / a) ** 2) ** 0.5 == pytest.approx(1 / absP, rel=1e-12)
    assert large["stable"] is True and small["stable"] is False


def test_power_relay_amplitude_is_the_closed_form_with_gamma_functions():
    mu = R(1, 100)
    nl = Nonlinearity("power_relay", exponent=R(1, 2))
    (h,) = hb_of(1 / (s * (mu * s + 1) ** 2), nl)
    # kappa a^(-1/2) = 1/|P(i 100)| = 200  =>  a = (kappa/200)^2
    assert h["amplitude"] == pytest.approx(float((KAPPA_HALF / 200) ** 2), rel=1e-14)
    assert h["frequency"] == pytest.approx(100.0, rel=1e-15)


def test_relay_with_delay_balances_where_the_delayed_phase_is_minus_pi():
    m = MF.load_model(EXAMPLES / "relay_delay.toml")
    r = MF.analyze(m, orbit=False)
    h = r["hb"][0]
    th, T = 0.002, 0.01

    def im(w):
        z = 1j * w
        return mpmath.im(mpmath.exp(-z * th) / (z * (T * z + 1)))

    with mpmath.workdps(30):
        w = mpmath.findroot(im, 200)
        re = mpmath.re(mpmath.exp(-1j * w * th) / (1j * w * (T * 1j * w + 1)))
    assert h["frequency"] == pytest.approx(float(w), rel=1e-13)
    assert h["amplitude"] == pytest.approx(float(-4 * re / mpmath.pi), rel=1e-12)
    lo, hi = (float(x) for x in h["frequency_enclosure"])
    assert lo <= float(w) <= hi
    assert h["searched"][0] > 0


def test_hysteresis_with_delay_lowers_the_frequency():
    base = MF.analyze(MF.load_model(EXAMPLES / "relay_hysteresis.toml"), orbit=False)["hb"][0]
    text = (EXAMPLES / "relay_hysteresis.toml").read_text()
    text = text.replace("[loop]", "[loop]\ndelay = \"0.05\"")
    delayed = MF.analyze(MF.loads_model(text), orbit=False)["hb"][0]
    assert delayed["frequency"] < base["frequency"]
