"""The exact symmetric periodic orbit of the relay loop and its orbital stability.

Derivation (a Hamel/Tsypkin-type switching condition solved in the time domain).  A unimodal
symmetric orbit of ``w' = A w + B sign(C w)`` switches at ``sigma = 0`` every half period ``T``
and satisfies ``w(t + T) = -w(t)``.  Put the switch from ``u = -1`` to ``u = +1`` at ``t = 0``;
on ``(0, T)`` the input is ``+1`` and ``sigma > 0``.  With ``E = e^{A T}`` and
``Gamma = int_0^T e^{A s} B ds`` (both from one augmented exponential, see ``_linear``):

    w(T) = E w0 + Gamma = -w0   =>   (I + E) w0 = -Gamma   =>   w0 = -(I + E)^{-1} Gamma.

``I + E`` is singular iff ``e^{lambda T} = -1`` for an eigenvalue ``lambda`` of ``A``, which needs
``Re lambda = 0`` and ``Im lambda T`` an odd multiple of ``pi``.  A pure integrator
(``lambda = 0``, the paper's plant) gives the eigenvalue ``1 + e^0 = 2`` and is harmless; only
undamped oscillatory modes can make ``I + E`` singular, and then the solve fails loudly and that
``T`` is skipped.  The half period is a root of the scalar switching function

    phi(T) = C w0(T) = -C (I + e^{A T})^{-1} Gamma(T),

and a root is an orbit only if ``sigma(t) = C (e^{A t} w0 + Gamma(t)) > 0`` on ``(0, T)`` and the
switch is transversal (``u = +1`` consistent just after ``t = 0``).

Stability.  Let ``f- = A w(T) + B`` and ``f+ = A w(T) - B`` be the vector fields just before and
after the switch at ``T``.  The switching-time correction (saltation matrix, e.g. di Bernardo et
al., *Piecewise-smooth dynamical systems*, 2008, Sec. 2.5) is ``S = I + (f+ - f-) C / (C f-)``.
By the odd symmetry the switch at ``2T`` has the same ``S`` (both fields change sign), so the
monodromy matrix is ``(S E)^2`` and the half-period map composed with ``w -> -w`` has the
Jacobian ``J = -S E``.  ``E f(w0+) = f-`` and ``S f- = f+ = -f(w0+)``, so the flow direction is an
eigenvector of ``J`` with the trivial multiplier ``+1``; the orbit is orbitally stable iff every
other eigenvalue of ``J`` has modulus below one (the full-period multipliers are their squares).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ...errors import NumericError
from ._json import clean
from ._linear import RelayLoop, as_loop, extremum, safe_newton
from ..hb.numeric import _harmonic_balance


class NoPeriodicOrbit(NumericError):
    """The loop has no symmetric unimodal periodic orbit (or every candidate failed a check)."""


#: samples per half period for the sign check and the peak search
GRID = 256


def _w0(loop: RelayLoop, T: float):
    E, G = loop.exp_parts(T)
    w0 = -np.linalg.solve(np.eye(loop.n) + E, G)
    return w0, E, G


def switching_function(A, B, C, T):
    """``phi(T) = C w0(T)``; zero at the half period of a symmetric orbit (module docstring)."""
    loop = as_loop(A, B, C)
    return float(loop.C @ _w0(loop, float(T))[0])


def _phi(loop, T):
    try:
        w0, _, _ = _w0(loop, T)
    except np.linalg.LinAlgError:
        return math.nan
    return float(loop.C @ w0)


@dataclass
class LimitCycle:
    """A symmetric periodic orbit of the relay loop.

    Attributes
    ----------
    frequency : float
        ``pi / T`` (rad/s).
    period : float
        ``2 T``.
    half_period : float
        ``T``.
    amplitude_sigma, amplitude_x : float
        Peaks ``max |sigma|`` and ``max |x|`` over the orbit.
    stable : bool
        All nontrivial multipliers inside the unit circle.
    multipliers : ndarray
        Nontrivial eigenvalues of the half-period symmetric map ``J = -S e^{AT}`` (complex),
        by decreasing modulus.
    trivial_multiplier : complex
        The eigenvalue of ``J`` along the flow (``1`` up to rounding).
    initial_state : ndarray
        ``w0`` on ``sigma = 0`` at the switch to ``u = +1``.
    """

    loop: RelayLoop
    half_period: float
    initial_state: np.ndarray
    amplitude_sigma: float
    amplitude_x: float
    peak_time_sigma: float
    peak_time_x: float
    multipliers: np.ndarray
    trivial_multiplier: complex
    hb_frequency: float | None
    candidates: list = field(default_factory=list)

    @property
    def period(self) -> float:
        return 2 * self.half_period

    @property
    def frequency(self) -> float:
        return math.pi / self.half_period

    @property
    def stable(self) -> bool:
        return bool(np.all(np.abs(self.multipliers) < 1.0))

    @property
    def multipliers_full_period(self):
        return self.multipliers**2

    def state(self, t):
        """Exact state at time ``t`` (any real ``t``, using the period and the symmetry)."""
        t = float(t) % self.period
        sign = 1.0
        if t >= self.half_period:
            t -= self.half_period
            sign = -1.0
        return sign * self.loop.flow(self.initial_state, 1.0, t)

    def waveform(self, n: int = 512):
        """``times`` (``n`` points over one period ``[0, 2T)``), ``sigma``, ``x`` and ``u``."""
        n = max(2, int(n))
        if n % 2:
            n += 1
        half = n // 2
        h = self.half_period / half
        E, G = self.loop.exp_parts(h)
        w = self.initial_state.copy()
        W = np.empty((half, self.loop.n))
        for i in range(half):
            W[i] = w
            w = E @ w + G
        W = np.vstack([W, -W])
        times = np.arange(n) * h
        return {"times": times, "sigma": W @ self.loop.C, "x": W @ self.loop.C_x,
                "u": np.where(np.arange(n) < half, 1.0, -1.0)}

    def to_json(self, waveform: bool = False):
        d = {
            "periodic_orbit": True,
            "frequency": self.frequency, "period": self.period, "half_period": self.half_period,
            "amplitude_sigma": self.amplitude_sigma, "amplitude_x": self.amplitude_x,
            "peak_time_sigma": self.peak_time_sigma, "peak_time_x": self.peak_time_x,
            "stable": self.stable,
            "multipliers": [complex(m) for m in self.multipliers],
            "multipliers_abs": [float(abs(m)) for m in self.multipliers],
            "multipliers_full_period_abs": [float(abs(m) ** 2) for m in self.multipliers],
            "trivial_multiplier": complex(self.trivial_multiplier),
            "initial_state": self.initial_state,
            "hb_frequency": self.hb_frequency,
            "stability_map": "half-period map with the symmetry w -> -w, J = -S e^{AT} (saltation S)",
            "candidates": self.candidates,
        }
        if waveform:
            d["waveform"] = {k: v for k, v in self.waveform().items()}
        return clean(d)


# --------------------------------------------------------------------------- search


class _Phi:
    """``phi(T)`` and ``phi'(T)`` with a cache (every value costs one exponential).

    ``(I + E) w0 = -Gamma`` differentiated in ``T`` with ``E' = A E`` and ``Gamma' = E B`` gives
    ``w0' = -(I + E)^{-1} E (A w0 + B)`` (``A`` and ``E`` commute), so ``phi' = C w0'``.
    """

    def __init__(self, loop):
        self.loop = loop
        self.cache = {}

    def value(self, T):
        if T not in self.cache:
            self.cache[T] = self._eval(T)
        return self.cache[T][0]

    def fdf(self, T):
        v = self._eval(T)
        self.cache[T] = v
        return v

    def _eval(self, T):
        loop = self.loop
        n = loop.n
        Et = loop.exp_aug(T)
        E, G = Et[:n, :n], Et[:n, n]
        try:
            Minv = np.linalg.inv(np.eye(n) + E)  # one factorisation for both right-hand sides
        except np.linalg.LinAlgError:
            return math.nan, math.nan
        w0 = -(Minv @ G)
        dw0 = -(Minv @ (E @ (loop.A @ w0 + loop.B)))
        return float(loop.C @ w0), float(loop.C @ dw0)


def _sign_changes(phi, grid):
    vals = [phi.value(T) for T in grid]
    return [(a, b, fa, fb) for a, b, fa, fb in zip(grid[:-1], grid[1:], vals[:-1], vals[1:])
            if math.isfinite(fa) and math.isfinite(fb) and fa * fb < 0]


def _bracket_stream(phi, T0s, T_max):
    """Brackets of sign changes of ``phi``: first close to each estimate ``T0`` (ratios 1.15),
    then on wider log grids; nearest first, each bracket once."""
    done = set()
    for ratio, k in ((1.15, 1), (1.15, 4), (1.25, 25)):
        for T0 in T0s:
            grid = [T0 * ratio**j for j in range(-k, k + 1)]
            grid = [T for T in grid if T <= T_max]
            if len(grid) < 2:
                continue
            br = _sign_changes(phi, grid)
            br.sort(key=lambda b: abs(math.log(math.sqrt(b[0] * b[1]) / T0)))
            for b in br:
                key = (round(b[0] / T0, 9), round(b[1] / T0, 9))
                if key not in done:
                    done.add(key)
                    yield b


def _default_grid(loop, T_max):
    ev = np.abs(np.linalg.eigvals(loop.A))
    nz = ev[ev > 1e-12 * max(ev.max(), 1e-300)] if ev.size else ev
    rho = float(nz.max()) if nz.size else 1.0
    rmin = float(nz.min()) if nz.size else 1.0
    lo, hi = 0.01 / rho, min(T_max, 100.0 / rmin)
    return list(np.geomspace(lo, hi, 160)) if hi > lo else []


def _check_candidate(loop, T):
    """Build and check the orbit with half period ``T``; returns (ok, reason, data)."""
    try:
        w0, E, G = _w0(loop, T)
    except np.linalg.LinAlgError:
        return False, "I + e^{AT} is singular", None
    if not np.any(w0):
        return False, "w0 = 0 (trivial)", None
    if 1.0 not in loop.consistent_inputs(w0):
        return False, "sigma does not leave 0 upward under u = +1 (not a transversal switch)", None
    # Sample sigma and sigma' exactly on a grid of the half period.
    h = T / GRID
    W = loop.grid_states(w0, 1.0, h, GRID + 1)
    sig = W @ loop.C
    dsig = (W @ loop.A.T + loop.B) @ loop.C
    # The residual of the switching condition against the size of sigma on the orbit (a sign
    # change of phi across a pole leaves a large residual).
    scale = float(np.max(np.abs(sig)))
    if not scale > 0 or abs(sig[0]) > 1e-9 * scale:
        return False, f"switching condition residual |C w0| = {abs(sig[0]):.1e} (a pole of phi)", None
    if np.any(sig[1:GRID] <= 0):
        i = int(np.argmax(sig[1:GRID] <= 0)) + 1
        return False, f"sigma changes sign inside the half period (t={i * h:.6g})", None
    # Local minima between samples: sigma' goes from negative to positive.
    for i in np.nonzero((dsig[:-1] < 0) & (dsig[1:] > 0))[0]:
        tm, vm = extremum(loop, W[i], 1.0, loop.C, i * h, h, want="min", w_end=W[i + 1])
        if vm <= 0:
            return False, f"sigma touches or crosses 0 inside the half period (t={tm:.6g})", None
    return True, "", (w0, E, W, h)


def _peak(loop, W, h, row):
    """``max |row . w(t)|`` over ``[0, T]``: grid maximum refined on the exact solution.

    The slope ``r'`` at the best grid point tells which neighbouring interval holds the
    extremum; one safeguarded Newton search there (started at the Hermite estimate) refines it.
    """
    vals = W @ row
    i = int(np.argmax(np.abs(vals)))
    s = 1.0 if vals[i] >= 0 else -1.0
    best_t, best_v = i * h, abs(vals[i])
    slope = s * float(row @ loop.rhs(W[i], 1.0))
    a = i if slope > 0 else i - 1
    if 0 <= a < len(vals) - 1:
        t, v = extremum(loop, W[a], 1.0, s * row, a * h, h, want="max", w_end=W[a + 1])
        if v > best_v:
            best_t, best_v = t, v
    return best_t, best_v


def _multipliers(loop, w0, E):
    wT = -w0
    fm = loop.rhs(wT, 1.0)
    fp = loop.rhs(wT, -1.0)
    cf = float(loop.C @ fm)
    if abs(cf) <= 1e-12 * float(np.abs(loop.C) @ np.abs(fm)):
        raise NumericError("the switch at the half period is not transversal (C f = 0): no saltation matrix")
    S = np.eye(loop.n) + np.outer(fp - fm, loop.C) / cf
    J = -S @ E
    ev = np.linalg.eigvals(J)
    k = int(np.argmin(np.abs(ev - 1.0)))
    trivial = ev[k]
    rest = np.delete(ev, k)
    rest = rest[np.argsort(-np.abs(rest), kind="stable")]
    return trivial, rest


def limit_cycle(A, B, C, C_x=None, *, relay_amplitude=1.0, T_max=None, hb=None):
    """The exact symmetric periodic orbit of ``w' = A w + B M sign(C w)``.

    Parameters
    ----------
    A, B, C : array_like
        The loop (shapes (n, n), (n, 1), (1, n)).
    C_x : array_like, optional
        Row of the plant output ``x`` (default ``C``).
    relay_amplitude : float
        ``M`` of the relay ``n(sigma) = M sign(sigma)`` (default 1).
    T_max : float, optional
        Largest half period considered (default: no limit beyond the search grids).
    hb : list of HBSolution, optional
        Precomputed harmonic balance (saves its cost in parameter sweeps).

    Returns
    -------
    LimitCycle

    Raises
    ------
    NoPeriodicOrbit
        No root of the switching function passes all checks (the message lists the rejected
        candidates).

    Notes
    -----
    The candidates are the roots of ``phi`` bracketed on log grids around the harmonic-balance
    estimates ``pi / w_HB`` (ratios 1.15 then 1.25; without a harmonic-balance solution, a grid
    spanning the time scales of ``A``), refined inside each bracket by Newton steps on
    ``phi, phi'`` safeguarded by bisection (the bracket is kept, as in ``brentq``, to
    ``1e-14`` relative); they are tried nearest-first and the first one that passes every
    check (switching residual, transversality, ``sigma > 0`` strictly inside, trivial
    multiplier 1) is returned.  ``candidates`` lists the rejected ones with the reason.
    """
    M = float(relay_amplitude)
    if not M > 0:
        raise NumericError(f"relay_amplitude={relay_amplitude!r} must be positive")
    loop = as_loop(A, B, C, C_x)
    if M != 1.0:
        loop = RelayLoop(loop.A, loop.B * M, loop.C, loop.C_x)
    T_max = math.inf if T_max is None else float(T_max)
    sols = _harmonic_balance(loop) if hb is None else hb
    T0s = [math.pi / s.frequency for s in sorted(sols, key=lambda s: not s.stable)]
    phi = _Phi(loop)

    def fallback():
        yield from _sign_changes(phi, _default_grid(loop, T_max))

    tried = []
    seen = []
    any_bracket = False
    for stream in (_bracket_stream(phi, T0s, T_max), fallback()):
        for a, b, fa, fb in stream:
            any_bracket = True
            T = safe_newton(phi.fdf, a, b, fa, fb, rtol=1e-14, x0=a - fa * (b - a) / (fb - fa))
            if not (math.isfinite(T) and a <= T <= b):
                continue
            if any(abs(T - s) <= 1e-12 * T for s in seen):
                continue
            seen.append(T)
            lc = _accepted_orbit(loop, T, sols, tried)
            if lc is not None:
                return lc
        if tried:
            break  # brackets near the estimates existed but all failed; the fallback below
    if not any_bracket:
        raise NoPeriodicOrbit("no periodic orbit: the switching function C w0(T) has no sign change "
                              "(no symmetric unimodal orbit)")
    why = "; ".join(f"T={c['half_period']:.6g}: {c['rejected']}" for c in tried[:3])
    raise NoPeriodicOrbit(f"no periodic orbit: every candidate half period was rejected ({why})")


def _accepted_orbit(loop, T, sols, tried):
    """The orbit of the candidate half period ``T`` if it passes every check, else None (the
    candidate is recorded in ``tried`` either way)."""
    ok, reason, data = _check_candidate(loop, T)
    if not ok:
        tried.append({"half_period": T, "rejected": reason})
        return None
    w0, E, W, h = data
    ts, vs = _peak(loop, W, h, loop.C)
    tx, vx = _peak(loop, W, h, loop.C_x)
    trivial, mult = _multipliers(loop, w0, E)
    if abs(trivial - 1.0) > 1e-6:
        tried.append({"half_period": T, "rejected": f"trivial multiplier {trivial:.6g} != 1"})
        return None
    tried.append({"half_period": T, "accepted": True})
    return LimitCycle(loop, T, w0, vs, vx, ts, tx, mult, complex(trivial),
                      sols[0].frequency if sols else None, tried)
