"""The paper's printed table in the ``dsm report`` page: its :class:`TableLayout`, the cells
read from the claims (printed, derived, verdict), the table computed by the numeric layer and
the ``dsm explain`` hypotheses for refuted cells."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .printing import paper_latex
from .report_sides import _badge, _e


@dataclass(frozen=True)
class TableLayout:
    """Where a paper's printed table is among its claims.

    A cell's claim has the id ``<prefix>:<row>:<column>``; ``rows`` and ``columns`` are
    ``(key, title)`` pairs in print order.  The paper's layout comes from its client
    (``table_layout``, :mod:`dsm_symbolic.verdicts.client`)."""

    prefix: str
    title: str
    rows: tuple
    columns: tuple


def _decimal(value):
    """A printed table value as the paper prints it (exact decimal of a rational)."""
    if value is None:
        return ""
    if isinstance(value, str):
        return value
    try:
        r = sp.Rational(value)
    except (TypeError, ValueError):
        return str(value)
    for k in range(0, 13):
        n = r * 10**k
        if n.is_integer:
            s = f"{abs(int(n)):0{k + 1}d}"
            txt = s if k == 0 else s[:-k] + "." + s[-k:]
            return ("-" if r < 0 else "") + txt
    return f"{float(r):.6g}"


def _number(value):
    if value is None or isinstance(value, str):
        return value or ""
    try:
        return f"{float(sp.N(value, 20)):.6g}"
    except (TypeError, ValueError):
        return str(value)


def table_one(entries, layout=None, names=None):
    """The paper's table from its cell claims (``layout``): ``[(row title, {column: cell})]``.

    A cell is ``{"printed", "value", "exact", "verdict", "id"}``; columns without a claim are
    absent.  Returns an empty list without a layout or if the run has no cell claims.
    """
    if layout is None:
        return []
    by_id = {e.id: e for e in entries}
    rows = []
    for sc, title in layout.rows:
        cells = {}
        for col, _ in layout.columns:
            e = by_id.get(f"{layout.prefix}:{sc}:{col}")
            if e is None:
                continue
            exact = e.derived if e.derived is not None and not isinstance(e.derived, str) else None
            cells[col] = {"printed": _decimal(e.paper), "value": _number(exact),
                          "exact": paper_latex(exact, names) if exact is not None else (e.derived_latex or ""),
                          "verdict": e.verdict, "id": e.id, "anchor": e.anchor}
        if cells:
            rows.append((title, cells))
    return rows


def _table_one_html(entries, computed=None, layout=None, table_html=None, explain=None, names=None):
    rows = table_one(entries, layout, names)
    name = layout.title if layout else "Table"
    columns = layout.columns if layout else ()
    out = [f"<h2 id='table-1'>{_e(name)}</h2>"]
    if rows:
        out.append("<p class='meta'>Each cell: the value the paper prints, the value derived here "
                   "(HB columns: the closed-form HB amplitude; Sim. columns: the exact relay orbit), and "
                   "the verdict of the claim behind the cell.</p>")
        head = "".join(f"<th>{_e(t)} printed</th><th>{_e(t)} derived</th><th>verdict</th>" for _, t in columns)
        out.append(f"<div class='wide'><table id='table-one'><thead><tr><th>Scenario</th>{head}</tr></thead><tbody>")
        for title, cells in rows:
            tds = []
            for col, _ in columns:
                c = cells.get(col)
                if c is None:
                    tds.append("<td></td><td></td><td></td>")
                    continue
                # a refuted cell the forensics search covered links to its hypotheses
                why = (f" <a class='meta' href='#explain-{_e(c['id'])}'>setups</a>"
                       if explain and c["verdict"] == "REFUTED" and c["id"] in explain else "")
                tds.append(f"<td class='num'>{_e(c['printed'])}</td>"
                           f"<td class='num' title='{_e(c['exact'])}'>{_e(c['value'])}</td>"
                           f"<td><a href='#{_e(c['anchor'])}'>{_badge(c['verdict'])}</a>{why}</td>")
            out.append(f"<tr><th>{_e(title)}</th>{''.join(tds)}</tr>")
        out.append("</tbody></table></div>")
    else:
        out.append(f"<p class='meta'>The run has no claims for the cells of {_e(name)}.</p>")
    if computed:
        out.append(_computed_table_html(computed, name, table_html))
    return "\n".join(out)


def _explain_html(entries, explain, top=5):
    """For each refuted claim with ``dsm explain`` data: its ranked hypotheses (the first
    ``top``), or that none in the searched space reproduces the printed digits."""
    refuted = [e.id for e in entries if e.verdict == "REFUTED" and e.id in explain]
    if not refuted:
        return ""
    out = ["<h3 id='explain'>Which setups reproduce the refuted printed values</h3>",
           "<p class='meta'>From <code>dsm explain</code>: hypotheses (changes of the stated setup) whose value "
           "rounds to the printed digits, fewest changes first; “also” lists the other printed cells the same "
           "changes reproduce.</p>"]
    for cid in refuted:
        r = explain[cid]
        st = r.get("stated", {}).get("value")
        out.append(f"<h4 id='explain-{_e(cid)}'>{_e(cid)}: printed {_e(r.get('printed'))}"
                   f"{'' if st is None else f', stated setup {st:.6g}'}</h4><p>{_e(r.get('verdict'))}</p>")
        hyps = r.get("hypotheses", [])[:top]
        if hyps:
            rows = "".join(
                f"<tr><td>{i}</td><td class='num'>{h['value']:.6g}</td><td>{_e('; '.join(h['changes']))}</td>"
                f"<td>{_e(', '.join(c for c in h['reproduces'] if c != cid))}</td></tr>"
                for i, h in enumerate(hyps, 1))
            out.append("<table class='explain'><thead><tr><th>#</th><th>value</th><th>changes</th><th>also</th>"
                       f"</tr></thead><tbody>{rows}</tbody></table>")
    return "\n".join(out)


def _table_rows(computed):
    if isinstance(computed, dict):
        for key in ("rows", "table", "scenarios"):
            if isinstance(computed.get(key), list):
                return computed[key]
        if all(isinstance(v, dict) for v in computed.values()):
            return [{"scenario": k, **v} for k, v in computed.items()]
        return []
    if isinstance(computed, list):
        return [r if isinstance(r, dict) else getattr(r, "__dict__", {"value": r}) for r in computed]
    return []


def _flat(d, prefix=""):
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(_flat(v, key + "."))
        else:
            out[key] = v
    return out


def _fmt(v, digits=6):
    if isinstance(v, bool) or v is None:
        return "" if v is None else str(v)
    if isinstance(v, (int, float)):
        return f"{v:.{digits}g}"
    return str(v)


def _computed_table_html(computed, name="Table", table_html=None):
    """The computed table: every column of every row, after the paper's own rendering of it
    (``table_html(computed)``, HTML from the client) when there is one."""
    special = table_html(computed) if table_html is not None else ""
    rows = [_flat(r) for r in _table_rows(computed)]
    if not rows:
        return ""
    cols = []
    for r in rows:
        for k in r:
            if k not in cols:
                cols.append(k)
    head = "".join(f"<th>{_e(c)}</th>" for c in cols)
    body = []
    for r in rows:
        tds = []
        for c in cols:
            v = r.get(c, "")
            if isinstance(v, float):
                tds.append(f"<td class='num'>{v:.6g}</td>")
            elif isinstance(v, (list, tuple)):
                tds.append(f"<td>{_e(', '.join(str(x) for x in v))}</td>")
            else:
                tds.append(f"<td>{_e(v)}</td>")
        body.append("<tr>" + "".join(tds) + "</tr>")
    full = f"<div class='wide'><table id='table-one-computed'><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table></div>"
    if special:
        return special + f"<details><summary>Every column of every computed row</summary>{full}</details>"
    return f"<h3>{_e(name)}, computed by the numeric layer</h3>" + full
