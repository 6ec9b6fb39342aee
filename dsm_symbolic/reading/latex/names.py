"""How a paper's notation maps onto SymPy symbols and functions.

The LaTeX reader builds a *name* for every atom it reads and looks the name up here.  A name is
built from the atom's parts, in this order::

    base + numeric subscript + alphabet and accents + "_" + text subscript

so ``\\dot \\xi_1`` is ``xi1dot``, ``\\hat{\\sigma}_{\\mathrm{m}}`` is ``sigmahat_m``,
``\\tilde{\\omega}_{\\mathrm{p,c}}`` is ``omegatilde_pc``, ``G_{\\mathrm{c},\\sigma}`` is
``G_csigma`` and ``\\hat{\\mathcal{W}}`` is ``Wcalhat`` (:data:`FONTS`).  A :class:`Notation`
then folds names a paper uses for one quantity onto one canonical name (its ``aliases``) and
gives the SymPy object with its assumptions (its ``symbols``).  A name that is in neither
table becomes ``sympy.Symbol(name)`` without assumptions, so an unknown symbol can never make a
false claim provable.

:data:`DEFAULT` holds the library's symbols (:mod:`dsm_symbolic.loops.symbols`) and signal names every
sliding-mode paper uses; a paper extends it (:meth:`Notation.extend`) with its own letters and
passes the result as ``symbols=`` to :func:`dsm_symbolic.reading.latex.parse_math` or as ``notation=`` to
:class:`~dsm_symbolic.reading.latex.LatexDocument`.  A plain dict (name -> SymPy object) as ``symbols=``
extends :data:`DEFAULT` for one call.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ...loops import symbols as S

#: accent control word -> the suffix it appends to the name
ACCENTS = {
    "tilde": "tilde", "widetilde": "tilde",
    "hat": "hat", "widehat": "hat",
    "dot": "dot", "ddot": "ddot",
    "bar": "bar", "overline": "bar",
    "check": "check", "vec": "vec",
}

#: math alphabet control word -> the suffix it appends to the name: a letter in an alphabet is a
#: name of its own (``\\mathcal{W}`` is ``Wcal``, never ``W``; ``\\mathbf{x}`` is ``xbold``, never
#: a product), spelled as SymPy's printer spells the suffix (``Wcal`` prints ``\\mathcal{W}``,
#: ``xbold`` ``\\boldsymbol{x}``); the three bold commands print one letter alike
FONTS = {
    "mathcal": "cal", "mathscr": "scr", "mathfrak": "frak", "mathbb": "bb", "mathsf": "sf",
    "mathbf": "bold", "boldsymbol": "bold", "bm": "bold",
}

#: every Greek letter LaTeX (with amsmath and amssymb) writes, variants and capitals included,
#: each read as a symbol of its own name (``\\varpi`` is ``varpi``); ``\\pi`` is the constant
GREEK = frozenset("""
alpha beta gamma digamma delta epsilon varepsilon zeta eta theta vartheta iota kappa varkappa
lambda mu nu xi varpi rho varrho sigma varsigma tau upsilon phi varphi chi psi omega
Gamma Delta Theta Lambda Xi Pi Sigma Upsilon Phi Psi Omega
varGamma varDelta varTheta varLambda varXi varPi varSigma varUpsilon varPhi varPsi varOmega
""".split())


def font_spelling(name):
    """The LaTeX of a reader's name of a letter in an alphabet whose suffix SymPy's printer does
    not spell (``Rbb`` is ``\\mathbb{R}``, ``xsf`` is ``\\mathsf{x}``), else None."""
    for cmd, suffix in (("mathbb", "bb"), ("mathsf", "sf")):
        base = name[:-len(suffix)] if name.endswith(suffix) else ""
        if (len(base) == 1 and base.isascii() and base.isalpha()) or base in GREEK:
            return f"\\{cmd}{{{base if len(base) == 1 else chr(92) + base}}}"
    return None


def _real(name):
    return sp.Symbol(name, real=True)


def _positive(name):
    return sp.Symbol(name, positive=True)


@dataclass(frozen=True)
class Notation:
    """A paper's notation: canonical name -> SymPy object, aliases, parameters, functions.

    Attributes
    ----------
    symbols : dict
        Canonical name -> SymPy object (with its assumptions).
    aliases : dict
        Name the paper writes -> canonical name (``omega_p`` -> ``omega``).
    parameters : frozenset
        Names that are never signals: ``f (t)`` is ``f*t`` while ``x(t)`` is the signal ``x``.
    function_bases : frozenset
        Atom bases that are functions when followed by an argument list (``G_c(s)``, ``N(a)``).
    """

    symbols: dict = field(default_factory=dict)
    aliases: dict = field(default_factory=dict)
    parameters: frozenset = frozenset()
    function_bases: frozenset = frozenset()
    #: multi-letter names read whole when printed as adjacent plain letters (``eps``), never as
    #: a product of letters; empty in the library's notation
    words: frozenset = frozenset()

    def extend(self, *, symbols=(), aliases=None, parameters=(), function_bases=()) -> "Notation":
        """A new notation: this one plus the given entries (the new ones win).

        ``symbols`` is a dict name -> object or an iterable of SymPy symbols (named by
        ``.name``)."""
        table = dict(self.symbols)
        table.update(symbols if isinstance(symbols, dict) else {s.name: s for s in symbols})
        return Notation(table, {**self.aliases, **(aliases or {})}, self.parameters | frozenset(parameters),
                        self.function_bases | frozenset(function_bases), self.words)

    def canonical_name(self, name: str) -> str:
        """The canonical name of ``name`` (after :attr:`aliases`)."""
        return self.aliases.get(name, name)

    def symbol_for(self, name: str, table: dict | None = None) -> sp.Basic:
        """The SymPy object for a name built by the reader (``table`` entries first); unknown
        names give ``Symbol(name)`` without assumptions."""
        if table and name in table:
            return table[name]
        cname = self.canonical_name(name)
        if table and cname in table:
            return table[cname]
        obj = self.symbols.get(cname)
        return obj if obj is not None else sp.Symbol(cname)

    def canon(self, expr):
        """Replace symbols by the canonical ones of the same name (assumptions included)."""
        if not isinstance(expr, sp.Basic):
            return expr
        tab = self.symbols
        rep = {sym: tab[sym.name] for sym in expr.free_symbols
               if isinstance(sym, sp.Symbol) and sym.name in tab and sym is not tab[sym.name]}
        return expr.xreplace(rep) if rep else expr


#: the library's notation.  Parameters and the Laplace/frequency variables come from
#: :mod:`dsm_symbolic.loops.symbols`; signals are real; the amplitudes ``x_hat``, ``u_hat_HB`` are positive.
DEFAULT = Notation(
    symbols={**{sym.name: sym for sym in S.ALL},
             **{name: _real(name) for name in (
                 # signals and their derivatives
                 "u", "u_a", "xi", "sigma", "xdot", "zdot", "xi1dot", "xi2dot", "sigmadot",
                 # initial values and the initial time
                 "t0", "x0", "z0", "xi0")},
             **{name: _positive(name) for name in ("xhat", "uhat_HB", "omegahat")}},
    aliases={"omega_p": "omega", "omegatilde_p": "omegatilde"},
    parameters=frozenset({"K", "tau", "f", "g", "h", "l", "omega", "omegatilde", "s", "stilde", "t", "pi"}),
    function_bases=frozenset({"G", "N"}),
)

#: the default notation's table (kept for callers that read it)
SYMBOLS = DEFAULT.symbols


def _notation(table):
    """``(notation, extra table)`` for a ``symbols=`` argument: a Notation, a dict or None."""
    if isinstance(table, Notation):
        return table, None
    return DEFAULT, table


def canonical_name(name: str, notation: Notation | None = None) -> str:
    """The canonical name of ``name`` in ``notation`` (default :data:`DEFAULT`)."""
    return (notation or DEFAULT).canonical_name(name)


def symbol_for(name: str, table=None) -> sp.Basic:
    """The SymPy symbol for a name built by the reader.

    Parameters
    ----------
    name : str
        A name as built by the reader (``"sigmahat_m"``, ``"omega_p"``).
    table : dict or Notation, optional
        Extra name -> object entries consulted first, or the notation to use.

    Returns
    -------
    sympy.Basic
        The canonical object; unknown names give ``Symbol(name)`` without assumptions.
    """
    notation, extra = _notation(table)
    return notation.symbol_for(name, extra)


def function_for(name: str) -> sp.FunctionClass:
    """The undefined SymPy function ``name`` (``G_c``, ``N``): equal names, equal functions."""
    return sp.Function(name)
