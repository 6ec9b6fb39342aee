"""Bad and hostile claims files: one line naming the thing and its value, exit code 2, no
traceback, no side effect; and the claims file is found beside the paper."""

import os
import shutil
from pathlib import Path

import pytest

from dsm_symbolic.cli import main

PAPER = Path(__file__).resolve().parent.parent / "examples" / "papers" / "smc_third_order" / "paper.tex"

HEAD = """
[symbols]
tau = { assume = "positive" }
K = { assume = "positive", example = "1" }
[models.smc]
smc = { plant = '\\frac{1}{s}', actuator = '\\frac{1}{(\\tau s+1)^3}', manifold = { kind = "static", c = ["1"] }, K = "K" }
"""

SENTINEL = f"/tmp/dsm_claimsfile_sentinel_{os.getpid()}"

BAD = {
    "unknown kind": ('[[claims]]\nid = "x"\nkind = "theorem"\nat = "eq:G"\n', "unknown kind 'theorem'"),
    "label not in the paper": ('[[claims]]\nid = "x"\nkind = "transfer_function"\nat = "eq:nowhere"\nmodel = "smc"\n',
                               "label eq:nowhere is not in the paper"),
    "model that does not exist": ('[[claims]]\nid = "x"\nkind = "transfer_function"\nat = "eq:G"\nmodel = "dsm"\n',
                                  "no model named dsm"),
    "malformed LaTeX": ('[[claims]]\nid = "x"\nkind = "identity"\nat = "eq:G"\nequals = \'\\frac{1}{\'\n', "claim x.equals"),
    "python payload in LaTeX": (f'[[claims]]\nid = "x"\nkind = "identity"\nat = "eq:G"\n'
                                f'equals = "__import__(\'os\').system(\'touch {SENTINEL}\')"\n', "claim x.equals"),
    "python payload in a model": (f'[models.evil]\nloop = {{ transfer_function = "__import__(\'os\').system(\'touch {SENTINEL}\')" }}\n'
                                  '[[claims]]\nid = "x"\nkind = "transfer_function"\nat = "eq:G"\nmodel = "evil"\n',
                                  "models.evil"),
    "undeclared symbol": ('[[claims]]\nid = "x"\nkind = "identity"\nat = "eq:G"\nequals = "q"\n',
                          "symbol q is not declared"),
    "unknown key": ('[[claims]]\nid = "x"\nkind = "identity"\nat = "eq:G"\nequal = "1"\n', "unknown key equal"),
    "bad expected verdict": ('[[claims]]\nid = "x"\nkind = "identity"\nat = "eq:G"\nexpected = "TRUE"\n',
                             "unknown verdict TRUE"),
    "erratum without a reason": ('[[claims]]\nid = "x"\nkind = "identity"\nat = "eq:G"\nexpected = "REFUTED"\n',
                                 "needs a reason"),
    "phrase not in the paper": ('[[claims]]\nid = "x"\nkind = "value"\nat = { after = "no such phrase", math = "1" }\nexact = "1"\n',
                                "no such phrase"),
    "malformed TOML": ('[[claims]\nid = \n', "malformed TOML"),
    "table row without a value": ('[[claims]]\nid = "t"\nkind = "table"\ntable = "tab:values"\nmodel = "smc"\n'
                                  'rows = [{ row = 2, values = { K = "2" } }]\ncolumns = []\n',
                                  "parameter without a value: tau"),
    "nonpositive example": ('[symbols.z]\nassume = "positive"\nexample = "-1"\n[[claims]]\nid = "x"\nkind = "table"\n'
                            'table = "tab:values"\nrows = [{row = 2, values = {z = "-1"}}]\ncolumns = []\nmodel = "smc"\n',
                            "z=-1 must be positive"),
    "two table claims with the same cell ids": (
        ''.join(f'[[claims]]\nid = "t{k}"\nprefix = "t"\nkind = "table"\ntable = "tab:values"\nmodel = "smc"\n'
                'rows = [{ row = 2, name = "r", values = { tau = "1/100" } }]\n'
                'columns = [{ column = 3, name = "a", quantity = "hb_amplitude" }]\n' for k in (1, 2)),
        "claim t2: claim id t:r:a is given twice"),
    "a table prefix that is not an id": ('[[claims]]\nid = "t"\nprefix = "t t  t"\nkind = "table"\ntable = "tab:values"\n'
                                         'model = "smc"\nrows = []\ncolumns = []\n', "prefix: 't t  t' is not an id"),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_a_bad_claims_file_is_one_line_and_exit_code_2(name, tmp_path, capsys):
    body, needle = BAD[name]
    head = HEAD if not name.startswith("malformed TOML") else ""
    f = tmp_path / "bad.toml"
    f.write_text(head + body)
    code = main(["check", str(PAPER), "--claims", str(f)])
    err = capsys.readouterr().err
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err
    assert lines[0].startswith("dsm check: error: ")
    assert needle.replace("'", "") in lines[0].replace("'", "")
    assert not os.path.exists(SENTINEL)


def test_a_missing_claims_file_is_an_error(tmp_path, capsys):
    assert main(["check", str(PAPER), "--claims", str(tmp_path / "none.toml")]) == 2
    assert "no such claims file" in capsys.readouterr().err


def test_the_claims_file_beside_the_paper_is_found(tmp_path, capsys):
    for name in ("paper.tex", "claims.toml"):
        shutil.copy(PAPER.parent / name, tmp_path / name)
    (tmp_path / "claims.toml").rename(tmp_path / "paper.claims.toml")
    code = main(["check", str(tmp_path / "paper.tex"), "--json", "--workers", "1"])
    import json

    doc = json.loads(capsys.readouterr().out)
    assert code == 0
    assert doc["totals"]["claims"] == 22 and doc["totals"]["as_expected"] == 22


def test_gamma_is_the_gamma_function_not_a_product(tmp_path):
    from dsm_symbolic.reading.claimsfile.mathtext import Notation
    from dsm_symbolic.reading.claimsfile.schema import loads

    import sympy as sp

    n = Notation(loads('[symbols]\nx = "positive"\n[[claims]]\nid = "c"\nkind = "identity"\nat = "e"\n'))
    g = n.expr(r"\frac{2\Gamma(5/4)}{\sqrt{\pi}\Gamma\left(7/4\right)}", "test")
    assert g == 2 * sp.gamma(sp.Rational(5, 4)) / (sp.sqrt(sp.pi) * sp.gamma(sp.Rational(7, 4)))
    import math

    assert abs(float(g) - 2 * math.gamma(1.25) / (math.sqrt(math.pi) * math.gamma(1.75))) < 1e-12


LAZY = """
[[claims]]
id = "x"
kind = "identity"
at = { label = "eq:G", row = 9 }
equals = "1"
statement = "a row the display does not have"
where = "eq. (1)"
"""


def test_a_lazily_compiled_claim_fails_the_run_with_its_error_and_never_gets_a_verdict(tmp_path):
    from dsm_symbolic.verdicts import registry as C
    from dsm_symbolic.verdicts.parallel import run_parallel
    from dsm_symbolic.reading.claimsfile.schema import ClaimsFileError
    from dsm_symbolic.reading.claimsfile.build import compile_file
    from dsm_symbolic.errors import ParseError

    shutil.copy(PAPER, tmp_path / "paper.tex")
    (tmp_path / "claims.toml").write_text(HEAD + LAZY)
    with pytest.raises(ClaimsFileError, match="at.row: 9 is not a row"):
        compile_file(tmp_path / "paper.tex", tmp_path / "claims.toml")
    # lazily, the claim is read when it is decided: the same error then, in one or two processes
    reg, ctx = compile_file(tmp_path / "paper.tex", tmp_path / "claims.toml", lazy=True)
    assert [c.id for c in reg] == ["x"]
    with pytest.raises(ParseError, match="at.row: 9 is not a row"):
        C.run(reg, ctx)
    (tmp_path / "claims.toml").write_text(HEAD + LAZY + LAZY.replace('id = "x"', 'id = "y"'))
    reg2, ctx2 = compile_file(tmp_path / "paper.tex", tmp_path / "claims.toml", lazy=True)
    with pytest.raises(ParseError, match="claim x.at.row: 9 is not a row"):
        run_parallel(reg2, lambda: ctx2, workers=2)


def test_a_lazily_compiled_file_checks_a_forensics_declaration_when_the_search_is_set_up(tmp_path):
    from dsm_symbolic.reading.claimsfile.schema import ClaimsFileError
    from dsm_symbolic.reading.claimsfile.build import compile_file
    from dsm_symbolic.reading.claimsfile.forensics import setups

    src = Path(__file__).resolve().parent / "data" / "papers" / "sim_forensics"
    shutil.copy(src / "paper.tex", tmp_path / "paper.tex")
    text = (src / "claims.toml").read_text()
    bad = text[:text.index("[claims.forensics]")] + '[claims.forensics]\nmeasure = "mean"\n'
    (tmp_path / "claims.toml").write_text(bad)
    with pytest.raises(ClaimsFileError, match="forensics.measure: mean is not one of"):
        compile_file(tmp_path / "paper.tex", tmp_path / "claims.toml")
    _, ctx = compile_file(tmp_path / "paper.tex", tmp_path / "claims.toml", lazy=True)
    with pytest.raises(ClaimsFileError, match="forensics.measure: mean is not one of"):
        setups(ctx)
