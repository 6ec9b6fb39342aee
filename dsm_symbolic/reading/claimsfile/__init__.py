"""Claims files: check a paper from its unmarked LaTeX and a TOML file beside it.

The file says where each claim stands in the LaTeX and what kind of claim it is; the claims are
compiled into the claim machinery of ``make proofs`` (:mod:`dsm_symbolic.verdicts.registry`) and decided by
its runner, so verdicts, certificates, the table, JSON, report and LaTeX export are the same.
Schema: :mod:`.schema` and ``docs/CLAIMS_FILE.md``.

Entry points: :func:`.build.compile_file` (``(registry, context)``), :func:`.build.find_claims_file`,
:func:`.build.run_check` (the ``dsm check`` command), :class:`.schema.ClaimsFileError`.
"""
