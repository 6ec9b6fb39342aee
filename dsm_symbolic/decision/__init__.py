"""Deciding statements: exact decisions of identities, values and signs (:mod:`.exact`: rational
functions in a sparse field, arb enclosures, certified roots, positive-root counts, exponentials
of a delay, and the decision procedures that turn a claim's sides into an outcome) and the
prover of statements over the reals (:mod:`.prover`: exact, interval, QEPCAD B, Z3, cvc5).
"""
