"""A frequency equation printed with numbers for its parameters (``2.5\\cdot10^{-4}\\omega^2 -
0.041\\omega - 1 = 0``): the loop's equation at the parameters' values, not an identity in them.

The values are the claim's assumptions that fix a parameter (``K_m = 20``), then each remaining
parameter's ``example``.  The two equations are the same where the printed numerator is a
nonzero constant times the loop's there (VERIFIED), or where their positive zeros are the same
(VERIFIED, the zeros exact algebraic numbers).  Where they differ, the printed one is REFUTED
with the loop's positive zeros, unless it prints decimals: rounded coefficients move its zeros,
so it is UNDECIDED with both sets of zeros in the reason.
"""

from __future__ import annotations

import re

import sympy as sp

from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED, Outcome

_DECIMALS = re.compile(r"\d\.\d|\\num|10\s*\^|\d[eE][-+]?\d")


def decide_at_numbers(printed, derived, wsym, A, ctx, latex):
    """The outcome of a printed frequency equation in ``wsym`` alone against the loop's
    ``derived`` (numerators, expanded) at the parameters' values, or None when the printed
    equation holds a parameter (another method decides it)."""
    from .readings import example_point

    if printed.free_symbols - {wsym} or not (derived.free_symbols - {wsym}):
        return None
    point = {a.lhs: a.rhs for a in A if isinstance(a, sp.Eq) and a.lhs.is_Symbol and a.rhs.is_number}
    rest, missing = example_point(ctx, derived.free_symbols - {wsym} - set(point))
    if missing:
        return Outcome(UNDECIDED, "no values", printed, derived, tuple(A), why=(
            f"the printed frequency equation holds numbers for the parameters; {', '.join(missing)} "
            "has no value to compare it at (an assumption such as K = 20, or an example in [symbols])"))
    point.update(rest)
    at = sp.expand(derived.xreplace(point))
    where = ", ".join(f"{x.name} = {sp.sstr(v)}" for x, v in sorted(point.items(), key=lambda t: t[0].name))
    ratio = sp.cancel(printed / at) if at != 0 else None
    if ratio is not None and ratio.is_number and ratio != 0:
        return Outcome(VERIFIED, "exact: the same equation up to a constant factor", printed, at, tuple(A),
                       why=f"the loop's frequency equation at {where} is the printed one times {sp.sstr(1 / ratio)}")
    mine, loops = _positive_zeros(printed, wsym), _positive_zeros(at, wsym)
    if mine is None or loops is None:
        return Outcome(UNDECIDED, "zeros not isolated", printed, at, tuple(A),
                       why=f"the positive zeros of the printed and the loop's equation at {where} are not isolated")
    if mine == loops:
        return Outcome(VERIFIED, "exact: the same positive zeros", printed, at, tuple(A),
                       why=f"the printed equation and the loop's at {where} have the same positive zeros {_show(loops)}")
    why = (f"the loop's frequency equation at {where} has the positive zeros {_show(loops)}, the printed "
           f"one {_show(mine)}")
    if _DECIMALS.search(latex or ""):
        return Outcome(UNDECIDED, "rounded coefficients", printed, at, tuple(A),
                       why=why + ": the printed coefficients are decimals, which may be rounded")
    return Outcome(REFUTED, "exact: other positive zeros", printed, at, tuple(A), why=why,
                   counterexample={x.name: str(v) for x, v in point.items()})


def _positive_zeros(e, w):
    """The positive zeros of the polynomial ``e`` in ``w`` as a set of exact algebraic numbers, or
    None (not a polynomial with rational coefficients)."""
    try:
        poly = sp.Poly(e, w, domain="QQ")
    except (sp.PolynomialError, sp.CoercionFailed, ValueError):
        return None
    if poly.is_zero:
        return None
    return frozenset(r for r in sp.real_roots(poly) if r.is_positive)


def _show(zeros):
    return "{" + ", ".join(f"{float(sp.N(z, 12)):.6g}" for z in sorted(zeros, key=lambda z: sp.N(z, 30))) + "}"
