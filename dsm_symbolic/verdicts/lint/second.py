"""A refuted lint step re-evaluated on a second, independent reading of its printed sides.

Lint's reader builds each side of a step from the printed LaTeX; a REFUTED step comes with an
exact point where the sides differ (none for a comparison of numbers).  Both printed sides are read again by SymPy's own LaTeX
parser (:mod:`dsm_symbolic.reading.latex.second_reader`), every name spelled as lint's reader names it
(``\\omega_{\\mathrm{p}}`` for ``omega_p``), and evaluated at that point:

* both readers give each side the same value there (or the same expression), or the sides
  still differ under every second reading: the step stays REFUTED and its method says
  ``confirmed by a second reading (sympy lark)``;
* a second reading makes the sides equal there, or the readers give a side different values
  while the sides cannot be compared: NOT-CHECKABLE, with both readings;
* the second parser cannot read a side: REFUTED stays, the method says why the second reading
  is unavailable.
"""

from __future__ import annotations

import re

import sympy as sp

from ...reading.latex import second_reader as R
from . import judge as J


def _spellings(exprs):
    from ...reading.latex.names import font_spelling

    syms = sorted({x for e in exprs for x in getattr(e, "free_symbols", ())}, key=lambda x: x.name)
    spelled = [(font_spelling(x.name) or sp.latex(x), x) for x in syms]
    pairs = [(tex, x) for tex, x in spelled
             if not re.fullmatch(r"[A-Za-z]{2,}", tex)]  # a word is no spelling of a name
    names = {x.name for x in syms}
    if "pi" not in names:
        pairs.append(("\\pi", sp.pi))
    if "e" not in names:
        pairs += [("e", sp.E), ("\\mathrm{e}", sp.E)]
    return R.spelling_table(pairs)


def reread(la, lb, a_raw, b_raw, point, subs):
    """``("confirmed" | "disagree" | "unavailable", note)`` for the step ``la = lb`` refuted at
    ``point``; ``subs`` substitutes the paper's definitions into an expression."""
    spell = _spellings((a_raw, b_raw))
    functions = {"\\Gamma": sp.gamma, **{tex: sp.sign for tex in R.SIGN_SPELLINGS}}
    try:
        second = []
        for text in (la, lb):
            norm, names, calls = R.normalise(text, spell, functions)
            second.append([subs(e) for e in R.read(norm, names, calls)])
    except R.Unavailable as exc:
        return "unavailable", str(exc)
    ones = [subs(a_raw), subs(b_raw)]
    differ, unknown = R.compare(ones, second, point)
    if not differ:
        return ("unavailable", "the point does not fix every value") if unknown else ("confirmed", "")
    k, alt = differ[0]
    note = (f"lint reads the {'left' if k == 0 else 'right'} side as {sp.sstr(ones[k])[:80]}, a "
            f"second reader ({R.READER}) as {sp.sstr(alt)[:80]}")
    if all(R.agree_at(x, y, point) is False for x in second[0] for y in second[1]):
        return "confirmed", f"; {note}, and the sides differ under both"
    return "disagree", note + ", under which the sides do not differ at the counterexample"


def checked(v, la, lb, a_raw, b_raw, subs):
    """The REFUTED verdict ``v`` kept (its method saying what the second reading found), or a
    NOT-CHECKABLE one when the two readers disagree."""
    try:
        status, note = reread(la, lb, a_raw, b_raw, v.counterexample or {}, subs)
    except (ArithmeticError, TypeError, ValueError, AttributeError, RecursionError,
            NotImplementedError) as exc:  # SymPy gave up on the second reading
        status, note = "unavailable", f"{type(exc).__name__} while evaluating it"
    if status == "confirmed":
        v.method = f"{v.method}; confirmed by a second reading ({R.READER}){note}"
        return v
    if status == "unavailable":
        v.method = f"{v.method}; second reading unavailable: {note}"
        return v
    return J.nc(f"refuted as read, but the readers disagree: {note}")
