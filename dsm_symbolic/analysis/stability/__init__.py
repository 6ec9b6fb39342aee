"""Stability, in one place: Routh-Hurwitz conditions derived symbolically (:mod:`.routh`),
and the stability of a model's loop: its characteristic polynomials (the linear part, the
sliding motion, the dynamic manifold's filter: :mod:`.polynomials`), their Hurwitz conditions
and the sliding dynamics (:mod:`.loop`).  The stability of a limit cycle (Loeb's test) is computed with each
harmonic-balance solution (:mod:`dsm_symbolic.analysis.hb.core`), and the orbital stability of
an exact orbit with the orbit (:mod:`dsm_symbolic.analysis.orbits.orbit`).
"""
