"""The prover: decide ``for all x in D: P(x)`` over the reals.

In one or two variables (after the reductions), by default, two independent methods that must
agree:

* ``exact`` -- reduction to polynomial sign conditions (denominators with their signs, ``|.|``
  split into cases, square roots eliminated with side conditions), decided by exact real-root
  isolation in rationals; in two variables a cylindrical decomposition with exact fibres;
* ``interval`` -- rigorous ``arb`` branch and bound over a compactified domain, with ends where
  both sides meet closed by an exact local argument.

In any number of variables (the default beyond two), two decision procedures on the polynomial
form (:mod:`.polyform`), which must agree as well: ``qepcad`` (QEPCAD B, :mod:`.qepcad`) and
``z3`` (nlsat, :mod:`.z3nlsat`); :mod:`.qe` runs them as methods and computes regions.

Entry points, each imported from its module::

    from dsm_symbolic.decision.prover.core import prove
    from dsm_symbolic.decision.prover.result import ProofResult, MethodResult
    from dsm_symbolic.decision.prover.region import classify_region, RegionMap
    res = prove(statement, assumptions=(), methods=None, max_depth=None, timeout=None)
"""
