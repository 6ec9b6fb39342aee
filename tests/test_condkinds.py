"""The kinds of printed values against stated conditions (``assignment``) and of an HB frequency
polynomial (``hb_polynomial``), and the first paper's claims written with them and with
``hurwitz``, ``statement`` and ``hb_equation``: each VERIFIED on the paper as shipped, REFUTED on
a false edit of the paper or of the claim, VERIFIED on an equivalent rewrite.

Each case checks one claim (``--label``) of an edited copy of the first paper and its claims file.
"""

import json
import re
import shutil
from pathlib import Path

import pytest

from dsm_symbolic.cli import main

ROOT = Path(__file__).resolve().parents[1]
FIRST = ROOT / "proofs" / "paper"


def _without_python(text):
    """The claims file without its Python claims (``[paper] python``, ``python_claims`` and the
    dependencies on them): the paper's own claims on the generic claims-file path, which reads
    every value from the edited paper and nothing through the Python module's anchors."""
    m = re.search(r'python_claims = \[(.*?)\]\n', text, flags=re.S)
    ids = re.findall(r'"([^"]+)"', m.group(1)) if m else []
    text = re.sub(r'python = "proofs"\npython_claims = \[.*?\]\n', "", text, flags=re.S)
    for i in ids:
        text = text.replace(f'"{i}", ', "").replace(f', "{i}"', "").replace(f'depends_on = ["{i}"]\n', "")
    return text


def _copy(tmp_path, paper=(), claims=()):
    """The first paper and its claims file in ``tmp_path``, each with its (old, new) edits."""
    for name, edits in (("paper.tex", paper), ("claims.toml", claims)):
        text = (FIRST / name).read_text()
        if name == "claims.toml":
            text = _without_python(text)
        for old, new in edits:
            assert old in text, old
            text = text.replace(old, new)  # every occurrence: a value several claims read
        (tmp_path / name).write_text(text)
    shutil.copy(FIRST / "LICENSE.md", tmp_path / "LICENSE.md")
    return tmp_path / "paper.tex"


def _decide(capsys, tmp_path, cid, paper=(), claims=()):
    """The claim's own decision on the edited copy, and its JSON."""
    tex = _copy(tmp_path, paper, claims)
    code = main(["check", str(tex), "--json", "--workers", "1", "--label", cid])
    out, err = capsys.readouterr()
    assert code in (0, 1), err
    row = [c for c in json.loads(out)["claims"] if c["id"] == cid][0]
    return row["decision"], row


def test_the_moved_claims_are_verified_and_are_no_python(capsys, tmp_path):
    text = (FIRST / "claims.toml").read_text()
    assert "python_claims" not in text and "python =" not in text  # the file names no Python
    python = ""
    for cid in ("example:f", "example:stability", "thm1:limit-unreachable", "remark1:unscaled-limit",
                "remark2:hb-polynomial", "hb:convention"):
        assert f'"{cid}"' not in python
        assert f'id = "{cid}"' in text
    decision, row = _decide(capsys, tmp_path, "example:stability")
    assert decision == "VERIFIED"
    # tau in {0.01, 0.1} times the three readings of g (0.98 f, 39.6, -0.98 f)
    assert len(row["extra"]["cases"]) == 6
    assert all(all(v.values()) for v in row["extra"]["cases"].values())
    # the derived side: every condition at every point with its sides evaluated, e.g. the Routh
    # determinant a2 a1 - a0 of s^3 + 60 s^2 + 900 s + 7920 (tau = 0.1, g = 0.98 f): 46080 > 0
    assert "StrictGreaterThan(Integer(46080), Integer(0))" in row["derived_expr"]


#: (claim id, paper edits, claims-file edits): each edit makes the claim false
FALSE = {
    "example value outside f < 0": ("example:f", [("we set $f = -40$", "we set $f = 40$")],
                                    [("math = 'f = -40' }", "math = 'f = 40' }")]),
    "a selection with l = 0": ("example:f", [("we choose $h= -1$ and $l = 1$", "we choose $h= -1$ and $l = 0$")],
                               [("math = 'l = 1' }", "math = 'l = 0' }")]),
    "stated condition (16) edited": ("example:stability",
                                     [(r"f-gl^{-1}h <0 \label{eq:DSM_stability_reduced}",
                                       r"f-gl^{-1}h + 100 <0 \label{eq:DSM_stability_reduced}")], []),
    "a reading of g that is unstable": ("example:stability", [], [("readings = { g = ['-0.98 f'] }",
                                                                   "readings = { g = ['-2 f'] }")]),
    "near the limit, epsilon > 1 allowed": ("thm1:limit-unreachable", [],
                                            [("assume = ['\\tilde{f} < 0', '\\epsilon < 1']",
                                              "assume = ['\\tilde{f} < 0', '\\epsilon < 100']")]),
    "scaling identity": ("remark1:unscaled-limit", [],
                         [("latex = '\\tilde{g} + \\tilde{f} = \\tau (g + f)", "latex = '\\tilde{g} + \\tilde{f} = \\tau (g - f)")]),
    "hb sign convention": ("hb:convention", [],
                           [("= \\frac{1}{N(\\hat{\\sigma})}' }\nmodel = \"ssm\"", "= -\\frac{1}{N(\\hat{\\sigma})}' }\nmodel = \"ssm\"")]),
    "hb polynomial degree": ("remark2:hb-polynomial", [], [("degree = 2\n", "degree = 3\n")]),
    "hb polynomial root count": ("remark2:hb-polynomial", [], [("positive_roots = 1\n", "positive_roots = 2\n")]),
}


def test_a_refuted_assignment_names_the_point_and_the_condition(capsys, tmp_path):
    decision, row = _decide(capsys, tmp_path, "example:f", [("we set $f = -40$", "we set $f = 40$")],
                            [("math = 'f = -40' }", "math = 'f = 40' }")])
    assert decision == "REFUTED"
    assert "f = 40" in row["why"] and "f < 0 fails" in row["why"]
    assert row["counterexample"]["f"] == "40"


#: equivalent rewrites: the claim stays VERIFIED
SAME = {
    "values as fractions": ("example:stability", [(r"$\tau \in \lbrace 0.01\, , 0.1 \rbrace$",
                                                   r"$\tau \in \lbrace \frac{1}{100}\, , \frac{1}{10} \rbrace$")],
                            [(r"math = '\tau \in \lbrace 0.01\, , 0.1 \rbrace'",
                              r"math = '\tau \in \lbrace \frac{1}{100}\, , \frac{1}{10} \rbrace'")]),
    "condition as LaTeX": ("example:stability", [], [('{ label = "eq:DSM_stability_reduced" } ]',
                                                      "'f - \\frac{g h}{l} < 0' ]")]),
    "hb equation with its sides swapped": ("hb:convention", [],
                                           [("latex = 'G_{\\mathrm{S}}(\\imag \\omega_{\\mathrm{p}}) = \\frac{1}{N(\\hat{\\sigma})}'",
                                             "latex = '\\frac{1}{N(\\hat{\\sigma})} = G_{\\mathrm{S}}(\\imag \\omega_{\\mathrm{p}})'")]),
    "near the limit, written 0 < epsilon": ("thm1:limit-unreachable", [],
                                            [("latex = '\\epsilon > 0' }", "latex = '0 < \\epsilon' }")]),
    "scaling identity rewritten": ("remark1:unscaled-limit", [],
                                   [("latex = '\\tilde{g} + \\tilde{f} = \\tau (g + f)",
                                     "latex = '\\tilde{g} + \\tilde{f} = g \\tau + f \\tau")]),
}


@pytest.mark.parametrize("case, verdict", [(k, "REFUTED") for k in sorted(FALSE)]
                         + [(k, "VERIFIED") for k in sorted(SAME)])
def test_a_false_edit_is_refuted_and_a_rewrite_verified(capsys, tmp_path, case, verdict):
    cid, paper, claims = (FALSE if verdict == "REFUTED" else SAME)[case]
    decision, row = _decide(capsys, tmp_path, cid, paper, claims)
    assert decision == verdict, row["why"]


def test_a_condition_no_assignment_fixes_is_undecided(capsys, tmp_path):
    decision, row = _decide(capsys, tmp_path, "example:f", [],
                            [("math = 'l \\neq 0' } ]\nreason = \"the example's parameters as printed",
                              "math = 'l \\neq 0' }, 'a_1 > 0' ]\nreason = \"the example's parameters as printed")])
    # a_1 = l - 2 f l tau is fixed by the values (a definition); a symbol left free is not
    assert decision == "VERIFIED", row["why"]
    decision, row = _decide(capsys, tmp_path, "example:f", [],
                            [("math = 'l \\neq 0' } ]\nreason = \"the example's parameters as printed",
                              "math = 'l \\neq 0' }, 'g < 0' ]\nreason = \"the example's parameters as printed")])
    assert decision == "UNDECIDED" and "g" in row["why"]


@pytest.mark.parametrize("bad, message", [
    ("conditions = [ 'f' ]", "is not a condition"),
    ("hurwitz = [ { model = \"nope\" } ]", "no model named"),
    ("readings = { g = ['2'] }", "not assigned"),
])
def test_bad_assignment_input_is_one_line(capsys, tmp_path, bad, message):
    tex = _copy(tmp_path, claims=[("reason = \"the example's parameters as printed satisfy f < 0 and l != 0\"",
                                   bad + "\nreason = \"the example's parameters as printed satisfy f < 0 and l != 0\"")])
    if bad.startswith("conditions"):
        text = (tmp_path / "claims.toml").read_text()
        start = text.index('id = "example:f"')
        block = text[start:text.index("[[claims]]", start)]
        fixed = block.replace("conditions = [ { after", "#conditions = [ { after").replace(
            "               { after = \"and design parameters\", math = 'l \\neq 0' } ]\n", "")
        (tmp_path / "claims.toml").write_text(text.replace(block, fixed))
    code = main(["check", str(tex), "--json", "--workers", "1", "--label", "example:f"])
    _, err = capsys.readouterr()
    assert code == 2
    assert message in err and len(err.strip().splitlines()) <= 2, err


# ------------------------------------------------------------------ another paper: the kinds are generic

THIRD = ROOT / "examples" / "papers" / "smc_third_order"
EXTRA = '''
[[claims]]
id = "example-values"
kind = "assignment"
at = { after = "section{Example}", math = 'K = 1' }
given = [ { after = "section{Example}", math = '\\tau = 0.01' } ]
conditions = [ { after = "with gain", math = 'K > 0' } ]
hurwitz = [ { model = "smc", polynomial = "loop" } ]

[[claims]]
id = "frequency-polynomial"
kind = "hb_polynomial"
at = { sentence = "which vanishes at", latex = '\\tau > 0' }
model = "smc"
variable = "square"
degree = 1
'''


def _third(capsys, tmp_path, cid, paper=(), claims=()):
    for name, edits in (("paper.tex", paper), ("claims.toml", claims)):
        text = (THIRD / name).read_text() + (EXTRA if name == "claims.toml" else "")
        for old, new in edits:
            assert old in text, old
            text = text.replace(old, new)
        (tmp_path / name).write_text(text)
    code = main(["check", str(tmp_path / "paper.tex"), "--json", "--workers", "1", "--label", cid])
    out, err = capsys.readouterr()
    assert code in (0, 1), err
    return [c for c in json.loads(out)["claims"] if c["id"] == cid][0]


@pytest.mark.parametrize("cid, paper, claims, verdict", [
    ("example-values", [], [], "VERIFIED"),
    # the paper states a condition the printed value misses: K > 2 at K = 1
    ("example-values", [("with gain $K > 0$", "with gain $K > 2$")],
     [("math = 'K > 0'", "math = 'K > 2'")], "REFUTED"),
    # the value printed as a fraction: the same point
    ("example-values", [(r"$\tau = 0.01$ the oscillation", r"$\tau = \frac{1}{100}$ the oscillation")],
     [("math = '\\tau = 0.01'", "math = '\\tau = \\frac{1}{100}'")], "VERIFIED"),
    # Im G_sw = 0 is 3 tau^2 w^2 = 1: degree 1 in w^2, degree 2 in w, one positive root either way
    ("frequency-polynomial", [], [], "VERIFIED"),
    ("frequency-polynomial", [], [('variable = "square"\ndegree = 1', 'variable = "frequency"\ndegree = 2')],
     "VERIFIED"),
    ("frequency-polynomial", [], [('variable = "square"\ndegree = 1', 'variable = "square"\ndegree = 2')],
     "REFUTED"),
    ("frequency-polynomial", [], [("degree = 1\n", "degree = 1\npositive_roots = 0\n")], "REFUTED"),
])
def test_the_kinds_on_another_paper(capsys, tmp_path, cid, paper, claims, verdict):
    row = _third(capsys, tmp_path, cid, paper, claims)
    assert row["decision"] == verdict, row["why"]


@pytest.mark.parametrize("bad, message", [
    ('degree = "two"', "degree"),
    ('variable = "cube"', "is not one of frequency, square"),
])
def test_bad_hb_polynomial_input_is_one_line(capsys, tmp_path, bad, message):
    key = bad.split(" =")[0]
    old = {"degree": "degree = 2\n", "variable": 'variable = "square"\n'}[key]
    tex = _copy(tmp_path, claims=[(old, bad + "\n")])
    code = main(["check", str(tex), "--json", "--workers", "1", "--label", "remark2:hb-polynomial"])
    _, err = capsys.readouterr()
    assert code == 2 and message in err and len(err.strip().splitlines()) <= 2, err
