"""The notation papers print, read in a claims file: decorated names, multi-letter names,
``\\operatorname``, ``\\min``/``\\max``, ``\\arctan``, ``\\cot``, bars after a factor, and numbers
in scientific notation, ``\\num``, ``\\SI`` and percentages checked to their printed digits.
Each true claim is VERIFIED and its false twin (one edit of a copy) REFUTED."""

import pytest

from _claimsfile import run_paper

PAPER = r"""
\documentclass{article}
\begin{document}
\begin{equation}
  (k_1^\star + a^{*})(k_1^\star - a^{*}) = k_1^\star k_1^\star - a^{*} a^{*} \label{eq:star}
\end{equation}
\begin{equation}
  A_2^{\min} + 2A_2^{\mathrm{T}} + x' + \hat x_{\mathrm{D}} + \sigma_{\max}
  = \sigma_{\max} + \hat x_{\mathrm{D}} + x' + A_2^{\mathrm{T}} + A_2^{\mathrm{T}} + A_2^{\min} \label{eq:deco}
\end{equation}
\begin{equation}
  eps(1 + \lambda) = eps + eps\,\lambda \label{eq:eps}
\end{equation}
\begin{equation}
  \operatorname{Im}\{(1 + i\omega)^2\} = 2\omega \label{eq:im}
\end{equation}
\begin{equation}
  \max(\mu, \omega) + \min(\mu, \omega) = \mu + \omega \label{eq:minmax}
\end{equation}
\begin{equation}
  \tan(\arctan(\mu)) = \mu \label{eq:tan}
\end{equation}
\begin{equation}
  \left|\sigma\right| \lvert\mu\rvert = |\sigma\mu| \label{eq:bars}
\end{equation}
\begin{equation}
  |\sigma|^{1/2}\sign(\sigma)\,|\sigma|^{1/2} = \sigma \label{eq:abs}
\end{equation}
\begin{equation}
  \sgn(\sigma)\,\sigma = |\sigma| \label{eq:sgn}
\end{equation}
\begin{equation}
  \mu|\sigma|^{1/2}\sign(\sigma)\,\mu|\sigma|^{1/2}\sign(\sigma) = \mu^2|\sigma| \label{eq:sq}
\end{equation}
\begin{equation}
  |\mu|\sigma|\omega| = \mu\sigma\omega \label{eq:twoways}
\end{equation}
\begin{equation}
  \frac{2}{\pi} \approx 0.637 \label{eq:approx}
\end{equation}
\begin{equation}
  \frac{1}{1600} = 6.25\cdot10^{-4} \label{eq:sci}
\end{equation}
\begin{equation}
  \frac{1}{1600} = \num{6.25e-4} \label{eq:num}
\end{equation}
\begin{equation}
  \frac{1}{8} = 12.5\% \label{eq:pct}
\end{equation}
\begin{equation}
  \frac{3}{1000} = \SI{3}{\milli\second} \label{eq:si}
\end{equation}
\begin{equation}
  \frac{1}{8} = 1.25\times 10^{-1} \label{eq:times}
\end{equation}
\begin{table}
\begin{tabular}{ccccc}
$\mu$ & $1/\mu$ & $\mu^2$ & share & time \\
2 & $5\times 10^{-1}$ & \num{4.0} & $25\%$ & \SI{2}{\milli\second} \\
40 & $2.5\cdot10^{-2}$ & \num{1.6e3} & $1\%$ & \SI{40}{\milli\second} \\
\end{tabular}
\label{tab:sci}
\end{table}
\end{document}
"""

HEAD = r"""
[symbols]
k1star = { assume = "real", latex = 'k_1^\star' }
astar = "real"
A2min = { assume = "real", latex = 'A_2^{\min}' }
A2T = { assume = "real", latex = 'A_2^{\mathrm{T}}' }
xprime = { assume = "real", latex = "x'" }
xhat_D = "real"
sigma_max = "real"
eps = "positive"
lambda = "positive"
sigma = "real"
omega = "positive"
mu = "positive"
[models.lag]
loop = { transfer_function = '\frac{1}{s + 1}' }
"""

#: claim id -> (kind, the edit that makes the printed claim false)
CASES = {
    "star": ("identity", (r"k_1^\star k_1^\star - a^{*} a^{*}", r"k_1^\star k_1^\star + a^{*} a^{*}")),
    "deco": ("identity", (r"+ A_2^{\mathrm{T}} + A_2^{\min} \label", r"+ A_2^{\min} \label")),
    "eps": ("identity", (r"= eps + eps\,\lambda", r"= eps + 2eps\,\lambda")),
    "im": ("identity", (r"= 2\omega \label", r"= \omega \label")),
    "minmax": ("identity", (r"= \mu + \omega \label{eq:minmax}", r"= 2\mu \label{eq:minmax}")),
    "tan": ("identity", (r"\tan(\arctan(\mu)) = \mu", r"\tan(\arctan(\mu)) = 2\mu")),
    "bars": ("identity", (r"= |\sigma\mu|", r"= |\sigma + \mu|")),
    "abs": ("identity", (r"= \sigma \label{eq:abs}", r"= |\sigma| \label{eq:abs}")),
    "sgn": ("identity", (r"= |\sigma| \label{eq:sgn}", r"= \sigma \label{eq:sgn}")),
    "sq": ("identity", (r"= \mu^2|\sigma|", r"= \mu^2\sigma")),
    "approx": ("value", ("0.637", "0.636")),
    "sci": ("value", (r"6.25\cdot10^{-4}", r"6.26\cdot10^{-4}")),
    "num": ("value", (r"\num{6.25e-4}", r"\num{6.4e-4}")),
    "pct": ("value", (r"12.5\%", r"12.4\%")),
    "si": ("value", (r"\SI{3}{\milli\second}", r"\SI{4}{\milli\second}")),
    "times": ("value", (r"1.25\times 10^{-1}", r"1.24\times 10^{-1}")),
}


def _claims(ids):
    return "".join(f'[[claims]]\nid = "{i}"\nkind = "{CASES[i][0]}"\nat = "eq:{i}"\n' for i in ids)


def test_every_construct_reads_and_its_true_claim_is_verified(tmp_path):
    out = run_paper(tmp_path, PAPER, HEAD, _claims(CASES))
    assert {k: str(r.verdict) for k, r in out.items()} == {k: "VERIFIED" for k in CASES}


@pytest.mark.parametrize("cid", sorted(CASES))
def test_the_false_twin_is_refuted(tmp_path, cid):
    old, new = CASES[cid][1]
    assert PAPER.count(old) == 1
    out = run_paper(tmp_path, PAPER.replace(old, new), HEAD, _claims([cid]))
    assert str(out[cid].verdict) == "REFUTED", out[cid].outcome.why


def test_bars_that_pair_two_ways_decide_nothing(tmp_path):
    # |mu| sigma |omega| = mu sigma omega holds; |mu |sigma| omega| = mu sigma omega does not
    claim = '[[claims]]\nid = "w"\nkind = "identity"\nat = "eq:twoways"\nexpected = "UNDECIDED"\nreason = "r"\n'
    out = run_paper(tmp_path, PAPER, HEAD, claim)["w"]
    assert str(out.verdict) == "UNDECIDED" and out.outcome.extra["as_read"] == "VERIFIED"
    assert "pair in more than one way" in out.outcome.why
    fixed = PAPER.replace(r"|\mu|\sigma|\omega|", r"|\mu|\sigma\lvert\omega\rvert")
    assert str(run_paper(tmp_path, fixed, HEAD, claim)["w"].verdict) == "VERIFIED"


def test_a_printed_number_that_rounds_either_way_is_undecided(tmp_path):
    # 6.25e-4 printed to two digits: 6.3e-4 or 6.2e-4 depending on the rounding rule
    out = run_paper(tmp_path, PAPER.replace(r"\num{6.25e-4}", r"\num{6.3e-4}"), HEAD, _claims(["num"]))
    assert str(out["num"].verdict) == "UNDECIDED"


TABLE = """
[[claims]]
id = "t"
kind = "table"
table = "tab:sci"
model = "lag"
rows = [ { row = 2, name = "a", values = { mu = "2" } }, { row = 3, name = "b", values = { mu = "40" } } ]
columns = [ { column = 2, name = "inv", quantity = "exact", exact = '1/\\mu' },
            { column = 3, name = "sq", quantity = "exact", exact = '\\mu^2' },
            { column = 4, name = "share", quantity = "exact", exact = '1/(2\\mu)' },
            { column = 5, name = "time", quantity = "exact", exact = '\\mu/1000' } ]
"""


def test_table_cells_in_scientific_notation_num_si_and_percent(tmp_path):
    out = run_paper(tmp_path, PAPER, HEAD, TABLE)
    assert {k: str(r.verdict) for k, r in out.items()} == {
        f"t:{r}:{c}": "VERIFIED" for r in "ab" for c in ("inv", "sq", "share", "time")}


@pytest.mark.parametrize("old, new, cell", [
    (r"$2.5\cdot10^{-2}$", r"$2.6\cdot10^{-2}$", "t:b:inv"),
    (r"\num{1.6e3}", r"\num{1.7e3}", "t:b:sq"),
    (r"\num{4.0}", r"\num{4.1}", "t:a:sq"),
    (r"$25\%$", r"$24\%$", "t:a:share"),
    (r"\SI{40}{\milli\second}", r"\SI{41}{\milli\second}", "t:b:time"),
])
def test_a_wrong_cell_in_those_notations_is_refuted(tmp_path, old, new, cell):
    out = run_paper(tmp_path, PAPER.replace(old, new), HEAD, TABLE)
    assert str(out[cell].verdict) == "REFUTED"
    assert [k for k, r in out.items() if str(r.verdict) != "VERIFIED"] == [cell]


ROWS = r"""
\documentclass{article}
\begin{document}
\begin{equation}
  (\mu + 1)^2 = \mu^2 + 2\mu + 1,\qquad (\mu - 1)^2 = \mu^2 - 2\mu + 1. \label{eq:comma}
\end{equation}
\begin{equation}
  \mu(\mu + 1) = \mu^2 + \mu \quad \mu(\mu - 1) = \mu^2 - \mu \label{eq:quad}
\end{equation}
\begin{equation}
  \mu(\mu + 2) = \mu^2 + 2\mu; \; \mu(\mu - 2) = \mu^2 - 2\mu; \label{eq:semi}
\end{equation}
\begin{equation}
  \mu(\mu + 3) = \mu^2 + 3\mu \quad\text{and}\quad \mu(\mu - 3) = \mu^2 - 3\mu\,. \label{eq:and}
\end{equation}
\begin{equation}
  \mu > 1 \quad\Rightarrow\quad \mu^2 > 1 \label{eq:implies}
\end{equation}
\end{document}
"""

ROWS_HEAD = '[symbols]\nmu = "positive"\n'


def _eq(cid, label, k, kind="identity"):
    return f'[[claims]]\nid = "{cid}"\nkind = "{kind}"\nat = {{ label = "{label}", equation = {k} }}\n'


@pytest.mark.parametrize("label", ["eq:comma", "eq:quad", "eq:semi", "eq:and"])
def test_each_relation_of_a_row_is_its_own_equation(tmp_path, label):
    out = run_paper(tmp_path, ROWS, ROWS_HEAD, _eq("one", label, 1) + _eq("two", label, 2))
    assert str(out["one"].verdict) == "VERIFIED" and str(out["two"].verdict) == "VERIFIED"


@pytest.mark.parametrize("label, old, new", [
    ("eq:comma", r"(\mu - 1)^2 = \mu^2 - 2\mu + 1", r"(\mu - 1)^2 = \mu^2 - \mu + 1"),
    ("eq:quad", r"\mu(\mu - 1) = \mu^2 - \mu", r"\mu(\mu - 1) = \mu^2 + \mu"),
    ("eq:semi", r"\mu(\mu - 2) = \mu^2 - 2\mu", r"\mu(\mu - 2) = \mu^2 - \mu"),
    ("eq:and", r"\mu(\mu - 3) = \mu^2 - 3\mu", r"\mu(\mu - 3) = \mu^2 - \mu"),
])
def test_a_wrong_second_relation_is_refuted_and_the_first_still_holds(tmp_path, label, old, new):
    out = run_paper(tmp_path, ROWS.replace(old, new), ROWS_HEAD, _eq("one", label, 1) + _eq("two", label, 2))
    assert str(out["one"].verdict) == "VERIFIED" and str(out["two"].verdict) == "REFUTED"


def test_a_row_of_several_relations_needs_the_equation_picked(tmp_path):
    from dsm_symbolic.errors import DsmError

    claim = '[[claims]]\nid = "x"\nkind = "identity"\nat = "eq:quad"\n'
    with pytest.raises(DsmError, match="one equation a = b|pick one with at.row or at.equation"):
        run_paper(tmp_path, ROWS, ROWS_HEAD, claim)


def test_a_connective_between_spaced_formulas_stays_one_chain(tmp_path):
    claim = '[[claims]]\nid = "i"\nkind = "chain"\nat = "eq:implies"\n'
    assert str(run_paper(tmp_path, ROWS, ROWS_HEAD, claim)["i"].verdict) == "VERIFIED"


RADICAL = r"""
\documentclass{article}
\begin{document}
\begin{equation}
  \hat\sigma = \frac{3\sqrt{L}\,\mu}{\pi} \label{eq:amp}
\end{equation}
\end{document}
"""

RADICAL_HEAD = r"""
[symbols]
mu = { assume = "positive", example = "1/100" }
L = { assume = "positive", example = "4" }
sigmahat = "positive"
[models.relay]
loop = { transfer_function = '\frac{1}{s(\mu s + 1)^2}' }
nonlinearity = { kind = "relay", amplitude = '1.5\sqrt{L}' }
"""

AMP = '[[claims]]\nid = "amp"\nkind = "hb_amplitude"\nat = "eq:amp"\nmodel = "relay"\n'


def test_a_model_gain_with_a_radical_is_read_and_decides(tmp_path):
    assert str(run_paper(tmp_path, RADICAL, RADICAL_HEAD, AMP)["amp"].verdict) == "VERIFIED"
    wrong = RADICAL.replace(r"3\sqrt{L}", r"2\sqrt{L}")
    assert str(run_paper(tmp_path, wrong, RADICAL_HEAD, AMP)["amp"].verdict) == "REFUTED"


@pytest.mark.parametrize("gain, why", [
    (r"1.5\sqrt{s}", "not of s"),
    (r"1.5\sqrt{\mu - 1}", "not known to be real"),
    (r"L^{1/5}", "square to fourth"),
])
def test_a_root_the_model_cannot_hold_is_refused(tmp_path, gain, why):
    from dsm_symbolic.errors import DsmError

    head = RADICAL_HEAD.replace(r"'1.5\sqrt{L}'", f"'{gain}'")
    with pytest.raises(DsmError, match=why):
        run_paper(tmp_path, RADICAL, head, AMP)


DEFS = r"""
\documentclass{article}
\begin{document}
We scale with
\begin{equation}
  \tilde\omega \triangleq \omega\mu , \qquad \tilde k \coloneqq k\mu . \label{eq:def}
\end{equation}
\begin{equation}
  \tilde\omega\tilde k = \omega k\mu^2 \label{eq:use}
\end{equation}
\end{document}
"""

DEFS_HEAD = """
[symbols]
mu = "positive"
omega = "positive"
k = "positive"
[[definitions]]
at = { label = "eq:def" }
"""

USE = '[[claims]]\nid = "use"\nkind = "identity"\nat = "eq:use"\n'


def test_a_row_of_definitions_with_triangleq_and_coloneqq(tmp_path):
    assert str(run_paper(tmp_path, DEFS, DEFS_HEAD, USE)["use"].verdict) == "VERIFIED"
    wrong = DEFS.replace(r"= \omega k\mu^2", r"= \omega k\mu")
    assert str(run_paper(tmp_path, wrong, DEFS_HEAD, USE)["use"].verdict) == "REFUTED"


FUNCTION = r"""
\documentclass{article}
\begin{document}
The actuator is
\begin{equation}
  W(s) = \frac{1}{s(\mu s + 1)} \label{eq:W}
\end{equation}
With $s = j\omega$,
\begin{equation}
  \operatorname{Im} W(j\omega) = -\frac{1}{\omega(1 + \mu^2\omega^2)} \label{eq:imW}
\end{equation}
\end{document}
"""

FUNCTION_HEAD = r"""
[paper]
imaginary_unit = "j"
[symbols]
mu = { assume = "positive", example = "1/100" }
omega = "positive"
[models.act]
loop = { transfer_function = '\frac{1}{s(\mu s + 1)}' }
nonlinearity = { kind = "relay", amplitude = "1" }
[[claims]]
id = "W"
kind = "transfer_function"
at = "eq:W"
model = "act"
input = "feedback"
define = "W"
"""

IMW = '[[claims]]\nid = "imW"\nkind = "identity"\nat = "eq:imW"\n'


def test_operatorname_im_of_the_papers_own_function(tmp_path):
    assert str(run_paper(tmp_path, FUNCTION, FUNCTION_HEAD, IMW)["imW"].verdict) == "VERIFIED"
    wrong = FUNCTION.replace(r"\mu^2\omega^2)}", r"\mu\omega^2)}")
    assert str(run_paper(tmp_path, wrong, FUNCTION_HEAD, IMW)["imW"].verdict) == "REFUTED"


APPROX = r"""
\documentclass{article}
\begin{document}
\begin{equation}
  \frac{2}{\pi}\cdot\frac{1}{2} = \frac{1}{\pi} \approx 0.318 \label{eq:ap}
\end{equation}
\begin{equation}
  \hat\sigma = \frac{2\mu}{\pi} \approx 0.637\mu \label{eq:apmu}
\end{equation}
\end{document}
"""

APPROX_HEAD = '[symbols]\nmu = "positive"\nsigmahat = "positive"\n'
AP = '[[claims]]\nid = "ap"\nkind = "chain"\nat = "eq:ap"\n'


def test_a_chain_ending_in_approx_checks_the_number_to_its_digits(tmp_path):
    assert str(run_paper(tmp_path, APPROX, APPROX_HEAD, AP)["ap"].verdict) == "VERIFIED"
    out = run_paper(tmp_path, APPROX.replace("0.318", "0.319"), APPROX_HEAD, AP)["ap"]
    assert str(out.verdict) == "REFUTED" and "step 2 of 2" in out.outcome.why
    out = run_paper(tmp_path, APPROX.replace(r"= \frac{1}{\pi} \approx", r"= \frac{2}{\pi} \approx"),
                    APPROX_HEAD, AP)["ap"]
    assert str(out.verdict) == "REFUTED" and "step 1 of 2" in out.outcome.why


def test_approx_of_something_not_a_number_is_refused(tmp_path):
    from dsm_symbolic.errors import DsmError

    claim = '[[claims]]\nid = "m"\nkind = "chain"\nat = "eq:apmu"\n'
    with pytest.raises(DsmError, match=r"right side of \\approx, .* is not a printed number"):
        run_paper(tmp_path, APPROX, APPROX_HEAD, claim)
