"""Errors a user can act on: one line, naming the key, the matrix and its shapes, the symbol."""

import pytest

from dsm_symbolic.reading.modelfile import read as MF
from dsm_symbolic.reading.modelfile import grammar as MG
from dsm_symbolic.analysis import analyze as AZ
from dsm_symbolic.errors import DsmError, ModelError, ParseError

SSM = r"""
[symbols]
tau = "positive"
K = "positive"
[values]
tau = "0.01"
K = "1"
[smc]
plant = '\frac{1}{s}'
actuator = '\frac{1}{(\tau s+1)^2}'
manifold = { kind = "static", c = ['1'] }
K = 'K'
"""

DSM = r"""
[symbols]
tau = "positive"
K = "positive"
f = "real"
g = "real"
h = "real"
l = "real"
[values]
tau = "0.01"
K = "1"
f = "-40"
g = "39.6"
h = "-1"
l = "1"
[smc]
plant = '\frac{1}{s}'
actuator = '\frac{1}{(\tau s+1)^2}'
manifold = { kind = "dynamic", f = 'f', g = 'g', h = 'h', l = 'l' }
K = 'K'
"""


def load(text, **kw):
    return MF.loads_model(text, source="m.toml", **kw)


def analyze(text, **kw):
    return AZ.analyze(load(text, **kw), orbit=False)


def one_line(exc):
    msg = str(exc.value)
    assert "\n" not in msg and msg
    return msg


def test_the_two_reference_models_load():
    assert load(SSM).form == "smc"
    assert load(DSM).manifold.kind == "dynamic"


@pytest.mark.parametrize("text,key", [
    (SSM + "\n[extra]\na = 1\n", "extra"),
    (SSM.replace("[smc]", "[smc]\nplnat = '1'"), "smc.plnat"),
    (SSM.replace("kind = \"static\"", "kind = \"static\", d = ['1']"), "smc.manifold.d"),
    (SSM + "\n[nonlinearity]\nkind = \"relay\"\nlimit = \"1\"\n", "nonlinearity.limit"),
    (SSM + "\n[model]\nnmae = \"x\"\n", "model.nmae"),
    ("[loop]\ntransfer_function = '\\frac{1}{s}'\nD = [[0]]\n", "loop.D"),
])
def test_an_unknown_key_is_an_error_naming_the_key(text, key):
    with pytest.raises(ModelError) as exc:
        load(text)
    assert f"unknown key {key}" in one_line(exc)


def test_a_dimension_mismatch_names_the_matrix_and_both_shapes():
    text = "[loop]\nA = [[0, 1], [0, -1]]\nB = [[0], [1], [2]]\nC = [[1, 0]]\n"
    with pytest.raises(ModelError) as exc:
        load(text)
    msg = one_line(exc)
    assert "loop.B" in msg and "(3, 1)" in msg and "(2, 1)" in msg and "loop.A (2, 2)" in msg


def test_a_manifold_row_of_the_wrong_length_names_both_shapes():
    with pytest.raises(ModelError) as exc:
        load(SSM.replace("c = ['1']", "c = ['1', '2']"))
    msg = one_line(exc)
    assert "smc.manifold.c" in msg and "(1, 2)" in msg and "(1, 1)" in msg


def test_a_non_square_a_is_an_error():
    with pytest.raises(ModelError, match=r"loop\.A has shape \(2, 1\)"):
        load("[loop]\nA = [[0], [1]]\nB = [[0], [1]]\nC = [[1, 0]]\n")


def test_a_ragged_matrix_is_an_error():
    with pytest.raises(ModelError, match="ragged matrix: row 2 has 1 entries"):
        load("[loop]\nA = [[0, 1], [0]]\nB = [[0], [1]]\nC = [[1, 0]]\n")


def test_an_unknown_symbol_is_an_error_naming_it_and_where():
    with pytest.raises(ModelError) as exc:
        load(SSM.replace("K = 'K'", "K = '\\beta K'"))
    msg = one_line(exc)
    assert "smc.K" in msg and "unknown symbol beta" in msg


def test_a_value_for_an_undeclared_symbol_is_an_error():
    with pytest.raises(ModelError, match="values.zeta: unknown symbol zeta"):
        load(SSM.replace('K = "1"', 'K = "1"\nzeta = "2"'))


def test_a_parameter_without_a_value_is_an_error_naming_it():
    with pytest.raises(ModelError) as exc:
        analyze(SSM.replace('tau = "0.01"\n', ""))
    assert "parameter without a value: tau" in one_line(exc)


def test_l_zero_is_an_error():
    with pytest.raises(ModelError) as exc:
        load(DSM.replace('l = "1"', 'l = "0"'))
    assert "l=0" in one_line(exc)


def test_a_literal_l_zero_is_an_error():
    with pytest.raises(ModelError, match="l=0"):
        load(DSM.replace("l = 'l'", "l = '0'"))


def test_a_dsm_whose_reduced_dynamics_are_unstable_is_not_hurwitz():
    # f - g h/l = -40 + 50 > 0 (h = -1, l = 1): the sliding dynamics z' = (f - g h/l) z grow
    with pytest.raises(ModelError) as exc:
        analyze(DSM.replace('g = "39.6"', 'g = "50"'))
    assert "sliding dynamics not Hurwitz" in one_line(exc)


def test_a_dsm_outside_the_cubics_hurwitz_region_is_not_hurwitz():
    # f tau < 1/2 but g h/l > 2 (1 - f tau)^2 / tau: Routh-Hurwitz of the cubic fails
    with pytest.raises(ModelError) as exc:
        analyze(DSM.replace('g = "39.6"', 'g = "-2000"').replace('f = "-40"', 'f = "-1"'))
    assert "linear part not Hurwitz" in one_line(exc)


def test_an_unstable_loop_transfer_function_is_not_hurwitz():
    with pytest.raises(ModelError, match="linear part not Hurwitz"):
        analyze("[loop]\ntransfer_function = '\\frac{1}{s(s-1)}'\n")


@pytest.mark.parametrize("value,msg", [
    ('"-0.01"', "must be positive"), ('"abc"', "not an exact decimal"), ('"1/0"', "divides by zero"),
    ("true", "got boolean"), ("[1]", "got array"), ("nan", "not a finite number"),
])
def test_bad_values_are_errors(value, msg):
    with pytest.raises(ModelError, match=msg):
        load(SSM.replace('tau = "0.01"', f"tau = {value}"))


def test_exact_number_reads_decimals_and_rationals_exactly():
    import sympy as sp

    assert MG.exact_number("0.01") == sp.Rational(1, 100)
    assert MG.exact_number("-1/100") == sp.Rational(-1, 100)
    assert MG.exact_number("2e-3") == sp.Rational(1, 500)
    assert MG.exact_number(0.1) == sp.Rational(1, 10)
    assert MG.exact_number(3) == 3


@pytest.mark.parametrize("tf,msg", [
    ("'\\frac{s}{s+1}'", "not strictly proper"), ("'\\tau'", "does not depend on s"),
    ("'\\frac{1}{s'", "unbalanced"), ("'\\sin(s)'", "function"), ("'(s+1)^{1000}'", "exceeds"),
    ("'s^{1/2}'", "not an integer"), ("'\\frac{1}{s^{12}}'", "degree 12 exceeds"),
])
def test_bad_transfer_functions_are_errors(tf, msg):
    with pytest.raises(DsmError) as exc:
        load(SSM.replace("actuator = '\\frac{1}{(\\tau s+1)^2}'", f"actuator = {tf}"))
    assert msg in one_line(exc)


def test_s_in_a_matrix_entry_is_an_error():
    with pytest.raises(ModelError, match="Laplace variable s may appear only"):
        load("[loop]\nA = [['s']]\nB = [[1]]\nC = [[1]]\n")


def test_malformed_toml_is_a_parse_error_with_one_line():
    with pytest.raises(ParseError) as exc:
        load("[loop\ntransfer_function = 1")
    assert "malformed TOML" in one_line(exc)


def test_both_forms_or_none_is_an_error():
    with pytest.raises(ModelError, match="exactly one of"):
        load(SSM + "\n[loop]\ntransfer_function = '\\frac{1}{s}'\n")
    with pytest.raises(ModelError, match="found none"):
        load("[symbols]\n")


def test_a_nonlinearity_needs_its_parameter():
    with pytest.raises(ModelError, match="missing key hysteresis"):
        load(SSM + "\n[nonlinearity]\nkind = \"relay_hysteresis\"\n")
    with pytest.raises(ModelError, match="unknown kind"):
        load(SSM + "\n[nonlinearity]\nkind = \"dead_band\"\n")
    with pytest.raises(ModelError, match="missing key slope"):  # a kind since issue 24
        load(SSM + "\n[nonlinearity]\nkind = \"dead_zone\"\n")


def test_cli_reports_a_model_error_as_one_line_with_exit_code_2(tmp_path, capsys):
    from dsm_symbolic.cli import main

    p = tmp_path / "bad.toml"
    p.write_text("[loop]\nA = [[0, 1], [0, -1]]\nB = [[0], [1], [2]]\nC = [[1, 0]]\n")
    assert main(["analyze", str(p)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("dsm analyze: error: matrix loop.B has shape (3, 1)")


def test_cli_reports_a_missing_file_with_exit_code_2(tmp_path, capsys):
    from dsm_symbolic.cli import main

    assert main(["analyze", str(tmp_path / "nope.toml")]) == 2
    assert "cannot read" in capsys.readouterr().err


def test_cli_rejects_a_bad_set_option(capsys):
    from dsm_symbolic.cli import main

    assert main(["analyze", "examples/paper_ssm.toml", "--set", "tau"]) == 2
    assert "expected NAME=VALUE" in capsys.readouterr().err


def test_an_unknown_kind_given_as_a_huge_array_is_named_by_its_first_characters_as_str_writes_them():
    from dsm_symbolic.reading.modelfile.grammar import _prefix

    row = ["1"] * 500
    huge = [row] * 500
    full = str(huge)  # written out once here, for the comparison
    with pytest.raises(ModelError) as exc:
        MF.model_from_dict({"loop": {"transfer_function": "\\frac{1}{s}"}, "nonlinearity": {"kind": huge}})
    assert f"unknown kind {full[:30]!r}" in str(exc.value)
    own = {}
    own["a"] = own
    loop = []
    loop.append(loop)
    for value in (own, loop, (1,), (), [1.5, None, ("x", 2)], {"k": [{"j": 0}]}, "text", 7):
        for n in (1, 6, 30, 300):
            assert _prefix(value, n) == str(value)[:n], (value, n)
    assert all(_prefix(huge, n) == full[:n] for n in (1, 30, 5000))
