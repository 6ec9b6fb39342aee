"""Event-driven and fixed-step simulation of the relay loop."""

import json
import math

import numpy as np
import pytest
from _example_models import paper_arrays, paper_initial_state
from _loops import companion as _companion
from scipy.integrate import solve_ivp

from dsm_symbolic.errors import NumericError
from dsm_symbolic.analysis.orbits.sim_measure import fundamental
from dsm_symbolic.analysis.orbits.orbit import limit_cycle
from dsm_symbolic.analysis.orbits.simulation import simulate


@pytest.fixture(scope="module")
def dsm():
    A, B, C, Cx = paper_arrays("dynamic", tau=0.01)
    return A, B, C, Cx, limit_cycle(A, B, C, Cx)


def test_event_simulation_from_the_papers_initial_state_reaches_the_exact_orbit(dsm):
    A, B, C, Cx, lc = dsm
    sim = simulate(A, B, C, Cx, w0=paper_initial_state("dynamic", 0.1), t_end=150, stop_when_steady=True,
                   steady_rtol=1e-9)
    assert sim.status == "ok" and sim.steady
    for key in ("frequency", "amplitude_sigma", "amplitude_x"):
        assert getattr(sim, key) == pytest.approx(getattr(lc, key), rel=1e-6)
    wf = lc.waveform(2048)
    assert sim.fundamental_sigma == pytest.approx(fundamental(wf["sigma"], 1), rel=1e-5)


def test_switching_instants_lie_on_sigma_zero_to_rounding(dsm):
    A, B, C, Cx, lc = dsm
    sim = simulate(A, B, C, Cx, w0=paper_initial_state("dynamic", 0.1), t_end=2)
    sig = sim.switch_states @ C.reshape(-1)
    assert len(sig) > 50
    assert np.max(np.abs(sig)) <= 1e-12 * lc.amplitude_sigma
    assert np.all(np.diff(sim.switch_inputs) != 0)  # the input alternates


def test_dense_samples_follow_the_exact_solution_and_keep_the_relay_sign(dsm):
    A, B, C, Cx, lc = dsm
    sim = simulate(A, B, C, Cx, w0=lc.initial_state, t_end=0.2, dt=1e-4)
    t, sig = sim.times, sim.sigma
    # between switches sigma has the sign of the input that was applied
    starts = np.concatenate([[0.0], sim.switch_times])
    inputs = np.concatenate([[sim.u0], sim.switch_inputs])
    k = np.searchsorted(starts, t, side="right") - 1
    inside = np.abs(sig) > 1e-9 * lc.amplitude_sigma
    assert np.all(np.sign(sig[inside]) == inputs[k][inside])
    # starting on the orbit, the samples are the orbit
    np.testing.assert_allclose(sim.states[-1], lc.state(t[-1]), rtol=1e-8, atol=1e-10 * np.abs(lc.initial_state).max())


def test_event_simulation_agrees_with_solve_ivp_with_events():
    A, B, C = _companion([0.0, 2.0, 3.0])  # 1/(s(s+1)(s+2)), u = -sign(y)
    lc = limit_cycle(A, B, C)
    a, b, c = A, B.reshape(-1), C.reshape(-1)
    t, w, u = 0.0, np.array([0.5, 0.0, 0.0]), 1.0
    peaks = []
    while t < 150:
        def ev(tt, y):
            return c @ y
        ev.terminal, ev.direction = True, -u
        sol = solve_ivp(lambda tt, y: a @ y + b * u, (t, 150), w, events=ev, rtol=1e-12, atol=1e-14,
                        method="DOP853", dense_output=True)
        if not sol.t_events[0].size:
            break
        t1 = sol.t_events[0][0]
        tt = np.linspace(t, t1, 400)
        peaks.append(np.max(np.abs(c @ sol.sol(tt))))
        t, w, u = t1, sol.y_events[0][0], -u
    sim = simulate(A, B, C, w0=[0.5, 0.0, 0.0], t_end=150)
    assert sim.steady
    assert sim.amplitude_sigma == pytest.approx(lc.amplitude_sigma, rel=1e-8)
    assert peaks[-1] == pytest.approx(lc.amplitude_sigma, rel=1e-5)  # solve_ivp: grid peak, 1e-12 rtol


def test_fixed_step_blocks_equal_the_step_by_step_recurrence():
    A, B, C, Cx = paper_arrays("static", tau=0.01)
    w0 = paper_initial_state("static", 0.1)
    dt = 2e-4
    for method in ("euler", "rk4"):
        sim = simulate(A, B, C, Cx, w0=w0, t_end=0.5, method=method, dt=dt)
        w = w0.copy()
        b = B.reshape(-1)
        sig = [C.reshape(-1) @ w]
        for _ in range(len(sim.fixed_sigma) - 1):
            u = np.sign(sig[-1])
            if method == "euler":
                w = w + dt * (A @ w + b * u)
            else:
                f = lambda y: A @ y + b * u  # noqa: E731
                k1 = f(w); k2 = f(w + dt / 2 * k1); k3 = f(w + dt / 2 * k2); k4 = f(w + dt * k3)  # noqa: E702
                w = w + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            sig.append(C.reshape(-1) @ w)
        np.testing.assert_allclose(sim.fixed_sigma, sig, rtol=1e-9, atol=1e-15)


def test_a_fixed_step_inflates_the_amplitude_and_converges_as_the_step_shrinks():
    A, B, C, Cx = paper_arrays("static", tau=0.01)
    exact = limit_cycle(A, B, C, Cx).amplitude_sigma
    w0 = paper_initial_state("static", 0.1)
    amps = [simulate(A, B, C, Cx, w0=w0, t_end=5, method="euler", dt=dt).amplitude_sigma
            for dt in (1e-3, 1e-4, 1e-5)]
    assert amps[0] > amps[1] > amps[2] > exact
    assert amps[0] / exact - 1 > 0.2
    assert amps[2] / exact - 1 < 0.01


def test_sliding_mode_is_reported_not_simulated_through():
    sim = simulate([[-1.0]], [[-1.0]], [[1.0]], w0=[1.0], t_end=5)  # relative degree one
    assert sim.status == "sliding"
    assert sim.t_stop == pytest.approx(math.log(2), rel=1e-9)  # sigma reaches 0 at t = ln 2
    d = sim.to_json()
    assert d["frequency"] is None and d["amplitude_sigma"] is None
    json.dumps(d, allow_nan=False)


def test_accumulating_switches_stop_with_a_zeno_status():
    A, B, C = _companion([0.0, 0.0, 10.0], num=(10.0, 10.0))  # (s+1)/(s^2 (0.1 s + 1)): relative degree two
    sim = simulate(A, B, C, w0=[0.1, 0.0, 0.0], t_end=10)
    assert sim.status == "zeno"
    assert sim.t_stop < 10


def test_initial_state_on_the_switching_surface_is_resolved_by_the_derivatives():
    A, B, C, Cx = paper_arrays("dynamic", tau=0.01)
    w0 = paper_initial_state("dynamic", 1.0)
    assert C.reshape(-1) @ w0 == 0
    sim = simulate(A, B, C, Cx, w0=w0, t_end=0.5)
    # sigma' = -(f + g) x0 = 0.4 > 0 at t = 0, so the relay starts at +1
    assert sim.u0 == 1.0 and sim.status == "ok"


def test_ten_seconds_of_the_dsm_loop_with_the_papers_start_keep_a_slowly_decaying_offset_of_x(dsm):
    A, B, C, Cx, lc = dsm
    sim = simulate(A, B, C, Cx, w0=paper_initial_state("dynamic", 0.1), t_end=10)
    assert not sim.steady
    # the offset of x decays like e^{(f+g) t} = e^{-0.4 t}; at 10 s it is ~0.1 e^{-4} = 0.0018
    assert sim.mean_x == pytest.approx(0.1 * math.exp(-0.4 * 10), rel=0.1)
    assert sim.amplitude_sigma == pytest.approx(lc.amplitude_sigma, rel=1e-4)


def test_fundamental_of_a_sampled_sine_is_its_amplitude():
    t = np.arange(3000) / 3000 * 3
    assert fundamental(0.7 * np.sin(2 * np.pi * t + 0.3) + 0.1, 3) == pytest.approx(0.7, rel=1e-12)


@pytest.mark.parametrize("kwargs,match", [
    (dict(t_end=0.0), "t_end"),
    (dict(t_end=1.0, method="midpoint"), "method"),
    (dict(t_end=1.0, method="euler"), "dt"),
    (dict(t_end=1.0, method="rk4", dt=-1e-3), "dt"),
    (dict(t_end=float("nan")), "t_end"),
])
def test_bad_simulation_arguments_raise_a_numeric_error(kwargs, match):
    A, B, C, Cx = paper_arrays("static", tau=0.01)
    with pytest.raises(NumericError, match=match):
        simulate(A, B, C, Cx, w0=[0.1, 0, 0], **kwargs)


def test_wrong_initial_state_size_is_rejected():
    A, B, C, Cx = paper_arrays("static", tau=0.01)
    with pytest.raises(NumericError, match="w0"):
        simulate(A, B, C, Cx, w0=[0.1, 0], t_end=1)


def test_a_too_large_euler_step_diverges_with_a_clear_error():
    A, B, C, Cx = paper_arrays("dynamic", tau=0.01)
    with pytest.raises(NumericError, match="diverged"):
        simulate(A, B, C, Cx, w0=paper_initial_state("dynamic", 0.1), t_end=50, method="euler", dt=0.05)
