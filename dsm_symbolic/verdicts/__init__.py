"""Claims and verdicts: a claim, its outcome and the runner behind ``dsm check`` and ``make
proofs`` (:mod:`.registry`), a claim's time budget (:mod:`.budget`), a paper as the library sees
it (:mod:`.client`) and what its claims' decisions share (:mod:`.context`); the paper-wide check
without a claims file (:mod:`.lint`); and mutation testing of the checker's verdicts
(:mod:`.mutants`).
"""
