"""Harmonic balance, in one place: the symbolic derivation of a loop's frequency response, HB
frequency and amplitude (:mod:`.derive`); the building blocks every solver shares, with Loeb's
test of a solution's stability (:mod:`.core`); the HB equation of every kind of nonlinearity
(:mod:`.forms`) and its solutions (:mod:`.balance`, :mod:`.balance_more`), with an input delay
(:mod:`.delay`); and the numeric HB of the relay loop at finite parameters (:mod:`.numeric`).
"""
