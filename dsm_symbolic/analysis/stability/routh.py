"""Routh-Hurwitz conditions, derived symbolically.

For a real polynomial ``p(s) = a_n s^n + ... + a_0`` with ``a_n != 0`` divide by ``a_n`` to get
the monic ``s^n + c_{n-1} s^{n-1} + ... + c_0`` (same roots).  The Lienard-Chipart criterion
(Gantmacher, Theory of Matrices II, XV.13): the monic polynomial is Hurwitz iff

    c_0 > 0, c_1 > 0, ..., c_{n-1} > 0   and   Delta_{n-1} > 0, Delta_{n-3} > 0, ...

where ``Delta_k`` are the leading principal minors of the Hurwitz matrix
``H[i, j] = c_{n - (2 j - i)}`` (1-based, ``c_n = 1``, ``c_k = 0`` outside ``0..n``).  Only the
odd-offset minors are needed once all coefficients are positive.
"""

from __future__ import annotations

import sympy as sp

from ...decision.exact.ratfunc import cancel, factor
from ...decision.exact.ratfunc import det as ratfunc_det


def hurwitz_matrix(coeffs):
    """Hurwitz matrix of ``c_n s^n + ... + c_0`` given ``coeffs = [c_n, ..., c_0]``."""
    n = len(coeffs) - 1

    def c(k):  # coefficient of s^k
        return coeffs[n - k] if 0 <= k <= n else 0

    H = sp.zeros(n, n)
    for i in range(1, n + 1):
        for j in range(1, n + 1):
            H[i - 1, j - 1] = c(n - (2 * j - i))
    return H


def _det(M):
    """``det M``, exact: fraction free on polynomials when the entries are rational functions
    of their symbols (:func:`dsm_symbolic.decision.exact.ratfunc.det`), else by SymPy."""
    d = ratfunc_det(M)
    return M.det() if d is None else d


def hurwitz_conditions(poly_expr, s):
    """Conditions (SymPy relations, all ``> 0``) for ``poly_expr`` in ``s`` to be Hurwitz.

    The polynomial is made monic by dividing by its leading coefficient, which must be nonzero
    (a symbolic leading coefficient appears in the denominators of the conditions).
    """
    P = sp.Poly(poly_expr, s)
    n = P.degree()
    if n < 1:
        raise ValueError(f"polynomial {poly_expr} has degree {n} < 1 in {s}")
    a = P.all_coeffs()
    lead = a[0]
    c = [cancel(x / lead) for x in a]  # c[0] = 1
    conds = [c[k] > 0 for k in range(1, n + 1)]  # c_{n-1}, ..., c_0
    H = hurwitz_matrix(c)
    for k in range(n - 1, 0, -2):
        conds.append(factor(_det(H[:k, :k])) > 0)
    # drop conditions that are trivially true
    return [cd for cd in conds if cd is not sp.true]


def is_hurwitz_exact(poly_expr, s):
    """Decide exactly (rational coefficients) whether a polynomial is Hurwitz."""
    conds = hurwitz_conditions(poly_expr, s)
    out = []
    for cd in conds:
        v = sp.simplify(cd) if not isinstance(cd, (bool, sp.logic.boolalg.BooleanAtom)) else cd
        if v not in (sp.true, sp.false, True, False):
            raise ValueError(f"condition {cd} is not decided by exact arithmetic")
        out.append(bool(v))
    return all(out)
