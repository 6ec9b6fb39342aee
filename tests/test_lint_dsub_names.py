"""dsm lint: an upright ``d`` inside a subscript is part of a name, never a differential; ``e`` is
Euler's number where the paper does not use it as a name; a name given a quantity with a unit
(``T_1 = \\SI{100}{\\milli\\second}``) takes its value in the SI base unit.
"""

from __future__ import annotations

import pytest

from dsm_symbolic.verdicts.lint import NOT_CHECKABLE, REFUTED, VERIFIED
from dsm_symbolic.verdicts.lint.euler import is_euler, is_euler_in
from dsm_symbolic.verdicts.lint.notation import outside_subscripts, rewrite

from _lint import last, lint_text, show


@pytest.mark.parametrize("name", [r"\Omega_{\mathrm{d}}", r"X_{0,\mathrm{d}}", r"\tau_{\mathrm{d}}",
                                  r"\tau_\mathrm{d}", r"\Omega_{\mathrm{h}}"])
@pytest.mark.parametrize("value,verdict", [("5", VERIFIED), ("6", REFUTED)])
def test_an_upright_d_in_a_subscript_is_a_name(tmp_path, name, value, verdict):
    rep = lint_text(tmp_path, f"We find ${name} = 2 + 3 = {value}$.\n")
    assert rep.steps[-1].verdict == verdict, show(rep)
    assert "derivative" not in rep.steps[-1].reason, show(rep)


@pytest.mark.parametrize("math", [r"\frac{\mathrm{d}x}{\mathrm{d}t} = x + x",
                                  r"\int_0^1 x\,\mathrm{d}x = 1/2 + 0",
                                  r"\frac{\mathrm{d}}{\mathrm{d}t} x_{\mathrm{d}} = 2 x_{\mathrm{d}}"])
def test_a_differential_outside_subscripts_is_still_named(tmp_path, math):
    rep = lint_text(tmp_path, f"Then\n\\begin{{equation}}\n  {math}\n\\end{{equation}}\n")
    assert all(s.verdict == NOT_CHECKABLE for s in rep.steps), show(rep)


def test_outside_subscripts_blanks_whole_subscripts():
    assert "d" not in outside_subscripts(r"X_{0,\mathrm{d}} + \tau_\mathrm{d} + x_d + a_{b_{\mathrm{d}}}")
    assert r"\mathrm{d}x" in outside_subscripts(r"\int x_1\,\mathrm{d}x")


DELAY = r"""The pure delay $\tau_d$ contributes only the phase $-\Omega\tau_d$:
$\left|e^{-\mathrm{j}\Omega\tau_d}\right| = %s$, with $\Omega > 0$.
Let $G(p) = \frac{1}{p + 1}$, so that $G(\mathrm{j}\Omega) = \frac{1}{\mathrm{j}\Omega + 1}$.
"""


@pytest.mark.parametrize("error", ["", "The error is $e = -y$. "])
def test_the_modulus_of_a_unit_exponential(tmp_path, error):
    rep = lint_text(tmp_path, error + DELAY % "1")
    step = next(s for s in rep.steps if "e^{" in s.latex)
    assert step.verdict == VERIFIED, show(rep)
    assert "tau_d" in step.reason and "real" in step.reason, show(rep)
    rep = lint_text(tmp_path, error + DELAY % "2")
    step = next(s for s in rep.steps if "e^{" in s.latex)
    assert step.verdict != VERIFIED, show(rep)


def test_a_tracking_error_e_stays_a_name(tmp_path):
    # e is the error: e^2 is its square, not Euler's number squared
    rep = lint_text(tmp_path, "The error is $e = r - y$, and we find $e^2 + e^2 = 2 e^2$ and $e^2 = 2$.\n")
    assert last(rep).verdict != REFUTED and last(rep).verdict != VERIFIED, show(rep)
    assert is_euler([r"e^{-\theta s}", r"\mathrm{e}^{x}"])
    assert not is_euler([r"e = r - y", r"e^{-\theta s}"])
    assert not is_euler([r"V = e^2"])
    assert not is_euler([r"u_{\mathrm{eq}} = k e"])
    assert is_euler([r"u_{\mathrm{eq}} = \omega_e \beta"])  # no letter e of the math
    assert is_euler_in(r"|e^{-\mathrm{j}\Omega\tau}| = 1", "j")
    assert not is_euler_in(r"|e^{-\mathrm{j}\Omega\tau}| = e", "j")
    assert not is_euler_in(r"e^{-\theta s} = 1", "j")


def test_euler_number_in_a_paper_without_an_e_name(tmp_path):
    rep = lint_text(tmp_path, r"We have $e^{x} e^{-x} = 1$ and $\mathrm{e}^{y}\mathrm{e}^{-y} = 1$, while $e^{x} e^{-x} = 2$ is false." "\n")
    assert [s.verdict for s in rep.steps] == [VERIFIED, VERIFIED, REFUTED], show(rep)


@pytest.mark.parametrize("unit,value", [(r"\milli\second", "1/10"), ("ms", "1/10"),
                                        (r"\second", "100"), (r"\rpm", "100")])
def test_a_quantity_beside_a_name_is_its_value_in_the_base_unit(tmp_path, unit, value):
    rep = lint_text(tmp_path, f"Take $T = \\SI{{100}}{{{unit}}}$. Then $T + T = {value} + {value}$.\n")
    assert rep.steps[-1].verdict == VERIFIED, show(rep)


@pytest.mark.parametrize("text", [r"x = \SI{3}{\milli\rpm}", r"x = \SI{3}{\percent}",
                                  r"x + 1 = \SI{3}{\second}"])
def test_a_quantity_lint_cannot_scale_is_not_read(text):
    out, why = rewrite(text)
    assert why and out == text


def test_a_kilogram_is_the_base_unit():
    assert rewrite(r"m = \SI{5}{\kilo\gram}")[0].split() == ["m", "=", "5"]
    assert rewrite(r"m = \SI{5}{\gram}")[0].split() == ["m", "=", "5", "\\times", "10^{-3}"]
