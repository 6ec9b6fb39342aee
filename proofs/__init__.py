"""The first paper (arXiv 2603.14990): its full, unmarked LaTeX (``paper/paper.tex``) and its
claims file (``paper/claims.toml``), decided by ``dsm check proofs/paper/paper.tex`` exactly as any
paper is; nothing here states a claim, and the library imports nothing from here.

What stays Python is the paper's canonical symbols (:mod:`.symbols`) and notation
(:mod:`.notation`), which the tests use, and :func:`load`, the claims file compiled once per
process for them; its two loops are model files like any loop's (``examples/paper_ssm.toml``,
``examples/paper_dsm.toml``).
"""

from pathlib import Path

#: the paper as submitted, and its claims file
PAPER_TEX = Path(__file__).resolve().parent / "paper" / "paper.tex"
CLAIMS_TOML = Path(__file__).resolve().parent / "paper" / "claims.toml"

_COMPILED = {}  # (paper, claims file) -> (registry, context)


def claims_file(paper=None, claims=None):
    """``(registry, context)`` of the claims file ``claims`` (default :data:`CLAIMS_TOML`)
    compiled against the LaTeX file ``paper`` (default :data:`PAPER_TEX`), once per pair, as
    ``dsm check`` compiles it (every error before any decision)."""
    key = (Path(paper).resolve() if paper is not None else PAPER_TEX,
           Path(claims).resolve() if claims is not None else CLAIMS_TOML)
    if key not in _COMPILED:
        from dsm_symbolic.reading.claimsfile.build import compile_file

        _COMPILED[key] = compile_file(Path(paper) if paper is not None else PAPER_TEX, key[1])
    return _COMPILED[key]


def load(paper=None, claims=None):
    """The paper's registry: its claims file's claims (see :func:`claims_file`)."""
    return claims_file(paper, claims)[0]


def _context(paths=None, claims=None):
    """The context the claims of :func:`load` decide in (one LaTeX file of ``paths``)."""
    paths = None if paths is None else list(paths)
    return claims_file(paths[0] if paths else None, claims)[1]
