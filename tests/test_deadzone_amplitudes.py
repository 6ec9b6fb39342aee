"""The two HB amplitudes of a relay with a dead zone, in closed form, by branch.

The loop ``1/(s (mu s + 1)^2)`` behind ``n = M sign(sigma)`` for ``|sigma| > delta`` (``0``
inside): ``Im G(i w) = 0`` at ``w = 1/mu``, where ``Re G_sw = mu/2``, so the ideal relay's
amplitude is ``r = 2 M mu/pi``.  The balance ``(4M/(pi a)) sqrt(1 - delta^2/a^2) = 2/mu`` is
``a^4 - r^2 a^2 + r^2 delta^2 = 0``: ``a+-^2 = (r^2/2)(1 +- sqrt(1 - 4 delta^2/r^2))``, with
``r^2/2 = 2 M^2 mu^2/pi^2`` and ``4 delta^2/r^2 = pi^2 delta^2/(M^2 mu^2)``, real iff
``M mu >= pi delta``.  At ``M = 1, mu = 1/10, delta = 1/100`` an independent solve of the
balance itself (mpmath bisection, :func:`_roots`) gives ``a- = 0.0101290`` and
``a+ = 0.0628510``; at ``delta = 1/50``, ``a+ = 0.0600241`` and ``a- = 0.0212121``: ``a+`` decreases with ``delta``.
"""

import mpmath
import pytest

from _claimsfile import run_paper

PAPER = r"""
\section{Dead zone}
The relay with a dead zone balances at
\begin{equation}
  a_{+}^2 = \frac{2M^2\mu^2}{\pi^2}\left(1 + \sqrt{1 - \frac{\pi^2\delta^2}{M^2\mu^2}}\right) , \qquad
  a_{-}^2 = \frac{2M^2\mu^2}{\pi^2}\left(1 - \sqrt{1 - \frac{\pi^2\delta^2}{M^2\mu^2}}\right) . \label{eq:apm}
\end{equation}
Without the dead zone, $\lim_{\delta \to 0} a_{+} = \frac{2M\mu}{\pi}$, and the stable amplitude
$a_{+}$ decreases with $\delta$. The unstable balance lies at $a_{-} = 0.01013$. The ideal relay's amplitude
$\frac{2M\mu}{\pi}$ grows with $\mu$. Above the maximum of $N$, $a_{+} \ge \sqrt{2}\,\delta$.
\begin{table}\begin{tabular}{ccc}
$\delta$ & $a_+$ & $a_-$ \\
0.01 & 0.06285 & 0.01013 \\
0.02 & 0.06002 & 0.02000 \\
\end{tabular}\label{tab:dz}\end{table}
"""

HEAD = r"""
[symbols]
M = { assume = "positive", example = "1" }
mu = { assume = "positive", latex = '\mu', example = "1/10" }
delta = { assume = "positive", latex = '\delta', example = "1/100" }
aplus = { assume = "positive", latex = 'a_{+}' }
aminus = { assume = "positive", latex = 'a_{-}' }

[models.dz]
loop = { transfer_function = '\frac{1}{s(\mu s + 1)^2}' }
nonlinearity = { kind = "dead_zone_relay", amplitude = "M", dead_zone = '\delta' }
"""

VALUES = 'values = { M = "1", mu = "1/10" }'


def _roots(delta, M=1, mu="0.1"):
    """``(a-, a+)`` solving the balance ``N(a) Re G_sw = 1`` itself, by mpmath (not the checker)."""
    mpmath.mp.dps = 30
    d, M, mu = mpmath.mpf(delta), mpmath.mpf(M), mpmath.mpf(mu)

    def f(a):
        return 4 * M / (mpmath.pi * a) * mpmath.sqrt(1 - d**2 / a**2) * mu / 2 - 1

    top = mpmath.sqrt(2) * d  # N's maximum: one root on each side
    return (mpmath.findroot(f, (d * (1 + mpmath.mpf(10) ** -20), top), solver="bisect"),
            mpmath.findroot(f, (top, 10), solver="bisect"))


def test_the_independent_numbers_of_the_docstring():
    lo, hi = _roots("0.01")
    assert [f"{float(v):.7f}" for v in (lo, hi, _roots("0.02")[1])] == ["0.0101290", "0.0628510", "0.0600241"]


def _amplitude(cid, equation, expected, extra=""):
    return f"""
[[claims]]
id = "{cid}"
kind = "hb_amplitude"
at = {{ label = "eq:apm", equation = {equation} }}
model = "dz"
{extra}
expected = "{expected}"
reason = "as stated"
"""


def _run(tmp_path, claims, paper=PAPER):
    return {k: (r.verdict.value, r.outcome.why) for k, r in run_paper(tmp_path, paper, HEAD, claims).items()}


def test_each_printed_root_is_its_branch(tmp_path):
    got = _run(tmp_path, _amplitude("plus", 1, "VERIFIED", 'branch = "largest"')
               + _amplitude("minus", 2, "VERIFIED")
               + _amplitude("plus-as-minus", 1, "REFUTED", 'branch = "smallest"'))
    assert got["plus"][0] == got["minus"][0] == "VERIFIED", got
    # naming no branch, the claim says which of the two it is
    assert "the smallest of the two HB amplitudes" in got["minus"][1] and "names no branch" in got["minus"][1]
    # the existence condition, at the frequency, is named
    assert "2*M*mu/pi >= 2*delta" in got["plus"][1], got["plus"][1]
    # the largest root is not the smallest: refuted where both exist (the condition holds there)
    assert got["plus-as-minus"][0] == "REFUTED", got
    assert "balance condition holds" in got["plus-as-minus"][1], got


@pytest.mark.parametrize("edit", [
    ("1 - \\frac{\\pi^2\\delta^2}{M^2\\mu^2}", "1 - \\frac{\\pi^2\\delta^2}{2M^2\\mu^2}"),  # a factor 2 lost
    ("\\frac{2M^2\\mu^2}{\\pi^2}\\left(1 + ", "\\frac{4M^2\\mu^2}{\\pi^2}\\left(1 + "),     # a factor 2 too many
])
def test_a_false_root_naming_no_branch_differs_from_both(tmp_path, edit):
    paper = PAPER.replace(*edit)
    assert paper != PAPER
    got = _run(tmp_path, _amplitude("plus", 1, "REFUTED"), paper)
    assert got["plus"][0] == "REFUTED", got
    assert "neither of the two HB amplitudes" in got["plus"][1], got


def _derived(cid, kind, expected, rest, branch=', branch = "largest"'):
    return f"""
[[claims]]
id = "{cid}"
kind = "{kind}"
{rest}
derive = {{ aplus = {{ model = "dz", quantity = "hb_amplitude"{branch} }} }}
expected = "{expected}"
reason = "as stated"
"""


MONO = "at = { sentence = \"the stable amplitude\", latex = 'a_{+}' }\nover = \"delta\"\n"


@pytest.mark.parametrize("direction, values, expected", [
    ("decreasing", VALUES, "VERIFIED"),
    ("increasing", VALUES, "REFUTED"),
    ("decreasing", 'values = { M = "1", mu = "1/10" }\nbetween = ["1/100", "1/50"]', "VERIFIED"),
    ("increasing", 'values = { M = "1", mu = "1/10" }\nbetween = ["1/100", "1/50"]', "REFUTED"),
])
def test_the_stable_amplitude_decreases_with_the_dead_zone(tmp_path, direction, values, expected):
    rest = MONO + f'direction = "{direction}"\n{values}'
    got = _run(tmp_path, _derived("m", "monotone", expected, rest))
    assert got["m"][0] == expected, got
    if "between" in values:  # both ends, the closed form at each
        assert got["m"][1].startswith("delta = 1/100: 0.0628510, delta = 1/50: 0.0600241"), got
    elif expected == "REFUTED":  # a counterexample inside the existence domain (delta < 1/(10 pi))
        assert "radical factors, > 0 where the HB amplitudes exist" in got["m"][1], got


def test_a_derived_amplitude_naming_no_branch_is_undecided_saying_so(tmp_path):
    rest = MONO + 'direction = "decreasing"\n' + VALUES
    got = _run(tmp_path, _derived("m", "monotone", "UNDECIDED", rest, branch=""))
    assert got["m"][0] == "UNDECIDED" and "two HB amplitudes" in got["m"][1], got
    assert 'branch = "largest" or "smallest"' in got["m"][1], got


def test_the_limit_without_dead_zone_is_the_ideal_relay(tmp_path):
    claims = _amplitude("plus", 1, "VERIFIED", 'branch = "largest"\ndefine = "aplus"')
    for cid, rhs, expected in (("lim", "\\frac{2M\\mu}{\\pi}", "VERIFIED"), ("lim-half", "\\frac{M\\mu}{\\pi}", "REFUTED")):
        claims += f"""
[[claims]]
id = "{cid}"
kind = "limit"
at = {{ after = "Without the dead zone,", math = '\\lim_{{\\delta \\to 0}} a_{{+}} = {rhs}' }}
expected = "{expected}"
reason = "as stated"
"""
    paper = PAPER.replace("$\\lim_{\\delta \\to 0} a_{+} = \\frac{2M\\mu}{\\pi}$",
                          "$\\lim_{\\delta \\to 0} a_{+} = \\frac{2M\\mu}{\\pi}$, not "
                          "$\\lim_{\\delta \\to 0} a_{+} = \\frac{M\\mu}{\\pi}$")
    got = _run(tmp_path, claims, paper)
    assert (got["lim"][0], got["lim-half"][0]) == ("VERIFIED", "REFUTED"), got


@pytest.mark.parametrize("printed, values, expected", [
    ("0.01013", VALUES, "VERIFIED"),
    ("0.01012", VALUES, "REFUTED"),
    ("0.01013", 'values = { M = "1", mu = "1/100" }', "UNDECIDED"),  # M mu < pi delta: no amplitude
])
def test_a_printed_value_of_the_unstable_balance(tmp_path, printed, values, expected):
    paper = PAPER.replace("$a_{-} = 0.01013$", f"$a_{{-}} = {printed}$")
    claims = f"""
[[claims]]
id = "v"
kind = "value"
at = {{ after = "The unstable balance lies at", math = 'a_{{-}} = {printed}' }}
exact = 'a_{{-}}'
{values}
derive = {{ aminus = {{ model = "dz", quantity = "hb_amplitude", branch = "smallest" }} }}
expected = "{expected}"
reason = "as stated"
"""
    got = _run(tmp_path, claims, paper)
    assert got["v"][0] == expected, got
    if expected == "UNDECIDED":
        assert "balance" in got["v"][1], got


def test_table_columns_name_their_branch(tmp_path):
    claims = """
[[claims]]
id = "t"
kind = "table"
table = "tab:dz"
model = "dz"
rows = [ { row = 2, name = "d1", values = { delta = "1/100" } },
         { row = 3, name = "d2", values = { delta = "1/50" } } ]
columns = [ { column = 2, name = "plus", quantity = "hb_amplitude", branch = "largest" },
            { column = 3, name = "minus", quantity = "hb_amplitude", branch = "smallest" } ]
cells = { "d2:minus" = { expected = "REFUTED", reason = "a- at delta = 1/50 is 0.0212121, not 0.02000" } }
"""
    got = _run(tmp_path, claims)
    assert [got[f"t:{k}"][0] for k in ("d1:plus", "d1:minus", "d2:plus", "d2:minus")] == \
        ["VERIFIED", "VERIFIED", "VERIFIED", "REFUTED"], got
    assert "largest root" in got["t:d1:plus"][1], got
    # a column naming no branch: the one stable numeric HB solution, saying so
    got = _run(tmp_path, claims.replace(', branch = "largest"', "").replace("cells = {", 'cells = { "d1:minus" = '
               '{ expected = "REFUTED", reason = "0.0101290: not the stable one" }, '))
    assert got["t:d1:plus"][0] == "VERIFIED" and "the column names no branch" in got["t:d1:plus"][1], got
    assert f"{float(_roots('0.02')[0]):.7f}" == "0.0212121"


def test_a_monotone_claim_deriving_nothing_is_decided_as_before(tmp_path):
    claims = """
[[claims]]
id = "m"
kind = "monotone"
at = { sentence = "The ideal relay's amplitude", latex = '\\frac{2M\\mu}{\\pi}' }
over = "mu"
direction = "increasing"
"""
    got = _run(tmp_path, claims)
    assert got["m"][0] == "VERIFIED" and "radical factors" not in got["m"][1], got


@pytest.mark.parametrize("branch, expected", [("largest", "VERIFIED"), ("smallest", "REFUTED")])
def test_a_statement_over_an_amplitude_holds_where_the_two_exist(tmp_path, branch, expected):
    # a+^2 >= 2 delta^2 >= a-^2 wherever M mu >= pi delta (the maximum of N at sqrt(2) delta)
    rest = "at = { after = \"Above the maximum of\", math = 'a_{+} \\ge \\sqrt{2}\\,\\delta' }"
    got = _run(tmp_path, _derived("s", "statement", expected, rest, branch=f', branch = "{branch}"'))
    assert got["s"][0] == expected, got
