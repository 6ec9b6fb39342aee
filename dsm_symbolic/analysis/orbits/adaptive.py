"""Adaptive Dormand-Prince 5(4) runs of relay loops (the ``ode45`` / ``solve_ivp`` default).

Two ways a variable-step solver meets the relay of ``w' = A w + B sign(C w)``:

``switches="stage"``
    The right-hand side evaluates ``sign(C w)`` at every stage, as an ODE function handed to
    ``ode45`` does.  A step that straddles a switch has a large error estimate and is rejected
    until it is short enough; nothing locates the switch.
``switches="located"``
    The relay output is held over each step (a mode of the hybrid system); when an accepted
    step ends on the other side of ``sigma = 0``, the crossing is located by the Illinois
    method on ``theta -> C w(theta)`` (``w(theta)`` a Dormand-Prince step of length ``theta``
    from the step's start, smooth in ``theta``) and the step is cut there, as a solver with
    zero-crossing detection does.

Step-size control as in SciPy's ``RK45``: the error estimate ``h sum_i e_i k_i`` (``e`` the
difference of the 5th- and 4th-order weights) in the RMS norm scaled by
``atol + rtol max(|w|, |w_new|)``; accept when the norm is at most 1; new step
``h min(10, max(0.2, 0.9 err^(-1/5)))`` (at most 1 after a rejection).  First step by the
heuristic of Hairer, Norsett and Wanner (*Solving ODEs I*, II.4), as SciPy's
``select_initial_step``.

The accepted points are the samples the measures of :mod:`.fixedstep` are taken over (with the
rectangle weights of the uneven steps).
"""

from __future__ import annotations

import math

import numpy as np

from ...errors import NumericError
from .fixedstep import aggregate, close_period, empty_result, njit, packed_common, prange

SWITCHES = ("stage", "located")

# Dormand-Prince 5(4) tableau (Dormand & Prince 1980; Hairer-Norsett-Wanner Table II.5.2)
_A = np.array([
    [0, 0, 0, 0, 0, 0],
    [1 / 5, 0, 0, 0, 0, 0],
    [3 / 40, 9 / 40, 0, 0, 0, 0],
    [44 / 45, -56 / 15, 32 / 9, 0, 0, 0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0, 0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0],
])
_B = np.array([35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84])
_E = np.array([71 / 57600, 0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40])


@njit(cache=True)
def _rhs(A, B, C, w, u, stage, out):
    """``A w + B v`` with ``v = sign(C w)`` (``stage``) or the held ``u``."""
    n = w.shape[0]
    v = u
    if stage:
        s = 0.0
        for j in range(n):
            s += C[j] * w[j]
        v = 1.0 if s > 0 else (-1.0 if s < 0 else 0.0)
    for i in range(n):
        acc = B[i] * v
        for j in range(n):
            acc += A[i, j] * w[j]
        out[i] = acc


@njit(cache=True)
def _dp_step(A, B, C, w, u, stage, h, K, wn, tmp, TA, TB, TE):
    """One Dormand-Prince step of length ``h``: ``wn`` the 5th-order result, ``K`` the seven
    stages (``K[6] = f(wn)``, used by the error estimate)."""
    n = w.shape[0]
    _rhs(A, B, C, w, u, stage, K[0])
    for s in range(1, 6):
        for i in range(n):
            acc = w[i]
            for j in range(s):
                acc += h * TA[s, j] * K[j, i]
            tmp[i] = acc
        _rhs(A, B, C, tmp, u, stage, K[s])
    for i in range(n):
        acc = w[i]
        for j in range(6):
            acc += h * TB[j] * K[j, i]
        wn[i] = acc
    _rhs(A, B, C, wn, u, stage, K[6])


@njit(cache=True)
def _err_norm(w, wn, K, h, rtol, atol, TE):
    n = w.shape[0]
    tot = 0.0
    for i in range(n):
        e = 0.0
        for j in range(7):
            e += TE[j] * K[j, i]
        sc = atol + rtol * max(abs(w[i]), abs(wn[i]))
        tot += (h * e / sc) ** 2
    return math.sqrt(tot / n)


@njit(cache=True)
def _first_step(A, B, C, w, u, stage, rtol, atol, f0, tmp, wn):
    """The first step size (Hairer-Norsett-Wanner II.4, as SciPy's ``select_initial_step``)."""
    n = w.shape[0]
    _rhs(A, B, C, w, u, stage, f0)
    d0 = 0.0
    d1 = 0.0
    for i in range(n):
        sc = atol + rtol * abs(w[i])
        d0 += (w[i] / sc) ** 2
        d1 += (f0[i] / sc) ** 2
    d0 = math.sqrt(d0 / n)
    d1 = math.sqrt(d1 / n)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    for i in range(n):
        tmp[i] = w[i] + h0 * f0[i]
    _rhs(A, B, C, tmp, u, stage, wn)
    d2 = 0.0
    for i in range(n):
        sc = atol + rtol * abs(w[i])
        d2 += ((wn[i] - f0[i]) / sc) ** 2
    d2 = math.sqrt(d2 / n) / h0
    mx = max(d1, d2)
    h1 = max(1e-6, h0 * 1e-3) if mx <= 1e-15 else (0.01 / mx) ** 0.2
    return min(100 * h0, h1)


@njit(cache=True)
def _locate_switch(A, B, C, w, u, stage, hh, sg, t, K, wn, tmp, TA, TB, TE):
    """The step length in ``(0, hh)`` at which ``C w`` crosses 0 (Illinois on ``theta``, ``sg``
    the value of ``C w`` after the full step); ``wn``, ``K`` are left at that step."""
    n = w.shape[0]
    s_lo = 0.0
    for j in range(n):
        s_lo += C[j] * w[j]
    lo, flo, hi, fhi = 0.0, s_lo * u, hh, sg * u
    side = 0
    th = hh
    for _ in range(60):
        th = hi - fhi * (hi - lo) / (fhi - flo) if fhi != flo else 0.5 * (lo + hi)
        if not (lo < th < hi):
            th = 0.5 * (lo + hi)
        _dp_step(A, B, C, w, u, stage, th, K, wn, tmp, TA, TB, TE)
        ft = 0.0
        for j in range(n):
            ft += C[j] * wn[j]
        ft *= u
        if ft > 0:
            lo, flo = th, ft
            if side == 1:
                fhi *= 0.5
            side = 1
        else:
            hi, fhi = th, ft
            if side == -1:
                flo *= 0.5
            side = -1
        if hi - lo <= 1e-13 * (1.0 + t):
            break
    _dp_step(A, B, C, w, u, stage, hi, K, wn, tmp, TA, TB, TE)
    return hi


@njit(cache=True)
def _record_sample(bt, by, ring, rec, N, count, P, cap, t, Rh, w, rising):
    """The period bookkeeping after an accepted step ending at ``t`` (``rising``: the relay
    switched to +1): a completed period goes into ``ring``, the sample into ``bt``/``by``.
    Returns the new ``N`` and ``count``, and whether the period overflowed ``cap`` samples."""
    n = w.shape[0]
    m = Rh.shape[0]
    overflow = False
    if rising:
        if N > 0:
            close_period(bt, by, N, t, rec)
            ring[count % P] = rec
            count += 1
        N = 0
    if N >= 0:
        if N >= cap:
            N = -1
            overflow = True
        else:
            bt[N] = t
            for s in range(m):
                acc = 0.0
                for j in range(n):
                    acc += Rh[s, j] * w[j]
                by[N, s] = acc
            N += 1
    return N, count, overflow


@njit(cache=True)
def _dp_run(A, B, C, Rh, w, stage, rtol, atol, max_steps, marks_h, mark_p_h, P, cap, out_h, nper_h, TA, TB, TE):
    """One run of the kernel: its accepted steps, periods and marks; returns its status."""
    n = A.shape[0]
    m = Rh.shape[0]
    status = 0
    wn = np.empty(n)
    tmp = np.empty(n)
    K = np.empty((7, n))
    f0 = np.empty(n)
    bt = np.empty(cap + 1)
    by = np.empty((cap + 1, m))
    ring = np.zeros((P, m, 6))
    rec = np.empty((m, 6))
    count = 0
    N = -1
    s0 = 0.0
    for j in range(n):
        s0 += C[j] * w[j]
    u = 1.0 if s0 > 0 else -1.0
    hs = _first_step(A, B, C, w, u, stage, rtol, atol, f0, tmp, wn)
    t = 0.0
    jm = 0
    nm = marks_h.shape[0]
    t_end = marks_h.max()
    steps = 0
    rejected = False
    while t < t_end:
        steps += 1
        if steps > max_steps:
            status = 3  # step budget exhausted
            break
        hh = min(hs, t_end - t)
        _dp_step(A, B, C, w, u, stage, hh, K, wn, tmp, TA, TB, TE)
        err = _err_norm(w, wn, K, hh, rtol, atol, TE)
        if not math.isfinite(err):
            status = 1
            break
        if err > 1.0:
            hs = hh * max(0.2, 0.9 * err ** -0.2)
            rejected = True
            if hs < 1e-14 * (1.0 + t):
                status = 4  # step size underflow
                break
            continue
        fac = 10.0 if err == 0 else min(10.0, 0.9 * err ** -0.2)
        if rejected:
            fac = min(1.0, fac)
        rejected = False
        sg = 0.0
        for j in range(n):
            sg += C[j] * wn[j]
        un = u
        if not stage:
            if sg * u < 0:  # locate the crossing: Illinois on theta in (0, hh)
                hh = _locate_switch(A, B, C, w, u, stage, hh, sg, t, K, wn, tmp, TA, TB, TE)
                un = -u
        else:
            un = 1.0 if sg > 0 else (-1.0 if sg < 0 else 0.0)
        t += hh
        for i in range(n):
            w[i] = wn[i]
        hs = hh * fac if hh >= hs * 0.999 else hs
        N, count, overflow = _record_sample(bt, by, ring, rec, N, count, P, cap, t, Rh, w,
                                            un == 1.0 and u != 1.0)
        if overflow:
            status = 2
        u = un
        while jm < nm and marks_h[jm] <= t * (1 + 1e-12):
            aggregate(ring, count, P, mark_p_h[jm], out_h[jm])
            nper_h[jm] = min(count, P, mark_p_h[jm])
            jm += 1
    return status


@njit(parallel=True, cache=True)
def _dp_kernel(As, Bs, Cs, R, W0, stage_mode, rtols, atols, max_steps, marks, mark_p, P, cap,
               out, nper, status, TA, TB, TE):
    H = As.shape[0]
    for h_ in prange(H):
        st = _dp_run(As[h_], Bs[h_], Cs[h_], R[h_], W0[h_].copy(), stage_mode[h_] == 1, rtols[h_], atols[h_],
                     max_steps, marks[h_], mark_p[h_], P, cap, out[h_], nper[h_], TA, TB, TE)
        if st != 0:
            status[h_] = st


def run_adaptive(systems, *, mark_times, periods, max_points_per_period=200_000, max_steps=20_000_000):
    """Dormand-Prince runs of many loops (module docstring); the same arguments and results
    as :func:`.fixedstep.run_held`, with ``switches`` (:data:`SWITCHES`), ``rtol`` and ``atol``
    in each system instead of ``method`` and ``dt``.  ``status`` 3: more than ``max_steps``
    steps; 4: the step size fell below ``1e-14 (1 + t)``."""
    if not systems:
        return empty_result()
    H, n, nm, Cs, R, W0, P, out, nper, status = packed_common(systems, mark_times, periods)
    As = np.empty((H, n, n))
    Bs = np.empty((H, n))
    mode = np.empty(H, dtype=np.int64)
    rt = np.empty(H)
    at = np.empty(H)
    marks = np.full((H, nm), -1.0)
    mark_p = np.ones((H, nm), dtype=np.int64)
    for h, sy in enumerate(systems):
        if sy["switches"] not in SWITCHES:
            raise NumericError(f"switches={sy['switches']!r} must be one of {', '.join(SWITCHES)}")
        if not (float(sy["rtol"]) > 0 and float(sy["atol"]) > 0):
            raise NumericError(f"rtol={sy['rtol']!r}, atol={sy['atol']!r} must be positive")
        As[h] = np.asarray(sy["A"], dtype=float)
        Bs[h] = np.asarray(sy["B"], dtype=float).reshape(-1)
        mode[h] = 1 if sy["switches"] == "stage" else 0
        rt[h], at[h] = float(sy["rtol"]), float(sy["atol"])
        marks[h, :len(mark_times[h])] = mark_times[h]
        mark_p[h, :len(mark_times[h])] = [int(p) for p in periods[h]]
    _dp_kernel(As, Bs, Cs, R, W0, mode, rt, at, int(max_steps), marks, mark_p, P,
               int(max_points_per_period), out, nper, status, _A, _B, _E)
    return out, nper, status
