"""The paper's own functions and its imaginary unit, and complex expressions decided exactly.

* **Function names.**  An atom printed as ``F(a, b)`` at the start of an equation's left side,
  with plain names as arguments (``W(s) = ...``, ``N_1(A) = ...``, ``N(A, \\omega) = ...``), is a
  function of the paper: the reader reads ``F(...)`` as an application wherever it is printed.
* **Function definitions.**  The first such equation defines ``F``: its body (with the
  definitions in force substituted) replaces every later application, ``F(j\\omega)`` being
  the body at ``s = j\\omega``.  A function definition holds to the end of the paper.
* **The imaginary unit.**  ``i`` (or ``j``, either upright: ``\\mathrm{j}``) is the imaginary
  unit when the paper's own use says so, whatever its frequency is named: it writes
  ``s = j\\nu`` (the letter times a name, any name), applies a function it defines of ``s``
  to ``j\\nu`` (``L(s) = ...`` then ``L(\\mathrm{j}\\nu)``), or writes ``j^2 = -1`` or
  ``j = \\sqrt{-1}``; and it never uses the letter otherwise: as an index (``x_j``,
  ``\\sum_{j}``), a name with a value (``j = 1``, ``j \\in``), or both letters as units.
  ``\\DeclareMathOperator{\\imag}{i}`` is read as before.
* **Signals of time.**  A name applied to the time ``t`` alone (``x(t)``, ``\\dot z(t)``,
  ``\\sigma_{\\mathrm{D}}(t)``) is the signal's value at time t, read as the name (never ``x t``):
  the relation holds at every time, which is what the paper states.  A name the paper defines as
  a function (``F(t) = ...`` with F among its function names, and the library's ``G``, ``N``) is
  left as printed; so is any other argument (``x(t_0)``: a value at one instant).
* **Complex expressions.**  An equality of rational functions with ``i`` in them is decided in
  Q(i)(names) (numerators expanded with i^2 = -1); ``\\Re``/``\\Im`` of such an expression is
  evaluated with the paper's names read as real (a frequency response: real parameters and a
  real frequency), which the reason says.
"""

from __future__ import annotations

import re

import sympy as sp
from sympy.core.function import AppliedUndef


def _font_letter():
    from ...reading.latex.names import FONTS

    return (r"\\(?:" + "|".join(sorted(FONTS, key=len, reverse=True)) + r")(?![A-Za-z])\s*"
            r"(?:\{\s*(?:[A-Za-z]|\\[A-Za-z]+)\s*\}|[A-Za-z]|\\[A-Za-z]+)")


#: a letter in a math alphabet as printed (``\mathcal{W}``, ``\mathbf x``, ``\boldsymbol\sigma``)
FONT_LETTER = _font_letter()


def font_name(text):
    """The reader's name of a letter in a math alphabet (``\\mathcal{W}`` -> ``Wcal``,
    :data:`~dsm_symbolic.reading.latex.names.FONTS`), or None for any other text."""
    from ...reading.latex.names import FONTS

    m = re.fullmatch(r"\s*\\([A-Za-z]+)\s*\{?\s*\\?([A-Za-z]+)\s*\}?\s*", text)
    if not m or m.group(1) not in FONTS or not re.fullmatch(FONT_LETTER, text.strip()):
        return None
    return m.group(2) + FONTS[m.group(1)]


#: ``F(`` at the start of a left side: a base letter (or Greek, or a letter in an alphabet), an
#: optional subscript
_LEFT_CALL = re.compile(
    r"^\s*(?P<base>" + FONT_LETTER + r"|[A-Za-z]|\\(?:[A-Za-z]+))\s*(?P<sub>_\s*(?:\{(?:[^{}]|\{[^{}]*\})*\}|[A-Za-z0-9]))?"
    r"\s*(?:\(|\\left\s*\()(?P<args>[^()=]*?)(?:\)|\\right\s*\))\s*(?:=|:=|\\coloneqq)")
_ARG = re.compile(r"^\s*(?:[A-Za-z]|\\[A-Za-z]+)(?:\s*_\s*(?:\{[^{}]*\}|[A-Za-z0-9]))?\s*$")
_NOT_FUNCTIONS = frozenset({"sin", "cos", "tan", "exp", "log", "ln", "sign", "sgn", "lim", "max", "min",
                            "left", "frac", "sqrt", "dot", "ddot", "hat", "tilde", "bar", "Im", "Re",
                            "arctan", "cot", "Gamma"})
#: a name the unit multiplies: a Greek letter or one Latin letter (subscript and star may follow)
_NAME = r"\s*(?:\\[,;!]\s*)?(?:\\(?:{G})|[A-Za-z])(?![A-Za-z])"
#: ``s = j\nu``; ``j^2 = -1``; ``j = \sqrt{-1}``
_UNIT_SAYS = (r"(?<![A-Za-z\\])s\s*(?:=|:=|\\coloneqq)\s*{L}" + _NAME,
              r"(?<![A-Za-z\\_]){L}\s*\^\s*\{?\s*2\s*\}?\s*=\s*-\s*1(?![0-9.])",
              r"(?<![A-Za-z\\_]){L}\s*=\s*\\sqrt\s*\{\s*-\s*1\s*\}")
#: ``F(j\nu`` (``\left(`` too), F a function the paper defines of one variable (s, p, ...)
_UNIT_ARG = r"(?<![A-Za-z\\]){F}\s*(?:\(|\\left\s*\()\s*{L}" + _NAME
#: ``x_j``, ``\sum_j``, ``j = 1``, ``j \in`` (not ``j = \sqrt{-1}``)
_INDEX_USE = (r"_\s*\{?\s*{L}(?![A-Za-z])|\\(?:sum|prod)_\s*\{?\s*{L}(?![A-Za-z])"
              r"|(?<![A-Za-z\\]){L}\s*(?:=(?!\s*\\sqrt\s*\{\s*-\s*1\s*\})|\\in(?![A-Za-z]))")


def names(texts):
    """The base names of the paper's functions (``{"W", "N"}``): atoms printed as ``F(x, y)``
    before ``=`` at the start of an equation, with plain names as arguments."""
    out = set()
    for text in texts:
        m = _LEFT_CALL.match(text)
        args = [re.sub(r"[\s{}]", "", a) for a in m.group("args").split(",")] if m else []
        if not m or not all(_ARG.match(a) for a in m.group("args").split(",")):
            continue
        if all(a in ("t", "t_0", "k") for a in args):
            continue  # x(t) = ..., x(t_0) = x_0: a signal and its value, not a function
        font = font_name(m.group("base"))
        if font:
            out.add(font)  # \mathcal{W}(s) = ...: the function Wcal, never W
            continue
        base = m.group("base").lstrip("\\")
        if base in _NOT_FUNCTIONS or (m.group("base").startswith("\\") and not _greek(base)):
            continue
        out.add(base)
    return out


#: ``NAME(t)`` with NAME a letter or a Greek name, decorated (``\dot``, ``\hat``) and
#: subscripted (``_1``, ``_{\mathrm{D}}``), applied to ``t`` alone
_TIME_CALL = re.compile(
    r"(?<![A-Za-z\\])(?P<name>(?:\\(?:dot|ddot|hat|tilde|bar)\s*\{?\s*)*"
    r"(?P<base>[A-Za-z]|\\[A-Za-z]+)(?:\s*\})?"
    r"(?:\s*_\s*(?:\{(?:[^{}]|\{[^{}]*\})*\}|\\mathrm\s*\{[^{}]*\}|[A-Za-z0-9]))?)"
    r"\s*(?:\(|\\left\s*\()\s*t\s*(?:\)|\\right\s*\))")


def time_signals(latex, functions=frozenset()):
    """``latex`` with every signal of time ``NAME(t)`` read as ``NAME`` (see the module's
    docstring): the names in ``functions`` (the paper's, plus ``G`` and ``N``), commands that are
    no Greek letter (``\\sin(t)``) and any other argument stay as printed."""
    greek = _greek_names()
    keep = set(functions) | {"G", "N"}

    def one(m):
        base = m.group("base")
        if base.startswith("\\") and base[1:] not in greek.split("|"):
            return m.group(0)
        key = re.sub(r"\\mathrm|\\rm|[{}\s]", "", m.group("name"))
        if base in keep or base.lstrip("\\") in keep or key in keep:
            return m.group(0)
        return m.group("name") + " "

    return _TIME_CALL.sub(one, latex)


def _greek_names():
    from ...reading.latex.names import GREEK

    return "|".join(sorted(GREEK, key=len, reverse=True))


def _greek(word):
    from ...reading.latex.names import GREEK

    return word in GREEK


def imaginary_unit(texts):
    """``"i"``, ``"j"`` or ``None``: the letter the paper uses as the imaginary unit (its own
    use says so, see the module's docstring; the name of the frequency plays no part)."""
    of_s = _functions_of_s(texts)
    found = []
    for letter in ("i", "j"):
        spell = r"(?:\\mathrm\s*(?:\{\s*" + letter + r"\s*\}|\s" + letter + r"(?![A-Za-z]))|" + letter \
            + r"(?![A-Za-z]))"
        pats = [p.replace("{L}", spell).replace("{G}", _greek_names()) for p in _UNIT_SAYS]
        if of_s:
            called = "(?:" + "|".join(of_s) + ")"
            pats.append(_UNIT_ARG.replace("{F}", called).replace("{L}", spell).replace("{G}", _greek_names()))
        unit = re.compile("|".join(f"(?:{p})" for p in pats))
        index = re.compile(_INDEX_USE.replace("{L}", letter))
        if any(unit.search(t) for t in texts) and not any(index.search(t) for t in texts):
            found.append(letter)
    return found[0] if len(found) == 1 else None


#: the letters of a paper's Laplace variable: ``s``, or ``p`` or ``\lambda`` where ``s`` is its
#: sliding variable
_LAPLACE_LETTERS = frozenset({"s", "p", "\\lambda"})


def laplace_letter(texts):
    r"""The letter the paper writes its Laplace variable in, as printed (``"s"``, ``"p"``,
    ``"\\lambda"``): the one argument of the functions it defines of one of
    :data:`_LAPLACE_LETTERS` (``G_{\mathrm{o}}(p) = ...``); None when there are none or they
    disagree."""
    found = set()
    for text in texts:
        m = _LEFT_CALL.match(text)
        arg = re.sub(r"\s", "", m.group("args")) if m else ""
        if arg in _LAPLACE_LETTERS:
            found.add(arg)
    return found.pop() if len(found) == 1 else None


def _functions_of_s(texts):
    r"""Regex spellings of the functions the paper defines of its Laplace variable alone
    (``L(s) = ...``, ``G_{p}(s) = ...``, or in another letter, ``W(p) = ...``, ``H(\lambda) =
    ...``, where ``s`` is the paper's sliding variable): the base and the subscript as printed.
    The letters papers write the Laplace variable in (:data:`_LAPLACE_LETTERS`); a function of
    another letter (``W(a) = 1/a``) applied to ``j k`` says nothing of ``j``."""
    out = []
    for text in texts:
        m = _LEFT_CALL.match(text)
        arg = re.sub(r"\s", "", m.group("args")) if m else ""
        if not m or arg not in _LAPLACE_LETTERS:
            continue
        base = re.escape(re.sub(r"\s", "", m.group("base"))).replace(r"\{", r"\s*\{\s*").replace(r"\}", r"\s*\}")
        sub = m.group("sub")
        out.append(base + (r"\s*" + re.escape(re.sub(r"\s", "", sub)).replace(r"\{", r"\{\s*")
                           .replace(r"\}", r"\s*\}") if sub else "(?![A-Za-z_])"))
    return sorted(set(out))


def unit_map(letter):
    """The reader's symbols that stand for the imaginary unit ``letter``."""
    return {sp.Symbol(letter): sp.I} if letter else {}


def definition(part, value):
    """``(name, (parameters, body))`` if ``part = value`` defines a function, else None."""
    if not isinstance(part, AppliedUndef) or not part.args:
        return None
    args = part.args
    if not all(isinstance(a, sp.Symbol) for a in args) or len(set(args)) != len(args):
        return None
    if not isinstance(value, sp.Expr) or value.has(part.func):
        return None
    return part.func.__name__, (args, value)


def apply(expr, functions):
    """``expr`` with every application of a defined function replaced by its body."""
    if not functions or not isinstance(expr, sp.Basic):
        return expr

    def known(x):
        return isinstance(x, AppliedUndef) and x.func.__name__ in functions \
            and len(x.args) == len(functions[x.func.__name__][0])

    def body(x):
        params, value = functions[x.func.__name__]
        return value.xreplace(dict(zip(params, x.args)))

    for _ in range(4):  # a body may apply another function
        apps = [x for x in expr.atoms(AppliedUndef) if known(x)]
        if not apps:
            break
        expr = expr.xreplace({x: body(x) for x in apps})
    return expr


#: largest argument of Re/Im (SymPy nodes) that is split into its parts
MAX_PART_OPS = 300


def parts_evaluated(expr, functions=None):
    """``expr`` with each ``re(X)``/``im(X)`` evaluated, the names read as real; None if some
    part cannot be evaluated (X not rational in the names and i, or X without i: ``\\Im\\{z\\}``
    of a name z may be of a complex z)."""
    if not isinstance(expr, sp.Expr) or not expr.has(sp.re, sp.im):
        return expr
    bad = []

    def part(x):
        inner = apply(x.args[0], functions)  # (before SymPy's re/im see it: they split names)
        if not inner.has(sp.I) or not _rational_in_i(inner) or not small(inner, MAX_PART_OPS):
            # (no i in it: nothing says its names are real parameters of a frequency response)
            bad.append(inner)
            return x
        return _part(inner, isinstance(x, sp.re))

    out = expr.replace(lambda x: isinstance(x, (sp.re, sp.im)), part)
    if bad or out.has(sp.re, sp.im, sp.I):
        return None
    return out


def small(e, most):
    """Has ``e`` at most ``most`` nodes?  (Counted up to ``most + 1`` only.)"""
    for n, _ in enumerate(sp.preorder_traversal(e)):
        if n >= most:
            return False
    return True


def _part(z, real):
    """Re z or Im z of a rational function z of real names and i: with the conjugate denominator,
    (num conj(den) +- conj(num) den) / (2 |den|^2), i^2 = -1 expanded away."""
    num, den = sp.fraction(sp.together(z))

    def conj(e):
        return e.xreplace({sp.I: -sp.I})

    mod = sp.expand(den * conj(den))
    top = sp.expand(num * conj(den) + conj(num) * den) / 2 if real \
        else sp.expand((num * conj(den) - conj(num) * den) / (2 * sp.I))
    return sp.cancel(top / mod)


def _rational_in_i(e):
    """Is ``e`` built from names, rationals, pi and i by + * and integer powers only?"""
    stack = [e]
    while stack:
        x = stack.pop()
        if x.is_Symbol or x.is_Rational or x is sp.I or x is sp.pi:
            continue
        if x.is_Add or x.is_Mul:
            stack.extend(x.args)
        elif x.is_Pow and x.exp.is_Integer:
            stack.append(x.base)
        else:
            return False
    return True


def complex_zero(d):
    """True if the rational function ``d`` (with i) is 0 in Q(i)(names), False if it is
    not, None if ``d`` is not such a rational function."""
    if not _rational_in_i(d):
        return None
    num, den = sp.fraction(sp.together(d))
    if sp.expand(den) == 0:
        return None
    return sp.expand(num) == 0
