"""An ``[smc]`` plant given as a transfer function is the plant given by its matrices.

A plant ``b/s^2`` is realized in the coordinates ``x1 = y, x2 = y'`` (``B = (0, b)``, ``C = (1,
0)``), so ``manifold.c = ["c", "1"]`` is ``sigma = y' + c y`` either way, and the orbit cells of a
table are computed from it (tests/test_smc_plant_explain.py; once a lambdified ``C_x`` missed the gain ``b``, which only it held,
and every orbit cell was UNDECIDED with ``NameError: name 'b' is not defined`` as its reason).
A decision that fails inside the checker says so in words, never as a bare Python exception.
"""

from __future__ import annotations

import pytest
import sympy as sp

from dsm_symbolic import cli
from dsm_symbolic.analysis.analyze import analyze
from dsm_symbolic.errors import ModelError
from dsm_symbolic.reading.modelfile.read import loads_model
from dsm_symbolic.verdicts.registry import Registry, run

HEAD = """
[symbols]
b = "positive"
c = "positive"
zeta = "positive"
varpi_n = "positive"
[values]
b = 2
c = 2
zeta = "1/2"
varpi_n = 20
[nonlinearity]
kind = "relay"
[smc]
actuator = '\\frac{\\varpi_n^2}{s^2 + 2\\zeta\\varpi_n s + \\varpi_n^2}'
K = "1"
"""

AS_TF = HEAD + """plant = '\\frac{b}{s^2}'
manifold = { kind = "static", c = ["c", "1"] }
"""

AS_MATRICES = HEAD + """plant = { A = [['0', '1'], ['0', '0']], B = [['0'], ['b']], C = [['1', '0']] }
manifold = { kind = "static", c = ["c", "1"] }
"""


def test_a_transfer_function_plant_composes_the_loop_of_its_matrices():
    tf, mat = loads_model(AS_TF).composed(), loads_model(AS_MATRICES).composed()
    for name in ("A", "B", "C", "C_x"):
        assert getattr(tf, name) == getattr(mat, name), name
    # the reaching law solved for u holds the equivalent control -c x2/b
    b, c = sp.Symbol("b", positive=True), sp.Symbol("c", positive=True)
    x2 = sp.Symbol("x2", real=True)
    assert sp.expand(mat.equivalent_control + c * x2 / b) == 0


def test_the_orbit_of_a_transfer_function_plant_is_computed():
    got = analyze(loads_model(AS_TF))
    ref = analyze(loads_model(AS_MATRICES))
    assert got["cycle"] and got["cycle"][0]["frequency"] == ref["cycle"][0]["frequency"]
    assert float(got["cycle"][0]["frequency"]) == pytest.approx(18.96685562, rel=1e-8)


def test_a_gain_held_by_C_x_alone_has_its_value_in_the_numeric_matrices():
    # the plant output x = b x1 is the only place b occurs in the loop
    text = HEAD.replace("K = \"1\"", "K = \"1\"\nplant = { A = [['0', '1'], ['0', '0']], "
                        "B = [['0'], ['1']], C = [['b', '0']] }\n"
                        "manifold = { kind = \"static\", c = [\"c\", \"1\"] }")
    L = loads_model(text).composed()
    assert sp.Symbol("b", positive=True) in L.parameters()
    A, B, C, Cx = L.numeric(b=2, c=2, zeta=0.5, varpi_n=20)
    assert Cx[0, 0] == 2.0
    with pytest.raises(ModelError, match="parameter without a value: b"):
        L.numeric(c=2, zeta=0.5, varpi_n=20)


def test_a_manifold_of_the_wrong_length_is_a_one_line_error(tmp_path, capsys):
    path = tmp_path / "m.toml"
    path.write_text(AS_TF.replace('c = ["c", "1"]', 'c = ["c"]'))
    assert cli.main(["analyze", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "smc.manifold.c has shape (1, 1), expected (1, 2)" in err


def test_a_manifold_on_the_states_of_a_plant_with_zeros_is_refused():
    with pytest.raises(ModelError, match=r"smc.manifold.c: the plant.s transfer function has zeros \(numerator b\*s \+ b\)"):
        loads_model(AS_TF.replace("\\frac{b}{s^2}", "\\frac{b(s + 1)}{s^2}"))
    # with one state the manifold is a multiple of the output whatever the realization
    one = AS_TF.replace("\\frac{b}{s^2}", "\\frac{b}{s}").replace('["c", "1"]', '["1"]')
    assert loads_model(one).composed().C_x[0, 0] == 1


def _raise_name_error(ctx):
    return undefined_name  # noqa: F821 - the failure under test


def _raise_model_error(ctx):
    raise ModelError("model m: parameter without a value: b")


@pytest.mark.parametrize("decide, words", [
    (_raise_name_error, "the checker failed while deciding this claim in "),
    (_raise_model_error, "model m: parameter without a value: b"),
])
def test_a_failed_decision_says_in_words_what_failed(decide, words):
    reg = Registry()
    reg.claim("c1", section="", where="", statement="", expected="VERIFIED", reason="")(decide)
    (res,) = run(reg, ctx=None)
    assert res.verdict.name == "UNDECIDED"
    why = res.outcome.why
    assert why.startswith(words), why
    assert not why.startswith(("NameError", "ModelError"))
    if decide is _raise_name_error:
        # the innermost frame of the package: the test's own function is outside it
        assert "in verdicts.registry.decide_within" in why and "name 'undefined_name' is not defined" in why



def test_a_failure_in_a_forked_worker_is_said_in_words_too():
    # the traceback does not cross the pipe: the worker puts the failure in words before sending it
    from dsm_symbolic.verdicts.parallel import run_parallel

    import os
    import time

    parent = os.getpid()

    def slow_failure(ctx):
        time.sleep(0.3)  # long enough for the forked worker to take some of the claims
        return undefined_name if os.getpid() != parent else undefined_here  # noqa: F821

    reg = Registry()
    for cid in ("c1", "c2", "c3", "c4"):
        reg.claim(cid, section="", where="", statement="", expected="VERIFIED", reason="")(slow_failure)
    results = run_parallel(reg, lambda: None, workers=2)
    # some claim failed in the worker (its name), some in the parent
    assert any("'undefined_name'" in r.outcome.why for r in results), [r.outcome.why for r in results]
    assert len(results) == 4
    for res in results:
        assert res.outcome.why.startswith("the checker failed while deciding this claim in "), res.outcome.why
        assert "verdicts.registry.decide_within" in res.outcome.why
