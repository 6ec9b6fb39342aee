"""How the paper's notation maps onto SymPy symbols and functions.

The LaTeX reader builds a *name* for every atom it reads and looks the name up here.  A name is
built from the atom's parts, in this order::

    base + numeric subscript + accents + "_" + text subscript

so ``\\dot \\xi_1`` is ``xi1dot``, ``\\hat{\\sigma}_{\\mathrm{D}}`` is ``sigmahat_D``,
``\\tilde{\\omega}_{\\mathrm{p,D}}`` is ``omegatilde_pD`` and ``G_{\\mathrm{D},\\sigma}`` is
``G_Dsigma``.  :data:`ALIASES` then folds names the paper uses for one quantity onto one canonical
name (every ``\\omega_{...}`` is ``omega``), and :data:`SYMBOLS` gives the SymPy object with its
assumptions.  A name that is in neither table becomes ``sympy.Symbol(name)`` without assumptions,
so an unknown symbol can never make a false claim provable.

The table is the single place to change when a paper uses other letters: pass ``symbols=`` (name ->
SymPy object) to :func:`dsm_symbolic.latex.parse_math` to extend or override it for one call.
"""

from __future__ import annotations

import sympy as sp

from .. import symbols as S

#: accent control word -> the suffix it appends to the name
ACCENTS = {
    "tilde": "tilde", "widetilde": "tilde",
    "hat": "hat", "widehat": "hat",
    "dot": "dot", "ddot": "ddot",
    "bar": "bar", "overline": "bar",
    "check": "check", "vec": "vec",
}

#: Greek letters that are symbols (``\pi`` is the constant and not listed)
GREEK = frozenset("""
alpha beta gamma delta epsilon varepsilon zeta eta theta vartheta iota kappa lambda mu nu xi rho
varrho sigma varsigma tau upsilon phi varphi chi psi omega Gamma Delta Theta Lambda Xi Sigma
Upsilon Phi Psi Omega
""".split())


def _real(name):
    return sp.Symbol(name, real=True)


def _positive(name):
    return sp.Symbol(name, positive=True)


#: canonical name -> SymPy object.  Parameters and the Laplace/frequency variables come from
#: :mod:`dsm_symbolic.symbols`; signals are real; amplitudes (hatted names) are positive, as the
#: paper states for sigma-hat ("the amplitude sigma-hat > 0").
SYMBOLS: dict[str, sp.Basic] = {
    sym.name: sym for sym in (
        S.s, S.stilde, S.t, S.tau, S.K, S.f, S.g, S.h, S.l, S.ftilde, S.gtilde, S.alpha,
        S.omega, S.omegatilde, S.sigmahat, S.u_HB, S.x, S.z, S.xi1, S.xi2)
}
SYMBOLS.update({name: _real(name) for name in (
    # signals and their derivatives
    "u", "u_a", "xi", "sigma", "sigma_S", "sigma_D", "sigma1",
    "xdot", "zdot", "xi1dot", "xi2dot", "sigmadot",
    # initial values and the initial time
    "t0", "x0", "z0", "xi0", "sigma_D0",
    # coefficients of eq:DSM_SOL_transfer function
    "a1", "a2",
)})
SYMBOLS.update({name: _positive(name) for name in (
    "sigmahat_S", "sigmahat_D", "xhat", "xhat_S", "xhat_D", "uhat_HB")})
SYMBOLS["omegahat"] = _positive("omegahat")

#: names the paper uses for one quantity -> the canonical name
ALIASES = {
    # the oscillation frequency is one unknown omega; the subscript only says which loop
    "omega_p": "omega", "omega_pS": "omega", "omega_pD": "omega",
    "omegatilde_p": "omegatilde", "omegatilde_pS": "omegatilde", "omegatilde_pD": "omegatilde",
}

#: atom bases that are functions when followed by an argument list: ``G_S(s)``, ``N(\hat\sigma)``
FUNCTION_BASES = frozenset({"G", "N"})

#: names that are never signals, so ``f (t)`` is ``f*t`` while ``x(t)`` is the signal ``x``
PARAMETERS = frozenset({
    "K", "tau", "f", "g", "h", "l", "ftilde", "gtilde", "alpha", "omega", "omegatilde", "s",
    "stilde", "t", "a1", "a2", "pi"})

#: the paper's functions (other names give a fresh, equal ``Function(name)``)
_FUNCTIONS: dict[str, sp.FunctionClass] = {n: sp.Function(n) for n in ("G_S", "G_Dsigma", "G_Dx", "N")}


def canonical_name(name: str) -> str:
    """The canonical name of ``name`` (after :data:`ALIASES`)."""
    return ALIASES.get(name, name)


def symbol_for(name: str, table: dict | None = None) -> sp.Basic:
    """The SymPy symbol for a name built by the reader.

    Parameters
    ----------
    name : str
        A name as built by the reader (``"sigmahat_D"``, ``"omega_pS"``).
    table : dict, optional
        Extra name -> object entries, consulted first.

    Returns
    -------
    sympy.Basic
        The canonical object; unknown names give ``Symbol(name)`` without assumptions.
    """
    if table and name in table:
        return table[name]
    cname = canonical_name(name)
    if table and cname in table:
        return table[cname]
    obj = SYMBOLS.get(cname)
    return obj if obj is not None else sp.Symbol(cname)


def function_for(name: str) -> sp.FunctionClass:
    """The undefined SymPy function ``name`` (``G_S``, ``G_Dsigma``, ``G_Dx``, ``N``)."""
    fn = _FUNCTIONS.get(name)
    return fn if fn is not None else sp.Function(name)


def mapping_table() -> list[tuple[str, str, str]]:
    """(LaTeX, SymPy name, assumptions) for :data:`EXAMPLES`, read by the reader itself."""
    from .convert import parse_math

    rows = []
    for tex in EXAMPLES:
        obj = parse_math(tex)
        if isinstance(obj, sp.Symbol):
            flags = [k for k in ("positive", "real") if obj.assumptions0.get(k)]
            rows.append((tex, obj.name, ", ".join(flags[:1]) or "none"))
        else:
            rows.append((tex, f"{obj.func.__name__}(...)", "undefined function"))
    return rows


#: examples for :func:`mapping_table`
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
