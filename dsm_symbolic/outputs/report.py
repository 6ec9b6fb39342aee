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
import json
from pathlib import Path

import sympy as sp

from .mathml import expr_to_mathml, tex_to_mathml
from .printing import paper_latex
from .report_assets import _CSS, _FILTER_JS, _SELFCHECK_JS
from .report_sides import (_badge, _corrected_side, _derived_side, _e, _inline_math,  # noqa: F401
                           _json_block, _math_or_source, _paper_side)
from .report_table import _explain_html, _flat, _table_one_html, _table_rows, table_one
from .source import totals_of

VERDICTS = ("VERIFIED", "REFUTED", "ERRATUM", "UNDECIDED", "NOT-CHECKABLE")


# --------------------------------------------------------------------------- figures


def _figures_html(figures, notes=(), numbers=False):
    """The figures embedded as ``data:`` URIs with their captions; ``notes``: what the paper's
    models have not (a paragraph each); ``numbers``: each figure's plotted numbers below it."""
    said = "".join(f"<p class='meta figure-note'>{_e(n)}</p>" for n in notes)
    if not figures:
        return f"<h2 id='figures'>Figures</h2>{said}<p class='meta'>No figures were found.</p>"
    out = ["<h2 id='figures'>Figures</h2>" + said]
    for f in figures:
        png = Path(f["png"])
        data = base64.b64encode(png.read_bytes()).decode("ascii")
        links = ""
        if f.get("svg_rel"):
            links = f" <a href='{_e(f['svg_rel'])}'>SVG</a>"
        out.append(f"<figure id='{_e(f['id'])}'><img alt='{_e(f['title'])}' src='data:image/png;base64,{data}'>"
                   f"<figcaption><strong>{_e(f['id'])}</strong>: {_e(f['caption'])}{links}</figcaption></figure>")
        if numbers and f.get("numbers") is not None:
            from .report_paper import numbers_html

            out.append(f"<details class='figure-numbers'><summary>Numbers of {_e(f['id'])}</summary>"
                       f"{numbers_html(f['numbers'])}</details>")
    return "\n".join(out)


# --------------------------------------------------------------------------- the page


def _claim_html(e, by_id, names=None):
    mm = "0" if e.ok else "1"
    parts = [f"<section class='claim{' mismatch' if not e.ok else ''}' id='{_e(e.anchor)}' "
             f"data-claim-verdict='{_e(e.verdict)}' data-mismatch='{mm}'>"]
    label = f" <code>\\label{{{_e(e.label)}}}</code>" if e.label else ""
    parts.append(f"<h3>{_badge(e.verdict)} <code>{_e(e.id)}</code>{label}</h3>")
    parts.append(f"<div class='meta'>Section {_e(e.section)}, {_e(e.where)} · {_e(e.kind)}</div>")
    parts.append(f"<p>{_e(e.statement)}</p>")
    pm, ptex = _paper_side(e, names)
    if isinstance(e.derived, sp.logic.boolalg.BooleanAtom):
        derived_html = (f"<span class='meta'>the derived statement evaluates to "
                        f"<strong>{str(e.derived).lower()}</strong></span>")
    else:
        dm, dtex = _derived_side(e, names)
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
        rows = "".join(f"<tr><td>{_inline_math(paper_latex(sp.Symbol(k), names))}</td><td class='num'>{_e(v)}</td></tr>"
                       for k, v in sorted(e.counterexample.items()))
        parts.append(f"<p><strong>Counterexample</strong> (exact):</p><table class='cx'>"
                     f"<thead><tr><th>variable</th><th>value</th></tr></thead><tbody>{rows}</tbody></table>")
    if e.verdict in ("ERRATUM", "REFUTED") and (e.differing_term is not None or e.differing_term_latex):
        m = expr_to_mathml(e.differing_term, names=names) if e.differing_term is not None else tex_to_mathml(e.differing_term_latex)
        parts.append(f"<p><strong>Paper − derived</strong>:</p>{_math_or_source(m, e.differing_term_latex)}")
    if e.verdict == "ERRATUM":
        cm, ctex = _corrected_side(e, names)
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
            f"<td>{_e(e.coq)}</td><td>{_e(e.method)}</td><td class='num'>{secs}</td></tr>")
    return (f"<h2 id='verdicts'>Verdicts</h2><div class='filters'>{boxes}</div>"
            f"<p class='meta'><span id='shown-count'>{len(entries)}</span> of {len(entries)} claims shown.</p>"
            "<table id='verdict-table'><thead><tr><th>claim</th><th>section</th><th>where</th><th>verdict</th>"
            "<th>expected</th><th>coq</th><th>method</th><th>s</th></tr></thead><tbody>"
            + "".join(rows) + "</tbody></table>")


def _errata_html(entries, names=None):
    errata = [e for e in entries if e.verdict == "ERRATUM"]
    out = ["<h2 id='errata'>Errata</h2>"]
    if not errata:
        out.append("<p class='meta'>No claim is an erratum.</p>")
        return "\n".join(out)
    out.append("<table id='errata-table'><thead><tr><th>claim</th><th>printed</th><th>corrected</th><th>why</th>"
               "</tr></thead><tbody>")
    for e in errata:
        pm, ptex = _paper_side(e, names)
        cm, ctex = _corrected_side(e, names)
        if not (cm or ctex):
            cm, ctex = _derived_side(e, names)
        out.append(f"<tr><td><a href='#{_e(e.anchor)}'><code>{_e(e.id)}</code></a><br>"
                   f"<span class='meta'>{_e(e.where)}</span></td>"
                   f"<td>{_math_or_source(pm, ptex)}</td><td>{_math_or_source(cm, ctex)}</td>"
                   f"<td>{_e(e.why)}</td></tr>")
    out.append("</tbody></table>")
    return "\n".join(out)


def render_html(entries, *, source="", figures=(), table=None, title="dsm-symbolic report", layout=None,
                table_html=None, explain=None, notes=(), numbers=False, sections=(), names=None):
    """The report page as one string (``names``: the paper's LaTeX spellings of its symbols,
    :meth:`~dsm_symbolic.outputs.paper.Paper.latex_names`; ``layout``, ``table_html``: the paper's table, see
    :class:`TableLayout` and :func:`_computed_table_html`; ``explain``: the hypotheses of
    ``dsm explain`` for refuted numeric cells; ``notes``, ``numbers``: see :func:`_figures_html`;
    ``sections``: ``(html, markdown)`` pairs placed before the figures)."""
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
        _errata_html(entries, names),
        "<h2 id='claims'>Claims</h2>",
        *(_claim_html(e, by_id, names) for e in entries),
        _table_one_html(entries, table, layout, table_html, explain, names),
        _explain_html(entries, explain) if explain else "",
        *(h for h, _ in sections),
        _figures_html(list(figures), notes, numbers),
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
                    layout=None, notes=(), numbers=False, sections=(), names=None):
    """The report as Markdown (math as ``$$ ... $$`` LaTeX in ``names``; figures as links)."""
    t = totals_of(entries)
    lines = [f"# {title}", ""]
    summary = ", ".join(f"{t[v]} {v}" for v in VERDICTS if t[v])
    lines.append(f"{t['claims']} claims{(' from ' + source) if source else ''}: {summary}; "
                 f"{t['as_expected']}/{t['claims']} as expected.")
    if t["mismatches"]:
        lines.append(f"Differ from the expected verdict: {', '.join(t['mismatches'])}.")
    lines += ["", "## Verdicts", "", "| claim | section | where | verdict | expected | coq | method |",
              "|---|---|---|---|---|---|---|"]
    for e in entries:
        lines.append(f"| `{_md_cell(e.id)}` | {_md_cell(e.section)} | {_md_cell(e.where)} | **{e.verdict}** | "
                     f"{e.expected} | {e.coq} | {_md_cell(e.method)} |")
    lines += ["", "## Errata", ""]
    errata = [e for e in entries if e.verdict == "ERRATUM"]
    if not errata:
        lines.append("No claim is an erratum.")
    for e in errata:
        corr = paper_latex(e.corrected, names) if e.corrected is not None else (e.corrected_latex or e.derived_latex)
        lines += [f"### `{e.id}` ({e.where})", "", "Printed:", "", _md_math(e.paper_latex), "",
                  "Corrected:", "", _md_math(corr), "", e.why, ""]
    lines += ["", "## Claims", ""]
    for e in entries:
        derived = paper_latex(e.derived, names) if e.derived is not None and not isinstance(e.derived, str) \
            else (e.derived_latex or (e.derived if isinstance(e.derived, str) else None))
        paper = e.paper_latex or (paper_latex(e.paper, names) if e.paper is not None and not isinstance(e.paper, str) else None)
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
    rows = table_one(entries, layout, names)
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
    for _, md in sections:
        lines += ["", md]
    lines += ["", "## Figures", ""]
    lines += [n for note in notes for n in (note, "")]
    for f in figures:
        rel = f.get("png_rel") or f["png"]
        lines += [f"![{f['title']}]({rel})", "", f"*{f['id']}*: {f['caption']}", ""]
        if numbers and f.get("numbers") is not None:
            from .report_paper import numbers_markdown

            lines += [f"Numbers of {f['id']}:", ""] + numbers_markdown(f["numbers"]) + [""]
    return "\n".join(lines) + "\n"


def write(entries, out_html, *, out_md=None, source="", figures=(), table=None, layout=None, table_html=None,
          explain=None, notes=(), numbers=False, sections=(), names=None):
    """Write the HTML page and its Markdown twin; returns both paths (``notes``, ``numbers``,
    ``sections``, ``names``: as :func:`render_html` takes them)."""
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
                                    table_html=table_html, explain=explain, notes=notes, numbers=numbers,
                                    sections=sections, names=names))
    out_md = Path(out_md) if out_md else out_html.with_suffix(".md")
    out_md.write_text(render_markdown(entries, source=source, figures=figs, table=table, layout=layout,
                                      notes=notes, numbers=numbers, sections=sections, names=names))
    return out_html, out_md
