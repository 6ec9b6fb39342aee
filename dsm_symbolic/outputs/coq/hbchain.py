"""The harmonic-balance chain of one loop as theorem steps: frequency, Re, amplitude.

For a loop with frequency response ``X(w) + i Y(w)`` (the real and imaginary parts of its
transfer function at ``s = i w``, derived in SymPy) and a relay with describing function
``N(a)``, harmonic balance ``G(i w) = 1/N(a)`` means ``Y(w) = 0`` and ``1/N(a) = X(w)``.
:func:`hb_steps` gives the three step items a :class:`~.theorems.CoqTheorem` chains:

1. ``freq``: ``Y(w) = 0 <-> w = w_p`` (for ``w > 0``), via ``Y = n(w)/d(w)`` with ``d != 0``:
   the numerator without its factors free of ``w`` (``K tau``) is the polynomial checked;
2. ``re``: ``X(w) = X(w_p)`` when ``w = w_p`` (``X(w_p)`` cancelled in SymPy);
3. ``amp``: ``1/N(a) = X(w_p) <-> a = a_p`` with ``a_p`` the solution SymPy found.

Each is an ordinary :class:`~.items.CoqItem`; the theorem adds ``w = w_p``, ``X(w) = X(w_p)``
and ``a = a_p`` to its context from the loop's hypotheses ``Y(w) = 0`` and ``1/N(a) = X(w)``.
Nothing here knows a paper.
"""

from __future__ import annotations

import sympy as sp

from .items import CoqItem


def _eq(a, b):
    return sp.Eq(a, b, evaluate=False)


def _w_part(expr, w):
    """``expr`` without its factors free of ``w`` (a content such as ``-K tau``)."""
    c, fs = sp.factor_list(expr)
    keep = [b ** e for b, e in fs if b.has(w)]
    return sp.expand(sp.Mul(*keep)) if keep else sp.Integer(1)


def _linear_form(rel, w):
    """``w = p/q`` written ``q w = p`` (no division by a variable in the frequency)."""
    p, q = sp.fraction(sp.together(rel.rhs))
    if q == 1:
        return rel
    return _eq(q * w, p)


def hb_steps(prefix, X, Y, w, wp, amp, inv_N, hyps=(), root_hyps=()):
    """The ``freq``, ``re`` and ``amp`` steps for one loop (see the module doc).

    Parameters
    ----------
    prefix : str
        Step labels are ``<prefix>_freq``, ``<prefix>_re``, ``<prefix>_amp``.
    X, Y : sympy expressions in ``w``
        Re and Im of the frequency response.
    w : Symbol (positive)
    wp : sympy expression
        The positive root of ``Y`` (a square root is fine).
    amp : Symbol (positive)
        The amplitude.
    inv_N : sympy expression in ``amp``
        ``1/N(amp)``.
    hyps : sequence
        Parameter hypotheses of every step (e.g. a sign condition ``f < 0``).

    Returns ``(steps, values)``: ``steps`` a list of ``(label, CoqItem)``, ``values`` a dict with
    ``X_p`` (Re at ``w_p``) and ``a_p`` (the amplitude).
    """
    hyps = list(hyps)
    n, d = sp.fraction(sp.cancel(sp.together(Y)))
    core = _w_part(n, w)
    target = _eq(w, wp)
    lin = _linear_form(target, w)
    freq = sp.Equivalent(_eq(Y, 0), target, evaluate=False)
    cleared = sp.Equivalent(_eq(core, 0), lin, evaluate=False)
    facts = [sp.StrictLessThan(0, lin.lhs, evaluate=False)] if lin is not target else []
    freq_item = CoqItem(id=f"{prefix}:freq", statement=freq, kind="inequality", hypotheses=hyps,
                        reductions=[("clear_denominator", freq, cleared, [])], facts=facts,
                        note="the positive frequency where Im G(i w) = 0")
    Xp = sp.factor(sp.cancel(X.subs(w, wp)))
    re_item = CoqItem(id=f"{prefix}:re", statement=_eq(X, Xp), kind="identity",
                      hypotheses=hyps + [_eq(w, wp)] + list(root_hyps),
                      note="Re G(i w) at w = w_p")
    a_p = sp.factor(sp.solve(sp.Eq(inv_N, Xp), amp)[0])
    amp_rel = sp.Equivalent(_eq(inv_N, Xp), _eq(amp, a_p), evaluate=False)
    num_N, den_N = sp.fraction(sp.together(inv_N))
    scaled = sp.Equivalent(_eq(num_N, sp.factor(Xp * den_N)), _eq(amp, a_p), evaluate=False)
    amp_item = CoqItem(id=f"{prefix}:amp", statement=amp_rel, kind="inequality", hypotheses=hyps,
                       reductions=[("scale", amp_rel, scaled, [])],
                       note="the HB amplitude: 1/N(a) = Re G(i w_p) solved for a")
    # (label, item, what the theorem gains from it): SymPy orders the sides of an Equivalent
    steps = [(f"{prefix}_freq", freq_item, target), (f"{prefix}_re", re_item, None),
             (f"{prefix}_amp", amp_item, _eq(amp, a_p))]
    return steps, {"X_p": Xp, "a_p": a_p, "target": target}
