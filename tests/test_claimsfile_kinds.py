"""Each claim kind on a small paper written here: true claims VERIFIED, false ones REFUTED
with the failing step or point named (the numbers checked here by hand)."""

import pytest
import sympy as sp

from dsm_symbolic.errors import DsmError
from _claimsfile import run_paper

PAPER = r"""
\documentclass{article}
\begin{document}
We scale with $\tilde f := f\tau$ and find
\begin{equation}
  \tilde f^2 + 2\tilde f = f\tau(f\tau + 2) \label{eq:id}
\end{equation}
and, wrongly,
\begin{equation}
  (f + 1)^2 = f^2 + 2f + 1 = f^2 + 1 \label{eq:chain}
\end{equation}
\begin{align}
  x &= 1 \label{eq:rows} \\
  y &= 2
\end{align}
The constant of the power relay is $\gamma = 1.113$.
\begin{equation}
  q^2 - 2 q + 1 \ge 0
\end{equation}
\begin{equation}
  K \tau < 1 \label{eq:after}
\end{equation}
The function $\tau^2 - 2\tau$ has its minimum at $\tau = 1$ and its value there is $-1$.
The ratio $\frac{K\tau}{K}$ does not depend on $K$; wrongly, $K\tau^2$ does not depend on $\tau$.
Over $m$, $K m + K/m$ has the smallest value $K$ (wrongly) or, rightly, the least value $2K$.
Its limit is $\lim_{\tau \to 2} \frac{\tau^2 - 4}{\tau - 2} = 4$.
With $\tilde m := K\tau m$ we have $\tilde m^2 < 4 \iff \tilde m < 2$.
In the scaled gain, $\tilde m + 1/\tilde m$ is smallest at $\tilde m = 1$ (wrongly: at $\tilde m = 2$),
whose minimum is $2$ (wrongly: the floor $1$).
Some $\tau$ has $\tau^2 = 2\tau$, and a plant with $-2$ as pole gives
\begin{equation}
  G(s) = \frac{K}{s + 2} . \label{eq:tf}
\end{equation}
\begin{equation}
  \omega_p = \frac{1}{\sqrt{3}} \label{eq:wp}
\end{equation}
\begin{align}
  \Re\{G(i\omega)\} &= \frac{2K}{\omega^2 + 4} \label{eq:re} \\
  \Im\{G(i\omega)\} &= \frac{K\omega}{\omega^2 + 4} \label{eq:im}
\end{align}
\end{document}
"""

HEAD = r"""
[symbols]
f = "real"
tau = { assume = "positive", example = "1" }
K = { assume = "positive", example = "3" }
q = "real"
x = "real"
y = "real"
gamma = "positive"
omegap = { assume = "positive", latex = '\omega_p' }
omega = "positive"
m = "positive"
mtilde = "positive"
[[definitions]]
at = { after = "We scale with", math = '\tilde f := f\tau' }
[[definitions]]
at = { after = "With", math = '\tilde m := K\tau m' }
[[definitions]]
latex = '\gamma := \frac{2\Gamma(5/4)}{\sqrt{\pi}\,\Gamma(7/4)}'
[models.lag]
loop = { transfer_function = '\frac{K}{s + 2}' }
[models.lag3]
loop = { transfer_function = '\frac{1}{s(s + 1)^3}' }
[models.flipped]
loop = { transfer_function = '\frac{-1}{s(s + 1)^3}' }
[models.twice]
loop = { transfer_function = '\frac{s^2 + 1}{s(s + 1)^3}' }
"""


def _run(tmp_path, claims):
    return run_paper(tmp_path, PAPER, HEAD, claims)


def test_an_identity_holds_through_the_papers_definition(tmp_path):
    r = _run(tmp_path, '[[claims]]\nid = "i"\nkind = "identity"\nat = "eq:id"\n')["i"]
    assert str(r.verdict) == "VERIFIED"


def test_a_chain_names_its_failing_step_and_a_point_where_it_fails(tmp_path):
    r = _run(tmp_path, '[[claims]]\nid = "c"\nkind = "chain"\nat = "eq:chain"\nexpected = "REFUTED"\nreason = "2f"\n')["c"]
    assert str(r.verdict) == "REFUTED" and r.outcome.extra["step"] == 2
    f = sp.Rational(r.outcome.counterexample["f"])
    assert f**2 + 2 * f + 1 != f**2 + 1


def test_one_row_of_a_labelled_display(tmp_path):
    out = _run(tmp_path, '''
        [[claims]]
        id = "r2"
        kind = "value"
        at = { label = "eq:rows", row = 2 }
        exact = "2"
        [[claims]]
        id = "r2-wrong"
        kind = "value"
        at = { label = "eq:rows", row = 2 }
        exact = "3"
        expected = "REFUTED"
        reason = "the row says 2"
    ''')
    assert str(out["r2"].verdict) == "VERIFIED" and str(out["r2-wrong"].verdict) == "REFUTED"


def test_a_gamma_constant_is_checked_to_its_printed_digits(tmp_path):
    import math

    g = 2 * math.gamma(1.25) / (math.sqrt(math.pi) * math.gamma(1.75))
    assert f"{g:.3f}" == "1.113"
    r = _run(tmp_path, '''
        [[claims]]
        id = "g"
        kind = "value"
        at = { after = "constant of the power relay is", math = '\\gamma = 1.113' }
        exact = '\\gamma'
    ''')["g"]
    assert str(r.verdict) == "VERIFIED"


def test_an_unlabelled_display_before_a_label_and_a_forall_statement(tmp_path):
    out = _run(tmp_path, '''
        [[claims]]
        id = "sq"
        kind = "statement"
        at = { before = "eq:after" }
        [[claims]]
        id = "kt"
        kind = "statement"
        at = "eq:after"
        expected = "REFUTED"
        reason = "K tau can be large"
    ''')
    assert str(out["sq"].verdict) == "VERIFIED"
    ce = out["kt"].outcome.counterexample
    assert sp.Rational(ce["K"]) * sp.Rational(ce["tau"]) >= 1


def test_exists_with_a_witness_and_without(tmp_path):
    out = _run(tmp_path, '''
        [[claims]]
        id = "w"
        kind = "statement"
        at = { sentence = 'Some $\\tau$ has', latex = '\\tau^2 = 2\\tau' }
        quantifier = "exists"
        witness = { tau = "2" }
        [[claims]]
        id = "found"
        kind = "statement"
        at = { sentence = 'Some $\\tau$ has', latex = '\\tau^2 = 2\\tau' }
        quantifier = "exists"
        [[claims]]
        id = "bad-witness"
        kind = "statement"
        at = { sentence = 'Some $\\tau$ has', latex = '\\tau^2 = 2\\tau' }
        quantifier = "exists"
        witness = { tau = "3" }
        expected = "REFUTED"
        reason = "9 != 6"
    ''')
    assert str(out["w"].verdict) == "VERIFIED"
    assert str(out["found"].verdict) == "VERIFIED" and out["found"].outcome.extra["witness"]["tau"] == "2"
    assert str(out["bad-witness"].verdict) == "REFUTED"


def test_an_extremum_and_its_value(tmp_path):
    out = _run(tmp_path, '''
        [[claims]]
        id = "argmin"
        kind = "extremum"
        at = { after = "has its minimum at", math = '\\tau = 1' }
        of = '\\tau^2 - 2\\tau'
        over = "tau"
        [[claims]]
        id = "min"
        kind = "extremum"
        at = { after = "its value there is", math = '-1' }
        of = '\\tau^2 - 2\\tau'
        over = "tau"
        find = "min"
        side = "lhs"
        [[claims]]
        id = "argmax"
        kind = "extremum"
        at = { after = "has its minimum at", math = '\\tau = 1' }
        of = '\\tau^2 - 2\\tau'
        over = "tau"
        find = "argmax"
        expected = "REFUTED"
        reason = "a minimum"
    ''')
    assert [str(out[k].verdict) for k in ("argmin", "min", "argmax")] == ["VERIFIED", "VERIFIED", "REFUTED"]


def test_a_printed_value_that_is_a_bound_but_not_the_minimum_is_refuted_with_the_true_one(tmp_path):
    # K m + K/m >= 2K > K on m > 0 (AM-GM), equality at m = 1: the printed K is a bound that
    # is never attained; the true minimum 2K (at m = 1) is named
    out = _run(tmp_path, '''
        [[claims]]
        id = "wrong-min"
        kind = "extremum"
        at = { after = "has the smallest value", math = 'K' }
        of = 'K m + K/m'
        over = "m"
        find = "min"
        expected = "REFUTED"
        reason = "the minimum is 2K"
        [[claims]]
        id = "right-min"
        kind = "extremum"
        at = { after = "the least value", math = '2K' }
        of = 'K m + K/m'
        over = "m"
        find = "min"
    ''')
    wrong = out["wrong-min"]
    assert str(wrong.verdict) == "REFUTED", wrong.outcome.why
    assert wrong.outcome.extra["true_value"] == "2*K" and wrong.outcome.extra["argument"] == {"m": "1"}
    assert str(out["right-min"].verdict) == "VERIFIED"


def test_an_extremum_over_a_defined_symbol_is_decided_in_its_chart(tmp_path):
    # over \tilde m := K tau m (m eliminated, m = \tilde m/(K tau), K and tau fixed):
    # \tilde m + 1/\tilde m is smallest at \tilde m = 1, where it is 2.  Expanded into m, the
    # function no longer holds \tilde m: f(x) - f(x0) = 0 made every point an extremum
    claims = ""
    for cid, after, math, find, want in (
            ("argmin", "is smallest at", "\\tilde m = 1", "argmin", "VERIFIED"),
            ("wrong-argmin", "(wrongly: at", "\\tilde m = 2", "argmin", "REFUTED"),
            ("min", "whose minimum is", "2", "min", "VERIFIED"),
            ("wrong-min", "(wrongly: the floor", "1", "min", "REFUTED")):
        claims += f"""
        [[claims]]
        id = "{cid}"
        kind = "extremum"
        at = {{ after = "{after}", math = '{math}' }}
        of = '\\tilde m + 1/\\tilde m'
        over = "mtilde"
        find = "{find}"
        expected = "{want}"
        reason = "r"
        """
    out = _run(tmp_path, claims)
    assert {k: str(r.verdict) for k, r in out.items()} == {
        "argmin": "VERIFIED", "wrong-argmin": "REFUTED", "min": "VERIFIED", "wrong-min": "REFUTED"}
    assert out["wrong-min"].outcome.extra["true_value"] == "2"
    assert "in the paper's variable mtilde" in out["argmin"].outcome.method


def test_an_extremum_over_a_constant_defined_symbol_is_undecided(tmp_path):
    # \gamma := 2 Gamma(5/4)/(sqrt(pi) Gamma(7/4)) is a number: there is nothing to vary
    out = _run(tmp_path, """
        [[claims]]
        id = "g"
        kind = "extremum"
        at = { after = "The constant of the power relay is", math = '\\gamma = 1.113' }
        of = '(\\gamma - 2)^2'
        over = "gamma"
        expected = "UNDECIDED"
        reason = "r"
    """)
    assert str(out["g"].verdict) == "UNDECIDED" and "is defined" in out["g"].outcome.why


def test_a_quantity_that_does_not_depend_on_a_parameter(tmp_path):
    out = _run(tmp_path, '''
        [[claims]]
        id = "indep"
        kind = "monotone"
        at = { sentence = "The ratio", latex = '\\frac{K\\tau}{K}' }
        over = "K"
        direction = "independent"
        [[claims]]
        id = "dep"
        kind = "monotone"
        at = { sentence = "The ratio", latex = 'K\\tau^2' }
        over = "tau"
        direction = "independent"
        expected = "REFUTED"
        reason = "K tau^2 changes with tau"
    ''')
    assert str(out["indep"].verdict) == "VERIFIED", out["indep"].outcome.why
    dep = out["dep"]
    assert str(dep.verdict) == "REFUTED", dep.outcome.why
    cx = {k: sp.Rational(v) for k, v in dep.outcome.counterexample.items()}
    assert cx["tau"] != cx["tau'"] and cx["tau"] > 0 and cx["tau'"] > 0
    assert cx["K"] * cx["tau"] ** 2 != cx["K"] * cx["tau'"] ** 2


def test_a_printed_limit(tmp_path):
    r = _run(tmp_path, '''
        [[claims]]
        id = "lim"
        kind = "limit"
        at = { after = "Its limit is", math = '\\lim_{\\tau \\to 2} \\frac{\\tau^2 - 4}{\\tau - 2} = 4' }
    ''')["lim"]
    assert str(r.verdict) == "VERIFIED"


def test_transfer_function_forms_of_a_loop_model(tmp_path):
    out = _run(tmp_path, '''
        [[claims]]
        id = "feedback"
        kind = "transfer_function"
        at = "eq:tf"
        model = "lag"
        input = "feedback"
        [[claims]]
        id = "switch"
        kind = "transfer_function"
        at = "eq:tf"
        model = "lag"
        input = "switch"
        expected = "REFUTED"
        reason = "the switch form is -P"
    ''')
    assert str(out["feedback"].verdict) == "VERIFIED" and str(out["switch"].verdict) == "REFUTED"


def test_an_identity_over_an_undefined_function_is_refused_not_refuted(tmp_path):
    with pytest.raises(DsmError, match="G.*not defined here"):
        _run(tmp_path, '[[claims]]\nid = "i"\nkind = "identity"\nat = "eq:tf"\n')


def test_an_hb_frequency_needs_a_positive_amplitude_too(tmp_path):
    # P = 1/(s (s+1)^3): Im P(i w) = 0 at w = 1/sqrt(3), where P = -9/8, so -1/N = -pi a/4 gives
    # a = 9/(2 pi) > 0; with P of the opposite sign the same w gives no positive amplitude
    out = _run(tmp_path, '''
        [[claims]]
        id = "ok"
        kind = "hb_frequency"
        at = "eq:wp"
        model = "lag3"
        [[claims]]
        id = "flipped"
        kind = "hb_frequency"
        at = "eq:wp"
        model = "flipped"
        expected = "REFUTED"
        reason = "Re G_sw < 0 there"
    ''')
    assert str(out["ok"].verdict) == "VERIFIED"
    assert str(out["flipped"].verdict) == "REFUTED" and "positive amplitude" in out["flipped"].outcome.why


def test_a_drafted_claims_model_is_a_guess_another_model_may_settle(tmp_path):
    # the same printed frequency as above, given to model flipped: written by hand the model is
    # what the claim is about (REFUTED above); as dsm init drafts it (where = 'draft, ...') it is
    # a guess, and the printed form is lag3's, so UNDECIDED naming lag3
    out = _run(tmp_path, '''
        [[claims]]
        id = "drafted"
        kind = "hb_frequency"
        at = "eq:wp"
        where = "draft, eq:wp"
        model = "flipped"
    ''')
    r = out["drafted"]
    assert str(r.verdict) == "UNDECIDED" and "model lag3's (VERIFIED there)" in r.outcome.why
    assert r.outcome.extra["as_read"] == "REFUTED" and r.outcome.extra["other_model"] == "lag3"


def test_only_one_positive_hb_frequency_is_refuted_when_there_are_two(tmp_path):
    # (s^2 + 1)/(s (s+1)^3) is lag3 times the factor 1 - w^2, real on s = i w: Im = 0 at
    # w = 1/sqrt(3) (where the real part is 2/3 of lag3's, the same sign) and at w = 1
    out = _run(tmp_path, '''
        [[claims]]
        id = "one-of-two"
        kind = "hb_frequency"
        at = "eq:wp"
        model = "twice"
        [[claims]]
        id = "only"
        kind = "hb_frequency"
        at = "eq:wp"
        model = "twice"
        only = true
        expected = "REFUTED"
        reason = "w = 1 is a second positive zero"
        [[claims]]
        id = "only-lag3"
        kind = "hb_frequency"
        at = "eq:wp"
        model = "lag3"
        only = true
    ''')
    assert str(out["one-of-two"].verdict) == "VERIFIED"
    assert str(out["only"].verdict) == "REFUTED" and "2 positive zeros" in out["only"].outcome.why
    assert str(out["only-lag3"].verdict) == "VERIFIED" and "the only positive zero" in out["only-lag3"].outcome.why


def test_a_defined_transfer_function_in_later_identities(tmp_path):
    # P(i w) = K/(2 + i w) = K (2 - i w)/(w^2 + 4): the real part as printed, the imaginary part
    # with the wrong sign
    out = _run(tmp_path, '''
        [[claims]]
        id = "tf"
        kind = "transfer_function"
        at = "eq:tf"
        model = "lag"
        input = "feedback"
        define = "G"
        [[claims]]
        id = "re"
        kind = "identity"
        at = "eq:re"
        [[claims]]
        id = "im"
        kind = "identity"
        at = "eq:im"
        expected = "REFUTED"
        reason = "Im is -K w/(w^2 + 4)"
    ''')
    assert [str(out[k].verdict) for k in ("tf", "re", "im")] == ["VERIFIED", "VERIFIED", "REFUTED"]
    ce = {k: sp.Rational(v) for k, v in out["im"].outcome.counterexample.items()}
    assert set(ce) == {"K", "omega"} and ce["K"] * ce["omega"] != 0


def test_a_subscripted_omega_is_not_silently_omega(tmp_path):
    from dsm_symbolic.reading.claimsfile.mathtext import Notation
    from dsm_symbolic.reading.claimsfile.schema import loads

    n = Notation(loads('[symbols]\nomega = "positive"\nomegap = { assume = "positive", latex = \'\\omega_p\' }\n'
                       '[[claims]]\nid = "c"\nkind = "identity"\nat = "e"\n'))
    assert {x.name for x in n.expr(r"\omega_p - \omega", "t").free_symbols} == {"omega", "omegap"}
    with pytest.raises(DsmError, match="omega_pS is not declared"):
        n.expr(r"\omega_{pS}", "t")


_SCALED_CHAIN = '''
        [[claims]]
        id = "scaled"
        kind = "chain"
        at = { after = "we have", math = '\\tilde m^2 < 4 \\iff \\tilde m < 2' }
    '''


def test_a_chain_in_three_parameters_is_decided(tmp_path):
    # tilde m := K tau m > 0, a step in three parameters: decided in the paper's variable tilde m
    # (K = tilde m/(tau m), a bijective change of variables), by QEPCAD B and Z3 nlsat (more
    # than two variables), or in the scaled variable tilde m alone when those leave it open
    r = _run(tmp_path, _SCALED_CHAIN)["scaled"]
    assert str(r.verdict) == "VERIFIED"
    assert any(m in r.outcome.method for m in ("paper's variable", "z3+cvc5", "scaled variable"))

