"""Event-driven simulation of the relay loop: exact flow between switches, switches bracketed by
a scan and located by safeguarded Newton (see :mod:`dsm_symbolic.analysis.orbits.simulation`)."""

from __future__ import annotations

import numpy as np

from ._linear import extremum, safe_newton
from .sim_measure import _antisymmetric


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


def _event(loop, w0, t_end, scan_step, max_switches, stop_run=None, rtol=1e-6):
    rho = loop.spectral_radius()
    h = float(scan_step) if scan_step else (0.5 / rho if rho > 0 else t_end / 16)
    h = min(h, t_end)
    Eh, Gh = loop.exp_parts(h)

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
        found, w = _next_switch(loop, w_s, t_s, u, h, Eh, Gh, t_end, sw_t)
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


def _next_switch(loop, w_s, t_s, u, h, Eh, Gh, t_end, sw_t):
    """Scan the flow with input ``u`` from the state ``w_s`` at ``t_s`` (``Eh, Gh`` the exact
    step of length ``h``) for the next zero of sigma.  Returns ``(found, w)``: ``found`` None
    (``t_end`` reached, ``w`` the state there), ``("zeno", theta)`` or ``("switch", dt, state)``."""
    C, A, B = loop.C, loop.A, loop.B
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
            bracket = _dip_bracket(loop, w, u, step, f_prev, df_prev, f_next, df_next)
        if bracket is not None:
            found = _locate_switch(loop, w, u, theta, step, h, bracket, f_prev, df_prev, f_next, df_next)
            break
        theta += step
        w = w_next
        f_prev, df_prev = f_next, df_next
    return found, w


def _dip_bracket(loop, w, u, step, f_prev, df_prev, f_next, df_next):
    """sigma dips towards 0 inside the step: cubic Hermite estimate, then the exact minimum;
    a bracket ``(0, t_min, value)`` of a zero, or None."""
    fa = max(f_prev, 0.0)
    tt = np.linspace(0, 1, 9)
    h00, h10 = 2 * tt**3 - 3 * tt**2 + 1, tt**3 - 2 * tt**2 + tt
    h01, h11 = -2 * tt**3 + 3 * tt**2, tt**3 - tt**2
    herm = h00 * fa + h10 * step * df_prev + h01 * f_next + h11 * step * df_next
    if herm.min() < 0.25 * min(fa, f_next):
        tm, vm = extremum(loop, w, u, u * loop.C, 0.0, step, want="min")
        if vm <= 0:
            return (0.0, tm, vm)
    return None


def _locate_switch(loop, w, u, theta, step, h, bracket, f_prev, df_prev, f_next, df_next):
    """The zero of sigma in ``bracket`` (a step from ``w`` at ``theta``), by safeguarded
    Newton: ``("switch", theta + d, state)``, or ``("zeno", theta)`` when sigma has the
    wrong sign all the way back to ``theta``."""
    C, A, B = loop.C, loop.A, loop.B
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
            return ("zeno", theta)
        lo, f_lo = lo_ok

    def fdf(d, w=w):
        wd = loop.flow(w, u, d)
        return u * float(C @ wd), u * float(C @ (A @ wd + B * u))

    guess = None
    if bracket[0] == 0.0 and bracket[1] == step and lo == 0.0:
        guess = _hermite_root(f_prev, df_prev, f_next, df_next, step)
    d = safe_newton(fdf, lo, hi, f_lo, f_hi, rtol=0.0, xtol=1e-14 * (theta + hi + h), x0=guess)
    return ("switch", theta + d, loop.flow(w, u, d))
