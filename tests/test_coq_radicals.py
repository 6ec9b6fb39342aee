"""Lemmas with square roots and absolute values: an inequality proved through its squared,
rational form, an identity modulo ``sqrt(r)^2 = r``, one root written two ways, and the square
hint of two roots.  Each true lemma is accepted by coqc; the false lemma of the same shape is
never accepted (its tactics fail: NOT PROVED)."""

from __future__ import annotations

import pytest
import sympy as sp

from dsm_symbolic.outputs.coq.items import CoqItem
from dsm_symbolic.outputs.coq.runner import check, export, find_coqc
from dsm_symbolic.outputs.coq.sqineq import square_form
from dsm_symbolic.outputs.coq.squared import squared_item

coqc = pytest.mark.skipif(find_coqc() is None, reason="coqc is not on PATH")

t = sp.Symbol("t", real=True)
c, p, q = sp.symbols("c p q", real=True)  # real only: SymPy keeps sqrt(c (p + q)) whole
x, y, a, b, r = sp.symbols("x y a b r", positive=True)
#: |(2t - 2)/(2t^2 - 5t + 2)| / |sqrt(1 - 2t)|: below 1 for every t < 0, near 1 as t -> 0-
RATIO = sp.Abs((2 * t - 2) / (2 * t ** 2 - 5 * t + 2)) / sp.Abs(sp.sqrt(1 - 2 * t))


def _kernel(tmp_path, item):
    export([item], tmp_path)
    return check(tmp_path, timeout=120, jobs=1)[item.id]


def test_the_square_of_roots_and_absolute_values_in_products_is_rational():
    assert sp.simplify(square_form(RATIO) - (2 * t - 2) ** 2 / ((2 * t ** 2 - 5 * t + 2) ** 2 * (1 - 2 * t))) == 0
    assert square_form(2 * sp.sqrt(x) / y) == 4 * x / y ** 2
    assert square_form(1 + sp.sqrt(x)) is None          # a root in a sum
    assert square_form(x ** sp.Rational(3, 2)) is None  # a root under another power
    assert square_form(sp.sqrt(1 + sp.sqrt(x))) is None  # a root inside a radicand


@coqc
@pytest.mark.parametrize("bound, accepted", [(1, True), (sp.Rational(1, 2), False)])
def test_an_absolute_quotient_over_the_absolute_root_is_bounded_by_squaring(tmp_path, bound, accepted):
    item = CoqItem(id="ratio", statement=sp.StrictLessThan(RATIO, bound, evaluate=False),
                   hypotheses=(sp.StrictLessThan(t, 0),), kind="inequality")
    res = _kernel(tmp_path, item)
    assert res["accepted"] is accepted
    if accepted:
        assert res["methods"]["ratio"] == "squared"
    else:
        assert res["unproved"] is True  # the statement is well formed; no tactic closes it


@coqc
@pytest.mark.parametrize("extra, accepted", [(0, True), (r, False)])
def test_an_identity_with_a_root_in_a_sum_holds_modulo_its_square(tmp_path, extra, accepted):
    st = sp.Eq(sp.Pow(a + sp.sqrt(r), 2, evaluate=False), a ** 2 + 2 * a * sp.sqrt(r) + r + extra,
               evaluate=False)
    item = squared_item("mod", st, [])
    assert item is not None
    assert _kernel(tmp_path, item)["accepted"] is accepted


@coqc
@pytest.mark.parametrize("other, accepted", [(p * c + q * c, True), (p * c + q * c + 1, False)])
def test_one_root_written_two_ways_is_one_atom(tmp_path, other, accepted):
    st = sp.Eq((1 + sp.sqrt(c * (p + q))) / p, (1 + sp.sqrt(other)) / p, evaluate=False)
    item = squared_item("same", st, [sp.StrictLessThan(0, v) for v in (c, p, q)])
    assert item is not None
    assert _kernel(tmp_path, item)["accepted"] is accepted


@coqc
@pytest.mark.parametrize("coef, accepted", [(2, True), (3, False)])
def test_two_roots_of_symbols_give_the_square_of_their_difference(tmp_path, coef, accepted):
    st = sp.LessThan(0, (x + y - coef * sp.sqrt(x) * sp.sqrt(y)) / (x + y), evaluate=False)
    item = CoqItem(id="amgm", statement=st, kind="inequality")
    assert _kernel(tmp_path, item)["accepted"] is accepted


@coqc
@pytest.mark.parametrize("coef, accepted", [(1, True), (4, False)])
def test_a_non_negative_part_of_the_larger_side_is_dropped_before_squaring(tmp_path, coef, accepted):
    larger = (x + y + sp.sqrt(4 * x * y + 1)) / (2 * x * y)
    st = sp.StrictLessThan(coef / (sp.sqrt(x) * sp.sqrt(y)), larger, evaluate=False)
    res = _kernel(tmp_path, CoqItem(id="part", statement=st, kind="inequality"))
    assert res["accepted"] is accepted
    if accepted:
        assert res["methods"]["part"] == "squared"
