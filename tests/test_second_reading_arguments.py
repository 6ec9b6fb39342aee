"""The second reader takes a function's parenthesised argument to be exactly that parenthesis.

SymPy's grammar applies ``\\cos`` to a whole expression (``cos: FUNC_COS _expression``), so it
also read ``\\cos(x) - \\sin(x)`` as ``cos(x - sin(x))`` and ``\\cos(x) y`` only as ``cos(x y)``;
a wrong sign inside ``\\Re\\{W(j\\Omega)\\}`` of a delayed loop was then UNDECIDED ("the readers
disagree") rather than REFUTED.  Without parentheses the grammar's readings stay as they were
(``\\cos x + 1`` is either).  The refuted real part: ``tests/test_claimsfile_delay_branch.py``."""

import pytest
import sympy as sp

from dsm_symbolic.reading.latex import second_reader as R

x, y = sp.symbols("x y")


def _readings(latex):
    text, names, calls = R.normalise(latex, {"x": x, "y": y})
    return set(R.read(text, names, calls))


@pytest.mark.parametrize("latex, readings", [
    (r"\cos(x) - \sin(x)", {sp.cos(x) - sp.sin(x)}),
    (r"\cos\left(x\right) - \sin\left(x\right)", {sp.cos(x) - sp.sin(x)}),
    (r"\cos(x) y", {y * sp.cos(x)}),
    (r"\cos(x)^2", {sp.cos(x) ** 2}),
    (r"\cos^2(x) + 1", {sp.cos(x) ** 2 + 1}),
    (r"\sin(x)\cos(y)", {sp.sin(x) * sp.cos(y)}),
    (r"\exp(x) + 1", {sp.exp(x) + 1}),
    (r"\cos((x + y)(x - y))", {sp.cos((x + y) * (x - y))}),
    # without parentheses: the grammar's readings, as before
    (r"\cos x + 1", {sp.cos(x + 1), sp.cos(x) + 1}),
    (r"\cos x y", {sp.cos(x * y)}),
])
def test_a_parenthesised_argument_is_that_parenthesis(latex, readings):
    assert _readings(latex) == readings
