"""Benchmark of the numeric layer (prints ratios against baselines measured in the same run).

The loop is the first paper's dynamic-manifold loop, read from its model file
``examples/paper_dsm.toml`` (``--set tau=...`` for the family).

1. ``limit_cycle`` over 200 points of the paper's DSM family (tau from 0.005 to 0.2, the other
   values the file's): time per point after the first, against one 5x5 matrix
   exponential (the unit of work of the numeric layer).
2. ``simulate`` (event-driven, exact between switches) over 10 s of the tau = 0.01 DSM loop,
   against ``scipy.integrate.solve_ivp`` (DOP853, rtol 1e-10, atol 1e-14, a terminal event per
   switch) on the same loop from the same state; both started on the exact orbit, so the
   error of each against the exact orbit is what the integration adds.
3. The same 10 s from the paper's initial state (z0 = x0 = 0.1, actuator at rest).

Times are CPU times of this process (``time.process_time``), which a loaded machine does not
inflate; wall-clock times are printed beside them with the load average.

Run: ``.venv/bin/python bench/bench_numeric.py``.
"""

from __future__ import annotations

import math
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

from dsm_symbolic.analysis.orbits.orbit import limit_cycle
from dsm_symbolic.analysis.orbits.simulation import simulate  # noqa: E402
from dsm_symbolic.analysis.analyze import numeric_matrices  # noqa: E402
from dsm_symbolic.commands.simulate import initial_state  # noqa: E402
from dsm_symbolic.reading.modelfile.read import load_model  # noqa: E402
from dsm_symbolic.analysis.orbits._linear import as_loop, expm_small  # noqa: E402


#: the first paper's dynamic-manifold loop, as a model file
DSM_FILE = Path(__file__).resolve().parents[1] / "examples" / "paper_dsm.toml"


def paper_loop(**values):
    """``(A, B, C, C_x)`` of ``examples/paper_dsm.toml`` at its values, ``values`` (decimal text)
    replacing some, as ``dsm cycle examples/paper_dsm.toml --set NAME=VALUE`` reads it."""
    return numeric_matrices(load_model(DSM_FILE, overrides={k: str(v) for k, v in values.items()} or None))


def paper_initial_state(x0):
    """``dsm simulate``'s start ``--x0 x0`` of that loop (``z0 = x0``, actuator at rest)."""
    return initial_state(load_model(DSM_FILE), x0)


def _best(fn, repeat=5, number=20):
    best = math.inf
    for _ in range(repeat):
        t0 = time.process_time()
        for _ in range(number):
            fn()
        best = min(best, (time.process_time() - t0) / number)
    return best


class _Clock:
    """CPU and wall time of a block."""

    def __enter__(self):
        self.c0, self.w0 = time.process_time(), time.perf_counter()
        return self

    def __exit__(self, *exc):
        self.cpu = time.process_time() - self.c0
        self.wall = time.perf_counter() - self.w0


def bench_limit_cycle(points=200):
    taus = np.linspace(0.005, 0.2, points)
    loops = [paper_loop(tau=float(t)) for t in taus]
    M = as_loop(*loops[0][:3]).augmented(1.0) * 0.02
    t_expm = _best(lambda: expm_small(M))
    limit_cycle(*loops[0])  # first call (imports, caches)
    with _Clock() as clk:
        for A, B, C, Cx in loops:
            limit_cycle(A, B, C, Cx)
    per = clk.cpu / points
    print(f"limit_cycle, {points} points tau in [0.005, 0.2]: {per * 1e3:.2f} ms/point CPU "
          f"(wall {clk.wall / points * 1e3:.2f} ms, load {os.getloadavg()[0]:.1f}) = {per / t_expm:.0f}x one "
          f"5x5 matrix exponential (expm_small, {t_expm * 1e6:.0f} us CPU); target < 5 ms/point: {'met' if per < 5e-3 else 'NOT met'}")
    return per


def _solve_ivp_relay(A, B, C, w0, t_end):
    """The relay loop with solve_ivp: one call per switch, terminal event on sigma = 0."""
    a, b, c = A, B.reshape(-1), C.reshape(-1)
    t, w = 0.0, np.array(w0, dtype=float)
    s0 = c @ w
    u = 1.0 if s0 > 0 else (-1.0 if s0 < 0 else 1.0)
    switch_t, switch_w = [], []
    while t < t_end:
        def ev(tt, y):
            return c @ y
        ev.terminal, ev.direction = True, -u
        sol = solve_ivp(lambda tt, y: a @ y + b * u, (t, t_end), w, events=ev, method="DOP853",
                        rtol=1e-10, atol=1e-14, first_step=None)
        if not sol.t_events[0].size:
            break
        t, w = float(sol.t_events[0][0]), sol.y_events[0][0]
        if t - (switch_t[-1] if switch_t else 0.0) < 1e-12:
            # the event fires again at the start of a segment: nudge past it
            w = sol.y[:, -1]
        switch_t.append(t)
        switch_w.append(w)
        u = -u
    return np.array(switch_t), np.array(switch_w)


def bench_simulation(t_end=10.0):
    A, B, C, Cx = paper_loop(tau=0.01)
    lc = limit_cycle(A, B, C, Cx)
    w0 = lc.initial_state
    # warm-up
    simulate(A, B, C, Cx, w0=w0, t_end=0.1)
    with _Clock() as c1:
        sim = simulate(A, B, C, Cx, w0=w0, t_end=t_end)
    t_event = c1.cpu
    with _Clock() as c2:
        st, sw = _solve_ivp_relay(A, B, C, w0, t_end)
    t_ivp = c2.cpu

    def errors(times, states):
        k = np.arange(1, len(times) + 1)
        e_t = float(np.max(np.abs(times - k * lc.half_period)) / lc.half_period)
        sign = np.where(k % 2 == 1, -1.0, 1.0)[:, None]  # w(kT) = (-1)^k w0
        e_w = float(np.max(np.abs(states - sign * w0)) / np.max(np.abs(w0)))
        return e_t, e_w

    e_ev = errors(sim.switch_times, sim.switch_states)
    e_iv = errors(st, sw)
    print(f"simulate, 10 s of the tau=0.01 DSM loop from the exact orbit ({len(sim.switch_times)} switches):")
    print(f"  event-driven {t_event:.3f} s CPU (wall {c1.wall:.3f} s); solve_ivp with events {t_ivp:.3f} s CPU; "
          f"solve_ivp / event = {t_ivp / t_event:.1f}; target < 1 s: {'met' if t_event < 1 else 'NOT met'}")
    print(f"  error against the exact orbit (switch times / half period, switch states / |w0|): "
          f"event {e_ev[0]:.1e} / {e_ev[1]:.1e}; solve_ivp {e_iv[0]:.1e} / {e_iv[1]:.1e}")
    w_paper = paper_initial_state(0.1)
    with _Clock() as c3:
        sim2 = simulate(A, B, C, Cx, w0=w_paper, t_end=t_end)
    t_p = c3.cpu
    with _Clock() as c4:
        _solve_ivp_relay(A, B, C, w_paper, t_end)
    t_pi = c4.cpu
    print(f"  from the paper's initial state: event-driven {t_p:.3f} s ({len(sim2.switch_times)} switches), "
          f"solve_ivp {t_pi:.3f} s, ratio {t_pi / t_p:.1f}; sigma peak vs exact orbit "
          f"{abs(sim2.amplitude_sigma / lc.amplitude_sigma - 1):.1e} (x still carries the e^(-0.4 t) offset)")
    for dt in (1e-3, 1e-4, 1e-5):
        with _Clock() as c5:
            r = simulate(A, B, C, Cx, w0=w0, t_end=t_end, method="euler", dt=dt)
        t_e = c5.cpu
        print(f"  euler dt={dt:g}: {t_e / t_event:.2f}x the event-driven time, sigma peak "
              f"{r.amplitude_sigma / lc.amplitude_sigma - 1:+.2%} against the exact orbit")


def bench_table():
    from dsm_symbolic.outputs.paper import of_claims
    from dsm_symbolic.outputs.paper_table import compute
    from dsm_symbolic.reading.claimsfile.paper import for_paper

    with _Clock() as c:
        compute(of_claims(for_paper(Path(__file__).resolve().parents[1] / "proofs" / "paper" / "paper.tex")), explain=True)
    A, B, C, Cx = paper_loop(tau=0.01)
    with _Clock() as c0:
        simulate(A, B, C, Cx, w0=paper_initial_state(0.1), t_end=10.0)
    print(f"dsm table --explain (Table I with the explanation search): {c.cpu:.2f} s CPU (wall {c.wall:.2f} s) "
          f"= {c.cpu / c0.cpu:.1f}x a 10 s event-driven run of the tau=0.01 DSM loop")


if __name__ == "__main__":
    bench_limit_cycle()
    bench_simulation()
    bench_table()
