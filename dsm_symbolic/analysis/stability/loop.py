"""Routh-Hurwitz stability of a model file's loop: the sliding dynamics and the linear part.

Moved out of :mod:`dsm_symbolic.reading.modelfile.read` (which only reads); used by
:mod:`dsm_symbolic.analysis.analyze`.
"""

from __future__ import annotations

import sympy as sp

from ...loops import symbols as S
from ...errors import ModelError

def _zero_roots(P):
    """Multiplicity of the root ``s = 0`` of a Poly (lowest exponent with a nonzero coefficient)."""
    k = 0
    coeffs = list(reversed(P.all_coeffs()))
    while k < len(coeffs) and sp.cancel(coeffs[k]) == 0:
        k += 1
    return k


def hurwitz_expressions(q, s=S.s):
    """``[(name, expr)]``: the monic polynomial ``q`` is Hurwitz iff every ``expr > 0``.

    Lienard-Chipart (as :mod:`dsm_symbolic.analysis.stability.routh`): the coefficients ``c_0 .. c_{n-1}`` of the
    monic polynomial and the Hurwitz minors ``Delta_{n-1}, Delta_{n-3}, ...``
    (:func:`dsm_symbolic.analysis.stability.routh.hurwitz_matrix`).  Conditions SymPy shows positive under the
    symbols' assumptions are dropped.
    """
    from .routh import hurwitz_matrix

    P = sp.Poly(q, s)
    n = P.degree()
    c = [sp.cancel(x / P.LC()) for x in P.all_coeffs()]
    out = [(f"c_{n - k}", sp.factor(c[k])) for k in range(1, n + 1)]
    H = hurwitz_matrix(c)
    for k in range(n - 1, 0, -2):
        out.append((f"Delta_{k}", sp.factor(H[:k, :k].det())))
    return [(name, e) for name, e in out if e.is_positive is not True]


def _hurwitz_report(poly, values, label):
    """Routh-Hurwitz conditions of ``poly`` (roots at 0 set aside) symbolic and at the values.

    The conditions are derived once with the parameters symbolic (:func:`hurwitz_expressions`)
    and evaluated exactly at the rational values; a condition whose expression is not positive
    there fails.
    """
    from ...outputs.notation import to_latex

    P = sp.Poly(sp.expand(poly), S.s)
    k = _zero_roots(P)
    q = sp.Poly(sp.cancel(P.as_expr() / S.s**k), S.s) if k else P
    report = {"label": label, "polynomial": str(sp.factor(P.as_expr())), "roots_at_zero": k,
              "hurwitz_part": str(q.as_expr()), "conditions": [], "conditions_latex": [],
              "failed": []}
    qv = sp.Poly(sp.expand(q.as_expr().xreplace(values)), S.s)
    kv = _zero_roots(qv)
    if kv:
        report["failed"].append(f"{kv} more root(s) at s = 0 at the given values")
    if q.degree() >= 1:
        conds = hurwitz_expressions(q.as_expr())
        report["conditions"] = [str(e > 0) if not e.is_number else f"{name} = {e} > 0"
                                for name, e in conds]
        report["conditions_latex"] = [to_latex(sp.StrictGreaterThan(e, 0, evaluate=False))
                                      for _, e in conds]
        for name, e in conds:
            v = sp.cancel(e.xreplace(values))
            if not v.is_number:
                raise ModelError(f"{label}: condition {e} > 0 has no value (parameters "
                                 f"{', '.join(sorted(x.name for x in v.free_symbols))})")
            if not v > 0:
                report["failed"].append(f"{name}: {e} > 0 ({v} at the values)" if not e.is_number
                                        else f"{name} = {e} > 0")
    report["at_values"] = not report["failed"]
    return report


def sliding_dynamics_polynomial(model):
    """Characteristic polynomial of the ideal sliding dynamics of an ``[smc]`` model.

    Derivation: without actuator ``w_m' = F w_m + G u``, ``sigma = S w_m``; the equivalent control
    ``u_eq = -(S G)^{-1} S F w_m`` gives ``w_m' = F_eq w_m`` with ``F_eq = (I - G (SG)^{-1} S) F``.
    ``S F_eq = 0``, so ``ker S`` is invariant, ``im F_eq`` lies in it and
    ``det(sI - F_eq) = s p(s)`` with ``p`` the characteristic polynomial of the motion on
    ``sigma = 0`` (for the integrator with a dynamic manifold ``p = s - (f - g h/l)``).
    """
    from ...loops.models import DynamicManifold

    pl = model.plant
    man = model.manifold
    if isinstance(man, DynamicManifold):
        n = pl.order
        F = sp.zeros(n + 1, n + 1)
        F[0, 0] = man.f
        F[0, 1:] = man.g * pl.C
        F[1:, 1:] = pl.A
        G = sp.zeros(n + 1, 1)
        G[1:, 0] = pl.B
        Srow = sp.Matrix([[man.h] + list(man.l * pl.C)])
    else:
        F, G, Srow = pl.A, pl.B, sp.Matrix(man.c)
    SG = sp.cancel((Srow * G)[0, 0])
    Feq = ((sp.eye(F.rows) - G * Srow / SG) * F).applyfunc(sp.cancel)
    char = sp.expand(sp.cancel((S.s * sp.eye(F.rows) - Feq).det(method="berkowitz")))
    q, r = sp.div(sp.Poly(char, S.s), sp.Poly(S.s, S.s))
    if not r.is_zero:
        raise ModelError(f"{model.source}: det(sI - F_eq) has no root at 0 (S F_eq != 0)")
    return sp.expand(q.as_expr())


def stability(model):
    """Routh-Hurwitz reports; raises :class:`ModelError` where a polynomial must be Hurwitz.

    * ``[smc]``: the sliding dynamics (roots of ``p``, :func:`sliding_dynamics_polynomial`) must
      be Hurwitz, or the sliding mode is unstable;
    * both forms: the linear part's characteristic polynomial ``det(sI - A)``, with its roots at
      ``s = 0`` (integrators, closed by the switching element) set aside, must be Hurwitz, or
      the linear part has modes that grow whatever the switching does.
    """
    A = model.linear_part()[0]
    out = {}
    if model.form == "smc":
        p = sliding_dynamics_polynomial(model)
        out["sliding_dynamics"] = _hurwitz_report(p, model.values, "sliding dynamics")
    char = sp.expand((S.s * sp.eye(A.rows) - A).det(method="berkowitz"))
    out["linear_part"] = _hurwitz_report(char, model.values, "linear part")
    for key, rep in out.items():
        if not rep["at_values"]:
            name = rep["label"]
            raise ModelError(f"{model.source}: {name} not Hurwitz at the given values: "
                             f"{rep['hurwitz_part']} fails {rep['failed'][0]}")
    return out

