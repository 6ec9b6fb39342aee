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
    from . import paper_figures as PF
    from .figures import write_all

    try:
        reg, notes = PF.figures(paper, points=points)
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


def tables_html(doc):
    """The recomputed tables (the JSON of :func:`.paper_table.from_entries`) as HTML: per cell
    the printed number, the recomputed value (its exact form as the title), the verdict and
    the method."""
    out = ["<h2 id='tables'>Tables, recomputed</h2>",
           f"<p class='meta'>{len(doc['tables'])} table(s), {doc['cells']} cells, {doc['as_expected']} as "
           "expected (as <code>dsm table</code> gives them). Each cell: printed / recomputed, the verdict "
           "and the method.</p>"]
    for t in doc["tables"]:
        head = "".join(f"<th>{_e(c)}</th>" for c in t["columns"])
        out.append(f"<h3 id='table-{_e(t['claim'])}'>{_e(t['table'])} (claim <code>{_e(t['claim'])}</code>)</h3>"
                   f"<div class='wide'><table class='recomputed'><thead><tr><th>row</th>{head}</tr></thead><tbody>")
        for r in t["rows"]:
            tds = []
            for k in t["columns"]:
                c = r["cells"][k]
                tds.append(f"<td class='num' title='{_e(c['exact'] or '')}'>{_e(c['printed'] or '?')} / "
                           f"{_e(_show(c))} {_badge(c['verdict'])}<br><span class='meta'>{_e(c['method'])}"
                           "</span></td>")
            out.append(f"<tr><th>{_e(r['name'])}</th>{''.join(tds)}</tr>")
        out.append("</tbody></table></div>")
    return "\n".join(out)


def tables_markdown(doc):
    """The recomputed tables as Markdown (as :func:`tables_html`)."""
    lines = ["## Tables, recomputed", "",
             f"{len(doc['tables'])} table(s), {doc['cells']} cells, {doc['as_expected']} as expected "
             "(printed / recomputed, verdict).", ""]
    for t in doc["tables"]:
        lines += [f"### {t['table']} (claim `{t['claim']}`)", "", "| row | " + " | ".join(t["columns"]) + " |",
                  "|---" * (1 + len(t["columns"])) + "|"]
        for r in t["rows"]:
            cells = [r["cells"][k] for k in t["columns"]]
            lines.append(f"| {r['name']} | " + " | ".join(
                f"{c['printed'] or '?'} / {_show(c)} {c['verdict']}" for c in cells) + " |")
        lines.append("")
    return "\n".join(lines)
