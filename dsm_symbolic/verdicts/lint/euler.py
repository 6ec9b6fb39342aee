"""The letter ``e``: Euler's number or a name of the paper.

``dsm check`` reads ``e`` (and ``\\mathrm{e}``) as Euler's number unless the claims file declares
it a symbol.  Lint has no declarations, so it reads the paper's own use, the same rule:

* ``e`` is Euler's number throughout a paper that uses it only as the base of a power with a
  name in its exponent (``e^{-\\theta s}``, ``\\mathrm{e}^{-\\mathrm{j}\\Omega\\tau}``);
* it is a name wherever the paper uses it otherwise anywhere (``e = r - y``, ``e(t)``,
  ``\\dot e``, ``|e|``, ``k e``, ``e^2``, ``e > 0``: a tracking error, say), except in a step
  where every ``e`` is the base of a power whose exponent holds the paper's imaginary unit
  (``|e^{-\\mathrm{j}\\Omega\\tau_d}| = 1``): no signal is raised to an imaginary power, so there
  it is Euler's number too.

Letters inside subscripts (``\\omega_e``), text and upright words (``u_{\\mathrm{eq}}``,
``\\text{error}``) and command names (``\\beta``) are not the letter ``e``.  Only regular
expressions over the text are used; nothing is evaluated.
"""

from __future__ import annotations

import re

#: what holds no letter ``e`` of the math: word arguments (``\\mathrm{eq}``, ``\\text{...}``,
#: ``\\label{...}``, but not ``\\mathrm{e}`` itself), subscripts, command names
_NOT_NAMES = re.compile(
    r"\\(?:text|textrm|textit|mathrm|operatorname|rm|mathit|mathsf|label|ref|eqref|begin|end)\s*"
    r"\{(?!\s*e\s*\})[^{}]*\}"
    r"|(?<!\\)_\s*(?:\{(?:[^{}]|\{[^{}]*\})*\}|\\[A-Za-z]+|.)"
    r"|\\(?!mathrm\s*\{\s*e\s*\})[A-Za-z]+")
#: the letter ``e``, italic or upright
_E = re.compile(r"\\mathrm\s*\{\s*e\s*\}|e")
#: a power after it: its exponent, braced, a command or one character
_POWER = re.compile(r"\s*\^\s*(\{(?:[^{}]|\{(?:[^{}]|\{[^{}]*\})*\})*\}|\\[A-Za-z]+|[^\s{])")


def _uses(text):
    """The exponents of the letter ``e`` in ``text``, in order: the exponent's text where it is
    the base of a power, else None."""
    mask = _NOT_NAMES.sub(lambda m: " " * len(m.group(0)), text)
    out = []
    for m in _E.finditer(mask):
        p = _POWER.match(text, m.end())
        out.append(p.group(1) if p else None)
    return out


def _named_exponent(exp):
    """An exponent with a name in it (``{-\\theta s}``, ``x``), not a number (``2``, ``{-1}``)."""
    return exp is not None and bool(re.search(r"[A-Za-z]", exp))


def is_euler(texts):
    """Is ``e`` Euler's number throughout the paper whose math texts are ``texts``: used only as
    the base of a power with a name in its exponent?"""
    return all(_named_exponent(x) for t in texts for x in _uses(t))


def is_euler_in(text, imag):
    """Is ``e`` Euler's number in the step ``text`` of a paper that uses ``e`` as a name: every
    ``e`` in it the base of a power whose exponent holds the imaginary unit ``imag`` (``"i"``,
    ``"j"``, upright or not)?"""
    if not imag:
        return False
    unit = re.compile(r"(?<![A-Za-z\\])" + imag + r"(?![A-Za-z])")
    found = _uses(text)
    return bool(found) and all(x is not None and unit.search(_NOT_NAMES.sub(
        lambda m: m.group(0) if re.fullmatch(r"\\mathrm\s*\{\s*" + imag + r"\s*\}", m.group(0)) else " ", x))
        for x in found)
