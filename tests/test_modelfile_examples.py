"""The model files in examples/: each one's figures, computed here by independent routes.

The expected numbers never come from the code under test: closed forms from the textbook,
mpmath root finding on the harmonic-balance equation written out by hand, and Tsypkin-type
periodic solutions built from the partial fractions of the transfer function.
"""

from pathlib import Path

import mpmath
import numpy as np
import pytest
import sympy as sp
from _example_models import analysis

from dsm_symbolic.reading.modelfile import read as MF
from dsm_symbolic import errors as ERR
from dsm_symbolic.analysis.orbits import pwl as PWL
from dsm_symbolic.analysis import analyze as AZ
from dsm_symbolic.loops import symbols as S
from dsm_symbolic.loops.models import (DynamicManifold, ReachingLaw, StaticManifold, compose, integrator_plant,
                                       second_order_actuator)

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def analyzed(name, **overrides):
    # one analysis per file and overrides for the test process (tests/_example_models.py): several
    # tests here and in other files check different numbers of the same report
    return analysis(name, tuple(sorted(overrides.items())))[1]


def _zero_matrix(M):
    return all(sp.cancel(e) == 0 for e in M)


# --------------------------------------------------------------------------- the paper's loops


def paper_static_loop():
    """The first paper's Sigma_S as its text describes it, composed here from the library's
    parts: integrator plant, second-order actuator, static manifold sigma = x, reaching law."""
    return compose(integrator_plant(), second_order_actuator(S.tau), StaticManifold(), ReachingLaw(S.K))


def paper_dynamic_loop():
    """The first paper's Sigma_D likewise, with the dynamic manifold z' = f z + g x,
    sigma = h z + l x."""
    return compose(integrator_plant(), second_order_actuator(S.tau), DynamicManifold(S.f, S.g, S.h, S.l),
                   ReachingLaw(S.K))


def test_paper_ssm_file_composes_the_loop_of_the_papers_parts():
    m = MF.load_model(EXAMPLES / "paper_ssm.toml")
    L, P = m.composed(), paper_static_loop()
    for a, b in ((L.A, P.A), (L.B, P.B), (L.C, P.C), (L.C_x, P.C_x)):
        assert a.shape == b.shape and _zero_matrix(a - b)
    assert sp.cancel(L.transfer_function - P.transfer_function) == 0
    assert sp.cancel(L.transfer_function + S.K / (S.s * (S.tau * S.s + 1) ** 2)) == 0


def test_paper_dsm_file_composes_the_loop_of_the_papers_parts():
    m = MF.load_model(EXAMPLES / "paper_dsm.toml")
    L, P = m.composed(), paper_dynamic_loop()
    for a, b in ((L.A, P.A), (L.B, P.B), (L.C, P.C), (L.C_x, P.C_x)):
        assert a.shape == b.shape and _zero_matrix(a - b)
    assert sp.cancel(L.transfer_function - P.transfer_function) == 0
    assert sp.cancel(L.transfer_function_x - P.transfer_function_x) == 0


@pytest.mark.parametrize("manifold,name", [("static", "paper_ssm.toml"), ("dynamic", "paper_dsm.toml")])
def test_paper_files_give_the_numbers_of_the_numeric_layer(manifold, name):
    from dsm_symbolic.analysis.hb.numeric import harmonic_balance
    from dsm_symbolic.analysis.orbits.orbit import limit_cycle

    r = analyzed(name)
    loop = paper_static_loop() if manifold == "static" else paper_dynamic_loop()
    values = dict(tau=0.01, K=1.0, f=-40.0, g=39.6, h=-1.0, l=1.0)
    mats = loop.numeric(**{p.name: values[p.name] for p in loop.parameters()})
    lc = limit_cycle(*mats)
    (c,) = r["cycle"]
    assert c["frequency"] == pytest.approx(lc.frequency, rel=1e-12)
    assert c["amplitude"] == pytest.approx(lc.amplitude_sigma, rel=1e-12)
    assert c["amplitude_x"] == pytest.approx(lc.amplitude_x, rel=1e-12)
    assert c["stable"] is lc.stable is True
    hb = harmonic_balance(*mats)
    assert [h["frequency"] for h in r["hb"]] == pytest.approx([h.frequency for h in hb], rel=1e-10)
    assert [h["amplitude"] for h in r["hb"]] == pytest.approx([h.amplitude_sigma for h in hb], rel=1e-10)


@pytest.mark.parametrize("tau", ["0.01", "0.1"])
def test_paper_ssm_hb_is_one_over_tau_and_two_k_tau_over_pi(tau):
    r = analyzed("paper_ssm.toml", tau=tau)
    t = float(sp.Rational(tau))
    (h,) = r["hb"]
    assert h["frequency"] == pytest.approx(1 / t, rel=1e-14)
    assert h["amplitude"] == pytest.approx(2 * t / float(mpmath.pi), rel=1e-14)
    assert h["frequency_exact"] == str(1 / sp.Rational(tau))


def test_paper_dsm_hb_frequency_solves_the_imaginary_part_found_by_mpmath():
    # G_D,sigma of eq. (18) at the example (h = -1, l = 1, f = -40, g = 39.6, K = 1, tau = 0.01),
    # written out by hand and solved for Im G(i w) = 0 by mpmath.
    K, tau, f, g, h, l = 1, mpmath.mpf("0.01"), -40, mpmath.mpf("39.6"), -1, 1
    a2, a1 = 2 * l * tau - f * l * tau**2, l - 2 * f * l * tau

    def G(w):
        s = 1j * w
        return -K * (g * h - f * l + l * s) / (s * (l * tau**2 * s**3 + a2 * s**2 + a1 * s + g * h - f * l))

    w = mpmath.findroot(lambda w: mpmath.im(G(w)), 130)
    r = analyzed("paper_dsm.toml")
    (hb,) = r["hb"]
    assert hb["frequency"] == pytest.approx(float(w), rel=1e-12)
    assert hb["amplitude"] == pytest.approx(float(4 * mpmath.re(G(w)) / mpmath.pi), rel=1e-12)


# --------------------------------------------------------------------------- the textbook relay loop


def _tsypkin_relay(b_over_M=0):
    """Half period T and max|y| of the relay orbit of P = 1/(s(s+1)(s+2)), u = -M h_b(y).

    Partial fractions P = 1/(2s) - 1/(s+1) + 1/(2(s+2)).  With the plant input held at +1 on
    (0, T) (and -1 on (T, 2T)) the periodic modes start at y0 = -T/4, y1 = tanh(T/2),
    y2 = -tanh(T)/4 (each from y_k(T) = -y_k(0)).  The switching condition is
    y(0) = y0 + y1 + y2 = -b/M (b = 0: the ideal relay).  Then y(t) on (0, T) is
    y0 + t/2 + e^{-t}(y1 + 1) - 1 + e^{-2t}(y2 - 1/4) + 1/4.
    """
    mpmath.mp.dps = 30
    phi = lambda T: -T / 4 + mpmath.tanh(T / 2) - mpmath.tanh(T) / 4 + b_over_M  # noqa: E731
    T = mpmath.findroot(phi, 2.3)
    y0, y1, y2 = -T / 4, mpmath.tanh(T / 2), -mpmath.tanh(T) / 4

    def y(t):
        return y0 + t / 2 + mpmath.exp(-t) * (y1 + 1) - 1 + mpmath.exp(-2 * t) * (y2 - mpmath.mpf(1) / 4) + mpmath.mpf(1) / 4

    grid = [T * k / 400 for k in range(401)]
    k = max(range(401), key=lambda i: abs(y(grid[i])))
    t_peak = mpmath.findroot(lambda t: mpmath.diff(y, t), grid[k])
    return T, abs(y(t_peak))


def test_textbook_relay_loop_hb_is_sqrt_two_and_four_over_six_pi():
    r = analyzed("textbook_relay.toml")
    (h,) = r["hb"]
    assert h["frequency_exact"] == str(sp.sqrt(2))
    assert h["amplitude_exact"] == str(4 / (6 * sp.pi))
    assert h["frequency"] == pytest.approx(float(mpmath.sqrt(2)), rel=1e-15)
    assert h["amplitude"] == pytest.approx(float(4 / (6 * mpmath.pi)), rel=1e-15)
    assert h["stable"] is True


def test_textbook_relay_loop_exact_orbit_matches_tsypkin_from_partial_fractions():
    T, amp = _tsypkin_relay()
    r = analyzed("textbook_relay.toml")
    (c,) = r["cycle"]
    assert c["half_period"] == pytest.approx(float(T), rel=1e-10)
    assert c["frequency"] == pytest.approx(float(mpmath.pi / T), rel=1e-10)
    assert c["amplitude"] == pytest.approx(float(amp), rel=1e-9)
    assert c["stable"] is True


# --------------------------------------------------------------------------- other loops


def test_third_order_actuator_hb_is_the_thirty_degree_crossing():
    # phase of -K/(s (tau s + 1)^3) is -180 deg where 3 atan(w tau) = 90 deg: w = 1/(sqrt 3 tau);
    # there |G| = K/(w (4/3)^{3/2}) and Re G = |G|, so a = 4 Re G/pi = 9 K tau/(2 pi).
    tau = mpmath.mpf("0.01")
    w = mpmath.findroot(lambda w: mpmath.im(-1 / ((1j * w) * (tau * 1j * w + 1) ** 3)), 50)
    assert w == pytest.approx(1 / (mpmath.sqrt(3) * tau), rel=1e-15)
    r = analyzed("third_order_actuator.toml")
    (h,) = r["hb"]
    assert h["frequency"] == pytest.approx(float(w), rel=1e-13)
    assert h["amplitude"] == pytest.approx(float(9 * tau / (2 * mpmath.pi)), rel=1e-13)
    assert h["amplitude_exact"] == str(sp.Rational(9, 200) / sp.pi)


def test_double_integrator_hb_and_stability_conditions():
    # loop: sigma = c1 x1 + x2, u = -K sgn - c1 x2 -> G(s) = -K (s + c1)/(s (tau^2 s^3 + 2 tau s^2 + s + c1))
    tau, c1 = mpmath.mpf("0.1"), 2

    def G(w):
        s = 1j * w
        return -(s + c1) / (s * (tau**2 * s**3 + 2 * tau * s**2 + s + c1))

    w = mpmath.findroot(lambda w: mpmath.im(G(w)), 8)
    r = analyzed("double_integrator.toml")
    (h,) = r["hb"]
    assert h["frequency"] == pytest.approx(float(w), rel=1e-12)
    assert h["amplitude"] == pytest.approx(float(4 * mpmath.re(G(w)) / mpmath.pi), rel=1e-12)
    # x = x1: G_x = G / (s + c1)
    assert h["amplitude_x"] == pytest.approx(float(4 * abs(G(w) / (1j * w + c1)) / mpmath.pi), rel=1e-12)
    stab = r["stability"]
    assert stab["sliding_dynamics"]["conditions"] == ["c1 > 0"]
    assert any("tau" in c and "c1" in c for c in stab["linear_part"]["conditions"])


@pytest.mark.parametrize("c1,which", [("-1", "sliding dynamics"), ("30", "linear part")])
def test_double_integrator_outside_its_stable_region_is_an_error_naming_the_polynomial(c1, which):
    with pytest.raises(ERR.ModelError, match=f"{which} not Hurwitz"):
        analyzed("double_integrator.toml", c1=c1)


def test_relay_with_hysteresis_hb_solves_the_shifted_imaginary_equation():
    # -1/N(a) = -(pi/(4M)) (sqrt(a^2 - b^2) + i b) = P(i w): Im P = -pi b/(4M), Re P = -pi sqrt(a^2-b^2)/(4M)
    b, M = mpmath.mpf("0.1"), 1
    P = lambda w: 1 / ((1j * w) * (1j * w + 1) * (1j * w + 2))  # noqa: E731
    w = mpmath.findroot(lambda w: mpmath.im(P(w)) + mpmath.pi * b / (4 * M), 1.0)
    a = mpmath.sqrt((4 * M * mpmath.re(P(w)) / mpmath.pi) ** 2 + b**2)
    r = analyzed("relay_hysteresis.toml")
    (h,) = r["hb"]
    assert h["frequency"] == pytest.approx(float(w), rel=1e-12)
    assert h["amplitude"] == pytest.approx(float(a), rel=1e-12)


def test_relay_with_hysteresis_exact_orbit_matches_tsypkin_with_thresholds():
    T, amp = _tsypkin_relay(b_over_M=mpmath.mpf("0.1"))
    r = analyzed("relay_hysteresis.toml")
    (c,) = r["cycle"]
    assert c["half_period"] == pytest.approx(float(T), rel=1e-10)
    assert c["amplitude"] == pytest.approx(float(amp), rel=1e-9)
    assert c["stable"] is True


def test_hysteresis_orbit_with_a_tiny_threshold_is_the_relay_orbit():
    from dsm_symbolic.analysis.orbits.orbit import limit_cycle

    m = MF.load_model(EXAMPLES / "textbook_relay.toml")
    A, B, C, Cx = AZ.numeric_matrices(m)
    lc = limit_cycle(A, B, C, Cx)
    hy = PWL.hysteresis_cycle(A, B, C, Cx, hysteresis=1e-12)
    assert hy["half_period"] == pytest.approx(lc.half_period, rel=1e-9)
    assert hy["amplitude"] == pytest.approx(lc.amplitude_sigma, rel=1e-9)


def test_saturation_hb_solves_the_describing_function_equation_by_mpmath():
    # N(a) = (2M/(pi d)) (asin(d/a) + (d/a) sqrt(1 - (d/a)^2)); -1/N(a) = P(i sqrt 2) = -2/3
    M, d = 2, mpmath.mpf("0.5")
    N = lambda a: (2 * M / (mpmath.pi * d)) * (mpmath.asin(d / a) + (d / a) * mpmath.sqrt(1 - (d / a) ** 2))  # noqa: E731
    a = mpmath.findroot(lambda a: N(a) - mpmath.mpf(3) / 2, 1.5)
    r = analyzed("saturation.toml")
    (h,) = r["hb"]
    assert h["frequency"] == pytest.approx(float(mpmath.sqrt(2)), rel=1e-15)
    assert h["amplitude"] == pytest.approx(float(a), rel=1e-12)



def test_saturation_exact_orbit_matches_an_independent_simulation():
    # y = P u, P = 4/(s(s+1)(s+2)) in controllable form, u = -M sat(y/d); integrated by scipy to
    # steady state, crossings of y = +-d located by events.  Steady state: from x = (0.1, 0, 0)
    # successive periods agree to 4e-6 after 6 periods (t ~ 27) and to 1e-10 after 12 (t ~ 55),
    # then stay there (the orbit's multipliers are 0.40 and 0.003 a half period), so the last
    # period before t = 120 (26 periods) is the settled orbit, 1e3 below the tolerances.
    # DOP853 (8th order) reaches rtol 1e-12 in a sixth of the steps of RK45; its steps stay at
    # most 0.1, a 45th of the period, so no crossing of y = d is stepped over.
    from scipy.integrate import solve_ivp

    M, d = 2.0, 0.5

    def rhs(t, x):
        u = -M * max(-1.0, min(1.0, 4 * x[0] / d))
        return [x[1], x[2], -2 * x[1] - 3 * x[2] + u]

    up = lambda t, x: 4 * x[0] - d  # noqa: E731
    sol = solve_ivp(rhs, (0, 120), [0.1, 0, 0], method="DOP853", rtol=1e-12, atol=1e-14,
                    max_step=0.1, events=[up], dense_output=True)
    crossings = sol.t_events[0]
    t_up = [t for t in crossings if sol.sol(t)[1] > 0][-2:]   # y rising through +d
    assert len(t_up) == 2 and t_up[0] > 100                  # inside the settled stretch
    T_sim = t_up[1] - t_up[0]                                # full period
    ts = t_up[0] + T_sim * np.arange(4001) / 4000
    amp_sim = float(np.max(np.abs(4 * sol.sol(ts)[0])))
    (c,) = analyzed("saturation.toml")["cycle"]
    assert c["period"] == pytest.approx(T_sim, rel=1e-7)
    assert c["amplitude"] == pytest.approx(amp_sim, rel=1e-6)
    assert c["stable"] is True


# --------------------------------------------------------------------------- every file


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.toml")), ids=lambda p: p.name)
def test_every_example_file_analyzes_with_hb_and_cycle_keys(path):
    r = analyzed(path.name)
    assert r["hb"], f"{path.name}: no HB solution"
    for key in ("hb", "cycle"):
        for sol in r[key]:
            assert sol["frequency"] > 0 and sol["amplitude"] > 0
    assert r["transfer_function"]["expr"]


def test_a_new_loop_is_one_toml_file(tmp_path):
    p = tmp_path / "lag.toml"
    p.write_text("[loop]\ntransfer_function = '\\frac{2}{s(s+3)^2}'\n")
    # P(i w) = 2/(i w (3 + i w)^2): -180 deg at w = 3, P(3i) = -1/27, a = 4/(27 pi)
    (h,) = AZ.analyze(MF.load_model(p))["hb"]
    assert h["frequency"] == pytest.approx(3.0, rel=1e-15)
    assert h["amplitude"] == pytest.approx(4 / (27 * float(mpmath.pi)), rel=1e-14)


def test_cli_analyze_prints_json_with_hb_and_cycle(capsys):
    import json

    from dsm_symbolic.cli import main

    assert main(["analyze", str(EXAMPLES / "textbook_relay.toml"), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["hb"][0]["frequency"] == pytest.approx(2**0.5)
    assert doc["cycle"][0]["amplitude"] > doc["hb"][0]["amplitude"]


def test_cli_set_overrides_a_value_exactly(capsys):
    import json

    from dsm_symbolic.cli import main

    assert main(["analyze", str(EXAMPLES / "paper_ssm.toml"), "--set", "tau=1/10", "--json",
                 "--no-orbit"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["model"]["values"]["tau"] == "1/10"
    assert doc["hb"][0]["frequency_exact"] == "10"
