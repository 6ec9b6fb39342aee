"""The exact method: polynomial sign conditions, decided by exact real-root isolation.

The reduction of each factor to polynomial sign conditions is in
:mod:`~dsm_symbolic.decision.prover.exact_signs`.

The resulting polynomials in one variable are decided on the cells of
:class:`~dsm_symbolic.decision.prover.univariate.LineDecomposition`.  In two variables a cylindrical
decomposition: the projection (leading coefficients, discriminants and pairwise resultants in the
second variable, plus the factors free of it) is decided on the line; above each open cell and
each rational critical value the fibre is a univariate problem over Q; above an irrational
critical value the fibre is decided with Sturm sequences over Q(alpha)
(:mod:`~dsm_symbolic.decision.prover.numberfield`).  Over an open cell the leading coefficient, the
discriminant and the resultants do not vanish, so the real roots of the (irreducible) factors
are continuous, distinct and never meet: one sample per cell decides the whole cell.
"""

from __future__ import annotations

import time

import sympy as sp
from flint import fmpq, fmpq_poly

from . import logic as L
from .exact_signs import PolyRegistry, SignFormulas, _Timeout
from .numberfield import NumberField, fiber_cells
from .numbers import estr, qstr
from .result import MethodResult
from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED
from .univariate import ExactFailure, LineDecomposition, sgn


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
        names = [v.name for v in self.p.variables]
        basis, facts = _factor_basis(reg.polys)
        degs = [max((f.degrees()[i] for f in basis), default=0) for i in range(2)]
        iy = 0 if degs[0] < degs[1] else 1
        ix = 1 - iy
        pl = _Plane(reg.ctx, basis, facts, ix, iy, names[ix], names[iy])
        xname, yname = pl.xname, pl.yname
        xs, ys = self.p.variables[ix], self.p.variables[iy]
        proj = []
        withy = [f for f in basis if f.degrees()[iy] > 0]
        for f in basis:
            dy = f.degrees()[iy]
            if dy == 0:
                proj.append(f)
                continue
            proj.append(pl.y_coeffs(f)[-1])
            if dy >= 2:
                proj.append(f.discriminant(yname))
        for i in range(len(withy)):
            for j in range(i + 1, len(withy)):
                self._tick()
                proj.append(withy[i].resultant(withy[j], yname))
        proj_x = [q for q in (pl.to_x(r) for r in proj) if q.degree() > 0]
        self._tick()
        line = LineDecomposition(proj_x)
        xnames = line.names(xname)
        judged, xcells = [], []
        irrational_false = []  # open x-cells whose fibre is false only at irrational y
        for xc in line.cells:
            self._tick()
            entry = xc.as_dict(xnames)
            if xc.rational_point is not None:
                fiber = self._rational_fiber(pl, xc, xs, ys, judged, irrational_false)
            else:
                fiber = self._algebraic_fiber(pl, xc, line, xnames, judged)
            entry["fiber"] = fiber
            xcells.append(entry)
        cert = {"variables": names, "order": [xname, yname],
                "basis": [str(f) for f in basis],
                "projection": xnames, "x_roots": [r.as_dict(xnames) for r in line.roots],
                "x_cells": xcells}
        if irrational_false and not any(st == "false" and pt is not None for st, pt, _ in judged):
            # the statement fails on a curve; look for a rational point of it above other
            # rational x in the same open cells (the cell's sign pattern is the same there)
            found = self._resample(irrational_false, pl.fiber_rational, pl.psign_from, xs, ys)
            if found is not None:
                judged.append(("false", found, "resampled"))
                cert["resampled_counterexample"] = {k.name: str(v) for k, v in found.items()}
        return self._verdict(judged, cert)

    def _rational_fiber(self, pl, xc, xs, ys, judged, irrational_false):
        """The y-cells above the rational sample of the x-cell ``xc``, judged (appended to
        ``judged``; an open cell false only at irrational y to ``irrational_false``)."""
        xname, yname = pl.xname, pl.yname
        x0 = xc.rational_point
        fiber = []
        xq = sp.Rational(int(x0.p), int(x0.q))
        for yc, sig, fl in pl.fiber_rational(x0):
            status = self._judge(pl.psign_from(sig))
            yq = yc.rational_point
            if status == "false" and yq is None and xc.root is None:
                irrational_false.append(xc)
            pt = None if yq is None else {xs: xq, ys: sp.Rational(int(yq.p), int(yq.q))}
            desc = (f"{xname}={qstr(x0)}, " +
                    (f"{yname}={qstr(yq)}" if yq is not None else
                     f"{yname} in [{qstr(yc.root.lo)}, {qstr(yc.root.hi)}] (algebraic)"))
            judged.append((status, pt, desc))
            fiber.append(_ycell_dict(yc, sig, status))
        return fiber

    def _algebraic_fiber(self, pl, xc, line, xnames, judged):
        """The y-cells above the irrational root of the x-cell ``xc`` (over Q(alpha)), judged."""
        xname, yname = pl.xname, pl.yname
        fiber = []
        r = xc.root
        nf = NumberField(line.basis[r.basis], r.lo, r.hi)
        lists = [[pl.to_x(c) for c in pl.y_coeffs(f)] for f in pl.basis]
        for kind, data, sig in fiber_cells(nf, lists):
            status = self._judge(pl.psign_from(sig))
            desc = (f"{xname} = the root of {xnames[r.basis]} in [{qstr(r.lo)}, {qstr(r.hi)}], "
                    + (f"{yname}={qstr(data)}" if kind == "open" else
                       f"{yname} in ({qstr(data[0])}, {qstr(data[1])}]"))
            judged.append((status, None, desc))
            sg = "".join("+" if s > 0 else "-" if s < 0 else "0" for s in sig)
            fiber.append({"kind": kind, "signs": sg, "status": status,
                          **({"sample": qstr(data)} if kind == "open" else
                             {"interval": [qstr(data[0]), qstr(data[1])]})})
        return fiber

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


def _factor_basis(polys):
    """The distinct irreducible non-constant factors of ``polys`` (the basis), and per
    polynomial its constant's sign with ``(basis index, multiplicity)`` of its factors."""
    basis, keys, facts = [], {}, []
    for poly in polys:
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
    return basis, facts


class _Plane:
    """The two variables of a 2-d decomposition: ``x`` (index ``ix``) on the line, ``y`` (index
    ``iy``) in the fibres, with the factor basis and each polynomial's factors over it."""

    def __init__(self, ctx, basis, facts, ix, iy, xname, yname):
        self.ctx, self.basis, self.facts = ctx, basis, facts
        self.ix, self.iy, self.xname, self.yname = ix, iy, xname, yname

    def to_x(self, poly):
        ix = self.ix
        d = poly.to_dict()
        if not d:
            return fmpq_poly([])
        top = int(max(e[ix] for e in d))
        cs = [fmpq(0)] * (top + 1)
        for e, c in d.items():
            cs[int(e[ix])] += c
        return fmpq_poly(cs)

    def y_coeffs(self, f):
        """Coefficients of f in y, as polynomials in x (lowest degree first)."""
        iy, ctx = self.iy, self.ctx
        parts: dict[int, dict] = {}
        for e, c in f.to_dict().items():
            rest = list(e)
            rest[iy] = 0
            parts.setdefault(int(e[iy]), {})[tuple(rest)] = c
        top = max(parts)
        return [ctx.from_dict(parts[k]) if k in parts else ctx.from_dict({}) for k in range(top + 1)]

    def fiber_rational(self, x0):
        iy = self.iy
        fps = []
        for f in self.basis:
            g = f.subs({self.xname: x0})
            d = g.to_dict()
            top = int(max((e[iy] for e in d), default=0))
            cs = [fmpq(0)] * (top + 1)
            for e, c in d.items():
                cs[int(e[iy])] += c
            fps.append(fmpq_poly(cs))
        fl = LineDecomposition(fps)
        out = []
        for yc in fl.cells:
            sig = tuple(fl.poly_sign(i, yc) for i in range(len(self.basis)))
            out.append((yc, sig, fl))
        return out

    def psign_from(self, sig):
        facts = self.facts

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


__all__ = ["ExactMethod"]
