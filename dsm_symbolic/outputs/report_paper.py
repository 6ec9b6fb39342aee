"""The figures and the recomputed tables of a claims-file paper in its report
(``dsm check PAPER --report FILE.html``).

The figures are those ``dsm figures PAPER`` draws (:mod:`.paper_figures` for the data,
:mod:`.loop_figures` for the drawing), written beside the report and embedded in it, each with
its caption and a summary of the numbers it plots; what a model has not (no periodic orbit, no
parameter to sweep) is said in the page.  The tables are those of ``dsm table PAPER``
(:mod:`.paper_table`), built from the run's own verdicts: nothing is decided twice.
"""

from __future__ import annotations

from .report_sides import _badge, _e

#: a list of numbers longer than this is summarised (count and range), not printed whole
LONG = 8


def report_figures(paper, out_dir, *, points=25, progress=None):
    """``(manifest, notes)``: the figures of ``paper`` (an :class:`~dsm_symbolic.outputs.paper.Paper`
    without a client) drawn into ``out_dir`` as :func:`.figures.write_all` writes them, and what
    a model has not.  A claims file without models gives no figure and says so."""
    from ..errors import DsmError
    from .declared_figures import figures_of
    from .figures import write_all

    try:
        reg, notes = figures_of(paper, points=points)
    except DsmError as exc:
        return [], [f"no figures: {str(exc).splitlines()[0]}"]
    manifest = write_all(out_dir, figures=reg, formats=("png", "svg"), progress=progress) if reg else []
    return manifest, notes


# --------------------------------------------------------------------------- the numbers


def _scalar(v):
    if isinstance(v, float):
        return f"{v:.6g}"
    return "" if v is None else str(v)


def _is_rows(v):
    return isinstance(v, list) and v and all(isinstance(x, dict) for x in v)


def _is_long(v):
    return isinstance(v, list) and len(v) > LONG and all(isinstance(x, (int, float)) or x is None for x in v)


def _range(v):
    nums = [x for x in v if isinstance(x, (int, float))]
    return f"{len(v)} values" + (f" from {min(nums):.6g} to {max(nums):.6g}" if nums else "")


def _rows_html(rows):
    cols = list(dict.fromkeys(k for r in rows for k in r if not isinstance(r[k], (dict, list))))
    long_cols = list(dict.fromkeys(k for r in rows for k in r if _is_long(r[k])))
    head = "".join(f"<th>{_e(c)}</th>" for c in cols + long_cols)
    body = "".join("<tr>" + "".join(f"<td class='num'>{_e(_scalar(r.get(c)))}</td>" for c in cols)
                   + "".join(f"<td>{_e(_range(r[c]) if c in r else '')}</td>" for c in long_cols) + "</tr>"
                   for r in rows)
    return f"<div class='wide'><table class='numbers'><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table></div>"


def _kinds(numbers):
    """``(key, kind, value)`` of a dict of plotted numbers: ``"rows"`` (a list of dicts),
    ``"dict"``, or ``"text"`` with the value as text (a long list as its count and range)."""
    for k, v in numbers.items():
        if _is_rows(v):
            yield k, "rows", v
        elif isinstance(v, dict):
            yield k, "dict", v
        elif _is_long(v):
            yield k, "text", _range(v)
        elif isinstance(v, list):
            yield k, "text", ", ".join(_scalar(x) for x in v) or "none"
        else:
            yield k, "text", _scalar(v) or "none"


def numbers_html(numbers):
    """The numbers a figure plots, as HTML: scalars as they are, rows (a list of dicts) as a
    table, a long list of numbers as its count and range (the whole of it is in figures.json)."""
    if not isinstance(numbers, dict):
        return f"<p>{_e(_scalar(numbers))}</p>"
    items, blocks = [], []
    for k, kind, v in _kinds(numbers):
        if kind == "rows":
            blocks.append(f"<p><strong>{_e(k)}</strong></p>{_rows_html(v)}")
        elif kind == "dict":
            blocks.append(f"<p><strong>{_e(k)}</strong></p>{numbers_html(v)}")
        else:
            items.append(f"<li>{_e(k)}: {_e(v)}</li>")
    return (f"<ul>{''.join(items)}</ul>" if items else "") + "".join(blocks)


def numbers_markdown(numbers, depth=0):
    """The numbers a figure plots as Markdown lines (as :func:`numbers_html`)."""
    if not isinstance(numbers, dict):
        return [_scalar(numbers)]
    pad = "  " * depth
    out = []
    for k, kind, v in _kinds(numbers):
        if kind == "rows":
            cols = list(dict.fromkeys(c for r in v for c in r if not isinstance(r[c], (dict, list))))
            out += [f"{pad}- {k}:", "", "| " + " | ".join(cols) + " |", "|---" * len(cols) + "|"]
            out += ["| " + " | ".join(_scalar(r.get(c)) for c in cols) + " |" for r in v]
            out.append("")
        elif kind == "dict":
            out += [f"{pad}- {k}:"] + numbers_markdown(v, depth + 1)
        else:
            out.append(f"{pad}- {k}: {v}")
    return out


# --------------------------------------------------------------------------- the tables


def _show(cell):
    v = cell["value"]
    return "-" if v is None else f"{v:.6g}"


def _claims_words(t):
    ids = t.get("claims") or [t["claim"]]
    return ("claim " if len(ids) == 1 else "claims ") + ", ".join(f"<code>{_e(i)}</code>" for i in ids)


def _cell_html(c):
    if c is None:
        return "<td></td>"
    dev = "" if c.get("deviation_percent") is None else f" ({c['deviation_percent']:+.2f} %)"
    return (f"<td class='num' title='{_e(c['exact'] or '')}'>{_e(c['printed'] or '?')} / "
            f"{_e(_show(c))}{_e(dev)} {_badge(c['verdict'])}<br><span class='meta'>{_e(c['method'])}</span></td>")


def tables_html(doc):
    """The recomputed tables (the JSON of :func:`.paper_table.from_entries`) as HTML: per cell
    the printed number, the recomputed value (its exact form as the title), the deviation, the
    verdict and the method; below each table what its rows' loops do and the readings of an
    ambiguous parameter (:func:`.paper_table.with_numbers`), when the document holds them."""
    out = ["<h2 id='tables'>Tables, recomputed</h2>",
           f"<p class='meta'>{len(doc['tables'])} table(s), {doc['cells']} cells, {doc['as_expected']} as "
           "expected (as <code>dsm table</code> gives them). Each cell: printed / recomputed (the deviation "
           "of the printed value), the verdict and the method.</p>"]
    for t in doc["tables"]:
        head = "".join(f"<th>{_e(c)}</th>" for c in t["columns"])
        out.append(f"<h3 id='table-{_e(t['claim'])}'>{_e(t['table'])} ({_claims_words(t)})</h3>"
                   f"<div class='wide'><table class='recomputed'><thead><tr><th>row</th>{head}</tr></thead><tbody>")
        for r in t["rows"]:
            tds = "".join(_cell_html(r["cells"].get(k)) for k in t["columns"])
            out.append(f"<tr><th>{_e(r['name'])}</th>{tds}</tr>")
        out.append("</tbody></table></div>")
        out.append(_numbers_html(t))
    out.append(_readings_html(doc.get("readings")))
    return "\n".join(x for x in out if x)


_LOOPS = (("hb", "HB"), ("orbit", "exact orbit"), ("simulation", "simulation"))


def _loop_rows(t):
    return [(r["name"], n) for r in t["rows"] for n in r.get("numbers", ())]


def _numbers_html(t):
    rows = _loop_rows(t)
    if not rows:
        return ""
    head = "".join(f"<th>{w} ω</th><th>{w} σ̂</th><th>{w} x̂</th>" for _, w in _LOOPS)
    body = []
    for name, n in rows:
        vals = ", ".join(f"{k} = {v}" for k, v in n["values"].items())
        tds = "".join(f"<td class='num'>{_e(_show_value((n.get(k) or {}).get(q)))}</td>"
                      for k, _ in _LOOPS for q in ("frequency", "amplitude_sigma", "amplitude_x"))
        diff = n.get("orbit_vs_simulation")
        body.append(f"<tr><th>{_e(name)}</th><td>{_e(n['model'])} ({_e(vals)})</td>{tds}"
                    f"<td class='num'>{_e('' if diff is None else f'{diff:.1e}')}</td></tr>")
    return ("<p class='meta'>Each row's loops: the harmonic balance at the row's values (numeric), the exact "
            "periodic orbit, and an event-driven simulation from the paper's initial state (where the claims "
            "file gives one) with its largest relative difference from the orbit.</p>"
            f"<div class='wide'><table class='table-loops'><thead><tr><th>row</th><th>model</th>{head}"
            f"<th>sim vs orbit</th></tr></thead><tbody>{''.join(body)}</tbody></table></div>")


def _show_value(v):
    return "" if v is None else f"{v:.6g}"


def _readings_html(readings):
    out = []
    for param, rows in (readings or {}).items():
        body = "".join(f"<tr><td>{_e(d['label'])}{' (supported)' if d['supported'] else ''}</td>"
                       f"<td class='num'>{_e(d['value'])}</td><td class='num'>{d['rms_percent']:.2f}</td>"
                       f"<td class='num'>{d['max_abs_percent']:.2f}</td>"
                       f"<td class='num'>{d['reproduced']}/{d['cells']}</td></tr>" for d in rows)
        out.append(f"<h4>Readings of {_e(param)}</h4><p class='meta'>The printed simulated cells against the "
                   f"exact orbit at each reading of {_e(param)} the claims file gives.</p>"
                   "<table class='readings'><thead><tr><th>reading</th><th>value</th><th>rms deviation %</th>"
                   f"<th>max deviation %</th><th>cells reproduced</th></tr></thead><tbody>{body}</tbody></table>")
    return "\n".join(out)


def tables_markdown(doc):
    """The recomputed tables as Markdown (as :func:`tables_html`)."""
    lines = ["## Tables, recomputed", "",
             f"{len(doc['tables'])} table(s), {doc['cells']} cells, {doc['as_expected']} as expected "
             "(printed / recomputed, verdict).", ""]
    for t in doc["tables"]:
        ids = ", ".join(f"`{i}`" for i in t.get("claims") or [t["claim"]])
        lines += [f"### {t['table']} (claim{'s' if len(t.get('claims') or ()) > 1 else ''} {ids})", "",
                  "| row | " + " | ".join(t["columns"]) + " |", "|---" * (1 + len(t["columns"])) + "|"]
        for r in t["rows"]:
            cells = [r["cells"].get(k) for k in t["columns"]]
            lines.append(f"| {r['name']} | " + " | ".join(
                "" if c is None else f"{c['printed'] or '?'} / {_show(c)} {c['verdict']}" for c in cells) + " |")
        lines.append("")
        for name, n in _loop_rows(t):
            parts = [f"{w} ω {_show_value((n.get(k) or {}).get('frequency'))}, σ̂ "
                     f"{_show_value((n.get(k) or {}).get('amplitude_sigma'))}" for k, w in _LOOPS if n.get(k)]
            lines.append(f"- {name}, {n['model']}: " + "; ".join(parts))
        lines.append("")
    for param, rows in (doc.get("readings") or {}).items():
        lines += [f"Readings of {param}: " + "; ".join(
            f"{d['label']} ({d['value']}): rms {d['rms_percent']:.2f} %, {d['reproduced']}/{d['cells']}"
            + (" (supported)" if d["supported"] else "") for d in rows), ""]
    return "\n".join(lines)
