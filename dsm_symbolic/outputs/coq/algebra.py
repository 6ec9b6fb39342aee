"""SymPy side of the Coq export: everything computed to *write* a proof (never to trust one).

Nothing here decides a claim.  These helpers pick the multiplier of a reduction step, factor a
denominator, orient factors so a positivity tactic can follow them, and search a
Positivstellensatz certificate; every one of those choices ends up in the ``.v`` file, where coqc
checks it.  A wrong choice makes the proof fail, never makes a false claim pass.

Abstraction
-----------
``sqrt(e)``, ``pi``, ``Abs(x)`` and ``sign(x)`` are replaced by placeholder symbols, so that
polynomial algorithms (``factor_list``, ``reduced``) see polynomials.  ``e**(k/2)`` becomes
``u**k`` with ``u`` the placeholder of ``sqrt(e)``; the relation ``u**2 - e = 0`` is recorded and
is what a proof "modulo relations" uses (in Coq: ``pow2_sqrt``).
"""

from __future__ import annotations

import functools
import itertools
import math
from dataclasses import dataclass, field

import sympy as sp

from .printer import NotExportable, factored_mul


def half_pow(base, p=1):
    """``base**(p/2)`` kept unevaluated (``sqrt(4 x)`` is not rewritten to ``2 sqrt(x)``)."""
    return sp.Pow(base, sp.Rational(p, 2), evaluate=False)


@dataclass
class Relation:
    """A polynomial ``poly = 0`` known in the Coq context, with the text Coq sees.

    ``text`` is the printed left side (``(sqrt (1 - 2 * ft) ^ 2 - (1 - 2 * ft))`` or
    ``(lhs - rhs)``); ``proof`` proves ``text = 0`` in the lemma's context.
    """

    poly: sp.Expr
    text: str
    proof: str
    #: ``poly = scale * (the printed left side)``: ``poly`` is the numerator (a polynomial)
    scale: sp.Expr = sp.Integer(1)

    @staticmethod
    def of(expr, text, proof):
        """The relation ``expr = 0`` (a rational function) through its numerator."""
        n, d = sp.fraction(sp.together(sp.expand(expr)))
        return Relation(sp.expand(n), text, proof, sp.expand(d))


class Abstraction:
    """Replace the non-polynomial atoms of expressions by placeholder symbols (see module doc)."""

    def __init__(self):
        self.sym_of: dict = {}
        self.atom_of: dict = {}
        self.kind: dict = {}

    def _atom(self, atom, kind):
        if atom not in self.sym_of:
            u = sp.Symbol(f"_dsm_atom{len(self.sym_of)}", real=True)
            self.sym_of[atom] = u
            self.atom_of[u] = atom
            self.kind[u] = kind
        return self.sym_of[atom]

    def __call__(self, e):
        if isinstance(e, (int,)):
            return sp.Integer(e)
        if e is sp.pi:
            return self._atom(sp.pi, "pi")
        if e.is_Atom:
            return e
        if isinstance(e, sp.Pow) and e.exp.is_Rational and not e.exp.is_Integer:
            if e.exp.q != 2:
                raise NotExportable(f"rational power {e.exp}")
            u = self._atom(half_pow(e.base), "sqrt")
            return u ** e.exp.p
        if isinstance(e, sp.Abs):
            return self._atom(e, "abs")
        if isinstance(e, sp.sign):
            return self._atom(e, "sign")
        if isinstance(e, (sp.Add, sp.Mul, sp.Pow)):
            return e.func(*[self(a) for a in e.args])
        if isinstance(e, sp.Function):
            raise NotExportable(f"unsupported function ({type(e).__name__})")
        return e

    def sqrt_atoms(self):
        return [u for u in self.atom_of if self.kind[u] == "sqrt"]

    def restore(self, e):
        return e.xreplace(self.atom_of)


def rational_parts(e):
    """Numerator and denominator of a rational function (after ``together``), expanded."""
    n, d = sp.fraction(sp.together(e))
    return sp.expand(n), sp.expand(d)


@functools.lru_cache(maxsize=4096)
def factor_parts(e):
    """``(c, num_factors, den_factors)`` of a rational function: ``c * prod q**k / prod r**k``."""
    n, d = sp.fraction(sp.cancel(sp.together(e)))
    cn, fn = sp.factor_list(sp.expand(n))
    cd, fd = sp.factor_list(sp.expand(d))
    return sp.Rational(cn) / sp.Rational(cd) if cd != 0 else None, fn, fd


def _value(e, point):
    v = sp.sympify(e, strict=True).xreplace(point)
    try:
        return complex(sp.N(v, 40))
    except (TypeError, ValueError):
        return None


def sign_at(e, point, tol=1e-25):
    """+1/-1/0 for the sign of ``e`` at ``point`` (numeric, 40 digits), None if not real."""
    v = _value(e, point)
    if v is None or abs(v.imag) > tol:
        return None
    if abs(v.real) <= tol:
        return 0
    return 1 if v.real > 0 else -1


def positive_form(e, point=None):
    """``e`` written as ``c * prod f**k / prod g**k`` with ``c > 0`` and every factor positive at
    ``point`` (odd-power factors are negated as needed); ``None`` if ``e`` is negative there.

    Returned as an unevaluated product (printed factor by factor), for ``dsm_pos``.
    """
    c, fn, fd = factor_parts(e)
    if c is None:
        return None
    num, den = [], []
    for lst, out in ((fn, num), (fd, den)):
        for q, k in lst:
            if point is not None and k % 2 == 1:
                sgn = sign_at(q, point)
                if sgn == -1:
                    q, c = sp.expand(-q), -c
            out.append(q if k == 1 else sp.Pow(q, k, evaluate=False))
    if c <= 0:
        return None
    factors = []
    if c.p != 1:
        factors.append(sp.Integer(c.p))
    factors.extend(num)
    denominator = factored_mul(*( [sp.Integer(c.q)] if c.q != 1 else [] ), *den)
    if denominator != 1:
        factors.append(sp.Pow(denominator, -1, evaluate=False))
    return factored_mul(*factors) if factors else sp.Integer(1)


def reduce_mod(poly, relations, gens_first=()):
    """``(quotients, remainder)`` of ``poly`` modulo the relation polynomials (division, lex
    order with ``gens_first`` highest)."""
    poly = sp.expand(poly)
    if not relations:
        return [], poly
    syms = set(poly.free_symbols)
    for r in relations:
        syms |= r.free_symbols
    first = [g for g in gens_first if g in syms]
    rest = sorted(syms - set(first), key=lambda s: s.name)
    gens = first + rest
    if not gens:
        return [sp.Integer(0)] * len(relations), poly
    try:
        Q, r = sp.reduced(poly, [sp.expand(x) for x in relations], *gens, order="lex")
    except (sp.PolynomialError, sp.polys.polyerrors.PolificationFailed, sp.polys.polyerrors.GeneratorsError):
        return None, poly
    return [sp.expand(q) for q in Q], sp.expand(r)


# -- sample points -------------------------------------------------------------------------------

def _bounds(sym, conditions):
    lo, hi = None, None
    if sym.is_positive:
        lo = sp.Integer(0)
    if sym.is_negative:
        hi = sp.Integer(0)
    for c in conditions:
        if not isinstance(c, (sp.StrictLessThan, sp.LessThan, sp.StrictGreaterThan, sp.GreaterThan)):
            continue
        a, b = (c.lhs, c.rhs) if isinstance(c, (sp.StrictLessThan, sp.LessThan)) else (c.rhs, c.lhs)
        if a == sym and b.is_Number:
            hi = b if hi is None else min(hi, b)
        if b == sym and a.is_Number:
            lo = a if lo is None else max(lo, a)
    return lo, hi


def _candidates(sym, conditions):
    lo, hi = _bounds(sym, conditions)
    steps = [sp.Rational(1, 3), sp.Integer(1), sp.Rational(5, 2), sp.Rational(1, 7), sp.Integer(7)]
    if lo is not None and hi is not None:
        w = hi - lo
        return [lo + w * t for t in (sp.Rational(1, 2), sp.Rational(1, 3), sp.Rational(2, 3),
                                     sp.Rational(1, 7), sp.Rational(6, 7))]
    if hi is not None:
        return [hi - t for t in steps]
    if lo is not None:
        return [lo + t for t in steps]
    return [sp.Rational(1, 3), sp.Rational(-1, 2), sp.Integer(2), sp.Integer(-3), sp.Rational(5, 7)]


def _holds(cond, point):
    try:
        v = cond.xreplace(point)
    except Exception:  # noqa: BLE001 - a condition that cannot be evaluated does not hold
        return False
    if v in (sp.true, True):
        return True
    if v in (sp.false, False):
        return False
    if isinstance(v, sp.Equality):
        d = _value(v.lhs - v.rhs, {})
        return d is not None and abs(d) < 1e-25
    if isinstance(v, sp.Unequality):
        d = _value(v.lhs - v.rhs, {})
        return d is not None and abs(d) > 1e-25
    if isinstance(v, (sp.StrictLessThan, sp.LessThan, sp.StrictGreaterThan, sp.GreaterThan)):
        d = _value(v.rhs - v.lhs if isinstance(v, (sp.StrictLessThan, sp.LessThan))
                   else v.lhs - v.rhs, {})
        if d is None or abs(d.imag) > 1e-25:
            return False
        return d.real > 1e-25 if isinstance(v, (sp.StrictLessThan, sp.StrictGreaterThan)) else d.real > -1e-25
    if isinstance(v, sp.logic.boolalg.Boolean):
        try:
            return bool(sp.simplify_logic(v))
        except Exception:  # noqa: BLE001
            return False
    return False


def find_sample(symbols, conditions, defs=(), tries=600):
    """A rational point satisfying ``conditions`` (exactly, where SymPy decides), or ``None``.

    ``defs`` are ``(symbol, expression)`` definitions evaluated in order after the free symbols
    are chosen.  Only guides the orientation of factors; coqc checks the result.
    """
    defined = [d for d, _ in defs]
    free = sorted([s for s in symbols if s not in defined], key=lambda s: s.name)
    cands = [_candidates(s, conditions) for s in free]
    for n, combo in enumerate(itertools.product(*cands)):
        if n >= tries:
            break
        point = dict(zip(free, combo))
        for d, e in defs:
            point[d] = sp.sympify(e, strict=True).xreplace(point)
        if all(_holds(c, point) for c in conditions):
            return point
    return None


def atom_point(abst: Abstraction, point):
    """Extend a sample point by the values of the abstraction's placeholders."""
    if point is None:
        return None
    out = dict(point)
    for u, atom in abst.atom_of.items():
        out[u] = atom.xreplace(point)
    return out


# -- denominators --------------------------------------------------------------------------------

def denominator_bases(e, subs=None):
    """The bases ``b`` of every negative power ``b**-k`` in ``e`` as printed (including inside the
    values of ``subs``, which the printer writes in place of their symbols)."""
    subs = subs or {}
    out = []

    def walk(x):
        if isinstance(x, sp.Symbol):
            if x in subs:
                walk(subs[x])
            return
        if isinstance(x, sp.Pow) and x.exp.is_Rational and x.exp.is_negative:
            out.append(x.base)
        for a in getattr(x, "args", ()):
            if isinstance(a, sp.Basic):
                walk(a)

    walk(e)
    return out


def apply_defs(e, defs):
    """``e`` with the defining equations ``(symbol, value)`` substituted (SymPy evaluates)."""
    for d, v in defs:
        e = e.xreplace({d: v})
    return e


# -- Positivstellensatz certificates (LP) ---------------------------------------------------------

@dataclass
class Certificate:
    """``sum_j lam_j * prod(gens[j]) + lam0 + sum_k t_k * relations[k] == 0`` identically, with
    ``lam >= 0`` and a positive weight on a strictly positive product: with every generator
    ``>= 0`` (``> 0`` for strict ones) this is a contradiction.  The negated goal is one of the
    generators."""

    products: list = field(default_factory=list)   # (lam, tuple of generator indices | ("sq", m))
    constant: sp.Rational = sp.Integer(0)
    multipliers: list = field(default_factory=list)  # (relation index, polynomial t_k)


def _monomials(gens, degree):
    out = [sp.Integer(1)]
    for d in range(1, degree + 1):
        for combo in itertools.combinations_with_replacement(gens, d):
            out.append(sp.Mul(*combo))
    return out


def find_certificate(generators, relations, max_degree=3, max_products=400):
    """Search a certificate (see :class:`Certificate`) by linear programming.

    Parameters
    ----------
    generators : list of (poly, strict)
        Polynomials known ``>= 0`` (``> 0`` when strict), the negated goal among them.
    relations : list of poly
        Polynomials known ``= 0``.

    Returns the certificate with exact rational weights, or ``None``.
    """
    gens_syms = set()
    for g, _ in generators:
        gens_syms |= g.free_symbols
    for r in relations:
        gens_syms |= r.free_symbols
    syms = sorted(gens_syms, key=lambda s: s.name)
    if not syms or len(syms) > 6:
        return None
    got = _certificate_products(generators, syms, max_degree, max_products)
    if got is None:
        return None
    prods, polys, strict = got
    maxdeg = max([p.total_degree() for p in polys] + [1])
    mults = []
    for k, r in enumerate(relations):
        rp = sp.Poly(sp.expand(r), *syms)
        degree = max(0, maxdeg - rp.total_degree())
        if math.comb(len(syms) + degree, degree) > MAX_MULTIPLIERS:
            return None  # the multipliers alone would be a linear program no certificate search needs
        for m in _monomials(syms, degree):
            mults.append((k, m, sp.Poly(m, *syms) * rp))
    x = _certificate_lp(syms, polys, strict, mults)
    if x is None:
        return None
    cert = _exact_certificate(syms, prods, polys, strict, mults, x)
    if cert is None:
        return None
    # final exact check of the identity
    total = cert.constant
    for lam, c in cert.products:
        total += lam * (c[1] ** 2 if c[0] == "sq" else sp.Mul(*[generators[i][0] for i in c]))
    for k, t in cert.multipliers:
        total += t * relations[k]
    if sp.expand(total) != 0:
        return None
    merged = {}
    for k, t in cert.multipliers:
        merged[k] = sp.expand(merged.get(k, 0) + t)
    cert.multipliers = [(k, t) for k, t in sorted(merged.items()) if t != 0]
    return cert


#: the highest power of one generator a certificate weighs, and the largest linear program
#: (rows times columns, dense) solved for its weights
MAX_POWER = 8
MAX_LP_ENTRIES = 4_000_000
#: the most monomial multipliers of one relation (the monomials of the degree left to it)
MAX_MULTIPLIERS = 3000


def _certificate_products(generators, syms, max_degree, max_products):
    """The non-negative products a certificate may weigh: ``(prods, polys, strict)``, or
    ``None`` past ``max_products``."""
    prods = []
    for d in range(1, max_degree + 1):
        for combo in itertools.combinations_with_replacement(range(len(generators)), d):
            prods.append(combo)
            if len(prods) > max_products:
                return None
    # and the higher powers of each single generator, up to the degree of the problem
    # (Handelman-style: 20 t + 69 t^2 + 86 t^3 + 44 t^4 + 8 t^5 with t = -ft > 0)
    top = max([sp.Poly(g, *sorted(g.free_symbols, key=lambda x: x.name)).total_degree()
               for g, _ in generators if g.free_symbols] + [1])
    # bounded: a generator of high degree would ask for its powers up to that degree, products
    # of hundreds of thousands of terms and a linear program of terabytes
    top = min(top, MAX_POWER)
    for i in range(len(generators)):
        for d in range(max_degree + 1, top + 1):
            prods.append((i,) * d)
    gpolys = [sp.Poly(sp.expand(g), *syms) for g, _ in generators]
    memo = {(): sp.Poly(1, *syms)}

    def product(c):
        if c not in memo:
            memo[c] = product(c[:-1]) * gpolys[c[-1]]
        return memo[c]

    polys = [product(c) for c in prods]
    strict = [all(generators[i][1] for i in c) for c in prods]
    # squares of monomials (of degree 1 and 2) are non-negative too: (f tau)^2 >= 0
    for m in _monomials(syms, 2)[1:]:
        prods.append(("sq", m))
        pm = sp.Poly(m, *syms)
        polys.append(pm * pm)
        strict.append(False)
    return prods, polys, strict


def _certificate_lp(syms, polys, strict, mults):
    """The floating-point weights of a certificate by linear programming, or ``None``."""
    try:
        import numpy as np
        from scipy.optimize import linprog
    except ImportError:  # pragma: no cover - scipy is a dependency
        return None

    monos = set()
    for p in polys:
        monos |= set(p.monoms())
    for _, _, p in mults:
        monos |= set(p.monoms())
    zero = tuple(0 for _ in syms)
    monos.add(zero)
    monos = sorted(monos)
    index = {m: i for i, m in enumerate(monos)}
    ncols = len(polys) + 1 + len(mults)   # lambdas, lam0, t's
    if len(monos) * ncols > MAX_LP_ENTRIES:
        return None  # no certificate of this size is looked for (the lemma tries the tactics alone)
    A = np.zeros((len(monos), ncols))
    for j, p in enumerate(polys):
        for m, c in p.terms():
            A[index[m], j] += float(c)
    A[index[zero], len(polys)] += 1.0
    for j, (_, _, p) in enumerate(mults):
        for m, c in p.terms():
            A[index[m], len(polys) + 1 + j] += float(c)
    b = np.zeros(len(monos))
    # strictness: lam0 + sum over strict products >= 1
    row = np.zeros(ncols)
    row[len(polys)] = -1.0
    for j, st in enumerate(strict):
        if st:
            row[j] = -1.0
    bounds = [(0, None)] * (len(polys) + 1) + [(None, None)] * len(mults)
    cost = np.concatenate([np.ones(len(polys) + 1), np.zeros(len(mults))])
    res = linprog(cost, A_ub=row[None, :], b_ub=[-1.0], A_eq=A, b_eq=b, bounds=bounds,
                  method="highs")
    if not res.success:
        return None
    return res.x


def _exact_certificate(syms, prods, polys, strict, mults, x):
    """The certificate with exact rational weights near the LP's ``x`` (re-solved on its
    support, every multiplier free), or ``None``."""
    ncols = len(polys) + 1 + len(mults)
    support = [j for j in range(len(polys) + 1) if x[j] > 1e-9]
    cols = support + list(range(len(polys) + 1, ncols))
    unknowns = sp.symbols(f"c0:{len(cols)}")
    expr = 0
    for u, j in zip(unknowns, cols):
        if j < len(polys):
            expr += u * polys[j].as_expr()
        elif j == len(polys):
            expr += u
        else:
            expr += u * mults[j - len(polys) - 1][2].as_expr()
    eqs = sp.Poly(sp.expand(expr), *syms).coeffs()
    guess = {u: sp.nsimplify(x[j], rational=True, tolerance=1e-9) for u, j in zip(unknowns, cols)}
    sol = _exact_solution(eqs, unknowns, guess)
    if sol is None:
        return None
    cert = Certificate()
    strict_weight = 0
    for u, j in zip(unknowns, cols):
        v = sol[u]
        if j < len(polys):
            if v < 0:
                return None
            if v != 0:
                cert.products.append((v, prods[j]))
                if strict[j]:
                    strict_weight += v
        elif j == len(polys):
            if v < 0:
                return None
            cert.constant = v
            strict_weight += v
        else:
            if v != 0:
                k, m, _ = mults[j - len(polys) - 1]
                cert.multipliers.append((k, v * m))
    if strict_weight <= 0:
        return None
    return cert


def _exact_solution(eqs, unknowns, guess):
    """An exact rational solution of the linear equations ``eqs`` close to ``guess``."""
    if all(sp.expand(e.xreplace(guess)) == 0 for e in eqs):
        return guess
    sol = sp.linsolve(eqs, list(unknowns))
    if not sol:
        return None
    (vec,) = list(sol)
    free = set().union(*[sp.sympify(v, strict=True).free_symbols for v in vec]) & set(unknowns)
    pick = {u: guess[u] for u in free}
    out = {u: sp.nsimplify(sp.sympify(v, strict=True).xreplace(pick)) for u, v in zip(unknowns, vec)}
    return out
