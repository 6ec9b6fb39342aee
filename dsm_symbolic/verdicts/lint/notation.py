"""Classes of notation that read wrongly as plain algebra, found in one math text.

:func:`rewrite` takes the math of one item (macros expanded) and returns the text the reader
should parse, or the reason the item is not checkable; :func:`operators` names an operator in
text the reader has read.  Each class either gets a reading that
is right or is named:

* siunitx: ``\\num{65 536}``, ``\\num{3.3e-1}`` become plain numbers; ``\\SI{3}{\\milli\\second}``
  and ``\\qty{...}{...}`` become numbers in the base unit when every side of the relation is one
  quantity in the same base unit (``\\SI{3}{\\milli\\second} = \\SI{0.003}{\\second}``);
  anything else with a unit is named;
* digit groups with thin spaces (``65\\,536``, ``1\\,000\\,000``) are joined into one number;
  other spaces between digits and mixed numbers (``1\\,\\frac{1}{2}``) are named;
* inverse functions (``\\cos^{-1}``, ``f^{-1}(x)``), Leibniz derivatives (``\\frac{dy}{dx}``,
  ``dy/dx``), iterates and derivatives as superscripts (``x^{(k)}``, ``f^{[2]}``,
  ``x^{\\prime}``), a ``\\times`` between two non-numbers (a cross product), difference
  operators (``\\Delta x``, ``\\Delta(x y)``, ``\\nabla``) are named.

Only regular expressions over the text are used; nothing is evaluated.
"""

from __future__ import annotations

import re

#: siunitx prefixes and their powers of ten
PREFIXES = {"quecto": -30, "ronto": -27, "yocto": -24, "zepto": -21, "atto": -18, "femto": -15,
            "pico": -12, "nano": -9, "micro": -6, "milli": -3, "centi": -2, "deci": -1,
            "deca": 1, "deka": 1, "hecto": 2, "kilo": 3, "mega": 6, "giga": 9, "tera": 12,
            "peta": 15, "exa": 18, "zetta": 21, "yotta": 24}
#: siunitx unit commands -> their symbol
UNITS = {"second": "s", "meter": "m", "metre": "m", "gram": "g", "hertz": "Hz", "volt": "V",
         "ampere": "A", "watt": "W", "newton": "N", "joule": "J", "farad": "F", "henry": "H",
         "pascal": "Pa", "radian": "rad", "kelvin": "K", "ohm": "Ohm", "coulomb": "C",
         "tesla": "T", "weber": "Wb", "siemens": "S", "mole": "mol", "candela": "cd",
         "litre": "L", "liter": "L"}
_PREFIX_LETTERS = {"q": -30, "r": -27, "y": -24, "z": -21, "a": -18, "f": -15, "p": -12, "n": -9,
                   "u": -6, "\\mu": -6, "m": -3, "c": -2, "d": -1, "h": 2, "k": 3, "M": 6,
                   "G": 9, "T": 12, "P": 15, "E": 18, "Z": 21, "Y": 24}

_GROUP = r"\{((?:[^{}]|\{[^{}]*\})*)\}"
_QTY = re.compile(r"\\(?P<cmd>SI|qty|num|si|unit|ang|SIrange|qtyrange|numrange|SIlist|qtylist|"
                  r"numlist|SIproduct|qtyproduct|numproduct|complexnum|complexqty)(?![A-Za-z])"
                  r"\s*(?P<opt>\[[^\]]*\])?\s*" + _GROUP + r"(?:\s*" + _GROUP + r")?")
_NUMBER = re.compile(r"^(?P<sign>[+-]?)(?P<int>\d*)(?:[.,](?P<frac>\d+))?"
                     r"(?:[eE](?P<exp>[+-]?\d+))?$")
_REL = r"(?:=|<|>|\\(?:le|leq|ge|geq|neq|ne|lt|gt)(?![A-Za-z]))"

_SEP = r"(?:\\[,;: ]|~|\\thinspace(?![A-Za-z])\s*)"
_DIGIT_GROUPS = re.compile(r"(?<![\d.^_])(\d{1,3})((?:" + _SEP + r"\d{3}(?!\d))+)(?![\d.]|" + _SEP + r"\d)")
_FRACTION_GROUPS = re.compile(r"(\.\d{3})((?:" + _SEP + r"\d{1,3}(?!\d))+)")
_SPACED_DIGITS = re.compile(r"\d\s*" + _SEP + r"\s*(?:\d|\.\d)")
_MIXED = re.compile(r"(?<![\^_])\d(?:\s|" + _SEP + r"|\{\})*\\[dt]?frac\s*(?:\{\s*\d+\s*\}|\d)\s*"
                    r"(?:\{\s*\d+\s*\}|\d)")
_TRIG = r"(?:sin|cos|tan|cot|sec|csc|sinh|cosh|tanh|coth|log|ln|exp)"
_INVERSE_TRIG = re.compile(r"\\" + _TRIG + r"\s*\^\s*(?:\{\s*-\s*1\s*\}|-\s*1)")
_INVERSE_CALL = re.compile(r"(?:[A-Za-z]|\\[A-Za-z]+|\})\s*\^\s*\{\s*-\s*1\s*\}\s*(?:\(|\\left\s*\()")
_D = r"(?:\\mathrm\s*\{\s*d\s*\}|\\mathrm\s*d|\\partial|\\delta|\\Delta|d)"
_LEIBNIZ = re.compile(r"\\[dt]?frac\s*\{\s*" + _D + r"(?:[\s^}\\{]|[A-Za-z(])(?:[^{}]|\{[^{}]*\})*\}\s*"
                      r"\{\s*" + _D + r"\s*(?:[A-Za-z\\(]|\^)")
_SLASH_D = re.compile(r"(?<![A-Za-z\\])d\s*[A-Za-z]\s*/\s*d\s*[A-Za-z]")
_ITERATE = re.compile(r"\^\s*(?:\{\s*(?:[(\[]|\\left|\\circ|\\prime|\\langle)|[(\[]|\\prime)|(?<=[A-Za-z}])'")
_TIMES = re.compile(r"\\times(?![A-Za-z])")
_NUM_BEFORE = re.compile(r"(?:(?<![A-Za-z_^\\{])\d+(?:\.\d+)?|\d+\s*\^\s*(?:\{\s*[-+]?\s*\d+\s*\}|\d))\s*$")
_NUM_AFTER = re.compile(r"^\s*-?\s*\d")
#: what may follow an operator letter it applies to: a name, a group, a command that opens one
_OPERAND = (r"(?:[A-Za-z(\[{]|\\left|\\(?!(?:right|cdot|times|quad|qquad|le|leq|ge|geq|ne|neq|"
            r"lt|gt|to|in|iff|implies|Rightarrow|Leftrightarrow|Longrightarrow|Longleftrightarrow|coloneqq|"
            r"equiv|approx|sim|simeq|end|label|nonumber|notag)(?![A-Za-z]))[A-Za-z])")
#: a script on the letter (``\\Delta^2``, ``\\Delta_k``): a power or an index, then the operand
_SCRIPT = r"(?:\s*[\^_]\s*(?:\{(?:[^{}]|\{[^{}]*\})*\}|\\[A-Za-z]+|[A-Za-z0-9]))*"
_DIFFERENCE = re.compile(r"\\nabla\s*(?:" + _OPERAND + r"|\^)|\\delta\s*(?:\(|\\left)")
#: ``\\Delta``, its scripts and the operand after them (if any, spaces skipped)
_DELTA = re.compile(r"\\Delta(?![A-Za-z])(?P<script>" + _SCRIPT + r")(?:\s|\\[,;:! ])*(?P<operand>"
                    + _OPERAND + r")?")
_IN_SUBSCRIPT = re.compile(r"_\s*\{?\s*$")


#: the start of a subscript, with an upright or text font command that takes its group
_SUBSCRIPT = re.compile(r"(?<!\\)_\s*(?:\\(?:mathrm|text|textrm|rm|mathit|mathsf|operatorname)(?![A-Za-z])\s*)?")
_COMMAND = re.compile(r"\\[A-Za-z]+|.", re.S)


def outside_subscripts(latex):
    """``latex`` with every subscript blanked (``\\Omega_{\\mathrm{d}}``, ``X_{0,\\mathrm{d}}``,
    ``\\tau_\\mathrm{d}``, ``x_d``): what a subscript holds is part of a name, never an operator
    such as the differential ``\\mathrm{d}``."""
    out, k = [], 0
    for m in _SUBSCRIPT.finditer(latex):
        if m.start() < k:
            continue  # inside a subscript blanked already
        out.append(latex[k:m.start()] + " ")
        k = m.end()
        if k < len(latex):
            k = _group_end(latex, k) if latex[k] == "{" else _COMMAND.match(latex, k).end()
    out.append(latex[k:])
    return "".join(out)


def _group_end(latex, k):
    """The index after the brace group opening at ``latex[k]``."""
    depth = 0
    for j in range(k, len(latex)):
        if latex[j] == "{" and latex[j - 1:j] != "\\":
            depth += 1
        elif latex[j] == "}" and latex[j - 1:j] != "\\":
            depth -= 1
            if not depth:
                return j + 1
    return len(latex)


def _deltas(latex):
    """The matches of ``\\Delta`` outside subscripts: each with its operand, or none."""
    return [m for m in _DELTA.finditer(latex) if not _IN_SUBSCRIPT.search(latex[:m.start()])]


def delta_is_a_quantity(texts):
    """Does the paper use ``\\Delta`` alone as a quantity anywhere (``half-width $\\Delta$``,
    ``A > \\Delta``, ``2\\Delta^2 < 1``): before no name it applies to?  Then ``\\Delta x``
    is a product everywhere in it, never an increment."""
    return any(m.group("operand") is None for text in texts for m in _deltas(text))


def _difference(latex, delta_quantity):
    """The text of a difference operator or an increment ``latex`` holds, or ''."""
    m = _DIFFERENCE.search(latex)
    if m:
        return m.group(0).strip()
    if delta_quantity:
        return ""
    found = next((d for d in _deltas(latex) if d.group("operand") is not None), None)
    return found.group(0).strip() if found else ""


def _number(text):
    """(mantissa LaTeX, power of ten) of a siunitx number, or None."""
    t = re.sub(r"\s|\\[,;:!]|~|\{\}|\\thinspace", "", text)
    m = _NUMBER.match(t)
    if not m or not (m.group("int") or m.group("frac")):
        return None
    mant = (m.group("sign") if m.group("sign") == "-" else "") + (m.group("int") or "0")
    if m.group("frac"):
        mant += "." + m.group("frac")
    return mant, int(m.group("exp") or 0)


#: the end of the reason a quantity's unit is not read (``dsm init`` lists the item)
UNIT_NOT_READ = "the number is not read"
#: units whose SI base unit is a multiple of them: the gram (the kilogram is the base), the litre
_BASE_POWER = {"g": -3, "L": -3}
#: siunitx units with a scale or an offset that is no power of ten: never read as plain numbers
_NOT_PLAIN = frozenset({"percent", "degree", "arcminute", "arcsecond", "minute", "hour", "day",
                        "degreeCelsius", "celsius", "electronvolt", "tonne", "bar", "decibel",
                        "bel", "neper", "hectare", "astronomicalunit", "dalton", "bohr", "hartree"})


def _unit(text):
    """(power of ten to the SI base unit, base symbol) of a unit that is one prefix and one unit,
    or of one command lint does not know (``\\rpm``: the number as printed); None for anything
    else, and for a prefix on a unit lint does not know (``\\milli\\foo``)."""
    t = text.strip()
    cmds = re.findall(r"\\([A-Za-z]+)", t)
    if cmds and not re.sub(r"\\[A-Za-z]+|\s", "", t):
        power, unit = {1: (0, cmds[0]), 2: (PREFIXES.get(cmds[0]), cmds[-1])}.get(len(cmds), (None, ""))
        if power is None or unit in _NOT_PLAIN or (len(cmds) == 2 and unit not in UNITS):
            return None
        base = UNITS.get(unit, "\\" + unit)
        return power + _BASE_POWER.get(base, 0), base
    literal = set(UNITS.values())
    t = re.sub(r"\s", "", t)
    for p in [""] + sorted(_PREFIX_LETTERS, key=len, reverse=True):
        if t.startswith(p) and t[len(p):] in literal:
            return _PREFIX_LETTERS.get(p, 0) + _BASE_POWER.get(t[len(p):], 0), t[len(p):]
    return None


def _scaled(mant, power):
    return mant if power == 0 else f"{mant} \\times 10^{{{power}}}"


def _siunitx(latex):
    """(text with numbers and quantities rewritten, problem)."""
    if not _QTY.search(latex):
        return latex, ""
    found = []
    for m in _QTY.finditer(latex):
        cmd = m.group("cmd")
        if m.group("opt"):
            return latex, f"\\{cmd} with options: lint does not read siunitx options"
        if cmd not in ("num", "SI", "qty"):
            return latex, f"\\{cmd}: units lint does not carry through a relation"
        num = _number(m.group(3))
        if num is None:
            return latex, f"\\{cmd}{{{m.group(3)}}}: a number lint does not read"
        if cmd == "num":
            found.append((m, _scaled(*num), None))
            continue
        if m.group(4) is None:
            return latex, f"\\{cmd} without a unit"
        unit = _unit(m.group(4))
        if unit is None:
            return latex, (f"the unit {m.group(4).strip()}: lint reads one prefix and one unit it knows, or "
                           f"one unit it does not know without a prefix; {UNIT_NOT_READ}")
        found.append((m, _scaled(num[0], num[1] + unit[0]), unit[1]))
    units = {u for _, _, u in found if u is not None}
    if units:
        rest = latex
        for m, _, _ in reversed(found):
            rest = rest[:m.start()] + " Q " + rest[m.end():]
        bare = re.sub(_REL + r"|\bQ\b|[\s.,;&]|\\\\|\\(?:quad|qquad)(?![A-Za-z])", "", rest)
        if len(units) > 1:
            return latex, f"quantities in different units ({', '.join(sorted(units))})"
        if bare and not (len(found) == 1 and _NAMED.fullmatch(outside_subscripts(rest))):
            return latex, ("a quantity with a unit inside an expression: lint compares only relations "
                           "between single quantities, and takes a name's value in its SI base unit")
    out = latex
    for m, text, _ in reversed(found):
        out = out[:m.start()] + " " + text + " " + out[m.end():]
    return out, ""


#: ``name = Q``: one name (accents, scripts) given one quantity
_NAMED = re.compile(r"\s*(?:\\(?:hat|tilde|bar|dot|ddot|check|vec)\s*)*\{?\s*(?:[A-Za-z]|\\[A-Za-z]+)\s*\}?\s*"
                    r"(?:\^\s*(?:\{\s*\\?[A-Za-z*]+\s*\}|\\[A-Za-z]+|[*A-Za-z]))?\s*=\s*Q\s*[.,;]?\s*")


def _digits(latex):
    """(text with thin-space digit groups joined, problem)."""
    out = _FRACTION_GROUPS.sub(lambda m: m.group(1) + re.sub(r"\D", "", m.group(2)), latex)
    out = _DIGIT_GROUPS.sub(lambda m: m.group(1) + re.sub(r"\D", "", m.group(2)), out)
    if _MIXED.search(out):
        return out, "a number before a numeric fraction (1\\,\\frac{1}{2}): a mixed number or a product?"
    if _SPACED_DIGITS.search(out):
        return out, "a space between digits that is not a group of three: one number or a product?"
    return out, ""


def _cross(latex):
    """Is there a ``\\times`` with a non-number on both sides?"""
    latex = re.sub(r"\^\s*\{(?:[^{}]|\{[^{}]*\})*\}", " X ", latex)  # R^{n \times m}
    for m in _TIMES.finditer(latex):
        before, after = latex[:m.start()], latex[m.end():]
        if not (_NUM_BEFORE.search(before) or _NUM_AFTER.match(after)):
            return True
    return False


def operators(latex, delta_quantity=False):
    """Why ``latex`` uses an operator that plain algebra misreads, or ''.

    ``\\Delta`` is a difference operator or an increment only before a name it may apply to
    (``\\Delta x``, ``\\Delta(x y)``, ``\\Delta^2 x``), and never where ``delta_quantity`` (the
    paper uses it alone, :func:`delta_is_a_quantity`); ``\\Delta^2``, ``2\\Delta``, ``N_\\Delta``
    are names."""
    if _INVERSE_TRIG.search(latex):
        return f"an inverse function ({_INVERSE_TRIG.search(latex).group(0)}), not a reciprocal"
    if _INVERSE_CALL.search(latex):
        return "f^{-1}(...) may be an inverse function, not a reciprocal"
    if _LEIBNIZ.search(latex) or _SLASH_D.search(latex):
        return "a derivative (Leibniz notation dy/dx): lint would read d as a name"
    if _ITERATE.search(latex):
        return "a superscript in parentheses, brackets or a prime (x^{(k)}, f'): an iterate, " \
               "derivative or index, not a power"
    difference = _difference(latex, delta_quantity)
    if difference:
        return f"{difference}: a difference operator or an increment, not a product"
    if _cross(latex):
        return "\\times between two non-numbers: a cross product need not commute"
    return ""


def rewrite(latex):
    """(text for the reader, problem): siunitx numbers and quantities, digit groups rewritten,
    or why they are not checkable."""
    latex, why = _siunitx(latex)
    if why:
        return latex, why
    return _digits(latex)


# ------------------------------------------------------------------ printed numbers

_SCI = re.compile(r"^\s*(?P<m>-?\s*\d+\.\d+)\s*(?:\\times|\\cdot)\s*10\s*\^\s*"
                  r"(?:\{\s*(?P<e1>[-+]?\s*\d+)\s*\}|(?P<e2>\d))\s*$")
_PLAIN = re.compile(r"^\s*-?\s*[0-9]+\.[0-9]+\s*$")
_INNER_DECIMAL = re.compile(r"(?<![\d.^_])(?<![_^]\{)(?<![_^]\{\s)\d+\.\d+")


def printed_decimal(text):
    """(mantissa, power of ten) of a side printed as a rounded decimal (``0.333``,
    ``3.33 \\times 10^{-1}``), or None."""
    if _PLAIN.match(text):
        return text.replace(" ", ""), 0
    m = _SCI.match(text)
    if m:
        e = (m.group("e1") or m.group("e2")).replace(" ", "")
        return m.group("m").replace(" ", ""), int(e)
    return None


def inner_decimal(*sides):
    """Why a printed decimal inside an expression may be rounded (``2\\pi f = 6.28 f``), or ''."""
    for side in sides:
        if printed_decimal(side) is None:
            m = _INNER_DECIMAL.search(side)
            if m:
                return (f"a decimal inside an expression ({m.group(0)}) may be rounded: "
                        "lint checks rounding only of a whole side")
    return ""
