"""Fixed-step simulation of many relay loops at once, in one compiled kernel.

A fixed-step block-diagram simulation of ``w' = A w + B sign(C w)`` evaluates the relay once
per step and holds its output over the step.  With the input held at ``u`` a step of a
one-step method applied to the linear system is ``w+ = Phi w + Gamma u``:

* forward Euler: ``Phi = I + X``, ``Gamma = dt B`` (``X = dt A``);
* Heun (explicit trapezoid): ``k1 = A w + B u``, ``k2 = A (w + dt k1) + B u``,
  ``w+ = w + dt (k1 + k2)/2 = (I + X + X^2/2) w + dt (I + X/2) B u``;
* classical RK4: ``Phi = sum_{k<=4} X^k/k!``, ``Gamma = dt sum_{k<=3} X^k/(k+1)! B``
  (the four stages of a linear system with a constant input, multiplied out).

The sign decision couples every step to the previous one, so a run is a sequential loop.
Vectorising it over hypotheses with NumPy costs tens of microseconds of interpreter overhead
per step (several million steps per run at ``dt = 1e-5``); the loop is therefore compiled with
Numba (``numba.njit``; ``prange`` runs the hypotheses on the available cores).  Numba is a
long-maintained LLVM compiler for NumPy code, installed as an ordinary wheel; its cache
(``cache=True``) keeps the compiled kernel between runs.

Measures.  A period runs from one rise of the relay output to ``+1`` to the next.  For each
signal (a row ``r``: ``y = r . w``) and each period with samples ``y_i`` at ``t_i`` and weights
``dt_i = t_{i+1} - t_i`` (left rectangle rule; the plain mean for a fixed step) the kernel keeps
``max y``, ``min y``, the mean square ``(1/T) sum y_i^2 dt_i`` and the first harmonic
``|(2/T) sum y_i e^{-i w (t_i - t_a)} dt_i|`` with ``w = 2 pi/T``.  At each requested time
(a *mark*) the last ``P`` complete periods are combined (only the stretch before a mark is
recorded: outside it a step costs the state update and the sign alone): peak ``max(|max|, |min|)``, half the
peak-to-peak value, ``sqrt(2 x mean square)`` (the amplitude of a sine with that RMS) and the mean
first harmonic.
"""

from __future__ import annotations

import math

import numpy as np

from ...errors import NumericError
from .searchspace import METHODS

try:  # a compiled kernel when Numba is there; the same code in Python otherwise (slow)
    from numba import njit, prange
    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - numba is a declared dependency
    HAVE_NUMBA = False
    prange = range

    def njit(*args, **kwargs):
        if args and callable(args[0]):
            return args[0]
        return lambda f: f

#: longest period buffer of one run (samples; 5 signals -> 80 MB)
MAX_PERIOD_SAMPLES = 2_000_000


def held_step_matrices(A, B, dt, method):
    """``(Phi, Gamma)`` of one step of ``method`` with the input held (module docstring)."""
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float).reshape(-1)
    n = A.shape[0]
    X = dt * A
    eye = np.eye(n)
    if method == "euler":
        return eye + X, dt * B
    if method == "heun":
        return eye + X + X @ X / 2, dt * ((eye + X / 2) @ B)
    if method == "rk4":
        X2 = X @ X
        X3 = X2 @ X
        Phi = eye + X + X2 / 2 + X3 / 6 + X3 @ X / 24
        return Phi, dt * ((eye + X / 2 + X2 / 6 + X3 / 24) @ B)
    raise NumericError(f"method={method!r} must be one of {', '.join(METHODS)}")


# --------------------------------------------------------------------------- kernel pieces


@njit(cache=True)
def close_period(bt, by, N, t_close, rec):
    """Statistics of one period (``N`` samples ``by[:N]`` at ``bt[:N]``, closed at ``t_close``)
    into ``rec[s] = (max, min, mean square, first harmonic, period, scratch)``."""
    T = t_close - bt[0]
    m = by.shape[1]
    for s in range(m):
        rec[s, 0] = -1e300
        rec[s, 1] = 1e300
        rec[s, 2] = 0.0
        rec[s, 3] = 0.0
        rec[s, 5] = 0.0
    for i in range(N):
        w = (bt[i + 1] if i + 1 < N else t_close) - bt[i]
        ph = 2.0 * math.pi * (bt[i] - bt[0]) / T
        cw = math.cos(ph) * w
        sw = math.sin(ph) * w
        for s in range(m):
            y = by[i, s]
            if y > rec[s, 0]:
                rec[s, 0] = y
            if y < rec[s, 1]:
                rec[s, 1] = y
            rec[s, 2] += y * y * w
            rec[s, 3] += y * cw
            rec[s, 5] += y * sw
    for s in range(m):
        rec[s, 2] = rec[s, 2] / T
        rec[s, 3] = 2.0 * math.sqrt(rec[s, 3] ** 2 + rec[s, 5] ** 2) / T
        rec[s, 4] = T


@njit(cache=True)
def aggregate(ring, count, P, want, out_row):
    """Combine the last ``min(count, want)`` periods of ``ring`` (a ring buffer of ``P``) into
    ``out_row[s, :]`` = (peak, half peak-to-peak, rms sqrt 2, first harmonic, period);
    ``count = 0`` gives NaN."""
    k = min(count, P, want)
    m = out_row.shape[0]
    for s in range(m):
        if k == 0:
            for j in range(5):
                out_row[s, j] = np.nan
            continue
        mx = -1e300
        mn = 1e300
        sq = 0.0
        fu = 0.0
        per = 0.0
        for q in range(k):
            r = ring[(count - 1 - q) % P]
            mx = max(mx, r[s, 0])
            mn = min(mn, r[s, 1])
            sq += r[s, 2]
            fu += r[s, 3]
            per += r[s, 4]
        out_row[s, 0] = max(abs(mx), abs(mn))
        out_row[s, 1] = 0.5 * (mx - mn)
        out_row[s, 2] = math.sqrt(2.0 * sq / k)
        out_row[s, 3] = fu / k
        out_row[s, 4] = per / k


@njit(parallel=True, cache=True)
def _held_kernel(Phi, Gam, Csig, R, W0, dts, nsteps, marks, mark_p, rec_from, P, caps, out, nper, status):
    H = Phi.shape[0]
    n = Phi.shape[1]
    m = R.shape[1]
    for h in prange(H):
        w = W0[h].copy()
        wn = np.empty(n)
        cap = caps[h]
        bt = np.empty(cap + 1)
        by = np.empty((cap + 1, m))
        ring = np.zeros((P, m, 6))
        rec = np.empty((m, 6))
        count = 0
        N = -1  # samples in the open period; -1 before the first rise
        s0 = 0.0
        for j in range(n):
            s0 += Csig[h, j] * w[j]
        u = 1.0 if s0 > 0 else (-1.0 if s0 < 0 else 0.0)
        jm = 0
        nm = marks.shape[1]
        dt = dts[h]
        active = False
        for k in range(1, nsteps[h] + 1):
            for i in range(n):
                acc = Gam[h, i] * u
                for j in range(n):
                    acc += Phi[h, i, j] * w[j]
                wn[i] = acc
            for i in range(n):
                w[i] = wn[i]
            sg = 0.0
            for j in range(n):
                sg += Csig[h, j] * w[j]
            if not math.isfinite(sg):
                status[h] = 1  # diverged
                break
            un = 1.0 if sg > 0 else (-1.0 if sg < 0 else 0.0)
            # periods are recorded only where a mark will look at them
            now = jm < nm and k >= rec_from[h, jm]
            if now and not active:
                count = 0
                N = -1
            active = now
            if active and un == 1.0 and u != 1.0:  # a rise: a period closes, the next opens here
                if N > 0:
                    close_period(bt, by, N, k * dt, rec)
                    ring[count % P] = rec
                    count += 1
                N = 0
            if active and N >= 0:
                if N >= cap:  # longer than any period expected: drop it
                    N = -1
                    status[h] = 2
                else:
                    bt[N] = k * dt
                    for s in range(m):
                        acc = 0.0
                        for j in range(n):
                            acc += R[h, s, j] * w[j]
                        by[N, s] = acc
                    N += 1
            u = un
            while jm < nm and marks[h, jm] == k:
                aggregate(ring, count, P, mark_p[h, jm], out[h, jm])
                nper[h, jm] = min(count, P, mark_p[h, jm])
                jm += 1
        while jm < nm and marks[h, jm] >= 0:  # marks after a divergence: no data
            aggregate(ring, 0, P, 1, out[h, jm])
            jm += 1


# --------------------------------------------------------------------------- API


def empty_result():
    """The ``(values, nper, status)`` of a run of no systems."""
    return np.zeros((0, 0, 0, 5)), np.zeros((0, 0), int), np.zeros(0, int)


def packed_common(systems, mark_times, periods):
    """What every kernel of many runs takes alike: ``H, n, nm`` (runs, states, most marks), the
    stacked ``C``, ``R``, ``w0``, the most periods ``P`` and the output arrays ``out, nper,
    status`` (``out`` NaN until a kernel fills it)."""
    H = len(systems)
    n = np.asarray(systems[0]["A"]).shape[0]
    m = np.asarray(systems[0]["R"]).shape[0]
    nm = max(len(t) for t in mark_times)
    Cs = np.empty((H, n))
    R = np.empty((H, m, n))
    W0 = np.empty((H, n))
    for h, sy in enumerate(systems):
        Cs[h] = np.asarray(sy["C"], dtype=float).reshape(-1)
        R[h] = np.asarray(sy["R"], dtype=float)
        W0[h] = np.asarray(sy["w0"], dtype=float).reshape(-1)
    P = int(max(max(p) for p in periods))
    out = np.full((H, nm, m, 5), np.nan)
    nper = np.zeros((H, nm), dtype=np.int64)
    status = np.zeros(H, dtype=np.int64)
    return H, n, nm, Cs, R, W0, P, out, nper, status


def run_held(systems, *, mark_times, periods, expected_period):
    """Run fixed-step simulations (relay held over each step) of many loops in one call.

    Parameters
    ----------
    systems : list of dict
        One per run: ``A, B, C`` (the loop; ``C`` the relay input), ``R`` (rows of the
        signals measured, shape ``(m, n)``, the same ``m`` for all), ``w0``, ``method`` (one of
        :data:`METHODS`), ``dt``.  ``t_end`` (the run length) is the last mark.
    mark_times : list of list of float
        Per run, increasing times at which the last periods are measured (rounded to steps).
    periods : list of list of int
        Per run and mark: how many complete periods before the mark are combined.
    expected_period : list of float
        Per run: a period estimate.  Periods are recorded only from ``2 (P + 1)`` estimated
        periods before each mark (a mark combining ``P``); a stretch between two rises
        longer than eight estimates (or :data:`MAX_PERIOD_SAMPLES`) is dropped (the run then reports ``status`` 2).

    Returns
    -------
    (values, nper, status)
        ``values[h, j, s, q]``: measure ``q`` (:data:`MEASURES`, then the period) of signal
        ``s`` at mark ``j`` of run ``h`` (NaN without a complete period); ``nper[h, j]`` the
        periods it combines; ``status[h]``: 0 ok, 1 diverged, 2 a stretch without a rise dropped.
    """
    if not systems:
        return empty_result()
    H, n, nm, Cs, R, W0, P, out, nper, status = packed_common(systems, mark_times, periods)
    Phi = np.empty((H, n, n))
    Gam = np.empty((H, n))
    dts = np.empty(H)
    nsteps = np.empty(H, dtype=np.int64)
    marks = -np.ones((H, nm), dtype=np.int64)
    mark_p = np.ones((H, nm), dtype=np.int64)
    rec_from = np.zeros((H, nm), dtype=np.int64)
    caps = np.empty(H, dtype=np.int64)
    for h, sy in enumerate(systems):
        dt = float(sy["dt"])
        if not dt > 0:
            raise NumericError(f"dt={dt!r} must be positive")
        Phi[h], Gam[h] = held_step_matrices(sy["A"], sy["B"], dt, sy["method"])
        dts[h] = dt
        ks = [max(1, int(round(t / dt))) for t in mark_times[h]]
        if any(b < a for a, b in zip(ks, ks[1:])):
            raise NumericError(f"mark_times={mark_times[h]!r} must increase")
        marks[h, :len(ks)] = ks
        mark_p[h, :len(ks)] = [int(p) for p in periods[h]]
        # recording starts 2 (P + 1) expected periods before a mark: room for P periods up to
        # twice as long as expected, plus the one cut by the start
        span = [int(2 * (int(p) + 1) * expected_period[h] / dt) for p in periods[h]]
        rec_from[h, :len(ks)] = [max(0, k - sp) for k, sp in zip(ks, span)]
        nsteps[h] = max(ks)
        caps[h] = min(int(8 * expected_period[h] / dt) + 16, MAX_PERIOD_SAMPLES)
    _held_kernel(Phi, Gam, Cs, R, W0, dts, nsteps, marks, mark_p, rec_from, P, caps, out, nper, status)
    return out, nper, status
