"""Harmonic balance of the new kinds: closed forms against the exact solvers, and both against
the complex HB equation written out here and solved by mpmath (not the library's route)."""

from pathlib import Path

import mpmath
import pytest
import sympy as sp

from dsm_symbolic.reading.modelfile import read as MF
from dsm_symbolic.analysis import analyze as AZ
from dsm_symbolic.loops import symbols as S
from dsm_symbolic.analysis.describing.base import Nonlinearity
from dsm_symbolic.analysis.hb import balance as BAL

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
    r = AZ.analyze(m, orbit=False)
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
    # the searched range is (0, w_hi]: the zero of the equation at w = 0 is bounded away exactly
    assert h["searched"][0] == 0 and h["searched"][1] > 4 * float(mpmath.pi) / th


def test_hysteresis_with_delay_lowers_the_frequency():
    base = AZ.analyze(MF.load_model(EXAMPLES / "relay_hysteresis.toml"), orbit=False)["hb"][0]
    text = (EXAMPLES / "relay_hysteresis.toml").read_text()
    text = text.replace("[loop]", "[loop]\ndelay = \"0.05\"")
    delayed = AZ.analyze(MF.loads_model(text), orbit=False)["hb"][0]
    assert delayed["frequency"] < base["frequency"]


TEXTBOOK_DELAYED = """
[model]
name = "textbook relay loop with delay"
[symbols]
theta = "positive"
[values]
theta = "1/2000"
[loop]
transfer_function = '\\frac{1}{s(s+1)(s+2)}'
delay = "\\\\theta"
[nonlinearity]
kind = "relay"
"""


def textbook_im_re(theta):
    """``Im``, ``Re`` of ``G_eff(i w) e^{-i w theta}`` with ``G_eff = -1/(s (s+1) (s+2))``, by
    mpmath (complex arithmetic, not the library's polynomials)."""
    def L(w):
        z = 1j * w
        return -mpmath.exp(-z * theta) / (z * (z + 1) * (z + 2))

    return (lambda w: mpmath.im(L(w))), (lambda w: mpmath.re(L(w)))


def test_small_delay_finds_the_slow_balance_near_the_delay_free_one():
    # delay-free: Im P(i w) = 0 at w = sqrt 2, P(i sqrt 2) = -1/6, so a = 4 (1/6)/pi = 2/(3 pi);
    # theta = 5e-4 puts the slow root at w theta = 7e-4, below the old search start of 1e-3
    m = MF.loads_model(TEXTBOOK_DELAYED)
    hb = AZ.analyze(m, orbit=False)["hb"]
    im, re = textbook_im_re(mpmath.mpf(1) / 2000)
    with mpmath.workdps(40):
        w = mpmath.findroot(im, mpmath.sqrt(2))
        a = 4 * re(w) / mpmath.pi
    slow = hb[0]
    assert slow["frequency"] == pytest.approx(float(w), rel=1e-13)
    assert slow["amplitude"] == pytest.approx(float(a), rel=1e-12)
    assert (round(slow["frequency"], 6), round(slow["amplitude"], 6)) == (1.413154, 0.212525)
    with mpmath.workdps(40):
        lo, hi = (mpmath.mpf(x) for x in slow["frequency_enclosure"])
        assert lo <= w <= hi and hi - lo < 1e-18 * w
    # no verdict from Loeb's test with a delay: undecided until an exact orbit decides
    assert all(h["stable"] is None and h["criterion"].startswith("undecided") for h in hb)


@pytest.mark.parametrize("theta", [R(1, 10**6), R(1, 10**9)])
def test_tiny_delays_converge_to_the_delay_free_balance_and_label_no_fast_branch_stable(theta):
    text = TEXTBOOK_DELAYED.replace('theta = "1/2000"', f'theta = "{theta}"')
    hb = AZ.analyze(MF.loads_model(text), orbit=False)["hb"]
    slow, fast = hb[0], hb[1:]
    # the slow root moves by O(theta) from the delay-free w = sqrt 2, a = 2/(3 pi)
    assert slow["frequency"] == pytest.approx(2**0.5, rel=10 * float(theta))
    assert slow["amplitude"] == pytest.approx(2 / (3 * float(mpmath.pi)), rel=10 * float(theta))
    # the search covers (0, w_hi]: no lower cut such as w theta >= 1e-3 (near 0 by Cauchy's bound)
    assert slow["searched"][0] == 0 and slow["root_free_below"] * float(theta) < 1e-3
    # the fast branches: one per turn of the delay's phase, w theta near 3 pi/2 + 2 pi k
    turns = [h["frequency"] * float(theta) for h in fast]
    assert turns == pytest.approx([1.5 * float(mpmath.pi), 3.5 * float(mpmath.pi)], rel=1e-6)
    assert all(h["amplitude"] < 1e-19 and h["stable"] is not True for h in fast)


@pytest.mark.parametrize("theta", [R(1, 2000), R(1, 20), R(1)])
def test_delay_roots_are_every_sign_change_of_an_independent_scan(theta):
    """The certified roots of ``Im L`` on the searched range against a dense log-grid scan of
    the sign of ``Im L`` in mpmath (each root simple: one sign change each)."""
    import numpy as np

    from dsm_symbolic.analysis.hb.delay import delay_roots

    brackets, (_, hi), lo = delay_roots(-1 / (s * (s + 1) * (s + 2)), 1, theta)
    im, _ = textbook_im_re(mpmath.mpf(theta.p) / theta.q)
    grid = np.geomspace(max(lo, 1e-3), hi, 20000)
    vals = [im(mpmath.mpf(float(w))) for w in grid]
    changes = [float(grid[i]) for i in range(len(grid) - 1) if vals[i] * vals[i + 1] < 0]
    roots = [float(((a + b) / 2).mid()) for a, b in brackets]
    assert len(roots) == len(changes)
    for r, c in zip(roots, changes):
        assert r == pytest.approx(c, rel=2e-3)
