"""``dsm table PAPER``: every table of a claims file recomputed, cell by cell.

Each ``kind = "table"`` claim (:mod:`dsm_symbolic.reading.claimsfile.tables`) is one table: its rows
(a model at the row's values) and columns (an HB frequency or amplitude, exact where a closed
form exists, an exact or shooting orbit, a formula).  Its cells are decided by the runner, as
``dsm check`` decides them (the claims they rest on too, so that the dependency rule sees
them), and each cell gets the printed number, the recomputed value (exact where it is, with
its enclosure), the verdict and the method.  The result is JSON (:func:`compute`) and text
(:func:`render_text`).
"""

from __future__ import annotations

import math

import sympy as sp


def table_claims(spec):
    """The ``kind = "table"`` claims of a claims file, in its order."""
    return [c for c in spec.claims if c.get("kind") == "table"]


def _layout(c):
    """``[(row, [(column, cell id)])]`` of one table claim (the ids :mod:`.tables` gives)."""
    base = c.get("prefix", c["id"])
    out = []
    for r in c["rows"]:
        rname = r.get("name", f"r{r['row']}")
        cells = [(col, f"{base}:{rname}:{col.get('name', 'c' + str(col['column']))}") for col in c["columns"]]
        out.append((r, cells))
    return out


def _needed(spec, ids):
    """``ids`` and every claim they rest on, transitively."""
    deps = {c["id"]: list(c.get("depends_on", ())) for c in spec.claims}
    for c in table_claims(spec):  # a cell rests on what its table claim rests on
        for _, cells in _layout(c):
            for _, cid in cells:
                deps[cid] = list(c.get("depends_on", ()))
    out, todo = [], list(ids)
    while todo:
        i = todo.pop()
        if i in out:
            continue
        out.append(i)
        todo.extend(deps.get(i, ()))
    return out


def _number(e):
    """``(float, exact text or None)`` of a computed cell value."""
    if e is None or not isinstance(e, sp.Expr):
        return None, None
    try:
        v = float(sp.N(e, 17))
    except (TypeError, ValueError):
        return None, str(e)
    exact = None if e.has(sp.Float) else str(e)
    return (v if math.isfinite(v) else None), exact


def _cell(col, result):
    o = result.outcome
    value, exact = _number(o.derived)
    cert = o.certificate or {}
    return {"id": result.claim.id, "quantity": col.get("quantity"), "output": col.get("output", "sigma"),
            "printed": cert.get("printed"), "value": value, "exact": exact,
            "enclosure": cert.get("enclosure"), "verdict": str(result.verdict),
            "expected": str(result.claim.expected), "method": o.method, "why": o.why or result.note}


def compute(paper, progress=None, explain=False):
    """The tables of ``paper`` (an :class:`~dsm_symbolic.outputs.paper.Paper`) as JSON-ready dicts;
    ``explain``: with the setups that reproduce each refuted simulated cell (``explain``)."""
    from ..errors import DsmError

    spec = paper.spec
    if not table_claims(spec):
        raise DsmError(f"{paper.claims}: the claims file has no table claim (kind = \"table\")")
    results = {r.claim.id: r for r in paper.decide(ids=_needed(spec, _cell_ids(spec)), progress=progress)}
    doc = _tables(paper.tex, paper.claims, spec, lambda col, cid: _cell(col, results[cid]),
                  lambda cid: results[cid].ok)
    doc = with_numbers(doc, paper.compiled()[1], spec)
    if explain:
        from .table_numbers import explanations

        doc["explain"] = explanations(paper.compiled()[1], doc["tables"])
    return doc


def from_entries(tex, claims, spec, entries):
    """The tables of a claims file from a run already decided (the
    :class:`~dsm_symbolic.outputs.source.Entry` records of its JSON), as :func:`compute` gives
    them, without deciding anything again; ``None`` without a table claim.  A cell the run did
    not decide (``dsm check --label``) has no value and the verdict ``NOT-RUN``."""
    if not table_claims(spec):
        return None
    by_id = {e.id: e for e in entries}

    def cell(col, cid):
        e = by_id.get(cid)
        if e is None:
            return {"id": cid, "quantity": col.get("quantity"), "output": col.get("output", "sigma"),
                    "printed": None, "value": None, "exact": None, "enclosure": None, "verdict": "NOT-RUN",
                    "expected": "NOT-RUN", "method": "", "why": "not decided in this run"}
        value, exact = _number(e.derived)
        cert = e.certificate or {}
        return {"id": cid, "quantity": col.get("quantity"), "output": col.get("output", "sigma"),
                "printed": cert.get("printed"), "value": value, "exact": exact,
                "enclosure": cert.get("enclosure"), "verdict": str(e.verdict), "expected": str(e.expected),
                "method": e.method, "why": e.why or e.note}

    return _tables(tex, claims, spec, cell, lambda cid: cid in by_id and by_id[cid].ok)


def _cell_ids(spec):
    return [cid for c in table_claims(spec) for _, cells in _layout(c) for _, cid in cells]


def _tables(tex, claims, spec, cell, ok):
    """The JSON of :func:`compute`: ``cell(column, cell id)`` gives a cell, ``ok(cell id)``
    whether its verdict is the expected one.  The table claims of one LaTeX table (the same
    ``table``) are one table, its rows and columns in the paper's order (the printed row and
    column numbers); each row lists in ``sources`` the model and values each claim computes
    its cells on."""
    out, groups = [], {}
    for c in table_claims(spec):
        groups.setdefault(c["table"], []).append(c)
    for label, group in groups.items():
        rows, cols = {}, {}
        for c in group:
            for col in c["columns"]:
                cols.setdefault(col.get("name", f"c{col['column']}"), col["column"])
            for r, cells in _layout(c):
                name = r.get("name", f"r{r['row']}")
                row = rows.setdefault(name, {"name": name, "row": r["row"], "model": r.get("model", c.get("model")),
                                             "values": dict(r.get("values", {})), "sources": [], "cells": {}})
                row["sources"].append({"claim": c["id"], "model": r.get("model", c.get("model")),
                                       "values": dict(r.get("values", {}))})
                for col, cid in cells:
                    row["cells"][col.get("name", f"c{col['column']}")] = _deviation(cell(col, cid))
        ordered = sorted(rows.values(), key=lambda r: r["row"])
        for r in ordered:
            del r["row"]
        out.append({"claim": group[0]["id"], "claims": [c["id"] for c in group], "table": label,
                    "columns": sorted(cols, key=cols.get), "rows": ordered})
    ids = _cell_ids(spec)
    return {"paper": str(tex), "claims_file": str(claims), "tables": out, "cells": len(ids),
            "as_expected": sum(bool(ok(i)) for i in ids)}


def _deviation(cell):
    """The cell with ``deviation_percent``: ``100 (printed - value)/value`` (``None`` without
    both)."""
    from fractions import Fraction

    p, v = cell.get("printed"), cell.get("value")
    dev = None
    if p is not None and v:
        try:
            dev = float(100 * (Fraction(str(p)) - Fraction(v)) / Fraction(v))
        except (ValueError, ZeroDivisionError):
            dev = None
    return {**cell, "deviation_percent": dev}


def with_numbers(doc, ctx, spec):
    """``doc`` (the JSON of :func:`compute` or :func:`from_entries`) with what each row's loops
    do beside the cells (:mod:`.table_numbers`: the numeric HB, the exact orbit, the
    simulation from the paper's initial state) and the readings of an ambiguous parameter."""
    from . import table_numbers as TN

    if doc is None:
        return None
    TN.row_numbers(ctx, spec, doc["tables"])
    doc["readings"] = TN.readings(ctx, spec, doc["tables"])
    return doc


def _show(cell):
    v = cell["value"]
    got = "-" if v is None else f"{v:.6g}"
    mark = "" if cell["verdict"] == "VERIFIED" else f" {cell['verdict']}"
    return f"{cell['printed'] or '?'} / {got}{mark}"


def _claims_text(t):
    ids = t.get("claims") or [t["claim"]]
    return f"claim {ids[0]}" if len(ids) == 1 else "claims " + ", ".join(ids)


def _mark(cell):
    return "" if cell is None else _show(cell) + ("" if cell["verdict"] == cell["expected"] else " !")


def render_text(doc):
    """The tables as text: per cell ``printed / recomputed`` and the verdict where it is not
    VERIFIED; a cell whose verdict is not its expectation is marked ``!``; below each table
    what its rows' loops do (:func:`with_numbers`), when the document holds it."""
    lines = [f"{doc['paper']}: {len(doc['tables'])} table(s), {doc['cells']} cells, "
             f"{doc['as_expected']} as expected (printed / recomputed)"]
    for t in doc["tables"]:
        lines += ["", f"{t['table']} ({_claims_text(t)})"]
        head = ["row"] + t["columns"]
        body = [[r["name"]] + [_mark(r["cells"].get(k)) for k in t["columns"]] for r in t["rows"]]
        widths = [max(len(x[i]) for x in [head] + body) for i in range(len(head))]
        for row in [head] + body:
            lines.append("  ".join(x.ljust(w) for x, w in zip(row, widths)).rstrip())
        for r in t["rows"]:
            for k in t["columns"]:
                cell = r["cells"].get(k)
                if cell is not None and cell["verdict"] != "VERIFIED":
                    lines.append(f"  {cell['id']}: {cell['verdict']} ({cell['why']})")
        lines += _numbers_text(t)
    return "\n".join(lines + _readings_text(doc.get("readings")) + _explain_text(doc.get("explain")))


def _g(v, digits=6):
    return "-" if v is None else f"{v:.{digits}g}"


def _loop_text(name, d, has_x=True):
    """``HB w .., sigma .., x ..`` of one loop's numbers (``d``: ``hb``, ``orbit`` or
    ``simulation``); without ``x`` for a model that names no output ``x``."""
    if not d or d.get("frequency") is None:
        return f"{name} -"
    x = f", x {_g(d.get('amplitude_x'))}" if has_x else ""
    return f"{name} w {_g(d['frequency'])}, sigma {_g(d.get('amplitude_sigma'))}{x}"


def _numbers_text(t):
    rows = [(r["name"], n) for r in t["rows"] for n in r.get("numbers", ())]
    if not rows:
        return []
    sim = any("simulation" in n for _, n in rows)
    shot = any("shooting" in ((n.get("orbit") or {}).get("method") or "") for _, n in rows)
    exact = any("shooting" not in ((n.get("orbit") or {}).get("method") or "shooting") for _, n in rows)
    # an orbit found by shooting (super-twisting, twisting) is no exact orbit: say which it is
    kind = " and ".join(k for k, on in (("exact orbit", exact), ("periodic orbit by shooting", shot)) if on) or "orbit"
    out = [f"  each row's loops (HB at the row's values; {kind}"
           + ("; event-driven simulation from the paper's initial state" if sim else "") + "):"]
    for name, n in rows:
        vals = ", ".join(f"{k}={v}" for k, v in n["values"].items())
        has_x = n.get("defines_x", True)
        line = (f"    {name} {n['model']} ({vals}): {_loop_text('HB', n['hb'], has_x)}; "
                f"{_loop_text('orbit', n['orbit'], has_x)}")
        if "simulation" in n:
            line += (f"; {_loop_text('sim', n['simulation'], has_x)} "
                     f"(vs orbit {_g(n.get('orbit_vs_simulation'), 2)})")
        out.append(line)
    return out


def _explain_text(found):
    out = []
    if found:
        out += ["", "setups that reproduce the refuted simulated cells (dsm explain, simplest first):"]
    for cid, r in (found or {}).items():
        out.append(f"  {cid}: {r['verdict']}")
    return out


def _readings_text(readings):
    out = []
    for param, rows in (readings or {}).items():
        out += ["", f"readings of {param} (printed simulated cells against the exact orbit at each):"]
        for d in rows:
            mark = "  <- supported" if d["supported"] else ""
            out.append(f"  {d['label']}: {param} = {d['value']}, rms deviation {d['rms_percent']:.2f} %, "
                       f"cells reproduced {d['reproduced']}/{d['cells']}{mark}")
    return out
