"""The worked papers under examples/papers: verdicts as their claims files expect, deliberate
errors caught, and the printed numbers checked against values computed here independently of
the library (numpy roots of the HB equations, an ODE integration of the relay loop)."""

from pathlib import Path

import numpy as np
import pytest

from dsm_symbolic import claims as C
from dsm_symbolic.claimsfile import compile_file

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
    from dsm_symbolic.latex import LatexDocument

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
    from dsm_symbolic.latex import LatexDocument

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
