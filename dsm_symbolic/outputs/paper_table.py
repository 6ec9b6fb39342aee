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


def compute(paper, progress=None):
    """The tables of ``paper`` (an :class:`~dsm_symbolic.outputs.paper.Paper`) as JSON-ready dicts."""
    from ..errors import DsmError

    spec = paper.spec
    if not table_claims(spec):
        raise DsmError(f"{paper.claims}: the claims file has no table claim (kind = \"table\")")
    results = {r.claim.id: r for r in paper.decide(ids=_needed(spec, _cell_ids(spec)), progress=progress)}
    return _tables(paper.tex, paper.claims, spec, lambda col, cid: _cell(col, results[cid]),
                   lambda cid: results[cid].ok)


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
    whether its verdict is the expected one."""
    out = []
    for c in table_claims(spec):
        rows = []
        for r, cells in _layout(c):
            rows.append({"name": r.get("name", f"r{r['row']}"), "model": r.get("model", c.get("model")),
                         "values": dict(r.get("values", {})),
                         "cells": {col.get("name", f"c{col['column']}"): cell(col, cid) for col, cid in cells}})
        out.append({"claim": c["id"], "table": c["table"],
                    "columns": [col.get("name", f"c{col['column']}") for col in c["columns"]], "rows": rows})
    ids = _cell_ids(spec)
    return {"paper": str(tex), "claims_file": str(claims), "tables": out, "cells": len(ids),
            "as_expected": sum(bool(ok(i)) for i in ids)}


def _show(cell):
    v = cell["value"]
    got = "-" if v is None else f"{v:.6g}"
    mark = "" if cell["verdict"] == "VERIFIED" else f" {cell['verdict']}"
    return f"{cell['printed'] or '?'} / {got}{mark}"


def render_text(doc):
    """The tables as text: per cell ``printed / recomputed`` and the verdict where it is not
    VERIFIED; a cell whose verdict is not its expectation is marked ``!``."""
    lines = [f"{doc['paper']}: {len(doc['tables'])} table(s), {doc['cells']} cells, "
             f"{doc['as_expected']} as expected (printed / recomputed)"]
    for t in doc["tables"]:
        lines += ["", f"{t['table']} (claim {t['claim']})"]
        head = ["row"] + t["columns"]
        body = [[r["name"]] + [_show(r["cells"][k]) + ("" if r["cells"][k]["verdict"] == r["cells"][k]["expected"]
                                                      else " !") for k in t["columns"]] for r in t["rows"]]
        widths = [max(len(x[i]) for x in [head] + body) for i in range(len(head))]
        for row in [head] + body:
            lines.append("  ".join(x.ljust(w) for x, w in zip(row, widths)).rstrip())
        for r in t["rows"]:
            for k in t["columns"]:
                cell = r["cells"][k]
                if cell["verdict"] != "VERIFIED":
                    lines.append(f"  {cell['id']}: {cell['verdict']} ({cell['why']})")
    return "\n".join(lines)
