"""The ``value`` kind: a printed number against the exact quantity, by an arb enclosure.

The printed digits (trailing zeros count) must be the correctly rounded value of the exact
quantity: the claim's ``exact`` (or the part of a printed chain before the number) with its
derived quantities (``derive``) at the claim's ``values`` and, for every other parameter, the
paper's example values (the ``example`` of each symbol in ``[symbols]``), which the reason names.
"""

from __future__ import annotations

import sympy as sp

from ...verdicts.registry import UNDECIDED, Outcome
from . import readings
from .compiled import Compiled, declared_symbol, no_undefined, undecided_on_no_closed_form
from .locate import side
from .schema import ClaimsFileError, show


def short_decimal(text):
    """A rational enclosure end (``p/q``) as a short decimal for a message."""
    from fractions import Fraction

    return f"{float(Fraction(text)):.10g}"


def printed_decimal(text, value, where, last=True):
    """The printed digits of the number ``value`` in ``text`` (trailing zeros matter)."""
    from fractions import Fraction

    from ..latex.printed import printed_numbers

    nums = [n for n in printed_numbers(text) if Fraction(n) == Fraction(int(value.p), int(value.q))]
    if not nums:
        raise ClaimsFileError(f"{where}: the printed number {value} is not a printed number in the LaTeX "
                              "(write a decimal such as 57.7, 6.31\\cdot10^{-4} or \\num{6.31e-4})")
    return nums[-1] if last else nums[0]


def value(c, ctx, loc, where, assume):
    from ...decision.exact.decide import rounds_to
    from ..modelfile.grammar import exact_number
    from .quantities import compile_derive

    N = ctx.notation
    printed = side(loc, c, where)
    if not (isinstance(printed, sp.Rational) or (printed.is_number and printed.is_Rational)):
        raise ClaimsFileError(f"{where}: the printed side {show(printed)} is not a number")
    digits = printed_decimal(loc.latex, printed, where, last=c.get("side", "rhs") != "lhs")
    if "exact" in c:
        exact = no_undefined(N.expr(c["exact"], f"{where}.exact"), where, N.functions)
    else:  # a printed chain "k = 0.5 m = 2.5": the number is the value of the part before it
        parts = loc.chains[0].parts
        if c.get("side", "rhs") != "rhs" or len(parts) < 2:
            raise ClaimsFileError(f"{where}: without exact, the number must end a chain (x = ... = 1.5)")
        exact = no_undefined(parts[-2], where, N.functions)
    vals = {declared_symbol(ctx, name, f"{where}.values"): exact_number(v, f"{where}.values.{name}")
            for name, v in (c.get("values") or {}).items()}
    # derived quantities at the values: the loop at numbers, an HB frequency without a closed
    # form in the parameters then a positive root in radicals or an exact algebraic number
    local = compile_derive(c, ctx, where)

    def decide(ctx):
        # the printed number is at the paper's example values, those the claim gives overriding
        # the claim's own derive names its quantities, whatever other claim defines them
        own = tuple(N.symbols[n] for n in (c.get("derive") or {}) if n in N.symbols)
        ex = N.expand(exact, where, keep_derived=own)
        point, note = readings.example_values(ctx, c, vals, _relevant(ctx, c, ex))
        try:
            e = N.expand(local(ex, point=point or None), where).xreplace(point)
        except ClaimsFileError as exc:  # a quantity derived at a point that leaves a parameter free
            return Outcome(UNDECIDED, "no values", printed, None, why=str(exc).splitlines()[0])
        e = N.expand(e, where).xreplace(point)
        if e.free_symbols:
            held = ", ".join(sorted(x.name for x in e.free_symbols))
            return Outcome(UNDECIDED, "no values", printed, e, why=f"the exact value still holds {held}: give values")
        verdict, cert = rounds_to(e, digits)
        return Outcome(verdict, "arb enclosure vs printed digits", printed, e, certificate=cert,
                       why=f"exact value {short_decimal(cert['enclosure'][0])}, printed {digits}{note}")

    return Compiled(undecided_on_no_closed_form(decide),
                    f"printed {digits} = {c.get('exact', sp.sstr(exact))[:80]}")


def _relevant(ctx, c, exact):
    """The symbols a value claim's number depends on: those of its exact quantity and the
    parameters of the models its ``derive`` entries name."""
    from . import loops as L

    out = set(exact.free_symbols)
    for q in (c.get("derive") or {}).values():
        pm = ctx.models.get(q.get("model")) if isinstance(q, dict) else None
        if pm is not None:
            out |= set(L.parameters(pm))
    return out
