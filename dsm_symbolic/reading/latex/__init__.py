"""A paper's side: math read from LaTeX into SymPy.

>>> from dsm_symbolic.reading.latex import parse_math
>>> parse_math(r"\\tilde{s} - 2 < 0")
stilde - 2 < 0

Public API
----------
:class:`LatexDocument`
    ``from_file(path)`` / ``from_string(text, name=...)``; ``display(id)`` finds a labeled row,
    a ``subequations`` group, the math after a ``% dsm:claim <id>`` marker, or an anchored display
    of a paper without markers (``anchors=``, :mod:`dsm_symbolic.reading.latex.anchors`); ``table(label)`` reads a ``tabular``.
:class:`Display`
    ``id file line column kind rows latex``; ``parts()`` (one chain), ``chains()`` (one per
    equation), ``row_chains()`` (one per row), ``statement()``, ``state_space()``.
:class:`Chain`
    ``parts`` (SymPy), ``relations`` (normalised strings), ``limits``, ``part_limits``,
    ``leading``; ``statement()``, ``relation(k)``.
:func:`parse_math`, :func:`parse_chain`
    One expression or statement / one chain from a string.
:func:`read_rational`
    A numeric table cell as an exact Rational.

See :mod:`dsm_symbolic.reading.latex.convert` for the conventions and :mod:`dsm_symbolic.reading.latex.names`
for the symbol table.
"""

from .anchors import Anchor
from .tables import CONNECTIVES, RELATIONS
from .chain import Chain
from .convert import parse_chain, parse_math, parse_terms
from .display import Display, StateSpace
from .document import LatexDocument, read_rational
from .names import DEFAULT as DEFAULT_NOTATION
from .names import Notation, function_for, symbol_for

__all__ = [
    "Anchor", "CONNECTIVES", "Chain", "DEFAULT_NOTATION", "Display", "LatexDocument", "Notation", "RELATIONS",
    "StateSpace", "function_for", "parse_chain", "parse_math", "parse_terms", "read_rational",
    "symbol_for",
]
