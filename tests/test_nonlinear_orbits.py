"""Periodic orbits of the new kinds against fixed-step simulations at two step sizes.

The simulations here are written out independently of the solvers: the loop is stepped with
a fixed step ``h`` from a state away from the orbit (exact zero-order-hold steps for the
piecewise-constant inputs, RK4 for super-twisting), the half period is read from the last
upward and downward zero crossings of ``sigma`` (linear interpolation), the amplitude from
the largest ``|sigma|`` sample.  The solvers' values must lie within the simulation's error,
which must shrink when ``h`` is halved.
"""

import math
from pathlib import Path

import numpy as np
import pytest
from _example_models import analysis
from scipy.linalg import expm

from dsm_symbolic.reading.modelfile import read as MF
from dsm_symbolic.analysis import analyze as AZ

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def analyzed(name):
    # (model, report), analysed once per test process (tests/_example_models.py)
    return analysis(name)


def matrices(m):
    A, B, C, Cx = AZ.numeric_matrices(m)
    return np.asarray(A, float), np.ravel(B), np.ravel(C), np.ravel(Cx)


def zoh(A, B, h):
    n = A.shape[0]
    Mx = np.zeros((n + 1, n + 1))
    Mx[:n, :n], Mx[:n, n] = A, B
    E = expm(Mx * h)
    return E[:n, :n], E[:n, n]


def measure(ts, sig, periods=3):
    """Period (between the last upward crossings), and max |sigma| over the last periods."""
    up = [ts[i] - sig[i] * (ts[i + 1] - ts[i]) / (sig[i + 1] - sig[i])
          for i in range(len(sig) - 1) if sig[i] < 0 <= sig[i + 1]]
    P = (up[-1] - up[-1 - periods]) / periods
    k = np.searchsorted(ts, up[-1 - periods])
    return P, float(np.max(np.abs(sig[k:])))


#: length of the piecewise-constant runs, in periods of the orbit.  From the starts below the
#: runs lock onto their periodic pattern within 10 periods: the period and the peak measured over
#: the last 3 periods of 10 equal those of 14 to 4e-10 (relative, each run of the twisting,
#: dead-zone and delay tests), far below the 5e-4 of the checks.
PERIODS_PWL = 10


def simulate_pwl(A, B, C, u_of, h, t_end, w0, hist=0):
    """``w' = A w + B u`` with ``u = u_of(w, w_delayed)`` held over each step of length ``h``;
    ``hist`` steps of delay (the input uses the state ``hist`` steps back)."""
    E, G = zoh(A, B, h)
    n = int(t_end / h)
    W = np.empty((n + 1, A.shape[0]))
    W[0] = w0
    for k in range(n):
        past = W[k - hist] if k >= hist else W[0]
        W[k + 1] = E @ W[k] + G * u_of(W[k], past)
    return np.arange(n + 1) * h, W @ C


def check(orbit, runs, rel):
    """The simulation converges to the orbit: halving ``h`` brings the period closer, and the
    Richardson extrapolation ``2 P(h/2) - P(h)`` (first-order error from the switching
    instants on the step grid) agrees with the orbit's period to ``rel``."""
    (P1, a1), (P2, a2) = runs
    T = orbit["period"]
    assert abs(P2 - T) < abs(P1 - T)
    assert abs(2 * P2 - P1 - T) < rel * T
    assert abs(2 * a2 - a1 - orbit["amplitude"]) < 10 * rel * orbit["amplitude"]


def test_generic_switching_solver_reproduces_the_relay_orbit_and_its_multipliers():
    from dsm_symbolic.analysis.orbits.orbit import limit_cycle
    from dsm_symbolic.analysis.orbits.switching import relay_cycle

    m = MF.load_model(EXAMPLES / "textbook_relay.toml")
    A, B, C, Cx = AZ.numeric_matrices(m)
    lc = limit_cycle(A, B, C, Cx)
    got = relay_cycle(A, B, C, Cx, guesses=[lc.half_period * 1.05])
    assert got["half_period"] == pytest.approx(lc.half_period, rel=1e-12)
    assert got["amplitude"] == pytest.approx(lc.amplitude_sigma, rel=1e-10)
    assert got["multipliers_abs"] == pytest.approx(sorted(abs(lc.multipliers), reverse=True), rel=1e-8)


def test_twisting_orbit_matches_a_fixed_step_simulation_and_attracts_it():
    m, r = analyzed("twisting.toml")
    (orbit,) = r["cycle"]
    assert orbit["stable"] is True
    A, B, C, _ = matrices(m)
    c1, c2 = 2.0, 1.0
    CA = C @ A
    u = lambda w, _p: c1 * np.sign(C @ w) + c2 * np.sign(CA @ w)  # noqa: E731
    w0 = 0.01 * C / (C @ C)  # sigma(0) = 0.01, twice the orbit's amplitude
    runs = []
    for h in (orbit["period"] / 2000, orbit["period"] / 4000):
        ts, sig = simulate_pwl(A, B, C, u, h, PERIODS_PWL * orbit["period"], w0)
        runs.append(measure(ts, sig))
    check(orbit, runs, 5e-4)


def test_dead_zone_orbit_matches_a_fixed_step_simulation():
    m, r = analyzed("dead_zone_relay.toml")
    (orbit,) = r["cycle"]
    A, B, C, _ = matrices(m)
    u = lambda w, _p: float(np.sign(C @ w)) * (abs(C @ w) > 0.001)  # noqa: E731
    w0 = 0.008 * C / (C @ C)
    runs = []
    for h in (orbit["period"] / 2000, orbit["period"] / 4000):
        ts, sig = simulate_pwl(A, B, C, u, h, PERIODS_PWL * orbit["period"], w0)
        runs.append(measure(ts, sig))
    check(orbit, runs, 5e-4)


def test_relay_with_delay_orbit_matches_a_fixed_step_simulation_with_a_delay_line():
    m, r = analyzed("relay_delay.toml")
    (orbit,) = [c for c in r["cycle"] if c["stable"]]  # the slow branch; the fast ones are unstable
    A, B, C, _ = matrices(m)
    theta = 0.002
    runs = []
    for steps in (100, 200):  # steps per delay: h divides theta exactly
        h = theta / steps
        u = lambda w, past: float(np.sign(C @ past))  # noqa: E731
        ts, sig = simulate_pwl(A, B, C, u, h, PERIODS_PWL * orbit["period"], 0.003 * C / (C @ C), hist=steps)
        runs.append(measure(ts, sig))
    check(orbit, runs, 5e-4)


def simulate_sta(A, B, C, k1, k2, h, t_end, w0):
    """RK4 on ``(w, z)``: ``w' = A w + B (k1 sqrt|sigma| sign sigma + z)``, ``z' = k2 sign sigma``."""
    def f(x):
        w, z = x[:-1], x[-1]
        sg = C @ w
        n1 = k1 * math.copysign(math.sqrt(abs(sg)), sg) + z
        return np.append(A @ w + B * n1, k2 * np.sign(sg))

    n = int(t_end / h)
    x = np.append(w0, 0.0)
    sig = np.empty(n + 1)
    sig[0] = C @ w0
    for k in range(n):
        a = f(x)
        b = f(x + h / 2 * a)
        c = f(x + h / 2 * b)
        d = f(x + h * c)
        x = x + h / 6 * (a + 2 * b + 2 * c + d)
        sig[k + 1] = C @ x[:-1]
    return np.arange(n + 1) * h, sig


def test_super_twisting_orbit_matches_a_fixed_step_simulation():
    m, r = analyzed("super_twisting.toml")
    (orbit,) = r["cycle"]
    assert orbit["stable"] is True
    assert orbit["frequency_error"] < 1e-6 * orbit["frequency"]
    assert orbit["amplitude_error"] < 1e-6 * orbit["amplitude"]
    A, B, C, _ = matrices(m)
    runs = []
    for h in (orbit["period"] / 500, orbit["period"] / 1000):
        ts, sig = simulate_sta(A, B, C, 1.5, 1.1, h, 9 * orbit["period"], 0.001 * C / (C @ C))
        runs.append(measure(ts, sig))
    check(orbit, runs, 5e-4)


def test_power_relay_orbit_error_estimate_is_small_and_the_hb_is_close():
    _, r = analyzed("power_relay.toml")
    (orbit,) = r["cycle"]
    (h,) = r["hb"]
    assert orbit["frequency_error"] < 1e-6 * orbit["frequency"]
    assert orbit["frequency"] == pytest.approx(h["frequency"], rel=0.02)
    assert orbit["amplitude"] == pytest.approx(h["amplitude"], rel=0.05)
