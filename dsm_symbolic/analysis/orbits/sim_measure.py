"""Steady state and amplitudes of a simulated relay loop: antisymmetric switch states, steady
half periods, the measuring window of whole periods, the peaks and the fundamental (see
:mod:`dsm_symbolic.analysis.orbits.simulation` for the definitions)."""

from __future__ import annotations

import math

import numpy as np

from ...errors import NumericError
from ._linear import segment_extrema


def _antisymmetric(w1, w0, rtol):
    """``w1 = -w0`` componentwise within ``rtol`` of each component's size (components that
    are zero at both switches are skipped)."""
    s = np.maximum(np.abs(w1), np.abs(w0))
    big = s > 1e-12 * s.max() if s.size else s
    return bool(np.all(np.abs(w1 + w0)[big] <= rtol * s[big]))


def _steady_index(H, rtol_of):
    """First index ``k`` such that all later successive half periods agree (``H[j]`` vs
    ``H[j-1]`` within ``rtol_of(H[j])``); ``len(H)`` if none."""
    k = len(H)
    for j in range(len(H) - 1, 0, -1):
        if abs(H[j] - H[j - 1]) <= rtol_of(H[j]):
            k = j - 1
        else:
            break
    return k


def _window(switch_times, H, k_steady, window_periods):
    """Indices ``(a, b)`` into ``switch_times`` spanning an even number ``b - a`` of half
    periods (whole periods): the last ``window_periods`` periods, within the steady part if it
    is long enough."""
    n_sw = len(switch_times)
    if n_sw < 5:
        return None
    want = 2 * window_periods
    b = n_sw - 1
    first_ok = k_steady if k_steady < len(H) else 0
    avail = b - max(first_ok, 1)  # skip the first switch (transient from the initial state)
    if avail < 2:
        avail = b - 1
    m = min(want, avail)
    m -= m % 2
    if m < 2:
        return None
    return b - m, b


def _measure_window(res, st, H, k, window_periods):
    """Record on ``res`` whether the run is steady from half period ``k`` on (at least four
    agreeing half periods), the measuring window of :func:`_window` and its period and
    frequency; returns the window's switch indices ``(a, b)``."""
    res.steady = k < len(H) and (len(H) - k) >= 4
    res.steady_from = float(st[k]) if res.steady else None
    a, b = _window(st, H, k if res.steady else len(H), window_periods)
    periods = (b - a) // 2
    res.window = (float(st[a]), float(st[b]))
    res.period = float((st[b] - st[a]) / periods)
    res.frequency = 2 * math.pi / res.period
    return a, b


def _event_measure(res, window_periods, steady_rtol, fundamentals=True):
    loop = res.loop
    st = res.switch_times
    if len(st) < 5:
        res.message = res.message or f"no oscillation: {len(st)} switches in [0, {res.t_stop:.6g}]"
        if res.status == "ok":
            res.status = "no-oscillation"
        return
    H = np.diff(st)
    # steady: successive half periods agree and successive switch states are antisymmetric
    # (w_{j+1} = -w_j, the symmetric orbit; this also catches slow modes such as a decaying
    # offset of x, which change the half periods only weakly)
    ok = np.array([abs(H[j] - H[j - 1]) <= steady_rtol * H[j]
                   and _antisymmetric(res.switch_states[j + 1], res.switch_states[j], steady_rtol)
                   for j in range(1, len(H))], dtype=bool)
    k = len(H)
    for j in range(len(ok) - 1, -1, -1):
        if ok[j]:
            k = j
        else:
            break
    a, b = _measure_window(res, st, H, k, window_periods)
    periods = (b - a) // 2
    smax, smin, xmax, xmin = -math.inf, math.inf, -math.inf, math.inf
    for j in range(a, b):
        (ts1, s1, ts2, s2), (tx1, x1, tx2, x2) = segment_extrema(
            loop, res.switch_states[j], res.switch_inputs[j], st[j + 1] - st[j], [loop.C, loop.C_x], grid=32)
        smax, smin = max(smax, s1), min(smin, s2)
        xmax, xmin = max(xmax, x1), min(xmin, x2)
    res.amplitude_sigma = max(abs(smax), abs(smin))
    res.amplitude_x = max(abs(xmax), abs(xmin))
    res.amplitude_sigma_p2p = 0.5 * (smax - smin)
    res.amplitude_x_p2p = 0.5 * (xmax - xmin)
    if fundamentals:
        N = 256 * periods
        times = st[a] + (st[b] - st[a]) * np.arange(N) / N
        W = res.sample(times)
        _fundamentals(res, W @ loop.C, W @ loop.C_x, periods)


def fundamental(values, periods):
    """Amplitude ``2 |X_m| / N`` of the DFT bin ``m = periods`` of ``N`` samples spanning exactly
    ``periods`` periods (the fundamental; one bin, computed directly in O(N))."""
    v = np.asarray(values, dtype=float)
    N = len(v)
    k = np.arange(N)
    ang = 2 * np.pi * periods * k / N
    return float(2 * math.hypot(v @ np.cos(ang), v @ np.sin(ang)) / N)


def _fundamentals(res, sig, xs, periods):
    res.fundamental_sigma = fundamental(sig, periods)
    res.fundamental_x = fundamental(xs, periods)
    res.mean_x = float(np.mean(xs))


def _fixed_measure(res, sw_idx, window_periods, steady_rtol, fundamentals=True):
    st = res.switch_times
    if len(st) < 5:
        res.message = res.message or f"no oscillation: {len(st)} switches in [0, {res.t_end:.6g}]"
        res.status = "no-oscillation"
        return
    H = np.diff(st)
    dt = res.dt
    k = _steady_index(H, lambda v: max(steady_rtol * v, 1.5 * dt))
    a, b = _measure_window(res, st, H, k, window_periods)
    periods = (b - a) // 2
    ia, ib = sw_idx[a] - res.extra["first_stored_step"], sw_idx[b] - res.extra["first_stored_step"]
    if ia < 0:
        raise NumericError("store_from is later than the measuring window: shorten it or lengthen t_end")
    s = res.fixed_sigma[ia:ib]
    x = res.fixed_x[ia:ib]
    res.amplitude_sigma = float(np.max(np.abs(s)))
    res.amplitude_x = float(np.max(np.abs(x)))
    res.amplitude_sigma_p2p = float(0.5 * (s.max() - s.min()))
    res.amplitude_x_p2p = float(0.5 * (x.max() - x.min()))
    if fundamentals:
        _fundamentals(res, s, x, periods)
