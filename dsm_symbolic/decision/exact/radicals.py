"""Identities with square roots decided exactly, without squaring: zero modulo ``y^2 = R``.

Every square root in the two sides is given a new indeterminate, one per radicand (the radicands
compared in lowest terms, expanded, so ``\\sqrt{c^2(T+\\tau)^2 + 4T\\tau}`` and its expanded twin are the same
``y``): ``R^{k/2}`` becomes ``y^k``.  The difference of the sides is then a quotient ``N/D`` of
polynomials in the parameters and the ``y``'s, formed as :mod:`.ratfunc` forms it (sums over a
common denominator, a quotient's denominator moved up), with no gcd.  Reducing ``N`` with
``y^2 -> R`` for every ``y`` (a radicand ``R = n/d``: ``y^2 -> n/d`` with ``N`` multiplied by
a power of ``d``, nonzero wherever the root is defined) leaves a polynomial of degree at most 1
in each ``y``; if that is the zero polynomial, then ``N = 0`` at every point where
``y = \\sqrt{R}``, and wherever both sides are defined every denominator multiplied into ``D``
is nonzero, so the sides are equal there.  Exact and sound; ``False`` means only "not shown"
(a radical under a radical, an ``|.|``, another power, or a reduced ``N`` that is not 0).

Squaring the sides instead (``a^2 - b^2`` with the radicals eliminated) doubles the degrees,
takes the gcd of the result, and needs the signs of the sides besides; on the HB amplitudes of
third-order loops that is seconds to minutes where this is a fraction of a second.
"""

from __future__ import annotations

import sympy as sp

from .ratfunc import _NotRational, _field_of, _rebuild, _symbols, cancel


def _as_symbols(a, b):
    """``(reps, relations)``: every ``R^{k/2}`` of ``a`` and ``b`` -> ``y^k``, and ``y -> R``;
    None if a side holds ``|.|``, another non-integer power, or a radical inside a radicand."""
    reps, rel, by_base = {}, {}, {}
    for e in (a, b):
        if e.atoms(sp.Abs):
            return None
        for p in e.atoms(sp.Pow):
            if p.exp.is_Integer:
                continue
            if not (p.exp.is_Rational and p.exp.q == 2):
                return None
            base = cancel(p.base)  # canonical: expanded, coprime numerator and denominator
            if any(not q.exp.is_Integer for q in base.atoms(sp.Pow)):
                return None
            if base not in by_base:
                y = sp.Dummy("y")
                by_base[base], rel[y] = y, base
            reps[p] = by_base[base] ** int(p.exp * 2)
    return reps, rel


def _reduce(poly, ring, relations):
    """``poly`` with ``y^2 -> n/d`` for each ``y`` (a generator of ``ring``, ``relations[y] =
    (n, d)``), times ``d^t`` (``t`` the highest power of ``y^2`` in it; ``d != 0`` wherever the
    root of ``n/d`` is defined, so the product is zero exactly where ``poly`` is): of degree at
    most 1 in each ``y``."""
    for y, (n, d) in relations.items():
        i = ring.gens.index(y)
        top = max((monom[i] // 2 for monom in poly.itermonoms()), default=0)
        npow, dpow = [ring.one], [ring.one]
        for _ in range(top):
            npow.append(npow[-1] * n)
            dpow.append(dpow[-1] * d)
        out = ring.zero
        for monom, coeff in poly.terms():
            k = monom[i]
            m = list(monom)
            m[i] = k % 2
            out += ring.from_dict({tuple(m): coeff}) * npow[k // 2] * dpow[top - k // 2]
        poly = out
    return poly


def equal_modulo_radicals(a, b):
    """True if ``a = b`` wherever both are defined, shown as the module says; False otherwise."""
    found = _as_symbols(a, b)
    if found is None or not found[1]:
        return False
    reps, rel = found
    diff = a.xreplace(reps) - b.xreplace(reps)
    try:
        gens = tuple(sorted(set(_symbols(diff)) | {s for r in rel.values() for s in _symbols(r)}
                            | set(rel), key=sp.default_sort_key))
        K = _field_of(gens)
        ring = K.ring
        mapping = dict(zip(gens, ring.gens))
        ys = {mapping[y]: _rebuild(r, K, mapping) for y, r in rel.items()}
        num, den = _rebuild(diff, K, mapping)
    except (_NotRational, ZeroDivisionError):
        return False
    return not _reduce(num, ring, ys) and bool(_reduce(den, ring, ys))
