"""The worked papers under examples/papers: verdicts as their claims files expect, deliberate
errors caught, and the printed numbers checked against values computed here independently of
the library (numpy roots of the HB equations, an ODE integration of the relay loop)."""

from pathlib import Path

import numpy as np
import pytest

from dsm_symbolic.verdicts import registry as C
from dsm_symbolic.reading.claimsfile.build import compile_file

PAPERS = Path(__file__).resolve().parent.parent / "examples" / "papers"


def _run(name):
    reg, ctx = compile_file(PAPERS / name / "paper.tex", PAPERS / name / "claims.toml")
    return {r.claim.id: r for r in C.run(reg, ctx)}


@pytest.fixture(scope="module")
def third_order():
    return _run("smc_third_order")


@pytest.fixture(scope="module")
def hysteresis():
    return _run("hysteresis_first_order")


def test_every_claim_of_the_third_order_paper_gets_its_expected_verdict(third_order):
    assert len(third_order) == 22
    assert [i for i, r in third_order.items() if not r.ok] == []


def test_the_third_order_papers_deliberate_errors_are_refuted(third_order):
    assert str(third_order["amplitude"].verdict) == "REFUTED"        # 9 K tau / pi
    assert str(third_order["real-part"].verdict) == "REFUTED"        # -9/(8 tau)
    assert third_order["real-part"].outcome.extra["step"] == 2       # the failing step is named
    assert str(third_order["table:tau=0.1:sigma-hb"].verdict) == "REFUTED"
    refuted = sorted(i for i, r in third_order.items() if str(r.verdict) == "REFUTED")
    assert refuted == ["amplitude", "real-part", "table:tau=0.1:sigma-hb"]


def test_the_amplitude_refutation_carries_an_exact_counterexample(third_order):
    o = third_order["amplitude"].outcome
    assert o.counterexample and set(o.counterexample) == {"K", "tau"}


def _third_order_hb(tau, K=1.0):
    # Im of i w (1 + i w tau)^3 = w - 3 w^3 tau^2: the positive root, then a = 4/pi |G(i w)|
    roots = np.roots([-3 * tau**2, 0, 1, 0])
    w = max(r.real for r in roots if abs(r.imag) < 1e-12)
    G = K / (1j * w * (1 + 1j * w * tau) ** 3)
    return w, 4 / np.pi * abs(G)


def _third_order_orbit(tau, K=1.0):
    """Relay loop x' = xi3, tau xi' = chain, u = -K sign x, integrated with switching events."""
    from scipy.integrate import solve_ivp

    def rhs(t, y, u):
        x, x1, x2, x3 = y
        return [x3, (u - x1) / tau, (x1 - x2) / tau, (x2 - x3) / tau]

    y, t, u, direction = np.array([tau, 0, 0, 0]), 0.0, -K, -1
    crossings, peaks = [], []
    while len(crossings) < 40:
        def ev(t, y, u):
            return y[0]
        ev.terminal, ev.direction = True, direction
        # DOP853 (8th order): at rtol 1e-11 a seventh of the steps of RK45, the same frequency
        # and peak to 1e-12
        sol = solve_ivp(rhs, (t, t + 100 * tau), y, args=(u,), events=ev, rtol=1e-11, atol=1e-14,
                        dense_output=True, max_step=tau / 5, method="DOP853")
        ts = np.linspace(t, sol.t[-1], 400)
        peaks.append(np.max(np.abs(sol.sol(ts)[0])))
        t, y = sol.t[-1], sol.y[:, -1].copy()
        crossings.append(t)
        u, direction = -u, -direction
    period = 2 * np.mean(np.diff(crossings[-20:]))
    return 2 * np.pi / period, max(peaks[-10:])


@pytest.mark.parametrize("tau,row", [(0.01, 1), (0.1, 2)])
def test_the_third_order_table_against_independent_numbers(tau, row):
    from dsm_symbolic.reading.latex.document import LatexDocument

    cells = LatexDocument.from_file(PAPERS / "smc_third_order" / "paper.tex").table("tab:values")[row]
    w, a = _third_order_hb(tau)
    assert abs(w - 1 / (np.sqrt(3) * tau)) < 1e-9 * w
    assert abs(a - 9 * tau / (2 * np.pi)) < 1e-12
    assert float(cells[1]) == pytest.approx(w, rel=1e-3)
    if tau == 0.01:
        assert float(cells[2]) == pytest.approx(a, rel=1e-3)
    else:  # the deliberate error: 7 % off
        assert abs(float(cells[2]) - a) > 0.05 * a
    wo, ao = _third_order_orbit(tau)
    assert float(cells[3]) == pytest.approx(wo, rel=2e-3)
    assert float(cells[4]) == pytest.approx(ao, rel=2e-3)


def test_every_claim_of_the_hysteresis_paper_gets_its_expected_verdict(hysteresis):
    assert len(hysteresis) == 19
    assert [i for i, r in hysteresis.items() if not r.ok] == []
    refuted = sorted(i for i, r in hysteresis.items() if str(r.verdict) == "REFUTED")
    assert refuted == ["frequency-equation", "minimum-at-ideal-actuator", "table:tau=0.05:sigma-orbit"]
    assert str(hysteresis["amplitude"].verdict) == "VERIFIED"


@pytest.mark.parametrize("tau,row", [(0.01, 1), (0.05, 2)])
def test_the_hysteresis_table_hb_cells_against_numpy_roots(tau, row):
    from dsm_symbolic.reading.latex.document import LatexDocument

    cells = LatexDocument.from_file(PAPERS / "hysteresis_first_order" / "paper.tex").table("tab:values")[row]
    K, b = 1.0, 0.001
    # Im P(i w) = -K/(w (1 + w^2 tau^2)) = -pi b/4  <=>  tau^2 w^3 + w - 4K/(pi b) = 0
    roots = np.roots([tau**2, 0, 1, -4 * K / (np.pi * b)])
    w = max(r.real for r in roots if abs(r.imag) < 1e-9)
    # Re P(i w) = -K tau/(1 + w^2 tau^2) = -(pi/4) sqrt(a^2 - b^2)
    a = np.sqrt(b**2 + (4 * K * tau / (np.pi * (1 + w**2 * tau**2))) ** 2)
    assert abs(a - b * np.sqrt(1 + w**2 * tau**2)) < 1e-12     # the paper's eq:amp
    assert float(cells[1]) == pytest.approx(w, rel=5e-4)
    assert float(cells[2]) == pytest.approx(a, rel=5e-4)
    assert cells[5] == f"{4 * K / (np.pi * b):.0f}"              # omega_0 = 4K/(pi b), no actuator


def test_two_processes_give_the_verdicts_of_one(third_order, capsys):
    import json

    from dsm_symbolic.cli import main

    code = main(["check", str(PAPERS / "smc_third_order" / "paper.tex"), "--json", "--workers", "2"])
    doc = json.loads(capsys.readouterr().out)
    assert code == 0
    assert {c["id"]: c["verdict"] for c in doc["claims"]} == {i: str(r.verdict) for i, r in third_order.items()}


@pytest.fixture(scope="module")
def servo():
    return _run("servo_relay")


def test_every_claim_of_the_servo_paper_gets_its_expected_verdict(servo):
    assert len(servo) == 41
    assert [i for i, r in servo.items() if not r.ok] == []
    refuted = sorted(i for i, r in servo.items() if str(r.verdict) == "REFUTED")
    # the three deliberate errors, each of its own kind; every other claim is VERIFIED
    assert refuted == ["W-chain", "table:mu=0.001:A-hb", "velocity-max"]
    assert all(str(r.verdict) == "VERIFIED" for i, r in servo.items() if i not in refuted)
    assert servo["W-chain"].outcome.extra["step"] == 3                  # the missing square
    assert servo["W-chain"].outcome.counterexample
    assert servo["velocity-max"].outcome.extra["true_value"] == "2*M*k/pi"
    assert servo["velocity-max"].outcome.extra["argument"] == {"rho": "1"}


def _servo_orbit(mu, b, k=1.0, T=0.5, M=1.0):
    """The symmetric periodic orbit of T x'' + x' = k u_a, mu u_a' + u_a = u, u = -M h_b(x) (the
    ideal relay for b = 0): a short simulation from near rest gives a first guess of the half
    period that starts where x rises through +b, then shooting on it (scipy's fsolve); returns
    the frequency and max |x|."""
    from scipy.integrate import solve_ivp
    from scipy.optimize import brentq, fsolve

    def rhs(t, y, u):
        return [y[1], (k * y[2] - y[1]) / T, (u - y[2]) / mu]

    def run(y0, u, t1, **kw):
        return solve_ivp(rhs, (0.0, t1), y0, args=(u,), rtol=1e-12, atol=1e-15, method="DOP853", **kw)

    y, u, guess = np.array([0.01, 0.0, 0.0]), -M, None
    for _ in range(12):
        thr, rising = (b, 1) if u > 0 else (-b, -1)

        def ev(t, y, u, thr=thr):
            return y[0] - thr
        ev.terminal, ev.direction = True, rising
        sol = run(y, u, 50.0, events=ev, max_step=mu)
        if u < 0:
            guess = (y[1], y[2], sol.t[-1])
        y, u = sol.y[:, -1].copy(), -u

    def residual(p):  # from (b, v, u_a) under u = -M to (-b, -v, -u_a)
        v0, ua0, h = p
        return run([b, v0, ua0], -M, h).y[:, -1] + np.array([b, v0, ua0])

    v0, ua0, h = fsolve(residual, guess, xtol=1e-12, full_output=True)[0]
    assert np.max(np.abs(residual([v0, ua0, h]))) < 1e-9
    sol = run([b, v0, ua0], -M, h, dense_output=True)
    peak = brentq(lambda t: sol.sol(t)[1], 1e-9, h)   # where the velocity vanishes
    return np.pi / h, abs(sol.sol(peak)[0])


def _cell(text):
    """A printed cell, 1.248\\cdot10^{-2} or \\num{1.841e-2}, as a float."""
    import re

    m = re.fullmatch(r"\$?([\d.]+)\\cdot10\^\{(-?\d+)\}\$?", text) or re.fullmatch(r"\\num\{([\d.]+)e(-?\d+)\}", text)
    return float(m.group(1)) * 10 ** int(m.group(2)) if m else float(text)


@pytest.mark.parametrize("mu,row", [(0.01, 1), (0.001, 2)])
def test_the_servo_table_against_independent_numbers(mu, row):
    from dsm_symbolic.reading.latex.document import LatexDocument

    cells = [c.strip() for c in LatexDocument.from_file(PAPERS / "servo_relay" / "paper.tex").table("tab:values")[row]]
    k, T, M, b = 1.0, 0.5, 1.0, 0.001
    # the ideal relay: Im W(j w) = 0 at w^2 T mu = 1, A = (4M/pi)|W(j w)|
    w = 1 / np.sqrt(T * mu)
    a = 4 * M / np.pi * abs(k / (1j * w * (1 + 1j * w * T) * (1 + 1j * w * mu)))
    assert abs(a - 4 * k * M * T * mu / (np.pi * (T + mu))) < 1e-12 * a
    assert _cell(cells[1]) == pytest.approx(w, rel=5e-4)
    if mu == 0.01:
        assert _cell(cells[2]) == pytest.approx(a, rel=5e-4)
    else:  # the deliberate error: the exponent is off by one
        assert _cell(cells[2]) == pytest.approx(10 * a, rel=5e-4)
    # the relay with hysteresis: the one positive root of the quintic, A_h = (4M/pi)|W(j w_h)|
    quintic = [np.pi * b * T**2 * mu**2, 0, np.pi * b * (T**2 + mu**2), 4 * k * M * T * mu, np.pi * b, -4 * k * M]
    roots = [r.real for r in np.roots(quintic) if abs(r.imag) < 1e-9 and r.real > 0]
    assert len(roots) == 1
    wh = roots[0]
    Wh = k / (1j * wh * (1 + 1j * wh * T) * (1 + 1j * wh * mu))
    assert Wh.imag == pytest.approx(-np.pi * b / (4 * M), rel=1e-9)
    assert _cell(cells[4]) == pytest.approx(wh, rel=5e-4)
    assert _cell(cells[5]) == pytest.approx(4 * M / np.pi * abs(Wh), rel=5e-4)
    # the exact orbits, by shooting on the half period
    assert _cell(cells[3]) == pytest.approx(_servo_orbit(mu, 0.0)[1], rel=5e-4)
    assert _cell(cells[6]) == pytest.approx(_servo_orbit(mu, b)[1], rel=5e-4)
