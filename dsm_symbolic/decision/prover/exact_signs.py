"""Reduction of an expression to polynomial sign conditions, for the exact method
(:mod:`~dsm_symbolic.decision.prover.exact`).

Reduction to polynomial sign conditions (each factor of the reduced problem separately):

* ``Abs(u)``, ``Max``, ``Min`` are split into cases: ``F[|u|] = (u >= 0 and F[u]) or
  (u < 0 and F[-u])``, innermost first;
* ``sqrt(n/d)`` with a non-constant denominator becomes ``sqrt(n d)/|d|`` (valid where d != 0);
* a rational function ``N/D`` has the sign of ``N`` times that of ``D``, where ``D != 0`` (the
  denominators are never cancelled, so ``D = 0`` is exactly where the expression is undefined);
* a polynomial in a square root ``Y = sqrt(R)`` (outermost root first) is written
  ``A + B Y`` (``Y^2 -> R``), and with ``C = A^2 - B^2 R`` and ``Y >= 0``:

  - ``A + B Y > 0  <=>  (B >= 0 and (A > 0 or C < 0)) or (B < 0 and A > 0 and C > 0)``
    (for ``B >= 0``, ``A <= 0``: ``B Y > |A| <=> B^2 R > A^2``; for ``B < 0``:
    ``A > |B| Y <=> A > 0 and A^2 > B^2 R``),
  - ``A + B Y = 0  <=>  C = 0 and A B <= 0`` (then ``Y = -A/B >= 0``),
  - ``A + B Y < 0`` is the first rule for ``-A - B Y``;

  each radicand must be ``>= 0`` for the expression to be defined.
"""

from __future__ import annotations

import sympy as sp
from flint import fmpq, fmpq_mpoly_ctx, fmpq_poly

from . import logic as L
from .exprs import is_named_constant
from .univariate import ExactFailure, sgn

POS, ZERO, NEG = frozenset({1}), frozenset({0}), frozenset({-1})


class _Unsupported(ExactFailure):
    pass


class _Timeout(ExactFailure):
    pass


# ----------------------------------------------------------------------------- polynomials


class PolyRegistry:
    """Polynomials in the problem's variables, each up to a positive constant."""

    def __init__(self, variables):
        self.variables = tuple(variables)
        self.nv = len(self.variables)
        names = tuple(v.name for v in self.variables) or ("_",)
        self.ctx = fmpq_mpoly_ctx.get(names, "lex")
        self.polys = []
        self.keys: dict = {}

    def atom(self, poly, signs) -> tuple:
        """The formula ``sign(poly) in signs``."""
        d = poly.to_dict()
        if not d:
            return L.TRUE if 0 in signs else L.FALSE
        if poly.is_constant():
            c = next(iter(d.values()))
            return L.TRUE if sgn(c) in signs else L.FALSE
        lead = poly.leading_coefficient()
        if lead < 0:
            poly = -poly
            signs = frozenset(-s for s in signs)
            lead = -lead
        poly = poly * (1 / lead) if lead != 1 else poly
        key = str(poly)
        pid = self.keys.get(key)
        if pid is None:
            pid = len(self.polys)
            self.polys.append(poly)
            self.keys[key] = pid
        return ("p", pid, frozenset(signs))

    def signs3(self, poly):
        return self.atom(poly, POS), self.atom(poly, ZERO), self.atom(poly, NEG)

    def univariate(self, pid) -> fmpq_poly:
        d = self.polys[pid].to_dict()
        top = int(max(e[0] for e in d))
        cs = [fmpq(0)] * (top + 1)
        for e, c in d.items():
            cs[int(e[0])] = c
        return fmpq_poly(cs)


class _RadRing:
    """Polynomials in the variables and square-root generators ``Y_j = sqrt(R_j)``."""

    def __init__(self, registry: PolyRegistry, expr):
        self.registry = registry
        self.variables = registry.variables
        self.nv = registry.nv
        self.bases: list = []
        self.bindex: dict = {}
        self._discover(expr)
        names = tuple(v.name for v in self.variables) + tuple(f"_y{i}" for i in range(len(self.bases)))
        self.ctx = fmpq_mpoly_ctx.get(names or ("_",), "lex")
        self.gens = self.ctx.gens()
        self.vindex = {v: i for i, v in enumerate(self.variables)}
        self._memo: dict = {}
        self.R = []
        self.depth = []
        for b in self.bases:
            n, d = self.ratfunc(b)
            if not d.is_constant():
                raise _Unsupported(f"radicand {b} is not a polynomial")
            dc = next(iter(d.to_dict().values()))
            self.R.append(n * (1 / dc))
            inner = [j for j in self._rads_in(self.R[-1])]
            self.depth.append(1 + max((self.depth[j] for j in inner), default=0))
        self._sf_memo: dict = {}

    def _discover(self, e):
        if e.is_Pow and e.exp.is_Rational and not e.exp.is_Integer:
            if e.exp.q != 2:
                raise _Unsupported(f"root of order {e.exp.q} in {e}")
            self._discover(e.base)
            if e.base not in self.bindex:
                self.bindex[e.base] = len(self.bases)
                self.bases.append(e.base)
            return
        if is_named_constant(e):
            raise _Unsupported(f"the transcendental constant {e} is not eliminated")
        if isinstance(e, (sp.Abs, sp.Max, sp.Min)):
            raise _Unsupported(f"internal: unsplit {e}")
        for a in e.args:
            self._discover(a)

    def _rads_in(self, poly):
        out = set()
        for exps in poly.to_dict():
            out.update(j - self.nv for j in range(self.nv, len(exps)) if exps[j])
        return out

    def one(self):
        return self.ctx.from_dict({(0,) * self.ctx.nvars(): 1})

    def ratfunc(self, e):
        got = self._memo.get(e)
        if got is None:
            got = self._ratfunc(e)
            self._memo[e] = got
        return got

    def _ratfunc(self, e):
        one = self.one()
        if e.is_Rational:
            c = fmpq(int(e.p), int(e.q))
            return (one * c if c != 0 else self.ctx.from_dict({})), one
        if e.is_Symbol:
            if e not in self.vindex:
                raise _Unsupported(f"symbol {e} is not a variable of the problem")
            return self.gens[self.vindex[e]], one
        if e.is_Add:
            n, d = self.ratfunc(e.args[0])
            for a in e.args[1:]:
                n2, d2 = self.ratfunc(a)
                if d == d2:
                    n = n + n2
                else:
                    n, d = n * d2 + n2 * d, d * d2
            return n, d
        if e.is_Mul:
            n, d = one, one
            for a in e.args:
                n2, d2 = self.ratfunc(a)
                n, d = n * n2, d * d2
            return n, d
        if e.is_Pow:
            b, x = e.args
            if x.is_Integer:
                n, d = self.ratfunc(b)
                k = int(x)
                return (n ** k, d ** k) if k >= 0 else (d ** (-k), n ** (-k))
            if x.is_Rational and x.q == 2:
                y = self.gens[self.nv + self.bindex[b]]
                k = int(x.p)
                return (y ** k, one) if k >= 0 else (one, y ** (-k))
        raise _Unsupported(f"cannot write {e} as a polynomial in square roots")

    def psf(self, P):
        """``(POS, ZERO, NEG)`` formulas of the polynomial ``P`` over the square roots."""
        key = str(P)
        got = self._sf_memo.get(key)
        if got is not None:
            return got
        got = self._psf(P)
        self._sf_memo[key] = got
        return got

    def _psf(self, P):
        rads = self._rads_in(P)
        if not rads:
            return self.registry.signs3(self._project(P))
        j = max(rads, key=lambda r: self.depth[r])
        A, B = self._split(P, j)
        if B.is_zero():
            return self.psf(A)
        C = A * A - B * B * self.R[j]
        PA, ZA, NA = self.psf(A)
        PB, ZB, NB = self.psf(B)
        PC, ZC, NC = self.psf(C)
        GEA, LEA, GEB, LEB = L.OR(PA, ZA), L.OR(NA, ZA), L.OR(PB, ZB), L.OR(NB, ZB)
        pos = L.OR(L.AND(GEB, L.OR(PA, NC)), L.AND(NB, PA, PC))
        zero = L.AND(ZC, L.OR(L.AND(LEA, GEB), L.AND(GEA, LEB)))
        neg = L.OR(L.AND(LEB, L.OR(NA, NC)), L.AND(PB, NA, PC))
        return pos, zero, neg

    def _split(self, P, j):
        """``P = A + B Y_j`` modulo ``Y_j^2 = R_j``."""
        k = self.nv + j
        parts: dict[int, dict] = {}
        for exps, c in P.to_dict().items():
            e = int(exps[k])
            rest = exps[:k] + (0,) + exps[k + 1:]
            parts.setdefault(e, {})[rest] = c
        zero = self.ctx.from_dict({})
        A, B = zero, zero
        Rpow = {0: self.one()}

        def rp(n):
            if n not in Rpow:
                Rpow[n] = rp(n - 1) * self.R[j]
            return Rpow[n]

        for e, terms in parts.items():
            q = self.ctx.from_dict(terms)
            if e % 2 == 0:
                A = A + q * rp(e // 2)
            else:
                B = B + q * rp(e // 2)
        return A, B

    def _project(self, P):
        d = {exps[: self.nv]: c for exps, c in P.to_dict().items()}
        if self.nv == 0:
            d = {(0,): c for c in d.values()}
        return self.registry.ctx.from_dict(d)

    def radicand_defs(self):
        return [L.OR(p, z) for p, z, _n in (self.psf(R) for R in self.R)]


def _innermost_piecewise(e):
    for node in sp.preorder_traversal(e):
        if isinstance(node, (sp.Abs, sp.Max, sp.Min)):
            if not any(isinstance(a, (sp.Abs, sp.Max, sp.Min)) for a in
                       sp.preorder_traversal(sp.Tuple(*node.args))):
                return node
    return None


def _rewrite_radicands(e):
    """``sqrt(n/d) -> sqrt(n d)/|d|`` for radicands with a non-constant denominator."""
    if e.is_Atom:
        return e
    args = [_rewrite_radicands(a) for a in e.args]
    if any(a is not b for a, b in zip(args, e.args)):
        e = e.func(*args)
    if e.is_Pow and e.exp.is_Rational and not e.exp.is_Integer and e.exp.q == 2 \
            and any(p.exp.is_negative for p in e.base.atoms(sp.Pow)):
        n, d = sp.fraction(sp.together(e.base))
        if d.free_symbols:
            k = int(e.exp.p)
            return (sp.sqrt(sp.expand(n * d)) / sp.Abs(d)) ** k
    return e


class SignFormulas:
    """Per-expression ``(POS, ZERO, NEG, DEF)`` over polynomial sign conditions."""

    def __init__(self, registry: PolyRegistry):
        self.registry = registry
        self._memo: dict = {}

    def of(self, e):
        got = self._memo.get(e)
        if got is None:
            got = self._of(_rewrite_radicands(e))
            self._memo[e] = got
        return got

    def _of(self, e):
        pw = _innermost_piecewise(e)
        if pw is not None:
            if isinstance(pw, sp.Abs):
                u = pw.args[0]
                c, e1, e2 = u, e.xreplace({pw: u}), e.xreplace({pw: -u})
            else:
                # Max(a, b) = a where a - b >= 0, else b; Min(a, b) = b there, else a
                a = pw.args[0]
                b = pw.func(*pw.args[1:]) if len(pw.args) > 2 else pw.args[1]
                c = a - b
                hi, lo = e.xreplace({pw: a}), e.xreplace({pw: b})
                e1, e2 = (hi, lo) if isinstance(pw, sp.Max) else (lo, hi)
            Pc, Zc, Nc, Dc = self.of(c)
            ge = L.OR(Pc, Zc)
            P1, Z1, N1, D1 = self.of(e1)
            P2, Z2, N2, D2 = self.of(e2)
            pos = L.OR(L.AND(ge, P1), L.AND(Nc, P2))
            zero = L.OR(L.AND(ge, Z1), L.AND(Nc, Z2))
            neg = L.OR(L.AND(ge, N1), L.AND(Nc, N2))
            df = L.AND(Dc, L.OR(L.AND(ge, D1), L.AND(Nc, D2)))
            return pos, zero, neg, df
        rad = _RadRing(self.registry, e)
        N, D = rad.ratfunc(e)
        PN, ZN, NN = rad.psf(N)
        PD, ZD, ND = rad.psf(D)
        pos = L.OR(L.AND(PN, PD), L.AND(NN, ND))
        neg = L.OR(L.AND(PN, ND), L.AND(NN, PD))
        df = L.AND(L.NOT(ZD), *rad.radicand_defs())
        return pos, ZN, neg, df
