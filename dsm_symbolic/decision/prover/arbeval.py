"""Rigorous ball evaluation (python-flint ``arb``) of SymPy expressions.

``compile_expr`` turns an expression into a closure over a tuple of balls, one per variable.  The
result is a ball containing every value of the expression on the balls, or a non-finite ball when
the expression may be undefined there (root of a possibly negative number, division by a ball
containing 0).  Constants are converted from exact rationals (never from floats) at the precision
current when the closure is built; callers cache closures per precision.

Even powers and absolute values are evaluated on ``|x|`` and clamped to ``[0, oo)``, so that
``(x - a)^2`` is never negative however wide the ball; a radicand that the prover has shown to be
non-negative on the domain may be clamped the same way (``clamp``).
"""

from __future__ import annotations

import sympy as sp
from flint import arb, fmpq

from ...errors import ProverError

_NAN = None


def nan() -> arb:
    global _NAN
    if _NAN is None:
        _NAN = arb("nan")
    return _NAN


def abs_ball(b: arb) -> arb:
    if b >= 0:
        return b
    if b <= 0:
        return -b
    return abs(b).nonnegative_part()


def _pow_point(p: arb, n: int) -> arb:
    r = arb(1)
    base = p
    k = n
    while k:
        if k & 1:
            r = r * base
        k >>= 1
        if k:
            base = base * base
    return r


def ipow(b: arb, n: int) -> arb:
    """b**n for an integer n, from the end points (x^n is monotone on each sign), so a wide
    ball is not inflated by repeated ball products; even powers are >= 0."""
    if n == 0:
        return arb(1)
    if n < 0:
        return 1 / ipow(b, -n)
    if n == 1:
        return b
    if not b.is_finite():
        return nan()
    lo, hi = b.lower(), b.upper()
    if lo >= 0:
        return _pow_point(lo, n).union(_pow_point(hi, n))
    if hi <= 0:
        r = _pow_point(-hi, n).union(_pow_point(-lo, n))
        return r if n % 2 == 0 else -r
    if n % 2 == 0:
        m = (-lo).max(hi)
        return arb(0).union(_pow_point(m, n)).nonnegative_part()
    return (-_pow_point(-lo, n)).union(_pow_point(hi, n))


def imul(a: arb, b: arb) -> arb:
    """a*b; for wide balls from the end points (the ball product overestimates them)."""
    r = a * b
    if not r.is_finite() or (a.rad() * 8 <= abs(a.mid()) and b.rad() * 8 <= abs(b.mid())):
        return r
    al, ah, bl, bh = a.lower(), a.upper(), b.lower(), b.upper()
    c = (al * bl, al * bh, ah * bl, ah * bh)
    lo = c[0].min(c[1]).min(c[2]).min(c[3])
    hi = c[0].max(c[1]).max(c[2]).max(c[3])
    out = lo.union(hi)
    return out if out.rad() < r.rad() else r


def sign_ball(b: arb) -> arb:
    if b > 0:
        return arb(1)
    if b < 0:
        return arb(-1)
    return arb(0).union(arb(1)).union(arb(-1))


def _const(value: sp.Expr) -> arb:
    if value.is_Integer:
        return arb(int(value))
    if value.is_Rational:
        return arb(fmpq(int(value.p), int(value.q)))
    raise ProverError(f"constant {value} cannot be converted exactly")


def compile_expr(expr: sp.Expr, variables, clamp=frozenset()):
    """Compile ``expr`` into ``f(balls) -> arb``; ``variables`` orders the balls.

    Raises :class:`ProverError` for a function the evaluator does not support.
    """
    index = {v: i for i, v in enumerate(variables)}
    memo: dict = {}

    def comp(e):
        got = memo.get(e)
        if got is not None:
            return got
        f = _comp(e)
        memo[e] = f
        return f

    def _comp(e):
        leaf = _compile_leaf(e, index)
        if leaf is not None:
            return leaf
        if (e.is_Add or e.is_Pow) and len(e.args) > 1 and len(index) and e.free_symbols <= set(index):
            horner = _as_horner(e, variables)
            if horner is not None:
                return horner
        if e.is_Add or e.is_Mul or isinstance(e, (sp.Max, sp.Min)):
            return _compile_fold(e, [comp(a) for a in e.args])
        if e.is_Pow:
            return _compile_pow(e, comp(e.args[0]), clamp)
        if isinstance(e, sp.Abs):
            fa = comp(e.args[0])
            return lambda v: abs_ball(fa(v))
        if isinstance(e, sp.sign):
            fa = comp(e.args[0])
            return lambda v: sign_ball(fa(v))
        name = getattr(getattr(e, "func", None), "__name__", type(e).__name__)
        raise ProverError(f"unsupported function {name} in {e}")

    return comp(expr)


def _compile_leaf(e, index):
    """The evaluator of a variable, rational number or named constant; None for anything else."""
    if e.is_Symbol or isinstance(e, sp.Dummy):
        if e not in index:
            raise ProverError(f"variable {e} has no value in this evaluation")
        i = index[e]
        return lambda v: v[i]
    if e.is_Number:
        if e.is_Rational:
            c = _const(e)
            return lambda v: c
        raise ProverError(f"inexact number {e}; use Rational")
    if e is sp.pi:
        return lambda v: arb.pi()
    if e is sp.E:
        return lambda v: arb.const_e()
    if isinstance(e, sp.gamma) and e.args[0].is_Rational:
        r = e.args[0]
        return lambda v: arb(fmpq(int(r.p), int(r.q))).gamma()
    return None


def _compile_fold(e, fs):
    """The evaluator of a sum, product, Max or Min of the evaluators ``fs``."""
    if e.is_Add:
        def f_add(v, fs=fs):
            s = fs[0](v)
            for g in fs[1:]:
                s = s + g(v)
            return s
        return f_add
    if e.is_Mul:
        def f_mul(v, fs=fs):
            s = fs[0](v)
            for g in fs[1:]:
                s = imul(s, g(v))
            return s
        return f_mul
    is_max = isinstance(e, sp.Max)

    def f_mm(v, fs=fs):
        s = fs[0](v)
        for g in fs[1:]:
            s = s.max(g(v)) if is_max else s.min(g(v))
        return s
    return f_mm


def _compile_pow(e, fb, clamp):
    """The evaluator of ``b**x`` (``fb`` the base's): an integer power, or a rational one (a root
    of a base that is NaN where negative, unless ``b`` is clamped to its non-negative part)."""
    b, x = e.args
    if x.is_Integer:
        n = int(x)
        return lambda v: ipow(fb(v), n)
    if x.is_Rational:
        p, q = int(x.p), int(x.q)
        clamped = b in clamp

        def f_root(v):
            r = fb(v)
            if clamped:
                r = r.nonnegative_part()
            elif not r >= 0:
                return nan()
            r = r.sqrt() if q == 2 else r.root(q)
            return ipow(r, p)
        return f_root
    raise ProverError(f"unsupported power {e}: the exponent must be a rational number")


def _as_horner(e, variables):
    """Horner evaluator of ``e`` if it is a polynomial in ``variables`` with rational
    coefficients (the expanded form overestimates far more under cancellation)."""
    if any(not p.exp.is_Integer or p.exp < 0 for p in e.atoms(sp.Pow)) or e.has(sp.Abs, sp.Max, sp.Min, sp.pi, sp.E, sp.sign, sp.gamma):
        return None
    try:
        poly = sp.Poly(e, *variables, domain="QQ")
    except (sp.PolynomialError, sp.CoercionFailed, sp.GeneratorsNeeded):
        return None
    if poly.total_degree() < 2 and len(poly.terms()) < 3:
        return None
    terms = {m: fmpq(int(c.p), int(c.q)) for m, c in poly.terms()}
    return compile_poly_dict(terms, len(variables))


def compile_poly_dict(terms: dict, nvars: int):
    """Horner-form evaluator of a polynomial given as {exponent tuple: fmpq}.

    The polynomial is split by the exponent of the last variable; the coefficients are evaluated
    recursively.  Returns ``f(balls) -> arb``.
    """
    if nvars == 0 or not terms:
        c = arb(sum(terms.values(), fmpq(0)))
        return lambda v: c
    k = nvars - 1
    groups: dict[int, dict] = {}
    for exps, c in terms.items():
        groups.setdefault(exps[k], {})[exps[:k]] = c
    top = max(groups)
    coeffs = [compile_poly_dict(groups[d], k) if d in groups else None for d in range(top + 1)]
    if k == 0:
        from flint import arb_poly
        cs = [arb(sum(groups[d].values(), fmpq(0))) if d in groups else arb(0)
              for d in range(top + 1)]
        ap = arb_poly(cs)
        return lambda v: ap(v[0])

    def f_horner(v):
        x = v[k]
        acc = coeffs[top](v)
        for d in range(top - 1, -1, -1):
            acc = acc * x
            if coeffs[d] is not None:
                acc = acc + coeffs[d](v)
        return acc
    return f_horner
