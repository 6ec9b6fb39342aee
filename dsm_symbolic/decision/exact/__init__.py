"""Exact decisions: identities of rational functions in a sparse field (:mod:`.ratfunc`),
exact identities in exponentials and trigonometric functions (:mod:`.exponentials`), rigorous
arb enclosures of real constants (:mod:`.intervals`, :mod:`.arbroots`), certified real roots
(:mod:`.certroot`), the positive roots of a polynomial with parameters (:mod:`.rootsigns`), and
the decision procedures that turn a (printed, derived) pair or a statement into an outcome
(:mod:`.decide`).
"""
