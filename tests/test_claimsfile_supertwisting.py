"""The super-twisting worked paper (examples/papers/super_twisting): verdicts as its claims file
expects, its two deliberate errors caught, and its printed numbers checked against values
computed here independently of the library: mpmath.findroot on the complex HB equation written
out, mpmath quadrature of the Fourier integral, scipy solve_ivp with switching events for the
periodic orbits."""

import math
from fractions import Fraction
from pathlib import Path

import mpmath
import numpy as np
import pytest
import sympy as sp

from dsm_symbolic.verdicts import registry as C
from dsm_symbolic.reading.claimsfile.build import compile_file

PAPER = Path(__file__).resolve().parent.parent / "examples" / "papers" / "super_twisting"
K1, K2, M = 1.5, 1.1, 1.0


@pytest.fixture(scope="module")
def results():
    reg, ctx = compile_file(PAPER / "paper.tex", PAPER / "claims.toml")
    return {r.claim.id: r for r in C.run(reg, ctx)}


def test_every_claim_of_the_super_twisting_paper_gets_its_expected_verdict(results):
    assert len(results) == 29
    assert [i for i, r in results.items() if not r.ok] == []
    assert [i for i, r in results.items() if str(r.verdict) == "UNDECIDED"] == []


def test_the_super_twisting_papers_deliberate_errors_are_refuted(results):
    refuted = sorted(i for i, r in results.items() if str(r.verdict) == "REFUTED")
    assert refuted == ["sta-amplitude", "table:sta:mu=0.001:omega-orbit"]


def test_the_frequency_dependent_describing_function_and_the_closed_forms_are_verified(results):
    for cid in ("df-super-twisting", "hb-equation", "sta-frequency", "smc-frequency", "smc-amplitude",
                "slower", "amplitude-floor", "smaller-amplitude"):
        assert str(results[cid].verdict) == "VERIFIED", cid


def test_the_shooting_cells_are_decided_on_the_error_estimate(results):
    o = results["table:sta:mu=0.01:omega-orbit"].outcome
    assert "error estimate" in o.method
    assert 0 < o.extra["error_estimate"] < 1e-3


# ------------------------------------------------------------------ independent values


def _gamma_by_quadrature():
    # N1 of |e|^{1/2} sign e at a = 1: b1 = (2/pi) int_0^pi sin(t)^{3/2} dt
    return 2 / mpmath.pi * mpmath.quad(lambda t: mpmath.sin(t) ** 1.5, [0, mpmath.pi])


def test_gamma_is_the_fourier_coefficient_of_the_square_root_and_not_twice_it():
    g = _gamma_by_quadrature()
    assert abs(g - mpmath.mpf("1.1128")) < 5e-5
    exact = 2 * mpmath.gamma(1.25) / (mpmath.sqrt(mpmath.pi) * mpmath.gamma(1.75))
    assert abs(g - exact) < 1e-12


def _hb_super_twisting(mu):
    """(omega, a) solving P(i w) N(a, w) = -1 with P = 1/(s (mu s + 1)^2), findroot in (w, a)."""
    g = _gamma_by_quadrature()

    def eq(w, a):
        P = 1 / (1j * w * (1 + 1j * mu * w) ** 2)
        N = g * K1 / mpmath.sqrt(a) - 1j * 4 * K2 / (mpmath.pi * a * w)
        z = P * N + 1
        return [mpmath.re(z), mpmath.im(z)]

    with mpmath.workdps(30):
        w, a = mpmath.findroot(eq, (mpmath.mpf(0.5) / mu, mpmath.mpf(6) * mu**2))
    return float(w), float(a)


def _rounds(value, printed):
    d = len(printed.split(".")[1]) if "." in printed else 0
    return abs(Fraction(value) - Fraction(printed)) <= Fraction(5, 10 ** (d + 1))


@pytest.mark.parametrize("mu, w_printed, a_printed", [(0.01, "57.63", "0.0006314"),
                                                      (0.001, "576.3", "0.000006314")])
def test_the_printed_super_twisting_hb_values_solve_the_complex_hb_equation(mu, w_printed, a_printed):
    w, a = _hb_super_twisting(mu)
    assert _rounds(w, w_printed) and _rounds(a, a_printed)


def test_the_printed_closed_forms_against_findroot_frequency_right_amplitude_off_by_two():
    mu = 0.01
    w, a = _hb_super_twisting(mu)
    g = float(_gamma_by_quadrature())
    q = g**2 * K1**2 + 16 * K2 / math.pi
    assert abs(g * K1 / (mu * math.sqrt(q)) - w) < 1e-9 * w           # eq:wST as printed
    assert abs(mu**2 * q**2 / (4 * g**2 * K1**2) - a) < 1e-9 * a       # the right amplitude
    assert abs(mu**2 * q**2 / (2 * g**2 * K1**2) - 2 * a) < 1e-9 * a   # eq:aST: twice it


def _simulated_orbit(mu, kind, periods=20):
    """x' = v, mu^2 v'' + 2 mu v' + v = u; relay u = -M sign x, or super-twisting
    u = -k1 |x|^{1/2} sign x + z, z' = -k2 sign x.  Integrated between sign changes of x
    (events), with the sign held fixed on each piece; returns (omega, max |x|) over the last
    periods.

    ``periods`` scales the run (71 to 78 sign changes at 20, about 230 at 60).  From x = mu
    the frequency and the peaks agree with their settled values to 5e-8 after 20 sign
    changes and to 1e-11 after 30, in each of the three runs the tests make; the measure
    reads the last 21 sign changes (from the 50th on), and the results at 20 and at 60
    differ by below 1e-12 relative, far below the printed 4 digits."""
    from scipy.integrate import solve_ivp

    def rhs(t, y, sg):
        x, v, p, z = y
        u = -M * sg if kind == "relay" else -K1 * math.sqrt(abs(x)) * sg + z
        return [v, p, (u - v - 2 * mu * p) / mu**2, 0.0 if kind == "relay" else -K2 * sg]

    y = np.array([mu, 0.0, 0.0, 0.0])
    sg, t, crossings, peaks = 1.0, 0.0, [], []
    T_end = periods * 2 * math.pi * mu * (2 if kind == "relay" else 3.5)
    while t < T_end:
        ev = lambda t, y, sg: y[0]  # noqa: E731
        ev.terminal, ev.direction = True, -sg
        sol = solve_ivp(rhs, (t, T_end), y, args=(sg,), events=ev, rtol=1e-11, atol=1e-15,
                        dense_output=True, method="DOP853")
        ts = np.linspace(sol.t[0], sol.t[-1], 400)
        peaks.append(np.max(np.abs(sol.sol(ts)[0])))
        if sol.status != 1:
            break
        t, y = sol.t_events[0][0], sol.y_events[0][0]
        crossings.append(t)
        sg = -sg
    half = np.diff(crossings[-21:])
    return math.pi / float(np.mean(half)), float(max(peaks[-20:]))


@pytest.mark.parametrize("mu, kind, w_printed, a_printed", [
    (0.01, "super_twisting", "57.10", "0.0006394"),
    (0.01, "relay", "97.80", "0.006583"),
])
def test_the_printed_orbit_cells_match_an_event_located_simulation(mu, kind, w_printed, a_printed):
    w, a = _simulated_orbit(mu, kind)
    # the simulation is accurate to about 1e-6 relative: the printed 4 digits must hold
    assert _rounds(w, w_printed) and _rounds(a, a_printed)


def test_the_wrong_orbit_cell_is_far_from_the_simulated_frequency():
    w, _ = _simulated_orbit(0.001, "super_twisting")
    assert abs(w - 571.0) < 0.5 and abs(w - 517.0) > 50


# ------------------------------------------------------------------ soundness of the pieces


def test_a_false_amplitude_floor_with_a_gamma_constant_is_refuted():
    from dsm_symbolic.decision.prover.core import prove

    mu, k1, k2 = sp.symbols("mu k1 k2", positive=True)
    g = 2 * sp.gamma(sp.Rational(5, 4)) / (sp.sqrt(sp.pi) * sp.gamma(sp.Rational(7, 4)))
    a = mu**2 * (g**2 * k1**2 + 16 * k2 / sp.pi) ** 2 / (4 * g**2 * k1**2)
    assert str(prove(a >= 16 * mu**2 * k2 / sp.pi).verdict) == "VERIFIED"
    assert str(prove(a >= 32 * mu**2 * k2 / sp.pi).verdict) == "REFUTED"


@pytest.mark.parametrize("err, printed, verdict", [
    ("1e-7", "57.10", "VERIFIED"),      # the enclosure lies inside [57.095, 57.105]
    ("0.01", "57.10", "UNDECIDED"),     # the enclosure straddles 57.105
    ("1e-7", "57.20", "REFUTED"),       # the enclosure lies outside
])
def test_a_shooting_cell_uses_the_whole_error_interval(monkeypatch, err, printed, verdict):
    from dsm_symbolic.reading.claimsfile import loops as L
    from dsm_symbolic.reading.claimsfile import tables as T

    cyc = {"frequency": 57.1017568, "frequency_error": float(err), "amplitude": 6.394e-4,
           "amplitude_error": 1e-12, "stable": True}
    monkeypatch.setattr(L, "orbit", lambda pm: cyc)
    out = T._orbit_cell(None, "orbit_frequency", "sigma", printed)
    assert str(out.verdict) == verdict
