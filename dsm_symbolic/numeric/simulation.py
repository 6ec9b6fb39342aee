"""Simulation of the full nonlinear relay loop ``w' = A w + B sign(C w)``.

Two kinds of integration:

``method="event"``
    Exact between switches: with the input held at ``u`` the state is
    ``w(t_k + d) = e^{A d} w_k + Gamma(d) u`` (augmented exponential, see ``_linear``).  The time
    axis after a switch is scanned in steps ``h`` (default ``0.5 / rho(A)``, ``rho`` the spectral
    radius, so a step never spans more than half a radian of the fastest mode); a sign change of
    ``sigma`` at a step end, or a dip of ``sigma`` towards zero inside a step (``sigma'``
    pointing to zero at the start and away from it at the end, with the cubic Hermite
    interpolant below a quarter of the end values; then the exact minimum is computed), brackets
    the switch, which is located by safeguarded Newton on the exact expression
    ``u C (e^{A d} w_k + Gamma(d) u)`` with ``|error| <= 1e-14 (d + h)``.  At a switch the new
    input is the one consistent with ``u = sign(sigma)`` (first non-vanishing derivative of
    ``sigma``, :meth:`RelayLoop.consistent_inputs`): a normal crossing flips ``u``, a graze
    keeps it, and no consistent input means a Filippov sliding mode, where the run stops with
    ``status="sliding"``.  Intervals shorter than ``1e-12 (1 + t)`` three times in a row stop it
    with ``status="zeno"`` (accumulating switches).

``method="euler"`` / ``method="rk4"``
    Fixed step ``dt`` with the relay output ``sign(sigma_k)`` (``numpy.sign``, so ``0`` at
    ``sigma_k = 0``) held over the step, as a fixed-step block-diagram simulation does.  For
    ``w' = A w + B u`` with ``u`` held one step is ``w+ = Phi w + Gamma u`` with
    ``Phi = I + dt A``, ``Gamma = dt B`` (Euler) or ``Phi = sum_{k<=4} (dt A)^k / k!``,
    ``Gamma = dt sum_{k<=3} (dt A)^k / (k+1)! B`` (classical RK4 applied to a linear system).
    Steps are advanced in blocks of ``L`` with the stacked powers ``Phi^j`` (the same recurrence,
    evaluated by matrix products; the result differs from the step-by-step loop only by
    rounding).

Steady state: the half periods ``H_k`` between switches; the run is steady from the first ``k``
after which every ``|H_k - H_{k-1}| <= steady_rtol H_k`` and (event mode) the switch states are
antisymmetric, ``|w_{k+1} + w_k| <= steady_rtol |w_k|`` componentwise, as on the symmetric orbit
(a slow mode such as a decaying offset of ``x`` hardly changes the half periods, but breaks
the antisymmetry); fixed step: half periods within ``1.5 dt``.  The
amplitudes are measured over the last ``window_periods`` full periods (or the whole steady
part if shorter): the peak ``max |sigma|``, ``max |x|`` (exact extrema in the event mode, the
largest sample in the fixed-step modes), half the peak-to-peak value, and the fundamental
``2 |X_m| / N`` of the FFT over exactly those ``m`` periods.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from ..errors import NumericError
from ._json import clean
from ._linear import RelayLoop, as_loop, extremum, safe_newton, segment_extrema

METHODS = ("event", "euler", "rk4")


@dataclass
class SimulationResult:
    """Outcome of :func:`simulate` (see the module docstring for the definitions).

    ``frequency`` etc. are ``None`` when fewer than two full periods were seen (``status``
    then says why); they are never NaN.
    """

    method: str
    t_end: float
    dt: float | None
    status: str
    message: str
    loop: RelayLoop
    w0: np.ndarray
    switch_times: np.ndarray
    switch_states: np.ndarray
    switch_inputs: np.ndarray
    u0: float
    t_stop: float
    w_end: np.ndarray
    steady: bool = False
    steady_from: float | None = None
    window: tuple | None = None
    frequency: float | None = None
    period: float | None = None
    amplitude_sigma: float | None = None
    amplitude_x: float | None = None
    amplitude_sigma_p2p: float | None = None
    amplitude_x_p2p: float | None = None
    fundamental_sigma: float | None = None
    fundamental_x: float | None = None
    mean_x: float | None = None
    fixed_times: np.ndarray | None = None
    fixed_sigma: np.ndarray | None = None
    fixed_x: np.ndarray | None = None
    dense_dt: float | None = None
    extra: dict = field(default_factory=dict)

    # -- samples -------------------------------------------------------------------------------

    @cached_property
    def _samples(self):
        if self.method != "event":
            return self.fixed_times, None, self.fixed_sigma, self.fixed_x
        n = max(2, int(math.ceil(self.t_stop / self.dense_dt)) + 1)
        times = np.linspace(0.0, self.t_stop, n)
        W = self.sample(times)
        return times, W, W @ self.loop.C, W @ self.loop.C_x

    @property
    def times(self):
        """Sample times (event mode: a uniform grid of step ``dense_dt``; fixed step: every step)."""
        return self._samples[0]

    @property
    def sigma(self):
        return self._samples[2]

    @property
    def x(self):
        return self._samples[3]

    @property
    def states(self):
        """States at :attr:`times` (event mode only)."""
        if self.method != "event":
            raise NumericError("the fixed-step result stores sigma and x only")
        return self._samples[1]

    def sample(self, times):
        """Exact states at sorted ``times`` within ``[0, t_stop]`` (event mode)."""
        if self.method != "event":
            raise NumericError("sample() needs method='event'")
        times = np.asarray(times, dtype=float)
        starts = np.concatenate([[0.0], self.switch_times])
        states = np.vstack([self.w0[None, :], self.switch_states]) if len(self.switch_times) else self.w0[None, :]
        inputs = np.concatenate([[self.u0], self.switch_inputs])
        idx = np.searchsorted(starts, times, side="right") - 1
        idx = np.clip(idx, 0, len(starts) - 1)
        out = np.empty((len(times), self.loop.n))
        cache = {}
        for j, (t, k) in enumerate(zip(times, idx)):
            d = t - starts[k]
            if len(times) > 1 and j > 0 and idx[j - 1] == k:
                step = t - times[j - 1]
                key = (round(step, 15), inputs[k])
                if key not in cache:
                    cache[key] = self.loop.exp_parts(step)
                E, G = cache[key]
                out[j] = E @ out[j - 1] + G * inputs[k]
            else:
                out[j] = self.loop.flow(states[k], inputs[k], d) if d > 0 else states[k]
        return out

    def to_json(self, samples: bool = False):
        d = {
            "method": self.method, "t_end": self.t_end, "dt": self.dt, "status": self.status,
            "message": self.message, "steady_state": self.steady, "steady_from": self.steady_from,
            "window": list(self.window) if self.window else None,
            "frequency": self.frequency, "period": self.period,
            "amplitude_sigma": self.amplitude_sigma, "amplitude_x": self.amplitude_x,
            "amplitude_sigma_p2p": self.amplitude_sigma_p2p, "amplitude_x_p2p": self.amplitude_x_p2p,
            "fundamental_sigma": self.fundamental_sigma, "fundamental_x": self.fundamental_x,
            "mean_x": self.mean_x, "switches": int(len(self.switch_times)),
            "initial_state": self.w0, "t_stop": self.t_stop, **self.extra,
        }
        if samples:
            d["samples"] = {"times": self.times, "sigma": self.sigma, "x": self.x}
        return clean(d)


# --------------------------------------------------------------------------- helpers


def _initial_input(loop, w):
    sig = float(loop.C @ w)
    scale = float(np.abs(loop.C) @ np.abs(w))
    if abs(sig) > 1e-14 * scale:
        return (1.0 if sig > 0 else -1.0), "ok"
    cons = loop.consistent_inputs(w)
    if not cons:
        return 0.0, "sliding"
    if len(cons) == 2:
        # both inputs consistent (sigma leaves 0 whichever the relay does): follow the
        # input-free part, sigma^{(k)} = C A^k w, at its first non-vanishing order
        v = w.copy()
        for _ in range(loop.n):
            v = loop.A @ v
            val = float(loop.C @ v)
            if abs(val) > 1e-12 * float(np.abs(loop.C) @ np.abs(v)):
                return (1.0 if val > 0 else -1.0), "ok"
        return 1.0, "ok"
    return cons[0], "ok"


def _antisymmetric(w1, w0, rtol):
    """``w1 = -w0`` componentwise within ``rtol`` of each component's size (components that
    are zero at both switches are skipped)."""
    s = np.maximum(np.abs(w1), np.abs(w0))
    big = s > 1e-12 * s.max() if s.size else s
    return bool(np.all(np.abs(w1 + w0)[big] <= rtol * s[big]))


def _hermite_root(f0, d0, f1, d1, h):
    """Root in ``(0, h)`` of the cubic Hermite interpolant of ``f`` (values and slopes at both
    ends; ``f0 > 0 >= f1``): the first guess for the exact root search, accurate to ``O(h^4)``."""
    # p(s) = c0 + c1 s + c2 s^2 + c3 s^3 on s in [0, 1]
    c0, c1 = f0, h * d0
    c2 = 3 * (f1 - f0) - h * (2 * d0 + d1)
    c3 = 2 * (f0 - f1) + h * (d0 + d1)
    lo, hi = 0.0, 1.0
    s_ = 0.5
    for _ in range(30):
        p = ((c3 * s_ + c2) * s_ + c1) * s_ + c0
        if p > 0:
            lo = s_
        else:
            hi = s_
        dp = (3 * c3 * s_ + 2 * c2) * s_ + c1
        nxt = s_ - p / dp if dp != 0 else 0.5 * (lo + hi)
        if not (lo < nxt < hi):
            nxt = 0.5 * (lo + hi)
        if abs(nxt - s_) < 1e-15:
            s_ = nxt
            break
        s_ = nxt
    return s_ * h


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


# --------------------------------------------------------------------------- event driven


def _event(loop, w0, t_end, scan_step, max_switches, stop_run=None, rtol=1e-6):
    n = loop.n
    rho = loop.spectral_radius()
    h = float(scan_step) if scan_step else (0.5 / rho if rho > 0 else t_end / 16)
    h = min(h, t_end)
    Eh, Gh = loop.exp_parts(h)
    C, A, B = loop.C, loop.A, loop.B

    u, status = _initial_input(loop, w0)
    u0 = u
    sw_t, sw_w, sw_u = [], [], []
    if status == "sliding":
        return u0, sw_t, sw_w, sw_u, 0.0, w0.copy(), "sliding", "sliding mode at t=0: no relay input is consistent with sign(sigma)"
    t_s, w_s = 0.0, w0.copy()
    short = 0
    fast = 0
    agree = 0
    message = ""
    status = "ok"
    while True:
        theta, w = 0.0, w_s
        f_prev = u * float(C @ w)
        df_prev = u * float(C @ (A @ w + B * u))
        found = None
        # After fast switching the first steps are short (a quarter of the last interval,
        # doubling up to h), so a step does not jump over several switches.
        cur = h if not sw_t or len(sw_t) < 2 else min(h, max(0.25 * (sw_t[-1] - sw_t[-2]), 1e-6 * h))
        while t_s + theta < t_end:
            step = min(cur, t_end - (t_s + theta))
            cur = min(h, 2 * cur)
            if step == h:
                w_next = Eh @ w + Gh * u
            else:
                w_next = loop.flow(w, u, step)
            f_next = u * float(C @ w_next)
            df_next = u * float(C @ (A @ w_next + B * u))
            bracket = None
            if f_next <= 0:
                bracket = (0.0, step, f_next)
            elif df_prev < 0 < df_next:
                # sigma dips towards 0 inside the step: cubic Hermite estimate, then exact
                fa = max(f_prev, 0.0)
                tt = np.linspace(0, 1, 9)
                h00, h10 = 2 * tt**3 - 3 * tt**2 + 1, tt**3 - 2 * tt**2 + tt
                h01, h11 = -2 * tt**3 + 3 * tt**2, tt**3 - tt**2
                herm = h00 * fa + h10 * step * df_prev + h01 * f_next + h11 * step * df_next
                if herm.min() < 0.25 * min(fa, f_next):
                    tm, vm = extremum(loop, w, u, u * C, 0.0, step, want="min")
                    if vm <= 0:
                        bracket = (0.0, tm, vm)
            if bracket is not None:
                lo, hi, f_hi = bracket
                f_lo = f_prev
                if theta == 0.0 or f_lo <= 0:
                    # right after a switch sigma ~ 0: find a point with the expected sign
                    lo_ok = None
                    d = hi
                    for _ in range(60):
                        d *= 0.5
                        v = u * float(C @ loop.flow(w, u, d))
                        if v > 0:
                            lo_ok = (d, v)
                            break
                        if v < 0:
                            hi, f_hi = d, v
                    if lo_ok is None:
                        found = ("zeno", theta)
                        break
                    lo, f_lo = lo_ok

                def fdf(d, w=w):
                    wd = loop.flow(w, u, d)
                    return u * float(C @ wd), u * float(C @ (A @ wd + B * u))

                guess = None
                if bracket[0] == 0.0 and bracket[1] == step and lo == 0.0:
                    guess = _hermite_root(f_prev, df_prev, f_next, df_next, step)
                d = safe_newton(fdf, lo, hi, f_lo, f_hi, rtol=0.0, xtol=1e-14 * (theta + hi + h), x0=guess)
                found = ("switch", theta + d, loop.flow(w, u, d))
                break
            theta += step
            w = w_next
            f_prev, df_prev = f_next, df_next
        if found is None:
            return u0, sw_t, sw_w, sw_u, t_end, w, status, message
        if found[0] == "zeno":
            return (u0, sw_t, sw_w, sw_u, t_s + found[1], w, "zeno",
                    f"sigma returns to 0 immediately after the switch at t={t_s:.12g} (Zeno or sliding)")
        _, dt_sw, w_sw = found
        t_sw = t_s + dt_sw
        cons = loop.consistent_inputs(w_sw)
        if -u in cons:
            u_new = -u
        elif u in cons:
            u_new = u  # a graze: sigma touches 0 and returns
        else:
            return (u0, sw_t, sw_w, sw_u, t_sw, w_sw, "sliding",
                    f"sliding mode at t={t_sw:.12g}: no relay input is consistent with sign(sigma)")
        if u_new != u:
            sw_t.append(t_sw)
            sw_w.append(w_sw)
            sw_u.append(u_new)
            short = short + 1 if dt_sw < 1e-12 * (1 + t_sw) else 0
            if short >= 3:
                return (u0, sw_t, sw_w, sw_u, t_sw, w_sw, "zeno",
                        f"switching intervals below 1e-12 s at t={t_sw:.12g} (accumulating switches)")
            fast = fast + 1 if dt_sw < 1e-2 * h else 0
            if fast >= 50:
                return (u0, sw_t, sw_w, sw_u, t_sw, w_sw, "zeno",
                        f"50 switching intervals in a row below 1e-2 of the loop time scale "
                        f"0.5/rho(A)={h:.3g} s at t={t_sw:.12g} (switching accumulates towards a sliding mode)")
            if stop_run and len(sw_t) >= 3:
                H1, H0 = sw_t[-1] - sw_t[-2], sw_t[-2] - sw_t[-3]
                ok = abs(H1 - H0) <= rtol * H1 and _antisymmetric(sw_w[-1], sw_w[-2], rtol)
                agree = agree + 1 if ok else 0
                if agree >= stop_run:
                    return (u0, sw_t, sw_w, sw_u, t_sw, w_sw, "ok",
                            f"stopped at steady state (t={t_sw:.6g})")
            if len(sw_t) >= max_switches:
                return (u0, sw_t, sw_w, sw_u, t_sw, w_sw, "max_switches",
                        f"stopped after {max_switches} switches at t={t_sw:.12g}")
        u, t_s, w_s = u_new, t_sw, w_sw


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
    res.steady = k < len(H) and (len(H) - k) >= 4
    res.steady_from = float(st[k]) if res.steady else None
    a, b = _window(st, H, k if res.steady else len(H), window_periods)
    periods = (b - a) // 2
    res.window = (float(st[a]), float(st[b]))
    res.period = float((st[b] - st[a]) / periods)
    res.frequency = 2 * math.pi / res.period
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


# --------------------------------------------------------------------------- fixed step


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
            if not (np.all(np.isfinite(Pj)) and np.all(np.isfinite(Sj))):
                block = max(j, 1)  # an unstable step matrix: keep the finite powers only
                break
            P[j], S[j] = Pj, Sj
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


def _fixed_measure(res, sw_idx, window_periods, steady_rtol, fundamentals=True):
    st = res.switch_times
    if len(st) < 5:
        res.message = res.message or f"no oscillation: {len(st)} switches in [0, {res.t_end:.6g}]"
        res.status = "no-oscillation"
        return
    H = np.diff(st)
    dt = res.dt
    k = _steady_index(H, lambda v: max(steady_rtol * v, 1.5 * dt))
    res.steady = k < len(H) and (len(H) - k) >= 4
    res.steady_from = float(st[k]) if res.steady else None
    a, b = _window(st, H, k if res.steady else len(H), window_periods)
    periods = (b - a) // 2
    res.window = (float(st[a]), float(st[b]))
    res.period = float((st[b] - st[a]) / periods)
    res.frequency = 2 * math.pi / res.period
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


# --------------------------------------------------------------------------- API


def simulate(A, B, C, C_x=None, w0=None, t_end=None, method="event", dt=None, *,
             relay_amplitude=1.0, steady_rtol=1e-6, window_periods=5, scan_step=None,
             max_switches=1_000_000, dense_dt=None, stop_when_steady=False, store_from=0.0,
             fundamentals=True):
    """Simulate ``w' = A w + B M sign(C w)`` from ``w0`` over ``[0, t_end]``.

    Parameters
    ----------
    A, B, C, C_x : array_like
        The loop; ``C_x`` the plant-output row (default ``C``).
    w0 : array_like
        Initial state (the paper: ``z0 = x0``, actuator at rest; see
        a client's initial state, e.g. :func:`proofs.numeric.paper_initial_state`).
    t_end : float
        Final time (> 0).
    method : {"event", "euler", "rk4"}
        Exact event-driven integration or a fixed step with the relay output held.
    dt : float, optional
        Step of the fixed-step methods (required there); for ``"event"`` the spacing of the
        dense output (default ``scan step / 4``).
    relay_amplitude : float
        ``M`` (default 1).
    steady_rtol : float
        Agreement of successive half periods that counts as steady.
    window_periods : int
        Number of full periods the amplitudes are measured over.
    scan_step : float, optional
        Event mode: step of the sign scan (default ``0.5 / rho(A)``).
    max_switches : int
        Stop after this many switches.
    fundamentals : bool
        Compute the fundamental amplitudes (one DFT bin over the window; skip it in sweeps).
    store_from : float
        Fixed step: keep the samples from this time on only (long runs; the measuring window
        must lie after it).
    stop_when_steady : bool
        Event mode: stop as soon as ``2 window_periods + 4`` successive half periods agree
        (``t_end`` is then an upper bound).

    Returns
    -------
    SimulationResult
    """
    if method not in METHODS:
        raise NumericError(f"method={method!r} must be one of {', '.join(METHODS)}")
    if w0 is None:
        raise NumericError("simulate needs an initial state w0")
    if t_end is None or not (float(t_end) > 0) or not math.isfinite(float(t_end)):
        raise NumericError(f"t_end={t_end!r} must be a positive finite time")
    t_end = float(t_end)
    Mr = float(relay_amplitude)
    if not Mr > 0:
        raise NumericError(f"relay_amplitude={relay_amplitude!r} must be positive")
    loop = as_loop(A, B, C, C_x)
    if Mr != 1.0:
        loop = RelayLoop(loop.A, loop.B * Mr, loop.C, loop.C_x)
    w0 = np.array(w0, dtype=float).reshape(-1)
    if w0.size != loop.n or not np.all(np.isfinite(w0)):
        raise NumericError(f"w0 has {w0.size} entries (finite) expected {loop.n}")
    if int(window_periods) < 1:
        raise NumericError(f"window_periods={window_periods!r} must be at least 1")
    if method == "event":
        if dt is not None and not float(dt) > 0:
            raise NumericError(f"dt={dt!r} must be positive")
        u0, sw_t, sw_w, sw_u, t_stop, w_end, status, message = _event(
            loop, w0, t_end, scan_step, max_switches,
            stop_run=(2 * int(window_periods) + 4) if stop_when_steady else None, rtol=steady_rtol)
        rho = loop.spectral_radius()
        h = float(scan_step) if scan_step else (0.5 / rho if rho > 0 else t_end / 16)
        res = SimulationResult(
            method, t_end, None, status, message, loop, w0,
            np.array(sw_t), np.array(sw_w).reshape(len(sw_t), loop.n), np.array(sw_u), u0, t_stop, w_end,
            dense_dt=float(dt) if dt else min(h, t_end) / 4)
        _event_measure(res, int(window_periods), steady_rtol, fundamentals)
        return res
    if dt is None or not float(dt) > 0:
        raise NumericError(f"method={method!r} needs a positive step dt (got {dt!r})")
    dt = float(dt)
    if dt > t_end:
        raise NumericError(f"dt={dt!r} exceeds t_end={t_end!r}")
    u0, sw_idx, times, sig, xs, w_end, k0 = _fixed(loop, w0, t_end, dt, method, store_from=float(store_from))
    res = SimulationResult(
        method, t_end, dt, "ok", "", loop, w0, sw_idx * dt, np.zeros((0, loop.n)),
        np.array([]), u0, float(times[-1]), w_end, fixed_times=times, fixed_sigma=sig, fixed_x=xs,
        extra={"first_stored_step": int(k0)})
    _fixed_measure(res, sw_idx, int(window_periods), steady_rtol, fundamentals)
    return res
