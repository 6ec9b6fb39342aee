"""``dsm report``: the static page and its Markdown twin, from a small registry."""

import json
import re

import pytest
import sympy as sp

from dsm_symbolic.verdicts.registry import to_json
from dsm_symbolic.outputs import report as R
from dsm_symbolic.outputs import report_sides as RS
from dsm_symbolic.outputs.mathml import normalize_tex, tex_to_mathml
from _samples import sample_results
from dsm_symbolic.outputs.source import entries_from_json, entries_from_results


@pytest.fixture(scope="module")
def entries():
    return entries_from_results(sample_results(extra=True))


@pytest.fixture(scope="module")
def page(entries):
    return R.render_html(entries, source="sample")


def test_the_page_needs_no_network(page):
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", page)
    assert "cdn" not in page.lower()
    assert "default-src 'none'" in page


def test_the_verdict_table_has_one_filterable_row_per_claim(entries, page):
    table = page[page.index("id='verdict-table'"):page.index("</table>", page.index("id='verdict-table'"))]
    rows = re.findall(r"<tr data-claim-verdict='([^']*)'", table)
    assert rows == [e.verdict for e in entries]
    for v in R.VERDICTS:
        assert f"data-verdict='{v}'" in page, v
    assert "id='only-mismatch'" in page


def test_every_claim_shows_the_paper_and_the_derived_side_as_mathml(entries, page):
    for e in entries:
        start = page.index(f"id='{e.anchor}'")
        section = page[start:page.index("</section>", start)]
        assert "<h4>Paper</h4>" in section and "<h4>Derived</h4>" in section
        if e.derived is not None and not isinstance(e.derived, str) and not isinstance(e.derived, sp.logic.boolalg.BooleanAtom):
            derived = section[section.index("<h4>Derived</h4>"):]
            assert "<math" in derived, e.id
    tf = page[page.index("id='claim-eq:SMC_SOL_transfer_function'"):]
    paper = tf[tf.index("<h4>Paper</h4>"):tf.index("<h4>Derived</h4>")]
    assert "<math" in paper and "<mfrac>" in paper


def test_errata_list_the_printed_and_the_corrected_form(page):
    errata = page[page.index("id='errata-table'"):page.index("</table>", page.index("id='errata-table'"))]
    assert "eq:SMC_transfer_function_real_wp" in errata
    assert errata.count("<math") >= 2
    claim = page[page.index("id='claim-eq:SMC_transfer_function_real_wp'"):]
    claim = claim[:claim.index("</section>")]
    assert "Corrected form" in claim and "Counterexample" in claim


def test_methods_certificates_and_dependencies_are_shown(entries, page):
    for e in entries:
        assert RS._e(e.method) in page
    assert "Rests on" not in page or "href='#claim-" in page


def test_a_computed_table_is_shown_with_all_its_columns(entries):
    table = {"rows": [{"scenario": "SSM, tau=0.01", "sigma": {"hb": 0.0064, "orbit": 0.00658}, "frequency": 97.8},
                      {"scenario": "DSM, tau=0.01", "sigma": {"hb": 0.0030, "orbit": 0.00305}, "extra": "x"}]}
    page = R.render_html(entries, table=table)
    comp = page[page.index("id='table-one-computed'"):]
    for col in ("scenario", "sigma.hb", "sigma.orbit", "frequency", "extra"):
        assert f"<th>{col}</th>" in comp


def test_the_paper_macros_and_alignment_become_mathml():
    pytest.importorskip("latex2mathml", reason="latex2mathml (a dependency of the report) is not installed")
    tex = r"\Real \lbrace G_{\mathrm{S}}(\imag \omega_{\mathrm{p,S}}) \rbrace &= \frac{K \tau}{2}.\label{eq:x}"
    assert "\\label" not in normalize_tex(tex) and "\\Real" not in normalize_tex(tex)
    m = tex_to_mathml(tex)
    assert m.startswith("<math") and "Re" in m and "<mtable" in m
    assert tex_to_mathml(r"\lim\limits_{\tilde{g} \rightarrow -\tilde{f}} \hat{\sigma}_{\mathrm{D}}")


def test_the_markdown_twin_has_the_table_the_errata_and_every_claim(entries):
    md = R.render_markdown(entries, source="sample")
    assert "| claim | section | where | verdict | expected | coq | method |" in md
    for e in entries:
        assert f"`{e.id}`" in md
    assert "## Errata" in md and "$$" in md


def test_the_report_reads_the_json_of_a_run_as_well(tmp_path):
    doc = to_json(sample_results(extra=True))
    es = entries_from_json(doc)
    html_path, md_path = R.write(es, tmp_path / "report.html", source="results.json")
    text = html_path.read_text()
    assert "sample:extra" in text and md_path.exists()
    assert json.loads(doc)["totals"]["claims"] == len(es)
