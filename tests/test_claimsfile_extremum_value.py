"""A printed minimum or maximum whose bound holds is decided by its true value: the stationary
points in the domain, one shown global, compared with the printed value as a function of the
parameters (extremal.py)."""

import pytest

from _claimsfile import run_paper

PAPER = r"""
\documentclass{article}
\begin{document}
The cost reaches $J^{\min} = \frac{4\mu W\sqrt{\varepsilon}}{\pi\gamma}$.
Correctly it reaches $J^{\min} = \frac{8\mu W\sqrt{\varepsilon}}{\pi\gamma}$.
Rewritten it reaches $J^{\min} = \frac{8\mu W\varepsilon}{\pi\gamma\sqrt{\varepsilon}}$.
The denominator has its minimum $4\zeta^2\omega_n^4(1 - 2\zeta^2)$.
Correctly its minimum is $4\zeta^2\omega_n^4(1 - \zeta^2)$.
Expanded its minimum is $4\zeta^2\omega_n^4 - 4\zeta^4\omega_n^4$.
The gain is largest with the value $a$.
Correctly the gain is largest with $\frac{a}{2}$.
The decay has the least value $0$ over the positive axis.
The shifted square has the smallest value $2 a b - a^2$.
Correctly the shifted square has $b^2$.
The quartic has the floor $0$ there.
The quartic is least at $y = \sqrt{c}$ on the axis.
The shifted square exceeds the value $a^2 + b^2$.
The cost is smallest at $\lambda = \frac{2\sqrt{W\mu}}{\sqrt{\pi\gamma}\,\varepsilon^{1/4}}$.
Wrongly the cost is smallest at $\lambda = \frac{\sqrt{W\mu}}{\sqrt{\pi\gamma}\,\varepsilon^{1/4}}$.
\end{document}
"""

HEAD = r"""
[symbols]
mu = "positive"
W = "positive"
epsilon = { assume = "positive", latex = '\varepsilon' }
lambda = "positive"
zeta = "positive"
omega_n = "positive"
omega = "positive"
x = "positive"
a = "positive"
b = "positive"
y = "real"
c = "real"
Jmin = { assume = "positive", latex = 'J^{\min}' }

[[definitions]]
latex = '\gamma := \frac{2\Gamma(5/4)}{\sqrt{\pi}\,\Gamma(7/4)}'
"""

COST = r"\frac{16\mu^2 W^2}{\pi^2\gamma^2\lambda^2} + \varepsilon\lambda^2"
DENOM = r"(\omega_n^2 - \omega^2)^2 + 4\zeta^2\omega_n^2\omega^2"


def claim(cid, after, math, of, over, find, assume=()):
    where = f"at = {{ after = \"{after}\", math = '{math}' }}"
    extra = "assume = [" + ", ".join(f"'{a}'" for a in assume) + "]\n" if assume else ""
    return (f"\n[[claims]]\nid = \"{cid}\"\nkind = \"extremum\"\n{where}\nof = '{of}'\n"
            f"over = \"{over}\"\nfind = \"{find}\"\n{extra}")


def claims():
    """The claims file's claims, one per sentence of the paper."""
    below = [r"\zeta < \frac{1}{\sqrt{2}}"]
    return "".join((
        claim("cost-wrong", "The cost reaches", r"J^{\min} = \frac{4\mu W\sqrt{\varepsilon}}{\pi\gamma}", COST, "lambda", "min"),
        claim("cost-right", "Correctly it reaches", r"J^{\min} = \frac{8\mu W\sqrt{\varepsilon}}{\pi\gamma}", COST, "lambda", "min"),
        claim("cost-rewritten", "Rewritten it reaches", r"J^{\min} = \frac{8\mu W\varepsilon}{\pi\gamma\sqrt{\varepsilon}}", COST,
              "lambda", "min"),
        claim("denom-wrong", "has its minimum", r"4\zeta^2\omega_n^4(1 - 2\zeta^2)", DENOM, "omega", "min", below),
        claim("denom-right", "Correctly its minimum is", r"4\zeta^2\omega_n^4(1 - \zeta^2)", DENOM, "omega", "min", below),
        claim("denom-rewritten", "Expanded its minimum is", r"4\zeta^2\omega_n^4 - 4\zeta^4\omega_n^4", DENOM, "omega", "min", below),
        claim("max-wrong", "largest with the value", "a", r"\frac{a x}{1 + x^2}", "x", "max"),
        claim("max-right", "Correctly the gain is largest with", r"\frac{a}{2}", r"\frac{a x}{1 + x^2}", "x", "max"),
        claim("decay", "least value", "0", r"\frac{1}{x}", "x", "min"),
        claim("shift-wrong", "has the smallest value", "2 a b - a^2", "(y - a)^2 + b^2", "y", "min"),
        claim("shift-right", "Correctly the shifted square has", "b^2", "(y - a)^2 + b^2", "y", "min"),
        claim("quartic", "the floor", "0", "(x^2 - c)^2", "x", "min"),
        claim("quartic-c", "the floor", "0", "(x^2 - c)^2", "x", "min", ["c > 0"]),
        claim("quartic-at", "is least at", r"y = \sqrt{c}", "(y^2 - c)^2", "y", "argmin"),
        claim("quartic-at-c", "is least at", r"y = \sqrt{c}", "(y^2 - c)^2", "y", "argmin", ["c > 0"]),
        claim("shift-above", "exceeds the value", "a^2 + b^2", "(y - a)^2 + b^2", "y", "min"),
        claim("cost-at", "The cost is smallest at",
              r"\lambda = \frac{2\sqrt{W\mu}}{\sqrt{\pi\gamma}\,\varepsilon^{1/4}}", COST, "lambda", "argmin"),
        claim("cost-at-wrong", "Wrongly the cost is smallest at",
              r"\lambda = \frac{\sqrt{W\mu}}{\sqrt{\pi\gamma}\,\varepsilon^{1/4}}", COST, "lambda", "argmin"),
    ))


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    return run_paper(tmp_path_factory.mktemp("ext"), PAPER, HEAD, claims())


def verdict(out, cid):
    return str(out[cid].verdict)


def test_a_wrong_minimum_is_refuted_with_the_true_value_and_its_argument(out):
    r = out["cost-wrong"]
    assert verdict(out, "cost-wrong") == "REFUTED", r.outcome.why
    # the true value in the paper's own symbols: twice the printed one
    assert r.outcome.extra["true_value"] == "8*W*sqrt(epsilon)*mu/(pi*gamma)"
    assert "the min is 8*W*sqrt(epsilon)*mu/(pi*gamma), attained at lambda = " in r.outcome.why
    # its argument in the paper's constant gamma, and a point of the parameters where they differ
    assert r.outcome.extra["argument"] == {"lambda": "2*sqrt(W)*sqrt(mu)/(sqrt(pi)*epsilon**(1/4)*sqrt(gamma))"}
    assert set(r.outcome.counterexample) == {"W", "epsilon", "mu"}


def test_the_true_minimum_and_a_rewrite_of_it_are_verified(out):
    for cid in ("cost-right", "cost-rewritten", "denom-right", "denom-rewritten"):
        assert verdict(out, cid) == "VERIFIED", (cid, out[cid].outcome.why)


def test_a_wrong_minimum_under_an_assumption_is_refuted_at_a_point(out):
    r = out["denom-wrong"]
    assert verdict(out, "denom-wrong") == "REFUTED", r.outcome.why
    assert r.outcome.extra["argument"] == {"omega": "omega_n*sqrt(1 - 2*zeta**2)"}
    assert r.outcome.extra["true_value"] == "4*omega_n**4*zeta**2*(1 - zeta**2)"
    # the point named satisfies the assumption zeta < 1/sqrt(2)
    from fractions import Fraction
    assert 2 * Fraction(r.outcome.counterexample["zeta"]) ** 2 < 1


def test_a_wrong_maximum_is_refuted_and_the_true_one_verified(out):
    r = out["max-wrong"]
    assert verdict(out, "max-wrong") == "REFUTED", r.outcome.why
    assert r.outcome.extra["true_value"] == "a/2" and r.outcome.extra["argument"] == {"x": "1"}
    assert verdict(out, "max-right") == "VERIFIED", out["max-right"].outcome.why


def test_an_infimum_that_is_not_attained_is_not_a_minimum(out):
    # 1/x > 0 on x > 0: 0 bounds it, no point attains it; the kind's min is an attained value
    r = out["decay"]
    assert verdict(out, "decay") == "REFUTED", r.outcome.why
    assert "strict bound" in r.outcome.why and "infimum" in r.outcome.why


def test_a_value_equal_to_the_true_one_for_some_parameters_only_is_refuted(out):
    # (y - a)^2 + b^2 >= b^2 >= 2ab - a^2, equal only where a = b
    r = out["shift-wrong"]
    assert verdict(out, "shift-wrong") == "REFUTED", r.outcome.why
    assert r.outcome.extra["true_value"] == "b**2" and r.outcome.extra["argument"] == {"y": "a"}
    assert r.outcome.counterexample["a"] != r.outcome.counterexample["b"]
    assert verdict(out, "shift-right") == "VERIFIED"


def test_a_root_real_for_some_parameters_only_does_not_attain(out):
    # (x^2 - c)^2 = 0 at x = sqrt(c): a point of x > 0 only where c > 0; for c <= 0 the
    # infimum c^2 is not attained.  Without the assumption the value is not VERIFIED
    assert verdict(out, "quartic") == "UNDECIDED", out["quartic"].outcome.why
    assert verdict(out, "quartic-c") == "VERIFIED", out["quartic-c"].outcome.why


def test_a_printed_argument_real_for_some_parameters_only_is_not_verified(out):
    # y = sqrt(c) is a point of the real axis only where c >= 0 (for c < 0 the argmin is 0)
    assert verdict(out, "quartic-at") == "UNDECIDED", out["quartic-at"].outcome.why
    assert "not shown real" in out["quartic-at"].outcome.why
    assert verdict(out, "quartic-at-c") == "VERIFIED", out["quartic-at-c"].outcome.why


def test_a_printed_value_above_the_true_minimum_is_refuted_with_it(out):
    r = out["shift-above"]
    assert verdict(out, "shift-above") == "REFUTED", r.outcome.why
    assert r.outcome.extra["true_value"] == "b**2" and "is not the min" in r.outcome.why


def test_an_argmin_shown_by_squares_and_a_wrong_one(out):
    r = out["cost-at"]
    assert verdict(out, "cost-at") == "VERIFIED", r.outcome.why
    assert r.outcome.method == "exact: f - f(x0) factors into real squares"
    wrong = out["cost-at-wrong"].outcome
    assert verdict(out, "cost-at-wrong") == "REFUTED", wrong.why
    # refuted against the true minimum (no prover run on f - f(x0))
    assert wrong.method == "the true min differs (exact: f - f(x0) factors into real squares)"
    assert wrong.extra["argument"] == {"lambda": "2*sqrt(W)*sqrt(mu)/(sqrt(pi)*epsilon**(1/4)*sqrt(gamma))"}
    assert wrong.extra["true_value"] == "8*W*sqrt(epsilon)*mu/(pi*gamma)"


def test_reality_and_squares_are_shown_or_not_claimed():
    import sympy as sp
    from dsm_symbolic.reading.claimsfile.extremal import nonnegative_by_squares, real

    x = sp.Symbol("x", positive=True)
    c, t = sp.Symbol("c", real=True), sp.Symbol("t")
    assert real(sp.sqrt(1 - c**2), [sp.Lt(c, 1), sp.Gt(c, -1)])
    assert not real(sp.sqrt(1 - c**2), [])      # imaginary for |c| > 1
    assert not real(t, [])                      # a symbol of no declared kind
    assert nonnegative_by_squares((x - c)**2 / x, x, [])
    assert not nonnegative_by_squares((x - c)**2 * (x - 2), x, [])
    assert not nonnegative_by_squares((x**2 + sp.I * c)**2, x, [])  # a square of a non-real


def test_a_constant_is_taken_out_only_where_powers_split_exactly():
    import sympy as sp
    from dsm_symbolic.reading.claimsfile.extremal import Spelling

    w, z, g = sp.symbols("w zeta g", positive=True)
    v = sp.gamma(sp.Rational(5, 4)) / sp.pi
    spell = Spelling(None, {g: v})
    assert spell.point(w / sp.sqrt(v)) == w / sp.sqrt(g)
    # sqrt(1 - 2 zeta^2) may be imaginary: no splitting of its powers
    assert spell.point(sp.sqrt((1 - 2 * z**2) / v)) == sp.sqrt((1 - 2 * z**2) / v)
