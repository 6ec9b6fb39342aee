"""Rigorous region maps: where in a box a predicate is proved true, proved false, or open.

``classify_region`` bisects the box (alternating the wider side) and evaluates the predicate on
each box with the interval method's machinery (``arb`` balls, exact interval arithmetic at exact
zeros, |.| resolved where its argument has one sign).  A box is

* true: every sign combination of the factors that the box allows satisfies the predicate,
* false: every one violates it,
* undefined: the predicate has no value anywhere on it (e.g. a square root of a negative),
* undecided: none of these at the maximal depth.

Every box's bounds are exact rationals and the areas are exact fractions of the box's area.
"""

from __future__ import annotations

import os
import sys
import time
from dataclasses import dataclass, field
from fractions import Fraction

import sympy as sp

from ...errors import ProverError
from .frontend import build_problem
from .interval import IntervalMethod
from .interval_boxes import _Box
from .numbers import qstr, to_fraction

#: total number of bisections of the default map (2^-10 of each side in two variables)
DEFAULT_DEPTH = 20

_REGION_GROUP = {"true": "T", "out": None, "false": "F", "undefined": "N"}


@dataclass
class RegionMap:
    """The result of :func:`classify_region`.

    Boxes are tuples of ``(lo, hi)`` Fractions, one per variable (in ``variables`` order); the
    areas are exact Fractions of the area of the whole box.
    """

    variables: tuple
    box: dict
    depth: int
    true_boxes: list = field(default_factory=list)
    false_boxes: list = field(default_factory=list)
    undecided_boxes: list = field(default_factory=list)
    undefined_boxes: list = field(default_factory=list)
    true_area: Fraction = Fraction(0)
    false_area: Fraction = Fraction(0)
    undecided_area: Fraction = Fraction(0)
    undefined_area: Fraction = Fraction(0)
    boxes_evaluated: int = 0
    seconds: float = 0.0
    reductions: list = field(default_factory=list)

    def to_json(self) -> dict:
        def boxes(lst):
            return [[[qstr(a), qstr(b)] for a, b in bx] for bx in lst]

        return {
            "variables": list(self.variables),
            "box": {k: [qstr(a), qstr(b)] for k, (a, b) in self.box.items()},
            "depth": self.depth,
            "boxes_evaluated": self.boxes_evaluated,
            "true_area": float(self.true_area),
            "false_area": float(self.false_area),
            "undecided_area": float(self.undecided_area),
            "undefined_area": float(self.undefined_area),
            "areas_exact": {"true": qstr(self.true_area), "false": qstr(self.false_area),
                            "undecided": qstr(self.undecided_area),
                            "undefined": qstr(self.undefined_area)},
            "counts": {"true": len(self.true_boxes), "false": len(self.false_boxes),
                       "undecided": len(self.undecided_boxes), "undefined": len(self.undefined_boxes)},
            "true_boxes": boxes(self.true_boxes),
            "false_boxes": boxes(self.false_boxes),
            "undecided_boxes": boxes(self.undecided_boxes),
            "undefined_boxes": boxes(self.undefined_boxes),
            "reductions": self.reductions,
            "seconds": round(self.seconds, 3),
        }

    def classify(self, point: dict):
        """'true' / 'false' / 'undecided' / 'undefined' / None (outside) for an exact point."""
        vals = []
        for name in self.variables:
            v = next((val for key, val in point.items() if str(key) == name), None)
            if v is None:
                raise ProverError(f"point {point!r} has no value for {name}")
            vals.append(to_fraction(sp.Rational(v) if isinstance(v, str) else v))
        for kind in ("true", "false", "undefined", "undecided"):
            for bx in getattr(self, f"{kind}_boxes"):
                if all(a <= x <= b for x, (a, b) in zip(vals, bx)):
                    return kind
        return None


def _parse_box(box):
    if not isinstance(box, dict) or not box:
        raise ProverError(f"box={box!r} must be a dict {{symbol: (lo, hi)}}")
    out = []
    for var, spec in box.items():
        if not isinstance(var, sp.Symbol):
            raise ProverError(f"box key {var!r} is not a SymPy symbol")
        if not isinstance(spec, (tuple, list)) or len(spec) not in (2, 3):
            raise ProverError(f"box[{var}]={spec!r} must be (lo, hi) or (lo, hi, '[)')")
        lo, hi = spec[0], spec[1]
        flags = spec[2] if len(spec) == 3 else "[]"
        if flags in ("open", "()"):
            flags = "()"
        elif flags in ("closed", "[]"):
            flags = "[]"
        elif flags in ("left-open", "(]"):
            flags = "(]"
        elif flags in ("right-open", "[)"):
            flags = "[)"
        else:
            raise ProverError(f"box[{var}] flags={flags!r} must be one of '[]', '()', '[)', '(]'")
        try:
            lo_q, hi_q = _exact(lo), _exact(hi)
        except (TypeError, ValueError):
            raise ProverError(f"box[{var}]=({lo!r}, {hi!r}) must have exact rational bounds") from None
        if not lo_q < hi_q:
            raise ProverError(f"box[{var}]=({lo}, {hi}) is empty")
        out.append((var, lo_q, hi_q, flags))
    return out


def _exact(v):
    if isinstance(v, float):
        raise TypeError("float bound")
    if isinstance(v, str):
        v = sp.Rational(v)
    if isinstance(v, sp.Basic) and not v.is_Rational:
        raise TypeError("not rational")
    return to_fraction(v)


class _Progress:
    def __init__(self, progress):
        self.callback = progress if callable(progress) else None
        if progress is None:
            show = sys.stderr.isatty() and not os.environ.get("CI")
        else:
            show = bool(progress) and self.callback is None
        self.bar = show
        self.last = 0.0
        self.t0 = time.perf_counter()

    def __call__(self, done: Fraction, boxes: int, final=False):
        if self.callback is not None:
            self.callback(float(done), {"boxes": boxes})
            return
        if not self.bar:
            return
        now = time.perf_counter()
        if not final and now - self.last < 0.1:
            return
        self.last = now
        width = 30
        f = float(done)
        filled = int(width * f)
        sys.stderr.write(f"\rregion |{'#' * filled}{'.' * (width - filled)}| {100 * f:5.1f}% "
                         f"{boxes} boxes {now - self.t0:5.1f}s")
        if final:
            sys.stderr.write("\n")
        sys.stderr.flush()


def classify_region(predicate, box, *, depth=DEFAULT_DEPTH, progress=None, max_boxes=2_000_000,
                    timeout=None, workers=None) -> RegionMap:
    """Classify a box of one or two variables into boxes proved true, false, or undecided.

    Parameters
    ----------
    predicate : sympy Boolean
        In the box's variables (nested square roots of polynomials, |.|, rational functions).
    box : dict
        ``{symbol: (lo, hi)}`` with exact rational bounds, optionally ``(lo, hi, flags)`` with
        flags ``'[]'`` (default), ``'()'``, ``'[)'``, ``'(]'``.
    depth : int
        Total number of bisections of a leaf (default 20: sides of 2^-10 in two variables).
    progress : None, bool or callable
        A callable receives ``(fraction_done, info)``; ``True`` draws a bar on stderr; ``None``
        draws it only when stderr is a terminal and ``CI`` is unset.
    workers : int, optional
        Processes to use (default: up to 2 for deep maps, on systems that fork).

    Returns
    -------
    RegionMap
    """
    t0 = time.perf_counter()
    if not isinstance(depth, int) or depth < 0:
        raise ProverError(f"depth={depth!r} must be a non-negative integer")
    spec = _parse_box(box)
    if len(spec) > 2:
        raise ProverError(f"box has {len(spec)} variables; region maps take one or two")
    job = _Job(predicate, spec, depth)
    rm = RegionMap(variables=tuple(v.name for v, *_ in spec),
                   box={v.name: (lo, hi) for v, lo, hi, _f in spec}, depth=depth,
                   reductions=[r.as_dict() for r in job.problem.reductions])
    bar = _Progress(progress)
    deadline = None if timeout is None else t0 + timeout
    n = len(spec)
    root = tuple((Fraction(0), Fraction(1)) for _ in range(n))
    if workers is None:
        workers = min(2, os.cpu_count() or 1) if depth >= 14 else 1
    split = 4 if workers > 1 and depth > 6 else 0
    tasks = _subdivide(root, split)
    done = Fraction(0)
    results = []
    if workers > 1 and len(tasks) > 1:
        import multiprocessing as mp
        try:
            mpctx = mp.get_context("fork")
        except ValueError:
            mpctx = None
        if mpctx is not None:
            global _WORKER_JOB
            _WORKER_JOB = job
            with mpctx.Pool(workers) as pool:
                for out in pool.imap_unordered(_worker_run, [(tb, split, depth, max_boxes // len(tasks), deadline)
                                                             for tb in tasks]):
                    results.append(out)
                    done += sum(a for _k, _b, a in out[0])
                    bar(done, sum(r[1] for r in results))
            _WORKER_JOB = None
        else:
            workers = 1
    if not results:
        for tb in tasks:
            out = job.run(tb, split, depth, max_boxes // len(tasks), deadline,
                          lambda a, nb: bar(done + a, nb))
            results.append(out)
            done += sum(a for _k, _b, a in out[0])
    bar(done, sum(r[1] for r in results), final=True)
    for leaves, count in results:
        rm.boxes_evaluated += count
        for kind, xb, area in leaves:
            getattr(rm, f"{kind}_boxes").append(xb)
            setattr(rm, f"{kind}_area", getattr(rm, f"{kind}_area") + area)
    for kind in ("true", "false", "undecided", "undefined"):
        getattr(rm, f"{kind}_boxes").sort()
    rm.seconds = time.perf_counter() - t0
    return rm


_KIND = {"T": "true", "F": "false", "N": "undefined", "U": "undecided"}
_WORKER_JOB = None


def region_document(predicates, box, *, depth=None, progress=None, report=None):
    """The region maps of several predicates on one box, as ``dsm region`` writes them.

    Parameters
    ----------
    predicates : dict
        Name -> SymPy Boolean in the two parameters of ``box``.
    box : dict
        Symbol -> ``(lo, hi)`` (exact), the box to classify.
    depth : int, optional
        Bisection depth (default: the classifier's); every box of a map is proved at any
        depth, a coarser map only leaves more area undecided.
    progress : None, bool or callable
        Passed to :func:`classify_region`.
    report : callable, optional
        Receives ``(name, map_json)`` after each predicate.

    Returns
    -------
    dict
        ``{"domain": {name: [lo, hi]}, "maps": {name: RegionMap.to_json()}}``, plus ``"depth"``
        when a depth is given.
    """
    out = {"domain": {s.name: [str(lo), str(hi)] for s, (lo, hi) in box.items()}, "maps": {}}
    if depth is not None:
        out["depth"] = depth
    kw = {} if depth is None else {"depth": depth}
    for name, pred in predicates.items():
        rm = classify_region(pred, box, progress=progress, **kw)
        out["maps"][name] = rm.to_json()
        if report:
            report(name, out["maps"][name])
    return out


def _worker_run(args):
    tb, d0, depth, max_boxes, deadline = args
    return _WORKER_JOB.run(tb, d0, depth, max_boxes, deadline, None)


def _subdivide(root, levels):
    boxes = [root]
    for lev in range(levels):
        i = lev % len(root)
        nxt = []
        for tb in boxes:
            a, b = tb[i]
            mid = (a + b) / 2
            t1, t2 = list(tb), list(tb)
            t1[i], t2[i] = (a, mid), (mid, b)
            nxt.extend([tuple(t1), tuple(t2)])
        boxes = nxt
    return boxes


class _Job:
    """The reduced predicate and its interval machinery, over the region's unit box."""

    def __init__(self, predicate, spec, depth):
        assumptions = []
        for var, lo, hi, flags in spec:
            lo_s, hi_s = sp.Rational(lo.numerator, lo.denominator), sp.Rational(hi.numerator, hi.denominator)
            assumptions.append(sp.StrictGreaterThan(var, lo_s, evaluate=False) if flags[0] == "("
                               else sp.GreaterThan(var, lo_s, evaluate=False))
            assumptions.append(sp.StrictLessThan(var, hi_s, evaluate=False) if flags[1] == ")"
                               else sp.LessThan(var, hi_s, evaluate=False))
        extra = set(predicate.free_symbols) - {v for v, *_ in spec}
        self.problem = build_problem(predicate, assumptions)
        stray = [v for v in self.problem.variables if v not in {s for s, *_ in spec}]
        if stray:
            raise ProverError(f"predicate variable {stray[0]} is not a variable of the box"
                              + (f" (free symbols outside the box: {', '.join(sorted(map(str, extra)))})"
                                 if extra else ""))
        self.spec = spec
        self.im = IntervalMethod(self.problem, max_depth=depth + 1, closing=False)
        self.pidx = [next(i for i, (v, *_r) in enumerate(spec) if v == pv) for pv in self.problem.variables]

    def run(self, tb0, d0, depth, max_boxes, deadline, tick):
        """Depth-first bisection of one sub-box; returns ([(kind, x-box, area)], boxes)."""
        from flint import ctx as fctx, fmpq

        n = len(self.spec)
        leaves = []
        count = 0
        done = Fraction(0)
        stack = [(tb0, d0, {})]
        old_prec = fctx.prec
        fctx.prec = 64
        try:
            while stack:
                tb, d, known = stack.pop()
                count += 1
                area = Fraction(1)
                for a, b in tb:
                    area *= b - a
                kind, known = _classify_box(self.im, self.problem, tb, self.pidx, fmpq, known)
                if kind == "U" and d < depth and count < max_boxes and \
                        (deadline is None or time.perf_counter() < deadline):
                    i = max(range(n), key=lambda k: tb[k][1] - tb[k][0])
                    a, b = tb[i]
                    mid = (a + b) / 2
                    t1, t2 = list(tb), list(tb)
                    t1[i], t2[i] = (a, mid), (mid, b)
                    stack.append((tuple(t2), d + 1, known))
                    stack.append((tuple(t1), d + 1, known))
                    continue
                xb = tuple((lo + (hi - lo) * a, lo + (hi - lo) * b)
                           for (a, b), (_v, lo, hi, _f) in zip(tb, self.spec))
                leaves.append((_KIND[kind], xb, area))
                done += area
                if tick is not None:
                    tick(done, count)
        finally:
            fctx.prec = old_prec
        return leaves, count


def _classify_box(im, problem, tb, pidx, fmpq, known):
    """('T' | 'F' | 'N' (undefined) | 'U', signs known on the box) for a box in t coordinates."""
    if problem.vacuous:
        return "T", known
    tbox = tuple((fmpq(tb[i][0].numerator, tb[i][0].denominator),
                  fmpq(tb[i][1].numerator, tb[i][1].denominator)) for i in pidx)
    got = im._box_sets(_Box(tbox, (0,) * len(tbox), None, known))
    if got is None:
        return "U", known
    sets, derived, data = got
    known = data[5]
    seen = im._statuses(sets, derived, _REGION_GROUP)
    if seen is None:
        return "U", known
    core = seen - {"out"}
    if not core or core == {"true"}:
        return "T", known
    if core == {"false"}:
        return "F", known
    if core == {"undefined"}:
        return "N", known
    return "U", known
