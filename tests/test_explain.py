"""The hypothesis search of dsm_symbolic.analysis.orbits.explain on loops where the answer is known.

Each "printed" value is made here by an independent route (the project's block-power
fixed-step simulation, the exact orbit sampled densely) under one chosen change of the stated
setup; the search must trace it back to that change, simplest first.
"""

import numpy as np
import pytest
import sympy as sp

from dsm_symbolic.loops.models import (DynamicManifold, ReachingLaw, StaticManifold, actuator_from_tf, compose,
                                       integrator_plant)
from dsm_symbolic.errors import DsmError
from dsm_symbolic.analysis.orbits.explain import Cell, Scenario, Space, explain, loop_variants, rounds_to
from dsm_symbolic.analysis.orbits.orbit import limit_cycle
from dsm_symbolic.analysis.orbits.sim_measure import fundamental
from dsm_symbolic.analysis.orbits.simulation import simulate

T, K, G = sp.symbols("T K G", positive=True)
s = sp.Symbol("s")
#: a small space: two integrators at two steps, one finite window, no adaptive runs
SMALL = dict(methods=("euler", "rk4"), steps=(1e-4, 1e-3), adaptive=(), windows=(1.0,))


def _third_order_static():
    """x' = u through 1/(T s + 1)^3, sigma = x, sigma' = -K sign(sigma)."""
    act = actuator_from_tf(sp.Integer(1), (T * s + 1) ** 3, s=s)
    return compose(integrator_plant(), act, StaticManifold(), ReachingLaw(K))


def _dynamic():
    """x' = u through 1/(T s + 1)^3, z' = -4 z + G x, sigma = -z + x."""
    act = actuator_from_tf(sp.Integer(1), (T * s + 1) ** 3, s=s)
    return compose(integrator_plant(), act, DynamicManifold(sp.Integer(-4), G, sp.Integer(-1), sp.Integer(1)),
                   ReachingLaw(K))


def _scenario(loop, name="a", **params):
    return Scenario(name, loop, {k: str(v) for k, v in params.items()}, {"x": 0.1})


def _arrays(loop, **vals):
    A, B, C, Cx = loop.numeric(**vals)
    return A, B.reshape(-1), C.reshape(-1), Cx.reshape(-1)


def _printed(v, digits=3):
    """``v`` rounded to ``digits`` significant digits, as a plain decimal string."""
    d = max(0, digits - 1 - int(np.floor(np.log10(abs(v)))))
    return f"{v:.{d}f}"


def _orbit_samples(lc, n):
    """The exact states of the orbit at ``t_k = k P / n``, ``k < n`` (``n`` even), as rows.

    The first half period from the orbit's exact flow on the grid ``k h``, ``h = T / (n/2)``
    (one exponential of the step, applied repeatedly), the second by the orbit's symmetry
    ``w(t + T) = -w(t)``: the states ``lc.state(t_k)`` gives one by one, without an exponential
    per sample."""
    half = lc.loop.grid_states(lc.initial_state, 1.0, lc.half_period / (n // 2), n // 2)
    return np.vstack([half, -half])


def _exact_peak(loop, row, **vals):
    """Peak of ``row . w`` on the exact orbit, from 20000 samples of a period."""
    A, B, C, Cx = _arrays(loop, **vals)
    lc = limit_cycle(A, B, C, Cx)
    return float(np.max(np.abs(_orbit_samples(lc, 20000) @ row))), lc


def _first(result, pred):
    return next(i for i, h in enumerate(result["hypotheses"]) if pred(h))


def _ordered_simplest_first(result):
    n = [len(h["changes"]) for h in result["hypotheses"]]
    return n == sorted(n)


def test_a_value_made_with_euler_at_dt_1e_3_is_traced_back_to_that_step():
    loop = _third_order_static()
    A, B, C, Cx = _arrays(loop, T=0.02, K=1.0)
    r = simulate(A, B, C, Cx, w0=[0.1, 0, 0, 0], t_end=8.0, method="euler", dt=1e-3, window_periods=5)
    printed = _printed(r.amplitude_x)
    exact, _ = _exact_peak(loop, Cx, T=0.02, K=1.0)
    assert not rounds_to(exact, printed)  # the stated setup must not already give it
    res = explain([Cell("c", "a", "x", printed)], {"a": _scenario(loop, T="0.02", K="1")},
                  Space(**SMALL, variants=False), limit=200)["c"]
    assert res["stated"]["reproduces"] is False
    i = _first(res, lambda h: h["integrator"].startswith("euler") and h["step"] == {"dt": 1e-3}
               and h["signal"] == "x" and h["measure"] == "peak" and h["window"] == "steady state")
    assert res["hypotheses"][i]["changes"] == ["integrator: euler, dt = 0.001, relay held over the step"]
    assert all(len(h["changes"]) <= 1 for h in res["hypotheses"][:i])
    assert _ordered_simplest_first(res)
    assert res["hypotheses"][i]["value"] == pytest.approx(r.amplitude_x, rel=1e-9)


def test_a_value_of_another_state_is_traced_back_to_that_signal():
    loop = _third_order_static()
    row = np.array([0.0, 1.0, 0.0, 0.0])  # xi1, the actuator output
    v, _ = _exact_peak(loop, row, T=0.02, K=1.0)
    printed = _printed(v)
    res = explain([Cell("c", "a", "x", printed)], {"a": _scenario(loop, T="0.02", K="1")},
                  Space(**SMALL, variants=False))["c"]
    top = res["hypotheses"][0]
    assert top["changes"] == ["signal: xi1"]
    assert top["integrator"] == "exact event-driven" and top["measure"] == "peak"
    assert top["value"] == pytest.approx(v, rel=1e-6)


def test_a_value_at_a_declared_reading_of_a_parameter_is_traced_back_to_that_reading():
    loop = _dynamic()
    v, _ = _exact_peak(loop, np.array([0, 1.0, 0, 0, 0]), T=0.02, K=1.0, G=3.0)
    printed = _printed(v)
    stated, _ = _exact_peak(loop, np.array([0, 1.0, 0, 0, 0]), T=0.02, K=1.0, G=3.9)
    assert not rounds_to(stated, printed)
    space = Space(**SMALL, readings={"G": {"the other reading": "3"}}, variants=False)
    res = explain([Cell("c", "a", "x", printed)], {"a": _scenario(loop, T="0.02", K="1", G="3.9")}, space)["c"]
    top = res["hypotheses"][0]
    assert top["changes"] == ["parameter: G = 3 (the other reading)"]
    assert top["parameters"]["G"] == "3" and top["integrator"] == "exact event-driven"


def test_a_first_harmonic_is_traced_back_to_that_measure():
    loop = _third_order_static()
    A, B, C, Cx = _arrays(loop, T=0.02, K=1.0)
    lc = limit_cycle(A, B, C, Cx)
    v = fundamental(_orbit_samples(lc, 4096) @ Cx, 1)
    printed = _printed(v, 4)
    res = explain([Cell("c", "a", "x", printed)], {"a": _scenario(loop, T="0.02", K="1")},
                  Space(**SMALL, variants=False))["c"]
    assert res["hypotheses"][0]["changes"] == ["measure: first-harmonic"]


def test_a_value_no_hypothesis_gives_is_reported_as_none_in_the_space():
    loop = _third_order_static()
    v, _ = _exact_peak(loop, np.array([0, 0, 0, 1.0]), T=0.02, K=1.0)
    res = explain([Cell("c", "a", "x", "7.77")], {"a": _scenario(loop, T="0.02", K="1")},
                  Space(**SMALL, variants=False))["c"]
    assert res["hypotheses"] == [] and res["reproducing"] == 0
    assert res["verdict"].startswith("none in the space") and res["searched"] > 0


def test_one_step_size_behind_two_cells_is_listed_as_reproducing_both():
    loop = _third_order_static()
    cells, scen = [], {}
    for name, tau in (("a", 0.02), ("b", 0.05)):
        A, B, C, Cx = _arrays(loop, T=tau, K=1.0)
        r = simulate(A, B, C, Cx, w0=[0.1, 0, 0, 0], t_end=16.0, method="euler", dt=1e-3, window_periods=5)
        cells.append(Cell(f"cell-{name}", name, "x", _printed(r.amplitude_x)))
        scen[name] = _scenario(loop, name, T=str(tau), K="1")
    res = explain(cells, scen, Space(**SMALL, variants=False), claim_ids=["cell-a"], limit=200)["cell-a"]
    h = res["hypotheses"][_first(res, lambda h: h["changes"] == [
        "integrator: euler, dt = 0.001, relay held over the step"])]
    assert h["reproduces"] == ["cell-a", "cell-b"]


def test_dropping_the_equivalent_control_leaves_the_actuator_input_free_of_the_manifold_states():
    loop = _dynamic()
    var = loop_variants(loop)
    A0 = loop.A
    A1 = var["equivalent control dropped"][0]
    last = loop.states.index(loop.states[-1])
    cols = [loop.states.index(sp.Symbol("z", real=True)), loop.states.index(sp.Symbol("x", real=True))]
    assert any(A0[last, c] != 0 for c in cols)
    assert all(sp.cancel(A1[last, c]) == 0 for c in cols)
    A2 = var["equivalent control sign flipped"][0]
    assert all(sp.cancel(A2[last, c] + A0[last, c]) == 0 for c in cols)
    assert set(loop_variants(_third_order_static())) == {"stated"}  # u_eq = 0: no variant


def test_a_cell_that_is_not_declared_is_an_error():
    loop = _third_order_static()
    with pytest.raises(DsmError, match="not a numeric cell"):
        explain([Cell("c", "a", "x", "0.1")], {"a": _scenario(loop, T="0.02", K="1")}, Space(**SMALL),
                claim_ids=["nope"])


def test_a_value_from_a_declared_actuator_variant_is_traced_back_to_that_variant():
    loop = _third_order_static()
    other = compose(integrator_plant(), actuator_from_tf(sp.Integer(1), (T * s + 1) ** 2 * (2 * T * s + 1), s=s),
                    StaticManifold(), ReachingLaw(K))
    assert other.states == loop.states  # a variant keeps the state vector
    v, _ = _exact_peak(other, np.array([1.0, 0, 0, 0]), T=0.02, K=1.0)
    printed = _printed(v)
    sc = Scenario("a", loop, {"T": "0.02", "K": "1"}, {"x": 0.1},
                  variants={"actuator 1/((T s + 1)^2 (2 T s + 1))": (other.A, other.B, other.C, other.C_x)})
    res = explain([Cell("c", "a", "x", printed)], {"a": sc}, Space(**SMALL))["c"]
    assert res["hypotheses"][0]["changes"] == ["model: actuator 1/((T s + 1)^2 (2 T s + 1))"]
    assert res["hypotheses"][0]["model"] == "actuator 1/((T s + 1)^2 (2 T s + 1))"
