"""The exact method: polynomial sign conditions, decided by exact real-root isolation.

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

The resulting polynomials in one variable are decided on the cells of
:class:`~dsm_symbolic.prover.univariate.LineDecomposition`.  In two variables a cylindrical
decomposition: the projection (leading coefficients, discriminants and pairwise resultants in the
second variable, plus the factors free of it) is decided on the line; above each open cell and
each rational critical value the fibre is a univariate problem over Q; above an irrational
critical value the fibre is decided with Sturm sequences over Q(alpha)
(:mod:`~dsm_symbolic.prover.numberfield`).  Over an open cell the leading coefficient, the
discriminant and the resultants do not vanish, so the real roots of the (irreducible) factors
are continuous, distinct and never meet: one sample per cell decides the whole cell.
"""

from __future__ import annotations

import time

import sympy as sp
from flint import fmpq, fmpq_mpoly_ctx, fmpq_poly

from . import logic as L
from .exprs import is_named_constant
from .numberfield import NumberField, fiber_cells
from .numbers import estr, qstr
from .result import NOT_APPLICABLE, REFUTED, UNDECIDED, VERIFIED, MethodResult
from .univariate import ExactFailure, LineDecomposition, sgn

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


# ----------------------------------------------------------------------------- the method


class ExactMethod:
    name = "exact"

    def __init__(self, problem, deadline=None):
        self.p = problem
        self.deadline = deadline

    def _tick(self):
        if self.deadline is not None and time.perf_counter() > self.deadline:
            raise _Timeout("timeout")

    def run(self) -> MethodResult:
        t0 = time.perf_counter()
        try:
            res = self._run()
        except ExactFailure as exc:
            res = MethodResult(self.name, UNDECIDED, {}, reason=f"exact: {exc}")
        res.seconds = time.perf_counter() - t0
        return res

    # -- setup ----------------------------------------------------------------------------------
    def _prepare(self):
        p = self.p
        reg = PolyRegistry(p.variables)
        sfs = SignFormulas(reg)
        used_atoms = set()
        for f in (p.statement, p.hypotheses, p.bound_formula):
            used_atoms |= {leaf[1] for leaf in L.leaves(f) if leaf[0] == "atom"}
        used_factors = sorted({fid for a in used_atoms for fid, _, _ in p.atoms[a].factors})
        ring = p.ring
        vpos = [ring.index[v] for v in p.variables]
        fform = {}
        for fid in used_factors:
            f = p.factors[fid]
            if f.polynomial:
                d = {}
                for exps, c in f.poly.to_dict().items():
                    d[tuple(exps[i] for i in vpos) or (0,)] = c
                poly = reg.ctx.from_dict(d)
                P, Z, N = reg.signs3(poly)
                fform[fid] = (P, Z, N, L.TRUE)
            else:
                fform[fid] = sfs.of(f.expr)
        self.reg, self.fform, self.used_atoms = reg, fform, used_atoms
        self.used_factors = used_factors

    def _judge(self, psign):
        """'out' | 'undefined' | 'false' | 'true' at a point given polynomial signs."""
        fcache: dict = {}

        def leaf(node):
            return psign(node[1]) in node[2]

        def fsign(fid):
            if fid in fcache:
                return fcache[fid]
            P, Z, N, D = self.fform[fid]
            if not L.evaluate(D, leaf):
                v = None
            else:
                a, b, c = L.evaluate(P, leaf), L.evaluate(Z, leaf), L.evaluate(N, leaf)
                if a + b + c != 1:
                    raise ExactFailure("internal: inconsistent sign conditions")
                v = 1 if a else 0 if b else -1
            fcache[fid] = v
            return v

        return self.p.judge(fsign)

    def _conditions(self):
        reg = self.reg
        out = {"polynomials": [str(q) for q in reg.polys]}
        nonpoly = {}
        for fid, (P, Z, N, D) in self.fform.items():
            f = self.p.factors[fid]
            if not f.polynomial:
                def ls(node):
                    return f"sign(P{node[1]}) in {sorted(node[2])}"
                nonpoly[estr(f.expr)] = {"positive": L.to_str(P, ls), "zero": L.to_str(Z, ls),
                                        "negative": L.to_str(N, ls), "defined": L.to_str(D, ls)}
        if nonpoly:
            out["factor_conditions"] = nonpoly
        return out

    def _run(self) -> MethodResult:
        p = self.p
        if p.vacuous:
            return MethodResult(self.name, VERIFIED, {"domain": "empty"}, reason="the domain is empty")
        self._prepare()
        nv = len(p.variables)
        if nv == 0:
            status = self._judge(lambda pid: 0)
            cert = {"variables": [], "cells": [{"kind": "point", "status": status}]}
            return self._verdict([(status, {}, "the constant statement")], cert)
        if nv == 1:
            return self._run_1d()
        return self._run_2d()

    def _verdict(self, judged, cert):
        """judged: list of (status, point or None, description)."""
        cert.update(self._conditions())
        false_rational = [(pt, d) for s, pt, d in judged if s == "false" and pt is not None]
        if false_rational:
            pt, d = min(false_rational, key=lambda x: sum(len(str(v)) for v in x[0].values()))
            return MethodResult(self.name, REFUTED, cert, point=pt,
                                reason=f"false at {', '.join(f'{k}={v}' for k, v in pt.items())}")
        false_irr = [d for s, pt, d in judged if s == "false"]
        if false_irr:
            return MethodResult(self.name, UNDECIDED, cert,
                                reason=f"false only at irrational points, e.g. {false_irr[0]}")
        undef = [d for s, pt, d in judged if s == "undefined"]
        if undef:
            return MethodResult(self.name, UNDECIDED, cert,
                                reason=f"the statement is undefined on the domain at {undef[0]}")
        return MethodResult(self.name, VERIFIED, cert,
                            reason=f"holds on all {sum(1 for s, _, _ in judged if s != 'out')} cells of the domain")

    def _run_1d(self):
        reg = self.reg
        v = self.p.variables[0]
        polys = [reg.univariate(i) for i in range(len(reg.polys))]
        self._tick()
        line = LineDecomposition(polys)
        names = line.names(v.name)
        judged, cells = [], []
        for cell in line.cells:
            status = self._judge(lambda pid, c=cell: line.poly_sign(pid, c))
            q = cell.rational_point
            pt = None if q is None else {v: sp.Rational(int(q.p), int(q.q))}
            desc = (f"{v.name}={qstr(q)}" if q is not None else
                    f"{v.name} = the root of {names[cell.root.basis]} in "
                    f"[{qstr(cell.root.lo)}, {qstr(cell.root.hi)}]")
            judged.append((status, pt, desc))
            d = cell.as_dict(names)
            d["status"] = status
            cells.append(d)
        cert = {"variables": [v.name], "basis": names,
                "basis_coefficients": [[str(int(c)) for c in q.coeffs()] for q in line.basis],
                "roots": [r.as_dict(names) for r in line.roots], "cells": cells}
        return self._verdict(judged, cert)

    # -- two variables --------------------------------------------------------------------------
    def _run_2d(self):
        reg = self.reg
        ctx = reg.ctx
        names = [v.name for v in self.p.variables]
        basis, keys, facts = [], {}, []
        for poly in reg.polys:
            c, fs = poly.factor()
            const = sgn(c)
            out = []
            for f, m in fs:
                m = int(m)
                if f.is_constant():
                    const *= sgn(next(iter(f.to_dict().values()))) ** m
                    continue
                k = str(f)
                if k not in keys:
                    keys[k] = len(basis)
                    basis.append(f)
                out.append((keys[k], m))
            facts.append((const, out))
        degs = [max((f.degrees()[i] for f in basis), default=0) for i in range(2)]
        iy = 0 if degs[0] < degs[1] else 1
        ix = 1 - iy
        xname, yname = names[ix], names[iy]
        xs, ys = self.p.variables[ix], self.p.variables[iy]

        def to_x(poly):
            d = poly.to_dict()
            if not d:
                return fmpq_poly([])
            top = int(max(e[ix] for e in d))
            cs = [fmpq(0)] * (top + 1)
            for e, c in d.items():
                cs[int(e[ix])] += c
            return fmpq_poly(cs)

        def y_coeffs(f):
            """Coefficients of f in y, as polynomials in x (lowest degree first)."""
            parts: dict[int, dict] = {}
            for e, c in f.to_dict().items():
                rest = list(e)
                rest[iy] = 0
                parts.setdefault(int(e[iy]), {})[tuple(rest)] = c
            top = max(parts)
            return [ctx.from_dict(parts[k]) if k in parts else ctx.from_dict({}) for k in range(top + 1)]

        proj = []
        withy = [f for f in basis if f.degrees()[iy] > 0]
        for f in basis:
            dy = f.degrees()[iy]
            if dy == 0:
                proj.append(f)
                continue
            proj.append(y_coeffs(f)[-1])
            if dy >= 2:
                proj.append(f.discriminant(yname))
        for i in range(len(withy)):
            for j in range(i + 1, len(withy)):
                self._tick()
                proj.append(withy[i].resultant(withy[j], yname))
        proj_x = [q for q in (to_x(r) for r in proj) if q.degree() > 0]
        self._tick()
        line = LineDecomposition(proj_x)
        xnames = line.names(xname)

        def fiber_rational(x0):
            fps = []
            for f in basis:
                g = f.subs({xname: x0})
                d = g.to_dict()
                top = int(max((e[iy] for e in d), default=0))
                cs = [fmpq(0)] * (top + 1)
                for e, c in d.items():
                    cs[int(e[iy])] += c
                fps.append(fmpq_poly(cs))
            fl = LineDecomposition(fps)
            out = []
            for yc in fl.cells:
                sig = tuple(fl.poly_sign(i, yc) for i in range(len(basis)))
                out.append((yc, sig, fl))
            return out

        def psign_from(sig):
            def ps(pid):
                const, fs = facts[pid]
                s = const
                for b, m in fs:
                    v = sig[b]
                    if v == 0:
                        return 0
                    if m % 2 and v < 0:
                        s = -s
                return s
            return ps

        judged, xcells = [], []
        irrational_false = []  # open x-cells whose fibre is false only at irrational y
        for xc in line.cells:
            self._tick()
            x0 = xc.rational_point
            entry = xc.as_dict(xnames)
            fiber = []
            if x0 is not None:
                xq = sp.Rational(int(x0.p), int(x0.q))
                for yc, sig, fl in fiber_rational(x0):
                    status = self._judge(psign_from(sig))
                    yq = yc.rational_point
                    if status == "false" and yq is None and xc.root is None:
                        irrational_false.append(xc)
                    pt = None if yq is None else {xs: xq, ys: sp.Rational(int(yq.p), int(yq.q))}
                    desc = (f"{xname}={qstr(x0)}, " +
                            (f"{yname}={qstr(yq)}" if yq is not None else
                             f"{yname} in [{qstr(yc.root.lo)}, {qstr(yc.root.hi)}] (algebraic)"))
                    judged.append((status, pt, desc))
                    fiber.append(_ycell_dict(yc, sig, status))
            else:
                r = xc.root
                nf = NumberField(line.basis[r.basis], r.lo, r.hi)
                lists = [[to_x(c) for c in y_coeffs(f)] for f in basis]
                for kind, data, sig in fiber_cells(nf, lists):
                    status = self._judge(psign_from(sig))
                    desc = (f"{xname} = the root of {xnames[r.basis]} in [{qstr(r.lo)}, {qstr(r.hi)}], "
                            + (f"{yname}={qstr(data)}" if kind == "open" else
                               f"{yname} in ({qstr(data[0])}, {qstr(data[1])}]"))
                    judged.append((status, None, desc))
                    sg = "".join("+" if s > 0 else "-" if s < 0 else "0" for s in sig)
                    fiber.append({"kind": kind, "signs": sg, "status": status,
                                  **({"sample": qstr(data)} if kind == "open" else
                                     {"interval": [qstr(data[0]), qstr(data[1])]})})
            entry["fiber"] = fiber
            xcells.append(entry)
        cert = {"variables": names, "order": [xname, yname],
                "basis": [str(f) for f in basis],
                "projection": xnames, "x_roots": [r.as_dict(xnames) for r in line.roots],
                "x_cells": xcells}
        if irrational_false and not any(st == "false" and pt is not None for st, pt, _ in judged):
            # the statement fails on a curve; look for a rational point of it above other
            # rational x in the same open cells (the cell's sign pattern is the same there)
            found = self._resample(irrational_false, fiber_rational, psign_from, xs, ys)
            if found is not None:
                judged.append(("false", found, "resampled"))
                cert["resampled_counterexample"] = {k.name: str(v) for k, v in found.items()}
        return self._verdict(judged, cert)

    def _resample(self, cells, fiber_rational, psign_from, xs, ys, per_cell=40):
        for xc in cells:
            for x0 in _rationals_in(xc.left, xc.right, per_cell):
                self._tick()
                for yc, sig, fl in fiber_rational(x0):
                    yq = yc.rational_point
                    if yq is None:
                        continue
                    if self._judge(psign_from(sig)) == "false":
                        return {xs: sp.Rational(int(x0.p), int(x0.q)), ys: sp.Rational(int(yq.p), int(yq.q))}
        return None


def _rationals_in(left, right, n):
    """Up to n simple rationals strictly inside (left, right) (ends fmpq or +-inf), simplest
    first (small denominators, then small size)."""
    import math
    from .numbers import simplest_between
    lo = fmpq(-64) if left == -math.inf else left
    hi = fmpq(64) if right == math.inf else right
    out = {}
    for q in range(1, 17):
        a = int((lo * q).p // (lo * q).q)
        b = int((hi * q).p // (hi * q).q) + 1
        if a <= 0 <= b:
            ps = sorted(range(a, b + 1), key=abs)[: 2 * n]
        elif b < 0:
            ps = range(b, max(a, b - 2 * n) - 1, -1)
        else:
            ps = range(a, min(b, a + 2 * n) + 1)
        for p in ps:
            v = fmpq(p, q)
            if lo < v < hi and (left == -math.inf or v > left) and (right == math.inf or v < right):
                out.setdefault(str(v), v)
    cands = sorted(out.values(), key=lambda v: (int(v.q), abs(int(v.p))))[:n]
    if not cands and left != -math.inf and right != math.inf:
        cands = [fmpq(*_pq(simplest_between(_fr(left), _fr(right))))]
    return cands


def _fr(x):
    from fractions import Fraction
    return Fraction(int(x.p), int(x.q))


def _pq(f):
    return f.numerator, f.denominator


def _ycell_dict(yc, sig, status):
    d = {"signs": "".join("+" if s > 0 else "-" if s < 0 else "0" for s in sig), "status": status}
    if yc.root is None:
        d["kind"] = "open"
        d["sample"] = qstr(yc.sample)
    else:
        d["kind"] = "root"
        if yc.root.exact:
            d["value"] = qstr(yc.root.lo)
        else:
            d["interval"] = [qstr(yc.root.lo), qstr(yc.root.hi)]
    return d


__all__ = ["ExactMethod", "NOT_APPLICABLE"]
