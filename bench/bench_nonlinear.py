"""Benchmark of the super-twisting periodic orbit (prints ratios against baselines of the same run).

The loop of ``examples/super_twisting.toml`` (``k1 = 1.5``, ``k2 = 1.1`` through
``1/(s (0.01 s + 1)^2)``).  The reference is the shooting solver with 6400 steps.

1. :func:`dsm_symbolic.analysis.orbits.shooting.shooting_cycle` with the fewest steps whose frequency
   and amplitude are within 1e-6 (relative) of the reference.
2. The same shooting problem (Newton by ``scipy.optimize.fsolve`` on the state on the section)
   with ``scipy.integrate.solve_ivp`` (DOP853, a terminal event at ``sigma = 0``, dense output
   for the peak) at the loosest tolerance ``rtol = atol/|x|`` in 1e-6 .. 1e-13 that reaches
   the same accuracy.
3. Baseline: ``python -c "import sympy"`` in a child process.

Times are CPU times (``time.process_time``; the child's from ``resource``), which a loaded
machine does not inflate; wall-clock times are printed beside them.

Run: ``.venv/bin/python bench/bench_nonlinear.py``.
"""

from __future__ import annotations

import math
import os
import resource
import subprocess
import sys
import time
import warnings
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from dsm_symbolic.reading.modelfile import read as MF  # noqa: E402
from dsm_symbolic.analysis import analyze as AZ
from dsm_symbolic.analysis.orbits.shooting import shooting_cycle  # noqa: E402

K1, K2 = 1.5, 1.1
TARGET = 1e-6


def _clock(fn):
    c0, w0 = time.process_time(), time.perf_counter()
    out = fn()
    return out, time.process_time() - c0, time.perf_counter() - w0


def _rel(a, b):
    return abs(a - b) / abs(b)


def scipy_orbit(A, B, C, hb, rtol):
    """The symmetric orbit by shooting with solve_ivp and a terminal event at sigma = 0."""
    from scipy.integrate import solve_ivp
    from scipy.optimize import fsolve

    n = A.shape[0]

    def f(t, x):
        w, z = x[:n], x[n]
        sg = C @ w
        return np.append(A @ w + B * (K1 * math.copysign(math.sqrt(abs(sg)), sg) + z), K2)

    def down(t, x):
        return C @ x[:n]

    down.terminal, down.direction = True, -1
    _, _, Vt = np.linalg.svd(np.append(C, 0.0).reshape(1, -1))
    Q = Vt[1:].T
    w, a = hb["frequency"], hb["amplitude"]
    kap = 2 * math.gamma(1.25) / (math.sqrt(math.pi) * math.gamma(1.75))
    N1 = kap * K1 / math.sqrt(a) - 1j * 4 * K2 / (math.pi * a * w)
    W = np.real(np.linalg.solve(1j * w * np.eye(n) - A, B * N1 * (-1j * a)))
    x0 = np.append(W - (C @ W) * C / (C @ C), -K2 * math.pi / w / 2)
    T0 = math.pi / w
    scale = float(np.max(np.abs(x0)))

    def run(c, dense=False):
        x = Q @ c
        # start just after the section (sigma = 0 is itself the event surface)
        sol = solve_ivp(f, (0.0, 3 * T0), x, method="DOP853", rtol=rtol, atol=rtol * scale,
                        events=down, dense_output=dense)
        if not sol.t_events[0].size:
            return None, sol
        return sol.t_events[0][0], sol

    def res(c):
        T, sol = run(c)
        if T is None:
            return np.full(c.size + 1, 1e3)[: c.size]
        xT = sol.y_events[0][0]
        return Q.T @ (xT + Q @ c)

    with warnings.catch_warnings():  # fsolve stalls at loose tolerances: reported as the error
        warnings.simplefilter("ignore", RuntimeWarning)
        c = fsolve(res, Q.T @ x0, xtol=min(1e-6, rtol * 10))
    T, sol = run(c, dense=True)
    ts = np.linspace(0.0, T, 20001)
    sig = C @ sol.sol(ts)[:n]
    i = int(np.argmax(sig))
    # parabola through the three samples around the peak
    y0, y1, y2 = sig[max(i - 1, 0)], sig[i], sig[min(i + 1, len(sig) - 1)]
    d = y0 - 2 * y1 + y2
    peak = y1 - (y2 - y0) ** 2 / (8 * d) if d < 0 else y1
    return math.pi / T, float(peak)


def main():
    m = MF.load_model(Path(__file__).resolve().parents[1] / "examples" / "super_twisting.toml")
    A, B, C, Cx = (np.asarray(M, float) for M in AZ.numeric_matrices(m))
    B, C, Cx = B.ravel(), C.ravel(), Cx.ravel()
    hb = AZ.analyze(m, orbit=False)["hb"]
    ref = shooting_cycle(A, B, C, Cx, kind="super_twisting", k1=K1, k2=K2, hb=hb, steps=3200)
    print(f"reference (shooting, 6400 steps): w = {ref['frequency']:.12g} rad/s, "
          f"a = {ref['amplitude']:.12g}  (error estimate {ref['frequency_error']:.1e}, "
          f"{ref['amplitude_error']:.1e})")

    ours = None
    for steps in (25, 50, 100, 200, 400, 800):
        r, cpu, wall = _clock(lambda: shooting_cycle(A, B, C, Cx, kind="super_twisting", k1=K1,
                                                     k2=K2, hb=hb, steps=steps))
        ew, ea = _rel(r["frequency"], ref["frequency"]), _rel(r["amplitude"], ref["amplitude"])
        print(f"  shooting_cycle steps={steps:4d}+{2 * steps:<4d}: cpu {cpu * 1e3:7.1f} ms "
              f"(wall {wall * 1e3:7.1f}), rel. error w {ew:.1e}, a {ea:.1e}, "
              f"estimate {r['frequency_error'] / r['frequency']:.1e}")
        if ew <= TARGET and ea <= TARGET:
            ours = (steps, cpu, wall)
            break

    theirs = None
    for rtol in (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13):
        (w, a), cpu, wall = _clock(lambda: scipy_orbit(A, B, C, hb[0], rtol))
        ew, ea = _rel(w, ref["frequency"]), _rel(a, ref["amplitude"])
        print(f"  solve_ivp DOP853 rtol={rtol:.0e}: cpu {cpu * 1e3:7.1f} ms (wall {wall * 1e3:7.1f}), "
              f"rel. error w {ew:.1e}, a {ea:.1e}")
        if ew <= TARGET and ea <= TARGET:
            theirs = (rtol, cpu, wall)
            break

    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    w0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", "import sympy"], check=True)
    wall_sympy = time.perf_counter() - w0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu_sympy = (r1.ru_utime + r1.ru_stime) - (r0.ru_utime + r0.ru_stime)

    print(f"baseline: python -c 'import sympy': cpu {cpu_sympy * 1e3:.1f} ms (wall {wall_sympy * 1e3:.1f})")
    print(f"load average: {os.getloadavg()[0]:.2f}")
    if ours is None:
        print("shooting_cycle did not reach 1e-6")
        return 1
    print(f"super-twisting orbit to {TARGET:g}: shooting_cycle ({ours[0]}+{2 * ours[0]} steps) "
          f"cpu {ours[1] * 1e3:.1f} ms = {ours[1] / cpu_sympy:.2f} x 'import sympy'")
    if theirs is None:
        print("solve_ivp did not reach 1e-6 at rtol >= 1e-13")
    else:
        print(f"  solve_ivp with events (rtol {theirs[0]:.0e}) cpu {theirs[1] * 1e3:.1f} ms: "
              f"shooting_cycle is {theirs[1] / ours[1]:.1f} x faster")
    return 0


if __name__ == "__main__":
    sys.exit(main())
