"""From math text to SymPy: a thin mapping layer over ``latex2sympy2_extended``'s trees.

How it works
------------
1. :func:`~dsm_symbolic.reading.latex.tokens.tokenize` checks the text against the allow-list.
2. A chain is split at its top-level relation symbols (``=``, ``<``, ``\\Leftrightarrow`` ...).
3. Each side is *flattened*: every construct with a meaning specific to this project (an atom of
   the paper's notation, a group ``(..)`` ``{..}``, ``|..|``, a function application ``G_c(s)``,
   ``\\Imag\\lbrace..\\rbrace``, ``\\sign``, a ``pmatrix``, a number) is converted on its own
   (recursively) and replaced by a placeholder ``\\variable{vN}``.  What is left, the arithmetic
   skeleton (``+ - \\cdot /``, implicit products, ``\\frac``, ``\\sqrt``, ``^``), is given the
   tree ``latex2sympy2_extended`` builds for it (lower-casing and mixed fractions switched off, no
   normalisation pass): read by :mod:`.skeleton`, which knows just this fragment of latex2sympy's
   grammar and gives its tree without ANTLR (equality tested on every skeleton of the first paper
   and on generated ones), or, for a string outside the fragment, parsed by latex2sympy itself
   (:mod:`.l2s`: ANTLR's SLL prediction, which either returns the full LL tree or fails, then
   full LL prediction, as the public ``latex2sympy`` parses, a flat sum folded in one pass).
   The trees of skeleton shapes are kept in memory (never on disk), keyed by the skeleton alone.
4. The unevaluated tree is rebuilt with SymPy's evaluation, placeholders
   replaced by their objects; only ``Add``, ``Mul``, ``Pow``, integers and placeholders may occur
   in it, anything else is an error.

Because every group is its own skeleton, each parse sees a short flat string: parsing is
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
from functools import lru_cache, reduce

import sympy as sp

from ...errors import ParseError
from .chain import Chain, _ChainSplit
from .constructs import _Constructs
from .names import Notation
from .scan import _Scan
from .tables import _NOISE, _TOP, MAX_MATRIX_POWER, MAX_NUMBER_BITS, MAX_POWER_BITS, MAX_TOTAL_BITS
from . import l2s
from .skeleton import read as read_skeleton
from .tokens import Where, tokenize

class _Conv(_ChainSplit, _Constructs, _Scan):
    """Converter state for one math text: tokens, bracket pairs, placeholders."""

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


_PLACEHOLDER = re.compile(r"\\variable\{(v[0-9]+)\}")


@lru_cache(maxsize=4096)
def _skeleton(src: str):
    """latex2sympy's unevaluated tree of a flat skeleton (placeholders ``a0 a1 ...``): read by
    :mod:`.skeleton` (the same tree, without ANTLR), or, for a string outside its fragment,
    by latex2sympy itself (:func:`.l2s.parse`, which also reports the errors).  Kept in memory
    only; the key holds no user text, just placeholders and operators.
    """
    tree = read_skeleton(src)
    return tree if tree is not None else l2s.parse(src)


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
        The paper's notation (:class:`~dsm_symbolic.reading.latex.names.Notation`), or extra name ->
        SymPy object entries for the library's default one.
    where : Where, optional
        Position mapping into a file (used by :class:`~dsm_symbolic.reading.latex.Display`).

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


def mapping_table(examples, notation: Notation | None = None) -> list[tuple[str, str, str]]:
    """(LaTeX, SymPy name, assumptions) for each LaTeX atom of ``examples``, read by the reader
    itself with ``notation`` (default :data:`DEFAULT`)."""
    rows = []
    for tex in examples:
        obj = parse_math(tex, symbols=notation)
        if isinstance(obj, sp.Symbol):
            flags = [k for k in ("positive", "real") if obj.assumptions0.get(k)]
            rows.append((tex, obj.name, ", ".join(flags[:1]) or "none"))
        else:
            rows.append((tex, f"{obj.func.__name__}(...)", "undefined function"))
    return rows
