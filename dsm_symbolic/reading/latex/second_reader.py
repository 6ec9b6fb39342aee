"""A second, independent reading of printed LaTeX: SymPy's own LaTeX parser (its Lark grammar).

The project's reader (:mod:`dsm_symbolic.reading.latex.convert`, whose skeleton follows
latex2sympy2_extended's grammar) turns every printed relation into SymPy.  A bug of that reader
could make a true claim REFUTED on its own, so a counterexample is re-evaluated on a parse by a
grammar that shares no code with it: ``sympy.parsing.latex`` with ``backend="lark"`` (a grammar
from which a transformer builds SymPy objects; no text is evaluated as Python).

The text is normalised only so far that the second parser reads names as the project declares them:

* every declared spelling (``\\tilde\\omega``, ``k_1``, ``\\omega_{\\mathrm{p}}``, a letter in a
  math alphabet ``\\mathcal{W}``, ``\\mathbf{x}`` (``\\bm``, ``\\boldsymbol``: one bold letter); braces
  and spaces as the paper writes them) becomes a fresh identifier ``Q_{a}`` that stands for the
  declared SymPy symbol (fresh: every letter of the text is replaced so, or the text is
  refused: ``\\mathcal{W}`` is never the plain ``W``); the Laplace variable, Euler's ``e``,
  ``\\pi`` and the imaginary unit likewise;
* a function the file defines (``W``, ``G``) and ``\\Gamma``, ``\\operatorname{sign}`` become
  fresh function names; the second parser's readings that take a function for a factor, or a
  symbol for a function, are dropped;
* sizing (``\\left``, ``\\bigl`` ...), spacing, ``\\label``, ``&``, row breaks dropped; a grouping bracket a parenthesis.

SymPy's grammar is used with one rule widened: a product by juxtaposition may start with a power,
a group, ``|...|`` or a root (``x^2 y``), which the grammar refuses; and cut to the control words
a normalised text can hold (:mod:`~dsm_symbolic.reading.latex.second_grammar`).

Any other command (a paper's macro, ``\\text``, an accent outside a declared name) and any letter no
declaration spells stops the reading ("unavailable", with the reason, never a guess).

:func:`parts` reads a printed chain into its parts, each a list of readings (the second
parser's grammar is ambiguous: ``K(x + 1)`` is a product and an application; every reading is
kept, see :func:`read`).  :func:`agree_at` compares two values at a point: exactly where SymPy
evaluates to a rational, else with mpmath at 60 digits and a margin of 1e-40."""

from __future__ import annotations

import itertools
import re
import sys

import sympy as sp

#: the reader this module provides, as records name it
READER = "sympy lark"

#: relations and connectives that separate the parts of a chain (outside every group)
_RELATIONS = {"=", "<", ">"}
_REL_COMMANDS = {"le", "leq", "ge", "geq", "leqslant", "geqslant", "ne", "neq", "equiv",
                 "coloneqq", "land", "lor", "wedge", "vee", "Rightarrow", "Leftrightarrow",
                 "iff", "implies", "Longrightarrow", "Longleftrightarrow"}
#: commands handed to the second parser as they are: it reads them as the project does
_KEEP = {"frac", "dfrac", "tfrac", "sqrt", "cdot", "times", "exp", "ln", "log", "sin", "cos",
         "tan", "sinh", "cosh", "tanh", "arctan", "arcsin", "arccos", "cot", "sec", "csc"}
#: dropped with nothing left: sizing and spacing
_DROP = {"left", "right", "bigl", "bigr", "Bigl", "Bigr", "biggl", "biggr", "Biggl", "Biggr",
         "big", "Big", "bigg", "Bigg", "middle", "displaystyle", "textstyle", "quad", "qquad",
         ",", ";", ":", "!", " ", "nonumber", "notag"}
#: dropped with their braced argument
_DROP_ARG = {"label", "tag"}
_FONTS = {"mathrm", "text", "textrm", "mathit", "rm", "operatorname"}
#: delimiters in the spelling the second parser knows: a brace group is a parenthesis
_DELIMS = {"\\{": "(", "\\}": ")", "\\lbrace": "(", "\\rbrace": ")", "\\lvert": "|",
           "\\rvert": "|", "\\vert": "|"}
_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|\s+|.", re.S)
#: the spellings of the sign function the project reads (``\\mathrm{sgn}`` applied as ``\\sgn``)
SIGN_SPELLINGS = ("\\sign", "\\sgn", "\\operatorname{sign}", "\\operatorname{sgn}", "\\mathrm{sign}",
                  "\\mathrm{sgn}")
MAX_READINGS = 16
#: the longest normalised side handed to the second parser (its Earley parse takes about 4 s
#: per 1000 characters)
MAX_CHARS = 1500


class Unavailable(Exception):
    """The second reader cannot read the text (the message says why)."""


# ------------------------------------------------------------------ tokens and spellings


#: the bold commands print a letter alike (the project reads them as one name): a spelling in
#: one matches the text in another
_BOLD = {"\\mathbf": "\\boldsymbol", "\\bm": "\\boldsymbol"}


def _tokens(text):
    return [_BOLD.get(t, t) for t in _TOKEN.findall(text)]


def _significant(toks):
    return [t for t in toks if not t.isspace()]


def _spelling_tokens(spelling):
    """The tokens of a spelling that a match compares: no braces, no font command in a
    subscript (``\\omega_{\\mathrm{p}}`` and ``\\omega_p`` are one spelling)."""
    out, sub = [], False
    for t in _significant(_tokens(spelling)):
        if t in "{}" or (sub and t[1:] in _FONTS):
            continue
        sub = sub or t == "_"
        out.append(t)
    return out


def _match(toks, i, want):
    """Index just after a match of the spelling tokens ``want`` at ``toks[i]``, or None.

    Braces and spaces between the tokens are skipped and must balance; font commands inside a
    subscript (``\\omega_{\\mathrm{p}}`` for ``\\omega_p``) are skipped with their braces.  A
    match followed by a subscript or a prime is a longer name and does not count."""
    depth, j, k, sub = 0, i, 0, False
    n = len(toks)
    while k < len(want):
        while j < n and (toks[j].isspace() or toks[j] in "{}" or
                         (sub and toks[j][1:] in _FONTS and toks[j] != want[k])):
            if toks[j] == "{":
                depth += 1
            elif toks[j] == "}":
                depth -= 1
                if depth < 0:
                    return None
            j += 1
        if j >= n or toks[j] != want[k]:
            return None
        sub = sub or want[k] == "_"
        j += 1
        k += 1
    while depth > 0:
        while j < n and toks[j].isspace():
            j += 1
        if j < n and toks[j] == "}":
            depth -= 1
            j += 1
        else:
            return None
    if depth:
        return None
    m = j
    while m < n and toks[m].isspace():
        m += 1
    if m < n and toks[m] in ("_", "'"):
        return None
    return j


def spelling_table(pairs):
    """``{spelling: object}`` from ``(spelling, object)`` pairs, the first pair of a spelling
    kept; a spelling given for two different objects is left out (the text cannot say which,
    and a part that holds it is not read)."""
    out, clash = {}, set()
    for tex, obj in pairs:
        if not tex or tex in clash:
            continue
        if tex in out and out[tex] != obj:
            clash.add(tex)
            del out[tex]
            continue
        out.setdefault(tex, obj)
    return out


def _ident(k, base="Q"):
    letters = ""
    k += 1
    while k:
        k, r = divmod(k - 1, 26)
        letters = chr(97 + r) + letters
    return f"{base}_{{{letters}}}"


def normalise(latex, spellings, functions=None):
    """The text the second parser reads, and what its fresh names stand for.

    ``spellings``: LaTeX spelling -> SymPy object (a declared symbol, ``pi``, ``E``, ``I``);
    ``functions``: spelling -> what an application of it is (a callable of the arguments).
    Returns ``(text, names, calls)``: ``names`` maps each fresh symbol name to its object,
    ``calls`` each fresh function name to its callable.  Raises :class:`Unavailable` on a
    command or a letter the normalisation does not know."""
    toks = _tokens(latex)
    entries = _entries(spellings, functions or {})
    names, calls, ids = {}, {}, {}
    out, brackets = [], []
    i, n = 0, len(toks)
    while i < n:
        hit = _spelled(toks, i, entries)
        if hit is not None:
            end, obj, is_fn = hit
            key = (id(obj), is_fn)
            if key not in ids:
                ids[key] = _ident(len(ids), "F" if is_fn else "Q")
                (calls if is_fn else names)[ids[key].replace("{", "").replace("}", "")] = obj
            out.append(f" {ids[key]} ")
            i = end
            continue
        text, i = _unspelled(toks, i, out, brackets)
        out.append(text)
    text = "".join(out)
    if re.search(r"\d\s+\.?\d", text):  # 65\,536: a digit group or a product, as one reads it
        raise Unavailable("digits separated by a space (a digit group or a product)")
    return text, names, calls


def _entries(spellings, functions):
    """(spelling tokens, object, is a function) for every spelling, the longest first."""
    entries = [(_spelling_tokens(tex), obj, False) for tex, obj in spellings.items()]
    entries += [(_spelling_tokens(tex), fn, True) for tex, fn in functions.items()]
    entries = [e for e in entries if e[0]]
    entries.sort(key=lambda e: -len(e[0]))
    return entries


def _spelled(toks, i, entries):
    """The longest spelling that starts at token i: (end index, object, is a function) or None."""
    for want, obj, is_fn in entries:
        if want[0] != toks[i]:
            continue
        end = _match(toks, i, want)
        if end is not None:
            return end, obj, is_fn
    return None


def _unspelled(toks, i, out, brackets):
    """The text for token i that is no spelling (``out``: the text so far; ``brackets``: for each
    open ``[``, is it a root index?): (text, next index)."""
    t = toks[i]
    if t == "[":  # a bracket groups as a parenthesis does, but after \sqrt it is the index
        prev = "".join(out).rstrip()
        index = prev.endswith("\\sqrt") or prev.endswith("\\sqrt ")
        brackets.append(index)
        return ("[" if index else "("), i + 1
    if t == "]":
        if not brackets:
            raise Unavailable("a ] without its [")
        return ("]" if brackets.pop() else ")"), i + 1
    if t in "&~":  # an alignment point, a tie
        return " ", i + 1
    if t.isspace() or t in "{}()|+-*/^_=<>.,:0123456789!":
        return t, i + 1
    if t in _DELIMS:
        return f" {_DELIMS[t]} ", i + 1
    if t.startswith("\\"):
        return _command(toks, i)
    raise Unavailable(f"{t!r} is not spelled by a declaration")


def _command(toks, i):
    """The text for the control word at token i: (text, next index)."""
    t, n = toks[i], len(toks)
    cmd = t[1:]
    if cmd in _DROP or t == "\\\\":
        if cmd in ("left", "right") and i + 1 < n and toks[i + 1] == ".":
            i += 1
        return " ", i + 1
    if cmd in _DROP_ARG:
        j = i + 1
        while j < n and toks[j].isspace():
            j += 1
        if j < n and toks[j] == "{":
            depth = 0
            while j < n:
                depth += {"{": 1, "}": -1}.get(toks[j], 0)
                j += 1
                if depth == 0:
                    break
        return "", j
    if cmd in _KEEP or cmd in _REL_COMMANDS:
        return t + " ", i + 1
    raise Unavailable(f"{t} is a command the second reader does not take as the project does")


# ------------------------------------------------------------------ splitting into parts


def split_parts(text):
    """The parts of a normalised chain between its top-level relations and connectives."""
    toks = _tokens(text)
    parts, cur, depth = [], [], 0
    i = 0
    while i < len(toks):
        t = toks[i]
        if t in "{([":
            depth += 1
        elif t in "})]":
            depth -= 1
        rel = depth == 0 and (t in _RELATIONS or (t.startswith("\\") and t[1:] in _REL_COMMANDS))
        if depth == 0 and t == ":" and i + 1 < len(toks) and toks[i + 1] == "=":
            rel, i = True, i + 1
        if rel:
            parts.append("".join(cur))
            cur = []
        elif depth == 0 and t in ".," and not "".join(toks[i + 1:]).strip():
            pass  # the sentence's full stop or comma after the display
        else:
            cur.append(t)
        i += 1
    parts.append("".join(cur))
    return [p.strip() for p in parts]


def split_equations(text):
    """The pieces of a normalised row between its top-level commas (``a = b , \\qquad c = d``),
    a comma that ends the row dropped."""
    pieces, cur, depth = [], [], 0
    for t in _tokens(text):
        depth += 1 if t in "{([" else -1 if t in "})]" else 0
        if depth == 0 and t == ",":
            pieces.append("".join(cur))
            cur = []
        else:
            cur.append(t)
    pieces.append("".join(cur))
    while pieces and not pieces[-1].strip(" ."):
        pieces.pop()
    return pieces


# ------------------------------------------------------------------ parsing


_PARSER = []


def _sympy_transformer():
    """SymPy's ``TransformToSymPyExpr`` (``sympy/parsing/latex/lark/transformer.py``).

    Importing it through its package builds SymPy's own Lark parser (``latex_parser`` makes one
    when it is imported: 0.15 s), which is never used: the reader builds the widened grammar
    (:class:`~.second_grammar.Parsers`).  So unless that package is loaded already, the module is executed from
    its file under a private name, the same code; the one module it imports from its package,
    ``errors`` (an exception class), is loaded from its file for the while and then removed
    from ``sys.modules`` again, so that a later import of ``sympy.parsing.latex`` is as usual.
    Any failure: the package's own import."""
    import os

    if "sympy.parsing.latex.lark" not in sys.modules and "sympy.parsing.latex.errors" not in sys.modules:
        base = os.path.join(os.path.dirname(sp.__file__), "parsing", "latex")
        try:
            errors = _exec_file("sympy.parsing.latex.errors", os.path.join(base, "errors.py"))
            sys.modules["sympy.parsing.latex.errors"] = errors
            try:
                mod = _exec_file("dsm_symbolic._sympy_lark_transformer",
                                 os.path.join(base, "lark", "transformer.py"))
            finally:
                del sys.modules["sympy.parsing.latex.errors"]
            return mod.TransformToSymPyExpr
        except Exception:  # noqa: BLE001 - another SymPy's layout: its package's import below
            pass
    from sympy.parsing.latex.lark.transformer import TransformToSymPyExpr

    return TransformToSymPyExpr


def _exec_file(name, path):
    import importlib.util

    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _parser():
    if not _PARSER:
        try:
            TransformToSymPyExpr = _sympy_transformer()
        except ImportError as exc:  # pragma: no cover - lark is a dependency
            raise Unavailable(f"SymPy's Lark LaTeX parser cannot be loaded ({exc})") from None

        class _Exact(TransformToSymPyExpr):
            """Decimals as exact rationals, as the project reads them."""

            def number(self, tokens):
                if tokens[0].type == "CMD_IMAGINARY_UNIT":
                    return sp.I
                return sp.Rational(str(tokens[0]))

            def adjacent_expressions(self, tokens):
                """SymPy's rule, without loading ``sympy.physics.quantum`` (a third of a
                second) to ask whether a ket stands before a bra: none exists unless that
                module is loaded."""
                if "sympy.physics.quantum" in sys.modules:
                    return super().adjacent_expressions(tokens)
                if tokens[0] == sp.Symbol("d"):
                    return tokens[0], tokens[1]
                if isinstance(tokens[0], tuple):
                    return sp.Derivative(tokens[1], tokens[0][1])
                return sp.Mul(tokens[0], tokens[1])

        try:
            from .second_grammar import Parsers

            parser = Parsers(EMITTED)
        except Exception as exc:  # noqa: BLE001 - no lark installed, or another grammar
            raise Unavailable(f"SymPy's Lark LaTeX parser cannot be built ({exc})") from None
        _PARSER.append((parser, _Exact()))
    return _PARSER[0]


#: the control words a normalised text may hold (what :func:`_command` hands on)
EMITTED = frozenset("\\" + c for c in _KEEP | _REL_COMMANDS)


def _misapplied(v, calls):
    """A value that takes a fresh function name for a factor or a symbol for a function."""
    if not isinstance(v, sp.Basic):
        return False
    if any(_plain(x.name) in calls for x in v.free_symbols):
        return True
    return any(_plain(a.func.__name__) not in calls for a in v.atoms(sp.core.function.AppliedUndef))


def _values(node, tr, memo, calls):
    """Every distinct SymPy value of a Lark parse tree with explicit ambiguities, without the
    readings that misapply a name (pruned where they arise: ``F(x)/F(y)`` read as products
    would cancel the function away)."""
    from lark import Token, Tree

    from .second_grammar import argument_alternatives

    key = id(node)
    if key in memo:
        return memo[key]
    if isinstance(node, Token):
        f = getattr(tr, node.type, None)
        out = [f(node) if f is not None else node]
    elif node.data == "_ambig":
        out = []
        for child in node.children:
            for v in _values(child, tr, memo, calls):
                if not any(_same(v, w) for w in out):
                    out.append(v)
    else:
        # a function's parenthesised argument is that parenthesis (second_grammar)
        kids = [[v for a in alts for v in _values(a, tr, memo, calls)] for alts in argument_alternatives(node)]
        total = 1
        for k in kids:
            total *= len(k)
        if total > 64:
            raise Unavailable("the text has too many readings for the second parser")
        f = getattr(tr, str(node.data), None)
        out = []
        for combo in itertools.product(*kids):
            try:
                v = f(list(combo)) if f is not None else Tree(node.data, list(combo))
            except Exception:  # noqa: BLE001 - a reading the transformer cannot build
                continue
            if _misapplied(v, calls):
                continue
            if not any(_same(v, w) for w in out):
                out.append(v)
    if len(out) > MAX_READINGS:
        raise Unavailable("the text has too many readings for the second parser")
    memo[key] = out
    return out


def _same(a, b):
    try:
        return type(a) is type(b) and bool(a == b)
    except Exception:  # noqa: BLE001
        return False


_TREES: dict = {}  # per parser, each part's forest (read-only) or refusal: claims repeat a side


def _parse(text):
    parser, tr = _parser()
    trees = _TREES.setdefault(parser, {})
    if text not in trees:
        try:
            trees[text] = parser.parse(text)
        except Exception as exc:  # noqa: BLE001 - lark's errors name a position in the text
            trees[text] = Unavailable(f"the second parser does not read {text.strip()!r} ({type(exc).__name__})")
    if isinstance(got := trees[text], Unavailable):
        raise Unavailable(str(got))
    return got, tr


def read(text, names, calls):
    """Every reading of one normalised part: a list of SymPy expressions in the declared
    symbols (fresh names replaced).  Raises :class:`Unavailable`."""
    from lark import Tree

    if not text.strip():
        raise Unavailable("an empty side")
    if len(text) > MAX_CHARS:  # the Earley parser's time grows fast with the length
        raise Unavailable(f"a side longer than {MAX_CHARS} characters")
    tree, tr = _parse(text)
    out = []
    for v in _values(tree, tr, {}, calls):
        if isinstance(v, Tree) or not isinstance(v, sp.Basic):
            continue
        if isinstance(v, (sp.core.relational.Relational, sp.logic.boolalg.BooleanFunction,
                          sp.logic.boolalg.BooleanAtom)):
            continue
        e = _substitute(v, names, calls)
        if e is not None and not any(_same(e, w) for w in out):
            out.append(e)
    if not out:
        raise Unavailable(f"no reading of {text.strip()!r} applies the functions as declared")
    return out


def _substitute(e, names, calls):
    """``e`` with the fresh names replaced; None for a reading that takes a declared symbol
    for a function or a function for a factor, or that holds a name nobody declared."""
    undef = sp.core.function.AppliedUndef
    if any(_plain(a.func.__name__) not in calls for a in e.atoms(undef)):
        return None
    syms = {}
    for x in e.free_symbols:
        name = _plain(x.name)
        if name in calls or name not in names:
            return None
        syms[x] = names[name]
    e = e.xreplace(syms)
    changed = True
    while changed:
        changed = False
        for a in e.atoms(undef):
            name = _plain(a.func.__name__)
            if name in calls:
                e = e.xreplace({a: calls[name](*a.args)})
                changed = True
                break
    return e


def _plain(name):
    return name.replace("{", "").replace("}", "")


# ------------------------------------------------------------------ evaluation


def value_at(e, point):
    """``e`` at ``point`` (name -> exact rational string); None when a symbol is not fixed."""
    free = getattr(e, "free_symbols", set())
    vals = {}
    for x in free:
        if x.name not in point:
            return None
        vals[x] = sp.Rational(point[x.name])
    return e.xreplace(vals) if vals else e


def compare(ones, seconds, point):
    """``(differ, unknown)``: each ``(k, alt)`` where a second reading ``alt`` of part ``k``
    differs from the project's ``ones[k]`` at ``point``, and the parts ``k`` where one cannot
    be told (:func:`agree_at`)."""
    differ, unknown = [], []
    for k, (one, alts) in enumerate(zip(ones, seconds)):
        for alt in alts:
            same = agree_at(one, alt, point)
            if same is False:
                differ.append((k, alt))
            elif same is None:
                unknown.append(k)
    return differ, unknown


def agree_at(a, b, point):
    """``True`` if ``a`` and ``b`` are the same value at ``point`` (or the same expression),
    ``False`` if they differ there (exactly, or by more than 1e-40 of the value at 60 digits),
    ``None`` if it cannot be told (a symbol the point does not fix, a value that is not finite,
    a difference within the margin that SymPy does not show to be 0)."""
    if _same(a, b) or a - b == 0:
        return True
    va, vb = value_at(a, point), value_at(b, point)
    if va is None or vb is None:
        return None
    diff = va - vb
    if diff.is_Rational or (diff.is_number and (sp.re(diff).is_Rational and sp.im(diff).is_Rational)):
        return bool(diff == 0)
    try:
        num = sp.N(diff, 60)
        scale = sp.N(abs(va), 60) if va.is_number else 1
    except Exception:  # noqa: BLE001
        return None
    if not num.is_number or num.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        return None
    size = abs(complex(num))
    ref = max(1.0, abs(complex(scale))) if scale.is_number and not scale.has(sp.zoo, sp.nan) else 1.0
    if size > 1e-40 * ref:
        return False
    try:  # zero to 60 digits: the same value only if SymPy shows it exactly
        if sp.count_ops(diff) <= 400 and sp.simplify(sp.expand(diff)) == 0:
            return True
    except Exception:  # noqa: BLE001
        pass
    return None
