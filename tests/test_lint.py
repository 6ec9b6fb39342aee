"""dsm lint: every step of every chain is VERIFIED, REFUTED (exact counterexample) or NOT-CHECKABLE."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

import _examples as EX
from dsm_symbolic.errors import ParseError
from dsm_symbolic.verdicts.lint import NOT_CHECKABLE, REFUTED, VERIFIED, lint_file

DATA = Path(__file__).parent / "data" / "lint"
PAPER = Path(__file__).resolve().parents[1] / "proofs" / "paper" / "paper.tex"


def lint_text(tmp_path, body, preamble=""):
    f = tmp_path / "p.tex"
    f.write_text("\\documentclass{article}\n" + preamble + "\\begin{document}\n" + body
                 + "\n\\end{document}\n")
    return lint_file(f)


def verdicts(report):
    return [(s.latex, s.verdict) for s in report.steps]


def test_a_true_chain_is_verified_step_by_step(tmp_path):
    rep = lint_text(tmp_path, r"""
\begin{align}
  (s + 1)^2 (s - 2) &= (s^2 + 2 s + 1)(s - 2) \\
  &= s^3 - 3 s - 2 \label{eq:ok}
\end{align}""")
    assert [s.verdict for s in rep.steps] == [VERIFIED, VERIFIED]
    assert all(s.label == "eq:ok" for s in rep.steps)


def test_a_wrong_step_in_a_chain_is_refuted_and_named_with_an_exact_counterexample(tmp_path):
    rep = lint_text(tmp_path, r"""
\begin{equation}
  \frac{a}{b} + \frac{1}{b} = \frac{a + 1}{b} = \frac{a + 2}{b} \label{eq:bad}
\end{equation}""")
    first, second = rep.steps
    assert first.verdict == VERIFIED
    assert second.verdict == REFUTED and second.label == "eq:bad"
    assert "a + 1" in second.latex and "a + 2" in second.latex
    point = {sp.Symbol(k): sp.Rational(v) for k, v in second.counterexample.items()}
    lhs = (sp.Symbol("a") + 1) / sp.Symbol("b")
    rhs = (sp.Symbol("a") + 2) / sp.Symbol("b")
    assert lhs.subs(point) != rhs.subs(point)


def test_a_display_that_continues_the_one_before_is_named_not_decided(tmp_path):
    rep = lint_text(tmp_path, r"""
\begin{equation} a = (x + 1)^2 \end{equation}
\begin{equation} = x^2 + 2 x + 1 = x^2 + 2 x + 1 \end{equation}""")
    lead = [s for s in rep.steps if s.reason.startswith("continues")]
    assert len(lead) == 1 and lead[0].verdict == NOT_CHECKABLE
    assert rep.steps[-1].verdict == VERIFIED


def test_the_fixture_paper_with_a_wrong_factor_is_caught(tmp_path):
    rep = lint_file(DATA / "wrong_factor.tex")
    refuted = [s for s in rep.steps if s.verdict == REFUTED]
    assert [s.label for s in refuted] == ["eq:gain", ""]
    assert "4 K" in refuted[0].latex
    assert "1.97" in refuted[1].latex
    by_label = {s.label: s.verdict for s in rep.steps if s.label and s.verdict == VERIFIED}
    assert by_label.get("eq:expand") == VERIFIED and by_label.get("eq:scaled") == VERIFIED
    assert by_label.get("eq:ineq") == VERIFIED


def test_a_value_with_a_unit_is_not_taken_as_a_definition(tmp_path):
    rep = lint_text(tmp_path, r"With $\tau = 0.01\,\mathrm{s}$ we get $\tau s + 1 = 0.01 s + 1 = s/100 + 1$.")
    d, first, second = rep.steps
    assert d.verdict == NOT_CHECKABLE and "unit" in d.reason
    assert first.verdict == NOT_CHECKABLE and second.verdict == VERIFIED


def test_a_definition_is_used_from_where_it_is_made(tmp_path):
    rep = lint_text(tmp_path, r"""
We choose $\tilde{f} := f \tau$, so that
\begin{equation}
  \tilde{f} - 2 = f \tau - 2
\end{equation}""")
    d, step = rep.steps
    assert d.method == "definition"
    assert step.verdict == VERIFIED and "ftilde = f*tau" in step.definitions[0]


def test_the_newcommand_and_declaremathoperator_of_the_paper_are_read(tmp_path):
    rep = lint_text(tmp_path, r"$\ft^2 - 1 = (\ft - 1)(\ft + 1) = \ft^2 - 1$ and $\imag^2 = -1$",
                    preamble="\\newcommand{\\ft}{\\tilde{f}}\n\\DeclareMathOperator{\\imag}{i}\n")
    assert [s.verdict for s in rep.steps] == [VERIFIED, VERIFIED, VERIFIED]


def test_printed_decimals_are_accepted_when_they_round_correctly_and_refuted_otherwise(tmp_path):
    rep = lint_text(tmp_path, r"With $\tau = 0.1$ the amplitude is $2 \tau / \pi = 0.0637$, "
                              r"not $2 \tau / \pi = 0.0640$.")
    assert [s.verdict for s in rep.steps] == [NOT_CHECKABLE, VERIFIED, REFUTED]


def test_an_inequality_is_verified_under_the_papers_sign_facts_and_never_refuted(tmp_path):
    rep = lint_text(tmp_path, r"""Let $x < 0$. Then
\begin{equation} x^2 - 3 x > 0 \end{equation}
and the condition
\begin{equation} y^2 - 3 y + 2 > 0 \end{equation}""")
    fact, ineq, cond = rep.steps
    assert fact.verdict == NOT_CHECKABLE
    assert ineq.verdict == VERIFIED and "x < 0" in ineq.reason
    assert cond.verdict == NOT_CHECKABLE and "y = " in cond.reason


def test_unknown_notation_is_never_refuted():
    rep = lint_file(DATA / "unknown_notation.tex")
    assert rep.counts[REFUTED] == 0
    reasons = {s.latex: s.reason for s in rep.steps if s.verdict == NOT_CHECKABLE}
    assert any("macro with arguments" in r for r in reasons.values())
    assert any("not defined in the paper" in r for r in reasons.values())
    assert any("imaginary unit" in r for r in reasons.values())
    assert any("approximation" in r for r in reasons.values())
    assert any("function application" in r for r in reasons.values())
    later = [s for s in rep.steps if s.latex == r"2\tau/\pi = 0.0637"]
    assert later and later[0].verdict == NOT_CHECKABLE and not later[0].definitions
    assert any("derivative" in r for r in reasons.values())
    assert any("several alignment columns" in r for r in reasons.values())


@pytest.mark.parametrize("body, why", [
    (r"$e^{2} = e e = e^2 + 0 = 2 e$", None),                      # e is a name: 2e != e^2
    (r"$(1 + i)^2 = 1 + 2 i + i^2 = 2 i$", "imaginary unit"),
    (r"$x = \sigma + 2 = \hat\sigma + 2$", "different names"),
    (r"$0 = x^2 - 1 = (x - 1)^2$", "equation being solved"),
    (r"$x = \frac{1}{s} + 1 = G(s) + 1 = \frac{2}{s}$", "function"),
    (r"$y = \tau(x + 1) = \tau(x) + 2 \tau(1)$", "function application"),
    (r"$y = \Gamma(2) = 2 \Gamma(1)$", "function application"),
    (r"$y = x[1] + x[2] = x[3]$", "index"),
    (r"$y = (sI - A)^{-1} B = B (sI - A)^{-1}$", "capital-letter names"),
    (r"$y = x^\top P x = P x^2$", "transpose"),
    (r"$y = 1/2\pi = \pi/2$", "grouping is ambiguous"),
    (r"$y = 1\frac{1}{2} = 1.5$", "mixed number"),
    (r"$y = 2 \tau \mathrm{s} = 2 s \tau + 1$", "unit"),
    (r"since~$1/3 + 1/6 + 1/2 = 0$ in~$\mathbb{Q}/\mathbb{Z}$", "another structure"),
])
def test_steps_that_may_be_misread_are_not_checkable(tmp_path, body, why):
    rep = lint_text(tmp_path, body)
    if why is None:  # Euler's e is transcendental: a false polynomial identity in e stays false
        assert rep.steps[-1].verdict == REFUTED
        return
    assert REFUTED not in {s.verdict for s in rep.steps}
    last = rep.steps[-1]  # each case ends in the step that may be misread
    assert last.verdict == NOT_CHECKABLE and why in last.reason, last


def test_a_paper_in_the_style_of_sliding_mode_control_has_nothing_refuted():
    rep = lint_file(DATA / "smc_style.tex")
    assert rep.counts[REFUTED] == 0
    by_latex = {s.latex: s for s in rep.steps}
    assert by_latex["(T s + 1)^2 s + k = T^2 s^3 + 2 T s^2 + s + k"].verdict == VERIFIED
    assert by_latex["2T/\\pi = 0.0064"].verdict == VERIFIED  # 0.00636... rounds to 0.0064
    ts = by_latex["t_\\mathrm{r} \\le \\frac{|\\sigma(0)|}{K - D}"]
    assert ts.verdict == NOT_CHECKABLE
    assert not any(f.startswith("t_r") for f in rep.facts)  # sigma(0) is not the number 0


def test_hostile_latex_gives_not_checkable_steps_and_nothing_else():
    rep = lint_file(DATA / "hostile.tex")
    assert rep.steps and all(s.verdict == NOT_CHECKABLE for s in rep.steps)
    reasons = " ".join(s.reason for s in rep.steps)
    for word in ("\\write", "\\input", "subscript on something that is not a symbol", "more than 6 digits", "number too large",
                 "nesting deeper", "does not end"):
        assert word in reasons


def test_a_missing_file_is_a_parse_error(tmp_path):
    with pytest.raises(ParseError, match="does not exist"):
        lint_file(tmp_path / "nope.tex")


def test_an_unbalanced_file_is_a_parse_error(tmp_path):
    f = tmp_path / "bad.tex"
    f.write_text("\\begin{document}\n$x = {1$\n\\end{document}\n")
    with pytest.raises(ParseError):
        lint_file(f)


def test_the_first_paper_refutes_only_the_printed_0_98_f_equal_39_6():
    rep = lint_file(PAPER)
    refuted = [s for s in rep.steps if s.verdict == REFUTED]
    assert [s.latex for s in refuted] == ["0.98 f = 39.6"]
    assert any("f = -40" in d for d in refuted[0].definitions)
    verified = {s.latex for s in rep.steps if s.verdict == VERIFIED}
    assert any(t.startswith(r"\left(2\tilde{f}^2-5\tilde{f}+2\right) >") for t in verified)


def test_the_json_is_deterministic():
    a = lint_file(DATA / "wrong_factor.tex").to_json()
    b = lint_file(DATA / "wrong_factor.tex").to_json()
    assert a == b and a["counts"][REFUTED] == 2


def test_random_true_chains_are_verified_and_a_doubled_last_form_is_refuted(tmp_path):
    """Printed by SymPy's LaTeX printer: a rational function, its expansion and its factored
    form (all equal), then the same function against twice its factored form (false)."""
    import random

    x, y, tau = sp.symbols("x y tau")
    rng = random.Random(20261217)

    def poly():
        return 1 + sum(rng.randint(-3, 3) * x ** rng.randint(0, 2) * y ** rng.randint(0, 2)
                       * tau ** rng.randint(0, 1) for _ in range(3))

    # 12 random functions in the full profile (tests/_examples.py), 3 in a quick run: every one
    # takes the same path (print, expand, factor, lint), a fresh function each time
    for k in range(EX.examples(12, floor=3)):
        e = poly() * poly() / (poly() ** 2 + 1)
        forms = [sp.latex(e), sp.latex(sp.expand(e)), sp.latex(sp.factor(e))]
        body = ("\\begin{align}\n a &= " + " \\\\\n &= ".join(forms) + "\n\\end{align}\n"
                "\\begin{align}\n b &= " + forms[0] + " \\\\\n &= " + sp.latex(2 * sp.factor(e))
                + "\n\\end{align}")
        (tmp_path / f"{k}").mkdir()
        f = tmp_path / f"{k}" / "p.tex"
        f.write_text("\\begin{document}\n" + body + "\n\\end{document}\n")
        steps = lint_file(f).steps
        assert [s.verdict for s in steps] == [NOT_CHECKABLE, VERIFIED, VERIFIED, NOT_CHECKABLE,
                                              REFUTED], body
        point = {sp.Symbol(n): sp.Rational(v) for n, v in steps[-1].counterexample.items()}
        plain = {s: sp.Symbol(s.name) for s in e.free_symbols}
        e_plain = e.xreplace(plain)
        value = e_plain.subs(point)  # an exact rational: the two sides are value and 2 value
        assert value.is_Rational and value != 0
