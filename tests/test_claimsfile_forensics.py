"""`dsm explain` from a claims file: the simulated cells of a table get the forensics search.

The paper under ``tests/data/papers/sim_forensics`` prints two wrong Sim cells of known origin:
at tau = 0.1 the peak of forward Euler with the relay held over dt = 1e-3, at tau = 0.05 the
exact orbit's RMS sqrt 2 instead of its peak.  Both values are recomputed here independently
(a plain Euler loop, the orbit from matrix exponentials with SciPy) and the search must trace
each cell back to that choice.
"""

import functools
import json
import shutil
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from dsm_symbolic.cli import main
from dsm_symbolic.analysis.orbits.explain import explain, half_unit

PAPER = Path(__file__).parent / "data" / "papers" / "sim_forensics"
TEX, TOML = PAPER / "paper.tex", PAPER / "claims.toml"
EULER_1E3 = "integrator: euler, dt = 0.001, relay held over the step"


def _loop(tau, K=1.0):
    # x' = xi1, xi1' = xi2, tau^2 xi2' = -xi1 - 2 tau xi2 - K sign(x): the actuator
    # 1/(tau s + 1)^2 in its own realisation (Euler and the exact solution do not depend on it)
    A = np.array([[0, 1, 0], [0, 0, 1], [0, -1 / tau**2, -2 / tau]], float)
    return A, np.array([0, 0, -K / tau**2]), np.array([1.0, 0, 0])


# The two references below are deterministic and each is asked for by two tests: computed once
# per module (functools.cache), read by both.
@functools.cache
def _euler_peak(tau, dt, t_end=60.0, t_from=50.0):
    A, B, C = _loop(tau)
    w, peak = np.array([0.1, 0, 0]), 0.0
    for k in range(int(round(t_end / dt))):
        w = w + dt * (A @ w + B * np.sign(C @ w))
        if k * dt > t_from:
            peak = max(peak, abs(C @ w))
    return peak


@functools.cache
def _orbit(tau):
    """``(peak, RMS sqrt 2)`` of sigma on the symmetric orbit: ``w0 = -(I + Phi)^-1 psi`` at the
    half period ``T`` where ``C w0 = 0`` (Phi, psi of a constant relay output, by ``expm``)."""
    from scipy.linalg import expm
    from scipy.optimize import brentq

    A, B, C = _loop(tau)
    M = np.zeros((4, 4))
    M[:3, :3], M[:3, 3] = A, B

    def flows(ts):
        # expm of the stack M t, one call for all times (the same numbers as one call a time,
        # which costs milliseconds of BLAS thread hand-off on a busy machine)
        E = expm(np.asarray(ts, float)[:, None, None] * M)
        return E[:, :3, :3], E[:, :3, 3]

    def w0s(Ts):
        P, g = flows(Ts)
        return -np.linalg.solve(np.eye(3) + P, g[..., None])[..., 0]

    Ts = np.linspace(0.05 * tau, 20 * tau, 400)
    v = w0s(Ts) @ C
    T = next(brentq(lambda T: C @ w0s([T])[0], Ts[i], Ts[i + 1]) for i in range(len(Ts) - 1)
             if v[i] * v[i + 1] < 0)
    x0 = w0s([T])[0]
    P, g = flows(np.linspace(0, T, 2001))
    ys = (P @ x0 + g) @ C
    return float(np.max(np.abs(ys))), float(np.sqrt(2 * np.mean(ys[:-1] ** 2)))


def _rounds(value, printed):
    return abs(Fraction(printed) - Fraction(value)) <= half_unit(printed)


def _setups(tex=TEX, toml=TOML):
    from dsm_symbolic.reading.claimsfile.build import compile_file
    from dsm_symbolic.reading.claimsfile.forensics import setups

    return setups(compile_file(tex, toml)[1])


@pytest.fixture(scope="module")
def results():
    (cells, scenarios, space), = _setups()
    return explain(cells, scenarios, space, limit=1000)


def test_the_printed_sim_cells_are_what_euler_and_the_rms_measure_give_and_not_the_exact_orbit():
    peak_01, _ = _orbit(0.1)
    peak_005, rms_005 = _orbit(0.05)
    assert _rounds(_euler_peak(0.1, 1e-3), "0.06815") and not _rounds(peak_01, "0.06815")
    assert _rounds(rms_005, "0.033279") and not _rounds(peak_005, "0.033279")


def test_the_euler_cell_is_traced_back_to_forward_euler_with_the_relay_held_over_1e_3(results):
    r = results["sim:tau=0.1:sim"]
    assert r["printed"] == "0.06815" and r["stated"]["reproduces"] is False
    assert r["stated"]["value"] == pytest.approx(_orbit(0.1)[0], rel=1e-7)
    top = r["hypotheses"][0]
    assert top["changes"] == [EULER_1E3]
    assert top["step"] == {"dt": 1e-3} and top["measure"] == "peak" and top["signal"] == "sigma"
    assert top["value"] == pytest.approx(_euler_peak(0.1, 1e-3), rel=1e-9)


def test_the_rms_cell_is_traced_back_to_the_rms_measure_of_the_exact_orbit(results):
    r = results["sim:tau=0.05:sim"]
    top = r["hypotheses"][0]
    assert top["changes"] == ["measure: rms-sqrt2"] and top["integrator"] == "exact event-driven"
    assert top["value"] == pytest.approx(_orbit(0.05)[1], rel=1e-6)
    assert all(len(h["changes"]) >= 1 for h in r["hypotheses"])


def test_the_correct_orbit_cells_are_reproduced_by_the_stated_setup(results):
    for cid in ("sim:tau=0.1:orbit", "sim:tau=0.05:orbit"):
        assert results[cid]["stated"]["reproduces"] is True
        assert results[cid]["hypotheses"][0]["changes"] == []


def test_the_declared_initial_state_starts_the_runs_and_opens_the_finite_windows():
    (cells, scenarios, space), = _setups()
    assert {c.claim_id for c in cells} == {"sim:tau=0.1:orbit", "sim:tau=0.1:sim", "sim:tau=0.05:orbit",
                                           "sim:tau=0.05:sim"}
    assert scenarios["tau=0.1"].initial_state == {"x": 0.1}
    assert scenarios["tau=0.05"].parameters == {"K": "1", "tau": "0.05"}
    assert space.windows  # the decay from the paper's initial state is searched


def test_without_a_declaration_the_runs_start_on_the_exact_orbit_and_search_no_windows(tmp_path):
    shutil.copy(TEX, tmp_path / "paper.tex")
    text = TOML.read_text()
    (tmp_path / "claims.toml").write_text(text[:text.index("[claims.forensics]")])
    (cells, scenarios, space), = _setups(tmp_path / "paper.tex", tmp_path / "claims.toml")
    assert space.windows == ()
    w0 = scenarios["tau=0.1"].initial_state
    assert abs(w0["x"]) < 1e-9 and max(abs(v) for v in w0.values()) > 1e-3  # on sigma = 0, not at rest
    r = explain(cells, scenarios, space, claim_ids=["sim:tau=0.05:sim", "sim:tau=0.1:sim"], limit=5)
    assert r["sim:tau=0.05:sim"]["hypotheses"][0]["changes"] == ["measure: rms-sqrt2"]
    # the sampled loop has several periodic solutions: Euler at 1e-3 started on the exact orbit
    # settles on another one than from x = 0.1, so the paper's initial state is what explains it
    assert [EULER_1E3] not in [h["changes"] for h in r["sim:tau=0.1:sim"]["hypotheses"]]


def test_check_with_report_shows_the_hypotheses_beside_the_refuted_cells(tmp_path, capsys):
    out = tmp_path / "report.html"
    assert main(["check", str(TEX), "--report", str(out), "--report-no-figures", "--quiet"]) == 0
    html = out.read_text()
    assert "href='#explain-sim:tau=0.1:sim'" in html and "id='explain-sim:tau=0.1:sim'" in html
    assert "euler, dt = 0.001, relay held over the step" in html
    assert "measure: rms-sqrt2" in html
    assert "id='explain-sim:tau=0.1:orbit'" not in html  # a verified cell needs no explanation


def test_explain_reads_the_cells_from_the_claims_file_beside_it(capsys):
    assert main(["explain", str(TEX), "sim:tau=0.1:sim", "--json", "--limit", "2"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["explain"]["sim:tau=0.1:sim"]["hypotheses"][0]["changes"] == [EULER_1E3]


def test_explain_names_a_cell_the_claims_file_does_not_hold(capsys):
    assert main(["explain", str(TEX), "sim:tau=0.2:sim"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "sim:tau=0.2:sim" in err[0]
    # the claims file named explicitly gives the same cells; a paper that is not there is one line
    assert main(["explain", str(TEX), "sim:tau=0.1:sim", "--claims", str(TOML), "--quiet"]) == 0
    assert main(["explain", str(TEX.with_name("absent.tex")), "sim:tau=0.1:sim"]) == 2
    assert "absent.tex: no such file" in capsys.readouterr().err


@pytest.mark.parametrize("decl, words", [
    ('colour = "red"', ["forensics", "colour"]),
    ('initial_state = { y = "1" }', ["initial_state", "y", "x, xi1, xi2"]),
    ('measure = "mean"', ["measure", "mean"]),
    ('steps = [1e-9]', ["steps[0]", "1e-09"]),
    ('rounded = ["q"]', ["rounded", "q"]),
    ("actuator = '\\frac{1}{(\\tau s+1)^3}'", ["actuator", "another transfer function"]),
    ('max_changes = 9', ["max_changes", "9"]),
])
def test_a_bad_forensics_declaration_is_one_line_naming_the_key_and_value(tmp_path, capsys, decl, words):
    shutil.copy(TEX, tmp_path / "paper.tex")
    text = TOML.read_text()
    (tmp_path / "claims.toml").write_text(text[:text.index("[claims.forensics]")] + "[claims.forensics]\n"
                                          + decl + "\n")
    assert main(["check", str(tmp_path / "paper.tex"), "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("dsm check: error:"), err
    for w in words:
        assert w in err[0], (w, err[0])
