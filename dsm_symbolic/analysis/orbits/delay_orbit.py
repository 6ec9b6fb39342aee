"""Exact symmetric orbits of the relay loop with an input delay, on every branch, and their
Poincare multipliers.

The loop is ``w' = A w + B u`` with ``u(t) = sign(sigma(t - theta))``, ``sigma = C w`` (the
relay's amplitude inside ``B``).

Derivation of the orbit.  On a symmetric orbit with half period ``h`` (``sigma(t + h) =
-sigma(t)``, ``sigma`` rising through 0 at ``t = 0`` and positive on ``(0, h)``) write
``theta = j h + phi`` with ``j = floor(theta/h)`` and ``0 < phi < h``.  Then
``sigma(t - theta) = (-1)^j sigma(t - phi)``, so with ``s = (-1)^j`` the input on the half
period is ``-s`` on ``(0, phi)`` and ``+s`` on ``(phi, h)``: ``j`` crossings of ``sigma`` are
pending (not yet felt at the input) besides the current one.  ``j = 0`` is the slow orbit
(``h > theta``); ``j >= 1`` are the fast ones of the higher harmonic-balance branches.  With
the exact flows ``E_1 = e^{A phi}``, ``E_2 = e^{A (h - phi)}`` and ``Gamma_1``, ``Gamma_2``
(:mod:`._linear`), ``w(h) = Phi w0 + psi`` with ``Phi = E_2 E_1``,
``psi = -s E_2 Gamma_1 + s Gamma_2``, and ``w(h) = -w0`` gives
``w0 = -(I + Phi)^{-1} psi``; the half period is a root of the scalar ``C w0(h) = 0`` on
``theta/(j + 1) < h < theta/j``.  A root is an orbit only if ``sigma > 0`` on a fine grid of
exact states inside ``(0, h)`` and the crossing at ``h`` is transversal
(:func:`.switching._check`).

Derivation of the multipliers.  The future of the delayed loop is fixed by the state ``w``
and the times of the pending crossings, so the Poincare map on the section ``sigma = 0``
(rising) is finite-dimensional: ``(dw, dt_1 .. dt_j)`` with ``dw`` in ``ker C`` and the
``k``-th past crossing at ``-k h + dt_k``.  Over one half period only the crossing ``k = j``
is felt (at ``phi + dt_j``); the input jumps from ``-s`` to ``+s`` there, so a later switch
leaves the perturbation ``E_1 dw + (f_- - f_+) dt_j = E_1 dw - 2 s B dt_j``.  Then
``y = E_2 (E_1 dw - 2 s B dt_j)``, the next crossing moves by ``dh = -C y/(C f_h)``
(``f_h = A w(h) + s B``), and on the new section (negated by the symmetry ``w -> -w``)

    dw' = -(y + f_h dh),     dt'_1 = -dh,     dt'_k = dt_{k-1} - dh   (k = 2 .. j)

(the crossing at ``0`` becomes the first past one; the one felt at ``phi`` drops out).  The
eigenvalues of this linear map (``dw`` in an orthonormal basis of ``ker C``) are the
half-period multipliers; the orbit is orbitally stable iff all have modulus below one.  For
``j = 0`` this is the map of :func:`.switching._multipliers` (time event, ``S = I``).
"""

from __future__ import annotations

import math

import numpy as np

from ...errors import NumericError
from ._linear import RelayLoop, as_loop
from .switching import Segment, _check

CRITERION = ("exact orbit: Poincare multipliers of the half-period map on (state, pending "
             "crossing times), all of modulus < 1")


def _pieces(h, theta, j):
    phi = theta - j * h
    return phi, (1.0 if j % 2 == 0 else -1.0)


def _w0(loop, h, theta, j):
    phi, s = _pieces(h, theta, j)
    E1, G1 = loop.exp_parts(phi)
    E2, G2 = loop.exp_parts(h - phi)
    Phi = E2 @ E1
    psi = -s * (E2 @ G1) + s * G2
    return -np.linalg.solve(np.eye(loop.n) + Phi, psi), phi, s, E1, E2


def _phi(loop, h, theta, j):
    try:
        return float(loop.C @ _w0(loop, h, theta, j)[0])
    except np.linalg.LinAlgError:
        return math.nan


def _candidates(loop, theta, j, h0):
    """Roots of ``C w0(h)`` on the branch ``j`` (a grid scan, then ``brentq``), nearest to
    the harmonic-balance estimate ``h0`` first."""
    from scipy.optimize import brentq

    lo = theta / (j + 1)
    hi = theta / j if j else max(4 * h0, 4 * theta)
    lo, hi = lo * (1 + 1e-9), hi * (1 - 1e-9)
    if j == 0:
        lo = max(lo, h0 / 4)
    grid = np.geomspace(lo, hi, 257)
    vals = [_phi(loop, float(h), theta, j) for h in grid]
    roots = []
    for a, b, fa, fb in zip(grid[:-1], grid[1:], vals[:-1], vals[1:]):
        if math.isfinite(fa) and math.isfinite(fb) and fa * fb < 0:
            roots.append(brentq(lambda h: _phi(loop, h, theta, j), a, b, xtol=1e-15 * b, rtol=1e-15))
    return sorted(roots, key=lambda h: abs(math.log(h / h0)))


def _multipliers(loop, w0, h, phi, s, j, E1, E2):
    """Eigenvalues of the half-period map on ``(dw in ker C, dt_1 .. dt_j)`` (module
    docstring)."""
    n = loop.n
    _, _, Vt = np.linalg.svd(loop.C.reshape(1, -1))
    Q = Vt[1:].T  # orthonormal basis of ker C, n x (n - 1)
    f_h = loop.A @ (-w0) + s * loop.B
    cf = float(loop.C @ f_h)
    k = n - 1 + j
    J = np.zeros((k, k))
    for col in range(k):
        dw = Q[:, col] if col < n - 1 else np.zeros(n)
        dt = np.zeros(j)
        if col >= n - 1:
            dt[col - (n - 1)] = 1.0
        y = E2 @ (E1 @ dw - (2 * s * loop.B * dt[-1] if j else 0.0))
        dh = -float(loop.C @ y) / cf
        J[:n - 1, col] = Q.T @ (-(y + f_h * dh))
        if j:
            J[n - 1, col] = -dh
            J[n:, col] = dt[:-1] - dh
    return np.linalg.eigvals(J) if k else np.array([])


def _orbit(loop, theta, h, j):
    """The orbit with half period ``h`` on branch ``j`` after every check, or a reason."""
    w0, phi, s, E1, E2 = _w0(loop, h, theta, j)
    segs = [Segment(-s, ("time", phi), [(loop.C, 0.0, 1)]),
            Segment(s, ("state", loop.C, 0.0), [(loop.C, 0.0, 1)])]
    ok, why, data = _check(loop, segs, w0, [phi, h - phi])
    if not ok:
        return None, why
    # relative checks (the generic ones are absolute): the switching residual against the
    # orbit's sigma, and sigma far above the rounding of C w0 taken componentwise,
    # eps |C| |w0| cond(I + Phi) (the flows are balanced exponentials, accurate per component:
    # a fast orbit at theta = 1e-9 with sigma ~ 1e-29 agrees with a 60-digit computation to
    # 3e-16, tests/test_delay_orbits.py; a normwise bound would reject it)
    size = max(float(np.max(np.abs(data["waveform"]["sigma"]))), data["amplitude"])
    rounding = 1e-16 * float(np.abs(loop.C) @ np.abs(w0)) * np.linalg.cond(np.eye(loop.n) + E2 @ E1)
    if not size > 1e8 * rounding:
        return None, f"sigma ({size:.1e}) is not resolved above the rounding of the states"
    if abs(float(loop.C @ w0)) > 1e-9 * size:
        return None, "switching residual above 1e-9 of the orbit's sigma"
    mult = _multipliers(loop, w0, h, phi, s, j, E1, E2)
    data.update(stable=bool(np.all(np.abs(mult) < 1.0)),
                multipliers_abs=sorted((float(abs(m)) for m in mult), reverse=True),
                pending_crossings=j, criterion=CRITERION,
                method="switching condition C w0(h) = 0 with w0 = -(I + Phi)^{-1} psi (exact "
                       "flows, theta = j h + phi), multipliers of the map on (state, pending "
                       "crossing times)")
    return data, ""


def delay_relay_orbit(loop: RelayLoop, theta, h0):
    """The exact orbit nearest to the half period ``h0`` (a harmonic-balance estimate
    ``pi/w``), on the branch ``j = floor(theta/h0)`` or a neighbouring one."""
    theta = float(theta)
    j0 = int(math.floor(theta / h0))
    reasons = []
    for j in dict.fromkeys([j0, j0 - 1, j0 + 1]):
        if j < 0:
            continue
        for h in _candidates(loop, theta, j, h0):
            data, why = _orbit(loop, theta, h, j)
            if data is not None:
                return data
            reasons.append(why)
    raise NumericError("no periodic orbit of the relay loop with delay near T = "
                       f"{h0:.6g}: " + ("; ".join(dict.fromkeys(reasons)) or "C w0(T) has no root")[:200])


def delay_relay_orbits(A, B, C, C_x=None, *, delay, relay_amplitude=1.0, hb=()):
    """One entry per harmonic-balance solution (same order): the exact orbit's dict (with
    ``hb_frequency``) or ``None``, and the list of reasons for the ``None``s."""
    if not float(delay) > 0:
        raise NumericError(f"delay={delay!r} must be positive")
    base = as_loop(A, B, C, C_x)
    loop = RelayLoop(base.A, base.B * float(relay_amplitude), base.C, base.C_x)
    out, notes = [], []
    for s in hb:
        try:
            data = delay_relay_orbit(loop, delay, math.pi / s["frequency"])
            data["hb_frequency"] = s["frequency"]
            if any(d is not None and abs(d["half_period"] - data["half_period"])
                   <= 1e-9 * data["half_period"] for d in out):
                raise NumericError(f"the orbit near w = {s['frequency']:.6g} is that of another balance")
            out.append(data)
        except NumericError as exc:
            out.append(None)
            notes.append(str(exc).splitlines()[0])
    return out, notes
