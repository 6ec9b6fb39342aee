"""The interval method: rigorous branch and bound over a compactified domain.

Each variable's range (from its one-variable bounds) is mapped onto a bounded ``t`` interval by
an exact monotone rational map: ``x = lo + (hi - lo) t`` (bounded), ``x = lo + t/(1 - t)``
(``[lo, oo)``), ``x = hi - t/(1 - t)`` (``(-oo, hi]``), ``x = t/(1 - |t|)`` (the line);
``t`` boxes are bisected.  On a box every factor of the reduced problem is enclosed in an
``arb`` ball (Horner form for polynomials); a factor whose ball excludes 0 has one sign there.
The statement is evaluated for every combination of the factors' possible signs (so ``x > 0 or
x <= 0`` is decided even where ``x`` changes sign): a box is proved when every combination that
lies in the domain satisfies the statement, and refuted when every combination is in the domain
and violates it (then an exact rational point of the box is checked in exact arithmetic).

Ends are closed by exact local arguments, never by shrinking boxes forever:

* at infinity (``t -> 1``) the variable is replaced by ``x = sigma/w`` and every factor by
  ``w^a f``, the positive power of ``w`` that keeps it bounded (``a`` = the degree at infinity;
  for polynomials this is the reversed polynomial); the box ``w in [0, w0]`` is then an
  ordinary box;
* at a finite end ``x0`` (a bound of the domain, a point at infinity ``w = 0``, or, in one
  variable, a rational point where a factor vanishes exactly) a factor ``f`` with
  ``f(x0) = ... = f^(m-1)(x0) = 0`` exactly (identically along the edge in two variables) and
  ``f^(m)`` of one sign ``s`` on the whole box has, by Taylor's theorem with the Lagrange
  remainder, the sign ``s * side^m`` on the box minus the end (``side`` = +1 to the right of
  ``x0``).  This closes, e.g., Theorem 2's end ``f~ -> 0^-`` where both sides meet.

Points that the boxes leave open (closed ends, split points) are checked exactly.
"""

from __future__ import annotations

import collections
import itertools
import time

import sympy as sp
from flint import arb, ctx, fmpq, fmpq_poly

from . import logic as L
from .exprs import exact_value
from .interval_boxes import VarMap, _Box, _frac
from .interval_enclosure import _Enclosures
from .interval_factors import _FactorSigns
from .numbers import Undefined, constant_sign, qstr, simplest_between, to_fmpq
from .result import NOT_APPLICABLE, MethodResult
from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED

COMBO_CAP = 729
_GROUP = {"true": "T", "out": "T", "false": "F", "undefined": "N"}


class IntervalMethod(_Enclosures, _FactorSigns):
    name = "interval"

    def __init__(self, problem, *, max_depth=None, max_boxes=None, deadline=None, closing=True):
        self.p = problem
        self.nv = len(problem.variables)
        self.max_depth = max_depth if max_depth is not None else (80 if self.nv <= 1 else 40)
        self.max_boxes = max_boxes if max_boxes is not None else (10000 if self.nv <= 1 else 20000)
        self.deadline = deadline
        self.closing = closing
        self.maps = [VarMap(problem.bounds[v]) for v in problem.variables]
        self._ev_cache: dict = {}
        self._close_cache: dict = {}
        self.closings: dict = {}
        self.point_checks: list = []
        self.splits: list = []
        self.stats = {"boxes": 0, "proved": 0, "max_depth": 0, "smallest_width": None}
        dom_atoms = {leaf[1] for leaf in L.leaves(L.AND(problem.hypotheses, problem.bound_formula))
                     if leaf[0] == "atom"}
        st_atoms = {leaf[1] for leaf in L.leaves(problem.statement) if leaf[0] == "atom"}
        self.dom_atoms = sorted(dom_atoms)
        self.st_atoms = sorted(st_atoms)
        self.rel_factors = sorted({fid for a in dom_atoms | st_atoms for fid, _, _ in problem.atoms[a].factors})
        ring = problem.ring
        self.vpos = [ring.index[v] for v in problem.variables]
        from flint import fmpq_mpoly_ctx
        names = tuple(v.name for v in problem.variables) or ("_",)
        self.vctx = fmpq_mpoly_ctx.get(names, "lex")
        self.vpolys = {}
        for fid in self.rel_factors:
            f = problem.factors[fid]
            if f.polynomial and self.nv:
                d = {tuple(int(exps[i]) for i in self.vpos): c for exps, c in f.poly.to_dict().items()}
                self.vpolys[fid] = self.vctx.from_dict(d)
        self.wsyms = [sp.Dummy(f"w_{v.name}", positive=True) for v in problem.variables]
        self.all_poly = all(fid in self.vpolys for fid in self.rel_factors)
        #: factor key -> expression (problem factors by fid; factors met when resolving |.|)
        self.fexpr = {fid: problem.factors[fid].expr for fid in self.rel_factors}
        self.poly_keys = {str(q): fid for fid, q in self.vpolys.items()}
        self.piecewise = {fid for fid in self.rel_factors
                          if fid not in self.vpolys and self.fexpr[fid].has(sp.Abs, sp.Max, sp.Min)}
        self._resolve_cache: dict = {}
        self._pw_steps: dict = {}
        self._conj_cache: dict = {}
        self._poly_eval_cache: dict = {}
        self._clamped_cache: dict = {}
        self._inherited, self._learned = {}, {}
        self._zero_tries = 0
        self._cond_cache: dict = {}

    def _classify(self, box):
        """('T' | 'F' | 'U', has_false_combination, data)."""
        sets_data = self._box_sets(box)
        if sets_data is None:
            return "U", False, None
        sets, derived, data = sets_data
        return self._combos(sets, derived) + (data,)

    def _box_sets(self, box):
        """Sign sets of the factors on a box: ``(sets, derived, data)`` or None."""
        got = self._box_balls(box)
        if got is None:
            return None
        cfg, balls, xr, specials, exact = got
        sets, derived = {}, {}
        inh = box.known
        self._inherited, self._learned = inh, {}

        def base(k):
            got_k = inh.get(k)
            if got_k is not None:
                return got_k
            return self._base_set(k, cfg, balls, specials, exact, xr)

        for fid in self.rel_factors:
            if fid in self.piecewise:
                res = self._resolve(fid, cfg, balls, exact)
                if res is not None:
                    derived[fid] = res
                    for k, _m in res[1]:
                        if k not in sets:
                            sets[k] = base(k)
                    continue
            if fid not in sets:
                sets[fid] = base(fid)
        known = dict(inh)
        known.update(self._learned)
        for k, v in sets.items():
            if len(v) == 1 and v[0] is not None:
                known[k] = v
        self._inherited, self._learned = {}, {}
        return sets, derived, (cfg, balls, xr, specials, sets, known)

    def _statuses(self, sets, derived, groups_of=None):
        """The statuses ('true', 'out', 'false', 'undefined') met over the sign combinations;
        stops as soon as two groups (true/out, false, undefined) have been met."""
        p = self.p
        unc = [k for k, v in sets.items() if len(v) > 1]
        n = 1
        for k in unc:
            n *= len(sets[k])
            if n > COMBO_CAP:
                return None
        fixed = {k: v[0] for k, v in sets.items() if len(v) == 1}
        seen = set()
        groups = set()
        for combo in itertools.product(*[sets[k] for k in unc]):
            vals = dict(fixed)
            vals.update(zip(unc, combo))
            if derived:
                for fid, (const, comps) in derived.items():
                    sg = const
                    for k, m in comps:
                        v = vals[k]
                        if v is None or (v == 0 and m < 0):
                            sg = None
                            break
                        if v == 0:
                            sg = 0
                        elif v < 0 and m % 2:
                            sg = -sg
                    vals[fid] = sg
            status = p.judge(vals.__getitem__)
            seen.add(status)
            g = (groups_of or _GROUP)[status]
            if g is not None:
                groups.add(g)
                if len(groups) > 1:
                    break
        return seen

    def _combos(self, sets, derived):
        seen = self._statuses(sets, derived)
        if seen is None:
            return "U", True
        has_false = "false" in seen
        if seen <= {"true", "out"}:
            return "T", False
        if seen == {"false"}:
            return "F", True
        if seen == {"undefined"}:
            return "N", False
        return "U", has_false

    # -- exact point checks ---------------------------------------------------------------------
    def check_point(self, values):
        """Exact status of the reduced problem at a rational point (var index -> fmpq)."""
        p = self.p
        spoint = {v: sp.Rational(int(values[i].p), int(values[i].q)) for i, v in enumerate(p.variables)}
        vals = [values[i] for i in range(self.nv)]
        cache = {}

        def fsign(fid):
            if fid in cache:
                return cache[fid]
            if fid in self.vpolys:
                v = self.vpolys[fid](*vals) if self.nv else None
                r = (v > 0) - (v < 0)
            else:
                try:
                    r = constant_sign(exact_value(p.factors[fid].expr, spoint))
                except Undefined:
                    r = None
            cache[fid] = r
            return r

        return p.judge(fsign), spoint

    def _interior_point(self, xr):
        vals = []
        for lo, hi in xr:
            lo_ = -float("inf") if lo is None else _frac(lo)
            hi_ = float("inf") if hi is None else _frac(hi)
            if lo is not None and hi is not None and lo == hi:
                vals.append(lo)
            else:
                vals.append(to_fmpq(simplest_between(lo_, hi_)))
        return vals

    def _try_counterexample(self, vals):
        status, spoint = self.check_point(vals)
        self.point_checks.append({"point": {k.name: str(v) for k, v in spoint.items()}, "status": status})
        if status == "false":
            return spoint
        return None

    # -- the search -----------------------------------------------------------------------------
    def run(self) -> MethodResult:
        t0 = time.perf_counter()
        old = ctx.prec
        try:
            ctx.prec = 64
            res = self._run()
        finally:
            ctx.prec = old
        res.seconds = time.perf_counter() - t0
        return res

    def _certificate(self, undecided):
        st = self.stats
        cert = {
            "boxes": st["boxes"], "proved_boxes": st["proved"], "max_depth": st["max_depth"],
            "smallest_box_width_t": None if st["smallest_width"] is None else qstr(st["smallest_width"]),
            "compactification": {v.name: m.kind for v, m in zip(self.p.variables, self.maps)},
            "ends_closed": sorted(self.closings.values(), key=lambda d: (d["variable"], d["at"], d["factor"])),
            "point_checks": self.point_checks[:20],
            "split_points": self.splits[:20],
            "precision_bits": st.get("precision_bits", 64),
        }
        if undecided:
            cert["undecided_boxes"] = [[[qstr(a), qstr(b)] for a, b in bx.t] for bx in undecided[:10]]
        return cert

    def _run(self) -> MethodResult:
        p = self.p
        if p.vacuous:
            return MethodResult(self.name, VERIFIED, {"domain": "empty"}, reason="the domain is empty")
        if p.is_identity:
            # equalities on a set with interior cannot be proved by enclosures; they can be refuted
            self.max_boxes = min(self.max_boxes, 200)
            res = self._search()
            if res.verdict is REFUTED:
                return res
            res.verdict = NOT_APPLICABLE
            res.reason = "identity: decided by the exact method alone"
            return res
        return self._search()

    def _search(self) -> MethodResult:
        nv = self.nv
        if nv == 0:
            return self._constant_statement()
        # closed finite ends of the domain are points: check them exactly (one variable)
        if nv == 1:
            res = self._closed_ends()
            if res is not None:
                return res
        if any(b.is_empty() for b in self.p.bounds.values()):
            return MethodResult(self.name, VERIFIED, {"domain": "empty"}, reason="the domain is empty")
        root = _Box(tuple((m.t_min, m.t_max) for m in self.maps), (0,) * nv)
        # breadth first: large boxes (where a counterexample region is proved false quickly)
        # before deep ones along a boundary
        stack = collections.deque([root])
        undecided = []
        st = self.stats
        while stack:
            if st["boxes"] >= self.max_boxes or (self.deadline and time.perf_counter() > self.deadline):
                undecided.extend(stack)
                reason = "box budget exhausted" if st["boxes"] >= self.max_boxes else "timeout"
                return MethodResult(self.name, UNDECIDED, self._certificate(undecided),
                                    reason=f"interval: {reason} with {len(undecided)} boxes open")
            box = stack.popleft()
            d = self._count_box(box)
            verdict, has_false, data = self._classify(box)
            if verdict == "T":
                st["proved"] += 1
                continue
            if verdict == "N":
                desc = ", ".join(f"{v.name} in [{qstr(a) if a is not None else '-oo'}, {qstr(b) if b is not None else 'oo'}]"
                                 for v, (a, b) in zip(self.p.variables, data[2]))
                return MethodResult(self.name, UNDECIDED, self._certificate([box]),
                                    reason=f"the statement is undefined on a box of the domain ({desc})")
            if verdict == "F" or (has_false and data is not None and (self.all_poly or d % 8 == 0)):
                res = self._refute_on_box(verdict, data)
                if res is not None:
                    return res
            # split at an exact rational zero of a factor (one variable)
            if nv == 1 and data is not None and min(box.depth) >= 6:
                child = self._split_at_zero(box, data)
                if child is not None:
                    if isinstance(child, dict):
                        return MethodResult(self.name, REFUTED, self._certificate([]), point=child,
                                            reason="false at a rational zero of a factor")
                    stack.extend(reversed(child))
                    continue
            i = max(range(nv), key=lambda k: (box.t[k][1] - box.t[k][0]) / (self.maps[k].t_max - self.maps[k].t_min))
            if box.depth[i] >= self.max_depth:
                undecided.append(box)
                continue
            halves = self._bisect(box, i, data)
            if isinstance(halves, MethodResult):
                return halves
            stack.extend(halves)
        if undecided:
            bx = undecided[0]
            desc = ", ".join(f"{v.name} in t[{qstr(a)}, {qstr(b)}]" for v, (a, b) in zip(self.p.variables, bx.t))
            return MethodResult(self.name, UNDECIDED, self._certificate(undecided),
                                reason=f"interval: {len(undecided)} boxes undecided at depth {self.max_depth}, e.g. {desc}")
        return MethodResult(self.name, VERIFIED, self._certificate([]),
                            reason=f"{st['proved']} boxes proved")

    def _constant_statement(self) -> MethodResult:
        """No variable left: the statement decided at the empty point."""
        status, _ = self.check_point([])
        ok = {"true": VERIFIED, "out": VERIFIED}.get(status)
        if status == "false":
            return MethodResult(self.name, REFUTED, {"points": 1}, point={}, reason="the constant statement is false")
        if ok:
            return MethodResult(self.name, VERIFIED, {"points": 1}, reason="constant statement")
        return MethodResult(self.name, UNDECIDED, {"points": 1}, reason="the statement is undefined")

    def _closed_ends(self):
        """One variable: the closed finite ends of its domain checked exactly; the verdict they
        give (false or undefined at an end), else None."""
        m = self.maps[0]
        for t in (m.t_min, m.t_max):
            e = m.end(t)
            if e and e[0] == "point" and e[2]:
                cx = self._try_counterexample([e[1]])
                if cx is not None:
                    return MethodResult(self.name, REFUTED, self._certificate([]), point=cx,
                                        reason="false at the closed end")
                if self.point_checks[-1]["status"] == "undefined":
                    return MethodResult(self.name, UNDECIDED, self._certificate([]),
                                        reason=f"the statement is undefined at the closed end {qstr(e[1])}")
        return None

    def _count_box(self, box):
        """Record ``box`` in the statistics and set the precision for its depth; its depth."""
        st = self.stats
        st["boxes"] += 1
        d = max(box.depth)
        st["max_depth"] = max(st["max_depth"], d)
        w = max(th - tl for tl, th in box.t)
        if st["smallest_width"] is None or w < st["smallest_width"]:
            st["smallest_width"] = w
        prec = 64 if d < 48 else min(64 * (1 + d // 48), 1024)
        if ctx.prec != prec:
            ctx.prec = prec
            st["precision_bits"] = max(st.get("precision_bits", 64), prec)
        return d

    def _refute_on_box(self, verdict, data):
        """A counterexample at the box's interior point (or, two variables, on the zero sets of
        its factors) checked exactly: the REFUTED result, or None."""
        cx = self._try_counterexample(self._interior_point(data[2]))
        if cx is None and self.nv == 2 and verdict != "F" and self._zero_tries < 400:
            for pt in self._zero_set_points(data):
                self._zero_tries += 1
                cx = self._try_counterexample(pt)
                if cx is not None:
                    break
        if cx is not None:
            return MethodResult(self.name, REFUTED, self._certificate([]), point=cx,
                                reason="false on a box; exact check at "
                                       + ", ".join(f"{k}={v}" for k, v in cx.items()))
        return None

    def _bisect(self, box, i, data):
        """The two halves of ``box`` along variable ``i``, or the REFUTED result when (one
        variable) a factor vanishing at the midpoint is false there."""
        tl, th = box.t[i]
        mid = (tl + th) / 2
        dep = list(box.depth)
        dep[i] += 1
        t1 = list(box.t)
        t2 = list(box.t)
        t1[i] = (tl, mid)
        t2[i] = (mid, th)
        m1 = {k: v for k, v in box.marks.items() if k != (i, 1)}
        m2 = {k: v for k, v in box.marks.items() if k != (i, 0)}
        if self.nv == 1:
            # a factor vanishing exactly at the bisection point: check the point, and let
            # both halves close their end there
            xm = self.maps[0].x(mid)
            cands = ([k for k, st in data[4].items() if 0 in st] if data is not None
                     else list(self.rel_factors))
            if xm is not None and any(self._vanishes_at(k, xm) for k in cands):
                status, spoint = self.check_point([xm])
                self.point_checks.append({"point": {k.name: str(v) for k, v in spoint.items()},
                                          "status": status})
                if status == "false":
                    return MethodResult(self.name, REFUTED, self._certificate([]), point=spoint,
                                        reason="false at a rational zero of a factor")
                if status != "undefined":
                    m1 = {**m1, (0, 1): xm}
                    m2 = {**m2, (0, 0): xm}
        known = data[5] if data is not None else box.known
        return [_Box(tuple(t1), tuple(dep), m1, known), _Box(tuple(t2), tuple(dep), m2, known)]

    def _zero_set_points(self, data):
        """Rational points of the box on the zero sets of its polynomial factors: fix one
        variable at the simplest rational of its range and take the rational roots in the
        other (lines and conics through rational points are found this way)."""
        cfg, balls, xr, specials, sets, _known = data
        if any(cfg):
            return []
        names = self.vctx.names()
        out = []
        for key, st in sets.items():
            if 0 not in st or key not in self.vpolys:
                continue
            q = self.vpolys[key]
            for i in (0, 1):
                j = 1 - i
                lo, hi = xr[i]
                mids = [lo] if lo == hi else [to_fmpq(simplest_between(_frac(lo), _frac(hi))), lo, hi]
                for x0 in mids:
                    out.extend(self._rational_roots_on(q, names, i, j, x0, xr))
            if len(out) >= 6:
                break
        return out

    def _rational_roots_on(self, q, names, i, j, x0, xr):
        """Points (x_i = x0, x_j = r) of the box with r a rational root of q(x0, .)."""
        g = q.subs({names[i]: x0})
        d = g.to_dict()
        if not d:
            return []
        top = int(max(e[j] for e in d))
        cs = [fmpq(0)] * (top + 1)
        for e, c in d.items():
            cs[int(e[j])] += c
        gp = fmpq_poly(cs)
        if gp.degree() < 1:
            return []
        out = []
        for f, _m in gp.factor()[1]:
            if f.degree() == 1:
                a0, a1 = f.coeffs()
                r = -a0 / a1
                if xr[j][0] <= r <= xr[j][1]:
                    pt = [None, None]
                    pt[i], pt[j] = x0, r
                    out.append(pt)
        return out

    def _vanishes_at(self, key, x0) -> bool:
        """Does the factor vanish exactly at the rational point x0 (one variable)?"""
        if key in self.vpolys:
            return self.vpolys[key](x0) == 0
        ev = self._evaluator(key, (0,))
        if ev is not None:
            b = ev([arb(x0)])
            if b.is_finite() and not b.contains(0):
                return False
        try:
            return constant_sign(exact_value(self.fexpr[key],
                                             {self.p.variables[0]: sp.Rational(int(x0.p), int(x0.q))})) == 0
        except Undefined:
            return False

    def _split_at_zero(self, box, data):
        cfg, balls, xr, specials, sets, _known = data
        if cfg[0]:
            return None
        lo, hi = xr[0]
        if not lo < hi:
            return None
        x0 = to_fmpq(simplest_between(_frac(lo), _frac(hi)))
        if int(x0.q).bit_length() > 64 or int(x0.p).bit_length() > 96:
            return None  # not a plausible exact zero of the statement's data
        candidates = [fid for fid, s in sets.items() if 0 in s]
        if not candidates:
            return None
        if not any(self._vanishes_at(fid, x0) for fid in candidates):
            return None
        status, spoint = self.check_point([x0])
        self.point_checks.append({"point": {k.name: str(v) for k, v in spoint.items()}, "status": status})
        self.splits.append(qstr(x0))
        if status == "false":
            return spoint
        if status == "undefined":
            return None
        m = self.maps[0]
        t0 = m.t(x0)
        tl, th = box.t[0]
        if not tl < t0 < th:
            return None
        # mark the split point on the side of each child that touches it
        left = _Box(((tl, t0),), (box.depth[0] + 1,), {**{k: v for k, v in box.marks.items() if k != (0, 1)}, (0, 1): x0})
        right = _Box(((t0, th),), (box.depth[0] + 1,), {**{k: v for k, v in box.marks.items() if k != (0, 0)}, (0, 0): x0})
        return [right, left]


__all__ = ["IntervalMethod"]
