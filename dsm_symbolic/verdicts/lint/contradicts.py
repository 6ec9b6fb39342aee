"""A derived equation that no values can satisfy together with an established earlier one.

A paper derives ``K/(\\omega_p(1 + \\omega_p^2\\tau^2)) = \\pi b/4`` (decided VERIFIED) and then,
"which fixes the frequency as the root of", prints ``\\tau^2\\omega_p^3 + \\omega_p = 2K/(\\pi b)``.
The two cannot hold at once: with the numerators ``n1``, ``n2`` and the denominators ``d1``,
``d2`` (where an equation holds its denominators are not 0), 1 lies in the ideal of
``n1, n2, 1 - t d1 d2`` (a Groebner basis over Q, pi an indeterminate), so no complex values of
the names, whatever the parameters, satisfy both.  Such a step is REFUTED when:

* its prose says it follows (``gives``, ``hence``, ``which fixes`` ...: :data:`.roles.DERIVED`);
* the earlier equation is one of the last four of the section, was itself decided VERIFIED (as a
  restatement or a solved result) or posed by the paper as an assumption, is no value of one
  name (``\\omega = 1``: a case, which a later case may change), and has every name of the step
  (so the step speaks of the same quantities: no new unknown, no other branch);
* both are rational in their names, without the imaginary unit, small (:data:`MAX_OPS`,
  at most :data:`MAX_DEGREE` in total degree and :data:`MAX_NAMES` names).

A step that restates, or is consistent with, the earlier equation is never REFUTED here.
"""

from __future__ import annotations

import sympy as sp

from . import functions as F

#: largest side (SymPy nodes) looked at
MAX_OPS = 200
#: largest total degree of a numerator or denominator
MAX_DEGREE = 8
#: most names in the two equations together
MAX_NAMES = 6

_PI = sp.Dummy("pi")
_T = sp.Dummy("t")


def _parts(diff):
    """(numerator, denominator) of ``diff`` expanded, pi an indeterminate; None if ``diff`` is
    not a small rational function of names without i."""
    if not isinstance(diff, sp.Expr) or diff.has(sp.I) or not F.small(diff, MAX_OPS):
        return None
    e = diff.xreplace({sp.pi: _PI})
    if not F._rational_in_i(e):
        return None
    try:
        num, den = (sp.expand(x) for x in sp.fraction(sp.together(e)))
        if num == 0 or not all(sp.Poly(x, *e.free_symbols).total_degree() <= MAX_DEGREE
                               for x in (num, den) if x.free_symbols):
            return None
    except (TypeError, ValueError, ArithmeticError, RecursionError, sp.PolynomialError):
        return None
    return num, den


def note(store, line, latex, diff):
    """Remember the established equation ``diff = 0`` printed at ``line``; not a value of one
    name (``\\omega = 1``: a case the paper looks at, which a later case may change)."""
    got = _parts(diff)
    if got is not None and not _a_value(*got):
        store.setdefault("established", []).append((line, latex, got))
        del store["established"][:-4]


def _a_value(num, den):
    """Does ``num/den = 0`` fix one name to a number (degree 1 in its only name)?"""
    names = num.free_symbols | den.free_symbols
    return len(names) == 1 and not den.free_symbols and sp.degree(num, *names) == 1


def contradicted(diff, store):
    """``(line, latex)`` of the latest established equation of the section that cannot hold
    together with ``diff = 0``, or None."""
    mine = _parts(diff)
    if mine is None:
        return None
    names = mine[0].free_symbols | mine[1].free_symbols
    for line, latex, (num, den) in reversed(store.get("established", [])):
        theirs = num.free_symbols | den.free_symbols
        if not names <= theirs or len(theirs) > MAX_NAMES:
            continue
        if _inconsistent(num, den, *mine, sorted(theirs, key=lambda s: s.name)):
            return line, latex
    return None


def _inconsistent(n1, d1, n2, d2, gens):
    """Is 1 in the ideal of n1, n2 and 1 - t d1 d2 over Q?"""
    try:
        basis = sp.groebner([n1, n2, 1 - _T * d1 * d2], _T, *gens, order="grevlex", domain="QQ")
    except (TypeError, ValueError, ArithmeticError, RecursionError, sp.PolynomialError):
        return False
    return list(basis.exprs) == [1]
