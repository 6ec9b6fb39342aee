"""Exact symmetric orbits of piecewise-constant-input loops: dead zone, twisting (and, through
:mod:`.delay_orbit`, the relay with delay).

Derivation (Tsypkin/Hamel-type switching conditions in the time domain).  On a symmetric
orbit ``w(t + T) = -w(t)`` of ``w' = A w + B u`` the half period ``(0, T)`` splits into
segments ``j = 1 .. m`` on which the input is a constant ``u_j``; segment ``j`` lasts
``tau_j`` and ends either on a switching surface ``r_j w = l_j`` (a state event: ``tau_j`` is
unknown) or after a fixed time (a time event: the delay).  Each segment is an exact flow
``w -> E_j w + Gamma_j u_j`` (``E_j = e^{A tau_j}``, one augmented exponential,
:mod:`._linear`), so

    w(T) = Phi w0 + psi,   Phi = E_m ... E_1,   and   w(T) = -w0   =>   w0 = -(I + Phi)^{-1} psi.

The unknown durations solve the switching conditions ``r_j w(t_j) = l_j`` of the state events
(the last one, by the symmetry, reads ``r_m w0 = -l_m``): as many equations as unknowns,
solved by Newton from the harmonic-balance estimate.  A root is an orbit only if, on a fine
grid of exact states, every segment keeps the inequalities that make its input the one the
nonlinearity gives (``sigma > 0``, ``|sigma| < delta``, ``sigma' > 0`` ...), and every state
event is a transversal crossing.

Poincare multipliers.  Take the section ``r_m w = -l_m`` (the state at ``t = 0``).  A
perturbation ``dw`` on it is carried by ``E_j``; at an internal state event the switching
time moves, which the saltation matrix ``S_j = I + (f_{j+1} - f_j) r_j / (r_j f_j)``
accounts for (``f_j = A w + B u_j`` at the event); a time event is fixed relative to the
section crossing and has ``S = I``.  At the return to the section the perturbation is
projected along the arriving field ``f_m``, ``P = I - f_m r_m / (r_m f_m)``, and the symmetry
negates it: ``J = -P S_{m-1} E_{m-1} ... S_1 E_1`` (restricted to the section's tangent space
``ker r_m``).  Its eigenvalues are the half-period multipliers; the orbit is orbitally
stable iff all have modulus below one.  For the ideal relay (one segment) this reproduces
:func:`dsm_symbolic.analysis.orbits.orbit.limit_cycle` (checked in the tests).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...errors import NumericError
from ._linear import RelayLoop, as_loop

GRID = 1024  # samples per segment for the consistency check and the peak search


@dataclass
class Segment:
    """One piece of the half period: input ``u``; end ``("state", row, level)`` or
    ``("time", duration)``; ``inside``: ``[(row, level, sign)]`` with
    ``sign * (row w - level) > 0`` required strictly inside the segment."""

    u: float
    end: tuple
    inside: list


def _flows(loop, segments, taus, w0=None):
    """``(Phi, psi)`` of the half period, or the states at the segment ends from ``w0``."""
    n = loop.n
    Phi, psi = np.eye(n), np.zeros(n)
    states = []
    w = w0
    for seg, tau in zip(segments, taus):
        E, G = loop.exp_parts(tau)
        Phi, psi = E @ Phi, E @ psi + G * seg.u
        if w is not None:
            w = E @ w + G * seg.u
            states.append(w)
    return Phi, psi, states


def _durations(segments, x):
    out, k = [], 0
    for seg in segments:
        if seg.end[0] == "time":
            out.append(float(seg.end[1]))
        else:
            out.append(abs(float(x[k])))
            k += 1
    return out


def _residual(loop, segments, x):
    taus = _durations(segments, x)
    Phi, psi, _ = _flows(loop, segments, taus)
    w0 = -np.linalg.solve(np.eye(loop.n) + Phi, psi)
    _, _, states = _flows(loop, segments, taus, w0)
    res = []
    for seg, w in zip(segments[:-1], states[:-1]):
        if seg.end[0] == "state":
            res.append(float(seg.end[1] @ w) - seg.end[2])
    last = segments[-1]
    res.append(float(last.end[1] @ w0) + last.end[2])
    return res, w0, taus


def symmetric_orbit(loop: RelayLoop, segments, guesses, *, what="orbit"):
    """Solve, check and characterise the symmetric orbit (module docstring).

    ``guesses``: candidate vectors of the unknown durations (state events, in order).
    Returns a dict (``frequency``, ``period``, ``half_period``, ``amplitude`` = max
    ``|sigma|``, ``amplitude_x``, ``stable``, ``multipliers_abs``, ``durations``, ``method``).
    """
    from scipy.optimize import fsolve

    if segments[-1].end[0] != "state":
        raise NumericError(f"{what}: the half period must end on a switching surface")
    if not guesses:
        raise NumericError(f"no periodic {what}: no harmonic-balance solution to start from")
    reasons = []
    for g in guesses:
        g = [float(v) for v in g]
        scale = max(abs(v) for v in g)
        try:
            x, info, ier, msg = fsolve(lambda x: _residual(loop, segments, x)[0], g,
                                       full_output=True, xtol=1e-14)
            res, w0, taus = _residual(loop, segments, x)
        except (np.linalg.LinAlgError, ValueError, FloatingPointError) as exc:
            reasons.append(str(exc)[:60])
            continue
        size = max(1.0, float(np.max(np.abs(w0))))
        if max(abs(r) for r in res) > 1e-9 * size or min(taus) <= 1e-12 * scale:
            reasons.append(f"no convergence from {g[:2]}")
            continue
        ok, why, data = _check(loop, segments, w0, taus)
        if ok:
            return data
        reasons.append(why)
    raise NumericError(f"no periodic {what}: " + "; ".join(dict.fromkeys(reasons))[:200])


def _check(loop, segments, w0, taus):
    from scipy.optimize import brentq

    w = w0
    peak_s = peak_x = 0.0
    wave_t, wave_s, t0 = [], [], 0.0
    for j, (seg, tau) in enumerate(zip(segments, taus)):
        h = tau / GRID
        W = loop.grid_states(w, seg.u, h, GRID + 1)
        pick = np.arange(0, GRID + 1, GRID // 32)
        wave_t += [t0 + float(i * h) for i in pick]
        wave_s += [float(v) for v in W[pick] @ loop.C]
        t0 += tau
        for row, level, sgn in seg.inside:
            v = sgn * (W[1:-1] @ row - level)
            if np.any(v <= 0):
                return False, f"segment {j + 1} leaves its region inside the half period", None
        if seg.end[0] == "state":
            row, level = seg.end[1], seg.end[2]
            f = loop.A @ W[-1] + loop.B * seg.u
            approach = float(row @ (W[-2] - W[-1]))
            if not float(row @ f) * approach < 0:
                return False, f"segment {j + 1} does not cross its switching surface", None
        for rowp, store in ((loop.C, "s"), (loop.C_x, "x")):
            vals = W @ rowp
            i = int(np.argmax(np.abs(vals)))
            best = abs(vals[i])
            sgn = 1.0 if vals[i] >= 0 else -1.0
            der = lambda t, w=w, u=seg.u, r=rowp: float(r @ (loop.A @ loop.flow(w, u, t) + loop.B * u))  # noqa: E731
            for lo, hi in ((i - 1, i), (i, i + 1)):
                if lo < 0 or hi > GRID:
                    continue
                if der(lo * h) * der(hi * h) < 0:
                    tm = brentq(der, lo * h, hi * h, xtol=1e-15 * tau)
                    best = max(best, sgn * float(rowp @ loop.flow(w, seg.u, tm)))
            if store == "s":
                peak_s = max(peak_s, best)
            else:
                peak_x = max(peak_x, best)
        w = W[-1]
    if np.max(np.abs(w + w0)) > 1e-8 * max(1.0, float(np.max(np.abs(w0)))):
        return False, "w(T) != -w0", None
    mult = _multipliers(loop, segments, w0, taus)
    T = float(sum(taus))
    return True, "", {
        "frequency": math.pi / T, "period": 2 * T, "half_period": T,
        "amplitude": peak_s, "amplitude_x": peak_x,
        "stable": bool(np.all(np.abs(mult) < 1.0)),
        "multipliers_abs": sorted((float(abs(m)) for m in mult), reverse=True),
        "durations": [float(t) for t in taus],
        "waveform": {"t": wave_t, "sigma": wave_s},
        "method": "switching conditions with w0 = -(I + Phi)^{-1} psi (exact flows), "
                  "multipliers from saltation matrices"}


def _multipliers(loop, segments, w0, taus):
    n = loop.n
    J = np.eye(n)
    w = w0
    for j, (seg, tau) in enumerate(zip(segments, taus)):
        E, G = loop.exp_parts(tau)
        w = E @ w + G * seg.u
        J = E @ J
        f = loop.A @ w + loop.B * seg.u
        if j < len(segments) - 1:
            if seg.end[0] == "state":
                r = seg.end[1]
                f_next = loop.A @ w + loop.B * segments[j + 1].u
                J = (np.eye(n) + np.outer(f_next - f, r) / float(r @ f)) @ J
        else:
            r = seg.end[1]
            J = -(np.eye(n) - np.outer(f, r) / float(r @ f)) @ J
    r = segments[-1].end[1]
    _, _, Vt = np.linalg.svd(r.reshape(1, -1))
    Q = Vt[1:].T  # orthonormal basis of ker r
    return np.linalg.eigvals(Q.T @ J @ Q) if n > 1 else np.array([])


# --------------------------------------------------------------------------- the loops


def _loop(A, B, C, C_x, M):
    base = as_loop(A, B, C, C_x)
    return RelayLoop(base.A, base.B * float(M), base.C, base.C_x)


def relay_cycle(A, B, C, C_x=None, *, relay_amplitude=1.0, guesses=()):
    """The ideal relay through the generic solver (one segment: ``u = +1`` while
    ``sigma > 0``); used to check the solver against :mod:`.orbit`."""
    loop = _loop(A, B, C, C_x, relay_amplitude)
    segs = [Segment(1.0, ("state", loop.C, 0.0), [(loop.C, 0.0, 1)])]
    return symmetric_orbit(loop, segs, [[g] for g in guesses], what="orbit of the relay loop")


def dead_zone_cycle(A, B, C, C_x=None, *, dead_zone, relay_amplitude=1.0, hb=()):
    """Relay with dead zone ``delta``: ``u = +1`` from ``sigma`` rising through ``+delta`` to
    ``sigma`` falling through it (``sigma > delta`` inside), then ``u = 0`` until ``sigma``
    falls through ``-delta`` (``|sigma| < delta`` inside).  Guesses from each HB solution
    ``(w, a)``: ``sigma = a sin`` exceeds ``delta`` for ``(pi - 2 theta0)/w``,
    ``theta0 = asin(delta/a)``, and stays in the zone for ``2 theta0/w``."""
    loop = _loop(A, B, C, C_x, relay_amplitude)
    d = float(dead_zone)
    segs = [Segment(1.0, ("state", loop.C, d), [(loop.C, d, 1)]),
            Segment(0.0, ("state", loop.C, -d), [(loop.C, d, -1), (loop.C, -d, 1)])]
    guesses = []
    for s in sorted(hb, key=lambda s: -s["amplitude"]):
        w, a = s["frequency"], s["amplitude"]
        th0 = math.asin(min(1.0, d / a))
        for f in (1.0, 0.8, 1.25):
            guesses.append([f * (math.pi - 2 * th0) / w, f * 2 * th0 / w])
    return symmetric_orbit(loop, segs, guesses, what="orbit of the dead-zone relay loop")


def twisting_cycle(A, B, C, C_x=None, *, c1, c2, hb=()):
    """Twisting ``n1 = c1 sign(sigma) + c2 sign(sigma')`` (``C B = 0``, ``sigma' = C A w``).

    Half period from ``sigma`` rising through 0: ``u = c1 + c2`` while ``sigma, sigma' > 0``
    until ``sigma' = 0`` (the peak), then ``u = c1 - c2`` while ``sigma > 0 > sigma'`` until
    ``sigma = 0``.  Guesses: ``T = pi/w`` and the peak at ``T/2`` (a sinusoid), shifted."""
    loop = _loop(A, B, C, C_x, 1.0)
    if abs(float(loop.C @ loop.B)) > 1e-12 * float(np.linalg.norm(loop.C) * np.linalg.norm(loop.B)):
        raise NumericError("twisting needs C B = 0 (relative degree >= 2)")
    CA = loop.C @ loop.A
    c1, c2 = float(c1), float(c2)
    segs = [Segment(c1 + c2, ("state", CA, 0.0), [(loop.C, 0.0, 1), (CA, 0.0, 1)]),
            Segment(c1 - c2, ("state", loop.C, 0.0), [(loop.C, 0.0, 1), (CA, 0.0, -1)])]
    guesses = []
    for s in hb:
        T = math.pi / s["frequency"]
        for f in (0.5, 0.4, 0.6, 0.3, 0.7):
            for g in (1.0, 0.8, 1.25):
                guesses.append([f * g * T, (1 - f) * g * T])
    return symmetric_orbit(loop, segs, guesses, what="orbit of the twisting loop")
