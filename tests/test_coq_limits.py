"""Limits of rational functions as Coquelicot ``is_lim`` lemmas, checked by coqc (no skips)."""

import pytest
import sympy as sp

from dsm_symbolic.outputs.coq.runner import check, export
from dsm_symbolic.outputs.coq.limits import CoqLimit, limit_hypotheses, limit_text
from dsm_symbolic.outputs.coq.printer import NotExportable

x = sp.Symbol("x", real=True)
a = sp.Symbol("a", real=True)


def test_the_hypotheses_of_a_limit_are_the_denominator_factors_at_the_point():
    F = (a + x) / ((x - a) * (x - 2))
    assert limit_hypotheses(F, x, 0) == [sp.Ne(a, 0)]


def test_a_value_that_is_not_the_function_at_the_point_is_refused():
    with pytest.raises(NotExportable, match="is not the function"):
        limit_text(CoqLimit(id="l", function=(a + x) / (x - 2), var=x, point=1, value=a), "l")


def test_a_denominator_vanishing_at_the_point_is_refused():
    with pytest.raises(NotExportable, match="vanishes"):
        limit_hypotheses(1 / (x - 1), x, 1)


def test_coqc_accepts_a_limit_by_continuity_and_rejects_one_without_its_hypothesis(tmp_path):
    good = CoqLimit(id="lim:good", function=(a + x) / ((x - a) * (x - 2)), var=x, point=0,
                    value=sp.Rational(1, 2), hypotheses=limit_hypotheses((a + x) / ((x - a) * (x - 2)), x, 0))
    bad = CoqLimit(id="lim:bad", function=(a + x) / ((x - a) * (x - 2)), var=x, point=0,
                   value=sp.Rational(1, 2), hypotheses=[])
    export([good, bad], tmp_path)
    res = check(tmp_path, timeout=300)
    assert res["lim:good"]["accepted"] is True, res["lim:good"]["log"]
    assert res["lim:bad"]["accepted"] is False
    text = (tmp_path / "lim_good.v").read_text()
    assert "From Coquelicot Require Import Coquelicot." in text
    assert "is_lim dsm_F" in text and "apply is_lim_continuity" in text
