"""Benchmark of ``dsm explain`` (prints ratios against baselines measured in the same run).

1. Fixed-step runs, relay held over the step: 8 hypotheses (Euler and RK4, dt = 1e-4 .. 1e-3)
   of the tau = 0.01 DSM loop of the first paper over 10 s from its exact orbit, in the compiled kernel
   (``fixedstep.run_held``, all hypotheses in one call) against the project's block-power NumPy
   simulation (``simulate(method=...)``, one call per hypothesis) on the same runs.
2. The same hypotheses over 2 s against a NumPy loop vectorised over the hypotheses (one
   array operation per step for all of them).
3. The whole Table I search (``explain`` of the six refuted Sim cells, all four scenarios
   evaluated for ``reproduces``), against the time its fixed-step steps would take at the
   per-step cost of baseline 1.  The kernel times are the best of 5 calls.

CPU times (``time.process_time``: all threads of this process) and wall-clock times are
printed with the load average: the machine may be shared.  The first call compiles the kernels
(or loads them from Numba's cache); it is timed apart.

Run: ``.venv/bin/python bench/bench_explain.py``.
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402


class _Clock:
    def __enter__(self):
        self.c0, self.w0 = time.process_time(), time.perf_counter()
        return self

    def __exit__(self, *exc):
        self.cpu = time.process_time() - self.c0
        self.wall = time.perf_counter() - self.w0


def _best(fn, repeat=5):
    """The fastest of ``repeat`` timed calls (CPU), with its wall time."""
    best = None
    for _ in range(repeat):
        with _Clock() as c:
            fn()
        if best is None or c.cpu < best.cpu:
            best = c
    return best


def _load():
    try:
        return "load average %.1f %.1f %.1f" % os.getloadavg()
    except OSError:
        return "load average n/a"


def main():
    from fractions import Fraction

    from dsm_symbolic.analysis.orbits.fixedstep import held_step_matrices, run_held
    from dsm_symbolic.analysis.orbits.orbit import limit_cycle
    from dsm_symbolic.analysis.orbits.simulation import simulate
    from dsm_symbolic.commands.explain import paper_setups
    from dsm_symbolic.reading.claimsfile.paper import for_paper

    first = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "proofs", "paper", "paper.tex")
    (cells, scenarios, space), = paper_setups(for_paper(first))  # Table I's Sim cells, from the claims file
    sc = scenarios["dsm-0.01"]
    A, B, C, Cx = sc.loop.numeric(**{k: float(Fraction(v)) for k, v in sc.parameters.items()})
    B, C, Cx = B.reshape(-1), C.reshape(-1), Cx.reshape(-1)
    lc = limit_cycle(A, B, C, Cx)
    w0 = lc.initial_state  # on the exact orbit: every window of a run sees the same steady oscillation
    hyps = [(m, dt) for m in ("euler", "rk4") for dt in (1e-4, 2e-4, 5e-4, 1e-3)]
    t_end = 10.0
    R = np.vstack([C, Cx, np.eye(len(w0))])

    def kernel(t):
        return run_held([dict(A=A, B=B, C=C, R=R, w0=w0, method=m, dt=dt) for m, dt in hyps],
                        mark_times=[[t]] * len(hyps), periods=[[5]] * len(hyps),
                        expected_period=[lc.period] * len(hyps))

    with _Clock() as first:
        kernel(0.01)
    print(f"first call (compile or load the cached kernel): {first.wall:.2f} s wall")
    steps = sum(int(round(t_end / dt)) for _, dt in hyps)

    # 1. compiled kernel vs block-power NumPy, one call per hypothesis
    with _Clock() as base:
        ref = [simulate(A, B, C, Cx, w0=w0, t_end=t_end, method=m, dt=dt, window_periods=5, fundamentals=False)
               for m, dt in hyps]
    k = _best(lambda: kernel(t_end))
    out, _, _ = kernel(t_end)
    worst = max(abs(out[i, 0, 0, 0] / r.amplitude_sigma - 1) for i, r in enumerate(ref))
    print(f"1. {len(hyps)} fixed-step runs, {steps} steps: block-power NumPy {base.cpu:.2f} s CPU "
          f"({base.wall:.2f} s wall), kernel {k.cpu:.3f} s CPU ({k.wall:.3f} s wall): "
          f"{base.cpu / k.cpu:.1f}x CPU, {base.wall / k.wall:.1f}x wall; peaks agree to {worst:.1e}")

    # 2. NumPy vectorised over the hypotheses, one array step at a time
    t_short = 2.0
    H = len(hyps)
    Phi = np.empty((H, len(w0), len(w0)))
    Gam = np.empty((H, len(w0)))
    for i, (m, dt) in enumerate(hyps):
        Phi[i], Gam[i] = held_step_matrices(A, B, dt, m)
    nsteps = np.array([int(round(t_short / dt)) for _, dt in hyps])
    with _Clock() as vec:
        W = np.tile(w0, (H, 1))
        peak = np.zeros(H)
        for k_ in range(1, int(nsteps.max()) + 1):
            u = np.sign(W @ C)
            Wn = np.einsum("hij,hj->hi", Phi, W) + Gam * u[:, None]
            live = k_ <= nsteps
            W[live] = Wn[live]
            peak = np.maximum(peak, np.abs(W @ C) * live)
    k2 = _best(lambda: kernel(t_short))
    print(f"2. the same over {t_short} s: NumPy vectorised over hypotheses {vec.cpu:.2f} s CPU ({vec.wall:.2f} s wall), "
          f"kernel {k2.cpu:.4f} s CPU: {vec.cpu / max(k2.cpu, 1e-9):.0f}x CPU, {vec.wall / max(k2.wall, 1e-9):.0f}x wall")

    # 3. the whole Table I search
    from dsm_symbolic.analysis.orbits.explain import _explain_cell, evaluate_all
    six = ["table1:ssm-0.01:sigma-sim", "table1:ssm-0.01:x-sim", "table1:ssm-0.1:sigma-sim",
           "table1:ssm-0.1:x-sim", "table1:dsm-0.01:sigma-sim", "table1:dsm-0.1:x-sim"]
    with _Clock() as whole:
        ev = evaluate_all(cells, scenarios, space)
        by_id = {c.claim_id: c for c in cells}
        res = {cid: _explain_cell(by_id[cid], cells, ev, space, 10) for cid in six}
    n_steps = sum(int(round(r["numeric"]["t_steady"] / r["solver"][2]))
                  for runs, *_ in ev.values() for r in runs.values()
                  if r["solver"] is not None and r["solver"][0] == "held")
    n_runs = sum(len(runs) for runs, *_ in ev.values())
    est = n_steps * base.cpu / steps
    print(f"3. Table I search: {n_runs} runs ({n_steps:.3g} fixed steps), "
          f"{sum(r['searched'] for r in res.values())} hypotheses ranked: {whole.cpu:.1f} s CPU, {whole.wall:.1f} s wall; "
          f"its fixed steps at the block-power cost of 1 would take {est:.0f} s CPU: {est / whole.cpu:.1f}x")
    print(_load())


if __name__ == "__main__":
    main()
