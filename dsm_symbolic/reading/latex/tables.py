"""The converter's tables: relation and connective tokens, function and delimiter tables, guards.

Shared by :mod:`.chain`, :mod:`.scan`, :mod:`.constructs` and :mod:`.convert` (which re-exports
the public names).
"""

from __future__ import annotations

import sympy as sp

#: relation tokens -> normalised relation string
RELATIONS = {
    "=": "=", "<": "<", ">": ">", "\\lt": "<", "\\gt": ">",
    "\\le": "\\le", "\\leq": "\\le", "\\ge": "\\ge", "\\geq": "\\ge",
    "\\neq": "\\neq", "\\ne": "\\neq", "\\equiv": "\\equiv", "\\in": "\\in", ":=": ":=",
    "\\triangleq": ":=", "\\coloneqq": ":=", "\\eqqcolon": "=:", "=:": "=:",
    "\\approx": "\\approx",
}
#: logical connectives -> normalised string; they split a chain like relations do
CONNECTIVES = {
    "\\Leftrightarrow": "\\Leftrightarrow", "\\iff": "\\Leftrightarrow",
    "\\Longleftrightarrow": "\\Leftrightarrow",
    "\\Rightarrow": "\\Rightarrow", "\\implies": "\\Rightarrow", "\\Longrightarrow": "\\Rightarrow",
    "\\land": "\\land", "\\wedge": "\\land", "\\lor": "\\lor", "\\vee": "\\lor",
}
SPLITTERS = {**RELATIONS, **CONNECTIVES}

_REL_BUILD = {
    "=": lambda a, b: sp.Eq(a, b, evaluate=False),
    ":=": lambda a, b: sp.Eq(a, b, evaluate=False),
    "=:": lambda a, b: sp.Eq(a, b, evaluate=False),
    "\\equiv": lambda a, b: sp.Eq(a, b, evaluate=False),
    "<": lambda a, b: sp.StrictLessThan(a, b, evaluate=False),
    ">": lambda a, b: sp.StrictGreaterThan(a, b, evaluate=False),
    "\\le": lambda a, b: sp.LessThan(a, b, evaluate=False),
    "\\ge": lambda a, b: sp.GreaterThan(a, b, evaluate=False),
    "\\neq": lambda a, b: sp.Ne(a, b, evaluate=False),
    "\\in": lambda a, b: sp.Contains(a, b, evaluate=False),
}

#: tokens that carry no mathematics
_NOISE = frozenset({"\\,", "\\;", "\\:", "\\!", "\\ ", "~", "&", "\\quad", "\\qquad",
                    "\\displaystyle", "\\textstyle", "\\nonumber", "\\notag"})

_FUNCS = {
    "\\sin": sp.sin, "\\cos": sp.cos, "\\tan": sp.tan, "\\exp": sp.exp,
    "\\log": sp.log, "\\ln": sp.log, "\\sign": sp.sign, "\\sgn": sp.sign,
    "\\Imag": lambda a: sp.im(a, evaluate=False), "\\Im": lambda a: sp.im(a, evaluate=False),
    "\\Real": lambda a: sp.re(a, evaluate=False), "\\Re": lambda a: sp.re(a, evaluate=False),
    "\\arctan": sp.atan, "\\arcsin": sp.asin, "\\arccos": sp.acos, "\\cot": sp.cot,
    "\\arg": sp.arg, "\\sat": lambda a: sp.Max(-1, sp.Min(1, a)),
}
#: functions of several arguments: ``\max(a, b)``, ``\min\{a, b\}``
_MULTI_FUNCS = {"\\min": sp.Min, "\\max": sp.Max}
#: ``\operatorname{name}`` -> the control word it reads as
OPERATOR_NAMES = {"Re": "\\Re", "Im": "\\Im", "sign": "\\sign", "sgn": "\\sgn", "sat": "\\sat",
                  "arg": "\\arg", "sin": "\\sin", "cos": "\\cos", "tan": "\\tan", "cot": "\\cot",
                  "arctan": "\\arctan", "atan": "\\arctan", "exp": "\\exp", "log": "\\log",
                  "ln": "\\ln", "min": "\\min", "max": "\\max"}
#: names that are a function only when an argument in parentheses follows (``\Gamma(5/4)``;
#: ``\Gamma`` alone stays a symbol)
_CALL_FUNCS = {"\\Gamma": sp.gamma}
_FRACS = frozenset({"\\frac", "\\dfrac", "\\tfrac"})
_OPENERS = {"{": "}", "(": ")", "[": "]", "\\left": "\\right", "\\begin": "\\end",
            "\\lbrace": "\\rbrace", "\\{": "\\}", "\\lvert": "\\rvert"}
_CLOSERS = {v: k for k, v in _OPENERS.items()}
_DELIMS = {"(": ")", "[": "]", "|": "|", "\\vert": "\\vert", "\\lvert": "\\rvert",
           "\\lbrace": "\\rbrace", "\\{": "\\}", ".": "."}
_RIGHT_DELIMS = frozenset(_DELIMS.values())
_MATRIX_ENVS = frozenset({"pmatrix", "bmatrix", "matrix"})

#: size guards for exact arithmetic on literal numbers: a power is refused before it is computed
#: if its result would exceed MAX_POWER_BITS, and no number in a result may exceed MAX_NUMBER_BITS
#: (about 2500 decimal digits, well inside what Python will still print)
MAX_POWER_BITS = 1 << 13
MAX_TOTAL_BITS = 1 << 16
MAX_NUMBER_BITS = 1 << 13
MAX_MATRIX_POWER = 16
MAX_TERMS = 1000

_TOP = sp.Symbol("dsm_latex_top")  # marker for ^\top, never leaves this module
