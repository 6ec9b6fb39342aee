"""LaTeX in the paper's notation, printed from the same expression trees the proofs use."""

import sympy as sp

#: symbol name -> LaTeX, where SymPy's own modifier rules (``ftilde`` -> ``\\tilde{f}``) are not
#: enough or not the paper's.
SYMBOL_LATEX = {
    "omega_pS": r"\omega_{\mathrm{p,S}}",
    "omegatilde": r"\tilde{\omega}_{\mathrm{p}}",
    "sigmahat": r"\hat{\sigma}",
    "sigmahat_S": r"\hat{\sigma}_{\mathrm{S}}",
    "sigmahat_D": r"\hat{\sigma}_{\mathrm{D}}",
    "xhat_S": r"\hat{x}_{\mathrm{S}}",
    "xhat_D": r"\hat{x}_{\mathrm{D}}",
    "u_HB": r"u_{\mathrm{HB}}",
    "uhat_HB": r"\hat{u}_{\mathrm{HB}}",
    "xi1": r"\xi_{1}",
    "xi2": r"\xi_{2}",
    # transfer functions and the describing function as undefined functions (names as the
    # LaTeX reader builds them: G_{\mathrm{D},\sigma} -> G_Dsigma)
    "G_S": r"G_{\mathrm{S}}",
    "G_Dsigma": r"G_{\mathrm{D},\sigma}",
    "G_Dx": r"G_{\mathrm{D},x}",
    "sigma_S": r"\sigma_{\mathrm{S}}",
    "sigma_D": r"\sigma_{\mathrm{D}}",
    "u_a": r"u_{\mathrm{a}}",
    "qtilde": r"\tilde{q}",
}


def to_latex(expr, **kw):
    """LaTeX of a SymPy object in the paper's notation."""
    names = {}
    for sym in getattr(expr, "free_symbols", ()):
        if sym.name in SYMBOL_LATEX:
            names[sym] = SYMBOL_LATEX[sym.name]
    return sp.latex(expr, symbol_names=names, **kw)
