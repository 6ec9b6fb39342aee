"""``dsm check PAPER --report FILE``: the report page of one check run, with the forensics
hypotheses (``dsm explain``) of every refuted simulated table cell beside the paper's table.

The run's JSON (the one ``--out`` writes) gives the entries; the cells searched are those of
the setups (:mod:`dsm_symbolic.reading.claimsfile.forensics`, or a client's) whose claim the
run refuted; the table's layout is the client's for its own paper, else read from the claims
file's table claims (:func:`table_layout`); the math is printed in the paper's notation.
"""

from __future__ import annotations

import json
from pathlib import Path


def table_layout(spec):
    """A :class:`~dsm_symbolic.outputs.report_table.TableLayout` of the first table of a claims
    file: the rows and columns of every table claim with the same cell prefix, in file order
    (``None`` without a table claim)."""
    from .report_table import TableLayout

    tables = [c for c in spec.claims if c["kind"] == "table"]
    if not tables:
        return None
    prefix = tables[0].get("prefix", tables[0]["id"])
    rows, cols = {}, {}
    for c in tables:
        if c.get("prefix", c["id"]) != prefix:
            continue
        for r in c["rows"]:
            name = r.get("name", f"r{r['row']}")
            rows.setdefault(name, (r["row"], name))
        for col in c["columns"]:
            name = col.get("name", f"c{col['column']}")
            cols.setdefault(name, (col["column"], name))
    order = lambda d: tuple((k, k) for k, _ in sorted(d.items(), key=lambda kv: kv[1][0]))  # noqa: E731
    return TableLayout(prefix=prefix, title=f"Table {tables[0]['table']}", rows=order(rows), columns=order(cols))


def write_check_report(report, results_json, setups, *, source, layout=None, table_html=None, progress=None,
                       paper=None, figures=True, points=25, names=None):
    """Search every refuted cell of ``setups`` and write the report; returns the HTML path.

    Parameters
    ----------
    report : path of the HTML page (the Markdown twin beside it)
    results_json : path of the run's JSON
    setups : ``[(cells, scenarios, space)]`` of :func:`dsm_symbolic.analysis.orbits.explain.explain`
    paper : the :class:`~dsm_symbolic.outputs.paper.Paper` of a claims-file paper without a
        client: the report then holds its recomputed tables and (``figures``) the figures of
        ``dsm figures`` (sweeps of ``points`` points), drawn into ``<report stem>-figures/``
    names : the paper's LaTeX spellings of its symbols (:meth:`~dsm_symbolic.outputs.paper.Paper.latex_names`)
    """
    from ..analysis.orbits.explain import explain
    from .report import write
    from .source import entries_from_json

    entries = entries_from_json(json.loads(Path(results_json).read_text()))
    refuted = {e.id for e in entries if str(e.verdict) == "REFUTED"}
    found = {}
    for cells, scenarios, space in setups:
        mine = [c.claim_id for c in cells if c.claim_id in refuted]
        if mine:
            if progress:
                progress(f"dsm explain: {len(mine)} refuted simulated cell(s)")
            found.update(explain(cells, scenarios, space, claim_ids=mine, limit=10))
    extra = {} if paper is None else _paper_parts(paper, entries, Path(report), figures, points, progress)
    html_path, _ = write(entries, Path(report), source=source, layout=layout, table_html=table_html,
                         explain=found or None, names=names, **extra)
    return html_path, found


def _paper_parts(paper, entries, report, figures, points, progress):
    """The keyword arguments of :func:`.report.write` that bring a claims-file paper's
    recomputed tables and figures (:mod:`.report_paper`) into its report."""
    from .paper_table import from_entries, with_numbers
    from .report_paper import report_figures, tables_html, tables_markdown

    doc = with_numbers(from_entries(paper.tex, paper.claims, paper.spec, entries), paper.compiled()[1], paper.spec)
    sections = [] if doc is None else [(tables_html(doc), tables_markdown(doc))]
    if not figures:
        return {"sections": sections, "notes": ["Figures left out (--report-no-figures)."]}
    if progress:
        progress(f"dsm figures: drawing the figures of {paper.tex}")
    manifest, notes = report_figures(paper, report.parent / f"{report.stem}-figures", points=points)
    return {"sections": sections, "figures": manifest, "notes": notes, "numbers": True}
