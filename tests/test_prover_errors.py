"""Bad input raises ProverError with one line naming the offending piece."""

import pytest
import sympy as sp

from dsm_symbolic.loops import symbols as S
from dsm_symbolic.errors import DsmError, ProverError
from dsm_symbolic.decision.prover.region import classify_region
from dsm_symbolic.decision.prover.core import prove

x, y, z = sp.symbols("x y z", real=True)


@pytest.mark.parametrize("statement, name", [
    (sp.sinh(x) > 0, "sinh"),  # sin, exp, log ... are decided: tests/test_prover_transcendental.py
    (sp.sin(x) * sp.sinh(x) < 1, "sin"),
    (sp.exp(sp.I * x) > 1, "exp"),
    (x ** y > 0, "exponent"),
    (sp.floor(x) < x, "floor"),
])
def test_an_unsupported_function_is_named(statement, name):
    with pytest.raises(ProverError, match=name) as exc:
        prove(statement)
    assert "\n" not in str(exc.value)


def test_exact_and_interval_refuse_more_than_two_variables_and_name_them():
    with pytest.raises(ProverError, match=r"3 free variables \(x, y, z\)"):
        prove(x + y + z > 0, methods=("exact", "interval"))


def test_positive_parameters_do_not_count_as_variables():
    res = prove(S.K * S.tau * (x**2 + y**2 + 1) > 0)
    assert res.verdict == "VERIFIED"


def test_an_integer_symbol_is_refused():
    n = sp.Symbol("n", integer=True)
    with pytest.raises(ProverError, match="n is declared integer"):
        prove(sp.Gt(n**2 + 1, 0, evaluate=False))


def test_an_unknown_method_is_named():
    with pytest.raises(ProverError, match="'magic'"):
        prove(x > 0, methods=("magic",))


def test_a_non_boolean_statement_is_refused():
    with pytest.raises(ProverError, match="not a SymPy relation"):
        prove(x + 1)


def test_a_boolean_symbol_is_refused():
    p = sp.Symbol("p")
    with pytest.raises(ProverError, match="Boolean symbol p"):
        prove(sp.And(p, x > 0))


def test_prover_errors_are_value_errors_and_dsm_errors():
    with pytest.raises(ValueError):
        prove(sp.sinh(x) > 2)
    with pytest.raises(DsmError):
        prove(sp.sinh(x) > 2)


@pytest.mark.parametrize("box, match", [
    ({x: (0, 1), y: (0, 1), z: (0, 1)}, "3 variables"),
    ({x: (1, 0)}, "empty"),
    ({x: (0.5, 1)}, "exact rational"),
    ({x: (0, 1, "<>")}, "flags"),
    ({"x": (0, 1)}, "not a SymPy symbol"),
])
def test_region_boxes_are_checked(box, match):
    with pytest.raises(ProverError, match=match):
        classify_region(x < 1, box, depth=2, progress=False)


def test_a_region_predicate_outside_the_box_variables_is_named():
    with pytest.raises(ProverError, match="y"):
        classify_region(x + y < 1, {x: (0, 1)}, depth=2, progress=False)
