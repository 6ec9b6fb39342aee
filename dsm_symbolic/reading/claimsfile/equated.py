r"""What the paper equates a declared symbol to: a symbol that a claim takes for a constant but that
the paper writes as an expression in a claim's variable (``\nu_{\mathrm{HB}} = \sqrt{\varpi_n(\varpi_n -
2\zeta c)}`` under ``\lim_{\varpi_n \to \infty}``).

A claims file's symbols are independent unless a claim ``define``s them or ``[[definitions]]``
give them an expression, so such a limit is taken with the symbol constant; where that makes the
printed limit false, the paper did not claim what was refuted, and the claim is UNDECIDED with the
reason (:func:`unless_held`, for limits, monotone claims and statements), never REFUTED."""

from __future__ import annotations

import sympy as sp

from ...errors import DsmError


def unless_held(ctx, expr, var, out, verdict="REFUTED", what=""):
    """``out``, unless its ``verdict`` (``"REFUTED"``, or ``"VERIFIED"`` for "does not depend
    on") rests on a symbol of ``expr`` held constant that the paper equates to an expression in
    ``var`` (:func:`varies_with`): then UNDECIDED, naming that equation.  ``what``: what the
    decision found, said first (``the limit is 0``)."""
    from ...verdicts.registry import UNDECIDED, Outcome

    if str(out.verdict) != verdict:
        return out
    moving = varies_with(ctx, expr, var)
    if not moving:
        return out
    name, equation = moving
    return Outcome(UNDECIDED, out.method, out.paper, out.derived, out.assumptions, why=(
        f"{what + ', ' if what else ''}{out.verdict} with {name} held constant, but the paper equates "
        f"{name} to an expression in the claim's variables ({equation}): define it (a claim's define, "
        f"or [[definitions]]) and the claim is decided with it"))


def varies_with(ctx, expr, var):
    """``(name, equation)`` of the first symbol of ``expr`` (other than ``var``, a symbol or a set
    of them, None for every symbol of ``expr``, and not defined by the claims file) that the paper equates, in a display row or
    inline math, to an expression holding ``var`` (one of them); None if there is none.  A symbol
    with an ``example`` value in the file is a parameter, never such a quantity.  Rows the claims
    file's reader cannot read are skipped."""
    from .readings import example_point

    N = ctx.notation
    several = var is None or isinstance(var, (set, frozenset, tuple, list))
    over = set(getattr(expr, "free_symbols", ())) if var is None else set(var) if several else {var}
    # one variable: every other symbol may be held; several (a statement's symbols): each of them
    free = {x for x in getattr(expr, "free_symbols", ()) if several or x not in over}
    held = {x for x in free if x not in N.definitions and x not in N.derived and x not in N.lazy}
    # a symbol the file gives an example value is a parameter of the paper, held fixed as the
    # file says (``\zeta = \frac{\varpi_n}{4c}`` is then where an extremum lies, not what zeta is)
    held -= set(example_point(ctx, held)[0])
    if not held:
        return None
    for head, value, text in _equations(ctx):
        if head in held and value.free_symbols & (over - {head}):
            return str(head), text
    return None


def _equations(ctx):
    """``(head, value, text)`` of every equation ``head = value`` of the paper that the claims
    file's reader reads (a display row or inline math), found once per context."""
    got = getattr(ctx, "_equated", None)
    if got is not None:
        return got
    N, got = ctx.notation, []
    for text in _math_texts(ctx.doc):
        if "=" not in text:
            continue
        try:
            ch = N.chain(text, "the paper", check=False)
        except (DsmError, RecursionError, ValueError, TypeError):
            continue
        if not ch.relations or ch.relations[0] not in ("=", ":=") or len(ch.parts) < 2:
            continue
        head, value = ch.parts[0], ch.parts[1]
        if isinstance(head, sp.Symbol) and isinstance(value, sp.Expr):
            got.append((head, value, " ".join(text.split())[:80]))
    ctx._equated = got
    return got


def _math_texts(doc):
    for d in doc.displays():
        yield from d.rows
    for text, _line, _col in doc.inline_math():
        yield text
