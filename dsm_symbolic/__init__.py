"""dsm-symbolic: re-derive, decide and export the claims of sliding-mode control papers.

The package follows the data flow of a check: :mod:`.reading` reads a paper's LaTeX, its model
files and its claims file; :mod:`.loops` composes the loops they describe; :mod:`.analysis`
derives what the paper says about them (transfer and describing functions, harmonic balance,
stability, orbits and simulation); :mod:`.decision` decides each statement exactly or with the
prover; :mod:`.verdicts` holds the claims, their verdicts and the runner; :mod:`.outputs` writes
the report, the LaTeX, the figures and the Coq files; :mod:`.commands` and :mod:`.cli` are the
``dsm`` command line.  ``docs/PACKAGES.md`` maps every module.
"""

__version__ = "0.1.0"
