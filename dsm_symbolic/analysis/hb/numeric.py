"""Harmonic balance (describing function) of the relay loop at finite parameters.

Convention.  The loop is ``w' = A w + B n(sigma)``, ``sigma = C w`` with ``n = sign``; the gain
``-K`` sits inside ``B``.  The linear part seen from the relay is ``G(s) = C (sI - A)^{-1} B`` and
the relay enters with a plus sign, ``u = n(sigma)``.  With the first-harmonic ansatz
``sigma = a sin(w t)`` the relay output's fundamental is ``N(a) sigma`` with ``N(a) = 4/(pi a)``,
so ``sigma = G(i w) N(a) sigma`` and the harmonic-balance equation reads

    G(i w) = +1 / N(a) = pi a / 4.

A paper may write ``-1/N(a) = G(i w)`` (a block diagram that adds a second minus sign to a ``G``
that already contains ``-K``), which gives a negative amplitude, and then take ``|.|``.  Both
readings give the same ``|a|``; here ``a = 4 Re G(i w) / pi`` must come out positive, otherwise
the equation has no solution at that frequency.

Frequencies.  ``G = N/D`` with ``D(s) = det(sI - A)`` and, by the matrix determinant lemma,
``N(s) = det(sI - A + B C) - det(sI - A)``.  Both are computed exactly (python-flint rationals of
the binary floats in ``A, B, C``), common factors of ``N`` and ``D`` are cancelled, and

    G(i w) = N(i w) conj(D(i w)) / |D(i w)|^2,
    Im G(i w) = 0  <=>  P(w) := Ni(w) Dr(w) - Nr(w) Di(w) = 0,

with ``N(i w) = Nr(w) + i Ni(w)`` and ``D(i w) = Dr(w) + i Di(w)`` real polynomials in ``w``.
The positive real roots of ``P`` (``numpy.roots`` on the scaled polynomial, no grid scan) are
refined by Newton's method on ``Im G(i w)`` evaluated from the resolvent,
``dG/dw = -i C (i w I - A)^{-2} B``.

Stability (Loeb's criterion, Loeb 1956; see Gelb & Vander Velde, *Multiple-input describing
functions*, 1968, Sec. 2.7).  In the standard form ``1 + N(a) L(i w) = 0`` with ``L = -G``,
write ``U + i V = 1 + N(a) L(i w)``; the oscillation is stable iff
``dU/da dV/dw - dU/dw dV/da > 0``.  For a relay ``N`` is real, so ``dV/da = N'(a) Im L = 0`` at
the solution and ``dU/da = N'(a) Re L``; ``N' < 0`` and ``Re L = -1/N < 0`` make it positive,
so the criterion is ``dV/dw = N dIm L/dw > 0``, i.e.

    stable  <=>  d Im G(i w) / d w < 0 at the crossing

(the locus ``G(i w)`` crosses the positive real axis from the upper to the lower half plane as
``w`` increases, which is where ``1/N(a) = pi a/4`` moves outward on that axis).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ...errors import NumericError
from ..orbits._json import clean
from ..orbits._linear import as_loop

CONVENTION = ("G(iw) = +1/N(a) with N(a) = 4/(pi a): the relay enters as u = +sign(sigma) because "
              "-K is inside B (the negative-feedback form -1/N(a) = G(iw) gives -a)")
STABILITY_CRITERION = "Loeb: stable iff d Im G(iw)/dw < 0 at the crossing"


# --------------------------------------------------------------------------- polynomials


def _fmpq(x):
    import flint

    p, q = float(x).as_integer_ratio()
    return flint.fmpq(p, q)


def _fmpq_mat(M):
    import flint

    rows, cols = M.shape
    return flint.fmpq_mat(rows, cols, [_fmpq(v) for v in M.ravel()])


def transfer_polynomials(A, B, C):
    """Exact ``(N, D)`` (python-flint ``fmpq_poly``) with ``C (sI - A)^{-1} B = N / D``, cancelled.

    The entries are the exact rationals of the given floats, so the only rounding happens when
    the coefficients are converted back to floats.
    """
    loop = as_loop(A, B, C)
    return _polys(loop.A, loop.B, loop.C)


def _polys(A, B, C):
    Aq = _fmpq_mat(A)
    Bq = _fmpq_mat(B.reshape(-1, 1))
    Cq = _fmpq_mat(C.reshape(1, -1))
    D = Aq.charpoly()
    N = (Aq - Bq * Cq).charpoly() - D
    if N == 0:
        return N, D
    gcd = N.gcd(D)
    if gcd.degree() > 0:
        N, D = N // gcd, D // gcd
    lc = D.coeffs()[-1]
    return N / lc, D / lc


def _split_iw(p):
    """``p(i w) = re(w) + i im(w)`` as two ``fmpq_poly`` in ``w``."""
    import flint

    re, im = [], []
    for k, c in enumerate(p.coeffs()):
        r = (1, 0, -1, 0)[k % 4]
        i = (0, 1, 0, -1)[k % 4]
        re.append(c * r)
        im.append(c * i)
    return flint.fmpq_poly(re), flint.fmpq_poly(im)


def imag_numerator(A, B, C):
    """``P(w)`` with ``Im G(i w) = P(w) / |D(i w)|^2`` (exact ``fmpq_poly``), see module doc."""
    loop = as_loop(A, B, C)
    N, D = _polys(loop.A, loop.B, loop.C)
    return _imag_numerator(N, D)


def _imag_numerator(N, D):
    Nr, Ni = _split_iw(N)
    Dr, Di = _split_iw(D)
    return Ni * Dr - Nr * Di


def _positive_real_roots(P):
    """Positive real roots of an ``fmpq_poly`` (floats), roots at ``w = 0`` removed."""
    coeffs = [float(c) for c in P.coeffs()]  # ascending
    while coeffs and coeffs[0] == 0.0:
        coeffs.pop(0)  # divide by w
    while coeffs and coeffs[-1] == 0.0:
        coeffs.pop()
    if len(coeffs) < 2:
        return []
    m = len(coeffs) - 1
    # Scale w = rho * v so that the end coefficients balance: rho = |c0/cm|^(1/m).
    rho = abs(coeffs[0] / coeffs[-1]) ** (1.0 / m)
    if not (rho > 0 and math.isfinite(rho)):
        rho = 1.0
    scaled = [c * rho**k for k, c in enumerate(coeffs)]
    big = max(abs(c) for c in scaled)
    roots = np.roots([c / big for c in reversed(scaled)]) * rho
    out = []
    for r in roots:
        if r.real > 0 and abs(r.imag) <= 1e-6 * abs(r):
            out.append(float(r.real))
    return sorted(out)


# --------------------------------------------------------------------------- resolvent


def _resolvent(loop, w):
    """``R = (i w I - A)^{-1} B`` (complex vector)."""
    M = 1j * w * np.eye(loop.n) - loop.A
    return np.linalg.solve(M, loop.B.astype(complex)), M


def frequency_response(A, B, C, omega):
    """``G(i omega) = C (i omega I - A)^{-1} B`` for a scalar ``omega`` (complex)."""
    loop = as_loop(A, B, C)
    R, _ = _resolvent(loop, float(omega))
    return complex(loop.C @ R)


def _refine(loop, w0):
    """Newton on ``Im G(i w) = 0`` from the polynomial root ``w0``; returns ``(w, G, dG/dw)``."""
    w = w0
    for _ in range(8):
        R, M = _resolvent(loop, w)
        G = complex(loop.C @ R)
        dG = complex(loop.C @ np.linalg.solve(M, R)) * -1j
        if dG.imag == 0:
            break
        step = G.imag / dG.imag
        if not math.isfinite(step) or abs(step) > 0.05 * w:
            break  # stay with the polynomial root rather than wander off
        w -= step
        if abs(step) <= 1e-15 * w:
            break
    R, M = _resolvent(loop, w)
    G = complex(loop.C @ R)
    dG = complex(loop.C @ np.linalg.solve(M, R)) * -1j
    return w, G, dG, R


@dataclass
class HBSolution:
    """One harmonic-balance solution ``G(i w) = pi a / 4``.

    Attributes
    ----------
    frequency : float
        ``w_p`` in rad/s.
    period : float
        ``2 pi / w_p``.
    re_G : float
        ``Re G(i w_p) > 0``.
    amplitude_sigma : float
        ``a = 4 Re G(i w_p) / pi``.
    amplitude_x : float
        ``4 |G_x(i w_p)| / pi``: the output ``x`` driven by the relay's fundamental ``4/pi``.
    dim_dw : float
        ``d Im G(i w)/dw`` at ``w_p``.
    stable : bool
        Loeb's criterion ``dim_dw < 0`` (module docstring).
    """

    frequency: float
    period: float
    re_G: float
    amplitude_sigma: float
    amplitude_x: float
    dim_dw: float
    stable: bool
    residual_im: float = 0.0
    convention: str = CONVENTION
    criterion: str = STABILITY_CRITERION
    extra: dict = field(default_factory=dict)

    def to_json(self):
        return clean({
            "frequency": self.frequency, "period": self.period, "re_G": self.re_G,
            "amplitude_sigma": self.amplitude_sigma, "amplitude_x": self.amplitude_x,
            "dim_dw": self.dim_dw, "stable": self.stable, "residual_im": self.residual_im,
            "convention": self.convention, "criterion": self.criterion, **self.extra,
        })


def harmonic_balance(A, B, C, C_x=None, *, include_unsolvable=False):
    """All harmonic-balance solutions of the relay loop, by increasing frequency.

    Parameters
    ----------
    A, B, C : array_like
        The loop ``w' = A w + B sign(C w)`` (shapes (n, n), (n, 1), (1, n)).
    C_x : array_like, optional
        Row of the plant output ``x`` (default ``C``).
    include_unsolvable : bool
        Also return crossings with ``Re G <= 0`` (no positive amplitude); they carry
        ``amplitude_sigma <= 0`` and ``extra["solvable"] = False``.

    Returns
    -------
    list of HBSolution
        Empty if ``Im G(i w)`` has no positive root with ``Re G(i w) > 0`` (no oscillation
        predicted).
    """
    loop = as_loop(A, B, C, C_x)
    return _harmonic_balance(loop, include_unsolvable)


def _harmonic_balance(loop, include_unsolvable=False):
    N, D = _polys(loop.A, loop.B, loop.C)
    if N == 0:
        return []
    P = _imag_numerator(N, D)
    sols = []
    seen = []
    for w0 in _positive_real_roots(P):
        try:
            w, G, dG, R = _refine(loop, w0)
        except np.linalg.LinAlgError:
            continue  # a pole on the imaginary axis
        if not all(map(math.isfinite, (w, G.real, G.imag, dG.real, dG.imag))):
            continue
        # |Im G| small against |G| (a genuine crossing; rejects roots shared with |D|^2 = 0).
        if abs(G.imag) > 1e-8 * max(abs(G), 1e-300):
            continue
        if any(abs(w - v) <= 1e-9 * w for v in seen):
            continue
        seen.append(w)
        solvable = G.real > 1e-14 * abs(G)
        if not solvable and not include_unsolvable:
            continue
        Gx = complex(loop.C_x @ R)
        sol = HBSolution(
            frequency=w, period=2 * math.pi / w, re_G=G.real,
            amplitude_sigma=4 * G.real / math.pi, amplitude_x=4 * abs(Gx) / math.pi,
            dim_dw=dG.imag, stable=bool(dG.imag < 0), residual_im=G.imag,
        )
        if include_unsolvable:
            sol.extra["solvable"] = bool(solvable)
        sols.append(sol)
    return sols


def principal_solution(solutions):
    """The solution the loop is expected to show: the lowest-frequency Loeb-stable one, else
    the lowest-frequency one.  Raises :class:`NumericError` if there is none."""
    if not solutions:
        raise NumericError("no harmonic-balance solution: Im G(iw) has no positive root with Re G(iw) > 0")
    for s in solutions:
        if s.stable:
            return s
    return solutions[0]
