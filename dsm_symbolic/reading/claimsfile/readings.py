"""Readings of the printed LaTeX that the reader cannot settle, and the rule that a claim is
refuted only under every plausible reading.

The reader takes a name before parentheses as a product unless the name is a function it knows
(``G``, ``N`` and the functions a claim ``define``), and a declared letter ``i`` or ``j`` as a
real symbol.  Papers write both ways: ``K(\\tau s + 1)`` is a product and ``W(j\\omega)``,
``N_1(A)``, ``\\sigma(0)`` are applications; ``j`` is an index in one paper and the imaginary unit
in the next.  A refutation under one reading says nothing about the other, so a REFUTED (or an
ERRATUM, which refutes the printed form) whose printed LaTeX holds such a construct becomes
UNDECIDED, with the construct, both readings and what settles it in the claims file.  Settled,
and left alone:

* a parenthesis whose content is a sum or difference at its top level (``k(1 + s)``: a function
  of a sum is written, but a product is what the reader takes, and a function of it would have
  to be declared), or exactly ``t`` / ``t_0`` (a signal at time t, as the reader reads it);
* a name that is a function for the reader (``G``, ``N``, without a numeric subscript or an
  accent, and every name ``define``-d by a transfer or describing function claim);
* a letter ``i``/``j`` that the file names as the imaginary unit (``[paper] imaginary_unit``), or
  a declared letter that the paper never uses as the imaginary unit (no ``j\\omega``,
  ``\\mathrm{j}``, ``s = j...``, ``j^2 = -1``).

A refutation that passes these checks is re-evaluated at its counterexample on a second,
independent reading of the printed LaTeX (:mod:`.second`).

A name the claim leaves free may be one the paper gives a value elsewhere (a display or inline
``\\nu^\\star = 1/T``): a claim refuted with it free, that holds with that value substituted, is
UNDECIDED naming the equation (:func:`with_paper_values`): declare the value in the claims file
(``[[definitions]]``, or a ``derive``) and it is decided.

Which loop a printed transfer function, HB frequency or amplitude is about is the claims file's
to say (``model``); in a drafted claim (``where = 'draft, ...'``, as ``dsm init`` writes it) it is
the draft's guess, so a drafted claim refuted for the model it names, whose printed form is
VERIFIED for another model of the same file, is UNDECIDED naming both (:func:`other_models`).

A VERIFIED is not touched (but for bars that pair two ways, ``|a|b|c|``, where either reading may
be the false one: then both verdicts become UNDECIDED): a product reading cannot verify an identity that needs the function
(the name stays a free symbol), and the imaginary reading of a real letter is caught here only
when the claim is refuted.
"""

from __future__ import annotations

import re

from ...errors import DsmError
from ...verdicts.registry import ERRATUM, REFUTED, UNDECIDED, VERIFIED
from ..latex.names import FONTS, GREEK

_GREEK = "|".join(sorted(GREEK, key=len, reverse=True))
#: an accent or a math alphabet (``\\hat``, ``\\mathcal``): part of the name it is applied to
_MARK = r"\\(?:hat|tilde|bar|dot|ddot|check|vec|widehat|widetilde|overline|" + "|".join(FONTS) + r")(?![A-Za-z])"
#: a name: a letter or Greek letter, with accents or an alphabet, sub- and superscripts and primes
_LETTER = r"(?:(?<![\\A-Za-z])[A-Za-z]|\\(?:" + _GREEK + r")(?![A-Za-z]))"
_NAME = re.compile(
    r"(?P<name>(?:\\(?:hat|tilde|bar|dot|ddot|check|vec|widehat|widetilde|overline)\s*(?:\{\s*)?)?"
    r"(?:\\(?:" + "|".join(FONTS) + r")(?![A-Za-z])\s*(?:\{\s*" + _LETTER + r"\s*\}|" + _LETTER + r")|"
    + _LETTER + r")\s*\}?"
    r"(?:\s*(?:_|\^)\s*(?:\{[^{}]*\}|\\?[A-Za-z0-9]+))*'*)"
    r"\s*(?P<open>\\(?:left|bigl|Bigl|biggl|Biggl|big|Big)\s*)?\(")
_SIZES = re.compile(r"\\(?:right|bigr|Bigr|biggr|Biggr|big|Big)\s*\)")


def _close(text, start):
    """Index just after the ``)`` matching the ``(`` that ends at ``start``, or None."""
    depth, i = 1, start
    while i < len(text):
        ch = text[i]
        if ch in "({[":
            depth += 1
        elif ch in ")}]":
            depth -= 1
            if depth == 0:
                return i
        i += 1
    return None


def _top_level(content, chars):
    depth = 0
    for k, ch in enumerate(content):
        if ch in "({[":
            depth += 1
        elif ch in ")}]":
            depth -= 1
        elif depth == 0 and ch in chars and (ch not in "+-" or content[:k].strip()):
            return True
    return False


def _base(name):
    """The reader's function test: the base letter, and whether a numeric subscript or an
    accent keeps it from being a function (``N_1``, ``\\hat G``)."""
    accent = name.lstrip().startswith("\\") and re.match(_MARK, name.lstrip())
    letter = re.search(r"(?<![\\A-Za-z])[A-Za-z]|\\[A-Za-z]+", re.sub(r"^\\[A-Za-z]+\s*\{?", "", name)
                       if accent else name)
    numeric = re.search(r"_\s*\{?\s*\d", name) is not None
    return (letter.group(0) if letter else ""), bool(accent) or numeric


def applications(latex, functions=frozenset({"G", "N"}), defined=frozenset()):
    """The constructs ``name(content)`` of ``latex`` that may be applications read as products.

    Returns a list of ``"name(content)"`` strings, in order."""
    text = _SIZES.sub(")", latex)
    found = []
    for m in _NAME.finditer(text):
        name = m.group("name").strip()
        end = _close(text, m.end())
        if end is None:
            continue
        content = text[m.end():end].strip()
        letter, decorated = _base(name)
        plain = re.sub(r"[\s{}]", "", name)
        if plain in defined or re.sub(r"\\", "", plain) in defined:
            continue
        if letter in functions and not decorated:
            continue
        if letter == "\\Gamma" or not content:
            continue
        if re.fullmatch(r"t(\s*_\s*\{?\s*0\s*\}?)?", content):
            continue
        if _top_level(content, "+-") and not _top_level(content, ","):
            continue
        found.append(f"{name}({content})")
    return found


_UNIT_USE = r"(?:(?<![\\A-Za-z]){u}\s*\\omega|\\mathrm\s*\{{\s*{u}\s*\}}|(?<![\\A-Za-z])s\s*=\s*{u}(?![A-Za-z])" \
            r"|(?<![\\A-Za-z]){u}\s*\^\s*\{{?\s*2\s*\}}?\s*=\s*-\s*1)"


def imaginary_letters(latex, paper_text, declared, unit):
    """Declared real letters ``i``/``j`` of ``latex`` that the paper uses as the imaginary unit."""
    bare = re.sub(r"[_^]\s*(\{[^{}]*\}|\\?[A-Za-z0-9]+)", " ", latex)
    bare = re.sub(r"\\(text|mathrm|operatorname|label)\s*\{[^{}]*\}", " ", bare)
    out = []
    for u in ("i", "j"):
        if u == unit or u not in declared:
            continue
        if re.search(rf"(?<![\\A-Za-z]){u}(?![A-Za-z])", bare) and re.search(_UNIT_USE.format(u=u), paper_text):
            out.append(u)
    return out


_OPERAND_END = re.compile(r"[A-Za-z0-9})\]]$")
_OPERAND_START = re.compile(r"^[A-Za-z0-9\\({]")
_SIZED_BAR = re.compile(r"\\(?:left|right|bigl|bigr|Bigl|Bigr|biggl|biggr|Biggl|Biggr)\s*(?:\||\\vert)"
                        r"|\\lvert|\\rvert")


def bar_pairings(latex):
    """Is the pairing of plain bars ``|`` in ``latex`` open to a second reading?  The reader
    closes a bar inside bars and opens one after an operand outside them, so ``|a|b|c|`` is
    ``|a| b |c|``; it may also be ``|a |b| c|``.  That needs four bars or more and one bar
    between two operands; ``\\left|..\\right|`` and ``\\lvert..\\rvert`` pair as printed."""
    text = _SIZED_BAR.sub(" ", latex).replace("\\vert", "|")
    text = re.sub(r"\\[,;:! ]", " ", text)
    pieces = [p.strip() for p in text.split("|")]
    # the reader's pairing: outside bars a bar opens; inside, a bar after an operand closes and
    # any other opens a nested pair.  A bar it closes could open a nested pair instead when the
    # piece after it is an operand (the nested contents) and two bars or more follow
    n, depth = len(pieces) - 1, 0
    for k in range(1, n + 1):
        before, after = pieces[k - 1], pieces[k]
        if depth == 0:
            depth = 1
        elif _OPERAND_END.search(before):
            if _OPERAND_START.search(after) and _OPERAND_END.search(after) and n - k >= 2:
                return True
            depth -= 1
        else:
            depth += 1
    return False


def both_ways(latex):
    """Doubts that cut both ways: a claim VERIFIED as read may be false under the other reading
    (the bars of ``|a|b|c|``), so neither verdict stands."""
    if latex and bar_pairings(latex):
        return ["the bars | of the printed text pair in more than one way (|a|b|c| is |a| b |c| "
                "or |a |b| c|); write \\lvert..\\rvert or \\left|..\\right| for the inner pair"]
    return []


_POWER = re.compile(r"^(?P<base>.*?)\s*\^\s*(?:\{\s*[1-9][0-9]*\s*\}|[1-9])\s*\($")


def _power_of_a_value(app, paper):
    """Is ``app`` (``name(content)``) a positive integer power of a name, ``T^2(...)``, that
    the paper never applies to anything (no ``T(`` anywhere in it)?  Then it is the power of a
    value times a parenthesis: a function's power applied (``f^2(x)``) needs a function the
    paper writes as one."""
    head = app[:app.index("(") + 1]
    m = _POWER.match(head)
    if m is None:
        return False
    base = m.group("base").strip()
    return not re.search(r"(?<![\\A-Za-z])" + re.escape(base) + r"\s*(?:\\left\s*|\\bigl\s*|\\Bigl\s*)?\(",
                         paper)


def _valued_parameter(N, spec, head):
    """Is the LaTeX ``head`` a symbol declared in ``[symbols]`` with an ``example`` value?"""
    valued = {N.symbols[k] for k, sy in spec.symbols.items()
              if getattr(sy, "example", None) is not None and k in N.symbols}
    if not valued:
        return False
    try:
        sym = N.expr(head, "a name before a parenthesis", check=False)
    except DsmError:
        return False
    return sym in valued


def doubts(latex, ctx):
    """One line per unsettled reading of ``latex`` (the claim's printed LaTeX), or []."""
    if not latex:
        return []
    notes = []
    N = ctx.notation
    defined = frozenset(N.functions) | N.function_names | getattr(N, "function_texts", frozenset())
    paper = getattr(ctx.doc, "clean", "") or ""
    for app in applications(latex, defined=defined):
        if _power_of_a_value(app, paper) or N.function_define_name(app[:app.index("(")]) in N.function_names:
            continue
        if _valued_parameter(N, ctx.spec, app[:app.index("(")]):
            continue  # a parameter the file gives a value is a number, never a function (T_a(\omega^\star)^2)
        notes.append(f"{app} is read as a product; it may be a function applied to its argument "
                     "(a function: define it by a transfer_function or describing_function claim with "
                     "define = \"NAME\"; a value: write the product with \\cdot)")
    notes += both_ways(latex)
    for u in imaginary_letters(latex, paper, set(ctx.notation.symbols), ctx.spec.imaginary_unit):
        notes.append(f"{u} is read as the declared real symbol {u}, and the paper uses {u} as the "
                     f"imaginary unit (set [paper] imaginary_unit = \"{u}\" if it is)")
    return notes


def guard(compiled_decide, latex_of, ctx, chains_of=None):
    """``compiled_decide`` whose REFUTED or ERRATUM becomes UNDECIDED while a reading of the
    printed LaTeX (``latex_of()``) is unsettled (see the module docstring), and, when the
    project's chains of that text are given (``chains_of()``), whose counterexample is
    re-evaluated on a second reading of it (:mod:`.second`)."""

    def decide(ctx_):
        out = compiled_decide(ctx_)
        if out.verdict is VERIFIED:
            notes = both_ways(latex_of())
        elif out.verdict is not REFUTED and out.verdict is not ERRATUM:
            return out
        else:
            notes = doubts(latex_of(), ctx)
        if not notes:
            if chains_of is not None and out.verdict is not VERIFIED:
                from .second import apply

                out = apply(out, latex_of(), chains_of(), ctx)
            return out
        was = str(out.verdict)
        out.verdict = UNDECIDED
        out.why = (f"{was} as read, but not under every reading: " + "; ".join(notes)
                   + (f" [as read: {out.why}]" if out.why else ""))
        out.extra = dict(out.extra or {}, readings=notes, as_read=was,
                         **({"counterexample_as_read": out.counterexample} if out.counterexample else {}))
        out.counterexample = None
        out.corrected = None
        return out

    return decide


#: the kinds whose claim names the loop (``model``) its printed form is about
MODEL_KINDS = ("transfer_function", "hb_frequency", "hb_amplitude")


def _undecided(out, why, **extra):
    """``out`` (REFUTED as read) made UNDECIDED with ``why``; the verdict and counterexample as
    read kept in ``extra``."""
    out.extra = dict(out.extra or {}, as_read="REFUTED", **extra,
                     **({"counterexample_as_read": out.counterexample} if out.counterexample else {}))
    out.verdict = UNDECIDED
    out.why = f"{why} [as read: {out.why}]"
    out.counterexample = None
    out.corrected = None
    return out


def drafted(c):
    """Whether claim ``c`` is as ``dsm init`` drafted it (its ``where`` says so): its model is a guess."""
    return str(c.get("where", "")).startswith("draft")


def other_models(compiled_decide, compile_for):
    """``compiled_decide`` whose REFUTED becomes UNDECIDED when the same claim compiled for
    another model of the file (``compile_for(name)``, a decide function or None) is VERIFIED."""

    def decide(ctx_):
        out = compiled_decide(ctx_)
        if out.verdict is not REFUTED:
            return out
        for name, alt in compile_for():
            try:
                other = alt(ctx_)
            except (ArithmeticError, ValueError, TypeError, NotImplementedError, KeyError):
                continue  # that loop does not have this quantity in closed form
            if other.verdict is VERIFIED:
                return _undecided(out, f"REFUTED for the model the claim names, but the printed form is model "
                                       f"{name}'s (VERIFIED there): which loop does the paper mean here? "
                                       f"(name it in model)", other_model=name)
        return out

    return decide


#: ``NAME = expression`` (or ``:=``, ``\coloneqq``), one relation, at the top level
_ASSIGN = re.compile(r"^\s*(?P<lhs>[^=<>]+?)\s*(?::=|\\coloneqq|=)\s*(?P<rhs>[^=<>]+?)\s*[,.;]?\s*$")


def _rows(ctx):
    """The LaTeX of every display row and inline math of the paper, with its line."""
    from .locate import row_pieces

    doc = ctx.doc
    out = []
    for d in doc.displays():
        for row in d.environment.rows:
            out += [(piece, d.line) for piece in row_pieces(row.replace("&", " "))]
    out += [(piece, line) for m, line, _ in doc.inline_math() for piece in row_pieces(m)]
    return out


def paper_values(ctx):
    """``{symbol: [(expression, line)]}``: the values the paper states for declared names
    (``NAME = expression`` with the name alone on the left, not in the expression)."""
    cached = getattr(ctx, "_paper_values", None)
    if cached is not None:
        return cached
    from ...errors import DsmError

    N = ctx.notation
    found = {}
    for text, line in _rows(ctx):
        m = _ASSIGN.match(text)
        if m is None or "\\\\" in text:  # a row break: not one relation
            continue
        try:
            lhs = N.expr(m["lhs"], "paper value")
            rhs = N.expr(m["rhs"], "paper value")
        except (DsmError, RecursionError, ValueError, TypeError):
            continue
        if lhs in N.symbols.values() and lhs not in rhs.free_symbols and rhs.free_symbols:
            found.setdefault(lhs, []).append((rhs, line))
    ctx._paper_values = found
    return found


def with_paper_values(compiled_decide, ctx, own_line):
    """``compiled_decide`` whose REFUTED identity (paper and derived sides expressions) becomes
    UNDECIDED when a value the paper states elsewhere (not on the claim's own line,
    ``own_line()``) for one of its free names makes it hold."""
    import sympy as sp

    def decide(ctx_):
        out = compiled_decide(ctx_)
        if out.verdict is not REFUTED:
            return out
        p, d = out.paper, out.derived
        if not (isinstance(p, sp.Expr) and isinstance(d, sp.Expr)):
            return out
        own = own_line()
        for sym, values in paper_values(ctx).items():
            if sym not in (p - d).free_symbols:
                continue
            for value, line in values:
                if line == own or _holds_with(p, d, sym, value, out.assumptions) is not True:
                    continue
                return _undecided(out, f"REFUTED with {sym} free, but it holds with {sym} = "
                                       f"{sp.sstr(value)[:60]} as the paper states at line {line}: declare "
                                       "that value in the claims file ([[definitions]])",
                                  paper_value={sym.name: str(value)})
        return out

    return decide


def example_point(ctx, symbols):
    """``({symbol: its example value}, [names without one])`` for ``symbols``."""
    from ..modelfile.grammar import exact_number

    point, missing = {}, []
    for x in sorted(symbols, key=lambda x: x.name):
        key = next((k for k, v in ctx.notation.symbols.items() if v == x), None)
        sy = ctx.spec.symbols.get(key) if key is not None else None
        if sy is None or sy.example is None:
            missing.append(x.name)
            continue
        point[x] = exact_number(sy.example, f"symbols.{key}.example")
    return point, missing


def example_values(ctx, c, given=None, relevant=None):
    """``({symbol: value}, note)``: the ``example`` of every declared symbol that nothing defines
    (no definition, ``define``, the claim ``c``'s own ``derive``), the values ``given`` (the
    claim's ``values``) in their place, and the reason's note naming the examples taken of the
    ``relevant`` symbols (all, if None)."""
    import sympy as sp

    N = ctx.notation
    given = dict(given or {})
    own = set(c.get("derive") or {})
    free = {x for k, x in N.symbols.items() if k not in own and x not in N.definitions and x not in N.derived
            and x not in N.lazy and x not in N.implicit and x not in given}
    point, _missing = example_point(ctx, free)
    shown = [(x, v) for x, v in point.items() if relevant is None or x in relevant]
    note = ("" if not shown else " at the paper's example values "
            + ", ".join(f"{x.name} = {sp.sstr(v)}" for x, v in shown))
    return {**point, **given}, note


def at_examples(out, ctx, p, d):
    r"""A REFUTED identity whose printed side is a number (``\omega_p^2 = 820 + 60\sqrt{359}``)
    against a derived side in parameters: a number is a value at some parameters, not an
    identity in them, so it is decided at the paper's example values (the ``example`` of each
    symbol the derived side holds): VERIFIED or REFUTED there exactly, with the point; UNDECIDED
    when a parameter has no example."""
    import sympy as sp

    from ...decision.exact.decide import equal

    point, missing = example_point(ctx, d.free_symbols)
    if missing:
        return _undecided(out, f"the printed side is a number, so a value at some parameters, not an identity "
                               f"in them; {', '.join(missing)} {'has' if len(missing) == 1 else 'have'} no example "
                               "value to decide it at (give example = ... in [symbols])")
    at = d.xreplace(point)
    got = equal(p, at, ())
    where = ", ".join(f"{x.name} = {sp.sstr(v)}" for x, v in point.items())
    if got.verdict is VERIFIED:
        return type(out)(VERIFIED, f"exact at the example values ({got.method})", p, at, (),
                         why=f"the printed side is a number: it equals the derived {sp.sstr(d)[:60]} at the "
                             f"paper's example values {where}")
    if got.verdict is REFUTED:
        out.derived, out.counterexample = at, {x.name: str(v) for x, v in point.items()}
        out.why = (f"the printed side is a number, and it is not the derived value at the paper's example "
                   f"values {where}: {sp.sstr(p)[:40]} != {sp.sstr(at)[:60]}")
        return out
    return _undecided(out, f"the printed side is a number; at the example values {where} its equality with "
                           f"{sp.sstr(at)[:60]} is not decided ({got.why})")


def _holds_with(p, d, sym, value, assumptions):
    """Whether ``p = d`` holds exactly once ``sym`` is ``value`` (None: not decided)."""
    from ...decision.exact.decide import equal

    try:
        return equal(p.xreplace({sym: value}), d.xreplace({sym: value}), tuple(assumptions)).verdict is VERIFIED
    except (ArithmeticError, ValueError, TypeError, NotImplementedError):
        return None


def defining_name(ch, c, ctx, own_line, assumptions=()):
    """The name a chain's first ``=`` may introduce (``V_0 = \\Omega_0 A_0 = ...``), or None.

    It is a declared symbol alone on the left of the first relation, that no later part of the
    chain holds, and that the file leaves free: no definition (``[[definitions]]``, a claim's
    ``define`` or ``derive``), no ``example``, no value in a claim's ``values``, no parameter of a
    model, not in the claim's ``assumptions``, and no value the paper states elsewhere
    (:func:`paper_values`).  Such a first relation reads as the definition of the name as well
    as a claim about a free name (see :func:`as_definition`)."""
    import sympy as sp

    from ..latex.tables import CONNECTIVES

    N = ctx.notation
    if not ch.relations or ch.relations[0] != "=" or any(r in CONNECTIVES for r in ch.relations):
        return None
    sym = ch.parts[0]
    if not isinstance(sym, sp.Symbol) or N.symbols.get(sym.name) is not sym:
        return None
    if any(sym in getattr(p, "free_symbols", ()) for p in ch.parts[1:]):
        return None
    if sym in N.definitions or sym in N.derived or sym in N.lazy or sym in N.implicit \
            or sym.name in ctx.definers or sym.name in (c.get("derive") or {}):
        return None
    spec = ctx.spec
    if getattr(spec.symbols.get(sym.name), "example", None) is not None:
        return None
    if any(sym.name in (d.get("values") or {}) for d in spec.claims if isinstance(d.get("values"), dict)):
        return None
    for pm in ctx.models.values():
        try:
            if sym in set(pm.model.parameters()):
                return None
        except (AttributeError, TypeError, ValueError):
            return None
    if any(line != own_line for _, line in paper_values(ctx).get(sym, ())):
        return None
    if any(sym in getattr(a, "free_symbols", ()) for a in assumptions):
        return None
    return sym


def as_definition(sym, value, todo, assumptions, run, verified):
    """A chain whose first step ``sym = value`` introduces ``sym``, a name the file leaves free,
    decided with that step read as the definition of ``sym`` and as a claim about a free
    ``sym``: VERIFIED if every later step holds (saying how step 1 was read: as a claim it
    cannot hold, ``sym`` varies and ``value`` does not), REFUTED only if a later step and step 1
    as written are both refuted, else UNDECIDED naming both readings.

    ``todo`` is the chain's numbered steps, ``run(todo, A)`` decides steps in order
    (``(first failure or None, outcomes)``) and ``verified(todo, done, A, why)`` builds the
    VERIFIED outcome."""
    from .compiled import brief

    name = sym.name
    head = f"{name} = {brief(value, 60)}"
    rest = todo[1:]
    later, done = run(rest, assumptions) if rest else (None, [])
    if rest and later is None:
        out = verified(rest, done, assumptions,
                       f"{'every step' if len(rest) > 1 else 'the step'} after the first holds, the first "
                       f"({head}) read as the definition of {name}, which the file leaves free (as a claim "
                       f"about a free {name} it cannot hold: {name} varies, the right side does not)")
        out.extra = dict(out.extra or {}, reading=f"step 1 defines {name}")
        return out
    failed, first = run(todo[:1], assumptions)  # step 1 as written, the name free
    if failed is None:  # it holds as written (an empty domain, say): the chain is read as written
        return later or verified(todo, first, assumptions, f"all {len(todo)} steps hold")
    as_free = f"read as a claim about a free {name}, {failed.why}"
    if not rest:
        return _both(failed, f"the chain's only step, {head}, may be the definition of {name} (which "
                             "claims nothing)", as_free, name, failed)
    if later.verdict is REFUTED and failed.verdict is REFUTED:
        later.why = (f"{later.why}, with step 1 ({head}) read as the definition of {name}; "
                     f"{as_free}")
        later.extra = dict(later.extra or {}, reading=f"step 1 defines {name}; {name} free")
        return later
    return _both(later, f"with step 1 ({head}) read as the definition of {name}, {later.why}", as_free, name,
                 failed)


def _both(out, first, second, name, as_read):
    """``out`` made UNDECIDED with the two readings of a chain's first step (``as_read``: the
    outcome with the name free, as the chain is written)."""
    out.extra = dict(out.extra or {}, readings=[first, second], as_read=str(as_read.verdict),
                     **({"counterexample_as_read": as_read.counterexample} if as_read.counterexample else {}))
    out.verdict = UNDECIDED
    out.why = (f"{first}; {second}: not decided under both readings (declare {name} in "
               "[[definitions]] if the paper defines it there, or give it a value)")
    out.counterexample = None
    out.corrected = None
    return out
