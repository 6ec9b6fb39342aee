"""Periodic orbits of loops that are not piecewise linear: super-twisting and the power relay.

The loop ``w' = A w + b n1`` with ``n1 = k1 |sigma|^{1/2} sign(sigma) + z``, ``z' = k2
sign(sigma)`` (super-twisting) or ``n1 = |sigma|^rho sign(sigma)`` (power relay; ``b``
carries ``M``).  On a symmetric orbit ``x(t + T) = -x(t)`` (``x = (w, z)``), ``sigma`` rises
through 0 at ``t = 0`` and falls through 0 at the half period ``T``, with ``sigma > 0`` in
between: there ``sign(sigma) = 1`` and the vector field is smooth *except* at the two ends,
where ``sigma^rho ~ t^rho`` is not differentiable.

Shooting.  Unknowns: ``x0`` on the section ``sigma = 0`` (coordinates in an orthonormal basis
``Q`` of ``ker C``) and ``T``; equations ``x(T) + x0 = 0`` (``sigma(T) = 0`` follows): as many
as unknowns, solved by Newton with a finite-difference Jacobian.  The switching time is thus
located as an unknown of the Newton system rather than by an event search.

The integrator.  ``x(T)`` is integrated in the variable ``s in [0, 1]`` with
``t = T I_q(s)``, ``I_q`` the regularised incomplete beta function ``B(q, q)`` (a polynomial:
``t ~ s^q`` near ``s = 0``, ``T - t ~ (1 - s)^q`` near ``s = 1``) and
``dt/ds = T s^{q-1} (1 - s)^{q-1} / B(q, q)``.  With ``sigma ~ c t`` near the ends,
``sigma^rho ~ c^rho s^{q rho}`` is smooth in ``s`` when ``q rho`` is an integer, so classical
RK4 with uniform steps in ``s`` keeps its fourth order: ``q = 2`` for ``rho = 1/2``
(super-twisting), ``q`` = the denominator of ``rho`` when it is at most 4; otherwise ``q = 4``
(``s^{4 rho}``: not smooth, but steeper gradings leave too few steps in the middle of the
half period; the error estimate shows what is reached).  The error
estimate is the difference to a second solve with twice the steps, reported beside the value.

Multipliers.  The Newton Jacobian gives ``Phi Q = d x(T)/d x0`` along the section at fixed
``T``; projecting along the arriving field ``f`` (``P = I - f C / (C f)``) and negating gives
the half-period map ``J = -P Phi`` on ``ker C``, whose eigenvalues are the multipliers (as in
:mod:`.switching`).
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from ...errors import NumericError
from ._linear import as_loop


def _grading(q):
    """``(g, dg)`` of ``t/T = I_q(s)``: ``dg = s^{q-1}(1-s)^{q-1}/B(q,q)``, ``g`` its integral
    (binomial form of the regularised incomplete beta function at integer ``q``)."""
    beta = math.factorial(q - 1) ** 2 / math.factorial(2 * q - 1)

    def g(s):
        return sum(math.comb(2 * q - 1, j) * s**j * (1 - s) ** (2 * q - 1 - j) for j in range(q, 2 * q))

    def dg(s):
        return s ** (q - 1) * (1 - s) ** (q - 1) / beta

    return g, dg


class _Loop:
    """The smooth half-period vector field (``sign(sigma) = +1``) and its RK4 integration."""

    def __init__(self, A, b, C, Cx, kind, k1=0.0, k2=0.0, rho=0.5):
        self.A, self.b, self.C, self.Cx = A, b, C, Cx
        self.kind, self.k1, self.k2, self.rho = kind, k1, k2, rho
        self.n = A.shape[0]
        self.dim = self.n + (1 if kind == "super_twisting" else 0)
        q = Fraction(rho).limit_denominator(1000).denominator
        self.q = max(2, min(q, 4))
        self.g, self.dg = _grading(self.q)

        # the field as one affine map and one column: x' = M x + e + bb phi(sigma), with
        # phi = k1 |sigma|^{1/2} sign(sigma) (super-twisting: M = [[A, b], [0, 0]] carries
        # the integral term z into w', e = (0, k2)) or |sigma|^rho sign(sigma) (M = A, e = 0)
        d = self.dim
        self.M = np.zeros((d, d))
        self.M[: self.n, : self.n] = A
        self.bb = np.zeros((d, 1))
        self.bb[: self.n, 0] = b
        self.e = np.zeros((d, 1))
        self.crow = np.zeros(d)
        self.crow[: self.n] = C
        if kind == "super_twisting":
            self.M[: self.n, self.n] = b
            self.e[self.n, 0] = k2

    def n1(self, X):
        w = X[: self.n]
        sig = self.C @ w
        if self.kind == "super_twisting":
            return self.k1 * np.sign(sig) * np.sqrt(np.abs(sig)) + X[self.n]
        return np.sign(sig) * np.abs(sig) ** self.rho

    def _phi(self, sig):
        if self.kind == "super_twisting":
            return self.k1 * np.copysign(np.sqrt(np.abs(sig)), sig)  # = k1 sign(sig) |sig|^(1/2)
        return np.sign(sig) * np.abs(sig) ** self.rho

    def f(self, X):
        """``x'`` for the columns of ``X`` (``sign(sigma)`` held at ``+1`` for ``z``)."""
        return self.M @ X + self.e + self.bb * self._phi(self.crow @ X)

    def integrate(self, X0, T, steps, keep=False):
        """``x(T)`` for each column of ``X0`` (its own ``T``), RK4 in ``s`` (module docstring);
        with ``keep``, also the states and times at the grid points (first column)."""
        h = 1.0 / steps
        X = X0.copy()
        traj = [(0.0, X[:, 0].copy())] if keep else None
        # dt/ds at the step's start, middle and end for every step and column, made at once
        T = np.atleast_1d(np.asarray(T, dtype=float))
        grid = h * np.arange(steps + 1)
        D = np.array([self.dg(x) for x in grid])[:, None] * T
        Dm = np.array([self.dg(x + h / 2) for x in grid[:-1]])[:, None] * T
        f = self.f
        for k in range(steps):
            d0, dm, d1 = D[k], Dm[k], D[k + 1]
            k1_ = d0 * f(X)
            k2_ = dm * f(X + (h / 2) * k1_)
            k3_ = dm * f(X + (h / 2) * k2_)
            k4_ = d1 * f(X + h * k3_)
            X = X + (h / 6) * (k1_ + 2 * k2_ + 2 * k3_ + k4_)
            if keep:
                traj.append((self.g(grid[k + 1]) * float(T[0]), X[:, 0].copy()))
        return (X, traj) if keep else X


def _section_basis(C, dim):
    row = np.zeros(dim)
    row[: C.size] = C
    _, _, Vt = np.linalg.svd(row.reshape(1, -1))
    return row, Vt[1:].T


def _solve(L, x0, T0, steps, tol=1e-13, maxiter=40):
    """Newton on ``x(T) + x0 = 0`` over (coordinates of ``x0`` in ``ker C``, ``T``)."""
    row, Q = _section_basis(L.C, L.dim)
    c = Q.T @ x0
    T = T0
    m = c.size
    for it in range(maxiter):
        # forward differences relative to each unknown (at least 1e-3 of the largest): a step
        # of 1e-7 where the orbit's coordinates are 1e-5 (a fast actuator) made the Jacobian a
        # poor one, Newton converge only linearly (21 iterations instead of 5) and the
        # multipliers taken from it wrong in the second digit (they must not depend on mu for
        # kappa/(s (mu s + 1)^2), a time scaling; now equal to 1e-2)
        scale_c = float(np.max(np.abs(c))) or 1.0
        eps_v = 1e-7 * np.maximum(np.abs(c), 1e-3 * scale_c) if m else np.zeros(0)
        eps_T = 1e-7 * T
        cols = [Q @ c] + [Q @ (c + ev * e) for ev, e in zip(eps_v, np.eye(m))] + [Q @ c]
        Ts = np.array([T] * (m + 1) + [T + eps_T])
        X0 = np.array(cols).T
        XT = L.integrate(X0, Ts, steps)
        R = XT + X0
        r0 = R[:, 0]
        Jm = np.empty((L.dim, m + 1))
        Jm[:, :m] = (R[:, 1:m + 1] - r0[:, None]) / eps_v[None, :] if m else Jm[:, :m]
        Jm[:, m] = (R[:, m + 1] - r0) / eps_T
        scale = max(1e-300, float(np.max(np.abs(X0[:, 0]))))
        if float(np.max(np.abs(r0))) <= tol * scale:
            return c, T, Jm, Q, row, it
        try:
            step = np.linalg.lstsq(Jm, -r0, rcond=None)[0]
        except np.linalg.LinAlgError:
            break
        # damped: keep T positive
        lam = 1.0
        while T + lam * step[m] <= 0.2 * T and lam > 1e-4:
            lam /= 2
        c = c + lam * step[:m]
        T = T + lam * step[m]
    raise NumericError(f"no periodic orbit of the {L.kind} loop: Newton on the shooting system "
                       f"did not converge (residual {float(np.max(np.abs(r0))):.2e})")


def _hermite_peak(ts, vals, ders):
    """Max of ``|v|`` from samples with exact derivatives (cubic Hermite on the interval where the
    derivative changes sign next to the largest sample)."""
    i = int(np.argmax(np.abs(vals)))
    best = abs(vals[i])
    for lo in (i - 1, i):
        hi = lo + 1
        if lo < 0 or hi >= len(ts) or not ders[lo] * ders[hi] < 0:
            continue
        h = ts[hi] - ts[lo]
        # p(x) = v0 h00 + h d0 h10 + v1 h01 + h d1 h11, x in [0, 1]; p'(x) = 0 is a quadratic
        v0, v1, d0, d1 = vals[lo], vals[hi], ders[lo] * h, ders[hi] * h
        a2 = 6 * v0 + 3 * d0 - 6 * v1 + 3 * d1
        a1 = -6 * v0 - 4 * d0 + 6 * v1 - 2 * d1
        a0 = d0
        for x in np.roots([a2, a1, a0]) if abs(a2) > 0 else [-a0 / a1]:
            if abs(np.imag(x)) < 1e-14 and 0 <= np.real(x) <= 1:
                x = float(np.real(x))
                p = (v0 * (2 * x**3 - 3 * x**2 + 1) + d0 * (x**3 - 2 * x**2 + x)
                     + v1 * (-2 * x**3 + 3 * x**2) + d1 * (x**3 - x**2))
                best = max(best, abs(p))
    return best


def _orbit(L, x0, T0, steps):
    c, T, Jm, Q, row, iters = _solve(L, x0, T0, steps)
    x0 = Q @ c
    XT, traj = L.integrate(x0.reshape(-1, 1), np.array([T]), steps, keep=True)
    ts = np.array([t for t, _ in traj])
    Xs = np.array([x for _, x in traj]).T
    sig = L.C @ Xs[: L.n]
    if np.any(sig[1:-1] <= 0):
        raise NumericError(f"no periodic orbit of the {L.kind} loop: sigma changes sign inside "
                           "the half period (not a unimodal symmetric orbit)")
    F = L.f(Xs)
    amp = {}
    for key, r in (("sigma", L.C), ("x", L.Cx)):
        amp[key] = _hermite_peak(ts, r @ Xs[: L.n], r @ F[: L.n])
    m = Q.shape[1]
    PhiQ = Jm[:, :m] - Q
    f = L.f(XT)[:, 0]
    P = np.eye(L.dim) - np.outer(f, row) / float(row @ f)
    mult = np.linalg.eigvals(Q.T @ (-P @ PhiQ)) if m else np.array([])
    pick = np.unique(np.linspace(0, len(ts) - 1, 65).astype(int))
    wave = {"t": [float(ts[i]) for i in pick], "sigma": [float(sig[i]) for i in pick]}
    return {"T": T, "amp": amp, "mult": mult, "x0": x0, "iterations": iters, "wave": wave}


def shooting_cycle(A, B, C, C_x=None, *, kind, k1=0.0, k2=0.0, exponent=0.5, gain=1.0,
                   hb=(), steps=400):
    """The symmetric periodic orbit (module docstring) with an error estimate.

    ``kind``: ``"super_twisting"`` (gains ``k1``, ``k2``) or ``"power_relay"`` (``exponent``
    ``rho`` and output level ``gain``); ``hb``: harmonic-balance solutions (``frequency``,
    ``amplitude``) used as starting points.  Returns a dict as the exact solvers do, plus
    ``frequency_error``, ``amplitude_error`` (difference to the run with ``2 steps``) and
    ``steps``.
    """
    base = as_loop(A, B, C, C_x)
    b = base.B * (float(gain) if kind == "power_relay" else 1.0)
    rho = 0.5 if kind == "super_twisting" else float(exponent)
    L = _Loop(base.A, b, base.C, base.C_x, kind, float(k1), float(k2), rho)
    n = L.n
    reasons = []
    for s in hb:
        w, a = float(s["frequency"]), float(s["amplitude"])
        # harmonic-balance start: sigma = a sin(w t) = Re(-i a e^{i w t}); the input's
        # fundamental is N1 (-i a), the state's W = (i w I - A)^{-1} b N1 (-i a)
        # (kappa(rho) of dsm_symbolic.analysis.describing.power.power_gain, in floats)
        kap = 2 * math.gamma(rho / 2 + 1) / (math.sqrt(math.pi) * math.gamma(rho / 2 + 1.5))
        if kind == "super_twisting":
            N1 = kap * float(k1) / math.sqrt(a) - 1j * 4 * float(k2) / (math.pi * a * w)
        else:
            N1 = kap * a ** (rho - 1)
        W = np.linalg.solve(1j * w * np.eye(n) - L.A, L.b * N1 * (-1j * a))
        w0 = np.real(W)
        x0 = np.zeros(L.dim)
        x0[:n] = w0 - (L.C @ w0) * L.C / float(L.C @ L.C)
        T0 = math.pi / w
        if kind == "super_twisting":
            x0[n] = -float(k2) * T0 / 2
        try:
            r1 = _orbit(L, x0, T0, steps)
            r2 = _orbit(L, r1["x0"], r1["T"], 2 * steps)
        except NumericError as exc:
            reasons.append(str(exc))
            continue
        T = r2["T"]
        mult = r2["mult"]
        return {"frequency": math.pi / T, "period": 2 * T, "half_period": T,
                "amplitude": r2["amp"]["sigma"], "amplitude_x": r2["amp"]["x"],
                "frequency_error": abs(math.pi / T - math.pi / r1["T"]),
                "amplitude_error": abs(r2["amp"]["sigma"] - r1["amp"]["sigma"]),
                "stable": bool(np.all(np.abs(mult) < 1.0)),
                "multipliers_abs": sorted((float(abs(m)) for m in mult), reverse=True),
                "steps": 2 * steps, "waveform": r2["wave"],
                "method": (f"shooting: Newton on x(T) = -x0, sigma(x0) = 0; RK4 in s with "
                           f"t = T I_{L.q}(s); error = difference to {steps} steps")}
    raise NumericError(reasons[0] if reasons else f"no periodic orbit of the {kind} loop: no "
                       "harmonic-balance solution to start from")
