"""A quantity defined as a root (an HB frequency without a closed form) is a certified number at
the paper's example values: value claims on it are decided to their printed digits."""

import pickle
import subprocess
import sys

import mpmath
import pytest
import sympy as sp

from dsm_symbolic.analysis.hb import derive as hb
from dsm_symbolic.decision.exact.certroot import CertifiedRoot, real_roots
from dsm_symbolic.decision.exact.intervals import enclose

W = sp.Dummy("w", positive=True)
# Im G(i w) = -pi b/(4M) for G = 1/(s(s+1)(s+2)), b = 1/10, M = 1, cleared of denominators
QUINTIC = W**5 * sp.pi + 5 * W**3 * sp.pi + 40 * W**2 + 4 * W * sp.pi - 80


def _mp_roots(expr):
    coeffs = [complex(sp.N(c, 60)) for c in sp.Poly(expr, W).all_coeffs()]
    with mpmath.workdps(50):
        return sorted(float(r.real) for r in mpmath.polyroots(coeffs, maxsteps=200, extraprec=200)
                      if abs(r.imag) < 1e-30)


def test_a_root_with_pi_in_its_coefficients_is_enclosed_and_agrees_with_mpmath():
    roots = real_roots(QUINTIC, W)
    assert [float(sp.N(r, 20)) for r in roots] == pytest.approx(_mp_roots(QUINTIC), abs=1e-14)
    r = roots[0]
    assert r.free_symbols == set() and r.is_positive is True
    lo, hi = enclose(r, prec=200)
    assert 0 < hi - lo < sp.Rational(1, 2**150)
    # the enclosure holds the root: the polynomial changes sign across it (mpmath, 60 digits)
    with mpmath.workdps(60):
        f = sp.lambdify(W, QUINTIC, "mpmath")
        assert f(mpmath.mpf(lo.numerator) / lo.denominator) * f(mpmath.mpf(hi.numerator) / hi.denominator) <= 0


def test_comparisons_and_pickling():
    r = real_roots(QUINTIC, W)[0]
    assert sp.Gt(r, 1) is sp.true and sp.Gt(r, sp.Rational(106, 100)) is sp.false
    assert pickle.loads(pickle.dumps(r)) == r
    assert r.xreplace({W: 5}) == r  # its polynomial's variable is its own


def test_positive_roots_without_radicals_are_exact_or_certified():
    rational = W**5 - 3 * W + 1
    got, _ = hb.positive_roots(rational, W)
    assert all(isinstance(x, sp.CRootOf) for x in got) and len(got) == 2
    got, _ = hb.positive_roots(QUINTIC, W)
    assert len(got) == 1 and isinstance(got[0], CertifiedRoot)


PAPER = r"""
\documentclass{article}
\begin{document}
The loop $\frac{1}{s(s+1)(s+2)}$ with a relay of hysteresis $b = 0.1$ and $M = 1$ oscillates at
$\omega_h = FREQ$ rad/s with amplitude $a_h = AMP$.
\end{document}
"""

CLAIMS = r"""
[symbols]
b = { assume = "positive", example = "1/10" }
M = { assume = "positive", example = "1" }
omegah = { assume = "positive", latex = '\omega_h' }
ah = { assume = "positive", latex = 'a_h' }

[models.hyst]
loop = { transfer_function = '\frac{1}{s(s+1)(s+2)}' }
nonlinearity = { kind = "relay_hysteresis", amplitude = "M", hysteresis = "b" }

[[claims]]
id = "freq"
kind = "value"
at = { after = "oscillates at", math = '\omega_h = FREQ' }
exact = '\omega_h'
derive = { omegah = { model = "hyst", quantity = "hb_frequency" } }
values = { b = "1/10", M = "1" }

[[claims]]
id = "amp"
kind = "value"
at = { after = "with amplitude", math = 'a_h = AMP' }
exact = 'a_h'
derive = { ah = { model = "hyst", quantity = "hb_amplitude" } }
values = { b = "1/10", M = "1" }
"""


def _check(tmp_path, freq, amp):
    (tmp_path / "p.tex").write_text(PAPER.replace("FREQ", freq).replace("AMP", amp))
    (tmp_path / "p.claims.toml").write_text(CLAIMS.replace("FREQ", freq).replace("AMP", amp))
    from dsm_symbolic.verdicts import registry as C
    from dsm_symbolic.reading.claimsfile.build import compile_file

    reg, ctx = compile_file(tmp_path / "p.tex", tmp_path / "p.claims.toml")
    return {r.claim.id: r for r in C.run(reg, ctx)}


@pytest.mark.parametrize("freq,amp,want", [
    ("1.053", "0.368", ("VERIFIED", "VERIFIED")),
    ("1.05305", "0.36836", ("VERIFIED", "VERIFIED")),     # more digits, still right
    ("1.06", "0.36", ("REFUTED", "REFUTED")),             # wrong in the last digit (1.05, 0.37)
    ("1.0531", "0.3683", ("REFUTED", "REFUTED")),         # 1.053047 and 0.368358 round otherwise
])
def test_printed_values_of_a_frequency_without_a_closed_form(tmp_path, freq, amp, want):
    out = _check(tmp_path, freq, amp)
    got = (str(out["freq"].verdict), str(out["amp"].verdict))
    assert got == want, (out["freq"].outcome.why, out["amp"].outcome.why)


def test_the_certified_frequency_is_the_numeric_layers_hb_solution(tmp_path):
    out = _check(tmp_path, "1.053", "0.368")
    lo, hi = (float(sp.Rational(x)) for x in out["freq"].outcome.certificate["enclosure"])
    root = __import__("pathlib").Path(__file__).resolve().parent.parent
    p = subprocess.run([sys.executable, "-m", "dsm_symbolic.cli", "analyze", "examples/relay_hysteresis.toml",
                        "--no-orbit", "--json"], capture_output=True, text=True, timeout=120, cwd=root)
    import json

    sols = json.loads(p.stdout)["hb"]
    assert len(sols) == 1 and sols[0]["frequency"] == pytest.approx((lo + hi) / 2, abs=1e-12)
    assert hi - lo < 1e-30
