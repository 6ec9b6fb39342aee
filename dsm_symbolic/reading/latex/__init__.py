"""A paper's side: math read from its LaTeX into SymPy, through an allow-listed tokenizer and
converter, and the displays, tables and numbers a LaTeX file holds.

>>> from dsm_symbolic.reading.latex.convert import parse_math
>>> parse_math(r"\\tilde{s} - 2 < 0")
stilde - 2 < 0

Where the entry points live
---------------------------
:class:`.document.LatexDocument`
    ``from_file(path)`` / ``from_string(text, name=...)``; ``display(id)`` finds a labeled row,
    a ``subequations`` group, or an anchored display of the paper as written (``anchors=``,
    :mod:`dsm_symbolic.reading.latex.anchors`); ``table(label)`` reads a ``tabular``.
:class:`.display.Display`
    ``id file line column kind rows latex``; ``parts()`` (one chain), ``chains()`` (one per
    equation), ``row_chains()`` (one per row), ``statement()``, ``state_space()``.
:class:`.chain.Chain`
    ``parts`` (SymPy), ``relations`` (normalised strings), ``limits``, ``part_limits``,
    ``leading``; ``statement()``, ``relation(k)``.
:func:`.convert.parse_math`, :func:`.convert.parse_chain`
    One expression or statement / one chain from a string.
:func:`.document.read_rational`
    A numeric table cell as an exact Rational.

See :mod:`dsm_symbolic.reading.latex.convert` for the conventions and :mod:`dsm_symbolic.reading.latex.names`
for the symbol table.
"""
