"""The expressions the prover accepts, their polynomial skeleton, and exact evaluation at points.

A statement's expressions are rational functions of *generators*: the real variables and the
non-polynomial pieces (``b**(p/q)`` as a power of the generator ``b**(1/q)``, ``Abs``, ``Max``,
``Min``, ``pi``, ``E``).  :class:`GenRing` maps an expression to a numerator/denominator pair of
``fmpq_mpoly`` over those generators (no cancellation, so every point where a denominator
vanishes stays visible) and back.
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp
from flint import fmpq, fmpq_mpoly_ctx

from ...errors import ProverError
from .numbers import Undefined, constant_sign, to_fmpq

RELATIONS = {
    sp.StrictLessThan: "<",
    sp.LessThan: "<=",
    sp.StrictGreaterThan: ">",
    sp.GreaterThan: ">=",
    sp.Equality: "==",
    sp.Unequality: "!=",
}

#: largest numerator and denominator of a rational exponent: ``b**(p/q)`` becomes the p-th
#: power of a generator, a polynomial of degree p to factor
MAX_EXPONENT = 1000

FLIP = {"<": ">", ">": "<", "<=": ">=", ">=": "<=", "==": "==", "!=": "!="}

#: sign sets satisfying ``e op 0``
OP_SIGNS = {
    "<": frozenset({-1}),
    "<=": frozenset({-1, 0}),
    ">": frozenset({1}),
    ">=": frozenset({0, 1}),
    "==": frozenset({0}),
    "!=": frozenset({-1, 1}),
}


def _fname(e) -> str:
    f = getattr(e, "func", type(e))
    return getattr(f, "__name__", str(f))


# ----------------------------------------------------------------------------- validation


def rationalize_floats(expr):
    """Replace every Float by the Rational of its decimal representation (exact)."""
    floats = expr.atoms(sp.Float)
    if not floats:
        return expr
    return expr.xreplace({f: sp.Rational(str(f)) for f in floats})


def is_named_constant(e) -> bool:
    """``pi``, ``E`` or ``gamma(r)`` at a rational ``r``: a transcendental constant the prover
    treats as a generator (its value enclosed by arb where a sign depends on it)."""
    return e is sp.pi or e is sp.E or (isinstance(e, sp.gamma) and e.args[0].is_Rational)


def check_expression(e: sp.Expr, where) -> None:
    """Raise :class:`ProverError` naming the first unsupported piece of ``e``."""
    if e.is_Symbol or e.is_Rational or is_named_constant(e):
        return
    if e.is_Number:
        raise ProverError(f"number {e} in {where} is not an exact rational")
    if isinstance(e, sp.Dummy):
        return
    if e.is_Add or e.is_Mul or isinstance(e, (sp.Abs, sp.Max, sp.Min)):
        for a in e.args:
            check_expression(a, where)
        return
    if e.is_Pow:
        b, x = e.args
        if not x.is_Rational:
            raise ProverError(f"unsupported power {e} in {where}: the exponent must be a rational number")
        if abs(int(x.p)) > MAX_EXPONENT or int(x.q) > MAX_EXPONENT:
            raise ProverError(f"power {e} in {where}: its exponent has a numerator or denominator "
                              f"beyond {MAX_EXPONENT}")
        check_expression(b, where)
        return
    if e in (sp.zoo, sp.oo, -sp.oo, sp.nan) or e.has(sp.I):
        raise ProverError(f"{e} in {where} is not a real expression")
    if isinstance(e, sp.exp):
        raise ProverError(f"unsupported function exp in {where}")
    raise ProverError(f"unsupported function {_fname(e)} in {where}")


# ----------------------------------------------------------------------------- generators


def generator_of(e: sp.Expr):
    """``(generator, power)`` when ``e`` is a non-polynomial leaf, else None."""
    if e.is_Pow:
        b, x = e.args
        if x.is_Rational and not x.is_Integer:
            q = int(x.q)
            return sp.Pow(b, sp.Rational(1, q)), int(x.p)
        return None
    if isinstance(e, (sp.Abs, sp.Max, sp.Min)) or is_named_constant(e):
        return e, 1
    return None


def collect_generators(exprs, variables) -> list:
    """The variables followed by every non-polynomial leaf of ``exprs``, in a stable order."""
    seen = {}
    for v in variables:
        seen[v] = None

    def walk(e):
        if e.is_Symbol:
            seen.setdefault(e, None)
            return
        if e.is_Number:
            return
        g = generator_of(e)
        if g is not None:
            seen.setdefault(g[0], None)
            return
        for a in e.args:
            walk(a)

    for e in exprs:
        walk(e)
    vs = list(variables)
    others = sorted((g for g in seen if g not in set(vs)), key=sp.default_sort_key)
    return vs + others


class GenRing:
    """Polynomials over generators (variables first, then non-polynomial leaves)."""

    def __init__(self, generators):
        self.gens = list(generators)
        self.index = {g: i for i, g in enumerate(self.gens)}
        names = tuple(f"g{i}" for i in range(max(1, len(self.gens))))
        self.ctx = fmpq_mpoly_ctx.get(names, "lex")
        self.gen_polys = self.ctx.gens()
        self._memo: dict = {}

    def one(self):
        return self.ctx.from_dict({(0,) * self.ctx.nvars(): 1})

    def constant(self, c):
        return self.ctx.from_dict({(0,) * self.ctx.nvars(): to_fmpq(c)}) if c != 0 else self.ctx.from_dict({})

    def to_ratfunc(self, e):
        """``(N, D)`` with ``e == N/D`` as expressions; denominators are never cancelled."""
        got = self._memo.get(e)
        if got is None:
            got = self._to_ratfunc(e)
            self._memo[e] = got
        return got

    def _to_ratfunc(self, e):
        one = self.one()
        if e.is_Rational:
            return self.constant(sp.Rational(e)), one
        if e in self.index:
            return self.gen_polys[self.index[e]], one
        g = generator_of(e)
        if g is not None:
            gen, p = g
            if gen not in self.index:
                raise ProverError(f"internal: generator {gen} missing")
            x = self.gen_polys[self.index[gen]]
            return (x ** p, one) if p >= 0 else (one, x ** (-p))
        if e.is_Add:
            n, d = self.to_ratfunc(e.args[0])
            for a in e.args[1:]:
                n2, d2 = self.to_ratfunc(a)
                if d == d2:
                    n = n + n2
                elif d2.is_one():
                    n = n + n2 * d
                elif d.is_one():
                    n, d = n * d2 + n2, d2
                else:
                    g = d.gcd(d2)
                    if g.is_one():
                        n, d = n * d2 + n2 * d, d * d2
                    else:
                        a1, a2 = d2 / g, d / g
                        n, d = n * a1 + n2 * a2, d * a1
            return n, d
        if e.is_Mul:
            n, d = one, one
            for a in e.args:
                n2, d2 = self.to_ratfunc(a)
                n, d = n * n2, d * d2
            return n, d
        if e.is_Pow:
            b, x = e.args
            if x.is_Integer:
                n, d = self.to_ratfunc(b)
                k = int(x)
                return (n ** k, d ** k) if k >= 0 else (d ** (-k), n ** (-k))
        if e.is_Symbol:
            raise ProverError(f"internal: symbol {e} missing from the generators")
        raise ProverError(f"unsupported function {_fname(e)} in {e}")

    def to_sympy(self, poly) -> sp.Expr:
        terms = []
        for exps, c in poly.to_dict().items():
            coeff = sp.Rational(int(c.p), int(c.q))
            mono = [self.gens[i] ** int(k) for i, k in enumerate(exps) if k]
            terms.append(sp.Mul(coeff, *mono))
        return sp.Add(*terms)

    def used(self, poly) -> frozenset:
        """Indices of the generators occurring in ``poly``."""
        out = set()
        for exps in poly.to_dict():
            out.update(i for i, k in enumerate(exps) if k)
        return frozenset(out)


# ----------------------------------------------------------------------------- exact evaluation


def exact_value(e: sp.Expr, point: dict) -> sp.Expr:
    """The exact real value of ``e`` at ``point`` (symbol -> Rational), bottom-up.

    Raises :class:`Undefined` when a denominator vanishes or a root of a negative number is taken,
    so that a point where the statement has no meaning is never reported as a counterexample.
    """
    memo: dict = {}

    def ev(x):
        got = memo.get(x)
        if got is not None:
            return got
        r = _ev(x)
        memo[x] = r
        return r

    def _ev(x):
        if x.is_Symbol:
            if x not in point:
                raise Undefined(f"no value for {x}")
            return point[x]
        if x.is_Number or is_named_constant(x):
            return x
        if x.is_Add:
            return sp.Add(*[ev(a) for a in x.args])
        if x.is_Mul:
            return sp.Mul(*[ev(a) for a in x.args])
        if x.is_Pow:
            b = ev(x.args[0])
            k = x.args[1]
            s = constant_sign(b)
            if s is None:
                raise Undefined(f"cannot decide the sign of {b}")
            if (k.is_negative and s == 0) or (not k.is_Integer and s < 0):
                raise Undefined(f"{x} is undefined at this point")
            if not k.is_Integer and b.is_Rational and max(abs(b.p), b.q) > 10 ** 12:
                # keep the root unevaluated: SymPy would try to factor the big integers
                return sp.Pow(b, k, evaluate=False)
            return sp.Pow(b, k)
        if isinstance(x, sp.Abs):
            v = ev(x.args[0])
            s = constant_sign(v)
            if s is None:
                raise Undefined(f"cannot decide the sign of {v}")
            return v if s >= 0 else -v
        if isinstance(x, (sp.Max, sp.Min)):
            vals = [ev(a) for a in x.args]
            best = vals[0]
            for v in vals[1:]:
                s = constant_sign(v - best)
                if s is None:
                    raise Undefined(f"cannot compare {v} and {best}")
                if (s > 0) == isinstance(x, sp.Max) and s != 0:
                    best = v
            return best
        raise Undefined(f"cannot evaluate {x}")

    return ev(e)


def exact_truth(b, point: dict):
    """Truth of a SymPy Boolean at a rational point: True, False, or None (undefined/undecidable)."""
    if b is sp.true or b is True:
        return True
    if b is sp.false or b is False:
        return False
    if type(b) in RELATIONS:
        try:
            s = constant_sign(exact_value(b.lhs, point) - exact_value(b.rhs, point))
        except Undefined:
            return None
        if s is None:
            return None
        return s in OP_SIGNS[RELATIONS[type(b)]]
    if isinstance(b, sp.Not):
        t = exact_truth(b.args[0], point)
        return None if t is None else not t
    if isinstance(b, (sp.And, sp.Or)):
        vals = [exact_truth(a, point) for a in b.args]
        if any(v is None for v in vals):
            return None
        return all(vals) if isinstance(b, sp.And) else any(vals)
    if isinstance(b, sp.Implies):
        p, q = (exact_truth(a, point) for a in b.args)
        return None if p is None or q is None else (not p) or q
    if isinstance(b, sp.Equivalent):
        vals = [exact_truth(a, point) for a in b.args]
        if any(v is None for v in vals):
            return None
        return all(v == vals[0] for v in vals)
    if isinstance(b, sp.Xor):
        vals = [exact_truth(a, point) for a in b.args]
        if any(v is None for v in vals):
            return None
        return sum(vals) % 2 == 1
    return None


def as_point(values: dict) -> dict:
    """symbol -> Rational from symbol -> (Fraction | fmpq | str)."""
    out = {}
    for k, v in values.items():
        if isinstance(v, fmpq):
            out[k] = sp.Rational(int(v.p), int(v.q))
        elif isinstance(v, Fraction):
            out[k] = sp.Rational(v.numerator, v.denominator)
        else:
            out[k] = sp.Rational(v)
    return out
