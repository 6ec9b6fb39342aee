"""From math text to SymPy: a thin mapping layer over ``latex2sympy2_extended``.

How it works
------------
1. :func:`~dsm_symbolic.latex.tokens.tokenize` checks the text against the allow-list.
2. A chain is split at its top-level relation symbols (``=``, ``<``, ``\\Leftrightarrow`` ...).
3. Each side is *flattened*: every construct with a meaning specific to this project (an atom of
   the paper's notation, a group ``(..)`` ``{..}``, ``|..|``, a function application ``G_c(s)``,
   ``\\Imag\\lbrace..\\rbrace``, ``\\sign``, a ``pmatrix``, a number) is converted on its own
   (recursively) and replaced by a placeholder ``\\variable{vN}``.  What is left, the arithmetic
   skeleton (``+ - \\cdot /``, implicit products, ``\\frac``, ``\\sqrt``, ``^``), is parsed by
   ``latex2sympy2_extended`` with lower-casing and mixed fractions switched off and without its
   normalisation pass: first with ANTLR's SLL prediction, which either returns the full LL tree
   or fails, then (if it failed) by the public ``latex2sympy`` with full LL prediction.  The
   trees of skeleton shapes are kept in memory (never on disk), keyed by the skeleton alone.
4. The unevaluated tree ``latex2sympy`` returns is rebuilt with SymPy's evaluation, placeholders
   replaced by their objects; only ``Add``, ``Mul``, ``Pow``, integers and placeholders may occur
   in it, anything else is an error.

Because every group is its own ``latex2sympy`` call, each call sees a short flat string: parsing is
fast and nesting never reaches the ANTLR parser.  No text reaches ``eval``, ``exec``, ``sympify``
or ``parse_expr``: numbers are built with ``int()`` and ``Rational(p, q)``, names only from
letters, and ``latex2sympy`` only ever sees placeholders and operators (its ``variable_values``
argument, the one path to ``parse_expr``, is never used).

Conventions
-----------
- ``\\Imag\\lbrace X \\rbrace`` / ``\\Real\\lbrace X \\rbrace`` are ``sympy.im(X, evaluate=False)``
  and ``sympy.re(X, evaluate=False)``: SymPy's own functions, left unevaluated as printed (an
  undefined ``G_c(I*omega)`` stays ``im(G_c(I*omega))``; ``.doit()`` evaluates).
- ``\\lim\\limits_{a \\rightarrow b} X`` at the start of a side keeps ``X`` as the part and records
  ``(a, b)`` in :attr:`Chain.limits` / :attr:`Chain.part_limits`; :meth:`Chain.statement` and
  :func:`parse_math` wrap such sides in an unevaluated ``sympy.Limit(X, a, b, "+-")``.
- Decimals are exact: ``0.75`` is ``Rational(75, 100)``.  ``\\SI{0.5}{s}`` is the number.
- ``^{1/2}`` and ``\\sqrt`` are ``sqrt``; ``l^{-1}`` is ``1/l``; ``^\\top`` transposes a matrix.
- ``\\log`` and ``\\ln`` are the natural logarithm.
- ``x(t)``, ``z(t)``, ``\\xi_1(t)`` ... are the signals ``x``, ``z``, ``xi1`` (no time argument);
  ``\\sigma_\\mathrm{m}(t_0)`` is ``sigma_m0`` (like ``x_0`` -> ``x0``).
- ``pmatrix`` / ``bmatrix`` are ``ImmutableMatrix``; products and sums of matrices are evaluated.
"""

from __future__ import annotations

import operator
import re
from dataclasses import dataclass, field
from functools import lru_cache, reduce

import sympy as sp

from ..errors import ParseError
from . import names as N
from .tokens import MAX_DEPTH, MAX_EXPONENT_DIGITS, Tok, Where, tokenize

try:  # the well-kept parser underneath
    from latex2sympy2_extended import latex2sympy as _latex2sympy
    from latex2sympy2_extended.latex2sympy2 import ConversionConfig as _ConversionConfig
except ImportError as _exc:  # pragma: no cover - a declared dependency
    raise ImportError("dsm_symbolic.latex needs latex2sympy2_extended>=1.10") from _exc

_CONFIG = _ConversionConfig(lowercase_symbols=False, interpret_as_mixed_fractions=False,
                            interpret_simple_eq_as_assignment=False,
                            interpret_contains_as_eq=False)

#: relation tokens -> normalised relation string
RELATIONS = {
    "=": "=", "<": "<", ">": ">", "\\lt": "<", "\\gt": ">",
    "\\le": "\\le", "\\leq": "\\le", "\\ge": "\\ge", "\\geq": "\\ge",
    "\\neq": "\\neq", "\\ne": "\\neq", "\\equiv": "\\equiv", "\\in": "\\in", ":=": ":=",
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
}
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


@dataclass(eq=False)
class Chain:
    """A relation chain ``p0 r0 p1 r1 p2 ...`` as printed.

    Attributes
    ----------
    parts : list
        SymPy objects, one per side (matrices are ``ImmutableMatrix``).
    relations : list of str
        Normalised relation symbols between consecutive parts: ``=``, ``<``, ``>``, ``\\le``,
        ``\\ge``, ``\\neq``, ``\\equiv``, ``\\in``, ``:=``, ``\\Leftrightarrow``, ``\\Rightarrow``,
        ``\\land``, ``\\lor``.
    limits : list of (Symbol, Expr)
        Every distinct ``\\lim`` (variable, target) of the chain, in order.
    part_limits : dict
        Part index -> tuple of (variable, target) that apply to that part.
    leading : str or None
        The relation a continuation row starts with (``&= ...``), which relates it to the row
        before; not part of :attr:`relations`.
    latex : str
        The text the chain was read from.
    """

    parts: list
    relations: list
    limits: list = field(default_factory=list)
    part_limits: dict = field(default_factory=dict)
    leading: str | None = None
    latex: str = ""
    where: Where | None = field(default=None, repr=False)
    offsets: list = field(default_factory=list, repr=False)

    @property
    def lhs(self):
        return self.parts[0]

    @property
    def rhs(self):
        return self.parts[-1]

    def relation(self, k: int):
        """The binary relation ``parts[k] relations[k] parts[k+1]`` as a SymPy object."""
        rel = self.relations[k]
        a, b = self._side(k), self._side(k + 1)
        if rel in CONNECTIVES:
            raise self._error(f"relation {k} is the connective {rel}, not a relation")
        return _REL_BUILD[rel](a, b)

    def statement(self):
        """The whole chain as one SymPy Boolean.

        Consecutive relations are conjoined (``a = b < c`` is ``a = b & b < c``); ``\\land`` binds
        tighter than ``\\lor``, both tighter than ``\\Rightarrow`` / ``\\Leftrightarrow``, which are
        read as chained steps (``A => B <=> C`` is ``(A => B) & (B <=> C)``).  Sides with a
        ``\\lim`` are wrapped in an unevaluated ``Limit``.
        """
        if self.leading is not None:
            raise self._error(f"the row continues the previous one (starts with {self.leading}); "
                              "read the whole display")
        if not self.relations:
            raise self._error("no relation: the chain is a single expression")
        # formulas separated by connectives
        formulas, ops = [], []
        start = 0
        for k, rel in enumerate(self.relations + [None]):
            if rel is None or rel in CONNECTIVES:
                if start == k:
                    raise self._error(f"the side before {rel or 'the end'} has no relation; "
                                      "a logical connective needs relations on both sides", k)
                formulas.append(sp.And(*[self.relation(j) for j in range(start, k)]))
                if rel is not None:
                    ops.append(rel)
                start = k + 1
        for op, build in (("\\land", sp.And), ("\\lor", sp.Or)):
            fs, os_ = [formulas[0]], []
            for o, f in zip(ops, formulas[1:]):
                if o == op:
                    fs[-1] = build(fs[-1], f)
                else:
                    fs.append(f)
                    os_.append(o)
            formulas, ops = fs, os_
        steps = [(sp.Implies if o == "\\Rightarrow" else sp.Equivalent)(a, b)
                 for o, a, b in zip(ops, formulas, formulas[1:])]
        return formulas[0] if not steps else sp.And(*steps)

    def _side(self, k):
        part = self.parts[k]
        for var, target in reversed(self.part_limits.get(k, ())):
            part = sp.Limit(part, var, target, "+-")
        return part

    def _error(self, msg, k=0):
        if self.where is None:
            return ParseError(msg)
        off = self.offsets[k] if 0 <= k < len(self.offsets) else (self.offsets[0] if self.offsets else 0)
        return self.where.error(msg, off)


class _Conv:
    """Converter state for one math text: tokens, bracket pairs, placeholders."""

    def __init__(self, toks: list[Tok], where: Where, table=None):
        self.t = toks
        self.w = where
        self.notation, self.table = N._notation(table)
        self.ph: dict[str, object] = {}
        self.sup = 0
        self.depth = 0
        self.bits = 0
        self.pairs = self._pairs()

    # ---------------------------------------------------------------- helpers
    def err(self, msg, i=None):
        if i is None:
            return self.w.error(msg)
        pos = self.t[i].pos if i < len(self.t) else (self.t[-1].pos + len(self.t[-1].text)
                                                     if self.t else 0)
        return self.w.error(msg, pos)

    def _env_name(self, i):
        """Name of ``\\begin{name}`` / ``\\end{name}`` at token i and the index after it."""
        t = self.t
        if i + 1 >= len(t) or t[i + 1].text != "{":
            raise self.err(f"{t[i].text} needs an environment name in braces", i)
        j, name = i + 2, []
        while j < len(t) and t[j].text != "}":
            if t[j].kind != "letter" and t[j].text != "*":
                raise self.err(f"bad environment name after {t[i].text}", j)
            name.append(t[j].text)
            j += 1
        if j >= len(t):
            raise self.err(f"unclosed environment name after {t[i].text}", i)
        return "".join(name), j + 1

    def _pairs(self):
        """Index of the closing token of every opener, checked for balance."""
        t, pairs, stack = self.t, {}, []
        i, n = 0, len(t)
        while i < n:
            tx = t[i].text
            if tx == "\\begin" or tx == "\\end":
                name, after = self._env_name(i)
                if tx == "\\begin":
                    stack.append((i, "\\begin", name))
                    if len(stack) > MAX_DEPTH:
                        raise self.err(f"nesting deeper than {MAX_DEPTH}", i)
                else:
                    if not stack or stack[-1][1] != "\\begin" or stack[-1][2] != name:
                        raise self.err(f"\\end{{{name}}} does not match "
                                       + (f"'{self._opener_text(stack[-1])}'" if stack else
                                          "any \\begin"), i)
                    pairs[stack.pop()[0]] = i
                i = after
                continue
            if tx in ("\\left", "\\right"):
                if i + 1 >= n or t[i + 1].text not in (_DELIMS if tx == "\\left" else _RIGHT_DELIMS):
                    raise self.err(f"{tx} must be followed by a delimiter", i)
                if tx == "\\left":
                    stack.append((i, "\\left", t[i + 1].text))
                else:
                    if not stack or stack[-1][1] != "\\left":
                        raise self.err("\\right without matching \\left"
                                       + (f" (open '{self._opener_text(stack[-1])}')" if stack else ""), i)
                    pairs[stack.pop()[0]] = i
                i += 2
                continue
            if tx in _OPENERS:
                stack.append((i, tx, None))
                if len(stack) > MAX_DEPTH:
                    raise self.err(f"nesting deeper than {MAX_DEPTH}", i)
            elif tx in _CLOSERS:
                if not stack or stack[-1][1] != _CLOSERS[tx]:
                    want = f" (open '{self._opener_text(stack[-1])}')" if stack else ""
                    raise self.err(f"unbalanced '{tx}'{want}", i)
                pairs[stack.pop()[0]] = i
            i += 1
        if stack:
            j, kind, _ = stack[-1]
            raise self.err(f"'{self._opener_text(stack[-1])}' is never closed", j)
        return pairs

    def _opener_text(self, entry):
        _, kind, extra = entry
        if kind == "\\begin":
            return f"\\begin{{{extra}}}"
        if kind == "\\left":
            return f"\\left{extra}"
        return kind

    def close_of(self, i):
        return self.pairs[i]

    def skip(self, i):
        """Index just after the bracketed construct opened at i (or i + 1 for a plain token)."""
        tx = self.t[i].text
        if tx not in _OPENERS:
            return i + 1
        k = self.pairs[i]
        if tx == "\\left":
            return k + 2
        if tx == "\\begin":
            return self._env_name(k)[1]
        return k + 1

    def placeholder(self, obj):
        name = f"v{len(self.ph)}"
        self.ph[name] = obj
        return "\\variable{" + name + "}"

    # ---------------------------------------------------------------- sequences
    def sub(self, i, j, what="expression"):
        """Convert the whole token range [i, j) to one SymPy object."""
        if i >= j:
            raise self.err(f"empty {what}", i)
        self.depth += 1
        if self.depth > MAX_DEPTH + 20:
            raise self.err(f"nesting deeper than {MAX_DEPTH}", i)
        try:
            obj, k = self.seq(i, j)
        finally:
            self.depth -= 1
        if k != j:  # pragma: no cover - seq only stops early on a closing bar
            raise self.err("unexpected '|'", k)
        return obj

    def raw(self, i, j):
        """The unevaluated skeleton of [i, j) (placeholders kept) for structural reading."""
        if i >= j:
            raise self.err("empty expression", i)
        obj, _ = self.seq(i, j, raw=True)
        return obj

    def seq(self, i, j, bar=False, raw=False):
        """Convert tokens from i up to j (or a closing ``|`` if ``bar``); returns (obj, stop)."""
        t = self.t
        out: list[tuple[str, int]] = []  # (latex2sympy text, token index)
        expect = True
        start = i
        while i < j:
            i0 = i
            tk = t[i]
            tx = tk.text
            kind = tk.kind
            if tx in _NOISE:
                i += 1
                continue
            if tx == "\\label":
                if i + 1 < j and t[i + 1].text == "{":
                    i = self.close_of(i + 1) + 1
                    continue
                raise self.err("\\label needs a braced argument", i)
            if tx in ("|", "\\vert"):
                if not expect:
                    if bar:
                        return self.finish(out, start), i
                    raise self.err("unexpected '|' (absolute value bars do not pair up)", i)
                inner, k = self.seq_bar(i + 1, j)
                if k >= j:
                    raise self.err("'|' is never closed", i)
                obj = self.abs_(inner, i)
                i = k + 1
            elif tx in _CALL_FUNCS and i + 1 < j and t[i + 1].text in ("(", "\\left"):
                obj, i = self.function(i, j)
            elif kind in ("letter",) or tx in ("\\mathrm", "\\mathit", "\\rm") or tx[1:] in N.GREEK \
                    or tx[1:] in N.ACCENTS:
                obj, i = self.atom_operand(i, j)
            elif kind == "num":
                obj = self.number(i)
                if i + 1 < j and t[i + 1].kind == "num":
                    raise self.err("two numbers in a row", i + 1)
                i += 1
            elif tx in ("{", "(", "["):
                k = self.close_of(i)
                if k >= j:  # pragma: no cover - ranges are always closed
                    raise self.err(f"'{tx}' is never closed", i)
                obj = self.sub(i + 1, k, "group")
                i = k + 1
            elif tx == "\\left":
                obj, i = self.delimited(i)
            elif tx in ("\\lbrace", "\\{"):
                k = self.close_of(i)
                obj = self.set_literal(i + 1, k)
                i = k + 1
            elif tx == "\\lvert":
                k = self.close_of(i)
                obj = self.abs_(self.sub(i + 1, k, "absolute value"), i)
                i = k + 1
            elif tx in _FRACS:
                a, i2 = self.arg(i + 1, j, tx)
                b, i3 = self.arg(i2, j, tx)
                self.push(out, f"\\frac{{{self.placeholder(a)}}}{{{self.placeholder(b)}}}", i,
                          expect)
                expect = False
                i = self.postfix(i3, j, out)
                continue
            elif tx == "\\sqrt":
                idx = None
                i2 = i + 1
                if i2 < j and t[i2].text == "[":
                    k = self.close_of(i2)
                    idx = self.sub(i2 + 1, k, "root index")
                    i2 = k + 1
                a, i3 = self.arg(i2, j, tx)
                text = "\\sqrt" + (f"[{self.placeholder(idx)}]" if idx is not None else "") + \
                       f"{{{self.placeholder(a)}}}"
                self.push(out, text, i, expect)
                expect = False
                i = self.postfix(i3, j, out)
                continue
            elif tx in _FUNCS:
                obj, i = self.function(i, j)
            elif tx == "\\begin":
                obj, i = self.matrix(i)
            elif tx == "\\SI":
                obj, i = self.si(i, j)
            elif tx == "\\pi":
                obj, i = sp.pi, i + 1
            elif tx == "\\imag":
                obj, i = sp.I, i + 1
            elif tx == "\\infty":
                obj, i = sp.oo, i + 1
            elif tx in ("+", "-", "*", "/", "\\cdot", "\\times"):
                text = {"*": "\\cdot", "\\times": "\\cdot"}.get(tx, tx)
                if expect and tx not in ("+", "-"):
                    raise self.err(f"'{tx}' without a left operand", i)
                out.append((text, i))
                expect = True
                i += 1
                continue
            else:
                raise self.err(self._unexpected(tk), i)
            self.push(out, self.placeholder(obj), i0, expect)
            expect = False
            i = self.postfix(i, j, out)
        if bar:
            return None, j
        return self.finish(out, start, raw), i

    def seq_bar(self, i, j):
        """Contents of ``| ... |`` starting at i: (object, index of the closing bar)."""
        obj, k = self.seq(i, j, bar=True)
        if k >= j:
            return None, k
        if obj is None:
            raise self.err("empty absolute value", i)
        return obj, k

    def _unexpected(self, tk):
        tx = tk.text
        if tx in SPLITTERS or tx in (":",):
            return f"relation {tx} inside a group (relations may only separate the sides of a chain)"
        if tx in ("\\lim",):
            return "\\lim must begin a side of a relation"
        if tx in ("\\limits", "\\nolimits", "\\to", "\\rightarrow"):
            return f"{tx} outside the subscript of \\lim"
        if tx == "\\\\":
            return "line break '\\\\' inside an expression"
        if tx in ("\\text",):
            return "\\text{...} (prose) inside math is not supported"
        if tx == "^":
            return "superscript without a base"
        if tx == "_":
            return "subscript on something that is not a symbol"
        if tx in (",", ".", ";"):
            return f"unexpected '{tx}'"
        if tx == "\\top":
            return "\\top outside a superscript"
        return f"unexpected {tx!r}"

    def push(self, out, text, i, expect):
        if len(out) > 2 * MAX_TERMS:
            raise self.err(f"more than {MAX_TERMS} terms in one group; use parentheses", i)
        out.append((text, i))

    def finish(self, out, start, raw=False):
        """Parse the flat skeleton with latex2sympy and rebuild it with evaluation.

        Placeholders are renumbered in order of appearance (``a0 a1 ...``) so that skeletons of
        the same shape share one parse (kept in memory by :func:`_skeleton`).
        """
        if not out:
            raise self.err("empty expression", start)
        if len(out) == 1 and out[0][0].startswith("\\variable{"):
            name = out[0][0][10:-1]
            return (sp.Symbol("a0"), {"a0": name}) if raw else self.ph[name]
        if out[-1][0] in ("+", "-", "\\cdot", "/"):
            raise self.err(f"'{self.t[out[-1][1]].text}' without a right operand", out[-1][1])
        local: dict[str, str] = {}

        def rename(m):
            key = "a%d" % len(local)
            local[key] = m.group(1)
            return "\\variable{" + key + "}"

        text, offsets = [], []
        n = 0
        for piece, idx in out:
            piece = _PLACEHOLDER.sub(rename, piece)
            offsets.append((n, idx))
            text.append(piece)
            n += len(piece) + 1
        src = " ".join(text)
        try:
            tree = _skeleton(src)
        except RecursionError:
            raise self.err("expression nested too deeply", start) from None
        except Exception as exc:  # any failure of the underlying parser is a ParseError
            at = _error_column(exc)
            idx = start
            if at is not None:
                for off, tidx in offsets:
                    if off <= at:
                        idx = tidx
            msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise self.err(f"cannot parse the expression here ({msg})", idx) from None
        return (tree, local) if raw else self.rebuild(tree, start, local)

    # ---------------------------------------------------------------- rebuilding
    def rebuild(self, e, at, local):
        try:
            out = self._rebuild(e, at, local)
            for num in (out.atoms(sp.Rational) if isinstance(out, sp.Basic) else ()):
                if max(int(num.p).bit_length(), int(num.q).bit_length()) > MAX_NUMBER_BITS:
                    raise self.err(f"number too large: {_short(num)}", at)
            return out
        except ParseError:
            raise
        except RecursionError:
            raise self.err("expression nested too deeply", at) from None
        except (TypeError, ValueError, ArithmeticError, AttributeError,
                sp.matrices.exceptions.ShapeError,
                sp.matrices.exceptions.NonSquareMatrixError) as exc:
            raise self.err(f"cannot evaluate the expression ({type(exc).__name__}: "
                           f"{str(exc).splitlines()[0] if str(exc) else ''})", at) from None

    def _rebuild(self, e, at, local):
        if isinstance(e, sp.Symbol):
            try:
                return self.ph[local[e.name]]
            except KeyError:
                raise self.err(f"internal: unexpected symbol {e.name!r} from the parser", at) from None
        if isinstance(e, sp.Rational):
            return e
        if isinstance(e, sp.Add):
            args = self._operands(e, at, local)
            if any(isinstance(a, sp.MatrixBase) for a in args):
                if not all(isinstance(a, sp.MatrixBase) for a in args):
                    raise self.err("cannot add a matrix and a scalar", at)
                return sp.ImmutableMatrix(reduce(operator.add, args))
            return sp.Add(*args)
        if isinstance(e, sp.Mul):
            args = self._operands(e, at, local)
            mats = sum(isinstance(a, sp.MatrixBase) for a in args)
            if mats:
                prod = sp.ImmutableMatrix(reduce(operator.mul, args))
                # a row times a column is a scalar, as it is read
                return prod[0, 0] if mats > 1 and prod.shape == (1, 1) else prod
            return sp.Mul(*args)
        if isinstance(e, sp.Pow):
            base = self._operands(sp.Tuple(e.args[0]), at, local)[0]
            if isinstance(e.args[1], sp.Symbol) and self.ph.get(local.get(e.args[1].name)) is _TOP:
                if isinstance(base, sp.MatrixBase):
                    return sp.ImmutableMatrix(base.T)
                return base
            ex = self._operands(sp.Tuple(e.args[1]), at, local)[0]
            return self.power(base, ex, at)
        raise self.err(f"unsupported construct {type(e).__name__} from the parser", at)

    def _operands(self, e, at, local):
        """Rebuilt arguments of an arithmetic node; sets and truth values are not numbers."""
        args = [self._rebuild(a, at, local) for a in e.args]
        for a in args:
            if not isinstance(a, (sp.Expr, sp.MatrixBase)) or a is _TOP:
                what = "a set" if isinstance(a, sp.Set) else f"a {type(a).__name__}"
                raise self.err(f"{what} cannot be used in arithmetic", at)
        return args

    def power(self, base, ex, at):
        if isinstance(ex, sp.MatrixBase):
            raise self.err("a matrix cannot be an exponent", at)
        if isinstance(base, sp.MatrixBase):
            if not (ex.is_Integer and abs(int(ex)) <= MAX_MATRIX_POWER):
                raise self.err(f"matrix power {ex} not supported (integers up to "
                               f"{MAX_MATRIX_POWER})", at)
            if not base.is_square:
                raise self.err(f"power of a non-square {base.rows}x{base.cols} matrix", at)
            return sp.ImmutableMatrix(base ** int(ex))
        if base.is_Rational and ex.is_Rational:
            # the exact result has about |p| * bits(base) bits (p/q the exponent): refuse what
            # would not fit in memory before SymPy tries
            bits = max(int(base.p).bit_length(), int(base.q).bit_length())
            cost = bits * abs(int(ex.p))
            if cost > MAX_POWER_BITS or self.bits + cost > MAX_TOTAL_BITS:
                raise self.err(f"number too large: {_short(base)}^{_short(ex)}", at)
            self.bits += cost
        return sp.Pow(base, ex)

    # ---------------------------------------------------------------- constructs
    def postfix(self, i, j, out):
        t = self.t
        if i < j and t[i].text == "^":
            if i + 1 < j and t[i + 1].text == "\\top":
                out.append(("^{" + self.placeholder(_TOP) + "}", i))
                i += 2
            elif i + 2 < j and t[i + 1].text == "{" and t[i + 2].text == "\\top" \
                    and self.close_of(i + 1) == i + 3:
                out.append(("^{" + self.placeholder(_TOP) + "}", i))
                i += 4
            else:
                self.sup += 1
                try:
                    ex, i = self.arg(i + 1, j, "^")
                finally:
                    self.sup -= 1
                out.append(("^{" + self.placeholder(ex) + "}", i))
            if i < j and t[i].text == "^":
                raise self.err("double superscript", i)
        if i < j and t[i].text == "_":
            raise self.err("subscript on something that is not a symbol", i)
        return i

    def arg(self, i, j, what):
        """A macro argument: a braced group or a single token (TeX rules)."""
        t = self.t
        while i < j and t[i].text in _NOISE:
            i += 1
        if i >= j:
            raise self.err(f"{what} is missing an argument", i - 1 if i else 0)
        tk = t[i]
        if tk.text == "{":
            k = self.close_of(i)
            return self.sub(i + 1, k, f"argument of {what}"), k + 1
        if tk.kind == "num":
            if len(tk.text) > 1:
                raise self.err(f"ambiguous argument {tk.text!r} of {what}: TeX takes one digit; "
                               "use braces", i)
            return self.number(i), i + 1
        if tk.kind == "letter" or tk.text[1:] in N.GREEK:
            return self.name_symbol(self.base_name(i)), i + 1
        if tk.text == "\\pi":
            return sp.pi, i + 1
        raise self.err(f"{what} is missing an argument", i)

    def number(self, i):
        tx = self.t[i].text
        if self.sup and len(tx.replace(".", "")) > MAX_EXPONENT_DIGITS:
            raise self.err(f"exponent {tx} has more than {MAX_EXPONENT_DIGITS} digits", i)
        if "." in tx:
            a, b = tx.split(".")
            return sp.Rational(int(a + b), 10 ** len(b))
        return sp.Integer(int(tx))

    def base_name(self, i):
        tk = self.t[i]
        return tk.text if tk.kind == "letter" else tk.text[1:]

    def name_symbol(self, name):
        return self.notation.symbol_for(name, self.table)

    def atom(self, i, j):
        """Read one atom of notation; returns ([base, num, accents, text], next index)."""
        t = self.t
        tk = t[i]
        tx = tk.text
        if tk.kind == "letter" or tx[1:] in N.GREEK:
            parts = [self.base_name(i), "", "", ""]
            i += 1
        elif tx in ("\\mathrm", "\\mathit", "\\rm"):
            if i + 1 >= j or t[i + 1].text != "{":
                raise self.err(f"{tx} needs a braced argument", i)
            k = self.close_of(i + 1)
            letters = [x.text for x in t[i + 2:k]]
            if not letters or not all(x.kind in ("letter", "num") for x in t[i + 2:k]) \
                    or t[i + 2].kind != "letter":
                raise self.err(f"{tx}{{...}} must contain a name", i)
            parts = ["".join(letters), "", "", ""]
            i = k + 1
        elif tx[1:] in N.ACCENTS:
            acc = N.ACCENTS[tx[1:]]
            i += 1
            while i < j and t[i].text in _NOISE:
                i += 1
            if i >= j:
                raise self.err(f"{tx} is missing an argument", i - 1)
            if t[i].text == "{":
                k = self.close_of(i)
                if k == i + 1:
                    raise self.err(f"{tx} of an empty group", i)
                parts, end = self.atom(i + 1, k)
                if end != k:
                    raise self.err(f"{tx}{{...}} must contain a single symbol", end)
                i = k + 1
            elif t[i].kind == "letter" or t[i].text[1:] in N.GREEK or t[i].text[1:] in N.ACCENTS:
                parts, i = self.atom(i, j) if t[i].text[1:] in N.ACCENTS else \
                    ([self.base_name(i), "", "", ""], i + 1)
            else:
                raise self.err(f"{tx} must be applied to a symbol", i)
            parts = list(parts)
            parts[2] += acc
        else:  # e.g. \hat{1}
            raise self.err(f"not a symbol: {tx!r}", i)
        if i < j and t[i].text == "_":
            if parts[1] or parts[3]:
                raise self.err("double subscript", i)
            sub, i = self.subscript(i + 1, j)
            if sub.isdigit():
                parts[1] = sub
            else:
                parts[3] = sub
            if i < j and t[i].text == "_":
                raise self.err("double subscript", i)
        return parts, i

    def subscript(self, i, j):
        """Text of a subscript: letters, digits and Greek names, ``\\mathrm`` and commas dropped."""
        t = self.t
        if i >= j:
            raise self.err("subscript is missing", i - 1)
        tk = t[i]
        if tk.text == "{":
            k = self.close_of(i)
            text = self._subscript_text(i + 1, k)
            return text, k + 1
        if tk.text in ("\\mathrm", "\\mathit", "\\rm", "\\text"):
            if i + 1 >= j or t[i + 1].text != "{":
                raise self.err(f"{tk.text} needs a braced argument", i)
            k = self.close_of(i + 1)
            return self._subscript_text(i + 2, k), k + 1
        if tk.kind == "num":
            if len(tk.text) > 1:
                raise self.err(f"ambiguous subscript {tk.text!r}: TeX takes one digit; use braces", i)
            return tk.text, i + 1
        if tk.kind == "letter" or tk.text[1:] in N.GREEK:
            return self.base_name(i), i + 1
        raise self.err("unsupported subscript", i)

    def _subscript_text(self, i, k):
        t = self.t
        out = []
        while i < k:
            tk = t[i]
            if tk.text in ("\\mathrm", "\\mathit", "\\rm", "\\text"):
                if i + 1 >= k or t[i + 1].text != "{":
                    raise self.err(f"{tk.text} needs a braced argument", i)
                kk = self.close_of(i + 1)
                out.append(self._subscript_text(i + 2, kk))
                i = kk + 1
                continue
            if tk.kind in ("letter", "num"):
                if "." in tk.text:
                    raise self.err("decimal number in a subscript", i)
                out.append(tk.text)
            elif tk.text[1:] in N.GREEK:
                out.append(tk.text[1:])
            elif tk.text in (",",) or tk.text in _NOISE:
                pass
            else:
                raise self.err(f"unsupported {tk.text!r} in a subscript", i)
            i += 1
        text = "".join(out)
        if not text:
            raise self.err("empty subscript", i)
        return text

    def atom_operand(self, i, j):
        """An atom as an operand: the symbol, a signal without ``(t)``, or a function call."""
        parts, i = self.atom(i, j)
        base, num, acc, text = parts
        name = base + num + acc + (("_" + text) if text else "")
        if i < j and self._is_open_paren(i):
            if base in self.notation.function_bases and not acc and not num:
                k, inner = self._paren_range(i)
                args = self.arguments(inner[0], inner[1], name)
                return N.function_for(name)(*args), k + 1
            if self.notation.canonical_name(name) not in self.notation.parameters:
                suffix, k = self._time_argument(i, j)
                if suffix is not None:
                    return self.name_symbol(name + suffix), k
        return self.name_symbol(name), i

    def _is_open_paren(self, i):
        t = self.t
        return t[i].text == "(" or (t[i].text == "\\left" and i + 1 < len(t) and t[i + 1].text == "(")

    def _paren_range(self, i):
        """For ``(`` or ``\\left(`` at i: (index of the last closing token, (start, end) inside)."""
        t = self.t
        if t[i].text == "(":
            k = self.close_of(i)
            return k, (i + 1, k)
        k = self.close_of(i)  # the \right
        if t[k + 1].text != ")":
            raise self.err("\\left( closed by a different delimiter", k)
        return k + 1, (i + 2, k)

    def _time_argument(self, i, j):
        """``(t)`` -> "" and ``(t_0)`` -> "0" after a signal; (None, i) if it is something else."""
        t = self.t
        end, (a, b) = self._paren_range(i)
        inner = [x.text for x in t[a:b]]
        if inner == ["t"]:
            return "", end + 1
        if inner in (["t", "_", "0"], ["t", "_", "{", "0", "}"]):
            return "0", end + 1
        return None, i

    def arguments(self, a, b, what):
        """Comma-separated arguments in [a, b)."""
        if a >= b:
            raise self.err(f"{what}() without arguments", a - 1)
        args, start = [], a
        i = a
        while i <= b:
            if i == b or self.t[i].text == ",":
                args.append(self.sub(start, i, f"argument of {what}"))
                start = i + 1
                i += 1
                continue
            i = self.skip(i)
        return args

    def delimited(self, i):
        """``\\left<d> ... \\right<d>`` at i."""
        t = self.t
        k = self.close_of(i)
        open_d, close_d = t[i + 1].text, t[k + 1].text
        inside = (i + 2, k)
        if open_d == ".":
            raise self.err("\\left. is only allowed around a system of equations", i)
        if _DELIMS[open_d] != close_d and not (open_d == "|" and close_d in ("|", "\\vert")):
            raise self.err(f"\\left{open_d} closed by \\right{close_d}", k)
        if open_d in ("(", "["):
            obj = self.sub(*inside, "group")
        elif open_d in ("|", "\\vert", "\\lvert"):
            obj = self.abs_(self.sub(*inside, "absolute value"), i)
        else:
            obj = self.set_literal(*inside)
        return obj, k + 2

    def abs_(self, inner, i):
        if isinstance(inner, sp.MatrixBase):
            raise self.err("absolute value of a matrix", i)
        if not isinstance(inner, sp.Expr):
            raise self.err("absolute value of something that is not an expression", i)
        return sp.Abs(inner)

    def set_literal(self, a, b):
        if a >= b:
            return sp.S.EmptySet
        return sp.FiniteSet(*self.arguments(a, b, "set"))

    def function(self, i, j):
        t = self.t
        tx = t[i].text
        fn = _FUNCS[tx] if tx in _FUNCS else _CALL_FUNCS[tx]
        i += 1
        power = None
        if i < j and t[i].text == "^":
            self.sup += 1
            try:
                power, i = self.arg(i + 1, j, "^")
            finally:
                self.sup -= 1
        while i < j and t[i].text in _NOISE:
            i += 1
        if i >= j:
            raise self.err(f"{tx} is missing its argument", i - 1)
        a = t[i].text
        if a in ("(", "[", "{", "\\lbrace", "\\{"):
            k = self.close_of(i)
            arg = self.sub(i + 1, k, f"argument of {tx}")
            i = k + 1
        elif a == "\\left":
            arg, i = self.delimited(i)
            if isinstance(arg, sp.FiniteSet):  # \Imag\left\lbrace X \right\rbrace
                if len(arg) != 1:
                    raise self.err(f"{tx} takes one argument", i)
                arg = next(iter(arg))
        elif t[i].kind in ("letter", "num") or a[1:] in N.GREEK or a[1:] in N.ACCENTS:
            if t[i].kind == "num":
                arg = self.number(i)
                i += 1
            else:
                arg, i = self.atom_operand(i, j)
            if i < j and t[i].text == "^":
                raise self.err(f"ambiguous: write {tx}(x^n) or {tx}^n x", i)
        else:
            raise self.err(f"{tx} is missing its argument", i)
        if isinstance(arg, sp.MatrixBase):
            raise self.err(f"{tx} of a matrix", i - 1)
        if not isinstance(arg, sp.Expr):
            raise self.err(f"{tx} of something that is not an expression", i - 1)
        obj = fn(arg)
        if power is not None:
            obj = self.power(obj, power, i - 1)
        return obj, i

    def matrix(self, i):
        t = self.t
        name, body = self._env_name(i)
        k = self.close_of(i)
        if name not in _MATRIX_ENVS:
            raise self.err(f"environment {name!r} is not allowed in an expression "
                           f"(only {', '.join(sorted(_MATRIX_ENVS))})", i)
        rows, row, start = [], [], body
        p = body
        while p <= k:
            tx = t[p].text if p < k else None
            if p == k or tx in ("&", "\\\\"):
                if p > start:
                    row.append(self.sub(start, p, "matrix entry"))
                elif tx == "&" or row:
                    raise self.err("empty matrix entry", p)
                if tx != "&":
                    if row:
                        rows.append(row)
                    row = []
                start = p + 1
                p += 1
                continue
            p = self.skip(p)
        if not rows:
            raise self.err("empty matrix", i)
        if len({len(r) for r in rows}) != 1:
            raise self.err("matrix rows have different lengths", i)
        for r in rows:
            for e in r:
                if isinstance(e, sp.MatrixBase) or not isinstance(e, sp.Expr):
                    raise self.err("matrix entries must be expressions", i)
        _, after = self._env_name(k)
        return sp.ImmutableMatrix(rows), after

    def si(self, i, j):
        t = self.t
        if i + 1 >= j or t[i + 1].text != "{":
            raise self.err("\\SI needs {number}{unit}", i)
        k = self.close_of(i + 1)
        inner = t[i + 2:k]
        sign = 1
        if inner and inner[0].text == "-":
            sign, inner = -1, inner[1:]
        if len(inner) != 1 or inner[0].kind != "num":
            raise self.err("\\SI{...} must contain a plain number", i)
        value = sign * self.number(i + 2 + (sign == -1))
        if k + 1 >= j or t[k + 1].text != "{":
            raise self.err("\\SI needs {number}{unit}", k)
        k2 = self.close_of(k + 1)
        if not all(x.kind == "letter" for x in t[k + 2:k2]):
            raise self.err("\\SI unit must be letters", k + 1)
        return value, k2 + 1

    # ---------------------------------------------------------------- chains
    def limit_prefix(self, i, j):
        """``\\lim\\limits_{v \\rightarrow a}`` at i: ((v, a), next index)."""
        t = self.t
        i += 1
        while i < j and t[i].text in ("\\limits", "\\nolimits") or (i < j and t[i].text in _NOISE):
            i += 1
        if i >= j or t[i].text != "_":
            raise self.err("\\lim needs a subscript _{variable \\rightarrow target}", i - 1)
        i += 1
        if i >= j or t[i].text != "{":
            raise self.err("\\lim subscript must be braced", i)
        k = self.close_of(i)
        arrow = [p for p in range(i + 1, k) if t[p].text in ("\\to", "\\rightarrow")]
        if len(arrow) != 1:
            raise self.err("\\lim subscript must read {variable \\rightarrow target}", i)
        var = self.sub(i + 1, arrow[0], "limit variable")
        if not isinstance(var, sp.Symbol):
            raise self.err("the limit variable must be a symbol", i + 1)
        target = self.sub(arrow[0] + 1, k, "limit target")
        return (var, target), k + 1

    def part(self, i, j):
        t = self.t
        limits = []
        while True:
            while i < j and t[i].text in _NOISE:
                i += 1
            if i < j and t[i].text == "\\lim":
                lim, i = self.limit_prefix(i, j)
                limits.append(lim)
            else:
                break
        obj = self.sub(i, j, "side")
        if isinstance(obj, sp.Basic) and obj.has(sp.zoo, sp.nan):
            raise self.err("division by zero", i)
        return obj, tuple(limits)

    def split(self, i, j):
        """Top-level relation positions in [i, j): list of (index, width, normalised)."""
        t, out = self.t, []
        while i < j:
            tx = t[i].text
            if tx in _OPENERS:
                i = self.skip(i)
                continue
            if tx == ":" and i + 1 < j and t[i + 1].text == "=":
                out.append((i, 2, ":="))
                i += 2
                continue
            if tx in SPLITTERS:
                out.append((i, 1, SPLITTERS[tx]))
            i += 1
        return out


_PLACEHOLDER = re.compile(r"\\variable\{(v[0-9]+)\}")


def _make_sll():
    """latex2sympy's converter with ANTLR's fast SLL prediction (None if unavailable).

    ANTLR guarantees that an SLL parse either returns the tree the full LL parse would return
    or fails with a syntax error (then :func:`_skeleton` parses again with the full LL parser,
    the public :func:`latex2sympy`).  The hook is latex2sympy's own ``create_parser``.
    """
    try:
        from antlr4.atn.PredictionMode import PredictionMode
        from antlr4.error.ErrorStrategy import BailErrorStrategy
        from latex2sympy2_extended.latex2sympy2 import _Latex2Sympy
    except ImportError:  # pragma: no cover - other latex2sympy versions: LL only
        return None

    class _SLL(_Latex2Sympy):
        def create_parser(self, latex_str):
            parser = super().create_parser(latex_str)
            parser._interp.predictionMode = PredictionMode.SLL
            parser._errHandler = BailErrorStrategy()
            return parser

    return _SLL


_SLL = _make_sll()


def _skeleton_ll(src: str):
    return _latex2sympy(src, normalization_config=None, conversion_config=_CONFIG)


@lru_cache(maxsize=4096)
def _skeleton(src: str):
    """latex2sympy's unevaluated tree of a flat skeleton (placeholders ``a0 a1 ...``).

    Two-stage ANTLR parse: SLL first, the full LL parse if SLL cannot decide.  Kept in memory
    only; the key holds no user text, just placeholders and operators.
    """
    if _SLL is not None:
        try:
            return _SLL(None, None, False, config=_CONFIG).parse(src)
        except RecursionError:
            raise
        except Exception:  # noqa: BLE001 - SLL gave up; the LL parse decides (and reports)
            pass
    return _skeleton_ll(src)


def _short(num):
    """A number for a message: big ones by their size, never converted to a long string."""
    if num.is_Integer and int(num).bit_length() > 64:
        return f"<{int(num).bit_length()}-bit integer>"
    if num.is_Rational and not num.is_Integer and max(int(num.p).bit_length(), int(num.q).bit_length()) > 64:
        return "<large rational>"
    return str(num)


def _error_column(exc):
    """Column of the ``~~~^`` marker in a latex2sympy error message, if any."""
    lines = str(exc).splitlines()
    for line in reversed(lines):
        s = line.rstrip()
        if s.endswith("^") and set(s[:-1]) <= {"~"}:
            return len(s) - 1
    return None


def _clean_tokens(toks, where):
    """Drop ``\\label{..}`` and noise at the ends; drop one trailing ``.`` or ``,``."""
    out = []
    i, n = 0, len(toks)
    while i < n:
        tk = toks[i]
        if tk.text == "\\label" and i + 1 < n and toks[i + 1].text == "{":
            depth, k = 0, i + 1
            while k < n:
                if toks[k].text == "{":
                    depth += 1
                elif toks[k].text == "}":
                    depth -= 1
                    if depth == 0:
                        break
                k += 1
            i = k + 1
            continue
        out.append(tk)
        i += 1
    while out and out[-1].text in _NOISE:
        out.pop()
    if out and out[-1].text in (".", ",") and not (len(out) > 1 and out[-2].text in ("\\left", "\\right")):
        out.pop()
    return out


def _make_where(source, label, where):
    if where is not None:
        return where
    return Where(file=source, label=label)


def parse_chain(latex: str, *, source=None, label=None, symbols=None, where=None) -> Chain:
    """Read a relation chain.

    Parameters
    ----------
    latex : str
        One row of a display (alignment ``&``, ``\\label``, ``\\nonumber``, spacing and a trailing
        ``.``/``,`` are ignored).
    source, label : str, optional
        Named in error messages (file and label).
    symbols : Notation or dict, optional
        The paper's notation (:class:`~dsm_symbolic.latex.names.Notation`), or extra name ->
        SymPy object entries for the library's default one.
    where : Where, optional
        Position mapping into a file (used by :class:`~dsm_symbolic.latex.Display`).

    Returns
    -------
    Chain

    Raises
    ------
    ParseError
        For anything that cannot be read, with file, label and line:column.
    """
    w = _make_where(source, label, where)
    try:
        toks = _clean_tokens(tokenize(latex, w), w)
        if not toks:
            raise w.error("empty math", 0)
        conv = _Conv(toks, w, symbols)
        splits = conv.split(0, len(toks))
        leading = None
        start = 0
        if splits and splits[0][0] == _first_real(toks):
            idx, width, leading = splits.pop(0)
            start = idx + width
        bounds = []
        for idx, width, rel in splits:
            bounds.append((start, idx, rel))
            start = idx + width
        bounds.append((start, len(toks), None))
        parts, relations, part_limits, limits, offsets = [], [], {}, [], []
        for k, (a, b, rel) in enumerate(bounds):
            if all(toks[p].text in _NOISE for p in range(a, b)):
                if rel is None:
                    prev = bounds[k - 1][2] if k else leading
                    raise conv.err(f"relation {prev} without a right-hand side", a - 1)
                raise conv.err(f"relation {rel} without a left-hand side", b)
            obj, lims = conv.part(a, b)
            parts.append(obj)
            offsets.append(toks[a].pos)
            if lims:
                part_limits[k] = lims
                for lim in lims:
                    if lim not in limits:
                        limits.append(lim)
            if rel is not None:
                relations.append(rel)
        return Chain(parts, relations, limits, part_limits, leading, latex, w, offsets)
    except ParseError:
        raise
    except RecursionError:
        raise w.error("expression nested too deeply") from None
    except Exception as exc:  # never let another exception type escape the reader
        raise w.error(f"cannot read the math ({type(exc).__name__}: {exc})") from None


def _first_real(toks):
    for i, tk in enumerate(toks):
        if tk.text not in _NOISE:
            return i
    return len(toks)


def parse_math(text: str, *, source=None, label=None, symbols=None, where=None):
    """Read one expression or a whole statement.

    ``f<0``, ``a = b``, ``A \\Leftrightarrow B``, ``p \\land q`` become SymPy relationals and
    Booleans (unevaluated relations; see :meth:`Chain.statement` for how chains combine); an
    expression without relations is returned as the expression (a ``Limit`` if it starts with
    ``\\lim``).

    Raises
    ------
    ParseError
        For anything that cannot be read (never another exception type).
    """
    ch = parse_chain(text, source=source, label=label, symbols=symbols, where=where)
    if ch.leading is not None:
        raise ch._error(f"math starts with the relation {ch.leading}")
    if not ch.relations:
        return ch._side(0)
    try:
        return ch.statement()
    except ParseError:
        raise
    except Exception as exc:
        raise ch._error(f"cannot build the statement ({type(exc).__name__}: {exc})") from None


def parse_terms(latex: str, *, where=None, source=None, label=None, symbols=None):
    """Read ``lhs = t1 + t2 + ...`` keeping the terms apart.

    Returns ``(lhs, terms)`` where ``terms`` is a list with one list of factors per term, in the
    printed order (a leading minus is the factor ``-1``).  Used to read the matrices of a state
    equation ``X' = A X + B u`` without multiplying them out.
    """
    w = _make_where(source, label, where)
    try:
        toks = _clean_tokens(tokenize(latex, w), w)
        conv = _Conv(toks, w, symbols)
        splits = conv.split(0, len(toks))
        if len(splits) != 1 or splits[0][2] != "=":
            raise w.error("expected one equation 'lhs = terms'", 0)
        idx = splits[0][0]
        lhs, lims = conv.part(0, idx)
        a = idx + 1
        tree, local = conv.raw(a, len(toks))
        terms = []
        for term in (tree.args if isinstance(tree, sp.Add) else (tree,)):
            factors = term.args if isinstance(term, sp.Mul) else (term,)
            terms.append([conv.rebuild(f, a, local) for f in factors])
        return lhs, terms
    except ParseError:
        raise
    except RecursionError:
        raise w.error("expression nested too deeply") from None
    except Exception as exc:
        raise w.error(f"cannot read the equation ({type(exc).__name__}: {exc})") from None
