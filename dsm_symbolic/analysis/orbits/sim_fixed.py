"""Fixed-step (Euler, RK4) simulation of the relay loop with the relay output held over each
step, advanced in blocks of stacked matrix powers (see :mod:`dsm_symbolic.analysis.orbits.simulation`)."""

from __future__ import annotations

import math

import numpy as np

from ...errors import NumericError


def _step_matrices(loop, dt, method):
    n = loop.n
    X = dt * loop.A
    if method == "euler":
        return np.eye(n) + X, dt * loop.B
    P = np.eye(n)
    Phi = np.eye(n)
    Gsum = np.eye(n)
    fact = 1.0
    for k in range(1, 5):
        P = P @ X
        fact *= k
        Phi = Phi + P / fact
        if k <= 3:
            Gsum = Gsum + P / (fact * (k + 1))
    return Phi, dt * (Gsum @ loop.B)


def _fixed(loop, w0, t_end, dt, method, block=2048, store_from=0.0):
    n = loop.n
    nsteps = int(round(t_end / dt))
    if abs(nsteps * dt - t_end) > 1e-9 * t_end:
        nsteps = int(math.floor(t_end / dt))
    Phi, Gam = _step_matrices(loop, dt, method)
    # stacked powers: w_{k+j} = P[j-1] w_k + S[j-1] u, j = 1..block
    P = np.empty((block, n, n))
    S = np.empty((block, n))
    Pj, Sj = np.eye(n), np.zeros(n)
    with np.errstate(over="ignore", invalid="ignore"):
        for j in range(block):
            Sj = Phi @ Sj + Gam
            Pj = Phi @ Pj
            P[j], S[j] = Pj, Sj
    # an unstable step matrix: keep the powers before the first non-finite one (checked once
    # for the whole stack, not twice per power: the same block, a third of the time)
    finite = np.isfinite(P).all(axis=(1, 2)) & np.isfinite(S).all(axis=1)
    if not finite.all():
        block = max(int(np.argmin(finite)), 1)
    P, S = P[:block], S[:block]
    Rs, cs = P.transpose(0, 2, 1) @ loop.C, S @ loop.C
    Rx, cx = P.transpose(0, 2, 1) @ loop.C_x, S @ loop.C_x
    k0 = min(nsteps, max(0, int(math.ceil(store_from / dt))))  # first stored step
    sig = np.empty(nsteps - k0 + 1)
    xs = np.empty(nsteps - k0 + 1)
    w = w0.copy()
    s0 = float(loop.C @ w0)
    if k0 == 0:
        sig[0], xs[0] = s0, loop.C_x @ w0
    k = 0
    sw_idx = []
    u = float(np.sign(s0))
    u0 = u
    last = block  # steps between the last two switches: sizes the next block
    since = 0
    with np.errstate(over="ignore", invalid="ignore"):
        while k < nsteps:
            m = min(block, nsteps - k, max(64, (5 * last) // 4 - since))
            s_blk = Rs[:m] @ w + cs[:m] * u
            ch = np.nonzero(np.sign(s_blk) != u)[0]
            j = int(ch[0]) + 1 if ch.size else m
            lo = max(k + 1, k0)
            if lo <= k + j:
                a = lo - (k + 1)
                sig[lo - k0:k + j + 1 - k0] = s_blk[a:j]
                xs[lo - k0:k + j + 1 - k0] = Rx[a:j] @ w + cx[a:j] * u
            w = P[j - 1] @ w + S[j - 1] * u
            k += j
            since += j
            if not (math.isfinite(float(w.sum())) and math.isfinite(float(s_blk[j - 1]))):
                raise NumericError(f"{method} simulation with dt={dt!r} diverged at t={k * dt:.6g} (step too large)")
            u_new = float(np.sign(s_blk[j - 1]))
            if u_new != u:
                if u != 0:
                    sw_idx.append(k)
                last, since = max(since, 1), 0
                u = u_new
    times = (k0 + np.arange(nsteps - k0 + 1)) * dt
    return u0, np.array(sw_idx, dtype=int), times, sig, xs, w, k0
