"""LaTeX written in proofs/ (documented corrections), read by the same reader as the paper."""

from .notation import NOTATION, canon


def latex(text):
    """Parse a LaTeX expression written in this package (never Python text)."""
    from dsm_symbolic.reading.latex.convert import parse_math

    return canon(parse_math(text, source="proofs/", symbols=NOTATION))
