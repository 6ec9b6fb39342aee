"""The LaTeX reader finds every display of the first paper in its full, unmarked LaTeX: each label, and each
anchored unlabeled claim."""

from pathlib import Path

import pytest
import sympy as sp

from dsm_symbolic.errors import LabelNotFound, ParseError
from dsm_symbolic.reading.latex.document import LatexDocument, read_rational
from _anchors import PAPER_ANCHORS
from proofs.notation import NOTATION

ROOT = Path(__file__).resolve().parents[1]
FULL_PAPER = Path(__file__).resolve().parents[1] / "proofs" / "paper" / "paper.tex"

LABELS = [
    "eq:system", "eq:reaching_law", "eq:actuator_SOL", "eq:SM_static", "eq:SMC_control_law",
    "eq:SMC_SOL_partially_closed_loop", "eq:SMC_SOL_transfer_function", "eq:DF_sign",
    "eq:HB_intersection", "eq:SMC_periodic_frequency", "eq:SMC_transfer_function_real_wp",
    "eq:SMC_Amp_sigma", "eq:DSM", "eq:SM_dynamic", "eq:DSM_control_law", "eq:DSM_stability_reduced",
    "eq:DSM_SOL_partially_closed_loop", "eq:DSM_SOL_transfer function",
    "eq:DSM_transfer_function_scaled_subs", "eq:DSM_SOL_transfer_function_lim",
    "eq:DSM_periodic_frequency", "eq:DSM_magnitude_sigma", "eq:SMC_magnitude_x", "eq:magnitude_uHB",
    "eq:DSM_SOL_transferfunction_x", "eq:DSM_SOL_transfer_function_x", "eq:DSM_magnitude_x",
    "eqn:lars_inequality",
]
TABLE = "tab:compare_magnitudes"
#: the marker ids the brief names; every other anchor id is also checked below
REQUIRED_MARKERS = [
    "ssm:imag", "ssm:real", "dsm:reduced-dynamics", "dsm:hurwitz-polynomial",
    "thm1:scaling-invariance", "thm1:g-bound", "thm1:imag-limit", "thm1:real-limit",
    "thm1:inequality", "thm2:inequality", "thm2:sqrt-bound", "example:g", "example:z0",
    "ssm:fundamental", "dsm:coefficients", "example:f",
]
MARKERS = sorted(PAPER_ANCHORS)



@pytest.fixture(scope="module")
def full():
    return LatexDocument.from_file(FULL_PAPER, anchors=PAPER_ANCHORS, notation=NOTATION)


@pytest.fixture(scope="module")
def paper_docs(full):
    return [full]


def in_paper_dir(docs, id):
    """The display of id in the paper."""
    found = []
    for d in docs:
        try:
            found.append(d.display(id))
        except LabelNotFound:
            pass
    assert len(found) == 1, f"{id!r} found {len(found)} times"
    return found[0]


def chains_of(display):
    return display.chains()


def same_chains(a, b):
    assert len(a) == len(b)
    for x, y in zip(a, b):
        assert x.relations == y.relations
        assert x.leading == y.leading
        assert [sp.srepr(p) for p in x.parts] == [sp.srepr(p) for p in y.parts]
        assert x.part_limits == y.part_limits


# ------------------------------------------------------------------ every id


def test_the_brief_s_markers_all_have_anchors():
    assert set(REQUIRED_MARKERS) <= set(PAPER_ANCHORS)


@pytest.mark.parametrize("label", LABELS)
def test_each_label_is_in_paper_dir_and_parses(paper_docs, label):
    d = in_paper_dir(paper_docs, label)
    assert d.file.endswith(".tex") and d.line >= 1 and d.column >= 1
    chains = chains_of(d)
    assert chains and all(ch.parts for ch in chains)


@pytest.mark.parametrize("id", MARKERS)
def test_each_marker_is_in_paper_dir_and_parses(paper_docs, id):
    d = in_paper_dir(paper_docs, id)
    assert all(ch.parts for ch in d.row_chains())


def test_every_display_of_the_full_paper_parses(full):
    displays = full.displays()
    assert len(displays) >= 30
    for d in displays:
        for ch in d.row_chains():
            assert ch.parts


# ------------------------------------------------------------------ shapes of displays


def test_a_label_in_a_multi_row_align_gives_its_row(paper_docs):
    d = in_paper_dir(paper_docs, "eq:SM_dynamic")
    assert d.kind == "row" and len(d.rows) == 1
    assert d.rows[0].startswith(r"\sigma_{\mathrm{D}}")
    assert len(d.environment.rows) == 2


def test_a_subequations_label_gives_the_whole_group(paper_docs):
    d = in_paper_dir(paper_docs, "eq:DSM")
    assert d.kind == "group" and len(d.rows) == 2
    assert [len(ch.parts) for ch in d.chains()] == [2, 2]


def test_a_label_inside_a_system_block_gives_state_and_output_equations(paper_docs):
    d = in_paper_dir(paper_docs, "eq:DSM_SOL_partially_closed_loop")
    assert d.kind == "system" and d.system == r"\Sigma_\mathrm{D}"
    assert len(d.rows) == 3 and len(d.chains()) == 2  # the '&\quad+' row continues the first


def test_a_continuation_row_reads_with_its_leading_relation(paper_docs):
    ch = in_paper_dir(paper_docs, "eq:DSM_magnitude_x").parts()
    assert ch.leading == "=" and ch.relations == [] and len(ch.parts) == 1
    ch = in_paper_dir(paper_docs, "eq:DSM_periodic_frequency").parts()
    assert ch.leading == "\\Rightarrow" and ch.relations == ["="]


def test_rows_of_a_chained_display_split_where_the_brief_expects(paper_docs):
    rows = in_paper_dir(paper_docs, "thm1:inequality").row_chains()
    assert [r.leading for r in rows] == [None, "\\Leftrightarrow", "\\Leftrightarrow"]
    assert [r.relations for r in rows] == [["<"], ["<"], [">"]]


def test_a_display_with_two_equations_refuses_parts(paper_docs):
    with pytest.raises(ParseError, match="2 equations"):
        in_paper_dir(paper_docs, "eq:DSM").parts()


def test_a_repeated_marker_gives_one_row_per_marked_math(paper_docs):
    d = in_paper_dir(paper_docs, "dsm:coefficients")
    assert d.kind == "inline" and [r.split("=")[0].strip() for r in d.rows] == ["a_2", "a_1"]


def test_inline_math_is_split_into_rows_at_top_level_commas(paper_docs):
    d = in_paper_dir(paper_docs, "remark2:alpha")
    assert d.rows == (r"g =-\alpha \tilde{f}", r"0<\alpha<1")
    d = in_paper_dir(paper_docs, "example:tau")  # the comma inside the braces stays
    assert len(d.rows) == 1


def test_display_positions_point_into_the_file(paper_docs):
    d = in_paper_dir(paper_docs, "eq:SMC_Amp_sigma")
    line = Path(d.file).read_text().splitlines()[d.line - 1]
    assert line[d.column - 1:].startswith(r"\hat \sigma_{\mathrm{S}}")


def test_anchors_point_to_the_displays_the_brief_describes(full):
    imag = full.display("ssm:imag")
    freq = full.display("eq:SMC_periodic_frequency")
    assert imag.line < freq.line and imag.rows[0].startswith(r"\Imag")
    assert full.display("dsm:hurwitz-polynomial").rows == (r"l \tau^2  s^3 +a_2  s^2 \tau +a_1 s + g h - f l",)
    assert full.display("thm1:g-bound").rows == (r"|\tilde{g}| < |\tilde{f}|",)
    assert full.display("example:g").rows == (r"g = 0.98 f = 39.6",)


# ------------------------------------------------------------------ tables


def test_table_one_reads_as_rows_of_cells(paper_docs):
    doc = [d for d in paper_docs if TABLE in d.labels][0]
    rows = doc.table(TABLE)
    assert len(rows) == 5 and all(len(r) == 5 for r in rows)
    assert rows[1][0] == r"SSM, $\tau = \SI{0.01}{s}$"
    assert read_rational(rows[1][1]) == sp.Rational(64, 10000)
    assert doc.table_rational(TABLE, 4, 4) == sp.Rational("0.0035")


def test_table_one_is_the_same_in_the_full_paper(paper_docs, full):
    doc = [d for d in paper_docs if TABLE in d.labels][0]
    assert full.table(TABLE) == doc.table(TABLE)


def test_a_numeric_cell_is_an_exact_rational_never_a_float():
    v = read_rational("$0.0637$")
    assert isinstance(v, sp.Rational) and v == sp.Rational(637, 10000)
    assert read_rational(" -1.5 ") == sp.Rational(-3, 2)
    with pytest.raises(ParseError, match="not a plain number"):
        read_rational(r"\textbf{Scenario}")


def test_a_table_label_is_not_a_display(paper_docs):
    doc = [d for d in paper_docs if TABLE in d.labels][0]
    with pytest.raises(ParseError, match="table"):
        doc.display(TABLE)
    with pytest.raises(ParseError, match="not on a table"):
        LatexDocument.from_string("\\begin{align} x = 1 \\label{eq:x} \\end{align}").table("eq:x")


# ------------------------------------------------------------------ errors


def test_a_missing_file_is_a_parse_error_naming_it(tmp_path):
    path = tmp_path / "nope.tex"
    with pytest.raises(ParseError, match="nope.tex"):
        LatexDocument.from_file(path)


def test_a_directory_is_not_a_latex_file(tmp_path):
    with pytest.raises(ParseError, match="not a file"):
        LatexDocument.from_file(tmp_path)


def test_a_binary_file_is_a_parse_error_with_its_position(tmp_path):
    path = tmp_path / "bin.tex"
    path.write_bytes(b"\\begin{align}\nx\x00y\n\\end{align}\n")
    with pytest.raises(ParseError, match=r"bin\.tex:2:2: binary file"):
        LatexDocument.from_file(path)


def test_a_file_that_is_not_utf8_is_a_parse_error(tmp_path):
    path = tmp_path / "latin1.tex"
    path.write_bytes("$\\alpha$ caf\xe9\n".encode("latin-1"))
    with pytest.raises(ParseError, match=r"latin1\.tex:1:.*not UTF-8"):
        LatexDocument.from_file(path)


def test_an_unknown_label_names_the_file_and_the_label(paper_docs):
    with pytest.raises(LabelNotFound) as exc:
        paper_docs[0].display("eq:no_such_thing")
    assert "paper.tex" in str(exc.value) and "'eq:no_such_thing'" in str(exc.value)
    assert isinstance(exc.value, ParseError) and isinstance(exc.value, ValueError)


BAD = {
    "unbalanced brace": ("\\begin{align}\n  x &= \\frac{1}{ \\label{eq:bad}\n\\end{align}\n",
                         r"t\.tex:3:1, label 'eq:bad': \\end\{align\} does not match '\{' at 2:"),
    "missing frac argument": ("\\begin{align}\n  x &= \\frac{1} \\label{eq:bad}\n\\end{align}\n",
                              r"t\.tex:2:\d+, label 'eq:bad': \\frac is missing an argument"),
    "unknown macro": ("\\begin{align}\n  x &= \\foo + 1 \\label{eq:bad}\n\\end{align}\n",
                      r"t\.tex:2:8, label 'eq:bad': unknown control sequence \\foo"),
    "operator without operand": ("\\begin{align}\n  x &= 1 + \\label{eq:bad}\n\\end{align}\n",
                                 r"t\.tex:2:\d+, label 'eq:bad': '\+' without a right operand"),
    "relation without side": ("\\begin{align}\n  x &= \\label{eq:bad}\n\\end{align}\n",
                              r"t\.tex:2:\d+, label 'eq:bad': relation = without a right-hand side"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_malformed_latex_is_a_parse_error_with_file_label_and_position(case):
    text, pattern = BAD[case]
    with pytest.raises(ParseError, match=pattern):
        LatexDocument.from_string(text, name="t.tex").display("eq:bad").parts()


def test_unbalanced_environments_are_a_parse_error_with_position():
    with pytest.raises(ParseError, match=r"t\.tex:2:1: \\end\{gather\} does not match \\begin\{align\} at 1:1"):
        LatexDocument.from_string("\\begin{align} x = 1\n\\end{gather}\n", name="t.tex")
    with pytest.raises(ParseError, match=r"t\.tex:1:1: \\begin\{align\} at 1:1 is never closed"):
        LatexDocument.from_string("\\begin{align} x = 1\n", name="t.tex")
    with pytest.raises(ParseError, match=r"t\.tex:1:9: unbalanced '\}'"):
        LatexDocument.from_string("Text {a}}", name="t.tex")


def test_a_nul_byte_in_a_string_is_a_parse_error():
    with pytest.raises(ParseError, match="NUL"):
        LatexDocument.from_string("$x$\x00", name="t.tex")


def test_a_comment_is_never_read_as_a_location():
    # a comment naming an id (the old "% dsm:claim ID" syntax) locates nothing: a claim sits in
    # the paper as written, by its label or an anchor
    doc = LatexDocument.from_string("% dsm:claim a:b\nSome words $x = 1$\n", name="t.tex")
    with pytest.raises(LabelNotFound, match="no \\\\label or anchor with id 'a:b'"):
        doc.display("a:b")
    assert doc.ids() == []


def test_comments_are_stripped_but_escaped_percent_signs_are_not_comments():
    doc = LatexDocument.from_string("% \\begin{align}\n50\\% of $x$ % $y$\n$x = 2$\n")
    assert [m[0] for m in doc.inline_math()] == ["x", "x = 2"]


def test_an_anchored_id_in_a_file_without_its_anchor_is_label_not_found():
    # ssm:imag is anchored to eq:SMC_periodic_frequency, which this file does not contain
    doc = LatexDocument.from_string("\\begin{equation} x = 1 \\label{eq:other} \\end{equation}\n",
                                    name="t.tex", anchors=PAPER_ANCHORS)
    with pytest.raises(LabelNotFound):
        doc.display("ssm:imag")


def test_a_label_after_a_split_block_gives_the_whole_equation():
    doc = LatexDocument.from_string(
        "\\begin{equation}\n\\begin{split}\na &= b + c \\\\\n  &= d\n\\end{split}\n\\label{eq:s}\n"
        "\\end{equation}\n", name="t.tex")
    d = doc.display("eq:s")
    assert d.kind == "display" and d.rows == ("a &= b + c", "&= d")
    assert d.parts().relations == ["=", "="]


def test_verbatim_text_does_not_count_for_brace_balance():
    doc = LatexDocument.from_string("\\verb|{| and \\begin{verbatim}}}\\end{verbatim}\n"
                                    "\\begin{equation} x = 1 \\label{v:x} \\end{equation}\n")
    assert doc.display("v:x").parts().relations == ["="]
