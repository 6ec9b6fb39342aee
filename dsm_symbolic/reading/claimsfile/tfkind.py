"""The ``transfer_function`` kind: a printed function of ``s`` against the model's loop.

Derived by the resolvent from the switching element (``input``: the ``switch`` form ``G_sw``, or
the ``feedback`` form ``P = -G_sw``) to ``sigma`` or ``x``.  Without ``input`` the printed
function is the form it equals (the paper's convention) and is refuted only if it is neither.
A paper that writes its Laplace variable as another letter prints it as the function's argument
(``W(p) = ...``): that letter is ``s``.
"""

from __future__ import annotations

import sympy as sp

from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED, Outcome
from . import loops as L
from .compiled import Compiled, explain, no_undefined
from .locate import side
from .schema import ClaimsFileError, show


def transfer_function(c, ctx, loc, where, assume):
    from ...decision.exact.decide import equal

    N = ctx.notation
    printed = no_undefined(side(loc, c, where), where, ctx.notation.functions)
    inp, out = c.get("input", "switch"), c.get("output", "sigma")
    if inp not in L.INPUTS or out not in L.OUTPUTS:
        raise ClaimsFileError(f"{where}: input must be one of {', '.join(L.INPUTS)} and output one of "
                              f"{', '.join(L.OUTPUTS)}, got {show(inp)}, {show(out)}")
    pm = ctx.models[c["model"]]
    L.check_output(pm, out, f"{where}.output")
    head = loc.chains[0].parts[0]
    if printed.has(sp.I) or (head is not printed and head.has(sp.I)):
        # G(i w) = ...: a frequency response, not a function of s
        raise ClaimsFileError(f"{where}: the display {show(loc.latex[:60])} is at s = i omega, not a "
                              "transfer function of s; use kind frequency_response")

    # without input, the paper's convention is either form (P = -G_sw is the textbook loop): the
    # printed function is the form it equals, and refuted only if it is neither
    forms = (inp,) if "input" in c else L.INPUTS
    chosen = []

    def form():
        if not chosen:
            chosen.append(next((f for f in forms[1:] if _equals(f, ()) is VERIFIED), forms[0]))
        return chosen[0]

    def _equals(f, A):
        p, d = N.expand(printed, where), N.expand(L.loop_transfer_function(pm, f, out), where)
        p, unread = _in_laplace_variable(p, d, head)
        return None if unread else equal(p, d, A).verdict

    def derived():  # the whole loop: its input delay's e^{-theta s} included
        return L.loop_transfer_function(pm, form(), out)

    def decide(ctx):
        f = form()
        p, d = N.expand(printed, where), N.expand(derived(), where)
        p, unread = _in_laplace_variable(p, d, head)
        if unread:
            return Outcome(UNDECIDED, "not decided", p, d, tuple(assume(ctx)), why=unread)
        res = explain(equal(p, d, assume(ctx),
                            why=f"the transfer function of model {pm.name} from the switching element "
                                f"({f} form) to {out}" + ("" if len(forms) == 1 or f == forms[0] else
                                                          " (no input given: the form it equals)")),
                      f"not the {f}-form transfer function of {pm.name}")
        if res.verdict is REFUTED and len(forms) > 1:
            other = [g for g in forms if g != f]
            if any(_equals(g, assume(ctx)) is not REFUTED for g in other):
                return Outcome(UNDECIDED, "not decided", p, d, tuple(assume(ctx)), why=(
                    f"refuted in the {f} form, not in the {other[0]} form: give input = ... [as read: {res.why}]"))
            res.why += f"; nor is it the {other[0]}-form one (no input given: neither form)"
        return res

    return Compiled(decide, f"transfer function of {pm.name} ({inp if 'input' in c else 'either form'} -> {out})",
                    derived)


def _in_laplace_variable(p, d, head):
    """``(printed, why not decided)``: the printed function in the model's ``s``.  A paper that
    writes the Laplace variable as another letter prints it as the function's argument (``W(p) =
    ...``, ``W(\\lambda) = ...``, where ``s`` may be its sliding variable): that letter is ``s``.
    A printed side with no ``s`` and no such argument is not decided (read with ``p`` an
    independent parameter, it would be refuted for the notation alone)."""
    from sympy.core.function import AppliedUndef

    s = next((x for x in d.free_symbols if x.name == "s"), None)
    if s is None or not isinstance(p, sp.Expr):
        return p, ""
    arg = head.args[0] if isinstance(head, AppliedUndef) and len(head.args) == 1 else None
    if isinstance(arg, sp.Symbol) and arg.name != "s":
        return p.xreplace({arg: s}), ""
    if not any(x.name == "s" for x in p.free_symbols):
        return p, ("the printed function holds no s, the model's Laplace variable: where the paper "
                   "writes it as another letter, locate the whole equation W(p) = ... (its argument "
                   "is then read as s)")
    return p, ""
