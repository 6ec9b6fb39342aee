"""Exact identities in exponentials and trigonometric functions: a loop with an input delay.

An input delay multiplies a transfer function by ``e^{-theta s}`` and its frequency response by
``e^{-i w theta} = cos(w theta) - i sin(w theta)``.  An identity between such expressions is
decided here exactly, never by sampling:

* every ``cos(u)``, ``sin(u)``, ``tan(u)``, ``cot(u)``, ``sec(u)``, ``csc(u)`` is written with
  ``e^{i u}`` and ``e^{-i u}`` (``cos u = (E + 1/E)/2``, ``sin u = (E - 1/E)/(2i)``, ...);
* each exponent is split into its terms ``q m`` (``q`` rational, ``m`` a monomial, ``1`` or
  ``i`` for a constant); the terms of one monomial ``m`` are integer powers of one new symbol
  ``E_m = e^{m/L}`` (``L`` the common denominator of their ``q``), so ``e^{-theta s} = E^{-1}`` and ``cos(2 w theta)`` is
  ``(E^2 + E^{-2})/2`` with ``E = e^{i w theta}``;
* the expression is then a rational function of the symbols and the ``E_m`` (radicals and
  ``|.|`` taken as further new symbols), and it is zero if its numerator expands to 0.

That is sound for "identically zero": a rational function of independent symbols that vanishes
identically vanishes at any values of them, the exponentials included.  Relations such as
``cos^2 + sin^2 = 1`` hold by construction (``(E + 1/E)^2/4 - (E - 1/E)^2/4 = 1``).  The converse
(a nonzero form, so the sides differ) is not claimed here: :func:`dsm_symbolic.decision.exact.decide.equal`
then refutes only at an exact point where the two sides differ, enclosed rigorously.
"""

from __future__ import annotations

import math

import sympy as sp

#: the trigonometric functions, each as a rational function of ``E = e^{i u}``
_TRIG = {
    sp.cos: lambda E: (E + 1 / E) / 2,
    sp.sin: lambda E: (E - 1 / E) / (2 * sp.I),
    sp.tan: lambda E: (E - 1 / E) / (sp.I * (E + 1 / E)),
    sp.cot: lambda E: sp.I * (E + 1 / E) / (E - 1 / E),
    sp.sec: lambda E: 2 / (E + 1 / E),
    sp.csc: lambda E: 2 * sp.I / (E - 1 / E),
}


def _atoms(e):
    """The exponentials and trigonometric functions of ``e`` (those SymPy did not evaluate,
    ``cos(1)`` as well as ``cos(w theta)``)."""
    if not isinstance(e, sp.Basic):
        return set()
    return e.atoms(sp.exp, *_TRIG)


def has_transcendental(e):
    """Does ``e`` hold an exponential or a trigonometric function of a symbol?"""
    return bool(_atoms(e))


def in_exponentials(e):
    """``e`` as a rational function of new symbols ``E_m = e^{m/L}`` (module docstring), or
    None when an argument is not a sum of rational multiples of monomials free of such
    functions (nothing is then claimed)."""
    atoms = _atoms(e)
    if not atoms:
        return e
    exponents = {}
    for a in atoms:
        u = a.args[0]
        if _atoms(u):
            return None  # an exponential inside an exponent: not handled
        exponents[a] = sp.expand(u) if isinstance(a, sp.exp) else sp.expand(sp.I * u)
    terms = {}  # monomial -> the rational coefficients it carries
    split = {}
    for a, z in exponents.items():
        parts = []
        for t in sp.Add.make_args(z):
            q, m = t.as_coeff_Mul()
            if not q.is_Rational:
                return None
            parts.append((m, q))
            terms.setdefault(m, set()).add(q)
        split[a] = parts
    base = {}
    for m, qs in terms.items():
        L = math.lcm(*(int(q.q) for q in qs))
        base[m] = (sp.Dummy("E"), L)

    def power(parts):
        out = sp.Integer(1)
        for m, q in parts:
            E, L = base[m]
            out *= E ** int(q * L)
        return out

    reps = {}
    for a, parts in split.items():
        reps[a] = power(parts) if isinstance(a, sp.exp) else _TRIG[type(a)](power(parts))
    return e.xreplace(reps)


def zero_in_exponentials(e):
    """True if ``e`` is identically 0 as a rational function of the exponentials (module
    docstring), radicals and other functions (``|.|``, ``gamma``) as new symbols too; False
    means only "not shown"."""
    fast = _zero_by_half_angle(e)
    if fast is not None:
        return fast
    r = in_exponentials(e)
    if r is None:
        return False
    # every other function (|.|, gamma, log) and radical: one more independent symbol each
    opaque = {a: sp.Dummy("r") for a in r.atoms(sp.Function)}
    opaque.update({p: sp.Dummy("r") for p in r.atoms(sp.Pow) if not p.exp.is_Integer})
    r = r.xreplace(opaque)
    num, _ = sp.fraction(sp.together(r))
    return sp.expand(num) == 0


def _zero_by_half_angle(e):
    """:func:`zero_in_exponentials` where the only sines and cosines are of one argument ``u``
    and no exponential is: ``cos u = (1 - t^2)/(1 + t^2)``, ``sin u = 2t/(1 + t^2)`` (every point
    of the circle but ``(-1, 0)``, where a rational function defined there is continuous), each
    other function, radical and constant (``pi``) a new symbol, and the sum built in a sparse
    fraction field, reduced at each step: the squared amplitude of a delayed loop with two lags,
    a lag eliminated through the frequency equation, is shown 0 in a tenth of a second where
    ``together`` and ``expand`` take tens of seconds.  None when ``e`` is not of that form."""
    from sympy.polys.fields import field

    trig = e.atoms(sp.sin, sp.cos)
    if len({a.args[0] for a in trig}) != 1 or e.atoms(sp.exp, sp.tan, sp.cot) or e.has(sp.I, sp.Float):
        return None
    u, t = next(iter(trig)).args[0], sp.Dummy("t")
    r = e.xreplace({sp.cos(u): (1 - t**2) / (1 + t**2), sp.sin(u): 2 * t / (1 + t**2)})
    opaque = {a: sp.Dummy("r") for a in r.atoms(sp.Function, sp.NumberSymbol)}
    opaque.update({p: sp.Dummy("r") for p in r.atoms(sp.Pow) if not p.exp.is_Integer})
    r = r.xreplace(opaque)
    syms = sorted(r.free_symbols, key=sp.default_sort_key)
    K, *gens = field(syms, sp.QQ)
    names = dict(zip(syms, gens))

    def element(x):
        if x.is_Rational or x in names:
            return K(x) if x.is_Rational else names[x]
        if isinstance(x, (sp.Add, sp.Mul)):
            parts = [element(a) for a in x.args]
            acc = parts[0]
            for q in parts[1:]:
                acc = acc + q if isinstance(x, sp.Add) else acc * q
            return acc
        if isinstance(x, sp.Pow) and x.exp.is_Integer:
            return element(x.base) ** int(x.exp)
        raise ValueError(x)

    try:
        return not element(r)
    except (ValueError, ZeroDivisionError):
        return None


# ------------------------------------------------------------------ delays


def split_delay(G, s):
    """``(R, theta)`` with ``G = R(s) e^{-theta s}``, ``R`` free of exponentials and ``theta``
    free of ``s``; ``theta = 0`` for a ``G`` without exponentials of ``s``.  ValueError if the
    exponentials of ``s`` in ``G`` are not such a factor."""
    atoms = {a for a in _atoms(G) if a.has(s)}
    if not atoms:
        return G, sp.Integer(0)
    theta = sp.Integer(0)
    rest = sp.Integer(1)
    for f in sp.Mul.make_args(sp.factor_terms(G)):
        if isinstance(f, sp.exp) and f.has(s):
            slope = sp.diff(f.args[0], s)
            if slope.has(s) or sp.expand(f.args[0] - slope * s) != 0:
                raise ValueError(f"{f} is not a delay e^(-theta s)")
            theta -= slope
        else:
            rest *= f
    if any(a.has(s) for a in _atoms(rest)):
        raise ValueError(f"the exponentials of {s} in {G} are not one factor e^(-theta s)")
    return rest, sp.expand(theta)


def delayed(X, Y, phase):
    """``(Re, Im)`` of ``(X + i Y) e^{-i phase}``, ``X``, ``Y``, ``phase`` real:
    ``(X cos + Y sin, Y cos - X sin)``."""
    c, s = sp.cos(phase), sp.sin(phase)
    return X * c + Y * s, Y * c - X * s
