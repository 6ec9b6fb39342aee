"""Anchors into the first paper's full LaTeX (``proofs/paper/paper.tex``), for the tests of the anchor
mechanism and of the reader on its displays.

Each finds an unlabelled display or inline math of the paper as written (see
:mod:`dsm_symbolic.reading.latex.anchors` for the kinds).
"""

from dsm_symbolic.reading.latex.anchors import after as _after
from dsm_symbolic.reading.latex.anchors import before as _before
from dsm_symbolic.reading.latex.anchors import containing as _containing
from dsm_symbolic.reading.latex.anchors import inline as _inline

#: marker id -> anchor in the full paper
PAPER_ANCHORS = {
    # Section II
    "problem:K-positive": _inline(r"K >0", after="with control gain"),
    "problem:actuator-output": _inline(r"u(t) = \xi_1(t)", after="The actuator output"),
    # Section III
    "ssm:fundamental": _after("Their fundamental oscillation is"),
    "ssm:no-phase-shift": _after("Assume that there is no phase shift"),
    "ssm:imag": _before("eq:SMC_periodic_frequency"),
    "ssm:real": _before("eq:SMC_transfer_function_real_wp"),
    # Section IV
    "dsm:l-nonzero": _inline(r"l \neq 0", after="and design parameters"),
    "dsm:f-negative": _inline(r"f < 0", after="must be asymptotically stable, so we need"),
    "dsm:sliding-relation": _inline(r"x(t) = - l^{-1} h  z(t)", after="the reduced system with"),
    "dsm:reduced-dynamics": _before("eq:DSM_stability_reduced"),
    "dsm:coefficients": _inline(r"a_2 = (2l\tau -f l \tau^2)", r"a_1 = l -2 f l\tau",
                                after="with parameters"),
    "dsm:hurwitz-polynomial": _inline(r"l \tau^2  s^3 +a_2  s^2 \tau +a_1 s + g h - f l",
                                      after="have to be selected such that"),
    "dsm:hurwitz-f": _inline(r"f<0", after="This is especially fulfilled if"),
    "dsm:hurwitz-sign": _inline(r"\sign(h) = -\sign(l)", after="This is especially fulfilled if"),
    # Theorem 1
    "thm1:scaling": _inline(r"\tilde{s}:= s \tau", r"\tilde{f} := f \tau", r"\tilde{g} := g \tau",
                            after="We choose scaled variables"),
    "thm1:scaling-invariance": _after("does not influence the stability constraints"),
    "thm1:selection": _inline(r"h=-1", r"l=1", after="Additionally, we set"),
    "thm1:g-bound": _inline(r"|\tilde{g}| < |\tilde{f}|", after="Then we analyze the limit"),
    "thm1:imag-limit": _containing("eq:DSM_periodic_frequency"),
    "thm1:real-limit": _after("into the real part of the limit"),
    "thm1:inequality": _after("Eventually, observe that"),
    "thm1:f-negative": _inline(r"\tilde{f} < 0", after="which is fulfilled for all"),
    "remark2:alpha": _inline(r"g =-\alpha \tilde{f}, 0<\alpha<1", after="it is also feasible to set"),
    "thm2:sigma-vs-x": _inline(r"\hat{\sigma}_\mathrm{D} <\hat{\sigma}_\mathrm{S}",
                               r"\hat{x}_\mathrm{D} <\hat{x}_\mathrm{S}",
                               after="does not guarantee the reduction"),
    # Theorem 2
    "thm2:x-amplitude": _containing("eq:DSM_magnitude_x"),
    "thm2:coefficients": _inline(r"a_2 = (2l\tau-fl\tau^2)", r"a_1 = (l-2fl\tau)",
                                 after=r"\label{eq:DSM_SOL_transferfunction_x}"),
    "thm2:selection": _inline(r"h = -l = -1", after="as well as the same selection"),
    "thm2:inequality": _after("Eventually, we have to show that"),
    "thm2:f-negative": _inline(r"\tilde{f} <0", after="Eventually, we have to show that"),
    "thm2:sqrt-bound": _inline(r"\left(1-2\tilde{f}\right)^{\frac{1}{2}}>1",
                               after="Eventually, we have to show that"),
    "thm2:conclusion": _inline(r"\hat{x}_{\mathrm{D}} < \hat{x}_{\mathrm{S}}",
                               after=r"\label{eqn:lars_inequality}"),
    "thm2:conditions": _inline(r"f<0", r"h = -1", r"l=1", after=r"\label{eqn:lars_inequality}"),
    # Section V
    "example:tau": _inline(r"\tau \in \lbrace 0.01\, , 0.1 \rbrace", after="on two examples with"),
    "example:K": _inline(r"K=1", after="on two examples with"),
    "example:selection": _inline(r"h= -1", r"l = 1", after=r"As in the proof of \autoref{lemma:mag_sigma} we choose"),
    "example:f": _inline(r"f = -40", after="in the sliding phase we set"),
    "example:g": _inline(r"g = 0.98 f = 39.6", after="in the sliding phase we set"),
    "example:sigma0": _inline(r"\sigma_\mathrm{D}(t_0) = 0", after="on the sliding manifold"),
    "example:z0": _inline(r"z_0 = x_0", after="on the sliding manifold"),
    "example:ssm-amplitude-grows-with-tau": _inline(r"\tau", after="The amplitude increases with"),
    "example:dsm-amplitude-lower-for-larger-tau": _inline(r"\tau", after="is lower for larger values of"),
    "example:dsm-amplitude-lower-for-larger-tau:pair": _inline(r"\tau",
                                                               after="is lower for larger values of"),
    "example:dsm-frequency-higher": _inline(r"\tau", after="the frequency in each scenario is higher"),
}
