"""Shared linear-algebra layer of the numeric package: validated loops and exact flows.

Every numeric routine works on the relay loop

    w' = A w + B n(sigma),   sigma = C w,   x = C_x w,

with ``n = sign`` (amplitude 1).  Between two switches the input ``u = n(sigma)`` is a constant
``u in {-1, +1}`` and the solution is known in closed form.  With the augmented matrix

    M_u = [[A, B u], [0, 0]]   ((n+1) x (n+1)),

``d/dt (w, 1) = M_u (w, 1)``, hence ``(w(t), 1) = expm(M_u t) (w(0), 1)``: the top-left block of
``expm(M_1 t)`` is ``e^{A t}`` and the top-right column is ``Gamma(t) = int_0^t e^{A s} B ds``
(Van Loan, "Computing integrals involving the matrix exponential", IEEE TAC 1978).  This needs no
inverse of ``A`` and so holds for a singular ``A`` (the paper's integrator plant) as well.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ...errors import NumericError


# --------------------------------------------------------------------------- expm
#
# scipy.linalg.expm calls multithreaded BLAS for its matrix products; for the 3x3..6x6
# matrices used here the thread hand-off of OpenBLAS dominates and, on a loaded machine, turns
# 20 us into milliseconds.  This is the same algorithm (Higham, "The scaling and squaring
# method for the matrix exponential revisited", SIAM J. Matrix Anal. Appl. 26, 2005: Pade
# degree 3..13 chosen by the 1-norm, scaling by 2^-s, s squarings) on NumPy's small-matrix
# products, applied to a diagonally balanced copy (scipy.linalg.matrix_balance, exact powers of
# two), expm(M t) = D expm(D^-1 M D t) D^-1.

_THETA = ((3, 1.495585217958292e-2), (5, 2.539398330063230e-1), (7, 9.504178996162932e-1),
          (9, 2.097847961257068e0))
_THETA13 = 5.371920351148152e0
_PADE = {
    3: (120.0, 60.0, 12.0, 1.0),
    5: (30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0),
    7: (17297280.0, 8648640.0, 1995840.0, 277200.0, 25200.0, 1512.0, 56.0, 1.0),
    9: (17643225600.0, 8821612800.0, 2075673600.0, 302702400.0, 30270240.0, 2162160.0,
        110880.0, 3960.0, 90.0, 1.0),
    13: (64764752532480000.0, 32382376266240000.0, 7771770303897600.0, 1187353796428800.0,
         129060195264000.0, 10559470521600.0, 670442572800.0, 33522128640.0, 1323241920.0,
         40840800.0, 960960.0, 16380.0, 182.0, 1.0),
}


def expm_small(X):
    """``e^X`` for a small dense matrix (module comment above)."""
    n = X.shape[0]
    ident = np.eye(n)
    # the array methods, not np.max/np.sum: the same reductions without NumPy's Python-level
    # dispatch, which costs more than the 5x5 arithmetic (expm_small runs once per flow)
    norm = float(np.abs(X).sum(axis=0).max()) if n else 0.0
    if norm == 0.0:
        return ident.copy()
    X2 = X @ X
    for m, theta in _THETA:
        if norm <= theta:
            b = _PADE[m]
            U = b[1] * ident
            V = b[0] * ident
            P = ident
            for k in range(1, m // 2 + 1):
                P = P @ X2
                U = U + b[2 * k + 1] * P
                V = V + b[2 * k] * P
            U = X @ U
            return np.linalg.solve(V - U, V + U)
    s = max(0, int(math.ceil(math.log2(norm / _THETA13))))
    if s:
        X = X / 2.0**s
        X2 = X2 / 4.0**s
    b = _PADE[13]
    X4 = X2 @ X2
    X6 = X4 @ X2
    U = X @ (X6 @ (b[13] * X6 + b[11] * X4 + b[9] * X2) + b[7] * X6 + b[5] * X4 + b[3] * X2 + b[1] * ident)
    V = X6 @ (b[12] * X6 + b[10] * X4 + b[8] * X2) + b[6] * X6 + b[4] * X4 + b[2] * X2 + b[0] * ident
    R = np.linalg.solve(V - U, V + U)
    for _ in range(s):
        R = R @ R
    return R


def _array(name, value, ndim_shape):
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise NumericError(f"matrix {name} is not numeric: {exc}") from None
    if not np.all(np.isfinite(arr)):
        raise NumericError(f"matrix {name} has a non-finite entry")
    return arr


def balance(M, radix=2.0):
    """Diagonal balancing ``Mb = D^-1 M D`` with ``D = diag(d)``, ``d`` powers of ``radix``.

    The Parlett-Reinsch iteration (as in LAPACK's gebal without permutation): scale row and
    column ``i`` until their off-diagonal 1-norms are within a factor ``radix``.  Powers of two
    make the scaling exact, so ``expm(M t) = D expm(Mb t) D^-1`` loses nothing.  Written here
    rather than imported because importing scipy.linalg costs ~0.3 s, more than all the orbits.
    """
    Mb = np.array(M, dtype=float, copy=True)
    n = Mb.shape[0]
    d = np.ones(n)
    sq = radix * radix
    for _ in range(100):
        done = True
        for i in range(n):
            c = float(np.sum(np.abs(Mb[:, i])) - abs(Mb[i, i]))
            r = float(np.sum(np.abs(Mb[i, :])) - abs(Mb[i, i]))
            if c == 0.0 or r == 0.0:
                continue
            g, f, s0 = r / radix, 1.0, c + r
            while c < g:
                f *= radix
                c *= sq
            g = r * radix
            while c > g:
                f /= radix
                c /= sq
            if (c + r / f) < 0.95 * s0 * 1.0 and f != 1.0:
                done = False
                d[i] *= f
                Mb[i, :] /= f
                Mb[:, i] *= f
        if done:
            break
    return Mb, d


@dataclass(frozen=True)
class RelayLoop:
    """A validated SISO relay loop ``w' = A w + B sign(C w)`` with an extra output ``x = C_x w``.

    Attributes
    ----------
    A : ndarray, shape (n, n)
    B : ndarray, shape (n,)
    C : ndarray, shape (n,)
    C_x : ndarray, shape (n,)
        Row of the plant output (``C`` if not given).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    C_x: np.ndarray

    @property
    def n(self) -> int:
        return self.A.shape[0]

    @cached_property
    def _balanced(self):
        """``(Mb, d)`` with ``M_1 = diag(d) Mb diag(d)^-1`` (``d`` powers of two)."""
        return balance(self.augmented(1.0))

    def exp_aug(self, t: float) -> np.ndarray:
        """``expm(M_1 t)``: ``[[e^{At}, Gamma(t)], [0, 1]]``."""
        Mb, d = self._balanced
        return d[:, None] * expm_small(Mb * t) / d[None, :]

    def augmented(self, u: float) -> np.ndarray:
        """``M_u = [[A, B u], [0, 0]]``."""
        n = self.n
        M = np.zeros((n + 1, n + 1))
        M[:n, :n] = self.A
        M[:n, n] = self.B * u
        return M

    def grid_states(self, w0: np.ndarray, u: float, h: float, count: int) -> np.ndarray:
        """Exact states ``w(i h)``, ``i = 0 .. count - 1``, with the input held at ``u``.

        One exponential ``Et = expm(M_u h)`` and repeated doubling: the rows ``i < 2^k`` are
        mapped by ``Et^{2^k}`` to the rows ``2^k .. 2^{k+1} - 1`` (``Et^{a+b} = Et^a Et^b``).
        """
        n = self.n
        Et = self.exp_aug(h)
        if u != 1.0:
            Et = Et.copy()
            Et[:n, n] *= u
        V = np.empty((count, n + 1))
        V[0, :n] = w0
        V[0, n] = 1.0
        have = 1
        P = Et
        while have < count:
            take = min(have, count - have)
            V[have:have + take] = V[:take] @ P.T
            have += take
            if have < count:
                P = P @ P
        return V[:, :n]

    def exp_parts(self, t: float):
        """``(e^{A t}, Gamma(t))`` with ``Gamma(t) = int_0^t e^{A s} B ds`` from one ``expm``."""
        E = self.exp_aug(t)
        n = self.n
        return E[:n, :n], E[:n, n]

    def flow(self, w: np.ndarray, u: float, t: float) -> np.ndarray:
        """Exact state after time ``t`` with the input held at ``u``: ``e^{At} w + Gamma(t) u``."""
        E, G = self.exp_parts(t)
        return E @ w + G * u

    def rhs(self, w: np.ndarray, u: float) -> np.ndarray:
        return self.A @ w + self.B * u

    def spectral_radius(self) -> float:
        return float(np.max(np.abs(np.linalg.eigvals(self.A)))) if self.n else 0.0

    def sigma_taylor(self, w: np.ndarray, u: float, order: int | None = None) -> list:
        """``sigma^{(k)}(0+)`` for ``k = 0 .. order`` with the input held at ``u``.

        For constant ``u``: ``w^{(k)} = A^k w + A^{k-1} B u`` (k >= 1), hence
        ``sigma^{(k)} = C A^k w + u C A^{k-1} B``.
        """
        order = self.n if order is None else order
        out = [float(self.C @ w)]
        v = w.copy()
        b = self.B.copy()
        for _ in range(order):
            v = self.A @ v
            out.append(float(self.C @ v + u * (self.C @ b)))
            b = self.A @ b
        return out

    def consistent_inputs(self, w: np.ndarray) -> list:
        """Inputs ``u in {+1, -1}`` consistent with ``u = sign(sigma)`` just after a state on
        ``sigma = 0``.

        ``u`` is consistent if the first non-vanishing derivative ``sigma^{(k)}(0+)`` (input held
        at ``u``) has the sign of ``u``, i.e. ``sigma`` leaves the surface to the side where the
        relay indeed outputs ``u``.  A derivative counts as vanishing when it is below
        ``1e-9`` of the size of its two terms (``|C A^k w| + |C A^{k-1} B|``).  No consistent
        input means both inputs push ``sigma`` back to zero: a Filippov sliding mode.
        """
        res = []
        for u in (1.0, -1.0):
            v = w.copy()
            b = self.B.copy()
            sign = 0.0
            for _ in range(self.n):
                v = self.A @ v
                a, c = float(self.C @ v), float(self.C @ b) * u
                scale = abs(a) + abs(c)
                val = a + c
                b = self.A @ b
                if scale > 0 and abs(val) > 1e-9 * scale:
                    sign = math.copysign(1.0, val)
                    break
            if sign == u:
                res.append(u)
        return res


def as_loop(A, B, C, C_x=None) -> RelayLoop:
    """Validate and normalise ``(A, B, C, C_x)``; raises :class:`NumericError` with one line."""
    A = _array("A", A, 2)
    if A.ndim != 2 or A.shape[0] != A.shape[1] or A.shape[0] == 0:
        raise NumericError(f"matrix A has shape {A.shape}, expected (n, n) with n >= 1")
    n = A.shape[0]
    B = _array("B", B, 1)
    if B.size != n or (B.ndim == 2 and B.shape[1] != 1 and B.shape[0] != 1):
        raise NumericError(f"matrix B has shape {B.shape}, expected ({n}, 1)")
    C = _array("C", C, 1)
    if C.size != n:
        raise NumericError(f"matrix C has shape {C.shape}, expected (1, {n})")
    if C_x is None:
        Cx = C.reshape(n).copy()
    else:
        Cx = _array("C_x", C_x, 1)
        if Cx.size != n:
            raise NumericError(f"matrix C_x has shape {Cx.shape}, expected (1, {n})")
    B = B.reshape(n)
    C = C.reshape(n)
    Cx = Cx.reshape(n)
    if not np.any(B):
        raise NumericError("matrix B is zero: the relay does not act on the loop")
    if not np.any(C):
        raise NumericError("matrix C is zero: sigma does not depend on the state")
    return RelayLoop(A, B, C, Cx)


def safe_newton(fdf, a, b, fa, fb, rtol=1e-15, xtol=0.0, maxiter=100, x0=None):
    """Root of ``f`` in the bracket ``[a, b]`` (``fa * fb < 0``) by Newton steps safeguarded by
    bisection (``rtsafe``, Press et al., *Numerical Recipes*, Sec. 9.4).

    ``fdf(x)`` returns ``(f(x), f'(x))``; ``x0`` is an optional first guess inside the bracket.  The bracket is kept, so the iteration cannot leave
    it; it stops when the step is below ``xtol + rtol * |x|`` or the bracket is that narrow.
    """
    if fa == 0:
        return a
    if fb == 0:
        return b
    if fa * fb > 0:
        raise ValueError("safe_newton needs a sign change")
    lo, hi = (a, b) if fa < 0 else (b, a)  # f(lo) < 0 < f(hi)
    x = 0.5 * (a + b) if x0 is None or not (min(a, b) < x0 < max(a, b)) else float(x0)
    dx_old = abs(b - a)
    dx = dx_old
    f, df = fdf(x)
    for _ in range(maxiter):
        if f == 0:
            return x
        if f < 0:
            lo = x
        else:
            hi = x
        if df != 0:
            step = f / df
            if abs(step) <= xtol + rtol * abs(x):
                return x - step  # converged: the Newton correction is below the tolerance
        newton_ok = df != 0 and ((x - f / df) - lo) * ((x - f / df) - hi) < 0
        if newton_ok and abs(2 * f) < abs(dx_old * df):
            dx_old, dx = dx, f / df
            x_new = x - dx
        else:
            dx_old, dx = dx, 0.5 * (hi - lo)
            x_new = lo + dx
        tol = xtol + rtol * abs(x_new)
        if abs(x_new - x) <= tol or abs(hi - lo) <= tol:
            return x_new
        x = x_new
        f, df = fdf(x)
    return x


def extremum(loop, w_start, u, row, t_start, length, want="max", w_end=None, guess=None):
    """Extremum of ``r(t) = row . w(t)`` on ``[t_start, t_start + length]`` along the exact
    solution with ``w(t_start) = w_start`` and the input held at ``u``.

    The root of ``r' = row . (A w + B u)`` is found by safeguarded Newton with
    ``r'' = row . A (A w + B u)`` when ``r'`` changes sign; otherwise the better end point is
    returned.  ``r`` is flat at its extremum (an error ``dt`` changes it by ``r'' dt^2 / 2``), so
    a step below ``1e-9`` of the interval leaves the value exact to rounding.  ``w_end`` (the
    state at the end, if known) and ``guess`` (offset of the first Newton point) save
    exponentials.
    """

    def state(d):
        return loop.flow(w_start, u, d) if d else w_start

    def fdf(d):
        f = loop.rhs(state(d), u)
        return float(row @ f), float(row @ (loop.A @ f))

    fa = loop.rhs(w_start, u)
    da, dda = float(row @ fa), float(row @ (loop.A @ fa))
    wb = state(length) if w_end is None else w_end
    fb = loop.rhs(wb, u)
    db, ddb = float(row @ fb), float(row @ (loop.A @ fb))
    sgn = 1.0 if want == "max" else -1.0
    # an interior maximum needs r' going + -> -, an interior minimum - -> +
    if da * db < 0 and sgn * da > 0:
        if guess is None:
            # cubic Hermite estimate of the root of r' from r', r'' at both ends
            guess = _hermite_zero(da, dda, db, ddb, length)
        d = safe_newton(fdf, 0.0, length, da, db, rtol=0.0, xtol=1e-9 * length, x0=guess)
        return t_start + d, float(row @ state(d))
    va, vb = float(row @ w_start), float(row @ wb)
    if want == "max":
        return (t_start, va) if va >= vb else (t_start + length, vb)
    return (t_start, va) if va <= vb else (t_start + length, vb)


def _hermite_zero(f0, d0, f1, d1, h):
    """Zero in ``(0, h)`` of the cubic Hermite interpolant (``f0 f1 < 0``), by bisection and
    Newton on the cubic; ``O(h^4)`` accurate."""
    c0, c1 = f0, h * d0
    c2 = 3 * (f1 - f0) - h * (2 * d0 + d1)
    c3 = 2 * (f0 - f1) + h * (d0 + d1)
    pos = f0 > 0
    lo, hi, x = 0.0, 1.0, f0 / (f0 - f1)
    for _ in range(40):
        p = ((c3 * x + c2) * x + c1) * x + c0
        if (p > 0) == pos:
            lo = x
        else:
            hi = x
        dp = (3 * c3 * x + 2 * c2) * x + c1
        nxt = x - p / dp if dp != 0 else 0.5 * (lo + hi)
        if not (lo < nxt < hi):
            nxt = 0.5 * (lo + hi)
        if abs(nxt - x) < 1e-15:
            return nxt * h
        x = nxt
    return x * h


def segment_extrema(loop, w_start, u, length, rows, grid=64):
    """``[(t_max, max, t_min, min), ...]`` of ``row . w(t)`` for each row over
    ``[0, length]`` on the exact solution (grid of ``grid`` intervals, then :func:`extremum`
    on the two intervals next to the best grid point)."""
    h = length / grid
    W = loop.grid_states(w_start, u, h, grid + 1)
    out = []
    for row in rows:
        vals = W @ row
        res = []
        for want, pick in (("max", np.argmax), ("min", np.argmin)):
            i = int(pick(vals))
            bt, bv = i * h, float(vals[i])
            slope = float(row @ loop.rhs(W[i], u))
            a = i if (slope > 0) == (want == "max") else i - 1
            if 0 <= a < grid:
                t, v = extremum(loop, W[a], u, row, a * h, h, want, w_end=W[a + 1])
                if (want == "max" and v > bv) or (want == "min" and v < bv):
                    bt, bv = t, v
            res.extend((bt, bv))
        out.append(tuple(res))
    return out
