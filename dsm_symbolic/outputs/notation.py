"""LaTeX in a paper's notation, printed from the same expression trees the claims use.

:data:`SYMBOL_LATEX` names the library's symbols where SymPy's own modifier rules
(``omegatilde`` -> ``\\tilde{\\omega}``) are not enough; a paper adds its own names (its client's
``latex_names``, :mod:`dsm_symbolic.verdicts.client`), read once from the default client by
:func:`symbol_latex`.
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

_NAMES = []


def symbol_latex():
    """:data:`SYMBOL_LATEX` with the default client's ``latex_names`` (looked up once)."""
    if not _NAMES:
        names = dict(SYMBOL_LATEX)
        try:
            from ..verdicts.client import default_client

            names.update(default_client().latex_names or {})
        except ImportError:  # no client installed: the library's names alone
            pass
        _NAMES.append(names)
    return _NAMES[0]


def to_latex(expr, **kw):
    """LaTeX of a SymPy object in the paper's notation."""
    table = symbol_latex()
    names = {}
    for sym in getattr(expr, "free_symbols", ()):
        if sym.name in table:
            names[sym] = table[sym.name]
    return sp.latex(expr, symbol_names=names, **kw)
