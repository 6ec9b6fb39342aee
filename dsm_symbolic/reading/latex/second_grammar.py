"""The grammar of the second reader: SymPy's Lark LaTeX grammar, widened in one rule and cut to
what a normalised text can hold.

:mod:`~dsm_symbolic.reading.latex.second_reader` hands SymPy's grammar a normalised text: fresh
names ``Q_{a}``/``F_{a}``, digits, operators, brackets and the control words it keeps (``\\frac``,
``\\sqrt``, ``\\le`` ...); every other command stops the normalisation.  So an alternative of the
grammar that needs a control word the text never holds (``\\int``, ``\\lim``, ``\\begin``, a
Greek letter, ``\\binom``) can take part in no parse of such a text, and :func:`cut` removes it,
with every rule left without an alternative and every alternative that needs such a rule (to a
fixed point).  The parse forest of every normalised text is the same with and without the cut
(``tests/test_second_grammar.py`` compares them); the Earley parser predicts far fewer items at
each token (the cut grammar has about half the rules, and reads a chain about four times as
fast).

The widening (:data:`ADJACENT` to :data:`WIDER`): a product by juxtaposition may start with a
power, a group, ``|...|``, a root (``x^2 y``) or a function applied to a parenthesis
(``\\cos(x) y``, :data:`PARENTHESISED`), which SymPy's rule refuses.

A function's parenthesised argument is that parenthesis (:func:`argument_alternatives`).
SymPy's rules apply a function to a whole expression (``cos: FUNC_COS _expression``), so
``\\cos(x) - \\sin(x)`` is also ``cos((x) - sin(x))`` and ``\\cos(x) y`` only ``cos((x) y)``.  A
reading in which an argument that starts with ``(`` is more than that parenthesis is dropped
(the grammar cannot say "an expression that does not start with a parenthesis" without a copy
of every rule of an expression); without parentheses (``\\cos x y``) the readings are the
grammar's, as they were."""

from __future__ import annotations

import os
import re
from pathlib import Path

import sympy as sp

#: SymPy's rule for a product written by juxtaposition, and the factors it is widened to: the
#: grammar takes ``x y`` and ``2(x+1)`` but not ``x^2 y``, ``(a+b)^2 c``, ``\\sqrt{2} x`` or
#: ``|x| y``, which every paper writes (a product, as SymPy's own transformer builds it)
ADJACENT = "adjacent_expressions: (_one_letter_symbol | number) _expression_mul"
WIDER = (ADJACENT + "\n    | (superscript | group_round_parentheses | group_curly_parentheses"
         " | abs | square_root | function_applied | function_parenthesised) _expression_mul")

#: SymPy's rules that apply a function to their last child, an expression, by their terminal
#: (``sin: FUNC_SIN _expression``; ``sin_power: FUNC_SIN CARET _expression_core _expression``)
_APPLIED = {"sin": "SIN", "cos": "COS", "tan": "TAN", "csc": "CSC", "sec": "SEC", "cot": "COT",
            "sinh": "SINH", "cosh": "COSH", "tanh": "TANH", "arcsin": "ARCSIN", "arccos": "ARCCOS",
            "arctan": "ARCTAN", "arccsc": "ARCCSC", "arcsec": "ARCSEC", "arccot": "ARCCOT",
            "asinh": "ARSINH", "acosh": "ARCOSH", "atanh": "ARTANH", "exponential": "EXP", "log": "LOG"}
_POWERS = ("sin", "cos", "tan", "csc", "sec", "cot")
APPLIED = frozenset(_APPLIED) | {"log"} | {f + "_power" for f in _POWERS}

#: the same applications to a parenthesis, under the same rule names (so SymPy's transformer
#: builds them), for the widened product ``\\cos(x) y``
PARENTHESISED = "function_parenthesised: " + "\n    | ".join(
    [f"FUNC_{t} group_round_parentheses -> {r}" for r, t in _APPLIED.items()]
    + ["FUNC_LN group_round_parentheses -> log"]
    + [f"FUNC_{f.upper()} CARET _expression_core group_round_parentheses -> {f}_power" for f in _POWERS]) + "\n"

_OPTIONS = dict(parser="earley", start="latex_string", lexer="auto", ambiguity="explicit",
                propagate_positions=False, maybe_placeholders=False, keep_all_tokens=True)
_WORD = re.compile(r"\\(?:[A-Za-z]+|.)")


def grammar_dir():
    return os.path.join(os.path.dirname(sp.__file__), "parsing", "latex", "lark", "grammar/")


def parser(emitted, cut_grammar=True):
    """SymPy's Lark parser with :data:`ADJACENT` widened and, with ``cut_grammar``, the
    alternatives cut that need a control word outside ``emitted`` (the control words, with their
    backslash, that a normalised text may hold).  Another SymPy's grammar (no :data:`ADJACENT`):
    SymPy's own parser, as it is."""
    import lark

    gdir = grammar_dir()
    text = _widened_text(gdir)
    if text is None:
        from sympy.parsing.latex.lark import LarkLaTeXParser

        return LarkLaTeXParser(transform=False).parser
    if cut_grammar:
        try:
            return lark.Lark(cut(_loaded(gdir, text), emitted), source_path=gdir, **_OPTIONS)
        except Exception:  # noqa: BLE001 - another lark's grammar objects: the whole grammar
            pass
    return lark.Lark(text, source_path=gdir, **_OPTIONS)


def words_of(text):
    """The control words ``text`` holds, with their backslash (``\\frac``, ``\\le``): the
    ``emitted`` of :func:`parser` for that text alone.  A literal of the grammar that starts with
    a control word can match in ``text`` only where that word stands in it whole, or is a prefix
    of a word that does (``\\le`` of ``\\leq``), which :func:`_literal_usable` keeps; so the
    grammar cut to these words gives ``text`` the same parse forest as any wider cut, with far
    fewer rules to predict (a polynomial in fresh names: a third of the time)."""
    return frozenset(_WORD.findall(text))


class Parsers:
    """The widened grammar cut for each text to the control words it holds (:func:`words_of`:
    the same parse forest as the cut to all of ``emitted``, read faster), one parser per set of
    words; a text with a word outside ``emitted`` (the normalisation never hands one on) is read
    by the cut to ``emitted``."""

    def __init__(self, emitted):
        import lark  # noqa: F401 - a missing lark is told when the reader is first built

        self.emitted = frozenset(emitted)
        self._by_words = {}

    def parse(self, text):
        words = words_of(text)
        if not words <= self.emitted:
            words = self.emitted
        if words not in self._by_words:
            self._by_words[words] = parser(words)
        return self._by_words[words].parse(text)


_CACHE: dict = {}  # the widened grammar's text and its loaded form, once per process


def preload():
    """Load the widened grammar now (before a fork: every process then cuts from this load);
    nothing if it cannot be loaded (the reader says so when it is asked)."""
    try:
        gdir = grammar_dir()
        text = _widened_text(gdir)
        if text is not None:
            _loaded(gdir, text)
    except Exception:  # noqa: BLE001 - no lark, another grammar: told when a text is read
        pass


def _widened_text(gdir):
    if "text" not in _CACHE:
        text = Path(os.path.join(gdir, "latex.lark")).read_text(encoding="utf-8")
        _CACHE["text"] = None if ADJACENT not in text else text.replace(ADJACENT, WIDER) + "\n" + PARENTHESISED
    return _CACHE["text"]


def _loaded(gdir, text):
    """The widened grammar loaded by lark (a tenth of a second); :func:`cut` builds a new
    grammar from it and lark compiles a deep copy, so one load serves every cut."""
    if "grammar" not in _CACHE:
        from lark.load_grammar import load_grammar

        _CACHE["grammar"], _ = load_grammar(text, gdir, [], True)
    return _CACHE["grammar"]


# ------------------------------------------------------------------ the cut


_NONE = object()   # an element that can match no normalised text
_EMPTY = object()  # an optional element that can match nothing, so matches the empty string


def _literal_usable(token, emitted):
    """Can the literal ``token`` (a lark STRING or REGEXP token) match inside a normalised text?
    Only a string that starts with a control word is ever ruled out: one whose control word is
    emitted, or that is itself a prefix of an emitted word (``\\le`` of ``\\leq``), is kept."""
    if token.type != "STRING":
        return True
    body = token.value
    body = body[1:body.rindex('"')] if body.startswith('"') and '"' in body[1:] else body
    body = body.replace("\\\\", "\\")
    m = _WORD.match(body)
    if not m:
        return True
    word = m.group(0)
    return word in emitted or (body == word and any(e.startswith(word) for e in emitted))


def _prune(node, bad_terms, bad_rules, emitted):
    """``node`` (a lark grammar tree) with what cannot match removed; :data:`_NONE` if it cannot
    match at all, :data:`_EMPTY` if only its empty match is left."""
    from lark import Tree
    from lark.grammar import NonTerminal, Terminal

    if isinstance(node, Terminal):
        return _NONE if node.name in bad_terms else node
    if isinstance(node, NonTerminal):
        return _NONE if node.name in bad_rules else node
    if not isinstance(node, Tree):
        return node
    kind = node.data
    if kind == "literal":
        return node if _literal_usable(node.children[0], emitted) else _NONE
    if kind == "expansions":
        kids = [_prune(c, bad_terms, bad_rules, emitted) for c in node.children]
        kids = [k for k in kids if k is not _NONE]
        if not kids:
            return _NONE
        return Tree(kind, [Tree("expansion", []) if k is _EMPTY else k for k in kids])
    if kind == "expr":  # an atom with an operator: ?, *, +, or a ~ range
        atom = _prune(node.children[0], bad_terms, bad_rules, emitted)
        op = str(node.children[1]) if len(node.children) > 1 else ""
        if atom is _NONE or atom is _EMPTY:
            return _EMPTY if op in ("?", "*") else _NONE
        return Tree(kind, [atom] + node.children[1:])
    if kind == "maybe":
        atom = _prune(node.children[0], bad_terms, bad_rules, emitted)
        return _EMPTY if atom in (_NONE, _EMPTY) else Tree(kind, [atom])
    if kind in ("expansion", "value", "alias"):
        kids = []
        for j, c in enumerate(node.children):
            if kind == "alias" and j > 0:  # the alias's name
                kids.append(c)
                continue
            k = _prune(c, bad_terms, bad_rules, emitted)
            if k is _NONE:
                return _NONE
            if k is not _EMPTY:
                kids.append(k)
        if kind != "expansion" and not kids:
            return _EMPTY
        return Tree(kind, kids)
    return node  # a construct the cut does not know: kept as it is


def cut(grammar, emitted):
    """``grammar`` (a lark ``Grammar``) without the alternatives a normalised text cannot
    match (module docstring).  ``emitted``: the control words a normalised text may hold."""
    from lark.load_grammar import Grammar

    emitted = frozenset(emitted)
    bad_terms, bad_rules = set(), set()
    changed = True
    while changed:  # terminals built of other terminals (CMD_MATRIX_BEGIN of CMD_BEGIN ...)
        changed = False
        for name, (tree, _prio) in grammar.term_defs:
            if name not in bad_terms and tree is not None and \
                    _prune(tree, bad_terms, set(), emitted) in (_NONE, _EMPTY):
                bad_terms.add(name)
                changed = True
    rules = {name: tree for name, _params, tree, _opts in grammar.rule_defs}
    changed = True
    while changed:
        changed = False
        for name, tree in list(rules.items()):
            if name in bad_rules:
                continue
            pruned = _prune(tree, bad_terms, bad_rules, emitted)
            if pruned is _NONE or pruned is _EMPTY:
                bad_rules.add(name)
                changed = True
            else:
                rules[name] = pruned
    if "latex_string" in bad_rules:
        raise ValueError("the cut leaves no start rule")
    defs = [(name, params, rules[name], opts) for name, params, _tree, opts in grammar.rule_defs
            if name not in bad_rules]
    return Grammar(defs, grammar.term_defs, grammar.ignore)


# ------------------------------------------------------------------ a function's argument


def _first_token(node):
    from lark import Token

    while not isinstance(node, Token):
        if not node.children:
            return None
        node = node.children[0]
    return node


def argument_alternatives(node):
    """For each child of the parse tree ``node``, the parses of it a reading may take: itself,
    except for the argument (last child) of a function of :data:`APPLIED` that starts with
    ``(``: only its parses that are exactly that parenthesis (none: no reading)."""
    kids = [[c] for c in node.children]
    if str(node.data) not in APPLIED or not kids:
        return kids
    arg = node.children[-1]
    first = _first_token(arg)
    if first is None or first.type != "L_PAREN":
        return kids
    alts = arg.children if str(getattr(arg, "data", "")) == "_ambig" else [arg]
    kids[-1] = [a for a in alts if str(getattr(a, "data", "")) == "group_round_parentheses"]
    return kids
