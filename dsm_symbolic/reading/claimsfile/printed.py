"""What a display says about a derived quantity: ``a = ...``, or an equation for it.

A paper prints an HB amplitude as ``\\hat\\sigma = F``, but also as ``\\sqrt{A_2} = F``,
``A^2 = F`` or an implicit ``A^2 + p A = q``; a frequency as ``\\omega_p = F`` or
``\\omega_p^2 = F``.  Deciding ``F`` against the bare quantity would refute a true display (and
could verify a false one), so the kinds read the whole equation:

* the quantity's symbol is the claim's ``define``, else the other side when it is a single
  symbol, else the one symbol the other side holds besides the model's parameters (nor a symbol
  of the paper's definitions: ``\\tilde\\sigma := \\sigma/\\tau`` is not an amplitude);
* an amplitude is decided as printed: the derived amplitude in place of the symbol on both
  sides (``\\sqrt{A_2} = F`` is ``sqrt(a) = F``);
* a frequency printed as ``m \\omega^n = F`` (``m`` free of ``\\omega``, ``n`` a positive integer)
  is the value ``(F/m)^{1/n}``, the positive root; any other equation for it is refused (the
  equation form of ``hb_frequency``, ``variable = ...``, compares equations).

Anything the rules do not cover is a claims-file error naming the claim and the display.
"""

from __future__ import annotations

import sympy as sp

from .locate import side
from .schema import ClaimsFileError, show


def solved_for(c, ctx, loc, where, what, parameters=frozenset()):
    """``(printed, other, sym)`` (``parameters``: the model's symbols): the printed side (``side``, default the last form), the other
    end of the run of equations it stands in and the quantity's symbol; ``(printed, None,
    None)`` for a bare expression (or one after a connective or an inequality)."""
    N = ctx.notation
    printed = side(loc, c, where)
    ch = loc.chains[0]
    parts = ch.parts
    if len(parts) == 1:
        return printed, None, None
    k = next(j for j, p in enumerate(parts) if p is printed)
    # the printed side's equation: the run of "=" it stands in (A \Rightarrow w = F: w = F)
    rel = ch.relations
    if k == 0:
        j = 0
        while j < len(rel) and rel[j] == "=":
            j += 1
    else:
        j = k
        while j > 0 and rel[j - 1] == "=":
            j -= 1
    if j == k:
        return printed, None, None
    other = parts[j]
    if "define" in c and c["define"] in N.symbols:
        sym = N.symbols[c["define"]]
        if not (other.has(sym) or printed.has(sym)):
            raise ClaimsFileError(f"{where}: the display {show(loc.latex[:80])} does not hold "
                                  f"{c['define']}, the {what} it defines")
        return printed, other, sym
    if isinstance(other, sp.Symbol) and other not in N.definitions:
        return printed, other, other
    syms = [x for x in getattr(other, "free_symbols", ())
            if x not in N.definitions and x not in parameters]
    if len(syms) != 1:
        raise ClaimsFileError(f"{where}: {show(sp.sstr(other))} is not the {what} nor an expression "
                              f"of one symbol for it besides the model's parameters; give define = "
                              f"the symbol the display is an equation for")
    return printed, other, syms[0]


def amplitude_sides(printed, other, sym, derived):
    """Both sides of the printed equation with the derived amplitude in place of its symbol:
    ``(printed side, other side)``; the bare amplitude when the display is an expression."""
    if other is None:
        return printed, derived
    return printed.xreplace({sym: derived}), other.xreplace({sym: derived})


def frequency_value(printed, other, sym, where):
    """The printed frequency's value: ``printed`` for ``w = F``, ``(F/m)^{1/n}`` for
    ``m w^n = F`` (the positive root, the frequency being positive); refused otherwise."""
    if other is None or other == sym:
        if printed.has(sym):
            raise ClaimsFileError(f"{where}: the frequency {sym} occurs on both sides; an equation "
                                  "for it is checked with variable = ...")
        return printed
    m, rest = other.as_independent(sym, as_Add=False)
    base, n = rest.as_base_exp()
    if printed.has(sym) or base != sym or not (n.is_Integer and n > 0) or m == 0:
        raise ClaimsFileError(f"{where}: {show(sp.sstr(other))} = ... is an equation for {sym}, not "
                              f"{sym} = ... or m {sym}^n = ...; check it with variable = "
                              f"\"{sym.name}\" (a frequency equation)")
    return (printed / m) ** sp.Rational(1, int(n))
