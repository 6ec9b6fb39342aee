"""A counterexample re-evaluated on a second, independent reading of the printed LaTeX.

A REFUTED or ERRATUM of a claims-file claim comes with a point (the counterexample) at which the
project's reading of the printed relation fails.  The printed text is read again by SymPy's own
LaTeX parser (:mod:`dsm_symbolic.reading.latex.second_reader`), each printed part is evaluated at that
point under both readings (the paper's definitions and the file's functions substituted alike),
and:

* every part has the same value under both readings (or is the same expression): the
  refutation holds for the second reading too; the verdict stands and
  ``extra.second_reading`` is ``"confirmed (sympy lark)"``;
* a part differs, and the refuted relation is an equation between printed parts whose sides
  still differ under the second reading: confirmed as well, the part named;
* a part differs otherwise (the second reading makes the sides equal there, or the relation is
  not one of printed parts): UNDECIDED, with both readings of the part; the verdict as read and
  its counterexample are kept (``extra.as_read``, ``extra.counterexample_as_read``);
* the second parser cannot read the text, or the point does not fix every symbol: the verdict
  stands and ``extra.second_reading`` is ``"second reading unavailable: <reason>"``.
"""

from __future__ import annotations

import re

import sympy as sp

from ...verdicts.registry import UNDECIDED
from ...errors import DsmError
from ..latex import second_reader as R

CONFIRMED = f"confirmed ({R.READER})"


def _default_spelling(sym):
    tex = sp.latex(sym)
    return None if re.fullmatch(r"[A-Za-z]{2,}", tex) else tex


def tables(ctx):
    """``(spellings, functions)`` for :func:`~dsm_symbolic.reading.latex.second_reader.normalise` from the
    claims file: every declared spelling (and the name's own), the definitions' symbols, ``s``,
    the imaginary unit, ``e`` and ``\\pi``; the reader's functions and those the file defines,
    ``\\Gamma``, the sign, ``\\Re`` and ``\\Im``."""
    N, spec = ctx.notation, ctx.spec
    pairs = []
    unit = spec.imaginary_unit
    if unit != "none":  # as the project's table: the unit's letter is the unit
        pairs += [(unit, sp.I), (f"\\mathrm{{{unit}}}", sp.I)]
    for name, sy in spec.symbols.items():
        sym = N.symbols[name]
        pairs += [(tex, sym) for tex in tuple(sy.latex) + ((_default_spelling(sym),) if not sy.latex else ())]
    defined = sorted(set(N.definitions) | set(N.derived) | set(N.lazy), key=lambda x: x.name)
    taken = {tex for tex, _ in pairs}
    pairs += [(tex, sym) for sym in defined for tex in (_default_spelling(sym),) if tex not in taken]
    pairs.append(("s", N.laplace))
    if "e" not in spec.symbols:
        pairs += [("e", sp.E), ("\\mathrm{e}", sp.E)]
    if "pi" not in spec.symbols:
        pairs.append(("\\pi", sp.pi))
    spellings = R.spelling_table(pairs)
    functions = {"\\Gamma": sp.gamma, "\\sign": sp.sign, "\\operatorname{sign}": sp.sign,
                 "\\mathrm{sign}": sp.sign, "\\operatorname{sgn}": sp.sign, "\\sgn": sp.sign}
    for tex in ("\\Re", "\\Real", "\\operatorname{Re}", "\\mathrm{Re}"):
        functions[tex] = lambda a: sp.re(a, evaluate=False)
    for tex in ("\\Im", "\\Imag", "\\operatorname{Im}", "\\mathrm{Im}"):
        functions[tex] = lambda a: sp.im(a, evaluate=False)
    from ..latex.names import DEFAULT

    # the reader's own functions (G, N) and every function the file defines
    bases = {b for b in DEFAULT.function_bases if b not in spec.symbols}
    for name in sorted(set(N.functions) | set(N.function_names) | bases):
        tex = sp.latex(sp.Symbol(name))
        functions[tex] = sp.Function(name)
    return spellings, functions


def _show(e):
    return sp.sstr(e)[:80]


def reread(out, latex, chains, ctx):
    """What the second reading says of ``out`` (a REFUTED or ERRATUM with a counterexample):
    ``("confirmed", note)``, ``("disagree", note)`` or ``("unavailable", reason)``."""
    N = ctx.notation
    point = out.counterexample
    if not point:
        return "unavailable", "the refutation has no counterexample point"
    if any(ch.part_limits or ch.limits for ch in chains):
        return "unavailable", "the printed relation holds a limit"
    spellings, functions = tables(ctx)
    printed = [p for ch in chains for p in ch.parts]
    try:
        text, names, calls = R.normalise(latex, spellings, functions)
        pieces = R.split_equations(text) if len(chains) > 1 else [text]
        if len(pieces) != len(chains):
            return "unavailable", (f"the second reader finds {len(pieces)} equations, the project "
                                   f"{len(chains)}")
        texts = [t for piece in pieces for t in R.split_parts(piece)]
        if len(texts) != len(printed):
            return "unavailable", (f"the second reader splits the relation into {len(texts)} parts, "
                                   f"the project into {len(printed)}")
        second = [[N.expand(e) for e in R.read(t, names, calls)] for t in texts]
    except R.Unavailable as exc:
        return "unavailable", str(exc)
    ones = [N.expand(p) for p in printed]
    differ, unknown = R.compare(ones, second, point)
    if not differ and not unknown:
        return "confirmed", CONFIRMED
    if not differ:
        free = sorted({x.name for k in unknown for x in getattr(ones[k], "free_symbols", ())
                       if x.name not in point})
        return "unavailable", ("the counterexample does not fix " + ", ".join(free) if free else
                               "a part is not finite at the counterexample")
    k, alt = differ[0]
    note = (f"the project reads part {k + 1} as {_show(ones[k])}, the second reader ({R.READER}) "
            f"as {_show(alt)}, and they differ at the counterexample")
    held = _sides_under_second(out, ones, second, chains[0].relations, point) if len(chains) == 1 else None
    if held is True:
        return "confirmed", f"{CONFIRMED}; {note}, but the sides differ under both readings"
    return "disagree", note + ("; under the second reading the sides are equal there" if held is False else "")


def _sides_under_second(out, ones, second, relations, point):
    """For an equation between printed parts ``i`` and ``j`` (the outcome's two sides): True if
    the sides differ at the point under every second reading, False if some reading makes them
    equal, None if the relation is not one of printed parts or a reading cannot be told."""
    idx = []
    for side in (out.paper, out.derived):
        hit = [k for k, one in enumerate(ones) if side is not None and R._same(one, side)]
        if not hit:
            return None
        idx.append(hit[0])
    i, j = sorted(idx)
    if i == j or any(r != "=" for r in relations[i:j]):
        return None
    told = [R.agree_at(a, b, point) for a in second[i] for b in second[j]]
    if True in told:
        return False
    return None if None in told else True


def apply(out, latex, chains, ctx):
    """``out`` with the second reading recorded, or turned UNDECIDED when the readers disagree."""
    try:
        status, note = reread(out, latex, chains, ctx)
    except (ArithmeticError, TypeError, ValueError, AttributeError, RecursionError,
            NotImplementedError, DsmError) as exc:  # SymPy gave up on the second reading
        status, note = "unavailable", f"{type(exc).__name__} while evaluating it"
    if status == "confirmed":
        out.extra = dict(out.extra or {}, second_reading=note)
        return out
    if status == "unavailable":
        out.extra = dict(out.extra or {}, second_reading=f"second reading unavailable: {note}")
        return out
    was = str(out.verdict)
    out.verdict = UNDECIDED
    out.why = (f"{was} as read by the project, but not under the second reading: {note}"
               + (f" [as read: {out.why}]" if out.why else ""))
    out.extra = dict(out.extra or {}, second_reading=f"disagree: {note}", as_read=was,
                     **({"counterexample_as_read": out.counterexample} if out.counterexample else {}))
    out.counterexample = None
    out.corrected = None
    return out
