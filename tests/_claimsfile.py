"""A fixture paper and its claims file written to a temporary folder, compiled and decided."""

import textwrap

from dsm_symbolic.verdicts import registry as C
from dsm_symbolic.reading.claimsfile.build import compile_file


def compile_paper(tmp_path, paper, head, claims):
    """``(registry, context)`` of ``paper`` with the claims file ``head`` + ``claims``."""
    (tmp_path / "p.tex").write_text(paper)
    (tmp_path / "p.claims.toml").write_text(head + textwrap.dedent(claims))
    return compile_file(tmp_path / "p.tex", tmp_path / "p.claims.toml")


def run_paper(tmp_path, paper, head, claims):
    """Every claim decided: ``{id: Result}``."""
    reg, ctx = compile_paper(tmp_path, paper, head, claims)
    return {r.claim.id: r for r in C.run(reg, ctx)}
