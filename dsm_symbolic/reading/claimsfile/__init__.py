"""Claims files: check a paper from its unmarked LaTeX and a TOML file beside it.

The file says where each claim stands in the LaTeX and what kind of claim it is; the claims are
compiled into the claim machinery of ``make proofs`` (:mod:`dsm_symbolic.verdicts.registry`) and decided by
its runner, so verdicts, certificates, the table, JSON, report and LaTeX export are the same.
Schema: :mod:`.schema` and ``docs/CLAIMS_FILE.md``.

Public API: :func:`compile_file` (``(registry, context)``), :func:`find_claims_file`,
:func:`run_check` (the ``dsm check`` command), :class:`ClaimsFileError`.
"""

from .build import ClaimsContext, compile_file, find_claims_file, run_check
from .schema import ClaimsFileError

__all__ = ["ClaimsContext", "ClaimsFileError", "compile_file", "find_claims_file", "run_check"]
