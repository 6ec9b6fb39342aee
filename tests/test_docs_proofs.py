"""The runs of ``make proofs`` the documentation shows (the README's excerpt, docs/FIRST_PAPER.md's
whole table) are today's: the same rows in the same order, with the same places, verdicts and
methods, and the same summary.  The kernel column and the timings are left out (``make coq`` is
not run here)."""

import pytest

from _docs import ROOT, blocks_of, in_order, section, table_rows

README = ROOT / "README.md"
DOCS = ROOT / "docs"
PAPER = "proofs/paper/paper.tex"


@pytest.fixture(scope="module")
def proofs_table(paper_results):
    from dsm_symbolic.commands.proofs import render_table

    return render_table(list(paper_results.values()), source=PAPER, timings=False)


@pytest.mark.parametrize("page, heading", [(README, "A real run"), (DOCS / "FIRST_PAPER.md", None)])
def test_the_sample_runs_of_make_proofs_are_todays_verdicts(page, heading, proofs_table):
    text = section(page, heading) if heading else page.read_text()
    (sample,) = [b for lang, b in blocks_of(text) if lang == "" and "75 claims from" in b]
    rows, after = table_rows(sample)
    actual, summary = table_rows(proofs_table)
    in_order(rows, actual)
    assert len(rows) >= 10 and (heading or len(rows) == len(actual))
    if heading:  # "(12 of the 75 rows; ...)"
        assert f"({len(rows)} of the {len(actual)} rows;" in text
    assert [a for a in after if not a.startswith("Coq kernel")] == summary
