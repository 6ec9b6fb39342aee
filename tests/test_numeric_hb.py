"""Harmonic balance of the numeric layer against closed forms and hand-written transfer functions.

The first paper's loops are read from their model files (``examples/paper_ssm.toml``,
``examples/paper_dsm.toml``); its closed forms are stated here, as the tests' oracle."""

import math

import mpmath as mp
import pytest
from _example_models import paper_arrays
from _loops import companion as _companion

from dsm_symbolic.errors import NumericError
from dsm_symbolic.analysis.hb.numeric import (
    CONVENTION, frequency_response, harmonic_balance, imag_numerator, principal_solution,
)


def ssm_closed_form(tau, K):
    """The first paper's closed forms for the static manifold (its eqs. for the SSM's HB
    frequency and amplitudes), stated here as the oracle: ``w_p = 1/tau``,
    ``sigma_hat = x_hat = 2 K tau/pi``."""
    a = 2 * K * tau / math.pi
    return {"frequency": 1 / tau, "amplitude_sigma": a, "amplitude_x": a}


def dsm_limit(tau, K, f):
    """The first paper's limit formulas of the dynamic manifold for ``g -> -f`` with ``h = -1``,
    ``l = 1`` (``ft = f tau < 1/2``), stated here as the oracle: ``w = sqrt(1 - 2 ft)/tau``,
    ``sigma_hat = 4 K tau / (pi (2 ft^2 - 5 ft + 2))``, ``x_hat = 4 K tau (1 - ft) / (pi
    (1 - 2 ft)^{3/2} (2 - ft))`` (the printed ``|4 K tau (ft - 1) / (pi (1 - 2 ft)^{1/2}
    (2 ft^2 - 5 ft + 2))|`` with ``2 ft^2 - 5 ft + 2 = (1 - 2 ft)(2 - ft)``)."""
    ft = f * tau
    assert ft < 0.5, "the limit formulas need 1 - 2 f tau > 0"
    return {"frequency": math.sqrt(1 - 2 * ft) / tau,
            "amplitude_sigma": 4 * K * tau / (math.pi * (2 * ft * ft - 5 * ft + 2)),
            "amplitude_x": 4 * K * tau * (1 - ft) / (math.pi * (1 - 2 * ft) ** 1.5 * (2 - ft))}


@pytest.mark.parametrize("tau,K", [(0.01, 1.0), (0.1, 1.0), (0.05, 2.5), (1.0, 0.3)])
def test_static_loop_hb_matches_the_papers_closed_form(tau, K):
    A, B, C, Cx = paper_arrays("static", tau=tau, K=K)
    (sol,) = harmonic_balance(A, B, C, Cx)
    cf = ssm_closed_form(tau, K)
    assert sol.frequency == pytest.approx(cf["frequency"], rel=1e-12)
    assert sol.amplitude_sigma == pytest.approx(cf["amplitude_sigma"], rel=1e-12)
    assert sol.amplitude_x == pytest.approx(cf["amplitude_x"], rel=1e-12)
    assert sol.re_G == pytest.approx(K * tau / 2, rel=1e-12)
    assert sol.stable


def _paper_G_D(s, tau, K, f, g, h, l):
    """eq:DSM_SOL_transfer function, typed from the paper (independent of the state space)."""
    a2 = 2 * l * tau - f * l * tau**2
    a1 = l - 2 * f * l * tau
    return -K * (g * h - f * l + l * s) / (s * (l * tau**2 * s**3 + a2 * s**2 + a1 * s + g * h - f * l))


def _paper_G_Dx(s, tau, K, f, g, h, l):
    """eq:DSM_SOL_transferfunction_x, typed from the paper."""
    a2 = 2 * l * tau - f * l * tau**2
    a1 = l - 2 * f * l * tau
    return K * (f - s) / (s * (l * tau**2 * s**3 + a2 * s**2 + a1 * s + g * h - f * l))


@pytest.mark.parametrize("tau,g", [(0.01, 39.6), (0.1, 39.6), (0.01, 39.2), (0.05, 30.0)])
def test_dynamic_loop_hb_solves_the_papers_transfer_function(tau, g):
    p = dict(tau=tau, K=1.0, f=-40.0, g=g, h=-1.0, l=1.0)
    A, B, C, Cx = paper_arrays("dynamic", **p)
    sols = harmonic_balance(A, B, C, Cx)
    assert sols, "the DSM loop has a harmonic-balance solution"
    mp.mp.dps = 40
    for sol in sols:
        w = mp.mpf(sol.frequency)
        G = _paper_G_D(1j * w, *(mp.mpf(v) for v in p.values()))
        Gx = _paper_G_Dx(1j * w, *(mp.mpf(v) for v in p.values()))
        assert abs(G.imag) <= 1e-12 * abs(G)
        assert sol.amplitude_sigma == pytest.approx(float(4 * G.real / mp.pi), rel=1e-11)
        assert sol.amplitude_x == pytest.approx(float(4 * abs(Gx) / mp.pi), rel=1e-11)
        # Loeb's indication agrees with the sign of a centred difference of Im G
        d = mp.diff(lambda v: _paper_G_D(1j * v, *(mp.mpf(x) for x in p.values())).imag, w)
        assert sol.stable == (d < 0)


@pytest.mark.parametrize("tau,f", [(0.01, -40.0), (0.1, -40.0), (0.02, -5.0), (0.3, -1.0)])
def test_limit_formulas_equal_the_hb_of_the_loop_at_g_equal_minus_f(tau, f):
    A, B, C, Cx = paper_arrays("dynamic", tau=tau, K=1.0, f=f, g=-f, h=-1.0, l=1.0)
    sol = principal_solution(harmonic_balance(A, B, C, Cx))
    lim = dsm_limit(tau, 1.0, f)
    assert sol.frequency == pytest.approx(lim["frequency"], rel=1e-10)
    assert sol.amplitude_sigma == pytest.approx(lim["amplitude_sigma"], rel=1e-10)
    assert sol.amplitude_x == pytest.approx(lim["amplitude_x"], rel=1e-10)


def test_hb_frequencies_are_the_roots_of_the_imaginary_part_numerator():
    A, B, C, _ = paper_arrays("dynamic", tau=0.01)
    P = imag_numerator(A, B, C)
    (sol,) = harmonic_balance(A, B, C)
    coeffs = [float(c) for c in P.coeffs()]
    val = sum(c * sol.frequency**k for k, c in enumerate(coeffs))
    scale = sum(abs(c) * sol.frequency**k for k, c in enumerate(coeffs))
    assert abs(val) <= 1e-12 * scale
    assert abs(frequency_response(A, B, C, sol.frequency).imag) <= 1e-13 * sol.re_G


def test_textbook_third_order_relay_loop_has_the_known_hb_solution():
    # 1/(s(s+1)(s+2)) under u = -sign(y): crossing at w = sqrt(2), -1/N = -1/6 -> a = 2/(3 pi)
    A, B, C = _companion([0.0, 2.0, 3.0])
    (sol,) = harmonic_balance(A, B, C)
    assert sol.frequency == pytest.approx(math.sqrt(2), rel=1e-13)
    assert sol.amplitude_sigma == pytest.approx(2 / (3 * math.pi), rel=1e-13)
    assert sol.stable


def test_positive_feedback_crossing_is_not_solvable_and_is_dropped():
    A, B, C = _companion([0.0, 2.0, 3.0], sign=+1.0)
    assert harmonic_balance(A, B, C) == []
    (sol,) = harmonic_balance(A, B, C, include_unsolvable=True)
    assert sol.amplitude_sigma < 0 and sol.extra["solvable"] is False


@pytest.mark.parametrize("den,num", [
    ([1.0], (1.0,)),                 # first order: Im G never 0 for w > 0
    ([0.0, 0.0, 1.0], (1.0,)),       # double integrator with a first-order lag
    ([0.0, 0.0, 10.0], (10.0, 10.0)),  # relative degree two
])
def test_loops_without_a_crossing_have_no_hb_solution(den, num):
    A, B, C = _companion(den, num)
    assert harmonic_balance(A, B, C) == []
    with pytest.raises(NumericError, match="no harmonic-balance solution"):
        principal_solution(harmonic_balance(A, B, C))


def test_hb_output_states_the_sign_convention():
    A, B, C, Cx = paper_arrays("static", tau=0.01)
    (sol,) = harmonic_balance(A, B, C, Cx)
    d = sol.to_json()
    assert d["convention"] == CONVENTION and "+1/N(a)" in CONVENTION and "-1/N(a)" in CONVENTION
    assert "Loeb" in d["criterion"]


@pytest.mark.parametrize("bad", [
    dict(A=[[0, 1], [0]], B=[0, 1], C=[1, 0]),
    dict(A=[[0, 1], [0, 0]], B=[0, 1, 2], C=[1, 0]),
    dict(A=[[0, 1], [0, float("nan")]], B=[0, 1], C=[1, 0]),
    dict(A=[[0, 1], [0, 0]], B=[0, 0], C=[1, 0]),
])
def test_malformed_loops_raise_a_numeric_error(bad):
    with pytest.raises(NumericError):
        harmonic_balance(bad["A"], bad["B"], bad["C"])

