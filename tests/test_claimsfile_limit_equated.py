r"""A limit is not REFUTED for a symbol held constant that the paper writes as an expression in
the limit's variable (claimsfile/equated.py): with ``\nu_{HB}`` a plain declared symbol,
``\lim_{\varpi_n\to\infty} \nu_{HB}/\varpi_n = 1`` is taken as ``0 = 1``; the paper equates
``\nu_{HB} = \sqrt{\varpi_n(\varpi_n - 2\zeta c)}``, so the claim is UNDECIDED with the reason, and
decided once the file defines the symbol."""

from _claimsfile import run_paper

PAPER = r"""
\documentclass{article}
\begin{document}
\begin{equation}
  \nu_{\mathrm{HB}} = \sqrt{\varpi_n(\varpi_n - 2\zeta c)} . \label{eq:nu}
\end{equation}
It grows like the actuator's, $\lim_{\varpi_n \to \infty} \nu_{\mathrm{HB}}/\varpi_n = 1$.
Wrongly, $\lim_{\varpi_n \to \infty} \nu_{\mathrm{HB}}/\varpi_n = 2$.
A constant, $\lim_{\varpi_n \to \infty} \mu/\varpi_n = 1$.
\end{document}
"""

HEAD = r"""
[symbols]
zeta = { assume = "positive", latex = '\zeta' }
c = "positive"
varpi_n = { assume = "positive", latex = '\varpi_n' }
mu = { assume = "positive", latex = '\mu' }
nu_HB = { assume = "positive", latex = '\nu_{\mathrm{HB}}' }
"""

DEFINED = HEAD + r"""
[[definitions]]
at = "eq:nu"
"""


def limit(cid, after, math, expected="VERIFIED"):
    reason = '\nreason = "as the test says"' if expected != "VERIFIED" else ""
    return (f'\n[[claims]]\nid = "{cid}"\nkind = "limit"\nat = {{ after = "{after}", math = \'{math}\' }}\n'
            f'expected = "{expected}"{reason}\n')


TRUE = limit("true", "the actuator's,", r"\lim_{\varpi_n \to \infty} \nu_{\mathrm{HB}}/\varpi_n = 1")
WRONG = limit("wrong", "Wrongly,", r"\lim_{\varpi_n \to \infty} \nu_{\mathrm{HB}}/\varpi_n = 2")
CONST = limit("const", "A constant,", r"\lim_{\varpi_n \to \infty} \mu/\varpi_n = 1")


def test_a_symbol_the_paper_equates_is_no_constant_of_a_refutation(tmp_path):
    got = run_paper(tmp_path, PAPER, HEAD, TRUE + WRONG + CONST)
    for cid in ("true", "wrong"):
        assert str(got[cid].verdict) == "UNDECIDED", got[cid].outcome.why
        assert "equates nu_HB" in got[cid].outcome.why and "define" in got[cid].outcome.why
    # a symbol the paper never equates to an expression in the variable stays a constant
    assert str(got["const"].verdict) == "REFUTED"


def test_defined_the_limit_is_decided(tmp_path):
    got = run_paper(tmp_path, PAPER, DEFINED, TRUE + WRONG)
    assert str(got["true"].verdict) == "VERIFIED", got["true"].outcome.why
    assert str(got["wrong"].verdict) == "REFUTED", got["wrong"].outcome.why


MONO_PAPER = PAPER.replace(r"\end{document}", r"""The ratio $\nu_{\mathrm{HB}}/\zeta$ falls as $\varpi_n$ grows.
The ratio $\nu_{\mathrm{HB}}/\zeta$ does not depend on $\varpi_n$.
\end{document}""")


def monotone(cid, sentence, direction):
    return (f'\n[[claims]]\nid = "{cid}"\nkind = "monotone"\n'
            f'at = {{ sentence = "{sentence}", latex = \'\\nu_{{\\mathrm{{HB}}}}/\\zeta\' }}\n'
            f'over = "varpi_n"\ndirection = "{direction}"\n')


def test_a_monotone_claim_rests_on_no_equated_symbol_held_constant(tmp_path):
    claims = monotone("falls", "falls as", "decreasing") + monotone("indep", "does not depend", "independent")
    got = run_paper(tmp_path, MONO_PAPER, HEAD, claims)
    for cid in ("falls", "indep"):  # d/dvarpi_n = 0 with nu_HB constant: refuted, and verified
        assert str(got[cid].verdict) == "UNDECIDED", (cid, got[cid].outcome.why)
        assert "equates nu_HB" in got[cid].outcome.why
    got = run_paper(tmp_path, MONO_PAPER, DEFINED, claims)
    assert str(got["falls"].verdict) == "REFUTED", got["falls"].outcome.why   # it grows
    assert str(got["indep"].verdict) == "REFUTED", got["indep"].outcome.why


def test_a_parameter_with_an_example_is_held_fixed_whatever_the_paper_equates_it_to(tmp_path):
    # "smallest at zeta = varpi_n/(4c)" equates zeta to an expression in varpi_n, but zeta is a
    # parameter of the paper (it has an example value): the wrong direction stays REFUTED
    extra = "It is smallest at $\\zeta = \\frac{\\varpi_n}{4c}$.\nThe ratio $\\mu/\\zeta$ falls as $\\varpi_n$ grows too.\n"
    paper = MONO_PAPER.replace("\\end{document}", extra + "\\end{document}")
    head = HEAD.replace("latex = '\\zeta' }", "latex = '\\zeta', example = '1/2' }")
    assert "example = '1/2'" in head and "smallest at" in paper
    claim = ('\n[[claims]]\nid = "mu"\nkind = "monotone"\n'
             'at = { sentence = "falls as $\\\\varpi_n$ grows too", latex = \'\\mu/\\zeta\' }\n'
             'over = "varpi_n"\ndirection = "decreasing"\n')
    got = run_paper(tmp_path, paper, head, claim)
    assert str(got["mu"].verdict) == "REFUTED", got["mu"].outcome.why


def test_a_statement_is_not_refuted_for_an_equated_symbol_left_free(tmp_path):
    paper = PAPER.replace(r"\end{document}", "The frequency stays below, $\\nu_{\\mathrm{HB}} < \\varpi_n$.\n\\end{document}")
    claim = ('\n[[claims]]\nid = "below"\nkind = "statement"\n'
             'at = { after = "stays below,", math = \'\\nu_{\\mathrm{HB}} < \\varpi_n\' }\n'
             "assume = ['\\varpi_n > 2\\zeta c']\n")
    got = run_paper(tmp_path, paper, HEAD, claim)
    assert str(got["below"].verdict) == "UNDECIDED" and "equates nu_HB" in got["below"].outcome.why
    wrong = claim.replace("<", ">").replace('"below"\nkind', '"below"\nexpected = "REFUTED"\nreason = "it is below"\nkind')
    got = run_paper(tmp_path, paper.replace(r"\nu_{\mathrm{HB}} < \varpi_n", r"\nu_{\mathrm{HB}} > \varpi_n"),
                    DEFINED, wrong)
    assert str(got["below"].verdict) == "REFUTED", got["below"].outcome.why
    got = run_paper(tmp_path, paper, DEFINED, claim)
    assert str(got["below"].verdict) == "VERIFIED", got["below"].outcome.why
