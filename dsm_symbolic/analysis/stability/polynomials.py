"""The polynomials of a model whose roots decide its stability, and their Hurwitz conditions.

``loop``: the characteristic polynomial ``det(sI - A)`` of the linear part with the roots at
``s = 0`` the switching element closes set aside; ``sliding``: the motion on ``sigma = 0``
(:func:`.loop.sliding_dynamics_polynomial`); ``manifold``: the dynamic manifold's filter
``s - f``.  :func:`hurwitz_condition` gives the Routh-Hurwitz (Lienard-Chipart) conditions of
:mod:`.routh`, a first-degree polynomial's as "the pole is negative".  The claim kind that
compares them with a paper is :mod:`dsm_symbolic.reading.claimsfile.hurwitz`.
"""

from __future__ import annotations

import sympy as sp

from ...errors import ModelError

POLYNOMIALS = ("loop", "sliding", "manifold")


def loop_polynomial(A, s):
    """``det(sI - A)`` divided by ``s^k``, ``k`` the number of its vanishing lowest coefficients
    (the integrators the switching element closes), computed over the field of rational
    functions of the parameters (``DomainMatrix.charpoly``, exact: its coefficients are
    canonical, a zero is the zero of the field); ``A`` symbolic or at exact values."""
    from sympy.polys.matrices import DomainMatrix

    dM = DomainMatrix.from_Matrix(A).to_field()
    coeffs = [dM.domain.to_sympy(x) for x in reversed(dM.charpoly())]  # c_0, c_1, ..., c_n
    k = 0
    while k < len(coeffs) - 1 and coeffs[k] == 0:
        k += 1
    return sp.Add(*[cf * s**(j - k) for j, cf in enumerate(coeffs) if j >= k])


def model_polynomial(pm, which, s):
    """The model's polynomial ``which`` (:data:`POLYNOMIALS`) in the variable ``s``, expanded.

    ``loop``: ``det(sI - A)`` divided by ``s^k``, ``k`` the number of its vanishing lowest
    coefficients, so that the integrators the switching element closes do not count as unstable
    roots.  The characteristic polynomial is computed over the field of rational functions of
    the parameters (``DomainMatrix.charpoly``, exact: its coefficients are canonical, a zero is
    the zero of the field)."""
    from ...loops.models import DynamicManifold
    from .loop import sliding_dynamics_polynomial

    model = pm.model
    if which == "loop":
        return loop_polynomial(pm.linear_part()[0], s)
    if model.form != "smc":
        raise ModelError(f"model {pm.name}: polynomial = {which!r} needs an [smc] model")
    if which == "sliding":
        p = sliding_dynamics_polynomial(model)
        return sp.expand(p.xreplace({x: s for x in p.free_symbols if x.name == "s"}))
    if not isinstance(model.manifold, DynamicManifold):
        raise ModelError(f"model {pm.name}: polynomial = \"manifold\" needs a dynamic manifold")
    # z' = f z + g y: the filter from y to z has the single pole s = f
    return sp.expand(s - model.manifold.f)


def hurwitz_condition(poly, s):
    """``(conditions, formula)``: the Hurwitz conditions of ``poly`` in ``s`` as a list of
    relations and as one formula.  A first-degree ``a1 s + a0`` has the single root
    ``-a0/a1``: Hurwitz iff ``-a0/a1 < 0``, the same condition as Routh-Hurwitz's
    ``a0/a1 > 0`` written as "the pole is negative" (the form a paper prints)."""
    from .routh import hurwitz_conditions

    P = sp.Poly(poly, s)
    if P.degree() < 1:
        raise ModelError(f"polynomial {str(poly)[:50]} has degree {P.degree()} < 1 in {s}")
    if P.degree() == 1:
        a1, a0 = P.all_coeffs()
        root = sp.expand(sp.cancel(-a0 / a1))
        conds = [sp.StrictLessThan(root, 0)]
    else:
        conds = hurwitz_conditions(poly, s)
    return conds, sp.And(*conds)
