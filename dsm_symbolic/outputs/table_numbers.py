"""The numbers beside a recomputed table's cells: what each row's loops do.

A table's cells are decided one by one (:mod:`.paper_table`); a reader of the table also wants
to see, per row, the loops behind them side by side.  For every model a row's cells are computed
on (the row's model at the row's values, one per table claim that fills the row) this module
gives

* the harmonic balance at those values, numerically (``hb_numeric``: the stable solution's
  frequency and the amplitudes of ``sigma`` and ``x``), whichever column the paper prints;
* the exact periodic orbit (its frequency and amplitudes), where the kind has one;
* for a row with simulated cells (a column of quantity ``orbit_amplitude`` of a relay loop) an
  event-driven simulation from the paper's initial state (the table claim's
  ``forensics.initial_state``; without one, none), run until it is steady: its frequency and
  amplitudes, and how far they are from the orbit's (does the paper's start reach the orbit?);
* for a printed parameter the claims file reads several ways (``forensics.readings``), the
  distance of the printed simulated cells to the orbit of each reading: the reading the cells
  support is the one closest to them.

Everything is plain floats (the JSON of ``dsm table``).  Nothing here decides a cell.
"""

from __future__ import annotations

import math
from fractions import Fraction

from ..errors import DsmError, NumericError

#: the column quantity whose cells are simulated values (as the forensics search reads them)
SIMULATED = "orbit_amplitude"
#: the longest simulated time of a row's simulation (s), and its steady tolerance
SIM_T_MAX, SIM_RTOL = 150.0, 1e-8


def _loop_numbers(ctx, model, values):
    """``{"hb", "orbit"}`` of ``model`` at ``values`` (each ``None`` where there is none)."""
    from ..reading.claimsfile import loops as L
    from .paper_figures import principal

    pm = ctx.model_at(model, dict(values), f"table row, model {model}")
    # a [loop] model without C_x has no output x: its amplitude_x would be sigma's, so none is given
    has_x = getattr(pm.model, "x_defined", True)
    out = {"model": model, "values": dict(values), "hb": None, "orbit": None, "defines_x": has_x}
    try:
        sol = principal(L.hb_numeric(pm))
    except (DsmError, NumericError, ValueError) as exc:
        sol, out["hb_why"] = None, str(exc).splitlines()[0]
    if sol is not None:
        out["hb"] = {"frequency": sol["frequency"], "amplitude_sigma": sol["amplitude"],
                     "amplitude_x": sol.get("amplitude_x") if has_x else None, "stable": sol.get("stable")}
    try:
        o = L.orbit(pm)
        out["orbit"] = {"frequency": float(o["frequency"]), "amplitude_sigma": float(o["amplitude"]),
                        "amplitude_x": None if o.get("amplitude_x") is None or not has_x else float(o["amplitude_x"]),
                        "stable": bool(o.get("stable")), "method": o.get("method", "")}
    except (DsmError, NumericError, L.NoClosedForm) as exc:
        out["orbit_why"] = str(exc).splitlines()[0]
    return out


def _simulation(scenario):
    """The event-driven run of a forensics scenario from its initial state, until steady."""
    import numpy as np

    from ..analysis.orbits.explain import _numeric
    from ..analysis.orbits.simulation import simulate

    loop = scenario.loop
    A, B, C, Cx = _numeric([loop.A, loop.B, loop.C, loop.C_x], scenario.parameters)
    w0 = np.array([scenario.initial_state.get(str(s), 0.0) for s in loop.states], dtype=float)
    r = simulate(A, B, C, Cx, w0=w0, t_end=SIM_T_MAX, stop_when_steady=True, steady_rtol=SIM_RTOL,
                 fundamentals=False)
    return {"frequency": r.frequency, "amplitude_sigma": r.amplitude_sigma, "amplitude_x": r.amplitude_x,
            "steady": bool(r.steady), "t_stop": float(r.t_stop),
            "initial_state": dict(scenario.initial_state)}


def _exact(text):
    from ..reading.modelfile.grammar import exact_number

    return exact_number(str(text), "table row value")


def _rel(a, b):
    if a is None or b is None or not b:
        return None
    return abs(a / b - 1)


def _scenarios(ctx, spec):
    """``{(claim id, row name): Scenario}`` of the table claims whose forensics declare the
    paper's initial state (the others get no simulation: a run from a state the paper does
    not give means nothing)."""
    from ..reading.claimsfile.forensics import setups

    wanted = {c["id"] for c in spec.claims if c.get("kind") == "table"
              and (c.get("forensics") or {}).get("initial_state")}
    if not wanted:
        return {}
    out = {}
    for cells, scenarios, _space in setups(ctx):
        ids = {cell.claim_id for cell in cells}
        for c in spec.claims:
            if c["id"] in wanted and any(i.startswith(f"{c.get('prefix', c['id'])}:") for i in ids):
                for name, sc in scenarios.items():
                    out[(c["id"], name)] = sc
    return out


def row_numbers(ctx, spec, tables):
    """Add ``numbers`` to every row of ``tables`` (the merged tables of :mod:`.paper_table`):
    one entry per model the row's cells are computed on (:func:`_loop_numbers`), with the
    simulation where the row has simulated cells and a declared initial state."""
    scen = _scenarios(ctx, spec)
    memo = {}
    for t in tables:
        for r in t["rows"]:
            nums = {}
            for src in r["sources"]:
                key = (src["model"], tuple(sorted(src["values"].items())))
                if key not in memo:
                    memo[key] = _loop_numbers(ctx, src["model"], src["values"])
                entry = nums.setdefault(key, {**memo[key], "claims": []})
                entry["claims"].append(src["claim"])
                sc = scen.get((src["claim"], r["name"]))
                if sc is not None and "simulation" not in entry:
                    _simulated(entry, sc)
            r["numbers"] = list(nums.values())
    return tables


def _simulated(entry, sc):
    """``entry`` with the simulation of scenario ``sc`` and its largest relative difference
    from the orbit (frequency and amplitudes)."""
    try:
        entry["simulation"] = _simulation(sc)
    except (DsmError, NumericError) as exc:
        entry["simulation"] = {"why": str(exc).splitlines()[0]}
    if not entry.get("defines_x", True) and "amplitude_x" in entry["simulation"]:
        entry["simulation"]["amplitude_x"] = None  # the model names no x (see _loop_numbers)
    o, s = entry.get("orbit") or {}, entry["simulation"]
    diffs = [_rel(s.get(k), o.get(k)) for k in ("frequency", "amplitude_sigma", "amplitude_x")]
    entry["orbit_vs_simulation"] = max((d for d in diffs if d is not None), default=None)


def _printed_orbit_cells(spec, tables):
    """``[(claim, row, output, printed, values)]``: every printed simulated cell."""
    claims = {c["id"]: c for c in spec.claims if c.get("kind") == "table"}
    out = []
    for t in tables:
        for r in t["rows"]:
            for src in r["sources"]:
                c = claims[src["claim"]]
                for col in c["columns"]:
                    cell = r["cells"].get(col.get("name", f"c{col['column']}"))
                    if col.get("quantity") == SIMULATED and cell and cell.get("printed"):
                        out.append((c, r["name"], col.get("output", "sigma"), cell["printed"], src))
    return out


def readings(ctx, spec, tables):
    """``{parameter: [{label, value, rms_percent, max_abs_percent, reproduced, cells}]}``: for
    each parameter a table claim reads several ways (``forensics.readings``), the printed
    simulated cells of the rows that set it against the exact orbit at each reading (the
    value the rows give is the reading ``as the rows give it``); ``supported`` marks the
    reading with the smallest rms deviation."""
    from ..analysis.orbits.explain import rounds_to
    from ..reading.claimsfile import loops as L

    cells = _printed_orbit_cells(spec, tables)
    out = {}
    for param in dict.fromkeys(p for c, *_ in cells for p in (c.get("forensics") or {}).get("readings", {})):
        mine = [x for x in cells if param in (x[0].get("forensics") or {}).get("readings", {})
                and param in x[4]["values"]]
        if not mine:
            continue
        from ..reading.claimsfile.forensics import decimal_text

        given = dict.fromkeys(x[4]["values"][param] for x in mine)
        options = {"as the table rows set it": decimal_text(Fraction(str(_exact(v)))) for v in given}
        options.update(mine[0][0]["forensics"]["readings"][param])
        rows = []
        for label, value in options.items():
            devs, hit = [], 0
            for c, rname, output, printed, src in mine:
                pm = ctx.model_at(src["model"], {**src["values"], param: str(value)}, f"reading {label}")
                try:
                    o = L.orbit(pm)
                except (DsmError, NumericError, L.NoClosedForm):
                    continue
                v = float(o["amplitude"] if output == "sigma" else o["amplitude_x"])
                devs.append(float(100 * (Fraction(printed) - Fraction(v)) / Fraction(v)))
                hit += rounds_to(v, printed)
            if devs:
                rows.append({"label": label, "value": str(value), "cells": len(devs), "reproduced": hit,
                             "rms_percent": math.sqrt(sum(d * d for d in devs) / len(devs)),
                             "max_abs_percent": max(abs(d) for d in devs)})
        if rows:
            best = min(rows, key=lambda d: (d["rms_percent"], -d["reproduced"]))
            for d in rows:
                d["supported"] = d is best
            out[param] = rows
    return out


def explanations(ctx, tables, limit=3):
    """``{cell id: result}`` of the forensics search (``dsm explain``) for every simulated cell
    of ``tables`` whose verdict is REFUTED: the setups (integrator and step, amplitude measure,
    signal, a reading of a parameter) that reproduce its printed digits, the simplest first
    (:func:`dsm_symbolic.analysis.orbits.explain.explain`, ``limit`` hypotheses kept)."""
    from ..analysis.orbits.explain import explain
    from ..reading.claimsfile.forensics import setups

    refuted = {c["id"] for t in tables for r in t["rows"] for c in r["cells"].values() if c["verdict"] == "REFUTED"}
    found = {}
    for cells, scenarios, space in setups(ctx):
        mine = [c.claim_id for c in cells if c.claim_id in refuted]
        if mine:
            found.update(explain(cells, scenarios, space, claim_ids=mine, limit=limit))
    return found
