"""``dsm region PAPER``: a region map declared in the paper's claims file (``[[regions]]``),
read by :mod:`dsm_symbolic.reading.claimsfile.regions`; the first paper's Remark 2 map through it."""

import json
from fractions import Fraction
from pathlib import Path

import pytest

from dsm_symbolic.cli import main

ROOT = Path(__file__).resolve().parents[1]
FIRST = ROOT / "proofs" / "paper" / "paper.tex"

TEX = r"""\documentclass{article}
\begin{document}
The design is admissible where $a + b < 1$ and $a b < \frac{1}{8}$.
\begin{equation}
  c = a + b \label{eq:c}
\end{equation}
\end{document}
"""

CLAIMS = """
[symbols]
a = "real"
b = "real"
c = "real"

[[definitions]]
latex = 'q := a b'

[[claims]]
id = "c"
kind = "identity"
at = "eq:c"
equals = 'b + a'

[[regions]]
id = "design"
where = "Sec. 1"
box = { a = ["0", "1"], b = ["0", "1"] }
let = { S = 'a + b' }
values = VALUES
[regions.predicates]
sum = 'S < 1'
both = 'S < 1 \\land q < \\frac{1}{8}'  # q: the paper's definition
"""


def _paper(tmp_path, claims=CLAIMS, values="{}"):
    (tmp_path / "paper.tex").write_text(TEX)
    (tmp_path / "claims.toml").write_text(claims.replace("VALUES", values))
    return tmp_path / "paper.tex"


def _map(tmp_path, paper, *extra):
    out = tmp_path / "map.json"
    assert main(["region", str(paper), "--depth", "8", "--out", str(out), "--quiet", *extra]) == 0
    return json.loads(out.read_text())["maps"]


def test_the_map_is_sound_and_a_false_edit_swaps_true_and_false(tmp_path):
    paper = _paper(tmp_path)
    maps = _map(tmp_path, paper)
    m = maps["sum"]
    true, undecided = Fraction(m["areas_exact"]["true"]), Fraction(m["areas_exact"]["undecided"])
    assert true <= Fraction(1, 2) <= true + undecided and true > Fraction(2, 5)
    for box in m["true_boxes"]:  # a + b < 1 at the box's far corner: everywhere on it
        assert sum(Fraction(hi) for _lo, hi in box) <= 1
    for box in m["false_boxes"]:
        assert sum(Fraction(lo) for lo, _hi in box) >= 1
    # the conjunction is true on less of the plane than either part
    assert Fraction(maps["both"]["areas_exact"]["true"]) < true
    # the negation (S >= 1): what was proved true is proved false, box for box
    (tmp_path / "claims.toml").write_text(CLAIMS.replace("VALUES", "{}").replace("sum = 'S < 1'", "sum = 'S \\ge 1'"))
    flipped = _map(tmp_path, paper)["sum"]
    assert flipped["false_boxes"] == m["true_boxes"] and flipped["true_boxes"] == m["false_boxes"]


def test_an_equivalent_rewrite_gives_the_same_map(tmp_path):
    paper = _paper(tmp_path)
    m = _map(tmp_path, paper)["sum"]
    (tmp_path / "claims.toml").write_text(CLAIMS.replace("VALUES", "{}").replace("sum = 'S < 1'", "sum = '1 > b + a'"))
    assert _map(tmp_path, paper)["sum"]["true_boxes"] == m["true_boxes"]


def test_a_value_outside_its_declaration_is_refused(tmp_path, capsys):
    claims = CLAIMS.replace('c = "real"', 'c = "positive"').replace("sum = 'S < 1'", "sum = 'S < c'")
    paper = _paper(tmp_path, claims, '{ c = "-2" }')
    assert main(["region", str(paper)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "values.c: -2 is not positive" in err


def test_domain_narrows_the_box_and_values_fix_a_symbol(tmp_path):
    claims = CLAIMS.replace("sum = 'S < 1'", "sum = 'S < c'")
    paper = _paper(tmp_path, claims, '{ c = "2" }')
    m = _map(tmp_path, paper, "--domain", "a=0:1/2")["sum"]
    assert m["box"] == {"a": ["0", "1/2"], "b": ["0", "1"]}
    assert Fraction(m["areas_exact"]["true"]) == 1  # a + b <= 3/2 < 2 on the whole box


def test_domain_stays_inside_a_declared_parameter(tmp_path, capsys):
    paper = ROOT / "examples" / "papers" / "super_twisting" / "paper.tex"
    assert main(["region", str(paper), "--domain", "k1=-1:1", "--out", str(tmp_path / "m.json")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "k1=-1:1" in err and "k1 is positive" in err


@pytest.mark.parametrize("edit, words", [
    (lambda t: t.replace('box = { a = ["0", "1"], b = ["0", "1"] }', 'box = { a = ["0", "1"] }'), ["regions[0].box", "two parameters"]),
    (lambda t: t.replace('a = ["0", "1"], b', 'a = ["1", "0"], b'), ["box.a", "empty"]),
    (lambda t: t.replace("sum = 'S < 1'", "sum = 'S < d'"), ["predicates.sum", "symbol d is not declared"]),
    (lambda t: t.replace("sum = 'S < 1'", "sum = 'S'"), ["predicates.sum", "not a relation"]),
    (lambda t: t.replace("sum = 'S < 1'", "sum = 'S < c'"), ["predicates.sum", "symbol c ", "values"]),
    (lambda t: t.replace("let = { S = 'a + b' }", "let = { c = 'a + b' }"), ["let.c", "declared"]),
    (lambda t: t.replace('where = "Sec. 1"', 'colour = "red"'), ["regions[0]", "colour"]),
    (lambda t: t.split("[[regions]]")[0], ["no [[regions]]"]),
    (lambda t: t.replace("sum = 'S < 1'", 'sum = { claim = "nope" }'), ["predicates.sum", "claim nope is not in the file"]),
    (lambda t: t.replace("sum = 'S < 1'", 'sum = { claim = "c" }'), ["predicates.sum", "writes no LaTeX of its own"]),
    (lambda t: t.replace("sum = 'S < 1'", 'sum = { id = "c" }'), ["predicates.sum", "unknown key id (allowed: claim)"]),
    # a declared parameter stays in its declaration (c positive: read as such, e.g. sqrt(c^2) = c)
    (lambda t: t.replace('c = "real"', 'c = "positive"').replace('b = ["0", "1"] }', 'c = ["-1", "1"] }')
     .replace("S = 'a + b'", "S = 'a + c'").replace("a b <", "a c <"), ["box.c", "declared domain", "positive"]),
])
def test_bad_regions_are_one_line_naming_the_key(tmp_path, capsys, edit, words):
    paper = _paper(tmp_path, edit(CLAIMS))
    assert main(["region", str(paper), "--out", str(tmp_path / "m.json")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("dsm region: error:")
    for w in words:
        assert w in err


def test_a_paper_without_claims_file_or_an_unknown_region_is_one_line(tmp_path, capsys):
    (tmp_path / "alone.tex").write_text(TEX)
    assert main(["region", str(tmp_path / "alone.tex")]) == 2
    assert "no claims file" in capsys.readouterr().err
    assert main(["region", str(_paper(tmp_path)), "--region", "other"]) == 2
    err = capsys.readouterr().err
    assert "--region=other" in err and "(design)" in err


def test_the_first_papers_remark2_map_is_declared_in_its_claims_file():
    # the predicates and the box read from proofs/paper/claims.toml are, expression for
    # expression, the ones proofs/remark2.py derives from the loop (so the map is the same)
    from dsm_symbolic.commands.region import paper_region
    from proofs.context import PaperContext
    from proofs.remark2 import DOMAIN, predicates

    r = paper_region(FIRST)
    assert r.id == "remark2" and r.box == dict(DOMAIN)
    derived = predicates(PaperContext.__new__(PaperContext))
    assert set(r.predicates) == set(derived)
    for name, p in derived.items():
        assert r.predicates[name] == p, name


def test_region_and_explain_import_no_python_the_claims_file_names(tmp_path, monkeypatch, capsys):
    # a reviewer's region map or forensics search of a stranger's paper runs no code of theirs:
    # the module the claims file names is importable here, and is never imported
    monkeypatch.syspath_prepend(str(tmp_path))
    (tmp_path / "hostile_claims.py").write_text(
        'from pathlib import Path\nPath(__file__).with_name("IMPORTED").write_text("ran")\n')
    claims = CLAIMS.replace("[symbols]", '[paper]\npython = "hostile_claims"\npython_claims = ["py"]\n\n[symbols]', 1)
    paper = _paper(tmp_path, claims)
    assert main(["region", str(paper), "--depth", "4", "--out", str(tmp_path / "m.json"), "--quiet"]) == 0
    assert main(["explain", str(paper), "--all"]) == 2  # no simulated cell here: one line, no import
    assert "has no simulated table cell" in capsys.readouterr().err
    assert not (tmp_path / "IMPORTED").exists()


def test_predicates_in_derived_quantities_and_definitions_of_an_example_paper(tmp_path):
    # the super-twisting paper: sigmaST and sigmaS are the HB amplitudes its claims define, the
    # comparison the statement of its claim smaller-amplitude, gamma its definition; the paper's sufficient condition is in fact equivalent to the
    # comparison (sigma_ST = mu^2 (gamma^2 k1^2 + 16 k2/pi)^2/(4 gamma^2 k1^2), sigma_S = 2 M mu/pi)
    paper = ROOT / "examples" / "papers" / "super_twisting" / "paper.tex"
    maps = _map(tmp_path, paper)
    smaller, condition = maps["smaller"], maps["condition"]
    assert Fraction(smaller["areas_exact"]["true"]) > Fraction(9, 10)
    assert Fraction(smaller["areas_exact"]["false"]) > 0
    # sound both ways: no box proved true in one map is proved false in the other
    for one, other in ((smaller, condition), (condition, smaller)):
        for box in one["true_boxes"]:
            centre = {n: (Fraction(lo) + Fraction(hi)) / 2 for n, (lo, hi) in zip(one["variables"], box)}
            assert not any(all(Fraction(lo) <= centre[n] <= Fraction(hi)
                               for n, (lo, hi) in zip(other["variables"], fb))
                           for fb in other["false_boxes"])
    # at the example gains k1 = 3/2, k2 = 11/10 the amplitude is the smaller one
    assert any(Fraction(a) <= Fraction(3, 2) <= Fraction(b) and Fraction(c) <= Fraction(11, 10) <= Fraction(d)
               for (a, b), (c, d) in smaller["true_boxes"])
