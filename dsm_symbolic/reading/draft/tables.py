"""Table claims: each labelled table's rows and columns matched to models and quantities.

A column is an HB or orbit frequency or amplitude by its header (``$\\omega_p$ HB``,
``$\\hat\\sigma$ orbit``, ``$\\hat x$ Sim.``), or a quantity an earlier claim derives
(``$\\omega_0$``); a row takes its values from its first cell (a number under a header naming
one parameter, or ``$\\mu = 0.01$``, ``$\\tau = \\SI{0.01}{s}$`` in the cell) and its model from
a word of the cell (``SMC``, ``STA``) when there are several.
"""

from __future__ import annotations

import re

import sympy as sp

from ..latex.convert import parse_chain
from ...verdicts.lint import reader as R
from .common import Claim, _amplitude_bases, _is_amplitude_name

_LABEL = re.compile(r"\\label\s*\{([^{}]*)\}")
_SI = re.compile(r"\\(?:SI|qty)\s*\{([^{}]*)\}\s*\{\s*(?:s|\\second)\s*\}")


def match_tables(sc, models, out):
    for label in sorted(sc.doc.labels):
        try:
            _table(sc, models, out, label)
        except (ArithmeticError, TypeError, ValueError, AttributeError, NotImplementedError) as exc:
            out.notes.append((0, f"table {label}", f"the draft could not read it ({type(exc).__name__})"))


def _table(sc, models, out, label):
    """The table claim(s) of one labelled table, or notes why there are none."""
    env = sc.doc._label_env.get(label)
    if env is None or sc.doc._envs[env].name not in ("table", "table*", "tabular", "tabular*", "tabularx"):
        return
    try:
        rows = sc.doc.table(label)
    except Exception:  # not a table the reader takes: nothing to draft
        return
    if len(rows) < 2:
        return
    line = sc.line_of(sc.doc.labels[label])
    if not models:
        out.notes.append((line, f"table {label}", "no model was drafted for the paper, so no row can be given "
                          "one (write the models in [models], then the table claim)"))
        return
    cols, skipped = _columns(sc, rows[0], out)
    by_model = _column_models(sc, cols, out) if len(models) > 1 else None
    _same_quantity(cols, skipped, rows[0], by_model or {})
    if not cols:
        out.notes.append((line, f"table {label}", "no column is a quantity the draft knows"))
        return
    if by_model and all(c["column"] in by_model for c in cols):
        models = [m for m in models if m.name in set(by_model.values())][:1]  # the columns name the models
    table_rows, why_rows = _rows(sc, rows, models, out, line)
    stated = _caption_values(sc, label)
    for r in table_rows:
        for n, v in stated.items():
            r["values"].setdefault(n, v)
    if stated:
        why_rows += "; the caption's values (" + ", ".join(f"{n} = {v}" for n, v in stated.items()) + ")"
    if not table_rows:
        out.notes.append((line, f"table {label}", "no row could be given a model and its values"))
        return
    limits = _limit_models(sc, models)
    hb = [c for c in cols if c["quantity"].startswith("hb_")]
    if limits and hb and any(r.get("model") in limits or (len(models) == 1 and models[0].name in limits)
                             for r in table_rows):
        keep = [r for r in table_rows if r.get("model", models[0].name) not in limits]
        lim_rows = [r for r in table_rows if r not in keep]
        other = [c for c in cols if c not in hb]
        for r in lim_rows:
            out.notes.append((line, f"table {label}, row {r['row']}: HB columns",
                              f"the paper states model {r.get('model')}'s HB amplitude as a limit (line "
                              f"{limits[r.get('model', models[0].name)]}), so its HB cells may be limit values"))
        if other and lim_rows:
            out.add(Claim(f"table-{label}-{'-'.join(sorted(limits))}".replace(":", "-"), "table", None,
                          "the columns that are no HB values, for the rows whose HB values may be limits",
                          {"table": label, "rows": lim_rows, "columns": other}, line))
        table_rows = keep
        if not table_rows:
            return
    groups = [(None, cols)] if not by_model or not all(c["column"] in by_model for c in cols) else \
        [(n, [c for c in cols if by_model[c["column"]] == n]) for n in dict.fromkeys(by_model[c["column"]] for c in cols)]
    for name, group in groups:
        keys = {"table": label, "rows": table_rows, "columns": group}
        if name is not None or len(models) == 1:
            keys["model"] = name or models[0].name
        why = "columns by their headers (" + ", ".join(f"{c['name']}: {c['quantity']}" for c in group) + "); " + why_rows
        if name is not None:
            why += f"; model {name} by the quantities its claims derive"
        out.add(Claim(f"table-{label}".replace(":", "-") + (f"-{name}" if name and len(groups) > 1 else ""),
                      "table", None, why, keys, line))
    for j, h in skipped:
        out.notes.append((line, f"table {label}, column {j}: {h}", "not a quantity the draft knows"))


def _caption_values(sc, label):
    """``\\caption{..., $K = 1$, $b = 0.001$.}``: the values a table's caption states."""
    env = sc.doc._envs[sc.doc._label_env[label]]
    text = sc.doc.clean[env.start:env.stop]
    m = re.search(r"\\caption\s*\{", text)
    if not m:
        return {}
    out = {}
    for mm in re.finditer(r"\$([^$]*)\$", text[m.end():m.end() + 400]):
        try:
            ch = parse_chain(_SI.sub(lambda q: q.group(1), mm.group(1)), symbols=R._PlainNames())
        except Exception:
            continue
        if ch.relations == ["="] and isinstance(ch.parts[0], sp.Symbol) and isinstance(ch.parts[1], sp.Expr) \
                and ch.parts[1].is_Rational:
            out[str(ch.parts[0])] = _exact(ch.parts[1])
    return out


def _limit_models(sc, models):
    """Models whose HB amplitude the paper states as a limit (``\\lim ... \\hat\\sigma_D = ...``):
    name -> line."""
    out = {}
    for it in sc.paper.items:
        if it.chain is None or "\\lim" not in it.latex:
            continue
        p = it.chain.parts[0]
        names = {str(x) for x in p.free_symbols} if isinstance(p, sp.Basic) else set()
        for m in models:
            if m.suffix and any("hat" in n and n.endswith("_" + m.suffix) for n in names):
                out.setdefault(m.name, it.line)
    return out


def _columns(sc, header, out):
    cols, skipped = [], []
    for j, h in enumerate(header[1:], 2):
        text = h.replace("\\textbf", "")
        sym = _header_symbol(text)
        amp = "\\hat" in text or bool(sym and (_is_amplitude_name(sc, sym) or sym in _amplitude_bases(sc)))
        freq = bool(re.search(r"\\(?:[oO]mega|varpi)(?![A-Za-z])", text))
        x = bool(re.search(r"\\hat\s*\{?\s*x", text))
        where = "hb" if re.search(r"\bHB\b", text) else (
            "orbit" if re.search(r"orbit|Sim|simulation|exact", text, re.I) else None)
        if where and (amp or freq) and not (amp and freq):
            q = f"{where}_{'amplitude' if amp else 'frequency'}"
            col = {"column": j, "name": f"{'x' if x else ('sigma' if amp else 'omega')}-{where}", "quantity": q}
            if amp:
                col["output"] = "x" if x else "sigma"
            if sym:
                col["symbol"] = sym
            cols.append(col)
            continue
        name = _symbol_in(text)
        if name and name in out.defined:
            cols.append({"column": j, "name": name, "quantity": "exact", "exact": text.strip().strip("$")})
            continue
        skipped.append((j, h))
    names = [c["name"] for c in cols]
    for c in cols:
        if names.count(c["name"]) > 1:
            c["name"] = f"{c['name']}-{c['column']}"
    return cols, skipped


def _column_models(sc, cols, out):
    """column -> model name, for the columns whose symbol a drafted claim derives for one model
    (``$\\omega^\\star$ HB`` after ``\\omega^\\star = ...`` of the relay, ``$A_h$ orbit`` after the
    hysteresis loop's ``A_h = ...``)."""
    owner = {}
    for c in out.claims:
        if c.kind in ("hb_frequency", "hb_amplitude") and "model" in c.keys:
            for n in (c.keys.get("define"), c.keys.get("variable"), c.id.partition("-")[2]):
                if n:
                    owner.setdefault(n, set()).add(c.keys["model"])
    return {c["column"]: next(iter(owner[c["symbol"]])) for c in cols
            if c.get("symbol") in owner and len(owner[c["symbol"]]) == 1}


def _same_quantity(cols, skipped, header, by_model):
    """Two columns of one quantity of one loop: which is which is not read, so neither is kept."""
    same = [(c["quantity"], c.get("output"), by_model.get(c["column"])) for c in cols]
    for c in [c for c, k in zip(cols, same) if c["quantity"] != "exact" and same.count(k) > 1]:
        cols.remove(c)
        skipped.append((c["column"], header[c["column"] - 1] + " (another column has the same quantity)"))
    for c in cols:
        c.pop("symbol", None)


def _header_symbol(text):
    """The one name of a header's math (``$\\omega^\\star$ HB``: ``omegastar``), or None."""
    found = re.findall(r"\$([^$]*)\$", text)
    return _symbol_in(f"${found[0]}$") if len(found) == 1 else None


def _symbol_in(text):
    m = re.fullmatch(r"\s*\$([^$]*)\$\s*", text)
    if not m:
        return None
    try:
        ch = parse_chain(m.group(1), symbols=R._PlainNames())
    except Exception:
        return None
    p = ch.parts[0]
    return str(p) if not ch.relations and isinstance(p, sp.Symbol) else None


def _rows(sc, rows, models, out, line):
    head = _symbol_in(rows[0][0]) if rows[0] else None
    table_rows, why = [], []
    for k, cells in enumerate(rows[1:], 2):
        first = cells[0] if cells else ""
        values = _row_values(head, first)
        if values is None:
            out.notes.append((line, f"row {k}: {first}", "its parameter values are not read"))
            continue
        excluded = [n for n, v in values.items() if not sc.admits(n, sp.Rational(v))]
        if excluded:  # h = 0 where the paper states h > 0: the row of another switch (the ideal relay)
            n = excluded[0]
            out.notes.append((line, f"row {k}: {first}", f"{n} = {values[n]}, which the paper's condition on {n} "
                              f"({sc.assume[n]}) excludes: a row of another loop?"))
            continue
        row = {"row": k, "name": "r%d" % k, "values": values}
        if len(models) > 1:
            m = _row_model(first, models, _names_in_cells(rows))
            if m is None:
                out.notes.append((line, f"row {k}: {first}", "no model's name matches the row"))
                continue
            row["model"] = m.name
        row["name"] = "-".join([row.get("model", "")] + [f"{n}={v}" for n, v in values.items()]).strip("-")
        table_rows.append(row)
    if head:
        why.append(f"rows by the parameter {head} of the first column")
    else:
        why.append("rows by the values and names in their first cells")
    return table_rows, "; ".join(why)


def _row_values(head, cell):
    if head:
        try:
            ch = parse_chain(cell.strip().strip("$"), symbols=R._PlainNames())
        except Exception:
            return None
        p = ch.parts[0]
        return {head: _exact(p)} if not ch.relations and isinstance(p, sp.Expr) and p.is_Rational else None
    out = {}
    for m in re.finditer(r"\$([^$]*)\$", cell):
        text = _SI.sub(lambda mm: mm.group(1), m.group(1))
        try:
            ch = parse_chain(text, symbols=R._PlainNames())
        except Exception:
            return None
        if ch.relations == ["="] and isinstance(ch.parts[0], sp.Symbol) and ch.parts[1].is_Rational:
            out[str(ch.parts[0])] = _exact(ch.parts[1])
    return out or None


def _row_model(cell, models, named=frozenset()):
    """The model a row names by a word (``SMC``, ``DSM``); without one, the paper's one loop
    (a loop the draft derived, such as the switch without actuator, does not count), and of
    several the one whose switch has no parameter beyond its amplitude that the table leaves
    unnamed (``named``: the names in its cells; a dead zone it never names is not its switch)."""
    words = {w.lower() for w in re.findall(r"[A-Za-z][A-Za-z-]*", re.sub(r"\$[^$]*\$", " ", cell))}
    hits = [m for m in models if words & set(m.keywords)]
    if not hits and not words:
        hits = [m for m in models if not m.name.endswith("_no_actuator")]
        told = [m for m in hits if _switch_names(m) <= named]
        hits = told if told else hits
    return hits[0] if len(hits) == 1 else None


def _switch_names(m):
    """The names of a model's switch parameters but its amplitude."""
    return {str(x) for k, v in m.nonlin.items() if k not in ("kind", "amplitude")
            for x in getattr(v, "free_symbols", ()) or ([sp.Symbol(v)] if isinstance(v, str) else ())}


def _names_in_cells(rows):
    """The names of the math in a table's cells."""
    out = set()
    for cell in (c for r in rows for c in r):
        for m in re.finditer(r"\$([^$]*)\$", cell):
            try:
                ch = parse_chain(m.group(1), symbols=R._PlainNames())
            except Exception:
                continue
            out |= {str(x) for p in ch.parts if isinstance(p, sp.Basic) for x in p.free_symbols}
    return out


def _exact(q):
    q = sp.Rational(q)
    return str(q.p) if q.q == 1 else f"{q.p}/{q.q}"
