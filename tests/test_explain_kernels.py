"""The compiled fixed-step and Dormand-Prince kernels against independent implementations."""

import numpy as np
import pytest

from dsm_symbolic.analysis.orbits.adaptive import run_adaptive
from dsm_symbolic.analysis.orbits.fixedstep import held_step_matrices, run_held
from dsm_symbolic.analysis.orbits.orbit import limit_cycle
from dsm_symbolic.analysis.orbits.simulation import simulate

from _loops import companion

# 1/(s (s + 1)(s + 2)) in negative relay feedback: a stable symmetric orbit
A, B, C = companion([0.0, 2.0, 3.0])
B, C = B.reshape(-1), C.reshape(-1)
W0 = np.array([0.3, 0.0, 0.0])
LC = limit_cycle(A, B, C)
T_END = 40 * LC.period


def _held(method, dt):
    out, nper, status = run_held([dict(A=A, B=B, C=C, R=np.vstack([C, np.eye(3)]), w0=W0, method=method, dt=dt)],
                                 mark_times=[[T_END]], periods=[[5]], expected_period=[LC.period])
    assert status[0] == 0 and nper[0, 0] == 5
    return out[0, 0]


@pytest.mark.parametrize("method", ["euler", "rk4"])
def test_the_held_kernel_gives_the_block_power_simulation_peak(method):
    ref = simulate(A, B, C, w0=W0, t_end=T_END, method=method, dt=1e-3, window_periods=5)
    v = _held(method, 1e-3)
    assert v[0, 0] == pytest.approx(ref.amplitude_sigma, rel=1e-9)
    assert v[0, 1] == pytest.approx(ref.amplitude_sigma_p2p, rel=1e-9)
    assert v[0, 4] == pytest.approx(ref.period, rel=1e-9)


def test_heun_is_the_explicit_trapezoid_with_the_relay_held():
    dt, n = 1e-2, 3000
    w = W0.copy()
    peak = 0.0
    for _ in range(n):
        u = np.sign(C @ w)
        k1 = A @ w + B * u
        k2 = A @ (w + dt * k1) + B * u
        w = w + dt * (k1 + k2) / 2
    Phi, Gam = held_step_matrices(A, B, dt, "heun")
    v = W0.copy()
    for _ in range(n):
        v = Phi @ v + Gam * np.sign(C @ v)
    assert np.allclose(v, w, rtol=1e-9, atol=1e-12)


def test_stage_mode_dormand_prince_follows_scipy_rk45_on_the_relay():
    from scipy.integrate import solve_ivp

    sol = solve_ivp(lambda t, w: A @ w + B * np.sign(C @ w), (0, T_END), W0, rtol=1e-3, atol=1e-6)
    sig = sol.y.T @ C
    out, nper, status = run_adaptive([dict(A=A, B=B, C=C, R=C[None, :], w0=W0, switches="stage", rtol=1e-3, atol=1e-6)],
                                     mark_times=[[T_END]], periods=[[5]])
    assert status[0] == 0
    late = sol.t > T_END - 5 * LC.period
    assert out[0, 0, 0, 0] == pytest.approx(np.max(np.abs(sig[late])), rel=2e-3)


def test_located_switches_at_a_tight_tolerance_give_the_exact_period():
    out, nper, status = run_adaptive([dict(A=A, B=B, C=C, R=C[None, :], w0=W0, switches="located", rtol=1e-10, atol=1e-13)],
                                     mark_times=[[T_END]], periods=[[5]])
    assert status[0] == 0 and nper[0, 0] == 5
    assert out[0, 0, 0, 4] == pytest.approx(LC.period, rel=1e-8)
    assert out[0, 0, 0, 1] == pytest.approx(LC.amplitude_sigma, rel=1e-2)
