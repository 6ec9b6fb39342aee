"""The paper's own names for a model's states and signals (``[models.NAME] signals``) and the
control laws and model equations it prints in them (``model_equation``, ``quantity =
"equation"``), decided against the model file's matrices and nonlinearity.

The servo loop: ``x_1' = x_2``, ``x_2' = -x_2/T + (k/T) u_a``, ``u_a' = (u - u_a)/mu`` with the
relay ``u = -M sign(x_1)``, written as a ``[loop]`` with states ``w1 = x_1``, ``w2 = x_2``,
``w3 = u_a``; and an ``[smc]`` integrator behind ``1/(tau s + 1)`` with ``sigma = x``, whose
reaching law ``sigma' = -K sign(sigma)`` gives the actuator input ``u = -K sign(sigma)``."""

import pytest

from dsm_symbolic.errors import DsmError
from _claimsfile import run_paper

HEAD = r"""
[symbols]
k = { assume = "positive", example = "1/2" }
T = { assume = "positive", example = "1/2" }
mu = { assume = "positive", example = "1/2" }
M = { assume = "positive", example = "1/2" }
K = { assume = "positive", example = "1/2" }
tau = { assume = "positive", example = "1/2" }
sigma = "real"
u = "real"
x = "real"
x1 = { assume = "real", latex = 'x_1' }
x2 = { assume = "real", latex = 'x_2' }
ua = { assume = "real", latex = 'u_a' }
x1dot = { assume = "real", latex = '\dot x_1' }
x2dot = { assume = "real", latex = '\dot x_2' }
uadot = { assume = "real", latex = '\dot u_a' }

[models.servo]
loop = { A = [['0', '1', '0'], ['0', '-1/T', 'k/T'], ['0', '0', '-1/\mu']], B = [['0'], ['0'], ['1/\mu']], C = [['1', '0', '0']] }
nonlinearity = { kind = "relay", amplitude = "M" }
signals = { x1 = "w1", x2 = "w2", ua = "w3", u = "u", sigma = "sigma", x1dot = "w1'", x2dot = "w2'", uadot = "w3'" }

[models.smc]
smc = { plant = '\frac{1}{s}', actuator = { A = [['-1/\tau']], B = [['1/\tau']], C = [['1']] }, manifold = { kind = "static", c = ["1"] }, K = "K" }
nonlinearity = { kind = "relay" }
signals = { x = "x", sigma = "sigma", u = "u", ua = "actuator_output", uadot = "actuator_output'" }
"""

TRUE = {
    "e1": (r"\dot x_1 = x_2", "servo"),
    "e2": (r"\dot x_2 = -\frac{1}{T} x_2 + \frac{k}{T} u_a", "servo"),
    "e3": (r"\dot u_a = \frac{u - u_a}{\mu}", "servo"),
    "law": (r"u = -M\,\mathrm{sign}(\sigma)", "servo"),
    "smc-law": (r"u = -K\,\mathrm{sign}(\sigma)", "smc"),
    "smc-act": (r"\dot u_a = \frac{u - u_a}{\tau}", "smc"),
}
REWRITES = {  # equivalent forms: the same verdicts
    "e1": r"x_2 = \dot x_1",
    "e2": r"T\dot x_2 = k u_a - x_2",
    "e3": r"\mu\dot u_a + u_a = u",
    "law": r"u = -M\operatorname{sgn}(x_1)",
    "smc-law": r"u = -K\sign(2x)",
    "smc-act": r"\tau\dot u_a = u - u_a",
}
FALSE = {  # printed wrongly: REFUTED
    "e1": r"\dot x_1 = -x_2",
    "e2": r"\dot x_2 = -\frac{1}{T} x_2 + \frac{k}{\mu} u_a",
    "e3": r"\dot u_a = \frac{u + u_a}{\mu}",
    "law": r"u = M\,\mathrm{sign}(\sigma)",
    "smc-law": r"u = -2K\,\mathrm{sign}(\sigma)",
    "smc-act": r"\dot u_a = \frac{u_a - u}{\tau}",
}


def _run(tmp_path, printed, expected):
    paper = "".join(f"\\begin{{equation}} {t} \\label{{eq:{cid}}} \\end{{equation}}\n" for cid, t in printed.items())
    claims = "".join(f'\n[[claims]]\nid = "{cid}"\nkind = "model_equation"\nat = "eq:{cid}"\n'
                     f'model = "{TRUE[cid][1]}"\nquantity = "equation"\nexpected = "{expected}"\n'
                     'reason = "as printed"\n' for cid in printed)
    out = run_paper(tmp_path, paper, HEAD, claims)
    return {k: r.verdict.value for k, r in out.items()}, out


def test_the_printed_equations_and_laws_are_the_models(tmp_path):
    got, _ = _run(tmp_path, {k: v[0] for k, v in TRUE.items()}, "VERIFIED")
    assert got == {k: "VERIFIED" for k in TRUE}


def test_equivalent_rewrites_keep_the_verdicts(tmp_path):
    got, _ = _run(tmp_path, REWRITES, "VERIFIED")
    assert got == {k: "VERIFIED" for k in TRUE}


def test_wrong_equations_and_laws_are_refuted(tmp_path):
    got, out = _run(tmp_path, FALSE, "REFUTED")
    assert got == {k: "REFUTED" for k in TRUE}
    assert out["law"].outcome.counterexample


def test_a_switch_on_another_signal_is_undecided(tmp_path):
    got, out = _run(tmp_path, {"law": r"u = -M\,\mathrm{sign}(x_2)"}, "UNDECIDED")
    assert got == {"law": "UNDECIDED"} and "another signal" in out["law"].outcome.why


@pytest.mark.parametrize("old, new, message", [
    ('x1 = "w1"', 'x1 = "q7"', r"signals.x1: q7 is not a signal of model servo"),
    ('x1 = "w1"', 'nu = "w1"', r"signals.nu: nu is not declared"),
    ('ua = "actuator_output"', 'ua = "xi1"', None),   # a state of a block given by matrices: fine
    ('sigma = "sigma", u = "u", ua', 'sigma = "sigma", u = "switch\'", ua', r"derivative is no signal"),
])
def test_bad_signal_tables_are_one_line_errors(tmp_path, old, new, message):
    head = HEAD.replace(old, new, 1)
    from _claimsfile import compile_paper

    claims = '\n[[claims]]\nid = "e1"\nkind = "model_equation"\nat = "eq:e1"\nmodel = "servo"\nquantity = "equation"\n'
    paper = "\\begin{equation} \\dot x_1 = x_2 \\label{eq:e1} \\end{equation}\n"
    if message is None:
        compile_paper(tmp_path, paper, head, claims)
        return
    with pytest.raises(DsmError, match=message) as exc:
        compile_paper(tmp_path, paper, head, claims)
    assert "\n" not in str(exc.value)


def test_a_realized_state_and_an_unmapped_name_are_refused(tmp_path):
    from _claimsfile import compile_paper

    head = HEAD.replace("actuator = { A = [['-1/\\tau']], B = [['1/\\tau']], C = [['1']] }",
                        "actuator = '\\frac{1}{\\tau s + 1}'").replace('ua = "actuator_output"', 'ua = "xi1"')
    claims = '\n[[claims]]\nid = "e1"\nkind = "model_equation"\nat = "eq:e1"\nmodel = "servo"\nquantity = "equation"\n'
    paper = "\\begin{equation} \\dot x_1 = x_2 \\label{eq:e1} \\end{equation}\n"
    with pytest.raises(DsmError, match="realization of a transfer function"):
        compile_paper(tmp_path, paper, head, claims)
    with pytest.raises(DsmError, match="x is neither a signal in .models.servo. signals nor a parameter"):
        compile_paper(tmp_path, paper.replace("x_2", "x"), HEAD, claims)
