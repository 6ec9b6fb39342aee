"""HB amplitudes with square roots (a twisting controller on a plant with two lags, whose HB
frequency is a root of a quadratic): a wrong factor is REFUTED at once, at a point re-checked
here with mpmath, also with ``frequency`` naming the printed frequency; the amplitude written
as the paper prints it and in closed form (the radicand spelled otherwise) stays VERIFIED."""

import mpmath
import pytest
import sympy as sp

from dsm_symbolic.verdicts import registry as C
from dsm_symbolic.verdicts.registry import REFUTED, VERIFIED

from _claimsfile import compile_paper

PAPER = r"""\documentclass{article}
\begin{document}
A twisting controller with gains $c_1 > c_2 > 0$ drives the plant
$W(s) = K/(s(T s + 1)(\tau s + 1))$.  Harmonic balance gives
\begin{equation}
  \Omega^\star = \frac{c_2(T + \tau) + \sqrt{c_2^2 (T + \tau)^2 + 4 c_1^2 T\tau}}{2 c_1 T\tau} \label{eq:Om}
\end{equation}
and the amplitude
\begin{equation}
  A^\star = \frac{4 c_1 K}{\pi (T + \tau)(\Omega^\star)^2} , \label{eq:A}
\end{equation}
that is,
\begin{equation}
  A^\star = \frac{16 c_1^3 K T^2\tau^2}{\pi (T + \tau)\bigl(c_2(T + \tau) + \sqrt{c_2^2 (T + \tau)^2 + 4 c_1^2 T\tau}\bigr)^2} . \label{eq:Aclosed}
\end{equation}
A factor lost in the real part would give
\begin{equation}
  A^\star = \frac{2 c_1 K}{\pi (T + \tau)(\Omega^\star)^2} . \label{eq:Awrong}
\end{equation}
\end{document}
"""

HEAD = r"""
[paper]
title = "Twisting through two lags"
assume = ['c_1 > c_2']

[symbols]
K = { assume = "positive", example = "2" }
T = { assume = "positive", example = "1/10" }
tau = { assume = "positive", example = "1/100" }
c1 = { assume = "positive", latex = 'c_1', example = "3" }
c2 = { assume = "positive", latex = 'c_2', example = "1" }
Omegastar = { assume = "positive", latex = '\Omega^\star' }
Astar = { assume = "positive", latex = 'A^\star' }

[models.tw]
loop = { transfer_function = '\frac{K}{s(T s + 1)(\tau s + 1)}' }
nonlinearity = { kind = "twisting", c1 = 'c_1', c2 = 'c_2' }
"""

CLAIMS = r"""
[[claims]]
id = "frequency"
kind = "hb_frequency"
at = "eq:Om"
model = "tw"
define = "Omegastar"

[[claims]]
id = "amplitude"
kind = "hb_amplitude"
at = "eq:A"
model = "tw"
define = "Astar"

[[claims]]
id = "closed"
kind = "hb_amplitude"
at = "eq:Aclosed"
model = "tw"

[[claims]]
id = "wrong"
kind = "hb_amplitude"
at = "eq:Awrong"
model = "tw"

[[claims]]
id = "wrong-at"
kind = "hb_amplitude"
at = "eq:Awrong"
model = "tw"
frequency = '\Omega^\star'
"""


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    reg, ctx = compile_paper(tmp_path_factory.mktemp("amp"), PAPER, HEAD, CLAIMS)
    # a budget the squares of the sides used to exceed on the wrong factor (out of time)
    return {r.claim.id: r.outcome for r in C.run(reg, ctx, budget=60)}


def _amplitudes(point):
    """The printed (factor 2) and the true (factor 4) amplitude at the point, in mpmath."""
    with mpmath.workdps(40):
        K, T, t, c1, c2 = (mpmath.mpf(sp.Rational(point[n]).p) / sp.Rational(point[n]).q
                           for n in ("K", "T", "tau", "c1", "c2"))
        w = (c2 * (T + t) + mpmath.sqrt(c2**2 * (T + t) ** 2 + 4 * c1**2 * T * t)) / (2 * c1 * T * t)
        return 2 * c1 * K / (mpmath.pi * (T + t) * w**2), 4 * c1 * K / (mpmath.pi * (T + t) * w**2)


def test_the_amplitude_as_printed_and_in_closed_form_is_verified(results):
    for cid in ("frequency", "amplitude", "closed"):
        assert results[cid].verdict is VERIFIED, (cid, results[cid].why)
    assert "modulo y^2 = radicand" in results["closed"].method


@pytest.mark.parametrize("cid", ["wrong", "wrong-at"])
def test_a_wrong_factor_is_refuted_at_an_exact_point(results, cid):
    out = results[cid]
    assert out.verdict is REFUTED, out.why
    assert "rational point" in out.method
    pt = out.counterexample
    assert sp.Rational(pt["c1"]) > sp.Rational(pt["c2"]) > 0  # the paper's assumption holds there
    printed, true = _amplitudes(pt)
    assert abs(printed - true) > mpmath.mpf(10) ** -10 * abs(true)
