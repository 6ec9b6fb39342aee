"""Mutation testing of the checker: is every false variant of a printed claim refuted?  The
targets are the claims that compare a printed side with a derived one (:mod:`.targets`), the
operators make local changes of a printed side's expression tree (:mod:`.ops`), the oracle
decides a mutant's truth independently of the checker (:mod:`.oracle`), and :mod:`.run` runs
them and reports the mutants that survived.
"""
