"""Statements in a paper's scaled variables, limits of them, chain conclusions and claim-local
derived quantities, on a small paper written here (not the first paper): two relay loops through
a second- and a third-order actuator, whose HB amplitudes are 2 K tau/pi and 9 K tau/(2 pi)
(at w = 1/tau, G_sw = K tau/2; at w = 1/(sqrt(3) tau), G_sw = 9 K tau/8; a = 4 G_sw/pi)."""

import math
from fractions import Fraction

import pytest

from dsm_symbolic.errors import DsmError
from _claimsfile import run_paper

PAPER = r"""
\documentclass{article}
\begin{document}
We scale the manifold's pole, $\tilde{c} := c\tau$.  For $\tilde c < 0$ the root
$\left(1-2\tilde{c}\right)^{\frac{1}{2}}>1$ grows, and wrongly $\left(1+2\tilde{c}\right)^{\frac{1}{2}}>1$.
The gain tends to $\lim_{\tilde{c} \to 0} \frac{K\tau}{1 - \tilde{c}} < 2 K\tau$ and, wrongly,
$\lim_{\tilde{c} \to 0} \frac{K\tau}{1 - \tilde{c}} > 2 K\tau$.
Comparing the two actuators,
\begin{align}
  &&\hat{a}_{2} &< \hat{a}_{3}\\
  &\Leftrightarrow& \frac{2 K \tau}{\pi} &< \frac{9 K \tau}{2\pi}\\
  &\Leftrightarrow& 4 &< 9, \label{eq:cmp}
\end{align}
and, with a slip in the middle row,
\begin{align}
  &&\hat{a}_{2} &< \hat{a}_{3}\\
  &\Leftrightarrow& \frac{5 K \tau}{\pi} &< \frac{9 K \tau}{2\pi} \label{eq:slip}
\end{align}
while the reverse order is equivalent to a false conclusion:
\begin{equation}
  \hat{a}_{3} < \hat{a}_{2} \Leftrightarrow 9 < 4 . \label{eq:reverse}
\end{equation}
The amplitude of the second-order loop grows with the lag $\tau$.
A dynamic manifold can be chosen with a smaller amplitude than the third-order loop's.
In the scaled variable, $\tilde{c}^2 - 3\tilde{c} > 0 \Leftrightarrow \tilde{c}(\tilde{c} - 3) > 0$.
\end{document}
"""

HEAD = r"""
[symbols]
tau = { assume = "positive", example = "1/10" }
K = { assume = "positive", example = "1" }
c = "real"
ctilde = { assume = "real", latex = '\tilde{c}' }
a2 = { assume = "positive", latex = '\hat{a}_{2}' }
a3 = { assume = "positive", latex = '\hat{a}_{3}' }
aD = { assume = "positive", latex = '\hat{a}_{\mathrm{D}}' }
d = "real"
[[definitions]]
at = { after = "the manifold's pole", math = '\tilde{c} := c\tau' }
[models.second]
smc = { plant = '\frac{1}{s}', actuator = '\frac{1}{(\tau s + 1)^2}', manifold = { kind = "static", c = ["1"] }, K = "K" }
nonlinearity = { kind = "relay" }
[models.dyn]
smc = { plant = '\frac{1}{s}', actuator = '\frac{1}{(\tau s + 1)^3}', manifold = { kind = "dynamic", f = "c", g = "d", h = "-1", l = "1" }, K = "K" }
nonlinearity = { kind = "relay" }
[models.third]
smc = { plant = '\frac{1}{s}', actuator = '\frac{1}{(\tau s + 1)^3}', manifold = { kind = "static", c = ["1"] }, K = "K" }
nonlinearity = { kind = "relay" }
"""

DERIVE = ('derive = { a2 = { model = "second", quantity = "hb_amplitude" }, '
          'a3 = { model = "third", quantity = "hb_amplitude" } }')


def _run(tmp_path, claims):
    return run_paper(tmp_path, PAPER, HEAD, claims)


def _statement(math, assume=r"'\tilde{c} < 0'"):
    return f'''
        [[claims]]
        id = "s"
        kind = "statement"
        at = {{ after = "the manifold's pole", math = '{math}' }}
        assume = [{assume}]
        expected = "UNDECIDED"
        reason = "the test reads the computed verdict"
    '''


def test_a_radical_in_the_scaled_variable_is_verified_in_that_variable(tmp_path):
    r = _run(tmp_path, _statement(r"\left(1-2\tilde{c}\right)^{\frac{1}{2}}>1"))["s"]
    assert str(r.verdict) == "VERIFIED"
    assert "in the paper's variable(s) ctilde" in r.outcome.method


def test_a_false_radical_bound_is_refuted_at_a_point_of_the_original_parameters(tmp_path):
    r = _run(tmp_path, _statement(r"\left(1+2\tilde{c}\right)^{\frac{1}{2}}>1"))["s"]
    assert str(r.verdict) == "REFUTED"
    pt = r.outcome.counterexample
    from fractions import Fraction
    # the point is in c and tau (mapped back from the chart), c tau < 0 there
    assert set(pt) >= {"c", "tau"} and Fraction(pt["c"]) * Fraction(pt["tau"]) < 0
    assert Fraction(pt["tau"]) > 0


def test_a_limit_in_the_scaled_variable_is_its_value_by_continuity(tmp_path):
    math = r"\lim_{\tilde{c} \to 0} \frac{K\tau}{1 - \tilde{c}} < 2 K\tau"
    assert str(_run(tmp_path, _statement(math, assume=""))["s"].verdict) == "VERIFIED"
    wrong = r"\lim_{\tilde{c} \to 0} \frac{K\tau}{1 - \tilde{c}} > 2 K\tau"
    assert str(_run(tmp_path, _statement(wrong, assume=""))["s"].verdict) == "REFUTED"


CMP = '{ after = "Comparing the two actuators" }'
SLIP = '{ after = "with a slip in the middle row" }'


def _chain(label, extra=""):
    return f'''
        [[claims]]
        id = "c"
        kind = "chain"
        at = {label}
        {DERIVE}
        {extra}
        expected = "UNDECIDED"
        reason = "the test reads the computed verdict"
    '''


def test_a_chain_of_equivalences_between_derived_amplitudes_and_its_conclusion_is_verified(tmp_path):
    r = _run(tmp_path, _chain(CMP, "conclusion = true"))["c"]
    assert str(r.verdict) == "VERIFIED", r.outcome.why
    assert r.outcome.why == "all 3 steps hold"


def test_a_wrong_middle_row_is_refuted_at_the_step_that_fails(tmp_path):
    r = _run(tmp_path, _chain(SLIP))["c"]
    assert str(r.verdict) == "REFUTED"
    assert r.outcome.why.startswith("step 1 of 1")


def test_a_false_conclusion_is_refuted_though_every_equivalence_holds(tmp_path):
    r = _run(tmp_path, _chain('"eq:reverse"', "conclusion = true"))["c"]
    assert str(r.verdict) == "REFUTED"
    assert r.outcome.why.startswith("step 2 of 2 (") and r.outcome.extra["step"] == 2
    # without conclusion the same chain is only its (true) equivalence
    assert str(_run(tmp_path, _chain('"eq:reverse"'))["c"].verdict) == "VERIFIED"


def test_without_derive_the_amplitude_symbols_stay_symbols_and_the_step_is_not_verified(tmp_path):
    claims = '''
        [[claims]]
        id = "c"
        kind = "chain"
        at = { after = "Comparing the two actuators" }
        expected = "UNDECIDED"
        reason = "the test reads the computed verdict"
    '''
    assert str(_run(tmp_path, claims)["c"].verdict) != "VERIFIED"


def test_an_equivalence_in_the_scaled_variable_needs_no_sign_declaration(tmp_path):
    claims = '''
        [[claims]]
        id = "c"
        kind = "chain"
        at = { after = "In the scaled variable", math = '\\tilde{c}^2 - 3\\tilde{c} > 0 \\Leftrightarrow \\tilde{c}(\\tilde{c} - 3) > 0' }
    '''
    r = _run(tmp_path, claims)["c"]
    assert str(r.verdict) == "VERIFIED"
    assert "paper's variable" in r.outcome.method


@pytest.mark.parametrize("bad, message", [
    ('derive = { a2 = { model = "fourth", quantity = "hb_amplitude" } }', "derive.a2.model: no model named fourth"),
    ('derive = { a2 = { model = "second", quantity = "orbit" } }', "derive.a2.quantity: orbit is not one of"),
    ('derive = { b = { model = "second", quantity = "hb_amplitude" } }', "derive.b: b is not declared"),
    ('derive = { a2 = { model = "second", quantity = "hb_amplitude", output = "y" } }', "derive.a2.output: y is not one of"),
    ('derive = { a2 = { model = "second", quantity = "hb_amplitude", what = "x" } }', "unknown key what"),
    ('derive = { a2 = "second" }', "derive.a2"),
    ('conclusion = "yes"', "conclusion"),
])
def test_bad_derive_or_conclusion_keys_are_one_line_errors(tmp_path, bad, message):
    claims = f'''
        [[claims]]
        id = "c"
        kind = "chain"
        at = {{ after = "Comparing the two actuators" }}
        {bad}
    '''
    with pytest.raises(DsmError) as exc:
        _run(tmp_path, claims)
    assert message in str(exc.value) and "\n" not in str(exc.value)


def _exists(math, witness, hurwitz='hurwitz = ["dyn"]'):
    return f'''
        [[claims]]
        id = "e"
        kind = "statement"
        at = {{ sentence = "A dynamic manifold can be chosen", latex = '{math}' }}
        quantifier = "exists"
        witness = {witness}
        derive = {{ aD = {{ model = "dyn", quantity = "hb_amplitude" }}, a3 = {{ model = "third", quantity = "hb_amplitude" }} }}
        {hurwitz}
        expected = "UNDECIDED"
        reason = "the test reads the computed verdict"
    '''


STABLE = '{ tau = "1/10", K = "1", c = "-40", d = "39" }'     # ratio 0.040, the loop Hurwitz
UNSTABLE = '{ tau = "1/10", K = "1", c = "-40", d = "45" }'   # ratio 0.026, c - d h/l = 5 > 0


def test_an_existence_is_verified_at_a_witness_with_the_amplitudes_derived_there(tmp_path):
    r = _run(tmp_path, _exists(r"\hat{a}_{\mathrm{D}} < \hat{a}_{3}", STABLE))["e"]
    assert str(r.verdict) == "VERIFIED", r.outcome.why
    assert r.outcome.extra["witness"]["d"] == "39"


def test_a_false_comparison_at_the_witness_is_refuted(tmp_path):
    r = _run(tmp_path, _exists(r"\hat{a}_{\mathrm{D}} > \hat{a}_{3}", STABLE))["e"]
    assert str(r.verdict) == "REFUTED"


def test_a_witness_whose_loop_is_not_hurwitz_does_not_verify_the_existence(tmp_path):
    math = r"\hat{a}_{\mathrm{D}} < \hat{a}_{3}"
    assert str(_run(tmp_path, _exists(math, UNSTABLE))["e"].verdict) == "REFUTED"
    # the amplitudes alone compare as claimed there: only the stability check rejects it
    assert str(_run(tmp_path, _exists(math, UNSTABLE, hurwitz=""))["e"].verdict) == "VERIFIED"


@pytest.mark.parametrize("bad, message", [
    ('hurwitz = ["nine"]', "hurwitz[0]: no model named nine"),
    ('hurwitz = "dyn"', "hurwitz"),
])
def test_bad_hurwitz_keys_are_one_line_errors(tmp_path, bad, message):
    with pytest.raises(DsmError) as exc:
        _run(tmp_path, _exists(r"\hat{a}_{\mathrm{D}} < \hat{a}_{3}", STABLE, hurwitz=bad))
    assert message in str(exc.value) and "\n" not in str(exc.value)


def test_hurwitz_needs_a_witness(tmp_path):
    claims = '''
        [[claims]]
        id = "e"
        kind = "statement"
        at = { sentence = "A dynamic manifold can be chosen", latex = '\\hat{a}_{3} > 0' }
        quantifier = "exists"
        hurwitz = ["dyn"]
    '''
    with pytest.raises(DsmError, match="hurwitz: the conditions are checked at a witness"):
        _run(tmp_path, claims)


def test_a_conclusion_needs_a_connective(tmp_path):
    claims = '''
        [[claims]]
        id = "c"
        kind = "chain"
        at = { after = "the manifold's pole", math = '\\left(1-2\\tilde{c}\\right)^{\\frac{1}{2}}>1' }
        conclusion = true
    '''
    with pytest.raises(DsmError, match="conclusion: the chain has no connective"):
        _run(tmp_path, claims)


def _monotone(direction, extra=""):
    return f'''
        [[claims]]
        id = "m"
        kind = "monotone"
        at = {{ sentence = "grows with the lag", latex = '\\hat{{a}}_{{2}}' }}
        over = "tau"
        direction = "{direction}"
        values = {{ K = "2" }}
        derive = {{ a2 = {{ model = "second", quantity = "hb_amplitude" }} }}
        {extra}
        expected = "UNDECIDED"
        reason = "the test reads the computed verdict"
    '''


def test_an_amplitude_growing_with_the_lag_is_verified_by_its_derivative(tmp_path):
    r = _run(tmp_path, _monotone("increasing"))["m"]
    assert str(r.verdict) == "VERIFIED", r.outcome.why
    assert "d/dtau = 4/pi" in r.outcome.why   # 2 K tau/pi at K = 2


def test_the_opposite_direction_is_refuted(tmp_path):
    r = _run(tmp_path, _monotone("decreasing"))["m"]
    assert str(r.verdict) == "REFUTED"
    assert "d/dtau = 4/pi" in r.outcome.why   # positive everywhere: no point decreases


def test_a_quantity_monotone_only_on_part_of_the_domain_is_refuted_at_a_point_of_the_rest(tmp_path):
    # a_2 tau - tau^2 at K = 2: (4/pi - 1) tau^2, increasing; with tau^3 instead its derivative
    # 8 tau/pi - 3 tau^2 is negative for tau > 8/(3 pi): a point there is reported
    claims = '''
        [[claims]]
        id = "m"
        kind = "monotone"
        at = { sentence = "grows with the lag", latex = '\\hat{a}_{2} \\tau - \\tau^2' }
        over = "tau"
        direction = "increasing"
        values = { K = "2" }
        derive = { a2 = { model = "second", quantity = "hb_amplitude" } }
        expected = "UNDECIDED"
        reason = "the test reads the computed verdict"
    '''
    r = _run(tmp_path, claims)["m"]
    # 4 tau^2/pi - tau^2 = (4/pi - 1) tau^2 grows: VERIFIED; the same minus tau^3 does not
    assert str(r.verdict) == "VERIFIED"
    r = _run(tmp_path, claims.replace("- \\tau^2", "- \\tau^3"))["m"]
    assert str(r.verdict) == "REFUTED"
    t = Fraction(r.outcome.counterexample["tau"])
    assert 8 * t / math.pi - 3 * t**2 <= 0   # the derivative 8 tau/pi - 3 tau^2 is not positive there


def test_two_points_are_compared_exactly(tmp_path):
    pair = 'between = ["1/100", "1/10"]'
    assert str(_run(tmp_path, _monotone("increasing", pair))["m"].verdict) == "VERIFIED"
    assert str(_run(tmp_path, _monotone("decreasing", pair))["m"].verdict) == "REFUTED"


@pytest.mark.parametrize("bad, message", [
    ('between = ["1/10", "1/100"]', "between: 1/10 is not below 1/100"),
    ('between = ["1/10"]', "between: two values"),
])
def test_bad_monotone_keys_are_one_line_errors(tmp_path, bad, message):
    with pytest.raises(DsmError) as exc:
        _run(tmp_path, _monotone("increasing", bad))
    assert message in str(exc.value) and "\n" not in str(exc.value)


def test_a_monotone_direction_must_be_named(tmp_path):
    with pytest.raises(DsmError, match="direction: upwards is not increasing, decreasing or independent"):
        _run(tmp_path, _monotone("upwards"))


def test_a_monotone_claim_points_at_a_quantity_not_a_relation(tmp_path):
    claims = '''
        [[claims]]
        id = "m"
        kind = "monotone"
        at = { sentence = "grows with the lag", latex = '\\hat{a}_{2} > 0' }
        over = "tau"
    '''
    with pytest.raises(DsmError, match="is not one quantity"):
        _run(tmp_path, claims)
