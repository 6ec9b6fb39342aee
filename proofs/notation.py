"""The first paper's notation: how its LaTeX names map onto the canonical symbols.

The library's reader knows the library's symbols (:data:`dsm_symbolic.reading.latex.names.DEFAULT`); this
paper adds its scaled parameters (``\\tilde f``, ``\\tilde g``), Remark 2's ``\\alpha``, the
coefficients ``a_1, a_2``, the subscripts S and D of its two loops (``\\hat\\sigma_\\mathrm{D}``,
``G_{\\mathrm{D},\\sigma}``) and the aliases of its oscillation frequency (every
``\\omega_{\\mathrm{p,...}}`` is ``omega``).  Amplitudes (hatted names) are positive, as the paper
states for sigma-hat ("the amplitude sigma-hat > 0").
"""

import sympy as sp

from dsm_symbolic.reading.latex.names import DEFAULT

from . import symbols as S

NOTATION = DEFAULT.extend(
    symbols={
        **{sym.name: sym for sym in S.ALL},
        **{name: sp.Symbol(name, real=True) for name in (
            "sigma_S", "sigma_D", "sigma1", "sigma_D0",
            # coefficients of eq:DSM_SOL_transfer function
            "a1", "a2")},
        **{name: sp.Symbol(name, positive=True) for name in (
            "sigmahat_S", "sigmahat_D", "xhat_S", "xhat_D")},
    },
    aliases={"omega_pS": "omega", "omega_pD": "omega",
             "omegatilde_pS": "omegatilde", "omegatilde_pD": "omegatilde"},
    parameters={"ftilde", "gtilde", "alpha", "a1", "a2"},
)


#: how the paper prints its own names (beside the library's, dsm_symbolic.outputs.notation.SYMBOL_LATEX):
#: symbol or undefined-function name (as the reader builds it) -> LaTeX
LATEX_NAMES = {
    "omega_pS": r"\omega_{\mathrm{p,S}}",
    "omegatilde": r"\tilde{\omega}_{\mathrm{p}}",
    "sigmahat_S": r"\hat{\sigma}_{\mathrm{S}}",
    "sigmahat_D": r"\hat{\sigma}_{\mathrm{D}}",
    "xhat_S": r"\hat{x}_{\mathrm{S}}",
    "xhat_D": r"\hat{x}_{\mathrm{D}}",
    # transfer functions as undefined functions (G_{\mathrm{D},\sigma} -> G_Dsigma)
    "G_S": r"G_{\mathrm{S}}",
    "G_Dsigma": r"G_{\mathrm{D},\sigma}",
    "G_Dx": r"G_{\mathrm{D},x}",
    "sigma_S": r"\sigma_{\mathrm{S}}",
    "sigma_D": r"\sigma_{\mathrm{D}}",
    "qtilde": r"\tilde{q}",
}


def canon(expr):
    """Replace symbols by the paper's canonical ones of the same name (assumptions included)."""
    return NOTATION.canon(expr)


#: LaTeX atoms of the paper and what the reader makes of them (``mapping_table``)
EXAMPLES = [
    r"\tilde{f}", r"\tilde{g}", r"\tilde{s}", r"\tilde{\omega}_{\mathrm{p}}", r"\tilde{\omega}_{\mathrm{p,D}}",
    r"\omega_{\mathrm{p,S}}", r"\omega_\mathrm{p}", r"\omega", r"\tau", "K", "f", "g", "h", "l", "s", "t",
    r"\sigma", r"\sigma_\mathrm{S}", r"\sigma_{\mathrm{D}}", r"\sigma_1(t)", r"\hat{\sigma}",
    r"\hat{\sigma}_{\mathrm{D}}", r"\hat \sigma_{\mathrm{S}}", r"\hat x_{\mathrm{S}}", r"\hat{x}_{\mathrm{D}}",
    r"u_{\mathrm{HB}}", r"u_\mathrm{HB}", r"\hat{u}_{\mathrm{HB}}", r"\dot x", r"\dot z(t)", r"\dot \xi_1",
    r"\dot\sigma", "x(t)", "z(t)", "u(t)", r"\xi_1(t)", r"\xi_{2}", r"u_\mathrm{a}(t)", "x_0", "z_0", "t_0",
    r"\sigma_\mathrm{D}(t_0)", "a_1", "a_2", r"\alpha", r"G_{\mathrm{S}}(s)", r"G_{\mathrm{D},\sigma}(s)",
    r"G_{\mathrm{D,\sigma}}(s)", r"G_{\mathrm{D},x}(s)", r"G_{\mathrm{D,x}}(s)", r"N(\hat{\sigma})",
]
