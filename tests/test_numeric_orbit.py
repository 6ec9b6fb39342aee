"""The exact symmetric orbit against independent closed forms, the simulation and solve_ivp."""

import math

import mpmath as mp
import numpy as np
import pytest
from _example_models import paper_arrays
from _loops import companion as _companion
from scipy.integrate import solve_ivp

from dsm_symbolic.errors import NumericError
from dsm_symbolic.analysis.orbits.orbit import NoPeriodicOrbit, limit_cycle, switching_function
from dsm_symbolic.analysis.orbits.simulation import simulate


def _modal_orbit(poles, residues):
    """Exact symmetric orbit of y = sum_k r_k/(s - p_k) u with u = -sign(y), worked out by hand.

    Modes m_k' = p_k m_k + r_k u, y = sum m_k.  On (0, T) y > 0 and u = -1; symmetry
    m(T) = -m(0) gives m_k(0) (1 + e^{p T}) = -r_k u (e^{p T} - 1)/p, i.e.
    m_k(0) = -r_k u tanh(p T / 2)/p (-> -r_k u T/2 for p = 0), and the switching condition
    y(0) = 0 reads  sum_k r_k tanh(p_k T/2)/p_k = 0  (Tsypkin's condition for simple poles).
    The peak of y on (0, T) is where y' = sum_k (p_k m_k(0) + r_k u) e^{p_k t} = 0.
    """
    mp.mp.dps = 40
    u = -1

    def q(p, T):
        return T / 2 if p == 0 else mp.tanh(p * T / 2) / p

    def cond(T):
        return sum(r * q(p, T) for p, r in zip(poles, residues))

    T = mp.findroot(cond, mp.pi / mp.sqrt(2) if 0 in poles else 2.0)
    m0 = [-r * u * q(p, T) for p, r in zip(poles, residues)]

    def y(t):
        return sum((mk * mp.e**(p * t) + r * u * (mp.e**(p * t) - 1) / p) if p != 0 else (mk + r * u * t)
                   for p, r, mk in zip(poles, residues, m0))

    def dy(t):
        return sum((p * mk + r * u) * mp.e**(p * t) for p, r, mk in zip(poles, residues, m0))

    grid = [T * k / 200 for k in range(1, 200)]
    t0 = max(grid, key=y)
    tp = mp.findroot(dy, t0)
    return float(T), float(y(tp))


def test_textbook_relay_loop_1_over_s_s1_s2_has_the_exact_orbit_of_tsypkins_condition():
    # G = 1/(s(s+1)(s+2)) = (1/2)/s - 1/(s+1) + (1/2)/(s+2); condition T + tanh T = 4 tanh(T/2)
    T_exact, a_exact = _modal_orbit([0, -1, -2], [mp.mpf(1) / 2, -1, mp.mpf(1) / 2])
    mp.mp.dps = 30
    T_closed = float(mp.findroot(lambda T: T + mp.tanh(T) - 4 * mp.tanh(T / 2), 2.2))
    assert T_exact == pytest.approx(T_closed, rel=1e-14)
    A, B, C = _companion([0.0, 2.0, 3.0])
    lc = limit_cycle(A, B, C)
    assert lc.half_period == pytest.approx(T_exact, rel=1e-11)
    assert lc.frequency == pytest.approx(math.pi / T_exact, rel=1e-11)
    assert lc.amplitude_sigma == pytest.approx(a_exact, rel=1e-11)
    assert lc.stable
    # the exact orbit is not the HB one: sqrt(2) and 2/(3 pi) are off by a few percent
    assert abs(lc.frequency / math.sqrt(2) - 1) > 0.01


def test_relay_loop_with_three_real_poles_and_no_integrator_matches_the_modal_closed_form():
    # 10/((s+1)(s+2)(s+3)) = 5/(s+1) - 10/(s+2) + 5/(s+3)
    T_exact, a_exact = _modal_orbit([-1, -2, -3], [5, -10, 5])
    A, B, C = _companion([6.0, 11.0, 6.0], num=(10.0,))
    lc = limit_cycle(A, B, C)
    assert lc.half_period == pytest.approx(T_exact, rel=1e-11)
    assert lc.amplitude_sigma == pytest.approx(a_exact, rel=1e-11)


def test_switching_function_vanishes_at_the_half_period_and_the_state_is_antisymmetric():
    A, B, C, Cx = paper_arrays("dynamic", tau=0.01)
    lc = limit_cycle(A, B, C, Cx)
    assert abs(switching_function(A, B, C, lc.half_period)) <= 1e-12 * lc.amplitude_sigma
    wT = lc.state(lc.half_period - 1e-15)
    np.testing.assert_allclose(wT, -lc.initial_state, rtol=1e-9, atol=1e-12 * np.abs(lc.initial_state).max())
    wf = lc.waveform(400)
    half = len(wf["times"]) // 2
    assert np.all(wf["sigma"][1:half] > 0) and np.all(wf["sigma"][half + 1:] < 0)
    assert np.max(np.abs(wf["sigma"])) <= lc.amplitude_sigma * (1 + 1e-12)


LOOPS = [
    ("static", dict(tau=0.01)),
    ("static", dict(tau=0.1, K=3.0)),
    ("dynamic", dict(tau=0.01)),
    ("dynamic", dict(tau=0.1)),
    ("dynamic", dict(tau=0.05, f=-10.0, g=9.0)),
    ("dynamic", dict(tau=0.02, f=-40.0, g=-39.2)),
]


@pytest.mark.parametrize("manifold,params", LOOPS)
def test_exact_orbit_agrees_with_the_event_driven_simulation(manifold, params):
    A, B, C, Cx = paper_arrays(manifold, **params)
    lc = limit_cycle(A, B, C, Cx)
    # start 2 % off the orbit; run until the slowest multiplier has damped the error by 1e-13
    w0 = lc.initial_state * 1.02
    half_periods = math.log(1e-13) / math.log(float(np.max(np.abs(lc.multipliers))))
    sim = simulate(A, B, C, Cx, w0=w0, t_end=1.2 * half_periods * lc.half_period + 20 * lc.period,
                   stop_when_steady=True, steady_rtol=1e-10, fundamentals=False)
    assert sim.steady
    assert sim.frequency == pytest.approx(lc.frequency, rel=1e-8)
    assert sim.amplitude_sigma == pytest.approx(lc.amplitude_sigma, rel=1e-7)
    assert sim.amplitude_x == pytest.approx(lc.amplitude_x, rel=1e-7)


def test_orbit_with_complex_poles_agrees_with_the_simulation():
    A, B, C = _companion([0.0, 1.0, 0.2])  # 1/(s(s^2 + 0.2 s + 1)), lightly damped
    lc = limit_cycle(A, B, C)
    sim = simulate(A, B, C, w0=lc.initial_state * 1.01, t_end=300, stop_when_steady=True, steady_rtol=1e-10)
    assert sim.amplitude_sigma == pytest.approx(lc.amplitude_sigma, rel=1e-7)
    assert sim.period == pytest.approx(lc.period, rel=1e-8)


def _half_map(A, B, C, w):
    """-w(t*) with t* the first downward zero of C w under u = +1 (scipy solve_ivp, events)."""
    c = C.reshape(-1)

    def ev(t, y):
        return c @ y

    ev.terminal, ev.direction = True, -1
    sol = solve_ivp(lambda t, y: A @ y + B.reshape(-1), (0, 10.0), w, events=ev, rtol=1e-12, atol=1e-15,
                    method="DOP853")
    return -sol.y_events[0][0]


@pytest.mark.parametrize("manifold,params", [("static", dict(tau=0.1)), ("dynamic", dict(tau=0.1))])
def test_multipliers_equal_the_eigenvalues_of_a_finite_difference_poincare_map(manifold, params):
    A, B, C, Cx = paper_arrays(manifold, **params)
    lc = limit_cycle(A, B, C, Cx)
    w0 = lc.initial_state
    n = len(w0)
    J = np.empty((n, n))
    for i in range(n):
        e = np.zeros(n)
        e[i] = 1e-6 * max(abs(w0[i]), 1e-3 * np.abs(w0).max())
        J[:, i] = (_half_map(A, B, C, w0 + e) - _half_map(A, B, C, w0 - e)) / (2 * e[i])
    ev = np.linalg.eigvals(J)
    ev = ev[np.argsort(-np.abs(ev))][: n - 1]  # drop the zero eigenvalue (the map lands on sigma = 0)
    np.testing.assert_allclose(np.sort(np.abs(ev)), np.sort(np.abs(lc.multipliers)), rtol=1e-4, atol=1e-6)
    assert abs(lc.trivial_multiplier - 1) < 1e-9
    assert lc.stable == bool(np.all(np.abs(ev) < 1))


def test_the_paper_loops_orbits_are_stable_and_the_dsm_has_a_slow_multiplier():
    for tau in (0.01, 0.1):
        lc = limit_cycle(*paper_arrays("dynamic", tau=tau))
        assert lc.stable
        # the slowest multiplier is the reduced dynamics z' = (f + g) z: |mu|^(1/T) = e^{f+g}
        slow = abs(lc.multipliers[0]) ** (1 / lc.half_period)
        assert slow == pytest.approx(math.exp(-40.0 + 39.6), rel=2e-2)


def test_double_integrator_with_a_lag_has_no_periodic_orbit_and_its_oscillation_grows():
    A, B, C = _companion([0.0, 0.0, 1.0])  # 1/(s^2 (s+1)), u = -sign(y)
    with pytest.raises(NoPeriodicOrbit, match="no periodic orbit"):
        limit_cycle(A, B, C)
    sim = simulate(A, B, C, w0=[0.1, 0.0, 0.0], t_end=30)
    H = np.diff(sim.switch_times)
    assert len(H) >= 3 and np.all(np.diff(H) > 0)


def test_first_order_loop_has_no_periodic_orbit():
    with pytest.raises(NoPeriodicOrbit):
        limit_cycle([[-1.0]], [[-1.0]], [[1.0]])


def test_no_periodic_orbit_is_a_numeric_error_with_one_line():
    A, B, C = _companion([0.0, 0.0, 1.0])
    with pytest.raises(NumericError) as exc:
        limit_cycle(A, B, C)
    assert "\n" not in str(exc.value)


def test_limit_cycle_json_has_the_documented_keys_and_no_nan():
    import json

    lc = limit_cycle(*paper_arrays("dynamic", tau=0.01))
    d = lc.to_json()
    for key in ("frequency", "period", "amplitude_sigma", "amplitude_x", "stable", "multipliers", "initial_state"):
        assert key in d
    json.dumps(d, allow_nan=False)


def test_relay_amplitude_scales_the_orbit_linearly():
    A, B, C, Cx = paper_arrays("static", tau=0.01)
    a1 = limit_cycle(A, B, C, Cx).amplitude_sigma
    a3 = limit_cycle(A, B, C, Cx, relay_amplitude=3.0).amplitude_sigma
    assert a3 == pytest.approx(3 * a1, rel=1e-12)


def _resonant_loop():
    # 1/((s+1)(s^2 + 0.1 s + 4)) under u = -sign(y): the lightly damped pair gives the switching
    # function extra roots near T = 4.32 and 4.62 where sigma changes sign inside the "half period"
    p = np.polymul([1.0, 1.0], [1.0, 0.1, 4.0])
    return _companion(list(p[::-1][:-1] / p[0]))


def test_candidates_where_sigma_changes_sign_between_switches_are_rejected():
    from types import SimpleNamespace

    A, B, C = _resonant_loop()
    true = limit_cycle(A, B, C)
    # steer the search to the spurious roots first with a wrong estimate pi / w = 4.4
    lc = limit_cycle(A, B, C, hb=[SimpleNamespace(frequency=math.pi / 4.4, stable=True)])
    rejected = [c for c in lc.candidates if "rejected" in c]
    assert len(rejected) >= 2
    assert all("sigma changes sign inside the half period" in c["rejected"] for c in rejected)
    assert all(abs(c["half_period"] - 4.4) < 0.5 for c in rejected)
    assert lc.half_period == pytest.approx(true.half_period, rel=1e-12)
    assert switching_function(A, B, C, rejected[0]["half_period"]) == pytest.approx(0, abs=1e-12)


def test_a_half_period_bound_below_the_orbit_gives_no_periodic_orbit():
    A, B, C = _resonant_loop()
    T = limit_cycle(A, B, C).half_period
    with pytest.raises(NoPeriodicOrbit):
        limit_cycle(A, B, C, T_max=0.5 * T)


@pytest.mark.parametrize("manifold,tau,t", [("static", 0.1, 1e-6), ("static", 0.01, 0.03), ("dynamic", 0.01, 0.024),
                                            ("dynamic", 0.1, 0.5), ("dynamic", 0.01, 2.0)])
def test_the_augmented_exponential_matches_mpmath(manifold, tau, t):
    from dsm_symbolic.analysis.orbits._linear import as_loop

    loop = as_loop(*paper_arrays(manifold, tau=tau)[:3])
    M = loop.augmented(1.0) * t
    mp.mp.dps = 50
    ref = np.array(mp.expm(mp.matrix(M.tolist())).tolist(), dtype=float)
    got = loop.exp_aug(t)
    assert np.max(np.abs(got - ref)) <= 1e-12 * np.max(np.abs(ref))
