"""Printed numbers: what a number in a paper states, to its printed digits.

A printed number stands for an interval: ``0.0064`` for ``0.0064 +- 0.00005``, ``6.31\\cdot10^{-4}``
(or ``6.31\\times 10^{-4}``, ``6.31e-4``, ``\\num{6.31e-4}``) for ``6.31e-4 +- 0.005e-4``: three
significant digits, whatever the exponent.  A percentage ``12\\%`` is ``0.12 +- 0.005`` and a
quantity with an SI prefix ``\\SI{3}{\\milli\\second}`` is ``3e-3 +- 0.5e-3`` (in seconds).

:func:`read_printed` turns the text of a table cell (or of a number inside math) into its
*canonical text* ``<mantissa>e<exponent>`` (``"6.31e-4"``, ``"12e-2"``, ``"3e-3"``; a plain
decimal stays as printed), a ``str`` that ``fractions.Fraction`` reads exactly and whose
:func:`half_unit` is half a unit of the last printed digit.  Nothing here evaluates text: the
digits are matched by regular expressions and built with ``int``.
"""

from __future__ import annotations

import re
from fractions import Fraction

from ...errors import ParseError

#: SI prefixes of siunitx -> power of ten
SI_PREFIXES = {"yocto": -24, "zepto": -21, "atto": -18, "femto": -15, "pico": -12, "nano": -9,
               "micro": -6, "milli": -3, "centi": -2, "deci": -1, "deca": 1, "deka": 1,
               "hecto": 2, "kilo": 3, "mega": 6, "giga": 9, "tera": 12}
#: siunitx unit words a cell may carry; the value is read in the unit without its prefix
SI_UNITS = frozenset({"second", "s", "radian", "rad", "per", "metre", "meter", "m", "volt", "V",
                      "ampere", "A", "newton", "N", "square", "squared", "cubed", "one"})
#: unit words refused, with what to do instead
SI_REFUSED = {"hertz": "Hz counts cycles per second, the loop's frequencies are in rad/s: "
                       "use quantity = \"exact\" with the frequency over 2\\pi",
              "Hz": "Hz counts cycles per second, the loop's frequencies are in rad/s: "
                    "use quantity = \"exact\" with the frequency over 2\\pi",
              "degree": "an angle in degrees: use quantity = \"exact\" with the angle in degrees",
              "percent": None}

_MANTISSA = r"(?P<sign>[-+]?)\s*(?P<int>[0-9]+)(?:(?:\.|\{,\})(?P<frac>[0-9]+))?"
_EXPONENT = (r"(?:\s*(?:[eE]\s*(?P<e1>[-+]?[0-9]+)"
             r"|(?:\\cdot|\\times)\s*10\s*\^\s*(?:\{\s*(?P<e2>[-+]?\s*[0-9]+)\s*\}|(?P<e3>[0-9]))))?")
_NUMBER = re.compile(r"^\s*" + _MANTISSA + _EXPONENT + r"\s*(?P<pct>\\%)?\s*$")
_MACRO = re.compile(r"^\s*\\(?P<cmd>num|SI|qty)\s*\{(?P<num>[^{}]*(?:\{[^{}]*\}[^{}]*)*)\}"
                    r"(?:\s*\{(?P<unit>[^{}]*)\})?\s*$")
_UNIT_WORD = re.compile(r"\\([A-Za-z]+)|([A-Za-z]+)|(\S)")
#: the space a paper may set between a number and its percent sign (``5\,\%``, ``5~\%``)
PERCENT_GAP = r"(?:\s|~|\\[,;:! ]|\\thinspace(?![A-Za-z]))"
#: a number as it may stand inside math, for finding the printed digits of a value
#: (a full stop ends a number when no digit or letter follows it: ``the amplitude is 0.012.``),
#: with its percent sign, also after a space (``5\,\%``, ``5~\%``): a percentage is never its bare number
NUMBER_IN_TEXT = re.compile(r"(?<![\w.])(?:\\num\s*\{[^{}]*\}(?:" + PERCENT_GAP + r"*\\%)?|\\(?:SI|qty)\s*\{[^{}]*\}\s*\{[^{}]*\}|" + r"[-+]?[0-9]+(?:(?:\.|\{,\})[0-9]+)?"
                            r"(?:\s*(?:[eE][-+]?[0-9]+(?!\w|\.\w)|(?:\\cdot|\\times)\s*10\s*\^\s*"
                            r"(?:\{\s*[-+]?\s*[0-9]+\s*\}|[0-9])))?(?:" + PERCENT_GAP + r"*\\%)?)(?!\w|\.\w)")


#: that space before ``\%``: typesetting, dropped where a number is read
PERCENT_SPACE = re.compile(PERCENT_GAP + r"+(?=\\%)")


class PrintedNumber(str):
    """The canonical text of a printed number (a ``str``), with what was printed."""

    printed: str

    def __new__(cls, canonical, printed=None):
        obj = super().__new__(cls, canonical)
        obj.printed = canonical if printed is None else printed
        return obj

    def __reduce__(self):  # results cross process boundaries (``--workers``)
        return (PrintedNumber, (str(self), self.printed))


def read_printed(cell: str, *, source=None, label=None) -> PrintedNumber:
    """The printed number of a table cell or a number in math (see the module's docstring).

    Raises
    ------
    ParseError
        Naming the cell and what to print instead, if it is no number of these forms.
    """
    if not isinstance(cell, str):
        raise ParseError(f"table cell {cell!r} is not text", file=source, label=label)
    text = PERCENT_SPACE.sub("", cell.strip())
    if text.startswith("$") and text.endswith("$") and len(text) > 1:
        text = text[1:-1].strip()
    scale = 0
    m = _MACRO.match(text)
    if m is None and text.endswith("\\%"):  # \num{5}\%: a percentage
        m = _MACRO.match(text[:-2])
        if m is not None and m.group("cmd") == "num" and m.group("unit") is None:
            scale = -2
        else:
            m = None
    if m is not None:
        if m.group("unit") is not None and m.group("cmd") == "num":
            raise _refuse(cell, "\\num takes one argument", source, label)
        if m.group("unit") is None and m.group("cmd") != "num":
            raise _refuse(cell, f"\\{m.group('cmd')} needs {{number}}{{unit}}", source, label)
        if m.group("unit") is not None:
            scale = _unit_scale(m.group("unit"), cell, source, label)
        text = m.group("num").strip()
    n = _NUMBER.match(text)
    if n is None:
        raise _refuse(cell, "write a decimal such as 0.0064, 6.31\\cdot10^{-4}, 6.31e-4, "
                            "\\num{6.31e-4}, 12\\% or \\SI{3}{\\milli\\second}", source, label)
    exp = n.group("e1") or n.group("e2") or n.group("e3")
    exp = int(exp.replace(" ", "")) if exp is not None else 0
    exp += scale - (2 if n.group("pct") else 0)
    if abs(exp) > 400:
        raise _refuse(cell, f"exponent {exp} is out of range", source, label)
    mant = ("-" if n.group("sign") == "-" else "") + n.group("int") + \
        ("." + n.group("frac") if n.group("frac") else "")
    canonical = mant if exp == 0 else f"{mant}e{exp}"
    return PrintedNumber(canonical, cell.strip())


def _refuse(cell, why, source, label):
    return ParseError(f"table cell {str(cell).strip()[:60]!r} is not a printed number ({why})",
                      file=source, label=label)


def _unit_scale(unit, cell, source, label):
    """The power of ten of a siunitx unit's prefixes (``\\milli\\second``: -3)."""
    scale = 0
    for m in _UNIT_WORD.finditer(unit):
        word = m.group(1) or m.group(2)
        if word is None:
            if m.group(3) in ".~/^0123456789-":
                continue
            raise _refuse(cell, f"unit {unit!r}: {m.group(3)!r} is no unit", source, label)
        if word in SI_PREFIXES:
            scale += SI_PREFIXES[word]
        elif word == "percent":
            scale -= 2
        elif word in SI_REFUSED:
            raise _refuse(cell, f"unit \\{word}: {SI_REFUSED[word]}", source, label)
        elif word not in SI_UNITS:
            raise _refuse(cell, f"unit {unit!r}: {word} is no unit the checker reads; print the "
                                "number in SI units (\\num{...})", source, label)
    return scale


def decimal_places(text) -> int:
    """Decimals of the printed number's resolution: ``0.0064`` 4, ``6.31e-4`` 6, ``6.31e4`` -2."""
    t = str(text).strip()
    mant, _, exp = t.lower().partition("e")
    d = len(mant.split(".")[1]) if "." in mant else 0
    return d - (int(exp) if exp else 0)


def half_unit(text) -> Fraction:
    """Half a unit of the last printed digit of a canonical printed number."""
    return Fraction(5) / Fraction(10) ** (decimal_places(text) + 1)


def accepted(text) -> tuple[Fraction, Fraction]:
    """``(value, half)``: the printed number stands for ``[value - half, value + half]``."""
    return Fraction(str(text).strip()), half_unit(text)


def printed_numbers(latex: str):
    """Every printed number in a LaTeX text, as :class:`PrintedNumber` (in order)."""
    out = []
    for m in NUMBER_IN_TEXT.finditer(latex):
        try:
            out.append(read_printed(m.group()))
        except ParseError:
            continue
    return out
