"""LaTeX in a paper's notation, printed from the same expression trees the claims use.

:data:`SYMBOL_LATEX` names the library's symbols where SymPy's own modifier rules
(``omegatilde`` -> ``\\tilde{\\omega}``) are not enough; a paper adds its own names (the
``latex`` spellings of its claims file, :meth:`dsm_symbolic.outputs.paper.Paper.latex_names`),
which the caller passes in: :func:`symbol_latex` knows no paper.
"""

import sympy as sp

#: symbol name -> LaTeX for the library's symbols and signals
SYMBOL_LATEX = {
    "sigmahat": r"\hat{\sigma}",
    "u_HB": r"u_{\mathrm{HB}}",
    "uhat_HB": r"\hat{u}_{\mathrm{HB}}",
    "xi1": r"\xi_{1}",
    "xi2": r"\xi_{2}",
    "u_a": r"u_{\mathrm{a}}",
}

def symbol_latex(names=None):
    """:data:`SYMBOL_LATEX` with a paper's own ``names`` (symbol or function name -> LaTeX) over it."""
    return {**SYMBOL_LATEX, **(names or {})}


def to_latex(expr, names=None, **kw):
    """LaTeX of a SymPy object in the notation of the paper whose spellings are ``names``."""
    table = symbol_latex(names)
    spelled = {}
    for sym in getattr(expr, "free_symbols", ()):
        if sym.name in table:
            spelled[sym] = table[sym.name]
    return sp.latex(expr, symbol_names=spelled, **kw)
