"""A loop with an input delay, read whole: its transfer function holds ``e^{-theta s}``, its
frequency response ``e^{-i w theta}``, its HB claims the delay's phase; every true printed form
VERIFIED exactly, the same form without the delay REFUTED at an exact point."""

import pytest
import sympy as sp

from _claimsfile import run_paper

PAPER = r"""
\documentclass{article}
\begin{document}
The delayed loop is
\begin{equation}
  G(s) = \frac{K e^{-\theta s}}{s(T s + 1)} \label{eq:G}
\end{equation}
and, dropping the delay,
\begin{equation}
  G(s) = \frac{K}{s(T s + 1)} \label{eq:G0}
\end{equation}
\begin{align}
  \Re\{G(i\omega)\} &= -\frac{K(\omega T\cos(\omega\theta) + \sin(\omega\theta))}{\omega(1 + \omega^2 T^2)} \label{eq:re} \\
  \Im\{G(i\omega)\} &= \frac{K(\omega T\sin(\omega\theta) - \cos(\omega\theta))}{\omega(1 + \omega^2 T^2)} \label{eq:im} \\
  \Re\{G(i\omega)\} &= -\frac{K T}{1 + \omega^2 T^2} \label{eq:re0} \\
  |G(i\omega)| &= \frac{K}{\omega\sqrt{1 + \omega^2 T^2}} \label{eq:abs}
\end{align}
The HB equation is
\begin{equation}
  G(i\omega) = -\frac{1}{N(a)} \label{eq:hb}
\end{equation}
The frequency solves
\begin{equation}
  \omega_p T \tan(\omega_p\theta) = 1 \label{eq:freq}
\end{equation}
rather than the delay-free
\begin{equation}
  \omega_p^2 T = 1 \label{eq:freq0}
\end{equation}
and the amplitude there is
\begin{equation}
  \hat\sigma = \frac{4K\sin(\omega_p\theta)}{\pi\omega_p} \label{eq:amp}
\end{equation}
not the delay-free
\begin{equation}
  \hat\sigma = \frac{4KT}{\pi(1 + \omega_p^2 T^2)} \label{eq:amp0}
\end{equation}
For the delayed integrator $\frac{K e^{-\theta s}}{s}$ the first HB frequency is
\begin{equation}
  \omega_q = \frac{\pi}{2\theta} \label{eq:wq}
\end{equation}
the next zero has no positive amplitude
\begin{equation}
  \omega_q = \frac{3\pi}{2\theta} \label{eq:wq3}
\end{equation}
and the delay-free reading is
\begin{equation}
  \omega_q = \frac{1}{\theta} \label{eq:wq0}
\end{equation}
with the amplitude
\begin{equation}
  \hat a = \frac{8 K \theta}{\pi^2} \label{eq:aq}
\end{equation}
\end{document}
"""

HEAD = r"""
[symbols]
K = { assume = "positive", example = "1" }
T = { assume = "positive", example = "1" }
theta = { assume = "positive", example = "1/10" }
omega = "positive"
a = "positive"
omegap = { assume = "positive", latex = '\omega_p' }
omegaq = { assume = "positive", latex = '\omega_q' }
sigmahat = "positive"
ahat = { assume = "positive", latex = '\hat a' }
[models.lag]
loop = { transfer_function = '\frac{K}{s(T s + 1)}', delay = '\theta' }
nonlinearity = { kind = "relay" }
[models.int]
loop = { transfer_function = '\frac{K}{s}', delay = '\theta' }
nonlinearity = { kind = "relay" }
"""


def _claim(id_, kind, at, model="lag", **keys):
    lines = [f'id = "{id_}"', f'kind = "{kind}"', f'at = "{at}"', f'model = "{model}"']
    lines += [f"{k} = {v}" for k, v in keys.items()]
    return "[[claims]]\n" + "\n".join(lines) + "\n"


WRONG = 'expected = "REFUTED"\nreason = "the delay dropped"\n'


def _run(tmp_path, *claims):
    return run_paper(tmp_path, PAPER, HEAD, "".join(claims))


def _refuted_at_a_point(r):
    assert str(r.verdict) == "REFUTED", r.outcome.why
    assert r.outcome.counterexample, r.outcome.why  # an exact point, not just "differs"
    return {k: sp.Rational(v) for k, v in r.outcome.counterexample.items()}


def test_the_transfer_function_holds_the_delay(tmp_path):
    out = _run(tmp_path, _claim("tf", "transfer_function", "eq:G", input='"feedback"'),
               _claim("tf0", "transfer_function", "eq:G0", input='"feedback"') + WRONG)
    assert str(out["tf"].verdict) == "VERIFIED" and "exponentials" in out["tf"].outcome.method
    p = _refuted_at_a_point(out["tf0"])
    K, T, th, s = (p[k] for k in ("K", "T", "theta", "s"))
    assert K / (s * (T * s + 1)) != K * sp.exp(-th * s) / (s * (T * s + 1))


def test_the_frequency_response_holds_the_delay(tmp_path):
    out = _run(tmp_path, *(_claim(i, "frequency_response", f"eq:{i}", input='"feedback"')
                           for i in ("re", "im", "abs")),
               _claim("re0", "frequency_response", "eq:re0", input='"feedback"') + WRONG)
    for i in ("re", "im", "abs"):
        assert str(out[i].verdict) == "VERIFIED", (i, out[i].outcome.why)
    p = _refuted_at_a_point(out["re0"])
    K, T, th, w = (p[k] for k in ("K", "T", "theta", "omega"))
    delayed = -K * (w * T * sp.cos(w * th) + sp.sin(w * th)) / (w * (1 + w**2 * T**2))
    assert abs(float(delayed + K * T / (1 + w**2 * T**2))) > 1e-12


def test_the_frequency_response_at_a_point_where_only_the_delay_differs(tmp_path):
    """Forms with cos/sin decided by the exponentials, not by treating cos(2u) and cos(u) as
    unrelated: a double-angle rewriting is VERIFIED, a wrong one REFUTED at a point."""
    from dsm_symbolic.decision.exact.decide import equal

    w, th = sp.symbols("w theta", positive=True)
    assert str(equal(sp.cos(2 * w * th), 2 * sp.cos(w * th)**2 - 1).verdict) == "VERIFIED"
    assert str(equal(sp.tan(w * th / 2), sp.sin(w * th) / (1 + sp.cos(w * th))).verdict) == "VERIFIED"
    out = equal(sp.cos(2 * w * th), 2 * sp.cos(w * th)**2)
    assert str(out.verdict) == "REFUTED" and out.counterexample


def test_hb_frequency_equation_and_amplitude_hold_the_delay(tmp_path):
    out = _run(tmp_path, _claim("freq", "hb_frequency", "eq:freq", variable='"omegap"'),
               _claim("freq0", "hb_frequency", "eq:freq0", variable='"omegap"') + WRONG,
               _claim("amp", "hb_amplitude", "eq:amp", frequency="'\\omega_p'"),
               _claim("amp0", "hb_amplitude", "eq:amp0", frequency="'\\omega_p'") + WRONG)
    assert str(out["freq"].verdict) == "VERIFIED", out["freq"].outcome.why
    assert str(out["amp"].verdict) == "VERIFIED", out["amp"].outcome.why
    for i in ("freq0", "amp0"):
        _refuted_at_a_point(out[i])


def test_hb_frequency_values_hold_the_delay(tmp_path):
    out = _run(tmp_path, _claim("wq", "hb_frequency", "eq:wq", model="int"),
               _claim("wq3", "hb_frequency", "eq:wq3", model="int")
               + 'expected = "REFUTED"\nreason = "sin(3 pi/2) < 0: no positive amplitude"\n',
               _claim("wq0", "hb_frequency", "eq:wq0", model="int") + WRONG,
               _claim("aq", "hb_amplitude", "eq:aq", model="int", frequency="'\\frac{\\pi}{2\\theta}'"))
    assert str(out["wq"].verdict) == "VERIFIED", out["wq"].outcome.why
    assert str(out["aq"].verdict) == "VERIFIED", out["aq"].outcome.why
    assert str(out["wq3"].verdict) == "REFUTED" and "positive amplitude" in out["wq3"].outcome.why
    _refuted_at_a_point(out["wq0"])


def test_a_delayed_loop_has_no_closed_form_frequency(tmp_path):
    out = _run(tmp_path, _claim("amp", "hb_amplitude", "eq:amp")
               + 'expected = "UNDECIDED"\nreason = "transcendental"\n')
    assert str(out["amp"].verdict) == "UNDECIDED" and "delay" in out["amp"].outcome.why


@pytest.mark.parametrize("printed, defined, verdict", [
    (r"G(i\omega) e^{-i\omega\theta} = -\frac{1}{N(a)}", False, "VERIFIED"),
    (r"G(i\omega) = -\frac{1}{N(a)}", True, "VERIFIED"),
    (r"G(i\omega) = -\frac{1}{N(a)}", False, "UNDECIDED"),
    (r"G(i\omega) e^{i\omega\theta} = -\frac{1}{N(a)}", False, "REFUTED"),
    (r"G(i\omega) e^{-i\omega\theta} = -\frac{1}{N(a)}", True, "REFUTED"),
])
def test_the_hb_equation_of_a_delayed_loop(tmp_path, printed, defined, verdict):
    """``G(i w) e^{-i w theta} = -1/N(a)`` with ``G`` the delay-free part, or ``G(i w) = -1/N(a)``
    with ``G`` defined as the whole delayed loop; the delay twice or with the wrong sign is
    REFUTED, an undefined ``G`` without the factor UNDECIDED."""
    paper = PAPER.replace(r"G(i\omega) = -\frac{1}{N(a)} \label{eq:hb}", printed + r" \label{eq:hb}")
    tf = _claim("tf", "transfer_function", "eq:G", input='"feedback"') + 'define = "G"\n' if defined else ""
    extra = "" if verdict == "VERIFIED" else f'expected = "{verdict}"\nreason = "as the test says"\n'
    out = run_paper(tmp_path, paper, HEAD, tf + _claim("hb", "hb_equation", "eq:hb") + extra)
    assert str(out["hb"].verdict) == verdict, out["hb"].outcome.why


def test_a_table_row_reads_the_delay_at_its_values(tmp_path):
    """The numeric HB of a row uses the row's delay, not the example's."""
    from _claimsfile import compile_paper
    from dsm_symbolic.reading.claimsfile import loops as L

    _, ctx = compile_paper(tmp_path, PAPER, HEAD, _claim("tf", "transfer_function", "eq:G", input='"feedback"'))
    row = ctx.model_at("lag", {"theta": "1/5"}, "claims.t")
    assert row.model.delay == sp.Rational(1, 5) and ctx.models["lag"].model.delay == sp.Rational(1, 10)
    assert row.delay == ctx.models["lag"].delay == sp.Symbol("theta", positive=True)
    w_row = L.hb_numeric(row)[0]["frequency"]
    w_ex = L.hb_numeric(ctx.models["lag"])[0]["frequency"]
    # omega T tan(omega theta) = 1 at each delay (T = 1)
    for w, th in ((w_row, 0.2), (w_ex, 0.1)):
        assert abs(w * float(sp.tan(w * th)) - 1) < 1e-9


def test_a_defined_delayed_function_in_later_claims(tmp_path):
    """define = "G" on the delayed transfer function: Re{G(i w)} in an identity holds the delay,
    and a transfer function claim at G(i w) is refused (it is a frequency response)."""
    from dsm_symbolic.reading.claimsfile.schema import ClaimsFileError

    paper = PAPER.replace(r"\end{document}", r"""
\begin{equation}
  \Re\{G(i\omega)\} = -\frac{K(\omega T\cos(\omega\theta) + \sin(\omega\theta))}{\omega(1 + \omega^2 T^2)} \label{eq:id}
\end{equation}
\begin{equation}
  G(i\omega) = \frac{K}{i\omega(1 + i\omega T)} \label{eq:Giw}
\end{equation}
\end{document}""")
    tf = _claim("tf", "transfer_function", "eq:G", input='"feedback"') + 'define = "G"\n'
    out = run_paper(tmp_path, paper, HEAD, tf + '[[claims]]\nid = "id"\nkind = "identity"\nat = "eq:id"\n')
    assert str(out["id"].verdict) == "VERIFIED", out["id"].outcome.why
    with pytest.raises(ClaimsFileError, match="claim giw.*frequency_response"):
        run_paper(tmp_path, paper, HEAD, _claim("giw", "transfer_function", "eq:Giw", input='"feedback"'))
