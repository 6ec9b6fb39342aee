"""LaTeX in the paper's notation, for the exports.

:func:`dsm_symbolic.outputs.notation.to_latex` names the symbols as the paper does; this printer adds
the paper's macros, which the exported files define in their preamble (:data:`MACROS`):

* ``re(X)`` -> ``\\Real\\lbrace X \\rbrace``, ``im(X)`` -> ``\\Imag\\lbrace X \\rbrace``
  (a paper's ``\\DeclareMathOperator{\\Real}{Re}`` etc.);
* ``sign(X)`` -> ``\\sign\\left(X\\right)``;
* the imaginary unit -> ``\\imag``;
* matrices as ``pmatrix``;
* undefined functions with a name among the paper's spellings (``names``, over
  :data:`dsm_symbolic.outputs.notation.SYMBOL_LATEX`; a paper's ``G_c`` -> ``G_{\\mathrm{c}}``)
  under that name.

The printer is a :class:`sympy.printing.latex.LatexPrinter`, so every other node prints as
SymPy prints it.
"""

from __future__ import annotations

import re

import sympy as sp
from sympy.printing.latex import LatexPrinter

from .notation import symbol_latex

#: the paper's macros (its preamble uses ``\DeclareMathOperator``); ``\providecommand`` keeps a
#: host document's own definitions.  Needs amsmath.
MACROS = (
    r"\providecommand{\Real}{\operatorname{Re}}",
    r"\providecommand{\Imag}{\operatorname{Im}}",
    r"\providecommand{\imag}{\operatorname{i}}",
    r"\providecommand{\sign}{\operatorname{sign}}",
)


class PaperLatexPrinter(LatexPrinter):
    """SymPy's LaTeX printer with the paper's symbol names and macros."""

    def __init__(self, settings=None, names=None):
        base = {"mat_str": "pmatrix", "mat_delim": ""}
        base.update(settings or {})
        super().__init__(base)
        # the paper's spellings (the ``latex`` of each symbol of its claims file) over the
        # library's own names; without them the library's alone
        self._names = symbol_latex(names)
        # ImaginaryUnit prints through its own _latex hook, which reads this setting
        self._settings["imaginary_unit_latex"] = r"\imag"

    def _print_Symbol(self, expr, style="plain"):
        name = self._names.get(expr.name)
        if name is not None:
            return name
        return super()._print_Symbol(expr, style=style)

    _print_Dummy = _print_Symbol

    def _print_re(self, expr, exp=None):
        tex = r"\Real\lbrace %s \rbrace" % self._print(expr.args[0])
        return self._do_exponent(tex, exp)

    def _print_im(self, expr, exp=None):
        tex = r"\Imag\lbrace %s \rbrace" % self._print(expr.args[0])
        return self._do_exponent(tex, exp)

    def _print_gamma(self, expr, exp=None):
        # Gamma(x)^2, not SymPy's \Gamma^{2}(x), which reads as a power of a symbol Gamma
        tex = r"\Gamma\left(%s\right)" % self._print(expr.args[0])
        return tex if exp is None else r"%s^{%s}" % (tex, exp)

    def _print_sign(self, expr, exp=None):
        tex = r"\sign\left(%s\right)" % self._print(expr.args[0])
        return self._do_exponent(tex, exp)

    def _print_Function(self, expr, exp=None):
        # Undefined functions (G_c, N, ...) as name(args): SymPy writes a one-letter name as
        # N{\left(x\right)}, which reads as a product.
        name = getattr(expr.func, "__name__", None)
        if isinstance(expr.func, sp.core.function.UndefinedFunction):
            head = self._names.get(name) or self._deal_with_super_sub(name)
            args = ", ".join(self._print(a) for a in expr.args)
            tex = r"%s\left(%s\right)" % (head, args)
            return self._do_exponent(tex, exp)
        return super()._print_Function(expr, exp)

    # Connectives.  Relations are the operands and are never parenthesised (the paper writes
    # chains such as  a < b \Leftrightarrow c < d); the binding order is \wedge over \vee over
    # \Rightarrow and \Leftrightarrow, and a connective is parenthesised only inside a tighter one
    # (or an implication inside an implication or equivalence).
    _LOGIC_PREC = {"And": 3, "Or": 2, "Implies": 1, "Equivalent": 1}

    def _logic_operand(self, arg, parent_prec):
        tex = self._print(arg)
        prec = self._LOGIC_PREC.get(type(arg).__name__)
        if prec is not None and prec <= parent_prec and not (prec == parent_prec and parent_prec > 1):
            return r"\left(%s\right)" % tex
        return tex

    def _logic_join(self, args, op, prec):
        return (" %s " % op).join(self._logic_operand(a, prec) for a in args)

    def _print_And(self, expr):
        return self._logic_join(expr.args, r"\wedge", 3)

    def _print_Or(self, expr):
        return self._logic_join(expr.args, r"\vee", 2)

    def _print_Implies(self, expr, altchar=None):
        return self._logic_join(expr.args, altchar or r"\Rightarrow", 1)

    def _print_Equivalent(self, expr, altchar=None):
        return self._logic_join(expr.args, altchar or r"\Leftrightarrow", 1)


def paper_latex(obj, names=None, **settings):
    """LaTeX of a SymPy object (or a list/tuple of them) in the paper's notation; ``names``
    (symbol name -> LaTeX) are the paper's own spellings, over the library's."""
    if obj is None:
        return None
    if isinstance(obj, str):
        return r"\text{%s}" % escape_text(obj)
    if isinstance(obj, (list, tuple)):
        return r",\quad ".join(paper_latex(o, names, **settings) for o in obj)
    if isinstance(obj, bool):
        obj = sp.true if obj else sp.false
    return PaperLatexPrinter(settings, names).doprint(obj)


_TEXT_ESCAPES = {
    "\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "$": r"\$", "&": r"\&", "%": r"\%",
    "#": r"\#", "_": r"\_", "^": r"\textasciicircum{}", "~": r"\textasciitilde{}",
    "<": r"\textless{}", ">": r"\textgreater{}", "|": r"\textbar{}",
}

#: characters the prose of claims uses, with a text-mode LaTeX form that pdflatex knows
_UNICODE = {
    "…": r"\ldots{}", "–": "--", "—": "---", "’": "'", "‘": "`", "“": "``", "”": "''",
    "≤": r"\ensuremath{\le}", "≥": r"\ensuremath{\ge}", "≠": r"\ensuremath{\ne}",
    "∈": r"\ensuremath{\in}", "→": r"\ensuremath{\to}", "⇔": r"\ensuremath{\Leftrightarrow}",
    "⇒": r"\ensuremath{\Rightarrow}", "±": r"\ensuremath{\pm}", "×": r"\ensuremath{\times}",
    "·": r"\ensuremath{\cdot}", "σ": r"\ensuremath{\sigma}", "τ": r"\ensuremath{\tau}",
    "ω": r"\ensuremath{\omega}", "α": r"\ensuremath{\alpha}", "ε": r"\ensuremath{\varepsilon}",
    "π": r"\ensuremath{\pi}", "√": r"\ensuremath{\surd}", "∞": r"\ensuremath{\infty}",
    "−": "-", "°": r"\ensuremath{^\circ}",
}


def escape_text(text):
    """Text for LaTeX text mode: specials escaped, non-ASCII mapped or replaced by ``?``."""
    out = []
    for ch in str(text):
        if ch in _TEXT_ESCAPES:
            out.append(_TEXT_ESCAPES[ch])
        elif ch in _UNICODE:
            out.append(_UNICODE[ch])
        elif ord(ch) < 128:
            out.append(ch if ch.isprintable() or ch == " " else " ")
        else:
            out.append("?")
    return "".join(out)


#: control words of LaTeX and amsmath that a paper's printed math may hold and a document of the
#: export compiles without the paper's preamble (no \sign, \sat, \num: macros of the paper)
_SAFE_COMMANDS = frozenset("""
alpha beta gamma delta epsilon varepsilon zeta eta theta vartheta iota kappa lambda mu nu xi pi
varpi rho varrho sigma varsigma tau upsilon phi varphi chi psi omega Gamma Delta Theta Lambda Xi
Pi Sigma Upsilon Phi Psi Omega infty pm mp tilde widetilde hat widehat dot ddot bar overline
check vec frac dfrac tfrac sqrt left right mathrm mathit text lvert rvert vert sin cos tan exp
log ln Im Re lim to rightarrow cdot times le leq ge geq neq ne Leftrightarrow Rightarrow iff
implies quad qquad displaystyle arctan arcsin arccos cot arg min max star ast prime operatorname
approx triangleq dagger ddagger big Big bigl bigr Bigl Bigr partial in
""".split())
_COMMAND = re.compile(r"\\([A-Za-z]+)")
_LABEL = re.compile(r"\\label\s*\{[^{}]*\}")


def statement_latex(text):
    r"""A claim's statement for a LaTeX document: ``"what: printed math"`` with the math in math
    mode when it is whole and holds only LaTeX's and amsmath's own commands (balanced braces, no
    ``$``, no macro of the paper's preamble, ``\label`` dropped); else all of it as text."""
    what, sep, math = str(text).partition(": ")
    math = _LABEL.sub("", math).strip().rstrip(",.;").strip()
    if not sep or not math or "$" in math or "%" in math or not _balanced(math) \
            or not all(w in _SAFE_COMMANDS for w in _COMMAND.findall(math)) \
            or re.search(r"\\[^A-Za-z,;:! {}|]", math) or not math.isascii():
        return escape_text(text)
    return f"{escape_text(what)}: ${math}$"


def _balanced(math):
    depth = 0
    for k, ch in enumerate(math):
        if ch in "{}" and k and math[k - 1] == "\\":
            continue
        depth += {"{": 1, "}": -1}.get(ch, 0)
        if depth < 0:
            return False
    return depth == 0


# --------------------------------------------------------------------------- notebooks


def _mathtt(text):
    """An id in math mode (works in LaTeX and in MathJax): ``\\mathtt{eq{:}SMC\\_Amp}``."""
    out = []
    for ch in str(text):
        if ch in "_#$%&{}":
            out.append("\\" + ch)
        elif ch == ":":
            out.append("{:}")
        elif ch == " ":
            out.append("\\ ")
        elif ch == "\\":
            out.append("\\backslash ")
        elif ch == "^" or ch == "~":
            out.append("\\hat{}" if ch == "^" else "\\sim ")
        else:
            out.append(ch)
    return r"\mathtt{%s}" % "".join(out)


def _mtext(text):
    """Prose inside ``\\text{...}``: the characters that would end or break it are dropped."""
    return r"\text{%s}" % "".join(" " if ch in "{}\\$&#%^~_" else ch for ch in str(text))


def claim_latex(claim):
    """``_repr_latex_`` of a :class:`~dsm_symbolic.verdicts.registry.Claim`: Jupyter renders it with
    MathJax, the id in typewriter, where it is printed and what is expected."""
    head = _mathtt(claim.id)
    where = _mtext(f" ({claim.where}): {claim.statement}; expected {claim.expected}")
    return r"$\displaystyle %s\;%s$" % (head, where)


def result_latex(result):
    """``_repr_latex_`` of a ``Result``: the id, the verdict, and the derived expression in the
    paper's notation."""
    head = r"%s\;\mathbf{%s}" % (_mathtt(result.claim.id), str(result.verdict).replace("-", r"\text{-}"))
    body = _outcome_body(result.outcome)
    return r"$\displaystyle %s%s$" % (head, (r"\quad " + body) if body else "")


def outcome_latex(outcome):
    """``_repr_latex_`` of an ``Outcome``: the verdict and the derived expression."""
    head = r"\mathbf{%s}" % str(outcome.verdict).replace("-", r"\text{-}")
    body = _outcome_body(outcome)
    return r"$\displaystyle %s%s$" % (head, (r"\quad " + body) if body else "")


def _outcome_body(o):
    parts = []
    if o.derived is not None and not isinstance(o.derived, str):
        try:
            parts.append(paper_latex(o.derived))
        except Exception:  # noqa: BLE001 - a notebook repr must not raise
            parts.append(_mtext(str(o.derived)))
    if o.corrected is not None and not isinstance(o.corrected, str):
        try:
            parts.append(r"\text{corrected: }" + paper_latex(o.corrected))
        except Exception:  # noqa: BLE001
            pass
    return r",\quad ".join(parts)


def portable_srepr(e):
    """``srepr(e)`` with every Dummy's index numbered in order of appearance: SymPy draws the
    first index at random when it is imported, so the printed index would change from run to
    run; distinct Dummies keep distinct numbers (their order, that of creation, is kept)."""
    if e is None or isinstance(e, str):
        return e
    import re

    order = {}
    return re.sub(r"dummy_index=(\d+)", lambda m: f"dummy_index={order.setdefault(m.group(1), len(order))}",
                  sp.srepr(e))


def latex_or_text(e):
    """LaTeX of an expression in the paper's notation; a string as it is; ``None`` stays."""
    if e is None:
        return None
    if isinstance(e, str):
        return e
    from .notation import to_latex

    return to_latex(e)
