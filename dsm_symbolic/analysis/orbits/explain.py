"""Forensics for a printed simulation value: which small change of the stated setup reproduces it.

A paper prints a number (a table cell: the amplitude of a signal of a relay loop, simulated
from a stated initial state with stated parameters).  When the exact computation refutes it,
this module searches a declared space of hypotheses, each a few changes of the stated setup:

* parameters: declared readings of an ambiguous printed value (``readings``), and a grid
  within rounding of the parameters printed as rounded decimals (``rounded``: the printed
  value plus or minus half a unit in its last digit, the ends of its rounding interval);
* integrator: the exact event-driven solution (the stated setup), forward Euler / Heun / RK4
  with the relay held over a step (:mod:`.fixedstep`) at steps over decades, adaptive
  Dormand-Prince with and without located switches (:mod:`.adaptive`);
* measure: ``max |.|`` (peak), half the peak-to-peak value, ``RMS sqrt 2``, first harmonic;
* window: steady state (the last ``steady_periods`` periods once the slowest Floquet
  multiplier of the exact orbit has decayed by ``1e-5``; for the exact solver the symmetric
  orbit itself, when it is stable), or the last ``window_periods`` periods before each time of
  ``windows`` during the decay from the stated initial state;
* signal: every state and output of the loop, not only the one the cell names;
* model variant: the equivalent control dropped or with its sign flipped
  (:func:`loop_variants`), plus variants the client declares.

A hypothesis is one point of that product; its ``changes`` are the coordinates that differ
from the stated setup.  Every hypothesis with at most ``max_changes`` changes is evaluated
(runs with at most ``max_run_changes`` changes of parameters, variant and integrator; each run
yields all signals, measures and windows at once).  Those whose value rounds to the printed
digits (``|printed - value| <= half a unit in the last printed digit``, exact rationals) are
ranked: fewest changes first, then the most other printed cells the same changes reproduce,
then the closest value.  The module knows no paper: the client supplies :class:`Scenario`,
:class:`Cell` and :class:`Space`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np
import sympy as sp

from ...errors import DsmError, NumericError
from .adaptive import run_adaptive
from .searchspace import MEASURES, METHODS
from .fixedstep import run_held

STATED = "stated"


@dataclass(frozen=True)
class Scenario:
    """The stated setup of one simulated loop.

    ``loop`` is a composed :class:`dsm_symbolic.loops.models.Loop` (the symbolic ``(A, B, C)`` the
    proofs use); ``parameters`` maps every free symbol's name to the printed decimal string;
    ``initial_state`` maps state names to values (others start at 0); ``output`` names the
    plant output ``C_x w``.
    """

    name: str
    loop: object
    parameters: dict
    initial_state: dict
    output: str = "x"
    #: further model variants the loop description allows: name -> symbolic (A, B, C, C_x) on
    #: the same state vector (e.g. the actuator realised differently)
    variants: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Cell:
    """A printed value: claim id, scenario, the signal and measure it names, printed digits."""

    claim_id: str
    scenario: str
    signal: str
    printed: str
    measure: str = "peak"


@dataclass(frozen=True)
class Space:
    """The hypotheses searched (module docstring); every field has a default."""

    readings: dict = field(default_factory=dict)   # parameter -> {label: decimal string}
    rounded: tuple = ()                            # parameters printed as rounded decimals
    methods: tuple = METHODS
    steps: tuple = (1e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3)
    adaptive: tuple = (("stage", 1e-3, 1e-6), ("located", 1e-3, 1e-6),
                       ("stage", 1e-6, 1e-9), ("located", 1e-6, 1e-9))
    measures: tuple = MEASURES
    windows: tuple = (0.5, 1.0, 2.0, 5.0, 10.0)
    window_periods: int = 2
    steady_periods: int = 10
    variants: bool = True
    all_signals: bool = True
    max_run_changes: int = 2
    max_changes: int = 3
    t_max: float = 80.0


# --------------------------------------------------------------------------- rounding


def half_unit(printed: str) -> Fraction:
    """Half a unit in the last printed digit (``"0.0068"`` -> 1/20000, ``"-40"`` -> 1/2)."""
    from ...reading.latex.printed import half_unit

    return half_unit(printed)


def rounds_to(value, printed: str) -> bool:
    """``|printed - value| <= half a unit in the last printed digit`` (exact rationals)."""
    if value is None or not math.isfinite(value):
        return False
    return abs(Fraction(printed) - Fraction(float(value))) <= half_unit(printed)


# --------------------------------------------------------------------------- loops


def loop_variants(loop):
    """``{name: (A, B, C, C_x)}``: the loop as composed and its variants.

    The control law is ``u = u_eq + c sign(sigma)`` (``c = -K/(S G)``), inserted as actuator
    input, so ``B = b c`` with ``b`` the column the law enters through and
    ``A = A_0 + b grad(u_eq)``.  Dropping the equivalent control gives
    ``A - (B/c) grad(u_eq)``; flipping its sign ``A - 2 (B/c) grad(u_eq)``.  A variant equal to
    the composed loop (``u_eq = 0``, as for a static manifold on an integrator) is left out.
    """
    out = {STATED: (loop.A, loop.B, loop.C, loop.C_x)}
    u_eq = sp.expand(loop.equivalent_control)
    if u_eq == 0:
        return out
    c = sp.cancel(sp.expand(loop.control_law - u_eq) / sp.sign(loop.sliding_variable))
    if c.has(sp.sign) or c == 0:
        return out
    grad = sp.Matrix([[sp.diff(u_eq, w) for w in loop.states]])
    inj = (loop.B / c).applyfunc(sp.cancel)
    out["equivalent control dropped"] = ((loop.A - inj * grad).applyfunc(sp.cancel), loop.B, loop.C, loop.C_x)
    out["equivalent control sign flipped"] = ((loop.A - 2 * inj * grad).applyfunc(sp.cancel), loop.B,
                                              loop.C, loop.C_x)
    return out


def _numeric(mats, values):
    syms = sorted(set().union(*(M.free_symbols for M in mats)), key=lambda s: s.name)
    missing = [s.name for s in syms if s.name not in values]
    if missing:
        raise DsmError(f"parameter without a value: {', '.join(missing)}")
    fn = sp.lambdify(syms, [e for M in mats for e in M], "math")
    flat = fn(*[float(Fraction(values[s.name])) for s in syms])
    out, k = [], 0
    for M in mats:
        out.append(np.array(flat[k:k + len(M)], dtype=float).reshape(-1) if M.cols == 1 or M.rows == 1
                   else np.array(flat[k:k + len(M)], dtype=float).reshape(M.rows, M.cols))
        k += len(M)
    return out


def signals(scenario):
    """``[(name, row, aliases)]``: sigma, the output and every state, equal rows merged."""
    loop = scenario.loop
    rows = [("sigma", loop.C), (scenario.output, loop.C_x)] + [
        (str(w), sp.Matrix([[1 if v == w else 0 for v in loop.states]])) for w in loop.states]
    out = []
    for name, row in rows:
        for k, (n0, r0, al) in enumerate(out):
            if all(sp.cancel(a - b) == 0 for a, b in zip(row, r0)):
                if name not in al:
                    al.append(name)
                break
        else:
            out.append((name, row, [name]))
    return out


# --------------------------------------------------------------------------- the run space


def _parameter_settings(scenario, space):
    """``[(label, overrides)]``: the stated parameters, each reading, each grid point."""
    out = [(STATED, {})]
    for p, readings in sorted(space.readings.items()):
        if p not in scenario.parameters:
            continue
        for label, val in readings.items():
            if Fraction(val) != Fraction(scenario.parameters[p]):
                out.append((f"{p} = {val} ({label})", {p: val}))
    for p in space.rounded:
        if p not in scenario.parameters:
            continue
        v, hu = Fraction(scenario.parameters[p]), half_unit(scenario.parameters[p])
        for k in (-1, 1):
            val = v + k * hu
            out.append((f"{p} = {float(val):g} (within rounding of {scenario.parameters[p]})", {p: str(float(val))}))
    return out


def _solvers(space):
    out = [("exact event-driven", None)]
    for m in space.methods:
        for dt in space.steps:
            out.append((f"{m} (relay held over the step)", ("held", m, dt)))
    for sw, rt, at in space.adaptive:
        name = "RK45 adaptive, switches located" if sw == "located" else "RK45 adaptive, sign at every stage"
        out.append((name, ("adaptive", sw, rt, at)))
    return out


def _runs(scenario, space):
    """Every run (variant, parameter setting, solver) with at most ``max_run_changes`` changes."""
    loop = scenario.loop
    variants = loop_variants(loop) if space.variants else {STATED: (loop.A, loop.B, loop.C, loop.C_x)}
    for name, mats in scenario.variants.items():
        if len(mats) != 4 or mats[0].shape != loop.A.shape:
            raise DsmError(f"variant {name!r} of {scenario.name!r} must be (A, B, C, C_x) on the loop's "
                           f"{len(loop.states)} states")
    variants.update(scenario.variants)
    out = []
    for vname in variants:
        for plabel, over in _parameter_settings(scenario, space):
            for sname, solver in _solvers(space):
                nchg = (vname != STATED) + bool(over) + (solver is not None)
                if nchg <= space.max_run_changes:
                    out.append({"variant": vname, "param_label": plabel, "overrides": over,
                                "solver_name": sname, "solver": solver, "run_changes": nchg})
    return out, variants


# --------------------------------------------------------------------------- exact solver


def _exact_values(A, B, C, Cx, rows, w0, marks, mark_periods, orbit):
    """Measures of the exact solution: the symmetric orbit (steady) and the event-driven run
    from ``w0`` (finite windows), peaks by exact extrema, integrals on 64 samples a segment."""
    from ._linear import as_loop, segment_extrema
    from .simulation import simulate

    loop = as_loop(A, B, C, Cx)
    m = rows.shape[0]
    out = np.full((len(marks), m, 5), np.nan)
    finite = [j for j, t in enumerate(marks) if t is not None]
    segs_by_mark = {}
    if finite:
        t_run = max(marks[j] for j in finite)
        try:
            r = simulate(A, B, C, Cx, w0=w0, t_end=t_run, fundamentals=False)
            st, sw, su = r.switch_times, r.switch_states, r.switch_inputs
            rises = np.nonzero(su > 0)[0]  # periods start where the relay output rises to +1
            for j in finite:
                if marks[j] > r.t_stop:  # the run stopped early (a sliding mode): no window there
                    continue
                before = rises[st[rises] <= marks[j]]
                if len(before) >= 2:  # complete periods: from one rise to the next, both before the mark
                    pairs = list(zip(before[:-1], before[1:]))[-mark_periods[j]:]
                    segs = [(sw[q], su[q], st[q + 1] - st[q]) for a, b in pairs for q in range(a, b)]
                    segs_by_mark[j] = (segs, len(pairs))
        except NumericError:
            pass
    if orbit is not None:
        segs_by_mark.update({j: ([(orbit.initial_state, 1.0, orbit.half_period),
                                  (-orbit.initial_state, -1.0, orbit.half_period)], 1)
                             for j, t in enumerate(marks) if t is None})
    for j, (segs, nper) in segs_by_mark.items():
        mx, mn = np.full(m, -np.inf), np.full(m, np.inf)
        T = sum(s[2] for s in segs)
        sq, re, im = np.zeros(m), np.zeros(m), np.zeros(m)
        t0 = 0.0
        per = T / nper
        for wk, uk, d in segs:
            for k, (a, b, c, e) in enumerate(segment_extrema(loop, wk, uk, d, list(rows), grid=32)):
                mx[k], mn[k] = max(mx[k], b), min(mn[k], e)
            h = d / 64
            W = loop.grid_states(wk, uk, h, 64) @ rows.T  # left samples, weight h
            tt = t0 + h * np.arange(64)
            sq += h * np.sum(W**2, axis=0)
            re += h * (np.cos(2 * np.pi * tt / per) @ W)
            im += h * (np.sin(2 * np.pi * tt / per) @ W)
            t0 += d
        out[j, :, 0] = np.maximum(np.abs(mx), np.abs(mn))
        out[j, :, 1] = 0.5 * (mx - mn)
        out[j, :, 2] = np.sqrt(2 * sq / T)
        out[j, :, 3] = 2 * np.hypot(re, im) / T
        out[j, :, 4] = per
    return out


# --------------------------------------------------------------------------- the search


def _setting_values(scenario, overrides):
    vals = dict(scenario.parameters)
    vals.update({k: v for k, v in overrides.items() if k in vals})
    return vals


def evaluate(scenario, space):
    """All runs of ``scenario``: ``(runs, signal names, window labels)``; each run gets
    ``values[j, s, q]`` (window ``j``, signal ``s``, measure ``q``) or ``None`` if it failed."""
    from .orbit import limit_cycle

    sigs = signals(scenario)
    runs, variants = _runs(scenario, space)
    windows = [None] + [t for t in space.windows]  # None: steady state
    labels = ["steady state"] + [f"{space.window_periods} periods before t = {t:g} s" for t in space.windows]
    w0 = np.array([float(scenario.initial_state.get(str(w), 0.0)) for w in scenario.loop.states])
    rows_sym = [r for _, r, _ in sigs]
    numeric_cache = {}
    held, adapt = [], []
    for run in runs:
        key = (run["variant"], tuple(sorted(run["overrides"].items())))
        if key not in numeric_cache:
            vals = _setting_values(scenario, run["overrides"])
            A, B, C, Cx, *R = _numeric(list(variants[run["variant"]]) + rows_sym, vals)
            try:
                lc = limit_cycle(A, B, C, Cx)
                slow = float(np.max(np.abs(lc.multipliers))) if len(lc.multipliers) else 0.0
                settle = lc.half_period * math.log(1e-5) / math.log(slow) if 0 < slow < 1 else 0.0
                t_steady = min(space.t_max, max(50 * lc.period, settle + space.steady_periods * lc.period))
            except NumericError:
                lc, t_steady = None, space.t_max
            numeric_cache[key] = {"A": A, "B": B, "C": C, "Cx": Cx, "R": np.vstack(R), "orbit": lc,
                                  "t_steady": t_steady, "values": vals,
                                  "period": lc.period if lc is not None else 1.0}
        nc = numeric_cache[key]
        run["numeric"] = nc
        marks = [t for t in space.windows if t < nc["t_steady"]] + [nc["t_steady"]]
        run["marks"] = [windows.index(t) for t in marks[:-1]] + [0]
        periods = [space.window_periods] * (len(marks) - 1) + [space.steady_periods]
        sy = {"A": nc["A"], "B": nc["B"], "C": nc["C"], "R": nc["R"], "w0": w0}
        if run["solver"] is None:
            ex_marks = [None] + [windows[i] for i in run["marks"][:-1]]
            ex_p = [1] + periods[:-1]
            # the symmetric orbit is the steady state only when it attracts
            orbit = nc["orbit"] if nc["orbit"] is not None and nc["orbit"].stable else None
            vals = _exact_values(nc["A"], nc["B"], nc["C"], nc["Cx"], nc["R"], w0, ex_marks, ex_p, orbit)
            run["values"] = _place(vals, [0] + run["marks"][:-1], len(windows))
        elif run["solver"][0] == "held":
            _, meth, dt = run["solver"]
            held.append((run, dict(sy, method=meth, dt=dt), marks, periods))
        else:
            _, sw, rt, at = run["solver"]
            adapt.append((run, dict(sy, switches=sw, rtol=rt, atol=at), marks, periods))
    for batch, fn in ((held, run_held), (adapt, run_adaptive)):
        if not batch:
            continue
        kw = {"expected_period": [b[0]["numeric"]["period"] for b in batch]} if fn is run_held else {}
        vals, nper, status = fn([b[1] for b in batch], mark_times=[b[2] for b in batch],
                                periods=[b[3] for b in batch], **kw)
        for i, (run, _, marks, _) in enumerate(batch):
            v = vals[i, :len(marks)]
            # a window needs its periods complete, and a run that diverged says nothing
            ok = nper[i, :len(marks)] > 0
            v = np.where(ok[:, None, None], v, np.nan) if status[i] != 1 else np.full_like(v, np.nan)
            run["values"] = _place(v, run["marks"], len(windows))
            run["status"] = int(status[i])
    return runs, sigs, labels


def _place(vals, slots, nwin):
    out = np.full((nwin,) + vals.shape[1:], np.nan)
    for k, j in enumerate(slots):
        out[j] = vals[k]
    return out


def _changes(run, sig_name, cell_sig_aliases, measure, cell_measure, window_label):
    ch = []
    if run["variant"] != STATED:
        ch.append(f"model: {run['variant']}")
    if run["overrides"]:
        ch.append(f"parameter: {run['param_label']}")
    if run["solver"] is not None:
        ch.append(f"integrator: {_solver_text(run)}")
    if sig_name not in cell_sig_aliases:
        ch.append(f"signal: {sig_name}")
    if measure != cell_measure:
        ch.append(f"measure: {measure}")
    if window_label != "steady state":
        ch.append(f"window: {window_label}")
    return ch


def _solver_text(run):
    s = run["solver"]
    if s is None:
        return "exact event-driven"
    if s[0] == "held":
        return f"{s[1]}, dt = {s[2]:g}, relay held over the step"
    return f"RK45 adaptive, rtol = {s[2]:g}, atol = {s[3]:g}, " + (
        "switches located" if s[1] == "located" else "sign evaluated at every stage")


def _run_key(run):
    return (run["variant"], tuple(sorted(run["overrides"].items())), run["solver"])


def explain(cells, scenarios, space, claim_ids=None, limit=25):
    """Search the hypotheses for each cell of ``claim_ids`` (default: every cell).

    Parameters
    ----------
    cells : list of Cell
        Every printed value of the table (the others are what ``reproduces`` is checked on).
    scenarios : dict of str -> Scenario
    space : Space
    claim_ids : list of str, optional
    limit : int
        Hypotheses listed per cell (all are counted).

    Returns
    -------
    dict
        ``{claim_id: result}``; a result has ``printed``, ``stated`` (the value of the stated
        setup and whether it reproduces the digits), ``hypotheses`` (ranked, each with
        ``changes``, ``signal``, ``parameters``, ``integrator``, ``step``, ``measure``,
        ``window``, ``value``, ``reproduces``), ``reproducing`` (how many), ``searched`` (how
        many hypotheses were evaluated) and ``verdict`` (a sentence, "none in the space" when
        nothing reproduces the cell).
    """
    by_id = {c.claim_id: c for c in cells}
    want = list(claim_ids) if claim_ids is not None else [c.claim_id for c in cells]
    for cid in want:
        if cid not in by_id:
            raise DsmError(f"claim {cid!r} is not a numeric cell of the table")
    evaluated = evaluate_all(cells, scenarios, space)
    return {cid: _explain_cell(by_id[cid], cells, evaluated, space, limit) for cid in want}


def evaluate_all(cells, scenarios, space):
    """:func:`evaluate` for the scenario of every cell: ``{name: (runs by key, signals,
    window labels, parameter names, variant names)}``."""
    evaluated = {}
    for name in sorted({c.scenario for c in cells}):
        if name not in scenarios:
            raise DsmError(f"cell scenario {name!r} is not declared")
        runs, sigs, labels = evaluate(scenarios[name], space)
        evaluated[name] = ({_run_key(r): r for r in runs}, sigs, labels, set(scenarios[name].parameters),
                           {r["variant"] for r in runs})
    return evaluated


def _lookup(evaluated, cell, run_key, sig_name, changed_signal, q, j):
    """Value of the same changes applied to ``cell`` (``None`` if not in its space): the
    overrides of parameters its loop has, the variant (the composed loop where the variant
    coincides with it), the same integrator, measure and window; the cell's own signal unless
    the hypothesis changed the signal."""
    runs, sigs, _, params, variants = evaluated[cell.scenario]
    variant, over, solver = run_key
    over = tuple((k, v) for k, v in over if k in params)
    run = runs.get((variant if variant in variants else STATED, over, solver))
    if run is None or run.get("values") is None:
        return None
    target = sig_name if changed_signal else cell.signal
    for s, (_, _, al) in enumerate(sigs):
        if target in al:
            v = run["values"][j, s, q]
            return float(v) if np.isfinite(v) else None
    return None


def _explain_cell(cell, cells, evaluated, space, limit):
    runs, sigs, labels, _, _ = evaluated[cell.scenario]
    aliases = next((al for _, _, al in sigs if cell.signal in al), None)
    if aliases is None:
        raise DsmError(f"{cell.claim_id}: signal {cell.signal!r} is not an output or state of the loop")
    if cell.measure not in MEASURES:
        raise DsmError(f"{cell.claim_id}: measure {cell.measure!r} must be one of {', '.join(MEASURES)}")
    hu = half_unit(cell.printed)
    pv = Fraction(cell.printed)
    found, searched, stated = [], 0, None
    sig_idx = [i for i, (_, _, al) in enumerate(sigs)] if space.all_signals else \
        [i for i, (_, _, al) in enumerate(sigs) if cell.signal in al]
    for key, run in runs.items():
        if run.get("values") is None:
            continue
        for s in sig_idx:
            name, _, al = sigs[s]
            if cell.signal in al:
                name = cell.signal  # an equal row (sigma = x on a static manifold) keeps the cell's name
            for q, meas in enumerate(MEASURES):
                if meas not in space.measures:
                    continue
                for j, lab in enumerate(labels):
                    ch = _changes(run, name, aliases, meas, cell.measure, lab)
                    if len(ch) > space.max_changes:
                        continue
                    v = run["values"][j, s, q]
                    if not np.isfinite(v):
                        continue
                    searched += 1
                    if not ch:
                        stated = float(v)
                    if abs(pv - Fraction(float(v))) > hu:
                        continue
                    found.append((run, key, name, cell.signal not in al, q, j, ch, float(v)))
    hyps = []
    for run, key, name, changed_sig, q, j, ch, v in found:
        rep = []
        for other in cells:
            val = v if other.claim_id == cell.claim_id else _lookup(
                evaluated, other, key, name, changed_sig, q, j)
            if val is not None and rounds_to(val, other.printed):
                rep.append(other.claim_id)
        hyps.append({
            "changes": ch, "signal": name, "parameters": dict(run["numeric"]["values"]),
            "model": run["variant"], "integrator": run["solver_name"], "step": _step(run),
            "measure": MEASURES[q], "window": labels[j], "value": v, "reproduces": sorted(rep),
            "_rank": (len(ch), -len(rep), float(abs(pv - Fraction(v)) / hu)),
        })
    hyps.sort(key=lambda h: h["_rank"])
    for h in hyps:
        h.pop("_rank")
    if stated is not None and rounds_to(stated, cell.printed):
        verdict = "the stated setup reproduces the printed digits"
    elif hyps:
        best = hyps[0]
        verdict = (f"{len(hyps)} hypotheses reproduce it; simplest: " + "; ".join(best["changes"])
                   + f" -> {best['value']:.6g}, also reproducing {len(best['reproduces']) - 1} other cell(s)")
    else:
        verdict = f"none in the space: no hypothesis of {searched} with at most {space.max_changes} changes rounds to {cell.printed}"
    return {"claim_id": cell.claim_id, "printed": cell.printed, "scenario": cell.scenario,
            "signal": cell.signal, "measure": cell.measure,
            "stated": {"value": stated, "reproduces": stated is not None and rounds_to(stated, cell.printed)},
            "hypotheses": hyps[:limit], "reproducing": len(hyps), "searched": searched,
            "verdict": verdict, "space": _space_json(space)}


def _step(run):
    s = run["solver"]
    if s is None:
        return None
    if s[0] == "held":
        return {"dt": s[2]}
    return {"rtol": s[2], "atol": s[3]}


def _space_json(space):
    return {"readings": space.readings, "rounded": list(space.rounded), "methods": list(space.methods),
            "steps": list(space.steps), "adaptive": [list(a) for a in space.adaptive],
            "measures": list(space.measures), "windows": list(space.windows),
            "window_periods": space.window_periods, "steady_periods": space.steady_periods,
            "variants": space.variants, "all_signals": space.all_signals,
            "max_run_changes": space.max_run_changes, "max_changes": space.max_changes}
