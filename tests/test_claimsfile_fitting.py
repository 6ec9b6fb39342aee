"""Kinds that fit the display they are applied to: positive roots counted after exact sign
determination, amplitudes and frequencies compared as printed (``\\sqrt{A}``, ``A^2``,
``\\omega^2``), options honoured or refused, implicitly defined quantities not taken as free."""

import pytest
import sympy as sp

from _claimsfile import run_paper
from dsm_symbolic.analysis.hb import derive as hb

PAPER = r"""
\documentclass{article}
\begin{document}
The only positive HB frequency of the lead loop is
\begin{equation}
  \omega_p = \sqrt{\frac{3 - 3a + \sqrt{9a^2 - 14a + 9}}{2}} \label{eq:wp}
\end{equation}
and not
\begin{equation}
  \omega_p = \sqrt{\frac{3 - 3a - \sqrt{9a^2 - 14a + 9}}{2}} \label{eq:wm}
\end{equation}
\end{document}
"""

HEAD = r"""
[symbols]
K = { assume = "positive", example = "1" }
a = { assume = "positive", example = "2" }
r = { assume = "real", example = "1" }
omegap = { assume = "positive", latex = '\omega_p' }
[models.lead]
loop = { transfer_function = '\frac{K(s + a)}{s(s + 1)^3}' }
nonlinearity = { kind = "relay" }
[models.leadr]
loop = { transfer_function = '\frac{K(s + r)}{s(s + 1)^3}' }
nonlinearity = { kind = "relay" }
"""


def _claim(id_, kind, at, model, extra=""):
    return f'[[claims]]\nid = "{id_}"\nkind = "{kind}"\nat = "{at}"\nmodel = "{model}"\n{extra}'


# ------------------------------------------------------------------ 2: positive roots, exactly


def _lead_response():
    s, w = sp.Symbol("s"), sp.Symbol("w", positive=True)
    K, a = sp.symbols("K a", positive=True)
    return hb.frequency_response(K * (s + a) / (s * (s + 1)**3), s, w), w, a


def test_one_positive_and_one_negative_root_in_w2_count_as_one():
    """Im = K(w^4 + (3a - 3) w^2 - a): in W = w^2 the roots have the product -a < 0, so exactly
    one w > 0, for every a > 0; the other closed form is not real."""
    (_, Y), w, a = _lead_response()
    roots, _ = hb.positive_roots(Y, w, exact=True)
    assert len(roots) == 1
    for av in (sp.Rational(1, 10), 1, 2, 50):  # a spot check of the proof, at a few a
        r = roots[0].subs(a, av)
        K = next(x for x in Y.free_symbols if x.name == "K")
        assert r.is_real and float(r) > 0 and abs(Y.subs({a: av, w: r, K: 1}).evalf(60)) < 1e-40


def test_a_root_whose_sign_depends_on_the_parameters_is_no_guess():
    s, w = sp.Symbol("s"), sp.Symbol("w", positive=True)
    K, r = sp.Symbol("K", positive=True), sp.Symbol("r", real=True)
    _, Y = hb.frequency_response(K * (s + r) / (s * (s + 1)**2), s, w)  # Im: r w^2 - r - 2 w^2
    with pytest.raises(ValueError, match="sign"):
        hb.positive_roots(Y, w, exact=True)
    # under r < 0 the one root w^2 = r/(r - 2) is positive
    roots, _ = hb.positive_roots(Y, w, exact=True, assumptions=(r < 0,))
    assert len(roots) == 1 and float(roots[0].subs(r, -3)) > 0


def test_the_only_positive_frequency_with_a_parameter(tmp_path):
    out = run_paper(tmp_path, PAPER, HEAD,
                    _claim("only", "hb_frequency", "eq:wp", "lead", "only = true\n")
                    + _claim("other", "hb_frequency", "eq:wm", "lead",
                             'expected = "REFUTED"\nreason = "not real"\n')
                    + _claim("only-r", "hb_frequency", "eq:wp", "leadr",
                             'only = true\nexpected = "UNDECIDED"\nreason = "r of either sign"\n'))
    assert str(out["only"].verdict) == "VERIFIED", out["only"].outcome.why
    assert "the only positive zero" in out["only"].outcome.why
    assert str(out["other"].verdict) != "VERIFIED"
    assert str(out["only-r"].verdict) != "VERIFIED"


# ------------------------------------------------------------------ 3: equations for a quantity

AMP_PAPER = r"""
\documentclass{article}
\begin{document}
\begin{align}
  \sqrt{A} &= \frac{3\sqrt{K\tau}}{\sqrt{2\pi}} \label{eq:sqrt} \\
  \sqrt{A} &= \frac{9K\tau}{2\pi} \label{eq:sqrt-bare} \\
  A^2 &= \frac{81K^2\tau^2}{4\pi^2} \label{eq:sq} \\
  A^2 &= \frac{9K\tau}{2\pi} \label{eq:sq-bare} \\
  A^2 - \frac{9K\tau}{2\pi} A &= 0 \label{eq:implicit} \\
  A \hat\sigma &= 1 \label{eq:two} \\
  \hat\sigma &= \frac{9K\tau}{2\pi} \label{eq:bare} \\
  \omega_p^2 &= \frac{1}{3\tau^2} \label{eq:w2} \\
  \omega_p^2 \tau^2 &= \frac{1}{3} \label{eq:w2t} \\
  \omega_p^2 &= \frac{1}{\sqrt{3}\tau} \label{eq:w2-bare} \\
  \omega_p + \omega_p^3 &= 1 \label{eq:wimplicit}
\end{align}
\end{document}
"""

AMP_HEAD = r"""
[symbols]
K = { assume = "positive", example = "1" }
tau = { assume = "positive", example = "1/10" }
A = "positive"
sigmahat = "positive"
omegap = { assume = "positive", latex = '\omega_p' }
[models.smc]
loop = { transfer_function = '\frac{K}{s(\tau s + 1)^3}' }
nonlinearity = { kind = "relay" }
"""


def _amp(tmp_path, claims):
    return run_paper(tmp_path, AMP_PAPER, AMP_HEAD, claims)


BARE = 'expected = "REFUTED"\nreason = "the bare amplitude under the printed function"\n'


def test_an_amplitude_printed_under_a_function_is_compared_as_printed(tmp_path):
    out = _amp(tmp_path, _claim("sqrt", "hb_amplitude", "eq:sqrt", "smc")
               + _claim("sqrt-bare", "hb_amplitude", "eq:sqrt-bare", "smc", BARE)
               + _claim("sq", "hb_amplitude", "eq:sq", "smc")
               + _claim("sq-bare", "hb_amplitude", "eq:sq-bare", "smc", BARE)
               + _claim("implicit", "hb_amplitude", "eq:implicit", "smc", 'define = "A"\n')
               + _claim("implicit-read", "hb_amplitude", "eq:implicit", "smc")
               + _claim("bare", "hb_amplitude", "eq:bare", "smc"))
    for i in ("sqrt", "sq", "implicit", "implicit-read", "bare"):
        assert str(out[i].verdict) == "VERIFIED", (i, out[i].outcome.why)
    for i in ("sqrt-bare", "sq-bare"):
        assert str(out[i].verdict) == "REFUTED", (i, out[i].outcome.why)
        assert "in the printed" in out[i].outcome.why


def test_an_amplitude_equation_in_two_symbols_needs_define(tmp_path):
    from dsm_symbolic.reading.claimsfile.schema import ClaimsFileError

    with pytest.raises(ClaimsFileError, match="claim two.*define = the symbol"):
        _amp(tmp_path, _claim("two", "hb_amplitude", "eq:two", "smc"))
    out = _amp(tmp_path, _claim("two", "hb_amplitude", "eq:two", "smc",
                                'define = "A"\nexpected = "REFUTED"\nreason = "1/sigmahat"\n'))
    assert str(out["two"].verdict) != "VERIFIED"


def test_a_frequency_printed_as_a_power_is_its_positive_root(tmp_path):
    out = _amp(tmp_path, _claim("w2", "hb_frequency", "eq:w2", "smc")
               + _claim("w2t", "hb_frequency", "eq:w2t", "smc")
               + _claim("w2-bare", "hb_frequency", "eq:w2-bare", "smc",
                        'expected = "REFUTED"\nreason = "the frequency, not its square"\n'))
    assert str(out["w2"].verdict) == "VERIFIED", out["w2"].outcome.why
    assert str(out["w2t"].verdict) == "VERIFIED", out["w2t"].outcome.why
    assert str(out["w2-bare"].verdict) == "REFUTED"


def test_another_equation_for_the_frequency_is_refused(tmp_path):
    from dsm_symbolic.reading.claimsfile.schema import ClaimsFileError

    with pytest.raises(ClaimsFileError, match="wimplicit.*variable ="):
        _amp(tmp_path, _claim("wimplicit", "hb_frequency", "eq:wimplicit", "smc"))


# ------------------------------------------------------------------ 4: only = true on an equation

ONLY_PAPER = r"""
\documentclass{article}
\begin{document}
\begin{align}
  \tau^2 \omega_p^3 + \omega_p &= \frac{4K}{\pi b} \label{eq:cubic} \\
  \frac{K\omega_p}{1 + \omega_p^2} &= 1 \label{eq:two} \\
  \omega_p \tan(\omega_p\theta) &= \frac{1}{T} \label{eq:delay}
\end{align}
\end{document}
"""

ONLY_HEAD = r"""
[symbols]
K = { assume = "positive", example = "1" }
tau = { assume = "positive", example = "1/10" }
b = { assume = "positive", example = "1/10" }
T = { assume = "positive", example = "1" }
theta = { assume = "positive", example = "1/10" }
omegap = { assume = "positive", latex = '\omega_p' }
[models.hyst]
loop = { transfer_function = '\frac{K}{s(\tau s + 1)}' }
nonlinearity = { kind = "relay_hysteresis", hysteresis = "b" }
[models.lag]
loop = { transfer_function = '\frac{K}{s + 1}' }
nonlinearity = { kind = "relay_hysteresis", hysteresis = '\frac{4}{\pi}' }
[models.delayed]
loop = { transfer_function = '\frac{K}{s(T s + 1)}', delay = '\theta' }
nonlinearity = { kind = "relay" }
"""


def test_only_on_a_frequency_equation_is_honoured(tmp_path):
    eq = 'variable = "omegap"\n'
    out = run_paper(tmp_path, ONLY_PAPER, ONLY_HEAD,
                    _claim("cubic", "hb_frequency", "eq:cubic", "hyst", eq + "only = true\n")
                    + _claim("two", "hb_frequency", "eq:two", "lag", eq)
                    + _claim("two-only", "hb_frequency", "eq:two", "lag",
                             eq + "only = true\nassume = ['K > 2']\n"
                             'expected = "REFUTED"\nreason = "two positive roots"\n')
                    + _claim("two-open", "hb_frequency", "eq:two", "lag",
                             eq + 'only = true\nexpected = "UNDECIDED"\nreason = "K against 2"\n')
                    + _claim("delay-only", "hb_frequency", "eq:delay", "delayed",
                             eq + 'only = true\nexpected = "UNDECIDED"\nreason = "transcendental"\n'))
    assert str(out["cubic"].verdict) == "VERIFIED" and "only positive root" in out["cubic"].outcome.why
    assert str(out["two"].verdict) == "VERIFIED"  # the same equation as the loop's
    assert str(out["two-only"].verdict) == "REFUTED" and "2 positive roots" in out["two-only"].outcome.why
    for i in ("two-open", "delay-only"):  # not ignored: the count is not settled
        assert str(out[i].verdict) == "UNDECIDED", (i, out[i].outcome.why)


# ------------------------------------------------------------------ 5: implicitly defined quantities

LIM_PAPER = r"""
\documentclass{article}
\begin{document}
The HB frequency solves
\begin{equation}
  \tau^2 \omega_p^3 + \omega_p = \frac{4K}{\pi b} \label{eq:freq}
\end{equation}
so that, without the lag, $\lim_{\tau \to 0} \omega_p = \frac{4K}{\pi b}$ and
\begin{equation}
  \lim_{\tau \to 0} \omega_p = \frac{4K}{\pi b} \label{eq:lim}
\end{equation}
while a scaled frequency obeys $\lim_{\tau \to 0} \tau^2 = 0$.
\end{document}
"""


def test_a_limit_of_an_implicitly_defined_frequency_is_not_taken_over_a_free_symbol(tmp_path):
    """omega_p -> 4K/(pi b) as tau -> 0 (true): over a free omega_p it would read omega_p =
    4K/(pi b) and be refuted."""
    sentence = "at = { after = 'so that, without the lag', math = '\\lim_{\\tau \\to 0} \\omega_p = \\frac{4K}{\\pi b}' }\n"
    claims = (_claim("freq", "hb_frequency", "eq:freq", "hyst", 'variable = "omegap"\n')
              + '[[claims]]\nid = "lim"\nkind = "limit"\nat = "eq:lim"\n'
              'expected = "UNDECIDED"\nreason = "implicit"\n'
              + '[[claims]]\nid = "lim-chain"\nkind = "chain"\n' + sentence
              + 'expected = "UNDECIDED"\nreason = "implicit"\n'
              + '[[claims]]\nid = "plain"\nkind = "limit"\n'
              "at = { after = 'a scaled frequency obeys', math = '\\lim_{\\tau \\to 0} \\tau^2 = 0' }\n")
    out = run_paper(tmp_path, LIM_PAPER, ONLY_HEAD, claims)
    assert str(out["freq"].verdict) == "VERIFIED"
    for i in ("lim", "lim-chain"):
        assert str(out[i].verdict) == "UNDECIDED", (i, out[i].outcome.why)
    assert "omegap" in out["lim"].outcome.why and "implicitly" in out["lim"].outcome.why
    assert str(out["plain"].verdict) == "VERIFIED"  # a limit without such a quantity as before
