"""The hurwitz kind and the corrected field on a small paper written here: an integrator through
a first-order actuator 1/(T s + 1) with the dynamic manifold z' = a z + b x, sigma = c z + d x.

By hand (states z, x, xi; u = -(K sign(sigma) + c a z + c b x)/d into the actuator):
det(sI - A) = s (s^2 + (1/T - a) s + (b c - a d)/(d T)), so the loop's polynomial is, times d T,
d T s^2 + d (1 - a T) s + b c - a d, Hurwitz iff a T < 1 and (b c - a d)/d > 0; on sigma = 0,
x = -c z/d and z' = (a - b c/d) z; the manifold's own pole is s = a.
"""

import pytest
import sympy as sp

from dsm_symbolic.errors import DsmError
from _claimsfile import compile_paper, run_paper

PAPER = r"""
\documentclass{article}
\begin{document}
The filter of the manifold is stable since $a < 0$.
On the manifold $x = -c z/d$, so
\begin{equation}
  \dot z = \left(a - \frac{b c}{d}\right) z \label{eq:motion}
\end{equation}
and not
\begin{equation}
  \dot z = \left(a - \frac{b d}{c}\right) z \label{eq:motion-wrong}
\end{equation}
and the motion obeys
\begin{equation}
  a - \frac{b c}{d} < 0 \label{eq:reduced}
\end{equation}
and, with a wrong sign,
\begin{equation}
  a + \frac{b c}{d} < 0 \label{eq:reduced-wrong}
\end{equation}
The loop is stable iff $d T s^2 + d (1 - a T) s + b c - a d$ is Hurwitz.
A misprint gives $d T s^2 + d (1 + a T) s + b c - a d$ instead.
The Routh-Hurwitz conditions read
\begin{equation}
  a T < 1 \land \frac{b c - a d}{d} > 0 \label{eq:rh}
\end{equation}
or, forgetting the sign of $d$,
\begin{equation}
  a T < 1 \land b c > a d \label{eq:rh-wrong}
\end{equation}
It suffices that $\sign(b) = \sign(c) \land a < 0 \land d > 0$.
The gain is set to $k = 0.5 m = 2.5$ for the example.
The actuator alone gives the polynomial $(T s + 1)^2$ of the open loop.
We also find
\begin{equation}
  (a + 1)^2 = a^2 + 1 \label{eq:square}
\end{equation}
\end{document}
"""

HEAD = r"""
[symbols]
a = { assume = "real", example = "-2" }
b = { assume = "real", example = "1" }
c = { assume = "real", example = "-1" }
d = { assume = "nonzero", example = "1" }
T = { assume = "positive", example = "1/10" }
K = { assume = "positive", example = "1" }
k = "real"
m = "real"
z = "real"
zdot = { assume = "real", latex = ['\dot z'] }

[models.dsm]
smc = { plant = '\frac{1}{s}', actuator = '\frac{1}{T s + 1}', manifold = { kind = "dynamic", f = "a", g = "b", h = "c", l = "d" }, K = "K" }
nonlinearity = { kind = "relay" }

[models.open]
loop = { transfer_function = '\frac{1}{s (T s + 1)^2}' }
nonlinearity = { kind = "relay" }
"""


def _compile(tmp_path, claims):
    return compile_paper(tmp_path, PAPER, HEAD, claims)


def _run(tmp_path, claims):
    return run_paper(tmp_path, PAPER, HEAD, claims)


def _claim(cid, at, extra=""):
    return f'[[claims]]\nid = "{cid}"\nkind = "hurwitz"\nmodel = "dsm"\nat = {at}\n{extra}\n'


POLY = "{ after = \"The loop is stable iff\", math = 'd T s^2 + d (1 - a T) s + b c - a d' }"
MISPRINT = "{ after = \"A misprint gives\", math = 'd T s^2 + d (1 + a T) s + b c - a d' }"


def test_the_printed_characteristic_polynomial_of_the_loop_is_verified_up_to_its_leading_coefficient(tmp_path):
    r = _run(tmp_path, _claim("p", POLY))["p"]
    assert str(r.verdict) == "VERIFIED"
    a, b, c, d, T, s = sp.symbols("a b c d T s")
    by_name = {x.name: x for x in r.outcome.derived.free_symbols}
    derived = r.outcome.derived.xreplace({by_name[n]: v for n, v in zip("abcdTs", (a, b, c, d, T, s))})
    assert sp.expand(derived - (d * T * s**2 + d * (1 - a * T) * s + b * c - a * d)) == 0


def test_a_misprinted_polynomial_is_refuted_at_a_point_where_the_two_differ(tmp_path):
    r = _run(tmp_path, _claim("p", MISPRINT, 'expected = "REFUTED"\nreason = "1 + a T"'))["p"]
    assert str(r.verdict) == "REFUTED"
    pt = {k: sp.Rational(v) for k, v in r.outcome.counterexample.items()}
    a, d, T, s = pt["a"], pt["d"], pt["T"], pt["s"]
    # printed minus derived is 2 a d T s: nonzero at the point
    assert 2 * a * d * T * s != 0


def test_a_misprint_with_its_correction_is_an_erratum_carrying_the_corrected_polynomial(tmp_path):
    fix = "corrected = 'd T s^2 + d (1 - a T) s + b c - a d'\nexpected = \"ERRATUM\"\nreason = \"sign\""
    r = _run(tmp_path, _claim("p", MISPRINT, fix))["p"]
    assert str(r.verdict) == "ERRATUM"
    assert r.outcome.counterexample  # the printed form's refutation is kept
    assert sp.expand(r.outcome.corrected - r.outcome.derived) == 0


def test_a_wrong_correction_leaves_the_misprint_refuted(tmp_path):
    fix = "corrected = 'd T s^2 + d (1 + 2 a T) s + b c - a d'\nexpected = \"REFUTED\"\nreason = \"x\""
    r = _run(tmp_path, _claim("p", MISPRINT, fix))["p"]
    assert str(r.verdict) == "REFUTED"
    assert "corrected form is REFUTED" in r.outcome.why


def test_a_correction_is_not_used_when_the_printed_form_is_right(tmp_path):
    fix = "corrected = 'd T s^2 + d (1 + 2 a T) s + b c - a d'"
    r = _run(tmp_path, _claim("p", POLY, fix))["p"]
    assert str(r.verdict) == "VERIFIED" and r.outcome.corrected is None


def test_the_printed_routh_hurwitz_conditions_are_equivalent_to_the_derived_ones(tmp_path):
    r = _run(tmp_path, _claim("rh", '"eq:rh"'))["rh"]
    assert str(r.verdict) == "VERIFIED"


def test_conditions_that_forget_the_sign_of_d_are_refuted_with_a_point_of_negative_d(tmp_path):
    r = _run(tmp_path, _claim("rh", '"eq:rh-wrong"', 'expected = "REFUTED"\nreason = "d < 0"'))["rh"]
    assert str(r.verdict) == "REFUTED"
    pt = {k: sp.Rational(v) for k, v in r.outcome.counterexample.items()}
    printed = pt["a"] * pt["T"] < 1 and pt["b"] * pt["c"] > pt["a"] * pt["d"]
    hurwitz = 1 - pt["a"] * pt["T"] > 0 and (pt["b"] * pt["c"] - pt["a"] * pt["d"]) / pt["d"] > 0
    assert printed != hurwitz and pt["d"] < 0


def test_a_sufficient_condition_with_sign_functions_is_verified_by_a_case_split(tmp_path):
    at = "{ sentence = \"It suffices that\", latex = '\\sign(b) = \\sign(c) \\land a < 0 \\land d > 0' }"
    r = _run(tmp_path, _claim("suff", at, 'condition = "sufficient"'))["suff"]
    assert str(r.verdict) == "VERIFIED"
    assert r.outcome.derived.has(sp.sign)  # the statement as printed; decided without sign


def test_a_condition_that_is_not_necessary_is_refuted_with_a_stable_point_violating_it(tmp_path):
    at = "{ sentence = \"It suffices that\", latex = 'a < 0' }"
    r = _run(tmp_path, _claim("nec", at, 'condition = "necessary"\nexpected = "REFUTED"\nreason = "a T < 1"'))["nec"]
    assert str(r.verdict) == "REFUTED"
    pt = {k: sp.Rational(v) for k, v in r.outcome.counterexample.items()}
    assert pt["a"] >= 0 and pt["a"] * pt["T"] < 1 and (pt["b"] * pt["c"] - pt["a"] * pt["d"]) / pt["d"] > 0


def test_the_sliding_dynamics_condition_is_the_printed_one_and_a_flipped_sign_is_refuted(tmp_path):
    out = _run(tmp_path, _claim("red", '"eq:reduced"', 'polynomial = "sliding"')
               + _claim("bad", '"eq:reduced-wrong"', 'polynomial = "sliding"\nexpected = "REFUTED"\nreason = "+"'))
    assert str(out["red"].verdict) == "VERIFIED" and out["red"].outcome.method.startswith("exact")
    assert str(out["bad"].verdict) == "REFUTED" and out["bad"].outcome.counterexample


def test_the_manifolds_own_pole_decides_its_stability(tmp_path):
    good = "{ after = \"The filter of the manifold is stable since\", math = 'a < 0' }"
    out = _run(tmp_path, _claim("m", good, 'polynomial = "manifold"')
               + _claim("m-wrong", "{ sentence = \"The filter of the manifold\", latex = 'a > 0' }",
                        'polynomial = "manifold"\nexpected = "REFUTED"\nreason = "s = a"'))
    assert str(out["m"].verdict) == "VERIFIED" and str(out["m-wrong"].verdict) == "REFUTED"


def test_a_loop_model_sets_aside_its_integrator_and_keeps_the_actuators_double_pole(tmp_path):
    at = "{ after = \"The actuator alone gives the polynomial\", math = '(T s + 1)^2' }"
    r = _run(tmp_path, _claim("o", at).replace('model = "dsm"', 'model = "open"'))["o"]
    assert str(r.verdict) == "VERIFIED"


def test_the_corrected_field_turns_a_refuted_identity_into_an_erratum(tmp_path):
    claims = '''
        [[claims]]
        id = "sq"
        kind = "identity"
        at = "eq:square"
        corrected = '(a + 1)^2 = a^2 + 2 a + 1'
        expected = "ERRATUM"
        reason = "the middle term"
    '''
    r = _run(tmp_path, claims)["sq"]
    assert str(r.verdict) == "ERRATUM" and r.outcome.corrected is not None


def _gain(values, extra=""):
    return ('[[claims]]\nid = "k"\nkind = "value"\n'
            "at = { after = \"The gain is set to\", math = 'k = 0.5 m = 2.5' }\n"
            f"values = {values}\n{extra}\n")


def test_a_printed_number_ending_a_chain_is_the_value_of_the_part_before_it(tmp_path):
    assert str(_run(tmp_path, _gain('{ m = "5" }'))["k"].verdict) == "VERIFIED"
    bad = _run(tmp_path, _gain('{ m = "-5" }', 'expected = "REFUTED"\nreason = "-2.5"'))["k"]
    assert str(bad.verdict) == "REFUTED" and bad.outcome.derived == sp.Rational(-5, 2)


def test_a_wrong_number_with_a_correction_that_evaluates_right_is_an_erratum(tmp_path):
    fix = "corrected = 'k = -0.5 m = 2.5'\nexpected = \"ERRATUM\"\nreason = \"the sign\""
    r = _run(tmp_path, _gain('{ m = "-5" }', fix))["k"]
    assert str(r.verdict) == "ERRATUM"
    eqs = sp.And.make_args(r.outcome.corrected)
    assert any(isinstance(e, sp.Eq) and e.rhs == sp.Rational(5, 2) for e in eqs)


def _motion(cid, label, extra=""):
    return f'[[claims]]\nid = "{cid}"\nkind = "sliding_dynamics"\nmodel = "dsm"\nat = "{label}"\nstate = "z"\n{extra}\n'


def test_the_printed_sliding_motion_is_the_pole_of_the_sliding_dynamics_and_a_swapped_ratio_is_refuted(tmp_path):
    out = _run(tmp_path, _motion("ok", "eq:motion")
               + _motion("bad", "eq:motion-wrong", 'expected = "REFUTED"\nreason = "d/c"'))
    assert str(out["ok"].verdict) == "VERIFIED" and out["ok"].outcome.extra["pole"] == "a - b*c/d"
    bad = out["bad"]
    assert str(bad.verdict) == "REFUTED"
    pt = {k: sp.Rational(v) for k, v in bad.outcome.counterexample.items()}
    assert pt["b"] * pt["c"] / pt["d"] != pt["b"] * pt["d"] / pt["c"]


def test_a_sliding_motion_needs_a_declared_state_it_is_linear_in_and_an_smc_model(tmp_path):
    with pytest.raises(DsmError, match="state: w is not declared"):
        _compile(tmp_path, _motion("m", "eq:motion").replace('state = "z"', 'state = "w"'))
    with pytest.raises(DsmError, match="is not c a with c free of a"):
        _compile(tmp_path, _motion("m", "eq:motion").replace('state = "z"', 'state = "a"'))
    with pytest.raises(DsmError, match="sliding dynamics need an \\[smc\\] model"):
        _compile(tmp_path, _motion("m", "eq:motion").replace('"dsm"', '"open"'))


@pytest.mark.parametrize("extra,msg", [
    ('polynomial = "closed"', "polynomial: closed is not one of loop, sliding, manifold"),
    ('condition = "maybe"', "condition: maybe is not one of iff, sufficient, necessary"),
    ("corrected = '\\frac{1}{'", "corrected"),
])
def test_bad_hurwitz_options_are_one_line_errors_naming_the_key(tmp_path, extra, msg):
    with pytest.raises(DsmError) as err:
        _compile(tmp_path, _claim("rh", '"eq:rh"', extra))
    assert msg in str(err.value) and "\n" not in str(err.value)


def test_a_condition_on_a_printed_polynomial_and_sliding_dynamics_of_a_loop_model_are_errors(tmp_path):
    with pytest.raises(DsmError, match="prints a polynomial, not a condition"):
        _compile(tmp_path, _claim("p", POLY, 'condition = "iff"'))
    with pytest.raises(DsmError, match="needs an \\[smc\\] model"):
        _compile(tmp_path, _claim("r", '"eq:reduced"', 'polynomial = "sliding"').replace('"dsm"', '"open"'))


def test_a_table_takes_no_corrected_field(tmp_path):
    claims = ('[[claims]]\nid = "t"\nkind = "table"\ntable = "tab:x"\nrows = []\ncolumns = []\n'
              "corrected = 'x'\n")
    with pytest.raises(DsmError, match="unknown key corrected"):
        _compile(tmp_path, claims)
