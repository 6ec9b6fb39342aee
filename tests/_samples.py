"""A small registry with one claim of each verdict and shape, for the exports' tests.

It is built from the first paper's static loop (its model file ``examples/paper_ssm.toml``), so
its expressions look like the paper's, but it needs neither the paper's LaTeX nor the prover: every decision is an exact
rational identity (:func:`dsm_symbolic.decision.exact.decide.equal`) or a fixed outcome.  :func:`client` makes
it a client of its own (``load_client("_samples")``): the claims with ``sample:extra`` and a context
without a paper.
"""

from __future__ import annotations

import sympy as sp

from dsm_symbolic.verdicts.registry import ERRATUM, NOT_CHECKABLE, REFUTED, UNDECIDED, VERIFIED, Outcome, Registry
from proofs import symbols as S


class SampleContext:
    """A context without a paper: no printed LaTeX for any label."""

    def paper_latex(self, label):
        return PAPER_LATEX.get(label)


#: the paper's LaTeX of the sample labels (as a reader of the paper would return it)
PAPER_LATEX = {
    "eq:SMC_SOL_transfer_function": r"G_{\mathrm{S}}(s) = -\frac{K}{s {\left(s^2 \tau^2 +2 s \tau +1\right)}}",
    "eq:SMC_transfer_function_real_wp": r"\Real \lbrace G_{\mathrm{S}}(\imag \omega_{\mathrm{p,S}}) \rbrace = \frac{K \tau}{2}",
    "eq:DSM_periodic_frequency": r"\lim\limits_{\tilde{g} \rightarrow -\tilde{f}}  \tilde{\omega}_{\mathrm{p,D}} = \sqrt{1-2 \tilde{f}}",
    "eq:SMC_SOL_partially_closed_loop": r"\begin{pmatrix} \dot x\\ \dot \xi_1\\ \dot \xi_2 \end{pmatrix} = "
                                        r"\begin{pmatrix} 0 & 1& 0\\ 0 & 0 & 1\\ 0 & -\frac{1}{\tau^2} &-\frac{2}{\tau}"
                                        r"\end{pmatrix} w + \begin{pmatrix} 0\\ 0\\ -\frac{K}{\tau^2} \end{pmatrix} u_{\mathrm{HB}}",
}


def sample_registry(extra=False):
    """A registry of six (seven with ``extra``) claims covering every verdict.

    Parameters
    ----------
    extra : bool
        Add the claim ``sample:extra`` (a test that a new claim reaches every export).
    """
    from dsm_symbolic.decision.exact.decide import equal
    from _example_models import paper_loop  # the first paper's loops, from their model files

    R = Registry()
    G = -S.K / (S.s * (S.s**2 * S.tau**2 + 2 * S.s * S.tau + 1))

    @R.claim("eq:SMC_SOL_transfer_function", section="III", where="eq. (7)",
             label="eq:SMC_SOL_transfer_function",
             statement="G_S(s) = -K / (s (s^2 tau^2 + 2 s tau + 1))",
             expected=VERIFIED, reason="C_S (sI - A_S)^{-1} B_S of the composed loop")
    def _(ctx):
        return equal(G, paper_loop("static").transfer_function)

    @R.claim("eq:SMC_SOL_partially_closed_loop", section="III", where="eq. (6)",
             label="eq:SMC_SOL_partially_closed_loop",
             statement="Sigma_S: (x, xi1, xi2)' = A_S w + B_S u_HB",
             expected=VERIFIED, reason="composition of the parts")
    def _(ctx):
        L = paper_loop("static")
        M = sp.Matrix.hstack(L.A, L.B)
        return equal(M, M)

    @R.claim("eq:SMC_transfer_function_real_wp", section="III", where="eq. (11)",
             label="eq:SMC_transfer_function_real_wp", statement="Re G_S(i w_p,S) = K tau / 2",
             expected=ERRATUM, reason="a sample erratum: the printed K tau/2 against a wrong derivation")
    def _(ctx):
        paper, derived = S.K * S.tau / 2, S.K * S.tau / 3
        return Outcome(ERRATUM, "exact: cancel(paper - derived) != 0", paper, derived, (),
                       counterexample={"K": "1", "tau": "1"}, differing_term=sp.factor(paper - derived),
                       corrected=derived, why="the printed expression differs from the derived one")

    @R.claim("sample:refuted", section="IV-B", where="proof of Thm 1, prose", kind="prose",
             statement="g~ < -f~ implies |g~| < |f~|",
             expected=REFUTED, reason="g~ = -2 f~ ... a sample refutation with an exact point")
    def _(ctx):
        stmt = sp.Implies(S.gtilde < -S.ftilde, sp.Abs(S.gtilde) < sp.Abs(S.ftilde))
        return Outcome(REFUTED, "exact point", None, stmt, (S.ftilde < 0,),
                       counterexample={"ftilde": "-1", "gtilde": "-2"},
                       why="at f~ = -1, g~ = -2 the premise holds and the conclusion fails")

    @R.claim("eq:DSM_periodic_frequency", section="IV-B", where="eq. (21)", label="eq:DSM_periodic_frequency",
             statement="the positive root of lim Im G_D,sigma(i w~) = 0 is sqrt(1 - 2 f~)",
             expected=VERIFIED, reason="a sample radical expression")
    def _(ctx):
        w = sp.sqrt(1 - 2 * S.ftilde)
        return Outcome(VERIFIED, "exact: identical expressions", w, w, (S.ftilde < 0,), why="sample")

    @R.claim("sample:undecided", section="IV-B", where="Remark 2", kind="prose",
             statement="4 K tau/(pi (2 f~^2 - 5 f~ + 2)) < 2 K tau/pi for f~ < 0",
             expected=UNDECIDED, reason="a sample claim no method decided")
    def _(ctx):
        stmt = sp.Lt(4 * S.K * S.tau / (sp.pi * (2 * S.ftilde**2 - 5 * S.ftilde + 2)), 2 * S.K * S.tau / sp.pi)
        return Outcome(UNDECIDED, "none", None, stmt, why="no method applied")

    @R.claim("sample:prose", section="V", where="Sec. V", kind="prose",
             statement="the approach may also be useful for nonideal switching",
             expected=NOT_CHECKABLE, reason="an outlook without mathematical content")
    def _(ctx):
        return Outcome(NOT_CHECKABLE, "none", why="an outlook, no mathematical content")

    if extra:
        @R.claim("sample:extra", section="V", where="Sec. V, new", kind="derived",
                 statement="a claim added later: x_hat_S = sigma_hat_S = 2 K tau / pi",
                 expected=VERIFIED, reason="G_x,S = G_S")
        def _(ctx):
            return equal(2 * S.K * S.tau / sp.pi, 2 * S.K * S.tau / sp.pi)

    return R


def sample_results(extra=False):
    """The sample registry decided (no paper, no prover)."""
    from dsm_symbolic.verdicts.registry import run

    return run(sample_registry(extra), SampleContext())


def client():
    """The sample claims (``sample:extra`` included) as a client of the library."""
    from dsm_symbolic.verdicts.client import Client

    return Client(name="samples", registry=lambda: sample_registry(extra=True),
                  context=lambda paths=None: SampleContext(), source="samples/")
