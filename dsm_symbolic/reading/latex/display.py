"""The math a :class:`~dsm_symbolic.reading.latex.document.LatexDocument` addresses by an id: the
:class:`Display` (its rows read as chains, statements and state space) and its helpers."""

from __future__ import annotations

import re
from collections import namedtuple

import sympy as sp

from ...errors import ParseError
from . import names as N
from .chain import Chain
from .convert import parse_chain, parse_terms
from .tokens import Where

StateSpace = namedtuple("StateSpace", "A B C D state inputs output")
StateSpace.__doc__ = """The matrices of ``X' = A X + B u, y = C X + D u`` read from a display."""

_LABEL = re.compile(r"\\label\s*\{[^{}]*\}")
_REL = r"(?:[=<>]|\\(?:le|leq|ge|geq|neq|ne|lt|gt|equiv|Leftrightarrow|Rightarrow|" \
       r"Longleftrightarrow|Longrightarrow|iff|implies|in)(?![A-Za-z]))"
_LEAD = re.compile(r"^(?:\s|&|~|\\quad|\\qquad|\\[,;:! ])*(?P<tok>" + _REL + r"|\+|-|\\cdot|\\times)?")
_REL_ANY = re.compile(_REL)


def _blank(text, pattern=_LABEL):
    return pattern.sub(lambda m: " " * len(m.group()), text)


class Display:
    """Math addressed by an id: one row, a whole display, a group, a system or inline math.

    Attributes
    ----------
    id : str
        The label, marker id or anchor id it was found by.
    file : str
        The file name.
    line, column : int
        1-based position of its first character.
    kind : str
        ``row`` (the labeled row of a multi-row display), ``display`` (a whole environment),
        ``group`` (a ``subequations`` group), ``system`` (the rows of an ``aligned`` block inside
        ``\\left\\lbrace ... \\right.``) or ``inline``.
    rows : tuple of str
        The raw text of each row (comments removed).
    latex : str
        The rows joined by ``\\\\``.
    system : str or None
        For a system, its name as printed (``\\Sigma_\\mathrm{S}``).
    """

    def __init__(self, doc, id, kind, spans, *, env=None, system=None, whole=None):
        self._doc = doc
        self.id = id
        self.kind = kind
        self._spans = spans  # list of (start, stop, group) in doc.clean
        self.env = env
        self.system = system
        self._whole = whole
        self.file = doc.name
        clean = doc.clean
        self.rows = tuple(clean[a:b].strip() for a, b, _ in spans)
        self.latex = " \\\\\n".join(self.rows)
        self.positions = tuple(doc.where.line_col(a + (len(clean[a:b]) - len(clean[a:b].lstrip())))
                               for a, b, _ in spans)
        self.line, self.column = self.positions[0]

    def __repr__(self):
        return f"Display({self.id!r}, kind={self.kind!r}, {self.file}:{self.line}:{self.column})"

    @property
    def environment(self):
        """The whole display environment a ``row`` belongs to (``self`` otherwise)."""
        return self._whole if self._whole is not None else self

    # ---------------------------------------------------------------- reading
    def _where(self, start):
        return Where(file=self.file, label=self.id, text=self._doc.text, base=start)

    def _text(self, first, last):
        """Math text of spans[first..last], the gaps between them blanked (offsets preserved)."""
        clean = self._doc.clean
        a = self._spans[first][0]
        pieces = []
        prev = a
        for k in range(first, last + 1):
            s, e, _ = self._spans[k]
            pieces.append(" " * (s - prev) if s >= prev else "")
            pieces.append(clean[s:e])
            prev = e
        return _blank("".join(pieces)), a

    def row_chains(self) -> list[Chain]:
        """One :class:`Chain` per row (a continuation row has ``leading`` set)."""
        out = []
        for k in range(len(self._spans)):
            text, base = self._text(k, k)
            out.append(parse_chain(text, where=self._where(base), symbols=self._doc.notation))
        return out

    def _equations(self):
        """(first, last) span indices of each logical equation: continuation rows joined."""
        groups = []
        for k, (a, b, grp) in enumerate(self._spans):
            row = _blank(self._doc.clean[a:b])
            if groups and self._spans[groups[-1][1]][2] == grp and _continues(row):
                groups[-1][1] = k
            else:
                groups.append([k, k])
        return groups

    def chains(self) -> list[Chain]:
        """One :class:`Chain` per equation; a row starting with a relation (``&= ...``) or with
        ``+``/``-`` and no relation of its own continues the row before."""
        out = []
        for first, last in self._equations():
            text, base = self._text(first, last)
            out.append(parse_chain(text, where=self._where(base), symbols=self._doc.notation))
        return out

    def parts(self) -> Chain:
        """The display as one chain (rows joined); an error if it holds several equations."""
        chains = self.chains()
        if len(chains) != 1:
            raise ParseError(f"the display holds {len(chains)} equations; use chains() or "
                             "row_chains()", file=self.file, label=self.id, line=self.line,
                             column=self.column)
        return chains[0]

    def statement(self):
        """All equations of the display as one SymPy Boolean (see :meth:`Chain.statement`)."""
        return sp.And(*[c.statement() for c in self.chains()])

    # ---------------------------------------------------------------- state space
    def state_space(self, full: bool = False):
        """``(A, B, C)`` of ``X' = A X + B u`` (and ``y = C X``) read from the pmatrix blocks.

        The state equation's left side must be a column of dotted symbols (``\\dot x``); the term
        whose last factor is the state vector gives ``A``, a term ending in a scalar input gives a
        column of ``B``; an output equation ``y = C X`` gives ``C`` (None if there is none).

        Parameters
        ----------
        full : bool
            Return a :data:`StateSpace` with ``D``, the state vector, inputs and output as well.
        """
        eqs = []
        for first, last in self._equations():
            text, base = self._text(first, last)
            eqs.append((parse_terms(text, where=self._where(base), symbols=self._doc.notation), base))
        state = None
        A = B = C = D = None
        inputs, output = [], None
        for (lhs, terms), base in eqs:
            where = self._where(base)
            if isinstance(lhs, sp.MatrixBase) and all(
                    isinstance(e, sp.Symbol) and e.name.endswith("dot") for e in lhs):
                if state is not None:
                    raise where.error("two state equations in one display", 0)
                state = sp.ImmutableMatrix([N.symbol_for(e.name[:-3], self._doc.notation) for e in lhs])
                A, B, inputs = self._split_terms(terms, state, where, "state")
            elif isinstance(lhs, sp.Symbol) or (isinstance(lhs, sp.MatrixBase) and lhs.cols == 1):
                if output is not None:
                    raise where.error("two output equations in one display", 0)
                output = lhs
                pending = (terms, where)
            else:
                raise where.error("expected X' = A X + B u or y = C X", 0)
        if state is None:
            raise ParseError("no state equation (a column of dotted states on the left)",
                             file=self.file, label=self.id, line=self.line, column=self.column)
        if output is not None:
            C, D, out_inputs = self._split_terms(pending[0], state, pending[1], "output")
            if D is not None and [str(u) for u in out_inputs] != [str(u) for u in inputs]:
                raise ParseError("output equation has other inputs than the state equation",
                                 file=self.file, label=self.id)
        n = state.rows
        if A is None or A.shape != (n, n):
            raise ParseError(f"A must be {n}x{n}", file=self.file, label=self.id)
        if C is not None and C.shape[1] != n:
            raise ParseError(f"C must have {n} columns", file=self.file, label=self.id)
        if full:
            return StateSpace(A, B, C, D, state, tuple(inputs), output)
        return A, B, C

    @staticmethod
    def _split_terms(terms, state, where, what):
        M = None
        cols, inputs = [], []
        for factors in terms:
            if isinstance(factors[-1], sp.MatrixBase) and factors[-1].shape == state.shape \
                    and sp.ImmutableMatrix(factors[-1]) == state:
                coef = _product(factors[:-1], where)
                M = coef if M is None else M + coef
            elif isinstance(factors[-1], sp.Symbol) and len(factors) > 1:
                coef = _product(factors[:-1], where)
                if not isinstance(coef, sp.MatrixBase):
                    raise where.error(f"{what} equation: input term without a matrix", 0)
                if coef.shape != (state.rows, 1) and what == "state":
                    raise where.error(f"state equation: input column must be {state.rows}x1", 0)
                if factors[-1] in inputs:  # the same input in two terms: one column
                    k = inputs.index(factors[-1])
                    cols[k] = cols[k] + coef
                else:
                    inputs.append(factors[-1])
                    cols.append(coef)
            else:
                raise where.error(f"{what} equation: a term is neither (matrix)(state) nor "
                                  "(matrix)(input)", 0)
        B = sp.ImmutableMatrix(sp.Matrix.hstack(*cols)) if cols else None
        return (sp.ImmutableMatrix(M) if M is not None else None), B, inputs


def _product(factors, where):
    """The ordered product of the factors of a term (matrices keep their order)."""
    if not factors:
        return sp.Integer(1)
    out = factors[0]
    for f in factors[1:]:
        out = out * f
    return sp.ImmutableMatrix(out) if isinstance(out, sp.MatrixBase) else out


def _continues(row):
    m = _LEAD.match(row)
    tok = m.group("tok")
    if tok is None:
        return False
    if tok in ("+", "-", "\\cdot", "\\times"):
        return not _REL_ANY.search(row)
    return True


def _split_commas(clean, start, stop):
    """Split inline math at top-level commas: list of (start, stop)."""
    depth, out, a = 0, [], start
    i = start
    while i < stop:
        ch = clean[i]
        if ch == "\\":
            m = re.compile(r"\\(?:[A-Za-z]+|.)").match(clean, i)
            word = m.group()
            if word in ("\\left", "\\lbrace", "\\{"):
                depth += 1
            elif word in ("\\right", "\\rbrace", "\\}"):
                depth -= 1
            i = m.end()
            continue
        if ch in "{([":
            depth += 1
        elif ch in "})]":
            depth -= 1
        elif ch == "," and depth == 0:
            out.append((a, i))
            a = i + 1
        i += 1
    out.append((a, stop))
    return [(s, e) for s, e in out if clean[s:e].strip()]
