"""Equations that restate an earlier equation of the paper, or its real or imaginary part.

A paper poses an equation (``1 + N(A)\\,W(j\\omega) = 0``, "a periodic motion requires ...") or
derives one, and then writes it again in another form: "its imaginary part vanishes where
$\\omega^2 T\\mu = 1$", "the real part reads ...", "which is ...".  Such a step is not an
identity of its two sides, so plain algebra leaves it undecided; it is decided against the
equations printed before it in the same section (the last :data:`WINDOW`):

* VERIFIED when, with the functions and definitions applied, the numerator of ``left - right``
  is the numerator of an earlier equation (of its real or imaginary part, the names read as
  real, where it holds the imaginary unit) times a factor that cannot vanish: a nonzero number,
  ``pi`` and powers of names the paper states positive or negative.  The two equations then hold
  at the same points (where both are defined), so the step restates the earlier one; the reason
  names it.  Like a step that follows from a result (:mod:`.results`), the earlier equation is
  judged where it is printed.
* never REFUTED here: a step that is no such restatement may be a new condition, a result fixed
  by other equations, or the earlier equation evaluated at other values (a derived step that no
  values can satisfy with an established earlier equation is refuted by :mod:`.contradicts`).

A result ``X = e`` of a decorated name (``\\omega^\\star = 1/\\sqrt{T\\mu}``, ``A_h = ...``) is
the value of the unknown it is named after (``\\omega``, ``A``; an accent, ``\\tilde\\omega``,
makes another quantity): it is VERIFIED when it solves an earlier equation of the section
(:func:`solved`), and likewise never REFUTED.
"""

from __future__ import annotations

import sympy as sp

from . import functions as F

#: earlier equations of the section a step is compared with
WINDOW = 4
#: largest side (SymPy nodes) compared
MAX_OPS = 400

_PI = sp.Dummy("pi")


def difference(a, b):
    """``a - b`` for two scalar expressions, else None (a matrix, a set, a relation)."""
    if not all(isinstance(x, sp.Expr) and not getattr(x, "is_Matrix", False) for x in (a, b)):
        return None
    try:
        return a - b
    except (TypeError, ValueError, NotImplementedError):
        return None


def _numerator(e):
    """The expanded numerator of ``e`` (pi an indeterminate), or None."""
    if not isinstance(e, sp.Expr) or not F.small(e, MAX_OPS) or e.has(sp.re, sp.im):
        return None
    try:
        num = sp.expand(sp.fraction(sp.together(e.xreplace({sp.pi: _PI})))[0])
    except (TypeError, ValueError, ArithmeticError, RecursionError, NotImplementedError):
        return None
    return num if num.free_symbols - {_PI} else None


def forms(diff):
    """The equations ``diff = 0`` stands for: [(what, numerator)] -- itself when real, its
    real and imaginary parts (names real, a radical of a real expression real) when it holds
    the imaginary unit."""
    if not isinstance(diff, sp.Expr):
        return []
    if not diff.has(sp.I):
        num = _numerator(diff)
        return [("", num)] if num is not None else []
    out = []
    for what, real in (("the real part of ", True), ("the imaginary part of ", False)):
        num = _numerator(_real_part(diff, real))
        if num is not None:
            out.append((what, num))
    return out


def _real_part(z, real):
    """Re z (``real``) or Im z of ``z``, rational in the names, i and radicals of real
    expressions (each radical read as a real number), or None."""
    if not F.small(z, MAX_OPS):
        return None
    radicals = {p: sp.Dummy("r", real=True) for p in z.atoms(sp.Pow)
                if p.exp.is_Rational and not p.exp.is_Integer and not p.base.has(sp.I)}
    w = z.xreplace(radicals)
    if not F._rational_in_i(w):
        return None
    try:
        part = F._part(w, real)
        return part.xreplace({r: p for p, r in radicals.items()}) if radicals else part
    except (TypeError, ValueError, ArithmeticError, RecursionError, NotImplementedError):
        return None


def _opaque_applied(e, functions):
    """``e`` with an application of a function the paper does not define, ``N(a, \\omega)``,
    read as the one function it defines of that base and arity (``N_{\\mathrm{ST}}(a,
    \\omega)``); as it is where there is none or more than one."""
    from sympy.core.function import AppliedUndef

    if not isinstance(e, sp.Basic) or not functions:
        return e
    reps = {}
    for app in e.atoms(AppliedUndef):
        name = app.func.__name__
        if name in functions:
            continue
        same = [f for f, (params, _) in functions.items()
                if f != name and f.split("_")[0] == name and len(params) == len(app.args)]
        if len(same) == 1:
            params, body = functions[same[0]]
            reps[app] = body.xreplace(dict(zip(params, app.args)))
    return e.xreplace(reps) if reps else e


def enter(store, section):
    """Forget the equations of other sections than ``section``."""
    if store.get("section") != section:
        store.clear()
        store["section"] = section


def note(store, line, latex, a, b, functions=None):
    """Remember the equation ``a = b`` printed at ``line`` (``functions``: the paper's, for an
    application of one it does not define).  A complex equation ``L = R`` of two sides that are
    not 0 also stands for ``1/L = 1/R`` (``G(i\\omega) = -1/N`` read as ``N = -1/G(i\\omega)``,
    whose parts papers equate)."""
    a, b = (F.apply(_opaque_applied(x, functions), functions or {}) if isinstance(x, sp.Basic) else x
            for x in (a, b))
    diff = difference(a, b)
    if isinstance(a, sp.Symbol) and diff is not None and a not in b.free_symbols:
        store.setdefault("results", {})[a] = b  # a result: used with the next ones of the section
    got = forms(diff)
    if diff is not None and diff.has(sp.I) and _reciprocal(a) and _reciprocal(b):
        got += [(what + "the inverse of both sides of ", num)
                for what, num in forms(difference(1 / a, 1 / b))]
    if got:
        store.setdefault("equations", []).append((line, latex, got, diff, _poles((a, b))))
        del store["equations"][:-WINDOW]


def _reciprocal(x):
    """Is ``x`` printed as a nonzero number over something (``-1/N(a)``, ``1/(s(s+1))``), so
    that it is nowhere 0 (then ``L = R`` and ``1/L = 1/R`` hold at the same points)?"""
    top = sp.fraction(x)[0] if isinstance(x, sp.Expr) else None
    return top is not None and top.is_number and top != 0


def _poles(sides):
    """The polynomials under a division in ``sides`` (and their factors): where one vanishes the
    equation is not defined, so a factor among them cannot vanish where it holds."""
    out = set()
    for side in sides:
        if not isinstance(side, sp.Basic):
            continue
        for p in side.atoms(sp.Pow):
            if p.exp.is_Integer and p.exp < 0:
                base = sp.expand(p.base.xreplace({sp.pi: _PI}))
                out.add(base)
                try:
                    out |= {f for f, _ in sp.factor_list(base)[1]}
                except (TypeError, ValueError, ArithmeticError, sp.PolynomialError):
                    pass
    return out


def _nonvanishing(factor, signs, poles=frozenset()):
    """Is ``factor`` (a polynomial) a nonzero number times pi, powers of signed names and powers
    of ``poles``?"""
    for f in sp.Mul.make_args(factor):
        base = f.base if f.is_Pow and f.exp.is_Integer else f
        if base.is_Number and base != 0:
            continue
        if base == _PI or base in signs or base in poles or -base in poles:
            continue
        return False
    return True


def restates(a, b, store, signs):
    """``(line, latex, what, renamed)`` of the latest earlier equation that ``a = b``
    restates, or None."""
    diff = difference(a, b)
    mine = _numerator(diff) if isinstance(diff, sp.Expr) and not diff.has(sp.I) else None
    if mine is None:
        return None
    for line, latex, got, _, poles in reversed(store.get("equations", [])):
        for what, num in got:
            mine_here, renamed = _renamed(mine, num, signs)
            if not (mine_here.free_symbols - {_PI}) <= (num.free_symbols | set(signs)):
                continue
            try:
                ratio = sp.cancel(mine_here / num)
            except (TypeError, ValueError, ArithmeticError, RecursionError, NotImplementedError):
                continue
            top, bottom = sp.fraction(sp.factor(ratio))
            if ratio != 0 and _nonvanishing(top, signs, poles) and _nonvanishing(bottom, signs, poles):
                return line, latex, what, renamed
    return None


def _renamed(mine, num, signs):
    """``mine`` with its one name that the earlier equation lacks read as the unknown it is
    named after (``\\omega_p`` for ``\\omega``), when the equation has that unknown and ``mine``
    does not; (numerator, what was renamed or '')."""
    extra = mine.free_symbols - num.free_symbols - set(signs) - {_PI}
    if len(extra) == 1:
        (x,) = extra
        named = [y for y in num.free_symbols - mine.free_symbols if y.name == _base(x.name) != x.name]
        if len(named) == 1:
            return mine.xreplace({x: named[0]}), f", {x.name} for {named[0].name}"
    return mine, ""


def _base(name):
    """The name a result stands for: ``omegastar`` -> ``omega``, ``A_h`` -> ``A`` (a star or a
    subscript marks the value of the quantity; an accent makes another quantity)."""
    base = name.split("_")[0]
    return base[:-4] if base.endswith("star") and len(base) > 4 else base


def solved(values, store, signs):
    """Which results of one item solve an earlier equation of the section.

    ``values``: {result name: value}.  Each result ``X`` stands for the unknown of the earlier
    equation named as its base (``omega^\\star`` for ``omega``); the results stated before in
    the section are substituted with them (``A^\\star`` after ``\\omega^\\star``), each signed
    name is written ``s * y**2`` (``y > 0``, radicals exact).  A form of the equation (itself,
    or its real or imaginary part) in no names but the substituted unknowns and the paper's
    signed parameters that vanishes so, and not without ``X``'s value, credits ``X``.  Returns
    {result name: (line, latex, what)}."""
    got = {}
    together = {**store.get("results", {}), **values}
    for line, latex, _, diff, _ in reversed(store.get("equations", [])):
        for name, hit in _solves(together, line, latex, diff, signs).items():
            if sp.Symbol(name) not in values:
                continue
            got.setdefault(name, hit)
    return got


def _solves(values, line, latex, diff, signs):
    """:func:`solved` for one earlier equation ``diff = 0``: a result is credited by a form
    that vanishes with it and not without it (its value is what makes the form vanish)."""
    by_name = {s.name: s for s in diff.free_symbols}
    unknown = {x: by_name[_base(x.name)] for x in values
               if _base(x.name) != x.name and _base(x.name) in by_name and x not in diff.free_symbols}
    if not unknown:
        return {}
    subs = {u: values[x] for x, u in unknown.items()}
    got = {}
    for what, real in ((("the real part of ", True), ("the imaginary part of ", False))
                       if diff.has(sp.I) else (("", None),)):
        form = _form(diff, real)
        if form is None or not form.free_symbols <= set(subs) | set(signs):
            continue
        if not _vanishes(diff, real, subs, signs):
            continue
        for x, u in unknown.items():
            if u in form.free_symbols and x.name not in got and \
                    _vanishes(diff, real, {k: v for k, v in subs.items() if k != u}, signs) is False:
                got[x.name] = (line, latex, what)
    return got


def _vanishes(diff, real, subs, signs):
    """Does the form of ``diff`` (itself, or its real or imaginary part) vanish identically with
    ``subs`` and each signed name written ``s * y**2``?  True, False, or None (not decided)."""
    from .judge import _is_rational_function, _zero

    reps = {y: sign * sp.Symbol(f"{y.name}_sq", positive=True) ** 2 for y, sign in signs.items()}
    try:
        sub = diff.xreplace({k: v.xreplace(reps) for k, v in subs.items()}).xreplace(reps)
        if not F.small(sub, MAX_OPS):
            return None
        rest = sub if real is None else F._part(sub, real)
    except (TypeError, ValueError, ArithmeticError, RecursionError, NotImplementedError):
        return None
    if not _is_rational_function(rest):
        return None
    return _zero(rest)


def _form(diff, real):
    """``diff`` itself (``real`` None) or its real or imaginary part (names real), or None."""
    if real is None:
        return diff
    if not F._rational_in_i(diff):
        return None
    try:
        return F._part(diff, real)
    except (TypeError, ValueError, ArithmeticError, RecursionError, NotImplementedError):
        return None
