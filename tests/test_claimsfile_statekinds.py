"""The model's own equations as claims: ``state_space`` (a block's or the partially closed loop's
printed state equations) and ``model_equation``'s ``reaching_law``, ``equivalent_control`` and
``manifold``.

On copies of the first paper (its Section II definitions, both partially closed loops, the
vanishing equivalent control, the example's initial state): a false edit of the printed text,
or of the claims file where the claim is prose or found by its own text, moves the claim's own
decision to REFUTED; an equivalent rewrite keeps it VERIFIED.  On a small paper of its own: the
printed state order is the one compared, and what cannot be compared is a one-line error.
"""

import json
from pathlib import Path

import pytest

from dsm_symbolic.cli import main

ROOT = Path(__file__).resolve().parents[1]
FIRST = ROOT / "proofs" / "paper"

#: claim id -> (printed text, false replacement, equivalent replacement)
EDITS = {
    "eq:system": (r"\dot x (t) &= u(t)", r"\dot x (t) &= 2 u(t)", r"\dot x (t) &= \frac{2 u(t)}{2}"),
    "eq:reaching_law": (r"&= -K \sign{\left(\sigma\right)}", r"&= -2K \sign{\left(\sigma\right)}",
                        r"&= -\sign{\left(\sigma\right)} K"),
    "eq:actuator_SOL": ("\t-\\frac{1}{\\tau^2} & -\\frac{2}{\\tau}\n", "\t-\\frac{1}{\\tau^2} & -\\frac{1}{\\tau}\n",
                        "\t-\\tau^{-2} & -2\\tau^{-1}\n"),
    "eq:SMC_SOL_partially_closed_loop": (r"-\frac{K}{\tau^2}", r"-\frac{2K}{\tau^2}", r"-K\tau^{-2}"),
    "eq:DSM_SOL_partially_closed_loop": (r"h & l & 0 & 0\\", r"h & -l & 0 & 0\\", r"h & \frac{2l}{2} & 0 & 0\\"),
}


def _run(capsys, tmp_path, cid, paper_edit=None, claims_edit=None):
    """``dsm check`` of a copy of the first paper (claims file beside it, each edited once),
    only ``cid``: (exit code, the claim's JSON)."""
    text = (FIRST / "paper.tex").read_text()
    claims = (FIRST / "claims.toml").read_text()
    for edit, name in ((paper_edit, "paper"), (claims_edit, "claims")):
        if edit is None:
            continue
        old, new = edit
        src = text if name == "paper" else claims
        assert src.count(old) == 1, old
        if name == "paper":
            text = text.replace(old, new)
        else:
            claims = claims.replace(old, new)
    (tmp_path / "paper.tex").write_text(text)
    (tmp_path / "claims.toml").write_text(claims)
    code = main(["check", str(tmp_path / "paper.tex"), "--json", "--workers", "1", "--label", cid])
    out, err = capsys.readouterr()
    assert out.strip(), err
    (claim,) = [c for c in json.loads(out)["claims"] if c["id"] == cid]
    return code, claim


@pytest.mark.parametrize("cid", sorted(EDITS))
def test_a_false_edit_of_a_printed_model_equation_is_refuted(cid, capsys, tmp_path):
    old, false, _ = EDITS[cid]
    code, claim = _run(capsys, tmp_path, cid, paper_edit=(old, false))
    assert claim["decision"] == "REFUTED", claim["why"]
    assert "".join(false.split()) in "".join(claim["paper_latex"].split())


@pytest.mark.parametrize("cid", sorted(EDITS))
def test_an_equivalent_rewrite_of_a_model_equation_stays_verified(cid, capsys, tmp_path):
    old, _, same = EDITS[cid]
    _, claim = _run(capsys, tmp_path, cid, paper_edit=(old, same))
    assert claim["decision"] == "VERIFIED", claim["why"]


def test_the_shipped_model_equations_are_verified_with_their_transfer_functions(capsys, tmp_path):
    for k, cid in enumerate(sorted(EDITS) + ["ssm:equivalent-control-vanishes", "example:z0"]):
        (tmp_path / str(k)).mkdir()
        _, claim = _run(capsys, tmp_path / str(k), cid)
        assert claim["decision"] == "VERIFIED", (cid, claim["why"])
        if cid == "eq:actuator_SOL":  # a block's transfer function, from the printed matrices' model
            assert claim["why"].endswith("(s*tau + 1)**(-2)"), claim["why"]


UEQ = r"latex = 'u_{\mathrm{eq}} = 0' }"


@pytest.mark.parametrize("edit", [
    (UEQ, r"latex = 'u_{\mathrm{eq}} = x' }"),                                     # a drift printed
    ("""[models.ssm]
smc = { plant = { A = [['0']]""", """[models.ssm]
smc = { plant = { A = [['-1']]"""),                                              # a plant with drift
], ids=["printed", "model"])
def test_an_equivalent_control_that_does_not_vanish_is_refuted(edit, capsys, tmp_path):
    _, claim = _run(capsys, tmp_path, "ssm:equivalent-control-vanishes", claims_edit=edit)
    assert claim["decision"] == "REFUTED", claim["why"]


def test_an_initial_state_off_another_manifold_is_refuted(capsys, tmp_path):
    # the manifold of another selection (h = l = 1) does not hold the printed z_0 = x_0
    _, claim = _run(capsys, tmp_path, "example:z0", claims_edit=(
        'manifold = { kind = "dynamic", f = "f", g = "g", h = "-1", l = "1" }, K = "K" }\n'
        'nonlinearity = { kind = "relay" }\n# the example',
        'manifold = { kind = "dynamic", f = "f", g = "g", h = "1", l = "1" }, K = "K" }\n'
        'nonlinearity = { kind = "relay" }\n# the example'))
    assert claim["decision"] == "REFUTED", claim["why"]


# ------------------------------------------------------------------ a paper of its own

PAPER = r"""\documentclass{article}
\begin{document}
The actuator
\begin{equation}
  \begin{pmatrix} \dot \xi_2 \\ \dot \xi_1 \end{pmatrix} = \begin{pmatrix} -3/\mu & -2/\mu^2 \\ 1 & 0 \end{pmatrix}
  \begin{pmatrix} \xi_2 \\ \xi_1 \end{pmatrix} + \begin{pmatrix} 1/\mu^2 \\ 0 \end{pmatrix} v \label{eq:act}
\end{equation}
drives the plant $\dot x = \xi_1$. It starts on the manifold, $z_0 = x_0$.
\end{document}
"""

CLAIMS = r"""[symbols]
mu = { assume = "positive", example = "1/10" }
K = { assume = "positive", example = "1" }
xi1 = { assume = "real", latex = ['\xi_1'] }
xi2 = { assume = "real", latex = ['\xi_2'] }
xi1dot = "real"
xi2dot = "real"
v = "real"
z0 = { assume = "real", latex = ['z_0'] }
x0 = { assume = "real", latex = ['x_0'] }
c = "positive"

[models.dyn]
smc = { plant = '\frac{1}{s}', manifold = { kind = "dynamic", f = "-1", g = "1", h = "-c", l = "c" }, K = "K" }
nonlinearity = { kind = "relay" }
signals = { z0 = "z", x0 = "x" }

[models.m]
smc = { plant = { A = [['0']], B = [['1']], C = [['1']] }, actuator = { A = [['0', '1'], ['-2/\mu^2', '-3/\mu']], B = [['0'], ['1/\mu^2']], C = [['1', '0']] }, manifold = { kind = "static", c = ["1"] }, K = "K" }
nonlinearity = { kind = "relay" }

[models.tf]
smc = { plant = '\frac{1}{s}', actuator = '\frac{1}{(\mu s + 1)(\mu s + 2)}', manifold = { kind = "static", c = ["1"] }, K = "K" }
nonlinearity = { kind = "relay" }

[[claims]]
id = "act"
kind = "state_space"
at = "eq:act"
model = "m"
part = "actuator"
"""


def _own(capsys, tmp_path, paper=PAPER, claims=CLAIMS):
    (tmp_path / "paper.tex").write_text(paper)
    (tmp_path / "claims.toml").write_text(claims)
    code = main(["check", str(tmp_path / "paper.tex"), "--json", "--workers", "1"])
    out, err = capsys.readouterr()
    return code, (json.loads(out)["claims"] if out.strip() else None), err


def test_the_printed_state_order_is_compared_as_printed(capsys, tmp_path):
    code, claims, err = _own(capsys, tmp_path)
    assert code == 0 and claims[0]["decision"] == "VERIFIED", (err, claims)
    # the rows swapped but not the state vector: the matrices are no longer the model's
    swapped = PAPER.replace(r"\begin{pmatrix} \xi_2 \\ \xi_1 \end{pmatrix} +", r"\begin{pmatrix} \xi_1 \\ \xi_2 \end{pmatrix} +")
    code, claims, err = _own(capsys, tmp_path, paper=swapped)
    assert code == 1 and claims[0]["decision"] == "REFUTED", (err, claims)


@pytest.mark.parametrize("edit, message", [
    (('model = "m"\npart', 'model = "tf"\npart'), "realization of a transfer function"),
    (('part = "actuator"', 'part = "valve"'), "is not one of plant, actuator, loop"),
    (('part = "actuator"', 'part = "plant"'), "xi2 is not a state of the plant (x;"),
])
def test_what_cannot_be_compared_is_one_line(edit, message, capsys, tmp_path):
    code, claims, err = _own(capsys, tmp_path, claims=CLAIMS.replace(*edit))
    assert code == 2 and claims is None
    assert message in err and len(err.strip().splitlines()) == 1, err


def test_a_reaching_law_needs_the_sliding_variables_derivative_on_the_left(capsys, tmp_path):
    paper = PAPER.replace(r"drives the plant $\dot x = \xi_1$.",
                          r"with \begin{equation} \dot x = -K\sign(x) \label{eq:rl} \end{equation}")
    claims = CLAIMS.replace("[[claims]]", """[[claims]]
id = "rl"
kind = "model_equation"
at = "eq:rl"
model = "m"
quantity = "reaching_law"
sliding = "x"

[[claims]]""").replace('v = "real"', 'v = "real"\nx = "real"\nxdot = "real"')
    code, claims_out, err = _own(capsys, tmp_path, paper=paper, claims=claims)
    assert code == 0, err  # sigma = x: xdot is the sliding variable's derivative
    bad = claims.replace('sliding = "x"', 'sliding = "v"')
    code, _, err = _own(capsys, tmp_path, paper=paper, claims=bad)
    assert code == 2 and "derivative of v" in err, err

MANIFOLD = """
[[claims]]
id = "start"
kind = "model_equation"
at = { after = "It starts on the manifold", math = 'z_0 = x_0' }
model = "dyn"
quantity = "manifold"
"""


@pytest.mark.parametrize("printed, decision", [
    ("z_0 = x_0", "VERIFIED"), ("x_0 = z_0", "VERIFIED"), ("2 z_0 - 2 x_0 = 0", "VERIFIED"),
    ("z_0 = -x_0", "REFUTED"), ("z_0 = x_0 + 1", "REFUTED"), ("z_0 = c x_0", "REFUTED"),
    ("(z_0 - x_0)^3 = 0", "UNDECIDED"),  # the manifold's points, but not a linear equation
])
def test_an_initial_state_on_the_manifold(printed, decision, capsys, tmp_path):
    # sigma = -c z + c x (c > 0): on it z = x, for every c
    paper = PAPER.replace("$z_0 = x_0$", f"${printed}$")
    claims = CLAIMS + MANIFOLD.replace("'z_0 = x_0'", f"'{printed}'")
    _, out, err = _own(capsys, tmp_path, paper=paper, claims=claims)
    (claim,) = [c for c in out if c["id"] == "start"]
    assert claim["decision"] == decision, (printed, claim["why"])


def test_a_paper_may_declare_more_symbols_than_a_model_file_takes(capsys, tmp_path):
    # a model gets the symbols its table uses (mu in \mu, K), not the paper's forty others
    extra = "".join(f"q{k} = \"real\"\n" for k in range(40)) + 'k1 = { assume = "positive", example = "1" }\nk2 = { assume = "positive", example = "1" }\nT = { assume = "positive", example = "1" }\n'
    st = """
[models.st]
loop = { transfer_function = '\\frac{1}{s(Ts + 1)}' }
nonlinearity = { kind = "super_twisting", k1 = 'k_{1}', k2 = 'k_{2}' }
"""
    code, claims, err = _own(capsys, tmp_path, claims=CLAIMS.replace("[models.dyn]", extra + st + "\n[models.dyn]"))
    assert code == 0 and claims[0]["decision"] == "VERIFIED", err  # T in Ts, k1 in k_{1} found
    # a symbol the model writes without a declaration is still refused, naming it
    bad = CLAIMS.replace(r"['-2/\mu^2', '-3/\mu']", r"['-2/\mu^2', '-3/\nu']")
    code, _, err = _own(capsys, tmp_path, claims=bad)
    assert code == 2 and "nu" in err, err


def test_a_plant_with_the_actuator_output_as_its_input(capsys, tmp_path):
    paper = PAPER.replace(r"drives the plant $\dot x = \xi_1$.",
                          r"drives the plant \begin{equation} \dot x = \xi_1 \label{eq:plant} \end{equation}")
    claims = CLAIMS.replace('v = "real"', 'v = "real"\nx = "real"\nxdot = "real"') + """
[[claims]]
id = "plant"
kind = "state_space"
at = "eq:plant"
model = "m"
part = "plant"
"""
    code, out, err = _own(capsys, tmp_path, paper=paper, claims=claims)
    assert code == 0 and {c["id"]: c["decision"] for c in out}["plant"] == "VERIFIED", err
    assert "its transfer function 1/s" in [c for c in out if c["id"] == "plant"][0]["why"]
    # an output equation that sets a state is no output equation
    paper2 = paper.replace(r"\dot x = \xi_1 \label", r"\dot x = \xi_1 , \quad x = 2 x \label")
    code, _, err = _own(capsys, tmp_path, paper=paper2, claims=claims)
    assert code == 2 and "sets a state" in err, err


SERVO = r"""\documentclass{article}
\begin{document}
The motor
\begin{equation}
  \begin{pmatrix} \dot x_1 \\ \dot x_2 \end{pmatrix} = \begin{pmatrix} 0 & 1 \\ 0 & -1/T \end{pmatrix}
  \begin{pmatrix} x_1 \\ x_2 \end{pmatrix} + \begin{pmatrix} 0 \\ k/T \end{pmatrix} u \label{eq:motor}
\end{equation}
is switched by $u = -M\sign(y)$.
\end{document}
"""

SERVO_CLAIMS = r"""[symbols]
T = { assume = "positive", example = "1/2" }
k = { assume = "positive", example = "1" }
M = { assume = "positive", example = "1" }
x1 = { assume = "real", latex = ['x_1'] }
x2 = { assume = "real", latex = ['x_2'] }
x1dot = "real"
x2dot = "real"
u = "real"
y = "real"

[models.servo]
loop = { A = [['0', '1'], ['0', '-1/T']], B = [['0'], ['k/T']], C = [['1', '0']] }
nonlinearity = { kind = "relay", amplitude = "M" }
signals = { x1 = "w1", x2 = "w2" }

[[claims]]
id = "motor"
kind = "state_space"
at = "eq:motor"
model = "servo"
"""


@pytest.mark.parametrize("printed, decision", [(r"k/T \end{pmatrix} u", "VERIFIED"),
                                               (r"-k/T \end{pmatrix} u", "REFUTED")])
def test_a_loop_model_is_compared_with_its_own_input(printed, decision, capsys, tmp_path):
    # a [loop] model's w' = A w + B u, u = -n(sigma): its B as the file gives it, not B_eff = -B
    paper = SERVO.replace(r"k/T \end{pmatrix} u", printed)
    _, out, err = _own(capsys, tmp_path, paper=paper, claims=SERVO_CLAIMS)
    assert out is not None and out[0]["decision"] == decision, (err, out)


@pytest.mark.parametrize("printed, decision", [(r"k/T \end{pmatrix} u", "VERIFIED"),
                                               (r"2k/T \end{pmatrix} u", "REFUTED")])
def test_a_matrix_equation_of_signals_is_read_row_by_row(printed, decision, capsys, tmp_path):
    # model_equation with quantity = "equation": the same display, each row an equation of the
    # model's signals (x1 = w1, x2 = w2, the input u = -n, the derivatives w1', w2')
    paper = SERVO.replace(r"k/T \end{pmatrix} u", printed)
    claims = SERVO_CLAIMS.replace('signals = { x1 = "w1", x2 = "w2" }',
                                  '''signals = { x1 = "w1", x2 = "w2", x1dot = "w1'", x2dot = "w2'", u = "u" }''')
    claims = claims.replace('kind = "state_space"', 'kind = "model_equation"\nquantity = "equation"')
    _, out, err = _own(capsys, tmp_path, paper=paper, claims=claims)
    assert out is not None and out[0]["decision"] == decision, (err, out)


@pytest.mark.parametrize("output, decision", [("y = x_1", "VERIFIED"), ("y = x_2", "REFUTED")])
def test_an_output_equation_in_the_same_row(output, decision, capsys, tmp_path):
    # two equations of one row, the first with matrices (their row breaks kept when the row is cut)
    paper = SERVO.replace(r"\end{pmatrix} u \label", r"\end{pmatrix} u ,\quad " + output + r" \label")
    _, out, err = _own(capsys, tmp_path, paper=paper, claims=SERVO_CLAIMS)
    assert out is not None and out[0]["decision"] == decision, (err, out)
