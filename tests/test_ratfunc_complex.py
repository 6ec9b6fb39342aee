"""The factored form of a complex rational function: ``re + I*im``, each part factored over Q,
equal to the expression exactly."""

import pytest
import sympy as sp

from dsm_symbolic.decision.exact.ratfunc import _parts, factor

w, mu, k = sp.symbols("omega mu k", positive=True)
f = sp.Symbol("f", real=True)


@pytest.mark.parametrize("expr", [
    k / (sp.I * w * (1 + sp.I * mu * w) ** 2) - k / (sp.I * w * (1 + sp.I * mu * w)),
    (f + sp.I * w) / (1 - sp.I * f * w) + sp.I,
    sp.I * k,
    (1 + sp.I * w) ** 3 / (w**2 + 1),
])
def test_complex_factor_is_the_same_number(expr):
    got = factor(expr)
    re, im = _parts(expr)
    assert not re.has(sp.I) and not im.has(sp.I)
    assert sp.simplify(sp.expand_complex(got - expr)) == 0
    assert sp.simplify(sp.expand_complex(re + sp.I * im - expr)) == 0


def test_a_symbol_of_unknown_kind_is_left_to_sympy():
    z = sp.Symbol("z")  # may be complex: its real and imaginary parts are not known
    assert _parts(sp.I * z + 1) is None
    assert sp.expand(factor(sp.I * z + sp.I) - sp.I * (z + 1)) == 0
