"""Every Greek letter and its variants, and names decorated with a sign (``A_+``, ``A_\\pm``), read
alike by the paper reader, a claims file and lint; ``\\pm`` in a relation is a one-line refusal."""

import pytest
import sympy as sp

from _claimsfile import run_paper
from _lint import lint_text
from dsm_symbolic.errors import ParseError
from dsm_symbolic.reading.latex.convert import parse_math

#: written out here, not taken from the reader's table, so a letter missing there fails
LETTERS = """
alpha beta gamma digamma delta epsilon varepsilon zeta eta theta vartheta iota kappa varkappa
lambda mu nu xi varpi rho varrho sigma varsigma tau upsilon phi varphi chi psi omega
Gamma Delta Theta Lambda Xi Pi Sigma Upsilon Phi Psi Omega
varGamma varDelta varTheta varLambda varXi varPi varSigma varUpsilon varPhi varPsi varOmega
""".split()


@pytest.mark.parametrize("name", LETTERS)
def test_every_greek_letter_is_a_symbol_of_its_name(name):
    # compared by name: the library's notation gives some letters assumptions (xi is real)
    one = parse_math(f"\\{name}")
    assert isinstance(one, sp.Symbol) and one.name == name
    two = parse_math(f"2\\{name}_0^2")
    assert str(two) == f"2*{name}0**2"


@pytest.mark.parametrize("latex, name", [
    ("A_+", "Aplus"), ("A_-", "Aminus"), ("A_\\pm", "Apm"), ("A_\\mp", "Amp"),
    ("\\omega_{\\pm}", "omegapm"), ("A_{+}", "Aplus"), ("\\hat x_-", "xhatminus"),
])
def test_a_sign_as_the_whole_subscript_is_one_name(latex, name):
    assert parse_math(latex) == sp.Symbol(name)
    assert parse_math(f"{latex}^2") == sp.Symbol(name) ** 2
    assert parse_math(f"\\frac{{1}}{{{latex}}}") == 1 / sp.Symbol(name)


def test_a_sign_inside_a_longer_subscript_is_still_refused():
    with pytest.raises(ParseError, match="unsupported '\\+' in a subscript"):
        parse_math("x_{k+1}")


@pytest.mark.parametrize("text", ["x = a \\pm b", "x = a \\mp b", "A_\\pm = 1 \\pm \\Delta"])
def test_pm_in_a_relation_is_a_one_line_refusal_that_says_what_to_write(text):
    with pytest.raises(ParseError) as err:
        parse_math(text)
    msg = str(err.value)
    assert "\n" not in msg and "two cases" in msg and "each case" in msg


PAPER = r"""
\documentclass{article}
\begin{document}
\begin{equation}
  (\varpi + \varrho)^2 - \varsigma\vartheta = \varpi^2 + 2\varpi\varrho + \varrho^2 - \vartheta\varsigma \label{eq:var}
\end{equation}
\begin{equation}
  \varkappa\digamma\Pi = \Pi\digamma\varkappa + \varphi - \varphi + \varepsilon\varOmega - \varOmega\varepsilon \label{eq:more}
\end{equation}
\begin{equation}
  (A_+ + A_-)(A_+ - A_-) = A_+^2 - A_-^2 \label{eq:pm}
\end{equation}
\begin{equation}
  A_\pm\,\omega_{\pm} = \omega_{\pm} A_\pm \label{eq:both}
\end{equation}
\end{document}
"""

HEAD = r"""
[symbols]
w = { assume = "positive", latex = '\varpi' }
varrho = "real"
varsigma = "real"
vartheta = "real"
kap = { assume = "real", latex = '\varkappa' }
digamma = "real"
Pi = "real"
varphi = "real"
varepsilon = "positive"
varOmega = "real"
Aplus = { assume = "positive", latex = 'A_+' }
Aminus = { assume = "positive", latex = 'A_-' }
Apm = { assume = "positive", latex = 'A_\pm' }
wpm = { assume = "positive", latex = '\omega_{\pm}' }
[models.lag]
loop = { transfer_function = '\frac{1}{s + 1}' }
"""

#: claim id -> the edit that makes it false
TWINS = {
    "var": (r"2\varpi\varrho", r"\varpi\varrho"),
    "more": (r"\varepsilon\varOmega - \varOmega\varepsilon", r"\varepsilon\varOmega"),
    "pm": (r"= A_+^2 - A_-^2", r"= A_+^2 + A_-^2"),
    "both": (r"= \omega_{\pm} A_\pm", r"= \omega_{\pm} + A_\pm"),
}


def _claims(ids):
    return "".join(f'[[claims]]\nid = "{i}"\nkind = "identity"\nat = "eq:{i}"\n' for i in ids)


def test_declared_letters_and_signed_names_are_verified_in_a_claims_file(tmp_path):
    out = run_paper(tmp_path, PAPER, HEAD, _claims(TWINS))
    assert {k: str(r.verdict) for k, r in out.items()} == {k: "VERIFIED" for k in TWINS}


@pytest.mark.parametrize("cid", sorted(TWINS))
def test_their_false_twins_are_refuted(tmp_path, cid):
    old, new = TWINS[cid]
    assert PAPER.count(old) == 1
    out = run_paper(tmp_path, PAPER.replace(old, new), HEAD, _claims([cid]))
    assert str(out[cid].verdict) == "REFUTED", out[cid].outcome.why


def test_lint_reads_the_letters_and_the_signed_names(tmp_path):
    body = PAPER.split("\\begin{document}")[1].split("\\end{document}")[0]
    rep = lint_text(tmp_path, body)
    reasons = [s.reason for s in rep.steps]
    assert reasons and not any("cannot read" in r for r in reasons), reasons
    assert sum(s.verdict == "VERIFIED" for s in rep.steps) >= 2, reasons


def test_lint_takes_the_italic_capitals_for_capital_letter_names(tmp_path):
    # varOmega and A may be matrices: their product need not commute, so no verdict
    rep = lint_text(tmp_path, r"Here $\varOmega A = A \varOmega$ and $\varPi B = B \varPi$.")
    assert rep.steps and all(s.verdict != "VERIFIED" for s in rep.steps), [s.reason for s in rep.steps]
    assert all("capital-letter" in s.reason for s in rep.steps), [s.reason for s in rep.steps]


def test_ast_as_a_superscript_names_as_star_does_and_is_refused_between_names():
    from dsm_symbolic.reading.latex.convert import parse_chain

    assert parse_chain(r"\hat A^{\ast} = 2").parts == parse_chain(r"\hat A^{*} = 2").parts
    assert parse_chain(r"k^\ast").parts == parse_chain(r"k^\star").parts
    with pytest.raises(ParseError):
        parse_chain(r"f \ast g")  # a convolution is no product


@pytest.mark.parametrize("mark", ["dagger", "ddagger", "sharp", "flat"])
def test_a_dagger_or_sharp_superscript_names_and_is_refused_between_names(mark):
    from dsm_symbolic.reading.latex.convert import parse_chain

    braced, bare = parse_chain(rf"\omega^{{\{mark}}} = 2"), parse_chain(rf"\omega^\{mark} = 2")
    assert braced.parts == bare.parts
    name = braced.parts[0]
    assert name.is_Symbol and name.name == f"omega{mark}"
    assert parse_chain(rf"2\omega^{{\{mark}}}").parts[0] == 2 * name   # a name, not a power
    with pytest.raises(ParseError):
        parse_chain(rf"f \{mark} g")
