"""Messages of dsm check.  A claim the dependency rule sets UNDECIDED says so on its MISMATCH
line, with what its own decision showed: before, the line gave only the decision's reason
("holds on all cells ..."), which reads as a VERIFIED.  An anchor that is not unique names the
claim it locates (it said "label 'max'" of a claim id)."""

from _claimsfile import run_paper

from dsm_symbolic.commands.proofs import mismatch_reason

HEAD = r"""
[symbols]
a = "positive"
b = "positive"
"""

PAPER = r"""
\documentclass{article}
\begin{document}
First, $a + b = 2a$ for all values. Hence $(a + b)^2 = a^2 + 2ab + b^2$.
\end{document}
"""

CLAIMS = """
[[claims]]
id = "wrong"
kind = "statement"
at = { after = "First,", math = 'a + b = 2a' }
expected = "REFUTED"
reason = "only where a = b"

[[claims]]
id = "square"
kind = "statement"
at = { after = "Hence", math = '(a + b)^2 = a^2 + 2ab + b^2' }
depends_on = ["wrong"]
"""


def test_a_claim_set_undecided_by_its_dependencies_says_so(tmp_path):
    got = run_paper(tmp_path, PAPER, HEAD, CLAIMS)
    r = got["square"]
    assert got["wrong"].verdict.value == "REFUTED"
    assert r.verdict.value == "UNDECIDED" and not r.ok
    line = mismatch_reason(r)
    assert line.startswith("rests on claims that are not VERIFIED: wrong (REFUTED); decided on its own: VERIFIED"), line


def test_a_claim_decided_on_its_own_gives_its_reason(tmp_path):
    got = run_paper(tmp_path, PAPER, HEAD, CLAIMS.replace('depends_on = ["wrong"]', 'expected = "REFUTED"\nreason = "stated wrongly"'))
    r = got["square"]
    assert r.verdict.value == "VERIFIED" and not r.ok
    assert mismatch_reason(r) == (r.outcome.why or "") and "rests on" not in mismatch_reason(r)


def test_an_anchor_that_is_not_unique_names_the_claim_not_a_label(tmp_path):
    import pytest

    from dsm_symbolic.reading.claimsfile.schema import Refusals
    from _claimsfile import compile_paper

    claims = CLAIMS.replace('after = "First,"', 'after = "a"')
    with pytest.raises((Refusals, Exception)) as got:
        compile_paper(tmp_path, PAPER.replace("for all values", "for all values, a"), HEAD, claims)
    msg = str(got.value)
    assert "wrong: anchor text 'a' is not unique" in msg and "label 'wrong'" not in msg, msg


TABLE_PAPER = r"""
\documentclass{article}
\begin{document}
\begin{table}
\begin{tabular}{cc}
$K$ & $a$ \\
$1$ & $0.5$ \\
\end{tabular}
\caption{Amplitudes.}\label{tab:a}
\end{table}
\end{document}
"""

TABLE_HEAD = r"""
[symbols]
K = { assume = "positive", example = "1" }

[models.m]
loop = { transfer_function = '\frac{K}{s(s + 1)^2}' }
nonlinearity = { kind = "relay", amplitude = "1" }
"""

TABLE = """
[[claims]]
id = "t"
kind = "table"
table = "tab:a"
rows = [{ row = 2, name = "r", values = { K = "1" } }]
columns = [{ column = 2, name = "a", quantity = "hb_amplitude" }]
"""


def test_a_table_row_without_a_model_says_where_to_give_one(tmp_path):
    import pytest

    from _claimsfile import compile_paper

    with pytest.raises(Exception) as got:
        compile_paper(tmp_path, TABLE_PAPER, TABLE_HEAD, TABLE)
    msg = str(got.value)
    assert "rows[0]: no model (give model = ... on the table claim or on the row)" in msg, msg
    assert "None" not in msg


def test_init_says_why_a_table_of_a_paper_without_models_is_not_drafted(tmp_path):
    from dsm_symbolic.reading.draft import draft_file

    (tmp_path / "p.tex").write_text(TABLE_PAPER)
    text = draft_file(tmp_path / "p.tex").toml()
    assert "no model was drafted for the paper" in text and "None" not in text, text
