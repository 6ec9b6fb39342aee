"""The HB amplitude of a loop whose describing function has no closed-form inverse (a
saturation, the boundary layer of width ``eps``), derived at a point as a certified root of the
amplitude equation (:mod:`dsm_symbolic.reading.claimsfile.hbamplitude`), in monotone, statement
and table claims.

The loop: ``omega_n^2/(s (s^2 + 2 zeta omega_n s + omega_n^2))`` behind a saturation of level
``k`` and width ``eps``.  ``Im G(i w) = 0`` at ``w = omega_n``, where ``|G| = 1/(2 zeta omega_n)``;
the relay's amplitude is ``A0 = 2 k/(pi zeta omega_n)`` and the boundary layer's ``a`` solves
``(2k/(pi eps))(asin(eps/a) + (eps/a) sqrt(1 - eps^2/a^2)) = 2 zeta omega_n`` on ``a > eps``.
At ``zeta = 7/10, omega_n = 40, k = 2`` an independent solve (mpmath's findroot, :func:`_a`)
gives ``a(1/100) = 0.0450974``, ``a(3/100) = 0.0410041``, ``A0 = 0.0454728``: the amplitude
decreases with ``eps``, and ``a(3/100)/A0 = 0.90173`` (a reduction below 10 %, not below 5 %).
"""

import mpmath
import pytest
import sympy as sp

from _claimsfile import run_paper

PAPER = r"""
\section{Boundary layer}
The boundary-layer amplitude $\bar a$ changes with the width, and with the largest width the
boundary layer reduces the amplitude by less than ten percent.
\begin{table}\begin{tabular}{cc}
$\varepsilon$ & $\bar a$ \\
0.01 & 0.04510 \\
0.03 & 0.04100 \\
0.02 & 0.04438 \\
\end{tabular}\label{tab:a}\end{table}
"""

HEAD = r"""
[paper]
assume = ['\zeta < 1']

[symbols]
zeta = { assume = "positive", latex = '\zeta', example = "7/10" }
omega_n = { assume = "positive", latex = '\omega_n', example = "40" }
k = { assume = "positive", example = "2" }
varepsilon = { assume = "positive", latex = '\varepsilon', example = "1/100" }
abar = { assume = "positive", latex = '\bar a' }
A0 = { assume = "positive", latex = 'A_0' }

[models.relay]
loop = { transfer_function = '\frac{\omega_n^2}{s(s^2 + 2\zeta\omega_n s + \omega_n^2)}' }
nonlinearity = { kind = "relay", amplitude = "k" }

[models.bl]
loop = { transfer_function = '\frac{\omega_n^2}{s(s^2 + 2\zeta\omega_n s + \omega_n^2)}' }
nonlinearity = { kind = "saturation", amplitude = "k", limit = '\varepsilon' }
"""

VALUES = 'values = { zeta = "7/10", omega_n = "40", k = "2" }'
DERIVE = '{ abar = { model = "bl", quantity = "hb_amplitude" } }'
BOTH = ('{ abar = { model = "bl", quantity = "hb_amplitude" }, '
        'A0 = { model = "relay", quantity = "hb_amplitude" } }')


def _a(eps, zeta=0.7, wn=40, k=2):
    """The boundary layer's amplitude of the module docstring, by mpmath (not the checker)."""
    mpmath.mp.dps = 30
    eps = mpmath.mpf(eps)

    def f(a):
        r = eps / a
        return 2 * k / (mpmath.pi * eps) * (mpmath.asin(r) + r * mpmath.sqrt(1 - r**2)) - 2 * zeta * wn

    return mpmath.findroot(f, (eps * 1.0001, 1), solver="bisect")


def test_the_independent_numbers_of_the_docstring():
    a1, a3, A0 = _a("0.01"), _a("0.03"), 2 * 2 / (mpmath.pi * 0.7 * 40)
    assert [f"{float(v):.7f}" for v in (a1, a3, A0)] == ["0.0450974", "0.0410041", "0.0454728"]
    assert f"{float(a3 / A0):.5f}" == "0.90173"


def _monotone(cid, direction, expected, between='["1/100", "3/100"]', latex="\\bar a"):
    span = f"between = {between}\n" if between else ""
    return f"""
[[claims]]
id = "{cid}"
kind = "monotone"
at = {{ sentence = "The boundary-layer amplitude", latex = '{latex}' }}
over = "varepsilon"
direction = "{direction}"
{span}{VALUES}
derive = {DERIVE}
expected = "{expected}"
reason = "as stated"
"""


def _statement(cid, latex, expected):
    return f"""
[[claims]]
id = "{cid}"
kind = "statement"
at = {{ sentence = "with the largest width", latex = '{latex}' }}
quantifier = "exists"
witness = {{ zeta = "7/10", omega_n = "40", k = "2", varepsilon = "3/100" }}
derive = {BOTH}
expected = "{expected}"
reason = "as stated"
"""


def _run(tmp_path, claims):
    return {k: (r.verdict.value, r.outcome.why) for k, r in run_paper(tmp_path, PAPER, HEAD, claims).items()}


def test_a_false_monotone_statement_is_refuted_by_two_certified_values(tmp_path):
    got = _run(tmp_path, _monotone("inc", "increasing", "REFUTED") + _monotone("dec", "decreasing", "VERIFIED"))
    assert got["inc"][0] == "REFUTED", got
    # both ends in the reason, each the root at its own width
    assert got["inc"][1].startswith("varepsilon = 1/100: 0.0450974, varepsilon = 3/100: 0.0410041; "
                                    "0.0410041 < 0.0450974"), got
    # the true direction is never refuted (between: the comparison of the two ends)
    assert got["dec"][0] == "VERIFIED", got


@pytest.mark.parametrize("latex, direction, expected", [
    (r"2\bar a", "increasing", "REFUTED"),      # the same quantity, doubled
    (r"-\bar a", "increasing", "VERIFIED"),     # its negative grows: the amplitude decreases
    (r"\bar a^2", "decreasing", "VERIFIED"),
])
def test_an_equivalent_rewrite_of_the_quantity_keeps_its_verdict(tmp_path, latex, direction, expected):
    paper = PAPER.replace("$\\bar a$ changes", f"${latex}$ changes")
    r = run_paper(tmp_path, paper, HEAD, _monotone("m", direction, expected, latex=latex))["m"]
    assert r.verdict.value == expected, r.outcome.why


def test_over_the_whole_domain_a_number_proves_no_monotonicity(tmp_path):
    # without between the quantity would be needed as a function of eps: no closed form, so
    # neither direction is decided (never refuted, never verified on two points)
    got = _run(tmp_path, _monotone("inc", "increasing", "UNDECIDED", between=None)
               + _monotone("dec", "decreasing", "UNDECIDED", between=None))
    assert (got["inc"][0], got["dec"][0]) == ("UNDECIDED", "UNDECIDED"), got
    assert "saturation" in got["dec"][1] and "between = [a, b]" in got["dec"][1], got


@pytest.mark.parametrize("latex, expected", [
    (r"\bar a > \frac{9}{10} A_0", "VERIFIED"),       # 0.90173 > 0.9
    (r"10 \bar a - 9 A_0 > 0", "VERIFIED"),           # the same, rewritten
    (r"A_0 - \bar a < \frac{A_0}{10}", "VERIFIED"),   # the same, as a reduction
    (r"\bar a > \frac{19}{20} A_0", "REFUTED"),       # a reduction below 5 %: false
    (r"\bar a < A_0", "VERIFIED"),
])
def test_a_statement_at_a_witness_compares_certified_amplitudes(tmp_path, latex, expected):
    got = _run(tmp_path, _statement("s", latex, expected))
    assert got["s"][0] == expected, got


def test_table_cells_are_certified_values(tmp_path):
    claims = """
[[claims]]
id = "table"
kind = "table"
table = "tab:a"
model = "bl"
rows = [
  { row = 2, name = "e1", values = { zeta = "7/10", omega_n = "40", k = "2", varepsilon = "1/100" } },
  { row = 3, name = "e3", values = { zeta = "7/10", omega_n = "40", k = "2", varepsilon = "3/100" } },
  { row = 4, name = "e2", values = { zeta = "7/10", omega_n = "40", k = "2", varepsilon = "2/100" } },
]
columns = [{ column = 2, name = "a", quantity = "hb_amplitude" }]
cells = { "e2:a" = { expected = "REFUTED", reason = "0.0438..., printed 0.04438" } }
"""
    reg = run_paper(tmp_path, PAPER, HEAD, claims)
    got = {k: (r.verdict.value, r.outcome.method) for k, r in reg.items()}
    assert got["table:e1:a"][0] == got["table:e3:a"][0] == "VERIFIED", got
    assert got["table:e2:a"][0] == "REFUTED", got
    # the certified root, not the floating-point HB solution
    assert all("mpmath" not in m for _, m in got.values()), got
    assert f"{float(_a('0.02')):.5f}" == "0.04384"


def _nl(kind, **kw):
    from dsm_symbolic.analysis.describing.base import Nonlinearity

    return Nonlinearity(kind=kind, **{k: sp.nsimplify(v) for k, v in kw.items()})


def test_the_root_is_certified_and_unique_on_the_domain():
    from dsm_symbolic.decision.exact.intervals import to_arb
    from dsm_symbolic.reading.claimsfile.hbamplitude import certified_amplitude

    X = sp.Rational(1, 56)  # 1/(2 zeta omega_n) at the example
    a = certified_amplitude(_nl("saturation", amplitude=2, limit="1/100"), X, X**2, "test")
    lo, hi = a.bracket()
    assert sp.Rational(1, 100) < lo < hi
    b = to_arb(a)
    assert abs(float(b.mid()) - float(_a("0.01"))) < 1e-15 and float(b.rad()) < 1e-30


def test_no_sign_change_and_a_non_monotone_describing_function_are_undecided():
    from dsm_symbolic.reading.claimsfile.hbamplitude import certified_amplitude
    from dsm_symbolic.reading.claimsfile.loops import NoClosedForm

    # M X < d: N1 = X/(M m) = 1/(M X) lies above N1's supremum 1/d, so no amplitude balances
    X = sp.Rational(1, 400)
    with pytest.raises(NoClosedForm, match="no certified root"):
        certified_amplitude(_nl("saturation", amplitude=2, limit="1/100"), X, X**2, "test")
    # the dead-zone relay's N1 rises from 0 and falls again: two amplitudes, none chosen
    with pytest.raises(NoClosedForm, match="not shown monotone"):
        certified_amplitude(_nl("dead_zone_relay", amplitude=1, dead_zone="1/10"), sp.Integer(1), sp.Integer(1),
                            "test")


@pytest.mark.parametrize("printed, expected", [("4.510", "VERIFIED"), ("4.51", "VERIFIED"), ("4.520", "REFUTED")])
def test_a_printed_value_of_the_amplitude(tmp_path, printed, expected):
    claims = f"""
[[claims]]
id = "v"
kind = "value"
at = {{ sentence = "The boundary-layer amplitude", latex = '\\bar a = {printed}\\times10^{{-2}}' }}
exact = '\\bar a'
values = {{ zeta = "7/10", omega_n = "40", k = "2", varepsilon = "1/100" }}
derive = {DERIVE}
"""
    paper = PAPER.replace("changes with the width", f"is $\\bar a = {printed}\\times10^{{-2}}$ at the smaller width")
    r = run_paper(tmp_path, paper, HEAD, claims)["v"]
    assert r.verdict.value == expected, r.outcome.why


@pytest.mark.parametrize("branch", ["only", "smallest", "first"])
def test_a_named_branch_takes_the_certified_amplitude_too(tmp_path, branch):
    derive = ('{ abar = { model = "bl", quantity = "hb_amplitude", branch = "%s", '
              'values = { zeta = "7/10", omega_n = "40", k = "2", varepsilon = "3/100" } } }' % branch)
    claims = f"""
[[claims]]
id = "s"
kind = "statement"
at = {{ sentence = "with the largest width", latex = '\\bar a < 0.0411' }}
derive = {derive}
"""
    r = run_paper(tmp_path, PAPER.replace("ten percent.", "ten percent, $\\bar a < 0.0411$."), HEAD, claims)["s"]
    assert r.verdict.value == "VERIFIED", r.outcome.why
    r = run_paper(tmp_path, PAPER.replace("ten percent.", "ten percent, $\\bar a < 0.0410$."), HEAD,
                  claims.replace("0.0411", "0.0410"))["s"]
    assert r.verdict.value == "REFUTED", r.outcome.why   # 0.0410041 > 0.0410
