"""Every nonlinearity kind through a claims file: describing functions, HB frequencies and
amplitudes and table cells for twisting, the power relay and the dead-zone relay (the
super-twisting paper is tests/test_claimsfile_supertwisting.py); expected numbers computed here
with mpmath, independently of the library."""

import mpmath
import pytest

from dsm_symbolic.verdicts import registry as C
from dsm_symbolic.reading.claimsfile.build import compile_file

PAPER = r"""\documentclass{article}
\begin{document}
Twisting through $1/(s^2(\mu s+1)^2)$ has
\begin{equation} N(a) = \frac{4(c_1 + i c_2)}{\pi a} , \label{eq:Ntw} \end{equation}
\begin{equation} \omega_t = \frac{c_2}{\mu(c_1 + \sqrt{c_1^2 + c_2^2})} , \label{eq:wtw} \end{equation}
\begin{equation} \hat\sigma_t = \frac{4\sqrt{c_1^2 + c_2^2}}{\pi\omega_t^2(1 + \mu^2\omega_t^2)} . \label{eq:atw} \end{equation}
The power relay through $1/(s(\mu s+1)^2)$ has
\begin{equation} N(a) = \frac{\gamma M}{\sqrt{a}} , \label{eq:Npr} \end{equation}
\begin{equation} \omega_r = \frac{1}{\mu} , \qquad \hat\sigma_r = \frac{\gamma^2 M^2\mu^2}{2} . \label{eq:hbpr} \end{equation}
The relay with a dead zone has
\begin{equation} N(a) = \frac{4M}{\pi a}\sqrt{1 - \frac{\delta^2}{a^2}} , \label{eq:Ndz} \end{equation}
\begin{equation} \omega_d = \frac{1}{\mu} , \qquad \hat\sigma_d = \frac{2M\mu}{\pi} . \label{eq:hbdz} \end{equation}
\begin{table}
\begin{tabular}{lcccc}
 & $\omega$ HB & $\hat\sigma$ HB & $\omega$ orbit & $\hat\sigma$ orbit \\
twisting & 23.61 & 0.002420 & 22.82 & 0.002506 \\
power & 100.0 & 0.00003096 & 99.62 & 0.00003131 \\
\end{tabular}
\label{tab:v}
\end{table}
\end{document}
"""

CLAIMS = r"""
[symbols]
mu = { assume = "positive", example = "0.01" }
M = { assume = "positive", example = "1" }
c1 = { assume = "positive", latex = 'c_1', example = "1" }
c2 = { assume = "positive", latex = 'c_2', example = "1/2" }
delta = { assume = "positive", example = "1/1000" }
a = "positive"
omegat = { assume = "positive", latex = '\omega_t' }
omegar = { assume = "positive", latex = '\omega_r' }
omegad = { assume = "positive", latex = '\omega_d' }
sigmat = { assume = "positive", latex = '\hat\sigma_t' }
sigmar = { assume = "positive", latex = '\hat\sigma_r' }
sigmad = { assume = "positive", latex = '\hat\sigma_d' }

[[definitions]]
latex = '\gamma := \frac{2\Gamma(5/4)}{\sqrt{\pi}\,\Gamma(7/4)}'

[models.tw]
loop = { transfer_function = '\frac{1}{s^2(\mu s + 1)^2}' }
nonlinearity = { kind = "twisting", c1 = 'c_1', c2 = 'c_2' }

[models.pr]
loop = { transfer_function = '\frac{1}{s(\mu s + 1)^2}' }
nonlinearity = { kind = "power_relay", amplitude = "M", exponent = "1/2" }

[models.dz]
loop = { transfer_function = '\frac{1}{s(\mu s + 1)^2}' }
nonlinearity = { kind = "dead_zone_relay", amplitude = "M", dead_zone = '\delta' }

[[claims]]
id = "tw-df"
kind = "describing_function"
at = "eq:Ntw"
model = "tw"

[[claims]]
id = "tw-w"
kind = "hb_frequency"
at = "eq:wtw"
model = "tw"
define = "omegat"

[[claims]]
id = "tw-a"
kind = "hb_amplitude"
at = "eq:atw"
model = "tw"

[[claims]]
id = "pr-df"
kind = "describing_function"
at = "eq:Npr"
model = "pr"

[[claims]]
id = "pr-w"
kind = "hb_frequency"
at = { label = "eq:hbpr", equation = 1 }
model = "pr"

[[claims]]
id = "pr-a"
kind = "hb_amplitude"
at = { label = "eq:hbpr", equation = 2 }
model = "pr"
expected = "REFUTED"
reason = "deliberate: the amplitude is (gamma M mu/2)^2, a quarter, not a half"

[[claims]]
id = "dz-df"
kind = "describing_function"
at = "eq:Ndz"
model = "dz"
assume = ['a > \delta']

[[claims]]
id = "dz-w"
kind = "hb_frequency"
at = { label = "eq:hbdz", equation = 1 }
model = "dz"
assume = ['M\mu \ge \pi\delta']

[[claims]]
id = "dz-a"
kind = "hb_amplitude"
at = { label = "eq:hbdz", equation = 2 }
model = "dz"
expected = "REFUTED"
reason = "2 M mu/pi is the ideal relay's amplitude r = 4 M Re G_sw/pi (Re G_sw = mu/2 at w = 1/mu); the dead zone balances at a+-^2 = (r^2/2)(1 +- sqrt(1 - 4 delta^2/r^2)), both below r for delta > 0"

[[claims]]
id = "t"
kind = "table"
table = "tab:v"
rows = [ { row = 2, name = "tw", model = "tw" }, { row = 3, name = "pr", model = "pr" } ]
columns = [
  { column = 2, name = "w-hb", quantity = "hb_frequency" },
  { column = 3, name = "a-hb", quantity = "hb_amplitude" },
  { column = 4, name = "w-orbit", quantity = "orbit_frequency" },
  { column = 5, name = "a-orbit", quantity = "orbit_amplitude" },
]
"""


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    d = tmp_path_factory.mktemp("kinds")
    (d / "paper.tex").write_text(PAPER)
    (d / "claims.toml").write_text(CLAIMS)
    reg, ctx = compile_file(d / "paper.tex", d / "claims.toml")
    return {r.claim.id: r for r in C.run(reg, ctx)}


def test_every_kind_gets_its_expected_verdict_through_the_claims_file(results):
    assert [i for i, r in results.items() if not r.ok] == []
    for cid in ("tw-df", "tw-w", "tw-a", "pr-df", "pr-w", "dz-df", "dz-w"):
        assert str(results[cid].verdict) == "VERIFIED", cid
    assert str(results["pr-a"].verdict) == "REFUTED"
    assert sorted(i for i, r in results.items() if i.startswith("t:") and str(r.verdict) == "VERIFIED") == [
        "t:pr:a-hb", "t:pr:a-orbit", "t:pr:w-hb", "t:pr:w-orbit",
        "t:tw:a-hb", "t:tw:a-orbit", "t:tw:w-hb", "t:tw:w-orbit"]


def test_the_printed_twisting_hb_cells_solve_the_complex_hb_equation():
    # P(i w) N(a) = -1 with P = 1/((i w)^2 (1 + i mu w)^2), N = 4 (c1 + i c2)/(pi a)
    mu, c1, c2 = 0.01, 1.0, 0.5

    def eq(w, a):
        z = 4 * (c1 + 1j * c2) / (mpmath.pi * a) / ((1j * w) ** 2 * (1 + 1j * mu * w) ** 2) + 1
        return [mpmath.re(z), mpmath.im(z)]

    with mpmath.workdps(30):
        w, a = mpmath.findroot(eq, (mpmath.mpf(20), mpmath.mpf("0.002")))
    assert abs(w - 23.61) <= 0.005 and abs(a - 0.002420) <= 5e-7


def test_the_printed_power_relay_amplitude_against_the_fourier_integral():
    # N1(a) = (2/(pi a)) int_0^pi sqrt(a sin t) sin t dt; at w = 1/mu, Re G_sw = mu/2: N1(a) mu/2 = 1
    mu = 0.01

    def N1(a):
        return 2 / (mpmath.pi * a) * mpmath.quad(lambda t: mpmath.sqrt(a * mpmath.sin(t)) * mpmath.sin(t),
                                                 [0, mpmath.pi])

    a = mpmath.findroot(lambda a: N1(a) * mu / 2 - 1, (mpmath.mpf("1e-5"), mpmath.mpf("1e-4")),
                        solver="anderson")
    assert abs(a - 0.00003096) <= 5e-9


@pytest.mark.parametrize("assume,verdict", [
    ("", "UNDECIDED"), ("assume = ['a > \\delta']\n", "VERIFIED"),
    ("assume = ['\\delta < a']\n", "VERIFIED"), ("assume = ['a \\ge \\delta']\n", "UNDECIDED"),
    # implied, but not stated as c (a - delta) > 0: the conservative side
    ("assume = ['a > 2\\delta']\n", "UNDECIDED"),
])
def test_a_dead_zone_formula_is_verified_only_on_the_domain_the_claim_states(tmp_path, assume, verdict):
    # for a <= delta the describing function is 0 (the formula is imaginary below delta)
    paper = PAPER.split(r"\begin{table}")[0] + "\\end{document}\n"
    claims = CLAIMS.split("[[claims]]")[0] + (
        '[[claims]]\nid = "dz-df"\nkind = "describing_function"\nat = "eq:Ndz"\nmodel = "dz"\n'
        + assume)
    (tmp_path / "paper.tex").write_text(paper)
    (tmp_path / "claims.toml").write_text(claims)
    reg, ctx = compile_file(tmp_path / "paper.tex", tmp_path / "claims.toml")
    (r,) = [r for r in C.run(reg, ctx) if r.claim.id == "dz-df"]
    assert str(r.verdict) == verdict
    if verdict == "UNDECIDED":
        assert "a > delta" in r.outcome.why and "dead_zone_relay" in r.outcome.why
