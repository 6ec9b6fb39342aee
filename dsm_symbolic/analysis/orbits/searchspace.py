"""The names of the fixed-step search's integrators and amplitude measures.

Kept apart from :mod:`.fixedstep` (which compiles its kernels with Numba on import) so that
validating a claims file's ``forensics`` declaration costs nothing: ``dsm check`` and
``make proofs`` read these names but never simulate with a held step.
"""

#: one-step methods of a block-diagram simulation with the relay held over the step
METHODS = ("euler", "heun", "rk4")
#: the amplitude measures of a simulated signal over its last periods
MEASURES = ("peak", "half-p2p", "rms-sqrt2", "first-harmonic")
