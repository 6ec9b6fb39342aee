"""Table I of the paper (tab:compare_magnitudes) recomputed, cell by cell.

Per scenario (SSM and DSM, ``tau in {0.01, 0.1}``, ``K = 1``, ``f = -40``, ``h = -1``, ``l = 1``)
the table holds

* the paper's printed HB and Sim values (exact decimals, read from ``paper/paper.tex`` by
  :mod:`dsm_symbolic.reading.latex`),
* the paper's formulas: the closed forms for the SSM and the limit ``g -> -f`` for the DSM,
* the harmonic balance at the example's finite ``g`` (:func:`harmonic_balance`),
* the exact symmetric orbit (:func:`limit_cycle`),
* the event-driven simulation from the paper's initial state (``z0 = x0 = 0.1``, actuator at
  rest) run to steady state,
* the deviation of every printed value in percent.

The paper's ``g`` is ambiguous ("f = -40 and g = 0.98 f = 39.6"); every reading in
:data:`G_READINGS` is computed and the one whose exact orbit lies closest to the printed Sim
cells is reported as supported.  For each Sim cell that the exact orbit does not reproduce to
its printed digits, :func:`compute_table` searches the explanations listed in
:func:`_explain` (fixed-step simulations, finite-length runs, the other columns).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from fractions import Fraction
from functools import lru_cache
from pathlib import Path

import numpy as np

from dsm_symbolic.errors import NumericError
from dsm_symbolic.outputs.report_sides import _e
from dsm_symbolic.outputs.report_table import _fmt
from dsm_symbolic.analysis.orbits._json import clean
from dsm_symbolic.analysis.orbits._linear import segment_extrema
from dsm_symbolic.analysis.hb.numeric import harmonic_balance, principal_solution
from dsm_symbolic.analysis.orbits.orbit import limit_cycle
from dsm_symbolic.analysis.orbits.sim_measure import fundamental
from dsm_symbolic.analysis.orbits.simulation import simulate

from .formulas import dsm_limit, ssm_formulas
from .numeric import EXAMPLE, paper_initial_state, paper_loop

#: the paper as submitted, whose Table I holds the printed values
PAPER_TEX = Path(__file__).resolve().parent / "paper" / "paper.tex"
TABLE_LABEL = "tab:compare_magnitudes"

#: scenario id -> (manifold, tau as an exact decimal)
SCENARIOS = {
    "ssm-0.01": ("static", "0.01"),
    "ssm-0.1": ("static", "0.1"),
    "dsm-0.01": ("dynamic", "0.01"),
    "dsm-0.1": ("dynamic", "0.1"),
}

#: readings of "f = -40 and g = 0.98 f = 39.6" (exact decimals)
G_READINGS = {
    "g=0.98f": "-39.2",
    "g=-0.98f": "39.2",
    "g=39.6": "39.6",
}

#: fixed steps searched for an explanation of a printed Sim value
DT_SET = (1e-5, 2e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3)
#: finite-length runs from the paper's initial state: x0 values and run lengths (s)
X0_SET = (0.1, 1.0)
T_END_SET = (0.5, 1.0, 2.0, 5.0, 10.0, 20.0)

#: "consistent" (the paper's word) tolerance on a Sim cell, relative
CONSISTENT_RTOL = 0.10

CELLS = ("sigma-hb", "sigma-sim", "x-hb", "x-sim")


_DECIMAL = re.compile(r"^\$?\s*([0-9]+\.[0-9]+)\s*\$?$")
_TAU = re.compile(r"\\SI\{([0-9.]+)\}")


def read_paper_table(path=PAPER_TEX):
    """Table I read from the paper's LaTeX with :class:`dsm_symbolic.reading.latex.LatexDocument`.

    Rows are matched to scenario ids by ``SSM``/``DSM`` and the ``\\SI{tau}`` of the first
    cell, columns by the header (``sigma``/``x`` and ``HB``/``Sim``); cells must be plain
    decimals (regular expression, nothing is evaluated).  Returns ``{scenario: {cell: str}}``.
    """
    from dsm_symbolic.errors import ParseError
    from dsm_symbolic.reading.latex.document import LatexDocument

    rows = LatexDocument.from_file(path).table(TABLE_LABEL)
    header, body = rows[0], rows[1:]
    keys = []
    for h in header[1:]:
        var = "sigma" if "sigma" in h else ("x" if "x" in h else None)
        kind = "hb" if "HB" in h else ("sim" if "Sim" in h else None)
        if var is None or kind is None:
            raise ParseError(f"unexpected header cell {h!r}", file=str(path), label=TABLE_LABEL)
        keys.append(f"{var}-{kind}")
    out = {}
    for row in body:
        m = _TAU.search(row[0])
        kind = "ssm" if "SSM" in row[0] else ("dsm" if "DSM" in row[0] else None)
        if m is None or kind is None:
            raise ParseError(f"unexpected scenario cell {row[0]!r}", file=str(path), label=TABLE_LABEL)
        cells = {}
        for key, cell in zip(keys, row[1:]):
            d = _DECIMAL.match(cell.strip())
            if d is None:
                raise ParseError(f"cell {cell!r} is not a decimal", file=str(path), label=TABLE_LABEL)
            cells[key] = d.group(1)
        out[f"{kind}-{m.group(1)}"] = cells
    return out


def paper_values():
    """``(values, source)``: Table I as the paper prints it (:func:`read_paper_table`)."""
    vals = read_paper_table(PAPER_TEX)
    missing = set(SCENARIOS) - set(vals)
    if missing:
        from dsm_symbolic.errors import ParseError

        raise ParseError(f"Table I lacks the scenarios {sorted(missing)}", file=str(PAPER_TEX), label=TABLE_LABEL)
    return vals, f"paper/paper.tex ({TABLE_LABEL}, dsm_symbolic.reading.latex)"


def half_unit(printed: str) -> Fraction:
    """Half a unit in the last printed digit of a decimal string (``"0.0068"`` -> 1/20000)."""
    digits = len(printed.split(".")[1]) if "." in printed else 0
    return Fraction(1, 2 * 10**digits)


def rounds_to(value: float, printed: str) -> bool:
    """``|printed - value| <= half a unit in the last printed digit`` (exact rationals)."""
    return abs(Fraction(printed) - Fraction(float(value))) <= half_unit(printed)


def _pct(paper: str, ref):
    if ref is None or ref == 0:
        return None
    return float(100 * (Fraction(paper) - Fraction(float(ref))) / Fraction(float(ref)))


# --------------------------------------------------------------------------- rows


@dataclass
class Row:
    scenario: str
    manifold: str
    tau: float
    reading: str | None
    g: float | None
    paper: dict
    formula: dict
    hb: dict
    orbit: dict
    sim: dict
    deviation_percent: dict
    orbit_sim_rel: dict
    _sim: object = None  # the SimulationResult of the sim column (not exported)

    def to_json(self):
        return clean({k: v for k, v in self.__dict__.items() if not k.startswith("_")})


def _params(manifold, tau, g):
    p = dict(EXAMPLE)
    p["tau"] = tau
    if g is not None:
        p["g"] = g
    return p


def _row(scenario, reading, g_str, x0, sim_t_max, sim_rtol, printed, with_sim=True):
    manifold, tau_str = SCENARIOS[scenario]
    tau = float(tau_str)
    g = float(g_str) if g_str is not None else None
    A, B, C, Cx = paper_loop(manifold, **_params(manifold, tau, g))
    if manifold == "static":
        formula = ssm_formulas(tau, EXAMPLE["K"])
    else:
        formula = dsm_limit(tau, EXAMPLE["K"], EXAMPLE["f"])
    sols = harmonic_balance(A, B, C, Cx)
    hbp = principal_solution(sols)
    lc = limit_cycle(A, B, C, Cx, hb=sols)
    if not with_sim:
        # orbit-only mode (make proofs): the Sim cells are decided against the exact orbit alone
        sim = _NoSim()
    else:
        sim = simulate(A, B, C, Cx, w0=paper_initial_state(manifold, x0), t_end=sim_t_max,
                       stop_when_steady=True, steady_rtol=sim_rtol)
        sim.sim_x0 = x0  # the run is reused by the finite-length search when it is long enough
        if sim.amplitude_sigma is None:
            raise NumericError(f"{scenario}: the simulation shows no oscillation ({sim.message})")
    paper = printed[scenario]
    dev = {
        "sigma-hb/formula": _pct(paper["sigma-hb"], formula["amplitude_sigma"]),
        "x-hb/formula": _pct(paper["x-hb"], formula["amplitude_x"]),
        "sigma-hb/hb": _pct(paper["sigma-hb"], hbp.amplitude_sigma),
        "x-hb/hb": _pct(paper["x-hb"], hbp.amplitude_x),
        "sigma-sim/orbit": _pct(paper["sigma-sim"], lc.amplitude_sigma),
        "x-sim/orbit": _pct(paper["x-sim"], lc.amplitude_x),
        "sigma-sim/sim": _pct(paper["sigma-sim"], sim.amplitude_sigma),
        "x-sim/sim": _pct(paper["x-sim"], sim.amplitude_x),
    }
    rel = {} if not with_sim else {
        "frequency": abs(sim.frequency / lc.frequency - 1),
        "amplitude_sigma": abs(sim.amplitude_sigma / lc.amplitude_sigma - 1),
        "amplitude_x": abs(sim.amplitude_x / lc.amplitude_x - 1),
    }
    return Row(
        scenario=scenario, manifold=manifold, tau=tau, reading=reading, g=g, paper=dict(paper),
        formula={k: formula[k] for k in ("frequency", "amplitude_sigma", "amplitude_x")},
        hb={"frequency": hbp.frequency, "amplitude_sigma": hbp.amplitude_sigma,
            "amplitude_x": hbp.amplitude_x, "stable": hbp.stable},
        orbit={"frequency": lc.frequency, "period": lc.period, "amplitude_sigma": lc.amplitude_sigma,
               "amplitude_x": lc.amplitude_x, "stable": lc.stable,
               "max_multiplier": float(np.max(np.abs(lc.multipliers))),
               "fundamental_sigma": None, "fundamental_x": None,
               "_initial_state": lc.initial_state.tolist()},
        sim={"frequency": sim.frequency, "amplitude_sigma": sim.amplitude_sigma,
             "amplitude_x": sim.amplitude_x, "fundamental_sigma": sim.fundamental_sigma,
             "fundamental_x": sim.fundamental_x, "steady_state": sim.steady, "t_stop": sim.t_stop,
             "x0": x0},
        deviation_percent=dev, orbit_sim_rel=rel, _sim=sim,
    )


class _NoSim:
    """Stands in for a simulation in orbit-only mode: every value is None (never NaN)."""

    frequency = amplitude_sigma = amplitude_x = fundamental_sigma = fundamental_x = None
    steady = None
    t_stop = None


def _orbit_fundamentals(row):
    """Fundamental amplitudes of the exact orbit (FFT of one period, 1024 samples)."""
    A, B, C, Cx = paper_loop(row.manifold, **_params(row.manifold, row.tau, row.g))
    lc = limit_cycle(A, B, C, Cx)
    wf = lc.waveform(1024)
    row.orbit["fundamental_sigma"] = fundamental(wf["sigma"], 1)
    row.orbit["fundamental_x"] = fundamental(wf["x"], 1)


# --------------------------------------------------------------------------- explanations


def _fixed_step_amplitudes(row, x0, periods=100, window=10):
    """Steady amplitudes of fixed-step runs (every method and dt of the search) from the
    paper's initial state: ``periods`` periods (plus 40 s for the DSM, whose slow mode
    ``e^{(f+g) t}`` must die out: ``e^{-0.4 * 40} = 1e-7``), the largest sample over the last ``window`` periods.  A
    fixed-step run locks onto a periodic pattern of whole steps, and which pattern it locks onto
    can depend on the start, so the start is the paper's."""
    A, B, C, Cx = paper_loop(row.manifold, **_params(row.manifold, row.tau, row.g))
    w0 = paper_initial_state(row.manifold, x0)
    t_end = periods * row.orbit["period"] + (40.0 if row.manifold == "dynamic" else 0.0)
    out = []
    for method in ("euler", "rk4"):
        for dt in DT_SET:
            r = simulate(A, B, C, Cx, w0=w0, t_end=t_end, method=method, dt=dt, window_periods=window,
                         store_from=t_end - (window + 2) * row.orbit["period"], fundamentals=False)
            if r.amplitude_sigma is None:
                continue
            out.append({"method": method, "dt": dt, "sigma": r.amplitude_sigma, "x": r.amplitude_x,
                        "frequency": r.frequency, "t_end": t_end, "x0": x0})
    return out


def _finite_run_amplitudes(row):
    """Amplitudes over the last full period before each ``t_end`` of :data:`T_END_SET` of an
    event-driven run from the paper's initial state, for each ``x0`` of :data:`X0_SET`:
    the peak ``max |.|`` and half the peak-to-peak value."""
    A, B, C, Cx = paper_loop(row.manifold, **_params(row.manifold, row.tau, row.g))
    out = []
    for x0 in X0_SET:
        r = row._sim
        if r is None or r.sim_x0 != x0 or r.t_stop < max(T_END_SET):
            r = simulate(A, B, C, Cx, w0=paper_initial_state(row.manifold, x0), t_end=max(T_END_SET),
                         fundamentals=False)
        st = r.switch_times
        for te in T_END_SET:
            b = int(np.searchsorted(st, te, side="right")) - 1
            a = b - 2
            if a < 0:
                continue
            ext = [segment_extrema(r.loop, r.switch_states[j], r.switch_inputs[j], st[j + 1] - st[j],
                                   [r.loop.C, r.loop.C_x], grid=32) for j in range(a, b)]
            smax = max(e[0][1] for e in ext)
            smin = min(e[0][3] for e in ext)
            xmax = max(e[1][1] for e in ext)
            xmin = min(e[1][3] for e in ext)
            out.append({"x0": x0, "t_end": te,
                        "sigma_peak": max(abs(smax), abs(smin)), "sigma_p2p": 0.5 * (smax - smin),
                        "x_peak": max(abs(xmax), abs(xmin)), "x_p2p": 0.5 * (xmax - xmin)})
    return out


def _explain(row, fixed, finite):
    """For each Sim cell of ``row`` not reproduced by the exact orbit: every candidate that
    rounds to the printed value, and the range each kind of candidate spans."""
    expl = {}
    for cell, key in (("sigma-sim", "sigma"), ("x-sim", "x")):
        printed = row.paper[cell]
        exact = row.orbit[f"amplitude_{key}"]
        if rounds_to(exact, printed):
            expl[cell] = {"reproduced_by_orbit": True, "matches": []}
            continue
        matches = []
        for f in fixed:
            if rounds_to(f[key], printed):
                matches.append({"kind": "fixed-step", "method": f["method"], "dt": f["dt"], "value": f[key]})
        finite_vals = []
        for f in finite:
            for meas in ("peak", "p2p"):
                v = f[f"{key}_{meas}"]
                finite_vals.append(v)
                if rounds_to(v, printed):
                    matches.append({"kind": "finite-run", "x0": f["x0"], "t_end": f["t_end"],
                                    "measure": meas, "value": v})
        others = {"limit/closed-form formula": row.formula[f"amplitude_{key}"],
                  "harmonic balance at finite g": row.hb[f"amplitude_{key}"],
                  "fundamental of the exact orbit": row.orbit[f"fundamental_{key}"]}
        for name, v in others.items():
            if v is not None and rounds_to(v, printed):
                matches.append({"kind": "other-column", "column": name, "value": v})
        fixed_vals = [f[key] for f in fixed]
        expl[cell] = {
            "reproduced_by_orbit": False, "matches": matches, "exact": exact,
            "fixed_step_range": [min(fixed_vals), max(fixed_vals)] if fixed_vals else None,
            "finite_run_range": [min(finite_vals), max(finite_vals)] if finite_vals else None,
        }
    return expl


def _summary(cell_expl, fixed_by_cell):
    """One line per unreproduced cell."""
    lines = {}
    for sid, cells in cell_expl.items():
        for cell, e in cells.items():
            if e["reproduced_by_orbit"]:
                continue
            fx = [m for m in e["matches"] if m["kind"] == "fixed-step"]
            fr = [m for m in e["matches"] if m["kind"] == "finite-run"]
            oc = [m for m in e["matches"] if m["kind"] == "other-column"]
            parts = []
            if fx:
                parts.append("reproduced by the fixed step " + ", ".join(f"{m['method']} dt={m['dt']:g}" for m in fx)
                             + " (relay held over the step)")
            if fr:
                parts.append(f"by {len(fr)} finite-length reading(s) (e.g. x0={fr[0]['x0']:g}, "
                             f"t_end={fr[0]['t_end']:g} s, {fr[0]['measure']})")
            if oc:
                parts.append("no simulation here gives it, but it equals the rounded "
                             + ", ".join(f"{m['column']} ({m['value']:.6f})" for m in oc))
            if not parts:
                lo, hi = e["fixed_step_range"] or (None, None)
                flo, fhi = e["finite_run_range"] or (None, None)
                parts.append("nothing here explains it: exact orbit "
                             f"{e['exact']:.6f}, fixed steps give {lo:.6f}..{hi:.6f}, finite runs "
                             f"{flo:.6f}..{fhi:.6f}, formula/HB/fundamental do not round to it")
            lines[f"table1:{sid}:{cell}"] = "; ".join(parts)
    return lines


# --------------------------------------------------------------------------- table


@dataclass
class Table:
    rows: list
    readings: dict
    supported_reading: str
    explanations: dict
    summary: dict
    joint_fixed_step: dict
    settings: dict = field(default_factory=dict)

    def main_rows(self):
        """One row per scenario: the SSM rows and the DSM rows of the supported reading."""
        return [r for r in self.rows if r.reading in (None, self.supported_reading)]

    def row(self, scenario, reading=None):
        reading = reading if reading is not None else (None if scenario.startswith("ssm") else self.supported_reading)
        for r in self.rows:
            if r.scenario == scenario and r.reading == reading:
                return r
        raise KeyError(scenario)

    def to_json(self):
        rows = []
        for r in self.rows:
            d = r.to_json()
            d["orbit"].pop("_initial_state", None)
            rows.append(d)
        return clean({
            "table": "tab:compare_magnitudes", "rows": rows, "readings": self.readings,
            "supported_reading": self.supported_reading, "explanations": self.explanations,
            "summary": self.summary, "joint_fixed_step": self.joint_fixed_step,
            "settings": self.settings, "claims": table_sim_claims(self),
        })

    def render_text(self):
        lines = []
        head = (f"{'scenario':<9} {'g':>6} | {'cell':<6} {'paper HB':>9} {'formula':>9} {'HB(g)':>9} |"
                f" {'paper Sim':>9} {'orbit':>9} {'sim':>9} {'dev%':>7}")
        lines.append("Table I (tab:compare_magnitudes) recomputed; dev% = paper Sim vs exact orbit; "
                     f"printed values from {self.settings.get('paper_values', '?')}")
        lines.append(head)
        lines.append("-" * len(head))
        for r in self.main_rows():
            for key in ("sigma", "x"):
                g = "" if r.g is None else f"{r.g:g}"
                lines.append(
                    f"{r.scenario:<9} {g:>6} | {key:<6} {r.paper[key + '-hb']:>9} "
                    f"{r.formula['amplitude_' + key]:9.6f} {r.hb['amplitude_' + key]:9.6f} |"
                    f" {r.paper[key + '-sim']:>9} {r.orbit['amplitude_' + key]:9.6f} "
                    f"{r.sim['amplitude_' + key]:9.6f} {r.deviation_percent[key + '-sim/orbit']:+7.2f}")
        lines.append("")
        lines.append("frequencies (rad/s): " + "; ".join(
            f"{r.scenario}: formula {r.formula['frequency']:.4g}, HB {r.hb['frequency']:.4g}, "
            f"orbit {r.orbit['frequency']:.6g}" for r in self.main_rows()))
        lines.append("orbit vs simulation (max rel. difference): " + ", ".join(
            f"{r.scenario}{'' if r.g is None else ' g=' + format(r.g, 'g')}: "
            f"{max(r.orbit_sim_rel.values()):.1e}" for r in self.rows))
        lines.append("")
        lines.append("readings of 'g = 0.98 f = 39.6' (distance of the printed DSM Sim cells to the exact orbit):")
        for name, d in self.readings.items():
            mark = "  <- supported" if name == self.supported_reading else ""
            lines.append(f"  {name:<9} g={d['g']:>6}: rms deviation {d['rms_percent']:.2f} %, "
                         f"cells reproduced {d['cells_reproduced']}/4{mark}")
        lines.append("")
        lines.append("unreproduced paper values:")
        for cid, text in self.summary.items():
            lines.append(f"  {cid}: {text}")
        if self.joint_fixed_step:
            lines.append("fixed steps reproducing every Sim cell of a manifold: " + "; ".join(
                f"{k}: {', '.join(v) if v else 'none'}" for k, v in self.joint_fixed_step.items()))
        lines.append("")
        lines.append("claims (|paper - orbit| <= half a unit in the last printed digit):")
        for c in table_sim_claims(self):
            lines.append(f"  {c['id']:<24} {c['decision']:<8} paper {c['paper']} orbit {c['exact']:.6f} "
                         f"({c['deviation_percent']:+.2f} %, consistent within 10 %: {c['consistent']})")
        return "\n".join(lines)


@lru_cache(maxsize=4)
def _compute(x0, sim_t_max, sim_rtol, search, with_sim=True):
    printed, source = paper_values()
    rows = []
    for sid in SCENARIOS:
        if sid.startswith("ssm"):
            rows.append(_row(sid, None, None, x0, sim_t_max, sim_rtol, printed, with_sim))
        else:
            for name, g in G_READINGS.items():
                rows.append(_row(sid, name, g, x0, sim_t_max, sim_rtol, printed, with_sim))
    if with_sim:  # the fundamentals are table columns, not needed to decide the Sim cells
        for r in rows:
            _orbit_fundamentals(r)
    # readings: distance of the printed DSM Sim cells to the exact orbit of each reading
    readings = {}
    for name, g in G_READINGS.items():
        devs, hit = [], 0
        for r in rows:
            if r.reading != name:
                continue
            for cell, key in (("sigma-sim", "sigma"), ("x-sim", "x")):
                devs.append(r.deviation_percent[f"{key}-sim/orbit"])
                hit += rounds_to(r.orbit[f"amplitude_{key}"], r.paper[cell])
        readings[name] = {"g": g, "rms_percent": math.sqrt(sum(d * d for d in devs) / len(devs)),
                          "max_abs_percent": max(abs(d) for d in devs), "cells_reproduced": hit}
    supported = min(readings, key=lambda k: (readings[k]["rms_percent"], -readings[k]["cells_reproduced"]))
    main = [r for r in rows if r.reading in (None, supported)]
    explanations, joint = {}, {}
    fixed_by = {}
    if search:
        for r in main:
            fixed = _fixed_step_amplitudes(r, x0)
            finite = _finite_run_amplitudes(r)
            explanations[r.scenario] = _explain(r, fixed, finite)
            fixed_by[r.scenario] = fixed
        # a fixed step that reproduces every Sim cell of a manifold at both taus
        for manifold, prefix in (("static", "ssm"), ("dynamic", "dsm")):
            ok = None
            for sid in SCENARIOS:
                if not sid.startswith(prefix):
                    continue
                r = next(x for x in main if x.scenario == sid)
                good = set()
                for f in fixed_by[sid]:
                    if rounds_to(f["sigma"], r.paper["sigma-sim"]) and rounds_to(f["x"], r.paper["x-sim"]):
                        good.add(f"{f['method']} dt={f['dt']:g}")
                ok = good if ok is None else ok & good
            joint[manifold] = sorted(ok or ())
    summary = _summary(explanations, fixed_by) if search else {}
    return Table(rows, readings, supported, explanations, summary, joint,
                 {"paper_values": source, "x0": x0, "sim_t_max": sim_t_max, "sim_steady_rtol": sim_rtol,
                  "search": search,
                  "dt_set": list(DT_SET), "x0_set": list(X0_SET), "t_end_set": list(T_END_SET),
                  "consistent_rtol": CONSISTENT_RTOL})


def compute_table(x0=0.1, *, sim_t_max=150.0, sim_rtol=1e-8, search=True, simulate=True) -> Table:
    """Table I recomputed (see the module docstring).

    Parameters
    ----------
    x0 : float
        Initial ``x = z`` of the simulation column (actuator at rest).
    sim_t_max : float
        Longest simulated time; the run stops once ``sim_rtol``-steady.
    sim_rtol : float
        Steady-state tolerance of the simulation column (successive half periods and
        antisymmetric switch states).
    search : bool
        Search explanations for the unreproduced printed Sim values.
    """
    return _compute(float(x0), float(sim_t_max), float(sim_rtol), bool(search) and simulate, bool(simulate))


def table_sim_claims(table: Table | None = None):
    """Decisions for the printed Sim cells ``table1:<scenario>:sigma-sim`` / ``x-sim``.

    Tolerance: the printed value must equal the exact-orbit value rounded to the printed
    digits, ``|paper - exact| <= 0.5 * 10^-d`` with ``d`` printed decimals (exact rationals;
    ``rel_tol`` is that bound divided by the printed value).  The table prints two significant
    digits (three for ``0.0637``/``0.0660``), so this is the most the printed numbers can claim.
    ``consistent`` is the looser ``|paper - exact| <= 10 % |exact|`` ("the magnitude ... is
    consistent").  ``decision`` (also under ``verdict``) is VERIFIED iff the strict bound holds,
    else REFUTED; ``why`` is a one-line summary with the explanation found.  The DSM cells use
    the supported reading of ``g``.
    """
    table = table if table is not None else compute_table()
    out = []
    for r in table.main_rows():
        for cell, key in (("sigma-sim", "sigma"), ("x-sim", "x")):
            printed = r.paper[cell]
            exact = r.orbit[f"amplitude_{key}"]
            hu = half_unit(printed)
            ok = rounds_to(exact, printed)
            dev = Fraction(printed) - Fraction(float(exact))
            cid = f"table1:{r.scenario}:{cell}"
            out.append({
                "id": cid, "paper": printed, "paper_value": float(Fraction(printed)), "exact": exact,
                "simulation": r.sim[f"amplitude_{key}"], "g": r.g, "reading": r.reading,
                "abs_tol": float(hu), "rel_tol": float(hu / Fraction(printed)),
                "consistent_rel_tol": CONSISTENT_RTOL,
                "deviation_percent": float(100 * dev / Fraction(float(exact))),
                "decision": "VERIFIED" if ok else "REFUTED",
                "verdict": "VERIFIED" if ok else "REFUTED",
                "consistent": bool(abs(dev) <= Fraction(str(CONSISTENT_RTOL)) * abs(Fraction(float(exact)))),
                "explanation": table.summary.get(cid, "reproduced by the exact orbit" if ok else ""),
                "method": "exact symmetric orbit (limit_cycle) vs printed decimal, exact rationals",
            })
            c = out[-1]
            c["why"] = (f"printed {printed}, exact orbit {exact:.6f} ({c['deviation_percent']:+.2f} %, "
                        f"bound {float(hu):g}); " + (c["explanation"] or ""))
    return out


# --------------------------------------------------------------------------- in the report


def report_layout():
    """Where Table I is among the claims (``table1:<scenario>:<column>``), for ``dsm report``."""
    from dsm_symbolic.outputs.report_table import TableLayout

    return TableLayout(
        prefix="table1", title="Table I",
        rows=(("ssm-0.01", "SSM, τ = 0.01 s"), ("ssm-0.1", "SSM, τ = 0.1 s"),
              ("dsm-0.01", "DSM, τ = 0.01 s"), ("dsm-0.1", "DSM, τ = 0.1 s")),
        columns=(("sigma-hb", "σ̂ HB"), ("sigma-sim", "σ̂ Sim."), ("x-hb", "x̂ HB"), ("x-sim", "x̂ Sim.")))


def report_html(doc):
    """HTML of :meth:`Table.to_json` for ``dsm report`` ("" for any other computed table)."""
    if not (isinstance(doc, dict) and doc.get("table") == TABLE_LABEL):
        return ""
    return _paper_table_html(doc)


def _paper_table_html(doc):
    """The numeric layer's Table I (``Table.to_json()``): per scenario and amplitude the printed HB
    value, the limit formula, the finite-g HB, the printed Sim value, the exact orbit, the
    simulation and the deviation of the printed Sim value from the orbit."""
    supported = doc.get("supported_reading")
    rows = [r for r in doc.get("rows", []) if r.get("reading") in (None, supported)]
    if not rows:
        return ""
    cols = ("paper HB", "formula", "HB(g)", "paper Sim", "exact orbit", "simulation", "dev % (Sim/orbit)")
    head = "".join(f"<th>{_e(k)} {_e(c)}</th>" for k in ("σ̂", "x̂") for c in cols)
    body = []
    for r in rows:
        tds = [f"<th>{_e(r.get('scenario'))}</th><td class='num'>{_e(_fmt(r.get('g')))}</td>"]
        for key in ("sigma", "x"):
            paper = r.get("paper", {})
            vals = (paper.get(f"{key}-hb"), r.get("formula", {}).get(f"amplitude_{key}"),
                    r.get("hb", {}).get(f"amplitude_{key}"), paper.get(f"{key}-sim"),
                    r.get("orbit", {}).get(f"amplitude_{key}"), r.get("sim", {}).get(f"amplitude_{key}"),
                    r.get("deviation_percent", {}).get(f"{key}-sim/orbit"))
            tds += [f"<td class='num'>{_e(_fmt(v))}</td>" for v in vals]
        tds += [f"<td class='num'>{_e(_fmt(r.get(k, {}).get('frequency'), 5))}</td>" for k in ("formula", "hb", "orbit")]
        body.append("<tr>" + "".join(tds) + "</tr>")
    out = [f"<h3>Table I recomputed by the numeric layer (reading of g: {_e(supported)})</h3>",
           "<div class='wide'><table id='table-one-numeric'><thead><tr><th>Scenario</th><th>g</th>" + head
           + "<th>ω formula (rad/s)</th><th>ω HB(g) (rad/s)</th><th>ω exact orbit (rad/s)</th></tr></thead><tbody>"
           + "".join(body) + "</tbody></table></div>"]
    readings = doc.get("readings") or {}
    if readings:
        out.append("<h4>Readings of “g = 0.98 f = 39.6”</h4><table id='table-one-readings'><thead><tr>"
                   "<th>reading</th><th>g</th><th>rms deviation %</th><th>max deviation %</th>"
                   "<th>cells reproduced</th></tr></thead><tbody>")
        for name, d in readings.items():
            mark = " (supported)" if name == supported else ""
            out.append(f"<tr><td>{_e(name)}{mark}</td><td class='num'>{_e(_fmt(d.get('g')))}</td>"
                       f"<td class='num'>{_e(_fmt(d.get('rms_percent'), 4))}</td>"
                       f"<td class='num'>{_e(_fmt(d.get('max_abs_percent'), 4))}</td>"
                       f"<td class='num'>{_e(d.get('cells_reproduced'))}/4</td></tr>")
        out.append("</tbody></table>")
    summary = doc.get("summary") or {}
    if summary:
        out.append("<h4>Printed values the exact orbit does not reproduce</h4><ul>"
                   + "".join(f"<li><code>{_e(k)}</code>: {_e(v)}</li>" for k, v in summary.items()) + "</ul>")
    return "\n".join(out)
