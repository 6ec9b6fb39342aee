"""``dsm report``: one static HTML page (and a Markdown twin) of a run.

The page needs no network: math is MathML (rendered by the browser itself), the figures are
embedded as ``data:`` URIs, styles and the small filter script are inline.  It holds

* the verdict table, filterable by verdict (and "differs from expected");
* the errata with their corrected forms;
* for every claim: the paper's expression and the derived one side by side, the method, the
  certificate, counterexamples, the corrected form, the claims it rests on;
* the paper's table (its client's :class:`TableLayout`) with every column: the printed values, the
  derived values and the verdict of each cell (plus the computed table when available);
* the figures.

A self-check script at the end of the page writes what it found (MathML elements and their
sizes, decoded images, script errors) into ``#dsm-selfcheck``; the browser test reads it.
"""

from __future__ import annotations

import base64
import html
import json
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from .mathml import expr_to_mathml, tex_to_mathml
from .printing import paper_latex
from .source import totals_of

VERDICTS = ("VERIFIED", "REFUTED", "ERRATUM", "UNDECIDED", "NOT-CHECKABLE")

#: print-safe badge colours (with a distinct border style per verdict for grey print)
_CSS = """
:root { --fg:#111; --muted:#555; --line:#ccc; }
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: var(--fg);
       max-width: 72rem; margin: 1.5rem auto; padding: 0 1rem; line-height: 1.45; }
h1 { font-size: 1.5rem; } h2 { font-size: 1.25rem; border-bottom: 1px solid var(--line); padding-bottom: .2rem; }
h3 { font-size: 1.05rem; margin-bottom: .3rem; }
table { border-collapse: collapse; width: 100%; font-size: .9rem; }
table.cx { width: auto; }
.wide { overflow-x: auto; max-width: 100%; }
.wide table { width: auto; min-width: 100%; }
th, td { border: 1px solid var(--line); padding: .25rem .45rem; text-align: left; vertical-align: top; }
td.num { white-space: nowrap; }
th { background: #f3f3f3; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.badge { color: #111; display: inline-block; padding: 0 .4rem; border-radius: .25rem; font-size: .8rem;
         font-weight: 600; letter-spacing: .02em; white-space: nowrap; }
.v-VERIFIED { background: #e6f2e6; border: 1px solid #2b6a2b; }
.v-REFUTED { background: #f7e0e0; border: 2px solid #8a1c1c; }
.v-ERRATUM { background: #fbefd9; border: 2px dashed #8a5a00; }
.v-UNDECIDED { background: #ececec; border: 2px dotted #444; }
.v-NOT-CHECKABLE { background: #fff; border: 1px solid #888; }
.mismatch { outline: 2px solid #8a1c1c; }
.sides { display: grid; grid-template-columns: 1fr 1fr; gap: .8rem; }
.side { border: 1px solid var(--line); padding: .4rem .6rem; overflow-x: auto; }
.side h4 { margin: 0 0 .3rem 0; font-size: .8rem; color: var(--muted); text-transform: uppercase; }
.claim { border-top: 1px solid var(--line); padding: .6rem 0 .8rem 0; }
.meta { color: var(--muted); font-size: .85rem; }
pre { background: #f7f7f7; padding: .4rem; overflow-x: auto; font-size: .8rem; }
code { font-size: .85rem; }
details summary { cursor: pointer; color: var(--muted); }
figure { margin: 1rem 0; } figure img { max-width: 100%; height: auto; border: 1px solid var(--line); }
figcaption { font-size: .85rem; color: var(--muted); }
.filters label { margin-right: .8rem; white-space: nowrap; }
.hidden { display: none; }
math[display="block"] { overflow-x: auto; overflow-y: hidden; }
@media print { .filters { display: none; } }
"""

_FILTER_JS = """
(function () {
  function apply() {
    var boxes = document.querySelectorAll('.filters input[data-verdict]');
    var on = {};
    boxes.forEach(function (b) { on[b.getAttribute('data-verdict')] = b.checked; });
    var mm = document.getElementById('only-mismatch');
    var onlyMismatch = mm && mm.checked;
    var shown = 0;
    document.querySelectorAll('[data-claim-verdict]').forEach(function (el) {
      var v = el.getAttribute('data-claim-verdict');
      var ok = on[v] !== false && (!onlyMismatch || el.getAttribute('data-mismatch') === '1');
      el.classList.toggle('hidden', !ok);
      if (ok && el.tagName === 'TR') { shown += 1; }
    });
    var c = document.getElementById('shown-count');
    if (c) { c.textContent = String(shown); }
  }
  document.querySelectorAll('.filters input').forEach(function (b) { b.addEventListener('change', apply); });
  apply();
})();
"""

_SELFCHECK_JS = """
(function () {
  var errors = [];
  window.addEventListener('error', function (e) { errors.push(String(e.message || e)); });
  function check() {
    var maths = Array.prototype.slice.call(document.getElementsByTagName('math'));
    var sized = maths.filter(function (m) {
      var r = m.getBoundingClientRect(); return r.width > 0 && r.height > 0; }).length;
    var mrow = document.getElementsByTagName('mrow').length + document.getElementsByTagName('mi').length;
    var isMathML = maths.length > 0 && maths[0].namespaceURI === 'http://www.w3.org/1998/Math/MathML';
    var imgs = Array.prototype.slice.call(document.images);
    var decoded = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
    var out = { math: maths.length, math_sized: sized, math_nodes: mrow, mathml_namespace: isMathML,
                images: imgs.length, images_decoded: decoded, errors: errors };
    var el = document.getElementById('dsm-selfcheck');
    el.setAttribute('data-status', JSON.stringify(out));
    el.textContent = 'Self-check: ' + maths.length + ' formulas (' + sized + ' rendered), ' +
        decoded + '/' + imgs.length + ' figures decoded' + (errors.length ? ', script errors: ' + errors.join('; ') : '') + '.';
  }
  if (document.readyState === 'complete') { check(); } else { window.addEventListener('load', check); }
})();
"""


def _e(text):
    return html.escape("" if text is None else str(text), quote=True)


def _badge(v):
    return f'<span class="badge v-{_e(v)}">{_e(v)}</span>'


def _math_or_source(mathml, tex):
    if mathml:
        return mathml
    if tex:
        return f"<code>{_e(tex)}</code>"
    return '<span class="meta">no display (a prose or derived claim)</span>'


def _paper_side(e):
    """MathML of the paper's side: its own LaTeX as printed, else the parsed SymPy object."""
    if e.paper_latex:
        m = tex_to_mathml(e.paper_latex)
        if m:
            return m, e.paper_latex
    if e.paper is not None:
        m = expr_to_mathml(e.paper)
        if m:
            return m, None
    return None, e.paper_latex


def _derived_side(e):
    if e.derived is not None and not isinstance(e.derived, str):
        m = expr_to_mathml(e.derived)
        if m:
            return m, None
    if e.derived_latex:
        return tex_to_mathml(e.derived_latex), e.derived_latex
    if isinstance(e.derived, str):
        return None, e.derived
    return None, None


def _corrected_side(e):
    if e.corrected is not None:
        return expr_to_mathml(e.corrected), None
    if e.corrected_latex:
        return tex_to_mathml(e.corrected_latex), e.corrected_latex
    return None, None


def _inline_math(tex):
    return tex_to_mathml(tex, display="inline") or f"<code>{_e(tex)}</code>"


def _json_block(obj):
    return "<pre>" + _e(json.dumps(obj, indent=2, sort_keys=True, default=str)) + "</pre>"


# --------------------------------------------------------------------------- the paper's table


@dataclass(frozen=True)
class TableLayout:
    """Where a paper's printed table is among its claims.

    A cell's claim has the id ``<prefix>:<row>:<column>``; ``rows`` and ``columns`` are
    ``(key, title)`` pairs in print order.  The paper's layout comes from its client
    (``table_layout``, :mod:`dsm_symbolic.client`)."""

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


def table_one(entries, layout=None):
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
                          "exact": paper_latex(exact) if exact is not None else (e.derived_latex or ""),
                          "verdict": e.verdict, "id": e.id, "anchor": e.anchor}
        if cells:
            rows.append((title, cells))
    return rows


def _table_one_html(entries, computed=None, layout=None, table_html=None):
    rows = table_one(entries, layout)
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
                tds.append(f"<td class='num'>{_e(c['printed'])}</td>"
                           f"<td class='num' title='{_e(c['exact'])}'>{_e(c['value'])}</td>"
                           f"<td><a href='#{_e(c['anchor'])}'>{_badge(c['verdict'])}</a></td>")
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


# --------------------------------------------------------------------------- figures


def _figures_html(figures):
    if not figures:
        return "<h2 id='figures'>Figures</h2><p class='meta'>No figures were found.</p>"
    out = ["<h2 id='figures'>Figures</h2>"]
    for f in figures:
        png = Path(f["png"])
        data = base64.b64encode(png.read_bytes()).decode("ascii")
        links = ""
        if f.get("svg_rel"):
            links = f" <a href='{_e(f['svg_rel'])}'>SVG</a>"
        out.append(f"<figure id='{_e(f['id'])}'><img alt='{_e(f['title'])}' src='data:image/png;base64,{data}'>"
                   f"<figcaption><strong>{_e(f['id'])}</strong>: {_e(f['caption'])}{links}</figcaption></figure>")
    return "\n".join(out)


# --------------------------------------------------------------------------- the page


def _claim_html(e, by_id):
    mm = "0" if e.ok else "1"
    parts = [f"<section class='claim{' mismatch' if not e.ok else ''}' id='{_e(e.anchor)}' "
             f"data-claim-verdict='{_e(e.verdict)}' data-mismatch='{mm}'>"]
    label = f" <code>\\label{{{_e(e.label)}}}</code>" if e.label else ""
    parts.append(f"<h3>{_badge(e.verdict)} <code>{_e(e.id)}</code>{label}</h3>")
    parts.append(f"<div class='meta'>Section {_e(e.section)}, {_e(e.where)} · {_e(e.kind)}</div>")
    parts.append(f"<p>{_e(e.statement)}</p>")
    pm, ptex = _paper_side(e)
    if isinstance(e.derived, sp.logic.boolalg.BooleanAtom):
        derived_html = (f"<span class='meta'>the derived statement evaluates to "
                        f"<strong>{str(e.derived).lower()}</strong></span>")
    else:
        dm, dtex = _derived_side(e)
        derived_html = _math_or_source(dm, dtex)
    parts.append("<div class='sides'>"
                 f"<div class='side paper'><h4>Paper</h4>{_math_or_source(pm, ptex)}</div>"
                 f"<div class='side derived'><h4>Derived</h4>{derived_html}</div></div>")
    exp = "" if e.ok else " <strong>differs from the expected verdict</strong>"
    parts.append(f"<p><strong>Verdict</strong> {_badge(e.verdict)}; expected {_badge(e.expected)} "
                 f"({_e(e.expected_reason)}){exp}.</p>")
    parts.append(f"<p><strong>Method</strong>: {_e(e.method)}</p>")
    if e.why:
        parts.append(f"<p><strong>Why</strong>: {_e(e.why)}</p>")
    if e.note:
        parts.append(f"<p><strong>Note</strong>: {_e(e.note)}</p>")
    shown = [a for a in e.assumptions if a and a.strip() not in (r"\text{True}", "True", r"\mathrm{True}")]
    if shown:
        parts.append("<p><strong>Assumptions</strong>: " + ", ".join(_inline_math(a) for a in shown) + "</p>")
    if e.counterexample:
        rows = "".join(f"<tr><td>{_inline_math(paper_latex(sp.Symbol(k)))}</td><td class='num'>{_e(v)}</td></tr>"
                       for k, v in sorted(e.counterexample.items()))
        parts.append(f"<p><strong>Counterexample</strong> (exact):</p><table class='cx'>"
                     f"<thead><tr><th>variable</th><th>value</th></tr></thead><tbody>{rows}</tbody></table>")
    if e.verdict in ("ERRATUM", "REFUTED") and (e.differing_term is not None or e.differing_term_latex):
        m = expr_to_mathml(e.differing_term) if e.differing_term is not None else tex_to_mathml(e.differing_term_latex)
        parts.append(f"<p><strong>Paper − derived</strong>:</p>{_math_or_source(m, e.differing_term_latex)}")
    if e.verdict == "ERRATUM":
        cm, ctex = _corrected_side(e)
        if cm or ctex:
            parts.append(f"<p><strong>Corrected form</strong>:</p>{_math_or_source(cm, ctex)}")
    if e.depends_on:
        links = ", ".join(
            f"<a href='#{_e(by_id[d].anchor)}'>{_e(d)}</a> {_badge(by_id[d].verdict)}" if d in by_id else _e(d)
            for d in e.depends_on)
        parts.append(f"<p><strong>Rests on</strong>: {links}</p>")
    if e.certificate:
        parts.append(f"<details><summary>Certificate</summary>{_json_block(e.certificate)}</details>")
    if e.extra:
        parts.append(f"<details><summary>Details</summary>{_json_block(e.extra)}</details>")
    parts.append("</section>")
    return "\n".join(parts)


def _verdict_table(entries):
    t = totals_of(entries)
    boxes = "".join(
        f"<label><input type='checkbox' checked data-verdict='{_e(v)}'> {_badge(v)} ({t[v]})</label>"
        for v in VERDICTS)
    boxes += "<label><input type='checkbox' id='only-mismatch'> only claims that differ from the expected verdict " \
             f"({len(t['mismatches'])})</label>"
    rows = []
    for e in entries:
        secs = "" if e.seconds is None else f"{e.seconds:.3f}"
        cls = "" if e.ok else " class='mismatch'"
        rows.append(
            f"<tr data-claim-verdict='{_e(e.verdict)}' data-mismatch='{'0' if e.ok else '1'}'{cls}>"
            f"<td><a href='#{_e(e.anchor)}'><code>{_e(e.id)}</code></a></td><td>{_e(e.section)}</td>"
            f"<td>{_e(e.where)}</td><td>{_badge(e.verdict)}</td><td>{_badge(e.expected)}</td>"
            f"<td>{_e(e.method)}</td><td class='num'>{secs}</td></tr>")
    return (f"<h2 id='verdicts'>Verdicts</h2><div class='filters'>{boxes}</div>"
            f"<p class='meta'><span id='shown-count'>{len(entries)}</span> of {len(entries)} claims shown.</p>"
            "<table id='verdict-table'><thead><tr><th>claim</th><th>section</th><th>where</th><th>verdict</th>"
            "<th>expected</th><th>method</th><th>s</th></tr></thead><tbody>"
            + "".join(rows) + "</tbody></table>")


def _errata_html(entries):
    errata = [e for e in entries if e.verdict == "ERRATUM"]
    out = ["<h2 id='errata'>Errata</h2>"]
    if not errata:
        out.append("<p class='meta'>No claim is an erratum.</p>")
        return "\n".join(out)
    out.append("<table id='errata-table'><thead><tr><th>claim</th><th>printed</th><th>corrected</th><th>why</th>"
               "</tr></thead><tbody>")
    for e in errata:
        pm, ptex = _paper_side(e)
        cm, ctex = _corrected_side(e)
        if not (cm or ctex):
            cm, ctex = _derived_side(e)
        out.append(f"<tr><td><a href='#{_e(e.anchor)}'><code>{_e(e.id)}</code></a><br>"
                   f"<span class='meta'>{_e(e.where)}</span></td>"
                   f"<td>{_math_or_source(pm, ptex)}</td><td>{_math_or_source(cm, ctex)}</td>"
                   f"<td>{_e(e.why)}</td></tr>")
    out.append("</tbody></table>")
    return "\n".join(out)


def render_html(entries, *, source="", figures=(), table=None, title="dsm-symbolic report", layout=None,
                table_html=None, explain=None):
    """The report page as one string (``layout``, ``table_html``: the paper's table, see
    :class:`TableLayout` and :func:`_computed_table_html`; ``explain``: the hypotheses of
    ``dsm explain`` for refuted numeric cells)."""
    t = totals_of(entries)
    by_id = {e.id: e for e in entries}
    summary = ", ".join(f"{t[v]} {v}" for v in VERDICTS if t[v])
    body = [
        f"<h1>{_e(title)}</h1>",
        f"<p>{t['claims']} claims{(' from ' + _e(source)) if source else ''}: {_e(summary)}; "
        f"{t['as_expected']}/{t['claims']} as expected."
        + (f" Differ from the expected verdict: {_e(', '.join(t['mismatches']))}." if t["mismatches"] else "")
        + "</p>",
        "<nav class='meta'><a href='#verdicts'>Verdicts</a> · <a href='#errata'>Errata</a> · "
        f"<a href='#claims'>Claims</a> · <a href='#table-1'>{_e(layout.title if layout else 'Table')}</a> · "
        "<a href='#figures'>Figures</a></nav>",
        _verdict_table(entries),
        _errata_html(entries),
        "<h2 id='claims'>Claims</h2>",
        *(_claim_html(e, by_id) for e in entries),
        _table_one_html(entries, table, layout, table_html),
        _explain_html(entries, explain) if explain else "",
        _figures_html(list(figures)),
        "<footer><p id='dsm-selfcheck' class='meta' data-status=''>Self-check did not run.</p></footer>",
    ]
    return ("<!DOCTYPE html>\n<html lang='en'>\n<head>\n<meta charset='utf-8'>\n"
            "<meta name='viewport' content='width=device-width, initial-scale=1'>\n"
            "<meta http-equiv='Content-Security-Policy' content=\"default-src 'none'; img-src data: 'self'; "
            "style-src 'unsafe-inline'; script-src 'unsafe-inline'\">\n"
            f"<title>{_e(title)}</title>\n<style>{_CSS}</style>\n</head>\n<body>\n"
            + "\n".join(body)
            + f"\n<script>{_FILTER_JS}</script>\n<script>{_SELFCHECK_JS}</script>\n</body>\n</html>\n")


# --------------------------------------------------------------------------- Markdown


def _md_cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def _md_math(tex):
    """A display for Markdown renderers (MathJax/KaTeX): labels dropped, rows as ``aligned``."""
    if not tex:
        return "_none_"
    import re

    from .mathml import _top_level_rows

    t = re.sub(r"\\label\{[^}]*\}", "", tex).replace("\\nonumber", "").strip()
    # the paper's operators are macros of its preamble; a Markdown page has none
    for name, rep in (("Real", r"\operatorname{Re}"), ("Imag", r"\operatorname{Im}"), ("imag", r"\mathrm{i}"),
                      ("sign", r"\operatorname{sign}")):
        t = re.sub(r"\\" + name + r"(?![A-Za-z])", lambda _m, r=rep: r, t)
    if _top_level_rows(t):
        t = "\\begin{aligned}" + t + "\\end{aligned}"
    return f"$$\n{t}\n$$"


def render_markdown(entries, *, source="", figures=(), table=None, base=None, title="dsm-symbolic report",
                    layout=None):
    """The report as Markdown (math as ``$$ ... $$`` LaTeX; figures as relative links)."""
    t = totals_of(entries)
    lines = [f"# {title}", ""]
    summary = ", ".join(f"{t[v]} {v}" for v in VERDICTS if t[v])
    lines.append(f"{t['claims']} claims{(' from ' + source) if source else ''}: {summary}; "
                 f"{t['as_expected']}/{t['claims']} as expected.")
    if t["mismatches"]:
        lines.append(f"Differ from the expected verdict: {', '.join(t['mismatches'])}.")
    lines += ["", "## Verdicts", "", "| claim | section | where | verdict | expected | method |",
              "|---|---|---|---|---|---|"]
    for e in entries:
        lines.append(f"| `{_md_cell(e.id)}` | {_md_cell(e.section)} | {_md_cell(e.where)} | **{e.verdict}** | "
                     f"{e.expected} | {_md_cell(e.method)} |")
    lines += ["", "## Errata", ""]
    errata = [e for e in entries if e.verdict == "ERRATUM"]
    if not errata:
        lines.append("No claim is an erratum.")
    for e in errata:
        corr = paper_latex(e.corrected) if e.corrected is not None else (e.corrected_latex or e.derived_latex)
        lines += [f"### `{e.id}` ({e.where})", "", "Printed:", "", _md_math(e.paper_latex), "",
                  "Corrected:", "", _md_math(corr), "", e.why, ""]
    lines += ["", "## Claims", ""]
    for e in entries:
        derived = paper_latex(e.derived) if e.derived is not None and not isinstance(e.derived, str) \
            else (e.derived_latex or (e.derived if isinstance(e.derived, str) else None))
        paper = e.paper_latex or (paper_latex(e.paper) if e.paper is not None and not isinstance(e.paper, str) else None)
        lines += [f"### `{e.id}`: {e.verdict}", "", f"{e.where}, section {e.section}. {e.statement}", "",
                  "Paper:", "", _md_math(paper), "", "Derived:", "", _md_math(derived), "",
                  f"- verdict **{e.verdict}**, expected {e.expected} ({e.expected_reason})",
                  f"- method: {e.method}"]
        if e.why:
            lines.append(f"- why: {e.why}")
        if e.note:
            lines.append(f"- note: {e.note}")
        if e.counterexample:
            lines.append("- counterexample: " + ", ".join(f"{k} = {v}" for k, v in sorted(e.counterexample.items())))
        if e.depends_on:
            lines.append("- rests on: " + ", ".join(f"`{d}`" for d in e.depends_on))
        if e.certificate:
            lines += ["", "<details><summary>certificate</summary>", "", "```json",
                      json.dumps(e.certificate, indent=2, sort_keys=True, default=str), "```", "", "</details>"]
        lines.append("")
    name = layout.title if layout else "Table"
    lines += [f"## {name}", ""]
    rows = table_one(entries, layout)
    if rows:
        columns = layout.columns
        head = " | ".join(f"{t_} printed | {t_} derived | verdict" for _, t_ in columns)
        lines.append(f"| Scenario | {head} |")
        lines.append("|---" * (1 + 3 * len(columns)) + "|")
        for title_, cells in rows:
            cs = []
            for col, _ in columns:
                c = cells.get(col)
                cs += ["", "", ""] if c is None else [c["printed"], c["value"], c["verdict"]]
            lines.append(f"| {title_} | " + " | ".join(cs) + " |")
    else:
        lines.append(f"The run has no claims for the cells of {name}.")
    crow = [_flat(r) for r in _table_rows(table)] if table else []
    if crow:
        cols = list(dict.fromkeys(k for r in crow for k in r))
        lines += ["", "Computed by the numeric layer:", "", "| " + " | ".join(cols) + " |",
                  "|---" * len(cols) + "|"]
        for r in crow:
            lines.append("| " + " | ".join(_md_cell(f"{r.get(c, ''):.6g}" if isinstance(r.get(c), float)
                                                    else r.get(c, "")) for c in cols) + " |")
    lines += ["", "## Figures", ""]
    for f in figures:
        rel = f.get("png_rel") or f["png"]
        lines += [f"![{f['title']}]({rel})", "", f"*{f['id']}*: {f['caption']}", ""]
    return "\n".join(lines) + "\n"


def write(entries, out_html, *, out_md=None, source="", figures=(), table=None, layout=None, table_html=None,
          explain=None):
    """Write the HTML page and its Markdown twin; returns both paths."""
    out_html = Path(out_html)
    out_html.parent.mkdir(parents=True, exist_ok=True)
    figs = []
    for f in figures:
        g = dict(f)
        for key in ("png", "svg"):
            if g.get(key):
                try:
                    g[key + "_rel"] = str(Path(g[key]).resolve().relative_to(out_html.parent.resolve()))
                except ValueError:
                    g[key + "_rel"] = str(Path(g[key]).resolve())
        figs.append(g)
    out_html.write_text(render_html(entries, source=source, figures=figs, table=table, layout=layout,
                                    table_html=table_html, explain=explain))
    out_md = Path(out_md) if out_md else out_html.with_suffix(".md")
    out_md.write_text(render_markdown(entries, source=source, figures=figs, table=table, layout=layout))
    return out_html, out_md
