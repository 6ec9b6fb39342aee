"""Remark 2 without the limit: g~ = -alpha f~, h = -1, l = 1, 0 < alpha < 1.

The HB frequency solves ``P(W) = 0``, ``W = w~^2``, a quadratic with exactly one positive root
``W_+`` (claim ``remark2:hb-polynomial``).  With the positive HB convention the amplitudes are
``sigma_hat_D = 4 Re G(i w~_p)/pi`` and ``x_hat_D = 4 |G_x(i w~_p)|/pi``; the SSM's are
``2 K tau/pi``.  ``K tau`` cancels from every ratio, so each comparison is a predicate in
``(f~, alpha)`` built from polynomials and one square root: the prover's region classifier
decides it box by box.
"""

from __future__ import annotations

import sympy as sp

from . import symbols as S
from dsm_symbolic.decision.exact.ratfunc import cancel

#: the plane of Remark 2 as the issue states it
DOMAIN = {S.ftilde: (sp.Integer(-50), sp.Integer(0)), S.alpha: (sp.Integer(0), sp.Integer(1))}


def predicates(ctx):
    """``{name: SymPy Boolean in (f~, alpha)}`` for the three classifications."""
    d = ctx.finite_alpha
    W = d["W"]
    Wp = d["roots"][0]
    ft, al = S.ftilde, S.alpha
    re_W = cancel(d["re"].subs(S.omegatilde, sp.sqrt(W)) / (S.K * S.tau))
    m2_W = cancel(d["mag2_x"].subs(S.omegatilde, sp.sqrt(W)) / (S.K * S.tau) ** 2)
    # sigma_hat_D / sigma_hat_S = (4 Re G/pi) / (2 K tau/pi) = 2 Re G/(K tau)
    sigma_ratio = (2 * re_W).subs(W, Wp)
    # (x_hat_D / x_hat_S)^2 = (4/pi)^2 |G_x|^2 / (2 K tau/pi)^2 = 4 |G_x|^2/(K tau)^2
    x_ratio2 = (4 * m2_W).subs(W, Wp)
    # Routh-Hurwitz of s~^3 + (2 - f~) s~^2 + (1 - 2 f~) s~ + (alpha - 1) f~ (q~ = alpha f~)
    c2, c1, c0 = 2 - ft, 1 - 2 * ft, (al - 1) * ft
    hurwitz = sp.And(c2 > 0, c1 > 0, c0 > 0, c2 * c1 - c0 > 0)
    return {
        "hurwitz": hurwitz,
        "sigma_lower": sigma_ratio < 1,
        "x_lower": x_ratio2 < 1,
    }


def ratio_functions(ctx):
    """Float callables ``(f~, alpha) -> (sigma ratio, x ratio)`` for figures and spot checks."""
    preds = predicates(ctx)
    ft, al = S.ftilde, S.alpha
    fs = sp.lambdify((ft, al), preds["sigma_lower"].lhs, "math")
    fx = sp.lambdify((ft, al), sp.sqrt(preds["x_lower"].lhs), "math")
    return fs, fx


def region_document(depth=None, *, progress=None, report=None):
    """Remark 2's region map on the client's box (:data:`DOMAIN`), as ``dsm region`` writes it;
    see :func:`dsm_symbolic.decision.prover.region.region_document`."""
    from dsm_symbolic.decision.prover.region import region_document as document

    from .context import PaperContext

    ctx = PaperContext.__new__(PaperContext)  # derived quantities only; no paper needed
    return document(predicates(ctx), dict(DOMAIN), depth=depth, progress=progress, report=report)
