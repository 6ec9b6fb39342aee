"""HB claims of a delayed loop decided where the HB solution exists.

With the frequency a symbol ``\\Omega`` and ``T`` eliminated through the frequency equation
``T\\Omega\\tan(\\theta\\Omega) = 1``, a point with ``\\theta\\Omega`` in the third quadrant still
solves that equation (``T > 0``), but there ``W(j\\Omega)`` is a positive real number: no harmonic
balance, a negative derived amplitude.  The printed ``4ck/(\\pi\\Omega\\sqrt{1 + T^2\\Omega^2})``
(``4c|W|/\\pi``) differs from ``4ck\\sin(\\theta\\Omega)/(\\pi\\Omega)`` only there: it must not be
REFUTED, and a wrong factor must be refuted at a point of the branch."""

import cmath
import math

import pytest
import sympy as sp

from _claimsfile import run_paper
from dsm_symbolic.reading.claimsfile.second import CONFIRMED

PAPER = r"""
\documentclass{article}
\begin{document}
\begin{equation}
  W(s) = \frac{k\,e^{-\theta s}}{s(Ts + 1)} \label{eq:W}
\end{equation}
\begin{equation}
  \Re\{W(j\Omega)\} = -\frac{k\left(T\Omega\cos(\theta\Omega) - \sin(\theta\Omega)\right)}{\Omega(1 + T^2\Omega^2)} \label{eq:Re}
\end{equation}
\begin{equation}
  T\Omega\tan(\theta\Omega) = 1 \label{eq:freq}
\end{equation}
\begin{equation}
  T\Omega^2 = 1 \label{eq:freq0}
\end{equation}
\begin{equation}
  \bar a = \frac{4ck}{\pi\Omega\sqrt{1 + T^2\Omega^2}} \label{eq:amp}
\end{equation}
\begin{equation}
  \bar a = \frac{4ck}{\pi\sqrt{\Omega^2 + T^2\Omega^4}} \label{eq:amp2}
\end{equation}
\begin{equation}
  \bar a = \frac{4ck\sin(\theta\Omega)}{\pi\Omega} \label{eq:ampsin}
\end{equation}
\begin{equation}
  \bar a = \frac{2ck}{\pi\Omega\sqrt{1 + T^2\Omega^2}} \label{eq:half}
\end{equation}
\end{document}
"""

HEAD = r"""
[paper]
imaginary_unit = "j"
functions = ['W']
[symbols]
k = { assume = "positive", example = "1" }
T = { assume = "positive", example = "1/10" }
c = { assume = "positive", example = "1" }
theta = { assume = "positive", example = "1/50" }
Omega = { assume = "positive", latex = '\Omega' }
abar = { assume = "positive", latex = '\bar a' }
[models.hyd]
loop = { transfer_function = '\frac{k}{s(Ts+1)}', delay = "theta" }
nonlinearity = { kind = "relay", amplitude = "c" }
"""


def _claim(id_, kind, at, **keys):
    lines = [f'id = "{id_}"', f'kind = "{kind}"', f'at = "{at}"', 'model = "hyd"']
    lines += [f"{k} = {v}" for k, v in keys.items()]
    return "[[claims]]\n" + "\n".join(lines) + "\n"


AMP = {"frequency": "'\\Omega'"}


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("branch")
    return run_paper(tmp, PAPER, HEAD, "".join([
        _claim("amp", "hb_amplitude", "eq:amp", **AMP),
        _claim("amp2", "hb_amplitude", "eq:amp2", **AMP),
        _claim("ampsin", "hb_amplitude", "eq:ampsin", **AMP),
        _claim("half", "hb_amplitude", "eq:half", **AMP, expected='"REFUTED"', reason='"factor 2"'),
        _claim("freq", "hb_frequency", "eq:freq", variable='"Omega"'),
        _claim("freq0", "hb_frequency", "eq:freq0", variable='"Omega"', expected='"REFUTED"',
               reason='"the delay dropped"'),
        _claim("re", "frequency_response", "eq:Re", input='"feedback"', expected='"REFUTED"',
               reason='"the sign of sin"'),
    ]))


@pytest.mark.parametrize("cid", ["amp", "amp2", "ampsin"])
def test_the_true_amplitude_is_verified_on_the_branch(out, cid):
    r = out[cid]
    assert str(r.verdict) == "VERIFIED", r.outcome.why
    if cid != "ampsin":  # |sin| = sin needs the branch: shown by squares and signs
        assert "branch" in r.outcome.method and "sin(Omega*theta)" in r.outcome.why, r.outcome.why


def _check_point(r):
    """The counterexample is an HB solution: T > 0 from the frequency equation, W(j Omega)
    real and negative (feedback form), so the HB amplitude 4c|W|/pi is positive there."""
    assert str(r.verdict) == "REFUTED", r.outcome.why
    pt = {k: float(sp.Rational(v)) for k, v in r.outcome.counterexample.items()}
    om, th, k = pt["Omega"], pt["theta"], pt["k"]
    T = 1 / (om * math.tan(th * om))
    assert T > 0
    W = k * cmath.exp(-1j * th * om) / (1j * om * (1j * T * om + 1))
    assert abs(W.imag) < 1e-9 * abs(W) and W.real < 0, (pt, W)
    assert "at a point of the HB branch" in r.outcome.why
    return pt, T, W


def test_a_wrong_factor_is_refuted_at_a_point_of_the_branch(out):
    pt, T, W = _check_point(out["half"])
    printed = 2 * pt["c"] * pt["k"] / (math.pi * pt["Omega"] * math.sqrt(1 + T**2 * pt["Omega"] ** 2))
    assert printed == pytest.approx(2 * pt["c"] * abs(W) / math.pi)  # half the true amplitude


def test_a_frequency_equation_is_compared_on_the_branch(out):
    assert str(out["freq"].verdict) == "VERIFIED", out["freq"].outcome.why
    r = out["freq0"]
    assert str(r.verdict) == "REFUTED", r.outcome.why
    pt = {k: float(sp.Rational(v)) for k, v in r.outcome.counterexample.items()}
    om, th = pt["Omega"], pt["theta"]
    assert 0 < math.sin(th * om) and 0 < math.cos(th * om)  # T > 0 and Re G_sw > 0 there
    assert "at a point of the HB branch: T = " in r.outcome.why, r.outcome.why


def test_a_form_equal_only_on_the_branch_is_undecided_not_refuted(tmp_path):
    """``(2|sin| - sin)`` is ``sin`` where ``sin(theta Omega) > 0`` (the branch) and ``-3 sin``
    elsewhere; not >= 0 by construction, so the squares argument does not apply: UNDECIDED with
    the branch named, never REFUTED at a point off it."""
    paper = PAPER.replace(r"\frac{2ck}{\pi\Omega\sqrt{1 + T^2\Omega^2}}",
                          r"\frac{4ck}{\pi\Omega}\left(2\left|\sin(\theta\Omega)\right| - \sin(\theta\Omega)\right)")
    got = run_paper(tmp_path, paper, HEAD, _claim("x", "hb_amplitude", "eq:half", **AMP))["x"]
    assert str(got.verdict) == "UNDECIDED", got.outcome.why
    assert "HB branch" in got.outcome.why and "sin(Omega*theta)" in got.outcome.why, got.outcome.why


def test_a_wrong_sign_in_the_real_part_is_refuted_and_confirmed_by_the_second_reading(out):
    """``\\cos(\\theta\\Omega) - \\sin(\\theta\\Omega)``: the second reader takes each function's
    parenthesis as its argument (``tests/test_second_reading_arguments.py``), so both readers
    agree on the wrong sign (``Re W = -k(T Omega cos + sin)/(Omega(1 + T^2 Omega^2))``)."""
    r = out["re"]
    assert str(r.verdict) == "REFUTED", r.outcome.why
    assert r.outcome.extra["second_reading"] == CONFIRMED


def test_the_numeric_hb_and_the_first_branch_of_a_delayed_loop_take_only_balancing_roots(tmp_path):
    """Table cells and ``branch = "first"`` of a delayed loop: with theta Omega past pi the
    frequency equation has zeros with W(j Omega) positive real; none of them is an HB solution."""
    from _claimsfile import compile_paper
    from dsm_symbolic.reading.claimsfile import loops as L
    from dsm_symbolic.reading.claimsfile.branches import frequency_at

    _, ctx = compile_paper(tmp_path, PAPER, HEAD, _claim("amp", "hb_amplitude", "eq:amp", **AMP))
    pm = ctx.model_at("hyd", {"theta": "1/2"}, "test")
    sols = L.hb_numeric(pm)
    assert len(sols) >= 2  # the slow crossing and faster ones within the search bound
    v = {s.name: float(x) for s, x in pm.model.values.items()}
    for s in sols:
        om = s["frequency"]
        W = v["k"] * cmath.exp(-1j * v["theta"] * om) / (1j * om * (1j * v["T"] * om + 1))
        assert W.real < 0 and abs(W.imag) < 1e-9 * abs(W) and s["amplitude"] > 0, s
        assert math.sin(v["theta"] * om) > 0  # never the third quadrant
    w1 = float(frequency_at(pm, dict(pm.model.values), "first"))
    assert w1 == pytest.approx(min(s["frequency"] for s in sols))
